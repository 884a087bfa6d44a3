"""What the surface explorers compute, without widgets: the state shown, an edit of the net.

The explorers in :mod:`nblib.widgets` call these functions and only draw what
they return; a notebook prints the same functions next to the widget cell so
that nbval checks the numbers.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

import numpy as np

from . import _checks
from ._frozen import Frozen, frozen
from .examples import EXAMPLE_ORDERS, paper_example
from .knots import KNOT_KINDS, greville, knots_of_kind
from .neutrosophic import FIELDS, MEMBERSHIP_NAMES, ControlNet
from .surface import NBSplineSurface

# names for the annotations only (curve_state and decision_state import curve and decision
# when they run)
if TYPE_CHECKING:
    from collections.abc import Mapping

    from numpy.typing import NDArray

    from .curve import ControlPolygon, NBSplineCurve
    from .decision import RegionRanking
    from .knots import KnotKind
    from .neutrosophic import MembershipName

DecisionKey = Literal["score", "accuracy"]
"""The ranking keys of :func:`decision_state`."""

__all__ = [
    "EXPLORER_MEMBERSHIPS",
    "ExplorerState",
    "explorer_state",
    "edit_membership",
    "param_grid",
    "NurbsState",
    "nurbs_state",
    "DecisionState",
    "decision_state",
    "CurveState",
    "curve_state",
]

EXPLORER_MEMBERSHIPS = (*MEMBERSHIP_NAMES, "all")
"""What the surface explorer can show: one membership by name, or ``"all"`` of them."""
_MAX_DRAWN = 100_000  # parameters drawn along one direction at most


def _net(net: ControlNet | None) -> ControlNet:
    """The default net, or ``net`` if it is a ControlNet."""
    net = paper_example() if net is None else net
    if not isinstance(net, ControlNet):
        raise TypeError(f"net must be a ControlNet, got {type(net).__name__}")
    return net


def _point(i: int, j: int, shape: tuple[int, int]) -> tuple[int, int]:
    """``(i, j)`` as ints inside a net of ``shape``; a NetIndexError (or TypeError) naming i or j."""
    return _checks.index(i, "i", shape[0]), _checks.index(j, "j", shape[1])


@frozen(eq=False)
class ExplorerState(Frozen):
    """What the surface explorer shows: the surface, the memberships drawn, the selected point."""

    surface: NBSplineSurface
    memberships: tuple[str, ...]
    point: tuple[int, int]
    influence: tuple[tuple[float, float], tuple[float, float]]
    knot_kind: KnotKind

    @property
    def net(self) -> ControlNet:
        """The surface's control net."""
        return self.surface.net

    @property
    def text(self) -> str:
        """One line: the memberships, orders and knots, and the selected point with its influence."""
        i, j = self.point
        (u0, u1), (w0, w1) = self.influence
        p = self.net.point(i, j)
        return (
            f"{', '.join(self.memberships)}; order_u = {self.surface.order_u}, order_w = "
            f"{self.surface.order_w}, {self.knot_kind} knots. P[{i}, {j}] at (x, y) = ({p.x:g}, {p.y:g}) "
            f"has T = {p.truth:g}, I = {p.indeterminacy:g}, F = {p.falsity:g} and influences "
            f"u in [{u0:g}, {u1:g}], w in [{w0:g}, {w1:g}]."
        )

    def __str__(self) -> str:
        return self.text


