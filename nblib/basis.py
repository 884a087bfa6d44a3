r"""Numeric B-spline basis functions (Cox–de Boor), vectorised over parameters.

The paper's equations (10)–(11), corrected (see notebook 16, items 1–2)::

    N_{i,1}(t) = 1 if t_i <= t < t_{i+1} else 0
    N_{i,k}(t) = (t - t_i) / (t_{i+k-1} - t_i) * N_{i,k-1}(t)
               + (t_{i+k} - t) / (t_{i+k} - t_{i+1}) * N_{i+1,k-1}(t)

with every term whose denominator vanishes taken as 0 (the 0/0 := 0 rule).
At the right end of the parameter range the last non-empty span is closed,
so the basis sums to one on the whole closed range.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks
from ._kernels import basis_matrix_fast as _basis_matrix_fast
from ._kernels import check_in_range as _check_in_range
from ._kernels import find_spans_fast as _find_spans_fast
from ._kernels import nonzero_basis_fast as _nonzero_basis_fast
from ._kernels import range_fast as _range_fast
from .knots import KnotsLike, validate_knots_for_order

__all__ = ["basis_matrix", "find_spans", "support", "as_params", "nonzero_basis"]


def as_params(params: ArrayLike, name: str = "params") -> NDArray[np.float64]:
    """Parameters as a new 1-D float64 array (a scalar becomes length 1).

    Real numbers only: bools, complex numbers, strings and ``None`` are a
    ``TypeError`` naming ``name`` and the first bad entry.

    Examples
    --------
    >>> as_params(0.5).tolist()
    [0.5]
    >>> as_params([0.1, "0.5"], "u")
    Traceback (most recent call last):
    ...
    TypeError: u[1] = '0.5' is not a real number (str)
    """
    return _checks.reals(params, name, ndim=1, finite=False)


def find_spans(
    params: ArrayLike, knots: KnotsLike, order: int, name: str = "params"
) -> NDArray[np.intp]:
    """Index ``s`` of the knot span ``[t_s, t_{s+1})`` holding each parameter.

    The right end of the range belongs to the last non-empty span.  Knots,
    order and parameters are checked (parameters must lie in the range).

    Examples
    --------
    >>> find_spans([0.0, 0.25, 0.5, 1.0], [0, 0, 0, 0.5, 1, 1, 1], 3).tolist()
    [2, 2, 3, 3]
    """
    knots, order = validate_knots_for_order(knots, order)
    t = as_params(params, name)
    _check_in_range(t, knots, order, name)
    return _find_spans_fast(t, knots, order)


def basis_matrix(
    params: ArrayLike,
    knots: KnotsLike,
    order: int,
    derivative: int = 0,
    name: str = "params",
) -> NDArray[np.float64]:
    r"""Matrix of B-spline basis values (or derivatives) at the parameters.

    Entry ``[a, i]`` is :math:`N_{i,k}(t_a)` with ``k = order``; for
    ``derivative = d > 0`` it is the d-th derivative, from

    .. math:: N'_{i,k} = (k-1)\left(\frac{N_{i,k-1}}{t_{i+k-1}-t_i}
              - \frac{N_{i+1,k-1}}{t_{i+k}-t_{i+1}}\right)

    applied ``d`` times (0/0 := 0).  One pass per order over all points: no
    Python loop over parameters.

    Parameters
    ----------
    params : array_like, shape (n_params,)
        Parameters inside ``[knots[order-1], knots[-order]]``; anything outside
        is an error.
    knots : array_like, shape (n_ctrl + order,)
        Non-decreasing knot vector (validated).
    order : int
        Order of the basis (``degree = order - 1``).
    derivative : int, optional
        Derivative order ``0 <= derivative <= degree``; default 0.
    name : str, optional
        What the caller calls ``params`` (``"u"``, ``"w"``...), used in error messages.

    Returns
    -------
    numpy.ndarray, shape (n_params, n_ctrl)
        ``n_ctrl = len(knots) - order``.  Rows sum to 1 when ``derivative == 0``.

    Examples
    --------
    The example's u direction (order 4, four points) is the cubic Bernstein basis:

    >>> from nblib import clamped_knots
    >>> basis_matrix([0.5], clamped_knots(4, 4), 4).tolist()
    [[0.125, 0.375, 0.375, 0.125]]

    The NURBS Book's example (degree 2, u = 5/2):

    >>> N = basis_matrix([2.5], [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 3)
    >>> N[0, 2:5].tolist()
    [0.125, 0.75, 0.125]
    """
    knots, order = validate_knots_for_order(knots, order)
    derivative = _checks.integer(derivative, "derivative")
    if not 0 <= derivative <= order - 1:
        raise ValueError(
            f"derivative = {derivative}; expected 0 <= derivative <= degree = order - 1 = {order - 1}"
        )
    t = as_params(params, name)
    _check_in_range(t, knots, order, name)
    return _basis_matrix_fast(t, knots, order, derivative)


def support(knots: KnotsLike, order: int, i: int) -> tuple[float, float]:
    """Parameter interval where basis function ``i`` can be non-zero, clipped to the range.

    ``N_{i,order}`` vanishes outside ``[t_i, t_{i+order}]`` (local support):
    moving control point ``i`` only changes the surface there.

    Examples
    --------
    >>> support([0, 0, 0, 0.5, 1, 1, 1], 3, 0)
    (0.0, 0.5)
    >>> support([0, 0, 0, 0.5, 1, 1, 1], 3, 2)
    (0.0, 1.0)
    """
    t, order = validate_knots_for_order(knots, order)
    i = _checks.index(i, "i", t.size - order)
    lo, hi = _range_fast(t, order)
    return max(float(t[i]), lo), min(float(t[i + order]), hi)


def nonzero_basis(
    params: ArrayLike, knots: KnotsLike, order: int, name: str = "params"
) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    r"""Span-local basis values: the ``order`` functions that can be non-zero at each parameter.

    On the knot span ``[t_s, t_{s+1})`` only ``N_{s-order+1}, ..., N_s`` can
    be non-zero, so a row of :func:`basis_matrix` has at most ``order``
    non-zeros.  This returns just those: ``spans[a] = s`` and
    ``values[a, r] = N_{s - order + 1 + r, order}(t_a)``.  Memory and work are
    ``O(len(params) * order)`` instead of ``O(len(params) * n_ctrl)``, which
    is what scattered-data fitting with many points needs.  Computed with the
    triangular scheme of Piegl & Tiller, *The NURBS Book*, algorithm A2.2,
    vectorised over the parameters; the same spans as :func:`find_spans`
    (last span closed), the same values as :func:`basis_matrix`.

    Parameters
    ----------
    params : array_like, shape (n_params,)
        Parameters inside the parameter range (checked).
    knots : array_like, shape (n_ctrl + order,)
        Knot vector (validated).
    order : int
        Order of the basis (``degree = order - 1``).

    Returns
    -------
    spans : numpy.ndarray of int, shape (n_params,)
        Span index ``s`` of each parameter; the non-zero functions are
        ``s - order + 1 .. s``.
    values : numpy.ndarray, shape (n_params, order)
        Their values; each row sums to 1.

    Examples
    --------
    The NURBS Book's example (degree 2, u = 5/2):

    >>> spans, values = nonzero_basis([2.5], [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 3)
    >>> int(spans[0]), values[0].tolist()
    (4, [0.125, 0.75, 0.125])

    Scattering the values into a full row gives :func:`basis_matrix`:

    >>> import numpy as np
    >>> from nblib import clamped_knots
    >>> t = [0.0, 0.3, 1.0]
    >>> spans, values = nonzero_basis(t, clamped_knots(5, 3), 3)
    >>> dense = np.zeros((3, 5))
    >>> for a, s in enumerate(spans):
    ...     dense[a, s - 2 : s + 1] = values[a]
    >>> bool(np.allclose(dense, basis_matrix(t, clamped_knots(5, 3), 3)))
    True
    """
    knots, order = validate_knots_for_order(knots, order)
    t = as_params(params, name)
    _check_in_range(t, knots, order, name)
    return _nonzero_basis_fast(t, knots, order)
