r"""Refinement of B-spline control data: knot insertion, degree elevation, the hodograph.

These are the array-level algorithms behind :meth:`nblib.NBSplineCurve.insert_knot`,
:meth:`nblib.NBSplineCurve.elevate_degree` and the surface methods of the same
names.  Each takes a knot vector, an order and control values of shape
``(n_ctrl,)`` or ``(n_ctrl, d)`` (optionally weights, for the rational case)
and returns new knots and control values describing **the same** curve.

Knot insertion (Boehm 1980).  Inserting ``t`` once, with ``t_s <= t < t_{s+1}``
and ``p = order - 1``, replaces ``P_{s-p+1} .. P_{s-1}`` by

.. math:: Q_i = (1 - a_i)\, P_{i-1} + a_i\, P_i, \qquad
          a_i = \frac{t - t_i}{t_{i+p} - t_i}, \qquad s-p+1 \le i \le s,

and keeps the others (``Q_i = P_i`` before, ``Q_i = P_{i-1}`` after).  The
new points are the first level of de Boor's scheme at ``t``
(:func:`nblib.de_boor`).

Degree elevation.  On a Bézier piece the raised points are

.. math:: Q_i = \sum_{j} \frac{\binom{p}{j}\binom{e}{i-j}}{\binom{p+e}{i}}\, P_j
          \qquad (e = \text{times});

for a whole spline (each distinct knot's multiplicity up by ``times``) the
new control values are the degree-``(p+e)`` blossom of the curve at
consecutive new knots, which for a Bézier piece is this formula.

Many knots at once (:func:`refine`) and degree elevation are computed in
that blossom form for all new control points together (the Oslo algorithm;
see :mod:`nblib._spline`): linear in the number of knots.  Single insertion
(:func:`insert_knot`) stays the plain Boehm loop above, the lesson of
notebook 06; the results agree (exactly, with Fractions).

In every case the new control values are **convex combinations** of the old
ones (non-negative coefficients summing to one), so memberships in [0, 1]
stay in [0, 1] and inside the old ``[min, max]``.  (One exception: elevating
an *unclamped* knot vector without ``keep_range``, the first and last new points combine the old
ones with non-negative coefficients summing to less than one -- the B-spline
function falls off outside its range -- so memberships stay in
``[0, max]``, still valid.)  Rational data are refined
in homogeneous form ``(w P, w)``; the new points are then convex
combinations with coefficients ``c_j w_j / w'``.

With ``int``/``Fraction`` input (knots, control, weights, parameter) the
arithmetic is exact.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Any, ClassVar, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks, _spline
from ._frozen import Frozen, frozen
from .deboor import _check_exact_knots, _exact_array, is_exact
from .knots import KnotsLike, validate_knots_for_order
from .neutrosophic import FIELDS, MEMBERSHIP_NAMES

if TYPE_CHECKING:
    from .neutrosophic import ControlNet

__all__ = [
    "Refinement",
    "NetRefinement",
    "insert_knot",
    "refine",
    "clamp",
    "elevate_degree",
    "hodograph",
    "multiplicity",
    "insert_knot_net",
    "elevate_degree_net",
]

MAX_ORDER = 128
"""The highest order :func:`elevate_degree` will produce (a guard against runaway sizes)."""


class _Triple(Frozen):
    """Frozen result that also unpacks like a tuple (``knots, control, weights = result``)."""

    __slots__ = ()

    __dataclass_fields__: ClassVar[dict[str, Any]]  # set by @frozen on the subclasses

    def _items(self) -> tuple[Any, ...]:
        return tuple(getattr(self, name) for name in self.__dataclass_fields__)

    def __iter__(self) -> Iterator[Any]:
        return iter(self._items())

    def __len__(self) -> int:
        return len(self.__dataclass_fields__)

    def __getitem__(self, index: int) -> Any:
        return self._items()[index]


@frozen(eq=False)
class Refinement(_Triple):
    """New ``knots``, ``control`` (same dimensionality as given) and ``weights`` (None if not rational).

    Frozen: the arrays are read-only for good (:mod:`nblib._frozen`); it
    unpacks like a tuple.
    """

    knots: NDArray[Any]
    control: NDArray[Any]
    weights: NDArray[Any] | None


@frozen(eq=False)
class NetRefinement(_Triple):
    """A refined control net: the new ``net``, the new ``knots`` of the refined direction, ``weights``."""

    net: ControlNet
    knots: NDArray[Any]
    weights: NDArray[Any] | None


def multiplicity(knots: Iterable[Any], value: float | Fraction) -> int:
    """How many times ``value`` occurs in ``knots``.

    Examples
    --------
    >>> multiplicity([0, 0, 0, 0.5, 1, 1, 1], 0.0), multiplicity([0, 0, 0, 0.5, 1, 1, 1], 0.25)
    (3, 0)
    """
    return sum(1 for v in knots if v == value)


def _check_int(value: object, name: str, low: int) -> int:
    return _checks.integer(value, name, minimum=low)


def _check_real(value: Any, name: str) -> Any:
    """Check a real finite number (ints, floats, Fractions...); the value itself is returned unchanged."""
    _checks.real(value, name)
    return value


def _prepare(
    knots: Any,
    order: int,
    control: Any,
    weights: ArrayLike | None,
    extra: Iterable[Any] = (),
    exact_extra: bool = True,
) -> tuple[list[Any], int, NDArray[Any], bool, bool, _Form]:
    """Checked working copies: ``(knots, order, ctrl2d, squeeze, exact, has_weights)``.

    ``ctrl2d`` is ``(n_ctrl, d)``; with weights it is the homogeneous ``(w P, w)``.
    ``extra`` are further numbers (parameters) that decide exactness too
    (``exact_extra=False``: they are not exact).  ``knots`` comes back as a
    list of Fractions or of floats.
    """
    order = _check_int(order, "order", 1)
    checked_knots, _ = validate_knots_for_order(knots, order)
    n_ctrl = checked_knots.size - order
    numeric = isinstance(control, np.ndarray) and control.dtype.kind in "iuf"
    ctrl = control if numeric else np.asarray(control, dtype=object)
    if ctrl.ndim not in (1, 2):
        raise ValueError(
            f"control must have shape (n_ctrl,) or (n_ctrl, d), got shape {ctrl.shape}"
        )
    checked_ctrl = _checks.reals(control, "control", ndim=ctrl.ndim)
    if ctrl.shape[0] != n_ctrl:
        raise ValueError(
            f"control has {ctrl.shape[0]} rows; the knots and order need n_ctrl = len(knots) - order "
            f"= {checked_knots.size} - {order} = {n_ctrl}"
        )
    squeeze = ctrl.ndim == 1
    w = None
    if weights is not None:
        checked_w = _checks.reals(weights, "weights", ndim=1, shape=(n_ctrl,))
        _spline.weights(
            checked_w, (n_ctrl,)
        )  # positive, and a ratio that can be evaluated
        w = weights
    if numeric:
        ctrl_exact = ctrl.dtype.kind in "iu"
    else:
        ctrl_exact = is_exact(ctrl)
    if isinstance(knots, np.ndarray) and knots.dtype.kind in "iuf":
        knots_exact = knots.dtype.kind in "iu"
    else:
        knots_exact = is_exact(list(knots))
    exact = (
        exact_extra
        and ctrl_exact
        and knots_exact
        and (w is None or is_exact(w))
        and is_exact(list(extra))
    )
    if exact:
        knots = list(_exact_array(list(knots)))
        _check_exact_knots(knots)
        ctrl = _exact_array(ctrl).reshape(n_ctrl, -1)
        w = None if w is None else _exact_array(w)
    else:
        knots, ctrl = checked_knots.tolist(), checked_ctrl.reshape(n_ctrl, -1)
        w = (
            None if w is None else checked_w / np.max(checked_w)
        )  # scale-free; keeps w * P finite
    e = 0
    if not exact:
        e = _spline.scale_exponent(
            ctrl
        )  # near the largest float: work on ctrl / 2**e (exact), see _finish
        if e:
            ctrl = np.ldexp(ctrl, -e)
    if w is not None:
        ctrl = np.concatenate([ctrl * w[:, None], w[:, None]], axis=1)
    return knots, order, ctrl, squeeze, exact, _Form(w is not None, e)


class _Form(tuple):
    """How the working control values relate to the caller's: ``(rational, exponent)``."""

    def __new__(cls, rational: bool, exponent: int = 0) -> _Form:
        return super().__new__(cls, (bool(rational), int(exponent)))


