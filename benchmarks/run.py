#!/usr/bin/env python
"""nblib benchmarks: every target of issue 20 measured side by side in one run.

Sections (``--only`` picks some):

grid        grid evaluation of all five fields (x, y, truth, indeterminacy,
            falsity) of the paper's 4x4 net (orders 4x3) and of 16x16 and
            64x64 cubic nets on G x G parameters, against the memory floor
            (allocating and filling five G x G arrays), the dense numpy
            definition N @ P @ M.T, scipy BSpline.design_matrix + dense
            products, scipy NdBSpline, scipy bisplev, a per-point Python loop
            and geomdl (the last two at G = 200 only); target: nblib within
            1.5x of the design_matrix path at G = 200, ahead of it at G >= 1000
symbolic    nblib.symbolic_basis against sympy.bspline_basis_set (polynomials
            checked identical), and the example's exact surface polynomials
agreement   span-local lambdified basis (nblib.lambdify_basis) against the
            numeric evaluation, and the expanded global power form for contrast
fit         fit_bench.py's notebook-13 cases (30x22, 40x30) and its saturating
            rule (40x30): the whole fit_surface call against scipy's bvls alone
            on the same normal equations (target <= 0.15x), the active-set
            optimum against bvls's (objective, KKT)
curves      curve_bench.py's cases: NBSplineCurve.evaluate against scipy
            BSpline (<= 3x) and its peak memory (<= 20x the output); refine and
            elevate_degree when the size doubles (<= 2.5x); 10^5 new knots (< 1 s)
sea         peak memory of nblib.sea_memberships in grid-sized arrays
interaction benchmarks/interaction.py --all in a subprocess (real JupyterLab,
            headless Chromium): every explorer's control -> painted frame
            (<= 300 ms median; the worked example <= 150 ms and <= 0.5x the
            PNG path); ``widget`` is an alias
nbval       (only with --nbval) the notebook collection under pytest --nbval-lax

Every issue-20 target is one row of the "Issue 20 targets" table: the goal,
the number issue 20 quoted (before), this run's measurement, met or not, and
os.getloadavg()[0] when that measurement started (2 shared cores: the ratios
against a baseline measured in the same run are what count).

Timing: median of repeats, interleaved (each round runs every method once, so
a busy moment on a shared machine hits all of them), BLAS pinned to one
thread, CPU time of this process by default (``--clock wall`` for wall time).
Large arrays are given fresh memory on every call by default, as on a first
call (``--memory reused`` recycles them instead, as glibc does after a few
calls); the grid table also reports nblib against the floor in the other
regime, so both are on record.

Writes bench-out/latest.md and latest.png (``--out``: the rules of
``nblib._outdir``, checked before the run: a folder of the user's is refused,
never written into), and the same table to benchmarks/RESULTS.md and the plot
to benchmarks/RESULTS.png (committed).
"""

from __future__ import annotations

import argparse
import os
import sys

TOOL = "benchmarks/run.py"  # the name in its --out folder's marker (nblib._outdir)
SECTIONS = ("grid", "symbolic", "agreement", "fit", "curves", "sea", "interaction")
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def _parse_args(argv=None):
    p = argparse.ArgumentParser(
        description=(__doc__ or "").split("\n\n")[0],
        epilog="Default run: all sections except nbval, about 10-20 minutes on 2 shared cores.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--only",
        default=",".join(SECTIONS),
        help=f"comma-separated sections, from {SECTIONS}",
    )
    p.add_argument(
        "--quick",
        action="store_true",
        help="small configuration for development (G up to 400)",
    )
    p.add_argument(
        "--grid-sizes",
        default=None,
        help="comma-separated G values (default 200,1000,2000)",
    )
    p.add_argument(
        "--repeats", type=int, default=7, help="repeats of the fast methods (default 7)"
    )
    p.add_argument(
        "--full", action="store_true", help="also run the slow references at every G"
    )
    p.add_argument(
        "--clock",
        choices=("cpu", "wall"),
        default="cpu",
        help="process CPU time or wall time",
    )
    p.add_argument(
        "--memory",
        choices=("fresh", "reused"),
        default="fresh",
        help="large arrays on fresh pages each call (default) or recycled heap memory",
    )
    p.add_argument(
        "--nbval",
        action="store_true",
        help="also time the notebooks under nbval (slow)",
    )
    p.add_argument(
        "--fit-site",
        default=None,
        help="an extra site directory with fit_bench's optional candidate solvers (not needed for the targets)",
    )
    p.add_argument(
        "--interaction-steps",
        type=int,
        default=4,
        help="steps per explorer for benchmarks/interaction.py --all (default 4)",
    )
    p.add_argument(
        "--interaction-timeout",
        type=int,
        default=1500,
        help="seconds before the JupyterLab run is given up (default 1500)",
    )
    p.add_argument(
        "--out",
        default=os.path.join(ROOT, "bench-out"),
        help="folder for latest.md/png and the interaction and nbval logs (default bench-out/); "
        "replaced as a whole at the end, and only when new, empty or this tool's earlier output",
    )
    p.add_argument(
        "--no-commit-copy",
        action="store_true",
        help="do not write benchmarks/RESULTS.md and RESULTS.png",
    )
    p.add_argument(
        "--keep-openblas-env",
        action="store_true",
        help="keep OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE if set (default: rerun without them)",
    )
    return p.parse_args(argv)


ARGS = _parse_args() if __name__ == "__main__" else None

