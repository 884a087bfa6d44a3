"""Knot vectors: clamped (open uniform), uniform, and validation of custom ones.

A knot vector ``t_0 <= t_1 <= ... <= t_{n_ctrl + order - 1}`` for ``n_ctrl``
basis functions of a given **order** (``degree = order - 1``) has
``n_ctrl + order`` entries.  The B-spline basis is a partition of unity on the
*parameter range* ``[t_{order-1}, t_{n_ctrl}]``; outside it fewer than
``order`` functions overlap and the sum drops below one.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from . import _checks
from ._kernels import range_fast

__all__ = [
    "clamped_knots",
    "uniform_knots",
    "validate_knots",
    "validate_knots_for_order",
    "validate_order",
    "parameter_range",
    "greville",
    "KNOT_KINDS",
    "knots_of_kind",
    "resolve_knots",
]


def validate_order(order: int, n_ctrl: int, name: str = "order") -> tuple[int, int]:
    """Check ``1 <= order <= n_ctrl`` and return ``(int(order), int(n_ctrl))``.

    Examples
    --------
    >>> validate_order(3, 4)
    (3, 4)
    >>> validate_order(5, 4)
    Traceback (most recent call last):
    ...
    ValueError: order = 5 is larger than the number of control points n_ctrl = 4; expected 1 <= order <= n_ctrl
    """
    return _checks.order(order, n_ctrl, name)


def _validate_domain(domain: Sequence[float]) -> tuple[float, float]:
    if (
        isinstance(domain, (str, bytes, set, frozenset))
        or not hasattr(domain, "__len__")
        or len(domain) != 2
    ):
        raise TypeError(f"domain must be a pair (start, end), got {domain!r}")
    a, b = (_checks.real(v, f"domain[{i}]") for i, v in enumerate(domain))
    if not a < b:
        raise ValueError(f"domain = ({a!r}, {b!r}); expected finite start < end")
    if not np.isfinite(b - a):
        raise ValueError(
            f"domain = ({a!r}, {b!r}) is wider than the largest float; "
            "rescale it (the basis does not change under an affine map of the knots)"
        )
    return a, b


def clamped_knots(
    n_ctrl: int, order: int, domain: Sequence[float] = (0.0, 1.0)
) -> NDArray[np.float64]:
    """Open uniform (clamped) knot vector.

    ``order`` equal knots at each end of ``domain`` and ``n_ctrl - order``
    equally spaced interior knots, ``n_ctrl + order`` knots in all.  With it
    the surface interpolates the corner control points, and when
    ``order == n_ctrl`` the basis is the Bernstein (Bézier) basis.

    Parameters
    ----------
    n_ctrl : int
        Number of control points (basis functions) in this direction.
    order : int
        Order of the basis, ``degree = order - 1``; ``1 <= order <= n_ctrl``.
    domain : pair of float, optional
        Parameter range ``(start, end)``, default ``(0.0, 1.0)``.

    Returns
    -------
    numpy.ndarray
        The knots, float64, length ``n_ctrl + order``.

    Examples
    --------
    >>> clamped_knots(4, 4).tolist()
    [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    >>> clamped_knots(4, 3).tolist()
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    >>> clamped_knots(4, 3, domain=(0, 2)).tolist()   # Rogers' [0,0,0,1,2,2,2]
    [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0]
    """
    order, n_ctrl = validate_order(order, n_ctrl)
    a, b = _validate_domain(domain)
    inner = np.linspace(a, b, n_ctrl - order + 2)
    knots = np.concatenate([np.full(order - 1, a), inner, np.full(order - 1, b)])
    return _knot_vector(
        knots, n_ctrl, order
    )  # spans a float can carry (no subnormal span)


def uniform_knots(
    n_ctrl: int, order: int, domain: Sequence[float] = (0.0, 1.0)
) -> NDArray[np.float64]:
    """Uniform (periodic, unclamped) knot vector whose parameter range is ``domain``.

    The ``n_ctrl + order`` knots are equally spaced and placed so that the
    valid parameter range ``[t_{order-1}, t_{n_ctrl}]`` is exactly ``domain``;
    the first and last ``order - 1`` knots lie outside it.  This is Rogers'
    integer knot vector ``[0, 1, ..., n_ctrl + order - 1]`` mapped affinely,
    so it describes the same surface.  The surface does **not** pass through
    the corner control points.

    Parameters
    ----------
    n_ctrl, order : int
        Number of control points and order (``1 <= order <= n_ctrl``).
    domain : pair of float, optional
        The valid parameter range, default ``(0.0, 1.0)``.

    Returns
    -------
    numpy.ndarray
        The knots, float64, length ``n_ctrl + order``.

    Examples
    --------
    >>> uniform_knots(4, 3).tolist()
    [-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0]
    >>> parameter_range(uniform_knots(4, 3), 3)
    (0.0, 1.0)
    """
    order, n_ctrl = validate_order(order, n_ctrl)
    a, b = _validate_domain(domain)
    step = (b - a) / (n_ctrl - order + 1)
    idx = np.arange(n_ctrl + order) - (order - 1)
    with np.errstate(over="ignore", invalid="ignore"):
        knots = a + step * idx
    knots[order - 1], knots[n_ctrl] = a, b  # exact ends despite rounding
    if not np.isfinite(knots).all():
        raise ValueError(
            f"domain = ({a!r}, {b!r}): the uniform knots outside it overflow the float range; "
            "rescale the domain (the basis does not change under an affine map of the knots)"
        )
    return _knot_vector(knots, n_ctrl, order)


def validate_knots(
    knots: KnotsLike, n_ctrl: int, order: int, name: str = "knots"
) -> NDArray[np.float64]:
    """Validate a user knot vector and return it as a new float64 array.

    Checks, each with its own message: real finite entries, length
    ``n_ctrl + order``, non-decreasing, ``1 <= order <= n_ctrl``, no knot
    repeated more than ``order`` times, a non-empty parameter range, and
    spans a float can carry (total width finite, no subnormal span).

    Examples
    --------
    >>> validate_knots([0, 0, 0, 0.5, 1, 1, 1], 4, 3).tolist()
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    >>> validate_knots([0, 0, 0, 0.7, 0.5, 1, 1], 4, 3)
    Traceback (most recent call last):
    ...
    ValueError: knots must be non-decreasing, but knots[4] = 0.5 < knots[3] = 0.7
    >>> validate_knots([0, 0, 1, 1], 4, 3)
    Traceback (most recent call last):
    ...
    ValueError: knots: expected n_ctrl + order = 4 + 3 = 7 knots, got 4
    """
    return _knot_vector(knots, n_ctrl, order, name)


# -- the knot rules (one home: every module validates knots through these) ----------
def _knot_array(knots: Any, name: str) -> NDArray[np.float64]:
    if isinstance(knots, np.ndarray) and knots.dtype.kind in "iuf":
        if knots.ndim != 1:
            raise ValueError(f"{name} must be one-dimensional, got shape {knots.shape}")
        return knots.astype(np.float64, copy=True)
    if (
        knots is None
        or isinstance(knots, (str, bytes))
        or not hasattr(knots, "__len__")
    ):
        raise TypeError(
            f"{name} must be a sequence of numbers, got {type(knots).__name__}"
        )
    if isinstance(knots, (set, frozenset, Mapping)):
        raise TypeError(
            f"{name} must be an ordered sequence of numbers, got {type(knots).__name__}"
        )
    values = list(knots)
    for i, v in enumerate(values):
        if hasattr(v, "__len__") and not isinstance(v, (str, bytes)):
            raise ValueError(
                f"{name} must be one-dimensional; {name}[{i}] = {_checks._describe(v)} is a sequence"
            )
    return np.array(
        [_checks._real_scalar(v, f"{name}[{i}]") for i, v in enumerate(values)],
        dtype=np.float64,
    )


def _knot_vector(
    knots: KnotsLike, n_ctrl: int, order_: int, name: str = "knots"
) -> NDArray[np.float64]:
    """A validated new float64 knot vector for ``n_ctrl`` functions of order ``order_``."""
    order_, n_ctrl = _checks.order(order_, n_ctrl)
    t = _knot_array(knots, name)
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        i = int(bad[0])
        raise ValueError(
            f"{name}[{i}] = {float(t[i])!r} is not finite; expected finite real knots"
        )
    if t.size != n_ctrl + order_:
        raise ValueError(
            f"{name}: expected n_ctrl + order = {n_ctrl} + {order_} = {n_ctrl + order_} knots, got {t.size}"
        )
    with np.errstate(over="ignore"):
        diffs = np.diff(t)
    drops = np.flatnonzero(diffs < 0)
    if drops.size:
        i = int(drops[0]) + 1
        raise ValueError(
            f"{name} must be non-decreasing, but {name}[{i}] = {float(t[i])!r} < "
            f"{name}[{i - 1}] = {float(t[i - 1])!r}"
        )
    values, counts = np.unique(t, return_counts=True)
    if counts.max() > order_:
        v = values[np.argmax(counts)]
        raise ValueError(
            f"{name}: knot {float(v)!r} is repeated {counts.max()} times; expected multiplicity <= order = {order_}"
        )
    if not t[order_ - 1] < t[n_ctrl]:
        raise ValueError(
            f"empty parameter range: {name}[{order_ - 1}] = {float(t[order_ - 1])!r} and "
            f"{name}[{n_ctrl}] = {float(t[n_ctrl])!r} must satisfy start < end"
        )
    # spans must stay finite and resolvable in float arithmetic: the basis divides by
    # differences of knots, so t[-1] - t[0] must not overflow, and the smallest non-zero
    # difference must have an invertible reciprocal (no subnormal spans)
    with np.errstate(over="ignore"):
        width = t[-1] - t[0]
    if not np.isfinite(width):
        raise ValueError(
            f"{name} spans [{float(t[0])!r}, {float(t[-1])!r}], wider than the largest float; "
            "rescale the parameters (the basis does not change under an affine map of the knots)"
        )
    steps = diffs[diffs > 0]
    if steps.size and steps.min() < np.finfo(float).tiny:
        i = int(np.flatnonzero(diffs == steps.min())[0])
        raise ValueError(
            f"{name}[{i + 1}] - {name}[{i}] = {float(steps.min())!r} is a subnormal knot span; "
            "rescale the parameters (spans must be at least the smallest normal float)"
        )
    return t


def validate_knots_for_order(
    knots: KnotsLike, order_: int, name: str = "knots"
) -> tuple[NDArray[np.float64], int]:
    """``(validated float64 knots, int order)`` for a basis whose size follows from ``len(knots)``.

    The checks of :func:`validate_knots` with ``n_ctrl = len(knots) - order``.

    Examples
    --------
    >>> t, order = validate_knots_for_order([0, 0, 1, 1], 2)
    >>> t.tolist(), order
    ([0.0, 0.0, 1.0, 1.0], 2)
    >>> validate_knots_for_order([0, 1], 2)
    Traceback (most recent call last):
    ...
    ValueError: 2 knots cannot carry a basis of order 2; expected at least order + 1 = 3 knots
    """
    order_ = _checks.integer(order_, "order")
    if (
        knots is None
        or isinstance(knots, (str, bytes))
        or not hasattr(knots, "__len__")
    ):
        raise TypeError(
            f"{name} must be a sequence of numbers, got {type(knots).__name__}"
        )
    if order_ < 1:
        raise ValueError(
            f"order = {order_}; expected an order >= 1 (order = degree + 1)"
        )
    knots = _knot_array(knots, name)  # entries checked before the length
    n_ctrl = len(knots) - order_
    if n_ctrl < 1:
        raise ValueError(
            f"{len(knots)} knots cannot carry a basis of order {order_}; "
            f"expected at least order + 1 = {order_ + 1} knots"
        )
    return _knot_vector(knots, n_ctrl, order_, name), order_


def parameter_range(knots: KnotsLike, order: int) -> tuple[float, float]:
    """The range ``(t_{order-1}, t_{n_ctrl})`` on which the basis sums to one.

    Examples
    --------
    >>> parameter_range([0, 0, 0, 0.5, 1, 1, 1], 3)
    (0.0, 1.0)
    """
    t, order = validate_knots_for_order(knots, order)
    return range_fast(t, order)


def greville(knots: KnotsLike, order: int) -> NDArray[np.float64]:
    """Greville abscissae: the averages of ``order - 1`` consecutive inner knots.

    Placing control points at ``(greville(U), greville(W))`` makes x(u, w) and
    y(u, w) linear in the parameters (linear precision).

    Examples
    --------
    >>> greville(clamped_knots(4, 3), 3).tolist()
    [0.0, 0.25, 0.75, 1.0]
    """
    t, order = validate_knots_for_order(knots, order)
    n_ctrl = t.size - order
    if order == 1:
        return t[:n_ctrl].copy()
    scale = float(np.max(np.abs(t)))
    scale = scale if scale > 1e300 else 1.0  # the sums of huge knots would overflow
    windows = np.lib.stride_tricks.sliding_window_view(t[1:-1] / scale, order - 1)
    return windows[:n_ctrl].mean(axis=1) * scale


KnotKind = Literal["clamped", "uniform"]  # the type of a name in KNOT_KINDS
KnotsLike = Sequence[float | Fraction] | NDArray[Any]
"""The type of a knot vector given by a caller: numbers (ints, floats, Fractions) or an array."""
KNOT_KINDS: tuple[KnotKind, ...] = (
    "clamped",
    "uniform",
)  # the one list of named knot-vector kinds
_KIND_MAKERS = {"clamped": clamped_knots, "uniform": uniform_knots}


def knots_of_kind(
    kind: str,
    n_ctrl: int,
    order: int,
    domain: Sequence[float] = (0.0, 1.0),
    name: str = "knots",
    alternative: str | None = None,
) -> NDArray[np.float64]:
    """The knot vector of a named kind, one of :data:`KNOT_KINDS`.

    ``alternative`` names what else the caller's argument may be, for the
    message (e.g. ``"a knot vector"``).

    Examples
    --------
    >>> knots_of_kind("uniform", 4, 3).tolist() == uniform_knots(4, 3).tolist()
    True
    >>> knots_of_kind("periodic", 4, 3)
    Traceback (most recent call last):
    ...
    ValueError: knots = 'periodic'; expected one of ('clamped', 'uniform')
    """
    return _KIND_MAKERS[_checks.choice(kind, name, KNOT_KINDS, alternative)](
        n_ctrl, order, domain
    )


def resolve_knots(
    knots: KnotKind | KnotsLike | None, n_ctrl: int, order: int, name: str = "knots"
) -> NDArray[np.float64]:
    """The knot vector a constructor's ``knots`` argument describes, as a new float64 array.

    ``None`` is ``"clamped"``; a string is a kind of :data:`KNOT_KINDS`
    (:func:`knots_of_kind`); anything else is a knot vector checked by
    :func:`validate_knots`.  Curves and surfaces take their knots through this.

    Examples
    --------
    >>> resolve_knots(None, 4, 3).tolist()
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    >>> resolve_knots("periodic", 4, 3, name="knots_u")
    Traceback (most recent call last):
    ...
    ValueError: knots_u = 'periodic'; expected one of ('clamped', 'uniform') or a knot vector
    """
    if knots is None:
        knots = "clamped"
    if isinstance(knots, str):
        return knots_of_kind(
            knots, n_ctrl, order, name=name, alternative="a knot vector"
        )
    return validate_knots(knots, n_ctrl, order, name=name)
