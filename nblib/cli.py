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
every tool of the repository that writes a folder: ``nblib._outdir``.)

Examples
--------
>>> parser = build_parser()
>>> args = parser.parse_args(["figures", "--out", "figs", "--dpi", "100"])
>>> args.variant, args.dpi, args.grid, args.formats
('printed-y', 100, 41, 'png,svg')
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Literal

from . import _checks, _outdir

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
    net = paper_example(variant)
    surface = NBSplineSurface(net, **EXAMPLE_ORDERS)
    metadata = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}

    def fill(staging: Path) -> None:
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

    folder = _outdir.replace_dir(out, OUT_TOOL, fill)
    return [folder / name for name in names]


OUT_TOOL = "nblib figures"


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
