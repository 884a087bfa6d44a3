"""Command line: ``python -m nblib figures --out DIR``.

Writes the paper's Figures 1–4 for the worked example (section 4: the 4 x 4
net, orders 4 and 3, clamped knots) as PNG and SVG, and the example net as
CSV and JSON, into ``DIR``.  The output is deterministic: two runs with the
same options and library versions give byte-identical files (fixed SVG hash
salt, no dates or software stamps in the metadata, fixed figure size).

``DIR`` is never a user's folder: it must be new, empty or an earlier output
of this command (recorded in the marker file ``.nblib-build``, which lists
every file written with its size and SHA-256), never a file or a symbolic
link, never the package's own folder or the checkout holding it, ``$HOME`` or
``/``.  The files are written into a temporary folder beside ``DIR`` and
swapped in, so a failed run leaves ``DIR`` as it was.  (The same rules as
``tools/_outdir.py`` in the repository, whose tools the installed package
cannot import.)

Examples
--------
>>> parser = build_parser()
>>> args = parser.parse_args(["figures", "--out", "figs", "--dpi", "100"])
>>> args.variant, args.dpi, args.grid, args.formats
('printed-y', 100, 41, 'png,svg')
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import secrets
import shutil
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Literal

from . import _checks

FIGURE_NAMES = {
    1: "figure-1-truth",
    2: "figure-2-falsity",
    3: "figure-3-indeterminacy",
    4: "figure-4-all",
}
FORMATS = ("png", "svg")
VARIANTS = ("printed-y", "printed-label")

DESCRIPTION = """\
Reproduce the worked example of the NB-sSA paper from the command line.

  figures   write Figures 1-4 (truth, falsity, indeterminacy, all three) of the
            worked example as PNG and SVG, and the example's control net as
            example-net.csv and example-net.json, into --out.
"""

FIGURES_EPILOG = """\
files written (in DIR):
  figure-1-truth.{png,svg}          Figure 1, truth membership surface
  figure-2-falsity.{png,svg}        Figure 2, falsity membership surface
  figure-3-indeterminacy.{png,svg}  Figure 3, indeterminacy membership surface
  figure-4-all.{png,svg}            Figure 4, all three (truth green, falsity red,
                                    indeterminacy blue)
  example-net.csv                   one row per control point: i, j, x, y, truth,
                                    indeterminacy, falsity and a *_source column per
                                    field (printed / corrected / reconstructed)
  example-net.json                  the same net, nblib.ControlNet JSON (bit-exact)

The surface has orders order_u = 4, order_w = 3 with clamped knots, as in the
paper's section 4. Output is deterministic: running twice gives identical bytes.

example:
  python -m nblib figures --out figures-out --variant printed-label --dpi 200
