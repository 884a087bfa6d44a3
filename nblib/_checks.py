"""The one home of input validation for :mod:`nblib` (private module).

Every public function of the library checks its arguments with these
helpers, so one kind of bad input gives one kind of error everywhere, and
the message names the argument, the position of the first bad entry and the
value.  One exception per condition:

``TypeError``
    the value has the wrong type: a bool where a number is expected, a float
    or a bool used as an index, a complex number, a string, ``None``, an
    unordered collection (``set``) where an order is expected.
``ValueError``
    the type is right but the value is not: outside a range, not finite,
    too large for a float, a knot vector that decreases, a malformed text.
:class:`NetIndexError` (an ``IndexError`` that is also a ``ValueError``)
    an integer index outside ``0 <= index < size``.

Checked helpers (``name`` is the argument's name as the caller sees it; it
goes into the message, e.g. ``knots_u[3]``):

``integer(value, name, minimum=None, maximum=None)``
    a Python ``int`` from an integral value (``int``, ``numpy.integer``,
    sympy ``Integer``); bools and floats (even ``2.0``) refused.
``index(value, name, size)``
    an integer index ``0 <= value < size`` (:class:`NetIndexError` outside).
``real(value, name, minimum=None, maximum=None, finite=True)``
    a ``float`` from a real number (``int``, ``float``, ``Fraction``, numpy
    reals, sympy ``Rational``/``Float``); bool, complex, strings refused; an
    integer too large for a float is a ``ValueError``.
``reals(values, name, ndim=1, shape=None, finite=True)`` (``ndim=None``: any shape)
    a new float64 array of real numbers (a scalar is accepted for ``ndim=1``
    and becomes length 1); ragged or wrongly shaped input is a ``ValueError``
    naming ``name``; the first bad entry is named as ``name[i]`` /
    ``name[i, j]``.
``membership(value, name)`` / ``memberships(array, name, ndim=2, shape=None)``
    a membership degree / a float array of them, each finite and in [0, 1]
    (``ndim=None`` accepts any shape, scalars included).
``choice(value, name, options, alternative=None)``
    ``value`` if it is one of ``options`` (a ``TypeError`` if it is not even
    a string when the options are strings).
``order(value, n_ctrl, name="order", minimum=1, along=None)``
    ``(order, n_ctrl)`` as ints with ``minimum <= order <= n_ctrl``.
``positive(value, name, finite=True)``
    a real number ``> 0`` (finite unless ``finite=False``), as a float.
``weights(values, name="weights", shape=None)``
    rational weights: finite, ``> 0``, with ratios a float can carry.
``in_range(t, lo, hi, name, detail="", scalar=False)``
    every entry of the float array ``t`` in ``[lo, hi]`` (NaN refused); a
    scalar argument is named ``name``, an entry of a sequence ``name[a]``.
``mapping(value, name)``
    ``value`` if it is a mapping (``dict`` and the like).
``flag(value, name)``
    ``bool(value)`` for ``True``/``False`` (numpy bools too); anything else,
    ``0``, ``1`` and ``"no"`` included, is a ``TypeError``.
``instance(value, name, kinds, expected)``
    ``value`` if it is an instance of ``kinds`` (a type or a tuple of types);
    ``expected`` says in words what was expected.
``text(value, name)`` / ``unique_keys(pairs)``
    JSON/CSV input: a bounded ``str`` (UTF-8 bytes decoded, BOM dropped) /
    the ``json.loads`` hook that refuses repeated keys.

Generic checks only: the domain rules live with their objects -- knot
vectors in :mod:`nblib.knots` (``validate_knots``,
``validate_knots_for_order``), membership names and tuple orders in
:mod:`nblib.neutrosophic` (``MEMBERSHIP_NAMES``, ``FIELDS``,
``parse_membership_order``).  The unchecked fast paths the library's own
loops use (the role of scipy's ``BSpline.construct_fast``) are in
:mod:`nblib._kernels`.

Examples
--------
>>> integer(3, "order")
3
>>> integer(True, "order")
Traceback (most recent call last):
...
TypeError: order = True is a bool; expected an integer
>>> index(1.5, "i", 4)
Traceback (most recent call last):
...
TypeError: i = 1.5 (float) is not an integer index
>>> real(1 + 2j, "u")
Traceback (most recent call last):
...
TypeError: u = (1+2j) is not a real number (complex)
>>> positive(-1, "radius")
Traceback (most recent call last):
...
ValueError: radius = -1.0; expected a finite number > 0
"""

from __future__ import annotations

