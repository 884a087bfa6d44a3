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
carries ``.nblib-course``); an existing folder with other content is refused,
and so are the sources, ``$HOME`` and ``/`` (the rules of ``nblib._outdir``).
Inside a course it made, it rewrites ``nbgrader_config.py`` and the source
notebooks it lays out -- each only if it is still what the tool wrote last
time (the marker keeps every such file's SHA-256): a config or a notebook the
instructor edited is never overwritten, the run stops and names it, and
nothing is written.  It leaves everything else alone (release/, submitted/,
the gradebook, other assignments).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

import nbformat

from nblib import _outdir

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
    for source in _outdir._sources(
        ROOT
    ):  # the package and every source folder of the checkout
        if where.is_relative_to(source):
            raise SystemExit(
                f"course.py: --out {out} is inside the sources; nothing written"
            )
    for protected in _outdir._protected(ROOT):
        if where == protected or (
            protected != Path("/") and protected.is_relative_to(where)
        ):
            raise SystemExit(
                f"course.py: --out {out} is or contains {protected}; give a folder of its own; "
                "nothing written"
            )
    if out.is_dir() and any(out.iterdir()) and not (out / MARKER).exists():
        raise SystemExit(
            f"course.py: {out}/ exists and was not made by this tool (no {MARKER}); "
            "give a new or empty folder; nothing written"
        )
    paths = chapters(numbers)
    wrote = _written(out)
    planned = {"nbgrader_config.py": CONFIG.read_bytes()}
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        nb.metadata.pop("widgets", None)
        planned[f"source/{path.stem}/{path.name}"] = nbformat.writes(nb).encode()
    # every file is checked before any is written: one the instructor changed stops the run
    changed = []
    for rel, data in planned.items():
        target = out / rel
        parents = [
            out / Path(rel).parents[k] for k in range(len(Path(rel).parents) - 1)
        ]
        if any(p.is_symlink() or (p.exists() and not p.is_dir()) for p in parents) or (
            target.is_symlink() or (target.exists() and not target.is_file())
        ):
            changed.append(rel)
        elif target.exists():
            now = _sha256(target.read_bytes())
            if now not in (wrote.get(rel), _sha256(data)):
                changed.append(rel)
    if changed:
        shown = ", ".join(changed[:3]) + (", ..." if len(changed) > 3 else "")
        raise SystemExit(
            f"course.py: {out}/ holds {len(changed)} file(s) changed since this tool wrote them "
            f"({shown}); they are never overwritten: move them away first; nothing written"
        )
    out.mkdir(parents=True, exist_ok=True)
    for rel, data in planned.items():
        (out / rel).parent.mkdir(parents=True, exist_ok=True)
        (out / rel).write_bytes(data)
        wrote[rel] = _sha256(data)
    (out / MARKER).write_text(
        json.dumps(
            {"tool": "tools/course.py", "files": wrote}, indent=0, sort_keys=True
        )
        + "\n"
    )
    print(
        f"course with {len(paths)} assignment(s) in {out}/ (cd {out} && nbgrader generate_assignment {paths[0].stem})"
    )
    return [p.stem for p in paths]


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _written(out):
    """``{relpath: sha256}`` of the files this tool wrote into ``out`` last time (from its marker).

    A marker of the tool's first versions (plain text, no hashes) gives ``{}``:
    then only files identical to what would be written now count as its own.
    """
    marker = out / MARKER
    if marker.is_symlink() or not marker.is_file():
        return {}
    try:
        record = json.loads(marker.read_text(encoding="utf-8"))
        return {str(k): str(v) for k, v in record["files"].items()}
    except (ValueError, KeyError, TypeError, AttributeError, OSError):
        return {}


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
