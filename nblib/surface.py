r"""The neutrosophic B-spline surface (NB-sSA), equations (9) and (12)–(16).

For every field ``f`` of the control net -- the coordinates ``x``, ``y`` and
the memberships ``truth``, ``indeterminacy``, ``falsity`` --

.. math:: S_f(u, w) = \sum_{i=0}^{n}\sum_{j=0}^{m} P^f_{ij}\, N_{i,k}(u)\, M_{j,l}(w).

On a grid of parameters this is one matrix product, ``N @ P @ M.T`` with
``N[a, i] = N_{i,k}(u_a)`` and ``M[b, j] = M_{j,l}(w_b)``.  The paper writes
the same thing as ``BsS = N^T P M`` (equation (16)) because it stores the
basis values as *columns*: its ``N`` is our ``N.T``.

With positive ``weights`` the surface becomes rational (NURBS):
``S_f = (N (W*P_f) M^T) / (N W M^T)``; all-ones weights give exactly the
B-spline surface.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from . import _checks, _spline
from ._frozen import Frozen, frozen
from ._kernels import (
    basis_matrix_fast,
    find_spans_fast,
    range_fast,
    span_band,
    span_values,
)
from ._results import MembershipPoints, SurfaceGrid, SurfacePoints
from .basis import support
from .curve import ControlPolygon, NBSplineCurve
from .knots import resolve_knots
from .neutrosophic import FIELDS, ControlNet
from .refine import clean_memberships, elevate_degree_net, insert_knot_net

__all__ = [
    "NBSplineSurface",
    "SurfaceGrid",
    "SurfacePoints",
    "MembershipPoints",
    "MatrixForm",
    "tensor_product",
    "isocurve",
    "MEMBERSHIPS",
]

MEMBERSHIPS = FIELDS  # every field of the net is evaluated the same way


def tensor_product(N: Any, P: Any, M: Any) -> Any:
    """``N @ P @ M.T``: the one definition of equation (16), numeric or symbolic.

    Works for numpy arrays and for sympy matrices alike (the symbolic path in
    :mod:`nblib.symbolic` calls this same function).

    Examples
    --------
    >>> import numpy as np
    >>> tensor_product(np.array([[0.5, 0.5]]), np.array([[1.0, 2.0], [3.0, 4.0]]), np.array([[1.0, 0.0]]))
    array([[2.]])
    """
    return N @ P @ M.T


@frozen(eq=False)
class MatrixForm(Frozen):
    """The pieces of equation (16) for one field: ``value = N @ P @ M.T``.

    ``N`` is ``(len(u), n+1)``, ``P`` is ``(n+1, m+1)``, ``M`` is
    ``(len(w), m+1)``; the paper's ``N^T P M`` uses the transposes of our
    ``N`` and ``M``.  For a rational surface ``weights`` is set and the value
    is ``(N (W*P) M^T) / (N W M^T)``.
    """

    N: np.ndarray
    P: np.ndarray
    M: np.ndarray
    field: str
    weights: np.ndarray | None = None

    @property
    def value(self) -> np.ndarray:
        """The surface values on the grid."""
        if self.weights is None:
            return tensor_product(self.N, self.P, self.M)
        w = self.weights / np.max(
            self.weights
        )  # the quotient is scale-free; this keeps W*P finite
        return tensor_product(self.N, w * self.P, self.M) / tensor_product(
            self.N, w, self.M
        )


@frozen(eq=False, repr=False)
class NBSplineSurface(Frozen):
    """A neutrosophic B-spline (optionally rational) surface over a control net.

    Parameters
    ----------
    net : ControlNet
        The neutrosophic control net, shape ``(n+1, m+1)``.
    order_u, order_w : int
        Orders ``k`` and ``l`` (``degree = order - 1``), at most the number of
        control points in that direction.
    knots_u, knots_w : array_like or {"clamped", "uniform"}, optional
        Knot vectors; default clamped uniform on [0, 1].
    weights : array_like, shape (n+1, m+1), optional
        Positive weights for a rational (NURBS) surface; ``None`` is the
        B-spline surface.  Equal weights (e.g. all ones) cancel, so they are
        stored as ``None`` and give exactly the B-spline surface.

    A surface is immutable (:mod:`nblib._frozen`, like every result type):
    its attributes cannot be set after construction (``AttributeError``) and
    its arrays are read-only; build a new surface (e.g. with
    :meth:`with_net`) instead.  ``copy`` and ``pickle`` go through the
    constructor.

    Examples
    --------
    The paper's worked example (orders 4 and 3):

    >>> from nblib import paper_example
    >>> s = NBSplineSurface(paper_example(), order_u=4, order_w=3)
    >>> s.knots_w.tolist()
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    >>> g = s.evaluate([0.0, 1.0], [0.0, 1.0])
    >>> g.truth.tolist()    # the corners are interpolated (clamped knots)
    [[0.4, 0.6], [0.7, 0.7]]
    """

    net: ControlNet
    order_u: int
    order_w: int
    knots_u: Any = None
    knots_w: Any = None
    weights: Any = None

    def __post_init__(self) -> None:
        net = self.net
        if not isinstance(net, ControlNet):
            raise TypeError(f"net must be a ControlNet, got {type(net).__name__}")
        n_u, n_w = net.shape
        order_u, _ = _checks.order(self.order_u, n_u, "order_u", along="u")
        order_w, _ = _checks.order(self.order_w, n_w, "order_w", along="w")
        checked = {
            "order_u": order_u,
            "order_w": order_w,
            "knots_u": resolve_knots(self.knots_u, n_u, order_u, name="knots_u"),
            "knots_w": resolve_knots(self.knots_w, n_w, order_w, name="knots_w"),
            "weights": _spline.weights(self.weights, net.shape),
        }
        for name, value in checked.items():
            object.__setattr__(self, name, value)
        super().__post_init__()  # freezes the arrays

    @property
    def degree_u(self) -> int:
        """Degree in u, ``order_u - 1``."""
        return self.order_u - 1

    @property
    def degree_w(self) -> int:
        """Degree in w, ``order_w - 1``."""
        return self.order_w - 1

    @property
    def range_u(self) -> tuple[float, float]:
        """Parameter range in u on which the basis sums to one."""
        return range_fast(self.knots_u, self.order_u)

    @property
    def range_w(self) -> tuple[float, float]:
        """Parameter range in w."""
        return range_fast(self.knots_w, self.order_w)

    def with_net(self, net: ControlNet) -> NBSplineSurface:
        """The same surface definition (orders, knots, weights) on another net."""
        return NBSplineSurface(
            net, self.order_u, self.order_w, self.knots_u, self.knots_w, self.weights
        )

    def params(
        self, n_u: int = 41, n_w: int | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Equally spaced parameters over both ranges, ``(u, w)``."""
        n_u = _checks.integer(n_u, "n_u", minimum=1, maximum=_checks.MAX_CTRL)
        n_w = (
            n_u
            if n_w is None
            else _checks.integer(n_w, "n_w", minimum=1, maximum=_checks.MAX_CTRL)
        )
        return np.linspace(*self.range_u, n_u), np.linspace(*self.range_w, n_w)

    def _check_derivatives(self, du, dw):
        """``du``/``dw`` must be integers ``0 <= d <= degree`` in their direction (errors name them)."""
        for name, d, order in (("du", du, self.order_u), ("dw", dw, self.order_w)):
            d = _checks.integer(d, name)
            if not 0 <= d <= order - 1:
                raise ValueError(
                    f"{name} = {d}; expected 0 <= {name} <= degree_{name[1]} = {order - 1}"
                )

    def basis(
        self, u: ArrayLike, w: ArrayLike, du: int = 0, dw: int = 0
    ) -> tuple[np.ndarray, np.ndarray]:
        """The basis matrices ``(N, M)`` at ``u`` and ``w`` (derivative orders ``du``, ``dw``)."""
        self._check_derivatives(du, dw)
        u, w = self._checked_params(u, w)
        N = basis_matrix_fast(u, self.knots_u, self.order_u, int(du))
        M = basis_matrix_fast(w, self.knots_w, self.order_w, int(dw))
        return N, M

    def _checked_params(
        self, u: ArrayLike, w: ArrayLike
    ) -> tuple[np.ndarray, np.ndarray]:
        """``u``, ``w`` as float arrays inside the ranges (the knots were checked at construction)."""
        return _spline.params(u, "u", *self.range_u), _spline.params(
            w, "w", *self.range_w
        )

    def matrix_form(
        self, u: ArrayLike, w: ArrayLike, field: str = "truth"
    ) -> MatrixForm:
        """``N``, ``P``, ``M`` of equation (16) for one field, on the grid ``u x w``.

        Examples
        --------
        >>> from nblib import paper_example
        >>> mf = NBSplineSurface(paper_example(), 4, 3).matrix_form([0.5], [0.25], "truth")
        >>> mf.N.shape, mf.P.shape, mf.M.shape
        ((1, 4), (4, 4), (1, 4))
        """
        _checks.choice(field, "field", MEMBERSHIPS)
        N, M = self.basis(u, w)
        return MatrixForm(
            N=N,
            P=np.asarray(self.net.field(field)),
            M=M,
            field=field,
            weights=self.weights,
        )

    def evaluate(
        self, u: ArrayLike, w: ArrayLike, du: int = 0, dw: int = 0
    ) -> SurfaceGrid:
        """All five fields on the tensor grid ``u x w``.

        Parameters
        ----------
        u, w : array_like
            Parameters inside :attr:`range_u` and :attr:`range_w`.
        du, dw : int, optional
            Partial derivative orders (B-spline surfaces only).

        Returns
        -------
        SurfaceGrid
            ``x, y, truth, indeterminacy, falsity``, each of shape ``(len(u), len(w))``.
        """
        self._check_derivatives(du, dw)
        u, w = self._checked_params(u, w)
        du, dw = int(du), int(dw)
        if self.weights is not None and (du or dw):
            raise ValueError(
                "derivatives of a rational (weighted) surface are not provided; use weights=None"
            )
        # Span-local evaluation of all fields together, equal to the dense N @ P @ M.T up to
        # rounding: B = P @ M.T for every field, then each block of u-parameters in one knot
        # span multiplies only the `order_u` rows of B its basis functions touch.
        Nv, first_u, Mv, first_w = self._bands(u, w, du, dw)
        stack = self._stacked_fields()
        with np.errstate(
            over="ignore", invalid="ignore"
        ):  # overflow is reported just below
            B = _basis_times_fields(Mv, first_w, stack)  # (fields, n_u, len(w))
            out = _rows_times_band(Nv, first_u, B, rational=self.weights is not None)
        if du or dw or _near_overflow(stack):
            _check_finite(out, "evaluate")
        return SurfaceGrid._adopt(u=u, w=w, **dict(zip(FIELDS, out)))

    def evaluate_at(self, u: ArrayLike, w: ArrayLike) -> SurfacePoints:
        """All five fields at paired parameters ``(u[a], w[a])``, a :class:`SurfacePoints`.

        Arrays of shape ``(len(u),)``, read as ``values.truth`` or ``values["truth"]``.
        """
        u, w = self._checked_params(u, w)
        if u.shape != w.shape:
            raise ValueError(
                f"u and w must have the same length, got {u.size} and {w.size}"
            )
        Nv, first_u, Mv, first_w = self._bands(u, w)
        stack = self._stacked_fields()
        with np.errstate(
            over="ignore", invalid="ignore"
        ):  # overflow is reported just below
            out = _paired_sum(
                Nv, first_u, Mv, first_w, stack, rational=self.weights is not None
            )
        if _near_overflow(stack):
            _check_finite(out, "evaluate_at")
        return SurfacePoints._adopt(u=u, w=w, **dict(zip(FIELDS, out)))

    def _bands(self, u, w, du=0, dw=0):
        """Span-local bases: ``(Nv, first_u, Mv, first_w)``, ``Nv[a, r] = N_{first_u[a] + r}(u[a])``.

        Unchecked: ``u`` and ``w`` are float arrays inside the ranges
        (:meth:`_checked_params`), the knots were checked at construction.
        """
        out = []
        for t, knots, order, d in (
            (u, self.knots_u, self.order_u, du),
            (w, self.knots_w, self.order_w, dw),
        ):
            spans = find_spans_fast(t, knots, order)
            if d:  # derivatives are rare: the band of the dense matrix
                values = span_band(t, knots, spans, order, d)
            else:
                values = span_values(t, knots, spans, order)
            out += [values, spans - (order - 1)]
        return tuple(out)

    def _stacked_fields(self):
        """Control values of every field as one ``(5, n+1, m+1)`` array; rational: ``W*P_f`` then ``W``."""
        fields = [np.asarray(self.net.field(f)) for f in FIELDS]
        if self.weights is None:
            return np.stack(fields)
        w = self.weights / np.max(
            self.weights
        )  # scale-free quotient; keeps W*P finite for huge weights
        return np.stack([w * p for p in fields] + [w])

    def influence(
        self, i: int, j: int
    ) -> tuple[tuple[float, float], tuple[float, float]]:
        """Parameter rectangle ``((u0, u1), (w0, w1))`` where control point ``P_ij`` acts.

        Outside it the surface does not depend on ``P_ij`` (local support).

        Examples
        --------
        >>> from nblib import paper_example
        >>> NBSplineSurface(paper_example(), 4, 3).influence(0, 0)
        ((0.0, 1.0), (0.0, 0.5))
        """
        i = _checks.index(i, "i", self.net.shape[0])
        j = _checks.index(j, "j", self.net.shape[1])
        return support(self.knots_u, self.order_u, i), support(
            self.knots_w, self.order_w, j
        )

    def __repr__(self) -> str:
        kind = "rational " if self.weights is not None else ""
        return (
            f"NBSplineSurface({kind}net {self.net.shape}, order_u={self.order_u}, order_w={self.order_w}, "
            f"knots_u={self.knots_u.tolist()}, knots_w={self.knots_w.tolist()})"
        )

    # -- refinement and isocurves: thin wrappers over nblib.refine and nblib.curve --------
    def _refined(self, direction, new, order_raise=0):
        """The surface rebuilt from a :class:`nblib.refine.NetRefinement` of ``direction``."""
        if direction == "u":
            return NBSplineSurface(
                new.net,
                self.order_u + order_raise,
                self.order_w,
                new.knots,
                self.knots_w,
                new.weights,
            )
        return NBSplineSurface(
            new.net,
            self.order_u,
            self.order_w + order_raise,
            self.knots_u,
            new.knots,
            new.weights,
        )

    def insert_knot(
        self, value: float, direction: str = "u", times: int = 1
    ) -> NBSplineSurface:
        """The same surface with the knot ``value`` inserted ``times`` times in ``direction`` ("u" or "w").

        Boehm's algorithm on every row of the net (rational: in homogeneous
        form).  The new control memberships are convex combinations of the old
        ones.  A value outside the range, or a multiplicity above the order,
        is a ``ValueError``.

        Examples
        --------
        >>> from nblib import paper_example
        >>> s = NBSplineSurface(paper_example(), 4, 3)
        >>> finer = s.insert_knot(0.5, direction="u")
        >>> finer.net.shape, finer.knots_u.tolist()
        ((5, 4), [0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0])
        >>> bool(np.allclose(finer.evaluate([0.3], [0.7]).truth, s.evaluate([0.3], [0.7]).truth))
        True
        """
        direction = _checks.choice(direction, "direction", ("u", "w"))
        knots, order = (
            (self.knots_u, self.order_u)
            if direction == "u"
            else (self.knots_w, self.order_w)
        )
        return self._refined(
            direction,
            insert_knot_net(
                self.net,
                knots,
                order,
                direction,
                value,
                times,
                self.weights,
                name="value",
            ),
        )

    def elevate_degree(self, direction: str = "u", times: int = 1) -> NBSplineSurface:
        """The same surface with ``order_u`` (or ``order_w``) raised by ``times``.

        Each distinct knot of that direction is repeated ``times`` more often;
        the new control memberships are convex combinations of the old ones.

        Examples
        --------
        >>> from nblib import paper_example
        >>> s = NBSplineSurface(paper_example(), 4, 3)
        >>> higher = s.elevate_degree(direction="w")
        >>> higher.order_w, higher.net.shape, higher.knots_w.tolist()
        (4, (4, 6), [0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0])
        >>> bool(np.allclose(higher.evaluate([0.3], [0.7]).truth, s.evaluate([0.3], [0.7]).truth))
        True
        """
        direction = _checks.choice(direction, "direction", ("u", "w"))
        times = _checks.integer(times, "times", minimum=1)
        knots, order = (
            (self.knots_u, self.order_u)
            if direction == "u"
            else (self.knots_w, self.order_w)
        )
        return self._refined(
            direction,
            elevate_degree_net(self.net, knots, order, direction, times, self.weights),
            order_raise=times,
        )

    def isocurve(self, u: float | None = None, w: float | None = None) -> NBSplineCurve:
        """The curve on the surface at a fixed ``u`` (a curve in w) or a fixed ``w`` (a curve in u).

        Give exactly one of ``u``, ``w``.  At fixed ``u`` the control polygon
        is ``Q_j = sum_i N_i(u) P_ij`` with the knots and order of w (see
        :func:`isocurve`).

        Examples
        --------
        >>> from nblib import paper_example
        >>> s = NBSplineSurface(paper_example(), 4, 3)
        >>> c = s.isocurve(w=0.25)
        >>> c.order, len(c.polygon)
        (4, 4)
        >>> bool(np.allclose(c.evaluate([0.6]).falsity, s.evaluate([0.6], [0.25]).falsity[:, 0]))
        True
        """
        return isocurve(self, u=u, w=w)


