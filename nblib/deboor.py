r"""De Boor's algorithm: a B-spline curve point by repeated linear interpolation.

On the knot span :math:`[t_s, t_{s+1})` holding the parameter ``t`` only the
``order`` control points :math:`P_{s-p}, \dots, P_s` act (``p = order - 1``
is the degree).  De Boor's algorithm cuts the corners of that piece of the
control polygon ``p`` times:

.. math::

    P_i^{[0]} = P_i, \qquad
    P_i^{[r]} = (1 - \alpha_{i,r})\, P_{i-1}^{[r-1]} + \alpha_{i,r}\, P_i^{[r-1]},
    \qquad
    \alpha_{i,r} = \frac{t - t_i}{t_{i+p+1-r} - t_i},

for ``r = 1 .. p`` and ``i = s-p+r .. s``.  Level ``r`` has ``order - r``
points; the last level is the single point :math:`C(t) = P_s^{[p]}`.  Every
:math:`\alpha_{i,r}` lies in ``[0, 1]``, so each new point lies on a segment
between two old ones: the scheme is a triangle of convex combinations.

The code is written plainly, one loop per level, because it *is* the lesson
of notebook 06; :func:`nblib.basis_matrix` is the fast path for many
parameters.
"""

from __future__ import annotations

import numbers
from collections.abc import Iterator, Sequence
from fractions import Fraction
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks
from ._frozen import Frozen, frozen
from .knots import KnotsLike, validate_knots_for_order

__all__ = ["de_boor", "DeBoorScheme", "is_exact"]


def is_exact(values: object) -> bool:
    """True when every entry is an ``int`` or a ``fractions.Fraction`` (no float, no bool).

    Such input is computed in exact rational arithmetic by :func:`de_boor`
    and the refinement routines of :mod:`nblib.refine`.

    Examples
    --------
    >>> from fractions import Fraction
    >>> is_exact([0, Fraction(1, 2), 1]), is_exact([0, 0.5, 1])
    (True, False)
    """
    flat = np.asarray(values, dtype=object).ravel()
    return all(
        isinstance(v, (numbers.Integral, Fraction))
        and not isinstance(v, (bool, np.bool_))
        for v in flat
    )


def _exact_array(values: object) -> NDArray[np.object_]:
    """An object array of Fractions (exact arithmetic with numpy broadcasting)."""
    arr = np.asarray(values, dtype=object)
    out = np.empty(arr.shape, dtype=object)
    for idx, v in np.ndenumerate(arr):
        out[idx] = Fraction(v)
    return out


def _check_exact_knots(knots: Sequence[Any], name: str = "knots") -> None:
    """Exact knots (Fractions) must be non-decreasing exactly, not only after rounding to floats.

    The float check of :func:`nblib.validate_knots` cannot see ``a > b`` when
    both round to the same float; in exact arithmetic that would give ratios
    above 1 and a non-monotone result.
    """
    for i in range(1, len(knots)):
        if knots[i] < knots[i - 1]:
            raise ValueError(
                f"{name} must be non-decreasing, but {name}[{i}] = {knots[i]} < {name}[{i - 1}] = {knots[i - 1]} "
                "(exactly; the two round to the same float)"
            )


@frozen(eq=False)
class DeBoorScheme(Frozen):
    """Every level of de Boor's triangular scheme at one parameter.

    Indexing and iteration run over the levels, so ``scheme[0]`` is the
    ``order`` control points active on the span and ``scheme[-1]`` holds the
    single point ``C(t)``.

    Attributes
    ----------
    t : float or Fraction
        The parameter.
    span : int
        Index ``s`` of the knot span ``[t_s, t_{s+1})`` holding ``t`` (the
        last non-empty span is closed at the right end of the range).
    levels : tuple of numpy.ndarray
        ``levels[r]`` has ``order - r`` rows (shape ``(order - r,)`` or
        ``(order - r, d)``); row ``a`` is :math:`P^{[r]}_{s-p+r+a}`.
    alphas : tuple of numpy.ndarray
        ``alphas[r]`` (``r >= 1``) are the ratios :math:`\\alpha_{i,r}` used to
        build level ``r``, one per row; ``alphas[0]`` is empty.
    """

    t: float | Fraction
    span: int
    levels: tuple[NDArray[Any], ...]
    alphas: tuple[NDArray[Any], ...]

    def __post_init__(self) -> None:
        # tuples of arrays: frozen entry by entry (a copy or an unpickled scheme brings fresh arrays)
        object.__setattr__(self, "levels", list(self.levels))
        object.__setattr__(self, "alphas", list(self.alphas))
        super().__post_init__()

    @property
    def point(self) -> Any:
        """The curve point ``C(t)``: the only row of the last level."""
        return self.levels[-1][0]

    @property
    def first_index(self) -> int:
        """Index ``s - p`` of the first control point on the span."""
        return self.span - (len(self.levels) - 1)

    def __len__(self) -> int:
        return len(self.levels)

    def __getitem__(self, r: int) -> NDArray[Any]:
        return self.levels[r]

    def __iter__(self) -> Iterator[NDArray[Any]]:
        return iter(self.levels)


