"""Least-squares fitting of scattered data: exact recovery, bounds, smoothing, chunking, bad input.

References: a known net (the fit must give it back), polynomials reproduced by
any B-spline space of sufficient order, hand-computed roughness integrals,
scipy.optimize.lsq_linear on the dense design matrix built with the
independent Cox-de Boor path (nblib.basis_matrix).
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import nblib
from nblib import (
    ControlNet,
    NBSplineSurface,
    basis_matrix,
    clamped_knots,
    greville,
    uniform_knots,
)
from nblib.fit import FittedSurface, _bounded_solve, fit_surface, roughness_matrix

NAMES = nblib.MEMBERSHIP_NAMES


def net_surface(
    n_u, n_w, order_u, order_w, bbox, seed=0, make=clamped_knots, extremes=False
):
    rng = np.random.default_rng(seed)
    ku, kw = make(n_u, order_u, bbox[0]), make(n_w, order_w, bbox[1])
    gu, gw = greville(ku, order_u), greville(kw, order_w)
    P = {m: rng.uniform(0, 1, (n_u, n_w)) for m in NAMES}
    if extremes:  # control values exactly on the bounds
        P["truth"][0, 0], P["truth"][n_u // 2, n_w // 2], P["falsity"][-1, -1] = (
            0.0,
            1.0,
            1.0,
        )
    net = ControlNet(
        np.repeat(gu[:, None], n_w, 1), np.repeat(gw[None, :], n_u, 0), **P
    )
    return NBSplineSurface(net, order_u, order_w, ku, kw), P


def scatter(n, bbox, seed=1):
    rng = np.random.default_rng(seed)
    x = rng.uniform(*bbox[0], n)
    y = rng.uniform(*bbox[1], n)
    x[:2], y[:2] = bbox[0], bbox[1]  # the bounding box is exactly bbox
    return x, y


@pytest.mark.parametrize(
    "n_ctrl,order,bbox,make",
    [
        ((7, 5), (4, 3), ((2.0, 12.0), (-3.0, 4.0)), clamped_knots),
        ((4, 4), (4, 4), ((0.0, 1.0), (0.0, 1.0)), clamped_knots),
        ((10, 6), (3, 2), ((-500.0, 1500.0), (10.0, 11.0)), clamped_knots),
        ((6, 6), (3, 3), ((0.0, 5.0), (0.0, 5.0)), uniform_knots),
    ],
)
def test_exact_recovery(n_ctrl, order, bbox, make):
    ref, P = net_surface(
        *n_ctrl, *order, bbox, seed=sum(n_ctrl), make=make, extremes=True
    )
    x, y = scatter(3000, bbox)
    v = ref.evaluate_at(x, y)
    s = fit_surface(
        x,
        y,
        v["truth"],
        v["indeterminacy"],
        v["falsity"],
        n_ctrl=n_ctrl,
        order=order,
        knots="clamped" if make is clamped_knots else "uniform",
    )
    assert isinstance(s, FittedSurface) and isinstance(s, NBSplineSurface)
    for m in NAMES:
        assert np.abs(np.asarray(s.net.field(m)) - P[m]).max() < 1e-8, m
        assert s.max_abs[m] < 1e-8 and s.rms[m] < 1e-8
        assert np.abs(s.residuals[m]).max() == pytest.approx(s.max_abs[m])
    assert np.allclose(s.knots_u, ref.knots_u) and np.allclose(s.knots_w, ref.knots_w)
    assert s.bbox == bbox and s.n_points == 3000


def test_net_at_greville_so_coordinates_are_linear():
    x, y = scatter(500, ((10.0, 30.0), (-1.0, 1.0)))
    t = np.full(500, 0.5)
    s = fit_surface(x, y, t, t, t, n_ctrl=(6, 5), order=(4, 3))
    assert np.allclose(s.net.x[:, 0], greville(s.knots_u, 4)) and np.allclose(
        s.net.y[0], greville(s.knots_w, 3)
    )
    g = s.evaluate([10.0, 17.3, 30.0], [-1.0, 0.2, 1.0])
    assert np.allclose(g.x, [[10.0] * 3, [17.3] * 3, [30.0] * 3])  # x(u, w) = u
    assert np.allclose(g.y, [[-1.0, 0.2, 1.0]] * 3)  # y(u, w) = w


def test_polynomial_data_is_reproduced_by_a_coarse_net():
    # a bi-quadratic polynomial lies in every order-3 spline space: residual 0 with only 3 x 4 points
    x, y = scatter(800, ((0.0, 2.0), (0.0, 1.0)))
    truth = 0.3 + 0.1 * x * y - 0.05 * x**2 + 0.1 * y**2  # in [0.1, 0.4] on the box
    s = fit_surface(
        x, y, truth, 1 - truth, np.full(800, 0.25), n_ctrl=(3, 4), order=(3, 3)
    )
    assert s.max_abs["truth"] < 1e-10 and s.max_abs["indeterminacy"] < 1e-10


def test_predict_matches_evaluate_at():
    ref, _ = net_surface(5, 6, 3, 4, ((0.0, 3.0), (0.0, 2.0)), seed=2)
    x, y = scatter(400, ((0.0, 3.0), (0.0, 2.0)))
    v = ref.evaluate_at(x, y)
    s = fit_surface(
        x, y, v["truth"], v["indeterminacy"], v["falsity"], n_ctrl=(5, 6), order=(3, 4)
    )
    p = s.predict(x[:50], y[:50], chunk_size=7)
    q = s.evaluate_at(x[:50], y[:50])
    for m in NAMES:
        assert np.allclose(p[m], q[m], atol=1e-13)


def test_chunk_size_does_not_change_the_fit_and_progress_is_reported():
    rng = np.random.default_rng(5)
    x, y = scatter(1000, ((0.0, 1.0), (0.0, 1.0)), seed=5)
    t, i, f = (np.clip(rng.normal(0.5, 0.2, 1000), 0, 1) for _ in range(3))
    calls = []
    a = fit_surface(
        x,
        y,
        t,
        i,
        f,
        n_ctrl=5,
        order=3,
        chunk_size=37,
        progress=lambda *c: calls.append(c),
    )
    b = fit_surface(x, y, t, i, f, n_ctrl=5, order=3, progress=False)
    for m in NAMES:
        assert (
            np.abs(np.asarray(a.net.field(m)) - np.asarray(b.net.field(m))).max()
            < 1e-12
        )
    stages = {c[0] for c in calls}
    assert stages == {"accumulating", "residuals"}
    assert calls[-1] == ("residuals", 1000, 1000) and len(calls) == 2 * 28


def dense_bounded_reference(x, y, z, knots_u, order_u, knots_w, order_w):
    from scipy.optimize import lsq_linear

    N = basis_matrix(x, knots_u, order_u)
    M = basis_matrix(y, knots_w, order_w)
    A = np.einsum("ai,aj->aij", N, M).reshape(x.size, -1)  # row a = kron(N[a], M[a])
    return lsq_linear(A, z, bounds=(0.0, 1.0), method="bvls", tol=1e-14).x, A


def test_bounded_fit_matches_scipy_and_is_not_clipping():
    x, y = scatter(1500, ((-1.0, 1.0), (-1.0, 1.0)), seed=3)
    step = (x + 0.3 * y > 0.1).astype(
        float
    )  # a sharp edge: unconstrained least squares overshoots
    s = fit_surface(x, y, step, np.full(1500, 0.5), 1 - step, n_ctrl=6, order=3)
    assert s.unconstrained["truth"].max() > 1 and s.unconstrained["truth"].min() < 0
    ref, A = dense_bounded_reference(x, y, step, s.knots_u, 3, s.knots_w, 3)
    ours = np.asarray(s.net.truth).ravel()
    assert np.abs(ours - ref).max() < 1e-6
    clipped = np.clip(s.unconstrained["truth"].ravel(), 0, 1)
    assert (
        np.abs(clipped - ref).max() > 1e-3
    )  # the bounded optimum is not the clipped one
    assert np.sum((A @ ours - step) ** 2) < np.sum((A @ clipped - step) ** 2)
    assert s.active["truth"] > 0 and s.active["indeterminacy"] == 0
    assert np.abs(s.residuals["truth"] - (step - A @ ours)).max() < 1e-10


def kkt_violation(H, b, c):
    """Largest violation of the box-QP optimality conditions (g = H c - b): feasibility,
    g = 0 on free entries, g >= 0 at the lower bound, g <= 0 at the upper bound."""
    g = H @ c - b
    lo, hi = c <= 1e-12, c >= 1.0 - 1e-12  # at a bound up to rounding
    free = ~(lo | hi)
    return max(
        -min(c.min(), 0.0),
        max(c.max() - 1.0, 0.0),
        np.abs(g[free]).max(initial=0.0),
        -min(g[lo].min(initial=0.0), 0.0),
        max(g[hi].max(initial=0.0), 0.0),
    )


def test_bounded_solve_kkt_by_hand():
    H = np.array([[2.0, 1.0], [1.0, 2.0]])
    # unconstrained (3, -2); with c1 = 0 fixed: 2 c0 = 4 -> c0 = 2 > 1 -> c0 = 1; gradient checks:
    # g = H c - b = (2 - 4, 1 + 1) = (-2, 2): c0 at upper needs g0 <= 0, c1 at lower needs g1 >= 0
    assert np.allclose(_bounded_solve(H, np.array([4.0, -1.0])), [1.0, 0.0], atol=1e-14)
    assert np.allclose(
        _bounded_solve(H, np.array([1.0, 0.5])), [0.5, 0.0], atol=1e-14
    )  # c0 free


@pytest.mark.parametrize("seed", range(4))
def test_bounded_solve_meets_kkt_with_many_active_bounds(seed):
    rng = np.random.default_rng(seed)
    B = rng.standard_normal((120, 60))
    H = B.T @ B / 120 + 1e-3 * np.eye(60)
    b = rng.normal(0.5, 2.0, 60)  # far outside the box: many bounds bind
    c = _bounded_solve(H, b)
    assert np.sum((c <= 0) | (c >= 1)) > 10
    assert kkt_violation(H, b, np.clip(c, 0, 1)) < 1e-8


@settings(max_examples=12, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    level=st.sampled_from([0.0, 0.03, 0.97, 1.0]),
    noise=st.floats(0.01, 0.4),
    n_ctrl=st.integers(3, 7),
    order=st.integers(2, 4),
    smoothing=st.sampled_from([0.0, 1e-4]),
)
def test_bounded_fit_never_leaves_the_unit_interval(
    seed, level, noise, n_ctrl, order, smoothing
):
    order = min(order, n_ctrl)
    rng = np.random.default_rng(seed)
    n = 40 * n_ctrl * n_ctrl
    x, y = scatter(n, ((0.0, 1.0), (0.0, 1.0)), seed=seed)
    base = level + 0.2 * np.sin(7 * x) * np.cos(5 * y) * (1 if level < 0.5 else -1)
    data = [np.clip(base + noise * rng.standard_normal(n), 0, 1) for _ in range(3)]
    penalty = "curvature" if order >= 3 else "gradient"
    s = fit_surface(
        x, y, *data, n_ctrl=n_ctrl, order=order, smoothing=smoothing, penalty=penalty
    )
    u, w = s.params(31)
    g = s.evaluate(u, w)
    for m in NAMES:
        P = np.asarray(s.net.field(m))
        assert P.min() >= 0.0 and P.max() <= 1.0
        assert g[m].min() >= 0.0 and g[m].max() <= 1.0 + 1e-15


def test_roughness_matrix_integrals_by_hand():
    ku, kw = clamped_knots(5, 3), clamped_knots(4, 3)
    gu, gw = greville(ku, 3), greville(kw, 3)
    # S = u^2: coefficients from collocation (u^2 is in the quadratic spline space); S_uu = 2 -> 4
    tu = np.linspace(0, 1, 5)
    cu = np.linalg.solve(basis_matrix(tu, ku, 3), tu**2)
    c = np.repeat(cu, 4)
    R = roughness_matrix(ku, 3, kw, 3)
    assert c @ R @ c == pytest.approx(4.0, abs=1e-12)
    # S = u * w: S_uw = 1 -> 2 * 1 = 2 ; gradient energy int w^2 + u^2 = 2/3
    c = np.outer(gu, gw).ravel()
    assert c @ R @ c == pytest.approx(2.0, abs=1e-12)
    assert c @ roughness_matrix(ku, 3, kw, 3, "gradient") @ c == pytest.approx(
        2 / 3, abs=1e-12
    )
    # independent of the box: the same net on knots over [0, 10] x [5, 6] gives the same number
    R2 = roughness_matrix(
        clamped_knots(5, 3, (0, 10)), 3, clamped_knots(4, 3, (5, 6)), 3
    )
    assert np.allclose(R, R2)


def test_smoothing_trades_fit_for_smoothness_and_gcv_chooses():
    rng = np.random.default_rng(11)
    x, y = scatter(2500, ((0.0, 1.0), (0.0, 1.0)), seed=11)
    clean = 0.5 + 0.3 * np.sin(3 * x) * np.cos(2 * y)
    noisy = [np.clip(clean + 0.1 * rng.standard_normal(2500), 0, 1) for _ in range(3)]
    rough = fit_surface(x, y, *noisy, n_ctrl=14, order=4)
    smooth = fit_surface(x, y, *noisy, n_ctrl=14, order=4, smoothing=1e-3)
    R = roughness_matrix(rough.knots_u, 4, rough.knots_w, 4)

    def energy(s):
        return float(
            np.asarray(s.net.truth).ravel() @ R @ np.asarray(s.net.truth).ravel()
        )

    assert energy(smooth) < energy(rough)
    assert smooth.rms["truth"] > rough.rms["truth"]
    g = fit_surface(x, y, *noisy, n_ctrl=14, order=4, smoothing="gcv")
    assert (
        g.gcv.best == g.smoothing
        and g.smoothing in g.gcv.candidates
        and g.smoothing > 0
    )
    assert (
        np.all(np.isfinite(g.gcv.scores))
        and g.gcv.scores.min() == g.gcv.scores[np.argmin(g.gcv.scores)]
    )
    # the chosen surface is closer to the clean function than the unsmoothed one
    u, w = g.params(25)
    truth = 0.5 + 0.3 * np.sin(3 * u)[:, None] * np.cos(2 * w)[None, :]
    assert (
        np.abs(g.evaluate(u, w).truth - truth).max()
        < np.abs(rough.evaluate(u, w).truth - truth).max()
    )


def test_smoothing_fills_a_data_gap_that_plain_least_squares_cannot():
    x, y = scatter(2000, ((0.0, 1.0), (0.0, 1.0)), seed=8)
    keep = ~((x > 0.3) & (x < 0.7) & (y > 0.3) & (y < 0.7))
    x, y = x[keep], y[keep]
    t = np.full(x.size, 0.4)
    with pytest.raises(
        ValueError, match=r"control point \[\d+, \d+\] has no data in its support"
    ):
        fit_surface(x, y, t, t, t, n_ctrl=12, order=3)
    s = fit_surface(x, y, t, t, t, n_ctrl=12, order=3, smoothing=1e-6)
    assert np.allclose(np.asarray(s.net.truth), 0.4, atol=1e-6)


def good():
    x, y = scatter(100, ((0.0, 1.0), (0.0, 1.0)))
    t = np.full(100, 0.5)
    return dict(x=x, y=y, truth=t.copy(), indeterminacy=t.copy(), falsity=t.copy())


def with_(name, value):
    d = good()
    d[name] = value(d[name]) if callable(value) else value
    return d


def set_at(index, value):
    def change(arr):
        arr = np.array(arr, dtype=float)
        arr[index] = value
        return arr

    return change


@pytest.mark.parametrize(
    "data,kwargs,exc,message",
    [
        (
            with_("truth", lambda a: a[:99]),
            {},
            ValueError,
            "truth has 99 values but x has 100",
        ),
        (with_("y", set_at(3, np.nan)), {}, ValueError, r"y\[3\] = nan is not finite"),
        (with_("x", set_at(7, np.inf)), {}, ValueError, r"x\[7\] = inf is not finite"),
        (
            with_("falsity", set_at(4, np.nan)),
            {},
            ValueError,
            r"falsity\[4\] = nan is not finite",
        ),
        (
            with_("indeterminacy", set_at(5, 1.2)),
            {},
            ValueError,
            r"indeterminacy\[5\] = 1.2 is outside \[0, 1\]",
        ),
        (
            with_("truth", set_at(0, -0.1)),
            {},
            ValueError,
            r"truth\[0\] = -0.1 is outside \[0, 1\]",
        ),
        (
            with_("y", lambda a: np.full(100, 2.0)),
            {},
            ValueError,
            r"all y are equal \(y = 2.0\).*degenerate",
        ),
        (
            with_("x", lambda a: np.zeros(100)),
            {},
            ValueError,
            r"all x are equal.*bounding box is degenerate",
        ),
        (
            good(),
            {"n_ctrl": (11, 10)},
            ValueError,
            r"100 samples cannot determine .* = 110 control values",
        ),
        (with_("x", "abc"), {}, TypeError, "x must be real numbers, got a string"),
        (
            with_("truth", lambda a: a > 0),
            {},
            TypeError,
            r"truth\[0\] = .* is not a real number \(bool\)",
        ),
        (
            with_("y", lambda a: a.reshape(10, 10)),
            {},
            ValueError,
            r"y must be one-dimensional.*\(10, 10\)",
        ),
        (good(), {"n_ctrl": "8"}, TypeError, "n_ctrl must be an integer or a pair"),
        (
            good(),
            {"order": (4, 2.5)},
            TypeError,
            r"order\[1\] = 2.5 \(float\) is not an integer",
        ),
        (
            good(),
            {"n_ctrl": 3, "order": 4},
            ValueError,
            "order_u = 4 is larger than the number of control points",
        ),
        (
            good(),
            {"smoothing": -1.0},
            ValueError,
            r"smoothing = -1.0; expected a finite number >= 0",
        ),
        (
            good(),
            {"smoothing": "auto"},
            ValueError,
            "smoothing = 'auto'; expected a number >= 0 or 'gcv'",
        ),
        (good(), {"smoothing": None}, TypeError, "smoothing = None"),
        (
            good(),
            {"order": 2, "smoothing": 0.1},
            ValueError,
            "penalty='curvature' needs order >= 3",
        ),
        (good(), {"penalty": "bending"}, ValueError, "penalty = 'bending'"),
        (good(), {"chunk_size": 0}, ValueError, "chunk_size = 0"),
        (good(), {"knots": "open"}, ValueError, "knots = 'open'"),
        (
            good(),
            {
                "n_ctrl": 4,
                "order": 3,
                "knots": (clamped_knots(4, 3, (0.2, 1)), clamped_knots(4, 3)),
            },
            ValueError,
            r"knots_u: parameter range \[0.2, 1.0\] does not cover the data's x range",
        ),
        (with_("x", np.array([])), {}, ValueError, "y has 100 values but x has 0"),
        (with_("x", 0.5), {}, ValueError, "x must be one-dimensional"),
        (
            good(),
            {"knots": 5},
            TypeError,
            "knots must be 'clamped', 'uniform' or a pair",
        ),
        (
            good(),
            {"smoothing": "gcv", "smoothing_candidates": []},
            ValueError,
            "smoothing_candidates must be",
        ),
        (
            good(),
            {"smoothing": "gcv", "smoothing_candidates": [1e-3, -1.0]},
            ValueError,
            "smoothing_candidates must be",
        ),
        (
            good(),
            {"smoothing": "gcv", "smoothing_candidates": ["0.1"]},
            TypeError,
            r"smoothing_candidates\[0\] = '0.1' is not a real number",
        ),
        (good(), {"penalty": ["curvature"]}, TypeError, "penalty = "),
    ],
)
def test_bad_input(data, kwargs, exc, message):
    before = {
        k: np.array(v, copy=True) if not isinstance(v, str) else v
        for k, v in data.items()
    }
    with pytest.raises(exc, match=message):
        fit_surface(**data, **{"n_ctrl": 5, "order": 3, **kwargs})
    for k, v in data.items():  # nothing changed
        if not isinstance(v, str):
            assert np.array_equal(np.asarray(v), before[k], equal_nan=True)


def gap_data(n=400, seed=5):
    """Samples that leave the middle of the box empty: the normal matrix is singular."""
    rng = np.random.default_rng(seed)
    x = np.concatenate([rng.uniform(0.0, 0.3, n // 2), rng.uniform(0.7, 1.0, n // 2)])
    y = rng.uniform(0.0, 1.0, n)
    x[:2], y[:2] = (0.0, 1.0), (0.0, 1.0)
    truth = 0.5 + 0.4 * np.sin(3 * x) * y
    return x, y, truth, np.full(n, 0.3), 1 - truth


def test_gcv_with_a_data_gap_matches_its_definition():
    # GCV(lambda) = N RSS / (N - tr H)^2 with H = A (A'A/N + lambda R)^-1 A'/N, RSS averaged over
    # the three memberships, from the dense design matrix (independent Cox-de Boor path)
    x, y, t, i, f = gap_data()
    n = x.size
    candidates = [1e-6, 1e-4, 1e-2]
    s = fit_surface(
        x,
        y,
        t,
        i,
        f,
        n_ctrl=(14, 4),
        order=3,
        smoothing="gcv",
        smoothing_candidates=candidates,
    )
    N = basis_matrix(x, s.knots_u, 3)
    M = basis_matrix(y, s.knots_w, 3)
    A = np.einsum("ai,aj->aij", N, M).reshape(n, -1)
    assert (
        np.linalg.matrix_rank(A.T @ A) < A.shape[1]
    )  # the gap makes the data alone singular
    R = roughness_matrix(s.knots_u, 3, s.knots_w, 3, "curvature")
    expected = gcv_by_definition(A, R, np.stack([t, i, f], axis=1), candidates)
    np.testing.assert_allclose(s.gcv.scores, expected, rtol=1e-6)
    assert s.smoothing == candidates[int(np.argmin(expected))]


def gcv_by_definition(A, R, Z, candidates):
    """GCV(lam) = n RSS / (n - tr H)^2 on the dense design matrix ``A`` (RSS averaged over the memberships)."""
    n = A.shape[0]
    scores = []
    for lam in candidates:
        Hinv = np.linalg.inv(A.T @ A / n + lam * R)
        trace = np.trace(A @ Hinv @ A.T) / n
        C = Hinv @ (A.T @ Z) / n
        scores.append(n * (np.sum((A @ C - Z) ** 2) / 3) / (n - trace) ** 2)
    return scores


def test_gcv_scores_match_their_definition():
    # the positive definite path (Demmler-Reinsch eigenvalues; RSS from banded Cholesky
    # factors, and from the eigenvectors on the path without the band) against the
    # definition on the dense design matrix (independent Cox-de Boor path)
    from nblib.fit import _gcv

    x, y = scatter(1200, ((0.0, 1.0), (0.0, 1.0)), seed=12)
    rng = np.random.default_rng(12)
    t = np.clip(
        0.5 + 0.4 * np.sin(4 * x) * y + 0.05 * rng.standard_normal(x.size), 0, 1
    )
    i, f = np.full(x.size, 0.3), 1 - t
    n = x.size
    candidates = [1e-7, 1e-5, 1e-3, 1e-1]
    s = fit_surface(
        x,
        y,
        t,
        i,
        f,
        n_ctrl=(9, 7),
        order=4,
        smoothing="gcv",
        smoothing_candidates=candidates,
    )
    A = np.einsum(
        "ai,aj->aij", basis_matrix(x, s.knots_u, 4), basis_matrix(y, s.knots_w, 4)
    ).reshape(n, -1)
    R = roughness_matrix(s.knots_u, 4, s.knots_w, 4, "curvature")
    Z = np.stack([t, i, f], axis=1)
    expected = gcv_by_definition(A, R, Z, candidates)
    np.testing.assert_allclose(s.gcv.scores, expected, rtol=1e-9)
    assert s.smoothing == candidates[int(np.argmin(expected))]
    # the same normal equations, built here from the dense design, through the path without the band
    eigen = _gcv(
        A.T @ A / n, A.T @ Z / n, (Z**2).sum(axis=0) / n, R, n, candidates, banded=False
    )
    np.testing.assert_allclose(eigen.scores, expected, rtol=1e-9)


@pytest.mark.parametrize("smoothing", [1e300, 1e20])
def test_a_smoothing_that_swamps_the_data_is_refused_with_the_right_advice(smoothing):
    # G + lambda R with lambda R >> G: the curvature penalty does not see planes (its null space),
    # so the matrix is singular in floats; the advice is a smaller smoothing, not "smoothing > 0"
    x, y = scatter(400, ((0.0, 1.0), (0.0, 1.0)))
    t = 0.5 + 0.3 * x
    with pytest.raises(ValueError) as info:
        fit_surface(x, y, t, t, t, n_ctrl=5, order=3, smoothing=smoothing)
    message = str(info.value)
    assert (
        "smoothing swamps the data" in message and "use a smaller smoothing" in message
    )
    assert "smoothing > 0" not in message and "\n" not in message
    assert fit_surface(x, y, t, t, t, n_ctrl=5, order=3, smoothing=1e9).smoothing == 1e9


def test_singular_normal_equations_without_smoothing_are_refused():
    x, y, t, i, f = gap_data()
    with pytest.raises(
        ValueError, match="control point .* has no data in its support|singular"
    ):
        fit_surface(x, y, t, i, f, n_ctrl=(14, 4), order=3)


def test_progress_prints_one_line_per_stage(capsys):
    x, y = scatter(300, ((0.0, 1.0), (0.0, 1.0)))
    t = np.full(300, 0.5)
    fit_surface(x, y, t, t, t, n_ctrl=4, order=3, progress=True, chunk_size=100)
    err = capsys.readouterr().err
    assert "fit_surface: accumulating 300/300 points" in err
    assert "fit_surface: residuals 300/300 points" in err
