"""The fast evaluation paths give the same numbers as the plain definitions.

``NBSplineSurface.evaluate`` / ``evaluate_at`` use span-local (banded)
products; here they are compared with the dense definition of equation (16),
``N @ P @ M.T`` built from :func:`nblib.basis_matrix` and
:func:`nblib.tensor_product`, and with scipy's B-splines.  Correctness only:
no timings (the benchmark in ``benchmarks/run.py`` measures speed).
"""

import numpy as np
import pytest

from nblib import (
    ControlNet,
    NBSplineSurface,
    basis_matrix,
    clamped_knots,
    find_spans,
    paper_example,
    tensor_product,
)
from nblib._kernels import span_band, span_values
from nblib.neutrosophic import FIELDS

RTOL = 4e-15  # relative to the size of the control values (sums of <= 64 products)


def _net(rng, n, m):
    return ControlNet(
        rng.normal(size=(n, m)) * 10,
        rng.normal(size=(n, m)) * 10,
        rng.uniform(0, 1, (n, m)),
        rng.uniform(0, 1, (n, m)),
        rng.uniform(0, 1, (n, m)),
    )


def _dense_grid(s, u, w, du=0, dw=0):
    """Equation (16) literally: dense basis matrices and N @ P @ M.T per field."""
    N = basis_matrix(u, s.knots_u, s.order_u, du)
    M = basis_matrix(w, s.knots_w, s.order_w, dw)
    out = {}
    for f in FIELDS:
        P = np.asarray(s.net.field(f))
        if s.weights is None:
            out[f] = tensor_product(N, P, M)
        else:
            out[f] = tensor_product(N, s.weights * P, M) / tensor_product(
                N, s.weights, M
            )
    return out, N, M


def _assert_grid_matches(s, u, w, du=0, dw=0):
    got = s.evaluate(u, w, du, dw)
    ref, N, M = _dense_grid(s, u, w, du, dw)
    # |sum N P M| <= max|P| * max row-sum|N| * max row-sum|M|: the scale of rounding errors
    scale_nm = max(1.0, np.abs(N).sum(axis=1).max(initial=0)) * max(
        1.0, np.abs(M).sum(axis=1).max(initial=0)
    )
    for f in FIELDS:
        assert got[f].shape == ref[f].shape == (np.size(u), np.size(w))
        assert got[f].dtype == np.float64
        if ref[f].size:
            scale = np.abs(np.asarray(s.net.field(f))).max() * scale_nm
            np.testing.assert_allclose(
                got[f], ref[f], rtol=0, atol=RTOL * scale, err_msg=f
            )


# --- span-local basis helpers ------------------------------------------------------------


@pytest.mark.parametrize(
    "order,n_ctrl", [(1, 5), (2, 6), (3, 4), (4, 16), (4, 64), (6, 9)]
)
def test_span_band_is_the_dense_band_bitwise(order, n_ctrl):
    knots = clamped_knots(n_ctrl, order)
    t = np.linspace(0, 1, 257)
    spans = find_spans(t, knots, order)
    for d in range(order):
        dense = basis_matrix(t, knots, order, d)
        band = span_band(t, knots, spans, order, d)
        rebuilt = np.zeros_like(dense)
        for a, s in enumerate(spans):
            rebuilt[a, s - order + 1 : s + 1] = band[a]
        assert np.array_equal(
            rebuilt, dense
        )  # nothing outside the band, values bitwise


def test_span_values_match_dense_basis_with_repeated_knots():
    knots = np.array([0, 0, 0, 0, 0.2, 0.2, 0.5, 0.7, 0.7, 0.7, 1, 1, 1, 1.0])
    order = 4
    t = np.r_[np.linspace(0, 1, 301), [0.2, 0.5, 0.7, 1.0]]
    spans = find_spans(t, knots, order)
    values = span_values(t, knots, spans, order)
    dense = basis_matrix(t, knots, order)
    band = np.take_along_axis(
        dense, (spans - order + 1)[:, None] + np.arange(order), axis=1
    )
    np.testing.assert_allclose(values, band, rtol=0, atol=1e-15)
    np.testing.assert_allclose(values.sum(axis=1), 1.0, rtol=0, atol=1e-15)


