"""Every public helper of nblib.plot refuses bad input as the core does (CONTRIBUTING, "Validation").

One case per check a helper makes: a bad value of each kind its arguments can
take (None, a bool, a string, NaN, a wrong shape, an unknown name, the wrong
object).  Each refusal is ONE ``TypeError``/``ValueError`` (``NetIndexError``
for an index) on one line, naming the argument and the value and saying what
was expected; nothing is drawn: an axes (or figure) it is given keeps its
artists, and no new figure is left open.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from conftest import refused

from nblib import NBSplineSurface, paper_example
from nblib._checks import NetIndexError
from nblib.curve import ControlPolygon
from nblib.explore import curve_state, explorer_state
from nblib.fit import GCVResult
from nblib.geodata import elevation_grid, sea_memberships
from nblib.plot import fit as F
from nblib.plot import maps as M
from nblib.plot import surfaces as S
from nblib.triples import triple_report

SURFACE = NBSplineSurface(paper_example(), 4, 3)  # range_w = [0, 1]
POLYGON = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
GRID = elevation_grid(
    [0.0, 0.1, 0.2], [0.0, 0.1], [[-50.0, 1.0, 90.0], [-80.0, -1.0, 40.0]]
)
GCV = GCVResult(
    np.array([1e-6, 1e-4]), np.array([3.0, 1.0]), np.array([9.0, 5.0]), 1e-4
)


def _layer(**change):
    from nblib.widgets.views import Layer

    g = np.linspace(0, 1, 3)
    x, y = np.meshgrid(g, g, indexing="ij")
    return Layer(
        **{"kind": "surface", "group": "truth", "x": x, "y": y, "z": x * y, **change}
    )


def _ax3d():
    return plt.figure().add_subplot(projection="3d")


def _ax2d():
    return plt.subplots()[1]


# (helper, its good arguments, the kind of axes it draws on: "3d", "2d", "fig", "axes3" or None)
HELPERS = {
    "plot_net": (S.plot_net, {"net": paper_example()}, "3d"),
    "plot_surface": (S.plot_surface, {"surface": SURFACE, "n": 5}, "3d"),
    "plot_memberships": (S.plot_memberships, {"surface": SURFACE, "n": 5}, "3d"),
    "plot_basis": (S.plot_basis, {"knots": [0, 0, 0, 0.5, 1, 1, 1], "order": 3}, "2d"),
    "paper_figure": (S.paper_figure, {"number": 2, "surface": SURFACE, "n": 5}, "3d"),
    "plot_layers": (S.plot_layers, {"layers": "LAYERS"}, "3d"),
    "plot_triple_cube": (
        S.plot_triple_cube,
        {"report": triple_report(0.5, 0.3, 0.2)},
        "3d",
    ),
    "plot_explorer": (S.plot_explorer, {"state": explorer_state(), "n": 5}, "3d"),
    "plot_curve_state": (S.plot_curve_state, {"state": curve_state(POLYGON, 3)}, "fig"),
    "unit_band": (F.unit_band, {}, "2d"),
    "plot_section": (F.plot_section, {"surface": SURFACE, "n": 11}, "2d"),
    "plot_membership_map": (F.plot_membership_map, {"surface": SURFACE, "n": 5}, "2d"),
    "plot_residual_map": (
        F.plot_residual_map,
        {"x": [0.0, 1.0], "y": [0.0, 1.0], "residual": [0.1, -0.1]},
        "2d",
    ),
    "plot_gcv": (F.plot_gcv, {"gcv": GCV}, "2d"),
    "plot_heights": (M.plot_heights, {"grid": GRID}, "2d"),
    "plot_classes": (M.plot_classes, {"grid": GRID}, "2d"),
    "plot_field": (
        M.plot_field,
        {"x": [0.0, 1.0, 2.0], "y": [0.0, 1.0], "values": np.full((2, 3), 0.5)},
        "2d",
    ),
    "plot_rule": (
        M.plot_rule,
        {"grid": GRID, "memberships": sea_memberships(GRID.height)},
        "axes3",
    ),
}

# (helper, bad arguments, exception, fragments of the message)
CASES = [
    # -- the object a helper draws, of the wrong type
    (
        "plot_net",
        {"net": "net"},
        TypeError,
        ["net = 'net' (str)", "expected a ControlNet or ControlGrid"],
    ),
    (
        "plot_surface",
        {"surface": None},
        TypeError,
        ["surface = None", "NBSplineSurface"],
    ),
    (
        "plot_memberships",
        {"surface": paper_example()},
        TypeError,
        ["surface = ControlNet", "NBSplineSurface"],
    ),
    ("paper_figure", {"surface": 1.5}, TypeError, ["surface = 1.5", "NBSplineSurface"]),
    (
        "plot_layers",
        {"layers": "truth"},
        TypeError,
        ["layers = 'truth' (str)", "Layer"],
    ),
    (
        "plot_layers",
        {"layers": ["LAYER", 3.0]},
        TypeError,
        ["layers[1] = 3.0 (float)", "Layer"],
    ),
    (
        "plot_triple_cube",
        {"report": (0.5, 0.3, 0.2)},
        TypeError,
        ["report = (0.5, 0.3, 0.2)", "TripleReport"],
    ),
    ("plot_explorer", {"state": None}, TypeError, ["state = None", "ExplorerState"]),
    (
        "plot_curve_state",
        {"state": POLYGON},
        TypeError,
        ["state = ", "(ControlPolygon)", "CurveState"],
    ),
    ("plot_section", {"surface": "s"}, TypeError, ["surface = 's'", "NBSplineSurface"]),
    (
        "plot_membership_map",
        {"surface": None},
        TypeError,
        ["surface = None", "NBSplineSurface"],
    ),
    ("plot_gcv", {"gcv": None}, TypeError, ["gcv = None", "GCVResult"]),
    (
        "plot_gcv",
        {"gcv": {"best": 1e-4}},
        TypeError,
        ["gcv = {'best': 0.0001} (dict)", "GCVResult"],
    ),
    # a 2-D array in a message stays on one line
    (
        "plot_heights",
        {"grid": np.zeros((2, 2))},
        TypeError,
        ["grid = array([[0., 0.], [0., 0.]])", "ElevationGrid"],
    ),
    ("plot_classes", {"grid": None}, TypeError, ["grid = None", "ElevationGrid"]),
    (
        "plot_rule",
        {"grid": "grid.npz"},
        TypeError,
        ["grid = 'grid.npz'", "ElevationGrid"],
    ),
    (
        "plot_rule",
        {"memberships": {}},
        TypeError,
        ["memberships = {} (dict)", "GridMemberships"],
    ),
    # -- membership and field names
    (
        "plot_net",
        {"field": "colour"},
        ValueError,
        ["field = 'colour'", "expected one of"],
    ),
    ("plot_surface", {"field": None}, TypeError, ["field = None", "expected one of"]),
    (
        "plot_surface",
        {"field": "Truth"},
        ValueError,
        ["field = 'Truth'", "expected one of"],
    ),
    (
        "plot_memberships",
        {"fields": "truth"},
        TypeError,
        ["fields = 'truth' (str)", "list or tuple"],
    ),
    (
        "plot_memberships",
        {"fields": ["truth", "x"]},
        ValueError,
        ["fields[1] = 'x'", "'falsity')"],
    ),
    ("plot_section", {"field": 1}, TypeError, ["field = 1 (int)", "expected one of"]),
    (
        "plot_membership_map",
        {"field": "colour"},
        ValueError,
        ["field = 'colour'", "expected one of"],
    ),
    (
        "plot_layers",
        {"layers": [_layer(kind="mesh")]},
        ValueError,
        ["layers[0].kind = 'mesh'", "'surface'"],
    ),
    (
        "plot_layers",
        {"layers": [_layer(), _layer(z=np.zeros((2, 3)))]},
        ValueError,
        ["layers[1].x has shape (3, 3), expected (2, 3)"],
    ),
    (
        "plot_layers",
        {"layers": [_layer(kind="lines", x=np.zeros(3), y=np.zeros(3), z=np.eye(3))]},
        ValueError,
        ["layers[0].z must be one-dimensional, got shape (3, 3)"],
    ),
    (
        "plot_layers",
        {"layers": [_layer(kind="points", x=np.zeros(2), y=[0, "a"], z=np.zeros(2))]},
        TypeError,
        ["layers[0].y[1] = 'a' is not a real number"],
    ),
    (
        "plot_memberships",
        {"fields": ()},
        ValueError,
        ["len(fields) = 0; expected len(fields) >= 1"],
    ),
    (
        "plot_field",
        {"x": [], "values": np.zeros((2, 0))},
        ValueError,
        ["len(x) = 0; expected len(x) >= 1"],
    ),
    (
        "plot_gcv",
        {"gcv": GCVResult(np.zeros(0), np.zeros(0), np.zeros(0), 1e-4)},
        ValueError,
        ["len(gcv.candidates) = 0; expected len(gcv.candidates) >= 1"],
    ),
    # -- grid sizes and indices
    ("plot_surface", {"n": 10**6}, ValueError, ["n = 1000000; expected n <= 2001"]),
    ("plot_explorer", {"n": 2002}, ValueError, ["n = 2002; expected n <= 2001"]),
    (
        "plot_membership_map",
        {"n": 10**5},
        ValueError,
        ["n = 100000; expected n <= 2001"],
    ),
    ("plot_section", {"n": 10**7}, ValueError, ["n = 10000000; expected n <= 100001"]),
    ("plot_basis", {"n": 10**9}, ValueError, ["n = 1000000000; expected n <= 100001"]),
    ("plot_surface", {"n": 1.5}, TypeError, ["n = 1.5 (float) is not an integer"]),
    ("plot_surface", {"n": 1}, ValueError, ["n = 1; expected n >= 2"]),
    ("plot_memberships", {"n": True}, TypeError, ["n = True is a bool"]),
    ("plot_basis", {"n": 0.5}, TypeError, ["n = 0.5 (float) is not an integer"]),
    ("paper_figure", {"n": "41"}, TypeError, ["n = '41' (str) is not an integer"]),
    (
        "plot_explorer",
        {"n": np.zeros((2, 2))},
        TypeError,
        ["n = array([[0., 0.], [0., 0.]])", "not an integer"],
    ),
    ("plot_section", {"n": None}, TypeError, ["n = None", "not an integer"]),
    ("plot_membership_map", {"n": 0}, ValueError, ["n = 0; expected n >= 2"]),
    ("paper_figure", {"number": True}, TypeError, ["number = True is a bool"]),
    (
        "paper_figure",
        {"number": 5},
        ValueError,
        ["number = 5; expected one of (1, 2, 3, 4)"],
    ),
    (
        "paper_figure",
        {"number": 2.0},
        TypeError,
        ["number = 2.0 (float) is not an integer"],
    ),
    (
        "plot_curve_state",
        {"selected": 1.5},
        TypeError,
        ["selected = 1.5 (float) is not an integer index"],
    ),
    (
        "plot_curve_state",
        {"selected": 3},
        NetIndexError,
        ["selected = 3 is out of range", "0 <= selected < 3"],
    ),
    ("plot_rule", {"axes": "AXES2"}, ValueError, ["len(axes) = 2", "len(axes) >= 3"]),
    (
        "plot_rule",
        {"axes": ["a", "b", "c"]},
        TypeError,
        ["axes[0] = 'a' (str)", "matplotlib axes"],
    ),
    # -- numbers
    ("plot_section", {"w": "0.5"}, TypeError, ["w = '0.5' is not a real number (str)"]),
    (
        "plot_section",
        {"w": 2.0},
        ValueError,
        ["w = 2.0 is outside the parameter range [0.0, 1.0]"],
    ),
    ("plot_section", {"w": float("nan")}, ValueError, ["w = nan is not finite"]),
    (
        "plot_membership_map",
        {"vmin": float("nan")},
        ValueError,
        ["vmin = nan is not finite"],
    ),
    (
        "plot_membership_map",
        {"vmax": -1},
        ValueError,
        ["vmax = -1.0; expected vmax >= 0.0"],
    ),
    (
        "plot_residual_map",
        {"limit": 0},
        ValueError,
        ["limit = 0.0; expected a finite number > 0"],
    ),
    (
        "plot_residual_map",
        {"limit": "1"},
        TypeError,
        ["limit = '1' is not a real number (str)"],
    ),
    ("plot_field", {"vmin": "0"}, TypeError, ["vmin = '0' is not a real number (str)"]),
    (
        "plot_field",
        {"vmin": 1.0, "vmax": 0.5},
        ValueError,
        ["vmax = 0.5; expected vmax >= 1.0"],
    ),
    (
        "plot_layers",
        {"elevation": float("nan")},
        ValueError,
        ["elevation = nan is not finite"],
    ),
    (
        "plot_layers",
        {"azimuth": None},
        TypeError,
        ["azimuth = None is not a real number"],
    ),
    (
        "plot_triple_cube",
        {"elev": "18"},
        TypeError,
        ["elev = '18' is not a real number (str)"],
    ),
    (
        "plot_explorer",
        {"azimuth": float("inf")},
        ValueError,
        ["azimuth = inf is not finite"],
    ),
    # -- arrays of the wrong length or shape, or with bad entries
    (
        "plot_residual_map",
        {"residual": [0.1]},
        ValueError,
        ["residual has shape (1,), expected (2,)"],
    ),
    (
        "plot_residual_map",
        {"y": [0.0, 1.0, 2.0]},
        ValueError,
        ["y has shape (3,), expected (2,)"],
    ),
    (
        "plot_residual_map",
        {"x": [0.0, float("nan")]},
        ValueError,
        ["x[1] = nan is not finite"],
    ),
    ("plot_residual_map", {"residual": None}, TypeError, ["residual = None"]),
    (
        "plot_section",
        {"data": ([0.0, 0.5],)},
        ValueError,
        ["len(data) = 1; expected len(data) >= 2"],
    ),
    (
        "plot_section",
        {"data": ([0.0, 0.5], [0.5])},
        ValueError,
        ["data[1] has shape (1,), expected (2,)"],
    ),
    (
        "plot_section",
        {"data": "u,v"},
        TypeError,
        ["data = 'u,v' (str)", "a pair (u, values)"],
    ),
    (
        "plot_field",
        {"coastline": np.zeros((3, 2))},
        ValueError,
        ["coastline has shape (3, 2), expected (2, 3)"],
    ),
    (
        "plot_layers",
        {"zrange": (0.0,)},
        ValueError,
        ["zrange has shape (1,), expected (2,)"],
    ),
    (
        "plot_layers",
        {"zrange": (0.0, "1")},
        TypeError,
        ["zrange[1] = '1' is not a real number"],
    ),
    # -- True/False switches: a string or a number is not read as a bool
    (
        "plot_net",
        {"points": "no"},
        TypeError,
        ["points = 'no' (str); expected True or False"],
    ),
    (
        "plot_net",
        {"polygon": 0},
        TypeError,
        ["polygon = 0 (int); expected True or False"],
    ),
    (
        "plot_surface",
        {"show_net": "False"},
        TypeError,
        ["show_net = 'False' (str); expected True or False"],
    ),
    (
        "plot_surface",
        {"legend": 1},
        TypeError,
        ["legend = 1 (int); expected True or False"],
    ),
    (
        "plot_memberships",
        {"legend": None},
        TypeError,
        ["legend = None (NoneType); expected True or False"],
    ),
    (
        "plot_layers",
        {"net_legend": "yes"},
        TypeError,
        ["net_legend = 'yes' (str); expected True or False"],
    ),
    (
        "plot_triple_cube",
        {"regions": "no"},
        TypeError,
        ["regions = 'no' (str); expected True or False"],
    ),
    (
        "plot_explorer",
        {"highlight": 0},
        TypeError,
        ["highlight = 0 (int); expected True or False"],
    ),
    (
        "plot_curve_state",
        {"memberships": "no"},
        TypeError,
        ["memberships = 'no' (str); expected True or False"],
    ),
    (
        "plot_section",
        {"control": "no"},
        TypeError,
        ["control = 'no' (str); expected True or False"],
    ),
    (
        "plot_membership_map",
        {"colorbar": 0},
        TypeError,
        ["colorbar = 0 (int); expected True or False"],
    ),
    (
        "plot_residual_map",
        {"colorbar": "no"},
        TypeError,
        ["colorbar = 'no' (str); expected True or False"],
    ),
    (
        "plot_heights",
        {"coastline": "no"},
        TypeError,
        ["coastline = 'no' (str); expected True or False"],
    ),
    (
        "plot_classes",
        {"legend": 1},
        TypeError,
        ["legend = 1 (int); expected True or False"],
    ),
    (
        "plot_field",
        {"colorbar": None},
        TypeError,
        ["colorbar = None (NoneType); expected True or False"],
    ),
    (
        "plot_rule",
        {"coastline": "no"},
        TypeError,
        ["coastline = 'no' (str); expected True or False"],
    ),
    # -- labels: strings (or None where None means "the default")
    ("plot_basis", {"name": 3}, TypeError, ["name = 3 (int); expected a string"]),
    (
        "plot_basis",
        {"param": None},
        TypeError,
        ["param = None (NoneType); expected a string"],
    ),
    (
        "plot_layers",
        {"zlabel": None},
        TypeError,
        ["zlabel = None (NoneType); expected a string"],
    ),
    ("plot_layers", {"title": 1}, TypeError, ["title = 1 (int); expected a string"]),
    (
        "plot_section",
        {"label": 5},
        TypeError,
        ["label = 5 (int); expected a string or None"],
    ),
    (
        "plot_membership_map",
        {"units": 3},
        TypeError,
        ["units = 3 (int); expected a string or None"],
    ),
    (
        "plot_residual_map",
        {"title": 1.5},
        TypeError,
        ["title = 1.5 (float); expected a string or None"],
    ),
    (
        "plot_field",
        {"label": 2},
        TypeError,
        ["label = 2 (int); expected a string or None"],
    ),
    # -- what to draw on
    ("plot_net", {"ax": "AX2D"}, TypeError, ["ax = <Axes: >", "(Axes)", "3-D axes"]),
    ("plot_surface", {"ax": 1}, TypeError, ["ax = 1 (int)", "3-D axes"]),
    (
        "plot_basis",
        {"ax": "ax"},
        TypeError,
        ["ax = 'ax' (str)", "a matplotlib axes or None"],
    ),
    (
        "unit_band",
        {"ax": None},
        TypeError,
        ["ax = None (NoneType); expected a matplotlib axes"],
    ),
    ("plot_gcv", {"ax": 0}, TypeError, ["ax = 0 (int)", "a matplotlib axes or None"]),
    (
        "plot_field",
        {"ax": "ax"},
        TypeError,
        ["ax = 'ax' (str)", "a matplotlib axes or None"],
    ),
    (
        "plot_curve_state",
        {"fig": "FIG_AS_AX"},
        TypeError,
        ["fig = <Axes: >", "a matplotlib Figure or None"],
    ),
]


def _resolve(value):
    """Fill in the placeholders that need a live matplotlib object (made at call time)."""
    if isinstance(value, list) and value[:1] == ["LAYER"]:
        return [_layer(), *value[1:]]
    if not isinstance(value, str):
        return value
    return {
        "LAYERS": lambda: [_layer()],
        "AX2D": _ax2d,
        "FIG_AS_AX": _ax2d,
        "AXES2": lambda: list(plt.subplots(1, 2)[1]),
    }.get(value, lambda: value)()


def _target(kind):
    """The axes (or figure) the call is given, and a count of what is drawn on it."""
    if kind == "3d":
        ax = _ax3d()
        return {"ax": ax}, lambda: (len(ax.get_children()), len(ax.figure.axes))
    if kind == "2d":
        ax = _ax2d()
        return {"ax": ax}, lambda: (len(ax.get_children()), len(ax.figure.axes))
    if kind == "fig":
        fig = plt.figure()
        return {"fig": fig}, lambda: len(fig.axes)
    axes = list(plt.subplots(1, 3)[1])  # "axes3"
    return {"axes": axes}, lambda: [len(a.get_children()) for a in axes]


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_every_public_helper_is_covered():
    from nblib import plot

    public = set(S.__all__) | set(F.__all__) | set(M.__all__) | set(plot.__all__)
    public -= {
        "axes3d",
        "figure_png",
        "fit",
        "maps",
        "membership_cmap",
    }  # covered elsewhere
    assert public == set(HELPERS)
    assert {case[0] for case in CASES} == set(HELPERS)


@pytest.mark.parametrize(
    "helper, bad, exc, texts",
    CASES,
    ids=[f"{c[0]}-{'-'.join(c[1])}-{k}" for k, c in enumerate(CASES)],
)
def test_a_refused_call_names_the_argument_and_draws_nothing(helper, bad, exc, texts):
    fn, good, kind = HELPERS[helper]
    given, drawn = _target(kind)
    kwargs = {k: _resolve(v) for k, v in {**good, **given, **bad}.items()}
    before, figures = drawn(), plt.get_fignums()
    refused(lambda: fn(**kwargs), exc, *texts)
    assert drawn() == before, "a refused call drew into the axes it was given"
    assert plt.get_fignums() == figures, "a refused call left a new figure open"


@pytest.mark.parametrize("helper", sorted(HELPERS))
def test_the_good_arguments_of_the_table_are_accepted(helper):
    # the refusals above come from the one bad argument, not from the rest of the call
    fn, good, kind = HELPERS[helper]
    given, drawn = _target(kind)
    before = drawn()
    fn(**{k: _resolve(v) for k, v in {**good, **given}.items()})
    assert drawn() != before


def test_an_interpolant_is_drawn_like_a_surface_even_when_its_net_leaves_the_unit_range():
    # the interpolant of 0, 1, 0 (order 3 along u) has the middle control value 2 (the
    # parabola through (0, 0), (1/2, 1), (1, 0) is 4u(1 - u), its middle Bezier ordinate is 2):
    # its net is a ControlGrid, not a ControlNet, and the helpers still draw it
    import warnings

    from nblib import ControlNet
    from nblib.interpolate import ControlGrid, interpolate_surface

    xs, ys = np.meshgrid([0.0, 1.0, 2.0], [0.0, 1.0], indexing="ij")
    t = np.array([[0.0, 0.0], [1.0, 1.0], [0.0, 0.0]])
    zero = np.zeros((3, 2))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = interpolate_surface(ControlNet(xs, ys, t, zero, zero), 3, 2, "uniform")
    assert isinstance(s.net, ControlGrid)
    np.testing.assert_allclose(s.net.truth[1], [2.0, 2.0], atol=1e-12)
    assert (
        len(S.plot_surface(s, n=5).collections) == 3
    )  # surface, net lines, net points
    assert len(S.plot_net(s.net).collections) == 2
    assert (
        len(F.plot_section(s, w=0.5).lines) == 2
    )  # the section and the control values
    assert len(F.plot_membership_map(s, n=5).collections) == 1


@pytest.mark.parametrize(
    "call, exc, texts",
    [
        (lambda: S.axes3d(ax="ax"), TypeError, ["ax = 'ax' (str)", "3-D axes"]),
        (
            lambda: S.axes3d(figsize=(6,)),
            ValueError,
            ["figsize has shape (1,), expected (2,)"],
        ),
        (
            lambda: S.axes3d(figsize=(6, 0)),
            ValueError,
            ["figsize[1] = 0.0; expected a finite number > 0"],
        ),
        (
            lambda: S.axes3d(figsize="6x5"),
            TypeError,
            ["figsize must be real numbers, got a string '6x5'"],
        ),
    ],
)
def test_axes3d_refuses_what_is_not_an_axes_or_a_size(call, exc, texts):
    figures = plt.get_fignums()
    refused(call, exc, *texts)
    assert plt.get_fignums() == figures


def test_figure_png_refuses_what_is_not_a_figure_or_a_resolution():
    from matplotlib.figure import Figure

    from nblib.plot import figure_png

    refused(
        lambda: figure_png(_ax2d()), TypeError, "fig = <Axes: >", "a matplotlib Figure"
    )
    refused(
        lambda: figure_png(Figure(), dpi=0),
        ValueError,
        "dpi = 0.0; expected a finite number > 0",
    )
    refused(
        lambda: figure_png(Figure(), dpi="72"),
        TypeError,
        "dpi = '72' is not a real number",
    )
