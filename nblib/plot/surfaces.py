"""Matplotlib helpers for nets, basis functions and membership surfaces.

Every helper takes ``ax=None`` (a new figure is made when omitted), fills in
defaults without overriding the caller's ``**options``, never calls
``plt.show()``, and returns the axes.  Matplotlib lives in :mod:`nblib.plot`
only; nothing in the core imports it.  Each helper checks its arguments with
:mod:`nblib._checks` before it makes or draws anything: bad input is one
``TypeError``/``ValueError`` naming the argument, and a given axes is left as it was.

Colours, line styles and markers come from :mod:`nblib.style` (Paul Tol's
high-contrast palette): each membership has its colour, control points take
their membership's colour and marker, control polygons are grey.
(The paper's own figures used green/red/blue and red control points; the
collection uses one colour-blind-safe palette everywhere instead.)
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any, Protocol, cast, runtime_checkable

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection
from mpl_toolkits.mplot3d.axes3d import Axes3D
from numpy.typing import ArrayLike, NDArray

from .. import _checks, style
from .._results import SurfaceGrid
from ..basis import basis_matrix
from ..interpolate import ControlGrid, InterpolatedSurface
from ..knots import parameter_range
from ..neutrosophic import FIELDS, MEMBERSHIP_NAMES, ControlNet
from ..surface import NBSplineSurface

if TYPE_CHECKING:
    from ..explore import CurveState, ExplorerState
    from ..knots import KnotsLike
    from ..triples import TripleReport

__all__ = [
    "axes3d",
    "plot_net",
    "plot_surface",
    "plot_memberships",
    "plot_basis",
    "paper_figure",
    "plot_layers",
    "plot_triple_cube",
    "plot_explorer",
]

FIGURE_FIELDS = {
    1: ("truth",),
    2: ("falsity",),
    3: ("indeterminacy",),
    4: MEMBERSHIP_NAMES,
}


@runtime_checkable
class _LayerLike(Protocol):
    """What :func:`plot_layers` reads of a :class:`nblib.widgets.views.Layer` (plot does not import widgets)."""

    kind: str
    group: str
    label: str
    color: str
    net: bool
    legend: bool
    marker: str
    size: float
    width: float
    dash: str
    opacity: float
    cmap: str | None
    clim: tuple[Any, ...] | None
    x: Any
    y: Any
    z: Any


LAYER_KINDS = ("surface", "points", "lines")
MAX_GRID = 2_001
"""Largest ``n`` of a drawn grid (``n x n`` points; matplotlib draws at most 50 x 50 faces by default)."""
MAX_SAMPLES = 100_001
"""Largest ``n`` of a sampled curve (points along one parameter)."""
SURFACE_TYPES = (NBSplineSurface, InterpolatedSurface)
"""What the surface helpers draw (here and in :mod:`nblib.plot.fit`)."""
NET_TYPES = (ControlNet, ControlGrid)
"""What :func:`plot_net` draws (an interpolant's net is a ControlGrid when it leaves [0, 1])."""


def _check_ax(ax: object, kind: type = Axes3D) -> None:
    """``ax`` is None or an axes of ``kind`` (a 3-D one by default)."""
    what = (
        "a matplotlib 3-D axes (projection='3d')"
        if kind is Axes3D
        else "a matplotlib axes"
    )
    _checks.instance(ax, "ax", (kind, type(None)), f"{what} or None")


def _check_surface(surface: object) -> None:
    _checks.instance(
        surface, "surface", SURFACE_TYPES, "an NBSplineSurface or InterpolatedSurface"
    )


def _defaults(options: dict[str, Any], **defaults: Any) -> dict[str, Any]:
    """Caller's options win over our defaults."""
    return {**defaults, **options}


def axes3d(ax: Axes3D | None = None, figsize: tuple[float, float] = (6, 5)) -> Axes3D:
    """A 3-D axes: ``ax`` itself if given, else one on a new figure.

    Examples
    --------
    >>> ax = axes3d()
    >>> ax.name
    '3d'
    >>> plt.close(ax.figure)
    """
    _check_ax(ax)
    if ax is not None:
        return ax
    for a, size in enumerate(_checks.reals(figsize, "figsize", shape=(2,))):
        _checks.positive(size, f"figsize[{a}]")
    fig = plt.figure(figsize=figsize)
    return cast(Axes3D, fig.add_subplot(projection="3d"))


def plot_net(
    net: ControlNet | ControlGrid,
    field: str = "truth",
    ax: Axes3D | None = None,
    points: bool = True,
    polygon: bool = True,
    **options: Any,
) -> Axes3D:
    """Control points ``(x_ij, y_ij, P_ij)`` in the membership's colour, joined by the grey control polygon.

    Parameters
    ----------
    net : ControlNet
    field : str
        Which membership gives the height.
    ax : matplotlib 3-D axes, optional
    points, polygon : bool
        Draw the dots / the polygon lines.
    **options
        Passed to the scatter call (e.g. ``s``, ``color``; default the
        membership's colour and marker from :mod:`nblib.style`).

    Returns
    -------
    Axes

    Examples
    --------
    >>> from nblib import paper_example
    >>> ax = plot_net(paper_example(), "truth")
    >>> [type(c).__name__ for c in ax.collections]   # the polygon (8 lines), the points
    ['Line3DCollection', 'Path3DCollection']
    >>> plt.close(ax.figure)
    """
    _checks.instance(net, "net", NET_TYPES, "a ControlNet or ControlGrid")
    _checks.choice(field, "field", FIELDS)
    _checks.flag(points, "points")
    _checks.flag(polygon, "polygon")
    ax = axes3d(ax)
    x, y, z = net.x, net.y, net.field(field)
    if polygon:  # one collection for all rows and columns: one artist, fast to redraw
        pts = np.stack([x, y, z], axis=-1)
        lines = [pts[i] for i in range(x.shape[0])] + [
            pts[:, j] for j in range(x.shape[1])
        ]
        ax.add_collection3d(
            Line3DCollection(lines, colors=style.NET_COLOR, linewidths=1)
        )
    if points:
        ax.scatter(
            x.ravel(),
            y.ravel(),
            z.ravel(),
            **_defaults(
                options,
                color=style.COLORS.get(field, "0.2"),
                marker=style.MARKERS.get(field, "o"),
                s=22,
                depthshade=False,
                edgecolors="white",
                linewidths=0.5,
            ),
        )
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel(style.LABELS.get(field, field))
    return ax


def _net_handles(fields: Iterable[str]) -> tuple[list[Any], list[str]]:
    """Legend entries for the control points (one marker per membership, in its colour) and the grey net."""
    dots = tuple(
        Line2D(
            [],
            [],
            ls="none",
            marker=style.MARKERS.get(f, "o"),
            color=style.COLORS.get(f, "0.2"),
            markeredgecolor="white",
            markersize=7,
        )
        for f in fields
    )
    return [dots, Line2D([], [], color=style.NET_COLOR, lw=1.2)], [
        "control points",
        "control net",
    ]


def _surface_legend(
    ax: Axes, fields: Sequence[str], colors: Sequence[str], show_net: bool
) -> None:
    """One legend entry per surface (a thick line in its colour), then the net's entries."""
    handles = [Line2D([], [], color=c, lw=6, alpha=0.7) for c in colors]
    labels = [style.LABELS.get(f, f) for f in fields]
    if show_net:
        more, names = _net_handles(fields)
        handles, labels = handles + more, labels + names
    ax.legend(
        handles,
        labels,
        loc="upper left",
        fontsize="small",
        handlelength=3,
        handler_map={tuple: HandlerTuple(ndivide=None)},
    )


def _tidy_ticks(ax: Axes) -> None:
    """At most five ticks on x and y: the 3-D axes otherwise run labels together ("-15-10")."""
    ax.xaxis.set_major_locator(MaxNLocator(5, steps=[1, 2, 5, 10]))
    ax.yaxis.set_major_locator(MaxNLocator(5, steps=[1, 2, 5, 10]))


def plot_surface(
    surface: NBSplineSurface,
    field: str = "truth",
    ax: Axes3D | None = None,
    n: int = 41,
    grid: SurfaceGrid | None = None,
    show_net: bool = True,
    legend: bool = False,
    **options: Any,
) -> Axes3D:
    """One membership surface over ``(x(u, w), y(u, w))``, with its control net.

    Parameters
    ----------
    surface : NBSplineSurface
    field : str
        ``"truth"``, ``"indeterminacy"`` or ``"falsity"`` (or ``"x"``/``"y"``).
    ax : matplotlib 3-D axes, optional
    n : int
        Grid size per direction when ``grid`` is not given (``2 <= n <= MAX_GRID``).
    grid : SurfaceGrid, optional
        Pre-computed ``surface.evaluate(u, w)`` to draw.
    show_net : bool
        Draw the control points and polygon too.
    legend : bool
        Add a legend: the surface and, with ``show_net``, the control
        points and the grey control net (used by :func:`paper_figure`).
    **options
        Passed to ``ax.plot_surface`` (defaults: the membership colour, alpha 0.75).

    Returns
    -------
    Axes

    Examples
    --------
    >>> from nblib import NBSplineSurface, paper_example
    >>> ax = plot_surface(NBSplineSurface(paper_example(), 4, 3), "falsity")
    >>> ax.get_zlabel()
    'falsity F'
    >>> plt.close(ax.figure)
    """
    _check_surface(surface)
    _checks.choice(field, "field", FIELDS)
    n = _checks.integer(n, "n", minimum=2, maximum=MAX_GRID)
    _checks.instance(grid, "grid", (SurfaceGrid, type(None)), "a SurfaceGrid or None")
    _checks.flag(show_net, "show_net")
    _checks.flag(legend, "legend")
    ax = axes3d(ax)
    if grid is None:
        grid = surface.evaluate(*surface.params(n))
    color = style.COLORS.get(field, "tab:gray")
    ax.plot_surface(
        grid.x,
        grid.y,
        grid[field],
        **_defaults(
            options,
            color=color,
            alpha=0.75,
            linewidth=0.2,
            edgecolor=color,
            antialiased=True,
        ),
    )
    if show_net:
        plot_net(surface.net, field, ax=ax)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel(style.LABELS.get(field, field))
    _tidy_ticks(ax)
    if legend:
        _surface_legend(ax, [field], [color], show_net)
    return ax


def plot_memberships(
    surface: NBSplineSurface,
    ax: Axes3D | None = None,
    fields: Sequence[str] = MEMBERSHIP_NAMES,
    n: int = 41,
    grid: SurfaceGrid | None = None,
    show_net: bool = True,
    legend: bool = True,
    **options: Any,
) -> Axes3D:
    """Several membership surfaces on one axes (the paper's Figure 4).

    Examples
    --------
    >>> from nblib import NBSplineSurface, paper_example
    >>> ax = plot_memberships(NBSplineSurface(paper_example(), 4, 3))
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['truth T', 'indeterminacy I', 'falsity F', 'control points', 'control net']
    >>> plt.close(ax.figure)
    """
    _check_surface(surface)
    _checks.instance(
        fields, "fields", (list, tuple), "a list or tuple of membership names"
    )
    _checks.integer(len(fields), "len(fields)", minimum=1)
    for a, field in enumerate(fields):
        _checks.choice(field, f"fields[{a}]", MEMBERSHIP_NAMES)
    n = _checks.integer(n, "n", minimum=2, maximum=MAX_GRID)
    _checks.instance(grid, "grid", (SurfaceGrid, type(None)), "a SurfaceGrid or None")
    _checks.flag(show_net, "show_net")
    _checks.flag(legend, "legend")
    ax = axes3d(ax)
    if grid is None:
        grid = surface.evaluate(*surface.params(n))
    for field in fields:
        plot_surface(
            surface,
            field,
            ax=ax,
            grid=grid,
            show_net=show_net,
            **_defaults(options, alpha=0.6),
        )
    ax.set_zlabel("membership degree")
    if legend:
        _surface_legend(ax, fields, [style.COLORS[f] for f in fields], show_net)
    return ax


def plot_basis(
    knots: KnotsLike,
    order: int,
    ax: Axes | None = None,
    n: int = 401,
    derivative: int = 0,
    name: str = "N",
    param: str = "u",
    **options: Any,
) -> Axes:
    """All basis functions ``N_{i,order}`` (or a derivative) over the parameter range.

    Knots are marked on the axis.

    Examples
    --------
    >>> ax = plot_basis([0, 0, 0, 0.5, 1, 1, 1], 3, name="M", param="w")
    >>> len(ax.lines)       # four basis functions + the knot marks
    5
    >>> plt.close(ax.figure)
    """
    _check_ax(ax, Axes)
    n = _checks.integer(n, "n", minimum=2, maximum=MAX_SAMPLES)
    _checks.instance(name, "name", str, "a string")
    _checks.instance(param, "param", str, "a string")
    lo, hi = parameter_range(knots, order)
    t = np.linspace(lo, hi, n)
    B = basis_matrix(t, knots, order, derivative)
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3))
    prime = "'" * derivative
    for i in range(B.shape[1]):
        color, dash = style.series_style(i)  # past the seventh: the next dash
        ax.plot(
            t,
            B[:, i],
            **_defaults(
                options,
                lw=2,
                color=color,
                linestyle=dash,
                label=f"${name}_{{{i},{order}}}{prime}({param})$",
            ),
        )
    lo, hi = parameter_range(knots, order)
    inner = [
        float(v) for v in np.unique(np.asarray(knots, dtype=float)) if lo <= v <= hi
    ]
    ax.plot(inner, np.zeros(len(inner)), "k|", ms=12, mew=1.5, zorder=3)
    ax.set_xlabel(param)
    ax.set_xlim(lo, hi)
    ax.legend(fontsize="small", ncol=2)
    ax.grid(alpha=0.3)
    return ax


