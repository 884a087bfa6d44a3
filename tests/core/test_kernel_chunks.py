"""The chunked paths of the kernels agree with scipy on inputs long enough to take them.

``nblib._kernels.span_values`` takes more than ``2 * _SPAN_CHUNK`` parameters
chunk by chunk into reused buffers, and ``nblib._spline.evaluate`` sums over
the basis functions ``_EVAL_CHUNK`` parameters at a time.  References:
``scipy.interpolate.BSpline.design_matrix`` (the non-zero basis values of each
row) and ``scipy.interpolate.BSpline`` (curve values); the chunk boundaries
are placed on both sides of the thresholds, read from the modules.
"""

import numpy as np
import pytest

from nblib import ControlPolygon, NBSplineCurve, _kernels, _spline
from nblib.neutrosophic import FIELDS

interpolate = pytest.importorskip("scipy.interpolate")


def random_knots(rng, n_ctrl, order, repeated=False):
    inner = rng.uniform(0, 1, n_ctrl - order)
    if repeated and inner.size >= 4:
        inner[1] = inner[0]  # a double interior knot
        inner[3] = inner[2]
    return np.sort(np.concatenate([np.zeros(order), inner, np.ones(order)]))


def lengths():
    big = 2 * _kernels._SPAN_CHUNK
    return [big, big + 1, 3 * _kernels._SPAN_CHUNK + 17]


@pytest.mark.parametrize("n", lengths())
@pytest.mark.parametrize("order,n_ctrl", [(1, 7), (2, 30), (4, 500), (6, 40)])
def test_span_values_match_scipy_design_matrix(n, order, n_ctrl):
    rng = np.random.default_rng(n + order)
    knots = random_knots(rng, n_ctrl, order, repeated=order > 2)
    t = rng.uniform(0, 1, n)
    t[:3] = (0.0, 1.0, knots[order + 1])  # both ends and an interior knot
    spans = _kernels.find_spans_fast(t, knots, order)
    values = _kernels.span_values(t, knots, spans, order)
    dense = interpolate.BSpline.design_matrix(t, knots, order - 1).toarray()
    band = np.take_along_axis(
        dense, (spans - order + 1)[:, None] + np.arange(order), axis=1
    )
    np.testing.assert_allclose(values, band, rtol=0, atol=1e-14)
    np.testing.assert_allclose(values.sum(axis=1), 1.0, rtol=0, atol=1e-14)


def test_chunked_span_values_equal_the_unchunked_loop_bitwise(monkeypatch):
    # the docstring's promise: the same operations in the same order, the same bits
    rng = np.random.default_rng(1)
    knots = random_knots(rng, 300, 4)
    t = np.sort(rng.uniform(0, 1, lengths()[-1]))
    spans = _kernels.find_spans_fast(t, knots, 4)
    chunked = _kernels.span_values(t, knots, spans, 4)
    monkeypatch.setattr(_kernels, "_SPAN_CHUNK", 10 * t.size)  # one call of the loop
    assert np.array_equal(chunked, _kernels.span_values(t, knots, spans, 4))


@pytest.mark.parametrize(
    "n", [0, 1, _spline._EVAL_CHUNK, _spline._EVAL_CHUNK + 1, 20_000]
)
def test_curve_evaluate_matches_scipy_bspline(n):
    rng = np.random.default_rng(n)
    n_ctrl, order = 400, 4
    polygon = ControlPolygon(
        x=np.cumsum(rng.uniform(0.5, 1.5, n_ctrl)),
        y=rng.normal(0, 1, n_ctrl),
        truth=rng.uniform(0, 1, n_ctrl),
        indeterminacy=rng.uniform(0, 1, n_ctrl),
        falsity=rng.uniform(0, 1, n_ctrl),
    )
    knots = random_knots(rng, n_ctrl, order, repeated=True)
    curve = NBSplineCurve(polygon, order, knots)
    t = rng.permutation(np.linspace(0, 1, n))  # unsorted, ends included
    got = curve.evaluate(t)
    ref = interpolate.BSpline(knots, polygon.as_array(), order - 1)(t)
    for a, f in enumerate(FIELDS):
        assert got[f].shape == (n,)
        scale = max(1.0, float(np.abs(polygon.as_array()[:, a]).max()))
        np.testing.assert_allclose(got[f], ref[:, a], rtol=0, atol=1e-13 * scale)


def _curve(rng, n_ctrl, order):
    polygon = ControlPolygon(
        x=np.cumsum(rng.uniform(0.5, 1.5, n_ctrl)),
        y=rng.normal(0, 1, n_ctrl),
        truth=rng.uniform(0, 1, n_ctrl),
        indeterminacy=rng.uniform(0, 1, n_ctrl),
        falsity=rng.uniform(0, 1, n_ctrl),
    )
    return NBSplineCurve(polygon, order, random_knots(rng, n_ctrl, order))


def _assert_same_curve(new, old, t):
    ref = interpolate.BSpline(old.knots, old.polygon.as_array(), old.order - 1)(t)
    got = new.evaluate(t)
    for a, f in enumerate(FIELDS):
        scale = max(1.0, float(np.abs(old.polygon.as_array()[:, a]).max()))
        np.testing.assert_allclose(got[f], ref[:, a], rtol=0, atol=1e-11 * scale)


def test_refine_with_several_blocks_of_new_control_points_keeps_the_curve():
    rng = np.random.default_rng(5)
    curve = _curve(rng, 60, 4)
    new_knots = np.sort(rng.uniform(0, 1, 3 * _spline._BLOSSOM_BLOCK + 5))
    finer = curve.refine(new_knots)
    assert len(finer.polygon) == 60 + new_knots.size
    _assert_same_curve(finer, curve, np.linspace(0, 1, 301))


def test_elevate_with_several_blocks_of_new_control_points_keeps_the_curve():
    rng = np.random.default_rng(6)
    curve = _curve(rng, _spline._BLOSSOM_BLOCK + 100, 3)
    higher = curve.elevate_degree()
    assert higher.order == 4 and len(higher.polygon) > _spline._BLOSSOM_BLOCK
    _assert_same_curve(higher, curve, np.linspace(0, 1, 301))
