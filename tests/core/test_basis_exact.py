"""The basis against values derived by hand, in exact rationals, and a published table.

Every expected value here is worked out in the comments (or is the NURBS
Book's), never printed by nblib.
"""

from math import comb

import numpy as np
import pytest
from conftest import F

from nblib import (
    basis_matrix,
    clamped_knots,
    find_spans,
    greville,
    parameter_range,
    support,
    uniform_knots,
)

# Dyadic parameters are exact in binary, so float results can be compared to
# the exact rational values to within a couple of rounding errors.
DYADIC = [F(j, 32) for j in range(33)]
EPS = 4e-16


def _assert_matches(params, knots, order, exact_rows, derivative=0, eps=EPS):
    got = basis_matrix([float(p) for p in params], knots, order, derivative=derivative)
    want = np.array([[float(v) for v in row] for row in exact_rows])
    np.testing.assert_allclose(got, want, rtol=0, atol=eps)


# -- the example's u direction: order 4, four points, clamped -> cubic Bernstein
def bernstein(i, degree, u):
    """B_{i,degree}(u) = C(degree, i) u^i (1 - u)^(degree - i), exactly."""
    return comb(degree, i) * u**i * (1 - u) ** (degree - i)


def bernstein_derivative(i, degree, u):
    # d/du B_{i,p} = p (B_{i-1,p-1} - B_{i,p-1}), with B_{-1} = B_{p} = 0
    low = lambda j: bernstein(j, degree - 1, u) if 0 <= j <= degree - 1 else 0  # noqa: E731
    return degree * (low(i - 1) - low(i))


def test_u_basis_is_cubic_bernstein():
    knots = clamped_knots(4, 4)
    assert knots.tolist() == [0, 0, 0, 0, 1, 1, 1, 1]
    _assert_matches(
        DYADIC, knots, 4, [[bernstein(i, 3, u) for i in range(4)] for u in DYADIC]
    )


def test_u_basis_first_derivative_is_bernstein_derivative():
    _assert_matches(
        DYADIC,
        clamped_knots(4, 4),
        4,
        [[bernstein_derivative(i, 3, u) for i in range(4)] for u in DYADIC],
        derivative=1,
        eps=1e-14,
    )


def test_u_basis_third_derivative_is_constant():
    # B_{i,3}(u) = C(3,i) u^i (1-u)^(3-i) has leading coefficient (-1)^(3-i) C(3,i), so the third
    # derivative is 3! (-1)^(3-i) C(3,i) = (-6, 18, -18, 6) everywhere.
    row = [-6, 18, -18, 6]
    _assert_matches(
        DYADIC, clamped_knots(4, 4), 4, [row] * len(DYADIC), derivative=3, eps=1e-12
    )


def test_u_basis_at_half():
    # (1/2)^3 * (1, 3, 3, 1)
    _assert_matches(
        [F(1, 2)], clamped_knots(4, 4), 4, [[F(1, 8), F(3, 8), F(3, 8), F(1, 8)]], eps=0
    )


# -- the example's w direction: order 3, knots [0, 0, 0, 1/2, 1, 1, 1] -------
# Hand derivation (Cox-de Boor, t_0..t_6 = 0, 0, 0, 1/2, 1, 1, 1; 0/0 := 0):
#   order 1: M_{2,1} = 1 on [0, 1/2),  M_{3,1} = 1 on [1/2, 1]  (others vanish: empty spans)
#   order 2: M_{0,2} = 0
#            M_{1,2} = (t_3 - w)/(t_3 - t_2) M_{2,1}                    = 1 - 2w       on [0, 1/2)
#            M_{2,2} = (w - t_2)/(t_3 - t_2) M_{2,1} + (t_4 - w)/(t_4 - t_3) M_{3,1}
#                    = 2w on [0, 1/2),  2(1 - w) on [1/2, 1]
#            M_{3,2} = (w - t_3)/(t_4 - t_3) M_{3,1}                    = 2w - 1       on [1/2, 1]
#   order 3: M_{0,3} = (t_3 - w)/(t_3 - t_1) M_{1,2} = 2(1/2 - w)(1 - 2w)        = (1 - 2w)^2 on [0, 1/2)
#            M_{1,3} = (w - t_1)/(t_3 - t_1) M_{1,2} + (t_4 - w)/(t_4 - t_2) M_{2,2}
#                    = 2w(1 - 2w) + (1 - w) 2w = 4w - 6w^2   on [0, 1/2)
#                    = (1 - w) 2(1 - w)        = 2(1 - w)^2  on [1/2, 1]
#            M_{2,3} = (w - t_2)/(t_4 - t_2) M_{2,2} + (t_5 - w)/(t_5 - t_3) M_{3,2}
#                    = w 2w = 2w^2                                       on [0, 1/2)
#                    = w 2(1 - w) + 2(1 - w)(2w - 1) = -6w^2 + 8w - 2    on [1/2, 1]
#            M_{3,3} = (w - t_3)/(t_5 - t_3) M_{3,2} = 2(w - 1/2)(2w - 1) = (2w - 1)^2 on [1/2, 1]
#   check: on [0, 1/2): (1 - 2w)^2 + 4w - 6w^2 + 2w^2 = 1;
#          on [1/2, 1]: 2(1 - w)^2 - 6w^2 + 8w - 2 + (2w - 1)^2 = 1.
def w_basis_hand(w):
    if w < F(1, 2):
        return [(1 - 2 * w) ** 2, 4 * w - 6 * w**2, 2 * w**2, 0]
    return [0, 2 * (1 - w) ** 2, -6 * w**2 + 8 * w - 2, (2 * w - 1) ** 2]


