"""No tool of the project loses a user's data; hostile paths get one line and exit status 2.

Every ``--out`` of every tool — ``tools/build_book.py --out`` (book and
``--pdf``), ``tools/nbtool.py student --out`` and ``python -m nblib figures
--out`` — is pointed at a folder holding a user's files, at the sources
(``notebooks/``, ``nblib/``, the repository root, a folder inside them, a
folder containing them), at ``$HOME``, at a file, at a symbolic link, at an
earlier output of another tool, at an earlier output of the same tool with a
user's file added or a file changed (all refused), and at an earlier untouched
output of the same tool (allowed: replaced).  Each refusal is checked by
comparing the whole file tree before and after (names, kinds, sizes, SHA-256,
link targets): nothing of the user's changed and nothing was left beside it.
The developer's benchmark commands (``benchmarks/run.py --out``,
``benchmarks/interaction.py --json/--profile``) are held to the same rules,
checked before their long runs start.

The book is built for real in tests/browser/test_book_e2e.py; here its
Sphinx step is replaced by a stub that writes a two-file site, so the output
folder's handling (the part under test) runs as in a real build, in seconds.
"""

from __future__ import annotations

import doctest
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import load_tool

REPO = Path(__file__).resolve().parents[2]
TOOLS = REPO / "tools"


build_book = load_tool("build_book")
from nblib import _outdir as outdir  # noqa: E402  (the module build_book, nbtool and nblib figures use)


def tree(path, skip=()):
    """Everything below ``path`` (and ``path`` itself): kind, size, SHA-256 or link target per entry."""
    path = Path(path)
    if path.is_symlink():
        return {".": ("link", os.readlink(path))}
    if path.is_file():
        return {".": ("file", hashlib.sha256(path.read_bytes()).hexdigest())}
    if not path.exists():
        return {}
    found = {".": ("dir",)}
    for entry in sorted(path.rglob("*")):
        rel = entry.relative_to(path).as_posix()
        if any(part in skip for part in entry.relative_to(path).parts):
            continue
        if entry.is_symlink():
            found[rel] = ("link", os.readlink(entry))
        elif entry.is_dir():
            found[rel] = ("dir",)
        else:
            found[rel] = (
                "file",
                entry.stat().st_size,
                hashlib.sha256(entry.read_bytes()).hexdigest(),
            )
    return found


def users_folder(base):
    """A folder of a user's work: a thesis, a sub-folder, a hidden file."""
    folder = base / "thesis"
    (folder / "chapters").mkdir(parents=True)
    (folder / "main.tex").write_text("\\documentclass{book} % three years of work\n")
    (folder / "chapters" / "one.tex").write_text("Chapter one.\n")
    (folder / ".latexmkrc").write_text("$pdf_mode = 1;\n")
    return folder


# -- the tools ---------------------------------------------------------------------------------------
import nbtool  # noqa: E402  (the instance build_book uses)

FIGURE_ARGS = ["figures", "--dpi", "20", "--grid", "3", "--formats", "png"]
TOOL_CALLS = {  # each tool's main(), --out appended; returns its exit status
    "build_book": lambda out: build_book.main(["--out", out]),
    "build_book --pdf": lambda out: build_book.main(["--pdf", "05", "--out", out]),
    "nbtool student": lambda out: nbtool.main(["student", "--out", out]),
    "nblib figures": lambda out: __import__("nblib.cli", fromlist=["main"]).main(
        FIGURE_ARGS + ["--out", out]
    ),
}
PY = sys.executable
TOOL_COMMANDS = {  # the same, as a user types them
    "build_book": [PY, str(TOOLS / "build_book.py")],
    "build_book --pdf": [PY, str(TOOLS / "build_book.py"), "--pdf", "05"],
    "nbtool student": [PY, str(TOOLS / "nbtool.py"), "student"],
    "nblib figures": [PY, "-m", "nblib", *FIGURE_ARGS],
}


def refused(capsys, tool, out, *words):
    """Run ``tool`` with ``--out out`` in-process: exit status 2 and one line naming ``--out`` and ``words``."""
    capsys.readouterr()
    with pytest.raises(SystemExit) as info:
        TOOL_CALLS[tool](str(out))
    err = capsys.readouterr().err.strip()
    assert info.value.code == 2, (info.value.code, err)
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    for word in ("--out", *words):
        assert word in err, err
    return err


