"""Benchmark: curves, knot refinement and degree elevation, side by side with scipy.

Run from the repository root::

    .venv/bin/python benchmarks/curve_bench.py            # the targets of the performance issue
    .venv/bin/python benchmarks/curve_bench.py --quick    # smaller sizes while developing

One process, one BLAS thread, best of ``--repeat`` runs (CPU time; nblib and scipy alternate).  Printed:

* ``evaluate``: :meth:`nblib.NBSplineCurve.evaluate` of the five fields (x, y,
  truth, indeterminacy, falsity) of a curve with 1,000 control points, order 4,
  at 20,000 parameters, against ``scipy.interpolate.BSpline`` with the same
  knots and the five fields as its coefficient columns (one call), and the
  peak memory of the nblib call (tracemalloc) over the bytes of the output.
  Targets: time <= 3x scipy, peak <= 20x the output.  The derivative and a
  rational curve are shown too (scipy: the same BSpline's ``derivative``;
  rational: two BSplines, numerator and denominator).
* ``refine``: :meth:`NBSplineCurve.refine` with 1,000 / 2,000 (and 10^5) new
  knots; ``elevate``: :meth:`NBSplineCurve.elevate_degree` at 500 / 1,000 /
  2,000 control points.  Targets: doubling the size costs <= 2.5x; 10^5 new
  knots in under a second (the last row).  scipy has no knot insertion of many knots at once
  (``scipy.interpolate.insert`` is FITPACK's single-knot insert, one call per
  knot): its loop is shown as a reference where it is quick enough.
* every nblib result is checked against scipy (values of the refined and
  elevated curves at random parameters): the last column is the largest
  difference.

This is a measurement, not a test: nothing here fails on time.
"""

from __future__ import annotations

import argparse
import os
import time
import tracemalloc

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
from scipy.interpolate import BSpline, insert  # noqa: E402

from nblib import ControlPolygon, NBSplineCurve  # noqa: E402
from nblib.neutrosophic import FIELDS  # noqa: E402


def make_curve(n_ctrl, order, rational=False, seed=0):
    rng = np.random.default_rng(seed)
    poly = ControlPolygon(
        x=np.cumsum(rng.uniform(0.5, 1.5, n_ctrl)),
        y=rng.normal(0.0, 1.0, n_ctrl),
        truth=rng.uniform(0, 1, n_ctrl),
        indeterminacy=rng.uniform(0, 1, n_ctrl),
        falsity=rng.uniform(0, 1, n_ctrl),
    )
    knots = np.sort(
        np.concatenate(
            [np.zeros(order), rng.uniform(0, 1, n_ctrl - order), np.ones(order)]
        )
    )
    weights = rng.uniform(0.5, 2.0, n_ctrl) if rational else None
    return NBSplineCurve(poly, order, knots, weights)


def scipy_spline(curve):
    return BSpline(
        curve.knots, curve.polygon.as_array(), curve.order - 1, extrapolate=False
    )