def paper_figure(
    number: int,
    surface: NBSplineSurface,
    ax: Axes3D | None = None,
    n: int = 41,
    **options: Any,
) -> Axes3D:
    """Reproduce the paper's Figure 1 (truth), 2 (falsity), 3 (indeterminacy) or 4 (all three).

    Examples
    --------
    >>> from nblib import NBSplineSurface, paper_example
    >>> ax = paper_figure(2, NBSplineSurface(paper_example(), 4, 3))
    >>> ax.get_title()
    'Figure 2: NB-sSA, falsity membership'
    >>> plt.close(ax.figure)
    """
    number = _checks.choice(
        _checks.integer(number, "number"), "number", tuple(FIGURE_FIELDS)
    )
    _check_surface(surface)
    n = _checks.integer(n, "n", minimum=2, maximum=MAX_GRID)
    _check_ax(ax)
    fields = FIGURE_FIELDS[number]
    if len(fields) == 1:
        ax = plot_surface(
            surface, fields[0], ax=ax, n=n, **_defaults(options, legend=True)
        )
        ax.set_title(f"Figure {number}: NB-sSA, {fields[0]} membership")
    else:
        ax = plot_memberships(surface, ax=ax, fields=fields, n=n, **options)
        ax.set_title("Figure 4: NB-sSA, all three memberships")
    return ax