def _finish(
    knots: Any,
    ctrl: NDArray[Any],
    squeeze: bool,
    exact: bool,
    form: _Form | bool,
    convex: bool = True,
) -> Refinement:
    """Back from working form: knots array, control (de-homogenised, unscaled), weights; all frozen.

    ``convex``: the new values are convex combinations of the old ones, so
    undoing the scaling can only pass the largest float by rounding (clipped);
    otherwise (the hodograph) an overflow is a ``ValueError``.
    """
    rational, e = form if isinstance(form, tuple) else (bool(form), 0)
    weights = None
    if rational:
        weights = ctrl[:, -1].copy()
        ctrl = ctrl[:, :-1] / weights[:, None]
    if e:
        with np.errstate(over="ignore"):
            ctrl = np.ldexp(ctrl, e)
        if convex:
            top = np.finfo(float).max
            ctrl = np.clip(ctrl, -top, top)
    if not exact and not np.isfinite(ctrl).all():
        raise ValueError(
            "the new control values overflow the float range (their true values are larger than 1.8e308); "
            "rescale the control values or the knots"
        )
    if squeeze:
        ctrl = ctrl[:, 0]
    knots = np.array(knots, dtype=object if exact else np.float64)
    return Refinement(knots=knots, control=ctrl, weights=weights)


