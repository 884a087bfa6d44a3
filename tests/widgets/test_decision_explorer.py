"""Notebook 15's decision explorer: the key's own surface, the best region outlined, the status line.

Expected values are computed without nblib's evaluation: scipy's B-splines of the paper's
example net (orders 4 and 3, clamped knots), region means from scipy's exact integrals of
the basis functions, and the score/accuracy formulas written out by hand.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from nblib import NBSplineSurface, paper_example
from nblib.explore import decision_state
from nblib.widgets import decision_explorer
from nblib.widgets.decision import region_outline

U_KNOTS = np.array([0, 0, 0, 0, 1, 1, 1, 1.0])  # order 4, no interior knot
W_KNOTS = np.array([0, 0, 0, 0.5, 1, 1, 1.0])  # order 3, one interior knot


def basis(t, knots, degree):
    t = np.asarray(t, float)
    out = np.empty((t.size, 4))
    for i in range(4):
        b = BSpline(knots, np.eye(4)[i], degree)
        out[:, i] = b(np.minimum(t, 1 - 1e-15))  # scipy extrapolates at 1: stay inside
        out[t == 1, i] = float(
            i == 3
        )  # clamped: only the last function at the right end
    return out


def surface_values(ctrl, u, w):
    return basis(u, U_KNOTS, 3) @ np.asarray(ctrl, float) @ basis(w, W_KNOTS, 2).T


def region_means(ctrl, n_regions=4):
    """Mean of the surface over each of n x n equal regions: exact integrals of scipy's basis."""
    edges = np.linspace(0, 1, n_regions + 1)

    def means(knots, degree):
        return np.array(
            [
                [
                    BSpline(knots, np.eye(4)[i], degree).integrate(a, b) / (b - a)
                    for i in range(4)
                ]
                for a, b in zip(edges[:-1], edges[1:])
            ]
        )

    return means(U_KNOTS, 3) @ np.asarray(ctrl, float) @ means(W_KNOTS, 2).T


def visible(box, label):
    k = [layer.label for layer in box.view.layers].index(label)
    return box.view.figure.data[k]


def status(box):
    """The text of the box's status line (class ``nblib-status``)."""
    found = []

    def walk(w):
        if "nblib-status" in getattr(w, "_dom_classes", ()):
            found.append(w.value)
        for child in getattr(w, "children", ()):
            walk(child)

    walk(box)
    (text,) = found
    return text


NET = paper_example()


def test_accuracy_mode_draws_the_accuracy_surface_not_the_score():
    box = decision_explorer(key="accuracy", n=11)
    g = np.linspace(0, 1, 11)
    expected = surface_values(NET.truth - NET.falsity, g, g)  # a = T - F
    acc = visible(box, "accuracy")
    assert acc.visible is True and visible(box, "score").visible is False
    assert np.allclose(np.asarray(acc.z), expected, atol=1e-12)
    assert acc.colorbar.title.text == "accuracy"
    assert box.view.figure.layout.scene.zaxis.title.text == "accuracy T - F"
    assert "mean accuracy" in box.state.text and "mean score" not in box.state.text
    assert "I does not enter" in status(box)


def test_switching_the_key_switches_surface_points_and_text():
    box = decision_explorer(n=11)
    assert visible(box, "score").visible is True
    assert visible(box, "control accuracies").visible is False  # not even in the legend
    box.controls["key"].value = "accuracy"
    assert visible(box, "score").visible is False
    z = np.asarray(visible(box, "control accuracies").z)
    assert np.allclose(z, np.ravel(NET.truth - NET.falsity), atol=1e-15)
    box.controls["key"].value = "score"
    z = np.asarray(visible(box, "control scores").z)
    by_hand = (2 + NET.truth - NET.indeterminacy - NET.falsity) / 3
    assert np.allclose(z, np.ravel(by_hand), atol=1e-15)


def test_status_names_what_each_key_ranks_with_the_right_mean():
    # region (0, 1): u in [0, 1/4], w in [1/4, 1/2]; means from scipy's exact integrals
    t, i, f = (
        region_means(NET.field(m))[0, 1] for m in ("truth", "indeterminacy", "falsity")
    )
    score_text = decision_state(key="score").text
    acc_text = decision_state(key="accuracy").text
    assert f"best region (0, 1) (mean score {(2 + t - i - f) / 3:.3f})" in score_text
    assert f"best region (0, 1) (mean accuracy {t - f:.3f})" in acc_text
    assert "T - F" in acc_text and "I does not enter" in acc_text


