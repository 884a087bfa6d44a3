"""The one immutability mechanism of :mod:`nblib`'s result types (private module).

A result type is a :class:`Frozen` subclass decorated with :func:`frozen` (a
``dataclasses.dataclass(frozen=True)`` whose refusals say what happened)::

    @frozen(eq=False)
    class Something(Frozen):
        values: dict
        t: np.ndarray

When the instance is built, :meth:`Frozen.__post_init__` replaces every field
by :func:`freeze` of it:

* a numeric numpy array becomes a **read-only copy whose memory is an
  immutable ``bytes`` object** (``owndata`` is False and the base is not an
  array), so ``a.flags.writeable = True`` raises ``ValueError`` -- on the
  array and on its base alike; an array that is already frozen this way is
  shared, not copied again;
* an object array (labels) becomes a read-only view of a private read-only
  copy (numpy cannot put objects in a ``bytes`` buffer);
* a mapping becomes a ``types.MappingProxyType`` over a new dict of frozen
  values; a list or a tuple becomes a tuple of frozen values;
* anything else (numbers, strings, tuples, other immutable objects) is kept.

Setting or deleting an attribute raises ``dataclasses.FrozenInstanceError``
(an ``AttributeError``) saying ``"<Type> is immutable: cannot set 'name'"``.
``copy.copy``, ``copy.deepcopy`` and ``pickle`` go
through the constructor (:meth:`Frozen.__reduce__`), so a copy is checked and
frozen like the original.  A subclass with its own ``__post_init__`` (for
validation) calls ``super().__post_init__()`` at its end.

Examples
--------
>>> import copy
>>> import numpy as np
>>> @frozen(eq=False)
... class Pair(Frozen):
...     t: np.ndarray
...     values: dict
>>> p = Pair(np.array([0.0, 1.0]), {"truth": np.array([0.2, 0.4])})
>>> p.t = None
Traceback (most recent call last):
...
dataclasses.FrozenInstanceError: Pair is immutable: cannot set 't'; build a new one instead
>>> p.t.flags.writeable = True
Traceback (most recent call last):
...
ValueError: cannot set WRITEABLE flag to True of this array
>>> p.values["truth"] = None
Traceback (most recent call last):
...
TypeError: 'mappingproxy' object does not support item assignment
>>> q = copy.copy(p)
>>> q.values["truth"].tolist(), q.values["truth"].flags.writeable
([0.2, 0.4], False)
>>> copy.deepcopy(p).t.tolist()
[0.0, 1.0]
"""

from __future__ import annotations

import dataclasses
import types
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast, overload

import numpy as np
from numpy.typing import ArrayLike, DTypeLike, NDArray

_T = TypeVar("_T", bound=type)
_D = TypeVar("_D")

if TYPE_CHECKING:  # tells the type checker that @frozen makes dataclasses (PEP 681)
    from typing_extensions import dataclass_transform
else:

    def dataclass_transform(**kwargs: Any) -> Callable[[_D], _D]:
        return lambda decorator: decorator


__all__ = ["Frozen", "frozen", "freeze", "readonly", "adopt", "is_frozen_array"]


def is_frozen_array(value: object) -> bool:
    """Whether ``value`` is a numeric array frozen by :func:`readonly` (memory in a ``bytes`` object)."""
    if not isinstance(value, np.ndarray) or value.flags.writeable:
        return False
    base: object = value
    while isinstance(base, np.ndarray):
        base = base.base
    return isinstance(base, bytes)


def readonly(value: ArrayLike, dtype: DTypeLike | None = None) -> NDArray[Any]:
    """An immutable copy of an array: ``flags.writeable = True`` raises.

    Numeric arrays live in a ``bytes`` buffer (one copy; an array already
    frozen is returned as it is).  Object arrays are a read-only view of a
    private read-only copy.

    Examples
    --------
    >>> a = np.arange(3.0)
    >>> r = readonly(a)
    >>> a[0] = 9.0                      # the original is not shared
    >>> r.tolist(), r.flags.owndata, readonly(r) is r
    ([0.0, 1.0, 2.0], False, True)
    """
    arr = np.asarray(value) if dtype is None else np.asarray(value, dtype=dtype)
    if is_frozen_array(arr):
        return arr
    if arr.dtype.hasobject:
        base = np.array(arr, copy=True)
        base.flags.writeable = False
        out = base.view()
    else:
        out = np.frombuffer(
            np.ascontiguousarray(arr).tobytes(), dtype=arr.dtype
        ).reshape(arr.shape)
    out.flags.writeable = False
    return out


