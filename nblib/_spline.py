r"""The kernel of curves and surfaces: shared checks and the fast, span-local algorithms (private).

Checked helpers (they raise the library's one error per bad input):

``weights(weights, shape)``
    positive finite weights as a frozen float array, or ``None`` when they
    are all equal (equal weights cancel); a ratio smallest/largest below the
    smallest normal float is refused (it would underflow to a zero weight
    once the weights are scaled by the largest, which evaluation does).
``check_finite(values, where, reason)``
    one ``ValueError`` naming the field whose values overflowed the float range.
``params(values, name, lo, hi)``
    parameters as a new float array inside ``[lo, hi]``; the message names a
    scalar as ``name`` and an entry of a sequence as ``name[a]``.

Unchecked fast path (the arguments were checked by the caller; the idea of
scipy's ``BSpline.construct_fast``):

``evaluate(t, knots, order, control)``
    ``sum_i N_i(t) P_i`` from the ``order`` basis functions that are non-zero
    on each parameter's span, for every column of ``control`` at once:
    ``O(len(t) * order**2)`` work and memory ``O(len(t) * (order + d))``,
    never the dense ``len(t) x n_ctrl`` basis matrix.
``derivative_control(knots, order, control, d)``
    knots, order and control values of the ``d``-th derivative (the
    hodograph taken ``d`` times).
``blossom_control(knots, degree, control, new_knots, new_degree)``
    the control values of the same spline on a finer knot vector and/or a
    higher degree, all at once: knot refinement (Oslo algorithm) and degree
    elevation without a loop over knots.

The blossom form
----------------
A spline of degree ``p`` on knots ``t`` with control values ``P`` has, on a
finer knot vector ``tau`` of degree ``q >= p`` that still contains it (each
knot of ``t`` with at least ``q - p`` more copies), the control values

.. math:: Q_j = \mathcal{B}_q(\tau_{j+1}, \dots, \tau_{j+q}),

the degree-``q`` blossom of the polynomial piece on a span
``[t_mu, t_{mu+1})`` that holds ``tau_j`` (de Boor--Fix; Lyche & Mørken,
*Spline Methods*, ch. 4; for ``q = p`` this is the Oslo algorithm).  The
degree-``q`` blossom of a degree-``p`` piece is the average of its
degree-``p`` blossom over the ``C(q, p)`` choices of ``p`` of the ``q``
arguments; each degree-``p`` blossom is de Boor's scheme with one argument
per level.  The sum over the choices is accumulated level by level (each
level is linear in the one below), so the cost is ``q * p`` vectorised
corner cuts for all ``j`` together.  The knots must be clamped (the caller
pads them with zero control values).
"""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction
from math import comb
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from . import _checks
from ._frozen import readonly
from ._kernels import find_spans_fast, span_value_chunks
from .neutrosophic import FIELDS

__all__ = [
    "weights",
    "params",
    "check_finite",
    "evaluate",
    "derivative_control",
    "blossom_control",
    "scale_exponent",
    "TINY",
]

TINY = np.finfo(float).tiny
_HUGE = 1e300  # control values beyond this are scaled by a power of two before the arithmetic


def weights(weights: ArrayLike | None, shape: tuple[int, ...]) -> np.ndarray | None:
    """Checked positive weights of this ``shape`` (frozen), or ``None`` if all equal.

    The checks are :func:`nblib._checks.weights` (finite, ``> 0``, a ratio
    smallest/largest a float can carry); equal weights cancel in the
    quotient, so they give exactly the B-spline and are returned as ``None``.
    """
    if weights is None:
        return None
    arr = _checks.weights(weights, "weights", shape=shape)
    if np.all(arr == arr.flat[0]):
        return None
    return readonly(arr)


