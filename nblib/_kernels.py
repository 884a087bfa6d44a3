r"""Unchecked kernels of the B-spline basis: the library's fast path (private module).

The role of scipy's ``BSpline.construct_fast``: every function here takes
arrays that were **already checked** and does no validation at all --

* ``knots``: a float64 knot vector from :func:`nblib.knots.validate_knots`
  (or :func:`~nblib.knots.validate_knots_for_order`), length ``n_ctrl + order``;
* ``order``, ``derivative``: Python ints, ``1 <= order``,
  ``0 <= derivative < order``;
* ``t``: a 1-D float64 array of parameters inside the parameter range
  (:func:`check_in_range` is the one range check, and the only function
  here that raises).

Objects that validate their knots once at construction (surfaces, curves,
fits) evaluate through these; the public functions of :mod:`nblib.basis`
check their arguments and then call them.  Passing anything else gives
wrong numbers or numpy errors, never a clear message: use the public
functions unless the inputs come from the checks above.

Examples
--------
>>> import numpy as np
>>> from nblib.knots import validate_knots
>>> t = validate_knots([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 8, 3)   # the NURBS Book's example
>>> spans, values = nonzero_basis_fast(np.array([2.5]), t, 3)
>>> int(spans[0]), values[0].tolist()
(4, [0.125, 0.75, 0.125])
>>> basis_matrix_fast(np.array([2.5]), t, 3)[0, 2:5].tolist()
[0.125, 0.75, 0.125]
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np

from . import _checks

__all__ = [
    "range_fast",
    "check_in_range",
    "find_spans_fast",
    "basis_matrix_fast",
    "nonzero_basis_fast",
    "span_values",
    "span_value_chunks",
    "span_band",
]


def range_fast(t: np.ndarray, order: int) -> tuple[float, float]:
    """Parameter range of a checked float knot array (no validation)."""
    return float(t[order - 1]), float(t[t.size - order])


def check_in_range(t: np.ndarray, knots: np.ndarray, order: int, name: str) -> None:
    lo, hi = range_fast(knots, order)
    _checks.in_range(
        t, lo, hi, name, f" = [knots[{order - 1}], knots[{len(knots) - order}]]"
    )


def find_spans_fast(t: np.ndarray, knots: np.ndarray, order: int) -> np.ndarray:
    """:func:`nblib.basis.find_spans` on a checked float knot array and in-range float parameters (no checks)."""
    n_ctrl = knots.size - order
    spans = np.searchsorted(knots, t, side="right") - 1
    # close the last non-empty span: largest s <= n_ctrl - 1 with t_s < t_{s+1}
    last = n_ctrl - 1
    while knots[last] == knots[last + 1]:
        last -= 1
    return np.clip(spans, order - 1, last)


def _cox_de_boor(t, knots, order, stop_order):
    """Dense Cox–de Boor table: the basis matrix of every order up to ``order``.

    Returns a list ``B`` with ``B[q]`` of shape ``(len(t), len(knots) - q)``,
    ``q = 1 .. order`` (``B[0]`` unused), evaluated on the spans of ``order``.
    """
    spans = find_spans_fast(t, knots, order)
    n_all = knots.size - 1
    table = [None] * (order + 1)
    b = np.zeros((t.size, n_all))
    b[np.arange(t.size), spans] = 1.0
    table[1] = b
    for q in range(2, stop_order + 1):
        left_den = knots[q - 1 : q - 1 + n_all - q + 1] - knots[: n_all - q + 1]
        right_den = knots[q : q + n_all - q + 1] - knots[1 : n_all - q + 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            left = np.where(
                left_den > 0,
                (t[:, None] - knots[None, : n_all - q + 1]) / left_den,
                0.0,
            )
            right = np.where(
                right_den > 0,
                (knots[None, q : q + n_all - q + 1] - t[:, None]) / right_den,
                0.0,
            )
        b = left * b[:, :-1] + right * b[:, 1:]
        table[q] = b
    return table


def basis_matrix_fast(
    t: np.ndarray, knots: np.ndarray, order: int, derivative: int = 0
) -> np.ndarray:
    """:func:`nblib.basis.basis_matrix` on checked arrays: float64 knots from ``validate_knots``,
    float64 parameters inside the range, an int derivative order (no checks)."""
    table = _cox_de_boor(t, knots, order, order - derivative)
    b = table[order - derivative]
    for q in range(order - derivative + 1, order + 1):
        n_q = knots.size - q
        left_den = knots[q - 1 : q - 1 + n_q] - knots[:n_q]
        right_den = knots[q : q + n_q] - knots[1 : 1 + n_q]
        with np.errstate(divide="ignore", invalid="ignore"):
            left = np.where(left_den > 0, 1.0 / left_den, 0.0)
            right = np.where(right_den > 0, 1.0 / right_den, 0.0)
        b = (q - 1) * (b[:, :-1] * left - b[:, 1:] * right)
    return b


def nonzero_basis_fast(
    t: np.ndarray, knots: np.ndarray, order: int
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`nblib.basis.nonzero_basis` on checked arrays (no checks): ``(spans, values)``."""
    spans = find_spans_fast(t, knots, order)
    return spans, span_values(t, knots, spans, order)