# --------------------------------------------------------------------------- static pictures of live views
_FROM_PLOTLY_MARKER = {
    "circle": "o",
    "square": "s",
    "diamond": "D",
    "cross": "P",
    "x": "X",
}
_FROM_PLOTLY_DASH = {
    "solid": "-",
    "dash": "--",
    "dot": ":",
    "dashdot": "-.",
    "longdash": (0, (8, 3)),
    "longdashdot": (0, (8, 3, 1, 3)),
}


def _segments(x: ArrayLike, y: ArrayLike, z: ArrayLike) -> list[NDArray[np.float64]]:
    """Split NaN-broken 1-D coordinates into a list of (k, 3) polylines."""
    pts = np.column_stack(
        [np.asarray(x, float), np.asarray(y, float), np.asarray(z, float)]
    )
    bad = np.isnan(pts).any(axis=1)
    cuts = np.flatnonzero(bad)
    pieces, start = [], 0
    for cut in [*cuts, len(pts)]:
        if cut - start >= 2:
            pieces.append(pts[start:cut])
        start = cut + 1
    return pieces


def plot_layers(
    layers: Iterable[
        Any
    ],  # nblib.widgets.views.Layer (the plot layer does not import widgets)
    ax: Axes3D | None = None,
    elevation: float = 25,
    azimuth: float = -60,
    zlabel: str = "membership degree",
    zrange: tuple[float, float] | None = (0.0, 1.0),
    title: str = "",
    net_legend: bool = True,
) -> Axes3D:
    """Draw the layers of a live view (:class:`nblib.widgets.views.Layer`) with matplotlib.

    This is the stored picture of a :class:`nblib.widgets.views.MembershipView`:
    surfaces in their membership colour (or coloured by height with a colour
    bar when the layer has a ``cmap``), control points in their membership's
    colour and marker (:mod:`nblib.style`), polygons grey, seen from
    ``elevation``/``azimuth`` (degrees).

    Returns
    -------
    Axes

    Examples
    --------
    >>> from nblib.views import Layer
    >>> g = np.linspace(0, 1, 3)
    >>> X, Y = np.meshgrid(g, g, indexing="ij")
    >>> ax = plot_layers([Layer("surface", "truth", "truth T", style.COLORS["truth"], legend=True, x=X, y=Y, z=X * Y)])
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['truth T']
    >>> plt.close(ax.figure)
    """
    _checks.instance(
        layers, "layers", (list, tuple), "a list or tuple of nblib.widgets.views.Layer"
    )
    for a, layer in enumerate(layers):
        _checks.instance(
            layer, f"layers[{a}]", _LayerLike, "an nblib.widgets.views.Layer"
        )
        _checks.choice(layer.kind, f"layers[{a}].kind", LAYER_KINDS)
        if np.size(
            layer.z
        ):  # an empty layer is skipped; NaN breaks lines, blanks faces
            ndim = 2 if layer.kind == "surface" else 1
            z = _checks.reals(layer.z, f"layers[{a}].z", ndim=ndim, finite=False)
            for axis in ("x", "y"):
                _checks.reals(
                    getattr(layer, axis),
                    f"layers[{a}].{axis}",
                    ndim=ndim,
                    shape=z.shape,
                    finite=False,
                )
    elevation = _checks.real(elevation, "elevation")
    azimuth = _checks.real(azimuth, "azimuth")
    _checks.instance(zlabel, "zlabel", str, "a string")
    _checks.instance(title, "title", str, "a string")
    if zrange is not None:
        zrange = cast(
            tuple[float, float], tuple(_checks.reals(zrange, "zrange", shape=(2,)))
        )
    _checks.flag(net_legend, "net_legend")
    ax = axes3d(ax, figsize=(7.2, 5.4))
    handles = []
    drew_net = False
    for layer in layers:
        drew_net = drew_net or (layer.net and np.size(layer.z) > 0)
        if layer.kind == "surface":
            if np.size(layer.z) == 0:
                continue
            if layer.cmap:
                lo, hi = layer.clim or (None, None)
                surf = ax.plot_surface(
                    layer.x,
                    layer.y,
                    layer.z,
                    cmap=layer.cmap.lower(),
                    vmin=lo,
                    vmax=hi,
                    linewidth=0,
                    antialiased=True,
                    alpha=layer.opacity,
                )
                ax.figure.colorbar(surf, ax=ax, shrink=0.6, label=layer.label)
            else:
                ax.plot_surface(
                    layer.x,
                    layer.y,
                    layer.z,
                    color=layer.color,
                    alpha=min(layer.opacity, 0.75),
                    linewidth=0.2,
                    edgecolor=layer.color,
                    shade=True,
                )
                if layer.legend:
                    handles.append(
                        Line2D(
                            [],
                            [],
                            color=layer.color,
                            lw=6,
                            alpha=0.75,
                            label=layer.label,
                        )
                    )
        elif layer.kind == "points":
            if np.size(layer.z) == 0:
                continue
            marker = (
                style.MARKERS.get(layer.group)
                if layer.net
                else _FROM_PLOTLY_MARKER.get(layer.marker, "o")
            )
            ax.scatter(
                layer.x,
                layer.y,
                layer.z,
                color=layer.color,
                marker=marker or "o",
                s=4 * layer.size**1.6,
                depthshade=False,
                edgecolors="white",
                linewidths=0.5,
            )
            if layer.legend:
                handles.append(
                    Line2D(
                        [],
                        [],
                        color=layer.color,
                        marker=marker or "o",
                        ls="none",
                        label=layer.label,
                    )
                )
        elif layer.kind == "lines":
            pieces = _segments(layer.x, layer.y, layer.z)
            color = style.NET_COLOR if layer.net else layer.color
            dash = _FROM_PLOTLY_DASH.get(layer.dash, "-")
            if pieces:
                ax.add_collection3d(
                    Line3DCollection(
                        pieces,
                        colors=color,
                        linewidths=layer.width * 0.6,
                        linestyles=[dash],
                    )
                )
            if layer.legend and (pieces or layer.group == "net"):
                handles.append(
                    Line2D([], [], color=color, lw=1.5, ls=dash, label=layer.label)
                )
    if zrange:
        ax.set_zlim(*zrange)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel(zlabel)
    _tidy_ticks(ax)
    ax.view_init(elev=elevation, azim=azimuth)
    if title:
        ax.set_title(title, fontsize="medium")
    if drew_net and net_legend:
        handles.append(
            Line2D([], [], color=style.NET_COLOR, lw=1.5, label="control net")
        )
    if handles:
        ax.legend(handles=handles, loc="upper left", fontsize="small")
    return ax