def isocurve(
    surface: NBSplineSurface, u: float | None = None, w: float | None = None
) -> NBSplineCurve:
    r"""The curve on a surface at a fixed ``u`` (a curve in w) or a fixed ``w`` (a curve in u).

    At fixed ``u`` the surface is :math:`\sum_j \big(\sum_i N_i(u) P_{ij}\big) M_j(w)`:
    a curve with the control polygon :math:`Q_j = \sum_i N_i(u) P_{ij}`
    (convex combinations of the net's columns), the knots and order of w.
    Rational surfaces: :math:`\omega_j = \sum_i N_i(u) w_{ij}` and
    :math:`Q_j = \sum_i N_i(u) w_{ij} P_{ij} / \omega_j`.

    Examples
    --------
    >>> from nblib import paper_example
    >>> s = NBSplineSurface(paper_example(), order_u=4, order_w=3)
    >>> c = isocurve(s, u=0.5)
    >>> c.order, c.knots.tolist()
    (3, [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0])
    >>> bool(np.allclose(c.evaluate([0.2, 0.9]).truth, s.evaluate([0.5], [0.2, 0.9]).truth[0]))
    True
    """
    if not isinstance(surface, NBSplineSurface):
        raise TypeError(
            f"surface must be an NBSplineSurface, got {type(surface).__name__}"
        )
    if (u is None) == (w is None):
        raise ValueError(f"give exactly one of u, w (got u = {u!r:.40}, w = {w!r:.40})")
    fixed_u = u is not None
    name = "u" if fixed_u else "w"
    value = _checks.real(u if fixed_u else w, name)
    lo, hi = surface.range_u if fixed_u else surface.range_w
    if not lo <= value <= hi:
        raise ValueError(
            f"{name} = {value!r} is outside the parameter range [{lo!r}, {hi!r}]"
        )
    N, M = (
        surface.basis([value], [surface.range_w[0]])
        if fixed_u
        else surface.basis([surface.range_u[0]], [value])
    )
    row = N[0] if fixed_u else M[0]  # the basis values at the fixed parameter

    def combine(P):  # sum over the fixed direction's index
        P = np.asarray(P, dtype=np.float64)
        return row @ P if fixed_u else P @ row

    weights = surface.weights
    if weights is None:
        columns = {f: combine(surface.net.field(f)) for f in FIELDS}
        new_weights = None
    else:
        W = np.asarray(weights, dtype=np.float64) / np.max(weights)
        new_weights = combine(W)
        columns = {
            f: combine(W * np.asarray(surface.net.field(f))) / new_weights
            for f in FIELDS
        }
    polygon = ControlPolygon(**clean_memberships(columns))
    if fixed_u:
        return NBSplineCurve(polygon, surface.order_w, surface.knots_w, new_weights)
    return NBSplineCurve(polygon, surface.order_u, surface.knots_u, new_weights)


