#!/usr/bin/env python
"""Maintenance of the notebook collection: execute, navigation lines, student copies, lint.

Usage::

    python tools/nbtool.py execute notebooks/03-knots-and-basis-functions.ipynb ...
    python tools/nbtool.py nav
    python tools/nbtool.py student --out student
    python tools/nbtool.py check [notebooks/*.ipynb]

``execute`` runs a notebook top to bottom in a fresh kernel (working
directory ``notebooks/``), stores the outputs, drops the notebook-level
widget state and keeps answer cells expanded.  ``student`` writes copies
without solutions and with the exercise cells' outputs cleared.

``student --out DIR`` never writes into the sources or into a folder holding
anything it did not make (see ``nblib/_outdir.py``): DIR must be new, empty or
an earlier ``student`` output, and is replaced by a swap, so a failed run
leaves it as it was.  A path that is missing, a folder or not a notebook is
refused before anything runs: one line on stderr, exit status 2.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import nbformat

if str(Path(__file__).resolve().parent) not in sys.path:
    sys.path.insert(0, str(Path(__file__).resolve().parent))
from nblib import _outdir  # noqa: E402  (safe output folders, shared with build_book.py and nblib figures)

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
NAME_RE = re.compile(r"^(\d\d)-[a-z0-9-]+\.ipynb$")
REQUIRED_HEADINGS = (
    "## Goals",
    "## Prerequisites",
    "## Summary",
    "## Exercises",
    "## References",
)
# C0 controls other than newline; a tab too, since "\\tfrac" in a plain string becomes one
CONTROL_RE = re.compile(r"[\x00-\x09\x0b-\x1f\x7f]")
PLUMBING = ("NBVAL_", "add_class(", "ERRATA", "../shared", "nbval_sanitize")
ABSOLUTE_PATH_RE = re.compile(r"(/work/|/root/|/home/|/tmp/ipykernel|[A-Z]:\\\\)")


def collection():
    """The numbered notebooks, in reading order."""
    return sorted(p for p in NOTEBOOKS.glob("*.ipynb") if NAME_RE.match(p.name))


def tags(cell):
    return cell.get("metadata", {}).get("tags", [])


def title(nb):
    """The notebook's title: its first markdown heading, without '# '."""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if line.startswith("# "):
                    return line[2:].strip()
    return "(untitled)"


NBGRADER_SCHEMA = 3


def _nbgrader(grade_id, *, solution, grade, locked, points=None):
    meta = {
        "grade": grade,
        "grade_id": grade_id,
        "locked": locked,
        "schema_version": NBGRADER_SCHEMA,
        "solution": solution,
        "task": False,
    }
    if points is not None:
        meta["points"] = points
    return meta


def answer_cell(source, grade_id):
    """A code cell the student completes (nbgrader: autograded answer).

    What the student must write sits between ``### BEGIN SOLUTION`` and
    ``### END SOLUTION``; the student copy replaces it with ``pass  # YOUR CODE HERE``.
    """
    if "### BEGIN SOLUTION" not in source or "### END SOLUTION" not in source:
        raise ValueError(
            f"{grade_id}: an answer cell needs ### BEGIN SOLUTION / ### END SOLUTION"
        )
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata["nbgrader"] = _nbgrader(
        grade_id, solution=True, grade=False, locked=False
    )
    cell.metadata["tags"] = ["solution"]
    return cell


def written_answer_cell(source, grade_id, points=1):
    """A markdown cell for a written answer (a proof, an explanation), graded by hand.

    The whole cell is the model answer (no markers: in markdown they would
    render as headings); the student copy replaces it with ``YOUR ANSWER HERE``.
    """
    if "### BEGIN SOLUTION" in source or "### END SOLUTION" in source:
        raise ValueError(
            f"{grade_id}: a written answer is the whole cell; leave out the solution markers"
        )
    cell = nbformat.v4.new_markdown_cell(source)
    cell.metadata["nbgrader"] = _nbgrader(
        grade_id, solution=True, grade=True, locked=False, points=points
    )
    cell.metadata["tags"] = ["solution"]
    return cell


