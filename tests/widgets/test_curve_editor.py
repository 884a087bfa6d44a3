"""The 05 curve editor's handles, axes and updates (kernel side, no browser).

Expected values are derived by hand: the knot vectors written out from their
definitions with exact fractions, the Greville abscissae averaged from them,
pixel margins from the figure's own layout (height, margins, axis domains).
Nothing is compared with numbers the editor printed.  The speed of a drag is
a benchmark, not a test; here only *what* a drag sends is checked.
"""

from __future__ import annotations

from fractions import Fraction

import pytest

pytest.importorskip("ipywidgets")
pytest.importorskip("plotly")
import matplotlib

matplotlib.use("Agg")

from nblib.curve import ControlPolygon  # noqa: E402
from nblib.neutrosophic import MEMBERSHIP_NAMES  # noqa: E402
from nblib.widgets import curve_editor  # noqa: E402

N_CTRL = 5  # the editor's example polygon
HANDLE_HALF_PX = 7  # a handle: 6 px from its anchor to its edge (circle, square, triangle) + 1 px rim


def knots_by_hand(kind, n_ctrl, order):
    """The knot vector on [0, 1] from its definition, in exact fractions (not from nblib)."""
    spans = n_ctrl - order + 1  # non-empty spans of the parameter range
    if kind == "clamped":
        inner = [Fraction(j, spans) for j in range(1, spans)]
        return [Fraction(0)] * order + inner + [Fraction(1)] * order
    # uniform: n_ctrl + order equally spaced knots with t_{order-1} = 0 and t_{n_ctrl} = 1
    return [Fraction(j - (order - 1), spans) for j in range(n_ctrl + order)]


def greville_by_hand(knots, order):
    """t*_i = (t_{i+1} + ... + t_{i+degree}) / degree, i = 0 .. n_ctrl - 1 (order >= 2)."""
    degree, n_ctrl = order - 1, len(knots) - order
    return [sum(knots[i + 1 : i + order]) / degree for i in range(n_ctrl)]


def test_knots_by_hand_match_the_textbook_cases():
    # the helper itself, against vectors written out: Rogers' integer vectors scaled to [0, 1]
    third = Fraction(1, 3)
    assert knots_by_hand("clamped", 5, 3) == [0, 0, 0, third, 2 * third, 1, 1, 1]
    assert knots_by_hand("uniform", 5, 3) == [
        -2 * third,
        -third,
        0,
        third,
        2 * third,
        1,
        4 * third,
        5 * third,
    ]
    # uniform, order 3: the first and last abscissae lie a half span outside [0, 1]
    assert greville_by_hand(knots_by_hand("uniform", 5, 3), 3) == [
        Fraction(-1, 6),
        Fraction(1, 6),
        Fraction(1, 2),
        Fraction(5, 6),
        Fraction(7, 6),
    ]


def _handle_x(box, f, i):
    return box.view.figure.layout.shapes[box.view.handle_index(f, i)].xanchor


@pytest.mark.parametrize("kind", ["clamped", "uniform"])
@pytest.mark.parametrize("order", [2, 3, 4, 5])
def test_membership_handles_sit_at_the_greville_abscissae(kind, order):
    box = curve_editor(order=order, knots=kind)
    want = greville_by_hand(knots_by_hand(kind, N_CTRL, order), order)
    for f in MEMBERSHIP_NAMES:
        for i in range(N_CTRL):
            assert abs(_handle_x(box, f, i) - float(want[i])) < 1e-12, (f, i)


def test_handles_follow_a_change_of_knots_and_order():
    box = curve_editor(order=3, knots="clamped")
    box.controls["knots"].value = "uniform"
    box.controls["order"].value = 4
    assert box.message.value == ""
    want = greville_by_hand(knots_by_hand("uniform", N_CTRL, 4), 4)
    # by hand: spans of 1/2, t*_0 = (t_1 + t_2 + t_3) / 3 = (-1 - 1/2 + 0) / 3
    assert [float(w) for w in want] == [-0.5, 0.0, 0.5, 1.0, 1.5]
    for f in MEMBERSHIP_NAMES:
        assert [_handle_x(box, f, i) for i in range(N_CTRL)] == pytest.approx(
            [float(w) for w in want], abs=1e-12
        )


def _panel_px(layout, axis, size):
    """Pixels of a subplot along one axis: the plot area times the axis domain."""
    return size * (axis.domain[1] - axis.domain[0])


def _margins_px(lo, hi, first, last, px):
    """Pixels between the axis ends (lo, hi) and the outermost values (first, last)."""
    per_unit = px / (hi - lo)
    return (first - lo) * per_unit, (hi - last) * per_unit


@pytest.mark.parametrize("kind", ["clamped", "uniform"])
@pytest.mark.parametrize("order", [1, 2, 3, 5])
def test_every_handle_is_drawn_whole_inside_the_membership_axes(kind, order):
    box = curve_editor(order=order, knots=kind)
    layout = box.view.figure.layout
    x_lo, x_hi = layout.xaxis2.range
    anchors = [
        box.view.figure.layout.shapes[box.view.handle_index(f, i)].xanchor
        for f in MEMBERSHIP_NAMES
        for i in range(N_CTRL)
    ]
    # a notebook cell about 900 px wide; the plot area is what the margins leave
    width = 900 - layout.margin.l - layout.margin.r
    left, right = _margins_px(
        x_lo, x_hi, min(anchors), max(anchors), _panel_px(layout, layout.xaxis2, width)
    )
    assert left >= HANDLE_HALF_PX and right >= HANDLE_HALF_PX, (left, right)
    # the basis panel below shows the same parameters, column for column
    assert tuple(layout.xaxis3.range) == (x_lo, x_hi)
    # and the curve's own parameter range is inside too
    t = box.state.t
    assert x_lo < t[0] and t[-1] < x_hi