def explorer_state(
    net: ControlNet | None = None,
    order_u: int = EXAMPLE_ORDERS["order_u"],
    order_w: int = EXAMPLE_ORDERS["order_w"],
    knots: KnotKind = "clamped",
    membership: str = "truth",
    i: int = 1,
    j: int = 3,
) -> ExplorerState:
    """The surface explorer's computation, without widgets.

    Parameters
    ----------
    net : ControlNet, optional
        Default: the paper's example, :func:`nblib.paper_example`.
    order_u, order_w : int
        Orders (default the example's 4 and 3).
    knots : {"clamped", "uniform"}
        Knot kind used in both directions (:data:`nblib.knots.KNOT_KINDS`).
    membership : {"truth", "indeterminacy", "falsity", "all"}
    i, j : int
        The selected control point ``P_ij``.

    Returns
    -------
    ExplorerState
        ``influence`` is ``surface.influence(i, j)``: the parameter rectangle
        outside of which the surface does not depend on ``P_ij``.

    Raises
    ------
    TypeError, ValueError
        Naming the argument: ``knots`` not a kind's name, ``membership``
        unknown, orders out of range, ``i``/``j`` not integers.
    NetIndexError
        ``i`` or ``j`` outside the net (an ``IndexError`` and a ``ValueError``).

    Examples
    --------
    >>> s = explorer_state()
    >>> s.influence
    ((0.0, 1.0), (0.5, 1.0))
    >>> explorer_state(order_u=2, order_w=2, i=1, j=1).influence   # knots 0, 1/3, 2/3, 1
    ((0.0, 0.6666666666666666), (0.0, 0.6666666666666666))
    >>> explorer_state(order_u=5)
    Traceback (most recent call last):
    ...
    ValueError: order_u = 5; expected 1 <= order_u <= 4 (the number of control points along u)
    >>> explorer_state(i=-1)
    Traceback (most recent call last):
    ...
    nblib._checks.NetIndexError: i = -1 is out of range; expected 0 <= i < 4
    """
    net = _net(net)
    knots = _checks.choice(knots, "knots", KNOT_KINDS)
    membership = _checks.choice(membership, "membership", EXPLORER_MEMBERSHIPS)
    i, j = _point(i, j, net.shape)
    surface = NBSplineSurface(net, order_u, order_w, knots_u=knots, knots_w=knots)
    fields = MEMBERSHIP_NAMES if membership == "all" else (membership,)
    return ExplorerState(
        surface=surface,
        memberships=fields,
        point=(i, j),
        influence=surface.influence(i, j),
        knot_kind=knots,
    )


def edit_membership(
    net: ControlNet, field: MembershipName, i: int, j: int, text: str | float
) -> ControlNet:
    """``net`` with one membership degree replaced by the number typed in ``text``.

    Parameters
    ----------
    net : ControlNet
    field : {"truth", "indeterminacy", "falsity"}
    i, j : int
    text : str or float
        What was typed; parsed with ``float``.

    Returns
    -------
    ControlNet
        A new net (``net`` is not changed).

    Raises
    ------
    ValueError
        For text that is not a number, or a degree outside [0, 1] (the
        message of :meth:`ControlNet.replace`).

    Examples
    --------
    >>> net = paper_example()
    >>> float(edit_membership(net, "truth", 1, 2, " 0.25 ").truth[1, 2])
    0.25
    >>> edit_membership(net, "truth", 1, 2, "1.5")
    Traceback (most recent call last):
    ...
    ValueError: truth[1, 2] = 1.5 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1
    >>> edit_membership(net, "falsity", 0, 0, "abc")
    Traceback (most recent call last):
    ...
    ValueError: falsity[0, 0] = 'abc' is not a number; type a degree between 0 and 1
    """
    if not isinstance(net, ControlNet):
        raise TypeError(f"net must be a ControlNet, got {type(net).__name__}")
    field = _checks.choice(field, "field", MEMBERSHIP_NAMES)
    i, j = _point(i, j, net.shape)
    if isinstance(text, str):
        try:
            value = float(text.strip())
        except ValueError:
            raise ValueError(
                f"{field}[{i}, {j}] = {text.strip()!r} is not a number; "
                "type a degree between 0 and 1"
            ) from None
    else:
        value = text
    return net.replace(field, i, j, value)


