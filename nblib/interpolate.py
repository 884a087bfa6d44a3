r"""Interpolation: a neutrosophic B-spline surface *through* a grid of data points.

The paper's surface is an *approximation* in Rogers' sense: the control net is
given and the surface only follows it.  Its references [23], [24] go the other
way: given data points ``D_ab`` on an ``n_u x n_w`` grid, find the net whose
surface passes through them.  With parameters ``u_a``, ``w_b`` for the data
and basis matrices ``N[a, i] = N_{i,k}(u_a)``, ``M[b, j] = M_{j,l}(w_b)``
(square, ``n_u x n_u`` and ``n_w x n_w``), every field ``f`` solves

.. math:: N\,P_f\,M^{\mathsf T} = D_f
          \quad\Longrightarrow\quad
          P_f = N^{-1} D_f\, M^{-\mathsf T},

the same tensor product as equation (16), solved instead of evaluated
(Piegl & Tiller, *The NURBS Book*, section 9.2.5).

Choices made here
-----------------
* **Parameters** (``parameterization``): ``"chord"`` (default) spaces the
  ``u_a`` by the distances between consecutive data positions ``(x, y)``
  along each row of the grid, normalised to [0, 1] and averaged over the rows
  (P&T eqs. 9.5 and 9.3; ``w_b`` likewise along the columns).  Distances use
  the positions only: the memberships are the values the surface carries, not
  part of its geometry.  ``"centripetal"`` uses square roots of the
  distances; ``"uniform"`` equal spacing.
* **Knots**: clamped, interior knots by averaging (P&T eq. 9.8),
  ``t_{j+p} = (u_j + ... + u_{j+p-1}) / p`` with degree ``p = order - 1``.
  This satisfies the Schoenberg–Whitney condition, so ``N`` and ``M`` are
  invertible.

Validity: interpolation can leave [0, 1]
----------------------------------------
Every datum is a valid neutrosophic point, yet the *control* memberships that
make the surface pass through them may lie outside [0, 1] (a
:class:`~nblib.ControlNet` cannot hold them), and the surface itself may
overshoot between the data points.  Approximation never does this: a
B-spline surface lies in the convex hull of its control values.  Nothing is
clipped or hidden:

* the result is an :class:`InterpolatedSurface`; its control values are
  kept as plain read-only arrays (:class:`ControlGrid`, attribute
  ``control``), and it evaluates like a surface;
* ``valid`` is ``True`` exactly when every control membership is in [0, 1]
  (up to ``tol``); then ``net`` is a genuine ``ControlNet``, ``surface`` the
  genuine :class:`~nblib.NBSplineSurface` (every method of a surface), and,
  by the convex hull property, the surface stays in [0, 1] everywhere;
* otherwise ``net`` is the ``ControlGrid`` itself, ``violations`` lists each
  control entry outside [0, 1] and, for each membership, the worst place
  where the *surface* leaves [0, 1] on a sampling grid, and a
  :class:`NeutrosophicValidityWarning` is issued.

Examples
--------
>>> import numpy as np
>>> from nblib import ControlNet
>>> xs, ys = np.meshgrid([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0], indexing="ij")
>>> data = ControlNet(xs, ys, truth=0.2 + 0.1 * xs, indeterminacy=0.1 + 0.05 * ys,
...                   falsity=np.full((4, 3), 0.5))
>>> s = interpolate_surface(data, order_u=3, order_w=3)
>>> s.valid, s.params_u.tolist(), s.knots_u.tolist()
(True, [0.0, 0.3333333333333333, 0.6666666666666666, 1.0], [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0])
>>> g = s.evaluate(s.params_u, s.params_w)
>>> bool(np.allclose(g.truth, data.truth))
True
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator
from dataclasses import field as _field
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks
from ._frozen import Frozen, frozen
from ._kernels import basis_matrix_fast, check_in_range
from .basis import as_params, basis_matrix, support
from .knots import validate_knots
from .neutrosophic import FIELDS, MEMBERSHIP_NAMES, ControlNet
from .surface import (
    MatrixForm,
    NBSplineSurface,
    SurfaceGrid,
    SurfacePoints,
    tensor_product,
)

__all__ = [
    "interpolate_surface",
    "InterpolatedSurface",
    "ControlGrid",
    "Violation",
    "NeutrosophicValidityWarning",
    "interpolation_params",
    "averaged_knots",
    "PARAMETERIZATIONS",
]

Parameterization = Literal["chord", "centripetal", "uniform"]
PARAMETERIZATIONS = ("chord", "centripetal", "uniform")


class NeutrosophicValidityWarning(UserWarning):
    """A surface or control net has membership values outside [0, 1]."""


@frozen
class Violation(Frozen):
    """One place where a membership leaves [0, 1].

    ``where`` is ``"control"`` (then ``index`` is the control index
    ``(i, j)``) or ``"surface"`` (then ``index`` is the parameter pair
    ``(u, w)`` of the worst sampled value); ``value`` is the membership there
    and ``bound`` the limit it crosses (0 or 1).
    """

    where: Literal["control", "surface"]
    field: str
    index: tuple[int, int] | tuple[float, float]
    value: float
    bound: float

    def __str__(self) -> str:
        side = ">" if self.value > self.bound else "<"
        if self.where == "control":
            i, j = self.index
            return f"control {self.field}[{i}, {j}] = {self.value:.6g} {side} {self.bound:g}"
        u, w = self.index
        return f"surface {self.field}(u={u:.4g}, w={w:.4g}) = {self.value:.6g} {side} {self.bound:g}"


@frozen(eq=False, repr=False)
class ControlGrid(Frozen):
    """Control values of an interpolating surface, *unchecked*: memberships may leave [0, 1].

    Read-only arrays ``x``, ``y``, ``truth``, ``indeterminacy``, ``falsity``
    of one shape (finite reals, nothing more is checked), read like a
    :class:`~nblib.ControlNet` (``shape``, ``field(name)``, attributes).  It
    is deliberately *not* a ``ControlNet``: :meth:`to_control_net` gives one,
    and raises if any membership is outside [0, 1].

    Examples
    --------
    >>> g = ControlGrid([[0.0]], [[1.0]], truth=[[1.5]], indeterminacy=[[0.0]], falsity=[[-0.2]])
    >>> g.shape, float(g.truth[0, 0])
    ((1, 1), 1.5)
    >>> g.to_control_net()
    Traceback (most recent call last):
    ...
    ValueError: truth[0, 0] = 1.5 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1
    """

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    truth: NDArray[np.float64]
    indeterminacy: NDArray[np.float64]
    falsity: NDArray[np.float64]

    if (
        TYPE_CHECKING
    ):  # what the constructor accepts (the fields hold the checked arrays)

        def __init__(
            self,
            x: ArrayLike,
            y: ArrayLike,
            truth: ArrayLike,
            indeterminacy: ArrayLike,
            falsity: ArrayLike,
        ) -> None: ...

    def __post_init__(self) -> None:
        shape = None
        for name in FIELDS:
            arr = _checks.reals(getattr(self, name), name, ndim=2, shape=shape)
            shape = arr.shape
            object.__setattr__(self, name, arr)
        super().__post_init__()

    @property
    def shape(self) -> tuple[int, int]:
        """``(n+1, m+1)``."""
        return self.x.shape

    def field(self, name: str) -> NDArray[np.float64]:
        """The read-only array of one field."""
        return getattr(self, _checks.choice(name, "field", FIELDS))

    def as_dict(self) -> dict[str, NDArray[np.float64]]:
        """``{field: array}`` for all five fields."""
        return {f: getattr(self, f) for f in FIELDS}

    def to_control_net(self) -> ControlNet:
        """This grid as a :class:`~nblib.ControlNet` (raises ``ValueError`` naming an entry outside [0, 1])."""
        return ControlNet(**self.as_dict())

    def __repr__(self) -> str:
        return f"ControlGrid(shape={self.shape})"


@frozen(eq=False, repr=False)
class InterpolatedSurface(Frozen):
    """A neutrosophic B-spline surface through a grid of data points, with honest validity flags.

    Made by :func:`interpolate_surface`.  It is *not* an
    :class:`~nblib.NBSplineSurface`: its control values may leave [0, 1],
    which a ``ControlNet`` cannot hold, so it offers only what holds for any
    control values -- evaluation (``evaluate``, ``evaluate_at``,
    ``matrix_form``, ``basis``), ``influence``, ``params``, the knots, orders
    and ranges.  When :attr:`valid`, :attr:`surface` is the genuine
    ``NBSplineSurface`` (knot insertion, degree elevation, isocurves,
    decisions...); otherwise it is ``None``.

    Attributes
    ----------
    data : ControlNet
        The data points it interpolates.
    params_u, params_w : numpy.ndarray
        Parameters of the data rows and columns: ``evaluate(params_u, params_w)``
        reproduces the data.
    parameterization : str
        ``"chord"``, ``"centripetal"`` or ``"uniform"``.
    control : ControlGrid
        The control values, unchecked (may leave [0, 1]).
    net : ControlNet or ControlGrid
        A ``ControlNet`` when :attr:`valid`, else the ``ControlGrid``.
    surface : NBSplineSurface or None
        The surface on :attr:`net` when valid, else ``None``.
    valid : bool
        All control memberships in [0, 1] (within ``tol``), hence the surface too.
    violations : tuple of Violation
        Every control entry outside [0, 1], then for each membership the worst
        sampled surface value below 0 and above 1 (if any).  Empty when valid.
    surface_valid : bool
        No sampled surface value outside [0, 1].  Exact when ``valid``
        (convex hull); otherwise it is a sampled check on ``check_params``.
    check_params : (numpy.ndarray, numpy.ndarray)
        The ``(u, w)`` sampling grid used for the surface check.
    """

    control: ControlGrid
    order_u: int
    order_w: int
    knots_u: NDArray[np.float64]
    knots_w: NDArray[np.float64]
    data: ControlNet
    params_u: NDArray[np.float64]
    params_w: NDArray[np.float64]
    parameterization: Parameterization
    tol: float = 1e-12
    samples_per_span: int = 8
    net: ControlNet | ControlGrid = _field(init=False)
    surface: NBSplineSurface | None = _field(init=False)
    valid: bool = _field(init=False)
    check_params: tuple[NDArray[np.float64], NDArray[np.float64]] = _field(init=False)
    violations: tuple[Violation, ...] = _field(init=False)
    surface_valid: bool = _field(init=False)

    weights = None  # never rational

    def __post_init__(self) -> None:
        if not isinstance(self.control, ControlGrid):
            raise TypeError(
                f"control must be a ControlGrid, got {type(self.control).__name__}"
            )
        n_u, n_w = self.control.shape
        order_u, _ = _checks.order(self.order_u, n_u, "order_u", along="u")
        order_w, _ = _checks.order(self.order_w, n_w, "order_w", along="w")
        knots_u = validate_knots(self.knots_u, n_u, order_u, "knots_u")
        knots_w = validate_knots(self.knots_w, n_w, order_w, "knots_w")
        tol = _checks.real(self.tol, "tol", minimum=0)
        for name, value in (
            ("order_u", order_u),
            ("order_w", order_w),
            ("knots_u", knots_u),
            ("knots_w", knots_w),
            ("tol", tol),
        ):
            object.__setattr__(self, name, value)
        net = _as_net_if_valid(self.control, tol)
        surface = (
            None
            if net is None
            else NBSplineSurface(net, order_u, order_w, knots_u, knots_w)
        )
        object.__setattr__(self, "net", self.control if net is None else net)
        object.__setattr__(self, "surface", surface)
        object.__setattr__(self, "valid", net is not None)
        object.__setattr__(
            self,
            "check_params",
            (
                _check_grid(knots_u, order_u, self.params_u, self.samples_per_span),
                _check_grid(knots_w, order_w, self.params_w, self.samples_per_span),
            ),
        )
        object.__setattr__(self, "violations", tuple(self._find_violations()))
        object.__setattr__(
            self,
            "surface_valid",
            not any(v.where == "surface" for v in self.violations),
        )
        super().__post_init__()

    # -- what holds for any control values ----------------------------------------
    # the surface's own definitions: they read only order_u, order_w, knots_u, knots_w
    degree_u = NBSplineSurface.degree_u
    degree_w = NBSplineSurface.degree_w
    range_u = NBSplineSurface.range_u
    range_w = NBSplineSurface.range_w
    params = NBSplineSurface.params

    def basis(
        self, u: ArrayLike, w: ArrayLike, du: int = 0, dw: int = 0
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The basis matrices ``(N, M)`` at ``u`` and ``w`` (derivative orders ``du``, ``dw``)."""
        du = _checks.integer(du, "du", minimum=0, maximum=self.order_u - 1)
        dw = _checks.integer(dw, "dw", minimum=0, maximum=self.order_w - 1)
        pu, pw = as_params(u, "u"), as_params(w, "w")
        check_in_range(pu, self.knots_u, self.order_u, "u")
        check_in_range(pw, self.knots_w, self.order_w, "w")
        return (
            basis_matrix_fast(pu, self.knots_u, self.order_u, du),
            basis_matrix_fast(pw, self.knots_w, self.order_w, dw),
        )

    def matrix_form(
        self, u: ArrayLike, w: ArrayLike, field: str = "truth"
    ) -> MatrixForm:
        """``N``, ``P``, ``M`` of equation (16) for one field, on the grid ``u x w``."""
        field = _checks.choice(field, "field", FIELDS)
        N, M = self.basis(u, w)
        return MatrixForm(N=N, P=self.control.field(field), M=M, field=field)

    def evaluate(
        self, u: ArrayLike, w: ArrayLike, du: int = 0, dw: int = 0
    ) -> SurfaceGrid:
        """All five fields on the tensor grid ``u x w`` (a :class:`~nblib.SurfaceGrid`)."""
        N, M = self.basis(u, w, du, dw)
        out = {f: tensor_product(N, self.control.field(f), M) for f in FIELDS}
        return SurfaceGrid(u=as_params(u, "u"), w=as_params(w, "w"), **out)

    def evaluate_at(self, u: ArrayLike, w: ArrayLike) -> SurfacePoints:
        """All five fields at paired parameters ``(u[a], w[a])`` (a :class:`~nblib.SurfacePoints`)."""
        pu, pw = as_params(u, "u"), as_params(w, "w")
        if pu.shape != pw.shape:
            raise ValueError(
                f"u and w must have the same length, got {pu.size} and {pw.size}"
            )
        N, M = self.basis(pu, pw)
        out = {f: np.einsum("ai,ij,aj->a", N, self.control.field(f), M) for f in FIELDS}
        return SurfacePoints(u=pu, w=pw, **out)

    def influence(
        self, i: int, j: int
    ) -> tuple[tuple[float, float], tuple[float, float]]:
        """Parameter rectangle ``((u0, u1), (w0, w1))`` where control value ``[i, j]`` acts."""
        i = _checks.index(i, "i", self.control.shape[0])
        j = _checks.index(j, "j", self.control.shape[1])
        return support(self.knots_u, self.order_u, i), support(
            self.knots_w, self.order_w, j
        )

    def with_net(self, net: ControlNet) -> NBSplineSurface:
        """A plain ``NBSplineSurface`` with the same orders and knots on another net."""
        return NBSplineSurface(
            net, self.order_u, self.order_w, self.knots_u, self.knots_w
        )

    def _find_violations(self) -> Iterator[Violation]:
        tol = self.tol
        for name in MEMBERSHIP_NAMES:
            arr = self.control.field(name)
            for i, j in np.argwhere((arr < -tol) | (arr > 1 + tol)):
                value = float(arr[i, j])
                yield Violation(
                    "control", name, (int(i), int(j)), value, 0.0 if value < 0 else 1.0
                )
        if self.valid:
            return  # convex hull: the surface cannot leave [0, 1]
        u, w = self.check_params
        grid = self.evaluate(u, w)
        for name in MEMBERSHIP_NAMES:
            vals = grid[name]
            a, b = np.unravel_index(np.argmin(vals), vals.shape)
            if vals[a, b] < -tol:
                yield Violation(
                    "surface", name, (float(u[a]), float(w[b])), float(vals[a, b]), 0.0
                )
            a, b = np.unravel_index(np.argmax(vals), vals.shape)
            if vals[a, b] > 1 + tol:
                yield Violation(
                    "surface", name, (float(u[a]), float(w[b])), float(vals[a, b]), 1.0
                )

    def __repr__(self) -> str:
        state = (
            "valid" if self.valid else f"NOT valid: {len(self.violations)} violation(s)"
        )
        return (
            f"InterpolatedSurface(data {self.data.shape}, order_u={self.order_u}, order_w={self.order_w}, "
            f"parameterization={self.parameterization!r}, {state})"
        )