import numbers
from collections.abc import Collection, Iterable, Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "NetIndexError",
    "integer",
    "index",
    "real",
    "reals",
    "membership",
    "memberships",
    "choice",
    "order",
    "positive",
    "weights",
    "in_range",
    "mapping",
    "flag",
    "instance",
    "text",
    "unique_keys",
]

MAX_CTRL = 10_000_000  # control points per direction (more would only exhaust memory)
MAX_TEXT = 200_000_000  # characters of JSON/CSV text read at most (a 1000 x 1000 net is about 100 MB of CSV)


class NetIndexError(IndexError, ValueError):
    """An index outside its range: an IndexError that is also a ValueError.

    Code that catches the library's input errors (``ValueError``/``TypeError``)
    catches this one too.
    """


def _is_bool(value: object) -> bool:
    return isinstance(value, (bool, np.bool_))


def _describe(value: object) -> str:
    """``repr(value)`` on one line (whitespace runs, e.g. line breaks, become one space), at most 80 characters.

    >>> _describe(np.eye(2))
    'array([[1., 0.], [0., 1.]])'
    """
    text = " ".join(repr(value).split())
    if len(text) > 80:
        text = text[:77] + "..."
    return text


# -- scalars -------------------------------------------------------------
def integer(
    value: object, name: str, minimum: int | None = None, maximum: int | None = None
) -> int:
    """``int(value)`` for an integral, non-bool value in ``[minimum, maximum]``."""
    if _is_bool(value):
        raise TypeError(f"{name} = {value!r} is a bool; expected an integer")
    if not isinstance(value, numbers.Integral):
        raise TypeError(
            f"{name} = {_describe(value)} ({type(value).__name__}) is not an integer"
        )
    value = int(value)
    if minimum is not None and value < minimum:
        raise ValueError(f"{name} = {value}; expected {name} >= {minimum}")
    if maximum is not None and value > maximum:
        raise ValueError(f"{name} = {value}; expected {name} <= {maximum}")
    return value


def index(value: object, name: str, size: int) -> int:
    """``int(value)`` for an integer index with ``0 <= value < size``."""
    if _is_bool(value):
        raise TypeError(f"{name} = {value!r} is a bool, not an integer index")
    if not isinstance(value, numbers.Integral):
        raise TypeError(
            f"{name} = {_describe(value)} ({type(value).__name__}) is not an integer index"
        )
    value = int(value)
    if not 0 <= value < size:
        raise NetIndexError(
            f"{name} = {value} is out of range; expected 0 <= {name} < {size}"
        )
    return value


def _real_scalar(value: object, name: str) -> float:
    """float(value) for a real number; the type and overflow checks of :func:`real`."""
    if _is_bool(value):
        raise TypeError(f"{name} = {value!r} is not a real number (bool)")
    if isinstance(value, (float, np.floating)):
        return float(value)
    if not isinstance(value, numbers.Real) and not (
        # exact sympy reals that are not numbers.Real subclasses (sqrt(2), pi)
        getattr(value, "is_number", False) is True
        and getattr(value, "is_extended_real", False) is True
    ):
        raise TypeError(
            f"{name} = {_describe(value)} is not a real number ({type(value).__name__})"
        )
    try:
        out = float(value)  # type: ignore[arg-type]
    except OverflowError:
        raise ValueError(
            f"{name} = {_describe(value)} is too large for a float"
        ) from None
    except (TypeError, ValueError):
        raise TypeError(
            f"{name} = {_describe(value)} is not a real number ({type(value).__name__})"
        ) from None
    return out


def real(
    value: object,
    name: str,
    minimum: float | None = None,
    maximum: float | None = None,
    finite: bool = True,
) -> float:
    """``float(value)`` for a real (finite, if asked) number in ``[minimum, maximum]``."""
    out = _real_scalar(value, name)
    if finite and not np.isfinite(out):
        raise ValueError(
            f"{name} = {out!r} is not finite; expected a finite real number"
        )
    if minimum is not None and not out >= minimum:
        raise ValueError(f"{name} = {out!r}; expected {name} >= {minimum}")
    if maximum is not None and not out <= maximum:
        raise ValueError(f"{name} = {out!r}; expected {name} <= {maximum}")
    return out


def membership(value: object, name: str = "membership") -> float:
    """A membership degree: a finite real number in [0, 1], as a float."""
    out = _real_scalar(value, name)
    if not np.isfinite(out):
        raise ValueError(f"{name} = {out!r} is not finite; expected a number in [0, 1]")
    if not 0.0 <= out <= 1.0:
        raise ValueError(
            f"{name} = {out!r} is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1"
        )
    return out