# --------------------------------------------------------------------------- the explorers' static pictures
def plot_triple_cube(
    report: TripleReport | None = None,
    ax: Axes3D | None = None,
    regions: bool = True,
    elev: float = 18,
    azim: float = -130,
) -> Axes3D:
    """The (T, I, F) unit cube with the intuitionistic triangle, the fuzzy segment and a triple.

    Parameters
    ----------
    report : TripleReport, optional
        The triple to mark (coloured by its most special kind).
    ax : matplotlib 3-D axes, optional
    regions : bool
        Draw the triangle ``T + I + F = 1, T + F <= 1`` (intuitionistic, with
        I the hesitation) and the segment ``T + F = 1, I = 0`` (fuzzy).

    Returns
    -------
    Axes

    Examples
    --------
    >>> from nblib.triples import triple_report
    >>> ax = plot_triple_cube(triple_report(0.5, 0.3, 0.2))
    >>> ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()
    ('truth T', 'indeterminacy I', 'falsity F')
    >>> import matplotlib.pyplot as plt; plt.close(ax.figure)
    """
    from ..triples import TripleReport

    _checks.instance(
        report, "report", (TripleReport, type(None)), "a TripleReport or None"
    )
    _checks.flag(regions, "regions")
    elev = _checks.real(elev, "elev")
    azim = _checks.real(azim, "azim")
    ax = axes3d(ax, figsize=(5.2, 4.6))
    corners = np.array(
        [[a, b, c] for a in (0, 1) for b in (0, 1) for c in (0, 1)], dtype=float
    )
    for p in corners:
        for q in corners:
            if np.sum(np.abs(p - q)) == 1 and tuple(p) < tuple(q):
                ax.plot(*zip(p, q), color="0.6", lw=1)
    if regions:
        tri = Poly3DCollection(
            [[(1, 0, 0), (0, 1, 0), (0, 0, 1)]],
            alpha=0.25,
            facecolor="#AA3377",
            edgecolor="#AA3377",
        )
        ax.add_collection3d(tri)
        ax.plot(
            [1, 0],
            [0, 0],
            [0, 1],
            color="#EE7733",
            lw=4,
            label="fuzzy: T + F = 1, I = 0",
        )
        ax.plot(
            [],
            [],
            color="#AA3377",
            lw=6,
            alpha=0.4,
            label="intuitionistic: I = 1 - T - F",
        )
        ax.plot([], [], color="0.6", lw=1, label="neutrosophic: the whole cube")
    if report is not None:
        colour = (
            "#EE7733"
            if report.fuzzy
            else "#AA3377"
            if report.intuitionistic
            else "black"
        )
        t, i, f = report.truth, report.indeterminacy, report.falsity
        ax.plot([t, t], [i, i], [0, f], color=colour, lw=1, ls=":")
        ax.scatter(
            [t],
            [i],
            [f],
            s=80,
            color=colour,
            depthshade=False,
            edgecolor="white",
            zorder=5,
        )
        ax.set_title(
            f"({t:g}, {i:g}, {f:g}): " + ", ".join(report.kinds), fontsize="medium"
        )
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_zlim(0, 1)
    ax.set_xlabel("truth T")
    ax.set_ylabel("indeterminacy I")
    ax.set_zlabel("falsity F")
    ax.view_init(elev=elev, azim=azim)
    if regions:
        ax.legend(loc="upper left", fontsize="small")
    return ax


