r"""Exact symbolic B-spline basis functions with sympy, built span by span.

On each non-empty knot span ``[t_s, t_{s+1})`` exactly ``order`` basis
functions, ``N_{s-order+1}, ..., N_s``, are non-zero, and each is a
polynomial of degree ``order - 1``.  This module computes those polynomials
with exact rational arithmetic (the Cox–de Boor recursion restricted to one
span, in ``sympy.Poly`` over the rationals), then assembles them into
``Piecewise`` functions, coefficient matrices (the paper's step 3, "collect
the coefficients"), LaTeX, and a fast bridge back to numbers.

This is the only module of :mod:`nblib` that imports sympy.

Knots may be ints, :class:`fractions.Fraction`, sympy Rationals or floats;
a float is read by its shortest decimal repr, so ``0.5 -> 1/2`` and
``0.1 -> 1/10``.
"""

from __future__ import annotations

import numbers
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Any

import numpy as np
import sympy
from numpy.typing import ArrayLike, NDArray

from . import _checks
from ._frozen import Frozen, frozen
from .basis import as_params, find_spans
from .knots import validate_knots_for_order
from .neutrosophic import FIELDS, FieldName
from .surface import tensor_product

if TYPE_CHECKING:
    from .surface import NBSplineSurface

Interval = tuple[Any, Any]  # (start, end) of a knot span, exact sympy Rationals

__all__ = [
    "to_rational",
    "exact_knots",
    "BasisPiece",
    "basis_pieces",
    "symbolic_basis",
    "coefficient_matrices",
    "basis_latex",
    "lambdify_basis",
    "surface_polynomials",
    "control_matrix",
]


def to_rational(value: object, name: str = "value") -> sympy.Rational:
    """Exact sympy Rational for an int, Fraction, sympy Rational or float.

    Checked by the library's validation layer (:func:`nblib._checks.real`):
    bools, complex numbers, strings and ``None`` are a ``TypeError``, NaN and
    infinities a ``ValueError``, each naming ``name``.  A float is read by its
    shortest repr (``0.1 -> 1/10``); an exact irrational (``sqrt(2)``) is
    refused rather than rounded.

    Examples
    --------
    >>> to_rational(0.5), to_rational(0.1), to_rational(Fraction(2, 3))
    (1/2, 1/10, 2/3)
    >>> to_rational(float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: value = nan is not finite; expected a finite real number
    >>> to_rational(True, "knots[2]")
    Traceback (most recent call last):
    ...
    TypeError: knots[2] = True is not a real number (bool)
    """
    if isinstance(value, sympy.Rational):
        return value
    if isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_)):
        return sympy.Integer(int(value))  # exact, however large
    if isinstance(value, Fraction):
        return sympy.Rational(value.numerator, value.denominator)
    if isinstance(value, sympy.Basic) and not isinstance(value, sympy.Float):
        if getattr(value, "is_number", False) and getattr(
            value, "is_extended_real", False
        ):
            raise TypeError(
                f"{name} = {value} is not a rational number; give a Rational, a Fraction or a float"
            )
    return sympy.Rational(repr(_checks.real(value, name)))


def _check_symbol(symbol: object, name: str = "symbol") -> sympy.Symbol:
    """A sympy Symbol (a string or a number is a TypeError naming ``symbol``)."""
    if not isinstance(symbol, sympy.Symbol):
        raise TypeError(
            f"{name} = {symbol!r:.60} ({type(symbol).__name__}) is not a sympy Symbol; "
            "make one with sympy.Symbol('u')"
        )
    return symbol


def exact_knots(knots: Sequence[Any], order: int) -> tuple[sympy.Rational, ...]:
    """Validate a knot vector and return it as a tuple of exact Rationals.

    Examples
    --------
    >>> exact_knots([0, 0, 0, 0.5, 1, 1, 1], 3)
    (0, 0, 0, 1/2, 1, 1, 1)
    """
    order = _checks.integer(order, "order", minimum=1)
    if (
        knots is None
        or isinstance(knots, (str, bytes, set, frozenset, dict))
        or not hasattr(knots, "__len__")
    ):
        raise TypeError(
            f"knots must be a sequence of numbers, got {type(knots).__name__}"
        )
    exact = tuple(to_rational(v, f"knots[{i}]") for i, v in enumerate(knots))
    validate_knots_for_order([float(v) for v in exact], order)
    return exact


