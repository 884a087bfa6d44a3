"""14: one NURBS weight: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html

import ipywidgets as widgets
import numpy as np

from .. import _checks
from ..explore import (
    nurbs_state,
)
from ..neutrosophic import MEMBERSHIP_NAMES, ControlNet
from ._controller import (
    _box,
    _Controller,
    _count,
    _inside,
    _log_bounds,
    _message_widget,
    _number_range,
    _point,
    _status_widget,
)
from .surface import _membership_view
from .views import Layer, LiveBox


def nurbs_explorer(
    net: ControlNet | None = None,
    order_u: int = 4,
    order_w: int = 3,
    point: tuple[int, int] = (1, 1),
    weight: float = 4.0,
    membership: str = "all",
    weight_range: tuple[float, float] = (0.05, 50.0),
    n: int = 25,
) -> LiveBox:
    """One weight of a neutrosophic NURBS surface (notebook 14): the surface leans towards ``P_ij``.

    The live 3-D view shows the rational membership surfaces and their
    control nets, the weighted control point marked, and the parameter
    lines of the surface projected on the floor (they crowd towards the
    weighted point as its weight grows).  Controls: ``"point"`` (Dropdown
    ``P[i,j]``), ``"membership"`` (Dropdown: truth / indeterminacy /
    falsity / all), ``"weight"`` (logarithmic slider).  The status line is
    :attr:`nblib.explore.NurbsState.text`.

    Parameters
    ----------
    net : ControlNet, optional
        Default :func:`nblib.paper_example`.
    order_u, order_w : int
    point : (int, int)
        The weighted control point (a pair of integers inside the net).
    weight : float
        Its initial weight, inside ``weight_range``.
    membership : {"truth", "indeterminacy", "falsity", "all"}
    weight_range : (float, float)
        Slider range: finite, ``0 < weight_range[0] < weight_range[1]`` (the
        slider is logarithmic).
    n : int
        Grid lines per direction, ``2 <= n <= 2000``.

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-nurbs``; ``box.state`` a :class:`nblib.explore.NurbsState`.

    Examples
    --------
    >>> box = nurbs_explorer(weight=4.0)
    >>> box.controls["weight"].value = 16.0
    >>> box.state.weight, box.message.value
    (16.0, '')
    >>> box.controls["membership"].value = "falsity"
    >>> box.view.visible_groups()
    ('falsity',)
    >>> nurbs_explorer(weight_range=(0, 50))
    Traceback (most recent call last):
    ...
    ValueError: weight_range[0] = 0.0; expected a finite number > 0
    """
    point = _point(point)
    membership = _checks.choice(membership, "membership", (*MEMBERSHIP_NAMES, "all"))
    weight_range = _number_range(
        weight_range, "weight_range", positive=True
    )  # a log slider: no 0, no inf
    tiny = float(np.finfo(float).tiny)
    for a, v in enumerate(
        weight_range
    ):  # every slider position must be a weight nurbs_state accepts
        if not tiny <= v <= 1 / tiny:
            raise ValueError(
                f"weight_range[{a}] = {v!r}; its ratio to the other weights (1) must lie in "
                f"[{tiny:.3g}, {1 / tiny:.3g}]"
            )
    _inside(_checks.positive(weight, "weight"), weight_range, "weight", "weight_range")
    n = _count(n, "n")
    first = nurbs_state(net, order_u, order_w, *point, weight)
    n_rows, n_cols = first.net.shape
    message, status = _message_widget(), _status_widget()
    floor = Layer(
        "lines",
        "parameter lines",
        "parameter lines (floor)",
        "#999999",
        width=1,
        legend=True,
    )
    view = _membership_view(marks=True, height=520)
    view.layers.append(floor)
    view.figure.add_trace(floor.trace())
    view._groups[floor.group] = True
    lo, hi = _log_bounds(*weight_range)
    controls = {
        "point": widgets.Dropdown(
            options=[
                (f"P[{i},{j}]", (i, j)) for i in range(n_rows) for j in range(n_cols)
            ],
            value=tuple(point),
            description="point",
        ),
        "membership": widgets.Dropdown(
            options=(*MEMBERSHIP_NAMES, "all"),
            value=membership,
            description="membership",
            style={"description_width": "initial"},
            layout=widgets.Layout(width="240px"),
        ),
        "weight": widgets.FloatLogSlider(
            value=float(weight),
            base=10,
            min=lo,
            max=hi,
            step=0.05,
            description="weight",
            continuous_update=False,
        ),
    }
    box = _box(
        [
            widgets.HBox([controls["point"], controls["membership"]]),
            controls["weight"],
            status,
            message,
            view.figure,
        ],
        "nblib-nurbs",
        controls,
        message,
        png=view.static_png,
        view=view,
    )

    def compute(point, membership, weight):
        return nurbs_state(first.net, order_u, order_w, *point, weight)

    def render(state):
        s = state.surface
        u, w = s.params(n)
        grid = s.evaluate(u, w)
        i, j = state.point
        rows_x = np.concatenate(
            [np.append(grid.x[a], np.nan) for a in range(grid.x.shape[0])]
            + [np.append(grid.x[:, b], np.nan) for b in range(grid.x.shape[1])]
        )
        rows_y = np.concatenate(
            [np.append(grid.y[a], np.nan) for a in range(grid.y.shape[0])]
            + [np.append(grid.y[:, b], np.nan) for b in range(grid.y.shape[1])]
        )
        shown = (
            MEMBERSHIP_NAMES
            if controls["membership"].value == "all"
            else (controls["membership"].value,)
        )
        with view.batch():
            view.set_surface(s, grid=grid)
            for f in view.fields:
                view.set_layer(f"{f} rim", [], [], [])
                view.set_layer(
                    f"{f} marked",
                    [s.net.x[i, j]],
                    [s.net.y[i, j]],
                    [s.net.field(f)[i, j]],
                )
            view.set_layer(floor.label, rows_x, rows_y, np.zeros_like(rows_x))
            view.show_only(shown)
            view.title = (
                f"NURBS surface, h[{i}, {j}] = {state.weight:.3g} (other weights 1)"
            )
        status.value = html.escape(state.text)

    ctl = _Controller(
        controls, compute, render, message, on_accept=lambda s: setattr(box, "state", s)
    )
    ctl.start()
    return box