def plot_explorer(
    state: ExplorerState,
    ax: Axes3D | None = None,
    n: int = 33,
    elevation: float = 25,
    azimuth: float = -60,
    highlight: bool = True,
) -> Axes3D:
    """Draw an :class:`ExplorerState`: the memberships, their nets, and the influenced patch.

    Faces of the surface inside ``state.influence`` are drawn opaque and
    outlined in black (``nblib.style.HIGHLIGHT``), the rest translucent, and
    the selected control point is marked with a large black star; colours
    and markers come from :mod:`nblib.style`.  This is the matplotlib
    picture of notebook 09's explorer (the live explorer draws the same
    layers with :class:`nblib.widgets.views.MembershipView`).

    Returns
    -------
    Axes

    Examples
    --------
    >>> from nblib.explore import explorer_state
    >>> ax = plot_explorer(explorer_state(membership="all"))
    >>> ax.get_title()
    'truth, indeterminacy, falsity: order_u = 4, order_w = 3, clamped knots'
    >>> [t.get_text() for t in ax.get_legend().get_texts()][-1]
    'influenced by P[1, 3]'
    >>> import matplotlib.pyplot as plt; plt.close(ax.figure)
    """
    from ..explore import ExplorerState, param_grid

    _checks.instance(state, "state", ExplorerState, "an ExplorerState")
    n = _checks.integer(n, "n", minimum=2, maximum=MAX_GRID)
    elevation = _checks.real(elevation, "elevation")
    azimuth = _checks.real(azimuth, "azimuth")
    _checks.flag(highlight, "highlight")
    ax = axes3d(ax, figsize=(7.2, 5.6))
    surface = state.surface

    u, w = param_grid(surface, n)
    grid = surface.evaluate(u, w)
    (u0, u1), (w0, w1) = state.influence
    uc, wc = (u[:-1] + u[1:]) / 2, (w[:-1] + w[1:]) / 2
    inside = ((uc > u0) & (uc < u1))[:, None] & ((wc > w0) & (wc < w1))[None, :]
    i, j = state.point
    several = len(state.memberships) > 1
    ax.computed_zorder = (
        several  # one surface: draw in call order, so the net and the star stay visible
    )
    for field in state.memberships:
        base = style.COLORS[field]
        if highlight:
            colours = np.empty(inside.shape + (4,))
            colours[...] = to_rgba(base, 0.35 if several else 0.45)
            colours[inside] = to_rgba(base, 0.95)
            # one colour at creation, then all face colours at once: much faster than
            # facecolors=, which matplotlib converts face by face (faces are row-major)
            surf = ax.plot_surface(
                grid.x, grid.y, grid[field], color=base, shade=False, linewidth=0.1
            )
            surf.set_facecolor(colours.reshape(-1, 4))
            plot_net(surface.net, field, ax=ax)
        else:
            plot_surface(
                surface, field, ax=ax, grid=grid, alpha=0.6 if several else 0.75
            )
        if highlight:
            a0, a1 = np.searchsorted(u, [u0, u1])
            b0, b1 = np.searchsorted(w, [w0, w1])
            a1, b1 = min(a1, u.size - 1), min(b1, w.size - 1)
            z = grid[field]
            rim = [
                (slice(a0, a1 + 1), b0),
                (a1, slice(b0, b1 + 1)),
                (slice(a0, a1 + 1), b1),
                (a0, slice(b0, b1 + 1)),
            ]
            ax.add_collection3d(
                Line3DCollection(  # the outline of the influenced patch, one artist
                    [
                        np.column_stack([grid.x[idx], grid.y[idx], z[idx]])
                        for idx in rim
                    ],
                    colors=style.HIGHLIGHT,
                    linewidths=1.6,
                )
            )
            p = surface.net
            ax.scatter(
                [p.x[i, j]],
                [p.y[i, j]],
                [p.field(field)[i, j]],
                marker="*",
                s=260,
                color=style.HIGHLIGHT,
                edgecolor="white",
                depthshade=False,
                zorder=6,
            )
    ax.set_zlim(0.0, 1.0)
    ax.set_zlabel(
        "membership degree" if several else style.LABELS[state.memberships[0]]
    )
    ax.view_init(elev=elevation, azim=azimuth)
    if several:
        handles = [
            Line2D(
                [], [], color=style.COLORS[f], lw=6, alpha=0.7, label=style.LABELS[f]
            )
            for f in state.memberships
        ]
        if highlight:
            handles.append(
                Line2D(
                    [],
                    [],
                    color=style.HIGHLIGHT,
                    lw=1.6,
                    label=f"influenced by P[{i}, {j}]",
                )
            )
        ax.legend(handles=handles, loc="upper left", fontsize="small")
    elif highlight:
        ax.legend(
            handles=[
                Line2D(
                    [],
                    [],
                    color=style.HIGHLIGHT,
                    lw=1.6,
                    label=f"influenced by P[{i}, {j}]",
                )
            ],
            loc="upper left",
            fontsize="small",
        )
    ax.set_title(
        f"{', '.join(state.memberships)}: order_u = {surface.order_u}, order_w = {surface.order_w}, "
        f"{state.knot_kind} knots",
        fontsize="medium",
    )
    return ax