@frozen
class BasisPiece(Frozen):
    """The basis restricted to one non-empty knot span.

    Attributes
    ----------
    span : int
        Index ``s`` with the interval ``[knots[s], knots[s+1])``.
    interval : tuple of sympy.Rational
        ``(knots[s], knots[s+1])``.
    polynomials : tuple of sympy.Poly
        One polynomial per basis function (``n_ctrl`` of them); zero for the
        functions that vanish on this span.
    """

    span: int
    interval: Interval
    polynomials: tuple[sympy.Poly, ...]


def _fraction(value: sympy.Rational) -> Fraction:
    """A sympy Rational as a :class:`fractions.Fraction` (exact)."""
    return Fraction(int(value.p), int(value.q))


def _span_coefficients(
    t: Sequence[Fraction], s: int, order: int
) -> list[list[Fraction]]:
    """The ``order`` non-zero basis polynomials on span ``s`` as coefficient lists.

    Triangular Cox--de Boor on exact :class:`~fractions.Fraction` knots ``t``;
    each polynomial is a list of ``order`` coefficients, ascending powers.
    Python fractions instead of ``sympy.Poly`` arithmetic: the same exact
    numbers, many times faster.
    """
    polys = [[Fraction(1)] + [Fraction(0)] * (order - 1)]
    for j in range(1, order):
        saved = [Fraction(0)] * order
        new = []
        for r in range(j):
            inv = 1 / (t[s + r + 1] - t[s + 1 - j + r])  # > 0 on a non-empty span
            temp = [c * inv for c in polys[r]]
            # saved + (t_{s+r+1} - x) * temp, then saved = (x - t_{s+1-j+r}) * temp
            right, left = t[s + r + 1], t[s + 1 - j + r]
            nxt = [sv + right * c for sv, c in zip(saved, temp)]
            for p in range(1, order):
                nxt[p] -= temp[p - 1]
            new.append(nxt)
            saved = [-left * c for c in temp]
            for p in range(1, order):
                saved[p] += temp[p - 1]
        new.append(saved)
        polys = new
    return polys  # N_{s-order+1}, ..., N_s


def _pieces_coefficients(
    knots: Sequence[Any], order: int
) -> list[tuple[int, Interval, list[list[Fraction]]]]:
    """``[(span, (t_s, t_{s+1}) exact, [order coefficient lists])]`` over the non-empty spans."""
    t = exact_knots(knots, order)
    tf = [_fraction(v) for v in t]
    n_ctrl = len(t) - order
    return [
        (s, (t[s], t[s + 1]), _span_coefficients(tf, s, order))
        for s in range(order - 1, n_ctrl)
        if t[s] != t[s + 1]
    ]


def _support_pieces(knots: Sequence[Any], order: int) -> list[Any]:
    """Like :func:`_pieces_coefficients` but over every non-empty span of the knot vector.

    On an unclamped knot vector the supports reach beyond the parameter range
    (``[t_0, t_{n_ctrl + order}]`` against ``[t_{order-1}, t_{n_ctrl}]``).  The
    triangular scheme on span ``s`` reads the knots ``t_{s-order+1} .. t_{s+order}``;
    the vector is padded with ``order - 1`` copies of its end knots so it can run
    on the outer spans too (a basis function depends only on its own knots, so the
    padding changes no real function).  Returns ``[(span, interval, {i: coefficients})]``
    with only the real functions ``0 <= i < n_ctrl``.
    """
    t = exact_knots(knots, order)
    tf = [_fraction(v) for v in t]
    n_ctrl = len(t) - order
    pad = order - 1
    padded = [tf[0]] * pad + tf + [tf[-1]] * pad
    out = []
    for s in range(len(t) - 1):
        if t[s] == t[s + 1]:
            continue
        local = _span_coefficients(
            padded, s + pad, order
        )  # functions s - order + 1 .. s
        funcs = {
            s - order + 1 + r: c
            for r, c in enumerate(local)
            if 0 <= s - order + 1 + r < n_ctrl
        }
        out.append((s, (t[s], t[s + 1]), funcs))
    return out


def _poly(coeffs: Sequence[Fraction], x: sympy.Symbol) -> sympy.Poly:
    """Ascending Fraction coefficients as a ``sympy.Poly`` over QQ."""
    QQ = sympy.QQ
    return sympy.Poly.from_list(
        [QQ(c.numerator, c.denominator) for c in reversed(coeffs)], x, domain=QQ
    )


