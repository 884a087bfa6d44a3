"""The exact symbolic basis: against sympy's own B-splines, the numeric basis, and itself.

``sympy.bspline_basis_set`` is the independent reference for the
polynomials.  It uses closed intervals on every span, so the comparison is
made span by span: on each non-empty span the polynomial that is active at
the span's midpoint.
"""

from fractions import Fraction

import numpy as np
import pytest
import sympy
from conftest import F, params_in_range, random_knots, simple_net
from test_basis_exact import W_PIECES_HAND

from nblib import ControlNet, NBSplineSurface, basis_matrix, paper_example
from nblib.symbolic import (
    basis_latex,
    basis_pieces,
    coefficient_matrices,
    control_matrix,
    exact_knots,
    lambdify_basis,
    surface_polynomials,
    symbolic_basis,
    to_rational,
)

x = sympy.Symbol("x")

# (knots as given to nblib, the same knots written exactly for sympy, order)
KNOT_CASES = [
    (
        [0, 0, 0, 0.5, 1, 1, 1],
        ["0", "0", "0", "1/2", "1", "1", "1"],
        3,
    ),  # the example's w
    ([0, 0, 0, 0, 1, 1, 1, 1], ["0"] * 4 + ["1"] * 4, 4),  # the example's u (Bernstein)
    (
        [0, 0, 0, 0.1, 0.3, 0.3, 1, 1, 1],
        ["0", "0", "0", "1/10", "3/10", "3/10", "1", "1", "1"],
        3,
    ),  # floats, double knot
    (
        [F(0), F(0), F(1, 3), F(1, 3), F(2, 3), F(1), F(1)],
        ["0", "0", "1/3", "1/3", "2/3", "1", "1"],
        2,
    ),  # Fractions
    ([0, 1, 2, 3, 4, 5], [str(v) for v in range(6)], 3),  # uniform, unclamped
    (
        [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5],
        ["0", "0", "0", "1", "2", "3", "4", "4", "5", "5", "5"],
        3,
    ),  # NURBS Book
    (
        [-1, -1, 0.25, 0.25, 2, 2],
        ["-1", "-1", "1/4", "1/4", "2", "2"],
        2,
    ),  # C^-1 knot (multiplicity = order)
    ([0, 0.5, 1], ["0", "1/2", "1"], 1),  # order 1: indicator functions
]
IDS = [
    "w",
    "u-bernstein",
    "floats-0.1",
    "fractions",
    "unclamped",
    "nurbs-book",
    "discontinuous",
    "order1",
]


def active_polynomial(piecewise, point):
    """The expression of the first branch of ``piecewise`` whose condition holds at ``point``."""
    for expr, cond in piecewise.args:
        if cond == sympy.true or bool(cond.subs(x, point)):
            return expr
    raise AssertionError(f"no branch of {piecewise} holds at {point}")


def spans(exact, order):
    n_ctrl = len(exact) - order
    return [
        (exact[s], exact[s + 1])
        for s in range(order - 1, n_ctrl)
        if exact[s] < exact[s + 1]
    ]


@pytest.fixture(scope="module")
def sympy_reference():
    """sympy's bases, computed once per module (they are slow)."""
    return {
        case_id: sympy.bspline_basis_set(
            order - 1, [sympy.Rational(v) for v in exact], x
        )
        for case_id, (_, exact, order) in zip(IDS, KNOT_CASES)
    }


@pytest.mark.parametrize("knots, exact, order", KNOT_CASES, ids=IDS)
def test_symbolic_basis_equals_sympy_span_by_span(
    knots, exact, order, sympy_reference, request
):
    reference = sympy_reference[request.node.callspec.id]
    exact = [sympy.Rational(v) for v in exact]
    ours = symbolic_basis(knots, order, x)
    assert len(ours) == len(reference) == len(exact) - order
    for a, b in spans(exact, order):
        mid = (a + b) / 2
        for i, (mine, theirs) in enumerate(zip(ours, reference)):
            diff = sympy.expand(
                active_polynomial(mine, mid) - active_polynomial(theirs, mid)
            )
            assert diff == 0, (
                f"N_{i} on [{a}, {b}]: {active_polynomial(mine, mid)} != {active_polynomial(theirs, mid)}"
            )


