"""Benchmark: nblib.fit_surface and its bounded least-squares solve, few and many active bounds.

Run from the repository root::

    .venv/bin/python benchmarks/fit_bench.py                  # every case and solver (3-8 minutes)
    .venv/bin/python benchmarks/fit_bench.py --quick          # without the slow candidates (quadprog, HiGHS)
    .venv/bin/python benchmarks/fit_bench.py --memory         # also the 1 M-point memory check

Cases (cubic nets, three memberships each):

* ``1M 20x20 step``: 1,000,000 scattered points, a 20 x 20 net, a step in the
  data so that a few hundred bounds bind (the case the library first measured);
* ``nb13 30x22`` and ``nb13 40x30``: notebook 13's Salish Sea memberships
  (``nblib.load_topobathy`` + ``nblib.sea_memberships``, 10,920 grid points),
  smoothing chosen by GCV as in the notebook: most bounds bind;
* ``saturating 40x30``: the same grid's heights with a synthetic sea/land
  rule written here, saturating within 5 m (:func:`saturating_rule`): about
  3,000 active bounds.

For each case the script times, in one run with one BLAS thread (CPU time
of this process, the work done, and wall time, which other users of the
machine inflate; best of ``--repeat`` runs):

* the whole ``fit_surface`` call as the library does it;
* the whole call on the bvls path (the active-set step switched off);
* the bounded solves alone on the same normal equations, for every solver:
  the library's active-set method, scipy's bvls, bvls started from the
  active-set answer (what a bvls finish would add), and, when installed, DAQP,
  quadprog, HiGHS (``highspy``) and proxsuite.  Each result's objective is
  compared with bvls's and its KKT conditions are checked.

The target: the whole 40 x 30 fit of notebook 13's data at most 0.15 x the
time of bvls alone on its normal equations.  This is a measurement, not a
test: nothing here fails on time.
"""

from __future__ import annotations

import argparse
import os
import site
import time
import tracemalloc

import numpy as np

import nblib
import nblib.fit as fit_module
from nblib import ControlNet, NBSplineSurface, clamped_knots, greville

# ---------------------------------------------------------------- data


def make_data(n_points, n_net, order, seed=0, step=False):
    """Samples of a random valid net of the fitted size (so the fit must recover it).

    ``step=True`` adds a step of height 0.6 along ``x = 400`` (clipped to
    [0, 1]): least squares overshoots it and a few hundred bounds bind.
    """
    rng = np.random.default_rng(seed)
    x = rng.uniform(0.0, 1000.0, n_points)
    y = rng.uniform(0.0, 500.0, n_points)
    x[:2], y[:2] = (0.0, 1000.0), (0.0, 500.0)
    kx, ky = (
        clamped_knots(n_net, order, (0.0, 1000.0)),
        clamped_knots(n_net, order, (0.0, 500.0)),
    )
    gx, gy = greville(kx, order), greville(ky, order)
    P = {m: rng.uniform(0.0, 1.0, (n_net, n_net)) for m in nblib.MEMBERSHIP_NAMES}
    net = ControlNet(
        np.repeat(gx[:, None], n_net, 1), np.repeat(gy[None, :], n_net, 0), **P
    )
    ref = NBSplineSurface(net, order, order, kx, ky)
    values = {m: np.empty(n_points) for m in nblib.MEMBERSHIP_NAMES}
    for start in range(
        0, n_points, 100_000
    ):  # evaluate_at is dense in the net: do it in chunks
        v = ref.evaluate_at(x[start : start + 100_000], y[start : start + 100_000])
        for m in values:
            values[m][start : start + 100_000] = v[m]
    if step:
        jump = np.where(x > 400.0, 0.6, -0.6)
        for m, sign in zip(values, (1, -1, 1)):
            values[m] = np.clip(values[m] + sign * jump, 0.0, 1.0)
    return x, y, values, P


def salish_case():
    """Notebook 13's data: the Salish Sea grid and the library's sea rule, every grid point."""
    grid = nblib.load_topobathy()
    rule = nblib.sea_memberships(grid.height)
    x, y, _ = grid.samples()
    return x, y, [rule[name].ravel() for name in nblib.MEMBERSHIP_NAMES]


