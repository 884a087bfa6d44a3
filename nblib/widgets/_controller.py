"""Shared plumbing: see :mod:`nblib.widgets`."""

from __future__ import annotations

import html
from collections.abc import Callable, Mapping
from typing import Any

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

from .. import _checks, style
from ..plot import figure_png as _figure_png
from .views import LiveBox

# -- the builders' argument checks (generic ones: _checks; these only add the widgets' own shapes) --------
MAX_DRAWN = (
    2_000  # grid lines or parameters a builder draws along one direction at most
)


def _pair(value, name):
    """``value`` as a tuple of two entries (a point ``(i, j)``, a range ``(lo, hi)``), not yet checked."""
    if (
        isinstance(value, (str, bytes))
        or not hasattr(value, "__len__")
        or not hasattr(value, "__getitem__")
    ):
        raise TypeError(
            f"{name} = {_checks._describe(value)} ({type(value).__name__}); "
            f"expected a pair of two values"
        )
    if len(value) != 2:
        entries = "entry" if len(value) == 1 else "entries"
        raise ValueError(
            f"{name} = {_checks._describe(value)} has {len(value)} {entries}; "
            f"expected a pair of two values"
        )
    return value[0], value[1]


def _point(value, name="point"):
    """A pair of integer indices ``(i, j)`` as ints (their range is the state's check)."""
    a, b = _pair(value, name)
    return _checks.integer(a, f"{name}[0]"), _checks.integer(b, f"{name}[1]")


def _number_range(value, name, positive=False):
    """``(lo, hi)`` of a slider: finite reals, ``lo < hi``, both ``> 0`` if ``positive`` (a log slider)."""
    a, b = _pair(value, name)
    check = _checks.positive if positive else _checks.real
    lo, hi = check(a, f"{name}[0]"), check(b, f"{name}[1]")
    if not lo < hi:
        raise ValueError(f"{name} = ({lo!r}, {hi!r}); expected {name}[0] < {name}[1]")
    return lo, hi


def _integer_range(value, name, minimum=1):
    """``(lo, hi)`` of an integer slider: ints with ``minimum <= lo <= hi``."""
    a, b = _pair(value, name)
    lo = _checks.integer(a, f"{name}[0]", minimum=minimum)
    hi = _checks.integer(b, f"{name}[1]", minimum=minimum)
    if not lo <= hi:
        raise ValueError(f"{name} = ({lo}, {hi}); expected {name}[0] <= {name}[1]")
    return lo, hi


def _log_bounds(lo, hi):
    """Exponents ``(a, b)`` of a base-10 log slider with ``10**a <= lo`` and ``10**b >= hi``.

    ``10**log10(50)`` is ``49.99999999999999``: without the widening the
    slider would clip a start value at an end of its range.
    """
    a, b = float(np.log10(lo)), float(np.log10(hi))
    while 10.0**a > lo:
        a = float(np.nextafter(a, -np.inf))
    while 10.0**b < hi:
        b = float(np.nextafter(b, np.inf))
    return a, b


def _inside(value, bounds, name, range_name):
    """Raise unless ``bounds[0] <= value <= bounds[1]`` (a slider would clip the value silently)."""
    lo, hi = bounds
    if not lo <= value <= hi:
        raise ValueError(
            f"{name} = {value!r} is outside {range_name} = ({lo!r}, {hi!r}); "
            f"expected {lo!r} <= {name} <= {hi!r}"
        )
    return value


_flag = _checks.flag  # the one "expected True or False" check


def _label(value, name):
    """A non-empty string (a label drawn in a title or an axis)."""
    if not isinstance(value, str):
        raise TypeError(
            f"{name} = {_checks._describe(value)} ({type(value).__name__}); expected a string"
        )
    if not value.strip():
        raise ValueError(f"{name} = {value!r} is empty; expected a label")
    return value


def _count(value, name, minimum=2, maximum=MAX_DRAWN):
    """An int in ``[minimum, maximum]`` (grid lines, parameters, pixels)."""
    return _checks.integer(value, name, minimum=minimum, maximum=maximum)


def _instance(value, name, cls, what):
    """``value`` if it is a ``cls``; else a TypeError saying ``what`` is expected."""
    if not isinstance(value, cls):
        raise TypeError(
            f"{name} = {_checks._describe(value)} ({type(value).__name__}); expected {what}"
        )
    return value


def _hook(controls):
    """Give every control a stable CSS class ``nblib-ctl-<key>`` (for tests and styling)."""
    for key, w in controls.items():
        cls = f"nblib-ctl-{key.replace('_', '-')}"
        if cls not in w._dom_classes:
            w.add_class(cls)


def _message_widget():
    # its line is reserved (min_height): a refusal shown or cleared no longer moves the plot below it
    msg = widgets.HTML(value="", layout=widgets.Layout(min_height="1.7em"))
    msg.add_class("nblib-message")
    return msg


def _status_widget():
    status = widgets.HTML(value="")
    status.add_class("nblib-status")
    return status


def _plot_widget():
    out = widgets.Output()
    out.add_class("nblib-plot")
    return out