def params(values: ArrayLike, name: str, lo: float, hi: float) -> np.ndarray:
    """Parameters as a new 1-D float array inside ``[lo, hi]`` (NaN refused)."""
    scalar = np.ndim(values) == 0 and not isinstance(values, (str, bytes))
    t = _checks.reals(values, name, ndim=1, finite=False)
    _checks.in_range(t, lo, hi, name, scalar=scalar)
    return t


def check_finite(values: Iterable[np.ndarray], where: str, reason: str) -> None:
    """Finite control values must give finite results: raise (naming the field) instead of returning inf/NaN.

    ``values`` holds one array per field in the order of ``FIELDS``; ``reason``
    ends the message (what is too large, what to rescale).
    """
    for name, arr in zip(FIELDS, values):
        if not np.isfinite(arr).all():
            raise ValueError(
                f"{where}: the {name} values overflow the float range ({reason}"
            )


# -- span-local evaluation -------------------------------------------------------------
_EVAL_CHUNK = 4096  # parameters per chunk: every temporary stays small (heap, in cache)


def evaluate(
    t: np.ndarray, knots: np.ndarray, order: int, control: np.ndarray
) -> np.ndarray:
    """``(d, len(t))`` values ``sum_i N_i(t) control[i, c]`` (unchecked fast path).

    ``knots`` is a checked float array, ``t`` float parameters inside the
    range, ``control`` a float array ``(n_ctrl, d)``.  ``_EVAL_CHUNK``
    parameters at a time: the basis values of a chunk
    (:func:`nblib._kernels.span_value_chunks`, reused buffers) are summed
    with the control values while they are in cache, and no temporary is
    whole-length (those are fresh pages from glibc beyond 128 KiB).  1,000
    control points at 20,000 parameters, five fields: 7.7 ms median CPU
    before (whole-length temporaries), 3.1 ms now, scipy's ``BSpline`` 1.6 ms
    in the same run (loaded machine, fresh memory); the same values bit for bit.
    """
    columns = np.ascontiguousarray(
        control.T
    )  # (d, n_ctrl): each field's row is contiguous
    out = np.empty((columns.shape[0], t.size))
    size = max(min(_EVAL_CHUNK, t.size), 1)
    term = np.empty((columns.shape[0], size))
    spans = find_spans_fast(t, knots, order)
    first = spans - (order - 1)
    for c0, c1, cols in span_value_chunks(t, knots, spans, order, size):
        # cols[r] = N_{s-order+1+r}(t) on this chunk, used while it is in cache
        fc, block, tb = first[c0:c1], out[:, c0:c1], term[:, : c1 - c0]
        # the indices are in range: mode="clip" skips the raise path
        np.take(columns, fc, axis=1, mode="clip", out=tb)
        np.multiply(tb, cols[0], out=block)
        for r in range(1, order):
            np.take(columns, fc + r, axis=1, mode="clip", out=tb)
            tb *= cols[r]
            block += tb
    return out


def scale_exponent(control: np.ndarray) -> int:
    """``e`` such that ``ldexp(control, -e)`` has ``max |.| <= 1`` when ``max |control| > 1e300``, else 0.

    Scaling by a power of two is exact; it keeps sums and differences of
    control values near the largest float from overflowing on the way to a
    result that is itself representable.
    """
    top = float(np.max(np.abs(control), initial=0.0))
    return int(np.frexp(top)[1]) if top > _HUGE else 0


def derivative_control(
    knots: np.ndarray, order: int, control: np.ndarray, d: int
) -> tuple[np.ndarray, int, np.ndarray]:
    """``(knots, order, control)`` of the ``d``-th derivative (float arrays, unchecked).

    One step: ``Q_i = (k-1) (P_{i+1} - P_i) / (t_{i+k} - t_{i+1})`` on
    ``t[1:-1]`` with order ``k - 1``; a term whose knot gap is zero belongs to
    a basis function that vanishes everywhere, so its value is 0.
    """
    for _ in range(d):
        gaps = knots[order:-1] - knots[1 : knots.size - order]
        diff = np.diff(control, axis=0)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            q = np.where(
                (gaps > 0)[:, None],
                (order - 1) * diff / np.where(gaps > 0, gaps, 1.0)[:, None],
                0.0,
            )
        knots, order, control = knots[1:-1], order - 1, q
    return knots, order, control