def saturating_rule(scale=5.0):
    """The Salish Sea heights with a rule that saturates within ``scale`` metres of 0 m:
    truth = depth / scale, falsity = height / scale, indeterminacy = 1 - |h| / scale, clipped to [0, 1]."""
    grid = nblib.load_topobathy()
    x, y, h = grid.samples()
    return (
        x,
        y,
        [
            np.clip(-h / scale, 0, 1),
            np.clip(1 - np.abs(h) / scale, 0, 1),
            np.clip(h / scale, 0, 1),
        ],
    )


def cases(quick_points):
    n = 200_000 if quick_points else 1_000_000
    x, y, values, _ = make_data(n, 20, 4, step=True)
    yield (
        f"{n // 1000}k 20x20 step" if quick_points else "1M 20x20 step",
        (x, y, list(values.values())),
        dict(n_ctrl=20, order=4, smoothing=0.0),
    )
    sea = salish_case()
    yield "nb13 30x22", sea, dict(n_ctrl=(30, 22), order=(4, 4), smoothing="gcv")
    yield "nb13 40x30", sea, dict(n_ctrl=(40, 30), order=(4, 4), smoothing="gcv")
    yield (
        "saturating 40x30",
        saturating_rule(),
        dict(n_ctrl=(40, 30), order=(4, 4), smoothing="gcv"),
    )


# ---------------------------------------------------------------- solvers on (H, b)


def solve_bvls(H, b, L, start):
    from scipy.optimize import lsq_linear

    return lsq_linear(
        L.T, np.linalg.solve(L, b), bounds=(0.0, 1.0), method="bvls", tol=1e-14
    ).x


def solve_active_set(H, b, L, start):
    c = fit_module._active_set_solve(H, b, start)
    return None if c is None else c


def solve_bvls_finish(H, b, L, start):
    """scipy's bvls core (private module) started from the active-set answer: a bvls finish alone."""
    from scipy.optimize._lsq.bvls import bvls

    guess = fit_module._active_set_solve(H, b, start)
    n = b.size
    return bvls(
        L.T, np.linalg.solve(L, b), guess, np.zeros(n), np.ones(n), 1e-14, None, 0
    ).x


def solve_daqp(H, b, L, start):
    import daqp

    n = b.size
    x, _, flag, _ = daqp.solve(
        H, -b, np.zeros((0, n)), np.ones(n), np.zeros(n), np.zeros(n, dtype=np.int32)
    )
    return np.asarray(x) if flag == 1 else None


def solve_quadprog(H, b, L, start):
    import quadprog

    n = b.size
    C = np.hstack([np.eye(n), -np.eye(n)])  # C^T c >= (0, -1)
    return quadprog.solve_qp(H, b, C, np.concatenate([np.zeros(n), -np.ones(n)]), 0)[0]


def solve_proxsuite(H, b, L, start):
    import proxsuite

    n = b.size
    qp = proxsuite.proxqp.dense.QP(n, 0, 0, True)
    qp.settings.eps_abs, qp.settings.eps_rel, qp.settings.max_iter = 1e-12, 0.0, 100_000
    qp.init(H, -b, None, None, None, None, None, np.zeros(n), np.ones(n))
    qp.solve()
    return np.array(qp.results.x)


def solve_highs(H, b, L, start):
    import highspy

    n = b.size
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n, 0
    lp.col_cost_, lp.col_lower_, lp.col_upper_ = -b, np.zeros(n), np.ones(n)
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_ = np.zeros(n + 1, dtype=np.int32)
    lower = np.tril(H)
    rows, cols = np.nonzero(lower.T)  # column-wise lower triangle
    hess = highspy.HighsHessian()
    hess.dim_, hess.format_ = n, highspy.HessianFormat.kTriangular
    hess.start_ = np.searchsorted(rows, np.arange(n + 1)).astype(np.int32)
    hess.index_ = cols.astype(np.int32)
    hess.value_ = lower.T[rows, cols]
    model = highspy.HighsModel()
    model.lp_, model.hessian_ = lp, hess
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("primal_feasibility_tolerance", 1e-10)
    h.setOptionValue("dual_feasibility_tolerance", 1e-10)
    h.passModel(model)
    h.run()
    return np.array(h.getSolution().col_value)


