"""``python -m nblib figures``: files, round trip of the example net, byte-identical reruns.

The command runs in a subprocess (as a user would run it), twice into two
directories; the expected net is :func:`nblib.paper_example`, whose values
come from the paper's printed tuples (tested in the example's own tests).
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from nblib import ControlNet, paper_example

FIGURES = (
    "figure-1-truth",
    "figure-2-falsity",
    "figure-3-indeterminacy",
    "figure-4-all",
)
DATA = ("example-net.csv", "example-net.json")


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", "nblib", *args],
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("figures")
    dirs = [base / "first", base / "second"]
    for d in dirs:
        proc = run("figures", "--out", str(d), "--dpi", "60", "--grid", "15")
        assert proc.returncode == 0, proc.stderr
    return dirs, proc.stdout


def expected_files():
    return sorted(
        [f"{name}.{fmt}" for name in FIGURES for fmt in ("png", "svg")] + list(DATA)
    )


def test_writes_every_file(two_runs):
    (first, _), stdout = two_runs
    assert sorted(p.name for p in first.iterdir()) == sorted(
        [".nblib-build", *expected_files()]
    )
    marker = json.loads(
        (first / ".nblib-build").read_text(encoding="utf-8")
    )  # what it made, for the next run
    assert (
        marker["tool"] == "nblib figures"
        and sorted(marker["files"]) == expected_files()
    )
    assert len(stdout.splitlines()) == len(
        expected_files()
    )  # one line per file written
    for name in FIGURES:
        assert (first / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert (
            (first / f"{name}.svg")
            .read_text(encoding="utf-8")
            .lstrip()
            .startswith("<?xml")
        )


def test_net_files_read_back_equal_to_the_example(two_runs):
    (first, _), _ = two_runs
    net = paper_example()
    assert (
        ControlNet.from_csv((first / "example-net.csv").read_text(encoding="utf-8"))
        == net
    )
    assert (
        ControlNet.from_json((first / "example-net.json").read_text(encoding="utf-8"))
        == net
    )
    doc = json.loads((first / "example-net.json").read_text(encoding="utf-8"))
    assert (
        doc["truth"][0][0] == 0.4
        and doc["falsity"][0][0] == 0.7
        and doc["indeterminacy"][0][0] == 0.2
    )


def test_two_runs_are_byte_identical(two_runs):
    (first, second), _ = two_runs
    for name in expected_files():
        assert (first / name).read_bytes() == (second / name).read_bytes(), name


def test_no_dates_or_versions_in_the_images(two_runs):
    (first, _), _ = two_runs
    svg = (first / "figure-1-truth.svg").read_text(encoding="utf-8")
    assert "<dc:date>" not in svg and "Matplotlib v" not in svg
    assert b"Software" not in (first / "figure-1-truth.png").read_bytes()


def test_variant_printed_label(tmp_path):
    proc = run(
        "figures",
        "--out",
        str(tmp_path),
        "--variant",
        "printed-label",
        "--formats",
        "png",
        "--dpi",
        "40",
        "--grid",
        "5",
    )
    assert proc.returncode == 0, proc.stderr
    net = ControlNet.from_json(
        (tmp_path / "example-net.json").read_text(encoding="utf-8")
    )
    assert net == paper_example("printed-label") and net != paper_example("printed-y")
    assert not list(tmp_path.glob("*.svg"))


def test_help_explains_the_options():
    proc = run("figures", "--help")
    assert proc.returncode == 0
    for option in (
        "--out",
        "--variant",
        "printed-y",
        "printed-label",
        "--dpi",
        "--grid",
        "--formats",
    ):
        assert option in proc.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (("--variant", "printed-x"), "invalid choice"),
        (("--formats", "gif"), "--formats 'gif'"),
        (("--grid", "1"), "grid = 1"),
    ],
)
def test_bad_options_are_refused_in_words(tmp_path, args, message):
    proc = run("figures", "--out", str(tmp_path / "x"), *args)
    assert proc.returncode == 2
    assert message in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "x").exists()  # nothing made for a refused command


# -- --out that cannot be used: one line on stderr, exit status 2, nothing half-written ----------
def _main_error(capsys, *args):
    from nblib.cli import main

    with pytest.raises(SystemExit) as info:
        main(["figures", *args, "--dpi", "20", "--grid", "3", "--formats", "png"])
    err = capsys.readouterr().err
    assert info.value.code == 2
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
    return err


def test_out_is_an_existing_file(tmp_path, capsys):
    target = tmp_path / "taken"
    target.write_text("keep me")
    err = _main_error(capsys, "--out", str(target))
    assert "exists and is not a folder" in err
    assert target.read_text() == "keep me"


@pytest.mark.parametrize("below", ["sub", "sub/deeper"])
def test_out_below_a_file(tmp_path, capsys, below):
    (tmp_path / "file").write_text("x")
    err = _main_error(capsys, "--out", str(tmp_path / "file" / below))
    assert "which is a file, not a folder" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_out_in_an_unwritable_directory(tmp_path, capsys, monkeypatch):
    import os

    real_access = os.access
    monkeypatch.setattr(
        os,
        "access",
        lambda p, mode: False if str(p) == str(tmp_path) else real_access(p, mode),
    )
    err = _main_error(capsys, "--out", str(tmp_path / "new"))
    assert "is not writable" in err
    assert not list(tmp_path.iterdir())


def test_a_write_failing_midway_leaves_nothing(tmp_path, capsys, monkeypatch):
    import matplotlib.figure

    calls = []

    def failing_savefig(self, path, **kwargs):
        calls.append(path)
        if len(calls) == 3:
            raise PermissionError(13, "Permission denied")
        open(path, "wb").close()

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", failing_savefig)
    err = _main_error(capsys, "--out", str(tmp_path / "a" / "b"))
    assert "cannot write" in err and "Permission denied" in err
    assert len(calls) == 3 and not list(
        tmp_path.iterdir()
    )  # the directories it made are gone too


def test_a_directory_in_the_way_of_a_file(tmp_path, capsys):
    (tmp_path / "figure-1-truth.png").mkdir()
    err = _main_error(capsys, "--out", str(tmp_path))
    assert "holds 1 entry (figure-1-truth.png) that nblib figures did not make" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figure-1-truth.png"]


def test_a_users_file_of_the_same_name_is_not_overwritten(tmp_path, capsys):
    (tmp_path / "example-net.csv").write_text("my own net")
    err = _main_error(capsys, "--out", str(tmp_path))
    assert "example-net.csv" in err and "did not make" in err
    assert [p.name for p in tmp_path.iterdir()] == ["example-net.csv"]
    assert (tmp_path / "example-net.csv").read_text() == "my own net"


def test_a_second_run_replaces_the_first(tmp_path, capsys):
    from nblib.cli import main

    out = tmp_path / "figs"
    common = ["--dpi", "20", "--grid", "3"]
    assert main(["figures", "--out", str(out), *common, "--formats", "png,svg"]) == 0
    assert main(["figures", "--out", str(out), *common, "--formats", "png"]) == 0
    assert not list(out.glob("*.svg"))  # the earlier output was replaced, not merged
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "figs"
    ]  # no staging folder left beside it