_SPAN_CHUNK = (
    4096  # parameters per chunk of the large-input path (its arrays stay in L2)
)


def span_values(
    t: np.ndarray, knots: np.ndarray, spans: np.ndarray, order: int
) -> np.ndarray:
    """The loop of :func:`nblib.basis.nonzero_basis` on checked float arrays (no validation).

    Each column is a contiguous 1-D array (strided columns of a 2-D array were
    about twice as slow for a million parameters); same operations, same order,
    bitwise the same values.  More than ``2 * _SPAN_CHUNK`` parameters go
    through the same operations chunk by chunk into reused buffers
    (:func:`_span_values_chunked`): 20,000 parameters of order 4 in 0.9 ms
    instead of 2.1 ms CPU, bitwise equal.
    """
    if t.size > 2 * _SPAN_CHUNK:
        return _span_values_chunked(t, knots, spans, order)
    cols = [np.ones(t.size)]
    left: list[Any] = [None] * order  # entries 1 .. order - 1 are set below
    right: list[Any] = [None] * order
    for j in range(1, order):
        left[j] = t - knots[spans + 1 - j]
        right[j] = knots[spans + j] - t
        saved = np.zeros(t.size)
        for r in range(j):
            # right[r+1] + left[j-r] = t_{s+r+1} - t_{s+1-j+r} >= t_{s+1} - t_s > 0
            temp = cols[r] / (right[r + 1] + left[j - r])
            cols[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        cols.append(saved)
    return np.stack(cols, axis=1)


def _span_values_chunked(
    t: np.ndarray, knots: np.ndarray, spans: np.ndarray, order: int
) -> np.ndarray:
    """:func:`span_values` for many parameters, from :func:`span_value_chunks`."""
    out = np.empty((t.size, order))
    for c0, c1, cols in span_value_chunks(t, knots, spans, order, _SPAN_CHUNK):
        for r in range(order):
            out[c0:c1, r] = cols[r]
    return out


def span_value_chunks(
    t: np.ndarray, knots: np.ndarray, spans: np.ndarray, order: int, size: int
) -> Iterator[tuple[int, int, list[np.ndarray]]]:
    """:func:`span_values` chunk by chunk: ``(c0, c1, cols)`` with ``cols[r][a] = values[c0 + a, r]``.

    The same operations in the same order as :func:`span_values` (bitwise the
    same values), on ``size`` parameters at a time, written into buffers
    allocated once and reused: ``cols`` is overwritten by the next chunk, so a
    caller uses it before asking for the next one (it stays in cache).
    """
    n = t.size
    size = max(min(size, n), 1)
    left = [np.empty(size) for _ in range(order)]
    right = [np.empty(size) for _ in range(order)]
    cols = [np.empty(size) for _ in range(order)]
    saved, temp, den = np.empty(size), np.empty(size), np.empty(size)
    index = np.empty(size, dtype=spans.dtype)
    for c0 in range(0, n, size):
        c1 = min(c0 + size, n)
        m = c1 - c0
        tc, sc, ix = t[c0:c1], spans[c0:c1], index[:m]
        sv, tp, dn = saved[:m], temp[:m], den[:m]
        cols[0][:m] = 1.0
        for j in range(1, order):
            lj, rj = left[j][:m], right[j][:m]
            np.add(sc, 1 - j, out=ix)
            np.take(knots, ix, out=lj)
            np.subtract(tc, lj, out=lj)  # t - knots[spans + 1 - j]
            np.add(sc, j, out=ix)
            np.take(knots, ix, out=rj)
            np.subtract(rj, tc, out=rj)  # knots[spans + j] - t
            sv[...] = 0.0
            for r in range(j):
                cr = cols[r][:m]
                np.add(right[r + 1][:m], left[j - r][:m], out=dn)
                np.divide(cr, dn, out=tp)
                np.multiply(right[r + 1][:m], tp, out=cr)
                np.add(sv, cr, out=cr)  # saved + right[r + 1] * temp
                np.multiply(left[j - r][:m], tp, out=sv)
            cols[j][:m] = sv
        yield c0, c1, [col[:m] for col in cols]


def span_band(
    t: np.ndarray, knots: np.ndarray, spans: np.ndarray, order: int, derivative: int
) -> np.ndarray:
    """Band ``(len(t), order)`` of ``basis_matrix(t, knots, order, derivative)`` on ``spans``.

    Row ``a`` holds the columns ``spans[a] - order + 1 .. spans[a]`` of the dense
    matrix, bitwise (the other columns of a row are exactly zero).
    """
    dense = basis_matrix_fast(t, knots, order, derivative)
    cols = (spans - (order - 1))[:, None] + np.arange(order)
    return np.take_along_axis(dense, cols, axis=1)