SOLVERS = {
    "active-set": (solve_active_set, None),
    "bvls": (solve_bvls, None),
    "bvls finish": (solve_bvls_finish, None),
    "DAQP": (solve_daqp, "daqp"),
    "quadprog": (solve_quadprog, "quadprog"),
    "HiGHS": (solve_highs, "highspy"),
    "proxsuite": (solve_proxsuite, "proxsuite"),
}
SLOW = ("quadprog", "HiGHS")


def objective(H, b, c):
    return 0.5 * c @ H @ c - b @ c


def kkt_violation(H, b, c):
    """Largest KKT violation relative to the gradient's size on the box (bounds within 1e-9 count as active)."""
    scale = np.abs(H).sum(axis=1).max() + np.abs(b).max()
    c = np.clip(c, 0.0, 1.0)
    g = H @ c - b
    lo, hi = c <= 1e-9, c >= 1.0 - 1e-9
    free = ~(lo | hi)
    return (
        max(
            np.abs(g[free]).max(initial=0.0),
            -g[lo].min(initial=0.0),
            g[hi].max(initial=0.0),
        )
        / scale
    )


# ---------------------------------------------------------------- timing


def capture_systems(data, kwargs):
    """Run the fit once, recording the bounded problems (H, b, L, start) it solves."""
    systems = []
    original = fit_module._bounded_solve

    def spy(H, b, L=None, start=None, **options):
        # the fit hands over a dense factor only when it made one (it factorises banded):
        # the bvls baseline gets the dense Cholesky factor, computed here, outside its time
        factor = np.linalg.cholesky(H) if L is None else L
        systems.append((H.copy(), b.copy(), factor, start.copy()))
        return original(H, b, L=L, start=start, **options)

    fit_module._bounded_solve = spy
    try:
        s = nblib.fit_surface(*data[:2], *data[2], progress=False, **kwargs)
    finally:
        fit_module._bounded_solve = original
    return s, systems


class Best:
    """Best wall and CPU time over repeated runs (CPU: this process, one BLAS thread, so the work done)."""

    def __init__(self):
        self.wall = self.cpu = np.inf

    def __enter__(self):
        self._t = (time.perf_counter(), time.process_time())
        return self

    def __exit__(self, *exc):
        self.wall = min(self.wall, time.perf_counter() - self._t[0])
        self.cpu = min(self.cpu, time.process_time() - self._t[1])


def time_fit(data, kwargs, repeat, bvls_path=False):
    original = fit_module._active_set_solve
    if bvls_path:
        fit_module._active_set_solve = lambda *a, **k: None
    best = Best()
    try:
        for _ in range(repeat):
            with best:
                s = nblib.fit_surface(*data[:2], *data[2], progress=False, **kwargs)
    finally:
        fit_module._active_set_solve = original
    return best, s


def time_solver(fn, systems, repeat):
    best, results = Best(), None
    with fit_module._small_dense_blas():
        for _ in range(repeat):
            with best:
                results = [fn(H, b, L, start) for H, b, L, start in systems]
    return best, results


