"""13: the coast rule: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

from ..geodata import SEA_RULE_DEFAULTS, ElevationGrid, GridMemberships
from ._controller import (
    _box,
    _Controller,
    _instance,
    _message_widget,
    _plot_widget,
    _show_png,
    _status_widget,
)
from .views import LiveBox

_COAST_CONTROLS = (
    ("depth_scale", "depth scale (m)"),
    ("height_scale", "height scale (m)"),
    ("reach", "reach (grid steps)"),
    ("flag_indeterminacy", "flag indeterminacy"),
)


def _coast_summary(memberships):
    """One line about a rule's result: shares of the map by membership thresholds."""
    m = memberships
    return (
        f"truth >= 0.8 on {np.mean(m.truth >= 0.8):.0%} of the grid points, "
        f"falsity >= 0.8 on {np.mean(m.falsity >= 0.8):.0%}, "
        f"indeterminacy >= 0.5 on {np.mean(m.indeterminacy >= 0.5):.0%}"
    )


def _coast_figure(grid, memberships):
    """The three membership maps on a Figure made without pyplot."""
    from ..plot.maps import plot_rule

    fig = Figure(figsize=(13.5, 3.9), layout="constrained")
    plot_rule(grid, memberships, axes=fig.subplots(1, 3))
    return fig


class _CoastPicture:
    """The coast maps drawn once; a change repaints only what changed and encodes the PNG.

    The maps' frames, ticks, labels, titles and colorbars do not depend on the
    rule's parameters, and neither does the coastline: drawing them again for
    every typed value (a new six-axes figure, constrained layout, a second
    draw for the tight bounding box) cost about 0.6 s of the kernel's time per
    change.  Here the figure is laid out and drawn once without the three
    membership meshes (the background); a change sets the meshes' new values
    (``set_array``), restores the background and draws, axes by axes, the
    mesh, the coastline and the frame over it (matplotlib's blitting), then
    encodes the canvas (cropped to what is drawn, as ``bbox_inches="tight"`` does) -- the same pixels as a full redraw
    (``tests/widgets/test_speed_paths.py`` compares them), for about a tenth
    of the time.

    Parameters
    ----------
    grid : nblib.geodata.ElevationGrid
    memberships : nblib.geodata.GridMemberships
        The first state drawn.
    dpi : float
        Pixels per inch of the picture (72, as the stored pictures).
    """

    PAD_INCHES = 0.1  # savefig's pad around a tight bounding box

    def __init__(
        self, grid: ElevationGrid, memberships: GridMemberships, dpi: float = 72.0
    ) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        from ..neutrosophic import MEMBERSHIP_NAMES

        self.names = MEMBERSHIP_NAMES
        self.figure = fig = _coast_figure(grid, memberships)
        fig.set_dpi(dpi)
        self.canvas = FigureCanvasAgg(fig)
        self.axes = fig.axes[
            : len(self.names)
        ]  # the maps; their colorbars come after them
        self.meshes = [ax.collections[0] for ax in self.axes]
        fig.draw_without_rendering()  # the constrained layout settles the axes' positions ...
        fig.set_layout_engine("none")  # ... which then stay
        self._crop_to_content()
        for mesh in self.meshes:
            mesh.set_visible(False)
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(fig.bbox)
        for mesh in self.meshes:
            mesh.set_visible(True)

    def _crop_to_content(self) -> None:
        """Make the canvas the tight bounding box of what is drawn (what ``bbox_inches="tight"`` does).

        The colorbars' tick labels may reach past the figure's edge; a blitted
        canvas cannot show what lies outside it, so the figure becomes the
        padded bounding box and every axes keeps its place on the page.
        """
        fig = self.figure
        box = fig.get_tightbbox(self.canvas.get_renderer()).padded(self.PAD_INCHES)
        width, height = fig.get_size_inches()
        for ax in fig.axes:
            p = ax.get_position()
            ax.set_position(
                [
                    (p.x0 * width - box.x0) / box.width,
                    (p.y0 * height - box.y0) / box.height,
                    p.width * width / box.width,
                    p.height * height / box.height,
                ]
            )
        fig.set_size_inches(box.width, box.height)

    def pixels(self, memberships: GridMemberships) -> np.ndarray:
        """The maps of ``memberships`` as RGBA pixels (rows top-down), repainted over the background."""
        for mesh, name in zip(self.meshes, self.names):
            mesh.set_array(np.asarray(memberships[name], dtype=float))
        self.canvas.restore_region(self.background)
        for ax in self.axes:
            for artist in ax.collections:  # the mesh first, then the coastline over it
                ax.draw_artist(artist)
            for spine in ax.spines.values():
                ax.draw_artist(spine)
        return np.asarray(self.canvas.buffer_rgba())

    def png(self, memberships: GridMemberships) -> bytes:
        """The maps of ``memberships`` as PNG bytes."""
        import io

        from matplotlib.image import imsave

        buf = io.BytesIO()
        # zlib level 3: a third of the default's (6) time for a picture of the same size (about 95 kB)
        imsave(
            buf,
            self.pixels(memberships),
            format="png",
            dpi=self.figure.dpi,
            pil_kwargs={"compress_level": 3},
        )
        return buf.getvalue()