def check_cell(source, grade_id, points=1):
    """The locked self-check after an answer cell (nbgrader: autograder tests).

    Its visible part calls ``nblib.selfcheck.check``; the assertions against
    independently derived values go between ``### BEGIN HIDDEN TESTS`` and
    ``### END HIDDEN TESTS`` (removed from student copies).
    """
    if "check(" not in source:
        raise ValueError(f"{grade_id}: a check cell must call nblib.selfcheck.check")
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata["nbgrader"] = _nbgrader(
        grade_id, solution=False, grade=True, locked=True, points=points
    )
    cell.metadata["tags"] = ["nbval-check-output"]
    return cell


def exercise_start(nb):
    """Index of the '## Exercises' heading cell, or None."""
    for k, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown" and any(
            line.strip() == "## Exercises" for line in cell.source.splitlines()
        ):
            return k
    return None


def nbgrader_meta(cell):
    return cell.get("metadata", {}).get("nbgrader", {})


def is_answer(cell):
    return bool(nbgrader_meta(cell).get("solution"))


def is_check(cell):
    meta = nbgrader_meta(cell)
    return (
        bool(meta.get("grade"))
        and not meta.get("solution")
        and cell.cell_type == "code"
    )


KERNELSPEC = {
    "display_name": "Python 3 (ipykernel)",
    "language": "python",
    "name": "python3",
}


def merge_streams(outputs):
    """Consecutive ``stream`` outputs of one stream joined into one.

    The kernel flushes ``print`` output whenever it likes, so one printed line
    can arrive as two stream messages; stored as two outputs, a code host and
    the book show them as two separate blocks.

    >>> from nbformat.v4 import new_output
    >>> parts = [new_output("stream", name="stdout", text="a = "), new_output("stream", name="stdout", text="1\\n")]
    >>> [o.text for o in merge_streams(parts)]
    ['a = 1\\n']
    """
    merged = []
    for out in outputs:
        last = merged[-1] if merged else None
        if (
            out.get("output_type") == "stream"
            and last is not None
            and last.get("output_type") == "stream"
            and last.get("name") == out.get("name")
        ):
            last["text"] = "".join(last["text"]) + "".join(out["text"])
        else:
            merged.append(out)
    return merged


def tidy(nb):
    """Drop notebook-level widget state; keep answer cells expanded; keep metadata small.

    Answer cells are never collapsed: cell-level ``jupyter.source_hidden``
    survives nbgrader's ``generate_assignment`` into the release, where a
    student would find a folded ``# YOUR CODE HERE`` cell.  Solutions are
    hidden by nbgrader's means only (``ClearSolutions``).
    """
    nb.metadata.pop("widgets", None)
    # what JupyterLab writes back from the running kernel: anything else marks every notebook
    # "unsaved" the moment it is opened
    nb.metadata["kernelspec"] = dict(KERNELSPEC)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = merge_streams(cell.get("outputs", []))
        if is_answer(cell) or "solution" in tags(cell):
            jupyter = cell.metadata.get("jupyter", {})
            jupyter.pop("source_hidden", None)
            if "jupyter" in cell.metadata and not jupyter:
                del cell.metadata["jupyter"]
        cell.metadata.pop("execution", None)
    return nb


def execute(paths, timeout=600):
    from nbclient import NotebookClient

    for path in paths:
        path = Path(path).resolve()
        nb = nbformat.read(path, as_version=4)
        client = NotebookClient(
            nb,
            timeout=timeout,
            kernel_name="python3",
            resources={"metadata": {"path": str(path.parent)}},
        )
        client.execute()
        tidy(nb)
        nbformat.write(nb, path)
        errors = [
            o
            for c in nb.cells
            if c.cell_type == "code"
            for o in c.get("outputs", [])
            if o.output_type == "error"
        ]
        print(
            f"executed {path.relative_to(ROOT)}: {len(nb.cells)} cells, {len(errors)} errors"
        )


def nav_line(paths, k):
    parts = []
    if k > 0:
        parts.append(
            f"[← {title(nbformat.read(paths[k - 1], 4))}]({paths[k - 1].name})"
        )
    parts.append(f"[Contents]({paths[0].name})")
    if k + 1 < len(paths):
        parts.append(
            f"[{title(nbformat.read(paths[k + 1], 4))} →]({paths[k + 1].name})"
        )
    return " | ".join(parts)


