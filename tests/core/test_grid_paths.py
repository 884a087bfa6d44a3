"""Both paths of the grid evaluation agree with scipy's design matrices.

``NBSplineSurface.evaluate`` multiplies the band of ``N`` with ``B = P @ M.T``
in one of two ways (``nblib.surface._rows_times_band``): one dense product per
field for small outputs of narrow nets, and otherwise span blocks written field
by field.  Each case below is placed on one side of the switch (the sizes are
computed from the module's thresholds, so the cases follow them) and compared
with ``scipy.interpolate.BSpline.design_matrix``: ``N_d @ P @ M_d.T`` (rational:
``N_d @ (W P) @ M_d.T / N_d @ W @ M_d.T``).  Correctness only, no timings.
"""

import numpy as np
import pytest

from nblib import ControlNet, NBSplineSurface, paper_example
from nblib import surface as surface_module
from nblib.neutrosophic import FIELDS

interpolate = pytest.importorskip("scipy.interpolate")

# rounding of sums of at most order_u * order_w products of basis values (each <= 1,
# summing to 1) and control values: a few units in the last place of max|P|
ATOL = 4e-15


def _net(rng, n, m):
    return ControlNet(
        rng.normal(size=(n, m)) * 10,
        rng.normal(size=(n, m)) * 10,
        rng.uniform(0, 1, (n, m)),
        rng.uniform(0, 1, (n, m)),
        rng.uniform(0, 1, (n, m)),
    )


def _bench_net(n, seed):
    """The nets of benchmarks/run.py (x, y on [-16, 16], memberships in hundredths)."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(-16, 16, n), np.linspace(16, -16, n), indexing="ij")
    return ControlNet(x, y, *(np.round(rng.uniform(0, 1, (n, n)), 2) for _ in range(3)))


def _scipy_grid(s, u, w):
    Nd = interpolate.BSpline.design_matrix(u, s.knots_u, s.order_u - 1).toarray()
    Md = interpolate.BSpline.design_matrix(w, s.knots_w, s.order_w - 1).toarray()
    out = {}
    for f in FIELDS:
        P = np.asarray(s.net.field(f))
        if s.weights is None:
            out[f] = Nd @ P @ Md.T
        else:
            out[f] = (Nd @ (s.weights * P) @ Md.T) / (Nd @ s.weights @ Md.T)
    return out


def _assert_matches_scipy(s, u, w):
    got = s.evaluate(u, w)
    ref = _scipy_grid(s, u, w)
    for f in FIELDS:
        assert got[f].shape == (len(u), len(w))
        scale = max(1.0, float(np.abs(np.asarray(s.net.field(f))).max()))
        np.testing.assert_allclose(got[f], ref[f], rtol=0, atol=ATOL * scale, err_msg=f)


def _dense_side(n_ctrl, order):
    """Whether a grid with this many u-basis columns may take the dense product."""
    return n_ctrl <= surface_module._DENSE_MAX_WIDTH * order


def _largest_dense_g():
    """The largest square grid whose outputs take one dense product (narrow nets)."""
    return int(np.sqrt(surface_module._DENSE_MAX_OUTPUTS))


@pytest.mark.parametrize(
    "name,net,order_u,order_w",
    [
        ("paper 4x4", paper_example(), 4, 3),
        ("16x16 cubic", _bench_net(16, 16), 4, 4),
        ("64x64 cubic", _bench_net(64, 64), 4, 4),
    ],
)
@pytest.mark.parametrize("G", [200, 1000])
def test_benchmark_cases_match_scipy(name, net, order_u, order_w, G):
    s = NBSplineSurface(net, order_u, order_w)
    u = w = np.linspace(0, 1, G)
    _assert_matches_scipy(s, u, w)


@pytest.mark.parametrize("extra", [0, 1])
def test_both_sides_of_the_output_threshold(extra):
    """16x16 cubic: the largest dense grid, then one more row (block path)."""
    assert _dense_side(16, 4)
    g = _largest_dense_g()
    rng = np.random.default_rng(extra)
    s = NBSplineSurface(_net(rng, 16, 16), 4, 4)
    u, w = np.linspace(0, 1, g + extra), np.linspace(0, 1, g)
    if extra:
        assert (g + extra) * g > surface_module._DENSE_MAX_OUTPUTS
    else:
        assert g * g <= surface_module._DENSE_MAX_OUTPUTS
    _assert_matches_scipy(s, u, w)


@pytest.mark.parametrize("n_ctrl", [16, 17, 40])
def test_both_sides_of_the_width_threshold(n_ctrl):
    """Small outputs, nets just inside and outside the dense width (order 4)."""
    rng = np.random.default_rng(n_ctrl)
    s = NBSplineSurface(_net(rng, n_ctrl, 9), 4, 3)
    _assert_matches_scipy(s, np.linspace(0, 1, 120), np.linspace(0, 1, 80))


@pytest.mark.parametrize("G", [60, 400])
def test_unsorted_parameters_on_both_paths(G):
    rng = np.random.default_rng(G)
    for n in (8, 48):
        s = NBSplineSurface(_net(rng, n, n), 4, 4)
        u = rng.permutation(np.linspace(0, 1, G))
        w = rng.uniform(0, 1, G // 2 + 3)
        _assert_matches_scipy(s, u, w)


@pytest.mark.parametrize("n,G", [(6, 50), (6, 400), (48, 50), (48, 400)])
def test_rational_on_both_paths(n, G):
    rng = np.random.default_rng(n * G)
    s = NBSplineSurface(_net(rng, n, n), 3, 4, weights=rng.uniform(0.1, 5.0, (n, n)))
    u = rng.permutation(np.linspace(0, 1, G)) if G == 50 else np.linspace(0, 1, G)
    _assert_matches_scipy(s, u, np.linspace(0, 1, 77))


@pytest.mark.parametrize("n", [4, 48])
def test_fields_are_separate_arrays_on_both_paths(n):
    rng = np.random.default_rng(n)
    s = NBSplineSurface(_net(rng, n, n), 4, 4)
    g = s.evaluate(np.linspace(0, 1, 300), np.linspace(0, 1, 300))
    arrays = [g[f] for f in FIELDS]
    assert all(a.flags.c_contiguous and not a.flags.writeable for a in arrays)
    assert not any(
        np.shares_memory(a, b) for i, a in enumerate(arrays) for b in arrays[i + 1 :]
    )


def test_empty_grids_on_both_paths():
    for n in (4, 48):
        s = NBSplineSurface(_net(np.random.default_rng(n), n, n), 4, 4)
        assert s.evaluate([], np.linspace(0, 1, 5)).truth.shape == (0, 5)
        assert s.evaluate(np.linspace(0, 1, 5), []).falsity.shape == (5, 0)
