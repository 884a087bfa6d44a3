"""de Boor's algorithm (nblib.de_boor): exact rationals, sympy, scipy and the basis matrix.

Expected values: sympy's ``bspline_basis_set`` (exact), scipy's ``BSpline``,
the hand-derived scheme of a small quadratic, and ``basis_matrix`` (itself
tested against scipy and sympy in test_basis_*.py).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
import sympy
from conftest import FAST, F, knot_vectors, params_in_range
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from nblib import basis_matrix, de_boor


def test_hand_derived_quadratic_scheme():
    # knots 0,0,0,1,2,2,2 (order 3), control 0,4,8,4, t = 1/2, span [0, 1):
    # level 1: a = (t - t_1)/(t_3 - t_1) = 1/2 -> 2;  a = (t - t_2)/(t_4 - t_2) = 1/4 -> 5
    # level 2: a = (t - t_2)/(t_3 - t_2) = 1/2 -> 7/2
    scheme = de_boor([0, 0, 0, 1, 2, 2, 2], 3, [0, 4, 8, 4], F(1, 2))
    assert scheme.span == 2 and scheme.first_index == 0
    assert [list(level) for level in scheme] == [[0, 4, 8], [2, 5], [F(7, 2)]]
    assert [list(a) for a in scheme.alphas[1:]] == [[F(1, 2), F(1, 4)], [F(1, 2)]]
    assert all(isinstance(v, Fraction) for level in scheme for v in level)


def test_nurbs_book_basis_example_as_de_boor():
    # The NURBS Book ex. 2.3: knots 0,0,0,1,2,3,4,4,5,5,5, degree 2, u = 5/2:
    # N_2 = 1/8, N_3 = 6/8, N_4 = 1/8.  With control e_i (unit vectors) the point is the basis row.
    knots = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]
    control = np.eye(8, dtype=int).tolist()
    point = de_boor(knots, 3, control, F(5, 2)).point
    assert list(point) == [0, 0, F(1, 8), F(6, 8), F(1, 8), 0, 0, 0]


@pytest.mark.parametrize("seed", range(6))
def test_exact_against_sympy(seed):
    rng = np.random.default_rng(seed)
    order = int(rng.integers(1, 5))
    n_ctrl = order + int(rng.integers(0, 4))
    inner = sorted(int(v) for v in rng.integers(1, 8, n_ctrl - order))
    knots = [0] * order + inner + [8] * order
    control = [F(int(v), int(rng.integers(1, 7))) for v in rng.integers(-9, 10, n_ctrl)]
    x = sympy.Symbol("x")
    basis = sympy.bspline_basis_set(order - 1, [sympy.Integer(v) for v in knots], x)
    for t in [F(1, 3), F(7, 2), F(15, 2), F(int(rng.integers(1, 63)), 8)]:
        expected = sum(
            sympy.Rational(c.numerator, c.denominator)
            * b.subs(x, sympy.Rational(t.numerator, t.denominator))
            for c, b in zip(control, basis)
        )
        got = de_boor(knots, order, control, t).point
        assert isinstance(got, Fraction)
        assert sympy.Rational(got.numerator, got.denominator) == expected


@FAST
@given(knot_vectors(max_order=5), st.integers(0, 2**32 - 1), st.integers(1, 3))
def test_float_against_basis_matrix_and_scipy(kv, seed, dim):
    knots, order = kv
    n_ctrl = len(knots) - order
    rng = np.random.default_rng(seed)
    control = rng.normal(size=(n_ctrl, dim))
    params = params_in_range(knots, order, n=8, rng=rng)
    N = basis_matrix(params, knots, order)
    for row, t in zip(N, params):
        scheme = de_boor(knots, order, control, float(t))
        scale = 1.0 + np.abs(control).max()
        assert np.allclose(scheme.point, row @ control, rtol=0, atol=1e-13 * scale)
        if (
            order > 1 and t < knots[n_ctrl]
        ):  # scipy's extrapolate=False is half-open at the end
            spline = BSpline(np.asarray(knots), control, order - 1, extrapolate=False)
            assert np.allclose(scheme.point, spline(t), rtol=0, atol=1e-13 * scale)


@FAST
@given(knot_vectors(max_order=5), st.integers(0, 2**32 - 1))
def test_levels_shapes_and_corner_cutting(kv, seed):
    knots, order = kv
    n_ctrl = len(knots) - order
    rng = np.random.default_rng(seed)
    control = rng.uniform(-5, 5, n_ctrl)
    t = float(rng.uniform(knots[order - 1], knots[n_ctrl]))
    scheme = de_boor(knots, order, control, t)
    assert len(scheme) == order
    assert [level.shape for level in scheme] == [(order - r,) for r in range(order)]
    s = scheme.span
    assert knots[s] <= t <= knots[s + 1] and knots[s] < knots[s + 1]
    assert np.array_equal(scheme[0], control[s - order + 1 : s + 1])
    for r in range(
        1, order
    ):  # each new point lies between its two parents (alpha in [0, 1])
        assert np.all((scheme.alphas[r] >= 0) & (scheme.alphas[r] <= 1))
        lo = np.minimum(scheme[r - 1][:-1], scheme[r - 1][1:])
        hi = np.maximum(scheme[r - 1][:-1], scheme[r - 1][1:])
        assert np.all((scheme[r] >= lo - 1e-12) & (scheme[r] <= hi + 1e-12))


def test_right_end_uses_the_last_nonempty_span():
    scheme = de_boor([0, 0, 0, 0.5, 1, 1, 1], 3, [0.0, 1.0, 2.0, 3.0], 1.0)
    assert scheme.span == 3 and scheme.point == 3.0


def test_levels_are_read_only():
    scheme = de_boor([0, 0, 1, 1], 2, [0.0, 1.0], 0.5)
    with pytest.raises(ValueError):
        scheme[0][0] = 5.0


@pytest.mark.parametrize(
    "args, error, text",
    [
        (
            ([0, 0, 1, 1], 2, [0.0, 1.0], 1.5),
            ValueError,
            "t = 1.5 is outside the parameter range",
        ),
        (([0, 0, 1, 1], 2, [0.0, 1.0, 2.0], 0.5), ValueError, "control has 3 rows"),
        (([0, 0, 1, 1], 2, [0.0, "a"], 0.5), TypeError, "control[1]"),
        (([0, 0, 1, 1], 2, [0.0, 1.0], True), TypeError, "t = True"),
        (([0, 0, 1, 1], 2, [0.0, float("nan")], 0.5), ValueError, "control[1]"),
        (([0, 1, 0, 1], 2, [0.0, 1.0], 0.5), ValueError, "non-decreasing"),
        (([0, 0, 1, 1], 2.0, [0.0, 1.0], 0.5), TypeError, "order"),
        (([0, 0, 1, 1], 2, [[[0.0]], [[1.0]]], 0.5), ValueError, "shape"),
    ],
)
def test_bad_input(args, error, text):
    with pytest.raises(error) as info:
        de_boor(*args)
    assert text in str(info.value)


def test_max_error_against_basis_matrix():
    """The figure quoted in the report: de Boor vs the basis matrix on 2000 random cubic points."""
    rng = np.random.default_rng(12)
    knots = np.concatenate([[0, 0, 0], np.sort(rng.uniform(0, 1, 9)), [1, 1, 1]])
    knots = np.concatenate([[0], knots, [1]])
    order = 4
    control = rng.uniform(0, 1, (len(knots) - order, 5))
    t = rng.uniform(0, 1, 2000)
    direct = basis_matrix(t, knots, order) @ control
    scheme = np.array([de_boor(knots, order, control, v).point for v in t])
    assert np.abs(scheme - direct).max() < 5e-15
