"""Hostile input to the widget builders and to their live controls (issue 22, issue 18).

Every builder of :mod:`nblib.widgets` checks every argument before it makes
a single widget: bad input is ONE ``ValueError``/``TypeError`` whose message
names the argument (and the entry, for pairs and arrays) and the value.
"Nothing was built" is checked by counting the ipywidgets models alive
before and after the call; "nothing changed" by comparing the caller's
mutable arguments before and after.

A bad value reaching a live control (set through ``box.controls``, as the
browser does, or through ``box.move`` for the curve editor's drags) never
raises: the message line says why, the control is set back and
``box.state`` is the very object it was.

Each builder's argument gets one bad value per kind of check it makes (a
type, a range, a shape, a rule of its own), to show that it goes through the
validation layer and names the argument; the checks themselves meet every
category of bad value (non-numbers, bools where numbers are expected and
non-bools where a flag is, NaN/inf, out of range, wrong shapes and lengths,
wrong types of objects, empty) in tests/core/test_checks.py (the generic ones)
and below (the widgets' own: pairs, points, slider ranges, flags, labels,
counts, instances).
"""

from __future__ import annotations

import html
import math
import re

import pytest

pytest.importorskip("ipywidgets")
import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from conftest import case_id, refused  # noqa: E402
from ipywidgets.widgets import widget as _ipywidget  # noqa: E402

from nblib import NetIndexError, paper_example, style, widgets  # noqa: E402
from nblib.geodata import elevation_grid  # noqa: E402
from nblib.widgets import _controller  # noqa: E402

NAN, INF = float("nan"), float("inf")


def _alive():
    """How many ipywidgets models exist (a builder that refuses must not add any)."""
    return len(_ipywidget._instances)


def _refused(build, error, needles):
    """``build()`` raises exactly ``error`` naming every needle (conftest.refused); no widget made."""
    before = _alive()
    text = refused(build, error, *needles)
    assert "<span" not in text and "Traceback" not in text
    assert _alive() == before, "a refused builder made widgets"
    return text


def _message(box):
    """The message line as the student reads it (tags dropped, entities decoded)."""
    return html.unescape(re.sub(r"<[^>]+>", "", box.message.value))


# -- shared data ------------------------------------------------------------------------
def _grid():
    return elevation_grid(
        [0.0, 0.1, 0.2], [0.0, 0.1], [[-300.0, -1.0, 80.0], [-500.0, 20.0, 400.0]]
    )


_RNG = np.random.default_rng(7)
_PX, _PY = _RNG.uniform(0, 1, 200), _RNG.uniform(0, 1, 200)
_DATA = (_PX, _PY, 0.5 + 0.3 * _PX, 0.2 + 0 * _PX, 0.4 - 0.2 * _PY)


def _fit(**kw):
    kw.setdefault("n_u", 4)
    return widgets.fit_explorer(*_DATA, **kw)


def _fit_data(position, value):
    data = list(_DATA)
    data[position] = value
    return lambda: widgets.fit_explorer(*data, n_u=4)


