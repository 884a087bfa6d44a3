"""Mutation tests of the exercises: the self-check and the grader give one verdict per answer.

Every code answer cell of the teacher copy (``metadata.nbgrader.solution``)
carries, in ``metadata.nblib.cases``, answers a student might write::

    "nblib": {"cases": [
        {"name": "a float, not a Fraction", "source": "answer_1 = 0.1",
         "verdict": "not yet", "says": "expected a Fraction"},
        {"name": "written differently", "source": "answer_1 = Fraction('0.1')", "verdict": "right"}
    ]}

``source`` is the whole answer cell as the student leaves it; ``verdict`` is
``"right"`` or ``"not yet"``; ``says`` (optional) is text the check's line must
contain.  Each answer cell needs at least two ``"not yet"`` cases and one
``"right"`` case besides its model solution.  Two cases are implied: the model
solution (right) and the untouched student placeholder (not yet).

For each notebook the harness builds the student copy (nbgrader's own
preprocessors, ``tools/nbtool.py``), and after each check cell appends, per
case: a cell deleting the names the model solution defines, the case's
answer cell, the check cell as the student sees it, and the teacher's hidden
tests as a separate cell.  The notebook runs once, in one kernel, with
``NBGRADER_EXECUTION=autograde`` (what nbgrader sets), and
``allow_errors``.  For every case it asserts that

* the check prints ``right`` exactly when the verdict is right, and raises
  ``NotYet`` (so nbgrader fails the cell) exactly when it is not yet;
* the hidden tests pass exactly when the verdict is right;
* the check cell shows nothing but its printed lines (no ``Out[...]``).

Run it on one notebook and see the table of verdicts::

    .venv/bin/python tests/notebooks/test_exercises.py notebooks/01-neutrosophic-sets.ipynb
    .venv/bin/python -m pytest tests/notebooks/test_exercises.py -q -k 01

The first part of this file tests ``nblib.selfcheck`` itself against hostile
predicates and values.
"""

from __future__ import annotations

import ast
import os
import re
import sys
from fractions import Fraction
from pathlib import Path

import nbformat
import numpy as np
import pytest
from conftest import load_tool

from nblib import selfcheck
from nblib.selfcheck import NotYet, check, exact, expect, fingerprint

ROOT = Path(__file__).resolve().parents[2]
HIDDEN_RE = re.compile(r"### BEGIN HIDDEN TESTS\n(.*?)### END HIDDEN TESTS", re.S)
LINE_RE = re.compile(r"^(.*?): (right|not yet)(?: \((.*)\))?$")
# chapters whose exercises have not been given mutation cases yet (issue 19): remove a number when done
PENDING = set()


nbtool = load_tool("nbtool")
CHAPTERS = [p for p in nbtool.collection() if not p.name.startswith("00-")]


# -- nblib.selfcheck against hostile predicates ------------------------------------------------
def _run_check(test, capsys, grading=False, monkeypatch=None):
    if grading:
        monkeypatch.setenv("NBGRADER_EXECUTION", "validate")
    else:
        if monkeypatch is not None:
            monkeypatch.delenv("NBGRADER_EXECUTION", raising=False)
    result = check("Ex", test)
    return result, capsys.readouterr().out


@pytest.mark.parametrize(
    "test",
    [
        lambda: [False],
        lambda: (False,),
        lambda: [True],
        lambda: np.array([]),
        lambda: np.array([True, True]),
        lambda: (x for x in [True]),
        lambda: "yes",
        lambda: 1,
        lambda: np.float64(1.0),
        lambda: object(),
        lambda: None,
        lambda: ...,
        lambda: False,
        lambda: np.False_,
        lambda: sys.exit(0),
        lambda: sys.exit("bye"),
        lambda: 1 / 0,
        lambda: exact(0.5),
        lambda: undefined_name,  # noqa: F821
    ],
    ids=[
        "[False]",
        "(False,)",
        "[True]",
        "empty array",
        "array of True",
        "generator",
        "string",
        "one",
        "float64 one",
        "object",
        "None",
        "Ellipsis",
        "False",
        "np.False_",
        "SystemExit(0)",
        "SystemExit(str)",
        "ZeroDivisionError",
        "float for Fraction",
        "NameError",
    ],
)
def test_check_never_says_right_to_anything_but_true(test, capsys, monkeypatch):
    monkeypatch.delenv("NBGRADER_EXECUTION", raising=False)
    result, out = _run_check(test, capsys)
    assert result is None
    assert (
        out.startswith("Ex: not yet") and ": right" not in out and out.count("\n") == 1
    ), out