def run(cmd, cwd=REPO):
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)


def targets(base):
    """(name, path, words expected in the refusal) for every hostile --out outside the sources."""
    user = users_folder(base)
    afile = base / "notes.txt"
    afile.write_text("my notes\n")
    empty = base / "empty-target"
    empty.mkdir()
    link = base / "link-to-empty"
    link.symlink_to(empty, target_is_directory=True)
    link_to_user = base / "link-to-thesis"
    link_to_user.symlink_to(user, target_is_directory=True)
    return [
        ("a folder holding a user's files", user, ["did not", "main.tex"]),
        ("the same, with a trailing slash", f"{user}/", ["did not", "main.tex"]),
        ("a file", afile, ["not a"]),
        ("a link to an empty folder", link, ["symbolic link"]),
        ("a link to the user's folder", link_to_user, ["symbolic link"]),
        ("below a file", afile / "sub", ["file"]),
        ("an empty path", "", ["empty"]),
    ]


@pytest.mark.parametrize("tool", sorted(TOOL_CALLS))
def test_every_hostile_out_is_refused_and_nothing_changes(tool, tmp_path, capsys):
    cases = targets(tmp_path)
    before = tree(tmp_path)
    for name, path, words in cases:
        refused(capsys, tool, path, *words)
        assert tree(tmp_path) == before, f"{tool}: {name} changed something"


@pytest.mark.parametrize("tool", sorted(TOOL_COMMANDS))
def test_as_typed_a_users_folder_gets_one_line_and_status_2(tool, tmp_path):
    user = users_folder(tmp_path)
    before = tree(tmp_path)
    proc = run(TOOL_COMMANDS[tool] + ["--out", str(user)])
    err = proc.stderr.strip()
    assert (
        proc.returncode == 2 and len(err.splitlines()) == 1 and "Traceback" not in err
    ), err
    assert "main.tex" in err and "did not" in err
    assert tree(tmp_path) == before


@pytest.fixture
def fake_repo(tmp_path, monkeypatch):
    """A repository laid out as ours (sources with files in them), made the tools' ROOT."""
    root = tmp_path / "repo"
    for name in outdir.SOURCES:
        (root / name / "sub").mkdir(parents=True)
        (root / name / "sub" / "work.txt").write_text(f"{name}: a source file\n")
    (root / "notebooks" / "01-sets.ipynb").write_text('{"cells": []}\n')
    (root / "README.md").write_text("# the project\n")
    monkeypatch.setattr(outdir, "ROOT", root)
    return root


SOURCES = [
    "notebooks",
    "nblib",
    ".",
    "tools",
    "tests",
    "book",
    ".git",
    "notebooks/new-folder",
    "nblib/sub",
    "..",
]


@pytest.mark.parametrize("tool", ["build_book", "build_book --pdf", "nbtool student"])
def test_the_sources_are_never_an_output(tool, fake_repo, capsys):
    before = tree(fake_repo.parent)
    for rel in SOURCES:
        err = refused(capsys, tool, fake_repo / rel)
        assert any(w in err for w in ("source", "contains", "inside")), err
        assert tree(fake_repo.parent) == before, (
            f"{tool} --out {rel} changed the sources"
        )


def test_the_real_repository_is_what_the_tools_protect():
    assert outdir.ROOT == REPO and build_book.ROOT == REPO and nbtool.ROOT == REPO
    for rel in ("notebooks", "nblib", "."):
        with pytest.raises(outdir.OutDirError, match="source"):
            outdir.check_out(REPO / rel, "build_book")


def test_figures_never_write_into_the_sources(capsys):
    """nblib/cli.py keeps its own copy of the rules: the package, its checkout and the checkout's sources."""
    skip = ("__pycache__", ".ipynb_checkpoints")
    watched = [REPO / "notebooks", REPO / "nblib", REPO / "tools"]

    def names():  # names and kinds: other engineers' edits to file contents do not make this flaky
        return [{k: v[0] for k, v in tree(w, skip).items()} for w in watched] + [
            sorted(os.listdir(REPO))
        ]

    before = names()
    for rel in SOURCES:
        err = refused(capsys, "nblib figures", REPO / rel)
        assert any(w in err for w in ("source", "contains", "inside")), err
    assert names() == before


