#!/usr/bin/env python
"""nblib benchmarks: everything measured side by side in one run.

Sections (``--only`` picks some):

grid        grid evaluation of all five fields (x, y, truth, indeterminacy,
            falsity) of the paper's 4x4 net (orders 4x3) and of 16x16 and
            64x64 cubic nets on G x G parameters, against the memory floor
            (allocating and filling five G x G arrays), the dense numpy
            definition N @ P @ M.T, scipy BSpline.design_matrix + dense
            products, scipy NdBSpline, scipy bisplev, a per-point Python loop
            and geomdl (the last two at G = 200 only)
symbolic    nblib.symbolic_basis against sympy.bspline_basis_set (polynomials
            checked identical), and the example's exact surface polynomials
agreement   span-local lambdified basis (nblib.lambdify_basis) against the
            numeric evaluation, and the expanded global power form for contrast
widget      the worked example's widget update (compute + redraw of three
            3-D surfaces, Agg) against matplotlib alone drawing them
nbval       (only with --nbval) the notebook collection under pytest --nbval-lax

Timing: median of repeats, interleaved (each round runs every method once, so
a busy moment on a shared machine hits all of them), BLAS pinned to one
thread, CPU time of this process by default (``--clock wall`` for wall time).
Large arrays are given fresh memory on every call by default, as on a first
call (``--memory reused`` recycles them instead, as glibc does after a few
calls); the grid table also reports nblib against the floor in the other
regime, so both are on record.

Writes benchmarks/results/latest.md and latest.png, and the same table to
benchmarks/RESULTS.md and the plot to benchmarks/RESULTS.png (committed).
"""

from __future__ import annotations

import argparse
import os
import sys

SECTIONS = ("grid", "symbolic", "agreement", "widget")
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def _parse_args(argv=None):
    p = argparse.ArgumentParser(
        description=(__doc__ or "").split("\n\n")[0],
        epilog="Default run: all sections except nbval, about 4 minutes on 2 cores.",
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
        "--out",
        default=os.path.join(HERE, "results"),
        help="directory for latest.md/png",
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
    basis_matrix,
    paper_example,
    tensor_product,
)

FIELDS = ("x", "y", "truth", "indeterminacy", "falsity")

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
            med, n, last = interleaved(methods, R)
            ref = last["nblib"]
            err = {
                k: max(float(np.abs(a - b).max()) for a, b in zip(v, ref))
                for k, v in last.items()
                if k != "floor"
            }
            del last, ref
            rows.append((name, G, med, n, err))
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


# --- widget ---------------------------------------------------------------------------
def bench_widget(report):
    """The widgets now update a live WebGL view in the browser; that is timed end to end there."""
    report.widget_note = (
        "widget section: the explorers update a live plotly view in the browser, timed key press "
        "to painted frame by benchmarks/interaction.py (see RESULTS.md)"
    )
    print("  " + report.widget_note)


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
    os.makedirs(ARGS.out, exist_ok=True)
    with open(os.path.join(ARGS.out, "nbval.log"), "w", encoding="utf-8") as fh:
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
        self.widget_note = None
        self.nbval = None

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
        for name, G, med, n, err in rows:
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
            if G >= 1000:
                self.targets.append(
                    (
                        f"grid {name}, G={G}: nblib <= 1.5x floor ({ARGS.memory} memory)",
                        med["nblib"] / med["floor"],
                        1.5,
                    )
                )
            if G == 200:
                self.targets.append(
                    (
                        f"grid {name}, G=200: nblib <= 1.5x scipy design_matrix",
                        ratio_dm,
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

    def markdown(self, header):
        out = [header]
        out += ["", *("\n\n".join(self.parts).splitlines())]
        if self.widget_note:
            out += ["", self.widget_note]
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
                "### Targets",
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
    only = [s.strip() for s in ARGS.only.split(",") if s.strip()]
    bad = [s for s in only if s not in SECTIONS and s != "nbval"]
    if bad:
        sys.exit(f"unknown section(s) {bad}; expected some of {SECTIONS}")
    regime_ok = set_memory_regime(ARGS.memory)
    t_start = time.perf_counter()
    header = header_text(regime_ok)
    print(header.replace("  \n", "\n"), flush=True)
    report = Report()
    for name, fn in (
        ("grid", bench_grid),
        ("symbolic", bench_symbolic),
        ("agreement", bench_agreement),
        ("widget", bench_widget),
    ):
        if name in only:
            print(f"[{name}]", flush=True)
            fn(report)
    if ARGS.nbval or "nbval" in only:
        print("[nbval]", flush=True)
        bench_nbval(report)
    total = time.perf_counter() - t_start
    text = report.markdown(header + f"  \nWhole run: {total:.0f} s wall.")
    os.makedirs(ARGS.out, exist_ok=True)
    paths = [os.path.join(ARGS.out, "latest.md")]
    png_paths = [os.path.join(ARGS.out, "latest.png")]
    if not ARGS.no_commit_copy:
        paths.append(os.path.join(HERE, "RESULTS.md"))
        png_paths.append(os.path.join(HERE, "RESULTS.png"))
    for p in paths:
        with open(p, "w", encoding="utf-8") as fh:
            fh.write(text)
    for p in png_paths:
        report.plot(p)
    print("\n" + text)
    print("written: " + ", ".join(os.path.relpath(p, ROOT) for p in paths + png_paths))


if __name__ == "__main__":
    main()
