"""One figure-to-PNG helper for every stored picture (widgets, live views, tools)."""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from matplotlib.figure import Figure

from .. import _checks

if TYPE_CHECKING:
    from ..surface import NBSplineSurface

__all__ = ["figure_png"]


def figure_png(fig: Figure, dpi: float = 72) -> bytes:
    """``fig`` as PNG bytes, as the inline backend makes them (``dpi``, tight bounding box).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> figure_png(Figure(figsize=(1, 1)))[:8]
    b'\\x89PNG\\r\\n\\x1a\\n'
    """
    _checks.instance(fig, "fig", Figure, "a matplotlib Figure")
    dpi = _checks.positive(dpi, "dpi")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


def save_paper_figures(
    surface: NBSplineSurface,
    names: Mapping[int, str],
    directory: str | Path,
    formats: Sequence[str] = ("png",),
    dpi: float = 150,
    n: int = 41,
) -> list[Path]:
    """Draw the paper's Figures 1–4 of ``surface`` into ``directory`` (no pyplot, no window).

    ``names`` maps a figure number to a file stem; each figure is written
    once per format, with reproducible metadata (no date, no software line).
    Returns the paths written.
    """
    import matplotlib

    from .surfaces import paper_figure

    metadata = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}
    written = []
    with matplotlib.rc_context(
        {"svg.hashsalt": "nblib-figures", "svg.fonttype": "path"}
    ):
        for number, stem in names.items():
            ax = paper_figure(
                number,
                surface,
                ax=Figure(figsize=(6, 5)).add_subplot(projection="3d"),
                n=n,
            )
            for fmt in formats:
                path = Path(directory) / f"{stem}.{fmt}"
                ax.figure.savefig(path, format=fmt, dpi=dpi, metadata=metadata[fmt])
                written.append(path)
    return written
