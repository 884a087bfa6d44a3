"""Any notebook: interact + picture: see :mod:`nblib.widgets`."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import ipywidgets as widgets

from .._checks import _describe
from ..plot import figure_png as _figure_png
from .views import LiveBox


def interact_with_picture(function: Callable[..., object], **controls: Any) -> LiveBox:
    """``ipywidgets.interact`` whose display also carries a PNG of the first picture.

    Use it where a notebook would write ``ipywidgets.interact(draw, t=slider)``
    with a ``draw`` that makes a matplotlib figure and calls ``plt.show()``:
    JupyterLab and VS Code show the live widget, while nbviewer, code hosts,
    the static book and the PDF (which have no kernel) show the picture that
    ``draw`` makes for the controls' starting values.

    Parameters
    ----------
    function : callable
        Draws (matplotlib, ``plt.show()`` at the end) for the controls' values
        (anything not callable is a ``TypeError``, before a widget is made).
    **controls
        As for ``ipywidgets.interact``: widgets or abbreviations.

    Returns
    -------
    ipywidgets.VBox
        Class ``nblib-interact``; ``box.interactive`` is the ``ipywidgets.interactive``.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> def draw(t=0.5):
    ...     plt.plot([0, 1], [0, t])
    ...     plt.show()
    >>> box = interact_with_picture(draw, t=widgets.FloatSlider(value=0.5, min=0, max=1))  # doctest: +SKIP
    >>> sorted(box._repr_mimebundle_())[1:]      # next to the widget view  # doctest: +SKIP
    ['image/png', 'text/plain']
    """
    if not callable(function):
        raise TypeError(
            f"function = {_describe(function)} ({type(function).__name__}); expected a callable "
            f"that draws a matplotlib figure"
        )
    live = widgets.interactive(function, **controls)

    def png():
        import base64

        import matplotlib.pyplot as plt
        from IPython.utils.capture import capture_output

        before = set(plt.get_fignums())
        with capture_output(display=True) as cap:
            function(**live.kwargs)
        for out in cap.outputs:
            data = out.data.get("image/png") if hasattr(out, "data") else None
            if data is not None:
                return data if isinstance(data, bytes) else base64.b64decode(data)
        new = [n for n in plt.get_fignums() if n not in before] or plt.get_fignums()[
            -1:
        ]
        if not new:
            raise ValueError("the function drew no matplotlib figure")
        fig = plt.figure(new[-1])
        try:
            return _figure_png(fig)
        finally:
            for n in new:
                plt.close(n)

    box = LiveBox([live], png=png)
    box.add_class("nblib-interact")
    box.interactive = live
    return box
