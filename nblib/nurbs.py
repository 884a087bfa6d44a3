r"""Neutrosophic NURBS: rational surfaces, exact conics, the rational basis.

With positive weights :math:`w_{ij}` the neutrosophic B-spline surface of
:mod:`nblib.surface` becomes rational (NURBS):

.. math::

    S_f(u, w) = \sum_{i=0}^{n}\sum_{j=0}^{m} R_{ij}(u, w)\, P^f_{ij},
    \qquad
    R_{ij}(u, w) = \frac{w_{ij} N_{i,k}(u) M_{j,l}(w)}
                        {\sum_{r=0}^{n}\sum_{s=0}^{m} w_{rs} N_{r,k}(u) M_{s,l}(w)} .

The same ``R_{ij}`` multiply the coordinates and every membership, so each
membership surface is still a convex combination of its control values
(``R_{ij} >= 0`` and they sum to one): it stays inside the net's
``[min, max]``.  Equal weights cancel and give back the B-spline surface.

This module adds what the notebooks need on top of
``NBSplineSurface(..., weights=...)``:

* :func:`quarter_circle_net` / :func:`quarter_circle` -- the rational quadratic
  with weights ``1, sqrt(2)/2, 1``, an exact quarter circle;
* :func:`cylinder_patch` -- a quarter of a cylinder carrying memberships, with
  the height ``z`` as an extra rational field (the control net itself is
  planar, ``x, y``);
* :func:`rational_field` -- any extra control array through the same rational
  combination;
* :func:`rational_basis` -- the exact ``R_{ij}(u, w)`` in sympy (sympy is
  imported inside the function only, so ``import nblib`` stays light).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks
from ._frozen import Frozen, frozen
from .knots import clamped_knots, greville
from .neutrosophic import MEMBERSHIP_NAMES, ControlNet
from .surface import NBSplineSurface, SurfaceGrid, tensor_product

if TYPE_CHECKING:
    import sympy

__all__ = [
    "QUARTER_CIRCLE_WEIGHTS",
    "quarter_circle_net",
    "quarter_circle",
    "cylinder_patch",
    "CylinderPatch",
    "rational_field",
    "rational_basis",
]

QUARTER_CIRCLE_WEIGHTS = (1.0, float(np.sqrt(2.0) / 2.0), 1.0)
"""Weights of the rational quadratic quarter circle: ``1, sqrt(2)/2, 1``."""

_ARC_DEFAULTS = {
    "truth": (0.9, 0.6, 0.3),
    "indeterminacy": (0.1, 0.5, 0.2),
    "falsity": (0.05, 0.3, 0.6),
}


def _arc_memberships(
    values: Mapping[str, ArrayLike | None], n_w: int
) -> dict[str, Any]:  # truth, indeterminacy, falsity: arrays (3, n_w)
    """Memberships for a 3 x n_w arc net: ``None`` -> defaults; a 3-vector -> repeated along w."""
    out = {}
    for name in MEMBERSHIP_NAMES:
        given = values.get(name)
        v = _checks.reals(
            _ARC_DEFAULTS[name] if given is None else given,
            name,
            ndim=None,
            finite=False,
        )
        if v.ndim == 1:
            v = np.repeat(v[:, None], n_w, axis=1)
        out[name] = v
        if out[name].shape != (3, n_w):
            raise ValueError(
                f"{name} has shape {out[name].shape}, expected (3,) or (3, {n_w})"
            )
    return out


def quarter_circle_net(
    radius: float = 1.0,
    truth: ArrayLike | None = None,
    indeterminacy: ArrayLike | None = None,
    falsity: ArrayLike | None = None,
) -> tuple[ControlNet, NDArray[np.float64]]:
    """Control net and weights of an exact quarter circle of ``radius`` (3 x 1).

    The control points are ``(r, 0)``, ``(r, r)``, ``(0, r)`` -- the corner of
    the square the arc is inscribed in -- with weights ``1, sqrt(2)/2, 1``.
    Used with ``order_u = 3`` (a quadratic) and ``order_w = 1`` the surface is
    the arc from angle 0 to 90 degrees.

    Parameters
    ----------
    radius : float
        Positive radius.
    truth, indeterminacy, falsity : sequence of 3 floats, optional
        Memberships of the three control points (defaults: a falling truth,
        an indeterminacy peaked in the middle, a rising falsity).

    Returns
    -------
    net : ControlNet
        Shape ``(3, 1)``.
    weights : ndarray
        Shape ``(3, 1)``.

    Examples
    --------
    >>> net, weights = quarter_circle_net(2.0)
    >>> net.x.ravel().tolist(), net.y.ravel().tolist()
    ([2.0, 2.0, 0.0], [0.0, 2.0, 2.0])
    >>> weights.ravel().round(6).tolist()
    [1.0, 0.707107, 1.0]
    """
    r = _checks.positive(radius, "radius")
    m = _arc_memberships(
        {"truth": truth, "indeterminacy": indeterminacy, "falsity": falsity}, 1
    )
    net = ControlNet(x=[[r], [r], [0.0]], y=[[0.0], [r], [r]], **m)
    return net, np.array(QUARTER_CIRCLE_WEIGHTS).reshape(3, 1)


def quarter_circle(
    radius: float = 1.0, **memberships: ArrayLike | None
) -> NBSplineSurface:
    """The quarter circle as a rational :class:`~nblib.NBSplineSurface` (orders 3 and 1).

    Examples
    --------
    >>> s = quarter_circle(1.0)
    >>> g = s.evaluate([0.0, 0.5, 1.0], [0.0])
    >>> bool(np.allclose(np.hypot(g.x, g.y), 1.0, rtol=0, atol=1e-15))
    True
    >>> round(float(g.x[1, 0]), 12), round(float(g.y[1, 0]), 12)   # 45 degrees
    (0.707106781187, 0.707106781187)
    """
    net, weights = quarter_circle_net(radius, **memberships)
    return NBSplineSurface(net, order_u=3, order_w=1, weights=weights)


def rational_field(
    surface: NBSplineSurface, values: ArrayLike, u: ArrayLike, w: ArrayLike
) -> NDArray[np.float64]:
    """An extra control array through the surface's rational combination, on the grid ``u x w``.

    ``sum R_ij(u, w) values[i, j]`` with the surface's basis and weights --
    what :meth:`NBSplineSurface.evaluate` does for ``x, y`` and the
    memberships, for any other quantity (a height ``z``, a cost, ...).

    Examples
    --------
    >>> s = quarter_circle(1.0)
    >>> rational_field(s, [[1.0], [1.0], [1.0]], [0.0, 0.3, 1.0], [0.0]).ravel().tolist()
    [1.0, 1.0, 1.0]
    """
    if not isinstance(surface, NBSplineSurface):
        raise TypeError(
            f"surface must be an NBSplineSurface, got {type(surface).__name__}"
        )
    P = _checks.reals(values, "values", ndim=2)
    if P.shape != surface.net.shape:
        raise ValueError(
            f"values has shape {P.shape}, expected {surface.net.shape} (one per control point)"
        )
    N, M = surface.basis(u, w)
    if surface.weights is None:
        return tensor_product(N, P, M)
    return tensor_product(N, surface.weights * P, M) / tensor_product(
        N, surface.weights, M
    )


@frozen(eq=False)
class CylinderPatch(Frozen):
    """A quarter cylinder ``x^2 + y^2 = radius^2``, ``0 <= z <= height``, with memberships.

    Attributes
    ----------
    surface : NBSplineSurface
        Rational, orders 3 (around the arc, u) and ``order_w`` (along the
        axis, w); its planar net holds ``x, y`` and the memberships.
    z : ndarray
        Control heights, shape ``surface.net.shape``.
    radius, height : float
    """

    surface: NBSplineSurface
    z: NDArray[np.float64]
    radius: float
    height: float

    def evaluate(
        self, u: ArrayLike, w: ArrayLike
    ) -> tuple[SurfaceGrid, NDArray[np.float64]]:
        """``(grid, z)``: the :class:`~nblib.SurfaceGrid` and the heights on ``u x w``."""
        return self.surface.evaluate(u, w), rational_field(self.surface, self.z, u, w)


def cylinder_patch(
    radius: float = 1.0,
    height: float = 1.0,
    n_w: int = 3,
    truth: ArrayLike | None = None,
    indeterminacy: ArrayLike | None = None,
    falsity: ArrayLike | None = None,
) -> CylinderPatch:
    """A quarter of a cylinder as a neutrosophic NURBS patch (3 x ``n_w`` net).

    Around the arc (u) the net is the quarter circle of
    :func:`quarter_circle_net`; along the axis (w) there are ``n_w`` rows of
    control points with weights ``1`` (so every column has weights
    ``1, sqrt(2)/2, 1``), ``order_w = min(3, n_w)`` and clamped knots.  The
    control heights are ``height`` times the Greville abscissae of the w
    knots, so the height is exactly linear: ``z(u, w) = height * w``.

    Parameters
    ----------
    radius, height : float
        Positive sizes.
    n_w : int
        Control points along the axis, ``>= 2``.
    truth, indeterminacy, falsity : array_like, optional
        Shape ``(3,)`` (repeated along the axis) or ``(3, n_w)``.  Defaults:
        truth falls around the arc, indeterminacy grows with the height,
        falsity rises around the arc.

    Returns
    -------
    CylinderPatch

    Examples
    --------
    >>> patch = cylinder_patch(radius=2.0, height=5.0)
    >>> grid, z = patch.evaluate([0.0, 0.5, 1.0], [0.0, 1.0])
    >>> bool(np.allclose(np.hypot(grid.x, grid.y), 2.0, rtol=0, atol=1e-14))
    True
    >>> z.tolist()
    [[0.0, 5.0], [0.0, 5.0], [0.0, 5.0]]
    """
    r = _checks.positive(radius, "radius")
    h = _checks.positive(height, "height")
    n_w = _checks.integer(n_w, "n_w", minimum=2)
    order_w = min(3, n_w)
    heights = h * greville(clamped_knots(n_w, order_w), order_w)
    if indeterminacy is None:
        indeterminacy = np.outer([0.1, 0.2, 0.1], np.ones(n_w)) + np.outer(
            [1, 1, 1], np.linspace(0, 0.6, n_w)
        )
    m = _arc_memberships(
        {"truth": truth, "indeterminacy": indeterminacy, "falsity": falsity}, n_w
    )
    x = np.outer([r, r, 0.0], np.ones(n_w))
    y = np.outer([0.0, r, r], np.ones(n_w))
    net = ControlNet(x=x, y=y, **m)
    weights = np.outer(QUARTER_CIRCLE_WEIGHTS, np.ones(n_w))
    surface = NBSplineSurface(net, order_u=3, order_w=order_w, weights=weights)
    z = np.outer(np.ones(3), heights)
    return CylinderPatch(surface=surface, z=z, radius=r, height=h)


def _exact_weight(value: object, where: str) -> sympy.Expr:
    import sympy

    from .symbolic import to_rational

    if isinstance(value, sympy.Basic):
        v = sympy.sympify(value)
        if not (v.is_real and v.is_positive):
            raise ValueError(f"{where} = {v}; expected a positive real weight")
        return v
    v = to_rational(value, where)
    if not v > 0:
        raise ValueError(f"{where} = {v}; expected a weight > 0")
    return v


def rational_basis(
    knots_u: Sequence[Any],
    order_u: int,
    knots_w: Sequence[Any],
    order_w: int,
    weights: ArrayLike,
    u: sympy.Symbol,
    w: sympy.Symbol,
) -> dict[tuple[tuple[Any, Any], tuple[Any, Any]], sympy.Matrix]:
    r"""The rational basis ``R_ij(u, w)`` exactly, patch by patch (sympy).

    .. math:: R_{ij} = \frac{w_{ij} N_{i,k}(u) M_{j,l}(w)}{\sum_{r,s} w_{rs} N_{r,k}(u) M_{s,l}(w)}

    Meant for the small cases the notebooks show (a few control points):
    the expressions grow quickly.

    Parameters
    ----------
    knots_u, knots_w : sequence of numbers
        Knot vectors (converted to exact rationals, see
        :func:`nblib.symbolic.to_rational`).
    order_u, order_w : int
        Orders (``degree = order - 1``).
    weights : array_like of shape (n+1, m+1)
        Positive weights: ints, floats (read by their repr), Fractions or
        sympy expressions such as ``sympy.sqrt(2)/2`` (kept exact).
    u, w : sympy.Symbol

    Returns
    -------
    dict
        ``{(interval_u, interval_w): sympy.Matrix of shape (n+1, m+1)}`` with
        ``R[i, j]`` on that patch.

    Examples
    --------
    The quarter circle (orders 3 and 1, weights 1, sqrt(2)/2, 1):

    >>> import sympy
    >>> u, w = sympy.symbols("u w")
    >>> weights = [[1], [sympy.sqrt(2) / 2], [1]]
    >>> [R] = rational_basis([0, 0, 0, 1, 1, 1], 3, [0, 1], 1, weights, u, w).values()
    >>> sympy.simplify(sum(R))
    1
    >>> x = R[0, 0] * 1 + R[1, 0] * 1          # control x = 1, 1, 0
    >>> y = R[1, 0] * 1 + R[2, 0] * 1          # control y = 0, 1, 1
    >>> sympy.simplify(x**2 + y**2 - 1)
    0
    """
    import sympy

    from .symbolic import basis_pieces

    rows = np.asarray(weights, dtype=object)
    if rows.ndim != 2:
        raise ValueError(
            f"weights must be two-dimensional (n+1, m+1), got shape {rows.shape}"
        )
    n_u, n_w = len(knots_u) - order_u, len(knots_w) - order_w
    if rows.shape != (n_u, n_w):
        raise ValueError(
            f"weights has shape {rows.shape}, expected {(n_u, n_w)} (from the knots and orders)"
        )
    W = sympy.Matrix(
        n_u, n_w, lambda i, j: _exact_weight(rows[i, j], f"weights[{i}, {j}]")
    )
    out = {}
    for pu in basis_pieces(knots_u, order_u, u):
        Nu = [p.as_expr() for p in pu.polynomials]
        for pw in basis_pieces(knots_w, order_w, w):
            Mw = [p.as_expr() for p in pw.polynomials]
            terms = sympy.Matrix(
                n_u, n_w, lambda i, j, Nu=Nu, Mw=Mw: W[i, j] * Nu[i] * Mw[j]
            )
            den = sympy.expand(sum(terms))
            out[(pu.interval, pw.interval)] = terms.applyfunc(
                lambda t, den=den: sympy.cancel(t / den)
            )
    return out
