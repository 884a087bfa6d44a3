"""13: the coast rule: see :mod:`nblib.widgets`."""
from __future__ import annotations

import html

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

from ..plot import figure_png as _figure_png
from .views import LiveBox

_COAST_CONTROLS = (
    ("depth_scale", "depth scale (m)"),
    ("height_scale", "height scale (m)"),
    ("border_scale", "border scale (m)"),
    ("relief_scale", "relief scale (m)"),
)


def _coast_summary(memberships):
    """One line about a rule's result: shares of the map by membership thresholds."""
    m = memberships
    return (f"truth >= 0.8 on {np.mean(m.truth >= 0.8):.0%} of the grid points, "
            f"falsity >= 0.8 on {np.mean(m.falsity >= 0.8):.0%}, "
            f"indeterminacy >= 0.5 on {np.mean(m.indeterminacy >= 0.5):.0%}")


def _coast_figure(grid, memberships):
    """The three membership maps on a Figure made without pyplot."""
    from ..plot.maps import plot_rule

    fig = Figure(figsize=(13.5, 3.9), layout="constrained")
    plot_rule(grid, memberships, axes=fig.subplots(1, 3))
    return fig


def coast_explorer(grid=None, depth_scale=200.0, height_scale=200.0, border_scale=50.0, relief_scale=1000.0):
    """The scales of the rule "this place is sea" as four number fields, and its three membership maps.

    Every accepted change recomputes :func:`nblib.geodata.sea_memberships`
    on ``grid.height`` and redraws the maps (:func:`nblib.plot.maps.plot_rule`).
    A refused value (a scale <= 0, NaN) shows the library's message, sets the
    field back to its last good value and keeps the maps.

    Parameters
    ----------
    grid : nblib.geodata.ElevationGrid, optional
        Default :func:`nblib.geodata.load_topobathy`.
    depth_scale, height_scale, border_scale, relief_scale : float
        Initial scales in metres (see :func:`nblib.geodata.sea_memberships`).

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
    >>> box = coast_explorer(g)
    >>> float(box.state.truth[0, 0])                 # 300 m deep, depth scale 200 m
    1.0
    >>> box.controls["depth_scale"].value = 600.0     # what typing 600 does
    >>> float(box.state.truth[0, 0])
    0.5
    >>> box.controls["border_scale"].value = -5.0     # refused: message shown, field and maps kept
    >>> box.controls["border_scale"].value, "border_scale = -5.0" in box.message.value
    (50.0, True)
    """
    from ..geodata import load_topobathy, sea_memberships

    grid = load_topobathy() if grid is None else grid
    initial = {"depth_scale": depth_scale, "height_scale": height_scale, "border_scale": border_scale,
               "relief_scale": relief_scale}
    first = sea_memberships(grid.height, **initial)  # bad initial scales: the library's own error
    controls = {key: widgets.FloatText(value=float(initial[key]), description=label, continuous_update=False,
                                       layout=widgets.Layout(width="230px"))
                for key, label in _COAST_CONTROLS}
    for key, w in controls.items():
        w.style.description_width = "120px"
        w.add_class(f"nblib-ctl-{key.replace('_', '-')}")
    status = widgets.HTML(value="")
    status.add_class("nblib-status")
    message = widgets.HTML(value="")
    message.add_class("nblib-message")
    out = widgets.Output()
    out.add_class("nblib-plot")
    box = LiveBox([widgets.HBox(list(controls.values())), status, message, out],
                  png=lambda: _figure_png(_coast_figure(grid, box.state)))  # the stored picture
    box.add_class("nblib-coast")
    box.controls, box.message, box.status, box.plot = controls, message, status, out
    good = dict(initial)
    busy = [False]

    def draw(memberships):
        from IPython import get_ipython
        from IPython.display import display

        fig = _coast_figure(grid, memberships)
        status.value = html.escape(_coast_summary(memberships))
        box.state = memberships
        if get_ipython() is not None:
            with out:
                out.clear_output(wait=True)
                display(fig)

    def changed(key, change):
        if busy[0]:
            return
        values = {**good, key: change["new"]}
        try:
            memberships = sea_memberships(grid.height, **values)
            draw(memberships)
        except Exception as exc:  # noqa: BLE001 -- a callback never raises into the kernel
            message.value = f'<span style="color:#b00020">{html.escape(f"Refused: {exc}")}</span>'
            busy[0] = True
            try:
                controls[key].value = good[key]
            finally:
                busy[0] = False
            return
        good[key] = values[key]
        message.value = ""

    for key, w in controls.items():
        w.observe(lambda change, key=key: changed(key, change), names="value")
    draw(first)
    return box