# --- grid evaluation equals the dense definition -------------------------------------------


def test_paper_example_grid_equals_dense_path():
    s = NBSplineSurface(paper_example(), order_u=4, order_w=3)
    _assert_grid_matches(s, *s.params(41))
    # the value in the package docstring, derived by hand there: N = (1,3,3,1)/8, M = (0,1,1,0)/2
    assert s.evaluate([0.5], [0.5]).truth[0, 0] == pytest.approx(0.74375, abs=1e-15)


@pytest.mark.parametrize("n", [4, 16, 64])
@pytest.mark.parametrize("g", [1, 2, 3, 17, 200, 333])
def test_cubic_nets_equal_dense_path(n, g):
    rng = np.random.default_rng(n * 1000 + g)
    s = NBSplineSurface(_net(rng, n, n), 4, 4)
    _assert_grid_matches(s, *s.params(g))


@pytest.mark.parametrize("seed", range(40))
def test_random_surfaces_and_parameter_orders(seed):
    rng = np.random.default_rng(seed)
    n, m = (int(v) for v in rng.integers(1, 30, 2))
    order_u = int(rng.integers(1, min(n, 6) + 1))
    order_w = int(rng.integers(1, min(m, 6) + 1))
    kind = ("clamped", "uniform")[seed % 2]
    weights = rng.uniform(0.2, 3.0, (n, m)) if seed % 3 == 0 else None
    s = NBSplineSurface(
        _net(rng, n, m), order_u, order_w, knots_u=kind, knots_w=kind, weights=weights
    )
    g_u, g_w = (int(v) for v in rng.integers(0, 120, 2))
    u, w = np.linspace(*s.range_u, g_u), np.linspace(*s.range_w, g_w)
    mode = seed % 4
    if mode == 1:  # unsorted
        u = rng.permutation(u)
    elif mode == 2:  # descending u, unsorted w
        u, w = u[::-1], rng.permutation(w)
    elif mode == 3:  # repeated parameters
        u = np.sort(rng.choice(u, g_u)) if g_u else u
    _assert_grid_matches(s, u, w)


def test_repeated_interior_knots_and_span_ends():
    rng = np.random.default_rng(7)
    knots = [
        0,
        0,
        0,
        0.25,
        0.25,
        0.5,
        0.5,
        0.5,
        0.75,
        1,
        1,
        1,
    ]  # order 3, 9 control points
    s = NBSplineSurface(_net(rng, 9, 9), 3, 3, knots_u=knots, knots_w=knots)
    params = np.r_[np.linspace(0, 1, 50), [0.25, 0.5, 0.75, 1.0, 0.0]]
    _assert_grid_matches(s, params, np.sort(params))


@pytest.mark.parametrize("du,dw", [(1, 0), (0, 1), (1, 1), (2, 3), (3, 0)])
def test_derivatives_equal_dense_path(du, dw):
    rng = np.random.default_rng(du * 10 + dw)
    s = NBSplineSurface(_net(rng, 16, 12), 4, 4)
    _assert_grid_matches(s, *s.params(90, 70), du=du, dw=dw)


@pytest.mark.parametrize("n", [4, 40])
def test_rational_surface_equals_dense_path(n):
    rng = np.random.default_rng(n)
    s = NBSplineSurface(_net(rng, n, n), 3, 4, weights=rng.uniform(0.1, 5.0, (n, n)))
    _assert_grid_matches(s, *s.params(150, 123))


def test_long_spans_are_split_and_short_spans_merged():
    """Exercise both block kinds: 2000 rows in one span and 300 rows over 61 spans."""
    rng = np.random.default_rng(3)
    s4 = NBSplineSurface(_net(rng, 4, 4), 4, 4)
    _assert_grid_matches(s4, np.linspace(0, 1, 2000), np.linspace(0, 1, 7))
    s64 = NBSplineSurface(_net(rng, 64, 64), 4, 4)
    _assert_grid_matches(s64, np.linspace(0, 1, 300), np.linspace(0, 1, 9))
    _assert_grid_matches(s64, np.linspace(0, 1, 9), np.linspace(0, 1, 300))


