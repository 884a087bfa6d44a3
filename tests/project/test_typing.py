"""Every public callable of nblib is annotated: each parameter and each return.

The walk covers the public API (every name in ``nblib.__all__``,
``nblib.plot.__all__`` and ``nblib.widgets.__all__``), every public function
and class defined in any module of the package (``_checks``, ``_frozen`` and
the like included: private modules, public helpers), and the public methods
and properties of every such class, with ``__init__`` and ``__call__``
(``self``/``cls`` excepted; ``__init__`` may leave out ``-> None``, as mypy
allows).  Hints are read with :func:`typing.get_type_hints`; a hint that
names a type imported only for the type checker (``if TYPE_CHECKING:``) is
taken from the raw ``__annotations__`` instead.

The same walk counts, so the before/after numbers are reproducible::

    .venv/bin/python tests/project/test_typing.py              # this checkout
    PYTHONPATH=/some/other/checkout .venv/bin/python tests/project/test_typing.py
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import sys
import typing
from collections import Counter
from collections.abc import Iterator

# Modules whose annotations are still being written (issue 18).
# Each entry leaves that module's callables unchecked; remove it when its annotations land.
# Empty since every module is annotated: nblib.surface, nblib.fit, nblib._kernels and
# nblib._spline in 4df0111, the other modules of nblib.widgets by 02:16 UTC, then
# nblib.basis, nblib.explore, nblib.widgets.views (CurveView) and nblib._outdir.
NOT_YET_ANNOTATED: set[str] = set()

API_PACKAGES = ("nblib", "nblib.plot", "nblib.widgets")
METHODS = ("__init__", "__call__")  # the dunders that are part of a class's interface


def _modules() -> list[str]:
    import nblib

    names = ["nblib"]
    for info in pkgutil.walk_packages(nblib.__path__, "nblib."):
        names.append(info.name)
    return sorted(names)


def _defined_in_nblib(obj: object) -> bool:
    return (getattr(obj, "__module__", None) or "").startswith("nblib")


def _public_objects() -> dict[str, object]:
    """``qualified name -> function or class``: the API names and every module's own public names."""
    found: dict[str, object] = {}

    def add(obj: object) -> None:
        if (inspect.isfunction(obj) or inspect.isclass(obj)) and _defined_in_nblib(obj):
            found.setdefault(f"{obj.__module__}.{obj.__qualname__}", obj)

    for package in API_PACKAGES:
        module = importlib.import_module(package)
        for name in module.__all__:
            add(getattr(module, name))
    for modname in _modules():
        module = importlib.import_module(modname)
        for name, obj in vars(module).items():
            if not name.startswith("_") and getattr(obj, "__module__", None) == modname:
                add(obj)
    return found


def _members(cls: type) -> Iterator[tuple[str, object, str]]:
    """``(name, function, kind)`` for the public methods and properties ``cls`` defines itself."""
    for name, attr in vars(cls).items():
        if name.startswith("_") and name not in METHODS:
            continue
        if isinstance(attr, property):
            if attr.fget is not None:
                yield name, attr.fget, "property"
        elif isinstance(attr, staticmethod):
            yield name, attr.__func__, "staticmethod"
        elif isinstance(attr, classmethod):
            yield name, attr.__func__, "classmethod"
        elif inspect.isfunction(attr) and _defined_in_nblib(attr):
            yield name, attr, "method"


def callables() -> Iterator[tuple[str, str, object, str]]:
    """``(module, qualified name, function, kind)`` for every public callable, each function once.

    ``module`` is where the function is defined: a class that reuses another
    class's definition (``InterpolatedSurface.range_u`` is
    ``NBSplineSurface.range_u``) does not count it twice.
    """
    seen: set[int] = set()
    for qualname, obj in sorted(_public_objects().items()):
        if inspect.isclass(obj):
            members = [(f"{qualname}.{n}", f, k) for n, f, k in _members(obj)]
        else:
            members = [(qualname, obj, "function")]
        for name, func, kind in members:
            if id(func) not in seen:
                seen.add(id(func))
                yield getattr(func, "__module__", "") or "", name, func, kind


def _hints(func: object) -> dict[str, object]:
    try:
        return typing.get_type_hints(func)
    except NameError:  # a name imported under `if TYPE_CHECKING:` only
        return dict(getattr(func, "__annotations__", {}))


def missing(func: object, kind: str) -> list[str]:
    """What ``func`` leaves unannotated: parameter names, and ``return``."""
    hints = _hints(func)
    params = list(inspect.signature(func).parameters.values())  # type: ignore[arg-type]
    if kind in ("method", "property", "classmethod") and params:
        params = params[1:]  # self / cls
    gaps = [p.name for p in params if p.name not in hints]
    name = getattr(func, "__name__", "")
    if "return" not in hints and not (name == "__init__" and len(gaps) < len(params)):
        gaps.append("return")
    return gaps


def _covered(module: str) -> bool:
    return not any(
        module == skip or module.startswith(skip + ".") for skip in NOT_YET_ANNOTATED
    )


def test_the_walk_sees_the_api() -> None:
    names = {q for _, q, _, _ in callables()}
    for expected in (
        "nblib.curve.ControlPolygon.__init__",
        "nblib.neutrosophic.ControlNet.replace",
        "nblib.knots.clamped_knots",
        "nblib.plot.surfaces.plot_net",
        "nblib._checks.index",
        "nblib.interpolate.interpolate_surface",
    ):
        assert expected in names


def test_allow_list_names_real_modules() -> None:
    modules = set(_modules())
    for skip in NOT_YET_ANNOTATED:
        assert skip in modules, f"{skip} in NOT_YET_ANNOTATED is not a module of nblib"


def test_public_callables_are_annotated() -> None:
    gaps = [
        f"{qualname}: {', '.join(holes)}"
        for module, qualname, func, kind in callables()
        if _covered(module) and (holes := missing(func, kind))
    ]
    assert not gaps, f"{len(gaps)} public callables not fully annotated:\n" + "\n".join(
        gaps
    )


def count() -> tuple[Counter[str], Counter[str]]:
    """``(annotated, total)`` public callables per module."""
    done: Counter[str] = Counter()
    total: Counter[str] = Counter()
    for module, _, func, kind in callables():
        total[module] += 1
        done[module] += not missing(func, kind)
    return done, total


if __name__ == "__main__":
    import nblib

    done, total = count()
    print(f"nblib from {nblib.__path__[0]}")
    print(f"{'module':28} annotated / public callables")
    for module in sorted(total):
        print(f"{module:28} {done[module]:4d} / {total[module]:4d}")
    print(f"{'all':28} {sum(done.values()):4d} / {sum(total.values()):4d}")
    mine = [m for m in total if _covered(m)]
    print(
        f"{'outside NOT_YET_ANNOTATED':28} {sum(done[m] for m in mine):4d} / "
        f"{sum(total[m] for m in mine):4d}"
    )
    sys.exit(0)
