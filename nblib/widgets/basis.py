"""03: basis functions: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html

import ipywidgets as widgets
from matplotlib.figure import Figure

from .. import _checks
from ..basis_setup import KNOT_KINDS, basis_state, default_interior
from ..plot import plot_basis
from ._controller import (
    _box,
    _Controller,
    _hook,
    _label,
    _message_widget,
    _plot_widget,
    _show,
    _status_widget,
)

MAX_BASIS = 40  # basis functions drawn in one picture at most (more are a blur)


def basis_explorer(
    order=3, n_ctrl=4, kind="clamped", interior=None, name="N", param="u", max_ctrl=8
):
    """Order, knot kind and knots of a B-spline basis; plots every ``N_{i,order}``.

    Controls: ``order`` and ``n_ctrl`` sliders, the knot kind
    (clamped / uniform / custom) and, for custom knots, one slider per
    interior knot.  A knot slider moved past a neighbour is refused with a
    message and set back (the knots must stay non-decreasing); so is an
    order larger than ``n_ctrl`` or a knot repeated more than ``order``
    times.  When ``order`` or ``n_ctrl`` changes the number of interior
    knots, the custom knots start again equally spaced.

    Parameters
    ----------
    order, n_ctrl, kind, interior
        Initial set-up, as for :func:`nblib.basis_setup.basis_state`.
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
        :func:`basis_state`'s text; the plot (class ``nblib-plot``) is
        :func:`nblib.plot.plot_basis`.

    Examples
    --------
    >>> box = basis_explorer(3, 5, "custom")
    >>> sorted(k for k in box.controls if k.startswith("knot"))
    ['knot_3', 'knot_4']
    >>> box.controls["knot_3"].value = 0.9             # past its right neighbour 0.67: refused
    >>> box.controls["knot_3"].value, box.state.knots[3:5]
    (0.33, (0.33, 0.67))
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
    message, status, out = _message_widget(), _status_widget(), _plot_widget()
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
    start_interior = (
        first_guess.interior
        if first_guess.kind == "custom"
        else default_interior(first_guess.n_ctrl, first_guess.order)
    )
    box = _box(
        [
            widgets.HBox(
                [widgets.VBox([fixed["order"], fixed["n_ctrl"]]), fixed["kind"]]
            ),
            knot_box,
            status,
            message,
            out,
        ],
        "nblib-basis",
        fixed,
        message,
        png=lambda: out._nblib_png(),
    )

    def knot_values(values):
        keys = sorted(
            (k for k in values if k.startswith("knot_")), key=lambda k: int(k[5:])
        )
        return tuple(values[k] for k in keys)

    def compute(order, n_ctrl, kind, **knots):
        o, n, kd = order, n_ctrl, kind
        inner = knot_values(knots) if ctl.state is not None else start_interior
        if len(inner) != n - o and n >= o:
            inner = default_interior(n, o)
        return basis_state(
            o, n, kd, inner if kd == "custom" else None, max_ctrl=max_ctrl
        )

    def render(s):
        fig = Figure(figsize=(7.5, 3.4))
        ax = fig.add_subplot()
        plot_basis(list(s.knots), s.order, ax=ax, name=name, param=param)
        ax.set_ylim(-0.05, 1.05)
        ax.set_title(
            f"${name}_{{i,{s.order}}}({param})$, {s.kind} knots", fontsize="medium"
        )
        status.value = html.escape(s.text)
        _show(out, fig)

    def sliders_for(s):
        """One slider per interior knot of a custom set-up (rebuilt only when their number changes)."""
        wanted = s.interior if s.kind == "custom" else ()
        have = [k for k in ctl.controls if k.startswith("knot_")]
        if s.kind == "custom" and len(have) == len(wanted):
            ctl.set_quietly(
                {k: v for k, v in zip(sorted(have, key=lambda k: int(k[5:])), wanted)}
            )
            return
        for k in have:
            ctl.unwatch(k).close()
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

    def accepted(s):
        box.state = s
        sliders_for(s)
        box.controls = dict(ctl.controls)
        _hook(box.controls)

    ctl = _Controller(fixed, compute, render, message, on_accept=accepted)
    ctl.start()
    return box
