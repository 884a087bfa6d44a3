"""15: decisions: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html

import ipywidgets as widgets
import numpy as np

from .. import style
from ..explore import (
    decision_state,
)
from ._controller import (
    _box,
    _Controller,
    _count,
    _message_widget,
    _point,
    _status_widget,
)
from .views import Layer, MembershipView


def decision_explorer(surface=None, point=(0, 1), key="score", n_regions=(4, 4), n=41):
    """The score surface and the region ranking after editing one control point's indeterminacy (notebook 15).

    The live 3-D view shows the score surface ``(2 + T - I - F) / 3`` over
    ``(x, y)``, coloured by score (colour bar), with the control points'
    scores and the edited point marked.  Controls: ``"point"`` (Dropdown
    ``P[i,j]``; the slider jumps to that point's own I), ``"indeterminacy"``
    (slider "I"), ``"key"`` (ToggleButtons "rank by": score / accuracy).
    The status line is :attr:`nblib.explore.DecisionState.text`.

    Parameters
    ----------
    surface : NBSplineSurface, optional
        Default the paper's example (orders 4 and 3).
    point : (int, int)
        The control point edited first (a pair of integers inside the net).
    key : {"score", "accuracy"}
    n_regions : (int, int)
        Regions along u and w (:func:`nblib.decision.rank_regions`).
    n : int
        Grid lines per direction, ``2 <= n <= 2000``.

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-decision``; ``box.state`` a :class:`nblib.explore.DecisionState`.

    Examples
    --------
    >>> box = decision_explorer()
    >>> box.controls["indeterminacy"].value = 0.9
    >>> float(box.state.net.indeterminacy[0, 1]), box.message.value
    (0.9, '')
    >>> decision_explorer(point=(0,))
    Traceback (most recent call last):
    ...
    ValueError: point = (0,) has 1 entry; expected a pair of two values
    """
    from ..decision import score, score_surface

    point = _point(point)
    n = _count(n, "n")
    first = decision_state(surface, *point, None, key, n_regions)
    base = first.surface
    n_rows, n_cols = base.net.shape
    g0 = score_surface(base, *base.params(n))
    clim = (
        float(np.floor(g0.score.min() * 10 - 1) / 10),
        float(np.ceil(g0.score.max() * 10 + 1) / 10),
    )
    layers = (
        Layer("surface", "score", "score", cmap="Viridis", clim=clim, opacity=0.95),
        Layer("lines", "score", "score net", "#737373", net=True),
        Layer(
            "points",
            "score",
            "control scores",
            "#333333",
            net=True,
            size=4,
            legend=True,
        ),
        Layer(
            "points",
            "score",
            "edited point",
            style.HIGHLIGHT,
            marker="cross",
            size=10,
            legend=True,
        ),
    )
    view = MembershipView(
        fields=(), zlabel="score", zrange=None, net=False, extra=layers, height=520
    )
    view.figure.layout.legend.itemsizing = (
        "constant"  # legend markers at a readable size, not the traces' 4 px
    )
    message, status = _message_widget(), _status_widget()
    controls = {
        "point": widgets.Dropdown(
            options=[
                (f"P[{i},{j}]", (i, j)) for i in range(n_rows) for j in range(n_cols)
            ],
            value=tuple(point),
            description="point",
        ),
        "indeterminacy": widgets.FloatSlider(
            value=float(base.net.indeterminacy[point]),
            min=0.0,
            max=1.0,
            step=0.05,
            description="I",
            continuous_update=False,
        ),
        "key": widgets.ToggleButtons(
            options=("score", "accuracy"), value=key, description="rank by"
        ),
    }
    box = _box(
        [
            widgets.HBox([controls["point"], controls["indeterminacy"]]),
            controls["key"],
            status,
            message,
            view.figure,
        ],
        "nblib-decision",
        controls,
        message,
        png=view.static_png,
        view=view,
    )

    def compute(point, indeterminacy, key):
        i, j = point
        value = (
            float(base.net.indeterminacy[i, j])
            if ctl.changed_name == "point"
            else indeterminacy
        )
        return decision_state(base, i, j, value, key, n_regions)

    def render(state):
        from .views import net_lines

        s = state.surface
        g = score_surface(s, *s.params(n))
        net = s.net
        sc = score(net.truth, net.indeterminacy, net.falsity)
        i, j = state.point
        with view.batch():
            view.set_layer("score", g.x, g.y, g.score)
            view.set_layer("score net", *net_lines(net.x, net.y, sc))
            view.set_layer(
                "control scores", np.ravel(net.x), np.ravel(net.y), np.ravel(sc)
            )
            view.set_layer("edited point", [net.x[i, j]], [net.y[i, j]], [sc[i, j]])
            view.title = f"score surface; ranked by {state.key}: best region {state.ranking.best.index}"
        status.value = html.escape(state.text)

    def accepted(state):
        box.state = state
        i, j = state.point
        ctl.set_quietly({"indeterminacy": float(state.net.indeterminacy[i, j])})

    ctl = _Controller(controls, compute, render, message, on_accept=accepted)
    ctl.start()
    return box
