"""The bounded solve behind fit_surface: its optimum against scipy's bvls, KKT conditions checked here.

References: scipy.optimize.lsq_linear(method="bvls") on the same problem (on
the Cholesky factor, or on the dense design matrix built with the independent
Cox-de Boor path nblib.basis_matrix); the KKT conditions of the box-constrained
quadratic, checked by this file's own code; a 2 x 2 problem solved by hand.
"""

import numpy as np
import pytest
from scipy.optimize import lsq_linear

import nblib
from nblib import basis_matrix
from nblib.fit import (
    _active_set_solve,
    _bounded_solve,
    _kkt_holds,
    fit_surface,
    roughness_matrix,
)

NAMES = nblib.MEMBERSHIP_NAMES


def objective(H, b, c):
    return 0.5 * c @ H @ c - b @ c


def bvls(H, b):
    L = np.linalg.cholesky(H)
    return np.clip(
        lsq_linear(
            L.T, np.linalg.solve(L, b), bounds=(0.0, 1.0), method="bvls", tol=1e-14
        ).x,
        0,
        1,
    )


def assert_kkt(H, b, c, rel=1e-9):
    """Optimality of c for min 0.5 c'Hc - b'c on [0, 1]^n, with g = H c - b:
    feasibility; g = 0 where 0 < c < 1; g >= 0 at c = 0; g <= 0 at c = 1 (to rel * the gradient's size)."""
    scale = np.abs(H).sum(axis=1).max() + np.abs(b).max()
    assert np.all(np.isfinite(c)) and c.min() >= 0.0 and c.max() <= 1.0, "infeasible"
    g = H @ c - b
    at_lo, at_hi = c == 0.0, c == 1.0
    free = ~(at_lo | at_hi)
    assert np.abs(g[free]).max(initial=0.0) <= rel * scale, (
        "not stationary on the free values"
    )
    assert g[at_lo].min(initial=0.0) >= -rel * scale, (
        "a lower bound with a negative multiplier"
    )
    assert g[at_hi].max(initial=0.0) <= rel * scale, (
        "an upper bound with a negative multiplier"
    )
    return int(at_lo.sum() + at_hi.sum())


def assert_matches_bvls(H, b, c):
    ref = bvls(H, b)
    f, f_ref = objective(H, b, c), objective(H, b, ref)
    assert abs(f - f_ref) <= 1e-10 * abs(f_ref)
    return ref


def design(x, y, knots_u, order_u, knots_w, order_w):
    N, M = basis_matrix(x, knots_u, order_u), basis_matrix(y, knots_w, order_w)
    return np.einsum("ai,aj->aij", N, M).reshape(x.size, -1)  # row a = kron(N[a], M[a])


# ---------------------------------------------------------------- the solver on its own


def test_two_by_two_by_hand():
    # H = [[2, 1], [1, 2]], b = (4, -1): unconstrained (3, -2).  With c1 = 0: 2 c0 = 4 -> c0 = 2 > 1 -> c0 = 1.
    # g = H c - b = (2 - 4, 1 + 1) = (-2, 2): at the upper bound g0 <= 0, at the lower g1 >= 0 -- optimal.
    H = np.array([[2.0, 1.0], [1.0, 2.0]])
    assert _bounded_solve(H, np.array([4.0, -1.0])).tolist() == [1.0, 0.0]
    # b = (1, -0.5): unconstrained (5/6, -2/3); c1 = 0 -> c0 = 1/2 free, g1 = 1/2 + 1/2 = 1 >= 0
    assert np.allclose(_bounded_solve(H, np.array([1.0, -0.5])), [0.5, 0.0], atol=1e-15)


@pytest.mark.parametrize("n,seed", [(60, 0), (60, 1), (150, 2), (300, 3)])
def test_random_problems_with_many_active_bounds(n, seed):
    rng = np.random.default_rng(seed)
    B = rng.standard_normal((2 * n, n))
    H = B.T @ B / (2 * n) + 1e-3 * np.eye(n)
    b = rng.normal(0.5, 2.0, n)  # far outside the box: most bounds bind
    c = _bounded_solve(H, b)
    assert assert_kkt(H, b, c) > n // 3
    assert_matches_bvls(H, b, c)


def test_a_weakly_active_bound_with_zero_multiplier():
    # H = I, b = (1, 2, 0.5): the minimiser (1, 1, 0.5); c0 = 1 with g0 = 0 exactly (degenerate),
    # started from a guess that puts c0 just outside the box
    H = np.eye(3)
    b = np.array([1.0, 2.0, 0.5])
    c = _active_set_solve(H, b, start=np.array([1.0 + 1e-16, 2.0, 0.5]))
    assert c.tolist() == [1.0, 1.0, 0.5]


