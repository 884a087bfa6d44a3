"""Hypothesis property tests: the mathematical properties of B-spline bases and surfaces."""

import numpy as np
import pytest
from conftest import (
    FAST,
    FIELDS,
    MEMBERSHIPS,
    SURFACE,
    control_nets,
    knot_vectors,
    params_in_range,
    random_knots,
)
from hypothesis import assume, given
from hypothesis import strategies as st

from nblib import (
    ControlNet,
    NBSplineSurface,
    basis_matrix,
    clamped_knots,
    greville,
    parameter_range,
    support,
    tensor_product,
    uniform_knots,
    validate_knots,
)

seeds = st.integers(0, 2**32 - 1)


# -- the basis ----------------------------------------------------------------
@FAST
@given(knot_vectors(), seeds)
def test_partition_of_unity(case, seed):
    knots, order = case
    params = params_in_range(knots, order, n=20, rng=np.random.default_rng(seed))
    np.testing.assert_allclose(
        basis_matrix(params, knots, order).sum(axis=1), 1.0, rtol=0, atol=1e-13
    )


@FAST
@given(knot_vectors(), seeds)
def test_non_negative(case, seed):
    knots, order = case
    params = params_in_range(knots, order, n=20, rng=np.random.default_rng(seed))
    assert (basis_matrix(params, knots, order) >= 0).all()


@FAST
@given(knot_vectors(), seeds)
def test_local_support(case, seed):
    knots, order = case
    params = params_in_range(knots, order, n=30, rng=np.random.default_rng(seed))
    N = basis_matrix(params, knots, order)
    for i in range(N.shape[1]):
        lo, hi = support(knots, order, i)
        # zero outside [t_i, t_{i+order}] (clipped to the range) ...
        assert np.all(N[(params < lo) | (params > hi), i] == 0), i
        # ... and support() is exactly clipped [t_i, t_{i+order}]
        a, b = parameter_range(knots, order)
        assert (lo, hi) == (max(knots[i], a), min(knots[i + order], b))
        # inside the open support the function is positive
        inner = (params > knots[i]) & (params < knots[i + order])
        assert np.all(N[inner, i] > 0), i


@FAST
@given(knot_vectors(), seeds)
def test_at_most_order_functions_are_nonzero(case, seed):
    knots, order = case
    params = params_in_range(knots, order, n=20, rng=np.random.default_rng(seed))
    assert ((basis_matrix(params, knots, order) != 0).sum(axis=1) <= order).all()


@FAST
@given(knot_vectors(min_order=2), seeds)
def test_derivative_rows_sum_to_zero(case, seed):
    # d/dt sum_i N_i = d/dt 1 = 0
    knots, order = case
    params = params_in_range(knots, order, n=15, rng=np.random.default_rng(seed))
    for d in range(1, order):
        D = basis_matrix(params, knots, order, derivative=d)
        scale = max(1.0, float(np.abs(D).max()))
        np.testing.assert_allclose(D.sum(axis=1), 0.0, rtol=0, atol=1e-11 * scale)


@FAST
@given(knot_vectors(min_order=2, clamped=True), seeds)
def test_linear_precision_at_greville_abscissae(case, seed):
    # sum_i greville_i N_i(t) = t
    knots, order = case
    params = params_in_range(knots, order, n=15, rng=np.random.default_rng(seed))
    np.testing.assert_allclose(
        basis_matrix(params, knots, order) @ greville(knots, order),
        params,
        rtol=0,
        atol=1e-12,
    )


@FAST
@given(st.integers(1, 6), st.integers(0, 5), st.floats(-100, 100), st.floats(0.01, 100))
def test_clamped_and_uniform_knots_validate(order, extra, start, width):
    n_ctrl = order + extra
    end = start + width
    assume(start < end)
    for knots in (
        clamped_knots(n_ctrl, order, (start, end)),
        uniform_knots(n_ctrl, order, (start, end)),
    ):
        assert knots.size == n_ctrl + order
        assert np.all(np.diff(knots) >= 0)
        assert parameter_range(knots, order) == (start, end)
        np.testing.assert_array_equal(validate_knots(knots, n_ctrl, order), knots)


@FAST
@given(knot_vectors(), st.data())
def test_knot_validation_rejects_a_decreasing_pair(case, data):
    knots, order = case
    n_ctrl = knots.size - order
    i = data.draw(st.integers(1, knots.size - 1))
    bad = knots.copy()
    bad[i] = bad[i - 1] - data.draw(st.floats(0.01, 10))
    with pytest.raises(ValueError, match=rf"knots\[{i}\] = .* < knots\[{i - 1}\]"):
        validate_knots(bad, n_ctrl, order)
    with pytest.raises(
        ValueError,
        match=rf"expected n_ctrl \+ order = {n_ctrl} \+ {order} = {knots.size} knots, got",
    ):
        validate_knots(knots[:-1], n_ctrl, order)
    np.testing.assert_array_equal(validate_knots(list(knots), n_ctrl, order), knots)