def choice(
    value: Any, name: str, options: Collection[Any], alternative: str | None = None
) -> Any:
    """``value`` if it is one of ``options``.

    ``alternative`` names what else the caller accepts (it is added to the
    message: ``expected one of (...) or <alternative>``).

    Examples
    --------
    >>> choice("periodic", "knots_u", ("clamped", "uniform"), alternative="a knot vector")
    Traceback (most recent call last):
    ...
    ValueError: knots_u = 'periodic'; expected one of ('clamped', 'uniform') or a knot vector
    """
    expected = f"expected one of {tuple(options)}" + (
        f" or {alternative}" if alternative else ""
    )
    if all(isinstance(o, str) for o in options) and not isinstance(value, str):
        raise TypeError(
            f"{name} = {_describe(value)} ({type(value).__name__}); {expected}"
        )
    if value not in options:
        raise ValueError(f"{name} = {_describe(value)}; {expected}")
    return value


def text(value: object, name: str) -> str:
    r"""``value`` as a ``str`` (UTF-8 ``bytes`` decoded) without a leading byte-order mark.

    At most ``MAX_TEXT`` characters are accepted.

    Examples
    --------
    >>> text("\N{BYTE ORDER MARK}x,y".encode("utf-8"), "text")
    'x,y'
    >>> text(3, "text")
    Traceback (most recent call last):
    ...
    TypeError: text must be a str (or UTF-8 bytes), got int
    """
    if isinstance(value, (bytes, bytearray)):
        try:
            value = bytes(value).decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            raise ValueError(f"{name} is not UTF-8: {exc}") from None
    if not isinstance(value, str):
        raise TypeError(
            f"{name} must be a str (or UTF-8 bytes), got {type(value).__name__}"
        )
    if len(value) > MAX_TEXT:
        raise ValueError(
            f"{name} has {len(value)} characters; more than {MAX_TEXT} is refused"
        )
    return value[1:] if value.startswith("\ufeff") else value


def unique_keys(pairs: Sequence[tuple[str, Any]]) -> dict[str, Any]:
    """``dict(pairs)`` unless a key repeats: the ``object_pairs_hook`` of ``json.loads`` for documents we read.

    Examples
    --------
    >>> import json
    >>> json.loads('{"a": 1, "a": 2}', object_pairs_hook=unique_keys)
    Traceback (most recent call last):
    ...
    ValueError: JSON repeats the keys ['a']; each key may appear once
    """
    keys = [k for k, _ in pairs]
    dup = sorted({k for k in keys if keys.count(k) > 1})
    if dup:
        raise ValueError(f"JSON repeats the keys {dup}; each key may appear once")
    return dict(pairs)


def mapping(value: object, name: str) -> Mapping[Any, Any]:
    """``value`` if it is a mapping."""
    if not isinstance(value, Mapping):
        raise TypeError(
            f"{name} must be a mapping (e.g. a dict), got {type(value).__name__}"
        )
    return value


def flag(value: object, name: str) -> bool:
    """``bool(value)`` for a bool (``True``, ``False``, numpy bools): the one "expected True or False" check.

    Examples
    --------
    >>> flag(np.True_, "legend")
    True
    >>> flag("no", "legend")
    Traceback (most recent call last):
    ...
    TypeError: legend = 'no' (str); expected True or False
    """
    if not _is_bool(value):
        raise TypeError(
            f"{name} = {_describe(value)} ({type(value).__name__}); expected True or False"
        )
    return bool(value)


def instance(
    value: Any, name: str, kinds: type | tuple[type, ...], expected: str
) -> Any:
    """``value`` if it is an instance of ``kinds``; else a ``TypeError`` saying ``expected``.

    Examples
    --------
    >>> instance(2.5, "ax", (list, type(None)), "a matplotlib axes or None")
    Traceback (most recent call last):
    ...
    TypeError: ax = 2.5 (float); expected a matplotlib axes or None
    """
    if not isinstance(value, kinds):
        raise TypeError(
            f"{name} = {_describe(value)} ({type(value).__name__}); expected {expected}"
        )
    return value


# -- arrays ---------------------------------------------------------------
def entry(name: str, idx: Iterable[Any]) -> str:
    return f"{name}[{', '.join(str(int(v)) for v in idx)}]"