@pytest.mark.parametrize("tool", sorted(TOOL_CALLS))
def test_home_is_never_an_output(tool, tmp_path, monkeypatch, capsys):
    home = tmp_path / "home"
    users_folder(home)
    (home / "empty").mkdir()
    monkeypatch.setenv("HOME", str(home))
    before = tree(tmp_path)
    refused(capsys, tool, home, "home")
    refused(capsys, tool, tmp_path, "contains")  # a folder holding $HOME
    assert tree(tmp_path) == before


def test_the_tools_refuse_each_others_output(tmp_path, capsys):
    made = tmp_path / "figs"
    assert TOOL_CALLS["nblib figures"](str(made)) == 0
    before = tree(tmp_path)
    for tool in ("build_book", "nbtool student", "build_book --pdf"):
        refused(capsys, tool, made, "made by nblib figures")
    assert tree(tmp_path) == before


# -- an earlier output of the same tool: replaced; touched by the user: refused -------------------
def fake_render(dest, edition="student"):
    """Stands for Sphinx: a two-file site naming its edition."""
    (Path(dest) / "index.html").write_text(f"<title>{edition}</title>")
    (Path(dest) / "_static").mkdir()
    (Path(dest) / "_static" / "book.css").write_text("body{}")
    return ["00-index.ipynb"]


def test_book_replaces_its_own_earlier_output(tmp_path, monkeypatch):
    monkeypatch.setattr(build_book, "render", fake_render)
    out = tmp_path / "site"
    build_book.build(out, "student")
    first = tree(out)
    build_book.build(out, "instructor")
    assert (out / "index.html").read_text() == "<title>instructor</title>"
    assert tree(out).keys() == first.keys()
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "site"
    ]  # no staging or old folder left beside it
    assert oct(out.stat().st_mode & 0o777) == oct(
        0o777 & ~outdir._umask()
    )  # as mkdir makes it, not 0700


@pytest.mark.parametrize(
    "touch",
    ["add a file", "change a file", "add a folder", "add a link", "break the marker"],
)
def test_an_earlier_output_touched_by_the_user_is_refused(tmp_path, monkeypatch, touch):
    monkeypatch.setattr(build_book, "render", fake_render)
    out = tmp_path / "site"
    build_book.build(out)
    if touch == "add a file":
        (out / "_static" / "my-notes.txt").write_text("mine")
    elif touch == "change a file":
        (out / "index.html").write_text("<title>my edits</title>")
    elif touch == "add a folder":
        (out / "drafts").mkdir()
    elif touch == "add a link":
        (out / "thesis").symlink_to(
            users_folder(tmp_path / "u"), target_is_directory=True
        )
    else:
        (out / outdir.MARKER).write_text("not json")
    before = tree(tmp_path)
    with pytest.raises(outdir.OutDirError, match="--out"):
        build_book.build(out)
    assert tree(tmp_path) == before


def test_an_interrupted_build_loses_nothing(tmp_path, monkeypatch):
    monkeypatch.setattr(build_book, "render", fake_render)
    out = tmp_path / "site"
    build_book.build(out)
    before = tree(tmp_path)

    def interrupted(dest, edition="student"):
        (Path(dest) / "index.html").write_text("half")
        raise KeyboardInterrupt

    monkeypatch.setattr(build_book, "render", interrupted)
    with pytest.raises(KeyboardInterrupt):
        build_book.build(out)
    assert (
        tree(tmp_path) == before
    )  # the earlier site as it was, no half-built folder beside it


def test_a_failing_build_into_a_new_nested_folder_leaves_nothing(tmp_path, monkeypatch):
    def failing(dest, edition="student"):
        raise subprocess.CalledProcessError(2, "sphinx")

    monkeypatch.setattr(build_book, "render", failing)
    with pytest.raises(subprocess.CalledProcessError):
        build_book.build(tmp_path / "a" / "b" / "site")
    assert list(tmp_path.iterdir()) == []