# --- environment: before numpy is imported --------------------------------------------
if __name__ == "__main__":
    # OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE (set on some machines for old OpenBLAS builds) slow a
    # current numpy down; for benchmarking, rerun this command alone without both of them.
    _ob = [v for v in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE") if v in os.environ]
    if _ob and not ARGS.keep_openblas_env:
        env = {
            k: v
            for k, v in os.environ.items()
            if k not in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")
        }
        env["NBLIB_BENCH_UNSET"] = ",".join(f"{k}={os.environ[k]}" for k in _ob)
        print(
            f"note: rerunning without {', '.join(_ob)} (see --keep-openblas-env)",
            flush=True,
        )
        os.execve(sys.executable, [sys.executable, *sys.argv], env)
    for var in (
        "OPENBLAS_NUM_THREADS",
        "OMP_NUM_THREADS",
        "MKL_NUM_THREADS",
        "BLIS_NUM_THREADS",
    ):
        os.environ[var] = "1"
    os.environ.setdefault("MPLBACKEND", "Agg")
    sys.path.insert(0, ROOT)

import ctypes  # noqa: E402
import gc  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

try:  # pin BLAS for real (env vars are the fallback)
    from threadpoolctl import threadpool_info, threadpool_limits

    _LIMITS = threadpool_limits(1)
except ImportError:  # pragma: no cover
    threadpool_info = None

import nblib  # noqa: E402
from nblib import (  # noqa: E402
    ControlNet,
    NBSplineSurface,
    _outdir,  # the output-folder rules every nblib tool follows
    basis_matrix,
    paper_example,
    tensor_product,
)

FIELDS = ("x", "y", "truth", "indeterminacy", "falsity")
OUTPUTS = (
    "latest.md",
    "latest.png",
    "interaction.json",
    "interaction.log",
    "nbval.log",
)
STAGING = ""  # this run's private folder (main): every file is made there, then put in place as --out

# --- allocator regime -----------------------------------------------------------------
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3


def set_memory_regime(kind):
    """Make large-array allocation deterministic (glibc): fresh pages or recycled heap.

    glibc's default switches between the two depending on history (its mmap
    threshold grows after the first free), which makes timings of calls that
    allocate tens of MB bimodal.  Returns False if mallopt is not available.
    """
    try:
        libc = ctypes.CDLL("libc.so.6")
    except OSError:
        return False
    if (
        kind == "fresh"
    ):  # glibc's initial threshold, kept fixed: every array >= 128 KiB is new memory
        ok = libc.mallopt(_M_MMAP_THRESHOLD, 1 << 17)
    else:  # up to 32 MiB from the heap, never given back: memory recycled between calls
        ok = libc.mallopt(_M_MMAP_THRESHOLD, 1 << 25) and libc.mallopt(
            _M_TRIM_THRESHOLD, 1 << 30
        )
    return bool(ok)


# --- timing ---------------------------------------------------------------------------
def clock():
    return time.process_time() if ARGS.clock == "cpu" else time.perf_counter()


def timed(fn):
    gc.collect()
    t0 = clock()
    result = fn()
    return clock() - t0, result


def interleaved(methods, repeats, checks=None):
    """Median seconds of each method, running every method once per round.

    ``methods``: {name: (fn, n_repeats)}; a method with fewer repeats runs in
    the first rounds only.  Returns ({name: median}, {name: n}, {name: last result}).
    """
    times = {k: [] for k in methods}
    last = {}
    for r in range(max(n for _, n in methods.values())):
        for name, (fn, n) in methods.items():
            if r < n:
                dt, res = timed(fn)
                times[name].append(dt)
                if r == 0:
                    last[name] = res
                del res
    med = {k: statistics.median(v) for k, v in times.items() if v}
    return med, {k: len(v) for k, v in times.items()}, last


def fmt_ms(sec):
    ms = sec * 1e3
    if ms >= 1000:
        return f"{ms / 1e3:.2f} s"
    if ms >= 100:
        return f"{ms:.0f} ms"
    if ms >= 10:
        return f"{ms:.1f} ms"
    return f"{ms:.2f} ms"


# --- nets -----------------------------------------------------------------------------
def cubic_net(n, seed):
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(-16, 16, n), np.linspace(16, -16, n), indexing="ij")
    return ControlNet(x, y, *(np.round(rng.uniform(0, 1, (n, n)), 2) for _ in range(3)))


def surfaces():
    return [
        ("paper 4x4 (orders 4x3)", NBSplineSurface(paper_example(), 4, 3)),
        ("16x16 cubic", NBSplineSurface(cubic_net(16, 16), 4, 4)),
        ("64x64 cubic", NBSplineSurface(cubic_net(64, 64), 4, 4)),
    ]


# --- grid evaluation methods ----------------------------------------------------------
def method_floor(G):
    return lambda: [np.full((G, G), 1.0) for _ in FIELDS]


def method_nblib(s, u, w):
    def run():
        g = s.evaluate(u, w)
        return [g[f] for f in FIELDS]

    return run


def method_dense(s, u, w):
    """The definition, as nblib computed it before: dense basis matrices, N @ P @ M.T per field."""

    def run():
        N = basis_matrix(u, s.knots_u, s.order_u)
        M = basis_matrix(w, s.knots_w, s.order_w)
        return [tensor_product(N, np.asarray(s.net.field(f)), M) for f in FIELDS]

    return run


def method_scipy_dm(s, u, w):
    from scipy.interpolate import BSpline

    P = [np.asarray(s.net.field(f)) for f in FIELDS]

    def run():
        N = BSpline.design_matrix(u, s.knots_u, s.order_u - 1).toarray()
        M = BSpline.design_matrix(w, s.knots_w, s.order_w - 1).toarray()
        return [N @ p @ M.T for p in P]

    return run


def method_ndbspline(s, u, w):
    from scipy.interpolate import NdBSpline

    c = np.stack(
        [np.asarray(s.net.field(f)) for f in FIELDS], axis=-1
    )  # all fields in one spline
    spline = NdBSpline((s.knots_u, s.knots_w), c, (s.order_u - 1, s.order_w - 1))

    def run():
        uu, ww = np.meshgrid(u, w, indexing="ij")
        vals = spline(np.stack([uu.ravel(), ww.ravel()], axis=-1)).reshape(
            u.size, w.size, len(FIELDS)
        )
        return [vals[..., k] for k in range(len(FIELDS))]

    return run


def method_bisplev(s, u, w):
    from scipy.interpolate import bisplev

    tcks = [
        (
            s.knots_u,
            s.knots_w,
            np.asarray(s.net.field(f)).ravel(),
            s.order_u - 1,
            s.order_w - 1,
        )
        for f in FIELDS
    ]
    return lambda: [bisplev(u, w, tck) for tck in tcks]


def _py_span(t, x, order, n_ctrl):
    s = order - 1
    while s < n_ctrl - 1 and not (t[s] <= x < t[s + 1]):
        s += 1
    while t[s] == t[s + 1]:  # right end: last non-empty span
        s -= 1
    return s