def w_basis_hand_derivative(w):
    if w < F(1, 2):
        return [-4 * (1 - 2 * w), 4 - 12 * w, 4 * w, 0]
    return [0, -4 * (1 - w), -12 * w + 8, 4 * (2 * w - 1)]


# the same pieces as exact polynomial coefficients (constant term first), reused by the symbolic tests
W_PIECES_HAND = {
    (F(0), F(1, 2)): [[1, -4, 4], [0, 4, -6], [0, 0, 2], [0, 0, 0]],
    (F(1, 2), F(1)): [[0, 0, 0], [2, -4, 2], [-2, 8, -6], [1, -4, 4]],
}


def test_w_basis_knots():
    assert clamped_knots(4, 3).tolist() == [0, 0, 0, 0.5, 1, 1, 1]


def test_w_basis_matches_hand_derivation():
    knots = [0, 0, 0, 0.5, 1, 1, 1]
    _assert_matches(DYADIC, knots, 3, [w_basis_hand(w) for w in DYADIC])


def test_w_basis_derivative_matches_hand_derivation():
    # right-continuous at the interior knot w = 1/2, left limit at w = 1
    _assert_matches(
        DYADIC,
        [0, 0, 0, 0.5, 1, 1, 1],
        3,
        [w_basis_hand_derivative(w) for w in DYADIC],
        1,
        1e-14,
    )


def test_w_basis_pieces_agree_with_coefficients():
    for (a, b), coeffs in W_PIECES_HAND.items():
        for w in (a, (a + b) / 2, a + (b - a) / 4):
            assert [
                sum(c * w**p for p, c in enumerate(row)) for row in coeffs
            ] == w_basis_hand(w)


def test_w_basis_is_continuous_with_a_kink_at_the_interior_knot():
    # quadratic, simple interior knot: C^1 but not C^2 (degree - multiplicity = 1)
    h = F(1, 2)
    left = [(1 - 2 * h) ** 2, 4 * h - 6 * h**2, 2 * h**2, 0]
    assert left == w_basis_hand(h) == [0, F(1, 2), F(1, 2), 0]


# -- The NURBS Book (Piegl & Tiller, 2nd ed.), Examples 2.3 and 2.4 ----------
NURBS_BOOK_KNOTS = [
    0,
    0,
    0,
    1,
    2,
    3,
    4,
    4,
    5,
    5,
    5,
]  # degree 2 = order 3, 8 basis functions


def test_nurbs_book_example_values():
    # u = 5/2 lies in [u_4, u_5) = [2, 3): N_{2,2} = 1/8, N_{3,2} = 6/8, N_{4,2} = 1/8, all others 0
    row = [0, 0, F(1, 8), F(6, 8), F(1, 8), 0, 0, 0]
    _assert_matches([F(5, 2)], NURBS_BOOK_KNOTS, 3, [row], eps=0)
    assert find_spans([2.5], NURBS_BOOK_KNOTS, 3).tolist() == [4]