def test_a_failed_swap_puts_the_earlier_output_back(tmp_path, monkeypatch):
    out = outdir.replace_dir(
        tmp_path / "out", "demo", lambda d: (d / "v1").write_text("1")
    )
    before = tree(tmp_path)
    real_rename = os.rename
    calls = []

    def rename(src, dst):  # the second rename (new folder in place) fails
        calls.append((src, dst))
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        real_rename(src, dst)

    monkeypatch.setattr(os, "rename", rename)
    with pytest.raises(outdir.OutDirError, match="No space left"):
        outdir.replace_dir(out, "demo", lambda d: (d / "v2").write_text("2"))
    monkeypatch.undo()
    assert tree(tmp_path) == before


def test_student_copies_replace_an_earlier_set_and_refuse_a_teachers_folder(
    tmp_path, capsys
):
    out = tmp_path / "student"
    assert TOOL_CALLS["nbtool student"](str(out)) == 0
    names = sorted(p.name for p in out.glob("*.ipynb"))
    assert names == sorted(
        p.name for p in (REPO / "notebooks").glob("[0-9][0-9]-*.ipynb")
    )
    copy = json.loads((out / names[1]).read_text(encoding="utf-8"))
    text = "".join("".join(c["source"]) for c in copy["cells"])
    assert (
        "### BEGIN SOLUTION" not in text
        and "BEGIN HIDDEN TESTS" not in text
        and "YOUR CODE HERE" in text
    )
    assert (
        TOOL_CALLS["nbtool student"](str(out)) == 0
    )  # its own earlier output: replaced
    assert sorted(p.name for p in tmp_path.iterdir()) == ["student"]
    # a teacher's folder of notebooks (not made by the tool) is never overwritten
    teacher = tmp_path / "my-course"
    teacher.mkdir()
    (teacher / names[1]).write_text(
        (REPO / "notebooks" / names[1]).read_text(encoding="utf-8"), encoding="utf-8"
    )
    before = tree(teacher)
    refused(capsys, "nbtool student", teacher, "did not make")
    assert tree(teacher) == before


def test_figures_replace_an_earlier_output(tmp_path):
    from nblib.cli import main

    out = tmp_path / "figs"
    for formats in ("png,svg", "png"):
        assert main(FIGURE_ARGS[:-1] + [formats, "--out", str(out)]) == 0
    assert not list(out.glob("*.svg")) and len(list(out.glob("*.png"))) == 4
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figs"]


def test_pdf_options_are_checked_before_anything_is_built(tmp_path, capsys):
    for args, words in (
        (["--pdf", "5x"], "'5x'"),
        (["--pdf", "05", "--site", str(tmp_path)], "not a built book"),
        (["--site", str(tmp_path)], "only used with --pdf"),
    ):
        with pytest.raises(SystemExit) as info:
            build_book.main([*args, "--out", str(tmp_path / "h")])
        err = capsys.readouterr().err.strip()
        assert info.value.code == 2 and len(err.splitlines()) == 1 and words in err, err
    assert list(tmp_path.iterdir()) == []


# -- nbtool: hostile input paths --------------------------------------------------------------------
def hostile_inputs(base):
    (base / "folder").mkdir()
    (base / "text.ipynb").write_text("not a notebook\n")
    (base / "empty.ipynb").write_text("")
    (base / "list.ipynb").write_text("[1, 2, 3]\n")
    (base / "binary.ipynb").write_bytes(bytes(range(256)))
    return [
        (base / "missing.ipynb", "no such file"),
        (base / "folder", "is a folder"),
        (base / "text.ipynb", "not a Jupyter notebook"),
        (base / "empty.ipynb", "not a Jupyter notebook"),
        (base / "list.ipynb", "not a Jupyter notebook"),
        (base / "binary.ipynb", "not a Jupyter notebook"),
    ]