def _as_net_if_valid(control: ControlGrid, tol: float) -> ControlNet | None:
    fields = control.as_dict()
    for name in MEMBERSHIP_NAMES:
        arr = fields[name]
        if np.any((arr < -tol) | (arr > 1 + tol)):
            return None
        fields[name] = np.clip(
            arr, 0.0, 1.0
        )  # only rounding-level (<= tol) excursions are clipped
    return ControlNet(**fields)


def _check_grid(
    knots: NDArray[np.float64], order: int, params: ArrayLike, per_span: int
) -> NDArray[np.float64]:
    lo, hi = float(knots[order - 1]), float(knots[len(knots) - order])
    inner = np.unique(knots[(knots >= lo) & (knots <= hi)])
    pieces = [np.linspace(a, b, per_span + 1) for a, b in zip(inner[:-1], inner[1:])]
    return np.unique(np.concatenate(pieces + [np.asarray(params, dtype=np.float64)]))


def _chord_params(
    x: NDArray[np.float64], y: NDArray[np.float64], power: float, direction: str
) -> NDArray[np.float64]:
    """Chord-length (power 1) or centripetal (power 1/2) parameters along axis 0, averaged over axis 1."""
    scale = max(float(np.abs(x).max()), float(np.abs(y).max()))
    if (
        scale > 1e300
    ):  # chord lengths are scale-free; differences of huge coordinates would overflow
        x, y = x / scale, y / scale
    steps = (
        np.hypot(np.diff(x, axis=0), np.diff(y, axis=0)) ** power
    ).T  # (n_lines, n_points - 1)
    totals = steps.sum(axis=1)
    keep = totals > 0
    if not keep.any():
        raise ValueError(
            f"every data point coincides with its neighbour along {direction}: chord-length "
            f"parameters are undefined; use parameterization='uniform'"
        )
    cum = np.concatenate(
        [np.zeros((int(keep.sum()), 1)), np.cumsum(steps[keep], axis=1)], axis=1
    )
    params = (cum / totals[keep, None]).mean(axis=0)
    params[0], params[-1] = 0.0, 1.0
    repeats = np.flatnonzero(np.diff(params) <= 0)
    if repeats.size:
        a = int(repeats[0])
        raise ValueError(
            f"data points {a} and {a + 1} along {direction} coincide in every "
            f"{'column' if direction == 'u' else 'row'}: the parameter {params[a]!r} repeats and no "
            f"interpolating surface exists; remove the duplicate or use parameterization='uniform'"
        )
    return params