def param_grid(surface: NBSplineSurface, n: int = 33) -> list[NDArray[np.float64]]:
    """Equally spaced parameters plus the knots inside the range (so patch edges fall on grid lines).

    Examples
    --------
    >>> u, w = param_grid(NBSplineSurface(paper_example(), 4, 3), n=4)
    >>> np.round(u, 3).tolist()                # clamped order 4 on 4 points: no interior knot
    [0.0, 0.333, 0.667, 1.0]
    >>> np.round(w, 3).tolist()                # order 3: the interior knot 1/2 joins the grid
    [0.0, 0.333, 0.5, 0.667, 1.0]
    """
    if not isinstance(surface, NBSplineSurface):
        raise TypeError(
            f"surface must be an NBSplineSurface, got {type(surface).__name__}"
        )
    n = _checks.integer(n, "n", minimum=2, maximum=_MAX_DRAWN)
    grids = []
    for knots, (lo, hi) in (
        (surface.knots_u, surface.range_u),
        (surface.knots_w, surface.range_w),
    ):
        inner = [float(v) for v in knots if lo <= v <= hi]
        grids.append(np.unique(np.concatenate([np.linspace(lo, hi, n), inner])))
    return grids


# --------------------------------------------------------------------------- notebook 14: one weight
@frozen(eq=False)
class NurbsState(Frozen):
    """The rational surface with one weight changed, and where the Greville point of ``P_ij`` lands."""

    surface: NBSplineSurface
    point: tuple[int, int]
    weight: float
    greville: tuple[float, float]
    values: Mapping[str, float]

    @property
    def net(self) -> ControlNet:
        """The control net (unchanged: only the weight of ``P_ij`` differs)."""
        return self.surface.net

    @property
    def text(self) -> str:
        """One line: the weight, where the Greville point lands and the memberships there."""
        i, j = self.point
        v = self.values
        return (
            f"h[{i}, {j}] = {self.weight:.3g} (every other weight 1): the Greville point of P[{i}, {j}] "
            f"lands at (x, y) = ({v['x']:.3f}, {v['y']:.3f}); truth {v['truth']:.4f}, indeterminacy "
            f"{v['indeterminacy']:.4f}, falsity {v['falsity']:.4f}"
        )


def nurbs_state(
    net: ControlNet | None = None,
    order_u: int = 4,
    order_w: int = 3,
    i: int = 1,
    j: int = 1,
    weight: float = 4.0,
) -> NurbsState:
    """The NURBS surface whose weights are all 1 except ``h_ij = weight`` (notebook 14's explorer).

    Parameters
    ----------
    net : ControlNet, optional
        Default :func:`nblib.paper_example`.
    order_u, order_w : int
    i, j : int
        The weighted control point.
    weight : float
        A finite weight ``> 0`` (a bool is refused); its ratio to the other
        weights (1) must be one a float can carry.

    Returns
    -------
    NurbsState

    Examples
    --------
    >>> s = nurbs_state(weight=1.0)          # all weights 1: the B-spline surface
    >>> round(s.values["truth"] - float(NBSplineSurface(paper_example(), 4, 3).evaluate(
    ...     [s.greville[0]], [s.greville[1]]).truth[0, 0]), 15)
    0.0
    >>> try:
    ...     nurbs_state(weight=0.0)
    ... except ValueError as exc:
    ...     print("refused:", exc)
    refused: weight = 0.0; expected a finite number > 0
    """
    net = _net(net)
    i, j = _point(i, j, net.shape)
    weight = _checks.positive(weight, "weight")
    if not min(weight, 1.0 / weight) >= np.finfo(float).tiny:
        raise ValueError(
            f"weight = {weight!r}; its ratio to the other weights (1) must lie in "
            f"[{np.finfo(float).tiny:.3g}, {1 / np.finfo(float).tiny:.3g}]"
        )
    weights = np.ones(net.shape)
    weights[i, j] = weight
    surface = NBSplineSurface(net, order_u, order_w, weights=weights)
    gu = float(greville(surface.knots_u, surface.order_u)[i])
    gw = float(greville(surface.knots_w, surface.order_w)[j])
    g = surface.evaluate([gu], [gw])
    values = {f: float(g[f][0, 0]) for f in FIELDS}
    return NurbsState(
        surface=surface, point=(i, j), weight=weight, greville=(gu, gw), values=values
    )


