"""The layout is a picture of the design: core <- plot <- widgets, and no import circles.

Read from the source (every ``import`` statement, module level or inside a
function), so a lazy import cannot hide a dependency.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2] / "nblib"
GUI = ("matplotlib", "mpl_toolkits", "ipywidgets", "plotly", "anywidget", "IPython")
# old module paths kept as thin re-exports of the layer they now live in
SHIMS = {"nblib.fitplot": "nblib.plot.fit", "nblib.views": "nblib.widgets.views"}
# the command line draws the paper's figures: an application on top of the plot layer
APPS = {"nblib.cli", "nblib.__main__"}


def _module_name(path):
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path, name=None):
    """Absolute names of everything ``path`` imports (relative imports resolved)."""
    name = name or _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                stem = ".".join(base + ([node.module] if node.module else []))
            else:
                stem = node.module
            found.add(stem)
            # `from . import style` imports the module nblib.style
            found.update(f"{stem}.{alias.name}" for alias in node.names)
    return found


MODULES = {_module_name(p): p for p in sorted(ROOT.rglob("*.py"))}


def _layer(name):
    if name.startswith("nblib.widgets") or name == "nblib.views":
        return "widgets"
    if name.startswith("nblib.plot") or name == "nblib.fitplot":
        return "plot"
    return "app" if name in APPS else "core"


def _nblib_imports(name):
    return {m for m in _imports(MODULES[name]) if m in MODULES and m != name}


@pytest.mark.parametrize("name", [n for n in MODULES if _layer(n) == "core"])
def test_core_imports_no_gui_and_no_upper_layer(name):
    bad = []
    for imported in _imports(MODULES[name]):
        top = imported.split(".")[0]
        if top in GUI and not (
            name == "nblib.geodata"
            and imported == "matplotlib.cbook"
            or name == "nblib.geodata"
            and imported == "matplotlib"
        ):
            bad.append(imported)
        if imported in MODULES and _layer(imported) != "core":
            bad.append(imported)
    assert not bad, f"{name} (core) imports {sorted(bad)}"


def test_geodata_reads_only_matplotlibs_sample_data():
    # matplotlib ships the Salish Sea grid; geodata reads it with cbook and draws nothing
    gui = {m for m in _imports(MODULES["nblib.geodata"]) if m.split(".")[0] in GUI}
    assert gui <= {"matplotlib", "matplotlib.cbook"}


@pytest.mark.parametrize("name", [n for n in MODULES if _layer(n) == "plot"])
def test_plot_layer_imports_no_widgets(name):
    bad = [
        m
        for m in _imports(MODULES[name])
        if m.split(".")[0] in ("ipywidgets", "plotly", "anywidget")
        or (m in MODULES and _layer(m) == "widgets")
    ]
    assert not bad, f"{name} (plot) imports {sorted(bad)}"


def test_the_layer_rule_sees_a_violation(tmp_path):
    # the checker itself: a core module that imported pyplot inside a function would be caught
    probe = tmp_path / "probe.py"
    probe.write_text(
        "def f():\n    import matplotlib.pyplot as plt\n    from .widgets import views\n"
    )
    assert {"matplotlib.pyplot", "nblib.widgets.views"} <= _imports(
        probe, name="nblib.probe"
    )


def test_no_import_circles():
    graph = {name: _nblib_imports(name) for name in MODULES}
    # a package imports its own submodules to re-export them; a submodule importing its
    # package's __init__ back is the circle that matters, and that edge is kept
    seen, stack, cycles = set(), [], []

    def visit(node):
        if node in stack:
            cycles.append(stack[stack.index(node) :] + [node])
            return
        if node in seen:
            return
        seen.add(node)
        stack.append(node)
        for nxt in sorted(graph[node]):
            if not (
                nxt.startswith(node + ".")
            ):  # package -> own submodule is not a circle
                visit(nxt)
        stack.pop()

    for name in sorted(graph):
        visit(name)
    assert not cycles, "import circles: " + "; ".join(" -> ".join(c) for c in cycles)


def test_shims_are_thin():
    for old, new in SHIMS.items():
        assert _nblib_imports(old) <= {new, new.rpartition(".")[0]}, old
        assert len(MODULES[old].read_text().splitlines()) <= 5, (
            f"{old} should only re-export {new}"
        )


def test_import_nblib_needs_only_numpy():
    code = (
        "import sys, nblib; heavy = ('sympy', 'scipy', 'matplotlib', 'ipywidgets', 'plotly', 'anywidget');"
        "print(sorted({m.split('.')[0] for m in sys.modules} & set(heavy)))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "[]"