def memory_check(points, net, order):
    x, y, values, _ = make_data(points, net, order)
    peaks = {}
    for n in (points // 4, points):  # slices are views: the inputs are not copied
        tracemalloc.start()
        nblib.fit_surface(
            x[:n],
            y[:n],
            values["truth"][:n],
            values["indeterminacy"][:n],
            values["falsity"][:n],
            n_ctrl=net,
            order=order,
            progress=False,
            keep_residuals=False,
        )
        peaks[n] = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
    print(
        "memory beyond the inputs (tracemalloc peak, keep_residuals=False): "
        + ", ".join(f"{n:,} points: {p / 1e6:.1f} MB" for n, p in peaks.items())
        + " -- flat in N, set by chunk_size"
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--repeat",
        type=int,
        default=3,
        help="best of this many runs for the fast timings",
    )
    parser.add_argument(
        "--quick", action="store_true", help="200,000 points and no quadprog/HiGHS"
    )
    parser.add_argument(
        "--memory", action="store_true", help="also the 1 M-point memory check"
    )
    parser.add_argument(
        "--site", help="an extra site directory holding the optional candidate solvers"
    )
    args = parser.parse_args()
    if args.site:
        site.addsitedir(args.site)
    available = {}
    for name, (fn, module) in SOLVERS.items():
        if args.quick and name in SLOW:
            continue
        try:
            if module:
                __import__(module)
            available[name] = fn
        except ImportError:
            print(f"{name}: not installed (pip install {module}), skipped")
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"one BLAS thread; load average {load:.1f} on {os.cpu_count()} cores\n")

    rows = []
    for label, data, kwargs in cases(args.quick):
        s, systems = capture_systems(data, kwargs)
        active = [s.active[m] for m in nblib.MEMBERSHIP_NAMES]
        new_fit, _ = time_fit(data, kwargs, args.repeat)
        old_fit, old = time_fit(data, kwargs, 1, bvls_path=True)
        same = max(
            float(
                np.abs(np.asarray(s.net.field(m)) - np.asarray(old.net.field(m))).max()
            )
            for m in nblib.MEMBERSHIP_NAMES
        )
        print(
            f"{label}: {s.n_points:,} points, net {s.net.shape[0]} x {s.net.shape[1]}, smoothing {s.smoothing:.2g}, "
            f"active bounds {'/'.join(map(str, active))} (T/I/F; {sum(active)} in all), "
            f"{len(systems)} bounded solves"
        )
        times, checks = {}, {}
        for name, fn in available.items():
            rep = 1 if name in ("bvls", "bvls finish") + SLOW else args.repeat
            t, results = time_solver(fn, systems, rep)
            times[name] = t
            checks[name] = results
        ref = checks["bvls"]
        for name, results in checks.items():
            if any(r is None for r in results):
                note = (
                    "no certified result (would fall back to bvls)"
                    if name == "active-set"
                    else "failed"
                )
            else:
                rel = max(
                    abs(
                        objective(H, b, np.clip(c, 0, 1))
                        - objective(H, b, np.clip(r, 0, 1))
                    )
                    / abs(objective(H, b, np.clip(r, 0, 1)))
                    for (H, b, _, _), c, r in zip(systems, results, ref)
                )
                kkt = max(
                    kkt_violation(H, b, c) for (H, b, _, _), c in zip(systems, results)
                )
                note = f"objective vs bvls {rel:.0e} relative, KKT violation {kkt:.0e}"
            t, t_ref = times[name], times["bvls"]
            print(
                f"    {name:12s} {t.cpu:7.3f} s CPU {t.wall:7.3f} s wall  "
                f"{t.cpu / t_ref.cpu:6.3f} x bvls   {note}"
            )
        ratio = new_fit.cpu / times["bvls"].cpu
        print(
            f"    whole fit: {new_fit.cpu:.3f} s CPU, {new_fit.wall:.3f} s wall ({ratio:.3f} x bvls alone, CPU; "
            f"{new_fit.wall / times['bvls'].wall:.3f} x wall); on the bvls path {old_fit.cpu:.3f} s CPU "
            f"(max |control difference| {same:.1e})\n"
        )
        rows.append(
            (label, sum(active), old_fit, new_fit, times["bvls"], times["active-set"])
        )

    print(
        "CPU seconds (wall in brackets); the ratio is the whole fit now over bvls alone on its normal equations"
    )
    print(
        f"{'case':18s} {'active':>6s} {'fit, bvls path':>17s} {'fit, now':>15s} {'bvls alone':>17s} "
        f"{'active-set':>15s} {'ratio':>6s}"
    )
    for label, act, old_fit, new_fit, bv, aset in rows:
        cells = [f"{t.cpu:7.3f} ({t.wall:6.2f})" for t in (old_fit, new_fit, bv, aset)]
        print(
            f"{label:18s} {act:6d} {cells[0]:>17s} {cells[1]:>15s} {cells[2]:>17s} {cells[3]:>15s} "
            f"{new_fit.cpu / bv.cpu:6.3f}"
        )
    row = next(r for r in rows if r[0] == "nb13 40x30")
    target = row[3].cpu / row[4].cpu
    print(
        f"target: whole nb13 40x30 fit <= 0.15 x bvls alone -> {target:.3f} x (CPU), "
        f"{row[3].wall / row[4].wall:.3f} x (wall): {'met' if target <= 0.15 else 'not met'}"
    )
    if args.memory:
        memory_check(1_000_000, 20, 4)


if __name__ == "__main__":
    main()