def test_empty_parameter_arrays():
    s = NBSplineSurface(paper_example(), 4, 3)
    g = s.evaluate([], [0.5, 0.6])
    assert g.truth.shape == (0, 2)
    g = s.evaluate([0.5], [])
    assert g.x.shape == (1, 0)
    assert all(v.shape == (0,) for v in s.evaluate_at([], []).values())


def test_fields_are_separate_frozen_arrays():
    s = NBSplineSurface(paper_example(), 4, 3)
    g = s.evaluate(*s.params(11))
    arrays = [g[f] for f in FIELDS]
    for a in arrays:
        assert a.flags.c_contiguous and not a.flags.writeable
        with pytest.raises(ValueError):
            a.flags.writeable = True  # frozen for good, not only flagged
    assert not any(
        np.shares_memory(a, b) for i, a in enumerate(arrays) for b in arrays[i + 1 :]
    )


def test_out_of_range_parameter_is_named():
    s = NBSplineSurface(paper_example(), 4, 3)
    with pytest.raises(
        ValueError, match=r"^u\[1\] = 1\.5 is outside the parameter range"
    ):
        s.evaluate([0.2, 1.5], [0.5])
    with pytest.raises(ValueError, match=r"^w\[0\] = nan is outside"):
        s.evaluate([0.2], [float("nan")])
    with pytest.raises(ValueError, match=r"^w\[2\] = -0\.1 is outside"):
        s.evaluate_at([0.1, 0.2, 0.3], [0.1, 0.2, -0.1])


# --- paired points ---------------------------------------------------------------------------


@pytest.mark.parametrize("weighted", [False, True])
def test_evaluate_at_equals_dense_einsum_and_grid_diagonal(weighted):
    rng = np.random.default_rng(11)
    n = 20
    s = NBSplineSurface(
        _net(rng, n, n - 3),
        4,
        3,
        weights=rng.uniform(0.5, 2, (n, n - 3)) if weighted else None,
    )
    u, w = rng.uniform(0, 1, 5000), rng.uniform(0, 1, 5000)
    got = s.evaluate_at(u, w)
    N, M = basis_matrix(u, s.knots_u, 4), basis_matrix(w, s.knots_w, 3)
    for f in FIELDS:
        P = np.asarray(s.net.field(f))
        if weighted:
            ref = np.einsum("ai,ij,aj->a", N, s.weights * P, M) / np.einsum(
                "ai,ij,aj->a", N, s.weights, M
            )
        else:
            ref = np.einsum("ai,ij,aj->a", N, P, M)
        np.testing.assert_allclose(got[f], ref, rtol=0, atol=RTOL * np.abs(P).max())
    diag = s.evaluate(u[:50], w[:50])
    for f in FIELDS:
        np.testing.assert_allclose(
            np.diag(diag[f]),
            got[f][:50],
            rtol=0,
            atol=RTOL * np.abs(s.net.field(f)).max(),
        )


# --- scipy as an independent reference ---------------------------------------------------------


@pytest.mark.parametrize("n,order_u,order_w", [(4, 4, 3), (16, 4, 4), (30, 3, 5)])
def test_grid_matches_scipy(n, order_u, order_w):
    interpolate = pytest.importorskip("scipy.interpolate")
    rng = np.random.default_rng(n)
    s = NBSplineSurface(_net(rng, n, n), order_u, order_w)
    u = np.sort(rng.uniform(0, 1, 70))
    w = np.linspace(0, 1, 55)
    g = s.evaluate(u, w)
    Nd = interpolate.BSpline.design_matrix(u, s.knots_u, order_u - 1).toarray()
    Md = interpolate.BSpline.design_matrix(w, s.knots_w, order_w - 1).toarray()
    uu, ww = np.meshgrid(u, w, indexing="ij")
    xi = np.stack([uu.ravel(), ww.ravel()], axis=-1)
    for f in FIELDS:
        P = np.asarray(s.net.field(f))
        np.testing.assert_allclose(
            g[f], Nd @ P @ Md.T, rtol=0, atol=1e-13 * np.abs(P).max()
        )
        nd = interpolate.NdBSpline(
            (s.knots_u, s.knots_w), P, (order_u - 1, order_w - 1)
        )
        np.testing.assert_allclose(
            g[f], nd(xi).reshape(g[f].shape), rtol=0, atol=1e-13 * np.abs(P).max()
        )