def _near_overflow(stack):
    """Whether the values (not derivatives) of a surface with these control values could overflow.

    A value is a convex combination of the control values (rational: of ``W*P / W``
    with the weights scaled to at most 1), so it can only leave the float range by
    rounding when a control value is within a factor ~1e8 of the largest float; then
    (and for derivatives) the result is checked, otherwise the check is skipped.
    """
    return bool(np.abs(stack).max(initial=0.0) > 1e300)


def _check_finite(arrays, where):
    _spline.check_finite(
        arrays,
        where,
        "largest control value too close to 1.8e308 for this derivative/weighting); rescale the control net",
    )


# ---------------------------------------------------------------------------
# Span-local (banded) evaluation.  A basis row has at most `order` non-zeros,
# ``Nv[a] = N[a, first[a] : first[a] + order]``.  Rows are processed in blocks;
# a block only needs the columns ``lo .. hi`` of ``N`` that its rows touch
# (``hi - lo = order`` when the block lies in one knot span), so a product
# with ``P`` costs ``O(rows * order)`` instead of ``O(rows * n_ctrl)`` for
# sorted parameters, and no more than the dense product for unsorted ones.

_MAX_BLOCK_ROWS = (
    32  # measured best for wide outputs (one field's block stays in L2) ...
)
_MAX_BLOCK_BYTES = (
    1 << 18
)  # ... narrow outputs may take more rows, up to this many bytes per block
_MERGE_BELOW = (
    8192  # a span's block with fewer outputs than this is merged with its neighbours
)
_COLUMN_BLOCK = 128  # parameters per block for the small product P @ M.T


