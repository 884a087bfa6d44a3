"""The plotting layer: matplotlib helpers (``ax=None`` in, axes out, never ``plt.show()``).

Nothing in the core imports this package; it imports the core.

=====================  =========================================================
module                 what it draws
=====================  =========================================================
:mod:`.surfaces`       nets, basis functions, membership surfaces, Figures 1–4,
                       the widgets' static pictures (re-exported here)
:mod:`.fit`            sections, membership and residual maps, GCV (11, 12)
:mod:`.maps`           height maps and membership maps of real data (13)
=====================  =========================================================

:func:`figure_png` turns any figure into the PNG bytes the widgets store.

Examples
--------
>>> import nblib, nblib.plot as nbplot
>>> ax = nbplot.plot_basis(nblib.clamped_knots(4, 3), 3)
>>> [line.get_label() for line in ax.lines[:2]]      # one curve per basis function
['$N_{0,3}(u)$', '$N_{1,3}(u)$']
>>> import matplotlib.pyplot as plt; plt.close(ax.figure)
"""

from . import fit, maps
from ._png import figure_png
from .surfaces import (
    axes3d,
    paper_figure,
    plot_basis,
    plot_curve_state,
    plot_explorer,
    plot_layers,
    plot_memberships,
    plot_net,
    plot_surface,
    plot_triple_cube,
)

__all__ = [
    "axes3d",
    "plot_net",
    "plot_surface",
    "plot_memberships",
    "plot_basis",
    "paper_figure",
    "plot_layers",
    "plot_triple_cube",
    "plot_explorer",
    "plot_curve_state",
    "figure_png",
    "fit",
    "maps",
]