def reals(
    values: ArrayLike,
    name: str,
    ndim: int | None = 1,
    shape: Sequence[int] | None = None,
    finite: bool = True,
) -> NDArray[np.float64]:
    """A new float64 array of real numbers with ``ndim`` dimensions (and ``shape``)."""
    kind = (
        "a 2-D array of real numbers" if ndim == 2 else "real numbers"
    )  # ndim=None: any shape
    if isinstance(values, (str, bytes)):
        raise TypeError(f"{name} must be {kind}, got a string {_describe(values)}")
    if values is None:
        raise TypeError(f"{name} = None is not a real number (NoneType)")
    if isinstance(values, (set, frozenset, Mapping)):
        raise TypeError(
            f"{name} must be an ordered sequence of real numbers, got {type(values).__name__}"
        )
    if np.ma.isMaskedArray(values) and np.ma.getmaskarray(values).any():
        idx = tuple(int(v) for v in np.argwhere(np.ma.getmaskarray(values))[0])
        raise ValueError(
            f"{entry(name, idx) if idx else name} is masked; give the values to use, not a mask"
        )
    if not isinstance(values, (np.ndarray, list, tuple)) and hasattr(
        values, "__array__"
    ):
        values = np.asarray(
            values
        )  # pandas, xarray...: their dtype says whether they are real numbers
    if isinstance(values, np.ndarray) and values.dtype.kind in "iuf":
        out = np.array(values, dtype=np.float64, copy=True, subok=False)
    else:
        try:
            arr = np.array(values, dtype=object)
        except ValueError:
            raise ValueError(
                f"{name} is ragged: its rows have different lengths"
            ) from None
        except RecursionError:
            raise ValueError(f"{name} is nested too deeply; expected {kind}") from None
        if arr.ndim > 8:  # deep nesting: refuse before looking at every entry
            raise ValueError(
                f"{name} is nested {arr.ndim} levels deep; expected {kind}"
            )
        if arr.dtype == object and any(
            isinstance(v, (list, tuple, np.ndarray, set, frozenset, Mapping))
            for v in arr.flat
        ):
            raise ValueError(f"{name} is ragged: its rows have different lengths")
        out = np.empty(arr.shape, dtype=np.float64)
        for idx, v in np.ndenumerate(arr):
            out[idx] = _real_scalar(v, entry(name, idx) if idx else name)
    if ndim == 1 and out.ndim == 0:
        out = out.reshape(1)
    if ndim is not None and out.ndim != ndim:
        dims = {1: "one", 2: "two"}.get(ndim, str(ndim))
        raise ValueError(f"{name} must be {dims}-dimensional, got shape {out.shape}")
    if shape is not None and out.shape != tuple(shape):
        raise ValueError(f"{name} has shape {out.shape}, expected {tuple(shape)}")
    if finite:
        bad = np.argwhere(~np.isfinite(np.atleast_1d(out)))
        if bad.size:
            idx = tuple(bad[0]) if out.ndim else ()
            raise ValueError(
                f"{entry(name, idx) if idx else name} = {float(out[idx])!r} is not finite"
            )
    return out


def memberships(
    values: ArrayLike,
    name: str,
    ndim: int | None = 2,
    shape: Sequence[int] | None = None,
) -> NDArray[np.float64]:
    """A float64 array of membership degrees (finite, in [0, 1]); ``ndim=None``: any shape.

    A float64 array is checked in place (not copied); anything else is
    converted by :func:`reals` first.
    """
    if isinstance(values, np.ndarray) and values.dtype == np.float64:
        out = values
        if (
            ndim is not None
            and out.ndim != ndim
            or shape is not None
            and out.shape != tuple(shape)
        ):
            out = reals(values, name, ndim=ndim, shape=shape, finite=False)
    else:
        out = reals(values, name, ndim=ndim, shape=shape, finite=False)
    bad = np.argwhere(
        np.atleast_1d(~((out >= 0) & (out <= 1)))
    )  # NaN fails both comparisons
    if bad.size:
        idx = tuple(bad[0]) if out.ndim else ()
        where = entry(name, idx) if idx else name
        value = float(out[idx])
        if not np.isfinite(value):
            raise ValueError(
                f"{where} = {value!r} is not finite; expected a number in [0, 1]"
            )
        raise ValueError(
            f"{where} = {value!r} is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1"
        )
    return out


