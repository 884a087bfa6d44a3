"""Matplotlib helpers for interpolation and fitting (notebooks 11 and 12).

Each helper takes ``ax=None`` (a new figure is made when omitted), lets the
caller's ``**options`` override its defaults, never calls ``plt.show()`` and
returns the axes.  The validity band [0, 1] is drawn light gray, so values
outside it stand out.  Arguments are checked (:mod:`nblib._checks`) before
anything is drawn, as in :mod:`nblib.plot.surfaces`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from numpy.typing import ArrayLike

from .. import _checks, style
from ..neutrosophic import FIELDS
from .surfaces import MAX_GRID, MAX_SAMPLES, SURFACE_TYPES

if TYPE_CHECKING:
    from ..fit import GCVResult
    from ..surface import NBSplineSurface

__all__ = [
    "plot_section",
    "plot_membership_map",
    "plot_residual_map",
    "plot_gcv",
    "unit_band",
]

CMAPS = {"truth": "Blues", "indeterminacy": "YlOrBr", "falsity": "Reds"}
"""Sequential colour maps that run towards each membership's colour (for maps of one membership)."""


def _check_ax(ax: object) -> None:
    _checks.instance(ax, "ax", (Axes, type(None)), "a matplotlib axes or None")


def _check_text(value: object, name: str) -> None:
    _checks.instance(value, name, (str, type(None)), "a string or None")


def _check_surface(surface: object, field: str, n: int, maximum: int) -> int:
    """The checks every surface helper makes: the surface, the field, the grid size (returned as an int)."""
    _checks.instance(
        surface, "surface", SURFACE_TYPES, "an NBSplineSurface or InterpolatedSurface"
    )
    _checks.choice(field, "field", FIELDS)
    return _checks.integer(n, "n", minimum=2, maximum=maximum)


def _axes(ax: Axes | None, figsize: tuple[float, float] = (6, 3.2)) -> Axes:
    if ax is None:
        _, ax = plt.subplots(figsize=figsize)
    return ax


def unit_band(ax: Axes, **options: Any) -> Axes:
    """Shade the valid range 0 <= membership <= 1 on a 2-D axes (returns ``ax``).

    Examples
    --------
    >>> _, ax = plt.subplots()
    >>> len(unit_band(ax).lines)          # the lines at 0 and 1 around the band
    2
    >>> plt.close(ax.figure)
    """
    _checks.instance(ax, "ax", Axes, "a matplotlib axes")
    ax.axhspan(0.0, 1.0, **{"color": "0.92", "zorder": 0, **options})
    ax.axhline(0.0, color="0.6", lw=0.8, zorder=1)
    ax.axhline(1.0, color="0.6", lw=0.8, zorder=1)
    return ax