def nav():
    """Rewrite the cell tagged 'nav' in every notebook (previous | contents | next)."""
    paths = collection()
    for k, path in enumerate(paths):
        nb = nbformat.read(path, as_version=4)
        line = nav_line(paths, k)
        cells = [c for c in nb.cells if "nav" in tags(c)]
        if not cells:
            print(f"{path.name}: no cell tagged 'nav'", file=sys.stderr)
            continue
        if cells[0].source != line:
            cells[0].source = line
            nbformat.write(nb, path)
            print(f"nav updated: {path.name}")


CODE_STUB = "pass  # YOUR CODE HERE"
TEXT_STUB = "YOUR ANSWER HERE"


def student_copy(nb, keep_outputs=False):
    """The student's copy, made by nbgrader's own preprocessors.

    ``CheckCellMetadata`` validates the nbgrader cells, ``ClearSolutions``
    replaces every ``### BEGIN SOLUTION`` ... ``### END SOLUTION`` region by
    ``pass  # YOUR CODE HERE`` (``YOUR ANSWER HERE`` in markdown),
    ``ClearHiddenTests`` removes the hidden tests, ``LockCells`` makes the
    check cells read-only and ``ClearOutput`` clears every output.  Answer
    cells are shown expanded.

    With ``keep_outputs=True`` (the book's student edition) the stored outputs
    before the Exercises heading are kept and every output from that heading
    on is cleared, as a student sees the exercises before running them.
    """
    from nbgrader.preprocessors import (
        CheckCellMetadata,
        ClearHiddenTests,
        ClearOutput,
        ClearSolutions,
        LockCells,
    )

    nb = nbformat.from_dict(nb)  # a copy
    resources = {}
    steps = [
        CheckCellMetadata(),
        ClearSolutions(
            code_stub={"python": CODE_STUB}, text_stub=TEXT_STUB, enforce_metadata=True
        ),
        ClearHiddenTests(enforce_metadata=True),
        LockCells(lock_grade_cells=True, lock_solution_cells=False),
    ]
    if not keep_outputs:
        steps.append(ClearOutput())
    for step in steps:
        nb, resources = step.preprocess(nb, resources)
    if keep_outputs:
        start = exercise_start(nb)
        for k, cell in enumerate(nb.cells):
            exercise = start is not None and k > start
            if cell.cell_type == "code" and (exercise or nbgrader_meta(cell)):
                cell.outputs = []
                cell.execution_count = None
    for cell in nb.cells:
        if is_answer(cell):
            cell.metadata.get("jupyter", {}).pop("source_hidden", None)
    nb.metadata.pop("widgets", None)
    return nb


def write_student_copies(folder, keep_outputs=False):
    """Write the student copies and the data files the notebooks read into ``folder`` (no checks)."""
    folder = Path(folder)
    paths = collection()
    for path in paths:
        nb = student_copy(nbformat.read(path, as_version=4), keep_outputs=keep_outputs)
        nbformat.write(nb, folder / path.name)
    for extra in NOTEBOOKS.iterdir():  # data files the notebooks read
        if extra.is_file() and extra.suffix != ".ipynb":
            (folder / extra.name).write_bytes(extra.read_bytes())
    return paths


def student(out):
    """Write the student copies into ``out`` (new, empty or an earlier output; replaced by a swap)."""
    out = _outdir.replace_dir(out, "nbtool student", write_student_copies)
    print(f"student copies of {len(collection())} notebooks written to {out}/")
    return out


EXERCISE_KINDS = ("Predict", "Compute", "Prove", "Design")