@pytest.mark.parametrize("command", ["execute", "check"])
def test_nbtool_refuses_hostile_notebook_paths(command, tmp_path, capsys):
    cases = hostile_inputs(tmp_path)
    good = REPO / "notebooks" / "00-index.ipynb"
    before = tree(tmp_path)
    for path, words in cases:
        # the good notebook comes first: nothing runs or is written before every path is checked
        with pytest.raises(SystemExit) as info:
            nbtool.main([command, str(good), str(path)])
        err = capsys.readouterr().err.strip()
        assert (
            info.value.code == 2
            and len(err.splitlines()) == 1
            and "Traceback" not in err
        ), err
        assert f"nbtool {command}: error: {path}" in err and words in err, err
    assert tree(tmp_path) == before


def test_nbtool_as_typed_a_missing_notebook(tmp_path):
    proc = run(
        [PY, str(TOOLS / "nbtool.py"), "execute", str(tmp_path / "missing.ipynb")]
    )
    err = proc.stderr.strip()
    assert (
        proc.returncode == 2 and len(err.splitlines()) == 1 and "no such file" in err
    ), err


def test_outdir_doctests():
    failures, tried = doctest.testmod(outdir, optionflags=doctest.ELLIPSIS)
    assert tried >= 5 and failures == 0
    failures, tried = doctest.testmod(build_book, optionflags=doctest.ELLIPSIS)
    assert tried >= 3 and failures == 0


def test_a_failed_build_leaves_what_others_put_in_the_folders_it_made(tmp_path):
    """replace_dir removes a parent folder it made for --out only if that folder is still empty."""
    out = tmp_path / "new" / "deeper" / "site"

    def fill(tmp):
        (tmp / "index.html").write_text("half a book")
        (tmp_path / "new" / "notes.txt").write_text("written by the user meanwhile")
        raise RuntimeError("the build failed")

    with pytest.raises(RuntimeError, match="the build failed"):
        outdir.replace_dir(out, "demo", fill)
    assert (
        tmp_path / "new" / "notes.txt"
    ).read_text() == "written by the user meanwhile"
    assert sorted(p.name for p in (tmp_path / "new").iterdir()) == ["notes.txt"]


def test_a_failed_build_removes_the_empty_folders_it_made(tmp_path):
    out = tmp_path / "new" / "deeper" / "site"

    def fill(tmp):
        raise RuntimeError("the build failed")

    with pytest.raises(RuntimeError):
        outdir.replace_dir(out, "demo", fill)
    assert list(tmp_path.iterdir()) == []


# -- deleting: only what the tool made ---------------------------------------------------------------
def _earlier_output(tmp_path):
    """An output of "demo" with a file at the top and one in a sub-folder."""

    def fill(d):
        (d / "index.html").write_text("v1")
        (d / "pages").mkdir()
        (d / "pages" / "one.html").write_text("one")

    return outdir.replace_dir(tmp_path / "out", "demo", fill)


def test_remove_own_takes_what_the_marker_lists_and_nothing_else(tmp_path):
    out = _earlier_output(tmp_path)
    users = users_folder(tmp_path / "u")
    before = tree(users)
    (out / "pages" / "mine.txt").write_text("added by the user")
    (out / "index.html").write_text("changed by the user")
    (out / "link").symlink_to(users, target_is_directory=True)
    (
        out / "empty"
    ).mkdir()  # a folder of the user's, even an empty one, stays and is reported
    left = outdir.remove_own(out, "demo")
    assert left == ["empty", "index.html", "link", "pages/mine.txt"]
    assert (
        sorted(p.relative_to(out).as_posix() for p in out.rglob("*"))
        == [
            "empty",
            "index.html",
            "link",
            "pages",
            "pages/mine.txt",
        ]
    )  # the listed, unchanged file and the marker are gone; the folder holding the user's file stays
    assert (out / "index.html").read_text() == "changed by the user"
    assert tree(users) == before  # the link's target was not entered


def test_remove_own_never_reaches_outside_whatever_the_marker_says(tmp_path):
    out = _earlier_output(tmp_path)
    outside = tmp_path / "thesis.tex"
    outside.write_text("keep")
    record = json.loads((out / outdir.MARKER).read_text())
    meta = [outside.stat().st_size, hashlib.sha256(outside.read_bytes()).hexdigest()]
    record["files"]["../thesis.tex"] = (
        meta  # a marker edited to list a file beside the output
    )
    record["dirs"].append("..")
    (out / outdir.MARKER).write_text(json.dumps(record))
    assert outdir.remove_own(out, "demo") == []
    assert outside.read_text() == "keep" and not out.exists()