# --------------------------------------------------------------------------- notebook 15: decisions
@frozen(eq=False)
class DecisionState(Frozen):
    """A surface after editing the indeterminacy of one control point, and its region ranking."""

    surface: NBSplineSurface
    point: tuple[int, int]
    ranking: RegionRanking
    key: DecisionKey

    @property
    def net(self) -> ControlNet:
        """The edited control net."""
        return self.surface.net

    @property
    def text(self) -> str:
        """One line: the edited I, the key and what it ranks, the best and the most indeterminate region.

        Ranked by accuracy the line says that the accuracy ``T - F`` leaves
        the indeterminacy out (so moving I cannot change that ranking, ties
        aside) and gives the best region's mean accuracy, not its score.
        """
        r = self.ranking
        i, j = self.point
        if self.key == "accuracy":
            ranked = (
                "ranked by accuracy T - F (I does not enter): best region "
                f"{r.best.index} (mean accuracy {r.best.accuracy:.3f})"
            )
        else:
            ranked = (
                f"ranked by score: best region {r.best.index} "
                f"(mean score {r.best.score:.3f})"
            )
        return (
            f"I of P[{i}, {j}] = {float(self.net.indeterminacy[i, j]):g}; {ranked}, "
            f"most indeterminate region {r.most_indeterminate.index}"
        )


def decision_state(
    surface: NBSplineSurface | None = None,
    i: int = 0,
    j: int = 1,
    indeterminacy: float | None = None,
    key: DecisionKey = "score",
    n_regions: int | tuple[int, int] = (4, 4),
) -> DecisionState:
    """The ranking of regions after setting the indeterminacy of ``P_ij`` (notebook 15's explorer).

    Parameters
    ----------
    surface : NBSplineSurface, optional
        Default the paper's example with orders 4 and 3.
    i, j : int
    indeterminacy : float, optional
        New I of ``P_ij`` (checked by :meth:`ControlNet.replace`); default unchanged.
    key : {"score", "accuracy"}
    n_regions : (int, int)

    Returns
    -------
    DecisionState

    Examples
    --------
    >>> decision_state(indeterminacy=1.5)
    Traceback (most recent call last):
    ...
    ValueError: indeterminacy[0, 1] = 1.5 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1
    """
    from .decision import RANKING_KEYS, rank_regions

    if surface is None:
        surface = NBSplineSurface(
            paper_example(), EXAMPLE_ORDERS["order_u"], EXAMPLE_ORDERS["order_w"]
        )
    if not isinstance(surface, NBSplineSurface):
        raise TypeError(
            f"surface must be an NBSplineSurface, got {type(surface).__name__}"
        )
    key = _checks.choice(key, "key", RANKING_KEYS)
    net = surface.net
    i, j = _point(i, j, net.shape)
    if indeterminacy is not None:
        net = net.replace("indeterminacy", i, j, indeterminacy)
    edited = surface.with_net(net)
    return DecisionState(
        surface=edited,
        point=(i, j),
        ranking=rank_regions(edited, n_regions, key=key),
        key=key,
    )