@pytest.mark.parametrize("knots, exact, order", KNOT_CASES, ids=IDS)
def test_basis_pieces_cover_the_nonempty_spans(knots, exact, order):
    exact = [sympy.Rational(v) for v in exact]
    pieces = basis_pieces(knots, order, x)
    assert [p.interval for p in pieces] == spans(exact, order)
    for p in pieces:
        assert exact[p.span] == p.interval[0] and exact[p.span + 1] == p.interval[1]
        # exactly order functions are non-zero on a span: N_{s-order+1} .. N_s
        nonzero = [i for i, poly in enumerate(p.polynomials) if not poly.is_zero]
        assert set(nonzero) <= set(range(p.span - order + 1, p.span + 1))
        assert sum(p.polynomials).as_expr() == 1  # partition of unity, exactly


def test_example_w_pieces_equal_hand_derivation():
    w = sympy.Symbol("w")
    pieces = basis_pieces([0, 0, 0, 0.5, 1, 1, 1], 3, w)
    got = {
        (Fraction(str(p.interval[0])), Fraction(str(p.interval[1]))): [
            list(reversed(poly.all_coeffs())) + [0] * (3 - len(poly.all_coeffs()))
            if not poly.is_zero
            else [0, 0, 0]
            for poly in p.polynomials
        ]
        for p in pieces
    }
    assert got == W_PIECES_HAND


def test_example_u_basis_is_bernstein_exactly():
    u = sympy.Symbol("u")
    (piece,) = basis_pieces([0, 0, 0, 0, 1, 1, 1, 1], 4, u)
    for i, poly in enumerate(piece.polynomials):
        assert (
            sympy.expand(
                poly.as_expr() - sympy.binomial(3, i) * u**i * (1 - u) ** (3 - i)
            )
            == 0
        )


def test_float_knots_are_read_by_their_decimal_repr():
    assert exact_knots([0, 0, 0.1, 1, 1], 2) == tuple(
        sympy.Rational(v) for v in ("0", "0", "1/10", "1", "1")
    )
    assert to_rational(0.5) == sympy.Rational(1, 2)
    assert to_rational(0.1) == sympy.Rational(1, 10)
    assert to_rational(Fraction(2, 3)) == sympy.Rational(2, 3)
    assert to_rational(np.float64(0.3)) == sympy.Rational(3, 10)
    assert to_rational(np.int64(7)) == 7
    assert to_rational(sympy.Rational(5, 7)) == sympy.Rational(5, 7)


@pytest.mark.parametrize("knots, exact, order", KNOT_CASES, ids=IDS)
def test_symbolic_equals_numeric_at_and_between_knots(knots, exact, order):
    exact = [sympy.Rational(v) for v in exact]
    lo, hi = exact[order - 1], exact[len(exact) - order]
    inside = sorted({v for v in exact if lo <= v <= hi})
    points = inside + [
        a + (b - a) * sympy.Rational(r, 7)
        for a, b in zip(inside, inside[1:])
        for r in (1, 3, 6)
    ]
    numeric = basis_matrix([float(p) for p in points], [float(v) for v in exact], order)
    basis = symbolic_basis(knots, order, x)
    for a, point in enumerate(points):
        row = [float(f.subs(x, point)) for f in basis]
        np.testing.assert_allclose(
            numeric[a], row, rtol=0, atol=1e-14, err_msg=f"at x = {point}"
        )


@pytest.mark.parametrize("seed", range(6))
def test_lambdify_basis_agrees_with_basis_matrix(seed):
    rng = np.random.default_rng(seed)
    for _ in range(3):
        order = int(rng.integers(1, 6))
        knots = random_knots(rng, order + int(rng.integers(0, 6)), order)
        params = params_in_range(knots, order, n=40, rng=rng)
        np.testing.assert_allclose(
            lambdify_basis(knots, order)(params),
            basis_matrix(params, knots, order),
            rtol=0,
            atol=1e-12,
            err_msg=f"knots={knots.tolist()}, order={order}",
        )