@pytest.mark.parametrize("marker", ["another tool", "unreadable", "missing"])
def test_remove_own_leaves_a_folder_without_its_marker_whole(tmp_path, marker):
    out = _earlier_output(tmp_path)
    if marker == "another tool":
        record = json.loads((out / outdir.MARKER).read_text())
        (out / outdir.MARKER).write_text(json.dumps({**record, "tool": "build_book"}))
    elif marker == "unreadable":
        (out / outdir.MARKER).write_text("not json")
    else:
        (out / outdir.MARKER).unlink()
    before = tree(out)
    assert outdir.remove_own(out, "demo")  # what stayed: everything
    assert tree(out) == before


def test_a_file_put_into_the_earlier_output_during_the_swap_is_kept(
    tmp_path, monkeypatch
):
    # the earlier output is checked just before the swap; a file written between that check and the
    # rename that sets it aside must survive its removal (it was rmtree'd as a whole)
    out = _earlier_output(tmp_path)
    real_rename = os.rename

    def rename(src, dst):
        if Path(src) == out and "-old-" in Path(dst).name:
            (out / "pages" / "notes.txt").write_text("written by the user just now")
        real_rename(src, dst)

    monkeypatch.setattr(os, "rename", rename)
    with pytest.warns(
        UserWarning, match=r"kept .*1 entry \(pages/notes.txt\) that demo did not make"
    ):
        outdir.replace_dir(out, "demo", lambda d: (d / "index.html").write_text("v2"))
    monkeypatch.undo()
    assert (out / "index.html").read_text() == "v2"
    (aside,) = [p for p in tmp_path.iterdir() if "-old-" in p.name]
    assert sorted(p.relative_to(aside).as_posix() for p in aside.rglob("*")) == [
        "pages",
        "pages/notes.txt",
    ]
    assert (aside / "pages" / "notes.txt").read_text() == "written by the user just now"


def test_a_failed_build_does_not_remove_a_folder_swapped_in_for_its_temporary_one(
    tmp_path,
):
    # fill fails after its temporary folder was replaced by another one (a rename race): the
    # cleanup removes only the very folder mkdtemp made, so the other one stays
    out = tmp_path / "site"
    theirs = users_folder(tmp_path / "u")
    before = tree(theirs)

    def fill(tmp):
        tmp.rename(tmp_path / "moved-away")
        theirs.rename(tmp)  # someone else's folder now has the temporary folder's name
        raise RuntimeError("the build failed")

    with pytest.raises(RuntimeError, match="the build failed"):
        outdir.replace_dir(out, "demo", fill)
    (swapped,) = [p for p in tmp_path.iterdir() if "-new-" in p.name]
    assert tree(swapped) == before


# -- the benchmark tools: a developer's --out and --json follow the same rules ------------------------
BENCH = REPO / "benchmarks"


def test_bench_run_refuses_a_users_folder_before_running_anything(tmp_path):
    """``benchmarks/run.py --out`` is checked before a run of many minutes: one line, status 2, nothing run."""
    user = users_folder(tmp_path)
    afile = tmp_path / "notes.txt"
    afile.write_text("my notes\n")
    before = tree(tmp_path)
    for out, words in [
        (user, ["main.tex", "did not"]),
        (afile, ["not a folder"]),
        (BENCH, ["source"]),
        (REPO, ["source"]),
    ]:
        proc = run([PY, str(BENCH / "run.py"), "--only", "sea", "--out", str(out)])
        err = proc.stderr.strip()
        assert proc.returncode == 2 and len(err.splitlines()) == 1, (out, err)
        assert all(w in err for w in ("--out", *words)), err
        assert "[sea]" not in proc.stdout, f"{out}: the run started: {proc.stdout}"
        assert tree(tmp_path) == before