def best_by_scipy(ctrl_t, ctrl_i, ctrl_f, key):
    t, i, f = (region_means(c) for c in (ctrl_t, ctrl_i, ctrl_f))
    value = (2 + t - i - f) / 3 if key == "score" else t - f
    return tuple(int(v) for v in np.unravel_index(np.argmax(value), value.shape))


@pytest.mark.parametrize("key", ["score", "accuracy"])
def test_the_best_region_is_outlined_in_both_modes(key):
    box = decision_explorer(point=(0, 1), key=key, n=11)
    box.controls["indeterminacy"].value = 0.9
    ind = NET.indeterminacy.copy()
    ind[0, 1] = 0.9
    a, b = best_by_scipy(NET.truth, ind, NET.falsity, key)
    assert box.state.ranking.best.index == (a, b)
    outline = visible(box, "best region")
    assert outline.visible is not False
    x, y = np.asarray(outline.x), np.asarray(outline.y)
    # the outline runs along the region's boundary: its corners are the surface's (x, y) there
    corners_u, corners_w = [a / 4, (a + 1) / 4], [b / 4, (b + 1) / 4]
    for u in corners_u:
        for w in corners_w:
            cx = surface_values(NET.x, [u], [w])[0, 0]
            cy = surface_values(NET.y, [u], [w])[0, 0]
            assert np.min(np.hypot(x - cx, y - cy)) < 1e-9
    assert f"best region {(a, b)}" in box.view.title


def test_score_mode_moves_the_best_region_and_accuracy_mode_cannot():
    # raising I of P_01 to 0.9: the score's best region changes; the accuracy ignores I
    by_score, by_accuracy = (
        decision_explorer(point=(0, 1), key=k, n=11) for k in ("score", "accuracy")
    )
    before = np.asarray(visible(by_accuracy, "accuracy").z).copy()
    best_before = by_accuracy.state.ranking.best.index
    for box in (by_score, by_accuracy):
        box.controls["indeterminacy"].value = 0.9
    ind = NET.indeterminacy.copy()
    ind[0, 1] = 0.9
    assert by_score.state.ranking.best.index == best_by_scipy(
        NET.truth, ind, NET.falsity, "score"
    )
    assert by_score.state.ranking.best.index != (0, 1)
    assert np.array_equal(np.asarray(visible(by_accuracy, "accuracy").z), before)
    assert by_accuracy.state.ranking.best.index == best_before == (0, 1)


def test_region_outline_is_closed_and_on_the_surface():
    s = NBSplineSurface(NET, 4, 3)
    x, y, z = region_outline(s, (0.25, 0.5), (0.5, 0.75), "accuracy", n=5)
    assert x.shape == (20,) and (x[0], y[0], z[0]) == (x[-1], y[-1], z[-1])
    # the first edge: u from 1/4 to 1/2 at w = 1/2, on the accuracy surface T - F
    u = np.linspace(0.25, 0.5, 5)
    assert np.allclose(z[:5], surface_values(NET.truth - NET.falsity, u, [0.5])[:, 0])


def test_an_edit_is_one_update_and_the_static_picture_draws():
    box = decision_explorer(n=11)
    fig = box.view.figure
    calls = []
    real = fig.plotly_update

    def spy(restyle_data=None, relayout_data=None, trace_indexes=None, **kw):
        calls.append(1)
        return real(restyle_data, relayout_data, trace_indexes, **kw)

    fig.plotly_update = spy
    box.controls["indeterminacy"].value = 0.5
    assert len(calls) == 1 and box.view.figure is fig
    box.controls["key"].value = "accuracy"
    assert box.view.static_png()[:4] == b"\x89PNG"


@pytest.mark.parametrize("value", [0.3, 0.35, 0.45, 0.5])
def test_the_outline_follows_the_score_ranking_as_i_rises(value):
    # notebook 15 says: (0, 1) up to I = 0.3, (0, 2) from 0.35, (1, 2) from 0.5; scipy decides here
    box = decision_explorer(point=(0, 1), n=11)
    box.controls["indeterminacy"].value = value
    ind = NET.indeterminacy.copy()
    ind[0, 1] = value
    expected = best_by_scipy(NET.truth, ind, NET.falsity, "score")
    assert box.state.ranking.best.index == expected
    assert expected == {0.3: (0, 1), 0.35: (0, 2), 0.45: (0, 2), 0.5: (1, 2)}[value]