def _find_span(t: Any, knots: Sequence[Any], order: int) -> int:
    """Largest ``s`` with ``knots[s] <= t < knots[s+1]``, the last non-empty span closed."""
    n_ctrl = len(knots) - order
    lo, hi = knots[order - 1], knots[n_ctrl]
    if not lo <= t <= hi:
        raise ValueError(
            f"t = {t!r} is outside the parameter range [{lo!r}, {hi!r}] "
            f"= [knots[{order - 1}], knots[{n_ctrl}]]"
        )
    s = order - 1
    while s + 1 < n_ctrl and knots[s + 1] <= t:
        s += 1
    while (
        knots[s] == knots[s + 1]
    ):  # t at the right end: step back to the last non-empty span
        s -= 1
    return s


def de_boor(
    knots: KnotsLike, order: int, control: ArrayLike, t: float | Fraction
) -> DeBoorScheme:
    r"""De Boor's algorithm at one parameter: all levels of the corner-cutting triangle.

    Parameters
    ----------
    knots : sequence of numbers, length ``n_ctrl + order``
        A valid knot vector (checked as :func:`nblib.validate_knots` does).
    order : int
        Order of the B-spline (``degree = order - 1``).
    control : array_like, shape (n_ctrl,) or (n_ctrl, d)
        Control values: numbers (one membership, say) or points.
    t : number
        A parameter in the range ``[knots[order-1], knots[n_ctrl]]``.

    Returns
    -------
    DeBoorScheme
        ``scheme[0]`` are the ``order`` control points active on the span of
        ``t``; ``scheme[r]`` has ``order - r`` points; ``scheme.point`` is
        ``C(t)``.  When ``knots``, ``control`` and ``t`` are all ``int`` or
        ``Fraction`` the arithmetic is exact (object arrays of Fractions);
        otherwise it is float64.

    Raises
    ------
    ValueError, TypeError
        Invalid knots or order, a control array of the wrong length, or a
        parameter outside the range.

    See Also
    --------
    nblib.basis_matrix : ``basis_matrix([t], knots, order) @ control`` is the same point.
    nblib.refine.insert_knot : knot insertion keeps one level of this scheme.

    Examples
    --------
    A quadratic (order 3) with one interior knot, exactly:

    >>> from fractions import Fraction as Fr
    >>> scheme = de_boor([0, 0, 0, 1, 2, 2, 2], 3, [0, 4, 8, 4], Fr(1, 2))
    >>> scheme.span
    2
    >>> [[str(value) for value in level] for level in scheme]
    [['0', '4', '8'], ['2', '5'], ['7/2']]
    >>> scheme.point
    Fraction(7, 2)

    Points in the plane, in floating point, agree with the basis matrix:

    >>> import numpy as np
    >>> from nblib import basis_matrix
    >>> P = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    >>> knots = [0, 0, 0, 0.5, 1, 1, 1]
    >>> scheme = de_boor(knots, 3, P, 0.3)
    >>> [level.shape for level in scheme]
    [(3, 2), (2, 2), (1, 2)]
    >>> bool(np.allclose(scheme.point, basis_matrix([0.3], knots, 3) @ P))
    True
    """
    order = _checks.integer(order, "order", minimum=1)
    validate_knots_for_order(
        knots, order
    )  # real, finite, length, monotone, multiplicity, range
    n_ctrl = len(knots) - order
    _checks.real(t, "t")
    ctrl = np.asarray(control, dtype=object)
    if ctrl.ndim not in (1, 2):
        raise ValueError(
            f"control must have shape (n_ctrl,) or (n_ctrl, d), got shape {ctrl.shape}"
        )
    _checks.reals(
        control, "control", ndim=ctrl.ndim
    )  # real and finite, first bad entry named
    if ctrl.shape[0] != n_ctrl:
        raise ValueError(
            f"control has {ctrl.shape[0]} rows; the knots and order need n_ctrl = len(knots) - order "
            f"= {len(knots)} - {order} = {n_ctrl}"
        )

    exact = is_exact(list(knots)) and is_exact(ctrl) and is_exact([t])
    if exact:
        knots, ctrl, t = (
            list(_exact_array(list(knots))),
            _exact_array(ctrl),
            Fraction(t),
        )
        _check_exact_knots(knots)
    else:
        knots, ctrl, t = [float(v) for v in knots], ctrl.astype(np.float64), float(t)

    degree = order - 1
    s = _find_span(t, knots, order)
    levels = [ctrl[s - degree : s + 1].copy()]  # level 0: P_{s-p} .. P_s
    alphas = [np.array([], dtype=object if exact else np.float64)]
    for r in range(1, order):  # one level per corner cut
        previous = levels[-1]
        rows, ratios = [], []
        for a, i in enumerate(range(s - degree + r, s + 1)):
            alpha = (t - knots[i]) / (knots[i + degree + 1 - r] - knots[i])
            rows.append((1 - alpha) * previous[a] + alpha * previous[a + 1])
            ratios.append(alpha)
        levels.append(
            np.array(rows, dtype=ctrl.dtype).reshape((len(rows),) + ctrl.shape[1:])
        )
        alphas.append(np.array(ratios, dtype=object if exact else np.float64))
    return DeBoorScheme(t=t, span=s, levels=tuple(levels), alphas=tuple(alphas))
