"""The package's metadata says what the code does: dependencies, version, licence.

Read from the sources (every ``import`` statement of ``nblib/``, module level or
inside a function), not from an installed environment, so a lazy import cannot
hide a dependency that no install group declares.
"""

from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

import pytest

tomllib = pytest.importorskip("tomllib")  # Python >= 3.11

ROOT = Path(__file__).resolve().parents[2]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
PROJECT = PYPROJECT["project"]
EXTRAS = PROJECT["optional-dependencies"]

# import name -> distribution name, where they differ
DISTRIBUTION = {"mpl_toolkits": "matplotlib", "IPython": "ipython"}


def _requirement_name(req):
    return re.split(r"[\s\[<>=!~;]", req, maxsplit=1)[0].lower()


def _declared(group_names):
    """Distribution names a set of extras installs (following nblib[...] self-references)."""
    names, todo, seen = set(), list(group_names), set()
    while todo:
        group = todo.pop()
        if group in seen:
            continue
        seen.add(group)
        reqs = PROJECT["dependencies"] if group == "" else EXTRAS[group]
        for req in reqs:
            name = _requirement_name(req)
            if name == "nblib":
                todo += re.search(r"\[(.*)\]", req)[1].split(",")
            else:
                names.add(name)
    return names


def _type_checking_only(tree):
    """The nodes under ``if TYPE_CHECKING:`` (read by the type checker only, never imported)."""
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and (
            getattr(node.test, "id", None) == "TYPE_CHECKING"
            or getattr(node.test, "attr", None) == "TYPE_CHECKING"
        ):
            for child in node.body:
                skip.update(id(n) for n in ast.walk(child))
    return skip


def _third_party_imports(path):
    found = set()
    tree = ast.parse(path.read_text(), str(path))
    skip = _type_checking_only(tree)
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            found.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            found.add(node.module.split(".")[0])
    return {m for m in found if m not in sys.stdlib_module_names and m != "nblib"}


def _layer_extras(path):
    """The install groups a module of each layer may rely on (CONTRIBUTING, "Layers")."""
    parts = path.relative_to(ROOT / "nblib").parts
    if parts[0] == "widgets":
        return {"", "widgets"}
    if parts[0] == "plot" or path.name in ("cli.py", "__main__.py", "fitplot.py"):
        return {"", "plot"}
    return {"", "symbolic", "fit", "plot"}  # core: plot only for geodata's sample grid


MODULES = sorted((ROOT / "nblib").rglob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_import_is_declared_by_its_layers_install_groups(path):
    declared = _declared(_layer_extras(path))
    missing = sorted(
        module
        for module in _third_party_imports(path)
        if DISTRIBUTION.get(module, module).lower() not in declared
    )
    assert not missing, (
        f"{path.relative_to(ROOT)} imports {missing}, "
        "which no install group of its layer declares"
    )


def test_all_is_every_group():
    assert _declared({"all"}) == _declared(set(EXTRAS) - {"all"})


def test_core_needs_only_numpy():
    assert {_requirement_name(r) for r in PROJECT["dependencies"]} == {"numpy"}


def test_one_version_source():
    assert PROJECT["dynamic"] == ["version"] and "version" not in PROJECT
    assert PYPROJECT["tool"]["setuptools"]["dynamic"]["version"] == {
        "attr": "nblib.__version__"
    }
    init = (ROOT / "nblib" / "__init__.py").read_text()
    (version,) = re.findall(r'^__version__ = "([^"]+)"$', init, flags=re.M)
    citation = (ROOT / "CITATION.cff").read_text()
    assert re.search(rf'^version: "{re.escape(version)}"$', citation, flags=re.M), (
        f"CITATION.cff's version differs from nblib.__version__ = {version!r}"
    )


def test_licences_are_stated_and_shipped():
    assert PROJECT["license"] == "BSD-3-Clause"
    for name in PROJECT["license-files"]:
        assert (ROOT / name).is_file(), name
    assert "BSD 3-Clause License" in (ROOT / "LICENSE").read_text()
    assert "Attribution 4.0 International" in (ROOT / "LICENSE-CC-BY-4.0").read_text()


def test_the_requirements_do_not_repeat_pyproject():
    # requirements.txt installs the package with every extra and adds only the classroom tools
    lines = [
        line.split("#")[0].strip()
        for line in (ROOT / "requirements.txt").read_text().splitlines()
    ]
    reqs = [line for line in lines if line]
    assert "-e .[all]" in reqs
    repeated = {
        _requirement_name(r) for r in reqs if not r.startswith("-")
    } & _declared({"", "all"})
    assert not repeated, (
        f"requirements.txt repeats {sorted(repeated)} from pyproject.toml"
    )


def test_the_first_live_view_imports_no_grammar_compiler():
    """A kernel's first live view imports plotly's renderers, hence nbformat and jsonschema's format
    checkers. jsonschema 4.24+ takes rfc3987-syntax along, which compiles some 35 grammars on import:
    the first explorer of notebooks 13 and 14 took 12 s and 8 s instead of 1 s. requirements.txt keeps
    jsonschema below 4.24; this fails if an upgrade brings the slow import back."""
    import subprocess

    probe = (
        "import sys, plotly.io._renderers, nblib.widgets.views; "
        "print(sorted(m for m in ('rfc3987_syntax', 'lark') if m in sys.modules))"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]", (
        f"the live views' imports load {done.stdout.strip()} (jsonschema >= 4.24 with "
        f"rfc3987-syntax installed): pin jsonschema<4.24 as requirements.txt does"
    )