def basis_pieces(
    knots: Sequence[Any], order: int, symbol: sympy.Symbol
) -> list[BasisPiece]:
    """Exact basis polynomials on every non-empty span of the parameter range.

    Parameters
    ----------
    knots : sequence of numbers
        Knot vector of length ``n_ctrl + order``.
    order : int
        Order of the basis (``degree = order - 1``).
    symbol : sympy.Symbol
        The parameter.

    Returns
    -------
    list of BasisPiece

    Examples
    --------
    >>> w = sympy.Symbol("w")
    >>> pieces = basis_pieces([0, 0, 0, 0.5, 1, 1, 1], 3, w)
    >>> [p.interval for p in pieces]
    [(0, 1/2), (1/2, 1)]
    >>> [p.as_expr() for p in pieces[0].polynomials]
    [4*w**2 - 4*w + 1, -6*w**2 + 4*w, 2*w**2, 0]
    """
    symbol = _check_symbol(symbol)
    n_ctrl = len(knots) - order
    zero = sympy.Poly(0, symbol, domain="QQ")
    pieces = []
    for s, interval, local in _pieces_coefficients(knots, order):
        polys = [zero] * n_ctrl
        polys[s - order + 1 : s + 1] = [_poly(c, symbol) for c in local]
        pieces.append(BasisPiece(span=s, interval=interval, polynomials=tuple(polys)))
    return pieces


def symbolic_basis(
    knots: Sequence[Any], order: int, symbol: sympy.Symbol
) -> list[sympy.Piecewise]:
    """Exact B-spline basis functions as sympy ``Piecewise`` expressions.

    Each function ``N_i`` is given on every non-empty span of its whole
    support ``[t_i, t_{i+order}]`` -- also where the support reaches beyond
    the parameter range, as on unclamped knot vectors -- and is 0 outside it.
    Each span is half-open ``[t_s, t_{s+1})`` except the last span of the
    parameter range, which is closed so the basis sums to one at the right end
    of the range (as :func:`nblib.basis_matrix`), and the last span of the knot
    vector.  The polynomials equal those of :func:`sympy.bspline_basis_set`
    exactly (which uses closed intervals everywhere), and are computed span by
    span instead of through nested Piecewise products, which is much faster.

    Parameters
    ----------
    knots : sequence of int, Fraction, sympy.Rational or float
        Knot vector of length ``n_ctrl + order``.
    order : int
        Order (``degree = order - 1``).
    symbol : sympy.Symbol
        The parameter.

    Returns
    -------
    list of sympy.Piecewise
        ``n_ctrl`` functions; each is 0 outside its support.

    Examples
    --------
    >>> u = sympy.Symbol("u")
    >>> symbolic_basis([0, 0, 0, 0, 1, 1, 1, 1], 4, u)[1]
    Piecewise((3*u**3 - 6*u**2 + 3*u, (u >= 0) & (u <= 1)), (0, True))
    >>> sympy.factor(symbolic_basis([0, 0, 0, 0, 1, 1, 1, 1], 4, u)[1].args[0][0])
    3*u*(u - 1)**2

    On an unclamped knot vector the supports leave the parameter range [1, 3]:

    >>> symbolic_basis([0, 1, 2, 3, 4], 2, u)[0]
    Piecewise((u, (u >= 0) & (u < 1)), (2 - u, (u >= 1) & (u < 2)), (0, True))
    """
    symbol = _check_symbol(symbol)
    pieces = _support_pieces(knots, order)
    n_ctrl = len(knots) - order
    range_end = max(
        s for s, _, _ in pieces if s <= n_ctrl - 1
    )  # last non-empty span of the range
    last = pieces[-1][0]
    conditions = {}
    for s, (a, b), _ in pieces:
        closed = s in (range_end, last)
        conditions[s] = sympy.And(symbol >= a, symbol <= b if closed else symbol < b)
    result = []
    for i in range(n_ctrl):
        args = []
        for s, _, funcs in pieces:
            if i in funcs and any(funcs[i]):
                args.append((_poly(funcs[i], symbol).as_expr(), conditions[s]))
        args.append((sympy.Integer(0), True))
        # the conditions are intervals in increasing order (the closed end of the range shares
        # one point with the next span; the first match wins) and no polynomial is 0:
        # Piecewise's simplification has nothing to do
        result.append(sympy.Piecewise(*args, evaluate=False))
    return result


