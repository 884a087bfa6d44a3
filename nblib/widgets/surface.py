"""09: the surface explorer: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html

import ipywidgets as widgets
import numpy as np

from .. import _checks, style
from ..examples import EXAMPLE_ORDERS
from ..explore import (
    EXPLORER_MEMBERSHIPS,
    edit_membership,
    explorer_state,
    param_grid,
)
from ..knots import KNOT_KINDS, KnotKind
from ..neutrosophic import MEMBERSHIP_NAMES, ControlNet
from ._controller import (
    _box,
    _Controller,
    _count,
    _message_widget,
    _point,
    _status_widget,
)
from .views import Layer, LiveBox, MembershipView, rim_lines


def _membership_view(fields=MEMBERSHIP_NAMES, marks=True, **options):
    """A MembershipView with, per membership, a rim (the influenced patch) and a marked point."""
    extra = []
    if marks:
        for f in fields:
            extra.append(Layer("lines", f, f"{f} rim", style.HIGHLIGHT, width=6))
            extra.append(
                Layer(
                    "points", f, f"{f} marked", style.HIGHLIGHT, marker="cross", size=9
                )
            )
    return MembershipView(fields, extra=extra, **options)


def _draw_marks(view, state, grid, u, w, on=True):
    """The outline of ``state.influence`` on each membership surface and the selected control point."""
    (u0, u1), (w0, w1) = state.influence
    rows = (int(np.searchsorted(u, u0)), min(int(np.searchsorted(u, u1)), u.size - 1))
    cols = (int(np.searchsorted(w, w0)), min(int(np.searchsorted(w, w1)), w.size - 1))
    i, j = state.point
    net = state.net
    for f in view.fields:
        if on:
            view.set_layer(f"{f} rim", *rim_lines(grid.x, grid.y, grid[f], rows, cols))
            view.set_layer(
                f"{f} marked", [net.x[i, j]], [net.y[i, j]], [net.field(f)[i, j]]
            )
        else:
            view.set_layer(f"{f} rim", [], [], [])
            view.set_layer(f"{f} marked", [], [], [])


def surface_explorer(
    net: ControlNet | None = None,
    order_u: int = EXAMPLE_ORDERS["order_u"],
    order_w: int = EXAMPLE_ORDERS["order_w"],
    knots: KnotKind = "clamped",
    membership: str = "truth",
    point: tuple[int, int] = (1, 3),
    elevation: float = 25,
    azimuth: float = -60,
    n: int = 33,
) -> LiveBox:
    """Interactive explorer of the neutrosophic B-spline surface (notebook 09).

    The surface is a live 3-D view (:class:`nblib.widgets.views.MembershipView`):
    drag to rotate, wheel to zoom, right-drag to pan; click a legend entry
    to hide or show a membership or the control net.  Controls
    (``box.controls`` keys in brackets):

    * membership shown: truth / indeterminacy / falsity / all (``"membership"``, Dropdown);
    * the selected control point ``P_ij`` (``"i"``, ``"j"``, IntSliders);
    * its degrees (``"truth"``, ``"indeterminacy"``, ``"falsity"``: Text
      fields; type a number and press Enter).  A value outside [0, 1] or
      not a number is refused with the message of
      :meth:`ControlNet.replace` (e.g. ``truth[1, 3] = 1.5 is outside
      [0, 1]; ...``) and the field is set back; the view keeps its last good state;
    * ``"order_u"``, ``"order_w"`` (IntSliders 1 .. points in that direction)
      and the knot kind (``"knots"``: clamped / uniform, both directions);
    * ``"highlight"`` (Checkbox): outline the patch ``surface.influence(i, j)``
      that the selected point acts on (local control) and mark the point;
    * ``"net"`` (Checkbox): show the control points and polygons;
    * ``"reset"`` (Button): back to the net the explorer started with.

    Every accepted change sends new arrays into the same view (the camera
    stays where the student left it).

    Parameters
    ----------
    net : ControlNet, optional
        Default: :func:`nblib.paper_example`.
    order_u, order_w, knots, membership
        Initial settings, as for :func:`nblib.explore.explorer_state`.
    point : (int, int)
        Initially selected control point (a pair of integers inside the net).
    elevation, azimuth : float
        Initial camera angles in degrees (finite).
    n : int
        Grid lines per direction (plus the knots), ``2 <= n <= 2000``.

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-explorer``; message (class ``nblib-message``, errors
        only), status (class ``nblib-status``, :attr:`ExplorerState.text`),
        the live view ``box.view`` (class ``nblib-plot``).
        ``box.state`` is the current :class:`ExplorerState`.

    Examples
    --------
    >>> box = surface_explorer()
    >>> box.controls["truth"].value = "1.5"         # typed and Enter
    >>> box.message.value.count("truth[1, 3] = 1.5 is outside [0, 1]")
    1
    >>> box.controls["truth"].value, float(box.state.net.truth[1, 3])
    ('0.7', 0.7)
    >>> box.controls["truth"].value = "0.9"
    >>> float(box.state.net.truth[1, 3]), box.message.value
    (0.9, '')
    >>> box.view.visible_groups()                   # membership "truth" shown
    ('truth',)
    >>> surface_explorer(point=(1,))
    Traceback (most recent call last):
    ...
    ValueError: point = (1,) has 1 entry; expected a pair of two values
    """
    point = _point(point)
    elevation, azimuth = (
        _checks.real(elevation, "elevation"),
        _checks.real(azimuth, "azimuth"),
    )
    n = _count(n, "n")
    first = explorer_state(net, order_u, order_w, knots, membership, *point)
    start_net = first.net
    n_rows, n_cols = start_net.shape
    message, status = _message_widget(), _status_widget()
    view = _membership_view(elevation=elevation, azimuth=azimuth, height=540)
    controls = {
        "membership": widgets.Dropdown(
            options=EXPLORER_MEMBERSHIPS, value=membership, description="show"
        ),
        "i": widgets.IntSlider(
            value=point[0],
            min=0,
            max=n_rows - 1,
            description="point i",
            continuous_update=False,
        ),
        "j": widgets.IntSlider(
            value=point[1],
            min=0,
            max=n_cols - 1,
            description="point j",
            continuous_update=False,
        ),
        "order_u": widgets.IntSlider(
            value=first.surface.order_u,
            min=1,
            max=n_rows,
            description="order_u",
            continuous_update=False,
        ),
        "order_w": widgets.IntSlider(
            value=first.surface.order_w,
            min=1,
            max=n_cols,
            description="order_w",
            continuous_update=False,
        ),
        "knots": widgets.ToggleButtons(
            options=KNOT_KINDS, value=knots, description="knots"
        ),
        "highlight": widgets.Checkbox(value=True, description="highlight influence"),
        "net": widgets.Checkbox(value=True, description="control net"),
    }
    controls["knots"].style.button_width = "80px"
    for name, label in (
        ("truth", "T (truth)"),
        ("indeterminacy", "I (indet.)"),
        ("falsity", "F (falsity)"),
    ):
        controls[name] = widgets.Text(
            value="",
            description=label,
            continuous_update=False,
            layout=widgets.Layout(width="200px"),
        )
    reset = widgets.Button(
        description="reset net", tooltip="back to the net the explorer started with"
    )
    c = controls
    left = widgets.VBox(
        [
            c["membership"],
            c["i"],
            c["j"],
            c["truth"],
            c["indeterminacy"],
            c["falsity"],
            reset,
        ]
    )
    right = widgets.VBox(
        [c["order_u"], c["order_w"], c["knots"], c["highlight"], c["net"]]
    )
    box = _box(
        [widgets.HBox([left, right]), status, message, view.figure],
        "nblib-explorer",
        {**controls, "reset": reset},
        message,
        png=view.static_png,
        view=view,
    )
    current = {"net": start_net, "drawn": None}

    def compute(**values):
        base, changed = current["net"], ctl.changed_name
        if changed in MEMBERSHIP_NAMES:
            i, j = ctl.state.point
            base = edit_membership(base, changed, i, j, values[changed])
        return explorer_state(
            base,
            values["order_u"],
            values["order_w"],
            values["knots"],
            values["membership"],
            values["i"],
            values["j"],
        )

    def render(state):
        v = ctl.values()
        drawn, s = current["drawn"], state.surface
        with view.batch():
            if (
                drawn is None
                or drawn.net != state.net
                or drawn.knot_kind != state.knot_kind
                or (drawn.surface.order_u, drawn.surface.order_w)
                != (s.order_u, s.order_w)
            ):
                u, w = param_grid(state.surface, n)
                grid = state.surface.evaluate(u, w)
                view.set_surface(state.surface, grid=grid)
                current["grid"] = (grid, u, w)
            grid, u, w = current["grid"]
            _draw_marks(view, state, grid, u, w, on=v["highlight"])
            view.show_only(state.memberships)
            view.show_net(v["net"])
            view.title = (
                f"{', '.join(state.memberships)}: order_u = {state.surface.order_u}, "
                f"order_w = {state.surface.order_w}, {state.knot_kind} knots"
            )
        status.value = html.escape(state.text)
        current["drawn"] = state

    def accepted(state):
        current["net"] = state.net
        box.state = state
        i, j = state.point
        ctl.set_quietly(
            {f: f"{float(state.net.field(f)[i, j]):g}" for f in MEMBERSHIP_NAMES}
        )

    ctl = _Controller(controls, compute, render, message, on_accept=accepted)

    def on_reset(_button):
        current["net"] = start_net
        ctl.update()

    reset.on_click(on_reset)

    def on_net_toggle(on):
        ctl.set_quietly({"net": on})
        ctl.good.update(net=on)

    view.on_net_toggle(on_net_toggle)
    ctl.start()
    return box