# -- builders: (id, call, exception, what the message must contain) --------------------------------
CASES = [
    # triple_checker: the three degrees, the step
    (
        "triple-truth-bool",
        lambda: widgets.triple_checker(truth=True),
        TypeError,
        ["truth = True", "bool"],
    ),
    (
        "triple-indet-nan",
        lambda: widgets.triple_checker(indeterminacy=NAN),
        ValueError,
        ["indeterminacy = nan"],
    ),
    (
        "triple-falsity-range",
        lambda: widgets.triple_checker(falsity=1.5),
        ValueError,
        ["falsity = 1.5", "[0, 1]"],
    ),
    (
        "triple-step-zero",
        lambda: widgets.triple_checker(step=0),
        ValueError,
        ["step = 0.0", "> 0"],
    ),
    (
        "triple-step-big",
        lambda: widgets.triple_checker(step=2),
        ValueError,
        ["step = 2.0", "step <= 1"],
    ),
    # basis_explorer: order, n_ctrl, kind, interior, labels, max_ctrl
    (
        "basis-order-bool",
        lambda: widgets.basis_explorer(order=True),
        TypeError,
        ["order = True", "bool"],
    ),
    (
        "basis-order-big",
        lambda: widgets.basis_explorer(order=5, n_ctrl=4),
        ValueError,
        ["order = 5", "n_ctrl = 4"],
    ),
    (
        "basis-nctrl-clipped",
        lambda: widgets.basis_explorer(3, 10),
        ValueError,
        ["n_ctrl = 10", "n_ctrl <= 8"],
    ),
    (
        "basis-kind-unknown",
        lambda: widgets.basis_explorer(kind="open"),
        ValueError,
        ["kind = 'open'", "clamped"],
    ),
    (
        "basis-interior-len",
        lambda: widgets.basis_explorer(3, 5, "custom", [0.5]),
        ValueError,
        ["interior has 1 knots", "n_ctrl - order = 2"],
    ),
    (
        "basis-interior-nan",
        lambda: widgets.basis_explorer(3, 5, "custom", [0.2, NAN]),
        ValueError,
        ["interior[1] = nan"],
    ),
    (
        "basis-interior-range",
        lambda: widgets.basis_explorer(3, 5, "custom", [0.2, 1.5]),
        ValueError,
        ["interior[1] = 1.5", "outside [0, 1]"],
    ),
    (
        "basis-interior-ignored",
        lambda: widgets.basis_explorer(3, 5, "clamped", [0.2, 0.3]),
        ValueError,
        ["interior", "only used with kind = 'custom'"],
    ),
    (
        "basis-name-int",
        lambda: widgets.basis_explorer(name=1),
        TypeError,
        ["name = 1", "string"],
    ),
    (
        "basis-param-empty",
        lambda: widgets.basis_explorer(param=" "),
        ValueError,
        ["param = ' '", "empty"],
    ),
    (
        "basis-max-huge",
        lambda: widgets.basis_explorer(max_ctrl=10**6),
        ValueError,
        ["max_ctrl = 1000000"],
    ),
    # surface_explorer: net, orders, knots, membership, point, camera, n
    (
        "surface-net-array",
        lambda: widgets.surface_explorer(net=np.zeros((4, 4))),
        TypeError,
        ["net must be a ControlNet", "ndarray"],
    ),
    (
        "surface-orderu-big",
        lambda: widgets.surface_explorer(order_u=5),
        ValueError,
        ["order_u = 5"],
    ),
    (
        "surface-orderw-bool",
        lambda: widgets.surface_explorer(order_w=True),
        TypeError,
        ["order_w", "True"],
    ),
    (
        "surface-knots-unknown",
        lambda: widgets.surface_explorer(knots="custom"),
        ValueError,
        ["knots = 'custom'"],
    ),
    (
        "surface-membership",
        lambda: widgets.surface_explorer(membership="T"),
        ValueError,
        ["membership = 'T'"],
    ),
    (
        "surface-point-short",
        lambda: widgets.surface_explorer(point=(1,)),
        ValueError,
        ["point = (1,)", "pair"],
    ),
    (
        "surface-point-outside",
        lambda: widgets.surface_explorer(point=(4, 0)),
        NetIndexError,
        ["i = 4", "0 <= i < 4"],
    ),
    (
        "surface-elevation-nan",
        lambda: widgets.surface_explorer(elevation=NAN),
        ValueError,
        ["elevation = nan"],
    ),
    (
        "surface-azimuth-str",
        lambda: widgets.surface_explorer(azimuth="-60"),
        TypeError,
        ["azimuth = '-60'"],
    ),
    (
        "surface-n-huge",
        lambda: widgets.surface_explorer(n=10**7),
        ValueError,
        ["n = 10000000", "n <= 2000"],
    ),
    # nurbs_explorer
    (
        "nurbs-net-str",
        lambda: widgets.nurbs_explorer(net="paper"),
        TypeError,
        ["net must be a ControlNet", "str"],
    ),
    (
        "nurbs-point-outside",
        lambda: widgets.nurbs_explorer(point=(1, 9)),
        NetIndexError,
        ["j = 9"],
    ),
    (
        "nurbs-weight-zero",
        lambda: widgets.nurbs_explorer(weight=0),
        ValueError,
        ["weight = 0.0", "> 0"],
    ),
    (
        "nurbs-weight-outside",
        lambda: widgets.nurbs_explorer(weight=100.0),
        ValueError,
        ["weight = 100.0", "weight_range = (0.05, 50.0)"],
    ),
    (
        "nurbs-range-reversed",
        lambda: widgets.nurbs_explorer(weight_range=(50, 0.1)),
        ValueError,
        ["weight_range = (50.0, 0.1)", "weight_range[0] < weight_range[1]"],
    ),
    (
        "nurbs-range-tiny",
        lambda: widgets.nurbs_explorer(weight_range=(1e-320, 50)),
        ValueError,
        ["weight_range[0] = 1e-320", "ratio"],
    ),
    (
        "nurbs-membership",
        lambda: widgets.nurbs_explorer(membership="x"),
        ValueError,
        ["membership = 'x'"],
    ),
    ("nurbs-n-one", lambda: widgets.nurbs_explorer(n=1), ValueError, ["n = 1"]),
    (
        "nurbs-order-big",
        lambda: widgets.nurbs_explorer(order_u=9),
        ValueError,
        ["order_u = 9"],
    ),
    # fit_explorer
    ("fit-x-str", _fit_data(0, "abc"), TypeError, ["x", "'abc'"]),
    (
        "fit-truth-nan",
        _fit_data(2, np.where(np.arange(200) == 3, NAN, 0.5)),
        ValueError,
        ["truth[3]", "nan"],
    ),
    (
        "fit-falsity-range",
        _fit_data(4, np.full(200, 1.5)),
        ValueError,
        ["falsity[0] = 1.5"],
    ),
    ("fit-y-short", _fit_data(1, _PY[:10]), ValueError, ["y"]),
    ("fit-nu-bool", lambda: _fit(n_u=True), TypeError, ["n_u = True"]),
    (
        "fit-nu-outside",
        lambda: _fit(n_u=50),
        ValueError,
        ["n_u = 50", "n_range = (4, 40)"],
    ),
    ("fit-nu-data", lambda: _fit(n_u=30), ValueError, ["200 samples", "n_u"]),
    (
        "fit-nrange-reversed",
        lambda: _fit(n_range=(10, 4)),
        ValueError,
        ["n_range = (10, 4)"],
    ),
    (
        "fit-smoothing-neg",
        lambda: _fit(smoothing=-1e-6),
        ValueError,
        ["smoothing = -1e-06"],
    ),
    (
        "fit-smoothing-outside",
        lambda: _fit(smoothing=1.0),
        ValueError,
        ["smoothing = 1.0", "smoothing_range = (1e-10, 0.01)"],
    ),
    (
        "fit-srange-reversed",
        lambda: _fit(smoothing_range=(1e-2, 1e-10)),
        ValueError,
        ["smoothing_range = (0.01, 1e-10)"],
    ),
    ("fit-aspect-neg", lambda: _fit(aspect=-1), ValueError, ["aspect = -1.0"]),
    ("fit-order-short", lambda: _fit(order=(4,)), TypeError, ["order", "(4,)"]),
    ("fit-n-bool", lambda: _fit(n=False), TypeError, ["n = False"]),
    # decision_explorer
    (
        "decision-surface-net",
        lambda: widgets.decision_explorer(surface=paper_example()),
        TypeError,
        ["surface must be an NBSplineSurface", "ControlNet"],
    ),
    (
        "decision-point-outside",
        lambda: widgets.decision_explorer(point=(5, 0)),
        NetIndexError,
        ["i = 5"],
    ),
    (
        "decision-key",
        lambda: widgets.decision_explorer(key="best"),
        ValueError,
        ["key = 'best'"],
    ),
    (
        "decision-regions-zero",
        lambda: widgets.decision_explorer(n_regions=(0, 1)),
        ValueError,
        ["n_regions[0] = 0"],
    ),
    ("decision-n-one", lambda: widgets.decision_explorer(n=1), ValueError, ["n = 1"]),
    # curve_editor
    (
        "curve-polygon-str",
        lambda: widgets.curve_editor(polygon="abc"),
        TypeError,
        ["polygon = 'abc'", "ControlPolygon"],
    ),
    (
        "curve-polygon-shape",
        lambda: widgets.curve_editor(polygon=[[0, 1, 2], [1, 2, 3]]),
        ValueError,
        ["polygon has shape (2, 3)", "(n, 2)"],
    ),
    (
        "curve-polygon-nan",
        lambda: widgets.curve_editor(polygon=[[0, 0], [1, NAN], [2, 0]]),
        ValueError,
        ["polygon[1, 1] = nan"],
    ),
    (
        "curve-order-big",
        lambda: widgets.curve_editor(order=6),
        ValueError,
        ["order = 6", "n_ctrl = 5"],
    ),
    (
        "curve-order-bool",
        lambda: widgets.curve_editor(order=True),
        TypeError,
        ["order = True"],
    ),
    (
        "curve-knots",
        lambda: widgets.curve_editor(knots="open"),
        ValueError,
        ["knots = 'open'"],
    ),
    (
        "curve-memberships-str",
        lambda: widgets.curve_editor(memberships="no"),
        TypeError,
        ["memberships = 'no'", "True or False"],
    ),
    (
        "curve-n-zero",
        lambda: widgets.curve_editor(n=0),
        ValueError,
        ["n = 0", "n >= 2"],
    ),
    (
        "curve-height-neg",
        lambda: widgets.curve_editor(height=-1),
        ValueError,
        ["height = -1", "height >= 200"],
    ),
    # coast_explorer
    (
        "coast-grid-path",
        lambda: widgets.coast_explorer("grid.npz"),
        TypeError,
        ["grid = 'grid.npz'", "ElevationGrid"],
    ),
    (
        "coast-depth-neg",
        lambda: widgets.coast_explorer(_grid(), depth_scale=-5),
        ValueError,
        ["depth_scale = -5.0", "> 0"],
    ),
    (
        "coast-height-inf",
        lambda: widgets.coast_explorer(_grid(), height_scale=INF),
        ValueError,
        ["height_scale = inf"],
    ),
    (
        "coast-reach-big",
        lambda: widgets.coast_explorer(_grid(), reach=1.5),
        ValueError,
        ["reach = 1.5", "0 < reach <= 1"],
    ),
    (
        "coast-flag-range",
        lambda: widgets.coast_explorer(_grid(), flag_indeterminacy=-1),
        ValueError,
        ["flag_indeterminacy = -1.0", "[0, 1]"],
    ),
    (
        "coast-old-field",
        lambda: widgets.coast_explorer(_grid(), border_scale=50.0),
        TypeError,
        ["border_scale"],
    ),
    # interact_with_picture
    (
        "picture-function-int",
        lambda: widgets.interact_with_picture(1),
        TypeError,
        ["function = 1", "callable"],
    ),
]


