"""The numeric Cox-de Boor basis against scipy, the independent reference.

scipy's ``k`` is a *degree*; nblib's ``order`` is ``degree + 1``.
"""

import numpy as np
import pytest
from conftest import params_in_range, random_knots
from scipy.interpolate import BSpline

from nblib import basis_matrix, clamped_knots, uniform_knots

TOL = 1e-12


def scipy_basis(x, knots, order, d=0):
    """Reference basis values (or d-th derivatives) from scipy, shape (len(x), n_ctrl).

    scipy evaluates right-continuously (``t[l] <= x < t[l+1]``).  At the right
    end ``x = t[n_ctrl]`` nblib closes the last non-empty span, i.e. it takes the
    left limit.  When the end knot is repeated there (``t[n_ctrl-1] ==
    t[n_ctrl]``, possible with unclamped knots) scipy lands in an empty span and
    returns a row of zeros, so for the right end we take scipy's value for the
    mirrored knot vector instead: ``N_i(x; t) = N_{n-1-i}(-x; -t[::-1])``, where
    the right-continuous value at ``-x`` *is* the left limit at ``x``.
    """
    knots = np.asarray(knots, dtype=float)
    n_ctrl, degree = knots.size - order, order - 1
    x = np.asarray(x, dtype=float)
    hi = knots[n_ctrl]
    out = BSpline(knots, np.eye(n_ctrl), degree)(x, nu=d)
    at_end = x == hi
    if at_end.any():
        mirror = BSpline(-knots[::-1], np.eye(n_ctrl), degree)(-x[at_end], nu=d)
        out[at_end] = (-1) ** d * mirror[:, ::-1]
    return out


def _cases(seed, count=12):
    """``count`` random (knots, order) pairs, clamped and unclamped, repeated knots included."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        order = int(rng.integers(1, 7))
        n_ctrl = order + int(rng.integers(0, 8))
        out.append((random_knots(rng, n_ctrl, order), order, rng))
    return out


@pytest.mark.parametrize("seed", range(20))
def test_design_matrix_matches_scipy(seed):
    for knots, order, rng in _cases(seed):
        x = params_in_range(knots, order, n=30, rng=rng)  # ends and every knot included
        inside = (
            x < knots[knots.size - order]
        )  # scipy's design_matrix is wrong at a repeated right end
        expected = BSpline.design_matrix(x[inside], knots, order - 1).toarray()
        got = basis_matrix(x, knots, order)
        assert got.shape == (x.size, knots.size - order)
        np.testing.assert_allclose(
            got[inside], expected, rtol=0, atol=TOL, err_msg=f"knots={knots.tolist()}"
        )
        expected = scipy_basis(x, knots, order)
        np.testing.assert_allclose(
            got,
            expected,
            rtol=0,
            atol=TOL,
            err_msg=f"knots={knots.tolist()}, order={order}",
        )


@pytest.mark.parametrize("seed", range(100, 110))
def test_derivatives_match_scipy(seed):
    for knots, order, rng in _cases(seed, count=8):
        x = params_in_range(knots, order, n=20, rng=rng)
        # derivatives grow like 1/h**d on short spans: compare relative to their size
        for d in range(order):
            expected = scipy_basis(x, knots, order, d)
            got = basis_matrix(x, knots, order, derivative=d)
            scale = max(1.0, float(np.abs(expected).max()))
            np.testing.assert_allclose(
                got,
                expected,
                rtol=0,
                atol=TOL * scale,
                err_msg=f"knots={knots.tolist()}, order={order}, d={d}",
            )


@pytest.mark.parametrize("order", range(1, 7))
@pytest.mark.parametrize("n_extra", [0, 1, 5])
@pytest.mark.parametrize("kind", ["clamped", "uniform"])
def test_library_knot_vectors_match_scipy(order, n_extra, kind):
    n_ctrl = order + n_extra
    maker = clamped_knots if kind == "clamped" else uniform_knots
    knots = maker(n_ctrl, order, domain=(-1.0, 3.0))
    x = np.linspace(-1.0, 3.0, 41)
    expected = BSpline.design_matrix(x, knots, order - 1).toarray()
    np.testing.assert_allclose(
        basis_matrix(x, knots, order), expected, rtol=0, atol=TOL
    )
    spline = BSpline(knots, np.eye(n_ctrl), order - 1)
    for d in range(1, order):
        expected = spline.derivative(d)(x)
        scale = max(1.0, float(np.abs(expected).max()))
        np.testing.assert_allclose(
            basis_matrix(x, knots, order, derivative=d),
            expected,
            rtol=0,
            atol=TOL * scale,
        )


def test_scipy_reference_handles_a_repeated_right_end():
    # knots [0,1,1,1,2,...] style: t[n_ctrl-1] == t[n_ctrl] == 1 (multiplicity 2 < order 3).
    knots = np.array(
        [-1.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0]
    )  # order 3, n_ctrl 4, range [0, 1]
    ref = scipy_basis([1.0], knots, 3)
    assert ref.sum() == pytest.approx(
        1.0
    )  # the mirrored reference is a genuine left limit
    np.testing.assert_allclose(basis_matrix([1.0], knots, 3), ref, rtol=0, atol=TOL)
    np.testing.assert_allclose(
        basis_matrix([1.0 - 1e-13], knots, 3), ref, rtol=0, atol=1e-11
    )


def test_example_directions_match_scipy():
    x = np.linspace(0, 1, 101)
    for n_ctrl, order in ((4, 4), (4, 3)):
        knots = clamped_knots(n_ctrl, order)
        expected = BSpline.design_matrix(x, knots, order - 1).toarray()
        np.testing.assert_allclose(
            basis_matrix(x, knots, order), expected, rtol=0, atol=TOL
        )
