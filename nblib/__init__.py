"""nblib: neutrosophic B-spline surface approximation (NB-sSA) for teaching.

The core (knots, basis, control net, surface) needs only numpy.  The
symbolic module (sympy), the plotting helpers (matplotlib) and the widgets
(ipywidgets) are imported on first use, so ``import nblib`` stays light.

Examples
--------
>>> import nblib
>>> s = nblib.NBSplineSurface(nblib.paper_example(), order_u=4, order_w=3)
>>> round(float(s.evaluate([0.5], [0.5]).truth[0, 0]), 12)  # N = (1, 3, 3, 1)/8, M = (0, 1, 1, 0)/2
0.74375
"""

from importlib import import_module

from .basis import basis_matrix, find_spans, nonzero_basis, support
from .curve import ControlPolygon, CurvePoints, Hodograph, NBSplineCurve
from .deboor import DeBoorScheme, de_boor
from .decision import accuracy, certainty, rank_regions, score, score_surface
from .examples import (
    EXAMPLE_ORDERS,
    PAPER_ORDER,
    PRINTED_TUPLES,
    paper_example,
    varied_example,
)
from .fit import FittedSurface, fit_surface
from .geodata import (
    ElevationGrid,
    GridMemberships,
    level_memberships,
    load_topobathy,
    project_lonlat,
    sea_memberships,
)
from .interpolate import (
    InterpolatedSurface,
    NeutrosophicValidityWarning,
    interpolate_surface,
)
from .knots import (
    KNOT_KINDS,
    clamped_knots,
    greville,
    parameter_range,
    uniform_knots,
    validate_knots,
)
from .neutrosophic import (
    FIELDS,
    MEMBERSHIP_NAMES,
    ControlNet,
    NetIndexError,
    NeutrosophicPoint,
)
from .nurbs import (
    cylinder_patch,
    quarter_circle,
    quarter_circle_net,
    rational_basis,
    rational_field,
)
from .surface import (
    MatrixForm,
    MembershipPoints,
    NBSplineSurface,
    SurfaceGrid,
    SurfacePoints,
    tensor_product,
)

__version__ = "0.1.0"

# name -> module, imported on first attribute access (PEP 562)
_LAZY = {
    "symbolic_basis": "symbolic",
    "basis_pieces": "symbolic",
    "coefficient_matrices": "symbolic",
    "basis_latex": "symbolic",
    "lambdify_basis": "symbolic",
    "surface_polynomials": "symbolic",
    "to_rational": "symbolic",
}
_SUBMODULES = ("symbolic", "plot", "widgets")

__all__ = [
    "clamped_knots",
    "uniform_knots",
    "validate_knots",
    "parameter_range",
    "greville",
    "basis_matrix",
    "find_spans",
    "support",
    "nonzero_basis",
    "KNOT_KINDS",
    "ControlNet",
    "NeutrosophicPoint",
    "MEMBERSHIP_NAMES",
    "FIELDS",
    "NetIndexError",
    "NBSplineSurface",
    "SurfaceGrid",
    "SurfacePoints",
    "MembershipPoints",
    "MatrixForm",
    "tensor_product",
    "paper_example",
    "varied_example",
    "PRINTED_TUPLES",
    "PAPER_ORDER",
    "EXAMPLE_ORDERS",
    "score",
    "accuracy",
    "certainty",
    "score_surface",
    "rank_regions",
    "quarter_circle_net",
    "quarter_circle",
    "cylinder_patch",
    "rational_field",
    "rational_basis",
    "fit_surface",
    "FittedSurface",
    "interpolate_surface",
    "InterpolatedSurface",
    "NeutrosophicValidityWarning",
    "load_topobathy",
    "project_lonlat",
    "level_memberships",
    "sea_memberships",
    "ElevationGrid",
    "GridMemberships",
    "ControlPolygon",
    "NBSplineCurve",
    "CurvePoints",
    "Hodograph",
    "de_boor",
    "DeBoorScheme",
    *_LAZY,
]


def __getattr__(name):
    if name in _LAZY:
        return getattr(import_module(f".{_LAZY[name]}", __name__), name)
    if name in _SUBMODULES:
        return import_module(f".{name}", __name__)
    raise AttributeError(f"module 'nblib' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__) | set(_SUBMODULES))