# --- the fast exact symbolic paths equal sympy's own constructions ----------------------------


def _sympy_pieces(pw, symbol, intervals):
    """The polynomial a Piecewise takes on each open interval (sampled at the midpoint)."""
    sympy = pytest.importorskip("sympy")
    out = []
    for a, b in intervals:
        mid = (a + b) / 2
        expr = next((e for e, c in pw.args if bool(c.subs(symbol, mid))), None)
        out.append(sympy.expand(expr))
    return out


@pytest.mark.parametrize(
    "knots,order",
    [
        ([0, 0, 0, 0.5, 1, 1, 1], 3),
        ([0, 0, 0, 0, 1, 1, 1, 1], 4),
        ([0, 0, 0, 0.25, 0.25, 0.5, 0.75, 1, 1, 1], 3),
        ([0, 0.1, 0.3, 0.6, 1.0, 1.5, 2.1], 3),
    ],
)
def test_symbolic_basis_polynomials_equal_sympy_bspline_basis_set(knots, order):
    sympy = pytest.importorskip("sympy")
    from nblib.symbolic import exact_knots, symbolic_basis

    x = sympy.Symbol("x")
    t = exact_knots(knots, order)
    ours = symbolic_basis(knots, order, x)
    theirs = sympy.bspline_basis_set(order - 1, list(t), x)
    lo, hi = t[order - 1], t[len(t) - order]
    intervals = [(a, b) for a, b in zip(t[:-1], t[1:]) if a < b and lo <= a and b <= hi]
    assert len(ours) == len(theirs)
    for i, (a, b) in enumerate(zip(ours, theirs)):
        assert _sympy_pieces(a, x, intervals) == _sympy_pieces(b, x, intervals), i
        # built without Piecewise's simplification: re-evaluating the arguments changes nothing
        assert sympy.Piecewise(*a.args) == a


def test_surface_polynomials_equal_expanded_matrix_product():
    """Reference: sympy.expand(N(u) P M(w)^T) with sympy matrices, the definition."""
    sympy = pytest.importorskip("sympy")
    from nblib.symbolic import basis_pieces, control_matrix, surface_polynomials

    u, w = sympy.symbols("u w")
    rng = np.random.default_rng(5)
    net = ControlNet(*(np.round(rng.uniform(0, 1, (5, 4)), 2) for _ in FIELDS))
    weights = np.round(rng.uniform(0.5, 2.0, (5, 4)), 1)
    for s in (
        NBSplineSurface(paper_example(), 4, 3),
        NBSplineSurface(net, 3, 2, weights=weights),
    ):
        W = None if s.weights is None else control_matrix(s.weights)
        for f in ("truth", "indeterminacy", "falsity", "x"):
            P = control_matrix(s.net.field(f))
            got = surface_polynomials(s, f, u, w)
            for pu in basis_pieces(s.knots_u, s.order_u, u):
                Nu = sympy.Matrix([[p.as_expr() for p in pu.polynomials]])
                for pw in basis_pieces(s.knots_w, s.order_w, w):
                    Mw = sympy.Matrix([[p.as_expr() for p in pw.polynomials]])
                    if W is None:
                        ref = sympy.expand((Nu * P * Mw.T)[0, 0])
                    else:
                        ref = sympy.expand(
                            (Nu * W.multiply_elementwise(P) * Mw.T)[0, 0]
                        ) / sympy.expand((Nu * W * Mw.T)[0, 0])
                    assert got[(pu.interval, pw.interval)] == ref


@pytest.mark.parametrize("n", [4, 8, 16])
def test_lambdified_span_local_basis_agrees_with_numeric_to_1e12(n):
    pytest.importorskip("sympy")
    from nblib.symbolic import lambdify_basis

    rng = np.random.default_rng(n)
    s = NBSplineSurface(_net(rng, n, n), 4, 4)
    u, w = s.params(301)
    Nf, Mf = lambdify_basis(s.knots_u, 4), lambdify_basis(s.knots_w, 4)
    g = s.evaluate(u, w)
    for f in FIELDS:
        P = np.asarray(s.net.field(f))
        sym = Nf(u) @ P @ Mf(w).T
        assert np.abs(sym - g[f]).max() <= 1e-12 * np.abs(P).max()
