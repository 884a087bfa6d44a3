"""Live views students can grab: 3-D membership surfaces and 2-D curve panels (plotly, WebGL).

The explorers in :mod:`nblib.widgets` draw into the views of this module.
A view is a plotly ``FigureWidget`` (an anywidget: its JavaScript ships inside
the ``plotly`` package, so nothing is fetched at run time) whose traces are
made once; an accepted change sends new arrays into those traces in one
``batch_update`` -- no image is rendered in the kernel, and the camera stays
where the student left it (``uirevision``).  The mouse rotates (drag), zooms
(wheel) and pans (right drag) the 3-D scene; clicking a legend entry hides or
shows that membership with its control points.

Every view also has a stored picture: :meth:`MembershipView.static_png` draws
the same layers with matplotlib (from the camera the student left), and
:class:`LiveBox` -- the box the explorers return -- puts that PNG into its
display bundle next to the widget.  JupyterLab and VS Code show the live view;
a code host, nbviewer, a static book or a PDF, which have no kernel, show the
PNG (nbconvert skips a widget view whose state is not stored; JupyterLab shows
the PNG of an untrusted, not yet re-run notebook, because the widget renderer
is not "safe").

Never a blank view
------------------
On a loaded machine plotly's live views used to come up as empty axes for good:
anywidget 0.11 gives every model 2 s to import its ``_esm`` -- for plotly a
5 MB bundle, parsed again for every view -- and drops all later kernel messages
to a model that missed it (``[anywidget] Failed to initialize model.``).  What
was chosen, and why (issue 22):

* upstream first: no anywidget release after 0.11.0 exists and the 2 s limit
  was added on purpose (manzt/anywidget#828); plotly 7.2 is the latest plotly;
* the real fix is :mod:`nblib.widgets._frontend`: the views' ``_esm`` is a
  small loader that meets the 2 s easily, loads plotly's bundle *once per
  page* (kept on ``globalThis``; a second view, a re-run or a rebuild reuses it)
  and replays the kernel messages that arrived meanwhile;
* the backstop is :class:`LiveBox`'s kernel-side watchdog: a view whose browser
  side stays behind the kernel is rebuilt once, then replaced by its stored
  picture with a one-line "retry the live view" button;
* ``tests/browser/test_load_e2e.py`` reproduces the failure on demand (other
  JupyterLab servers with Chromium running notebooks at once) and checks both.

The loader also commits a 3-D camera wherever the mouse button is released
(plotly stores it only on a mouse-up on its canvas; a quick drag released
outside left the next update to snap the view back).

Layers
------
A view is a list of :class:`Layer` objects (surface, points or lines), each
belonging to a *group* (``"truth"``, ``"indeterminacy"``, ``"falsity"`` or
another name) and, for control points and polygons, to the control net.
``show(group, visible)`` and ``show_net(visible)`` hide and show them; the
static picture draws what is visible.  Colours, markers and labels come from
:mod:`nblib.style`: control points take their membership's colour, the
polygon lines are grey (``NET_COLOR``).  plotly's 3-D markers have no
triangle, so falsity's points are diamonds there (circles, squares and
diamonds stay distinct without colour).

Examples
--------
>>> from nblib import NBSplineSurface, paper_example
>>> view = MembershipView()
>>> view.set_surface(NBSplineSurface(paper_example(), 4, 3), n=9)
>>> [t.name for t in view.figure.data if t.showlegend]
['truth T', 'indeterminacy I', 'falsity F', 'control net']
>>> view.show("falsity", False)
>>> view.visible_groups()
('truth', 'indeterminacy')
>>> view.static_png()[:4]
b'\\x89PNG'
"""

from __future__ import annotations

import base64
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import ipywidgets as widgets
import numpy as np

from .. import style
from ..basis_setup import BasisState
from ..neutrosophic import MEMBERSHIP_NAMES
from ..plot._png import figure_png

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping, Sequence
    from contextlib import AbstractContextManager
    from typing import Any

    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike

    from ..explore import CurveState
    from ..neutrosophic import ControlNet
    from ..surface import NBSplineSurface, SurfaceGrid
    from ..triples import TripleReport

__all__ = [
    "Layer",
    "MembershipView",
    "BasisView",
    "CurveView",
    "TripleView",
    "LiveBox",
    "camera_angles",
    "camera_eye",
    "PLOTLY_MARKERS",
    "net_lines",
    "rim_lines",
]

PLOTLY_MARKERS = {"truth": "circle", "indeterminacy": "square", "falsity": "diamond"}
"""3-D marker per membership (plotly has no 3-D triangle: falsity is a diamond)."""
VIEW_CONFIG = {"displaylogo": False, "plotGlPixelRatio": 1}
"""plotly config of the views: WebGL at the screen's CSS resolution (plotly's default renders 2x2 pixels
per pixel, four times the work per frame of a drag; under software WebGL that is what limits the frame rate)."""
_TOOLBAR_T = 36  # pixels plotly's toolbar (modebar) takes at the top right of a figure
_LEGEND = dict(
    orientation="h",
    x=0.0,
    xanchor="left",
    y=0.0,
    yanchor="top",
    bgcolor="rgba(255,255,255,0.7)",
)
"""Legends of the 3-D views: one row under the scene, outside it.  Inside the scene (top left, as before) a
rotated view drew its z-axis label under the legend."""
_LEGEND_B = 56  # bottom margin that holds that legend (two rows when the entries do not fit one)


def _title(text):
    """A 3-D view's title: left-aligned, so a long one does not run under the toolbar on the right."""
    return dict(
        text=text, font=dict(size=14), x=0.01, xanchor="left", y=0.985, yanchor="top"
    )


_DASH = {"-": "solid", "--": "dash", "-.": "dashdot", ":": "dot"}
_NET_GREY = "#737373"  # style.NET_COLOR "0.45" as hex, for plotly


def _figure_widget(*args, **kwargs):
    """A plotly ``FigureWidget`` behind nblib's loader (:mod:`nblib.widgets._frontend`): plotly's bundle is
    loaded once per page without anywidget's 2 s deadline, and the browser's echo of an array is tolerated."""
    from ._frontend import _figure_widget_class

    return _figure_widget_class()(*args, **kwargs)


def _plotly_color(c):
    """A matplotlib colour (including grey levels such as ``"0.45"``) as ``#rrggbb``."""
    from matplotlib.colors import to_hex

    return to_hex(c)


def camera_eye(
    elevation: float = 25.0, azimuth: float = -60.0, distance: float = 2.1
) -> dict[str, float]:
    """plotly's camera ``eye`` for matplotlib-style angles in degrees.

    Examples
    --------
    >>> e = camera_eye(0, 0, 2.0)
    >>> round(e["x"], 6), round(e["y"], 6), round(e["z"], 6)
    (2.0, 0.0, 0.0)
    """
    el, az = math.radians(elevation), math.radians(azimuth)
    return {
        "x": distance * math.cos(el) * math.cos(az),
        "y": distance * math.cos(el) * math.sin(az),
        "z": distance * math.sin(el),
    }


def camera_angles(eye: Mapping[str, float]) -> tuple[float, float]:
    """``(elevation, azimuth)`` in degrees of a plotly camera ``eye`` (inverse of :func:`camera_eye`).

    Examples
    --------
    >>> [round(a, 6) for a in camera_angles(camera_eye(30, -45))]
    [30.0, -45.0]
    """
    x, y, z = (float(eye[k]) for k in ("x", "y", "z"))
    return math.degrees(math.atan2(z, math.hypot(x, y))), math.degrees(math.atan2(y, x))


