"""A basis set-up as notebook 03's explorer offers it: order, number of functions, knot kind, knots.

:func:`basis_state` validates one set-up and writes its knot vector out;
the explorer in :mod:`nblib.widgets` only draws what it returns.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks
from . import knots as _knots
from ._frozen import Frozen, frozen
from .knots import (
    clamped_knots,
    knots_of_kind,
    parameter_range,
    validate_knots,
    validate_order,
)

__all__ = [
    "KNOT_KINDS",
    "BasisState",
    "basis_state",
    "default_interior",
    "showcase_interior",
]

KNOT_KINDS = (*_knots.KNOT_KINDS, "custom")
"""The set-ups the basis explorer offers: the named kinds of :data:`nblib.knots.KNOT_KINDS`, then
``"custom"`` (clamped ends, interior knots given)."""


@frozen
class BasisState(Frozen):
    """One basis set-up: order, number of functions, knot kind and the knots."""

    order: int
    n_ctrl: int
    kind: str
    knots: tuple[float, ...]
    parameter_range: tuple[float, float]

    @property
    def degree(self) -> int:
        """``order - 1``."""
        return self.order - 1

    @property
    def interior(self) -> tuple[float, ...]:
        """The knots strictly inside the parameter range."""
        lo, hi = self.parameter_range
        return tuple(v for v in self.knots if lo < v < hi)

    @property
    def text(self) -> str:
        knots = ", ".join(f"{v:g}" for v in self.knots)
        lo, hi = self.parameter_range
        return (
            f"order {self.order} (degree {self.degree}), {self.n_ctrl} basis functions, {self.kind} knots "
            f"[{knots}]; parameter range [{lo:g}, {hi:g}]"
        )

    def __str__(self) -> str:
        return self.text


def default_interior(n_ctrl: int, order: int) -> tuple[float, ...]:
    """Equally spaced interior knots for ``kind="custom"``, rounded to the slider step 0.01.

    Examples
    --------
    >>> default_interior(5, 3)
    (0.33, 0.67)
    """
    order, n_ctrl = validate_order(order, n_ctrl)
    return tuple(round(float(v), 2) for v in clamped_knots(n_ctrl, order)[order:n_ctrl])


def showcase_interior(n_ctrl: int, order: int) -> tuple[float, ...]:
    """Interior knots that show what only ``kind="custom"`` can: the basis explorer's custom default.

    Equally spaced interior knots would repeat the clamped case
    (:func:`default_interior`).  With at least two interior knots and
    ``order >= 2`` the middle distinct knot of ``n_ctrl - order - 1`` equally
    spaced ones is doubled (a knot of multiplicity 2: the continuity drops
    to :math:`C^{order-3}` there, and for order 3 one function reaches 1);
    with one interior knot, or for order 1 (where a repeated knot would be
    an empty span), the knots are graded, :math:`t = (a/(n+1))^2`, so the
    spans are unequal.  Rounded to the explorer's slider step 0.01.  No
    interior knot (``n_ctrl == order``) leaves nothing to choose: ``()``.

    Examples
    --------
    >>> showcase_interior(5, 3)          # one double knot
    (0.5, 0.5)
    >>> showcase_interior(7, 3)          # 0.25, 0.5, 0.75 with the middle one doubled
    (0.25, 0.5, 0.5, 0.75)
    >>> showcase_interior(4, 3), showcase_interior(4, 1)   # graded: (1/2)^2; (1/4)^2, (2/4)^2, (3/4)^2
    ((0.25,), (0.06, 0.25, 0.56))
    >>> showcase_interior(4, 4)
    ()
    """
    order, n_ctrl = validate_order(order, n_ctrl)
    n_inner = n_ctrl - order
    if n_inner == 0:
        return ()
    if order == 1 or n_inner == 1:
        return tuple(round(((a + 1) / (n_inner + 1)) ** 2, 2) for a in range(n_inner))
    distinct = [round((a + 1) / n_inner, 2) for a in range(n_inner - 1)]
    middle = (n_inner - 2) // 2
    return tuple(distinct[: middle + 1] + distinct[middle:])


def basis_state(
    order: int = 3,
    n_ctrl: int = 4,
    kind: str = "clamped",
    interior: ArrayLike | None = None,
    max_ctrl: int | None = None,
) -> BasisState:
    """Validate a basis set-up and build its knot vector.

    Parameters
    ----------
    order : int
        Order (``degree = order - 1``), ``1 <= order <= n_ctrl``.
    n_ctrl : int
        Number of basis functions (control points).
    kind : {"clamped", "uniform", "custom"}
        ``"custom"`` is clamped at 0 and 1 with the ``n_ctrl - order``
        interior knots given by ``interior`` (non-decreasing, inside [0, 1],
        none repeated more than ``order`` times counting the end knots).
    interior : sequence of float, optional
        Interior knots for ``"custom"``; default equally spaced.  Given with
        another kind it is an error (it would be ignored).
    max_ctrl : int, optional
        The largest ``n_ctrl`` (and order) the caller can show, e.g. the
        explorer's slider maximum; a larger one is refused instead of clipped.

    Returns
    -------
    BasisState

    Examples
    --------
    >>> basis_state(3, 4).knots
    (0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0)
    >>> basis_state(3, 5, "custom", [0.2, 0.3]).knots
    (0.0, 0.0, 0.0, 0.2, 0.3, 1.0, 1.0, 1.0)
    >>> basis_state(3, 5, "custom", [0.6, 0.3])
    Traceback (most recent call last):
    ...
    ValueError: interior[1] = 0.3 (knot t_4) is smaller than its left neighbour interior[0] = 0.6 (knot t_3); the knots must not cross
    >>> basis_state(5, 4)
    Traceback (most recent call last):
    ...
    ValueError: order = 5 is larger than the number of control points n_ctrl = 4; expected 1 <= order <= n_ctrl
    >>> basis_state(3, 10, max_ctrl=8)
    Traceback (most recent call last):
    ...
    ValueError: n_ctrl = 10; expected n_ctrl <= 8
    """
    order, n_ctrl = validate_order(order, n_ctrl)
    if max_ctrl is not None:
        max_ctrl = _checks.integer(max_ctrl, "max_ctrl", minimum=1)
        _checks.integer(n_ctrl, "n_ctrl", maximum=max_ctrl)
    kind = _checks.choice(kind, "kind", KNOT_KINDS)
    if kind != "custom":
        if interior is not None:
            raise ValueError(
                f"interior = {interior!r:.60} is only used with kind = 'custom', not {kind!r}"
            )
        knots = knots_of_kind(kind, n_ctrl, order, name="kind")
    else:
        knots = validate_knots(
            _custom_knots(order, n_ctrl, interior), n_ctrl, order, name="knots"
        )
    return BasisState(
        order=order,
        n_ctrl=n_ctrl,
        kind=kind,
        knots=tuple(float(v) for v in knots),
        parameter_range=parameter_range(knots, order),
    )


def _custom_knots(
    order: int, n_ctrl: int, interior: ArrayLike | None
) -> NDArray[np.float64]:
    """Clamped ends at 0 and 1 around the checked ``interior`` knots (named as the caller gave them)."""
    n_inner = n_ctrl - order
    if interior is None:
        inner = np.array(default_interior(n_ctrl, order), dtype=float)
    else:
        if not hasattr(interior, "__len__"):
            raise TypeError(
                f"interior = {interior!r:.60} ({type(interior).__name__}); expected a sequence of {n_inner} knots"
            )
        inner = _checks.reals(interior, "interior", ndim=1)
    if inner.size != n_inner:
        raise ValueError(
            f"interior has {inner.size} knots; order {order} with {n_ctrl} control points needs "
            f"n_ctrl - order = {n_inner}"
        )
    for a, v in enumerate(inner):
        if not 0.0 <= v <= 1.0:
            raise ValueError(
                f"interior[{a}] = {float(v)!r} (knot t_{order + a}) is outside [0, 1]"
            )
        if a and v < inner[a - 1]:
            raise ValueError(
                f"interior[{a}] = {float(v):g} (knot t_{order + a}) is smaller than its left neighbour "
                f"interior[{a - 1}] = {float(inner[a - 1]):g} (knot t_{order + a - 1}); the knots must not cross"
            )
    return np.concatenate([np.zeros(order), inner, np.ones(order)])
