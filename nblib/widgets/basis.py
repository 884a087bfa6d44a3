"""03: basis functions: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html
from collections.abc import Sequence

import ipywidgets as widgets

from .. import _checks
from ..basis_setup import KNOT_KINDS, BasisState, basis_state, showcase_interior
from ._controller import (
    _box,
    _Controller,
    _hook,
    _label,
    _message_widget,
    _status_widget,
)
from .views import BasisView

MAX_BASIS = 40  # basis functions drawn in one picture at most (more are a blur)


def basis_explorer(
    order: int = 3,
    n_ctrl: int = 4,
    kind: str = "clamped",
    interior: Sequence[float] | None = None,
    name: str = "N",
    param: str = "t",
    max_ctrl: int = 8,
) -> widgets.VBox:
    """Order, knot kind and knots of a B-spline basis; draws every ``N_{i,order}`` live.

    Controls: ``order`` and ``n_ctrl`` sliders, the knot kind
    (clamped / uniform / custom) and, for custom knots, one slider per
    interior knot.  A knot slider moved past a neighbour is refused with a
    message and set back (the knots must stay non-decreasing); so is an
    order larger than ``n_ctrl`` or a knot repeated more than ``order``
    times.  Custom knots start at :func:`nblib.basis_setup.showcase_interior`
    (a double knot, or unequal spans: never the clamped case again), and
    again there when ``order`` or ``n_ctrl`` changes their number; switching
    to another kind and back to custom restores the custom knots last used.

    Parameters
    ----------
    order, n_ctrl, kind : int, int, str
        Initial set-up, as for :func:`nblib.basis_setup.basis_state`.
    interior : sequence of float, optional
        Interior knots of a custom start; default
        :func:`~nblib.basis_setup.showcase_interior`.
    name, param : str
        Labels of the functions and the parameter (``"M"``, ``"w"`` for the w direction).
    max_ctrl : int
        Largest ``n_ctrl`` (and order) offered, ``1 <= max_ctrl <= 40``; a
        larger ``n_ctrl`` is refused (not clipped to the slider).

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-basis``; ``controls`` keys ``"order"``, ``"n_ctrl"``,
        ``"kind"`` and ``"knot_3"``, ``"knot_4"``, ... (one per interior
        knot, named by the knot's index in the full vector; rebuilt when their
        number changes).  Status (class ``nblib-status``) shows
        :func:`basis_state`'s text; the plot (``box.view``, a
        :class:`nblib.widgets.views.BasisView`, classes ``nblib-plot`` and
        ``nblib-view2d``) is one plotly figure, updated in place.

    Examples
    --------
    >>> box = basis_explorer(3, 5, "custom")
    >>> sorted(k for k in box.controls if k.startswith("knot")), box.state.knots[3:5]
    (['knot_3', 'knot_4'], (0.5, 0.5))
    >>> box.controls["knot_3"].value = 0.6             # past its right neighbour 0.5: refused
    >>> box.controls["knot_3"].value, box.state.knots[3:5]
    (0.5, (0.5, 0.5))
    >>> "smaller than its left neighbour" in box.message.value
    True
    >>> basis_explorer(3, 10)
    Traceback (most recent call last):
    ...
    ValueError: n_ctrl = 10; expected n_ctrl <= 8
    """
    name, param = _label(name, "name"), _label(param, "param")
    max_ctrl = _checks.integer(max_ctrl, "max_ctrl", minimum=1, maximum=MAX_BASIS)
    # a bad start raises here, in plain text; an n_ctrl above the sliders' max_ctrl too (it was clipped)
    first_guess = basis_state(order, n_ctrl, kind, interior, max_ctrl=max_ctrl)
    if first_guess.kind == "custom" and interior is None:
        first_guess = basis_state(
            first_guess.order,
            first_guess.n_ctrl,
            "custom",
            showcase_interior(first_guess.n_ctrl, first_guess.order),
        )
    message, status = _message_widget(), _status_widget()
    view = BasisView(max_ctrl, name=name, param=param)
    fixed = {
        "order": widgets.IntSlider(
            value=first_guess.order,
            min=1,
            max=max_ctrl,
            description="order",
            continuous_update=False,
        ),
        "n_ctrl": widgets.IntSlider(
            value=first_guess.n_ctrl,
            min=1,
            max=max_ctrl,
            description="n_ctrl",
            continuous_update=False,
        ),
        "kind": widgets.ToggleButtons(
            options=KNOT_KINDS, value=first_guess.kind, description="knots"
        ),
    }
    fixed["kind"].style.button_width = "80px"
    knot_box = widgets.VBox([])
    # the custom knots last drawn (kept while another kind is shown)
    custom = {"interior": _inner(first_guess) if first_guess.kind == "custom" else ()}
    box = _box(
        [
            widgets.HBox(
                [widgets.VBox([fixed["order"], fixed["n_ctrl"]]), fixed["kind"]]
            ),
            knot_box,
            status,
            message,
            view.figure,
        ],
        "nblib-basis",
        fixed,
        message,
        png=view.static_png,
        view=view,
    )

    def knot_values(values: dict[str, float]) -> tuple[float, ...]:
        keys = sorted(
            (k for k in values if k.startswith("knot_")), key=lambda k: int(k[5:])
        )
        return tuple(values[k] for k in keys)

    def compute(order: int, n_ctrl: int, kind: str, **knots: float) -> BasisState:
        if kind != "custom":
            return basis_state(order, n_ctrl, kind, max_ctrl=max_ctrl)
        inner = knot_values(knots) or custom["interior"]
        if len(inner) != n_ctrl - order and n_ctrl >= order:
            inner = showcase_interior(n_ctrl, order)
        return basis_state(order, n_ctrl, "custom", inner, max_ctrl=max_ctrl)

    def render(s: BasisState) -> None:
        view.draw(s)
        status.value = html.escape(s.text)

    def sliders_for(s: BasisState) -> None:
        """One slider per interior knot of a custom set-up (rebuilt only when their number changes)."""
        wanted = _inner(s) if s.kind == "custom" else ()
        have = [k for k in ctl.controls if k.startswith("knot_")]
        if s.kind == "custom" and len(have) == len(wanted):
            ctl.set_quietly(
                {k: v for k, v in zip(sorted(have, key=lambda k: int(k[5:])), wanted)}
            )
            return
        for k in have:
            old = ctl.unwatch(k)
            if old is not None:
                old.close()
        sliders = []
        for a, v in enumerate(wanted, start=s.order):
            w = widgets.FloatSlider(
                value=v,
                min=0.0,
                max=1.0,
                step=0.01,
                description=f"t_{a}",
                continuous_update=False,
                readout_format=".2f",
            )
            ctl.watch(f"knot_{a}", w)
            sliders.append(w)
        knot_box.children = tuple(sliders)

    def accepted(s: BasisState) -> None:
        box.state = s
        if s.kind == "custom":
            custom["interior"] = _inner(s)
        sliders_for(s)
        box.controls = dict(ctl.controls)
        _hook(box.controls)

    ctl = _Controller(fixed, compute, render, message, on_accept=accepted)
    ctl.start()
    return box


def _inner(state: BasisState) -> tuple[float, ...]:
    """The ``n_ctrl - order`` interior knots of a custom set-up (``knots[order:n_ctrl]``)."""
    return tuple(state.knots[state.order : state.n_ctrl])