# -- refinement and elevation, all knots at once -----------------------------------------
def blossom_control(
    knots: np.ndarray,
    degree: int,
    control: np.ndarray,
    new_knots: np.ndarray,
    new_degree: int,
) -> np.ndarray:
    """Control values on ``new_knots`` of degree ``new_degree`` (unchecked; clamped knots).

    ``knots`` and ``new_knots`` are float arrays or object arrays of
    Fractions (then the arithmetic is exact); ``control`` is ``(n_ctrl, d)``
    of the same kind.  ``new_knots`` must contain every knot of ``knots``
    with at least ``new_degree - degree`` more copies.
    """
    p, q = degree, new_degree
    exact = control.dtype == object
    n_new = len(new_knots) - q - 1
    tau = new_knots
    # the span [t_mu, t_{mu+1}) of tau_j: non-empty and a span of the control points
    mu = np.searchsorted(knots, tau[:n_new], side="right") - 1
    n_ctrl = control.shape[0]
    last = n_ctrl - 1
    while not knots[last] < knots[last + 1]:
        last -= 1
    mu = np.clip(mu, p, last)
    j = np.arange(n_new)
    # blocks of new control points: the work is per point, so the temporaries stay a
    # block long and in cache (refine 32,000 knots 38 -> 27 ms, elevate 2,000 points 6.5 -> 3.7 ms)
    blocks = [
        _blossom_rows(knots, p, q, control, tau, mu[a:b], j[a:b])
        for a, b in _row_blocks(n_new, _BLOSSOM_BLOCK)
    ]
    out = blocks[0] if len(blocks) == 1 else np.concatenate(blocks)
    count = comb(q, p)
    if count != 1:
        out = out * Fraction(1, count) if exact else out / count
    return out


_BLOSSOM_BLOCK = 1024  # new control points per block (measured: 512-1024 best, 4096 and up superlinear)


def _row_blocks(n, size):
    """``(a, b)`` slices of ``range(n)`` of at most ``size`` (one empty block for ``n = 0``)."""
    if n == 0:
        return [(0, 0)]
    return [(a, min(a + size, n)) for a in range(0, n, size)]


def _blossom_rows(knots, p, q, control, tau, mu, j):
    """The degree-``q`` blossoms of :func:`blossom_control` for the new control points ``j``
    (their spans ``mu``), before the division by ``C(q, p)``."""
    # level 0: the order points P_{mu-p} .. P_mu, shape (n_new, p + 1, d)
    levels: list[Any] = [control[(mu - p)[:, None] + np.arange(p + 1)]] + [None] * p
    lo: list[Any] = [None] + [
        knots[(mu - p + r)[:, None] + np.arange(p + 1 - r)][:, :, None]
        for r in range(1, p + 1)
    ]
    hi: list[Any] = [None] + [
        knots[(mu + 1)[:, None] + np.arange(p + 1 - r)][:, :, None]
        for r in range(1, p + 1)
    ]
    width: list[Any] = [None] + [hi[r] - lo[r] for r in range(1, p + 1)]
    # the arguments tau_{j+q} .. tau_{j+1}: the farthest goes to the widest level (Oslo's order,
    # whose ratios stay in [0, 1] for knot insertion)
    for done, k in enumerate(range(q, 0, -1)):
        u = tau[j + k][:, None, None]
        remaining = k - 1  # arguments still to come
        for r in range(min(done + 1, p), 0, -1):
            if levels[r - 1] is None or r + remaining < p:
                continue
            prev = levels[r - 1]
            step = ((hi[r] - u) * prev[:, :-1] + (u - lo[r]) * prev[:, 1:]) / width[r]
            levels[r] = step if levels[r] is None else levels[r] + step
    return levels[p][:, 0]