def _insert_once(
    knots: Any, degree: int, ctrl: NDArray[Any], value: Any
) -> tuple[list[Any], NDArray[Any]]:
    """Boehm's insertion of ``value`` once (no checks); ``ctrl`` is ``(n_ctrl, d)``."""
    n_ctrl = ctrl.shape[0]
    new = np.empty((n_ctrl + 1, ctrl.shape[1]), dtype=ctrl.dtype)
    new[0] = ctrl[0]
    new[n_ctrl] = ctrl[n_ctrl - 1]
    for i in range(1, n_ctrl):
        if knots[i + degree] <= value:  # i <= s - p: unchanged
            new[i] = ctrl[i]
        elif knots[i] >= value:  # i >= s + 1 (or t_i = value): shifted
            new[i] = ctrl[i - 1]
        else:  # s - p + 1 <= i <= s: cut the corner
            a = (value - knots[i]) / (knots[i + degree] - knots[i])
            new[i] = (1 - a) * ctrl[i - 1] + a * ctrl[i]
    position = sum(1 for v in knots if v <= value)
    return knots[:position] + [value] + knots[position:], new


def _show(value: Any) -> str:
    """A number for a message: ``1/2`` for a Fraction, ``0.5`` for a float."""
    return str(value) if isinstance(value, Fraction) else repr(float(value))


def _check_parameter(
    knots: Sequence[Any], order: int, value: Any, times: int, name: str = "t"
) -> None:
    lo, hi = knots[order - 1], knots[len(knots) - order]
    if not lo <= value <= hi:
        raise ValueError(
            f"{name} = {_show(value)} is outside the parameter range [{_show(lo)}, {_show(hi)}]; "
            "a knot can only be inserted inside the range"
        )
    now = multiplicity(knots, value)
    if now + times > order:
        raise ValueError(
            f"{name} = {_show(value)} already has multiplicity {now}; inserting it {times} more "
            f"time{'s' if times > 1 else ''} would give {now + times}, expected multiplicity <= order = {order}"
        )