def coast_explorer(
    grid: ElevationGrid | None = None,
    depth_scale: float = SEA_RULE_DEFAULTS["depth_scale"],
    height_scale: float = SEA_RULE_DEFAULTS["height_scale"],
    reach: float = SEA_RULE_DEFAULTS["reach"],
    flag_indeterminacy: float = SEA_RULE_DEFAULTS["flag_indeterminacy"],
) -> LiveBox:
    """The parameters of the rule "this place is sea" as four number fields, and its three membership maps.

    Every accepted change recomputes :func:`nblib.geodata.sea_memberships`
    on ``grid.height`` and redraws the maps (:func:`nblib.plot.maps.plot_rule`).
    A refused value (a scale <= 0, a reach outside (0, 1], an indeterminacy
    outside [0, 1], NaN) shows the library's message, sets the field back to
    its last good value and keeps the maps.

    Parameters
    ----------
    grid : nblib.geodata.ElevationGrid, optional
        Default :func:`nblib.geodata.load_topobathy`.
    depth_scale, height_scale : float
        Initial scales in metres.
    reach : float
        Initial reach of the coast's indeterminacy, in grid steps.
    flag_indeterminacy : float
        Initial indeterminacy added at flagged points.

    The defaults are :data:`nblib.geodata.SEA_RULE_DEFAULTS` (see
    :func:`nblib.geodata.sea_memberships`).

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-coast``; ``controls`` (name -> FloatText, class
        ``nblib-ctl-<key>``), the summary (HTML, ``nblib-status``), the message
        (HTML, ``nblib-message``, errors only), the maps (Output, ``nblib-plot``);
        ``state`` is the last accepted :class:`~nblib.geodata.GridMemberships`.

    Examples
    --------
    >>> from nblib.geodata import elevation_grid
    >>> g = elevation_grid([0.0, 0.1, 0.2], [0.0, 0.1], [[-300.0, -1.0, 80.0], [-500.0, 20.0, 400.0]])
    >>> box = coast_explorer(g, depth_scale=200.0)
    >>> float(box.state.truth[0, 0])                 # 300 m deep, depth scale 200 m
    1.0
    >>> box.controls["depth_scale"].value = 1200.0    # what typing 1200 does: evidence 300/1200
    >>> float(box.state.truth[0, 0])
    0.25
    >>> box.controls["depth_scale"].value = -5.0      # refused: message shown, field and maps kept
    >>> box.controls["depth_scale"].value, "depth_scale = -5.0" in box.message.value
    (1200.0, True)
    >>> float(box.state.truth[0, 0])
    0.25
    """
    from ..geodata import load_topobathy, sea_memberships

    grid = (
        load_topobathy()
        if grid is None
        else _instance(
            grid,
            "grid",
            ElevationGrid,
            "an ElevationGrid (nblib.geodata.elevation_grid or load_topobathy)",
        )
    )
    initial = {
        "depth_scale": depth_scale,
        "height_scale": height_scale,
        "reach": reach,
        "flag_indeterminacy": flag_indeterminacy,
    }

    def compute(**values):
        return sea_memberships(grid.height, **values)

    compute(
        **initial
    )  # a bad start raises the library's own error before anything is built
    controls = {
        key: widgets.FloatText(
            value=float(initial[key]),
            description=label,
            continuous_update=False,
            layout=widgets.Layout(width="230px"),
        )
        for key, label in _COAST_CONTROLS
    }
    for w in controls.values():
        w.style.description_width = "120px"
    message, status, out = _message_widget(), _status_widget(), _plot_widget()
    box = _box(
        [widgets.HBox(list(controls.values())), status, message, out],
        "nblib-coast",
        controls,
        message,
        png=lambda: out._nblib_png(),
        status=status,
        plot=out,
    )

    picture: dict = {}

    def render(memberships):
        def png(memberships=memberships):
            if "maps" not in picture:  # drawn once; every change repaints only the maps
                picture["maps"] = _CoastPicture(grid, memberships)
            return picture["maps"].png(memberships)

        _show_png(out, png)
        status.value = html.escape(_coast_summary(memberships))

    ctl = _Controller(
        controls, compute, render, message, on_accept=lambda m: setattr(box, "state", m)
    )
    ctl.start()
    return box