def coefficient_matrices(
    knots: Sequence[Any], order: int, symbol: sympy.Symbol, local: bool = False
) -> list[tuple[Interval, sympy.Matrix]]:
    """Coefficient matrix of the basis on every span ("collect the coefficients").

    On span ``s`` the row of basis values is ``[1, x, ..., x**degree] @ C_s``
    with ``C_s`` of shape ``(order, n_ctrl)``: ``C_s[p, i]`` is the coefficient
    of ``x**p`` in ``N_i``.  With ``local=True`` the powers are of the local
    variable ``(x - t_s) / (t_{s+1} - t_s)`` in ``[0, 1]``, which keeps
    floating-point evaluation accurate on fine knot vectors.

    Returns
    -------
    list of (interval, sympy.Matrix)

    Examples
    --------
    >>> u = sympy.Symbol("u")
    >>> [(iv, C)] = coefficient_matrices([0, 0, 0, 0, 1, 1, 1, 1], 4, u)
    >>> C
    Matrix([
    [ 1,  0,  0, 0],
    [-3,  3,  0, 0],
    [ 3, -6,  3, 0],
    [-1,  3, -3, 1]])
    """
    out = []
    s_local = sympy.Dummy("s")
    for piece in basis_pieces(knots, order, symbol):
        a, b = piece.interval
        cols = []
        for poly in piece.polynomials:
            if local:
                poly = sympy.Poly(
                    poly.as_expr().subs(symbol, a + (b - a) * s_local),
                    s_local,
                    domain="QQ",
                )
            coeffs = list(reversed(poly.all_coeffs())) if not poly.is_zero else []
            coeffs = coeffs + [0] * (order - len(coeffs))
            cols.append([sympy.Rational(c) for c in coeffs])
        out.append(((a, b), sympy.Matrix(cols).T))
    return out


def basis_latex(
    knots: Sequence[Any], order: int, symbol: sympy.Symbol, name: str = "N"
) -> str:
    r"""LaTeX for the whole basis, one ``cases`` block per function.

    Examples
    --------
    >>> w = sympy.Symbol("w")
    >>> print(basis_latex([0, 0, 1, 1], 2, w, name="M").splitlines()[0])
    M_{0,2}(w) &= \begin{cases} 1 - w & 0 \le w \le 1 \\ 0 & \text{otherwise} \end{cases} \\
    """
    lines = []
    pieces = basis_pieces(knots, order, symbol)
    last = len(pieces) - 1
    sym = sympy.latex(symbol)
    for i in range(len(knots) - order):
        rows = []
        for k, piece in enumerate(pieces):
            poly = piece.polynomials[i]
            if poly.is_zero:
                continue
            a, b = (sympy.latex(v) for v in piece.interval)
            rel = r"\le" if k == last else "<"
            expr = sympy.latex(poly.as_expr(), order="old")
            rows.append(rf"{expr} & {a} \le {sym} {rel} {b}")
        rows.append(r"0 & \text{otherwise}")
        body = r" \\ ".join(rows)
        lines.append(
            rf"{name}_{{{i},{order}}}({sym}) &= \begin{{cases}} {body} \end{{cases}} \\"
        )
    return "\n".join(lines)


def lambdify_basis(
    knots: Sequence[Any], order: int
) -> Callable[[ArrayLike], NDArray[np.float64]]:
    """Turn the exact basis into a fast numeric function ``params -> (len(params), n_ctrl)``.

    Each span's polynomials are evaluated in their local variable
    ``(x - t_s)/(t_{s+1} - t_s)`` with float coefficients rounded once from the
    exact rationals, so the result agrees with :func:`nblib.basis_matrix` to
    about machine precision even for long knot vectors.

    Examples
    --------
    >>> f = lambdify_basis([0, 0, 0, 0.5, 1, 1, 1], 3)
    >>> f([0.25, 1.0]).tolist()
    [[0.25, 0.625, 0.125, 0.0], [0.0, 0.0, 0.0, 1.0]]
    """
    t = exact_knots(knots, order)
    tf = np.array([float(v) for v in t])
    x = sympy.Dummy("x")
    mats = coefficient_matrices(t, order, x, local=True)
    n_ctrl = len(t) - order
    by_span = np.zeros((len(t), order, n_ctrl))
    for piece, (_, C) in zip(basis_pieces(t, order, x), mats):
        by_span[piece.span] = np.array(C.tolist(), dtype=float)

    def basis(params: ArrayLike) -> NDArray[np.float64]:
        p = as_params(params)
        spans = find_spans(p, tf, order)
        local = (p - tf[spans]) / (tf[spans + 1] - tf[spans])
        powers = local[:, None] ** np.arange(order)[None, :]
        return np.einsum("ap,api->ai", powers, by_span[spans])

    return basis


