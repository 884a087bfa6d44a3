"""The banded linear algebra behind fit_surface, against numpy's dense results and scipy's bvls.

A tensor-product spline's normal matrix ``H = G + lambda R`` is banded (lower
bandwidth ``(order_u - 1) * n_w + order_w - 1``), and so is every principal
block of it in the order of its indices.  The fit factorises ``H``, solves the
active-set steps on the free block and forms ``H c`` through that band, and
computes the GCV trace from the generalized eigenvalues of ``(R, G)``.
References: numpy's dense ``solve``, ``cholesky`` and ``eigvalsh`` on the same
matrices, and scipy's bvls on the fit's normal equations built from the dense
design matrix (independent Cox-de Boor path ``nblib.basis_matrix``).
"""

import numpy as np
import pytest
from scipy.optimize import lsq_linear

import nblib
from nblib import basis_matrix
from nblib.fit import (
    _bandwidth,
    _factor_spd,
    _free_solve,
    _generalized_eigenvalues,
    _normal_bandwidth,
    _solve_factor,
    _symmetric_product,
    fit_surface,
    roughness_matrix,
)

NAMES = nblib.MEMBERSHIP_NAMES


def banded_spd(n, width, seed):
    """A random symmetric positive definite matrix with lower bandwidth exactly ``width``."""
    rng = np.random.default_rng(seed)
    B = np.zeros((n, n))
    for k in range(width + 1):
        B[np.arange(k, n), np.arange(n - k)] = rng.standard_normal(n - k)
    H = B @ B.T  # bandwidth 2 * width: use half of it
    H[np.abs(np.subtract.outer(np.arange(n), np.arange(n))) > width] = 0.0
    return H + (np.abs(H).sum(axis=1).max() + 1.0) * np.eye(n)  # diagonally dominant


def test_bandwidth_by_hand():
    A = np.eye(5)
    assert _bandwidth(A) == 0
    A[3, 1] = A[1, 3] = 2.0  # i - j = 2
    assert _bandwidth(A) == 2
    A[4, 0] = 1e-300  # any non-zero counts
    assert _bandwidth(A) == 4
    assert _bandwidth(np.zeros((0, 0))) == 0
    assert _bandwidth(np.zeros((3, 3))) == 0


@pytest.mark.parametrize("n,width", [(40, 3), (200, 12), (300, 60), (50, 49)])
def test_symmetric_product_equals_dense(n, width):
    H = banded_spd(n, width, seed=n)
    x = np.random.default_rng(1).standard_normal(n)
    product = _symmetric_product(H, _bandwidth(H))
    np.testing.assert_allclose(product(x), H @ x, rtol=0, atol=1e-12 * np.abs(H).max())


@pytest.mark.parametrize("fraction", [0.1, 0.4, 0.9, 1.0])
@pytest.mark.parametrize("n,width", [(300, 20), (120, 60)])
def test_free_block_solve_equals_dense_solve(n, width, fraction):
    H = banded_spd(n, width, seed=7)
    rng = np.random.default_rng(int(fraction * 10))
    idx = np.flatnonzero(rng.uniform(size=n) < fraction)
    r = rng.standard_normal(idx.size)
    got = _free_solve(H, idx, r, _bandwidth(H))
    expected = np.linalg.solve(H[np.ix_(idx, idx)], r)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


def test_free_block_solve_refuses_an_indefinite_block():
    H = banded_spd(100, 5, seed=3)
    H[50, 50] = -1.0  # not positive definite, in every block that holds index 50
    idx = np.arange(100)
    with pytest.raises(np.linalg.LinAlgError):
        _free_solve(H, idx, np.ones(100), 5)


@pytest.mark.parametrize("n,width", [(400, 30), (30, 20)])
def test_factor_solves_like_numpy(n, width):
    H = banded_spd(n, width, seed=n)
    kind, _ = fac = _factor_spd(H, "test")
    assert kind == ("band" if 4 * (width + 1) <= n else "dense")
    B = np.random.default_rng(2).standard_normal((n, 3))
    np.testing.assert_allclose(
        _solve_factor(fac, B), np.linalg.solve(H, B), rtol=1e-11, atol=1e-13
    )


@pytest.mark.parametrize("n,width", [(400, 30), (30, 20)])
def test_singular_normal_matrix_is_refused_on_both_factor_paths(n, width):
    H = banded_spd(n, width, seed=5)
    H[7, :] = H[:, 7] = 0.0  # an undetermined control value
    with pytest.raises(
        ValueError, match=r"^the normal equations are singular.*\(what\)"
    ):
        _factor_spd(H, "what")
    H = banded_spd(n, width, seed=5)
    H[7, 7] *= 1e-15 / H[7, 7]  # positive but numerically singular
    H[7, :7] = H[7, 8:] = H[:7, 7] = H[8:, 7] = 0.0
    with pytest.raises(ValueError, match=r"numerically singular \(pivot ratio"):
        _factor_spd(H, "what")