@pytest.mark.parametrize(
    "build, error, needles", [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_builder_refuses_bad_arguments_before_building_anything(build, error, needles):
    _refused(build, error, needles)


def test_every_builder_is_covered():
    prefixes = {c[0].split("-")[0] for c in CASES}
    assert prefixes == {
        "triple",
        "basis",
        "surface",
        "nurbs",
        "fit",
        "decision",
        "curve",
        "coast",
        "picture",
    }
    assert len(widgets.__all__) and all(hasattr(widgets, n) for n in widgets.__all__)


def test_callers_arguments_are_not_changed():
    interior = [0.2, 0.3]
    widgets.basis_explorer(3, 5, "custom", interior)
    assert interior == [0.2, 0.3]
    points = [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]
    box = widgets.curve_editor(polygon=points, order=3)
    assert box.move("point", 1, x=1.0, y=5.0)
    assert points == [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]
    data = [a.copy() for a in _DATA]
    box = widgets.fit_explorer(*_DATA, n_u=4)
    box.controls["n_u"].value = 5
    assert all(np.array_equal(a, b) for a, b in zip(data, _DATA))


def test_a_good_start_inside_the_checked_ranges_is_kept_exactly():
    # the start values that used to be clipped by their sliders are kept when they are inside the range
    box = widgets.nurbs_explorer(weight=50.0, weight_range=(0.05, 50.0))
    assert box.state.weight == 50.0 and box.controls["weight"].value == pytest.approx(
        50.0
    )
    box = widgets.basis_explorer(3, 8)
    assert box.state.n_ctrl == 8
    box = _fit(smoothing=0.0)  # no log slider position is 0: the box is ticked
    assert box.controls["zero"].value is True and box.state.smoothing == 0.0


# -- the widgets' own checks (nblib.widgets._controller), every category -------------------------
NOT_PAIRS = [
    (1, TypeError, "point = 1 (int); expected a pair of two values"),
    ("13", TypeError, "point = '13' (str)"),
    (b"13", TypeError, "point = b'13' (bytes)"),
    (None, TypeError, "point = None (NoneType)"),
    ({1, 3}, TypeError, "point = {1, 3} (set)"),
    ((v for v in (1, 3)), TypeError, "(generator)"),
    ((), ValueError, "point = () has 0 entries; expected a pair"),
    ((1,), ValueError, "point = (1,) has 1 entry"),
    ([1, 2, 3], ValueError, "point = [1, 2, 3] has 3 entries"),
]


@pytest.mark.parametrize("value, exc, text", NOT_PAIRS, ids=case_id)
def test_pairs_refuse_what_is_not_two_values(value, exc, text):
    refused(lambda: _controller._pair(value, "point"), exc, text)


def test_points_are_pairs_of_integers():
    assert _controller._point((np.int64(1), 3)) == (1, 3)
    assert _controller._point([0, np.uint8(2)], "p") == (0, 2)
    for value, text in [
        ((1.5, 0), "point[0] = 1.5 (float)"),
        ((1.0, 0), "point[0] = 1.0 (float)"),
        ((0, True), "point[1] = True is a bool"),
        ((0, "1"), "point[1] = '1' (str)"),
        ((None, 0), "point[0] = None"),
    ]:
        refused(lambda value=value: _controller._point(value), TypeError, text)
    refused(lambda: _controller._point((1,)), ValueError, "point = (1,)")


def test_slider_ranges():
    assert _controller._number_range((0, 1), "r") == (0.0, 1.0)
    assert _controller._number_range([-1.0, 1e300], "r") == (-1.0, 1e300)
    assert _controller._number_range((0.05, 50), "r", positive=True) == (0.05, 50.0)
    for value, positive, exc, text in [
        ((1.0, 0.5), False, ValueError, "r = (1.0, 0.5); expected r[0] < r[1]"),
        ((4.0, 4.0), False, ValueError, "r = (4.0, 4.0)"),
        ((0.0, NAN), False, ValueError, "r[1] = nan is not finite"),
        ((-INF, 1.0), False, ValueError, "r[0] = -inf is not finite"),
        ((True, 1.0), False, TypeError, "r[0] = True is not a real number"),
        (("0", 1.0), False, TypeError, "r[0] = '0'"),
        ((0.0, 1.0), True, ValueError, "r[0] = 0.0; expected a finite number > 0"),
        ((-1.0, 1.0), True, ValueError, "r[0] = -1.0"),
        ((1.0, INF), True, ValueError, "r[1] = inf is not finite"),
        (50, True, TypeError, "r = 50 (int)"),
    ]:
        refused(
            lambda value=value, positive=positive: _controller._number_range(
                value, "r", positive=positive
            ),
            exc,
            text,
        )


def test_integer_slider_ranges():
    assert _controller._integer_range((4, 40), "n_range") == (4, 40)
    assert _controller._integer_range((3, 3), "n_range") == (3, 3)
    for value, exc, text in [
        ((10, 4), ValueError, "n_range = (10, 4); expected n_range[0] <= n_range[1]"),
        ((0, 4), ValueError, "n_range[0] = 0; expected n_range[0] >= 1"),
        ((4, 40.5), TypeError, "n_range[1] = 40.5 (float)"),
        ((4.0, 40), TypeError, "n_range[0] = 4.0 (float)"),
        ((True, 40), TypeError, "n_range[0] = True is a bool"),
        ((4,), ValueError, "n_range = (4,) has 1 entry"),
    ]:
        refused(
            lambda value=value: _controller._integer_range(value, "n_range"), exc, text
        )
    assert _controller._integer_range((0, 2), "r", minimum=0) == (0, 2)


def test_flags_labels_counts_instances_and_slider_bounds():
    assert _controller._flag(np.True_, "memberships") is True
    for value in ("no", "", 0, 1, 0.0, None, np.array([True])):
        refused(
            lambda value=value: _controller._flag(value, "memberships"),
            TypeError,
            "memberships = ",
            "expected True or False",
        )
    assert _controller._label("u", "param") == "u"
    refused(
        lambda: _controller._label(1, "name"),
        TypeError,
        "name = 1 (int); expected a string",
    )
    refused(lambda: _controller._label(b"u", "name"), TypeError, "(bytes)")
    for value in ("", " ", "\t\n"):
        refused(
            lambda value=value: _controller._label(value, "param"),
            ValueError,
            "is empty; expected a label",
        )
    assert _controller._count(2, "n") == 2 and _controller._count(2000, "n") == 2000
    refused(lambda: _controller._count(1, "n"), ValueError, "n = 1; expected n >= 2")
    refused(
        lambda: _controller._count(2001, "n"),
        ValueError,
        "n = 2001; expected n <= 2000",
    )
    refused(lambda: _controller._count(33.0, "n"), TypeError, "n = 33.0 (float)")
    refused(lambda: _controller._count(False, "n"), TypeError, "n = False is a bool")
    grid = _grid()
    assert _controller._instance(grid, "grid", type(grid), "an ElevationGrid") is grid
    for value in ("grid.npz", np.zeros(2), None):
        refused(
            lambda value=value: _controller._instance(
                value, "grid", type(grid), "an ElevationGrid"
            ),
            TypeError,
            "grid = ",
            "expected an ElevationGrid",
        )
    assert _controller._inside(50.0, (0.05, 50.0), "weight", "weight_range") == 50.0
    for value in (100.0, 0.01, NAN):
        refused(
            lambda value=value: _controller._inside(
                value, (0.05, 50.0), "weight", "weight_range"
            ),
            ValueError,
            f"weight = {value!r} is outside weight_range = (0.05, 50.0)",
        )


def test_an_array_where_an_object_is_expected_is_named_on_one_line():
    refused(
        lambda: widgets.coast_explorer(np.zeros((2, 2))),
        TypeError,
        "grid = ",
        "ElevationGrid",
    )


# -- live controls: a bad value shown, the control set back, the state kept ---------------------------
def _live_refusal(box, name, bad, needles):
    good_state, good_value = box.state, box.controls[name].value
    box.controls[name].value = bad  # what the browser (or a notebook) does
    text = _message(box)
    assert text.startswith("Refused:"), text
    assert (
        style.ERROR_COLOR in box.message.value
    )  # one error colour, the style's, everywhere
    for needle in needles:
        assert needle in text, f"{needle!r} not in {text!r}"
    now = box.controls[name].value
    assert now == good_value or (
        isinstance(now, float) and math.isclose(now, good_value)
    )
    assert box.state is good_state


LIVE = [
    (
        "triple-truth-nan",
        lambda: widgets.triple_checker(0.5, 0.3, 0.2),
        "truth",
        NAN,
        ["truth = nan"],
    ),
    (
        "basis-knot-nan",
        lambda: widgets.basis_explorer(3, 5, "custom"),
        "knot_3",
        NAN,
        ["interior[0] = nan"],
    ),
    (
        "basis-knot-cross",
        lambda: widgets.basis_explorer(3, 5, "custom"),
        "knot_3",
        0.9,
        [
            # the custom default of (5, 3) is showcase_interior: (0.5, 0.5)
            "interior[1] = 0.5",
            "smaller than its left neighbour interior[0] = 0.9",
        ],
    ),
    (
        "basis-order-big",
        lambda: widgets.basis_explorer(3, 5),
        "order",
        6,
        ["order = 6"],
    ),
    (
        "surface-truth-word",
        lambda: widgets.surface_explorer(point=(1, 3)),
        "truth",
        "abc",
        ["truth[1, 3] = 'abc' is not a number"],
    ),
    (
        "surface-falsity-inf",
        lambda: widgets.surface_explorer(point=(1, 3)),
        "falsity",
        "inf",
        ["falsity[1, 3] = inf"],
    ),
    (
        "surface-indet-bool",
        lambda: widgets.surface_explorer(point=(1, 3)),
        "indeterminacy",
        "True",
        ["indeterminacy[1, 3] = 'True'"],
    ),
    (
        "nurbs-weight-nan",
        lambda: widgets.nurbs_explorer(),
        "weight",
        NAN,
        ["weight = nan"],
    ),
    ("fit-nu-data", lambda: _fit(), "n_u", 40, ["200 samples", "n_u * n_w = 40 * 24"]),
    ("fit-smoothing-nan", lambda: _fit(), "smoothing", NAN, ["smoothing = nan"]),
    (
        "decision-indet-nan",
        lambda: widgets.decision_explorer(point=(0, 1)),
        "indeterminacy",
        NAN,
        ["indeterminacy[0, 1] = nan"],
    ),
    (
        "coast-depth-neg",
        lambda: widgets.coast_explorer(_grid()),
        "depth_scale",
        -5.0,
        ["depth_scale = -5.0"],
    ),
    (
        "coast-height-inf",
        lambda: widgets.coast_explorer(_grid()),
        "height_scale",
        -INF,
        ["height_scale = -inf"],
    ),
    (
        "coast-reach-big",
        lambda: widgets.coast_explorer(_grid()),
        "reach",
        1.5,
        ["reach = 1.5"],
    ),
    (
        "coast-flag-big",
        lambda: widgets.coast_explorer(_grid()),
        "flag_indeterminacy",
        2.0,
        ["flag_indeterminacy = 2.0"],
    ),
]


@pytest.mark.parametrize(
    "make, name, bad, needles", [c[1:] for c in LIVE], ids=[c[0] for c in LIVE]
)
def test_a_bad_value_in_a_live_control_is_shown_set_back_and_the_state_kept(
    make, name, bad, needles
):
    _live_refusal(make(), name, bad, needles)


def test_the_controls_work_again_after_a_refusal():
    box = widgets.coast_explorer(_grid(), depth_scale=200.0)
    box.controls["reach"].value = 1.5
    box.controls["depth_scale"].value = 1200.0  # 300 m deep: evidence 300 / 1200 = 1/4
    assert _message(box) == "" and float(box.state.truth[0, 0]) == 0.25
    assert box.controls["reach"].value == 0.5


@pytest.mark.parametrize(
    "kind, i, kw, needles",
    [
        ("truth", 1, {"y": NAN}, ["truth[1] = nan"]),
        ("point", True, {"x": 1.0}, ["i = True", "bool"]),
        ("point", 5, {"x": 1.0}, ["i = 5", "0 <= i < 5"]),
        ("point", 2, {"x": INF}, ["x[2] = inf"]),
        ("weight", 2, {"y": 0.5}, ["kind = 'weight'", "'point'"]),
        (None, 2, {"y": 0.5}, ["kind = None"]),
    ],
)
def test_a_bad_drag_of_the_curve_editor_is_refused_and_changes_nothing(
    kind, i, kw, needles
):
    box = widgets.curve_editor()
    good = box.state
    assert box.move(kind, i, **kw) is False
    text = _message(box)
    for needle in needles:
        assert needle in text, f"{needle!r} not in {text!r}"
    assert box.state is good


def test_a_refused_drag_puts_the_handle_back():
    box = widgets.curve_editor()
    assert box.move("indeterminacy", 2, y=True) is False
    shape = box.view.figure.layout.shapes[box.view.handle_index("indeterminacy", 2)]
    assert shape.yanchor == 0.4  # the example's I of P_2
