"""The notebook collection as a whole: house anatomy and student copies.

* every numbered notebook passes ``tools/nbtool.py check`` (the structure lint);
* the collection is numbered 00, 01, ... without gaps or duplicates;
* ``tools/nbtool.py student`` (nbgrader's preprocessors) writes copies with a
  placeholder in every answer cell, no solutions, no hidden tests, no outputs;
  each copy runs top to bottom in a fresh kernel and every self-check in it
  reports "not yet" (and "right" in the teacher copy, which nbval re-runs).

``tools/nbtool.py`` is a script, not a package: it is loaded from its path with importlib.
"""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest
from conftest import load_tool

ROOT = Path(__file__).resolve().parents[2]


nbtool = load_tool("nbtool")
NOTEBOOKS = nbtool.collection()
IDS = [p.name for p in NOTEBOOKS]


def _tags(cell):
    return cell.get("metadata", {}).get("tags", [])


def _links(markdown):
    """``(target, anchor)`` of every markdown link ``[text](target#anchor)``; balanced parentheses allowed."""
    found = []
    for match in re.finditer(r"\]\(", markdown):
        depth, k = 1, match.end()
        while depth and k < len(markdown):
            depth += {"(": 1, ")": -1}.get(markdown[k], 0)
            k += 1
        target = markdown[match.end() : k - 1]
        found.append(tuple(target.split("#", 1)) if "#" in target else (target, None))
    return found


def _heading_ids(nb):
    """The anchors JupyterLab gives a notebook's headings: the heading text with spaces -> '-'."""
    ids = set()
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if re.match(r"#{1,6} ", line):
                    text = re.sub(
                        r"\[([^\]]*)\]\([^)]*\)", r"\1", line.lstrip("#").strip()
                    )
                    ids.add(re.sub(r"[`*]", "", text).replace(" ", "-"))
    return ids


def test_collection_is_numbered_without_gaps():
    numbers = [int(p.name[:2]) for p in NOTEBOOKS]
    assert numbers, "no numbered notebooks found in notebooks/"
    assert numbers == list(range(len(numbers))), (
        f"notebook numbers {numbers} have gaps or duplicates"
    )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_passes_structure_lint(path):
    problems = nbtool.check(nbformat.read(path, as_version=4), path.name)
    assert problems == [], f"{path.name}: " + "; ".join(problems)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_nav_line_is_current(path):
    """The nav cell says what `tools/nbtool.py nav` would write (run it after adding a notebook)."""
    nb = nbformat.read(path, as_version=4)
    [nav] = [c for c in nb.cells if "nav" in _tags(c)]
    assert nav.source == nbtool.nav_line(NOTEBOOKS, NOTEBOOKS.index(path))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_links_to_notebooks_resolve(path):
    """Every link to another notebook names an existing file and, if it has one, an existing heading."""
    nb = nbformat.read(path, as_version=4)
    markdown = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    broken = []
    for target, anchor in _links(markdown):
        if not target.endswith(".ipynb") and target:
            continue
        other = path if not target else path.parent / target
        if not other.exists():
            broken.append(target)
        elif anchor and anchor not in _heading_ids(nbformat.read(other, as_version=4)):
            broken.append(f"{target}#{anchor}")
    assert broken == []


@pytest.fixture(scope="module")
def student_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("student")
    nbtool.student(out)
    return out


def _check_cells(nb):
    return [c for c in nb.cells if nbtool.is_check(c)]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_student_copy_has_answer_cells_and_no_solutions(path, student_dir):
    """nbgrader's preprocessors left a placeholder in every answer cell and removed solutions and hidden tests."""
    teacher = nbformat.read(path, as_version=4)
    copy = nbformat.read(student_dir / path.name, as_version=4)
    assert len(copy.cells) == len(teacher.cells)
    for cell in copy.cells:
        assert (
            "### BEGIN SOLUTION" not in cell.source
            and "HIDDEN TESTS" not in cell.source
        )
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
    answers = [c for c in copy.cells if nbtool.is_answer(c)]
    assert all(
        nbtool.CODE_STUB in c.source or nbtool.TEXT_STUB in c.source for c in answers
    )
    assert all(
        c.metadata.get("deletable") is False and c.metadata.get("editable") is False
        for c in _check_cells(copy)
    )
    if not path.name.startswith("00-"):
        assert len(_check_cells(copy)) >= 4 and len(answers) >= 4


