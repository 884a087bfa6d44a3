"""An nbgrader course run end to end, as an instructor runs it (issue 19).

``tools/course.py`` lays out a course directory from chapter 01; nbgrader
(the real command line, from the course directory) generates the release,
three submissions are autograded -- a correct one, a blank one and one with a
single wrong answer --, feedback is generated and the grades are exported.
Expected scores come from the exercises' own structure (each check cell is
worth its ``points``): full marks, zero, and exactly one exercise lost.
The autograde log must carry no checksum warning for these honest
submissions (the configuration's answer to jupyter/nbgrader#1961), and
``nbgrader validate`` -- the student's Validate button -- must fail the
submission with the wrong answer and pass the correct one.
"""

from __future__ import annotations

import csv
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
CHAPTER = "01-neutrosophic-sets"
WRONG = "01-ex1-answer"  # the answer the one-wrong submission gets wrong
WRONG_CHECK = "01-ex1-check"


def _load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


pytest.importorskip("nbgrader")
course_tool = _load("course")


def _meta(cell):
    return cell.get("metadata", {}).get("nbgrader", {})


def _nbgrader(course, *args, check=True):
    env = dict(
        os.environ,
        PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", ""),
    )
    env.pop("NBGRADER_EXECUTION", None)
    done = subprocess.run(
        [sys.executable, "-m", "nbgrader", *args],
        cwd=course,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    if check and done.returncode != 0:
        raise AssertionError(
            f"nbgrader {' '.join(args)} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}"
        )
    return done


def _submission(release, teacher, wrong_grade_id=None):
    """The release with every answer cell filled in from the teacher copy (and optionally one wrong case)."""
    nb = nbformat.from_dict(release)
    models = {
        _meta(c)["grade_id"]: c for c in teacher.cells if _meta(c).get("solution")
    }
    for cell in nb.cells:
        gid = _meta(cell).get("grade_id")
        if gid in models:
            cell.source = models[gid].source
            if gid == wrong_grade_id:
                case = next(
                    k
                    for k in models[gid].metadata["nblib"]["cases"]
                    if k["verdict"] == "not yet"
                )
                cell.source = case["source"]
    return nb


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    root = tmp_path_factory.mktemp("course")
    course_tool.build(root, [CHAPTER[:2]])
    _nbgrader(root, "generate_assignment", CHAPTER)
    release = nbformat.read(
        root / "release" / CHAPTER / f"{CHAPTER}.ipynb", as_version=4
    )
    teacher = nbformat.read(ROOT / "notebooks" / f"{CHAPTER}.ipynb", as_version=4)
    submissions = {
        "correct": _submission(release, teacher),
        "blank": release,
        "onewrong": _submission(release, teacher, WRONG),
    }
    for student, nb in submissions.items():
        folder = root / "submitted" / student / CHAPTER
        folder.mkdir(parents=True)
        nbformat.write(nb, folder / f"{CHAPTER}.ipynb")
    graded = _nbgrader(
        root, "autograde", CHAPTER, "--create"
    )  # --create adds the three students
    _nbgrader(root, "generate_feedback", CHAPTER)
    _nbgrader(root, "export")
    return {
        "root": root,
        "release": release,
        "teacher": teacher,
        "autograde_log": graded.stdout + graded.stderr,
    }


def test_release_is_what_a_student_should_see(course):
    release = course["release"]
    for cell in release.cells:
        assert (
            "### BEGIN SOLUTION" not in cell.source
            and "HIDDEN TESTS" not in cell.source
        )
        assert not cell.get("metadata", {}).get("jupyter", {}).get("source_hidden"), (
            _meta(cell).get("grade_id")
        )
    answers = [c for c in release.cells if _meta(c).get("solution")]
    assert answers and all(
        "YOUR CODE HERE" in c.source or "YOUR ANSWER HERE" in c.source for c in answers
    )


def _auto_scores(root):
    from nbgrader.api import Gradebook

    scores = {}
    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        notebook = gb.find_notebook(CHAPTER, CHAPTER)
        for student in ("correct", "blank", "onewrong"):
            for cell in notebook.grade_cells:
                if cell.cell_type == "code":
                    grade = gb.find_grade(cell.name, CHAPTER, CHAPTER, student)
                    scores[student, cell.name] = (grade.auto_score, cell.max_score)
    return scores


def test_autograde_gives_full_zero_and_one_exercise_lost(course):
    scores = _auto_scores(course["root"])
    checks = sorted({name for _, name in scores})
    assert len(checks) >= 4
    for name in checks:
        got, full = scores["correct", name]
        assert got == full > 0, ("correct", name, got)
        assert scores["blank", name][0] == 0, ("blank", name)
        expected = 0 if name == WRONG_CHECK else full
        assert scores["onewrong", name][0] == expected, (
            "onewrong",
            name,
            scores["onewrong", name],
        )


def test_no_checksum_warning_for_honest_submissions(course):
    log = course["autograde_log"]
    assert "has changed" not in log and "checksum" not in log.lower(), log[-2000:]


def test_feedback_and_export(course):
    root = course["root"]
    for student in ("correct", "blank", "onewrong"):
        html = (root / "feedback" / student / CHAPTER / f"{CHAPTER}.html").read_text()
        if student == "correct":
            assert "Exercise 1: right" in html and ": not yet" not in html
        else:
            assert "Exercise 1: not yet" in html
    rows = {r["student_id"]: r for r in csv.DictReader((root / "grades.csv").open())}
    assert set(rows) == {"correct", "blank", "onewrong"}
    auto_full = sum(
        full
        for (student, _), (_, full) in _auto_scores(root).items()
        if student == "correct"
    )
    assert (
        float(rows["correct"]["score"]) == auto_full
    )  # the written answers wait for the instructor
    assert float(rows["blank"]["score"]) == 0
    assert float(rows["onewrong"]["score"]) == auto_full - 1


def test_validate_fails_a_wrong_answer_and_passes_a_right_one(course):
    root = course["root"]
    wrong = _nbgrader(
        root,
        "validate",
        str(root / "submitted" / "onewrong" / CHAPTER / f"{CHAPTER}.ipynb"),
        check=False,
    )
    assert (
        "VALIDATION FAILED" in wrong.stdout and "Exercise 1: not yet" in wrong.stdout
    ), wrong.stdout[-3000:]
    right = _nbgrader(
        root,
        "validate",
        str(root / "submitted" / "correct" / CHAPTER / f"{CHAPTER}.ipynb"),
        check=False,
    )
    assert "Success! Your notebook passes all the tests." in right.stdout, right.stdout[
        -3000:
    ]


def test_course_tool_refuses_a_folder_it_did_not_make(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(SystemExit, match="not made by this tool"):
        course_tool.build(tmp_path, ["01"])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]
    target = tmp_path / "file"
    target.write_text("x")
    with pytest.raises(SystemExit, match="is a file"):
        course_tool.build(target, ["01"])
    with pytest.raises(SystemExit, match="inside the sources"):
        course_tool.build(ROOT / "notebooks" / "course", ["01"])
    with pytest.raises(SystemExit, match="no chapter numbered"):
        course_tool.build(tmp_path / "new", ["99"])


def test_course_tool_never_overwrites_what_the_instructor_changed(tmp_path):
    out = tmp_path / "course"
    course_tool.build(out, ["01"])
    course_tool.build(
        out, ["01", "02"]
    )  # its own files, unchanged: rewritten, one assignment added
    config = out / "nbgrader_config.py"
    config.write_text(
        config.read_text() + "\nc.CourseDirectory.db_students = ['alice']\n"
    )
    notebook = out / "source" / "01-neutrosophic-sets" / "01-neutrosophic-sets.ipynb"
    edited = notebook.read_text().replace(
        "Neutrosophic", "Neutrosophic (our course)", 1
    )
    notebook.write_text(edited)
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    with pytest.raises(
        SystemExit, match=r"2 file\(s\) changed since this tool wrote them"
    ):
        course_tool.build(out, ["01", "02", "03"])
    after = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert (
        after == before
    )  # nothing written: not the edits, not the new chapter, not the marker


def test_course_tool_refuses_home_and_folders_holding_the_sources(
    tmp_path, monkeypatch
):
    monkeypatch.setenv("HOME", str(tmp_path))
    for target in (tmp_path, ROOT.parent):
        with pytest.raises(SystemExit, match="is or contains"):
            course_tool.build(target, ["01"])
    with pytest.raises(SystemExit, match="inside the sources"):
        course_tool.build(ROOT / "tests" / "course", ["01"])
    assert list(tmp_path.iterdir()) == []