def _scatter_band(values, first, n_ctrl, lo=0):
    """Dense ``(len(values), n_ctrl)`` matrix from a band, columns shifted by ``-lo``."""
    dense = np.zeros((values.shape[0], n_ctrl))
    if values.shape[0]:
        cols = (first - lo)[:, None] + np.arange(values.shape[1])
        np.put_along_axis(dense, cols, values, axis=1)
    return dense


def _blocks(first, order, size):
    """``(a0, a1, lo, hi, scatter)``: rows ``a0:a1`` touch columns ``lo:hi``; ``scatter``
    is False when all rows share one span (then the band itself is the block's matrix)."""
    for a0 in range(0, first.size, size):
        a1 = min(a0 + size, first.size)
        seg = first[a0:a1]
        lo, hi = int(seg.min()), int(seg.max()) + order
        yield a0, a1, lo, hi, hi - lo > order


def _span_blocks(first, order, size, n_cols):
    """Blocks like :func:`_blocks` for sorted ``first``, cut at span boundaries.

    A span's rows go in blocks of at most ``size`` rows that need no scatter;
    spans too small to be worth a call of their own (fewer than
    ``_MERGE_BELOW`` outputs) are merged with their neighbours into blocks of
    about that many outputs (each merged span widens the block by one column).
    """
    breaks = (np.flatnonzero(first[1:] != first[:-1]) + 1).tolist()
    starts, ends = [0, *breaks], [*breaks, first.size]
    small = max(1, _MERGE_BELOW // max(n_cols, 1))
    i = 0
    while i < len(starts):
        a0, a1 = starts[i], ends[i]
        lo = int(first[a0])
        if a1 - a0 >= small:
            for b0 in range(a0, a1, size):
                yield b0, min(b0 + size, a1), lo, lo + order, False
            i += 1
            continue
        j = i
        while (
            j + 1 < len(starts)
            and ends[j + 1] - a0 <= small
            and ends[j + 1] - starts[j + 1] < small
        ):
            j += 1
        yield a0, ends[j], lo, int(first[ends[j] - 1]) + order, j > i
        i = j + 1


def _basis_times_fields(Mv, first_w, stack):
    """``B[f] = P_f @ M.T`` for every field, ``(n_fields, n_u, len(Mv))``, from the band of ``M``.

    All fields in one 2-D product per block of parameters; a block only
    multiplies the columns of ``P`` its parameters touch.  Small nets: one
    dense product.
    """
    n_fields, n_u, n_w = stack.shape
    n_cols, order = Mv.shape
    P2 = stack.reshape(n_fields * n_u, n_w)
    M = _scatter_band(Mv, first_w, n_w)
    if n_w <= 4 * order:
        return (P2 @ M.T).reshape(n_fields, n_u, n_cols)
    B2 = np.empty((n_fields * n_u, n_cols))
    for c0, c1, lo, hi, _ in _blocks(first_w, order, _COLUMN_BLOCK):
        np.matmul(P2[:, lo:hi], M[c0:c1, lo:hi].T, out=B2[:, c0:c1])
    return B2.reshape(n_fields, n_u, n_cols)


# One dense product per field when one field's output has at most this many values
# and the basis at most _DENSE_MAX_WIDTH * order columns (16x16 cubic net, G = 200:
# 1.62 ms against 2.03 ms for the block loop, 0.86x against 1.07x scipy design_matrix).
_DENSE_MAX_OUTPUTS = 1 << 16
_DENSE_MAX_WIDTH = 4


def _rows_times_band(Nv, first, B, rational=False):
    """``N @ B[f]`` for every field ``f`` with ``N`` given by its band ``(Nv, first)``.

    ``B`` has shape ``(n_fields, n_ctrl, n_cols)``.  Returns a list of
    ``(len(Nv), n_cols)`` arrays, one per field (each its own allocation);
    with ``rational`` the last field of ``B`` is the denominator and the
    others are divided by it (one array fewer).  Unsorted rows are processed
    in sorted order and each block is written to its rows.

    Small outputs of narrow nets take one dense product per field (the block
    loop would cost more than the zeros it skips).  Otherwise each field's
    output is written completely before the next one (fields outer, blocks
    inner): five fresh outputs written block by block in turn fault their
    pages in at the same time, which measured slower (16x16 cubic net,
    G = 2000: 39 ms block-outer against 30 ms field-outer median CPU, 0.83x
    against 0.64x scipy design_matrix; the same values bit for bit).
    """
    n_fields, n_ctrl, n_cols = B.shape
    n_rows, order = Nv.shape
    n_out = n_fields - 1 if rational else n_fields
    if (
        (n_rows * n_cols <= _DENSE_MAX_OUTPUTS and n_ctrl <= _DENSE_MAX_WIDTH * order)
        or n_rows == 0
        or n_cols == 0
    ):
        N = _scatter_band(Nv, first, n_ctrl)
        out = [N @ B[f] for f in range(n_fields)]
        if rational:
            den = out.pop()
            for block in out:
                np.divide(block, den, out=block)
        return out
    rows = None
    if np.any(first[1:] < first[:-1]):
        rows = np.argsort(first, kind="stable")
        Nv, first = Nv[rows], first[rows]
    size = max(_MAX_BLOCK_ROWS, _MAX_BLOCK_BYTES // (8 * n_cols))
    blocks = [
        (
            a0,
            a1,
            lo,
            hi,
            _scatter_band(Nv[a0:a1], first[a0:a1], hi - lo, lo)
            if scatter
            else Nv[a0:a1],
        )
        for a0, a1, lo, hi, scatter in _span_blocks(first, order, size, n_cols)
    ]
    scratch = np.empty((min(size, n_rows), n_cols)) if rows is not None else None
    den = None
    if rational:  # the denominator once, in sorted row order
        den = np.empty((n_rows, n_cols))
        for a0, a1, lo, hi, Nb in blocks:
            np.matmul(Nb, B[-1, lo:hi, :], out=den[a0:a1])
    out = []
    for f in range(n_out):
        result = np.empty((n_rows, n_cols))
        Bf = B[f]
        for a0, a1, lo, hi, Nb in blocks:
            block = result[a0:a1] if rows is None else scratch[: a1 - a0]
            np.matmul(Nb, Bf[lo:hi, :], out=block)
            if rational:
                np.divide(block, den[a0:a1], out=block)
            if rows is not None:
                result[rows[a0:a1]] = block
        out.append(result)
    return out


_PAIRED_CHUNK = 1 << 15


def _paired_sum(Nv, first_u, Mv, first_w, stack, rational=False):
    """``sum_ij N[a, i] P_f[i, j] M[a, j]`` for paired points, from the bands only."""
    n_fields, _, n_w = stack.shape
    flat = stack.reshape(n_fields, -1)
    n_pts, order_u = Nv.shape
    order_w = Mv.shape[1]
    out = np.empty((n_fields, n_pts))
    for c0 in range(0, n_pts, _PAIRED_CHUNK):
        c1 = min(c0 + _PAIRED_CHUNK, n_pts)
        acc = out[:, c0:c1]
        acc[...] = 0.0
        base = first_u[c0:c1] * n_w + first_w[c0:c1]
        for r in range(order_u):
            for q in range(order_w):
                acc += flat[:, base + (r * n_w + q)] * (Nv[c0:c1, r] * Mv[c0:c1, q])
    if rational:
        return out[:-1] / out[-1]
    return out
