"""15: decisions: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html
from typing import TYPE_CHECKING

import ipywidgets as widgets
import numpy as np

from .. import style
from ..explore import DecisionKey, DecisionState, decision_state
from ._controller import (
    _box,
    _Controller,
    _count,
    _message_widget,
    _point,
    _status_widget,
)
from .views import Layer, MembershipView

if TYPE_CHECKING:
    from ..surface import NBSplineSurface

KEYS = {
    "score": ("score", "control scores", "score net", "Viridis"),
    "accuracy": ("accuracy", "control accuracies", "accuracy net", "Cividis"),
}
"""Per ranking key: the surface layer (and colour bar title), the control points, the net lines, the colour
scale (both names valid for plotly and, lower-cased, for matplotlib's stored picture)."""
ZLABELS = {"score": "score", "accuracy": "accuracy T - F"}


def decision_explorer(
    surface: NBSplineSurface | None = None,
    point: tuple[int, int] = (0, 1),
    key: DecisionKey = "score",
    n_regions: int | tuple[int, int] = (4, 4),
    n: int = 41,
) -> widgets.VBox:
    """The surface of the ranking key and the best region after editing one control point's I (notebook 15).

    The live 3-D view shows, over ``(x, y)``, the surface of what the regions
    are ranked by -- the score ``(2 + T - I - F) / 3`` or the accuracy
    ``T - F`` -- coloured by its value (colour bar), with the control
    points' values of that key, the edited point marked, and the best
    region's outline drawn on the surface (black).  Controls: ``"point"``
    (Dropdown ``P[i,j]``; the slider jumps to that point's own I),
    ``"indeterminacy"`` (slider "I"), ``"key"`` (ToggleButtons "rank by":
    score / accuracy).  The accuracy leaves I out, so in accuracy mode
    moving I changes neither the surface nor (ties aside) the ranking --
    the status line, :attr:`nblib.explore.DecisionState.text`, says so.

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
        Class ``nblib-decision``; ``box.state`` a :class:`nblib.explore.DecisionState`,
        ``box.view`` the :class:`~nblib.widgets.views.MembershipView` (layer
        groups ``"score"``, ``"accuracy"`` -- only the key's is shown -- and
        ``"marks"``: ``"edited point"``, ``"best region"``).

    Examples
    --------
    >>> box = decision_explorer()
    >>> box.controls["indeterminacy"].value = 0.9
    >>> float(box.state.net.indeterminacy[0, 1]), box.message.value
    (0.9, '')
    >>> box.controls["key"].value = "accuracy"
    >>> [t.name for t in box.view.figure.data if t.visible is not False], box.view.figure.layout.scene.zaxis.title.text
    (['accuracy', 'accuracy net', 'control accuracies', 'edited point', 'best region'], 'accuracy T - F')
    >>> decision_explorer(point=(0,))
    Traceback (most recent call last):
    ...
    ValueError: point = (0,) has 1 entry; expected a pair of two values
    """
    from ..decision import accuracy, score, score_surface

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
    # the accuracy ignores I, the only thing this explorer edits: its range is fixed; symmetric about 0
    reach = float(np.ceil(np.abs(g0.accuracy).max() * 10 + 1) / 10)
    layers = []
    for k, (surf, points, lines, cmap) in KEYS.items():
        layers += [
            Layer(
                "surface",
                k,
                surf,
                cmap=cmap,
                clim=clim if k == "score" else (-reach, reach),
                opacity=0.95,
            ),
            Layer("lines", k, lines, "#737373", net=True),
            Layer("points", k, points, "#333333", net=True, size=4, legend=True),
        ]
    layers += [
        Layer(
            "points",
            "marks",
            "edited point",
            style.HIGHLIGHT,
            marker="cross",
            size=10,
            legend=True,
        ),
        Layer("lines", "marks", "best region", style.HIGHLIGHT, width=6, legend=True),
    ]
    view = MembershipView(
        fields=(), zlabel=ZLABELS[key], zrange=None, net=False, extra=layers, height=520
    )
    view.figure.layout.legend.itemsizing = (
        "constant"  # legend markers at a readable size, not the traces' 4 px
    )
    # the stored picture names the key on its colour bar (a z label there would sit under the bar)
    view.zlabel = ""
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
    crisp = {"score": score, "accuracy": accuracy}

    def compute(
        point: tuple[int, int], indeterminacy: float, key: DecisionKey
    ) -> DecisionState:
        i, j = point
        value = (
            float(base.net.indeterminacy[i, j])
            if ctl.changed_name == "point"
            else indeterminacy
        )
        return decision_state(base, i, j, value, key, n_regions)

    def render(state: DecisionState) -> None:
        from .views import net_lines

        s, key = state.surface, state.key
        surf, points, lines, _ = KEYS[key]
        g = score_surface(s, *s.params(n))
        net = s.net
        c = np.asarray(crisp[key](net.truth, net.indeterminacy, net.falsity))
        i, j = state.point
        best = state.ranking.best
        outline = region_outline(s, best.u_range, best.w_range, key)
        lift = 0.02 * (clim[1] - clim[0] if key == "score" else 2 * reach)
        with view.batch():
            view.set_layer(surf, g.x, g.y, g[key])
            view.set_layer(lines, *net_lines(net.x, net.y, c))
            view.set_layer(points, np.ravel(net.x), np.ravel(net.y), np.ravel(c))
            view.set_layer("edited point", [net.x[i, j]], [net.y[i, j]], [c[i, j]])
            view.set_layer("best region", outline[0], outline[1], outline[2] + lift)
            zaxis = view.figure.layout.scene.zaxis
            if zaxis.title.text != ZLABELS[key]:
                zaxis.title.text = ZLABELS[key]
                show_key(key)
            view.title = (
                f"{key} surface; ranked by {key}: best region {best.index} (outlined)"
            )
        status.value = html.escape(state.text)

    def accepted(state: DecisionState) -> None:
        box.state = state
        i, j = state.point
        ctl.set_quietly({"indeterminacy": float(state.net.indeterminacy[i, j])})

    def show_key(key: str) -> None:
        """Only the key's layers visible (the other key's leave the legend too)."""
        for layer, trace in zip(view.layers, view.figure.data):
            if layer.group in KEYS:
                trace.visible = layer.group == key

    show_key(key)
    ctl = _Controller(controls, compute, render, message, on_accept=accepted)
    ctl.start()
    return box


def region_outline(
    surface: NBSplineSurface,
    u_range: tuple[float, float],
    w_range: tuple[float, float],
    key: DecisionKey = "score",
    n: int = 25,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The boundary of a parameter rectangle on the ``key`` surface: ``(x, y, z)``, a closed polyline.

    Four edges of ``n`` points each, counter-clockwise in ``(u, w)``: along
    ``u`` at ``w0``, along ``w`` at ``u1``, back along ``u`` at ``w1``, back
    along ``w`` at ``u0`` (corners repeated; the last point is the first).
    ``z`` is the score or the accuracy surface (:func:`nblib.score_surface`).

    Examples
    --------
    >>> from nblib import NBSplineSurface, paper_example
    >>> s = NBSplineSurface(paper_example(), 4, 3)
    >>> x, y, z = region_outline(s, (0.0, 1.0), (0.0, 1.0), n=3)
    >>> x.shape, (x[0], y[0]) == (x[-1], y[-1])
    ((12,), True)
    >>> round(float(z[0]), 12)      # the corner P_00: score (2 + 0.4 - 0.2 - 0.7)/3
    0.5
    """
    from ..decision import score_surface

    u = np.linspace(*u_range, n)
    w = np.linspace(*w_range, n)
    along_u = score_surface(surface, u, [w_range[0], w_range[1]])
    along_w = score_surface(surface, [u_range[0], u_range[1]], w)
    out = []
    for name in ("x", "y", key):
        a, b = along_u[name], along_w[name]
        out.append(np.concatenate([a[:, 0], b[1, :], a[::-1, 1], b[0, ::-1]]))
    return out[0], out[1], out[2]