@pytest.mark.parametrize("height", [200, 300, 560, 900])
def test_handles_at_values_0_and_1_are_drawn_whole(height):
    poly = ControlPolygon(
        [0, 1, 2, 3],
        [0, 1, 1, 0],
        truth=[0.0, 1.0, 0.5, 1.0],
        indeterminacy=[1.0, 0.0, 0.0, 0.2],
        falsity=[0.0, 0.0, 1.0, 1.0],
    )
    box = curve_editor(poly, order=3, height=height)
    layout = box.view.figure.layout
    y_lo, y_hi = layout.yaxis2.range
    plot_h = height - layout.margin.t - layout.margin.b
    below, above = _margins_px(
        y_lo, y_hi, 0.0, 1.0, _panel_px(layout, layout.yaxis2, plot_h)
    )
    assert below >= HANDLE_HALF_PX and above >= HANDLE_HALF_PX, (below, above)
    values = [
        layout.shapes[box.view.handle_index(f, i)].yanchor
        for f in MEMBERSHIP_NAMES
        for i in range(4)
    ]
    assert min(values) == 0.0 and max(values) == 1.0


def test_uniform_end_handles_lie_outside_the_parameter_range_but_inside_the_view():
    box = curve_editor(order=3, knots="uniform")
    t0, t1 = box.state.t[0], box.state.t[-1]
    assert (t0, t1) == (0.0, 1.0)
    x_lo, x_hi = box.view.figure.layout.xaxis2.range
    first, last = _handle_x(box, "truth", 0), _handle_x(box, "truth", N_CTRL - 1)
    assert first == pytest.approx(-1 / 6) and last == pytest.approx(7 / 6)
    assert x_lo < first < t0 and t1 < last < x_hi


# -- what a drag sends to the browser ---------------------------------------------------------
def _updates(box):
    sent = []
    box.view.figure.observe(
        lambda change: change["new"] and sent.append(change["new"]),
        names="_py2js_update",
    )
    return sent


def _drag(box, kind, i, x, y):
    """What plotly sends when the mouse button is released over a moved handle."""
    k = box.view.handle_index(kind, i)
    box.view.figure._js2py_relayout = {
        "relayout_data": {f"shapes[{k}].xanchor": x, f"shapes[{k}].yanchor": y},
        "source_view_id": "test",
    }


def _trace_index(box, name):
    return [t.name for t in box.view.figure.data].index(name)


def test_a_dragged_point_sends_only_polygon_curve_and_its_basis_function():
    box = curve_editor()
    sent = _updates(box)
    _drag(box, "point", 2, 2.7, 3.1)
    assert (float(box.state.polygon.x[2]), float(box.state.polygon.y[2])) == (2.7, 3.1)
    (update,) = sent
    names = {box.view.figure.data[k].name for k in update["style_traces"]}
    assert names == {"control polygon", "curve", "N of the moved point"}
    # the handle is where the mouse left it: no shapes; the basis and the memberships did
    # not change: their traces were not sent
    assert update["layout_data"] == {}


def test_a_dragged_membership_handle_snaps_to_its_greville_abscissa():
    box = curve_editor(order=3)
    sent = _updates(box)
    _drag(box, "truth", 1, 0.31, 0.61234567)  # moved sideways too
    (update,) = sent
    k = box.view.handle_index("truth", 1)
    assert update["layout_data"] == {
        f"shapes.{k}.xanchor": pytest.approx(1 / 6, abs=1e-15),  # (t_2 + t_3) / 2
        f"shapes.{k}.yanchor": 0.6123,  # the value kept, to 4 decimals
    }
    names = {box.view.figure.data[k].name for k in update["style_traces"]}
    assert names == {"membership control values", "truth T", "N of the moved point"}


def test_a_refused_drag_puts_the_handle_back():
    box = curve_editor(order=3)
    good = box.state
    sent = _updates(box)
    _drag(box, "falsity", 3, 0.9, 1.25)
    assert box.state is good and "falsity[3] = 1.25 is outside [0, 1]" in (
        box.message.value
    )
    k = box.view.handle_index("falsity", 3)
    (update,) = sent
    assert update["style_traces"] == [] or not update["style_data"]
    assert update["layout_data"] == {
        f"shapes.{k}.xanchor": pytest.approx(5 / 6, abs=1e-15),  # (t_4 + t_5) / 2
        f"shapes.{k}.yanchor": 0.6,  # the example's F of P_3
    }


def test_the_membership_control_polygons_stand_on_the_greville_abscissae():
    box = curve_editor(order=3, knots="uniform")
    trace = box.view.figure.data[_trace_index(box, "membership control values")]
    g = [float(w) for w in greville_by_hand(knots_by_hand("uniform", N_CTRL, 3), 3)]
    poly = box.state.polygon
    x, y = list(trace.x), list(trace.y)
    # three polygons, one per membership, separated by a gap (NaN): truth, indeterminacy, falsity
    for k, f in enumerate(MEMBERSHIP_NAMES):
        part = slice(k * (N_CTRL + 1), k * (N_CTRL + 1) + N_CTRL)
        assert x[part] == pytest.approx(g, abs=1e-12)
        assert y[part] == [float(v) for v in poly.field(f)]
    assert all(v != v for v in (x[N_CTRL], x[2 * N_CTRL + 1]))  # the gaps