def adopt(array: NDArray[Any]) -> NDArray[Any]:
    """A read-only view of an array the library has just made and holds nowhere else, without a copy.

    The no-copy entry of this mechanism, for large fresh outputs (evaluation
    grids) where the copy of :func:`readonly` would cost time and memory:
    the memory owner is made read-only first, so ``flags.writeable = True``
    on the view raises.  Weaker than :func:`readonly` (the owner, reachable
    through ``.base``, could be switched back deliberately), so only for
    arrays no caller has seen; :func:`freeze` copies such an array again.

    Examples
    --------
    >>> v = adopt(np.zeros(3))
    >>> v.flags.writeable = True
    Traceback (most recent call last):
    ...
    ValueError: cannot set WRITEABLE flag to True of this array
    """
    root = array
    while isinstance(root.base, np.ndarray):
        root = root.base
    root.flags.writeable = False
    view = array.view()
    view.flags.writeable = False
    return view


def freeze(value: Any) -> Any:
    """``value`` made immutable: arrays by :func:`readonly`, mappings as read-only proxies, lists and tuples as
    tuples of frozen values."""
    if isinstance(value, np.ndarray):
        return readonly(value)
    if isinstance(value, Mapping):
        return types.MappingProxyType({k: freeze(v) for k, v in value.items()})
    if isinstance(value, list) or type(value) is tuple:
        return tuple(freeze(v) for v in value)
    return value


def _thaw(value: Any) -> Any:
    """What the constructor takes again (pickle cannot store a mapping proxy)."""
    if isinstance(value, types.MappingProxyType):
        return dict(value)
    return value


def _rebuild(cls: Callable[..., Any], kwargs: dict[str, Any]) -> Any:
    return cls(**kwargs)


class Frozen:
    """Base of the frozen dataclasses: fields frozen at construction; copies go through the constructor."""

    __slots__ = ()

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            object.__setattr__(self, f.name, freeze(getattr(self, f.name)))

    def __reduce__(self) -> tuple[Any, ...]:
        kwargs = {
            f.name: _thaw(getattr(self, f.name))
            for f in dataclasses.fields(self)  # type: ignore[arg-type]
            if f.init
        }
        return (_rebuild, (type(self), kwargs))


def _refuse_set(self: object, name: str, value: object) -> None:
    raise dataclasses.FrozenInstanceError(
        f"{type(self).__name__} is immutable: cannot set {name!r}; build a new one instead"
    )


def _refuse_delete(self: object, name: str) -> None:
    raise dataclasses.FrozenInstanceError(
        f"{type(self).__name__} is immutable: cannot delete {name!r}"
    )


@overload
def frozen(cls: _T, /) -> _T: ...
@overload
def frozen(cls: None = None, /, **options: Any) -> Callable[[_T], _T]: ...


@dataclass_transform(frozen_default=True, eq_default=True)
def frozen(cls: _T | None = None, /, **options: Any) -> _T | Callable[[_T], _T]:
    """Class decorator for a :class:`Frozen` subclass: ``dataclass(frozen=True, **options)``.

    Setting or deleting any attribute raises ``FrozenInstanceError`` naming
    the type and the attribute.
    """

    def wrap(cls: _T) -> _T:
        if not issubclass(cls, Frozen):
            raise TypeError(
                f"@frozen needs a subclass of nblib._frozen.Frozen, got {cls.__name__}"
            )
        made: Any = dataclasses.dataclass(frozen=True, **options)(cls)
        made.__setattr__ = _refuse_set
        made.__delattr__ = _refuse_delete
        return cast(_T, made)

    return wrap if cls is None else wrap(cls)