def _set_message(msg, text):
    """Show ``text`` (an error in words) in the message widget; '' clears it."""
    msg.value = (
        ""
        if not text
        else f'<span style="color:{style.ERROR_COLOR}">{html.escape(str(text))}</span>'
    )


def _describe(exc):
    """An exception as a sentence for the message label (never a traceback)."""
    if isinstance(exc, (ValueError, TypeError, IndexError, KeyError)):
        return f"Refused: {exc}"
    return f"Refused (unexpected {type(exc).__name__}): {exc}"


def _figure3d(figsize):
    """3-D axes on a Figure made without pyplot (the widgets display it themselves)."""
    return Figure(figsize=figsize).add_subplot(projection="3d")


def _show(out, fig):
    """Replace the Output widget's content by ``fig`` as a PNG; keeps the PNG for the static copy.

    The PNG is made here (not by IPython's figure formatter), so it shows
    whether or not the notebook ran ``%matplotlib inline``.  Outside a
    running IPython kernel (doctests, scripts) nothing is displayed.
    """
    from IPython import get_ipython
    from IPython.display import Image, display

    if get_ipython() is None:
        out._nblib_png = lambda: _figure_png(fig)
        return
    png = _figure_png(fig)
    out._nblib_png = lambda: png
    with out:
        out.clear_output(wait=True)
        display(Image(data=png, format="png"))


def _show_png(out: widgets.Output, png: Callable[[], bytes]) -> None:
    """Like :func:`_show` for a picture made elsewhere: ``png()`` returns the PNG bytes.

    In a running IPython kernel ``png`` is called at once and its picture
    replaces the Output widget's content; outside one (doctests, scripts)
    nothing is drawn until the stored picture is asked for.
    """
    from IPython import get_ipython
    from IPython.display import Image, display

    if get_ipython() is None:
        out._nblib_png = png
        return
    data = png()
    out._nblib_png = lambda: data
    with out:
        out.clear_output(wait=True)
        display(Image(data=data, format="png"))


class _Controller:
    """Last-good-state bookkeeping: one pattern for every widget.

    ``controls`` maps names to value widgets.  On every change of one of them
    the values go through ``compute(**values)`` (the name of the control that
    changed is ``ctl.changed_name``, ``None`` for a full recomputation); if it raises, or
    ``render(state)`` does, the message is shown and the changed control is
    set back (quietly) to its last good value; otherwise ``on_accept(state)``
    runs (it may set controls quietly, e.g. fields showing the state) and the
    values become the last good ones.  Controls can join and leave
    (:meth:`watch`, :meth:`unwatch`), e.g. one slider per interior knot.
    """

    def __init__(
        self,
        controls: Mapping[str, widgets.ValueWidget],
        compute: Callable[..., Any],
        render: Callable[[Any], object],
        message: widgets.HTML,
        on_accept: Callable[[Any], object] | None = None,
    ) -> None:
        self.controls: dict[str, widgets.ValueWidget] = {}
        self.compute, self.render, self.message, self.on_accept = (
            compute,
            render,
            message,
            on_accept,
        )
        self.busy = False
        self.state: Any = None
        self.changed_name: str | None = None
        self.good: dict[str, Any] = {}
        for name, w in controls.items():
            self.watch(name, w)

    def watch(self, name: str, widget: widgets.ValueWidget) -> None:
        self.controls[name] = widget
        widget.observe(self._observer(name), names="value")
        self.good[name] = widget.value

    def _observer(self, name):
        def changed(change):
            if not self.busy and self.controls.get(name) is change["owner"]:
                self.update(name)

        return changed

    def unwatch(self, name: str) -> widgets.ValueWidget | None:
        w = self.controls.pop(name, None)
        self.good.pop(name, None)
        return w

    def values(self) -> dict[str, Any]:
        return {name: w.value for name, w in self.controls.items()}

    def set_quietly(self, updates: Mapping[str, Any]) -> None:
        """Set control values without triggering a recomputation."""
        self.busy = True
        try:
            for name, value in updates.items():
                self.controls[name].value = value
        finally:
            self.busy = False

    def start(self) -> Any:
        """The first state: computed and drawn; a bad start raises the library's own error."""
        self.changed_name = None
        state = self.compute(**self.values())
        self.render(state)
        self._accept(state)
        return state

    def _accept(self, state):
        self.state = state
        _set_message(self.message, "")
        if self.on_accept is not None:
            self.on_accept(state)
        self.good = self.values()

    def update(self, changed: str | None = None) -> bool:
        """Recompute from the current control values; True if accepted."""
        self.changed_name = changed
        try:
            state = self.compute(**self.values())
            self.render(state)
        except Exception as exc:  # noqa: BLE001 -- a callback must never raise into the kernel
            _set_message(self.message, _describe(exc))
            if changed is not None and changed in self.good:
                self.set_quietly({changed: self.good[changed]})
            return False
        self._accept(state)
        return True


def _box(children, cls, controls, message, png, **extra):
    """The top box: class, hooks, ``controls``, ``message`` and a stored picture."""
    box = LiveBox(children, png=png)
    box.add_class(cls)
    box.controls = dict(controls)
    box.message = message
    _hook(box.controls)
    for name, value in extra.items():
        setattr(box, name, value)
    return box