def best(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        out = fn()
        times.append(time.process_time() - t0)
    return min(times), out


def best_pair(fn_a, fn_b, repeat):
    """Best times of two calls measured in alternation (a busy moment of the machine hits both)."""
    times_a, times_b = [], []
    for _ in range(repeat):
        t0 = time.process_time()
        out_a = fn_a()
        times_a.append(time.process_time() - t0)
        t0 = time.process_time()
        out_b = fn_b()
        times_b.append(time.process_time() - t0)
    return (min(times_a), out_a), (min(times_b), out_b)


def peak_bytes(fn):
    tracemalloc.start()
    try:
        out = fn()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return peak, out


def values_of(points):
    return np.stack([points[f] for f in FIELDS], axis=1)


def bench_evaluate(n_ctrl, n_params, order, repeat):
    print(
        f"\n## evaluate: {n_ctrl:,} control points, order {order}, {n_params:,} parameters, five fields"
    )
    print(
        f"{'case':<22}{'nblib s':>10}{'scipy s':>10}{'ratio':>8}{'peak/out':>10}{'max diff':>11}"
    )
    t = np.sort(np.random.default_rng(1).uniform(0, 1, n_params))
    for label, rational, derivative in (
        ("values", False, 0),
        ("1st derivative", False, 1),
        ("rational values", True, 0),
    ):
        curve = make_curve(n_ctrl, order, rational)
        if rational:
            w = curve.weights
            num = BSpline(curve.knots, curve.polygon.as_array() * w[:, None], order - 1)
            den = BSpline(curve.knots, w, order - 1)

            def ref(num=num, den=den):
                return num(t) / den(t)[:, None]
        else:
            spl = scipy_spline(curve)
            spl = spl.derivative(derivative) if derivative else spl

            def ref(spl=spl):
                return spl(t)

        (ours, got), (theirs, expected) = best_pair(
            lambda curve=curve, derivative=derivative: curve.evaluate(t, derivative),
            ref,
            repeat,
        )
        peak, _ = peak_bytes(
            lambda curve=curve, derivative=derivative: curve.evaluate(t, derivative)
        )
        out_bytes = 5 * n_params * 8
        diff = np.max(np.abs(values_of(got) - expected))
        print(
            f"{label:<22}{ours:>10.4f}{theirs:>10.4f}{ours / theirs:>8.2f}{peak / out_bytes:>10.1f}"
            f"{diff:>11.2e}"
        )


def check_same(curve, new, n=200):
    t = np.random.default_rng(2).uniform(*curve.range, n)
    return float(np.max(np.abs(values_of(new.evaluate(t)) - scipy_spline(curve)(t))))


def scipy_insert_loop(curve, values):
    tck = (curve.knots, curve.polygon.as_array().T.tolist(), curve.order - 1)
    for v in values:
        tck = insert(v, tck)
    return tck


def bench_refine(n_ctrl, sizes, order, repeat, scipy_upto, big=0):
    print(
        f"\n## refine: {n_ctrl:,} control points, order {order}, new knots inserted at once"
    )
    print(
        f"{'new knots':>10}{'nblib s':>10}{'x prev':>8}{'scipy loop s':>14}{'max diff':>11}"
    )
    curve = make_curve(n_ctrl, order)
    previous = None
    rng = np.random.default_rng(3)
    for size in sizes + ((big,) if big else ()):
        values = rng.uniform(0.0, 1.0, size)
        ours, new = best(lambda values=values: curve.refine(values), repeat)
        theirs = (
            best(lambda values=values: scipy_insert_loop(curve, values), 1)[0]
            if size <= scipy_upto
            else None
        )
        doubled = previous is not None and size == 2 * previous[0]
        ratio = f"{ours / previous[1]:8.2f}" if doubled else f"{'':>8}"
        ref = f"{theirs:14.4f}" if theirs is not None else f"{'-':>14}"
        print(f"{size:>10,}{ours:>10.4f}{ratio}{ref}{check_same(curve, new):>11.2e}")
        previous = (size, ours)


def bench_elevate(sizes, order, repeat):
    print(f"\n## elevate_degree: order {order} -> {order + 1}")
    print(f"{'control':>10}{'nblib s':>10}{'x prev':>8}{'max diff':>11}")
    previous = None
    for size in sizes:
        curve = make_curve(size, order)
        ours, new = best(lambda curve=curve: curve.elevate_degree(), repeat)
        ratio = f"{ours / previous:8.2f}" if previous else f"{'':>8}"
        print(f"{size:>10,}{ours:>10.4f}{ratio}{check_same(curve, new):>11.2e}")
        previous = ours


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--quick", action="store_true", help="smaller sizes (a development loop)"
    )
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument(
        "--big", type=int, default=100_000, help="the large refinement (0: skip)"
    )
    args = parser.parse_args()
    if args.quick:
        bench_evaluate(1000, 20_000, 4, max(args.repeat, 20))
        bench_refine(200, (1000, 2000), 4, args.repeat, 2000)
        bench_elevate((250, 500, 1000), 4, args.repeat)
        return
    bench_evaluate(1000, 20_000, 4, max(args.repeat, 20))
    bench_refine(
        200,
        (1000, 2000, 4000, 8000, 16_000, 32_000),
        4,
        args.repeat,
        4000,
        big=args.big,
    )
    bench_elevate((500, 1000, 2000, 4000, 8000, 16_000), 4, args.repeat)


if __name__ == "__main__":
    main()