# -- the surface -----------------------------------------------------------
@st.composite
def surfaces(draw, clamped=None, coords=None):
    """A surface on a random net, with random orders and (possibly unclamped) knots."""
    n_u, n_w = draw(st.integers(1, 6)), draw(st.integers(1, 6))
    net = draw(
        control_nets(n_u, n_w)
        if coords is None
        else control_nets(n_u, n_w, coords=coords)
    )
    order_u, order_w = draw(st.integers(1, n_u)), draw(st.integers(1, n_w))
    rng = np.random.default_rng(draw(seeds))
    knots_u = random_knots(rng, n_u, order_u, clamped=clamped)
    knots_w = random_knots(rng, n_w, order_w, clamped=clamped)
    return NBSplineSurface(net, order_u, order_w, knots_u=knots_u, knots_w=knots_w)


def _grid(surface, seed, n=9):
    rng = np.random.default_rng(seed)
    return (
        params_in_range(surface.knots_u, surface.order_u, n=n, rng=rng),
        params_in_range(surface.knots_w, surface.order_w, n=n, rng=rng),
    )


@SURFACE
@given(surfaces(), seeds)
def test_each_membership_surface_lies_in_the_hull_of_its_net(surface, seed):
    g = surface.evaluate(*_grid(surface, seed))
    for name in FIELDS:
        values = surface.net.field(name)
        slack = 1e-12 * max(1.0, float(np.abs(values).max()))
        assert (
            g[name].min() >= values.min() - slack
            and g[name].max() <= values.max() + slack
        ), name
    for (
        name
    ) in MEMBERSHIPS:  # hence inside [0, 1] (up to rounding), and T + I + F in [0, 3]
        assert g[name].min() >= -1e-12 and g[name].max() <= 1 + 1e-12
    total = g.truth + g.indeterminacy + g.falsity
    assert total.min() >= -1e-12 and total.max() <= 3 + 1e-12


@SURFACE
@given(surfaces(clamped=True))
def test_clamped_surface_interpolates_the_corners(surface):
    (u0, u1), (w0, w1) = surface.range_u, surface.range_w
    g = surface.evaluate([u0, u1], [w0, w1])
    n, m = surface.net.shape
    for name in FIELDS:
        P = surface.net.field(name)
        corners = np.array([[P[0, 0], P[0, m - 1]], [P[n - 1, 0], P[n - 1, m - 1]]])
        np.testing.assert_allclose(
            g[name], corners, rtol=0, atol=1e-12 * max(1.0, float(np.abs(P).max()))
        )


def _span(t, knots, order):
    """Index s of the span [t_s, t_{s+1}) holding t (the last non-empty span is closed)."""
    n_ctrl = len(knots) - order
    candidates = [
        s for s in range(order - 1, n_ctrl) if knots[s] < knots[s + 1] and knots[s] <= t
    ]
    return max(candidates)


@SURFACE
@given(surfaces(), seeds)
def test_strong_convex_hull(surface, seed):
    # on the patch span_u x span_w only the order_u x order_w sub-net acts
    u, w = _grid(surface, seed, n=5)
    g = surface.evaluate(u, w)
    ou, ow = surface.order_u, surface.order_w
    for a, uu in enumerate(u):
        su = _span(uu, surface.knots_u, ou)
        for b, ww in enumerate(w):
            sw = _span(ww, surface.knots_w, ow)
            for name in FIELDS:
                sub = surface.net.field(name)[
                    su - ou + 1 : su + 1, sw - ow + 1 : sw + 1
                ]
                assert sub.shape == (ou, ow)
                slack = 1e-12 * max(1.0, float(np.abs(sub).max()))
                assert sub.min() - slack <= g[name][a, b] <= sub.max() + slack, (
                    name,
                    uu,
                    ww,
                )


affine_entries = st.floats(-10, 10, allow_nan=False)


@SURFACE
@given(
    surfaces(coords=st.floats(-100, 100)),
    st.lists(affine_entries, min_size=6, max_size=6),
    seeds,
)
def test_affine_invariance_of_the_position(surface, entries, seed):
    a11, a12, a21, a22, b1, b2 = entries
    net = surface.net
    moved = ControlNet(
        x=a11 * net.x + a12 * net.y + b1,
        y=a21 * net.x + a22 * net.y + b2,
        truth=net.truth,
        indeterminacy=net.indeterminacy,
        falsity=net.falsity,
    )
    u, w = _grid(surface, seed, n=6)
    g, h = surface.evaluate(u, w), surface.with_net(moved).evaluate(u, w)
    # rounding scale: |A| * |P| + |b|
    atol = (
        1e-13
        * (1 + max(map(abs, entries)))
        * (1 + float(np.abs(np.stack([net.x, net.y])).max()))
    )
    np.testing.assert_allclose(h.x, a11 * g.x + a12 * g.y + b1, rtol=0, atol=atol)
    np.testing.assert_allclose(h.y, a21 * g.x + a22 * g.y + b2, rtol=0, atol=atol)
    # memberships do not move
    np.testing.assert_array_equal(h.truth, g.truth)


