"""Benchmark: the first live view of a notebook in a fresh kernel, against the same cell run again.

Run from the repository root::

    .venv/bin/python benchmarks/first_view.py              # notebooks 09, 13, 14 and 15
    .venv/bin/python benchmarks/first_view.py --only 13,14

A student who opens a chapter and runs it waits for its first explorer once per kernel. For each
notebook this starts a fresh kernel (as Run All does), runs the code cells before the first cell
that builds an explorer, then times that cell (**first**) and the same cell again in the same
kernel (**again**, the baseline: everything imported, the same work redone). Printed per notebook:
both wall times, their ratio, and the modules the first run imported that a slow import chain is
known for (``rfc3987_syntax``/``lark``, which jsonschema 4.24+ takes along: requirements.txt keeps
jsonschema below 4.24 for this reason). Wall time: the kernel is a separate process.

On the 2-core machine (2026-12-20, quiet), first explorer of 09 / 13 / 14 / 15: with jsonschema
4.26 (``PYTHONPATH`` holding its wheel) 6.9 / 9.5 / 6.4 / 4.4 s, 12-22x the rerun; with 4.23, as
requirements.txt installs, 0.75 / 0.93 / 0.92 / 0.95 s, 1.6-3.2x the rerun.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = {  # the first cell that builds a live explorer, found by its source
    "09": "widgets.surface_explorer(",
    "13": "coast_explorer(",
    "14": "nurbs_explorer(",
    "15": "decision_explorer(",
}
SLOW_IMPORTS = ("rfc3987_syntax", "lark")


def measure(notebook: Path, marker: str) -> dict:
    """Fresh kernel: earlier cells, then the first explorer cell twice; seconds and imports."""
    import nbformat
    from jupyter_client.manager import start_new_kernel

    cells = [
        c for c in nbformat.read(notebook, as_version=4).cells if c.cell_type == "code"
    ]
    index = next(i for i, c in enumerate(cells) if marker in c.source)
    km, kc = start_new_kernel(kernel_name="python3", cwd=str(notebook.parent))
    errors: list[str] = []

    def run(source: str) -> float:
        def hook(msg):
            if msg["msg_type"] == "error":
                errors.append(f"{msg['content']['ename']}: {msg['content']['evalue']}")

        t0 = time.perf_counter()
        kc.execute_interactive(source, output_hook=hook, timeout=600)
        return time.perf_counter() - t0

    try:
        before = sum(run(c.source) for c in cells[:index])
        first = run(cells[index].source)
        again = run(cells[index].source)
        probe = f"print(sorted(m for m in {SLOW_IMPORTS!r} if m in __import__('sys').modules))"
        seen: list[str] = []

        def text(msg):
            if msg["msg_type"] == "stream":
                seen.append(msg["content"]["text"].strip())

        kc.execute_interactive(probe, output_hook=text, timeout=60)
    finally:
        km.shutdown_kernel(now=True)
    if errors:
        raise RuntimeError(f"{notebook.name}: {errors[0]}")
    return {
        "cell": index,
        "before": before,
        "first": first,
        "again": again,
        "slow": seen[-1] if seen else "?",
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument(
        "--only",
        default=",".join(NOTEBOOKS),
        help="notebook numbers, comma-separated (default: %(default)s)",
    )
    args = ap.parse_args(argv)
    wanted = [n.strip() for n in args.only.split(",") if n.strip()]
    unknown = [n for n in wanted if n not in NOTEBOOKS]
    if unknown:
        print(
            f"--only: unknown notebook(s) {unknown}; expected some of {list(NOTEBOOKS)}",
            file=sys.stderr,
        )
        return 2
    from importlib.metadata import PackageNotFoundError, version

    try:
        extra = f", rfc3987-syntax {version('rfc3987-syntax')} installed"
    except PackageNotFoundError:
        extra = ", rfc3987-syntax not installed"
    print(
        f"jsonschema {version('jsonschema')}{extra}; wall time, fresh kernel per notebook\n"
    )
    print(
        "| notebook | cell | earlier cells (s) | first (s) | again (s) | first/again | slow imports |"
    )
    print("|---|---|---|---|---|---|---|")
    for number in wanted:
        path = next((ROOT / "notebooks").glob(f"{number}-*.ipynb"))
        r = measure(path, NOTEBOOKS[number])
        print(
            f"| {path.name} | {r['cell']} | {r['before']:.2f} | {r['first']:.2f} | "
            f"{r['again']:.2f} | {r['first'] / r['again']:.1f}x | {r['slow']} |",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
