#!/usr/bin/env python
"""Lay out an nbgrader course directory from the chapters (``make course``).

Usage::

    python tools/course.py --out course                 # every chapter 01-16
    python tools/course.py --out course 01 05          # some chapters

Writes ``<out>/nbgrader_config.py`` (a copy of ``tools/nbgrader_config.py``)
and ``<out>/source/<NN-name>/<NN-name>.ipynb`` for each chapter: one
assignment per chapter, named after its notebook.  Then, from ``<out>``::

    nbgrader db student add alice
    nbgrader generate_assignment 01-neutrosophic-sets      # -> release/ (what students get)
    nbgrader autograde 01-neutrosophic-sets                # submitted/<student>/<assignment>/
    nbgrader generate_feedback 01-neutrosophic-sets
    nbgrader export                                        # grades.csv

The tool writes only what it made: a new folder, or one it made before (it
carries ``.nblib-course``); an existing folder with other content is refused.
Inside a course it made, it rewrites ``nbgrader_config.py`` and the source
notebooks it lays out, and leaves everything else alone (release/,
submitted/, the gradebook, other assignments).
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
CONFIG = Path(__file__).resolve().parent / "nbgrader_config.py"
MARKER = ".nblib-course"


def chapters(numbers=None):
    """The chapter notebooks (01-16; 00 is the index and has no exercises), optionally only some numbers."""
    found = sorted(
        p for p in NOTEBOOKS.glob("[0-9][0-9]-*.ipynb") if not p.name.startswith("00-")
    )
    if numbers:
        wanted = {f"{int(n):02d}" for n in numbers}
        unknown = wanted - {p.name[:2] for p in found}
        if unknown:
            raise SystemExit(
                f"course.py: no chapter numbered {sorted(unknown)}; chapters are "
                f"{found[0].name[:2]}..{found[-1].name[:2]}"
            )
        found = [p for p in found if p.name[:2] in wanted]
    return found


def build(out, numbers=None):
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise SystemExit(
            f"course.py: --out {out} is a file, not a folder; nothing written"
        )
    if out.is_symlink():
        raise SystemExit(
            f"course.py: --out {out} is a symbolic link; give a real folder; nothing written"
        )
    where = out.resolve()
    if (
        where in (ROOT, NOTEBOOKS)
        or NOTEBOOKS in where.parents
        or (ROOT / "tools") in [where, *where.parents]
    ):
        raise SystemExit(
            f"course.py: --out {out} is inside the sources; nothing written"
        )
    if out.is_dir() and any(out.iterdir()) and not (out / MARKER).exists():
        raise SystemExit(
            f"course.py: {out}/ exists and was not made by this tool (no {MARKER}); "
            "give a new or empty folder; nothing written"
        )
    paths = chapters(numbers)
    out.mkdir(parents=True, exist_ok=True)
    (out / MARKER).write_text(
        "made by tools/course.py; safe to rewrite nbgrader_config.py and source/ notebooks\n"
    )
    shutil.copyfile(CONFIG, out / "nbgrader_config.py")
    for path in paths:
        folder = out / "source" / path.stem
        folder.mkdir(parents=True, exist_ok=True)
        nb = nbformat.read(path, as_version=4)
        nb.metadata.pop("widgets", None)
        nbformat.write(nb, folder / path.name)
    print(
        f"course with {len(paths)} assignment(s) in {out}/ (cd {out} && nbgrader generate_assignment {paths[0].stem})"
    )
    return [p.stem for p in paths]


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--out", default="course", help="the course directory (default: course)"
    )
    parser.add_argument("chapters", nargs="*", help="chapter numbers (default: all)")
    args = parser.parse_args(argv)
    build(args.out, args.chapters)
    return 0


if __name__ == "__main__":
    sys.exit(main())