def plot_curve_state(
    state: CurveState,
    fig: Figure | None = None,
    selected: int | None = None,
    memberships: bool = True,
) -> list[Axes]:
    """The curve editor's picture: the plane, the memberships along the curve, the basis (matplotlib).

    ``state`` is a :class:`nblib.explore.CurveState`.  Returns the list of
    axes ``[plane, memberships, basis]``.

    Examples
    --------
    >>> from nblib.curve import ControlPolygon
    >>> from nblib.explore import curve_state
    >>> poly = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
    >>> axes = plot_curve_state(curve_state(poly, 3))
    >>> [ax.get_title() for ax in axes]
    ['the plane', 'memberships along the curve', 'basis functions']
    >>> plt.close(axes[0].figure)
    """
    from ..explore import CurveState

    _checks.instance(state, "state", CurveState, "a CurveState")
    _checks.instance(fig, "fig", (Figure, type(None)), "a matplotlib Figure or None")
    if selected is not None:
        selected = _checks.index(selected, "selected", state.N.shape[1])
    _checks.flag(memberships, "memberships")
    if fig is None:
        fig = plt.figure(figsize=(11, 4.8))
    grid = fig.add_gridspec(
        2, 2, hspace=0.45
    )  # room for "basis functions" below the membership ticks
    plane, mem, bas = (
        fig.add_subplot(grid[:, 0]),
        fig.add_subplot(grid[0, 1]),
        fig.add_subplot(grid[1, 1]),
    )
    poly = state.polygon
    v, t = state.values, state.t
    plane.plot(poly.x, poly.y, color=style.NET_COLOR, lw=1.2)
    plane.plot(poly.x, poly.y, "o", color="0.2", ms=7, mec="white")
    plane.plot(v["x"], v["y"], color="k", lw=2.5, label="curve")
    plane.set_aspect("equal", adjustable="datalim")
    plane.set(title="the plane", xlabel="x", ylabel="y")
    if memberships:
        for f in MEMBERSHIP_NAMES:
            mem.plot(state.greville, poly.field(f), color=style.NET_COLOR, lw=0.8)
            mem.plot(
                state.greville,
                poly.field(f),
                ls="none",
                marker=style.MARKERS[f],
                color=style.COLORS[f],
                mec="white",
            )
            mem.plot(
                t,
                v[f],
                color=style.COLORS[f],
                ls=style.LINESTYLES[f],
                lw=2,
                label=style.LABELS[f],
            )
        # beside the panel, not over values near 0 or 1
        mem.legend(
            fontsize="small",
            loc="upper left",
            bbox_to_anchor=(1.01, 1.0),
            borderaxespad=0,
        )
    # every handle whole: the parameter range and every Greville abscissa (with uniform knots the
    # end handles lie outside the range), plus a margin; dotted lines mark the range's ends
    lo, hi = state.shown_range
    pad = 0.06 * (hi - lo)
    shown = (lo - pad, hi + pad)
    mem.set(title="memberships along the curve", ylim=(-0.08, 1.08), xlim=shown)
    for i in range(state.N.shape[1]):
        thick = i == selected
        bas.plot(
            t, state.N[:, i], color="k" if thick else "0.6", lw=2.5 if thick else 1
        )
    bas.set(title="basis functions", ylim=(-0.05, 1.05), xlim=shown, xlabel="t")
    if (lo, hi) != (t[0], t[-1]):
        for panel in (mem, bas):
            for end in (t[0], t[-1]):
                panel.axvline(end, color="0.6", lw=0.8, ls=":", zorder=0)
    return [plane, mem, bas]