@SURFACE
@given(surfaces(), seeds)
def test_matrix_form_equals_the_double_sum_of_equation_9(surface, seed):
    u, w = _grid(surface, seed, n=2)
    n, m = surface.net.shape
    Nu = basis_matrix(u, surface.knots_u, surface.order_u)
    Mw = basis_matrix(w, surface.knots_w, surface.order_w)
    g = surface.evaluate(u, w)
    for name in FIELDS:
        P = surface.net.field(name)
        mf = surface.matrix_form(u, w, name)
        # S(u_a, w_b) = sum_{i=0}^{n} sum_{j=0}^{m} P_ij N_{i,k}(u_a) M_{j,l}(w_b), as plain loops
        double_sum = np.zeros((len(u), len(w)))
        for a in range(len(u)):
            for b in range(len(w)):
                total = 0.0
                for i in range(n):
                    for j in range(m):
                        total += float(P[i, j]) * float(Nu[a, i]) * float(Mw[b, j])
                double_sum[a, b] = total
        scale = 1e-12 * max(1.0, float(np.abs(P).max()))
        np.testing.assert_allclose(mf.value, double_sum, rtol=0, atol=scale)
        np.testing.assert_allclose(
            tensor_product(mf.N, mf.P, mf.M), double_sum, rtol=0, atol=scale
        )
        np.testing.assert_allclose(g[name], double_sum, rtol=0, atol=scale)
        np.testing.assert_array_equal(mf.P, P)
        assert mf.N.shape == (len(u), n) and mf.M.shape == (len(w), m)
    # evaluate_at on paired points is the diagonal of the grid
    k = min(len(u), len(w))
    paired = surface.evaluate_at(u[:k], w[:k])
    for name in FIELDS:
        np.testing.assert_allclose(
            paired[name], np.diag(g[name][:k, :k]), rtol=0, atol=1e-9
        )


@SURFACE
@given(surfaces(), st.data())
def test_local_control(surface, data):
    # changing P_ij only changes the surface inside influence(i, j)
    n, m = surface.net.shape
    i, j = data.draw(st.integers(0, n - 1)), data.draw(st.integers(0, m - 1))
    old = float(surface.net.truth[i, j])
    edited = surface.with_net(
        surface.net.replace("truth", i, j, 1.0 - old if old != 0.5 else 0.0)
    )
    u, w = _grid(surface, data.draw(seeds), n=12)
    (u0, u1), (w0, w1) = surface.influence(i, j)
    outside_u, outside_w = (u < u0) | (u > u1), (w < w0) | (w > w1)
    diff = edited.evaluate(u, w).truth - surface.evaluate(u, w).truth
    assert np.all(diff[outside_u, :] == 0) and np.all(diff[:, outside_w] == 0)


@SURFACE
@given(surfaces(), st.floats(0.1, 10))
def test_equal_weights_give_the_b_spline_surface(surface, weight):
    # the rational quotient N (W P) M^T / (N W M^T), written out with the dense Cox-de Boor
    # basis, must equal the B-spline surface when all weights are equal (they cancel)
    u, w = _grid(surface, 0, n=5)
    N = basis_matrix(u, surface.knots_u, surface.order_u)
    M = basis_matrix(w, surface.knots_w, surface.order_w)
    W = np.full(surface.net.shape, weight)
    a = surface.evaluate(u, w)
    for name in FIELDS:
        P = np.asarray(surface.net.field(name))
        quotient = (N @ (W * P) @ M.T) / (N @ W @ M.T)
        np.testing.assert_allclose(
            a[name], quotient, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(P).max())
        )


@SURFACE
@given(surfaces(), st.data())
def test_weighted_membership_surface_stays_in_the_hull(surface, data):
    n, m = surface.net.shape
    weights = np.array(
        data.draw(st.lists(st.floats(0.1, 10), min_size=n * m, max_size=n * m))
    ).reshape(n, m)
    rational = surface.__class__(
        surface.net,
        surface.order_u,
        surface.order_w,
        surface.knots_u,
        surface.knots_w,
        weights=weights,
    )
    g = rational.evaluate(*_grid(surface, 1, n=6))
    for name in MEMBERSHIPS:
        values = surface.net.field(name)
        assert (
            g[name].min() >= values.min() - 1e-12
            and g[name].max() <= values.max() + 1e-12
        )