def _replayed_by_the_mutation_harness(path):
    """Chapters whose exercises carry mutation cases: tests/notebooks/test_exercises.py already runs their student
    copy top to bottom (blank answers included), so running it a second time here would only cost time."""
    from test_exercises import PENDING

    return path.name[:2] != "00" and path.name[:2] not in PENDING


@pytest.mark.parametrize(
    "path",
    [p for p in NOTEBOOKS if not _replayed_by_the_mutation_harness(p)],
    ids=[p.name for p in NOTEBOOKS if not _replayed_by_the_mutation_harness(p)],
)
def test_student_copy_runs_and_every_check_says_not_yet(path, student_dir):
    """A student copy runs top to bottom in a fresh kernel; each self-check reports 'not yet', none crashes."""
    from nbclient import NotebookClient

    nb = nbformat.read(student_dir / path.name, as_version=4)
    client = NotebookClient(
        nb,
        timeout=300,
        kernel_name="python3",
        resources={"metadata": {"path": str(student_dir)}},
    )
    client.execute()  # raises CellExecutionError on the first failing cell
    for cell in _check_cells(nb):
        text = "".join(o.get("text", "") for o in cell.outputs)
        assert "not yet" in text and ": right" not in text, (
            nbtool.nbgrader_meta(cell)["grade_id"],
            text,
        )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_teacher_checks_say_right(path):
    """In the repository's copy (with solutions) every stored self-check says 'right'; nbval re-checks it."""
    nb = nbformat.read(path, as_version=4)
    for cell in _check_cells(nb):
        text = "".join(o.get("text", "") for o in cell.get("outputs", []))
        assert ": right" in text and "not yet" not in text, (
            nbtool.nbgrader_meta(cell)["grade_id"],
            text,
        )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_no_control_characters_or_plumbing(path):
    """No LaTeX mangled by Python escapes, no test plumbing or outside files in what students read."""
    nb = nbformat.read(path, as_version=4)
    problems = [
        m
        for m in nbtool.check(nb, path.name)
        if "control character" in m or "plumbing" in m
    ]
    assert problems == []


def test_control_character_check_can_fail():
    """The lint really catches a formula broken by a plain-string escape ("\\times" -> tab + "imes")."""
    nb = nbformat.v4.new_notebook(
        cells=[
            nbformat.v4.new_markdown_cell("# 99 · x"),
            nbformat.v4.new_code_cell('print("$16 \times 10$")'),
        ]
    )
    assert any("control character" in m for m in nbtool.check(nb, "99-x.ipynb"))


def test_split_prints_are_merged_and_flagged():
    """One printed line that arrived as two stream messages is stored as one output; the lint sees a split."""
    from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output

    parts = [
        new_output("stream", name="stdout", text="a = "),
        new_output("stream", name="stdout", text="1\n"),
        new_output("stream", name="stderr", text="warning\n"),
        new_output("stream", name="stdout", text="b\n"),
    ]
    assert [(o.name, o.text) for o in nbtool.merge_streams(parts)] == [
        ("stdout", "a = 1\n"),
        ("stderr", "warning\n"),
        ("stdout", "b\n"),
    ]
    nb = new_notebook(
        cells=[
            new_markdown_cell("# 99 · T"),
            new_markdown_cell("nav", metadata={"tags": ["nav"]}),
            new_code_cell("print('a =', 1)", outputs=parts[:2]),
        ]
    )
    assert any(
        "split over two stream outputs" in p for p in nbtool.check(nb, "99-t.ipynb")
    )
    assert not any("split" in p for p in nbtool.check(nbtool.tidy(nb), "99-t.ipynb"))