def _py_basis(t, s, x, order):
    """NURBS Book A2.2 in plain Python."""
    values, left, right = [1.0] + [0.0] * (order - 1), [0.0] * order, [0.0] * order
    for j in range(1, order):
        left[j], right[j] = x - t[s + 1 - j], t[s + j] - x
        saved = 0.0
        for r in range(j):
            temp = values[r] / (right[r + 1] + left[j - r])
            values[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        values[j] = saved
    return values


def method_naive(s, u, w):
    """A per-point loop in plain Python: span search, local basis, the order_u x order_w sum."""
    tu, tw = s.knots_u.tolist(), s.knots_w.tolist()
    ku, kw = s.order_u, s.order_w
    nu, nw = s.net.shape
    P = [np.asarray(s.net.field(f)).tolist() for f in FIELDS]

    def run():
        out = [np.empty((u.size, w.size)) for _ in FIELDS]
        wb = []
        for wv in w.tolist():
            sw = _py_span(tw, wv, kw, nw)
            wb.append((sw - kw + 1, _py_basis(tw, sw, wv, kw)))
        for a, uv in enumerate(u.tolist()):
            su = _py_span(tu, uv, ku, nu)
            i0, Nv = su - ku + 1, _py_basis(tu, su, uv, ku)
            for b, (j0, Mv) in enumerate(wb):
                for f in range(len(FIELDS)):
                    Pf = P[f]
                    acc = 0.0
                    for r in range(ku):
                        row = Pf[i0 + r]
                        acc += Nv[r] * sum(row[j0 + q] * Mv[q] for q in range(kw))
                    out[f][a, b] = acc
        return out

    return run


def method_geomdl(s, u, w):
    from geomdl import BSpline

    n_u, n_w = s.net.shape
    surf = BSpline.Surface()
    surf.degree_u, surf.degree_v = s.order_u - 1, s.order_w - 1
    surf.set_ctrlpts(
        [
            [float(s.net.field(f)[i, j]) for f in FIELDS]
            for i in range(n_u)
            for j in range(n_w)
        ],
        n_u,
        n_w,
    )
    surf.knotvector_u, surf.knotvector_v = s.knots_u.tolist(), s.knots_w.tolist()
    surf.sample_size_u, surf.sample_size_v = (
        u.size,
        w.size,
    )  # equally spaced over [0, 1], like u and w

    def run():
        surf.reset(evalpts=True)
        vals = np.asarray(surf.evalpts).reshape(u.size, w.size, len(FIELDS))
        return [vals[..., k] for k in range(len(FIELDS))]

    return run


def _have(module):
    try:
        __import__(module)
        return True
    except ImportError:
        return False


def bench_grid(report):
    sizes = (
        [int(v) for v in ARGS.grid_sizes.split(",")]
        if ARGS.grid_sizes
        else ([200, 400] if ARGS.quick else [200, 1000, 2000])
    )
    R = 3 if ARGS.quick else ARGS.repeats
    have_geomdl = _have("geomdl")
    rows, plot_rows = [], []
    regime_rows = []
    for name, s in surfaces():
        for G in sizes:
            u, w = np.linspace(0, 1, G), np.linspace(0, 1, G)
            small = G <= 200
            slow_ok = ARGS.full or G <= 1000
            methods = {
                "floor": (method_floor(G), R),
                "nblib": (method_nblib(s, u, w), R),
                "dense": (method_dense(s, u, w), R),
                "scipy_dm": (method_scipy_dm(s, u, w), R),
                "bisplev": (method_bisplev(s, u, w), 3 if slow_ok else 1),
            }
            if slow_ok:
                methods["ndbspline"] = (method_ndbspline(s, u, w), 3 if small else 1)
            if small or ARGS.full:
                methods["naive"] = (method_naive(s, u, w), 1)
                if have_geomdl:
                    methods["geomdl"] = (method_geomdl(s, u, w), 1)
            load = os.getloadavg()[0]
            med, n, last = interleaved(methods, R)
            ref = last["nblib"]
            err = {
                k: max(float(np.abs(a - b).max()) for a, b in zip(v, ref))
                for k, v in last.items()
                if k != "floor"
            }
            del last, ref
            rows.append((name, G, med, n, err, load))
            plot_rows.append((name, G, med))
            print(
                f"  grid {name:24s} G={G:5d}: "
                + ", ".join(f"{k} {fmt_ms(v)}" for k, v in med.items()),
                flush=True,
            )
        # the other memory regime: floor and nblib only
        other = "reused" if ARGS.memory == "fresh" else "fresh"
        for G in sizes:
            if G < 1000 and not ARGS.quick:
                continue
            u, w = np.linspace(0, 1, G), np.linspace(0, 1, G)
            set_memory_regime(other)
            med, n, _ = interleaved(
                {"floor": (method_floor(G), R), "nblib": (method_nblib(s, u, w), R)}, R
            )
            set_memory_regime(ARGS.memory)
            regime_rows.append((name, G, med))
    report.grid(rows, regime_rows, other)
    report.grid_plot = plot_rows


# --- symbolic -------------------------------------------------------------------------
def _pieces_of(pw, x, intervals):
    import sympy

    out = []
    for a, b in intervals:
        mid = (a + b) / 2
        expr = next((e for e, c in pw.args if bool(c.subs(x, mid))), sympy.Integer(0))
        out.append(sympy.expand(expr))
    return out


def bench_symbolic(report):
    import sympy
    from sympy.core.cache import clear_cache
    from sympy.functions.special.bsplines import bspline_basis

    from nblib.symbolic import exact_knots, surface_polynomials, symbolic_basis

    x = sympy.Symbol("x")
    ex = NBSplineSurface(paper_example(), 4, 3)
    cases = [
        ("example u (order 4, 4 points)", ex.knots_u, 4),
        ("example w (order 3, 4 points)", ex.knots_w, 3),
    ]
    combos = [(3, 8), (5, 12)] if ARGS.quick else [(3, 8), (5, 12), (7, 16)]
    for degree, n_pts in combos:
        cases.append(
            (
                f"degree {degree}, {n_pts} points",
                nblib.clamped_knots(n_pts, degree + 1),
                degree + 1,
            )
        )
    rows = []
    for label, knots, order in cases:
        t = exact_knots(knots, order)

        def ours(t=t, order=order):
            clear_cache()
            return symbolic_basis(t, order, x)

        def theirs(t=t, order=order):
            clear_cache()
            bspline_basis.cache_clear()  # sympy's own lru_cache on top of its core cache
            return sympy.bspline_basis_set(order - 1, list(t), x)

        # sympy takes seconds from degree 5 on: fewer repeats there
        n_theirs = 5 if order <= 4 else (3 if order <= 6 else 1)
        med, n, last = interleaved({"nblib": (ours, 7), "sympy": (theirs, n_theirs)}, 7)
        lo, hi = t[order - 1], t[len(t) - order]
        intervals = [
            (a, b) for a, b in zip(t[:-1], t[1:]) if a < b and lo <= a and b <= hi
        ]
        same = all(
            _pieces_of(a, x, intervals) == _pieces_of(b, x, intervals)
            for a, b in zip(last["nblib"], last["sympy"])
        ) and len(last["nblib"]) == len(last["sympy"])
        rows.append((label, med["nblib"], med["sympy"], n, same))
        print(
            f"  symbolic {label}: nblib {fmt_ms(med['nblib'])}, sympy {fmt_ms(med['sympy'])}, same={same}",
            flush=True,
        )
    u, w = sympy.symbols("u w")

    def surface_all():
        clear_cache()
        return [
            surface_polynomials(ex, m, u, w)
            for m in ("truth", "indeterminacy", "falsity")
        ]

    med, n, _ = interleaved({"surface": (surface_all, 7)}, 7)
    report.symbolic(rows, med["surface"], n["surface"])


# --- agreement ------------------------------------------------------------------------
def bench_agreement(report):
    import sympy

    from nblib.symbolic import coefficient_matrices, lambdify_basis

    def global_form(knots, order):
        """The expanded power form on each span, evaluated in floating point (for contrast)."""
        x = sympy.Symbol("x")
        mats = [
            (float(a), float(b), np.array(C.tolist(), dtype=float))
            for (a, b), C in coefficient_matrices(knots, order, x, local=False)
        ]

        def f(t):
            out = np.zeros((t.size, len(knots) - order))
            for k, (a, b, C) in enumerate(mats):
                inside = (t >= a) & ((t < b) | ((k == len(mats) - 1) & (t <= b)))
                powers = t[inside, None] ** np.arange(order)[None, :]
                out[inside] = powers @ C
            return out

        return f

    rows = []
    for name, s in [
        ("paper 4x4 (orders 4x3)", NBSplineSurface(paper_example(), 4, 3)),
        ("8x8 cubic", NBSplineSurface(cubic_net(8, 8), 4, 4)),
        ("16x16 cubic", NBSplineSurface(cubic_net(16, 16), 4, 4)),
    ]:
        u, w = s.params(201)
        g = s.evaluate(u, w)
        Nl, Ml = (
            lambdify_basis(s.knots_u, s.order_u)(u),
            lambdify_basis(s.knots_w, s.order_w)(w),
        )
        Ng, Mg = (
            global_form(s.knots_u, s.order_u)(u),
            global_form(s.knots_w, s.order_w)(w),
        )
        loc = max(
            float(np.abs(Nl @ np.asarray(s.net.field(f)) @ Ml.T - g[f]).max())
            for f in FIELDS
        )
        glo = max(
            float(np.abs(Ng @ np.asarray(s.net.field(f)) @ Mg.T - g[f]).max())
            for f in FIELDS
        )
        rows.append((name, loc, glo))
        print(
            f"  agreement {name}: span-local {loc:.1e}, global power form {glo:.1e}",
            flush=True,
        )
    report.agreement(rows)


# --- issue-20 sections: the other benchmark scripts' cases, measured in this run ---------
def _load():
    return os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")


def _bench_module(name):
    """benchmarks/<name>.py imported as a module (its cases and helpers, not its main)."""
    import importlib

    if HERE not in sys.path:
        sys.path.insert(0, HERE)
    return importlib.import_module(name)


def bench_fit(report):
    """fit_bench.py's many-active-bounds cases: the whole fit against bvls alone on its normal equations."""
    import site

    if ARGS.fit_site:
        site.addsitedir(ARGS.fit_site)
    fb = _bench_module("fit_bench")
    wanted = ("nb13 30x22", "nb13 40x30", "saturating 40x30")
    rows = []
    for label, data, kwargs in fb.cases(True):
        if label not in wanted:
            continue
        load = _load()
        s, systems = fb.capture_systems(data, kwargs)
        active = sum(s.active[m] for m in nblib.MEMBERSHIP_NAMES)
        fit_t, _ = fb.time_fit(data, kwargs, 1 if ARGS.quick else 5)
        bvls_t, ref = fb.time_solver(
            fb.SOLVERS["bvls"][0], systems, 1 if ARGS.quick else 2
        )
        aset_t, got = fb.time_solver(
            fb.SOLVERS["active-set"][0], systems, 1 if ARGS.quick else 3
        )
        certified = all(r is not None for r in got)
        rel = kkt = float("nan")
        if certified:
            rel = max(
                abs(
                    fb.objective(H, b, np.clip(c, 0, 1))
                    - fb.objective(H, b, np.clip(r, 0, 1))
                )
                / abs(fb.objective(H, b, np.clip(r, 0, 1)))
                for (H, b, _, _), c, r in zip(systems, got, ref)
            )
            kkt = max(
                fb.kkt_violation(H, b, c) for (H, b, _, _), c in zip(systems, got)
            )
        rows.append(
            (
                label,
                s.net.shape,
                s.n_points,
                active,
                len(systems),
                fit_t,
                bvls_t,
                aset_t,
                rel,
                kkt,
                load,
            )
        )
        print(
            f"  fit {label}: {active} active bounds, whole fit {fit_t.cpu:.3f} s CPU, bvls alone "
            f"{bvls_t.cpu:.3f} s CPU -> {fit_t.cpu / bvls_t.cpu:.3f}x; active-set solve {aset_t.cpu:.3f} s, "
            f"objective vs bvls {rel:.0e}, KKT {kkt:.0e} (load {load:.1f})",
            flush=True,
        )
    report.fit(rows)


def bench_curves(report):
    """curve_bench.py's cases: evaluate vs scipy BSpline, its peak memory, refine and elevate doubling."""
    cb = _bench_module("curve_bench")
    from scipy.interpolate import BSpline  # noqa: F401  (curve_bench's reference)

    rep = 3 if ARGS.quick else 7
    load = _load()
    curve = cb.make_curve(1000, 4)
    t = np.sort(np.random.default_rng(1).uniform(0, 1, 20_000))
    spl = cb.scipy_spline(curve)
    (ours, got), (theirs, expected) = cb.best_pair(
        lambda: curve.evaluate(t), lambda: spl(t), 20
    )
    peak, _ = cb.peak_bytes(lambda: curve.evaluate(t))
    out_bytes = 5 * t.size * 8
    diff = float(np.max(np.abs(cb.values_of(got) - expected)))
    evaluate = (ours, theirs, peak / out_bytes, diff, load)
    print(
        f"  curves evaluate: nblib {fmt_ms(ours)}, scipy BSpline {fmt_ms(theirs)} -> {ours / theirs:.2f}x; "
        f"peak {peak / out_bytes:.1f}x the output; max diff {diff:.1e} (load {load:.1f})",
        flush=True,
    )
    base = cb.make_curve(200, 4)
    rng = np.random.default_rng(3)
    sizes = (1000, 2000) if ARGS.quick else (1000, 2000, 16_000, 32_000, 100_000)
    load = _load()
    knot_sets = [rng.uniform(0.0, 1.0, size) for size in sizes]
    calls = [(lambda values=values: base.refine(values)) for values in knot_sets]
    secs, news = _best_interleaved(calls, rep)
    refine = [
        (size, sec, cb.check_same(base, new), load)
        for size, sec, new in zip(sizes, secs, news)
    ]
    for size, sec, *_ in refine:
        print(
            f"  curves refine {size:,} new knots: {fmt_ms(sec)} (load {load:.1f})",
            flush=True,
        )
    sizes = (500, 1000, 2000) if ARGS.quick else (500, 1000, 2000, 8000, 16_000)
    load = _load()
    curves = [cb.make_curve(size, 4) for size in sizes]
    secs, news = _best_interleaved([c.elevate_degree for c in curves], rep)
    elevate = [
        (size, sec, cb.check_same(c, new), load)
        for size, c, sec, new in zip(sizes, curves, secs, news)
    ]
    for size, sec, *_ in elevate:
        print(
            f"  curves elevate {size:,} control points: {fmt_ms(sec)} (load {load:.1f})",
            flush=True,
        )
    report.curves(evaluate, refine, elevate)


def _best_interleaved(calls, rounds):
    """Best CPU time of each call over ``rounds`` rounds that run every call once (so a busy
    moment of the machine hits every size of a doubling series alike), and each call's result."""
    best = [float("inf")] * len(calls)
    results = [None] * len(calls)
    for r in range(rounds):
        for i, call in enumerate(calls):
            gc.collect()
            t0 = time.process_time()
            out = call()
            best[i] = min(best[i], time.process_time() - t0)
            if r == 0:
                results[i] = out
            del out
    return best, results


def bench_sea(report):
    """Peak memory of nblib.sea_memberships over the bytes of one grid-sized array (tracemalloc)."""
    import tracemalloc

    grid = nblib.load_topobathy()
    h = np.asarray(grid.height, dtype=float)
    rows = []
    for label, heights in (
        (f"notebook 13 grid {h.shape[0]} x {h.shape[1]}", h),
        (
            f"the same tiled 8 x 8 ({8 * h.shape[0]} x {8 * h.shape[1]})",
            np.tile(h, (8, 8)),
        ),
    ):
        load = _load()
        nblib.sea_memberships(heights)  # warm
        tracemalloc.start()
        try:
            nblib.sea_memberships(heights)
            peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
        med, _, _ = interleaved(
            {
                "sea": (lambda heights=heights: nblib.sea_memberships(heights), 5),
                "floor": (
                    lambda heights=heights: [
                        np.full(heights.shape, 1.0) for _ in range(3)
                    ],
                    5,
                ),
            },
            5,
        )
        rows.append((label, peak / heights.nbytes, med["sea"], med["floor"], load))
        print(
            f"  sea_memberships {label}: peak {peak / heights.nbytes:.1f} grid arrays, "
            f"{fmt_ms(med['sea'])} (load {load:.1f})",
            flush=True,
        )
    report.sea(rows)


def bench_interaction(report):
    """benchmarks/interaction.py --all (every explorer in real JupyterLab) in a subprocess; its JSON read back."""
    import datetime
    import json

    out_json = os.path.join(STAGING, "interaction.json")
    cmd = [
        sys.executable,
        os.path.join(HERE, "interaction.py"),
        "--all",
        "--steps",
        str(ARGS.interaction_steps),
        "--json",
        out_json,
    ]
    shown = f".venv/bin/python benchmarks/interaction.py --all --steps {ARGS.interaction_steps}"
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    load = _load()
    started = datetime.datetime.now(datetime.timezone.utc).strftime(
        "%Y-%m-%d %H:%M UTC"
    )
    t0 = time.perf_counter()
    try:
        res = subprocess.run(
            cmd,
            cwd=ROOT,
            capture_output=True,
            text=True,
            env=env,
            timeout=ARGS.interaction_timeout,
        )
        rc, log = res.returncode, res.stdout + res.stderr
    except subprocess.TimeoutExpired as e:
        rc, log = (
            "timeout",
            f"timed out after {ARGS.interaction_timeout} s\n{e.stdout or ''}{e.stderr or ''}",
        )
    dt = time.perf_counter() - t0
    with open(os.path.join(STAGING, "interaction.log"), "w", encoding="utf-8") as fh:
        fh.write(log if isinstance(log, str) else str(log))
    data = None
    if os.path.exists(out_json):
        with open(out_json, encoding="utf-8") as fh:
            data = json.load(fh)
    report.interaction = dict(
        command=shown,
        started=started,
        seconds=dt,
        rc=rc,
        data=data,
        load=load,
        tail="\n".join(str(log).strip().splitlines()[-6:]),
    )
    print(
        f"  interaction: {shown}: exit {rc} after {dt:.0f} s"
        + (f", {len(data['rows'])} explorers timed" if data else ", no numbers"),
        flush=True,
    )
    if data:
        report.interaction_targets()
    else:
        report.goal(
            "widget interaction (benchmarks/interaction.py --all)",
            "<= 300 ms; worked example <= 150 ms",
            f"no numbers: the run failed (exit {rc}; last lines in RESULTS.md)",
            False,
            load,
            "156 ms worked example; 1.2-1.8 s coast; 0.5-2.2 s curve",
        )


# --- nbval ----------------------------------------------------------------------------
def bench_nbval(report):
    """Wall time of the notebook collection under nbval (lax), in a subprocess; its log in --out."""
    nb_dir = os.path.join(ROOT, "notebooks")
    cmd = [
        sys.executable,
        "-m",
        "pytest",
        "-q",
        "-rf",
        "-p",
        "no:cacheprovider",
        nb_dir,
    ]
    t0 = time.perf_counter()
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    dt = time.perf_counter() - t0
    tail = (res.stdout.strip().splitlines() or ["(no output)"])[-1]
    with open(os.path.join(STAGING, "nbval.log"), "w", encoding="utf-8") as fh:
        fh.write(res.stdout + res.stderr)
    report.nbval = (dt, res.returncode, tail)
    print(f"  nbval: {dt:.1f} s wall, exit {res.returncode}: {tail}", flush=True)


# --- report ---------------------------------------------------------------------------
GRID_COLUMNS = [
    ("floor", "memory floor"),
    ("nblib", "**nblib**"),
    ("dense", "dense N P Mᵀ"),
    ("scipy_dm", "scipy design_matrix"),
    ("ndbspline", "scipy NdBSpline"),
    ("bisplev", "scipy bisplev"),
    ("naive", "Python loop"),
    ("geomdl", "geomdl"),
]


class Report:
    def __init__(self):
        self.parts = []
        self.targets = []
        self.grid_plot = None
        self.nbval = None
        self.goals = []
        self.interaction = None

    def grid(self, rows, regime_rows, other):
        lines = [
            "### Grid evaluation: all five fields on G x G parameters",
            "",
            "Median time; in brackets the ratio to the memory floor (allocating and filling five G x G float64 "
            "arrays). The last column is the largest difference of any method's values from nblib's.",
            "",
            "| net | G x G | "
            + " | ".join(h for _, h in GRID_COLUMNS)
            + " | nblib / scipy dm | max abs diff |",
            "|---|---|" + "---|" * len(GRID_COLUMNS) + "---|---|",
        ]
        for name, G, med, n, err, load in rows:
            cells = []
            for key, _ in GRID_COLUMNS:
                if key not in med:
                    cells.append("–")
                elif key == "floor":
                    cells.append(fmt_ms(med[key]))
                else:
                    extra = f", n={n[key]}" if n[key] < 3 else ""
                    cells.append(
                        f"{fmt_ms(med[key])} ({med[key] / med['floor']:.2f}x{extra})"
                    )
            ratio_dm = med["nblib"] / med["scipy_dm"]
            lines.append(
                f"| {name} | {G}² | "
                + " | ".join(cells)
                + f" | {ratio_dm:.2f} | {max(err.values()):.1e} |"
            )
            if G == 200:
                self.goal(
                    f"grid evaluation {name}, G = 200: nblib / scipy design_matrix",
                    "<= 1.5x",
                    f"{ratio_dm:.2f}x ({fmt_ms(med['nblib'])} / {fmt_ms(med['scipy_dm'])})",
                    ratio_dm <= 1.5,
                    load,
                    "not quoted",
                )
            elif G >= 1000:
                self.goal(
                    f"grid evaluation {name}, G = {G}: nblib / scipy design_matrix",
                    "< 1 (ahead)",
                    f"{ratio_dm:.2f}x ({fmt_ms(med['nblib'])} / {fmt_ms(med['scipy_dm'])})",
                    ratio_dm < 1,
                    load,
                    "1.6-2.0x the floor at G = 2000" if G == 2000 else "not quoted",
                )
            if G >= 1000:
                self.targets.append(
                    (
                        f"grid {name}, G={G}: nblib <= 1.5x floor ({ARGS.memory} memory)",
                        med["nblib"] / med["floor"],
                        1.5,
                    )
                )
        if regime_rows:
            what = (
                "freed arrays recycled by glibc"
                if other == "reused"
                else "every array >= 128 KiB on new pages"
            )
            lines += [
                "",
                f"The same with {other} memory ({what}), floor and nblib only:",
                "",
                "| net | G x G | memory floor | nblib |",
                "|---|---|---|---|",
            ]
            for name, G, med in regime_rows:
                lines.append(
                    f"| {name} | {G}² | {fmt_ms(med['floor'])} | {fmt_ms(med['nblib'])} "
                    f"({med['nblib'] / med['floor']:.2f}x) |"
                )
                if G >= 1000:
                    self.targets.append(
                        (
                            f"grid {name}, G={G}: nblib <= 1.5x floor ({other} memory)",
                            med["nblib"] / med["floor"],
                            1.5,
                        )
                    )
        self.parts.append("\n".join(lines))

    def symbolic(self, rows, surface_sec, n_surface):
        lines = [
            "### Exact symbolic basis: `nblib.symbolic_basis` vs `sympy.bspline_basis_set`",
            "",
            "Clamped uniform knots; sympy's caches (`clear_cache()` and `bspline_basis`'s lru_cache) cleared "
            "before every call; the polynomials on every span are compared after `expand`.",
            "",
            "| basis | nblib | sympy | speed-up | identical polynomials |",
            "|---|---|---|---|---|",
        ]
        for label, ours, theirs, n, same in rows:
            extra = f" (n={n['sympy']})" if n["sympy"] < 3 else ""
            lines.append(
                f"| {label} | {fmt_ms(ours)} | {fmt_ms(theirs)}{extra} | {theirs / ours:.0f}x | "
                f"{'yes' if same else '**NO**'} |"
            )
            if label.startswith("degree 5, 12"):
                self.targets.append(
                    (
                        "symbolic basis degree 5, 12 points: >= 20x faster than sympy (speed-up)",
                        theirs / ours,
                        20,
                        ">=",
                    )
                )
            self.targets.append(
                (
                    f"symbolic basis {label}: polynomials identical to sympy",
                    float(same),
                    1,
                    "==",
                )
            )
        lines += [
            "",
            f"Exact surface polynomials of the worked example, all three memberships "
            f"(`surface_polynomials`, cache cleared): **{fmt_ms(surface_sec)}** (median of {n_surface}).",
        ]
        self.targets.append(
            (
                "symbolic surface of the example, 3 memberships < 50 ms (ms)",
                surface_sec * 1e3,
                50,
            )
        )
        self.parts.append("\n".join(lines))

    def agreement(self, rows):
        lines = [
            "### Symbolic to numeric agreement (201 x 201 grid, all five fields)",
            "",
            "| net | span-local lambdified basis (`lambdify_basis`) | expanded global power form |",
            "|---|---|---|",
        ]
        for name, loc, glo in rows:
            lines.append(f"| {name} | {loc:.1e} | {glo:.1e} |")
            self.targets.append(
                (f"symbolic-to-numeric {name}: <= 1e-12 (max abs diff)", loc, 1e-12)
            )
        self.parts.append("\n".join(lines))

    # -- issue 20: one table of goals, each with its target, measurement, verdict and load --
    def goal(self, what, target, measured, ok, load, before="–"):
        self.goals.append((what, target, measured, ok, load, before))

    def fit(self, rows):
        lines = [
            "### Bounded fit, many active bounds (cases of `benchmarks/fit_bench.py`)",
            "",
            "CPU seconds, best of repeats: whole fit 5, active-set solves 3, bvls 2. *bvls alone*: "
            "`scipy.optimize.lsq_linear(method='bvls')` on the "
            "same normal equations the fit solves (captured from the fit); the ratio is the whole `fit_surface` "
            "call over that. Objective and KKT: the library's active-set results against bvls's.",
            "",
            "| case | points | net | active bounds | bounded solves | whole fit | bvls alone | ratio | "
            "active-set solves | objective vs bvls (rel.) | KKT violation | load at start |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        before = {
            "nb13 30x22": "2.0 s whole fit on bvls (replaced solver: 0.19 s)",
            "nb13 40x30": "8.8 s whole fit on bvls, about 1x bvls alone (replaced solver: 0.53 s, 0.06x)",
            "saturating 40x30": "about 1x bvls alone (about 3,000 active bounds)",
        }
        for (
            label,
            shape,
            n_pts,
            active,
            n_sys,
            fit_t,
            bvls_t,
            aset_t,
            rel,
            kkt,
            load,
        ) in rows:
            ratio = fit_t.cpu / bvls_t.cpu
            lines.append(
                f"| {label} | {n_pts:,} | {shape[0]} x {shape[1]} | {active} | {n_sys} | {fit_t.cpu:.3f} s | "
                f"{bvls_t.cpu:.3f} s | **{ratio:.3f}x** | {aset_t.cpu:.3f} s | {rel:.0e} | {kkt:.0e} | {load:.1f} |"
            )
            exact = rel <= 1e-10 and kkt <= 1e-9
            self.goal(
                f"bounded fit {label}: whole fit / bvls alone (CPU)",
                "<= 0.15x",
                f"{ratio:.3f}x ({fit_t.cpu:.2f} s / {bvls_t.cpu:.2f} s)",
                ratio <= 0.15,
                load,
                before.get(label, "–"),
            )
            self.goal(
                f"bounded fit {label}: objective equal to bvls's, KKT verified",
                "<= 1e-10 rel.",
                f"{rel:.0e} rel., KKT {kkt:.0e}",
                exact,
                load,
            )
        self.parts.append("\n".join(lines))

    def curves(self, evaluate, refine, elevate):
        ours, theirs, peak, diff, load = evaluate
        lines = [
            "### Curves (cases of `benchmarks/curve_bench.py`)",
            "",
            "CPU time, best of repeats (evaluate: 20, nblib and scipy alternating; refine and elevate: 7 rounds, "
            "each running every size of the series once). Evaluate: "
            "`NBSplineCurve.evaluate` of the five fields of a 1,000-point order-4 curve at 20,000 sorted "
            "parameters against `scipy.interpolate.BSpline` with the five fields as coefficient columns; peak: "
            "tracemalloc peak of the nblib call over the output's bytes (5 x 20,000 float64).",
            "",
            "| what | nblib | scipy BSpline | ratio | peak / output | max abs diff | load at start |",
            "|---|---|---|---|---|---|---|",
            f"| evaluate, 1,000 ctrl, 20,000 params | {fmt_ms(ours)} | {fmt_ms(theirs)} | **{ours / theirs:.2f}x** | "
            f"{peak:.1f}x | {diff:.1e} | {load:.1f} |",
            "",
            "Refine (`NBSplineCurve.refine`, a 200-point order-4 curve, the new knots inserted at once) and degree "
            "elevation (`elevate_degree`, order 4 -> 5); *x prev*: the time over the previous row's when the size "
            "doubled. Max abs diff: the new curve against scipy's BSpline of the original at 200 parameters.",
            "",
            "| operation | size | time | x prev | max abs diff | load at start |",
            "|---|---|---|---|---|---|",
        ]
        self.goal(
            "curve evaluate vs scipy BSpline (1,000 ctrl, order 4, 20,000 params)",
            "<= 3x",
            f"{ours / theirs:.2f}x",
            ours / theirs <= 3,
            load,
            "~600x",
        )
        self.goal(
            "curve evaluate peak memory / output",
            "<= 20x",
            f"{peak:.1f}x",
            peak <= 20,
            load,
            "~1,400x",
        )
        for op, rows, unit, before in (
            ("refine", refine, "new knots", {2000: "3.7x"}),
            (
                "elevate_degree",
                elevate,
                "control points",
                {1000: "2.8x", 2000: "2,000 took 54 s"},
            ),
        ):
            prev = None
            for size, sec, d, ld in rows:
                doubled = prev is not None and size == 2 * prev[0]
                x = sec / prev[1] if doubled else None
                lines.append(
                    f"| {op} | {size:,} {unit} | {fmt_ms(sec)} | {f'{x:.2f}x' if x else ''} | {d:.1e} | "
                    f"{ld:.1f} |"
                )
                if doubled:
                    self.goal(
                        f"{op} doubling {prev[0]:,} -> {size:,} {unit}",
                        "<= 2.5x",
                        f"{x:.2f}x",
                        x <= 2.5,
                        ld,
                        before.get(size, "–"),
                    )
                if op == "refine" and size == 100_000:
                    self.goal(
                        "refine 10^5 new knots",
                        "< 1 s",
                        fmt_ms(sec),
                        sec < 1,
                        ld,
                        "minutes",
                    )
                prev = (size, sec)
        self.parts.append("\n".join(lines))

    def sea(self, rows):
        lines = [
            "### `sea_memberships` memory",
            "",
            "tracemalloc peak of one call over the bytes of the height grid (the three memberships it returns are "
            "three grid-sized arrays of that peak); time against allocating and filling three grid arrays.",
            "",
            "| grid | peak (grid arrays) | time | three grid arrays | load at start |",
            "|---|---|---|---|---|",
        ]
        for label, peak, sec, floor, load in rows:
            lines.append(
                f"| {label} | {peak:.1f} | {fmt_ms(sec)} | {fmt_ms(floor)} | {load:.1f} |"
            )
            self.goal(
                f"sea_memberships peak memory, {label}",
                "a few grid arrays (<= 8: 3 outputs + temporaries)",
                f"{peak:.1f} grid arrays",
                peak <= 8,
                load,
                "17x",
            )
        self.parts.append("\n".join(lines))

    def interaction_targets(self):
        it = self.interaction
        before = {
            "surface": "156 ms (PNG path ratio not quoted)",
            "coast": "1.2-1.8 s",
            "curve": "0.5-2.2 s",
            "view07": "3.3 s",
            "bump": "3.1 s",
            "fit": "351 ms (41 grid lines; the issue: 1,441 ms)",
        }
        try:  # the explorers interaction.py --all times (a failed one has no row in its JSON)
            expected = [c[0] for c in _bench_module("interaction").ALL_CASES[1:]]
        except Exception:  # noqa: BLE001 -- the rows it wrote are still reported
            expected = []
        timed = {r["explorer"] for r in it["data"]["rows"]}
        for name in expected:
            if name not in timed:
                rerun = name in ("view07", "bump", "fit41")
                self.goal(
                    f"{name}: control -> painted frame",
                    "no number in issue 20" if rerun else "<= 300 ms",
                    "failed: no frame (see the log)",
                    False,
                    it["load"],
                    before.get(name, "–"),
                )
        for r in it["data"]["rows"]:
            name, med = r["explorer"], r["median_ms"]
            if name == "surface":
                self.goal(
                    "worked example (surface_explorer) control -> painted frame, median",
                    "<= 150 ms",
                    f"{med:.0f} ms (n={r['n']})",
                    med <= 150,
                    it["load"],
                    before["surface"],
                )
                self.goal(
                    "worked example: live view / PNG path",
                    "<= 0.5x",
                    f"{r['ratio']:.2f}x",
                    r["ratio"] <= 0.5,
                    it["load"],
                )
            elif name == "fit41":
                self.goal(
                    "fit explorer at its previous 41 grid lines (the comparison for 33)",
                    "none: a comparison",
                    f"{med:.0f} ms (n={r['n']}), {r['ratio']:.2f}x the PNG path",
                    None,
                    it["load"],
                    "351 ms (the 'fit' row of the last run)",
                )
            elif name in ("view07", "bump"):
                self.goal(
                    f"{name}: {r['action']} (cell re-run -> painted)",
                    "no number in issue 20",
                    f"{med:.0f} ms (n={r['n']})",
                    None,
                    it["load"],
                    before[name],
                )
            else:
                self.goal(
                    f"{name}: {r['action']} -> painted frame, median",
                    "<= 300 ms",
                    f"{med:.0f} ms (n={r['n']})",
                    med <= 300,
                    it["load"],
                    before.get(name, "–"),
                )

    def interaction_md(self):
        it = self.interaction
        lines = [
            "### Widgets in real JupyterLab (`benchmarks/interaction.py --all`)",
            "",
            f"Command: `{it['command']}`, started {it['started']} (load {it['load']:.1f}), exit {it['rc']} after "
            f"{it['seconds']:.0f} s. Headless Chromium with software WebGL; each explorer step is followed by one "
            "step of the baseline (the worked example's matplotlib-PNG path), so both see the same load.",
        ]
        data = it["data"]
        if not data:
            lines += [
                "",
                "**No numbers**: the run did not finish. Its last lines:",
                "",
                "```",
                it["tail"],
                "```",
            ]
            return "\n".join(lines)
        lines += [
            "",
            f"Load average {data['load_before']:.1f} -> {data['load_after']:.1f} during the run."
            + (
                f" Problems reported by the page: {'; '.join(data['problems'])[:400]}"
                if data.get("problems")
                else ""
            ),
            "",
            "| explorer | action | median ms | min-max ms | PNG baseline ms | ratio | n |",
            "|---|---|---|---|---|---|---|",
        ]
        timed = {r["explorer"] for r in data["rows"]}
        failed = [
            w.split(":")[0]
            for w, *_ in self.goals
            if w.endswith(": control -> painted frame") and w.split(":")[0] not in timed
        ]
        if failed:
            lines[-3:-3] = [
                "Failed, no painted frame (see `interaction.log` in `--out`, default `bench-out/`): "
                + ", ".join(failed)
                + ".",
                "",
            ]
        for r in data["rows"]:
            lines.append(
                f"| {r['explorer']} | {r['action']} | {r['median_ms']:.0f} | {r['min_ms']:.0f} - "
                f"{r['max_ms']:.0f} | {r['baseline_ms']:.0f} | {r['ratio']:.2f} | {r['n']} |"
            )
        return "\n".join(lines)

    def goals_md(self):
        lines = [
            "### Issue 20 targets",
            "",
            "Before: the numbers quoted in issue 20 (its machine and method); after: this run. Load: "
            "`os.getloadavg()[0]` when the row's measurement started (2 shared cores: ratios are what count).",
            "",
            "| target | goal | before (issue 20) | measured now | met | load at start |",
            "|---|---|---|---|---|---|",
        ]
        for what, target, measured, ok, load, before in self.goals:
            verdict = "–" if ok is None else ("yes" if ok else "**no**")
            lines.append(
                f"| {what} | {target} | {before} | {measured} | {verdict} | {load:.1f} |"
            )
        return "\n".join(lines)

    def markdown(self, header):
        out = [header]
        if self.goals:
            out += ["", *self.goals_md().splitlines()]
        out += ["", *("\n\n".join(self.parts).splitlines())]
        if self.interaction:
            out += ["", *self.interaction_md().splitlines()]
        if self.nbval:
            dt, rc, tail = self.nbval
            out += [
                "",
                "### Notebooks under nbval",
                "",
                f"`pytest notebooks/` (nbval-lax): {dt:.0f} s wall, "
                f"exit code {rc}, `{tail}`",
            ]
        if self.targets:
            out += [
                "",
                "### Other checks (the charter's)",
                "",
                "Grid evaluation against the memory floor (the charter's 1.5x; issue 20 found 1.6-2.0x at G = 2000 "
                "on this machine for old and new code alike), the symbolic basis and the symbolic-to-numeric "
                "agreement.",
                "",
                "| target | measured | met |",
                "|---|---|---|",
            ]
            for t in self.targets:
                label, value, bound = t[:3]
                op = t[3] if len(t) > 3 else "<="
                ok = (
                    value <= bound
                    if op == "<="
                    else (value >= bound if op == ">=" else value == bound)
                )
                shown = (
                    ("yes" if value else "no")
                    if op == "=="
                    else (f"{value:.2e}" if value < 1e-3 else f"{value:.2f}")
                )
                out.append(f"| {label} | {shown} | {'yes' if ok else '**no**'} |")
        return "\n".join(out) + "\n"

    def plot(self, path):
        if not self.grid_plot:
            return False
        import matplotlib
        import matplotlib.ticker

        matplotlib.use("Agg")
        from matplotlib.figure import Figure

        nets = list(dict.fromkeys(r[0] for r in self.grid_plot))
        fig = Figure(figsize=(4.2 * len(nets), 4.6), layout="constrained")
        axes = fig.subplots(1, len(nets), sharey=True, squeeze=False)[0]
        styles = {
            "floor": ("k", "--"),
            "nblib": ("C3", "-"),
            "dense": ("C0", ":"),
            "scipy_dm": ("C1", "-"),
            "ndbspline": ("C2", "-"),
            "bisplev": ("C4", "-"),
            "naive": ("C5", ""),
            "geomdl": ("C6", ""),
        }
        labels = dict(GRID_COLUMNS)
        for ax, net in zip(axes, nets):
            rows = [r for r in self.grid_plot if r[0] == net]
            for key, _ in GRID_COLUMNS:
                pts = [(G, med[key] * 1e3) for _, G, med in rows if key in med]
                if not pts:
                    continue
                colour, ls = styles[key]
                ax.plot(
                    *zip(*pts),
                    color=colour,
                    ls=ls or "none",
                    marker="o",
                    ms=4,
                    lw=2.2 if key == "nblib" else 1.2,
                    label=labels[key].strip("*"),
                )
            pts = [(G, 1.5 * med["floor"] * 1e3) for _, G, med in rows]
            ax.plot(*zip(*pts), color="0.5", ls="-.", lw=0.8, label="1.5 x floor")
            ax.set_xscale("log")
            ax.set_yscale("log")
            sizes = sorted({G for _, G, _ in rows})
            ax.set_xticks(sizes, [str(G) for G in sizes])
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.set_title(net, fontsize="medium")
            ax.set_xlabel("G (grid is G x G)")
            ax.grid(True, which="both", alpha=0.3)
        axes[0].set_ylabel(f"median {ARGS.clock} time per call (ms)")
        handles, names = axes[0].get_legend_handles_labels()
        fig.legend(
            handles,
            names,
            loc="outside lower center",
            ncols=len(names),
            fontsize="small",
        )
        fig.suptitle("Grid evaluation of all five fields (lower is better)")
        fig.savefig(path, dpi=110)
        return True


def header_text(regime_ok):
    import numpy

    blas = "unknown"
    if threadpool_info is not None:
        info = [i for i in threadpool_info() if i.get("user_api") == "blas"]
        if info:
            i = info[0]
            blas = (
                f"{i.get('internal_api')} {i.get('version')} "
                f"({i.get('architecture')} kernel), {i.get('num_threads')} thread"
            )
    unset = os.environ.get("NBLIB_BENCH_UNSET")
    load = os.getloadavg() if hasattr(os, "getloadavg") else ("?",)
    lines = [
        "## nblib benchmark",
        "",
        f"Command: `{' '.join(['python', 'benchmarks/run.py', *sys.argv[1:]])}`  ",
        f"Machine: {platform.machine()}, {os.cpu_count()} cores ({platform.processor() or platform.platform()}); "
        f"load average at start {load[0]:.2f}  ",
        f"Python {platform.python_version()}, numpy {numpy.__version__}",
        f"Timing: median of repeats (interleaved), {ARGS.clock} time; large arrays on "
        f"{ARGS.memory} memory{'' if regime_ok else ' (mallopt unavailable: glibc default)'}.",
    ]
    for mod in ("scipy", "sympy", "matplotlib", "geomdl"):
        try:
            m = __import__(mod)
            lines[-2] += f", {mod} {getattr(m, '__version__', '?')}"
        except ImportError:
            pass
    lines[-2] += f"; BLAS: {blas}" + (f"; run without {unset}" if unset else "") + "  "
    return "\n".join(lines)


def main():
    only = [
        {"widget": "interaction"}.get(s.strip(), s.strip())
        for s in ARGS.only.split(",")
        if s.strip()
    ]
    bad = [s for s in only if s not in SECTIONS and s != "nbval"]
    if bad:
        sys.exit(f"unknown section(s) {bad}; expected some of {SECTIONS}")
    global STAGING
    try:  # refused now, before a run of many minutes, rather than at its end
        _outdir.check_out(ARGS.out, TOOL)
    except _outdir.OutDirError as e:
        print(e, file=sys.stderr)
        sys.exit(2)
    STAGING = tempfile.mkdtemp(prefix="nblib-bench-")
    regime_ok = set_memory_regime(ARGS.memory)
    t_start = time.perf_counter()
    header = header_text(regime_ok)
    print(header.replace("  \n", "\n"), flush=True)
    report = Report()
    for name, fn in (
        ("grid", bench_grid),
        ("symbolic", bench_symbolic),
        ("agreement", bench_agreement),
        ("fit", bench_fit),
        ("curves", bench_curves),
        ("sea", bench_sea),
        ("interaction", bench_interaction),
    ):
        if name in only:
            print(f"[{name}]", flush=True)
            fn(report)
    if ARGS.nbval or "nbval" in only:
        print("[nbval]", flush=True)
        bench_nbval(report)
    total = time.perf_counter() - t_start
    text = report.markdown(header + f"  \nWhole run: {total:.0f} s wall.")
    paths = [os.path.join(STAGING, "latest.md")]
    png_paths = [os.path.join(STAGING, "latest.png")]
    if not ARGS.no_commit_copy:
        paths.append(os.path.join(HERE, "RESULTS.md"))
        png_paths.append(os.path.join(HERE, "RESULTS.png"))
    for p in paths:
        with open(p, "w", encoding="utf-8") as fh:
            fh.write(text)
    for p in png_paths:
        report.plot(p)
    print("\n" + text)
    try:
        out = publish()
    except _outdir.OutDirError as e:
        print(f"{e}\nthis run's files stay in {STAGING}", file=sys.stderr)
        sys.exit(2)
    written = [
        os.path.join(out, os.path.basename(p)) for p in paths[:1] + png_paths[:1]
    ]
    written += paths[1:] + png_paths[1:]
    print("written: " + ", ".join(os.path.relpath(p, ROOT) for p in written))


def publish():
    """Put this run's files (made in the private folder STAGING) in place as ``--out``; return it.

    ``nblib._outdir.replace_dir``: ``--out`` is replaced only when new, empty or this tool's earlier
    output, unchanged; then the files copied leave STAGING, and STAGING goes if nothing else is there.
    """
    import shutil

    made = sorted(
        os.listdir(STAGING)
    )  # this run's files (the folder is private: mode 0700)

    def fill(tmp):
        for name in made:
            shutil.copy2(os.path.join(STAGING, name), os.path.join(tmp, name))

    out = _outdir.replace_dir(ARGS.out, TOOL, fill)
    for name in (
        made
    ):  # the copies are in place: the run's own files go, and the folder if empty
        os.remove(os.path.join(STAGING, name))
    try:
        os.rmdir(STAGING)
    except OSError:
        pass
    return out


if __name__ == "__main__":
    main()