def insert_knot(
    knots: KnotsLike,
    order: int,
    control: ArrayLike,
    t: float | Fraction,
    times: int = 1,
    weights: ArrayLike | None = None,
) -> Refinement:
    r"""Insert the knot ``t`` ``times`` times (Boehm's algorithm): the same curve, more control points.

    Parameters
    ----------
    knots : sequence of numbers
        A valid knot vector of length ``n_ctrl + order``.
    order : int
        Order (``degree = order - 1``).
    control : array_like, shape (n_ctrl,) or (n_ctrl, d)
        Control values.
    t : number
        The new knot, inside the parameter range.
    times : int, optional
        How many copies to insert (``>= 1``); the multiplicity of ``t`` must
        stay ``<= order``.
    weights : array_like, shape (n_ctrl,), optional
        Positive weights of a rational curve (refined in homogeneous form).

    Returns
    -------
    Refinement
        ``(knots, control, weights)`` with ``times`` more knots and control points.

    Raises
    ------
    ValueError
        ``t`` outside the range, or its multiplicity would exceed the order.

    Examples
    --------
    Exactly, on the quadratic of :func:`nblib.de_boor`'s example: the new
    points 2 and 5 are that scheme's first level.

    >>> from fractions import Fraction as Fr
    >>> new = insert_knot([0, 0, 0, 1, 2, 2, 2], 3, [0, 4, 8, 4], Fr(1, 2))
    >>> [str(v) for v in new.knots], [str(v) for v in new.control]
    (['0', '0', '0', '1/2', '1', '2', '2', '2'], ['0', '2', '5', '8', '4'])
    >>> insert_knot([0, 0, 0, 1, 2, 2, 2], 3, [0, 4, 8, 4], 2)
    Traceback (most recent call last):
    ...
    ValueError: t = 2 already has multiplicity 3; inserting it 1 more time would give 4, expected multiplicity <= order = 3
    """
    return _insert_knot(knots, order, control, t, times, weights, "t")


def _insert_knot(
    knots: KnotsLike,
    order: int,
    control: ArrayLike,
    t: float | Fraction,
    times: int,
    weights: ArrayLike | None,
    name: str,
) -> Refinement:
    """:func:`insert_knot` with the caller's name for ``t`` in the messages."""
    times = _check_int(times, "times", 1)
    _check_real(t, name)
    knots, order, ctrl, squeeze, exact, has_w = _prepare(
        knots, order, control, weights, extra=[t]
    )
    t = Fraction(t) if exact else float(t)
    _check_parameter(knots, order, t, times, name=name)
    for _ in range(times):
        knots, ctrl = _insert_once(knots, order - 1, ctrl, t)
    return _finish(knots, ctrl, squeeze, exact, has_w)


def _pad(
    knots: Any, order: int, ctrl: NDArray[Any], exact: bool
) -> tuple[list[Any], NDArray[Any], int, int]:
    """Clamp-pad the ends with zero control values (the spline is unchanged): ``(knots, ctrl, left, right)``."""
    knots = list(knots)
    left = order - multiplicity(knots[:order], knots[0])
    right = order - multiplicity(knots[-order:], knots[-1])
    zero = (
        np.zeros((1, ctrl.shape[1]), dtype=ctrl.dtype)
        if not exact
        else np.full((1, ctrl.shape[1]), Fraction(0))
    )
    knots = [knots[0]] * left + knots + [knots[-1]] * right
    ctrl = np.concatenate(
        [np.repeat(zero, left, axis=0), ctrl, np.repeat(zero, right, axis=0)]
    )
    return knots, ctrl, left, right


def _as_knot_array(knots: Any, exact: bool) -> NDArray[Any]:
    return (
        np.array(knots, dtype=object) if exact else np.asarray(knots, dtype=np.float64)
    )