def net_lines(
    x: ArrayLike, y: ArrayLike, z: ArrayLike
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The rows and columns of a control net as one polyline with NaN breaks: ``(X, Y, Z)`` 1-D.

    Examples
    --------
    >>> X, Y, Z = net_lines(np.zeros((2, 3)), np.zeros((2, 3)), np.arange(6.0).reshape(2, 3))
    >>> Z[:8]                      # the two rows, each followed by a break
    array([ 0.,  1.,  2., nan,  3.,  4.,  5., nan])
    >>> Z[8:]                      # the three columns
    array([ 0.,  3., nan,  1.,  4., nan,  2.,  5., nan])
    """
    pts = np.stack(
        [np.asarray(x, float), np.asarray(y, float), np.asarray(z, float)], axis=-1
    )
    lines = [pts[i] for i in range(pts.shape[0])] + [
        pts[:, j] for j in range(pts.shape[1])
    ]
    gap = np.full((1, 3), np.nan)
    out = np.concatenate([np.concatenate([line, gap]) for line in lines])
    return out[:, 0], out[:, 1], out[:, 2]


def rim_lines(
    x: np.ndarray,
    y: np.ndarray,
    z: np.ndarray,
    rows: tuple[int, int],
    cols: tuple[int, int],
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The outline of the grid patch ``rows x cols`` (index ranges, inclusive) as one NaN-broken polyline."""
    a0, a1 = rows
    b0, b1 = cols
    idx: list[tuple[Any, Any]] = [
        (slice(a0, a1 + 1), b0),
        (a1, slice(b0, b1 + 1)),
        (slice(a0, a1 + 1), b1),
        (a0, slice(b0, b1 + 1)),
    ]
    gap = np.full((1, 3), np.nan)
    parts = [np.concatenate([np.column_stack([x[k], y[k], z[k]]), gap]) for k in idx]
    out = np.concatenate(parts)
    return out[:, 0], out[:, 1], out[:, 2]


def _css_color(color):
    """A colour plotly understands: any matplotlib colour as ``#rrggbb`` (``rgb(...)`` strings kept).

    >>> _css_color("0.45"), _css_color("tab:blue"), _css_color("#BB5566")
    ('#737373', '#1f77b4', '#bb5566')
    """
    from matplotlib.colors import to_hex

    if isinstance(color, str) and color.strip().lower().startswith(
        ("rgb(", "rgba(", "hsl(")
    ):
        return color
    try:
        return to_hex(color)
    except ValueError:
        raise ValueError(
            f"Layer color = {color!r} is not a colour (use '#rrggbb' or a matplotlib colour)"
        ) from None


@dataclass
class Layer:
    """One drawable part of a view (one plotly trace, one matplotlib artist).

    kind   ``"surface"`` (2-D grids ``x, y, z``), ``"points"`` or ``"lines"``
           (1-D arrays; NaN breaks a line).
    group  the membership (or other name) the layer belongs to; ``show``
           hides and shows whole groups.
    net    True for control points and polygons (``show_net``).
    color  one colour (``#rrggbb`` or any matplotlib colour); or ``cmap`` (a matplotlib/plotly colour-scale name) to
           colour a surface by ``z`` with a colour bar titled ``label``.
    """

    kind: str
    group: str
    label: str = ""
    color: str = "#000000"
    net: bool = False
    legend: bool = False
    marker: str = "circle"
    size: float = 4.0
    width: float = 2.0
    dash: str = "solid"
    opacity: float = 1.0
    cmap: str | None = None
    clim: tuple | None = None
    x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    y: np.ndarray = field(default_factory=lambda: np.zeros(0))
    z: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        # plotly wants CSS colours; accept any matplotlib colour too (e.g. nblib.style.NET_COLOR = "0.45")
        self.color = _css_color(self.color)

    def trace(self) -> Any:
        """This layer as a plotly trace (``go.Surface`` or ``go.Scatter3d``)."""
        import plotly.graph_objects as go

        common = dict(
            name=self.label or self.group,
            legendgroup="net" if self.net else self.group,
            showlegend=self.legend,
            hoverinfo="skip" if self.net and self.kind == "lines" else None,
        )
        if self.kind == "surface":
            if self.cmap:
                lo, hi = self.clim or (None, None)
                return go.Surface(
                    x=self.x,
                    y=self.y,
                    z=self.z,
                    # coloured by z: plotly's default without a surfacecolor, which would be a second
                    # copy of z in every update (the decision explorer's key I: half the surface's bytes)
                    colorscale=self.cmap,
                    cmin=lo,
                    cmax=hi,
                    showscale=True,
                    opacity=self.opacity,
                    colorbar=dict(title=dict(text=self.label), len=0.7),
                    **common,
                )
            c = self.color
            return go.Surface(
                x=self.x,
                y=self.y,
                z=self.z,
                # one colour: coloured by z on a scale that is c at both ends (a surfacecolor of
                # zeros looked the same and cost plotly a fourth array to send and refine per update)
                colorscale=[[0, c], [1, c]],
                cmin=0,
                cmax=1,
                showscale=False,
                opacity=self.opacity,
                lighting=dict(ambient=0.75, diffuse=0.5, specular=0.05),
                **common,
            )
        if self.kind == "points":
            return go.Scatter3d(
                x=self.x,
                y=self.y,
                z=self.z,
                mode="markers",
                marker=dict(
                    color=self.color,
                    size=self.size,
                    symbol=self.marker,
                    line=dict(color="#ffffff", width=1),
                ),
                **common,
            )
        return go.Scatter3d(
            x=self.x,
            y=self.y,
            z=self.z,
            mode="lines",
            connectgaps=False,
            line=dict(color=self.color, width=self.width, dash=self.dash),
            **common,
        )


class MembershipView:
    """A live 3-D view of membership surfaces with their control nets (plotly ``FigureWidget``).

    Parameters
    ----------
    fields : sequence of str
        The memberships this view can show (default all three), each a
        surface in its :data:`nblib.style.COLORS` colour with a legend entry,
        plus its control points (membership colour and marker) and grey
        control polygon.
    title, zlabel : str
    zrange : (float, float) or None
        Fixed range of the vertical axis (memberships: [0, 1]).
    elevation, azimuth : float
        Initial camera angles in degrees (matplotlib's convention).
    height : int
        Pixels.
    extra : sequence of Layer
        Further layers (e.g. a rim, a marked point), addressed by ``label``
        in :meth:`set_layer`.

    Attributes
    ----------
    figure : plotly.graph_objects.FigureWidget
        The live view, CSS class ``nblib-plot`` (its camera is synced back:
        :attr:`camera`).
    layers : list of Layer
        One per trace, in trace order.
    """

    def __init__(
        self,
        fields: Sequence[str] = MEMBERSHIP_NAMES,
        title: str = "",
        zlabel: str = "membership degree",
        zrange: tuple[float, float] | None = (0.0, 1.0),
        elevation: float = 25.0,
        azimuth: float = -60.0,
        height: int = 520,
        extra: Sequence[Layer] = (),
        net: bool = True,
    ) -> None:
        self.fields = tuple(fields)
        self.layers: list[Layer] = []
        for f in self.fields:
            c = style.COLORS.get(f, "#444444")
            self.layers.append(
                Layer(
                    "surface",
                    f,
                    style.LABELS.get(f, f),
                    c,
                    legend=True,
                    opacity=0.78 if len(self.fields) > 1 else 0.9,
                )
            )
        if net:
            for f in self.fields:
                self.layers.append(
                    Layer("lines", f, f"{f} net", _NET_GREY, net=True, width=2)
                )
                self.layers.append(
                    Layer(
                        "points",
                        f,
                        f"{f} control points",
                        style.COLORS.get(f, "#444444"),
                        net=True,
                        marker=PLOTLY_MARKERS.get(f, "circle"),
                        size=5,
                    )
                )
            # one legend entry for every net (plotly legend group "net"): a one-point line, which
            # draws nothing (set_surface puts it on a control point, so autoranging is unchanged)
            self.layers.append(
                Layer(
                    "lines",
                    "net",
                    "control net",
                    _NET_GREY,
                    net=True,
                    legend=True,
                    x=np.zeros(1),
                    y=np.zeros(1),
                    z=np.zeros(1),
                )
            )
        self.layers.extend(extra)
        self._groups = {layer.group: True for layer in self.layers}
        self._net = True
        self._net_callbacks: list[Callable[[bool], object]] = []
        self.zlabel, self.zrange = zlabel, zrange
        self._title = title
        scene = dict(
            xaxis=dict(title=dict(text="x")),
            yaxis=dict(title=dict(text="y")),
            zaxis=dict(title=dict(text=zlabel), range=list(zrange) if zrange else None),
            aspectmode="manual",
            aspectratio=dict(x=1, y=1, z=0.75),
            camera=dict(eye=camera_eye(elevation, azimuth)),
            uirevision="keep",
            # no hover picking: under software WebGL it costs ~1 s per frame of a drag
            # (60 fps without it; benchmarks/interaction.py)
            hovermode=False,
        )
        self.figure = _figure_widget(
            data=[layer.trace() for layer in self.layers],
            layout=dict(
                template="plotly_white",
                height=height,
                margin=dict(l=0, r=0, t=50, b=_LEGEND_B),
                hovermode=False,
                title=_title(title),
                scene=scene,
                uirevision="keep",
                legend=dict(_LEGEND, itemclick="toggle", groupclick="togglegroup"),
            ),
        )
        self.figure._config = dict(VIEW_CONFIG)
        self.figure.add_class("nblib-plot")
        self.figure.add_class("nblib-view3d")
        # a legend click on "control net" arrives as a restyle of the net traces: follow it
        net_entry = [k for k, layer in enumerate(self.layers) if layer.group == "net"]
        if net_entry:
            self.figure.data[net_entry[0]].on_change(self._net_legend, "visible")

    # ---- data
    def layer(self, label: str) -> Layer:
        """The layer called ``label`` (its ``label``, or ``"<group> surface"`` / ``"<group> net"``)."""
        for layer in self.layers:
            if layer.label == label or (
                layer.kind == "surface" and label == f"{layer.group} surface"
            ):
                return layer
        raise KeyError(f"no layer {label!r} in this view")

    def set_layer(self, label: str, x: ArrayLike, y: ArrayLike, z: ArrayLike) -> None:
        """New arrays for one layer (sent at once unless inside :meth:`batch`)."""
        layer = self.layer(label)
        # contiguous copies: plotly sends them as binary buffers (a strided view goes as a list, and the
        # browser's reply about it then trips plotly's Python side)
        new = [np.ascontiguousarray(a, dtype=float) for a in (x, y, z)]
        # only the arrays that changed (plotly's own comparison re-sends any array holding a NaN,
        # e.g. the breaks of a net's polyline, whose x and y stay put while a membership moves)
        changed = {
            name: a
            for name, a, b in zip("xyz", new, (layer.x, layer.y, layer.z))
            if not (a.shape == b.shape and np.array_equal(a, b, equal_nan=True))
        }
        if not changed:
            return  # nothing to send
        layer.x, layer.y, layer.z = new
        trace = self.figure.data[self.layers.index(layer)]
        trace.update(**changed)

    def batch(self) -> AbstractContextManager[Any]:
        """Context manager: every change inside it reaches the browser as one update (one redraw)."""
        return self.figure.batch_update()

    def set_surface(
        self,
        surface: NBSplineSurface,
        n: int = 33,
        grid: SurfaceGrid | None = None,
        net: ControlNet | None = None,
    ) -> None:
        """Show ``surface`` (an ``NBSplineSurface``): the memberships on a grid and its control net.

        ``grid`` (a ``SurfaceGrid``) may be given instead of ``n``; ``net``
        defaults to ``surface.net``.
        """
        if grid is None:
            grid = surface.evaluate(*surface.params(n))
        net = surface.net if net is None else net
        with self.batch():
            for f in self.fields:
                self.set_layer(f"{f} surface", grid.x, grid.y, grid[f])
                if any(layer.label == f"{f} net" for layer in self.layers):
                    self.set_layer(f"{f} net", *net_lines(net.x, net.y, net.field(f)))
                    self.set_layer(
                        f"{f} control points",
                        np.ravel(net.x),
                        np.ravel(net.y),
                        np.ravel(net.field(f)),
                    )
            if self.fields and any(layer.group == "net" for layer in self.layers):
                f = self.fields[0]
                self.set_layer(
                    "control net", [net.x[0, 0]], [net.y[0, 0]], [net.field(f)[0, 0]]
                )

    @property
    def title(self) -> str:
        """The title over the scene (setting it sends it, inside :meth:`batch` with the rest)."""
        return self._title

    @title.setter
    def title(self, text: str) -> None:
        self._title = text
        self.figure.layout.title.text = text

    # ---- visibility
    def _apply_visibility(self):
        with self.figure.batch_update():
            for layer, trace in zip(self.layers, self.figure.data):
                on = self._groups.get(layer.group, True) and (
                    self._net or not layer.net
                )
                trace.visible = (
                    True if on else ("legendonly" if layer.legend else False)
                )

    def show(self, group: str, visible: bool = True) -> None:
        """Hide or show a membership (its surface, control points and polygon), or another group."""
        if group not in self._groups:
            raise ValueError(f"group = {group!r}; this view has {tuple(self._groups)}")
        self._groups[group] = bool(visible)
        self._apply_visibility()

    def show_only(self, groups: Sequence[str]) -> None:
        """Show exactly the memberships in ``groups`` (other groups keep their state)."""
        for f in self.fields:
            self._groups[f] = f in groups
        self._apply_visibility()

    def show_net(self, visible: bool = True) -> None:
        """Hide or show every control point and control polygon."""
        self._net = bool(visible)
        self._apply_visibility()

    def _net_legend(self, trace, visible):
        on = visible is True
        if on != self._net:
            self.show_net(on)
            for callback in self._net_callbacks:
                callback(on)

    def on_net_toggle(self, callback: Callable[[bool], object]) -> None:
        """``callback(visible)`` when the student hides or shows the net from the legend."""
        self._net_callbacks.append(callback)

    def visible_groups(self) -> tuple[str, ...]:
        """The memberships currently shown (taking legend clicks in the browser into account)."""
        shown = []
        for layer, trace in zip(self.layers, self.figure.data):
            if (
                layer.kind == "surface"
                and layer.group in self.fields
                and trace.visible in (True, None)
            ):
                shown.append(layer.group)
        return tuple(shown)

    # ---- camera
    @property
    def camera(self) -> dict[str, dict[str, float]]:
        """The camera as the student left it: ``{"eye": {...}, "center": {...}, "up": {...}}``.

        Rotating, zooming or panning in the browser changes it (plotly syncs
        the camera back to Python after each drag).
        """
        cam = self.figure.layout.scene.camera
        return {
            k: {a: getattr(getattr(cam, k), a) for a in "xyz"}
            for k in ("eye", "center", "up")
        }

    def angles(self) -> tuple[float, float]:
        """``(elevation, azimuth)`` in degrees of the current camera."""
        return camera_angles(self.camera["eye"])

    # ---- static picture
    def static_axes(self, ax: Axes | None = None) -> Axes:
        """Draw the visible layers with matplotlib, seen from the current camera; returns the axes."""
        from ..plot import plot_layers

        elevation, azimuth = self.angles()
        shown = [
            layer
            for layer, trace in zip(self.layers, self.figure.data)
            if trace.visible in (True, None) and layer.group != "net"
        ]
        return plot_layers(
            shown,
            ax=ax,
            elevation=elevation,
            azimuth=azimuth,
            zlabel=self.zlabel,
            zrange=self.zrange,
            title=self._title,
            net_legend=self._net,
        )

    def static_figure(self) -> Figure:
        """The stored picture as a matplotlib ``Figure``: :meth:`static_axes` with the legend beside the scene."""
        from matplotlib.figure import Figure

        # the scene about as large as before, the legend beside it
        fig = Figure(figsize=(8.6, 5.4))
        ax = self.static_axes(fig.add_subplot(projection="3d"))
        fig.subplots_adjust(left=0.04, right=0.72, bottom=0.02, top=0.98)
        legend = ax.get_legend()
        # beside the scene, never over it (inside the axes it covered a surface seen from above)
        if legend is not None:
            pairs = [
                (handle, text.get_text())
                for handle, text in zip(legend.legend_handles, legend.get_texts())
                if handle is not None
            ]
            handles, labels = [h for h, _ in pairs], [t for _, t in pairs]
            legend.remove()
            fig.legend(
                handles,
                labels,
                loc="center left",
                bbox_to_anchor=(0.76, 0.5),
                fontsize="small",
            )
        return fig

    def static_png(self, dpi: float = 80) -> bytes:
        """The view as a PNG (bytes): the stored picture for code hosts, nbviewer, books and PDF."""
        return figure_png(self.static_figure(), dpi=dpi)

    def _repr_mimebundle_(self, **kwargs):
        return _with_png(self.figure._repr_mimebundle_(**kwargs), self.static_png)


def _with_png(bundle, png):
    """Add ``image/png`` (from the callable ``png``) to a display bundle (dict or (data, metadata))."""
    data = bundle[0] if isinstance(bundle, tuple) else bundle
    if data is None:
        return bundle
    data = dict(data)
    data.setdefault("text/plain", "(interactive view: run the notebook to use it)")
    try:
        data["image/png"] = base64.b64encode(png()).decode("ascii")
    except Exception:  # noqa: BLE001 -- the stored picture is a courtesy; never break the display
        pass
    return (data, bundle[1]) if isinstance(bundle, tuple) else data


class LiveBox(widgets.VBox):
    """A ``VBox`` whose display bundle carries a static PNG beside the live widget, and that never stays blank.

    ``png`` is a callable returning PNG bytes (e.g. a view's
    :meth:`MembershipView.static_png`); it is called when the box is
    displayed, so the stored picture shows the starting state.

    ``kernel`` (for embedding and tests; default: the running IPython kernel)
    is what runs the watchdog: an object with ``io_loop.call_later(seconds,
    callback)``, and optionally ``nblib_activity``, a dict ``{"running": bool,
    "last": time.monotonic() of the last cell's end}`` that says whether the
    kernel is busy (the default kernel's is kept from its cell events).

    When the box is displayed in a kernel, a watchdog (:class:`_LiveWatch`)
    checks that every plotly view inside it really came up: the view's first
    report from the browser must carry the number of the kernel's latest
    update (plotly numbers them, ``_last_trace_edit_id``).  A view whose
    browser side renders but stays behind (anywidget dropped the kernel's
    messages) or never reports is rebuilt once (a new front-end model with
    the current data; plotly's bundle is then already loaded in the page).
    If that fails too, the view is replaced by the stored picture of the
    current state and one line with a button, "retry the live view", which
    rebuilds it again.  Seconds are counted only while the kernel is idle, so
    a long Run All is not mistaken for a dead view.

    Examples
    --------
    >>> box = LiveBox([widgets.Label("hi")], png=lambda: b"\\x89PNG...")
    >>> sorted(box._repr_mimebundle_())
    ['application/vnd.jupyter.widget-view+json', 'image/png', 'text/plain']
    """

    def __init__(
        self,
        children: Sequence[widgets.Widget] = (),
        png: Callable[[], bytes] | None = None,
        *,
        kernel: Any = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(children, **kwargs)
        self._png = png
        self._live = None
        self._kernel = kernel

    def _repr_mimebundle_(self, **kwargs):
        bundle = super()._repr_mimebundle_(**kwargs)
        if self._live is None:
            self._live = _LiveWatch(self)
        self._live.arm()
        return _with_png(bundle, self._png) if self._png is not None else bundle

    @property
    def live_status(self) -> dict[int, str]:
        """``{k: status}`` of the k-th plotly view inside: ``"live"``, ``"waiting"``, ``"rebuilt"`` or ``"picture"``
        (the stored picture and the retry line are shown instead)."""
        return self._live.status() if self._live is not None else {}


_ACTIVITY = {"running": False, "last": 0.0, "hooked": False}


def _kernel():
    """The running ipykernel (or None: plain Python, a test, a kernel without an IOLoop)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover
        return None
    ip = get_ipython()
    kernel = getattr(ip, "kernel", None)
    if kernel is None or getattr(kernel, "io_loop", None) is None:
        return None
    if not _ACTIVITY["hooked"]:
        import time

        def pre(*_a, **_k):
            _ACTIVITY["running"] = True

        def post(*_a, **_k):
            _ACTIVITY["running"], _ACTIVITY["last"] = False, time.monotonic()

        ip.events.register("pre_run_cell", pre)
        ip.events.register("post_run_cell", post)
        _ACTIVITY["hooked"] = True
        _ACTIVITY["running"] = True  # called from inside a cell
    return kernel


def _reopen(fig):
    """A new front-end model for ``fig`` holding its current data and layout.

    The old comm is detached, not closed: a view of the old model that is still drawing would otherwise
    raise "no comm channel defined" in the page when it reports back (its reports, if any, carry old
    edit numbers, which plotly ignores).
    """
    from copy import deepcopy

    from ipywidgets.widgets.widget import _instances

    old = fig.comm
    if old is not None:
        _instances.pop(old.comm_id, None)
        fig.__dict__.setdefault("_nblib_old_comms", []).append(old)
        fig.comm = None
    fig._model_id = None
    fig._widget_data = deepcopy(fig._data)
    fig._widget_layout = deepcopy(fig._layout)
    fig._trace_edit_in_process = fig._layout_edit_in_process = False
    fig._nblib_open_edit_id = (
        fig._last_trace_edit_id
    )  # what the new front-end model starts from
    fig.open()


def _live_timeout(default: float) -> float:
    """``NBLIB_LIVE_TIMEOUT`` (seconds, a number > 0 and at most 3600), else ``default``.

    How long an idle kernel waits for a displayed live view to report from the browser before
    :class:`LiveBox` rebuilds it (and, after a second wait, shows the stored picture): a lecturer
    whose class machines are slow may raise it, a test lowers it. A value that is not such a number
    is named in a warning and the default is used: a watchdog must never stop a view from showing.

    >>> import os
    >>> os.environ["NBLIB_LIVE_TIMEOUT"] = "5"
    >>> _live_timeout(30.0)
    5.0
    >>> os.environ["NBLIB_LIVE_TIMEOUT"] = "soon"
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     _live_timeout(30.0)
    30.0
    >>> print(caught[0].message)
    NBLIB_LIVE_TIMEOUT = 'soon'; expected a number of seconds, 0 < seconds <= 3600; using 30
    >>> del os.environ["NBLIB_LIVE_TIMEOUT"]
    """
    import math
    import os
    import warnings

    text = os.environ.get("NBLIB_LIVE_TIMEOUT")
    if text is None or not text.strip():
        return default
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not 0 < value <= 3600:
        warnings.warn(
            f"NBLIB_LIVE_TIMEOUT = {text!r}; expected a number of seconds, "
            f"0 < seconds <= 3600; using {default:g}",
            stacklevel=3,
        )
        return default
    return value


class _LiveWatch:
    """The watchdog of a :class:`LiveBox` (see there); one tick per second on the kernel's IOLoop."""

    IDLE_S = 10.0  # idle-kernel seconds a rendered view may take to answer the probe
    UNSEEN_S = 30.0  # idle-kernel seconds a displayed view may take to report at all
    # (both read at every tick: NBLIB_LIVE_TIMEOUT, when set, replaces UNSEEN_S and caps IDLE_S)
    QUIET_S = 1.0  # the kernel counts as idle this long after a cell finished

    def __init__(self, box):
        self.box = box
        self.state = {}
        self.kernel = None
        self.ticking = False

    def figures(self):
        """``[(figure, parent box), ...]`` for every plotly view inside the box."""
        from plotly.basewidget import BaseFigureWidget

        found = []

        def walk(parent):
            for child in parent.children:
                if isinstance(child, BaseFigureWidget):
                    found.append((child, parent))
                elif isinstance(child, widgets.Box):
                    walk(child)

        walk(self.box)
        return found

    def status(self):
        return {k: st["status"] for k, st in enumerate(self.state.values())}

    def arm(self):
        self.kernel = self.box._kernel if self.box._kernel is not None else _kernel()
        if self.kernel is None:
            return
        for fig, parent in self.figures():
            st = self.state.get(id(fig))
            if st is None:
                st = self.state[id(fig)] = dict(
                    fig=fig, parent=parent, rebuilt=0, status="waiting"
                )
                fig.observe(self._report, names="_js2py_traceDeltas")
            if st["status"] in (
                "waiting",
                "rebuilt",
            ):  # (again) on its way to the browser
                st.update(seen=False, probed=False, idle=0.0)
        self._schedule()

    def _schedule(self):
        if not self.ticking and any(
            st["status"] in ("waiting", "rebuilt") for st in self.state.values()
        ):
            self.ticking = True
            self.kernel.io_loop.call_later(1.0, self._tick)

    def _report(self, change):
        msg, fig = change["new"], change["owner"]
        st = self.state.get(id(fig))
        if not msg or st is None or st["status"] in ("live", "picture"):
            return
        st["seen"] = True
        edit = msg.get("trace_edit_id")
        # the latest update, or any update the kernel sent after the model opened: the browser applies
        # the kernel's messages (perhaps behind). A dead model only ever reports the number it opened with.
        if edit == fig._last_trace_edit_id or (
            isinstance(edit, int) and edit > getattr(fig, "_nblib_open_edit_id", 0)
        ):
            st["status"] = "live"
        elif not st["probed"]:
            self._probe(st)

    def _probe(self, st):
        """An empty restyle: a live view answers it with the new edit number."""
        st["probed"], st["idle"] = True, 0.0
        try:
            st["fig"]._send_restyle_msg({}, trace_indexes=[0] if st["fig"].data else [])
        except Exception:  # noqa: BLE001 -- the watchdog must never raise into the kernel
            pass

    def _tick(self):
        import time

        self.ticking = False
        unseen_s = _live_timeout(self.UNSEEN_S)
        idle_s = min(self.IDLE_S, unseen_s)
        activity = getattr(self.kernel, "nblib_activity", _ACTIVITY)
        idle = (
            not activity["running"]
            and time.monotonic() - activity["last"] >= self.QUIET_S
        )
        for st in list(self.state.values()):
            if st["status"] not in ("waiting", "rebuilt") or not idle:
                continue
            st["idle"] += 1.0
            if st["seen"] and not st["probed"]:
                self._probe(st)
            elif (st["seen"] and st["idle"] >= idle_s) or st["idle"] >= unseen_s:
                try:
                    self._dead(st)
                except Exception:  # noqa: BLE001 -- never raise into the kernel's loop
                    st["status"] = "live"
        self._schedule()

    def _dead(self, st):
        if st["rebuilt"] == 0:
            st["rebuilt"] += 1
            self._rebuild(st)
            st["status"] = "rebuilt"
        else:
            self._picture(st)

    def _rebuild(self, st):
        fig, parent = st["fig"], st["parent"]
        _reopen(fig)
        kids = list(parent.children)
        if fig not in kids and st.get("placeholder") in kids:
            kids[kids.index(st["placeholder"])] = fig
        parent.children = tuple(kids)
        parent.send_state("children")  # the same Python object, a new model id
        st.update(seen=False, probed=False, idle=0.0)

    def _picture(self, st):
        """The stored picture of the current state and one line back to the live view."""
        st["status"] = "picture"
        fig, parent = st["fig"], st["parent"]
        try:
            png = self.box._png() if self.box._png is not None else b""
        except Exception:  # noqa: BLE001
            png = b""
        button = widgets.Button(
            description="retry the live view",
            icon="refresh",
            layout=widgets.Layout(width="auto"),
        )
        button.add_class("nblib-live-retry")
        line = widgets.HBox(
            [
                widgets.Label(
                    "The live view did not start in this browser; "
                    "the picture shows the current state."
                ),
                button,
            ]
        )
        holder = widgets.VBox(
            ([widgets.Image(value=png, format="png")] if png else []) + [line]
        )
        holder.add_class("nblib-live-fallback")
        st["placeholder"] = holder
        kids = list(parent.children)
        if fig in kids:
            kids[kids.index(fig)] = holder
            parent.children = tuple(kids)

        def retry(_button):
            st["rebuilt"] = 1  # a failed retry shows the picture again
            self._rebuild(st)
            st["status"] = "rebuilt"
            self._schedule()

        button.on_click(retry)


# --------------------------------------------------------------------------- 2-D: the curve editor's view
_SHAPE_PATHS = {  # pixel paths around the anchor (plotly's pixel y grows upwards here)
    "truth": None,  # a circle
    "indeterminacy": "M-5,-5 L5,-5 L5,5 L-5,5 Z",
    "falsity": "M-6,-5 L6,-5 L0,6 Z",
}


def _handle(xref, yref, x, y, color, kind="circle", size=6):
    """A draggable control-point handle: a pixel-sized shape anchored at (x, y) in data units."""
    shape = dict(
        xref=xref,
        yref=yref,
        xsizemode="pixel",
        ysizemode="pixel",
        xanchor=float(x),
        yanchor=float(y),
        fillcolor=color,
        line=dict(color="#ffffff", width=1),
        layer="above",
        editable=True,
    )
    if kind == "circle" or _SHAPE_PATHS.get(kind) is None:
        shape.update(type="circle", x0=-size, x1=size, y0=-size, y1=size)
    else:
        shape.update(type="path", path=_SHAPE_PATHS[kind])
    return shape


class CurveView:
    """The curve editor's live 2-D view: the plane, the memberships along the curve, the basis.

    Left: the control polygon (grey) and the curve ``(x(t), y(t))`` in the
    plane, each control point a handle the mouse can drag.  Right, top: the
    three membership curves ``truth(t)``, ``indeterminacy(t)``,
    ``falsity(t)`` (:mod:`nblib.style` colours and dashes), each control value
    a handle at its Greville abscissa that the mouse drags up or down.
    Right, bottom: the basis functions ``N_{i,order}(t)``; the one of the
    point moved last is drawn thick.

    Drags arrive in Python when the mouse button is released (plotly syncs
    the moved shape); :meth:`on_move` registers what to do then.
    """

    def __init__(
        self, n_ctrl: int, height: int = 560, memberships: bool = True
    ) -> None:
        import plotly.graph_objects as go
        from plotly.subplots import make_subplots

        self.n_ctrl = int(n_ctrl)
        self.memberships = bool(memberships)
        fig = make_subplots(
            rows=2,
            cols=2,
            specs=[[{"rowspan": 2}, {}], [None, {}]],
            column_widths=[0.5, 0.5],
            horizontal_spacing=0.08,
            vertical_spacing=0.12,
            subplot_titles=(
                "the plane: drag a control point",
                "memberships along the curve",
                "basis functions",
            ),
        )
        grey = _plotly_color(style.NET_COLOR)
        fig.add_trace(
            go.Scatter(
                x=[],
                y=[],
                # invisible markers the size of a handle: the plane's autorange leaves room for
                # the handles at its edges (a bare line gets no padding: P_0 sat half outside)
                mode="lines+markers",
                marker=dict(size=2 * self.HANDLE_PX, color="rgba(0,0,0,0)"),
                line=dict(color=grey, width=1.5),
                name="control polygon",
            ),
            1,
            1,
        )
        fig.add_trace(
            go.Scatter(
                x=[],
                y=[],
                mode="lines",
                line=dict(color="#000000", width=3),
                name="curve",
            ),
            1,
            1,
        )
        # the three memberships' control polygons in one trace (gaps between them): a trace fewer
        # is a little less work for plotly on every redraw, and for the deltas it sends back
        fig.add_trace(
            go.Scatter(
                x=[],
                y=[],
                mode="lines",
                line=dict(color=grey, width=1),
                showlegend=False,
                name="membership control values",
                visible=self.memberships,
            ),
            1,
            2,
        )
        for f in MEMBERSHIP_NAMES:
            fig.add_trace(
                go.Scatter(
                    x=[],
                    y=[],
                    mode="lines",
                    name=style.LABELS[f],
                    visible=self.memberships,
                    line=dict(
                        color=style.COLORS[f],
                        width=2.5,
                        dash=_DASH.get(style.LINESTYLES[f], "solid"),
                    ),
                ),
                1,
                2,
            )
        for i in range(self.n_ctrl):
            fig.add_trace(
                go.Scatter(
                    x=[],
                    y=[],
                    mode="lines",
                    line=dict(color="#999999", width=1.2),
                    showlegend=False,
                    name=f"N_{i}",
                ),
                2,
                2,
            )
        # the basis function of the point moved last, drawn thick by a trace of its own (restyling a
        # trace's line and data together makes plotly's browser side send back arrays Python cannot read)
        fig.add_trace(
            go.Scatter(
                x=[],
                y=[],
                mode="lines",
                line=dict(color="#000000", width=3),
                showlegend=False,
                name="N of the moved point",
            ),
            2,
            2,
        )
        # the ends of the parameter range (dotted): with uniform knots the end handles lie beyond them
        fig.add_trace(
            go.Scatter(
                x=[],
                y=[],
                mode="lines",
                line=dict(color="#999999", width=1, dash="dot"),
                showlegend=False,
                name="ends of the parameter range",
                visible=self.memberships,
            ),
            1,
            2,
        )
        self.height = int(height)
        # top margin: the panel titles sit below plotly's toolbar (at t=40 it covered the right-hand titles)
        fig.update_layout(
            template="plotly_white",
            height=height,
            hovermode=False,
            dragmode=False,
            margin=dict(l=40, r=10, t=_TOOLBAR_T + 30, b=30),
            uirevision="keep",
            legend=dict(orientation="h", x=0.55, y=-0.06),
        )
        fig.update_yaxes(scaleanchor="x", scaleratio=1, row=1, col=1)
        fig.update_yaxes(
            range=list(self.value_range()), title_text="membership", row=1, col=2
        )
        fig.update_yaxes(range=[-0.05, 1.05], row=2, col=2)
        fig.update_xaxes(title_text="t", row=2, col=2)
        self.figure = _figure_widget(fig)
        self.figure._config = dict(VIEW_CONFIG, edits={"shapePosition": True})
        self.figure.add_class("nblib-plot")
        self.figure.add_class("nblib-view2d")
        self.state: CurveState | None = None
        self.selected: int | None = None
        self._busy = False
        self._callbacks: list[Callable[[str, int, float, float], object]] = []
        # trace index -> {"x": array, "y": array} as last sent to the browser
        self._sent: dict[int, dict[str, np.ndarray]] = {}
        self.figure.layout.on_change(self._shapes_changed, "shapes")

    HANDLE_PX = 8
    """Half a handle's width in pixels, with its white rim and one pixel more: what a margin must hold."""
    T_MARGIN = 0.06
    """Margin of the parameter axes, as a fraction of the span shown (at least 8 pixels from 380 pixels of
    figure width up): a handle at the first or last Greville abscissa is drawn whole."""

    # shape k: 0..n-1 plane points, then n per membership (truth, indeterminacy, falsity)
    def handle_index(self, kind: str, i: int) -> int:
        """Index in ``layout.shapes`` of the handle of point ``i`` (``kind``: ``"point"`` or a membership)."""
        return (
            i
            if kind == "point"
            else self.n_ctrl * (1 + MEMBERSHIP_NAMES.index(kind)) + i
        )

    def value_range(self) -> tuple[float, float]:
        """The membership axis: ``[0, 1]`` and a margin that holds a whole handle at 0 and at 1.

        The margin is at least 0.06 and grows for a low view, where a
        handle's pixels are a larger share of the panel.
        """
        # the figure's top and bottom margins; one right-hand panel (vertical spacing 0.12)
        plot_px = self.height - (_TOOLBAR_T + 30) - 30
        panel_px = max(plot_px * (1 - 0.12) / 2, 1.0)
        need = self.HANDLE_PX / max(panel_px - 2 * self.HANDLE_PX, 1.0)
        margin = max(0.06, need)
        return (-margin, 1.0 + margin)

    def t_range(self, state: CurveState) -> tuple[float, float]:
        """The parameter axis of the membership and basis panels for ``state`` (a ``CurveState``).

        ``state.shown_range`` (the parameter range and every Greville
        abscissa, so with uniform knots the end handles too) widened by
        :attr:`T_MARGIN` on each side.
        """
        lo, hi = state.shown_range
        pad = self.T_MARGIN * (hi - lo)
        return (lo - pad, hi + pad)

    def anchors(self, state: CurveState) -> list[tuple[float, float]]:
        """Where each handle of ``state`` belongs, in the order of ``layout.shapes``: ``(x, y)`` in data units.

        A plane handle at its control point ``(x_i, y_i)``; a membership
        handle at ``(greville_i, value_i)`` -- the Greville abscissa of the
        knot vector in use.
        """
        poly = state.polygon
        out = [(float(poly.x[i]), float(poly.y[i])) for i in range(self.n_ctrl)]
        if self.memberships:
            g = state.greville
            for f in MEMBERSHIP_NAMES:
                v = poly.field(f)
                out += [(float(g[i]), float(v[i])) for i in range(self.n_ctrl)]
        return out

    def _handles(self, state: CurveState) -> list[dict[str, Any]]:
        at = self.anchors(state)
        shapes = [_handle("x", "y", *at[i], "#333333") for i in range(self.n_ctrl)]
        if self.memberships:
            for k, f in enumerate(MEMBERSHIP_NAMES):
                shapes += [
                    _handle("x2", "y2", *xy, style.COLORS[f], kind=f)
                    for xy in at[self.n_ctrl * (1 + k) : self.n_ctrl * (2 + k)]
                ]
        return shapes

    def _traces(self, state: CurveState) -> dict[int, tuple[ArrayLike, ArrayLike]]:
        """``{trace index: (x, y)}`` of everything drawn for ``state``."""
        poly, v, t, n = state.polygon, state.values, state.t, self.n_ctrl
        nan = np.full(1, np.nan)
        g = state.greville
        out: dict[int, tuple[ArrayLike, ArrayLike]] = {
            0: (poly.x, poly.y),
            1: (v["x"], v["y"]),
            2: (
                np.concatenate([g, nan, g, nan, g]),
                np.concatenate(
                    [poly.truth, nan, poly.indeterminacy, nan, poly.falsity]
                ),
            ),
        }
        for k, f in enumerate(MEMBERSHIP_NAMES):
            out[3 + k] = (t, v[f])
        for i in range(n):
            out[6 + i] = (t, state.N[:, i])
        if self.selected is not None:
            out[6 + n] = (t, state.N[:, self.selected])
        (lo, hi), (a, b) = (float(t[0]), float(t[-1])), self.value_range()
        out[7 + n] = ([lo, lo, np.nan, hi, hi], [a, b, np.nan, a, b])
        return out

    def draw(self, state: CurveState, selected: int | None = None) -> None:
        """Show ``state`` (a :class:`nblib.explore.CurveState`): what changed, in one update.

        Only the arrays that differ from what the browser holds are sent
        (after a drag of a point: the polygon, the curve and the thick
        basis function), and only the handles that are not where they
        belong (a membership handle snaps back to its Greville abscissa; a
        refused drag jumps back); the axes are set only when their range
        changes (order, knots).  Traces are never rebuilt.
        """
        self.state = state
        self.selected = selected if selected is not None else self.selected
        data, layout = self.figure.data, self.figure.layout
        self._busy = True
        try:
            with self.figure.batch_update():
                for k, (x, y) in self._traces(state).items():
                    # binary buffers, not lists (see set_layer)
                    new = {"x": np.asarray(x, float), "y": np.asarray(y, float)}
                    old = self._sent.get(k, {})
                    changed = {
                        a: np.ascontiguousarray(b)
                        for a, b in new.items()
                        if a not in old or not np.array_equal(old[a], b, equal_nan=True)
                    }
                    if changed:
                        data[k].update(**changed)
                        self._sent[k] = new
                want, shown = self.anchors(state), self._shown_anchors()
                moved = [
                    k for k, xy in enumerate(want) if k >= len(shown) or xy != shown[k]
                ]
                # many moved (new handles, order, knots): all at once; a few (a snap back, a refusal): those
                if len(shown) != len(want) or len(moved) > 3:
                    layout.shapes = self._handles(state)
                for k in moved if len(moved) <= 3 else ():
                    layout.shapes[k].update(xanchor=want[k][0], yanchor=want[k][1])
                t_range = list(self.t_range(state))
                for axis in (layout.xaxis2, layout.xaxis3):
                    if axis.range is None or list(axis.range) != t_range:
                        axis.range = t_range
                # no figure title: state.text is the editor's status line (it was shown twice)
        finally:
            self._busy = False

    def on_move(self, callback: Callable[[str, int, float, float], object]) -> None:
        """``callback(kind, i, x, y)`` after a handle is dragged (``kind``: ``"point"`` or a membership)."""
        self._callbacks.append(callback)

    def _shown_anchors(self) -> list[tuple[float | None, float | None]]:
        """``(xanchor, yanchor)`` of every shape as the figure holds them (the browser's drags included).

        Read from the figure's own layout dictionary: plotly's property
        objects cost about 0.2 ms per read, 40 reads a drag."""
        return [
            (shape.get("xanchor"), shape.get("yanchor"))
            for shape in self.figure._layout.get("shapes", ())
        ]

    def _shapes_changed(self, layout: Any, shapes: Any) -> None:
        if self._busy or self.state is None:
            return
        for k, ((x, y), (want_x, want_y)) in enumerate(
            zip(self._shown_anchors(), self.anchors(self.state))
        ):
            if x is None or y is None:
                continue
            if abs(x - want_x) > 1e-12 or abs(y - want_y) > 1e-12:
                kind = (
                    "point"
                    if k < self.n_ctrl
                    else MEMBERSHIP_NAMES[k // self.n_ctrl - 1]
                )
                i = k % self.n_ctrl
                for cb in self._callbacks:
                    cb(kind, i, float(x), float(y))
                return

    def static_png(self, dpi: int = 72) -> bytes:
        """The view as a PNG (matplotlib, :func:`nblib.plot.plot_curve_state`), with the live view's axes.

        The membership and basis panels span :meth:`t_range` and the
        membership axis :meth:`value_range`, so the end handles are drawn
        whole; dotted lines mark the ends of the parameter range there.
        """
        from matplotlib.figure import Figure

        from ..plot import plot_curve_state

        state = self.state
        if state is None:  # nothing drawn yet: the refusal plot_curve_state gives
            raise TypeError("state = None (NoneType); expected a CurveState")
        fig = Figure(figsize=(11, 4.8))
        _, mem, bas = plot_curve_state(
            state, fig=fig, selected=self.selected, memberships=self.memberships
        )
        t_range = self.t_range(state)
        mem.set(xlim=t_range, ylim=self.value_range())
        bas.set(xlim=t_range)
        return figure_png(fig, dpi=dpi)


# --------------------------------------------------------------------------- 2-D: a basis (notebook 03)
def _plotly_dash(dash: object, width: float) -> str:
    """A matplotlib line style of :data:`nblib.style.SERIES` as plotly's ``line.dash``.

    >>> _plotly_dash("-.", 2), _plotly_dash((0, (5, 1, 1, 1)), 2)
    ('dashdot', '10px,2px,2px,2px')
    """
    # matplotlib's (offset, (on, off, ...)), in line widths
    if isinstance(dash, (tuple, list)):
        return ",".join(f"{v * width:g}px" for v in dash[1])
    return _DASH.get(str(dash), "solid")


class BasisView:
    """The basis explorer's live 2-D view: every ``N_{i,order}(t)`` of one knot vector (plotly).

    One line trace per basis function, made once for the most functions the
    explorer offers (colour and line style of :data:`nblib.style.SERIES`, so
    neighbours differ in dash as well as colour; from the eighth function on
    the colours repeat with the next dash); a change sends only the
    arrays that changed, in one ``batch_update``, and hides the traces not in
    use.  The distinct knots of the parameter range are ticks on the axis,
    a repeated one labelled with its multiplicity (``×2``).  The legend sits
    outside the plotting area, on the right, where it covers no peak.

    Parameters
    ----------
    max_functions : int
        Traces to make (the explorer's ``max_ctrl``).
    name, param : str
        The functions' letter and the parameter (``"N"``, ``"t"``).
    height : int
        Pixels.
    n : int
        Parameters per curve (the knots themselves are added).

    Examples
    --------
    >>> from nblib.basis_setup import basis_state
    >>> view = BasisView(6, param="t")
    >>> view.draw(basis_state(3, 5, "custom", [0.5, 0.5]))
    >>> [t.name for t in view.figure.data if t.visible is True][:2]
    ['N<sub>0,3</sub>(t)', 'N<sub>1,3</sub>(t)']
    >>> list(view.figure.data[-1].text)      # the knot ticks: clamped ends, a double knot
    ['×3', '×2', '×3']
    >>> view.static_png()[:4]
    b'\\x89PNG'
    """

    def __init__(
        self,
        max_functions: int,
        name: str = "N",
        param: str = "u",
        height: int = 360,
        n: int = 301,
    ) -> None:
        import plotly.graph_objects as go

        self.name, self.param, self.n = name, param, int(n)
        self.state: BasisState | None = None
        self._width = 2.5
        traces = []
        for i in range(int(max_functions)):
            color, dash = style.series_style(i)
            traces.append(
                go.Scatter(
                    x=np.zeros(0),
                    y=np.zeros(0),
                    mode="lines",
                    name=f"{name}<sub>{i}</sub>",
                    visible=False,
                    line=dict(
                        color=_css_color(color),
                        width=self._width,
                        dash=_plotly_dash(dash, self._width),
                    ),
                )
            )
        traces.append(
            go.Scatter(
                x=np.zeros(0),
                y=np.zeros(0),
                mode="markers+text",
                text=[],
                textposition="top center",
                textfont=dict(size=12, color="#000000"),
                marker=dict(
                    symbol="line-ns-open",
                    size=14,
                    color="#000000",
                    line=dict(width=1.5, color="#000000"),
                ),
                name="knots",
                showlegend=False,
                cliponaxis=False,
            )
        )
        self.figure = _figure_widget(
            data=traces,
            layout=dict(
                template="plotly_white",
                height=height,
                margin=dict(l=50, r=10, t=_TOOLBAR_T + 12, b=45),
                hovermode=False,
                dragmode=False,
                title=dict(text="", font=dict(size=14), x=0.01, xanchor="left", y=0.97),
                xaxis=dict(title=dict(text=param), zeroline=False),
                yaxis=dict(range=[-0.06, 1.12], zeroline=False),
                showlegend=True,
                legend=dict(x=1.01, xanchor="left", y=1.0, yanchor="top"),
                uirevision="keep",
            ),
        )
        self.figure._config = dict(VIEW_CONFIG)
        self.figure.add_class("nblib-plot")
        self.figure.add_class("nblib-view2d")

    def curves(self, state: BasisState) -> tuple[np.ndarray, np.ndarray]:
        """``(t, B)``: the parameters drawn (``n`` equally spaced plus the knots) and ``B[a, i] = N_i(t_a)``."""
        from ..basis import basis_matrix

        lo, hi = state.parameter_range
        inside = [v for v in state.knots if lo <= v <= hi]
        t = np.unique(np.concatenate([np.linspace(lo, hi, self.n), inside]))
        return t, basis_matrix(t, state.knots, state.order)

    def draw(self, state: BasisState) -> None:
        """Show the basis of ``state`` (a :class:`nblib.basis_setup.BasisState`) in one update."""
        t, B = self.curves(state)
        lo, hi = state.parameter_range
        knots = np.asarray(state.knots, dtype=float)
        ticks, counts = np.unique(
            knots[(knots >= lo) & (knots <= hi)], return_counts=True
        )
        name, order, param = self.name, state.order, self.param
        data = self.figure.data
        with self.figure.batch_update():
            for i, trace in enumerate(data[:-1]):
                if i < state.n_ctrl:
                    # plotly sends a property only when its value changed (the shared t often does not)
                    trace.x, trace.y = t, np.ascontiguousarray(B[:, i])
                    trace.name = f"{name}<sub>{i},{order}</sub>({param})"
                    trace.visible = True
                else:
                    trace.visible = False
            data[-1].x, data[-1].y = ticks, np.zeros(ticks.size)
            data[-1].text = [f"×{c}" if c > 1 else "" for c in counts]
            self.figure.layout.xaxis.range = [lo, hi]
            self.figure.layout.title.text = (
                f"{name}<sub>i,{order}</sub>({param}), {state.kind} knots"
            )
        self.state = state

    def static_png(self, dpi: int = 72) -> bytes:
        """The view as a PNG (matplotlib, :func:`nblib.plot.plot_basis`; legend outside on the right)."""
        from matplotlib.figure import Figure

        from ..plot import plot_basis

        fig = Figure(figsize=(8.2, 3.4))
        ax = fig.add_subplot()
        s = self.state
        if s is not None:
            plot_basis(list(s.knots), s.order, ax=ax, name=self.name, param=self.param)
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
            ax.set_ylim(-0.06, 1.12)
            ax.set_title(
                f"${self.name}_{{i,{s.order}}}({self.param})$, {s.kind} knots",
                fontsize="medium",
            )
        return figure_png(fig, dpi=dpi)


# --------------------------------------------------------------------------- 3-D: the (T, I, F) cube
class TripleView:
    """A live 3-D view of the unit cube of (truth, indeterminacy, falsity) triples (notebook 01).

    The cube's edges (grey), the triangle ``T + I + F = 1, T + F <= 1`` where
    the intuitionistic triples lie (purple), the segment ``T + F = 1, I = 0``
    of the fuzzy ones (orange) and the triple itself, coloured by its most
    special kind, with a dotted line down to the floor.  The mouse turns the
    cube; :meth:`show` moves the triple (one update, camera kept).
    """

    KIND_COLORS = {
        "fuzzy": "#EE7733",
        "intuitionistic fuzzy": "#AA3377",
        "neutrosophic": "#000000",
    }

    def __init__(
        self, height: int = 480, elevation: float = 18.0, azimuth: float = -130.0
    ) -> None:
        import plotly.graph_objects as go

        corners = [(a, b, c) for a in (0, 1) for b in (0, 1) for c in (0, 1)]
        ex: list[float | None] = []
        ey: list[float | None] = []
        ez: list[float | None] = []
        for p in corners:
            for q in corners:
                if sum(abs(u - v) for u, v in zip(p, q)) == 1 and p < q:
                    for axis, vals in zip((ex, ey, ez), zip(p, q)):
                        axis.extend([*vals, None])
        k = self.KIND_COLORS
        traces = [
            go.Scatter3d(
                x=ex,
                y=ey,
                z=ez,
                mode="lines",
                line=dict(color="#999999", width=2),
                name="neutrosophic: the whole cube",
            ),
            go.Mesh3d(
                x=[1, 0, 0],
                y=[0, 1, 0],
                z=[0, 0, 1],
                i=[0],
                j=[1],
                k=[2],
                color=k["intuitionistic fuzzy"],
                opacity=0.3,
                name="intuitionistic: I = 1 - T - F",
                showlegend=True,
            ),
            go.Scatter3d(
                x=[1, 0],
                y=[0, 0],
                z=[0, 1],
                mode="lines",
                line=dict(color=k["fuzzy"], width=8),
                name="fuzzy: T + F = 1, I = 0",
            ),
            go.Scatter3d(
                x=[0, 0],
                y=[0, 0],
                z=[0, 0],
                mode="lines",
                line=dict(color="#000000", width=2, dash="dot"),
                showlegend=False,
                name="drop line",
            ),
            go.Scatter3d(
                x=[0],
                y=[0],
                z=[0],
                mode="markers",
                name="the triple",
                marker=dict(
                    size=8, color="#000000", line=dict(color="#ffffff", width=1)
                ),
            ),
        ]
        scene = dict(
            xaxis=dict(title=dict(text="truth T"), range=[0, 1]),
            yaxis=dict(title=dict(text="indeterminacy I"), range=[0, 1]),
            zaxis=dict(title=dict(text="falsity F"), range=[0, 1]),
            aspectmode="cube",
            camera=dict(eye=camera_eye(elevation, azimuth, 2.0)),
            uirevision="keep",
            hovermode=False,
        )
        self.figure = _figure_widget(
            data=traces,
            layout=dict(
                template="plotly_white",
                height=height,
                margin=dict(l=0, r=0, t=50, b=_LEGEND_B),
                hovermode=False,
                scene=scene,
                uirevision="keep",
                legend=dict(_LEGEND),
            ),
        )
        self.figure._config = dict(VIEW_CONFIG)
        self.figure.add_class("nblib-plot")
        self.figure.add_class("nblib-view3d")
        self.report: TripleReport | None = None

    def show(self, report: TripleReport) -> None:
        """Move the marked triple to ``report`` (a :class:`nblib.triples.TripleReport`)."""
        self.report = report
        t, i, f = report.truth, report.indeterminacy, report.falsity
        color = self.KIND_COLORS[report.kinds[0]]
        with self.figure.batch_update():
            self.figure.data[3].update(x=[t, t], y=[i, i], z=[0.0, f])
            self.figure.data[4].update(x=[t], y=[i], z=[f], marker=dict(color=color))
            self.figure.layout.title = _title(
                f"({t:g}, {i:g}, {f:g}): " + ", ".join(report.kinds)
            )

    @property
    def camera(self) -> dict[str, dict[str, float]]:
        """The camera as the student left it: ``{"eye": {...}, "center": {...}, "up": {...}}``."""
        cam = self.figure.layout.scene.camera
        return {
            k: {a: getattr(getattr(cam, k), a) for a in "xyz"}
            for k in ("eye", "center", "up")
        }

    def static_png(self, dpi: float = 72) -> bytes:
        """The cube as a PNG (matplotlib, :func:`nblib.plot.plot_triple_cube`, seen from the current camera)."""
        from matplotlib.figure import Figure

        from ..plot import plot_triple_cube

        elevation, azimuth = camera_angles(self.camera["eye"])
        fig = Figure(figsize=(5.2, 4.6))
        plot_triple_cube(
            self.report,
            ax=fig.add_subplot(projection="3d"),
            elev=elevation,
            azim=azimuth,
        )
        return figure_png(fig, dpi=dpi)