def test_bench_run_replaces_its_own_output_and_no_one_elses(tmp_path):
    """Two runs into one new folder: the second replaces the first; a user's file added stops the third."""
    out = tmp_path / "bench"
    cmd = [PY, str(BENCH / "run.py"), "--only", "sea", "--no-commit-copy"]
    cmd += ["--out", str(out)]
    committed = tree(BENCH, skip=("__pycache__", "results"))
    for _ in range(2):
        proc = run(cmd)
        assert proc.returncode == 0, proc.stderr
        # --only sea: its table and no grid plot
        assert sorted(p.name for p in out.iterdir()) == [".nblib-build", "latest.md"]
        assert "sea" in (out / "latest.md").read_text(encoding="utf-8")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bench"]  # nothing left aside
    assert tree(BENCH, skip=("__pycache__", "results")) == committed  # --no-commit-copy
    (out / "mine.txt").write_text("a note of mine\n")
    before = tree(tmp_path)
    proc = run(cmd)
    err = proc.stderr.strip()
    assert proc.returncode == 2 and len(err.splitlines()) == 1, err
    assert "mine.txt" in err and "[sea]" not in proc.stdout
    assert tree(tmp_path) == before


def _interaction():
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "bench_interaction", BENCH / "interaction.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_bench_interaction_writes_only_its_own_files(tmp_path, capsys):
    """``interaction.py --json/--profile FILE``: new, or a file it wrote (JSON with its name); else refused."""
    interaction = _interaction()
    own = tmp_path / "own.json"
    interaction.write_json(str(own), {"rows": []})
    assert interaction.writable(str(own), "--json") == str(own)
    assert interaction.writable(str(tmp_path / "new.json"), "--json")
    theirs = tmp_path / "results.json"
    theirs.write_text('{"rows": [1, 2, 3]}')  # JSON, but not this tool's
    thesis = tmp_path / "thesis.tex"
    thesis.write_text("three years of work\n")
    link = tmp_path / "link.json"
    link.symlink_to(own)
    before = tree(tmp_path)
    for path, words in [
        (theirs, ["not written by"]),
        (thesis, ["not written by"]),
        (link, ["link"]),
        (tmp_path, ["folder"]),
        (tmp_path / "missing" / "x.json", ["does not exist"]),
    ]:
        capsys.readouterr()
        with pytest.raises(SystemExit) as info:
            interaction.writable(str(path), "--profile")
        err = capsys.readouterr().err.strip()
        assert info.value.code == 2 and len(err.splitlines()) == 1, err
        assert all(w in err for w in ("--profile", str(path), *words)), err
    assert tree(tmp_path) == before
    proc = run([PY, str(BENCH / "interaction.py"), "--kernel", "--json", str(thesis)])
    assert proc.returncode == 2 and "not written by" in proc.stderr, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and proc.stdout == ""
    assert tree(tmp_path) == before


def test_a_failed_build_never_follows_a_link_its_temporary_folder_holds(tmp_path):
    """fill fails after putting, in its temporary folder, links to a user's folder and file (and a
    sub-folder holding one): the cleanup unlinks the links and reaches nothing through them. While
    fill runs the folder is mkdtemp's private 0700, so no other user can have put anything there."""
    out = tmp_path / "site"
    theirs = users_folder(tmp_path / "u")
    before = tree(theirs)
    modes = []

    def fill(tmp):
        modes.append(tmp.stat().st_mode & 0o777)
        (tmp / "to-thesis").symlink_to(theirs, target_is_directory=True)
        (tmp / "sub" / "deeper").mkdir(parents=True)
        (tmp / "sub" / "deeper" / "to-main").symlink_to(theirs / "main.tex")
        (tmp / "sub" / "made.txt").write_text("made by the build\n")
        raise RuntimeError("the build failed")

    with pytest.raises(RuntimeError):
        outdir.replace_dir(out, "demo", fill)
    assert modes == [0o700]
    assert tree(theirs) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "u"
    ]  # the temporary folder went


def test_a_successful_build_is_readable_by_others(tmp_path):
    """The private 0700 of the build is lifted when the output goes in place (a web server reads it)."""
    out = outdir.replace_dir(tmp_path / "site", "demo", lambda d: None)
    assert out.stat().st_mode & 0o777 == 0o777 & ~outdir._umask()