@pytest.mark.parametrize(
    "test",
    [lambda: True, lambda: np.True_, lambda: np.array(True), lambda: bool([1])],
    ids=["True", "np.True_", "0-d True", "bool"],
)
def test_check_says_right_to_true(test, capsys, monkeypatch):
    result, out = _run_check(test, capsys, monkeypatch=monkeypatch)
    assert result is None and out == "Ex: right\n"


def test_check_raises_only_under_nbgrader(capsys, monkeypatch):
    """In a student's notebook 'not yet' is a printed line; under nbgrader the same line is raised as NotYet."""
    _, out = _run_check(lambda: False, capsys, monkeypatch=monkeypatch)
    assert out == "Ex: not yet\n"
    monkeypatch.setenv("NBGRADER_EXECUTION", "autograde")
    with pytest.raises(
        NotYet, match=r"^Ex: not yet \(expected a Fraction, got float\)$"
    ):
        check("Ex", lambda: exact(0.5) == Fraction(1, 2))
    assert capsys.readouterr().out == "Ex: not yet (expected a Fraction, got float)\n"
    assert check("Ex", lambda: True) is None  # a right answer never raises
    assert isinstance(NotYet("x"), AssertionError)


def test_check_lets_keyboard_interrupt_through(monkeypatch):
    monkeypatch.delenv("NBGRADER_EXECUTION", raising=False)

    def interrupted():
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        check("Ex", interrupted)


def test_check_reasons_are_one_readable_line(capsys, monkeypatch):
    monkeypatch.delenv("NBGRADER_EXECUTION", raising=False)
    check("Ex", lambda: "expected 3 pieces, got 2")
    check("Ex", lambda: expect(False, "the truth must rise along i"))

    def returns_none():
        return None

    check("Ex", lambda: len(returns_none()))
    check("Ex", lambda: (_ for _ in ()).throw(ValueError("x" * 500 + "\n" + "y")))
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "Ex: not yet (expected 3 pieces, got 2)"
    assert lines[1] == "Ex: not yet (the truth must rise along i)"
    assert "does your function return its result?" in lines[2]
    assert len(lines) == 4 and len(lines[3]) < 260


@pytest.mark.parametrize(
    "value, expected",
    [
        (3, Fraction(3)),
        (Fraction(2, 4), Fraction(1, 2)),
        (np.int64(5), Fraction(5)),
        (10**400, Fraction(10**400)),
        ([1, Fraction(1, 3)], [Fraction(1), Fraction(1, 3)]),
        (np.array([1, 2]), [Fraction(1), Fraction(2)]),
    ],
)
def test_exact_accepts_exact_rationals(value, expected):
    assert exact(value) == expected


def test_exact_accepts_sympy_rationals():
    sympy = pytest.importorskip("sympy")
    assert (
        exact(sympy.Rational(2, 3)) == Fraction(2, 3)
        and type(exact(sympy.Integer(4))) is Fraction
    )


@pytest.mark.parametrize(
    "value, got",
    [
        (0.5, "float"),
        (np.float64(0.5), "float64"),
        (True, "bool"),
        ("1/2", "str"),
        ([Fraction(1, 2), 0.5], "float"),
    ],
)
def test_exact_refuses_floats_and_says_so(value, got):
    with pytest.raises(NotYet, match=f"expected a Fraction, got {got}$"):
        exact(value)