def plot_section(
    surface: NBSplineSurface,
    field: str = "truth",
    w: float | None = None,
    ax: Axes | None = None,
    n: int = 201,
    control: bool = True,
    data: tuple[ArrayLike, ArrayLike] | None = None,
    label: str | None = None,
    **options: Any,
) -> Axes:
    """The curve ``u -> S_field(u, w)`` of a surface at a fixed ``w``, against ``u``.

    Parameters
    ----------
    surface : NBSplineSurface
    field : str
    w : float, optional
        The fixed parameter; default the start of the w range.
    ax : matplotlib axes, optional
    n : int
        Number of u samples (``2 <= n <= MAX_SAMPLES``).
    control : bool
        Also draw the control values ``P[:, j]`` of the column ``j`` nearest
        to ``w`` (by Greville abscissa) at the Greville abscissae in u, as
        hollow markers (the membership's marker) joined by the grey control polygon.
    data : (u, values), optional
        Data to mark with dots.
    label : str, optional
        Legend label of the curve.
    **options
        Passed to the curve's ``ax.plot``.

    Returns
    -------
    Axes

    Examples
    --------
    >>> from nblib import NBSplineSurface, paper_example
    >>> ax = plot_section(NBSplineSurface(paper_example(), 4, 3), "truth", w=0.5)
    >>> len(ax.lines) >= 2
    True
    >>> plt.close(ax.figure)
    """
    from ..knots import greville

    n = _check_surface(surface, field, n, MAX_SAMPLES)
    if w is not None:
        w = _checks.real(w, "w")
        _checks.in_range(np.array([w]), *surface.range_w, "w", scalar=True)
    _checks.flag(control, "control")
    if data is not None:
        _checks.instance(data, "data", (list, tuple), "a pair (u, values) or None")
        _checks.integer(len(data), "len(data)", minimum=2, maximum=2)
        du = _checks.reals(data[0], "data[0]")
        dv = _checks.reals(data[1], "data[1]", shape=du.shape)
    _check_text(label, "label")
    _check_ax(ax)
    ax = _axes(ax)
    lo, hi = surface.range_u
    w = surface.range_w[0] if w is None else w
    u = np.linspace(lo, hi, n)
    values = surface.evaluate(u, [w])[field][:, 0]
    color = options.pop("color", style.COLORS.get(field, "k"))
    ax.plot(
        u,
        values,
        **{
            "color": color,
            "lw": 2,
            "ls": style.LINESTYLES.get(field, "-"),
            "label": label or f"{field} at w = {w:.3g}",
            **options,
        },
    )
    if control:
        gu = greville(surface.knots_u, surface.order_u)
        gw = greville(surface.knots_w, surface.order_w)
        j = int(np.argmin(np.abs(gw - w)))
        P = np.asarray(surface.net.field(field))[:, j]
        # one artist, so the legend entry shows both: the grey polygon through the hollow control markers
        ax.plot(
            gu,
            P,
            ls="-",
            color=style.NET_COLOR,
            lw=0.8,
            marker=style.MARKERS.get(field, "s"),
            mfc="white",
            mec=color,
            ms=6,
            label=f"control values and polygon (column {j})",
        )
    if data is not None:
        ax.plot(du, dv, "o", color="k", ms=5, label="data", zorder=5)
    ax.set_xlabel("u")
    ax.set_ylabel(field)
    return ax


def _axis_label(name: str, units: str | None) -> str:
    """``"x"`` or ``"x (m)"``."""
    return f"{name} ({units})" if units else name


def plot_membership_map(
    surface: NBSplineSurface,
    field: str = "truth",
    ax: Axes | None = None,
    n: int = 121,
    colorbar: bool = True,
    vmin: float = 0.0,
    vmax: float = 1.0,
    units: str | None = None,
    **options: Any,
) -> Axes:
    """A membership surface of a fitted surface as a colour map over ``(x, y)``.

    Uses ``x(u, w)`` and ``y(u, w)`` from the surface, so it works for any
    ``NBSplineSurface``; colours span [vmin, vmax] (default [0, 1]).
    ``units`` (e.g. ``"m"``) is added to the x and y axis labels.

    Examples
    --------
    >>> from nblib import NBSplineSurface, paper_example
    >>> ax = plot_membership_map(NBSplineSurface(paper_example(), 4, 3), "falsity", n=11)
    >>> ax.get_title()
    'falsity'
    >>> plt.close(ax.figure)
    """
    n = _check_surface(surface, field, n, MAX_GRID)
    _checks.flag(colorbar, "colorbar")
    vmin = _checks.real(vmin, "vmin")
    vmax = _checks.real(vmax, "vmax", minimum=vmin)
    _check_text(units, "units")
    _check_ax(ax)
    ax = _axes(ax, figsize=(5.5, 4))
    g = surface.evaluate(*surface.params(n))
    cmap = options.pop("cmap", CMAPS.get(field, "viridis"))
    mesh = ax.pcolormesh(
        g.x,
        g.y,
        g[field],
        **{"cmap": cmap, "vmin": vmin, "vmax": vmax, "shading": "gouraud", **options},
    )
    if colorbar:
        ax.figure.colorbar(mesh, ax=ax, shrink=0.85)
    ax.set_title(field)
    ax.set_xlabel(_axis_label("x", units))
    ax.set_ylabel(_axis_label("y", units))
    ax.set_aspect("equal", adjustable="box")
    return ax


