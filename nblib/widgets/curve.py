"""05: the curve editor: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html
from typing import TYPE_CHECKING, Any

import ipywidgets as widgets
import numpy as np

from .. import _checks
from ..explore import (
    curve_state,
)
from ..knots import KNOT_KINDS, KnotKind
from ..neutrosophic import MEMBERSHIP_NAMES
from ._controller import (
    _box,
    _Controller,
    _count,
    _describe,
    _flag,
    _message_widget,
    _set_message,
    _status_widget,
)
from .views import CurveView

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from ..curve import ControlPolygon, NBSplineCurve
    from ..explore import CurveState
    from .views import LiveBox

MIN_HEIGHT, MAX_HEIGHT = 200, 4000  # pixels of the view


def _example_polygon() -> ControlPolygon:
    from ..curve import ControlPolygon

    return ControlPolygon(
        x=[0.0, 1.0, 2.5, 4.0, 5.0],
        y=[0.0, 2.0, 2.5, 1.0, 2.0],
        truth=[0.9, 0.7, 0.5, 0.3, 0.2],
        indeterminacy=[0.1, 0.3, 0.4, 0.3, 0.1],
        falsity=[0.0, 0.2, 0.4, 0.6, 0.8],
    )


def _as_polygon(
    polygon: ControlPolygon | NBSplineCurve | ArrayLike | None,
) -> ControlPolygon:
    """A ControlPolygon from a ControlPolygon, an NBSplineCurve, or an (n, 2) array of points."""
    from ..curve import ControlPolygon, NBSplineCurve

    if polygon is None:
        return _example_polygon()
    if isinstance(polygon, NBSplineCurve):
        return polygon.polygon
    if isinstance(polygon, ControlPolygon):
        return polygon
    if not isinstance(polygon, (list, tuple, np.ndarray)):
        raise TypeError(
            f"polygon = {_checks._describe(polygon)} ({type(polygon).__name__}); expected a "
            f"ControlPolygon, an NBSplineCurve or an (n, 2) array of points"
        )
    pts = _checks.reals(polygon, "polygon", ndim=2)
    if pts.shape[1:] != (2,) or not pts.shape[0]:
        raise ValueError(
            f"polygon has shape {pts.shape}; expected a ControlPolygon, an NBSplineCurve or an "
            f"(n, 2) array of points with n >= 1"
        )
    half = [0.5] * len(pts)
    return ControlPolygon(pts[:, 0], pts[:, 1], half, half, half)


def curve_editor(
    polygon: ControlPolygon | NBSplineCurve | ArrayLike | None = None,
    order: int = 3,
    knots: KnotKind = "clamped",
    memberships: bool = True,
    n: int = 201,
    height: int = 560,
) -> LiveBox:
    """Drag the control points of a neutrosophic B-spline curve; the curve and its basis follow (notebook 05).

    The view (:class:`nblib.widgets.views.CurveView`, plotly) has three panels:

    * **the plane** -- the control polygon (grey) and the curve
      ``(x(t), y(t))`` (black); drag a control point with the mouse;
    * **memberships along the curve** -- ``truth(t)``, ``indeterminacy(t)``,
      ``falsity(t)`` in their :mod:`nblib.style` colours; each control value
      is a handle at its Greville abscissa: drag it up or down.  A value
      dragged outside [0, 1] is refused: the message says which
      (``truth[2] = 1.13 is outside [0, 1]; ...``), the handle jumps back and
      the curve keeps its last good state;
    * **basis functions** ``N_{i,order}(t)``; the one of the point moved last
      is drawn thick (local control: only where it is non-zero does the
      curve move).

    The curve is ``C_f(t) = sum_i N_{i,order}(t) P^f_i`` for every field
    ``f`` (:func:`nblib.explore.curve_state`, with
    :func:`nblib.basis_matrix`).  A drag reaches the kernel when the mouse
    button is released.  Controls: ``"order"`` (slider) and ``"knots"``
    (clamped / uniform).  From code (and in tests) :meth:`box.move` does what
    a drag does.

    Parameters
    ----------
    polygon : ControlPolygon, NBSplineCurve or array of shape (n, 2), optional
        The control points; default a five-point example.  Points given as
        an array get memberships 0.5 (set ``memberships=False`` to hide
        that panel).
    order : int
        ``1 <= order <= n``.
    knots : {"clamped", "uniform"}
    memberships : bool
        Show the membership panel (and its handles); ``True`` or ``False``.
    n : int
        Parameters drawn, ``2 <= n <= 100000``.
    height : int
        Pixels, ``200 <= height <= 4000``.

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-curve``; ``box.state`` the :class:`nblib.explore.CurveState`
        drawn, ``box.view`` the :class:`nblib.widgets.views.CurveView`, ``box.move(kind,
        i, x=None, y=None)`` moves a handle (``kind`` ``"point"``: to ``(x, y)``;
        a membership: its value to ``y``) and returns True if accepted; a
        bad ``kind``, ``i``, ``x`` or ``y`` (a bool, a string, NaN) is refused
        like a bad drag: message shown, nothing changed, False.

    Examples
    --------
    >>> box = curve_editor(order=3)
    >>> box.move("point", 2, x=2.5, y=4.0)                 # drag P_2 up
    True
    >>> float(box.state.polygon.y[2])
    4.0
    >>> box.move("truth", 1, y=1.2)                         # dragged above 1: refused
    False
    >>> float(box.state.polygon.truth[1]), "truth[1] = 1.2 is outside [0, 1]" in box.message.value
    (0.7, True)
    >>> box.controls["order"].value = 4
    >>> box.state.order, box.message.value
    (4, '')
    >>> curve_editor(n=0)
    Traceback (most recent call last):
    ...
    ValueError: n = 0; expected n >= 2
    """
    poly = _as_polygon(polygon)
    memberships = _flag(memberships, "memberships")
    height = _count(height, "height", minimum=MIN_HEIGHT, maximum=MAX_HEIGHT)
    first = curve_state(poly, order, knots, n)
    n_ctrl = len(poly)
    message, status = _message_widget(), _status_widget()
    view = CurveView(n_ctrl, height=height, memberships=memberships)
    controls = {
        "order": widgets.IntSlider(
            value=first.order,
            min=1,
            max=n_ctrl,
            description="order",
            continuous_update=False,
        ),
        "knots": widgets.ToggleButtons(
            options=KNOT_KINDS, value=knots, description="knots"
        ),
    }
    controls["knots"].style.button_width = "80px"
    box = _box(
        [
            widgets.HBox([controls["order"], controls["knots"]]),
            status,
            message,
            view.figure,
        ],
        "nblib-curve",
        controls,
        message,
        png=view.static_png,
        view=view,
    )
    current: dict[str, Any] = {"polygon": poly, "selected": None}

    def compute(order: int, knots: KnotKind) -> CurveState:
        return curve_state(current["polygon"], order, knots, n)

    def render(state: CurveState) -> None:
        view.draw(state, selected=current["selected"])
        status.value = html.escape(state.text)

    ctl = _Controller(
        controls, compute, render, message, on_accept=lambda s: setattr(box, "state", s)
    )

    def move(kind: str, i: int, x: float | None = None, y: float | None = None) -> bool:
        """Move a handle as a drag does; True if accepted (else the message says why, nothing changes)."""
        state = ctl.state
        try:
            p = state.polygon
            kind = _checks.choice(kind, "kind", ("point", *MEMBERSHIP_NAMES))
            i = _checks.index(i, "i", len(p))
            x = (
                None if x is None else _checks.real(x, f"x[{i}]")
            )  # named as the polygon's entry
            y = (
                None
                if y is None
                else _checks.real(y, f"{'y' if kind == 'point' else kind}[{i}]")
            )
            if kind == "point":
                edited = p.replace("x", i, p.x[i] if x is None else x).replace(
                    "y", i, p.y[i] if y is None else y
                )
            else:
                edited = p.replace(
                    kind, i, float(p.field(kind)[i]) if y is None else round(y, 4)
                )
            new = curve_state(edited, state.order, state.knot_kind, n)
            current["selected"] = int(i)
            render(new)
        except Exception as exc:  # noqa: BLE001 -- a drag never raises into the kernel
            _set_message(message, _describe(exc))
            view.draw(state)  # the handle jumps back: last good state
            return False
        current["polygon"] = new.polygon
        ctl._accept(new)
        return True

    view.on_move(move)
    box.move = move
    ctl.start()
    return box
