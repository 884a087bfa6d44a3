"""The paper's worked example (section 4): a 4 x 4 net, orders 4 (u) and 3 (w).

Our copy of the paper is damaged (notebook 16, "The damaged worked example"):

* columns j = 0 (y = 16) and j = 1 (y = 6) are printed complete;
* a third block, labelled j = 2, prints y = -16 for all four points and
  x = 16 for both of its last two points, where the grid needs x = 6 for the
  third (i = 2);
* the fourth column is missing.

The grid is almost surely x = -16, -6, 6, 16 along i and y = 16, 6, -6, -16
along j.  Whether the printed block is the column at y = -16 (its printed y,
label wrong) or at y = -6 (its label, y wrong) cannot be decided from the
text, so both readings are available:

``"printed-y"`` (default)
    The block is column j = 3 at its printed y = -16; x of P_{2,3} is
    corrected to 6.  Column j = 2 (y = -6) is reconstructed: each membership
    is the mean of its neighbours in columns 1 and 3.
``"printed-label"``
    The block is column j = 2, its y corrected to -6 and x of P_{2,2} to 6.
    Column j = 3 (y = -16) is reconstructed by linear extrapolation from
    columns 1 and 2 (``2 * P_i2 - P_i1``, which stays inside [0, 1] here).

Every entry carries a provenance label: ``printed``, ``corrected`` or
``reconstructed``.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from . import _checks
from .neutrosophic import FIELDS, MEMBERSHIP_NAMES, ControlNet

__all__ = [
    "PRINTED_TUPLES",
    "PAPER_ORDER",
    "paper_example",
    "EXAMPLE_ORDERS",
    "VARIANTS",
    "varied_example",
]

PAPER_ORDER = "TFI"
"""The membership order of the paper's tuples: truth, falsity, indeterminacy."""

EXAMPLE_ORDERS = {"order_u": 4, "order_w": 3}
"""Orders of the worked example: k = 4 in u (cubic), l = 3 in w (quadratic)."""

VARIANTS = ("printed-y", "printed-label")

PRINTED_TUPLES = (
    # (label as printed, tuple exactly as printed: <(x, y); T, F, I>)
    ("P_{0,0}", "<(-16, 16); 0.4, 0.7, 0.2>"),
    ("P_{1,0}", "<(-6, 16); 0.6, 0.4, 0.3>"),
    ("P_{2,0}", "<(6, 16); 0.6, 0.2, 0.5>"),
    ("P_{3,0}", "<(16, 16); 0.7, 0.3, 0.3>"),
    ("P_{0,1}", "<(-16, 6); 0.9, 0.3, 0.1>"),
    ("P_{1,1}", "<(-6, 6); 0.8, 0.2, 0.3>"),
    ("P_{2,1}", "<(6, 6); 0.8, 0.4, 0.1>"),
    ("P_{3,1}", "<(16, 6); 0.4, 0.6, 0.3>"),
    ("P_{0,2}", "<(-16, -16); 0.6, 0.5, 0.2>"),
    ("P_{1,2}", "<(-6, -16); 0.7, 0.4, 0.2>"),
    ("P_{2,2}", "<(16, -16); 0.7, 0.4, 0.2>"),
    ("P_{3,2}", "<(16, -16); 0.7, 0.4, 0.2>"),
)
"""The twelve control points as printed in our copy, damage included."""

_GRID_X = (-16.0, -6.0, 6.0, 16.0)
_GRID_Y = (16.0, 6.0, -6.0, -16.0)


def _printed_columns() -> ControlNet:
    """The printed tuples as three columns of (x, y, truth, falsity, indeterminacy)."""
    net = ControlNet.from_tuples(
        [[PRINTED_TUPLES[4 * j + i][1] for j in range(3)] for i in range(4)],
        order=PAPER_ORDER,
    )
    return net


def paper_example(
    variant: Literal["printed-y", "printed-label"] = "printed-y",
) -> ControlNet:
    """The 4 x 4 neutrosophic control net of the paper's section 4, reconstructed.

    Parameters
    ----------
    variant : {"printed-y", "printed-label"}
        Which reading of the damaged third block to use (see the module
        docstring).  Default ``"printed-y"``.

    Returns
    -------
    ControlNet
        With ``provenance`` set for every entry.

    Examples
    --------
    >>> net = paper_example()
    >>> net.shape
    (4, 4)
    >>> float(net.truth[0, 0]), float(net.falsity[0, 0]), float(net.indeterminacy[0, 0])
    (0.4, 0.7, 0.2)
    >>> net.provenance["x"][2, 3], net.provenance["truth"][0, 2]
    ('corrected', 'reconstructed')
    >>> net.y[0].tolist()
    [16.0, 6.0, -6.0, -16.0]
    """
    _checks.choice(variant, "variant", VARIANTS)
    printed = _printed_columns()
    data = {f: np.zeros((4, 4)) for f in FIELDS}
    prov = {f: np.full((4, 4), "printed", dtype=object) for f in FIELDS}
    block_j, recon_j = (3, 2) if variant == "printed-y" else (2, 3)
    for j_src, j_dst in ((0, 0), (1, 1), (2, block_j)):
        for f in FIELDS:
            data[f][:, j_dst] = printed.field(f)[:, j_src]
    # corrections inside the printed block
    data["x"][2, block_j] = _GRID_X[2]
    prov["x"][2, block_j] = "corrected"
    if variant == "printed-label":
        data["y"][:, block_j] = _GRID_Y[block_j]
        prov["y"][:, block_j] = "corrected"
    # the reconstructed column
    data["x"][:, recon_j] = _GRID_X
    data["y"][:, recon_j] = _GRID_Y[recon_j]
    for f in MEMBERSHIP_NAMES:
        if variant == "printed-y":
            col = (data[f][:, 1] + data[f][:, 3]) / 2
        else:
            col = 2 * data[f][:, 2] - data[f][:, 1]
        data[f][:, recon_j] = np.round(col, 12)  # 0.75, not 0.7500000000000001
    for f in FIELDS:
        prov[f][:, recon_j] = "reconstructed"
    return ControlNet(**data, provenance=prov)