def _checked_values(values: Any) -> NDArray[np.float64]:
    """The caller's ``values`` checked, as a float array (one clear error per bad entry)."""
    if isinstance(values, (str, bytes)) or not hasattr(values, "__len__"):
        raise TypeError(
            f"values must be a sequence of numbers, got {type(values).__name__}"
        )
    checked = _checks.reals(
        values, "values", ndim=1
    )  # refuses mappings, sets, bools, NaN...
    if checked.size + 1 > _checks.MAX_CTRL:
        raise ValueError(
            f"values has {checked.size:,} entries; at most {_checks.MAX_CTRL:,} knots can be inserted"
        )
    return checked


def refine(
    knots: KnotsLike,
    order: int,
    control: ArrayLike,
    values: Iterable[float | Fraction],
    weights: ArrayLike | None = None,
) -> Refinement:
    """Insert every value of ``values`` once (in increasing order): knot refinement.

    All values at once by the Oslo algorithm (each new control value is the
    blossom of the curve at ``order - 1`` consecutive new knots, see
    :mod:`nblib._spline`): the work grows linearly with the number of knots,
    and the result equals inserting the values one by one (:func:`insert_knot`).

    Raises
    ------
    ValueError, TypeError
        ``values[a]`` (the caller's index) outside the range, not a real
        number, or a knot whose multiplicity would exceed the order.

    Examples
    --------
    Halving every span of a clamped quadratic:

    >>> new = refine([0, 0, 0, 1, 1, 1], 3, [0.0, 1.0, 0.0], [0.5])
    >>> new.knots.tolist(), new.control.tolist()
    ([0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0], [0.0, 0.5, 0.5, 0.0])
    """
    checked = _checked_values(values)
    exact_values = not isinstance(values, np.ndarray) and is_exact(list(values))
    knots, order, ctrl, squeeze, exact, has_w = _prepare(
        knots,
        order,
        control,
        weights,
        extra=values if exact_values else (),
        exact_extra=exact_values,
    )
    new = np.array([Fraction(v) for v in values], dtype=object) if exact else checked
    if new.size == 0:
        return _finish(knots, ctrl, squeeze, exact, has_w)
    old = _as_knot_array(knots, exact)
    lo, hi = old[order - 1], old[old.size - order]
    outside = np.flatnonzero(~((new >= lo) & (new <= hi)))
    if outside.size:
        a = int(outside[0])
        raise ValueError(
            f"values[{a}] = {_show(new[a])} is outside the parameter range [{_show(lo)}, {_show(hi)}]; "
            "a knot can only be inserted inside the range"
        )
    merged = np.sort(np.concatenate([old, new]), kind="stable")
    _check_multiplicities(merged, old, new, order)
    padded, pctrl, left, right = _pad(knots, order, ctrl, exact)
    pnew = [padded[0]] * left + list(merged) + [padded[-1]] * right
    degree = order - 1
    out = _spline.blossom_control(
        _as_knot_array(padded, exact),
        degree,
        pctrl,
        _as_knot_array(pnew, exact),
        degree,
    )
    out = out[left : out.shape[0] - right]
    return _finish(merged, out, squeeze, exact, has_w)


def _check_multiplicities(merged: NDArray[Any], old: Any, new: Any, order: int) -> None:
    """Refuse a value whose multiplicity in the merged knots would exceed ``order`` (caller's index)."""
    counts: dict[Any, int] = {}
    if merged.dtype == object:
        for v in merged:
            counts[v] = counts.get(v, 0) + 1
    else:
        distinct, count = np.unique(merged, return_counts=True)
        counts = dict(
            zip(distinct[count > order].tolist(), count[count > order].tolist())
        )
    for a, v in enumerate(new.tolist() if merged.dtype != object else new):
        total = counts.get(v, 0)
        if total > order:
            now = sum(1 for k in old if k == v)
            raise ValueError(
                f"values[{a}] = {_show(v)} already has multiplicity {now} in the knots; with every copy in "
                f"values it would have {total}, expected multiplicity <= order = {order}"
            )


