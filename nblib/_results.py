"""The evaluation results that curves and surfaces share (private module; public names in :mod:`nblib`).

One return convention (:class:`_Values`): a frozen object with one array per
field, read as an attribute (``result.truth``) or by name
(``result["truth"]``) and iterated like a mapping over the field names; the
parameters (``t``, ``u``, ``w`` or ``x``, ``y``) are attributes only.  The
arrays are frozen by :mod:`nblib._frozen` (read-only, and the flag cannot be
switched back); ``copy``, ``deepcopy`` and ``pickle`` go through the
constructor.

This module sits below :mod:`nblib.curve` and :mod:`nblib.surface` and imports
neither, so the surface can build curves (isocurves) without an import circle.

Examples
--------
>>> import numpy as np
>>> p = CurvePoints(t=np.array([0.0]), x=np.array([1.0]), y=np.array([2.0]),
...                 truth=np.array([0.5]), indeterminacy=np.array([0.1]), falsity=np.array([0.2]))
>>> list(p), float(p["truth"][0])
(['x', 'y', 'truth', 'indeterminacy', 'falsity'], 0.5)
>>> p.truth[0] = 1.0
Traceback (most recent call last):
...
ValueError: assignment destination is read-only
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any, ClassVar, TypeVar

import numpy as np
from numpy.typing import NDArray

from ._frozen import Frozen, adopt, frozen
from .neutrosophic import FIELDS, MEMBERSHIP_NAMES

__all__ = ["CurvePoints", "SurfaceGrid", "SurfacePoints", "MembershipPoints"]

_V = TypeVar("_V", bound="_Values")


class _Values(Frozen, Mapping):
    """Base of the evaluation results: frozen arrays, one per field, also read by name.

    Built by the constructor, the arrays are frozen by :mod:`nblib._frozen`
    (copied into immutable memory).  Evaluation builds its results with
    :meth:`_adopt` instead: its output arrays are fresh and private, so they
    are frozen where they are (:func:`nblib._frozen.adopt`: read-only views of
    a read-only owner, no copy of a grid that may be hundreds of MB); copies
    and pickles go through the constructor.
    """

    __slots__ = ()
    _NAMES: tuple[str, ...] = FIELDS
    __dataclass_fields__: ClassVar[dict[str, Any]]  # set by @frozen on the subclasses

    @classmethod
    def _adopt(cls: type[_V], **fields: NDArray[Any]) -> _V:
        """The result over arrays the library has just made and holds nowhere else (no copy)."""
        if set(fields) != set(cls.__dataclass_fields__):
            raise TypeError(
                f"{cls.__name__} needs the fields {tuple(cls.__dataclass_fields__)}"
            )
        obj = cls.__new__(cls)
        for name, value in fields.items():
            object.__setattr__(obj, name, adopt(value))
        return obj

    def __getitem__(self, name: str) -> NDArray[np.float64]:
        if name not in self._NAMES:
            raise KeyError(f"{name!r}; expected one of {self._NAMES}")
        return getattr(self, name)

    def __iter__(self) -> Iterator[str]:
        return iter(self._NAMES)

    def __len__(self) -> int:
        return len(self._NAMES)

    __eq__ = object.__eq__
    __hash__ = None  # type: ignore[assignment]


@frozen(eq=False)
class CurvePoints(_Values):
    """Curve values at parameters ``t``; every array has shape ``(len(t),)``.

    The library's one return convention for evaluation results (as
    :class:`SurfaceGrid`): an attribute per field, also read by name
    (``points["truth"]``) and iterated over the field names; ``t`` is an
    attribute only.  For ``derivative = d > 0`` the fields hold the d-th
    derivatives (rates: memberships' derivatives are not degrees and may
    leave [0, 1]).
    """

    t: NDArray[np.float64]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    truth: NDArray[np.float64]
    indeterminacy: NDArray[np.float64]
    falsity: NDArray[np.float64]


@frozen(eq=False)
class SurfaceGrid(_Values):
    """Surface values on the tensor grid ``u x w``; every array has shape ``(len(u), len(w))``.

    Examples
    --------
    >>> from nblib import NBSplineSurface, paper_example
    >>> g = NBSplineSurface(paper_example(), 4, 3).evaluate([0.0, 1.0], [0.0])
    >>> list(g), g["truth"].tolist() == g.truth.tolist()
    (['x', 'y', 'truth', 'indeterminacy', 'falsity'], True)
    """

    u: NDArray[np.float64]
    w: NDArray[np.float64]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    truth: NDArray[np.float64]
    indeterminacy: NDArray[np.float64]
    falsity: NDArray[np.float64]


@frozen(eq=False)
class SurfacePoints(_Values):
    """Surface values at paired parameters ``(u[a], w[a])``; every array has shape ``(len(u),)``."""

    u: NDArray[np.float64]
    w: NDArray[np.float64]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    truth: NDArray[np.float64]
    indeterminacy: NDArray[np.float64]
    falsity: NDArray[np.float64]


@frozen(eq=False)
class MembershipPoints(_Values):
    """The three memberships at scattered points ``(x[a], y[a])`` (what a fitted surface predicts)."""

    _NAMES = MEMBERSHIP_NAMES

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    truth: NDArray[np.float64]
    indeterminacy: NDArray[np.float64]
    falsity: NDArray[np.float64]