def test_nurbs_book_example_derivatives():
    # on [2, 3): N_{2,2} = (3 - u)^2 / 2, N_{3,2} = -11/2 + 5u - u^2, N_{4,2} = (u - 2)^2 / 2,
    # derivatives at 5/2: -(3 - u) = -1/2, 5 - 2u = 0, (u - 2) = 1/2 (the book's values)
    _assert_matches(
        [F(5, 2)],
        NURBS_BOOK_KNOTS,
        3,
        [[0, 0, F(-1, 2), 0, F(1, 2), 0, 0, 0]],
        derivative=1,
        eps=1e-15,
    )
    # second derivatives: 1, -2, 1
    _assert_matches(
        [F(5, 2)],
        NURBS_BOOK_KNOTS,
        3,
        [[0, 0, 1, -2, 1, 0, 0, 0]],
        derivative=2,
        eps=1e-14,
    )


def test_nurbs_book_double_knot_is_c0():
    # u = 4 is a double knot of a quadratic: N_{4,2} (support [2, 4]) ends there and
    # N_{5,2} = 1 at u = 4 (it interpolates, C^0): on [4, 5), N_{5,2} = (5 - u)^2.
    row = [0, 0, 0, 0, 0, 1, 0, 0]
    _assert_matches([4], NURBS_BOOK_KNOTS, 3, [row], eps=0)


# -- knot vectors ---------------------------------------------------------------
@pytest.mark.parametrize(
    "n_ctrl, order", [(1, 1), (4, 1), (4, 2), (4, 3), (4, 4), (7, 3), (9, 5)]
)
def test_clamped_knots_definition(n_ctrl, order):
    knots = clamped_knots(n_ctrl, order, domain=(-2, 6))
    interior = [-2 + 8 * F(r, n_ctrl - order + 1) for r in range(1, n_ctrl - order + 1)]
    expected = [-2] * order + interior + [6] * order
    np.testing.assert_allclose(knots, [float(v) for v in expected], rtol=0, atol=1e-15)
    assert knots.size == n_ctrl + order
    assert parameter_range(knots, order) == (-2.0, 6.0)


@pytest.mark.parametrize(
    "n_ctrl, order", [(1, 1), (4, 2), (4, 3), (4, 4), (7, 3), (9, 5)]
)
def test_uniform_knots_definition(n_ctrl, order):
    # Rogers' [0, 1, ..., n_ctrl + order - 1], mapped so that t_{order-1} -> 0 and t_{n_ctrl} -> 1
    knots = uniform_knots(n_ctrl, order)
    step = F(1, n_ctrl - order + 1)
    expected = [(r - (order - 1)) * step for r in range(n_ctrl + order)]
    np.testing.assert_allclose(knots, [float(v) for v in expected], rtol=0, atol=1e-15)
    assert parameter_range(knots, order) == (0.0, 1.0)


def test_rogers_w_knots_give_the_same_basis_on_a_scaled_parameter():
    # Rogers writes W = [0, 0, 0, 1, 2, 2, 2]: the same basis with w' = 2w
    w = np.linspace(0, 1, 17)
    np.testing.assert_allclose(
        basis_matrix(2 * w, [0, 0, 0, 1, 2, 2, 2], 3),
        basis_matrix(w, clamped_knots(4, 3), 3),
        rtol=0,
        atol=1e-15,
    )


def test_greville_definition():
    # averages of degree consecutive knots t_{i+1} .. t_{i+degree}
    assert greville([0, 0, 0, 0.5, 1, 1, 1], 3).tolist() == [0, 0.25, 0.75, 1]
    assert greville(clamped_knots(4, 4), 4).tolist() == [0, 1 / 3, 2 / 3, 1]
    assert greville(NURBS_BOOK_KNOTS, 3).tolist() == [0, 0.5, 1.5, 2.5, 3.5, 4, 4.5, 5]


def test_support_of_the_example_bases():
    # u: every cubic Bernstein function is supported on all of [0, 1]
    assert [support(clamped_knots(4, 4), 4, i) for i in range(4)] == [(0, 1)] * 4
    # w: M_0 on [0, 1/2], M_1 and M_2 on [0, 1], M_3 on [1/2, 1]  (from the hand pieces above)
    assert [support(clamped_knots(4, 3), 3, j) for j in range(4)] == [
        (0, 0.5),
        (0, 1),
        (0, 1),
        (0.5, 1),
    ]
    # NURBS Book: N_{i,2} lives on [u_i, u_{i+3}]
    assert support(NURBS_BOOK_KNOTS, 3, 4) == (2, 4)


def test_fraction_knots_are_accepted():
    knots = [F(0)] * 3 + [F(1, 2)] + [F(1)] * 3
    _assert_matches(DYADIC, knots, 3, [w_basis_hand(w) for w in DYADIC])
