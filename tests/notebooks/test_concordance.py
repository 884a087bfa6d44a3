"""Notebook 00's concordance: every paper item once, every link alive, every 'Executed in' executed.

The index shows the tables; the checks live here, out of the students' way.
"""

from __future__ import annotations

import re

import nbformat
import pytest
from test_notebooks import ROOT, _heading_ids, _links

INDEX = ROOT / "notebooks" / "00-index.ipynb"
EXPECTED = (
    [f"Definition {k}" for k in range(1, 8)]
    + [f"Equation ({k})" for k in range(1, 17)]
    + ["Section 4 sum"]
    + [f"Property {k}" for k in range(1, 9)]
    + [f"Step {k}" for k in range(1, 5)]
    + [f"Figure {k}" for k in range(1, 5)]
)


def _tagged(tag):
    index = nbformat.read(INDEX, as_version=4)
    (cell,) = [c for c in index.cells if tag in c.metadata.get("tags", [])]
    return cell.source


def _rows(tag, header):
    return [
        [c.strip() for c in r.split("|")[1:-1]]
        for r in _tagged(tag).splitlines()
        if r.startswith("| ") and not r.startswith(f"| {header}")
    ]


def _executed_sections(path):
    """Anchors of the sections that hold a code cell with stored, non-error output.

    A section runs from its heading to the next heading of the same or a higher
    level, so a code cell counts for its subsection and every enclosing section.
    """
    done, open_sections = set(), []
    for cell in nbformat.read(path, as_version=4).cells:
        if cell.cell_type == "code":
            if any(o.get("output_type") != "error" for o in cell.get("outputs", [])):
                done.update(name for name, _ in open_sections)
            continue
        fenced = False
        for line in cell.source.splitlines():
            fenced ^= line.lstrip().startswith("```")
            match = None if fenced else re.match(r"(#{1,6}) (.+)", line)
            if match:
                level = len(match[1])
                (anchor,) = _heading_ids(
                    nbformat.v4.new_notebook(
                        cells=[nbformat.v4.new_markdown_cell(line)]
                    )
                )
                open_sections = [(n, lv) for n, lv in open_sections if lv < level] + [
                    (anchor, level)
                ]
    return done


def test_every_paper_item_is_mapped_exactly_once():
    items = [row[0] for row in _rows("concordance", "Paper item")]
    assert sorted(items) == sorted(EXPECTED), set(items) ^ set(EXPECTED)


@pytest.mark.parametrize(
    "tag, header", [("concordance", "Paper item"), ("beyond", "Topic")]
)
def test_executed_in_targets_hold_executed_code(tag, header):
    missing = []
    for row in _rows(tag, header):
        for target, anchor in _links(row[2])[:1]:
            path = INDEX.parent / target
            if not path.exists() or anchor not in _executed_sections(path):
                missing.append(f"{row[0]}: {target}#{anchor}")
    assert missing == []


def test_the_executed_check_can_fail(tmp_path):
    # a heading whose section has no code cell with output is not 'executed'
    heading = "## 1. Nothing runs here"
    nb = nbformat.v4.new_notebook(
        cells=[nbformat.v4.new_markdown_cell(heading), nbformat.v4.new_code_cell("1")]
    )
    nbformat.write(nb, tmp_path / "probe.ipynb")
    assert "1.-Nothing-runs-here" not in _executed_sections(tmp_path / "probe.ipynb")


def test_reading_order_lists_every_chapter_in_order():
    listed = [target for target, _ in _links(_tagged("reading-order"))]
    numbered = sorted(p.name for p in INDEX.parent.glob("[0-9][0-9]-*.ipynb"))
    assert listed == numbered