def test_exact_refuses_sympy_floats_and_symbols():
    sympy = pytest.importorskip("sympy")
    for value in (sympy.Float(0.5), sympy.Symbol("w"), sympy.sqrt(2)):
        with pytest.raises(NotYet, match="expected a Fraction"):
            exact(value)


def test_fingerprint_of_hostile_values():
    sympy = pytest.importorskip("sympy")
    assert (
        fingerprint(np.array(0.5))
        == fingerprint(0.5)
        == fingerprint(sympy.Rational(1, 2))
    )
    assert fingerprint(10**400) != fingerprint(
        10**400 + 1
    )  # exact digits beyond floats
    assert fingerprint(2**60) != fingerprint(2**60 + 1)
    assert fingerprint(np.array([[1, 2], [3, 4]])) == fingerprint(
        [[1.0, 2.0], [3.0, 4.0]]
    )
    for bad, error in [
        (float("nan"), ValueError),
        (float("inf"), ValueError),
        (True, TypeError),
        (None, TypeError),
        ((x for x in [1]), TypeError),
        (1j, TypeError),
        (sympy.Symbol("w") + 1, TypeError),
        (object(), TypeError),
        (np.array([np.nan]), ValueError),
    ]:
        with pytest.raises(error):
            fingerprint(bad)
    with pytest.raises(ValueError, match="digits"):
        fingerprint(0.5, digits=-1)


def test_exact_fingerprint_tells_close_rationals_apart():
    """digits=None compares exactly: 7/20 is not 529/1500, and a float is refused with its type."""
    assert fingerprint(Fraction(529, 1500), digits=None) != fingerprint(
        Fraction(7, 20), digits=None
    )
    assert fingerprint([Fraction(1, 3), 2], digits=None) == fingerprint(
        (Fraction(2, 6), Fraction(2)), digits=None
    )
    with pytest.raises(NotYet, match="got float"):
        fingerprint([Fraction(1, 3), 0.5], digits=None)


def test_grading_reads_nbgrader_environment(monkeypatch):
    monkeypatch.delenv("NBGRADER_EXECUTION", raising=False)
    assert selfcheck.grading() is False
    monkeypatch.setenv("NBGRADER_EXECUTION", "validate")
    assert selfcheck.grading() is True


# -- the mutation harness ----------------------------------------------------------------------
def _meta(cell):
    return cell.get("metadata", {}).get("nbgrader", {})


def _cases(cell):
    return cell.get("metadata", {}).get("nblib", {}).get("cases", [])


def _defined_names(source):
    """Names a cell assigns or defines at top level (what a case must be able to redefine)."""
    names = set()
    for node in ast.parse(source).body:
        targets = []
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.Assign):
            targets = node.targets
        elif isinstance(node, (ast.AnnAssign, ast.AugAssign)):
            targets = [node.target]
        for target in targets:
            for sub in ast.walk(target):
                if isinstance(sub, ast.Name):
                    names.add(sub.id)
    return sorted(names)


def exercises(teacher):
    """``(answer cell, check cell)`` pairs: each code answer cell with the first check cell after it."""
    pairs = []
    for k, cell in enumerate(teacher.cells):
        if cell.cell_type == "code" and nbtool.is_answer(cell):
            following = next(
                (c for c in teacher.cells[k + 1 :] if nbtool.is_check(c)), None
            )
            pairs.append((cell, following))
    return pairs


def case_problems(teacher):
    """What is missing in a notebook's mutation cases (empty when every code exercise has its cases)."""
    problems = []
    for answer, check_cell in exercises(teacher):
        gid = _meta(answer).get("grade_id")
        cases = _cases(answer)
        if check_cell is None:
            problems.append(f"{gid}: no check cell after the answer cell")
        verdicts = [c.get("verdict") for c in cases]
        if any(v not in ("right", "not yet") for v in verdicts):
            problems.append(
                f"{gid}: a verdict other than 'right' / 'not yet': {verdicts}"
            )
        if verdicts.count("not yet") < 2 or verdicts.count("right") < 1:
            problems.append(
                f"{gid}: {verdicts.count('not yet')} wrong and {verdicts.count('right')} right cases; "
                "expected at least 2 and 1"
            )
        names = [c.get("name") for c in cases]
        if len(set(names)) != len(names) or not all(names):
            problems.append(f"{gid}: case names must be present and distinct")
    return problems