def control_matrix(values: ArrayLike) -> sympy.Matrix:
    """A 2-D array of floats as an exact sympy Matrix (each float by its repr).

    Examples
    --------
    >>> control_matrix([[0.4, 0.7], [0.2, 1.0]])
    Matrix([
    [2/5, 7/10],
    [1/5,    1]])
    """
    arr = np.asarray(values, dtype=float)
    return sympy.Matrix(
        [
            [to_rational(arr[i, j], f"P[{i}, {j}]") for j in range(arr.shape[1])]
            for i in range(arr.shape[0])
        ]
    )


def surface_polynomials(
    surface: NBSplineSurface, membership: FieldName, u: sympy.Symbol, w: sympy.Symbol
) -> dict[tuple[Interval, Interval], sympy.Expr]:
    """Exact polynomial of one coordinate or membership surface on every patch.

    On the patch ``span_u x span_w`` the surface is
    ``N(u) P M(w)^T`` with the span's basis polynomials -- the same
    :func:`nblib.surface.tensor_product` the numeric path uses.  For a
    rational (weighted) surface the result is the quotient of two such
    products.

    Parameters
    ----------
    surface : NBSplineSurface
    membership : {"x", "y", "truth", "indeterminacy", "falsity"}
    u, w : sympy.Symbol

    Returns
    -------
    dict
        ``{(interval_u, interval_w): sympy expression}``.

    Examples
    --------
    >>> from nblib import NBSplineSurface, paper_example
    >>> u, w = sympy.symbols("u w")
    >>> polys = surface_polynomials(NBSplineSurface(paper_example(), 4, 3), "truth", u, w)
    >>> sorted(polys)
    [((0, 1), (0, 1/2)), ((0, 1), (1/2, 1))]
    >>> half = sympy.Rational(1, 2)
    >>> polys[(0, 1), (0, half)].subs({u: 0, w: 0})   # the corner P_00
    2/5
    """
    from .surface import NBSplineSurface

    if not isinstance(surface, NBSplineSurface):
        raise TypeError(
            f"surface must be an NBSplineSurface, got {type(surface).__name__}"
        )
    _checks.choice(membership, "membership", FIELDS)
    u, w = _check_symbol(u, "u"), _check_symbol(w, "w")
    # On a patch the surface is sum_{p,q} C[p, q] u^p w^q with C = A_u P_patch A_w^T, where
    # A_u[p, r] is the coefficient of u^p in the r-th non-zero basis function of the span:
    # the same tensor_product, on exact Fractions (the expanded polynomial of N(u) P M(w)^T).
    P = _fraction_array(getattr(surface.net, membership), "P")
    W = None if surface.weights is None else _fraction_array(surface.weights, "weights")
    if W is not None:
        P = W * P
    order_u, order_w = surface.order_u, surface.order_w
    pieces_w = [
        (t, iv, np.array(c, dtype=object).T)
        for t, iv, c in _pieces_coefficients(surface.knots_w, order_w)
    ]
    out = {}
    for s, interval_u, coeffs_u in _pieces_coefficients(surface.knots_u, order_u):
        A_u = np.array(coeffs_u, dtype=object).T  # (power, function)
        rows = slice(s - order_u + 1, s + 1)
        for t, interval_w, A_w in pieces_w:
            cols = slice(t - order_w + 1, t + 1)
            expr = _poly2(tensor_product(A_u, P[rows, cols], A_w), u, w)
            if W is not None:
                expr = expr / _poly2(tensor_product(A_u, W[rows, cols], A_w), u, w)
            out[(interval_u, interval_w)] = expr
    return out


def _fraction_array(values: ArrayLike, name: str) -> NDArray[np.object_]:
    """A 2-D float array as an object array of exact Fractions (each float by its repr)."""
    arr = np.asarray(values, dtype=float)
    out = np.empty(arr.shape, dtype=object)
    for (i, j), v in np.ndenumerate(arr):
        out[i, j] = _fraction(to_rational(v, f"{name}[{i}, {j}]"))
    return out


def _poly2(C: NDArray[np.object_], u: sympy.Symbol, w: sympy.Symbol) -> sympy.Expr:
    """``sum C[p, q] u**p w**q`` (exact) as an expanded sympy expression."""
    QQ = sympy.QQ
    terms = {
        (p, q): QQ(c.numerator, c.denominator) for (p, q), c in np.ndenumerate(C) if c
    }
    return sympy.Poly.from_dict(terms or {(0, 0): QQ(0)}, u, w, domain=QQ).as_expr()