"""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``python -m nblib``."""
    parser = argparse.ArgumentParser(
        prog="python -m nblib",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    fig = sub.add_parser(
        "figures",
        help="write Figures 1-4 (PNG, SVG) and the example net (CSV, JSON)",
        description="Write Figures 1-4 of the worked example and its control net.",
        epilog=FIGURES_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    fig.add_argument(
        "--out",
        required=True,
        metavar="DIR",
        help="output folder: new, empty or an earlier output of this command (replaced); "
        "created if missing",
    )
    fig.add_argument(
        "--variant",
        choices=VARIANTS,
        default="printed-y",
        help="reading of the damaged third block of the printed net: 'printed-y' puts it at its "
        "printed y = -16 (column j = 3), 'printed-label' at its label j = 2 (y = -6); "
        "default %(default)s",
    )
    fig.add_argument(
        "--dpi",
        type=int,
        default=150,
        help="resolution of the PNG files (default %(default)s)",
    )
    fig.add_argument(
        "--grid",
        type=int,
        default=41,
        help="surface grid: points per parameter direction (default %(default)s)",
    )
    fig.add_argument(
        "--formats",
        default="png,svg",
        help="comma-separated image formats from png, svg (default %(default)s)",
    )
    return parser


def _formats(text: str) -> tuple[str, ...]:
    items = [f.strip().lower() for f in text.split(",") if f.strip()]
    bad = [f for f in items if f not in FORMATS]
    if bad or not items:
        raise ValueError(
            f"--formats {text!r}; expected a comma-separated list from {', '.join(FORMATS)}"
        )
    return tuple(dict.fromkeys(items))


def write_figures(
    out: str | os.PathLike[str],
    variant: Literal["printed-y", "printed-label"] = "printed-y",
    dpi: int = 150,
    grid: int = 41,
    formats: Sequence[str] = FORMATS,
) -> list[Path]:
    """Write Figures 1–4 and the example net into ``out``; return the paths written.

    Parameters
    ----------
    out : str or Path
        Output folder: new (created), empty, or an earlier output of this
        function (then replaced).
    variant : {"printed-y", "printed-label"}
        Passed to :func:`nblib.paper_example`.
    dpi : int
        PNG resolution.
    grid : int
        Points per parameter direction of the surface grid (at least 2).
    formats : sequence of {"png", "svg"}

    Returns
    -------
    list of Path

    Raises
    ------
    ValueError
        Bad options, or an ``out`` that must not be written: an existing
        file, a symbolic link, a path below a file, a folder that is not
        writable, a folder holding anything this function did not write (or
        that was changed since), the package's own folder, its checkout,
        ``$HOME`` or ``/``.  Nothing is changed: the files are written into a
        temporary folder beside ``out``, which replaces ``out`` only when all
        of them are complete.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .examples import EXAMPLE_ORDERS, paper_example
    from .plot import paper_figure
    from .surface import NBSplineSurface

    dpi = _checks.integer(dpi, "dpi", minimum=10, maximum=2000)
    grid = _checks.integer(grid, "grid", minimum=2, maximum=1000)
    _checks.choice(variant, "variant", VARIANTS)
    formats = tuple(_checks.choice(f, "formats", FORMATS) for f in formats)
    names = [f"{name}.{fmt}" for name in FIGURE_NAMES.values() for fmt in formats]
    names += ["example-net.csv", "example-net.json"]
    out, created = _prepare_out(out)
    net = paper_example(variant)
    surface = NBSplineSurface(net, **EXAMPLE_ORDERS)
    metadata = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}
    staging = old = None
    try:
        staging = Path(
            tempfile.mkdtemp(prefix=f".{out.name}.nblib-figures-new-", dir=out.parent)
        )
        mask = os.umask(0o022)
        os.umask(mask)
        os.chmod(
            staging, 0o777 & ~mask
        )  # a folder as mkdir makes it, not mkdtemp's 0700
        with matplotlib.rc_context(
            {"svg.hashsalt": "nblib-figures", "svg.fonttype": "path"}
        ):
            for number, name in FIGURE_NAMES.items():
                ax = paper_figure(number, surface, n=grid)
                try:
                    for fmt in formats:
                        ax.figure.savefig(
                            staging / f"{name}.{fmt}",
                            format=fmt,
                            dpi=dpi,
                            metadata=metadata[fmt],
                        )
                finally:
                    plt.close(ax.figure)
        for name, text in (
            ("example-net.csv", net.to_csv()),
            ("example-net.json", net.to_json() + "\n"),
        ):
            (staging / name).write_text(text, encoding="utf-8", newline="\n")
        record = {"tool": OUT_TOOL, "dirs": [], "files": _inventory(staging)}
        (staging / OUT_MARKER).write_text(
            json.dumps(record, indent=0, sort_keys=True) + "\n", encoding="utf-8"
        )
        _check_out(out)  # nothing of the user's appeared there meanwhile
        if out.exists():  # every file is complete: swap the folders
            old = out.parent / f".{out.name}.nblib-figures-old-{secrets.token_hex(4)}"
            os.rename(out, old)
        os.rename(staging, out)
        staging = None
    except BaseException as exc:
        if old is not None and old.exists() and not out.exists():
            os.rename(old, out)
            old = None
        if staging is not None:
            shutil.rmtree(staging, ignore_errors=True)
        for directory in reversed(created):
            shutil.rmtree(directory, ignore_errors=True)
        if isinstance(exc, OSError):
            raise ValueError(
                f"--out {str(out)!r}: cannot write: {exc.strerror or exc}"
            ) from None
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
    return [out / name for name in names]


OUT_MARKER = ".nblib-build"
OUT_TOOL = "nblib figures"


def _inventory(folder: Path) -> dict[str, list[int | str]]:
    """``{name: [size, sha256]}`` of the files in ``folder`` (flat; a link or sub-folder is listed as foreign)."""
    files: dict[str, list[int | str]] = {}
    for path in sorted(folder.iterdir()):
        if path.name == OUT_MARKER:
            continue
        if path.is_symlink() or not path.is_file():
            files[path.name] = [-1, "not a file"]
        else:
            files[path.name] = [
                path.stat().st_size,
                hashlib.sha256(path.read_bytes()).hexdigest(),
            ]
    return files


def _protected() -> tuple[list[Path], list[Path]]:
    """``(folders never written nor contained, folders never written into)``."""
    package = Path(__file__).resolve().parent
    sources = [package]
    if (
        package.parent / "pyproject.toml"
    ).exists():  # a checkout: the repository and its sources
        sources += [
            package.parent / n for n in ("notebooks", "tools", "tests", "book", ".git")
        ]
        never = [package.parent]
    else:
        never = []
    return [p.resolve() for p in never + sources + [Path.home(), Path("/")]], [
        p.resolve() for p in sources
    ]


def _check_out(out: Path) -> None:
    """Refuse (ValueError) an ``out`` this command must not write; nothing is changed."""
    protected, sources = _protected()
    for folder in protected:
        if out == folder:
            raise ValueError(
                f"--out {str(out)!r} is a source or home folder; expected a new folder such as "
                f"figures-out/"
            )
        if folder != Path("/") and folder.is_relative_to(out):
            raise ValueError(
                f"--out {str(out)!r} contains {folder}; expected a new folder of its own"
            )
    for folder in sources:
        if out.is_relative_to(folder):
            raise ValueError(
                f"--out {str(out)!r} is inside the sources ({folder}); expected a folder outside them"
            )
    if not out.is_dir():
        return
    entries = sorted(p.name for p in out.iterdir())
    if not entries:
        return
    foreign = [e for e in entries if e != OUT_MARKER]
    marker = out / OUT_MARKER
    if OUT_MARKER not in entries or marker.is_symlink() or not marker.is_file():
        shown = ", ".join(foreign[:3]) + (", ..." if len(foreign) > 3 else "")
        raise ValueError(
            f"--out {str(out)!r} holds {len(foreign)} entr{'y' if len(foreign) == 1 else 'ies'} "
            f"({shown}) that {OUT_TOOL} did not write; choose a new or empty folder"
        )
    try:
        record = json.loads(marker.read_text(encoding="utf-8"))
        made_by, files = record["tool"], record["files"]
    except (ValueError, KeyError, TypeError, OSError):
        raise ValueError(
            f"--out {str(out)!r}: its {OUT_MARKER} is unreadable; choose a new or empty folder"
        ) from None
    if made_by != OUT_TOOL:
        raise ValueError(
            f"--out {str(out)!r} was made by {made_by}, not by {OUT_TOOL}; choose another folder"
        )
    changed = sorted(
        name for name, meta in _inventory(out).items() if files.get(name) != meta
    )
    if changed:
        shown = ", ".join(changed[:3]) + (", ..." if len(changed) > 3 else "")
        raise ValueError(
            f"--out {str(out)!r} holds {len(changed)} entr{'y' if len(changed) == 1 else 'ies'} "
            f"({shown}) added or changed since {OUT_TOOL} wrote it; choose another folder"
        )


def _prepare_out(out: object) -> tuple[Path, list[Path]]:
    """``(out as a resolved Path, folders created)``; a clear ValueError when ``out`` cannot be used."""
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(f"out must be a path (str or Path), got {type(out).__name__}")
    text = os.fspath(out)
    if text.strip() == "":
        raise ValueError("--out is empty; expected a directory")
    plain = Path(text.rstrip("/") or "/")
    if plain.is_symlink():
        raise ValueError(
            f"--out {text!r} is a symbolic link; give the real folder (a link is never followed)"
        )
    if plain.exists() and not plain.is_dir():
        raise ValueError(f"--out {text!r} exists and is not a directory")
    missing = []
    parent = plain
    while not parent.exists():
        missing.append(parent)
        parent = parent.parent
    if not parent.is_dir():
        raise ValueError(
            f"--out {text!r} is below {str(parent)!r}, which is a file, not a directory"
        )
    if not os.access(parent, os.W_OK | os.X_OK):
        raise ValueError(
            f"--out {text!r}: the directory {str(parent)!r} is not writable"
        )
    resolved = plain.resolve()
    _check_out(resolved)
    created = []
    try:
        for directory in reversed(
            missing[1:]
        ):  # the parents; out itself comes by the swap
            directory.mkdir()
            created.append(directory)
    except OSError as exc:
        for directory in reversed(created):
            shutil.rmtree(directory, ignore_errors=True)
        raise ValueError(
            f"--out {text!r}: cannot create the directory: {exc.strerror or exc}"
        ) from None
    return resolved, created


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``python -m nblib``; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command == "figures":
        try:
            formats = _formats(args.formats)
            written = write_figures(
                args.out, args.variant, args.dpi, args.grid, formats
            )
        except (TypeError, ValueError) as exc:
            parser.exit(2, f"python -m nblib figures: error: {exc}\n")
        for path in written:
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
