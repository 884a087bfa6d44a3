r"""Least-squares fitting of scattered neutrosophic data: many samples -> one NB-spline surface.

A survey gives ``N`` scattered samples ``(x_a, y_a)`` with a truth,
indeterminacy and falsity degree each, not a control net.  Over the data's
bounding box ``[x_min, x_max] x [y_min, y_max]`` we take clamped uniform knots
(the parameters *are* the coordinates, ``u = x``, ``w = y``) and look for the
control memberships ``P_f`` (``n_u x n_w``, flattened to ``c_f``) minimising,
for each membership ``f`` separately,

.. math::
    \frac1N \sum_{a=1}^{N} \Bigl(\sum_{i,j} P^f_{ij} N_i(x_a) M_j(y_a) - f_a\Bigr)^2
    + \lambda\, c_f^{\mathsf T} R\, c_f
    \quad\text{subject to}\quad 0 \le P^f_{ij} \le 1 .

Row ``a`` of the design matrix ``A`` is ``kron(N(x_a), M(y_a))``: only
``order_u * order_w`` of its ``n_u * n_w`` entries are non-zero
(:func:`nblib.basis.nonzero_basis`).  ``A`` is never stored: the points are
read in chunks and the small normal matrix ``G = A^T A / N`` and the three
right-hand sides ``A^T f / N`` are accumulated chunk by chunk, so the memory
beyond the inputs does not grow with ``N``.  One matrix ``H = G + lambda R``
is factorised (Cholesky) for all three memberships.

* **Validity by construction.** The bounds are imposed by solving the
  box-constrained problem exactly (an active-set method whose every result
  carries a KKT certificate, scipy's bounded-variable least squares otherwise):
  a bound is only active where the optimality (KKT) conditions ask for it,
  which is *not* the same as clipping the unconstrained solution.  Since a
  B-spline surface lies in the convex hull of its control values, a fitted
  surface never leaves [0, 1].
* **Exact recovery.** If the data are values of a surface with a net of this
  size (and memberships in [0, 1]), the unconstrained minimiser is that net
  and the bounds are inactive: it is recovered to rounding (tested to 1e-8).
* **Smoothing.** ``R`` is the thin-plate (``penalty="curvature"``,
  ``int S_uu^2 + 2 S_uw^2 + S_ww^2``) or membrane (``"gradient"``,
  ``int S_u^2 + S_w^2``) energy on the box mapped to the unit square, so
  ``lambda`` (``smoothing``) is dimensionless and independent of ``N`` and of
  the units of x and y.  ``smoothing="gcv"`` picks it by generalised
  cross-validation (Craven & Wahba 1979) of the unconstrained smoother:
  ``GCV(lambda) = N * RSS / (N - tr H_lambda)^2``, computed from the
  accumulated sums without another pass over the data.
* **Net positions.** The net's x, y are the Greville abscissae of the knots,
  so ``x(u, w) = u`` and ``y(u, w) = w`` exactly (linear precision): each
  membership surface is the graph of a function over the box.

Examples
--------
>>> import numpy as np
>>> rng = np.random.default_rng(1)
>>> x, y = rng.uniform(0, 10, 400), rng.uniform(0, 5, 400)
>>> truth = 0.2 + 0.05 * x                   # linear: any net of order >= 2 holds it
>>> s = fit_surface(x, y, truth, np.full(400, 0.3), 1 - truth, n_ctrl=(4, 4), order=(3, 3))
>>> bool(s.max_abs["truth"] < 1e-10)
True
>>> s.bbox == ((float(x.min()), float(x.max())), (float(y.min()), float(y.max())))
True
"""

from __future__ import annotations

import numbers
import sys
import time
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import KW_ONLY
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from . import _checks
from ._frozen import Frozen, frozen
from ._kernels import check_in_range, nonzero_basis_fast
from .knots import greville, knots_of_kind, validate_knots, validate_order
from .neutrosophic import MEMBERSHIP_NAMES, ControlNet
from .surface import MembershipPoints, NBSplineSurface

__all__ = ["fit_surface", "FittedSurface", "GCVResult", "roughness_matrix", "PENALTIES"]

PENALTIES = ("curvature", "gradient")
_AUTO_PROGRESS_POINTS = 500_000


@frozen(eq=False)
class GCVResult(Frozen):
    """Generalised cross-validation over candidate smoothing values.

    ``candidates`` and ``scores`` are arrays of one length; ``best`` is the
    candidate with the smallest score; ``dof`` the effective number of
    parameters ``tr H`` of each candidate.
    """

    candidates: np.ndarray
    scores: np.ndarray
    dof: np.ndarray
    best: float


@frozen(eq=False, repr=False)
class FittedSurface(NBSplineSurface):
    """An ``NBSplineSurface`` fitted to scattered data by :func:`fit_surface`.

    Its parameters are the coordinates: ``evaluate(x_grid, y_grid)`` and
    ``predict(x, y)`` take x and y inside :attr:`bbox`.

    Attributes
    ----------
    bbox : ((x_min, x_max), (y_min, y_max))
        The data's bounding box = the parameter ranges.
    n_points : int
        Number of samples fitted.
    smoothing : float
        The penalty weight used (chosen by GCV when asked).
    penalty : str
        ``"curvature"`` or ``"gradient"``.
    gcv : GCVResult or None
        Set when ``smoothing="gcv"``.
    residuals : dict of numpy.ndarray or None
        ``data - fit`` per membership at every sample (``None`` when
        ``keep_residuals=False``).
    rms, max_abs : dict of float
        Root-mean-square and largest absolute residual per membership.
    unconstrained : dict of numpy.ndarray
        The control memberships without the [0, 1] bounds, ``(n_u, n_w)``
        each: where they differ from ``net`` the bounds are active.
    active : dict of int
        Number of control memberships held at 0 or 1 by the bounds.

    Like every surface it is immutable: the diagnostics are given to the
    constructor (keyword-only) and the dictionaries are read-only mappings
    of read-only arrays (:mod:`nblib._frozen`).
    """

    _: KW_ONLY
    bbox: Any
    n_points: int
    smoothing: float
    penalty: str
    gcv: Any = None
    residuals: Any = None
    rms: Any
    max_abs: Any
    unconstrained: Any
    active: Any

    def __post_init__(self) -> None:
        checked = {
            "bbox": tuple(tuple(float(v) for v in pair) for pair in self.bbox),
            "n_points": _checks.integer(self.n_points, "n_points", minimum=1),
            "smoothing": _checks.real(self.smoothing, "smoothing", minimum=0),
            "penalty": _checks.choice(self.penalty, "penalty", PENALTIES),
        }
        for name in ("residuals", "rms", "max_abs", "unconstrained", "active"):
            if name != "residuals" or self.residuals is not None:
                _checks.mapping(getattr(self, name), name)
        for name, value in checked.items():
            object.__setattr__(self, name, value)
        super().__post_init__()  # the surface's checks, then every field frozen

    def predict(
        self, x: ArrayLike, y: ArrayLike, chunk_size: int = 100_000
    ) -> MembershipPoints:
        """The three memberships at scattered points ``(x[a], y[a])`` inside :attr:`bbox`.

        Returns a :class:`~nblib.surface.MembershipPoints` (``values.truth`` or
        ``values["truth"]``); evaluated chunk by chunk with the span-local basis.
        """
        x = _as_vector(x, "x")
        y = _as_vector(y, "y")
        if x.size != y.size:
            raise ValueError(
                f"y has {y.size} values but x has {x.size}; expected one y per x"
            )
        chunk_size = _checks.integer(chunk_size, "chunk_size", minimum=1)
        check_in_range(x, self.knots_u, self.order_u, "x")
        check_in_range(y, self.knots_w, self.order_w, "y")
        out = {name: np.empty(x.size) for name in MEMBERSHIP_NAMES}
        coef = np.stack(
            [np.asarray(self.net.field(n)) for n in MEMBERSHIP_NAMES], axis=-1
        )
        for start in range(0, x.size, chunk_size):
            sl = slice(start, start + chunk_size)
            vals = _evaluate_chunk(self, coef, x[sl], y[sl])
            for m, name in enumerate(MEMBERSHIP_NAMES):
                out[name][sl] = vals[:, m]
        return MembershipPoints(x=x, y=y, **out)

    def __repr__(self) -> str:
        return (
            f"FittedSurface(net {self.net.shape}, order_u={self.order_u}, order_w={self.order_w}, "
            f"{self.n_points} points, smoothing={self.smoothing:.3g}, "
            f"rms={{{', '.join(f'{k}: {v:.3g}' for k, v in self.rms.items())}}})"
        )