def _clamp_once(
    knots: Any, order: int, ctrl: NDArray[Any]
) -> tuple[list[Any], NDArray[Any]]:
    """Working-form clamping: the range ends to multiplicity ``order``, the outer knots dropped."""
    lo, hi = knots[order - 1], knots[len(knots) - order]
    for end in (lo, hi):
        for _ in range(order - multiplicity(knots, end)):
            knots, ctrl = _insert_once(knots, order - 1, ctrl, end)
    first = knots.index(lo)  # lo now fills first .. first + order - 1
    last = len(knots) - 1 - knots[::-1].index(hi)  # hi fills last - order + 1 .. last
    knots = knots[first : last + 1]
    return knots, ctrl[first : first + len(knots) - order]


def clamp(
    knots: KnotsLike, order: int, control: ArrayLike, weights: ArrayLike | None = None
) -> Refinement:
    """The same curve on a clamped knot vector: the range ends get multiplicity ``order``.

    Knots outside the parameter range and the control points that act only
    there are dropped; on the range the curve is unchanged (knot insertion).

    Examples
    --------
    A uniform quadratic on [2, 3] becomes a Bézier arc on the same range:

    >>> new = clamp([0, 1, 2, 3, 4, 5], 3, [0, 4, 8])
    >>> [str(v) for v in new.knots], [str(v) for v in new.control]
    (['2', '2', '2', '3', '3', '3'], ['2', '4', '6'])
    """
    knots, order, ctrl, squeeze, exact, has_w = _prepare(knots, order, control, weights)
    knots, ctrl = _clamp_once(knots, order, ctrl)
    return _finish(knots, ctrl, squeeze, exact, has_w)


def elevate_degree(
    knots: KnotsLike,
    order: int,
    control: ArrayLike,
    times: int = 1,
    weights: ArrayLike | None = None,
    keep_range: bool = False,
) -> Refinement:
    r"""Raise the order by ``times``: the same curve, each distinct knot's multiplicity up by ``times``.

    Parameters
    ----------
    knots, order, control, weights
        As in :func:`insert_knot`.
    times : int, optional
        How much to raise the order (``>= 1``).
    keep_range : bool, optional
        With an unclamped knot vector the elevated knots have a *wider*
        parameter range (the range of a knot vector depends on the order).
        ``True`` first clamps the knots to the range (:func:`clamp`), so the
        range stays and every new control value is a convex combination of
        the old ones; the curve and surface methods do this.

    Returns
    -------
    Refinement
        Knots with every distinct value repeated ``times`` more often, order
        ``order + times`` (the caller knows it), new control values.

    Notes
    -----
    The result is the one that Bézier decomposition, Bézier degree elevation
    and exact knot removal give (Piegl & Tiller, *The NURBS Book*, section
    5.5), computed directly: every new control value is the degree-``order
    - 1 + times`` blossom of the curve at consecutive new knots, for all of
    them at once (linear in the number of knots; :mod:`nblib._spline`).  An
    unclamped knot vector is first padded to a clamped one with zero
    control values (the B-spline function is unchanged) and unpadded at the
    end.

    Examples
    --------
    A quadratic Bézier arc becomes a cubic one (exactly):

    >>> new = elevate_degree([0, 0, 0, 1, 1, 1], 3, [0, 3, 0])
    >>> [str(v) for v in new.knots], [str(v) for v in new.control]
    (['0', '0', '0', '0', '1', '1', '1', '1'], ['0', '2', '2', '0'])

    With an interior knot, in floating point:

    >>> new = elevate_degree([0, 0, 0, 0.5, 1, 1, 1], 3, [0.0, 1.0, 1.0, 0.0])
    >>> new.knots.tolist()
    [0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0]
    >>> np.round(new.control, 12).tolist()
    [0.0, 0.666666666667, 1.0, 1.0, 0.666666666667, 0.0]
    """
    times = _check_int(times, "times", 1)
    keep_range = _checks.flag(keep_range, "keep_range")
    knots, order, ctrl, squeeze, exact, has_w = _prepare(knots, order, control, weights)
    if order + times > MAX_ORDER:
        raise ValueError(
            f"times = {times} would raise order {order} to {order + times}; expected order + times <= {MAX_ORDER}"
        )
    knots = list(knots)
    if keep_range:
        knots, ctrl = _clamp_once(knots, order, ctrl)
    degree, top = order - 1, order - 1 + times
    # pad to a clamped knot vector (zero control values: the function is unchanged)
    padded, pctrl, left, right = _pad(knots, order, ctrl, exact)
    # every distinct knot `times` more often, then the blossom of degree `top` (linear in the knots)
    new = []
    for a, v in enumerate(padded):
        new.append(v)
        if a + 1 == len(padded) or padded[a + 1] != v:
            new += [v] * times
    out = _spline.blossom_control(
        _as_knot_array(padded, exact), degree, pctrl, _as_knot_array(new, exact), top
    )
    # unpad: the end knots lose the padded copies
    new = new[left : len(new) - right]
    out = out[left : out.shape[0] - right]
    return _finish(new, out, squeeze, exact, has_w)


