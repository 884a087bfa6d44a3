"""Notebook 03's basis explorer: the custom default, the live 2-D view, its colours and its updates.

Expected values come from hand derivation (knot multiplicities, the double knot's value 1) and
from scipy's ``BSpline.design_matrix`` (an independent evaluation of every drawn curve).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from nblib import style
from nblib.basis_setup import basis_state, default_interior, showcase_interior
from nblib.widgets import basis_explorer


def scipy_basis(t, knots, order):
    return BSpline.design_matrix(
        np.asarray(t, float), np.asarray(knots, float), order - 1
    ).toarray()


def drawn(box):
    """(name, x, y) of every visible basis trace of the explorer's view."""
    return [
        (tr.name, np.asarray(tr.x), np.asarray(tr.y))
        for tr in box.view.figure.data[:-1]
        if tr.visible is True
    ]


# -- the custom default ---------------------------------------------------------------------------
@pytest.mark.parametrize(
    "n_ctrl, order, expected",
    [
        (5, 3, (0.5, 0.5)),  # one double knot at 1/2
        (6, 3, (1 / 3, 1 / 3, 2 / 3)),  # thirds, the first doubled
        (7, 3, (0.25, 0.5, 0.5, 0.75)),  # quarters, the middle doubled
        (4, 3, (0.25,)),  # one knot: graded, (1/2)^2
        (4, 1, (1 / 16, 1 / 4, 9 / 16)),  # order 1 cannot repeat a knot: (a/4)^2
        (4, 4, ()),  # no interior knot: nothing to choose
    ],
)
def test_showcase_interior_by_hand(n_ctrl, order, expected):
    got = showcase_interior(n_ctrl, order)
    assert len(got) == len(expected)
    assert np.allclose(got, expected, atol=0.005)  # rounded to the slider step 0.01


def test_showcase_is_never_the_clamped_case_and_always_valid():
    for n_ctrl in range(1, 9):
        for order in range(1, n_ctrl + 1):
            inner = showcase_interior(n_ctrl, order)
            state = basis_state(order, n_ctrl, "custom", inner)  # valid: no refusal
            if n_ctrl > order:
                assert inner != default_interior(n_ctrl, order), (n_ctrl, order)
                assert state.knots != basis_state(order, n_ctrl).knots


def test_the_double_knot_default_shows_an_interpolating_function():
    # order 3, knots 0,0,0,1/2,1/2,1,1,1: at the double knot N_2 = 1 and the others vanish (C^0 corner)
    box = basis_explorer(3, 5, "custom")
    assert box.state.knots == (0, 0, 0, 0.5, 0.5, 1, 1, 1)
    row = scipy_basis([0.5], box.state.knots, 3)[0]
    assert np.allclose(row, [0, 0, 1, 0, 0], atol=1e-15)
    _, x, y = drawn(box)[2]
    assert y[np.flatnonzero(x == 0.5)[0]] == pytest.approx(1.0, abs=1e-15)


def test_switching_to_custom_shows_the_showcase_then_the_last_custom_knots():
    box = basis_explorer()  # order 3, 4 functions, clamped: interior knot 1/2
    box.controls["kind"].value = "custom"
    assert box.state.knots[3:4] == (0.25,)  # not 0.5: not the clamped case again
    box.controls["knot_3"].value = 0.4
    box.controls["kind"].value = "uniform"
    box.controls["kind"].value = "custom"
    assert box.state.knots == (0, 0, 0, 0.4, 1, 1, 1)
    box.controls["n_ctrl"].value = 5  # two interior knots now: the showcase again
    assert box.state.knots[3:5] == (0.5, 0.5) and box.message.value == ""


# -- the live view ------------------------------------------------------------------------------------
def test_every_drawn_curve_matches_scipy():
    for kind in ("clamped", "uniform", "custom"):
        box = basis_explorer(3, 6, kind)
        curves = drawn(box)
        assert len(curves) == 6
        for name, x, y in curves:
            i = int(name.split("<sub>")[1].split(",")[0])
            lo, hi = box.state.parameter_range
            inner = x < hi  # scipy's half-open last span: compare inside the range
            assert x[0] == lo and x[-1] == hi
            assert np.allclose(
                y[inner],
                scipy_basis(x[inner], box.state.knots, 3)[:, i],
                atol=1e-13,
            )


def test_knot_ticks_carry_their_multiplicity():
    box = basis_explorer(3, 5)  # clamped: 0 (x3), 1/3, 2/3, 1 (x3)
    ticks = box.view.figure.data[-1]
    assert np.allclose(ticks.x, [0, 1 / 3, 2 / 3, 1])
    assert list(ticks.text) == ["×3", "", "", "×3"]
    box.controls["kind"].value = "custom"  # 0 (x3), 1/2 (x2), 1 (x3)
    assert np.allclose(ticks.x, [0, 0.5, 1]) and list(ticks.text) == ["×3", "×2", "×3"]


def test_legend_outside_the_plot_and_the_collection_colours():
    box = basis_explorer(3, 8)
    layout = box.view.figure.layout
    assert layout.legend.x > 1 and layout.legend.xanchor == "left"  # right of the axes
    assert layout.xaxis.title.text == "t"  # the section's parameter
    lines = [tr.line for tr in box.view.figure.data[:-1]]
    for i, line in enumerate(lines):
        color, _ = style.SERIES[i % len(style.SERIES)]
        assert line.color.lower() == color.lower()
    for a, b in zip(lines, lines[1:]):  # neighbours differ in colour and in dash
        assert a.color != b.color and a.dash != b.dash
    assert len({line.dash for line in lines[:7]}) == 7
    # eight functions, seven colours: the eighth repeats the first colour, never its dash
    assert len({(line.color, line.dash) for line in lines}) == 8


def test_a_change_is_one_update_of_the_same_figure_and_a_refusal_none():
    box = basis_explorer(3, 4)
    fig, n_traces = box.view.figure, len(box.view.figure.data)
    calls = []
    real = fig.plotly_update

    def spy(restyle_data=None, relayout_data=None, trace_indexes=None, **kw):
        calls.append(restyle_data or {})
        return real(restyle_data, relayout_data, trace_indexes, **kw)

    fig.plotly_update = spy
    box.controls["n_ctrl"].value = 5
    assert len(calls) == 1 and box.view.figure is fig and len(fig.data) == n_traces
    assert [tr.visible for tr in fig.data[:8]] == [True] * 5 + [False] * 3
    calls.clear()
    box.controls["order"].value = 7  # more than n_ctrl: refused, nothing sent
    assert calls == [] and "larger than the number of control points" in (
        box.message.value
    )


def test_static_picture_is_a_png():
    box = basis_explorer(3, 5, "custom")
    assert box.view.static_png()[:4] == b"\x89PNG"