# ---------------------------------------------------------------- input checks


def _as_vector(values: ArrayLike, name: str) -> np.ndarray:
    """A 1-D float64 array; a float64 array is used as it is (no copy of millions of samples)."""
    if isinstance(values, np.ndarray) and values.dtype.kind in "iuf":
        if values.ndim != 1:
            raise ValueError(
                f"{name} must be one-dimensional (one value per sample), got shape {values.shape}"
            )
        return values.astype(np.float64, copy=False)
    arr = _checks.reals(values, name, ndim=1, finite=False)
    if np.ndim(values) == 0:
        raise ValueError(
            f"{name} must be one-dimensional (one value per sample), got a scalar"
        )
    return arr


def _first_bad(arr, test, chunk):
    """Index of the first entry failing ``test`` (a vectorised predicate), scanning in chunks."""
    for start in range(0, arr.size, chunk):
        bad = np.flatnonzero(~test(arr[start : start + chunk]))
        if bad.size:
            return start + int(bad[0])
    return None


def _check_samples(x, y, truth, indeterminacy, falsity, chunk):
    arrays = {
        "x": x,
        "y": y,
        "truth": truth,
        "indeterminacy": indeterminacy,
        "falsity": falsity,
    }
    arrays = {name: _as_vector(v, name) for name, v in arrays.items()}
    n = arrays["x"].size
    for name, arr in arrays.items():
        if arr.size != n:
            raise ValueError(
                f"{name} has {arr.size} values but x has {n}; expected one value per sample"
            )
    if n == 0:
        raise ValueError("no samples: x is empty")
    for name, arr in arrays.items():
        # min/max make no temporaries; a NaN or inf shows up in them
        lo, hi = float(np.min(arr)), float(np.max(arr))
        if not (np.isfinite(lo) and np.isfinite(hi)):
            a = _first_bad(arr, np.isfinite, chunk)
            raise ValueError(
                f"{name}[{a}] = {float(arr[a])!r} is not finite; expected finite numbers"
            )
        if name in MEMBERSHIP_NAMES and (lo < 0 or hi > 1):
            a = _first_bad(arr, lambda v: (v >= 0) & (v <= 1), chunk)
            raise ValueError(
                f"{name}[{a}] = {float(arr[a])!r} is outside [0, 1]; a membership degree must satisfy "
                f"0 <= value <= 1"
            )
    return arrays, n


def _pair(value, name):
    if isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_)):
        return int(value), int(value)
    if (
        isinstance(value, (str, bytes, set, frozenset, dict))
        or not hasattr(value, "__len__")
        or len(value) != 2
    ):
        raise TypeError(
            f"{name} must be an integer or a pair (along u, along w), got {value!r}"
        )
    a, b = (_checks.integer(v, f"{name}[{k}]") for k, v in enumerate(value))
    return a, b


def _resolve_knots(knots, n_u, n_w, order_u, order_w, bbox):
    if isinstance(knots, str):
        pair = "a pair of knot vectors"
        return knots_of_kind(
            knots, n_u, order_u, bbox[0], alternative=pair
        ), knots_of_kind(knots, n_w, order_w, bbox[1], alternative=pair)
    try:
        knots_u, knots_w = knots
    except (TypeError, ValueError):
        raise TypeError(
            "knots must be 'clamped', 'uniform' or a pair (knots_u, knots_w)"
        ) from None
    out = []
    for direction, kn, n, order, (lo, hi) in (
        ("u", knots_u, n_u, order_u, bbox[0]),
        ("w", knots_w, n_w, order_w, bbox[1]),
    ):
        kn = validate_knots(kn, n, order, name=f"knots_{direction}")
        a, b = float(kn[order - 1]), float(kn[n])
        if a > lo or b < hi:
            coord = "x" if direction == "u" else "y"
            raise ValueError(
                f"knots_{direction}: parameter range [{a!r}, {b!r}] does not cover the data's "
                f"{coord} range [{lo!r}, {hi!r}]"
            )
        out.append(kn)
    return tuple(out)


# ---------------------------------------------------------------- assembly


def _local_rows(knots_u, order_u, knots_w, order_w, xc, yc):
    """Span indices and the ``order_u * order_w`` non-zero design values of each point.

    Unchecked (the fit's hot loop): knots validated once, points inside the box.
    """
    su, vu = nonzero_basis_fast(xc, knots_u, order_u)
    sw, vw = nonzero_basis_fast(yc, knots_w, order_w)
    rows = (vu[:, :, None] * vw[:, None, :]).reshape(xc.size, order_u * order_w)
    return su, sw, rows


