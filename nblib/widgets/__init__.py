"""The widget layer: interactive explorers for the notebooks (ipywidgets and plotly).

Nothing in the core imports this package.  Each explorer is a module of its
own (:mod:`.triple`, :mod:`.basis`, :mod:`.surface`, :mod:`.nurbs`, :mod:`.fit`,
:mod:`.decision`, :mod:`.curve`, :mod:`.coast`, :mod:`.picture`), all on one
controller (:mod:`._controller`) and the live views of :mod:`.views`.

=============================  ==================  ==================================================
builder                        top-box CSS class   notebook
=============================  ==================  ==================================================
:func:`triple_checker`         ``nblib-triple``    01, a (T, I, F) triple and its kinds of set
:func:`basis_explorer`         ``nblib-basis``     03, order, knot kind and knots of a basis
:func:`curve_editor`           ``nblib-curve``     05, drag the control points of a curve
:func:`surface_explorer`       ``nblib-explorer``  09, the worked example, editable, local control
:func:`fit_explorer`           ``nblib-fit``       12, net size and smoothing of a fitted survey
:func:`nurbs_explorer`         ``nblib-nurbs``     14, one weight of a NURBS surface
:func:`decision_explorer`      ``nblib-decision``  15, score surface and region ranking
:func:`coast_explorer`         ``nblib-coast``     13, the parameters of the "this place is sea" rule
:func:`interact_with_picture`  ``nblib-interact``  06, 07, any ``interact`` with a stored picture
=============================  ==================  ==================================================

Every builder checks every argument before it builds anything (one
``ValueError``/``TypeError`` naming the argument and its value).

One controller for every widget (:class:`nblib.widgets._controller._Controller`): the controls' values
go through a *compute* function (a plain function of :mod:`nblib.explore`,
:mod:`nblib.triples` or :mod:`nblib.basis_setup`, which the notebooks also
print next to the widget so that nbval checks the numbers); its result is
drawn; a refused value (``ValueError``/``TypeError`` from the library, e.g. a
truth degree of 1.5) is shown as a sentence in the message line -- never a
traceback, never an exception in the kernel log -- the control is set back
and the last good state stays on screen.  A builder given a bad starting
value raises the library's own plain-text error.

3-D surfaces are live views (:class:`nblib.widgets.views.MembershipView`, plotly
WebGL): rotate with the mouse, zoom with the wheel, pan with the right
button; a change of a control value, an order, a weight or the knot kind
sends new arrays into the same view, and the camera stays where the student
left it.  Each box's display carries a PNG of its starting view too
(:class:`nblib.widgets.views.LiveBox`), for code hosts, nbviewer, books and PDF.
The 2-D picture of notebook 01 stays a matplotlib PNG; 03's basis functions are a live
plotly view too (:class:`nblib.widgets.views.BasisView`).

Stable hooks (for the browser test and for styling), all added here:

* the top box has the class ``nblib-<name>`` (table above);
* the picture has the class ``nblib-plot`` (an ``Output`` with a PNG, or the
  live plotly view, which also has ``nblib-view3d`` or ``nblib-view2d``);
* the message line (``HTML``) has ``nblib-message``: empty while all is well,
  the refusal in words otherwise; what is shown is described in
  ``nblib-status``;
* every control has ``nblib-ctl-<key>`` (``_`` -> ``-``); the controls are
  ``box.controls`` (name -> widget), so a notebook can drive a widget from
  code; ``box.state`` is the state drawn, ``box.message`` the message line,
  ``box.view`` the live view (when there is one).
"""

from ..basis_setup import KNOT_KINDS, BasisState, basis_state, default_interior
from ..explore import (
    EXPLORER_MEMBERSHIPS,
    CurveState,
    DecisionState,
    ExplorerState,
    NurbsState,
    curve_state,
    decision_state,
    edit_membership,
    explorer_state,
    nurbs_state,
)
from ..plot import plot_basis, plot_explorer, plot_triple_cube
from ..triples import TripleReport, triple_report
from . import views
from .basis import basis_explorer
from .coast import coast_explorer
from .curve import curve_editor
from .decision import decision_explorer
from .fit import fit_explorer
from .nurbs import nurbs_explorer
from .picture import interact_with_picture
from .surface import surface_explorer
from .triple import triple_checker

__all__ = [
    "TripleReport",
    "triple_report",
    "plot_triple_cube",
    "triple_checker",
    "BasisState",
    "basis_state",
    "basis_explorer",
    "coast_explorer",
    "ExplorerState",
    "explorer_state",
    "edit_membership",
    "plot_explorer",
    "surface_explorer",
    "nurbs_explorer",
    "fit_explorer",
    "decision_explorer",
    "curve_editor",
    "interact_with_picture",
    "EXPLORER_MEMBERSHIPS",
    "KNOT_KINDS",
    "default_interior",
    "CurveState",
    "DecisionState",
    "NurbsState",
    "curve_state",
    "decision_state",
    "nurbs_state",
    "plot_basis",
    "views",
]