def hodograph(knots: KnotsLike, order: int, control: ArrayLike) -> Refinement:
    r"""Control values of the derivative curve (the hodograph), a B-spline of order ``order - 1``.

    .. math:: C'(t) = \sum_{i=0}^{n-1} Q_i\, N_{i+1,\,k-1}(t), \qquad
              Q_i = \frac{k-1}{t_{i+k} - t_{i+1}}\,(P_{i+1} - P_i)

    on the knots ``knots[1:-1]`` (``k = order``).  Where a knot has
    multiplicity ``order`` the denominator vanishes: that term's basis
    function is zero, so it is dropped together with one copy of the knot.
    The ``Q_i`` are differences, not convex combinations: a hodograph of memberships holds *rates*, which may be negative or larger
    than one.

    Returns
    -------
    Refinement
        ``(knots of the derivative, Q, None)``.

    Examples
    --------
    The quadratic Bézier ``0, 3, 0`` has derivative ``6 - 12 t``:

    >>> d = hodograph([0, 0, 0, 1, 1, 1], 3, [0, 3, 0])
    >>> [str(v) for v in d.knots], [str(v) for v in d.control]
    (['0', '0', '1', '1'], ['6', '-6'])
    """
    knots, order, ctrl, squeeze, exact, form = _prepare(knots, order, control, None)
    if order < 2:
        raise ValueError(
            f"order = {order}; the hodograph needs order >= 2 (a piecewise constant has none)"
        )
    degree = order - 1
    n_ctrl = ctrl.shape[0]
    inner = knots[1:-1]
    rows, keep = [], []
    with np.errstate(
        over="ignore", invalid="ignore"
    ):  # an overflow is reported by _finish
        for i in range(n_ctrl - 1):
            gap = knots[i + order] - knots[i + 1]
            if gap > 0:
                rows.append(degree * (ctrl[i + 1] - ctrl[i]) / gap)
                keep.append(i)
            # else N_{i+1, order-1} has an empty support (a knot of multiplicity `order`):
            # drop it and one copy of that knot, which leaves the other functions unchanged
    keep += list(range(n_ctrl - 1, len(inner)))
    q = np.array(rows, dtype=ctrl.dtype).reshape(len(rows), ctrl.shape[1])
    return _finish([inner[i] for i in keep], q, squeeze, exact, form, convex=False)


# ---------------------------------------------------------------------------
# Control nets: refine every row (direction "u") or column ("w") at once.


def clean_memberships(
    columns: Mapping[str, ArrayLike], tolerance: float = 1e-12
) -> dict[str, Any]:
    """Clip rounding-level excursions of refined memberships back into [0, 1].

    ``columns`` maps field names to float arrays; memberships off [0, 1] by
    at most ``tolerance`` are clipped (refinement forms convex combinations,
    so only rounding can push them out), anything larger is left for the
    polygon's or net's own check to report.  Returns a new dict.
    """
    out = dict(columns)
    for name in MEMBERSHIP_NAMES:
        v = np.asarray(columns[name], dtype=np.float64)
        if np.all(np.maximum(v - 1.0, -v) <= tolerance):
            v = np.clip(v, 0.0, 1.0)
        out[name] = v
    return out


