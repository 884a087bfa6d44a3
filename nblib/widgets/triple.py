"""01: triples: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html

import ipywidgets as widgets

from .. import _checks
from ..neutrosophic import check_membership
from ..triples import triple_report
from ._controller import (
    _box,
    _Controller,
    _message_widget,
    _status_widget,
)
from .views import LiveBox, TripleView


def triple_checker(
    truth: float = 0.5,
    indeterminacy: float = 0.3,
    falsity: float = 0.2,
    step: float = 0.05,
) -> LiveBox:
    """Three sliders for T, I, F; says which kinds of set the triple belongs to.

    Parameters
    ----------
    truth, indeterminacy, falsity : float
        Initial degrees in [0, 1].
    step : float
        Slider step (one arrow-key press), ``0 < step <= 1``.

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-triple``.  Children: the sliders (``controls`` keys
        ``"truth"``, ``"indeterminacy"``, ``"falsity"``), below them the verdict
        (HTML, class ``nblib-status``), the message (HTML, class
        ``nblib-message``, errors only) and the cube, a live 3-D view the
        mouse turns (:class:`nblib.widgets.views.TripleView`, class ``nblib-plot``,
        ``box.view``; its stored picture is :func:`nblib.plot.plot_triple_cube`).
        The verdict is :func:`nblib.triples.triple_report`.

    Examples
    --------
    >>> box = triple_checker(0.7, 0.0, 0.3)
    >>> "nblib-triple" in box._dom_classes
    True
    >>> box.controls["truth"].value = 0.6      # what a slider move does
    >>> box.state.kinds
    ('neutrosophic',)
    >>> triple_checker(step=0)
    Traceback (most recent call last):
    ...
    ValueError: step = 0.0; expected a finite number > 0
    """
    for name, value in (
        ("truth", truth),
        ("indeterminacy", indeterminacy),
        ("falsity", falsity),
    ):
        check_membership(value, name)
    step = _checks.real(_checks.positive(step, "step"), "step", maximum=1.0)
    controls = {
        name: widgets.FloatSlider(
            value=float(value),
            min=0.0,
            max=1.0,
            step=step,
            description=label,
            continuous_update=False,
            readout_format=".2f",
        )
        for name, value, label in (
            ("truth", truth, "T (truth)"),
            ("indeterminacy", indeterminacy, "I (indet.)"),
            ("falsity", falsity, "F (falsity)"),
        )
    }
    for w in controls.values():
        w.style.description_width = "80px"
    message, status = _message_widget(), _status_widget()
    view = TripleView()

    def render(report):
        view.show(report)
        status.value = html.escape(report.text)

    box = _box(
        [*controls.values(), status, message, view.figure],
        "nblib-triple",
        controls,
        message,
        png=view.static_png,
        view=view,
    )
    ctl = _Controller(
        controls,
        triple_report,
        render,
        message,
        on_accept=lambda r: setattr(box, "state", r),
    )
    ctl.start()
    return box