_VARIED_TRUTH = (
    (0.6, 0.7, 0.7, 0.5),
    (0.7, 0.8, 0.7, 0.6),
    (0.8, 0.9, 0.8, 0.6),
    (0.8, 0.9, 0.9, 0.7),
)
_VARIED_INDETERMINACY = (
    (0.1, 0.1, 0.1, 0.2),
    (0.1, 0.1, 0.2, 0.2),
    (0.5, 0.6, 0.6, 0.5),
    (0.7, 0.8, 0.7, 0.6),
)
_VARIED_FALSITY = (
    (0.3, 0.2, 0.2, 0.4),
    (0.2, 0.1, 0.2, 0.3),
    (0.1, 0.1, 0.1, 0.3),
    (0.1, 0.0, 0.1, 0.2),
)


def varied_example() -> ControlNet:
    r"""A second 4 x 4 net whose sum T + I + F varies (from 1.0 to 1.7), for decisions.

    Every control point of :func:`paper_example` has ``T + I + F = 1.3``,
    so on its whole surface score ``(2 + T - I - F)/3 = (0.7 + 2T)/3`` and
    accuracy ``T - F = 2T + I - 1.3``: ranking by score is ranking by truth
    there, and the indeterminacy never shows on its own.  This net breaks
    the constant sum on purpose.  It has the same grid (x = -16, -6, 6, 16
    along i, y = 16, 6, -6, -16 along j) and is meant for the same orders
    (:data:`EXAMPLE_ORDERS`: 4 in u, 3 in w).

    The story: the west half (i = 0, 1) is well observed (indeterminacy
    0.1-0.2); the east half (i = 2, 3) reads as *more* true and *less*
    false, but is largely indeterminate (0.5-0.8).  So the two crisp
    values disagree:

    * ``P_11 = <0.8, 0.1, 0.1>`` and ``P_20 = <0.8, 0.5, 0.1>`` differ in
      indeterminacy only: equal accuracy 0.7, scores 0.867 and 0.733;
    * cut the parameter domain into 2 x 2 regions: by mean score the two
      western regions come first, by mean accuracy (and by mean truth) the
      two eastern ones.

    Returns
    -------
    ControlNet
        Every entry has provenance ``"user"`` (the values are made up, not
        from the paper).

    See Also
    --------
    paper_example : the paper's net, whose T + I + F is 1.3 everywhere.

    Examples
    --------
    >>> net = varied_example()
    >>> total = net.truth + net.indeterminacy + net.falsity
    >>> float(total.min().round(12)), float(total.max().round(12))
    (1.0, 1.7)
    >>> from nblib.decision import accuracy, score
    >>> p, q = net.point(1, 1), net.point(2, 0)
    >>> [round(accuracy(a.truth, a.indeterminacy, a.falsity), 12) for a in (p, q)]
    [0.7, 0.7]
    >>> [round(score(a.truth, a.indeterminacy, a.falsity), 3) for a in (p, q)]
    [0.867, 0.733]
    >>> from nblib.decision import rank_regions
    >>> from nblib.surface import NBSplineSurface
    >>> s = NBSplineSurface(net, **EXAMPLE_ORDERS)
    >>> rank_regions(s, (2, 2)).order()             # west (a = 0) first
    [(0, 0), (0, 1), (1, 0), (1, 1)]
    >>> rank_regions(s, (2, 2), key="accuracy").order()   # east (a = 1) first
    [(1, 0), (1, 1), (0, 0), (0, 1)]
    """
    x = np.array([[gx] * 4 for gx in _GRID_X])
    y = np.array([list(_GRID_Y)] * 4)
    prov = {f: np.full((4, 4), "user", dtype=object) for f in FIELDS}
    return ControlNet(
        x, y, _VARIED_TRUTH, _VARIED_INDETERMINACY, _VARIED_FALSITY, provenance=prov
    )