def interpolation_params(
    data: ControlNet, parameterization: Parameterization = "chord"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Parameters ``(params_u, params_w)`` of a grid of data points, each from 0 to 1.

    Parameters
    ----------
    data : ControlNet
        The data grid; ``data.x``, ``data.y`` are the positions.
    parameterization : {"chord", "centripetal", "uniform"}
        See the module notes.

    Examples
    --------
    >>> import numpy as np
    >>> from nblib import ControlNet
    >>> xs, ys = np.meshgrid([0.0, 1.0, 3.0], [0.0, 2.0], indexing="ij")
    >>> z = np.zeros((3, 2))
    >>> pu, pw = interpolation_params(ControlNet(xs, ys, z, z, z))
    >>> pu.tolist(), pw.tolist()
    ([0.0, 0.3333333333333333, 1.0], [0.0, 1.0])
    >>> interpolation_params(ControlNet(xs, ys, z, z, z), "uniform")[0].tolist()
    [0.0, 0.5, 1.0]
    """
    if not isinstance(data, ControlNet):
        raise TypeError(
            f"data must be a ControlNet (a grid of neutrosophic data points), got {type(data).__name__}"
        )
    if (
        not isinstance(parameterization, str)
        or parameterization not in PARAMETERIZATIONS
    ):
        raise ValueError(
            f"parameterization = {parameterization!r}; expected one of {PARAMETERIZATIONS}"
        )
    n_u, n_w = data.shape
    if parameterization == "uniform":
        return np.linspace(0.0, 1.0, n_u), np.linspace(0.0, 1.0, n_w)
    power = 1.0 if parameterization == "chord" else 0.5
    x, y = np.asarray(data.x), np.asarray(data.y)
    pu = _chord_params(x, y, power, "u") if n_u > 1 else np.zeros(1)
    pw = _chord_params(x.T, y.T, power, "w") if n_w > 1 else np.zeros(1)
    return pu, pw


def averaged_knots(params: ArrayLike, order: int) -> NDArray[np.float64]:
    """Clamped knots with interior knots averaged from the parameters (P&T eq. 9.8).

    ``t_{j+p} = (u_j + ... + u_{j+p-1}) / p`` for ``j = 1 .. n - p``, degree
    ``p = order - 1``, ``n + 1 = len(params)``; ``order`` copies of the first
    and last parameter at the ends.

    Examples
    --------
    >>> averaged_knots([0.0, 0.25, 0.5, 0.75, 1.0], 3).tolist()   # (0.25+0.5)/2, (0.5+0.75)/2
    [0.0, 0.0, 0.0, 0.375, 0.625, 1.0, 1.0, 1.0]
    >>> averaged_knots([0.0, 0.2, 0.6, 1.0], 4).tolist()          # Bezier: no interior knots
    [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    """
    u = _checks.reals(params, "params", ndim=1)
    order = _checks.integer(order, "order", minimum=1, maximum=max(u.size, 1))
    if np.any(np.diff(u) < 0):
        a = int(np.flatnonzero(np.diff(u) < 0)[0]) + 1
        raise ValueError(
            f"params must be non-decreasing, but params[{a}] = {float(u[a])!r} < params[{a - 1}]"
        )
    degree = order - 1
    inner = [u[j : j + degree].mean() for j in range(1, u.size - degree)]
    return np.concatenate([np.full(order, u[0]), inner, np.full(order, u[-1])])


def _warning_text(surface: InterpolatedSurface) -> str:
    parts = []
    for name in MEMBERSHIP_NAMES:
        bad = [
            v for v in surface.violations if v.where == "control" and v.field == name
        ]
        if bad:
            arr = surface.control.field(name)
            parts.append(
                f"{len(bad)} control {name} value(s) outside [0, 1] (range "
                f"[{arr.min():.4g}, {arr.max():.4g}], first at [{bad[0].index[0]}, {bad[0].index[1]}])"
            )
    text = (
        "the interpolating control net is not a valid neutrosophic net: "
        + "; ".join(parts)
    )
    on_surface = [str(v) for v in surface.violations if v.where == "surface"]
    if on_surface:
        text += ". The surface itself leaves [0, 1] between the data: " + "; ".join(
            on_surface
        )
    else:
        text += ". The surface stays in [0, 1] on the sampling grid"
    return (
        text
        + " (see .violations; a least-squares fit, nblib.fit_surface, stays in [0, 1])"
    )


def interpolate_surface(
    data: ControlNet,
    order_u: int,
    order_w: int,
    parameterization: Parameterization = "chord",
    *,
    tol: float = 1e-12,
    samples_per_span: int = 8,
    warn: bool = True,
) -> InterpolatedSurface:
    r"""The neutrosophic B-spline surface through every point of a data grid.

    Solves ``N P_f M^T = D_f`` for the control values of all five fields
    (``x``, ``y`` and the three memberships); see the module notes for the
    parameters and the averaged knots.

    Parameters
    ----------
    data : ControlNet, shape (n_u, n_w)
        The data points ``D_ab``, a grid like a control net (``a`` along u).
    order_u, order_w : int
        Orders (``degree = order - 1``), ``2 <= order_u <= n_u`` and
        ``2 <= order_w <= n_w``.
    parameterization : {"chord", "centripetal", "uniform"}, optional
        How the data parameters are spaced; default ``"chord"``.
    tol : float, optional
        Control values within ``tol`` of [0, 1] count as inside (rounding);
        default ``1e-12``.
    samples_per_span : int, optional
        Sampling density per knot span for the surface check; default 8.
    warn : bool, optional
        Issue a :class:`NeutrosophicValidityWarning` when the result is not
        valid (default ``True``; the attributes are set either way).

    Returns
    -------
    InterpolatedSurface
        Evaluates like a surface; ``params_u``, ``params_w``, ``valid``,
        ``violations``, ``control``, and ``surface`` (the
        :class:`~nblib.NBSplineSurface`, when valid).

    Raises
    ------
    TypeError
        ``data`` not a ``ControlNet``, non-integer orders.
    ValueError
        Orders out of range, unknown parameterisation, coincident data points.

    Warns
    -----
    NeutrosophicValidityWarning
        When a control membership (and possibly the surface) leaves [0, 1].

    Examples
    --------
    Three collinear truth values 0, 1, 0 along u force a control truth of 2
    (the quadratic Bezier through them peaks at exactly 1 between them):

    >>> import numpy as np, warnings
    >>> from nblib import ControlNet
    >>> xs, ys = np.meshgrid([0.0, 1.0, 2.0], [0.0, 1.0], indexing="ij")
    >>> t = np.array([[0.0, 0.0], [1.0, 1.0], [0.0, 0.0]])
    >>> data = ControlNet(xs, ys, t, np.zeros((3, 2)), np.zeros((3, 2)))
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     s = interpolate_surface(data, 3, 2)
    >>> s.valid, [str(v) for v in s.violations]
    (False, ['control truth[1, 0] = 2 > 1', 'control truth[1, 1] = 2 > 1'])
    >>> caught[0].category.__name__
    'NeutrosophicValidityWarning'
    >>> s.surface_valid    # the surface itself peaks at 1: valid data, invalid net
    True
    """
    if not isinstance(data, ControlNet):
        raise TypeError(
            f"data must be a ControlNet (a grid of neutrosophic data points), got {type(data).__name__}"
        )
    n_u, n_w = data.shape
    order_u, _ = _checks.order(
        order_u, n_u, "order_u", minimum=2, along="u", what="data points"
    )  # degree >= 1
    order_w, _ = _checks.order(
        order_w, n_w, "order_w", minimum=2, along="w", what="data points"
    )
    tol = _checks.real(tol, "tol", minimum=0)
    if not tol < 0.5:
        raise ValueError(f"tol = {tol!r}; expected a small number 0 <= tol < 0.5")
    samples_per_span = _checks.integer(
        samples_per_span, "samples_per_span", minimum=1, maximum=10_000
    )
    params_u, params_w = interpolation_params(data, parameterization)
    knots_u = averaged_knots(params_u, order_u)
    knots_w = averaged_knots(params_w, order_w)
    N = basis_matrix(params_u, knots_u, order_u)
    M = basis_matrix(params_w, knots_w, order_w)
    control = {}
    for name in FIELDS:
        D = np.asarray(data.field(name))
        with np.errstate(over="ignore", invalid="ignore"):
            control[name] = np.linalg.solve(
                M, np.linalg.solve(N, D).T
            ).T  # N^{-1} D M^{-T}
        if not np.isfinite(control[name]).all():
            raise ValueError(
                f"the control {name} values overflow the float range (data too close to 1.8e308 "
                "for this parameterization); rescale the data"
            )
    surface = InterpolatedSurface(
        ControlGrid(**control),
        order_u,
        order_w,
        knots_u,
        knots_w,
        data=data,
        params_u=params_u,
        params_w=params_w,
        parameterization=parameterization,
        tol=tol,
        samples_per_span=samples_per_span,
    )
    if warn and not surface.valid:
        warnings.warn(_warning_text(surface), NeutrosophicValidityWarning, stacklevel=2)
    return surface