def exercise_problems(nb):
    """Problems with the Exercises section (nbgrader format, see CONTRIBUTING.md)."""
    problems = []
    start = exercise_start(nb)
    if start is None:
        return ["no '## Exercises' heading"]
    if any(
        is_answer(c) or is_check(c) or "solution" in tags(c) for c in nb.cells[:start]
    ):
        problems.append("an answer or check cell comes before the Exercises heading")
    ids = [nbgrader_meta(c).get("grade_id") for c in nb.cells if nbgrader_meta(c)]
    if len(ids) != len(set(ids)):
        problems.append("duplicate nbgrader grade_id")
    checks = [c for c in nb.cells if is_check(c)]
    if len(checks) < 4:
        problems.append(f"{len(checks)} check cells; expected at least 4 exercises")
    prompts = "\n".join(
        c.source
        for c in nb.cells[start:]
        if c.cell_type == "markdown" and not is_answer(c)
    )
    missing = [
        kind for kind in EXERCISE_KINDS if not re.search(rf"\b{kind}\b", prompts)
    ]
    if missing:
        problems.append(
            f"no exercise of kind {missing} (the sequence is Predict, Compute, Prove, Design)"
        )
    pending = False  # an answer cell waiting for its check
    for c in nb.cells[start:]:
        if "solution" in tags(c) and not is_answer(c):
            problems.append(
                "a cell tagged 'solution' has no nbgrader metadata (use nbtool.answer_cell)"
            )
        if is_answer(c):
            marked = "### BEGIN SOLUTION" in c.source and "### END SOLUTION" in c.source
            if c.cell_type == "code" and not marked:
                problems.append(
                    f"answer cell {nbgrader_meta(c).get('grade_id')} has no solution markers"
                )
            if (
                c.cell_type == "markdown"
                and "### " in c.source
                and "SOLUTION" in c.source
            ):
                problems.append(
                    f"written answer {nbgrader_meta(c).get('grade_id')} carries solution markers"
                )
            pending = pending or c.cell_type == "code"
        elif is_check(c):
            if "check(" not in c.source:
                problems.append(
                    f"check cell {nbgrader_meta(c).get('grade_id')} does not call check(...)"
                )
            if not nbgrader_meta(c).get("locked"):
                problems.append(
                    f"check cell {nbgrader_meta(c).get('grade_id')} is not locked"
                )
            if "nbval-check-output" not in tags(c):
                problems.append(
                    f"check cell {nbgrader_meta(c).get('grade_id')} is not compared by nbval"
                )
            outputs = "".join(o.get("text", "") for o in c.get("outputs", []))
            if ": right" not in outputs or "not yet" in outputs:
                problems.append(
                    f"check cell {nbgrader_meta(c).get('grade_id')} does not report 'right'"
                )
            pending = False
        elif c.cell_type == "markdown" and re.match(r"#{2,3} ", c.source) and pending:
            problems.append("an exercise's answer cell has no check cell after it")
            pending = False
    return problems