def _cell_columns(su, sw, order_u, order_w, n_w):
    """Flattened control indices ``i * n_w + j`` touched by a point on span cell ``(su, sw)``."""
    i = su - (order_u - 1) + np.arange(order_u)
    j = sw - (order_w - 1) + np.arange(order_w)
    return (i[:, None] * n_w + j[None, :]).ravel()


def _evaluate_chunk(surface, coef, xc, yc):
    """Values ``(len(xc), n_fields)`` of the surface with control values ``coef[i, j, :]``."""
    ku, kw = surface.order_u, surface.order_w
    n_w = coef.shape[1]
    su, sw, rows = _local_rows(surface.knots_u, ku, surface.knots_w, kw, xc, yc)
    base = (su - (ku - 1)) * n_w + (sw - (kw - 1))
    cols = (
        base[:, None] + (np.arange(ku)[:, None] * n_w + np.arange(kw)[None, :]).ravel()
    )
    flat = coef.reshape(-1, coef.shape[-1])
    out = np.empty((xc.size, flat.shape[1]))
    for f in range(flat.shape[1]):
        out[:, f] = np.einsum("ar,ar->a", rows, np.take(flat[:, f], cols))
    return out


def _progress_reporter(progress, n):
    if progress is None:
        progress = n >= _AUTO_PROGRESS_POINTS
    if callable(progress):
        return progress
    if not progress:
        return None
    state = {"t0": time.perf_counter(), "last": -1.0}

    def report(stage, done, total):
        now = time.perf_counter()
        if done < total and now - state["last"] < 0.5:
            return
        state["last"] = now
        end = "\n" if done >= total else ""
        print(
            f"\rfit_surface: {stage} {done:,}/{total:,} points ({now - state['t0']:.1f} s)",
            end=end,
            file=sys.stderr,
            flush=True,
        )

    return report