@pytest.mark.parametrize("local", [False, True])
@pytest.mark.parametrize("knots, exact, order", KNOT_CASES, ids=IDS)
def test_coefficient_matrices_reproduce_the_polynomials(knots, exact, order, local):
    pieces = basis_pieces(knots, order, x)
    mats = coefficient_matrices(knots, order, x, local=local)
    assert [iv for iv, _ in mats] == [p.interval for p in pieces]
    for (a, b), C in mats:
        assert C.shape == (order, len(exact) - order)
        var = (x - a) / (b - a) if local else x
        powers = sympy.Matrix([[var**p for p in range(order)]])
        row = powers * C
        piece = next(p for p in pieces if p.interval == (a, b))
        for i, poly in enumerate(piece.polynomials):
            assert sympy.expand(row[0, i] - poly.as_expr()) == 0
        assert all(isinstance(c, sympy.Rational) for c in C)


def test_bernstein_coefficient_matrix_by_hand():
    # B_{i,3} = C(3,i) u^i (1-u)^(3-i): coefficients of 1, u, u^2, u^3 in the columns
    [(_, C)] = coefficient_matrices([0, 0, 0, 0, 1, 1, 1, 1], 4, x)
    assert C.tolist() == [[1, 0, 0, 0], [-3, 3, 0, 0], [3, -6, 3, 0], [-1, 3, -3, 1]]


def test_basis_latex_has_one_cases_block_per_function():
    text = basis_latex([0, 0, 0, 0.5, 1, 1, 1], 3, sympy.Symbol("w"), name="M")
    lines = text.splitlines()
    assert len(lines) == 4
    for j, line in enumerate(lines):
        assert line.startswith(f"M_{{{j},3}}(w)") and r"\begin{cases}" in line
    assert r"\frac{1}{2}" in text


def test_control_matrix_is_exact():
    assert control_matrix([[0.4, 0.7], [0.2, 1.0]]) == sympy.Matrix(
        [[sympy.Rational(2, 5), sympy.Rational(7, 10)], [sympy.Rational(1, 5), 1]]
    )


def _check_polynomials_against_evaluate(surface, fields, n=5):
    u, w = sympy.symbols("u w")
    (u0, u1), (w0, w1) = surface.range_u, surface.range_w
    us = [to_rational(v) for v in np.linspace(u0, u1, n)]
    ws = [to_rational(v) for v in np.linspace(w0, w1, n)]
    grid = surface.evaluate([float(v) for v in us], [float(v) for v in ws])
    for field in fields:
        polys = surface_polynomials(surface, field, u, w)
        for a, uu in enumerate(us):
            for b, ww in enumerate(ws):
                # the patch that holds (uu, ww): half-open spans, the last one closed
                key = next(
                    (iu, iw)
                    for (iu, iw) in polys
                    if iu[0] <= uu
                    and (uu < iu[1] or iu[1] == max(k[0][1] for k in polys))
                    and iw[0] <= ww
                    and (ww < iw[1] or iw[1] == max(k[1][1] for k in polys))
                )
                value = float(polys[key].subs({u: uu, w: ww}))
                scale = max(1.0, abs(value))
                assert abs(value - grid[field][a, b]) <= 1e-12 * scale, (field, uu, ww)


@pytest.mark.parametrize("variant", ["printed-y", "printed-label"])
def test_surface_polynomials_agree_with_evaluate_on_the_paper_example(variant):
    surface = NBSplineSurface(paper_example(variant), order_u=4, order_w=3)
    _check_polynomials_against_evaluate(
        surface, ("x", "y", "truth", "indeterminacy", "falsity")
    )


def test_surface_polynomials_agree_with_evaluate_custom_knots_and_weights():
    # short decimals keep the exact rationals small (and the test fast)
    def rounded(n_u, n_w, seed):
        net = simple_net(n_u, n_w, seed=seed)
        return ControlNet(
            **{
                f: np.round(net.field(f), 2)
                for f in ("x", "y", "truth", "indeterminacy", "falsity")
            }
        )

    plain = NBSplineSurface(
        rounded(4, 3, 3), 2, 2, knots_u=[0, 0, 0.25, 0.5, 1, 1], knots_w=[0, 1, 2, 3, 4]
    )
    _check_polynomials_against_evaluate(plain, ("x", "truth"))
    rational = NBSplineSurface(
        rounded(3, 3, 4), 3, 3, weights=np.arange(1, 10).reshape(3, 3) / 4
    )
    _check_polynomials_against_evaluate(rational, ("y", "falsity"), n=4)


