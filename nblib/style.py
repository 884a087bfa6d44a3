"""One look for every figure and view: the membership palette, line styles and markers.

Paul Tol's *high-contrast* scheme (dark blue, yellow, red) stays distinct
under the common colour-vision deficiencies and in greyscale (dark, light,
medium); each membership also has its own line style and marker, so no
figure relies on colour alone.  Control points take their membership's
colour; control polygons and nets are grey.

>>> from nblib.style import COLORS, LINESTYLES, MARKERS
>>> COLORS["truth"], LINESTYLES["indeterminacy"], MARKERS["falsity"]
('#004488', '--', '^')
"""

from __future__ import annotations

from typing import Any

from .neutrosophic import MEMBERSHIP_NAMES

__all__ = [
    "COLORS",
    "LINESTYLES",
    "MARKERS",
    "LABELS",
    "NET_COLOR",
    "HIGHLIGHT",
    "ERROR_COLOR",
    "SERIES",
    "series_style",
]

COLORS: dict[str, str] = {
    "truth": "#004488",
    "indeterminacy": "#DDAA33",
    "falsity": "#BB5566",
}
LINESTYLES: dict[str, str] = {"truth": "-", "indeterminacy": "--", "falsity": "-."}
MARKERS: dict[str, str] = {"truth": "o", "indeterminacy": "s", "falsity": "^"}
LABELS: dict[str, str] = {
    "truth": "truth T",
    "indeterminacy": "indeterminacy I",
    "falsity": "falsity F",
}
NET_COLOR = "0.45"  # control polygons and nets: mid grey
HIGHLIGHT = "#000000"  # the patch a selected control point influences: black outline
ERROR_COLOR = "#b00020"  # refusal messages in widgets
# many curves of one kind (the basis functions): Paul Tol's *bright* scheme, each with its own dash,
# so neighbouring functions differ in line style as well as colour
SERIES = tuple(
    zip(
        ("#4477AA", "#EE6677", "#228833", "#CCBB44", "#66CCEE", "#AA3377", "#BBBBBB"),
        ("-", "--", "-.", ":", (0, (5, 1, 1, 1)), (0, (3, 1)), (0, (1, 1))),
    )
)


def series_style(i: int) -> tuple[str, Any]:
    """Colour and line style of the ``i``-th curve of a series (basis function ``N_i``).

    The colours cycle through :data:`SERIES`; from the eighth curve on they
    repeat with the *next* dash, so no two of the first 49 curves look alike.

    >>> series_style(0) == series_style(0 + len(SERIES))
    False
    >>> series_style(7)[0] == series_style(0)[0], series_style(7)[1] == SERIES[1][1]
    (True, True)
    """
    n = len(SERIES)
    return SERIES[i % n][0], SERIES[(i + i // n) % n][1]


if set(COLORS) != set(
    MEMBERSHIP_NAMES
):  # pragma: no cover - a definition error, caught at import
    raise RuntimeError("nblib.style: COLORS must name every membership")