def _harness_cell(source, **tag):
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata["nblib_harness"] = tag
    return cell


def harness_notebook(teacher):
    """The student copy with every case (and the model solution, last) replayed after its check cell."""
    student = nbtool.student_copy(teacher)
    answers = {_meta(a).get("grade_id"): (a, c) for a, c in exercises(teacher)}
    by_check = {}
    for gid, (_, check_cell) in answers.items():
        if check_cell is not None:
            by_check.setdefault(_meta(check_cell)["grade_id"], []).append(gid)
    cells = []
    for cell in student.cells:
        cells.append(cell)
        if nbtool.is_answer(cell) and cell.cell_type == "code":
            cell.metadata["nblib_harness"] = {
                "grade_id": _meta(cell)["grade_id"],
                "case": "placeholder",
                "role": "answer",
            }
        if not nbtool.is_check(cell):
            continue
        cid = _meta(cell)["grade_id"]
        teacher_check = next(
            c for c in teacher.cells if _meta(c).get("grade_id") == cid
        )
        hidden = "\n".join(HIDDEN_RE.findall(teacher_check.source)) or "pass"
        for gid in by_check.get(cid, []):
            cell.metadata["nblib_harness"] = {
                "grade_id": gid,
                "case": "placeholder",
                "role": "check",
                "verdict": "not yet",
            }
            cells.append(
                _harness_cell(hidden, grade_id=gid, case="placeholder", role="hidden")
            )
            answer = answers[gid][0]
            model = {
                "name": "model solution",
                "source": answer.source,
                "verdict": "right",
            }
            names = _defined_names(answer.source)
            reset = f"for _name in {names!r}:\n    globals().pop(_name, None)"
            for case in [*_cases(answer), model]:
                tag = {"grade_id": gid, "case": case["name"]}
                cells.append(_harness_cell(reset, role="reset", **tag))
                cells.append(_harness_cell(case["source"], role="answer", **tag))
                cells.append(
                    _harness_cell(
                        cell.source,
                        role="check",
                        verdict=case["verdict"],
                        says=case.get("says", ""),
                        **tag,
                    )
                )
                cells.append(_harness_cell(hidden, role="hidden", **tag))
    student.cells = cells
    return student


def _text(cell):
    return "".join(
        o.get("text", "")
        for o in cell.get("outputs", [])
        if o.get("output_type") == "stream"
    )


def _errors(cell):
    return [o for o in cell.get("outputs", []) if o.get("output_type") == "error"]


def run_harness(path, timeout=600):
    """Execute the harness notebook of one chapter.

    Returns the rows ``(grade_id, case, expected, check, hidden, message, problems)``.
    """
    from nbclient import NotebookClient

    teacher = nbformat.read(path, as_version=4)
    nb = harness_notebook(teacher)
    old = os.environ.get("NBGRADER_EXECUTION")
    os.environ["NBGRADER_EXECUTION"] = (
        "autograde"  # the kernel inherits it: check() raises on 'not yet'
    )
    try:
        NotebookClient(
            nb,
            timeout=timeout,
            kernel_name="python3",
            allow_errors=True,
            resources={"metadata": {"path": str(path.parent)}},
        ).execute()
    finally:
        if old is None:
            os.environ.pop("NBGRADER_EXECUTION", None)
        else:
            os.environ["NBGRADER_EXECUTION"] = old
    rows, current = [], {}
    for cell in nb.cells:
        tag = cell.metadata.get("nblib_harness")
        if not tag:
            continue
        key = (tag["grade_id"], tag["case"])
        if tag["role"] == "answer" and _errors(cell) and tag["case"] != "placeholder":
            current[key] = {"answer_error": _errors(cell)[0].get("ename")}
        elif tag["role"] == "check":
            row = current.setdefault(key, {})
            row.update(
                expected=tag["verdict"],
                says=tag.get("says", ""),
                text=_text(cell),
                errors=_errors(cell),
                out=[
                    o for o in cell.outputs if o.get("output_type") == "execute_result"
                ],
            )
        elif tag["role"] == "hidden":
            row = current.setdefault(key, {})
            errors = _errors(cell)
            row["hidden"] = "not yet" if errors else "right"
            row["hidden_error"] = (
                f"{errors[0].get('ename')}: {errors[0].get('evalue')}"[:160]
                if errors
                else ""
            )
            rows.append(_verdict_row(key, row))
    return rows


