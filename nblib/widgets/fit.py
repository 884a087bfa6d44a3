"""12: a fitted survey: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html
from typing import Any

import ipywidgets as widgets
import numpy as np
from numpy.typing import ArrayLike

from .. import _checks
from ._controller import (
    _box,
    _Controller,
    _count,
    _inside,
    _integer_range,
    _log_bounds,
    _message_widget,
    _number_range,
    _status_widget,
)
from .views import LiveBox, MembershipView


def fit_explorer(
    x: ArrayLike,
    y: ArrayLike,
    truth: ArrayLike,
    indeterminacy: ArrayLike,
    falsity: ArrayLike,
    n_u: int = 16,
    smoothing: float = 1e-6,
    order: int | tuple[int, int] = (4, 4),
    aspect: float = 0.6,
    n_range: tuple[int, int] = (4, 40),
    smoothing_range: tuple[float, float] = (1e-10, 1e-2),
    n: int | None = None,
) -> LiveBox:
    """Net size and smoothing of a least-squares fit (notebook 12), with the fitted surfaces live in 3-D.

    Each change refits with :func:`nblib.fit_surface` (``n_ctrl = (n_u,
    max(4, round(aspect * n_u)))``, the given ``order``) and sends the new
    surfaces and control nets into the same view.  Controls: ``"n_u"``
    (slider "net n_u"), ``"smoothing"`` (logarithmic slider), ``"zero"``
    (Checkbox "smoothing = 0").  A set-up the fit refuses (e.g. more control
    points than the data support) is shown in the message line and the last
    good fit stays.  The status line gives the net, the smoothing and the
    rms residual per membership.

    Parameters
    ----------
    x, y, truth, indeterminacy, falsity : array_like
        The data collection (as for :func:`nblib.fit_surface`).
    n_u : int
        Control points along u at the start, inside ``n_range``.
    smoothing : float
        ``0`` (the box "smoothing = 0" ticked) or a value inside ``smoothing_range``.
    order : int or (int, int)
        As for :func:`nblib.fit_surface`.
    aspect : float
        ``n_w / n_u`` (finite, ``> 0``; ``n_w`` at least 4).
    n_range : (int, int)
        Slider range of ``n_u``, ``1 <= n_range[0] <= n_range[1]``.
    smoothing_range : (float, float)
        Slider range of the smoothing: finite, ``0 < lo < hi`` (the slider is logarithmic).
    n : int or None
        Grid lines per direction of the drawn surfaces, ``2 <= n <= 2000``;
        ``None`` (the default): 33, or one more than the net's knot spans in
        a direction where it has more than 32, so every span is drawn.  (41
        lines cost the browser half as much again per change as 33 under
        software WebGL, ``benchmarks/interaction.py``.)

    Every argument is checked before anything is built (the data, the
    order and the first net by the first fit).

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-fit``; ``box.state`` is the current ``FittedSurface``.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> px, py = rng.uniform(0, 1, 400), rng.uniform(0, 1, 400)
    >>> box = fit_explorer(px, py, 0.5 + 0.3 * px, 0.2 + 0 * px, 0.4 - 0.2 * py, n_u=5)
    >>> box.state.net.shape
    (5, 4)
    >>> box.controls["n_u"].value = 6
    >>> box.state.net.shape, box.message.value
    ((6, 4), '')
    >>> fit_explorer(px, py, 0.5 + 0.3 * px, 0.2 + 0 * px, 0.4 - 0.2 * py, n_u=50)
    Traceback (most recent call last):
    ...
    ValueError: n_u = 50 is outside n_range = (4, 40); expected 4 <= n_u <= 40
    """
    from ..fit import fit_surface

    n_range = _integer_range(n_range, "n_range", minimum=1)
    n_u = _inside(_checks.integer(n_u, "n_u"), n_range, "n_u", "n_range")
    smoothing_range = _number_range(
        smoothing_range, "smoothing_range", positive=True
    )  # a log slider
    smoothing = _checks.real(smoothing, "smoothing", minimum=0.0)
    if smoothing:
        _inside(smoothing, smoothing_range, "smoothing", "smoothing_range")
    aspect = _checks.positive(aspect, "aspect")
    n = None if n is None else _count(n, "n")
    data = (x, y, truth, indeterminacy, falsity)

    def fit_for(n_u, value):
        n_w = max(4, round(n_u * aspect))
        return fit_surface(
            *data, n_ctrl=(n_u, n_w), order=order, smoothing=value, progress=False
        )

    first = {
        "key": (n_u, smoothing),
        "fit": fit_for(n_u, smoothing),
    }  # the data and order checked by the fit

    message, status = _message_widget(), _status_widget()
    view = MembershipView(height=520)
    lo, hi = _log_bounds(*smoothing_range)
    controls = {
        "n_u": widgets.IntSlider(
            value=n_u,
            min=n_range[0],
            max=n_range[1],
            description="net n_u",
            continuous_update=False,
        ),
        "smoothing": widgets.FloatLogSlider(
            value=smoothing or smoothing_range[0],
            base=10,
            min=lo,
            max=hi,
            description="smoothing",
            continuous_update=False,
        ),
        "zero": widgets.Checkbox(value=smoothing == 0.0, description="smoothing = 0"),
    }
    box = _box(
        [
            widgets.HBox([controls["n_u"], controls["smoothing"], controls["zero"]]),
            status,
            message,
            view.figure,
        ],
        "nblib-fit",
        controls,
        message,
        png=view.static_png,
        view=view,
    )

    def compute(n_u, smoothing, zero):
        key = (n_u, 0.0 if zero else smoothing)
        if key != first["key"]:
            first["key"], first["fit"] = key, fit_for(*key)
        return first["fit"]

    def render(s):
        grid = s.evaluate(*s.params(*((n, n) if n else _lines(s))))
        # one batch: surfaces, nets and title reach the browser as one update, one redraw (the title set
        # after the batch was a second message and a second full redraw of the three WebGL surfaces)
        with view.batch():
            view.set_surface(s, grid=grid)
            view.title = f"fitted surfaces, net {s.net.shape[0]} x {s.net.shape[1]}"  # numbers: status
        rms = ", ".join(f"{f} {v:.3f}" for f, v in s.rms.items())
        text = f"net {s.net.shape[0]} x {s.net.shape[1]}, smoothing {s.smoothing:.1e}: rms {rms}"
        status.value = html.escape(text)

    ctl = _Controller(
        controls, compute, render, message, on_accept=lambda s: setattr(box, "state", s)
    )
    ctl.start()
    return box


def _lines(surface: Any) -> tuple[int, int]:
    """Grid lines per direction for a fitted surface: 33, or its knot spans + 1 where it has more."""
    spans = [
        len(np.unique(knots[order - 1 : len(knots) - order + 1])) - 1
        for knots, order in (
            (surface.knots_u, surface.order_u),
            (surface.knots_w, surface.order_w),
        )
    ]
    return max(33, spans[0] + 1), max(33, spans[1] + 1)