# --------------------------------------------------------------------------- notebook 05: a curve
@frozen(eq=False)
class CurveState(Frozen):
    """A neutrosophic B-spline curve as the curve editor draws it: polygon, basis and curve values.

    ``polygon`` is a :class:`nblib.ControlPolygon`; ``t`` the parameters
    drawn; ``N`` the basis matrix at ``t`` (``len(t) x (n+1)``); ``values``
    maps ``x``, ``y`` and each membership to ``N @ P_field`` (the curve);
    ``greville`` the Greville abscissae, where the editor shows each control
    value of a membership.  Immutable: the arrays are read-only (for good)
    and ``values`` is a read-only mapping.
    """

    polygon: ControlPolygon
    order: int
    knot_kind: KnotKind
    knots: tuple[float, ...]
    t: NDArray[np.float64]
    N: NDArray[np.float64]
    values: Mapping[str, NDArray[np.float64]]
    greville: NDArray[np.float64]

    @property
    def degree(self) -> int:
        return self.order - 1

    @property
    def shown_range(self) -> tuple[float, float]:
        """The parameters the editor's membership and basis panels show: ``(lo, hi)``.

        The parameter range ``[t_{order-1}, t_{n_ctrl}]`` together with
        every Greville abscissa.  With clamped knots that is the parameter
        range (the first and last abscissae are its ends); with uniform
        (unclamped) knots the first and last abscissae lie outside it, and
        the range grows to hold their handles.  The view adds a margin so
        that a handle at an end is drawn whole.

        Examples
        --------
        >>> from nblib.curve import ControlPolygon
        >>> poly = ControlPolygon([0, 1, 2, 3, 4], [0] * 5, [0.5] * 5, [0.5] * 5, [0.5] * 5)
        >>> curve_state(poly, 3, "clamped", n=5).shown_range
        (0.0, 1.0)
        >>> lo, hi = curve_state(poly, 3, "uniform", n=5).shown_range   # -1/6 and 7/6
        >>> round(lo, 12), round(hi, 12)
        (-0.166666666667, 1.166666666667)
        """
        lo, hi = float(self.t[0]), float(self.t[-1])
        return min(lo, float(self.greville.min())), max(hi, float(self.greville.max()))

    @property
    def text(self) -> str:
        knots = ", ".join(f"{v:g}" for v in self.knots)
        return (
            f"{self.N.shape[1]} control points, order {self.order} (degree {self.degree}), "
            f"{self.knot_kind} knots [{knots}]"
        )


def curve_state(
    polygon: ControlPolygon | NBSplineCurve,
    order: int = 3,
    knots: KnotKind = "clamped",
    n: int = 201,
) -> CurveState:
    """Evaluate a neutrosophic B-spline curve for the curve editor (``C_f(t) = sum_i N_i,order(t) P^f_i``).

    Parameters
    ----------
    polygon : ControlPolygon or NBSplineCurve
        The control points (an ``NBSplineCurve`` gives its polygon; its
        knots are replaced by ``knots``).
    order : int
        ``1 <= order <= len(polygon)``.
    knots : {"clamped", "uniform"}
        Knot kind (:data:`nblib.knots.KNOT_KINDS`).
    n : int
        Parameters drawn, ``2 <= n <= 100000``.

    Returns
    -------
    CurveState

    Examples
    --------
    >>> from nblib.curve import ControlPolygon
    >>> poly = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
    >>> s = curve_state(poly, order=3, n=3)        # a quadratic Bezier: N(1/2) = (1/4, 1/2, 1/4)
    >>> s.values["x"].tolist(), s.values["truth"].round(12).tolist()
    ([0.0, 1.25, 3.0], [0.2, 0.55, 0.4])
    >>> curve_state(poly, order=4)
    Traceback (most recent call last):
    ...
    ValueError: order = 4 is larger than the number of control points n_ctrl = 3; expected 1 <= order <= n_ctrl
    """
    from .basis import basis_matrix
    from .curve import ControlPolygon, NBSplineCurve
    from .knots import parameter_range, validate_order

    if isinstance(polygon, NBSplineCurve):
        polygon = polygon.polygon
    if not isinstance(polygon, ControlPolygon):
        raise TypeError(
            f"polygon must be a ControlPolygon or NBSplineCurve, got {type(polygon).__name__}"
        )
    n_ctrl = len(polygon)
    order, _ = validate_order(order, n_ctrl)
    knots = _checks.choice(knots, "knots", KNOT_KINDS)
    n = _checks.integer(n, "n", minimum=2, maximum=_MAX_DRAWN)
    vector = knots_of_kind(knots, n_ctrl, order)
    t = np.linspace(*parameter_range(vector, order), n)
    N = basis_matrix(t, vector, order)
    values = {f: N @ np.asarray(polygon.field(f), dtype=float) for f in FIELDS}
    return CurveState(
        polygon=polygon,
        order=order,
        knot_kind=knots,
        knots=tuple(float(v) for v in vector),
        t=t,
        N=N,
        values=values,
        greville=greville(vector, order),
    )