def test_generalized_eigenvalues_equal_numpy_demmler_reinsch():
    # the eigenvalues of L^-1 R L^-T (G = L L^T), numpy only, on a fit's own G and R
    n_u, n_w = 12, 9
    rng = np.random.default_rng(4)
    x, y = rng.uniform(0, 1, 3000), rng.uniform(0, 1, 3000)
    ku, kw = nblib.clamped_knots(n_u, 4), nblib.clamped_knots(n_w, 4)
    A = np.einsum("ai,aj->aij", basis_matrix(x, ku, 4), basis_matrix(y, kw, 4)).reshape(
        x.size, -1
    )
    G = A.T @ A / x.size
    R = roughness_matrix(ku, 4, kw, 4)
    L = np.linalg.cholesky(G)
    K = np.linalg.solve(L, np.linalg.solve(L, R).T)
    expected = np.maximum(np.linalg.eigvalsh((K + K.T) / 2), 0.0)
    got = _generalized_eigenvalues(R, G)
    np.testing.assert_allclose(
        np.sort(got), expected, rtol=0, atol=1e-10 * expected.max()
    )
    G[5, :] = G[:, 5] = 0.0  # a data gap: G singular, the caller takes its own path
    assert _generalized_eigenvalues(R, G) is None


@pytest.mark.parametrize(
    "n_u,n_w,order_u,order_w",
    [(9, 7, 4, 4), (6, 11, 3, 5), (12, 4, 2, 3), (5, 5, 5, 5)],
)
def test_normal_bandwidth_bounds_the_matrices(n_u, n_w, order_u, order_w):
    # G from a dense design matrix (independent Cox-de Boor path) and R: nothing beyond the bound,
    # and the bound is reached (it is the bandwidth, not only a bound, for data everywhere)
    rng = np.random.default_rng(n_u * n_w)
    x, y = rng.uniform(0, 1, 4000), rng.uniform(0, 1, 4000)
    ku, kw = nblib.clamped_knots(n_u, order_u), nblib.clamped_knots(n_w, order_w)
    A = np.einsum(
        "ai,aj->aij", basis_matrix(x, ku, order_u), basis_matrix(y, kw, order_w)
    ).reshape(x.size, -1)
    G = A.T @ A
    penalty = "curvature" if min(order_u, order_w) >= 3 else "gradient"
    R = roughness_matrix(ku, order_u, kw, order_w, penalty)
    width = _normal_bandwidth(n_u, n_w, order_u, order_w)
    assert _bandwidth(G) == width
    assert _bandwidth(R) <= width


def test_fit_of_notebook_13_at_24x10_matches_bvls_through_the_band():
    # notebook 13's data and default rule, GCV, a net whose normal matrix is banded
    # (bandwidth 3 * 10 + 3 = 33, 240 unknowns): the band paths run
    grid = nblib.load_topobathy()
    rule = nblib.sea_memberships(grid.height)
    x, y, _ = grid.samples()
    data = [rule[name].ravel() for name in NAMES]
    s = fit_surface(
        x, y, *data, n_ctrl=(24, 10), order=(4, 4), smoothing="gcv", progress=False
    )
    A = np.einsum(
        "ai,aj->aij", basis_matrix(x, s.knots_u, 4), basis_matrix(y, s.knots_w, 4)
    ).reshape(x.size, -1)
    H = A.T @ A / x.size + s.smoothing * roughness_matrix(s.knots_u, 4, s.knots_w, 4)
    assert 4 * (_bandwidth(H) + 1) <= H.shape[0]
    L = np.linalg.cholesky(H)
    scale = np.abs(H).sum(axis=1).max()
    for name, z in zip(NAMES, data):
        b = A.T @ z / x.size
        c = np.asarray(s.net.field(name)).ravel()
        assert c.min() >= 0.0 and c.max() <= 1.0
        g = H @ c - b
        free = (c > 0.0) & (c < 1.0)
        tol = 1e-9 * (scale + np.abs(b).max())
        assert np.abs(g[free]).max(initial=0.0) <= tol
        assert g[c == 0.0].min(initial=0.0) >= -tol
        assert g[c == 1.0].max(initial=0.0) <= tol
        assert np.sum(~free) > 0.3 * c.size  # most bounds bind
        ref = np.clip(
            lsq_linear(
                L.T, np.linalg.solve(L, b), bounds=(0, 1), method="bvls", tol=1e-14
            ).x,
            0,
            1,
        )
        f, f_ref = 0.5 * c @ H @ c - b @ c, 0.5 * ref @ H @ ref - b @ ref
        assert abs(f - f_ref) <= 1e-10 * abs(f_ref)