def _accumulate(arrays, n, knots_u, knots_w, order_u, order_w, n_u, n_w, chunk, report):
    """Normal matrix, right-hand sides and sums of squares, accumulated chunk by chunk."""
    n_spans_w = len(knots_w)
    cell_gram = {}
    cell_rhs = {}
    zz = np.zeros(3)
    x, y = arrays["x"], arrays["y"]
    memberships = [arrays[name] for name in MEMBERSHIP_NAMES]
    for start in range(0, n, chunk):
        sl = slice(start, start + chunk)
        su, sw, rows = _local_rows(knots_u, order_u, knots_w, order_w, x[sl], y[sl])
        z = np.stack([m[sl] for m in memberships], axis=1)
        zz += np.einsum("af,af->f", z, z)
        cell = su * n_spans_w + sw
        perm = np.argsort(cell, kind="stable")
        cell = cell[perm]
        rows = rows[perm]
        z = z[perm]
        bounds = np.concatenate([[0], np.flatnonzero(np.diff(cell)) + 1, [cell.size]])
        for lo, hi in zip(bounds[:-1], bounds[1:]):
            key = int(cell[lo])
            block = rows[lo:hi]
            g = block.T @ block
            r = block.T @ z[lo:hi]
            if key in cell_gram:
                cell_gram[key] += g
                cell_rhs[key] += r
            else:
                cell_gram[key] = g
                cell_rhs[key] = r
        if report is not None:
            report("accumulating", min(start + chunk, n), n)
    size = n_u * n_w
    gram = np.zeros((size, size))
    rhs = np.zeros((size, 3))
    for key, g in cell_gram.items():
        cols = _cell_columns(key // n_spans_w, key % n_spans_w, order_u, order_w, n_w)
        gram[np.ix_(cols, cols)] += g
        rhs[cols] += cell_rhs[key]
    gram /= (
        n  # in place: a matrix of (n_u n_w)^2 is fresh memory every time it is copied
    )
    return gram, rhs / n, zz / n


# ---------------------------------------------------------------- roughness


def _gram_1d(knots, order, derivative):
    """``G[i, j] = int N_i^(d) N_j^(d) dt`` over the parameter range (Gauss–Legendre, exact)."""
    from .basis import basis_matrix

    lo, hi = float(knots[order - 1]), float(knots[len(knots) - order])
    inner = np.unique(knots[(knots >= lo) & (knots <= hi)])
    nodes, weights = np.polynomial.legendre.leggauss(max(order, 1))
    a, b = inner[:-1, None], inner[1:, None]
    t = ((b - a) / 2 * nodes + (a + b) / 2).ravel()
    wts = ((b - a) / 2 * weights).ravel()
    B = basis_matrix(t, knots, order, derivative)
    return (B * wts[:, None]).T @ B


def roughness_matrix(
    knots_u: ArrayLike,
    order_u: int,
    knots_w: ArrayLike,
    order_w: int,
    penalty: str = "curvature",
) -> np.ndarray:
    r"""The roughness ``c^T R c`` of a tensor-product spline, on its parameter box mapped to the unit square.

    ``penalty="curvature"``: :math:`\iint S_{uu}^2 + 2 S_{uw}^2 + S_{ww}^2`
    (thin-plate energy, needs orders >= 3); ``"gradient"``:
    :math:`\iint S_u^2 + S_w^2` (needs orders >= 2).  Built from the 1-D
    Gram matrices ``G_d[i, j] = int N_i^(d) N_j^(d)`` as Kronecker products,
    e.g. ``kron(G2_u, G0_w) + 2 kron(G1_u, G1_w) + kron(G0_u, G2_w)``, for
    control values flattened as ``c[i * n_w + j] = P[i, j]``.

    Examples
    --------
    A plane has no curvature; ``S = u`` has gradient energy 1 on the unit square:

    >>> import numpy as np
    >>> from nblib import clamped_knots, greville
    >>> ku = clamped_knots(5, 3)
    >>> R = roughness_matrix(ku, 3, ku, 3)
    >>> plane = (greville(ku, 3)[:, None] + 2 * greville(ku, 3)[None, :]).ravel()
    >>> bool(abs(plane @ R @ plane) < 1e-12)
    True
    >>> ramp = np.repeat(greville(ku, 3), 5)
    >>> round(float(ramp @ roughness_matrix(ku, 3, ku, 3, "gradient") @ ramp), 12)
    1.0
    """
    _checks.choice(penalty, "penalty", PENALTIES)
    need = 3 if penalty == "curvature" else 2
    for name, order in (("order_u", order_u), ("order_w", order_w)):
        if order < need:
            raise ValueError(
                f"{name} = {order}: penalty={penalty!r} needs order >= {need} in both directions"
                + (
                    "; use penalty='gradient' for order 2"
                    if penalty == "curvature"
                    else ""
                )
            )
    unit = []
    for knots, order in ((knots_u, order_u), (knots_w, order_w)):
        kn = np.asarray(knots, dtype=np.float64)
        lo, hi = float(kn[order - 1]), float(kn[len(kn) - order])
        unit.append(((kn - lo) / (hi - lo), order))
    (tu, ou), (tw, ow) = unit
    if penalty == "curvature":
        terms = [(2, 0, 1.0), (1, 1, 2.0), (0, 2, 1.0)]
    else:
        terms = [(1, 0, 1.0), (0, 1, 1.0)]
    return _kron_sum(
        [(_gram_1d(tu, ou, du), _gram_1d(tw, ow, dw), c) for du, dw, c in terms]
    )


def _kron_sum(terms):
    """``sum_k c_k kron(A_k, B_k)``, the same values as ``np.kron`` and ``+`` in that order,
    written into one output and one scratch array (no temporary per term)."""
    n_u, n_w = terms[0][0].shape[0], terms[0][1].shape[0]
    out = np.empty(
        (n_u, n_w, n_u, n_w)
    )  # out[i, j, k, l] = kron(A, B)[i n_w + j, k n_w + l]
    scratch = np.empty_like(out) if len(terms) > 1 else out
    for index, (A, B, c) in enumerate(terms):
        target = out if index == 0 else scratch
        np.multiply(A[:, None, :, None], B[None, :, None, :], out=target)
        if c != 1.0:
            np.multiply(c, target, out=target)
        if index:
            out += scratch
    return out.reshape(n_u * n_w, n_u * n_w)


# ---------------------------------------------------------------- solvers


@contextmanager
def _small_dense_blas():
    """Run BLAS/LAPACK single-threaded, if threadpoolctl is installed (else unchanged).

    The dense systems here have at most a few thousand unknowns; threads gain
    little on them, and on a busy machine an oversubscribed BLAS thread pool
    makes each small solve tens of milliseconds slower (measured: a GCV fit of
    a 16 x 10 net took 5-13 s with the default pool, 0.2 s single-threaded).
    scipy's BLAS is a library of its own: it is loaded first, since the limit
    applies only to libraries already loaded.
    """
    controller = _blas_controller()
    if controller is None:
        yield
        return
    with controller.limit(limits=1, user_api="blas"):
        yield


@lru_cache(maxsize=1)
def _blas_controller() -> Any:
    """threadpoolctl's view of the loaded BLAS libraries, found once (``None`` without threadpoolctl).

    Finding them walks the process's loaded libraries: 5 ms, which
    ``threadpool_limits`` paid on every fit (a fit explorer step takes tens of ms).
    """
    try:
        from threadpoolctl import ThreadpoolController
    except ImportError:
        return None
    try:
        import scipy.linalg  # noqa: F401
    except ImportError:
        pass
    return ThreadpoolController()


def _banded_rss(gram, R, rhs, zz, candidates, width=None):
    """``RSS / N = zz - c^T rhs - lambda c^T R c`` per candidate and right-hand side, ``c`` solving
    ``(G + lambda R) c = rhs`` by banded Cholesky; ``None`` without scipy or if a factorisation fails."""
    try:
        from scipy.linalg import cho_solve_banded, cholesky_banded
    except ImportError:
        return None

    gram_band, R_band = _lower_bands(gram, R, width=width)
    C = np.empty((candidates.size,) + rhs.shape)
    for i, lam in enumerate(candidates):
        try:
            factor = cholesky_banded(
                gram_band + lam * R_band, lower=True, check_finite=False
            )
        except np.linalg.LinAlgError:
            return None
        C[i] = cho_solve_banded((factor, True), rhs, check_finite=False)
    RC = (R @ C.transpose(1, 0, 2).reshape(rhs.shape[0], -1)).reshape(
        rhs.shape[0], *C.shape[::2]
    )
    cRc = np.einsum("kif,ikf->kf", C, RC)  # one matrix product for every candidate
    return zz[None, :] - np.einsum("kif,if->kf", C, rhs) - candidates[:, None] * cRc


def _normal_bandwidth(n_u, n_w, order_u, order_w):
    """A bound on the lower bandwidth of ``G`` and ``R`` for control values ``c[i * n_w + j]``.

    Two basis functions overlap only if ``|i - i'| < order_u`` and
    ``|j - j'| < order_w``, so ``G`` and ``R`` vanish beyond
    ``(order_u - 1) * n_w + order_w - 1`` (no scan of the matrices).
    """
    return min((order_u - 1) * n_w + order_w - 1, n_u * n_w - 1)


def _bandwidth(A):
    """The lower bandwidth of a square matrix: the largest ``i - j`` with ``A[i, j] != 0``."""
    if A.shape[0] == 0:
        return 0
    nz = A != 0
    rows = np.arange(A.shape[0])
    # the first non-zero column of each row; a zero row adds nothing
    first = np.where(nz.any(axis=1), np.argmax(nz, axis=1), rows)
    return max(int(np.max(rows - first)), 0)


def _lower_bands(*matrices, width=None):
    """Symmetric matrices in LAPACK's lower band storage (``band[k, j] = A[j + k, j]``), one common width."""
    if width is None:
        width = max(_bandwidth(A) for A in matrices)
    size = matrices[0].shape[0]
    bands = []
    for A in matrices:
        band = np.zeros((width + 1, size))
        for k in range(width + 1):
            band[k, : size - k] = np.diagonal(A, -k)
        bands.append(band)
    return bands


def _symmetric_product(H, width):
    """``x -> H @ x`` for a symmetric ``H`` of lower bandwidth ``width``: BLAS's banded product
    (``dsbmv``, half the time for a 40 x 30 net's normal matrix) when the band is
    narrow and scipy is installed, else the dense product."""
    if 4 * (width + 1) <= H.shape[0]:
        try:
            from scipy.linalg.blas import dsbmv
        except ImportError:
            pass
        else:
            band = _lower_bands(H, width=width)[0]
            return lambda x: dsbmv(width, 1.0, band, x, lower=1)
    return lambda x: H @ x


def _solve_spd(A, b):
    """``A^{-1} b`` for symmetric positive definite ``A``: Cholesky through scipy if installed (half
    the work of LU, no condition estimate), else numpy's LU; ``LinAlgError`` if ``A`` is not."""
    try:
        from scipy.linalg import cho_factor, cho_solve
    except ImportError:
        return np.linalg.solve(A, b)
    return cho_solve(
        cho_factor(A, lower=True, check_finite=False), b, check_finite=False
    )


def _solve_lower(L, B, transpose=False):
    """``L^{-1} B`` (``L^{-T} B`` with ``transpose``) for a lower-triangular ``L``.

    LAPACK's triangular solve through scipy when it is installed (a 1,200 x
    1,200 ``L^{-1} R`` in 0.05 s on one thread), else numpy's general solver
    (0.15 s: it factorises ``L`` again).  ``L`` is handed over as the
    Fortran-ordered upper factor ``L^T``, so it is not copied.
    """
    try:
        from scipy.linalg import solve_triangular
    except ImportError:
        return np.linalg.solve(L.T if transpose else L, B)
    return solve_triangular(
        L.T, B, lower=False, trans=0 if transpose else 1, check_finite=False
    )


def _cho_solve(L, B):
    return _solve_lower(L, _solve_lower(L, B), transpose=True)


def _factor_spd(H, what, width=None, advice=None):
    """Cholesky factor of the normal matrix ``H``: ``("band", factor)`` in LAPACK's lower
    band storage when scipy is installed and ``H`` is banded (a tensor-product
    spline's normal matrix has bandwidth ``(order_u - 1) * n_w + order_w - 1``:
    a 40 x 30 cubic net factorises in 2 ms instead of 50 ms), else ``("dense", L)``.

    Raises the fit's ValueError if ``H`` is singular or numerically singular;
    ``advice`` replaces its default advice (smoothing, fewer control points, data).
    """
    advice = (
        advice or "use smoothing > 0, fewer control points, or data that cover the box"
    )
    try:
        from scipy.linalg import cholesky_banded
    except ImportError:
        cholesky_banded = None
    kind, factor = "dense", None
    width = _bandwidth(H) if width is None else width
    if cholesky_banded is not None and 4 * (width + 1) <= H.shape[0]:
        try:
            kind = "band"
            band = _lower_bands(H, width=width)[0]
            factor = cholesky_banded(band, lower=True, check_finite=False)
            d = factor[0] ** 2
        except np.linalg.LinAlgError:
            factor = None
    else:
        try:
            factor = np.linalg.cholesky(H)
            d = np.diag(factor) ** 2
        except np.linalg.LinAlgError:
            factor = None
    if factor is None:
        raise ValueError(
            f"the normal equations are singular: the data do not determine every control value "
            f"({what}); {advice}"
        )
    if d.min() <= 1e-13 * d.max():
        raise ValueError(
            f"the normal equations are numerically singular (pivot ratio {d.min() / d.max():.1e}; {what}); "
            f"{advice}"
        )
    return kind, factor


def _solve_factor(fac, B):
    """``H^{-1} B`` from :func:`_factor_spd`'s factor."""
    kind, factor = fac
    if kind == "band":
        from scipy.linalg import cho_solve_banded

        return cho_solve_banded((factor, True), B, check_finite=False)
    return _cho_solve(factor, B)


def _free_solve(H, idx, r, width):
    """``H_FF^{-1} r`` on the free variables ``idx`` (sorted) of a symmetric positive definite ``H``
    with lower bandwidth ``width``; ``LinAlgError`` if ``H_FF`` is not positive definite.

    ``H_FF`` keeps a band in the order of ``idx``: its width is the largest
    number of free indices within ``width`` of each other.  When that band is
    narrow the banded Cholesky of scipy solves it (O(n_F w^2) instead of
    O(n_F^3); the free sets of a 40 x 30 fit have 250-650 values, bands of
    about 40); otherwise, or without scipy, the dense block (:func:`_solve_spd`).
    """
    n_free = idx.size
    first = np.searchsorted(idx, idx - width)  # the first free index within the band
    w = int(np.max(np.arange(n_free) - first, initial=0))
    if 4 * (w + 1) <= n_free:
        try:
            from scipy.linalg import cho_solve_banded, cholesky_banded
        except ImportError:
            pass
        else:
            j = np.arange(n_free)
            pos = j[None, :] + np.arange(w + 1)[:, None]  # band[k, j] = H_FF[j + k, j]
            band = H[idx[np.minimum(pos, n_free - 1)], idx[None, :]]
            band[pos >= n_free] = 0.0
            factor = cholesky_banded(band, lower=True, check_finite=False)
            return cho_solve_banded((factor, True), r, check_finite=False)
    rows = H.take(idx, axis=0)  # contiguous rows: 3x faster than fancy 2-D indexing
    return _solve_spd(rows.take(idx, axis=1), r)


_KKT_TOL = 1e-12  # gradient tolerance, relative to max_i (sum_j |H_ij| + |b_i|), the gradient's size on the box
_SNAP = 1e-12  # a free value this close to a bound is rounding: it is put on the bound


def _bounded_solve(H, b, L=None, start=None, width=None, method="auto"):
    r"""Minimise ``0.5 c^T H c - b^T c`` subject to ``0 <= c <= 1`` (``H`` symmetric positive definite).

    The same problem as the bounded least squares ``min ||L^T c - L^{-1} b||^2``
    with ``H = L L^T`` (they differ by a constant).  Solved by the active-set
    method of :func:`_active_set_solve`, whose result is returned only with a
    KKT certificate; without one (it has not happened on the benchmark or test
    problems) by scipy's bounded-variable least squares,
    ``scipy.optimize.lsq_linear(method="bvls")`` (Stark & Parker 1995), on the
    Cholesky factor ``L`` (computed here if not given).  ``method="bvls"``
    goes to bvls at once (the fallback, as the tests exercise it).

    Chosen on ``benchmarks/fit_bench.py`` (CPU time, one BLAS thread; the
    three memberships' bounded solves on the same normal equations, as a
    multiple of bvls's time; notebook 13's data with GCV as in the notebook;
    saturating: the same heights, a rule saturating within 5 m):

    ========================  ======  ==========  ====  ========  =====  =========
    case (active bounds)      bvls    active-set  DAQP  quadprog  HiGHS  proxsuite
    ========================  ======  ==========  ====  ========  =====  =========
    1 M points 20x20 (899)    0.19 s  0.032       0.42  2.6       0.35   0.81
    notebook 13 30x22 (1568)  0.80 s  0.027       0.42  2.6       0.28   1.14
    notebook 13 40x30 (2909)  3.4 s   0.032       0.75  4.0       0.43   0.62
    saturating 40x30 (2882)   3.7 s   0.031       0.56  3.7       0.55   0.65
    ========================  ======  ==========  ====  ========  =====  =========

    Objectives agree with bvls's to 4e-16 relative (DAQP, quadprog, proxsuite
    to 5e-15; HiGHS only to 6e-8 at tolerances 1e-10).  The whole 40 x 30 fit
    of notebook 13's data takes 0.08x the CPU time of bvls alone on its normal
    equations (0.31 s against 3.8 s; 0.12x, 0.45 s, before the normal matrix's
    band was used: banded Cholesky of ``H`` and of the free blocks, banded
    ``H c``, and GCV's eigenvalues in one generalized LAPACK call).
    """
    if method not in ("auto", "bvls"):
        raise ValueError(f"method = {method!r}; expected 'auto' or 'bvls'")
    c = _active_set_solve(H, b, start, width=width) if method == "auto" else None
    if c is not None:
        return c
    from scipy.optimize import lsq_linear

    if L is None:
        L = np.linalg.cholesky(H)
    result = lsq_linear(
        L.T, _solve_lower(L, b), bounds=(0.0, 1.0), method="bvls", tol=1e-14
    )
    return _snap(np.clip(result.x, 0.0, 1.0))


def _snap(c):
    """Values within ``_SNAP`` of a bound put on it (rounding; it makes ``active`` well defined)."""
    c[c <= _SNAP] = 0.0
    c[c >= 1.0 - _SNAP] = 1.0
    return c


def _active_set_solve(H, b, start=None, max_iter=100, width=None):
    r"""The box-constrained minimiser by primal-dual active-set iterations, or ``None`` if not certified.

    Hintermueller, Ito & Kunisch (2003), for ``0 <= c <= 1``: guess which
    variables sit at 0 and at 1 (first from the unconstrained minimiser
    ``start``), solve ``H_FF c_F = b_F - H_FA c_A`` on the free ones, and move
    every free value outside the box onto its bound and every bound whose
    multiplier (the gradient ``g = H c - b``) has the wrong sign off it, all at
    once, until the guess repeats itself.  Each step is one dense solve on the
    free variables, so many active bounds make it cheaper; it usually settles in
    10-20 steps even with thousands of active bounds.  It can cycle on general
    positive definite ``H``: a repeated guess or ``max_iter`` steps give ``None``.

    The result is certified by the KKT conditions, checked on the returned
    point itself: ``0 <= c <= 1``, ``|g_i| <= tol`` where ``0 < c_i < 1``,
    ``g_i >= -tol`` where ``c_i = 0``, ``g_i <= tol`` where ``c_i = 1``, with
    ``tol`` = ``_KKT_TOL`` times the largest gradient possible on the box.
    Then ``f(c) - f(c*) <= n * tol`` for the exact minimiser ``c*`` of the
    ``n`` unknowns (convexity: ``f(c*) >= f(c) + g^T (c* - c)``, and every
    term of ``g^T (c* - c)`` is ``>= -tol`` under those conditions).
    """
    if start is None:
        start = np.linalg.solve(H, b)
    tol = _KKT_TOL * float(_largest_abs_row_sum(H) + np.abs(b).max())
    width = _bandwidth(H) if width is None else width
    product = _symmetric_product(H, width)
    lo, hi = start < 0.0, start > 1.0
    seen = set()
    for _ in range(max_iter):
        free = ~(lo | hi)
        idx = np.flatnonzero(free)
        c = hi.astype(np.float64)  # the bounds' values; 0 on the free set for now
        if idx.size:
            # H_FA c_A is (H c)[F] while c is 0 on the free set: one product, no copy of H
            try:
                c[idx] = _free_solve(H, idx, b[idx] - product(c)[idx], width)
            except np.linalg.LinAlgError:
                return None
        g = product(c) - b
        new_lo = (free & (c < 0.0)) | (lo & (g >= -tol))
        new_hi = (free & (c > 1.0)) | (hi & (g <= tol))
        if np.array_equal(new_lo, lo) and np.array_equal(new_hi, hi):
            break
        key = np.packbits(np.concatenate([new_lo, new_hi])).tobytes()
        if key in seen:
            return None
        seen.add(key)
        lo, hi = new_lo, new_hi
    else:
        return None
    c = _snap(c)
    return c if _kkt_holds(H, b, c, tol) else None


def _largest_abs_row_sum(H, rows=16):
    """``max_i sum_j |H_ij|``, a few rows at a time (no temporary of the size of ``H``)."""
    best = 0.0
    for a in range(0, H.shape[0], rows):
        best = max(best, float(np.abs(H[a : a + rows]).sum(axis=1).max(initial=0.0)))
    return best


def _kkt_holds(H, b, c, tol):
    """The certificate: feasibility, stationarity on free values, multiplier signs on bounds."""
    if not (np.all(np.isfinite(c)) and c.min() >= 0.0 and c.max() <= 1.0):
        return False
    g = H @ c - b
    at_lo, at_hi = c == 0.0, c == 1.0
    free = ~(at_lo | at_hi)
    return bool(
        np.all(np.abs(g[free]) <= tol)
        and np.all(g[at_lo] >= -tol)
        and np.all(g[at_hi] <= tol)
    )


def _generalized_eigenvalues(R, gram):
    """Eigenvalues ``s`` of ``R v = s G v`` (those of ``L^{-1} R L^{-T}``, ``G = L L^T``), clipped
    at 0; ``None`` if ``G`` is not positive definite or scipy is not installed.

    One LAPACK call (``?sygv``: Cholesky, reduction to a standard problem,
    eigenvalues only): 0.17 s for a 40 x 30 net, against 0.23 s for numpy's
    Cholesky, two triangular solves for ``L^{-1} R L^{-T}`` and ``eigvalsh``.
    """
    try:
        from scipy.linalg import eigh
    except ImportError:
        return None
    try:
        s = eigh(R, gram, eigvals_only=True, driver="gv", check_finite=False)
    except np.linalg.LinAlgError:
        return None
    return np.maximum(s, 0.0)


def _gcv(gram, rhs, zz, R, n, candidates, width=None, banded=True):
    """GCV scores of the unconstrained smoother for every candidate smoothing value.

    When ``G`` is positive definite this uses the Demmler-Reinsch basis: with
    ``G = L L^T`` and ``L^{-1} R L^{-T} = U diag(s) U^T``, and ``d_i = 1 / (1 + lambda s_i)``,
    ``tr H = sum d_i`` and, with ``q = U^T L^{-1} rhs``,
    ``RSS / N = zz - sum q_i^2 (2 d_i - d_i^2)`` -- one factorisation and one
    eigendecomposition for all candidates.  With scipy installed only the
    eigenvalues are computed (``tr H``), as the generalized eigenvalues of
    ``R v = s G v`` in one LAPACK call (:func:`_generalized_eigenvalues`), and
    ``RSS / N = zz - c^T rhs - lambda c^T R c`` comes from the banded Cholesky
    factor of ``G + lambda R`` (``c`` its solution), which both matrices' band
    structure makes cheap.  Otherwise (no scipy, or ``banded=False``: the
    path the tests compare) with numpy's Cholesky factor and eigenvectors;
    with data gaps (``G`` singular) every candidate is factorised separately.
    """
    candidates = np.asarray(candidates, dtype=np.float64)
    rss = _banded_rss(gram, R, rhs, zz, candidates, width) if banded else None
    s = None if rss is None else _generalized_eigenvalues(R, gram)
    if s is not None:
        d = 1.0 / (1.0 + candidates[:, None] * s[None, :])
    else:  # no scipy: numpy's Cholesky and eigendecomposition, RSS from the eigenvectors
        try:
            L = np.linalg.cholesky(gram)
        except np.linalg.LinAlgError:
            L = None
        if L is not None:
            K = _solve_lower(
                L, _solve_lower(L, R.T).T
            )  # L^-1 R L^-T (R.T = R, no copy); its lower half is read
            s, U = np.linalg.eigh(K)
            s = np.maximum(s, 0.0)
            q2 = (U.T @ _solve_lower(L, rhs)) ** 2  # (n_ctrl, 3)
            d = 1.0 / (1.0 + candidates[:, None] * s[None, :])  # (n_candidates, n_ctrl)
            rss = zz[None, :] - (2 * d - d**2) @ q2  # (n_candidates, 3)
    if s is not None:
        dof = d.sum(axis=1)
        rss = np.maximum(rss.sum(axis=1) / 3, 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            scores = np.where(dof < n, rss / (1 - dof / n) ** 2, np.inf)
    else:
        scores, dof = [], []
        for lam in candidates:
            try:
                Lh = np.linalg.cholesky(gram + lam * R)
            except np.linalg.LinAlgError:
                scores.append(np.inf)
                dof.append(np.nan)
                continue
            C = _cho_solve(Lh, rhs)
            rss = (
                zz
                - 2 * np.einsum("if,if->f", C, rhs)
                + np.einsum("if,if->f", C, gram @ C)
            )
            trace = float(np.trace(_cho_solve(Lh, gram)))
            scores.append(
                max(float(rss.sum()) / 3, 0.0) / (1 - trace / n) ** 2
                if trace < n
                else np.inf
            )
            dof.append(trace)
        scores, dof = np.array(scores), np.array(dof)
    best = float(candidates[int(np.argmin(scores))])
    return GCVResult(
        candidates=candidates,
        scores=np.asarray(scores, dtype=np.float64),
        dof=np.asarray(dof),
        best=best,
    )


# ---------------------------------------------------------------- the fit


def fit_surface(
    x: ArrayLike,
    y: ArrayLike,
    truth: ArrayLike,
    indeterminacy: ArrayLike,
    falsity: ArrayLike,
    n_ctrl: int | tuple[int, int] = (8, 8),
    order: int | tuple[int, int] = (4, 4),
    smoothing: float | str = 0.0,
    *,
    knots: str | tuple[ArrayLike, ArrayLike] = "clamped",
    penalty: str = "curvature",
    smoothing_candidates: ArrayLike | None = None,
    chunk_size: int = 100_000,
    progress: bool | Callable[[str, int, int], object] | None = None,
    keep_residuals: bool = True,
) -> FittedSurface:
    r"""Fit a neutrosophic B-spline surface to scattered samples by bounded least squares.

    Parameters
    ----------
    x, y : array_like, shape (N,)
        Sample positions (finite); their bounding box becomes the parameter box.
    truth, indeterminacy, falsity : array_like, shape (N,)
        Membership degrees of each sample, in [0, 1].
    n_ctrl : int or (int, int), optional
        Control points ``(n_u, n_w)`` along x and y; default ``(8, 8)``.
        ``N >= n_u * n_w`` is required.
    order : int or (int, int), optional
        Orders ``(order_u, order_w)``, ``degree = order - 1``; default cubic ``(4, 4)``.
    smoothing : float or "gcv", optional
        Penalty weight ``lambda >= 0`` (dimensionless, see the module notes);
        ``"gcv"`` chooses it by generalised cross-validation.  Default 0.
    knots : {"clamped", "uniform"} or (knots_u, knots_w), optional
        Default clamped uniform knots on the bounding box.  Custom knot
        vectors must have parameter ranges covering the box.
    penalty : {"curvature", "gradient"}, optional
        The roughness measure (orders >= 3 for "curvature").
    smoothing_candidates : array_like, optional
        Values tried by ``smoothing="gcv"``; default 31 values spaced
        logarithmically over ``[1e-9, 10] * tr(G) / tr(R)``.
    chunk_size : int, optional
        Points per chunk (memory ~ ``chunk_size * order_u * order_w`` floats).
    progress : None, bool or callable, optional
        ``True`` prints a progress line to stderr, ``False`` stays silent,
        ``None`` (default) prints for ``N >= 500,000``; a callable is called
        as ``progress(stage, done, total)``.
    keep_residuals : bool, optional
        Keep the per-sample residual arrays (default ``True``); the summaries
        ``rms`` and ``max_abs`` are always computed.

    Returns
    -------
    FittedSurface
        An ``NBSplineSurface`` over the bounding box with a valid
        :class:`~nblib.ControlNet` (memberships in [0, 1]) and the fit's
        diagnostics (``residuals``, ``rms``, ``max_abs``, ``unconstrained``,
        ``active``, ``smoothing``, ``gcv``).

    Raises
    ------
    TypeError
        Non-numeric inputs, non-integer sizes or orders.
    ValueError
        Mismatched lengths, NaN/inf, memberships outside [0, 1], fewer samples
        than control points, a degenerate bounding box, control points whose
        support holds no data (without smoothing), a negative smoothing value.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> x, y = rng.uniform(-1, 1, 2000), rng.uniform(-1, 1, 2000)
    >>> step = (x > 0.1).astype(float)          # a sharp edge: least squares overshoots it
    >>> s = fit_surface(x, y, step, np.full(2000, 0.5), 1 - step, n_ctrl=6, order=3)
    >>> bool(s.unconstrained["truth"].max() > 1), float(s.net.truth.max()), s.active["truth"] > 0
    (True, 1.0, True)
    """
    chunk = _checks.integer(chunk_size, "chunk_size", minimum=1)
    arrays, n = _check_samples(x, y, truth, indeterminacy, falsity, chunk)
    n_u, n_w = _pair(n_ctrl, "n_ctrl")
    order_u, order_w = _pair(order, "order")
    validate_order(order_u, n_u, "order_u")
    validate_order(order_w, n_w, "order_w")
    if n < n_u * n_w:
        raise ValueError(
            f"{n} samples cannot determine n_u * n_w = {n_u} * {n_w} = {n_u * n_w} control values; "
            f"expected at least as many samples as control points (use a smaller n_ctrl)"
        )
    pairs = []
    for name in ("x", "y"):
        lo, hi = float(np.min(arrays[name])), float(np.max(arrays[name]))
        if not lo < hi:
            raise ValueError(
                f"all {name} are equal ({name} = {lo!r}): the data's bounding box is degenerate, "
                f"a surface over it needs {name}_min < {name}_max"
            )
        with np.errstate(over="ignore"):
            width = hi - lo
        if (
            not np.isfinite(width)
            or width / max(n_u if name == "x" else n_w, 1) < np.finfo(float).tiny
        ):
            raise ValueError(
                f"{name} spans [{lo!r}, {hi!r}]: its width {width!r} is {'too large' if width > 1 else 'too small'} "
                f"for float knots; rescale {name} (e.g. to [0, 1])"
            )
        pairs.append((lo, hi))
    bbox = tuple(pairs)
    if isinstance(smoothing, str):
        if smoothing != "gcv":
            raise ValueError(
                f"smoothing = {smoothing!r}; expected a number >= 0 or 'gcv'"
            )
    else:
        smoothing = _checks.real(smoothing, "smoothing")
        if not smoothing >= 0:
            raise ValueError(
                f"smoothing = {smoothing!r}; expected a finite number >= 0 or 'gcv'"
            )
    _checks.choice(penalty, "penalty", PENALTIES)
    if smoothing_candidates is not None:  # checked before the pass over the data
        smoothing_candidates = _checks.reals(
            smoothing_candidates, "smoothing_candidates", ndim=None
        ).ravel()
        if smoothing_candidates.size == 0 or not np.all(smoothing_candidates >= 0):
            raise ValueError(
                "smoothing_candidates must be a non-empty list of finite numbers >= 0"
            )
    knots_u, knots_w = _resolve_knots(knots, n_u, n_w, order_u, order_w, bbox)
    width = _normal_bandwidth(n_u, n_w, order_u, order_w)
    report = _progress_reporter(progress, n)
    with _small_dense_blas():  # accumulate, choose the smoothing, solve, residuals
        gram, rhs, zz = _accumulate(
            arrays, n, knots_u, knots_w, order_u, order_w, n_u, n_w, chunk, report
        )

        gcv = None
        R: Any = None
        if isinstance(smoothing, str) or smoothing > 0:  # a string is "gcv" (checked)
            R = roughness_matrix(knots_u, order_u, knots_w, order_w, penalty)
        if smoothing == "gcv":
            if smoothing_candidates is None:
                ref = np.trace(gram) / np.trace(R)
                candidates = ref * np.logspace(-9, 1, 31)
            else:
                candidates = smoothing_candidates  # checked by fit_surface
            gcv = _gcv(gram, rhs, zz, R, n, candidates, width)
            lam = gcv.best
        else:
            lam = float(smoothing)

        if lam == 0:
            empty = np.flatnonzero(np.diag(gram) == 0)
            if empty.size:
                i, j = divmod(int(empty[0]), n_w)
                (x0, x1), (y0, y1) = (
                    _support(knots_u, order_u, i),
                    _support(knots_w, order_w, j),
                )
                raise ValueError(
                    f"control point [{i}, {j}] has no data in its support x in [{x0:.6g}, {x1:.6g}], "
                    f"y in [{y0:.6g}, {y1:.6g}] ({empty.size} such control points): its value is undetermined; "
                    f"use smoothing > 0 or fewer control points"
                )
            H = gram
        else:
            H = lam * R
            H += gram  # = gram + lam * R, without a second temporary
        # a smoothing that swamps the data leaves only the roughness, which does not see planes
        # (max and -min: no temporary of the normal matrix's size on every fit)
        swamped = lam > 0 and lam * max(R.max(), -R.min()) > 1e12 * max(
            gram.max(), -gram.min()
        )
        fac = _factor_spd(
            H,
            f"n_ctrl = ({n_u}, {n_w}), smoothing = {lam:.3g}",
            width,
            advice=(
                "the smoothing swamps the data (the roughness alone leaves planes free); "
                "use a smaller smoothing"
                if swamped
                else None
            ),
        )
        free_solution = _solve_factor(fac, rhs)  # one factorisation, three right sides
        L = (
            fac[1] if fac[0] == "dense" else None
        )  # bvls's fallback factorises if needed

        control, unconstrained, active = {}, {}, {}
        for m, name in enumerate(MEMBERSHIP_NAMES):
            c0 = free_solution[:, m]
            unconstrained[name] = c0.reshape(n_u, n_w)
            if np.all((c0 >= 0) & (c0 <= 1)):
                c = c0
            else:
                c = _bounded_solve(H, rhs[:, m], L=L, start=c0, width=width)
            control[name] = c.reshape(n_u, n_w)
            active[name] = int(np.sum(((c == 0.0) | (c == 1.0)) & (c != c0)))

        gx, gw = greville(knots_u, order_u), greville(knots_w, order_w)
        net = ControlNet(
            np.repeat(gx[:, None], n_w, axis=1),
            np.repeat(gw[None, :], n_u, axis=0),
            **control,
        )
        probe = NBSplineSurface(net, order_u, order_w, knots_u, knots_w)

        # second pass: residuals per membership
        coef = np.stack([control[name] for name in MEMBERSHIP_NAMES], axis=-1)
        residuals = (
            {name: np.empty(n) for name in MEMBERSHIP_NAMES} if keep_residuals else None
        )
        sq = np.zeros(3)
        mx = np.zeros(3)
        memberships = [arrays[name] for name in MEMBERSHIP_NAMES]
        for start in range(0, n, chunk):
            sl = slice(start, start + chunk)
            vals = _evaluate_chunk(probe, coef, arrays["x"][sl], arrays["y"][sl])
            for m, name in enumerate(MEMBERSHIP_NAMES):
                r = memberships[m][sl] - vals[:, m]
                sq[m] += r @ r
                mx[m] = max(mx[m], float(np.abs(r).max()))
                if residuals is not None:
                    residuals[name][sl] = r
            if report is not None:
                report("residuals", min(start + chunk, n), n)

        return FittedSurface(
            net,
            order_u,
            order_w,
            knots_u,
            knots_w,
            bbox=bbox,
            n_points=n,
            smoothing=lam,
            penalty=penalty,
            gcv=gcv,
            residuals=residuals,
            rms={
                name: float(np.sqrt(sq[m] / n))
                for m, name in enumerate(MEMBERSHIP_NAMES)
            },
            max_abs={name: float(mx[m]) for m, name in enumerate(MEMBERSHIP_NAMES)},
            unconstrained=unconstrained,
            active=active,
        )


def _support(knots, order, i):
    lo, hi = float(knots[order - 1]), float(knots[len(knots) - order])
    return max(float(knots[i]), lo), min(float(knots[i + order]), hi)