def test_example_truth_polynomial_corners_are_the_control_values():
    net = paper_example()
    u, w = sympy.symbols("u w")
    polys = surface_polynomials(NBSplineSurface(net, 4, 3), "truth", u, w)
    half = sympy.Rational(1, 2)
    assert sorted(polys) == [((0, 1), (0, half)), ((0, 1), (half, 1))]
    left, right = polys[(0, 1), (0, half)], polys[(0, 1), (half, 1)]
    assert left.subs({u: 0, w: 0}) == to_rational(float(net.truth[0, 0]))
    assert left.subs({u: 1, w: 0}) == to_rational(float(net.truth[3, 0]))
    assert right.subs({u: 0, w: 1}) == to_rational(float(net.truth[0, 3]))
    assert right.subs({u: 1, w: 1}) == to_rational(float(net.truth[3, 3]))
    # the two patches join continuously along w = 1/2
    assert sympy.expand(left.subs(w, half) - right.subs(w, half)) == 0
    # and with continuous first derivative (quadratic, simple knot)
    assert (
        sympy.expand(
            sympy.diff(left, w).subs(w, half) - sympy.diff(right, w).subs(w, half)
        )
        == 0
    )


@pytest.mark.parametrize("knots, exact, order", KNOT_CASES, ids=IDS)
def test_continuity_across_interior_knots_is_degree_minus_multiplicity(
    knots, exact, order
):
    # A knot of multiplicity m joins the polynomial pieces with C^(degree - m) continuity:
    # derivatives 0 .. degree - m agree exactly, derivative degree - m + 1 jumps for some N_i.
    exact = [sympy.Rational(v) for v in exact]
    degree = order - 1
    pieces = basis_pieces(knots, order, x)
    for left, right in zip(pieces, pieces[1:]):
        v = left.interval[1]
        assert right.interval[0] == v
        m = exact.count(v)
        for d in range(0, degree - m + 1):
            for i, (pl, pr) in enumerate(zip(left.polynomials, right.polynomials)):
                assert sympy.diff(pl.as_expr(), x, d).subs(x, v) == sympy.diff(
                    pr.as_expr(), x, d
                ).subs(x, v), (v, i, d)
        d = degree - m + 1
        jumps = [
            sympy.diff(pl.as_expr(), x, d).subs(x, v)
            != sympy.diff(pr.as_expr(), x, d).subs(x, v)
            for pl, pr in zip(left.polynomials, right.polynomials)
        ]
        assert any(jumps), (v, d)


# -- unclamped knots: every function on its whole support, as sympy.bspline_basis_set -----------
@pytest.mark.parametrize(
    "knots, order",
    [
        ([0, 1, 2, 3, 4], 2),  # the example: x and 4 - x on the outer spans
        ([0, 1, 2, 3, 4, 5, 6], 3),  # uniform, quadratic
        ([0, 1, 2, 3, 4, 5, 6, 7, 8], 4),  # uniform, cubic
        ([0, 0.5, 2, 3, 3, 5, 6, 7], 3),  # non-uniform with a double interior knot
        ([-2, -1, 0, 0, 1, 1, 2], 2),  # negative knots, repeated knots
        ([0, 0, 0, 1, 2, 3, 3, 3], 3),  # clamped: unchanged
    ],
)
def test_symbolic_basis_matches_sympy_on_its_whole_support(knots, order):
    x = sympy.Symbol("x")
    ours = symbolic_basis(knots, order, x)
    exact = [
        sympy.Rational(repr(float(v))) if isinstance(v, float) else sympy.Integer(v)
        for v in knots
    ]
    ref = sympy.bspline_basis_set(order - 1, exact, x)
    assert len(ours) == len(ref) == len(knots) - order
    # compare at the midpoint and two inner points of every non-empty span of the knot vector,
    # and outside the support (0 there)
    points = [exact[0] - 1, exact[-1] + 1]
    for a, b in zip(exact[:-1], exact[1:]):
        if a != b:
            points += [a + (b - a) * sympy.Rational(k, 7) for k in (1, 3, 6)]
    for i, (mine, theirs) in enumerate(zip(ours, ref)):
        for p in points:
            assert mine.subs(x, p) == theirs.subs(x, p), (i, p)


@pytest.mark.parametrize("symbol", ["u", 1, None, 0.5])
def test_symbolic_basis_refuses_a_non_symbol(symbol):
    with pytest.raises(TypeError, match="symbol = .* is not a sympy Symbol"):
        symbolic_basis([0, 0, 1, 1], 2, symbol)