def _net_refinement(
    net: ControlNet,
    weights: ArrayLike | None,
    direction: Literal["u", "w"],
    apply: Callable[[NDArray[Any]], Refinement],
) -> NetRefinement:
    """Apply ``apply(control2d) -> Refinement`` to the net's rows along ``direction``."""
    from .neutrosophic import ControlNet

    if not isinstance(net, ControlNet):
        raise TypeError(f"net must be a ControlNet, got {type(net).__name__}")
    axis = ("u", "w").index(_checks.choice(direction, "direction", ("u", "w")))
    stack = np.stack(
        [np.asarray(net.field(f), dtype=np.float64) for f in FIELDS]
    )  # (5, n_u, n_w)
    if weights is not None:
        W = np.asarray(weights, dtype=np.float64)
        W = W / np.max(W)
        stack = np.concatenate([stack * W, W[None]])  # homogeneous
    moved = np.moveaxis(stack, axis + 1, 0)  # (n_dir, fields, n_other)
    result = apply(moved.reshape(moved.shape[0], -1))
    new = np.moveaxis(result.control.reshape((-1,) + moved.shape[1:]), 0, axis + 1)
    new_weights = None
    if weights is not None:
        new_weights, new = new[-1], new[:-1] / new[-1]
    columns = clean_memberships(dict(zip(FIELDS, new)))
    return NetRefinement(
        net=ControlNet(**columns), knots=result.knots, weights=new_weights
    )


def insert_knot_net(
    net: ControlNet,
    knots: KnotsLike,
    order: int,
    direction: Literal["u", "w"],
    value: float | Fraction,
    times: int = 1,
    weights: ArrayLike | None = None,
    name: str = "value",
) -> NetRefinement:
    """Insert ``value`` into the ``direction`` knots of a control net (every row at once).

    Parameters
    ----------
    net : ControlNet
        Shape ``(n+1, m+1)``; ``direction="u"`` refines along ``i``, ``"w"`` along ``j``.
    knots, order
        Knot vector and order of that direction.
    value, times
        As in :func:`insert_knot`.
    name : str, optional
        What the caller calls ``value`` (in error messages).
    weights : array_like, shape (n+1, m+1), optional
        Weights of a rational surface (refined in homogeneous form).

    Returns
    -------
    NetRefinement
        ``(net, knots, weights)``.

    Examples
    --------
    >>> from nblib import paper_example
    >>> new = insert_knot_net(paper_example(), [0, 0, 0, 0, 1, 1, 1, 1], 4, "u", 0.5)
    >>> new.net.shape, new.knots.tolist()
    ((5, 4), [0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0])
    """
    return _net_refinement(
        net,
        weights,
        direction,
        lambda c: _insert_knot(knots, order, c, value, times, None, name),
    )


def elevate_degree_net(
    net: ControlNet,
    knots: KnotsLike,
    order: int,
    direction: Literal["u", "w"],
    times: int = 1,
    weights: ArrayLike | None = None,
) -> NetRefinement:
    """Raise the order of a control net's ``direction`` by ``times`` (every row at once).

    Unclamped knots are clamped to the range first (``keep_range=True`` of
    :func:`elevate_degree`).

    Examples
    --------
    >>> from nblib import paper_example
    >>> new = elevate_degree_net(paper_example(), [0, 0, 0, 0.5, 1, 1, 1], 3, "w")
    >>> new.net.shape, new.knots.tolist()
    ((4, 6), [0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0])
    """
    return _net_refinement(
        net,
        weights,
        direction,
        lambda c: elevate_degree(knots, order, c, times, keep_range=True),
    )