def in_range(
    t: NDArray[np.float64],
    lo: float,
    hi: float,
    name: str,
    detail: str = "",
    scalar: bool = False,
) -> None:
    """Raise unless every entry of the float array ``t`` is in ``[lo, hi]`` (NaN is not).

    The message names the first bad entry ``name[a]``, or ``name`` when the
    caller was given a scalar (``scalar=True``; ``t`` is then its length-1 array).

    Examples
    --------
    >>> in_range(np.array([2.0]), 0.0, 1.0, "u", scalar=True)
    Traceback (most recent call last):
    ...
    ValueError: u = 2.0 is outside the parameter range [0.0, 1.0]
    >>> in_range(np.array([0.5, 2.0]), 0.0, 1.0, "u")
    Traceback (most recent call last):
    ...
    ValueError: u[1] = 2.0 is outside the parameter range [0.0, 1.0]
    """
    bad = np.flatnonzero(~((t >= lo) & (t <= hi)))
    if bad.size:
        a = int(bad[0])
        where = name if scalar else f"{name}[{a}]"
        raise ValueError(
            f"{where} = {float(t[a])!r} is outside the parameter range [{lo!r}, {hi!r}]{detail}"
        )


# -- orders ----------------------------------------------------------------
def order(
    value: object,
    n_ctrl: object,
    name: str = "order",
    minimum: int = 1,
    along: str | None = None,
    what: str = "control points",
) -> tuple[int, int]:
    """``(int(order), int(n_ctrl))`` with ``minimum <= order <= n_ctrl``.

    With ``along`` (``"u"`` or ``"w"``) the message says the bound is the
    number of ``what`` along that direction (``order_u``, ``order_w``).
    """
    value = integer(value, name)
    n_ctrl = integer(n_ctrl, "n_ctrl")
    if n_ctrl < 1:
        raise ValueError(f"n_ctrl = {n_ctrl}; expected at least 1 control point")
    if n_ctrl > MAX_CTRL:
        raise ValueError(
            f"n_ctrl = {n_ctrl}; at most {MAX_CTRL:,} control points per direction are supported"
        )
    if along is not None:
        if not minimum <= value <= n_ctrl:
            raise ValueError(
                f"{name} = {value}; expected {minimum} <= {name} <= {n_ctrl} (the number of {what} along {along})"
            )
        return value, n_ctrl
    if value < minimum:
        raise ValueError(
            f"{name} = {value}; expected an order >= {minimum} (order = degree + 1)"
        )
    if value > n_ctrl:
        raise ValueError(
            f"{name} = {value} is larger than the number of control points n_ctrl = {n_ctrl}; "
            f"expected {minimum} <= {name} <= n_ctrl"
        )
    return value, n_ctrl


def positive(value: object, name: str, finite: bool = True) -> float:
    """``float(value)`` for a real number ``> 0``, finite unless ``finite=False`` (the one "must be positive" check).

    Examples
    --------
    >>> positive(2, "radius")
    2.0
    >>> positive(0.0, "radius")
    Traceback (most recent call last):
    ...
    ValueError: radius = 0.0; expected a finite number > 0
    """
    out = real(value, name, finite=finite)
    if not out > 0:  # NaN fails too
        raise ValueError(
            f"{name} = {out!r}; expected a {'finite ' if finite else ''}number > 0"
        )
    return out


def weights(
    values: ArrayLike, name: str = "weights", shape: Sequence[int] | None = None
) -> NDArray[np.float64]:
    """A new float64 array of rational weights: finite, ``> 0``, ratios a float can carry.

    Bools are refused like everywhere else; the first bad entry is named.
    A rational combination only depends on the ratios of the weights, so the
    smallest weight must be at least the smallest normal float times the
    largest (a smaller ratio underflows to a zero weight).

    Examples
    --------
    >>> weights([[1, 2], [3, 4]], shape=(2, 2)).tolist()
    [[1.0, 2.0], [3.0, 4.0]]
    >>> weights([[1.0, -1.0]])
    Traceback (most recent call last):
    ...
    ValueError: weights[0, 1] = -1.0; expected a finite weight > 0
    """
    ndim = 2 if shape is None else len(shape)
    arr = reals(values, name, ndim=ndim, finite=False)
    if shape is not None and arr.shape != tuple(shape):
        raise ValueError(
            f"{name} has shape {arr.shape}, expected {tuple(shape)} (one per control point)"
        )
    bad = np.argwhere(~(np.isfinite(arr) & (arr > 0)))
    if bad.size:
        idx = tuple(bad[0])
        raise ValueError(
            f"{entry(name, idx)} = {float(arr[idx])!r}; expected a finite weight > 0"
        )
    if arr.size:
        ratio = arr.min() / arr.max()
        if not ratio >= np.finfo(float).tiny:
            idx = np.unravel_index(np.argmin(arr), arr.shape)
            raise ValueError(
                f"{entry(name, idx)} = {float(arr[idx])!r} is {ratio:.3g} times the largest weight "
                f"{float(arr.max())!r}; ratios below {np.finfo(float).tiny:.3g} cannot be evaluated"
            )
    return arr