def _verdict_row(key, row):
    gid, case = key
    problems = []
    lines = [LINE_RE.match(line) for line in row.get("text", "").splitlines()]
    verdicts = [m.group(2) for m in lines if m]
    check = "not yet" if (not verdicts or "not yet" in verdicts) else "right"
    errors = row.get("errors", [])
    if row.get("answer_error"):
        problems.append(f"the case's answer cell raised {row['answer_error']}")
    if not verdicts:
        problems.append("the check printed no 'right'/'not yet' line")
    if check != row["expected"]:
        problems.append(f"check says {check!r}, expected {row['expected']!r}")
    if row["hidden"] != row["expected"]:
        problems.append(
            f"hidden tests say {row['hidden']!r} ({row['hidden_error']}), expected {row['expected']!r}"
        )
    raised = [e.get("ename") for e in errors]
    if check == "not yet" and raised != ["NotYet"]:
        problems.append(
            f"under nbgrader a 'not yet' must raise NotYet, the cell raised {raised}"
        )
    if check == "right" and raised:
        problems.append(f"a 'right' check cell raised {raised}")
    if row.get("out"):
        problems.append("the check cell shows an Out[...] value")
    if row.get("says") and row["says"] not in row.get("text", ""):
        problems.append(
            f"the check's line does not say {row['says']!r}: {row.get('text', '').strip()!r}"
        )
    message = "; ".join(
        m.group(3) or "" for m in lines if m and m.group(2) == "not yet"
    )
    return gid, case, row["expected"], check, row["hidden"], message, problems


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.name[:2] for p in CHAPTERS])
def test_every_code_exercise_has_mutation_cases(path):
    if path.name[:2] in PENDING:
        pytest.xfail(f"{path.name}: mutation cases not written yet (issue 19)")
    problems = case_problems(nbformat.read(path, as_version=4))
    assert problems == [], f"{path.name}: " + "; ".join(problems)


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.name[:2] for p in CHAPTERS])
def test_check_and_grader_agree_on_every_case(path):
    """Each case: the visible check and the hidden tests both give the case's verdict (one kernel per chapter)."""
    if path.name[:2] in PENDING:
        pytest.skip(f"{path.name}: mutation cases not written yet (issue 19)")
    rows = run_harness(path)
    bad = [
        f"{gid} / {case}: " + "; ".join(problems)
        for gid, case, *_, problems in rows
        if problems
    ]
    assert rows and not bad, "\n".join(bad)


def format_table(rows):
    lines = [
        f"{'exercise':<14} {'case':<44} {'expected':<8} {'check':<8} {'hidden':<8} problems / check says"
    ]
    for gid, case, expected, said, hidden, message, problems in rows:
        note = "; ".join(problems) if problems else message
        lines.append(
            f"{gid:<14} {case[:44]:<44} {expected:<8} {said:<8} {hidden:<8} {note}"
        )
    return "\n".join(lines)


def main(argv):
    paths = [Path(p) for p in argv] or CHAPTERS
    failed = 0
    for path in paths:
        teacher = nbformat.read(path, as_version=4)
        for problem in case_problems(teacher):
            print(f"{path.name}: {problem}")
        rows = run_harness(path.resolve())
        print(f"== {path.name}")
        print(format_table(rows))
        failed += sum(bool(r[-1]) for r in rows)
    print(f"{failed} case(s) with problems")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