def check(nb, name):
    """Structure problems of one notebook (empty list when it follows the house anatomy)."""
    problems = []
    md = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    code = [c for c in nb.cells if c.cell_type == "code"]
    if (
        not nb.cells
        or nb.cells[0].cell_type != "markdown"
        or not nb.cells[0].source.startswith("# ")
    ):
        problems.append("first cell is not the '# NN · Title' heading")
    if not any("nav" in tags(c) for c in nb.cells[:3]):
        problems.append("no nav cell (tag 'nav') among the first three cells")
    if "widgets" in nb.metadata:
        problems.append("notebook-level widget state is stored")
    if nb.metadata.get("kernelspec") != KERNELSPEC:
        problems.append(
            "kernelspec differs from what JupyterLab writes back (the notebook opens 'unsaved')"
        )
    for c in code:
        for o in c.get("outputs", []):
            if o.output_type == "error":
                problems.append("stored error output")
    if code and not any(c.get("outputs") for c in code):
        problems.append("no stored outputs")
    for c in code:
        outs = c.get("outputs", [])
        if any(
            a.get("output_type") == b.get("output_type") == "stream"
            and a.get("name") == b.get("name")
            for a, b in zip(outs, outs[1:])
        ):
            problems.append(
                "a printed text split over two stream outputs (store with `nbtool execute`)"
            )
    for c in nb.cells:
        if (is_answer(c) or "solution" in tags(c)) and c.metadata.get(
            "jupyter", {}
        ).get("source_hidden"):
            problems.append(
                "a collapsed answer cell (nbgrader would ship it folded to the students)"
            )
    for c in nb.cells:
        bad = CONTROL_RE.search(c.source)
        if bad:
            problems.append(
                f"control character {bad.group(0)!r} in a cell source (LaTeX in a non-raw string?)"
            )
        for word in PLUMBING:
            if word in c.source:
                problems.append(
                    f"test plumbing or an outside file in a cell students read: {word!r}"
                )
        if ABSOLUTE_PATH_RE.search(c.source):
            problems.append(
                f"absolute path in a cell source: {ABSOLUTE_PATH_RE.search(c.source).group(0)}"
            )
        for o in c.get("outputs", []) if c.cell_type == "code" else []:
            text = o.get("text", "") + str(o.get("data", {}).get("text/plain", ""))
            if ABSOLUTE_PATH_RE.search(text):
                problems.append("absolute path in an output")
            for value in [o.get("text", "")] + [
                v for v in o.get("data", {}).values() if isinstance(v, str)
            ]:
                bad = CONTROL_RE.search(
                    "".join(value) if isinstance(value, list) else value
                )
                if bad and not o.get("output_type") == "error":
                    problems.append(f"control character {bad.group(0)!r} in an output")
    if name.startswith("00-"):
        return problems
    for heading in REQUIRED_HEADINGS:
        if not re.search(rf"^{re.escape(heading)}\s*$", md, flags=re.M):
            problems.append(f"missing heading {heading!r}")
    problems.extend(exercise_problems(nb))
    first_image = next(
        (
            k
            for k, c in enumerate(nb.cells)
            if c.cell_type == "code"
            and any("image/png" in o.get("data", {}) for o in c.get("outputs", []))
        ),
        None,
    )
    if first_image is None:
        problems.append("no picture (stored image/png output)")
    elif first_image > len(nb.cells) // 2:
        problems.append(f"first picture only at cell {first_image} of {len(nb.cells)}")
    if "Note on the paper" not in md and not name.startswith(
        ("11-", "12-", "13-", "14-", "15-")
    ):
        problems.append("no 'Note on the paper' box")
    return problems


def notebook_paths(paths):
    """The paths as Paths, each an existing readable notebook; ValueError naming the first that is not."""
    checked = []
    for text in paths:
        path = Path(text)
        if not path.exists():
            raise ValueError(f"{text}: no such file; expected a notebook (.ipynb)")
        if path.is_dir():
            raise ValueError(f"{text}: is a folder; expected a notebook file (.ipynb)")
        try:
            nbformat.read(path, as_version=4)
        except Exception as exc:  # nbformat raises several kinds: not JSON, not a notebook, not readable
            reason = (
                str(exc).strip().splitlines()[0]
                if str(exc).strip()
                else type(exc).__name__
            )
            raise ValueError(
                f"{text}: not a Jupyter notebook ({reason[:120]})"
            ) from None
        checked.append(path)
    return checked


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("execute", help="run notebooks in place and store their outputs")
    p.add_argument("paths", nargs="+")
    p.add_argument("--timeout", type=int, default=600)
    sub.add_parser("nav", help="rewrite every notebook's navigation line")
    p = sub.add_parser(
        "student", help="write student copies (solutions removed) into a new folder"
    )
    p.add_argument(
        "--out",
        default="student",
        help="new, empty or earlier student folder (replaced); never the sources (default %(default)s)",
    )
    p = sub.add_parser("check", help="lint the notebooks against the house anatomy")
    p.add_argument("paths", nargs="*")
    args = parser.parse_args(argv)
    try:
        if args.cmd == "execute":
            execute(notebook_paths(args.paths), args.timeout)
        elif args.cmd == "nav":
            nav()
        elif args.cmd == "student":
            student(args.out)
        elif args.cmd == "check":
            bad = 0
            for path in notebook_paths(args.paths) or collection():
                problems = check(nbformat.read(path, as_version=4), path.name)
                for msg in problems:
                    print(f"{path.name}: {msg}")
                bad += bool(problems)
            return 1 if bad else 0
    except ValueError as exc:  # OutDirError is one
        parser.exit(2, f"nbtool {args.cmd}: error: {exc}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