def plot_residual_map(
    x: ArrayLike,
    y: ArrayLike,
    residual: ArrayLike,
    ax: Axes | None = None,
    colorbar: bool = True,
    limit: float | None = None,
    title: str | None = None,
    units: str | None = None,
    **options: Any,
) -> Axes:
    """Residuals ``data - fit`` at the sample positions, coloured on a diverging scale centred at 0.

    ``units`` (e.g. ``"m"``) is added to the x and y axis labels.

    Examples
    --------
    >>> import numpy as np
    >>> ax = plot_residual_map(np.arange(4.0), np.arange(4.0), np.array([-0.1, 0.0, 0.05, 0.1]))
    >>> ax.collections[0].get_clim()
    (-0.1, 0.1)
    >>> ax.get_xlabel(), plot_residual_map([0.0], [0.0], [0.1], units="m").get_xlabel()
    ('x', 'x (m)')
    >>> plt.close(ax.figure)
    """
    x = _checks.reals(x, "x")
    y = _checks.reals(y, "y", shape=x.shape)
    residual = _checks.reals(residual, "residual", shape=x.shape)
    _checks.flag(colorbar, "colorbar")
    if limit is not None:
        limit = _checks.positive(limit, "limit")
    _check_text(title, "title")
    _check_text(units, "units")
    _check_ax(ax)
    ax = _axes(ax, figsize=(5.5, 4))
    limit = float(np.abs(residual).max(initial=0.0)) if limit is None else limit
    limit = limit if limit > 0 else 1.0
    sc = ax.scatter(
        x,
        y,
        c=residual,
        **{"cmap": "coolwarm", "vmin": -limit, "vmax": limit, "s": 4, **options},
    )
    if colorbar:
        ax.figure.colorbar(sc, ax=ax, shrink=0.85)
    ax.set_title(title or "residual (data - fit)")
    ax.set_xlabel(_axis_label("x", units))
    ax.set_ylabel(_axis_label("y", units))
    ax.set_aspect("equal", adjustable="box")
    return ax


def plot_gcv(gcv: GCVResult, ax: Axes | None = None, **options: Any) -> Axes:
    """The generalised cross-validation score against the smoothing value (log-log), best marked.

    Examples
    --------
    >>> import numpy as np
    >>> from nblib.fit import GCVResult
    >>> r = GCVResult(np.array([1e-6, 1e-4, 1e-2]), np.array([3.0, 1.0, 2.0]), np.array([9.0, 5.0, 3.0]), 1e-4)
    >>> plot_gcv(r).get_xscale()
    'log'
    >>> plt.close("all")
    """
    from ..fit import GCVResult

    _checks.instance(
        gcv, "gcv", GCVResult, "a GCVResult (the gcv of a fit_surface result)"
    )
    _checks.integer(gcv.candidates.size, "len(gcv.candidates)", minimum=1)
    _check_ax(ax)
    ax = _axes(ax)
    ok = np.isfinite(gcv.scores) & (gcv.candidates > 0)
    ax.loglog(
        gcv.candidates[ok], gcv.scores[ok], **{"marker": ".", "color": "k", **options}
    )
    best = int(np.argmin(np.where(np.isfinite(gcv.scores), gcv.scores, np.inf)))
    ax.plot(
        gcv.candidates[best],
        gcv.scores[best],
        "o",
        ms=10,
        mfc="none",
        mec="tab:orange",
        label=f"GCV minimum, smoothing = {gcv.best:.2g}",
    )
    ax.set_xlabel("smoothing $\\lambda$")
    ax.set_ylabel("GCV score")
    ax.legend()
    return ax