def test_no_certificate_gives_none_and_bvls_takes_over():
    rng = np.random.default_rng(7)
    B = rng.standard_normal((100, 50))
    H, b = B.T @ B / 100 + 1e-3 * np.eye(50), rng.normal(0.5, 2.0, 50)
    assert (
        _active_set_solve(H, b, max_iter=1) is None
    )  # the first guess is not the optimum here
    c = _bounded_solve(H, b, method="bvls")  # the fallback's own path
    assert_kkt(H, b, c)
    assert np.abs(c - bvls(H, b)).max() < 1e-12


def test_the_certificate_rejects_a_point_that_is_not_optimal():
    rng = np.random.default_rng(3)
    B = rng.standard_normal((80, 40))
    H, b = B.T @ B / 80 + 1e-3 * np.eye(40), rng.normal(0.5, 2.0, 40)
    tol = 1e-12 * (np.abs(H).sum(axis=1).max() + np.abs(b).max())
    clipped = np.clip(np.linalg.solve(H, b), 0.0, 1.0)  # feasible, not optimal
    assert objective(H, b, bvls(H, b)) < objective(H, b, clipped) - 1e-6
    assert not _kkt_holds(H, b, clipped, tol)
    assert not _kkt_holds(H, b, bvls(H, b) + 0.5, tol)  # infeasible
    assert _kkt_holds(H, b, _bounded_solve(H, b), tol)


# ---------------------------------------------------------------- the normal equations of fits


def scatter(n, seed):
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0.0, 1.0, n), rng.uniform(0.0, 1.0, n)
    x[:2], y[:2] = (0.0, 1.0), (0.0, 1.0)
    return x, y


@pytest.mark.parametrize("smoothing", [0.0, 1e-5])
def test_fit_of_saturating_data_matches_bvls_on_the_design_matrix(smoothing):
    # a sea/land-like rule that saturates: 0 or 1 on most of the box, a thin ramp between
    x, y = scatter(4000, seed=4)
    h = np.sin(7 * x) + np.cos(5 * y) - 0.3
    data = [
        np.clip(h / 0.1, 0, 1),
        np.clip(1 - np.abs(h) / 0.05, 0, 1),
        np.clip(-h / 0.1, 0, 1),
    ]
    s = fit_surface(x, y, *data, n_ctrl=(14, 12), order=4, smoothing=smoothing)
    A = design(x, y, s.knots_u, 4, s.knots_w, 4)
    R = roughness_matrix(s.knots_u, 4, s.knots_w, 4)
    H = A.T @ A / x.size + smoothing * R
    bounds = 0
    for name, z in zip(NAMES, data):
        b = A.T @ z / x.size
        c = np.asarray(s.net.field(name)).ravel()
        bounds += assert_kkt(H, b, c)
        assert_matches_bvls(H, b, c)
        assert s.rms[name] ** 2 == pytest.approx(
            np.sum((A @ c - z) ** 2) / x.size, rel=1e-9
        )
    assert bounds > 0.5 * 3 * 14 * 12  # most bounds bind


def test_fit_of_notebook_13_memberships_matches_bvls():
    # notebook 13's data through the library: the Salish Sea grid and the default sea rule, GCV
    grid = nblib.load_topobathy()
    rule = nblib.sea_memberships(grid.height)
    x, y, _ = grid.samples()
    data = [rule[name].ravel() for name in NAMES]
    s = fit_surface(
        x, y, *data, n_ctrl=(20, 15), order=(4, 4), smoothing="gcv", progress=False
    )
    A = design(x, y, s.knots_u, 4, s.knots_w, 4)
    H = A.T @ A / x.size + s.smoothing * roughness_matrix(s.knots_u, 4, s.knots_w, 4)
    for name, z in zip(NAMES, data):
        b = A.T @ z / x.size
        c = np.asarray(s.net.field(name)).ravel()
        held = assert_kkt(H, b, c)
        assert held > 0.3 * c.size, (name, held)
        ref = assert_matches_bvls(H, b, c)
        assert np.abs(c - ref).max() < 1e-8


def test_exact_zeros_in_the_data_give_exact_zeros_in_the_net():
    # truth is exactly 0 on the left half: the control values there are 0, not rounding noise
    x, y = scatter(3000, seed=9)
    truth = np.clip((x - 0.5) * 4, 0, 1)
    s = fit_surface(x, y, truth, np.full(x.size, 0.5), 1 - truth, n_ctrl=10, order=3)
    left = np.asarray(s.net.truth)[:3]
    assert np.all(left == 0.0)
