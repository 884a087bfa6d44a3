"""Shared helpers for the nblib unit and property tests.

Expected values in the tests come from mathematics (hand-derived rationals,
sympy), from scipy, or from published tables -- never from output of the code
under test.  The strategies below only *generate inputs*.

Test modules import the helpers with ``from conftest import ...`` (pytest puts
this directory on ``sys.path``; there is no ``tests/__init__.py``).
"""

from __future__ import annotations

import os
import sys
import tempfile
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

# The test run writes nothing into the checkout: no bytecode caches of what is
# imported from here on (nblib and the test modules, so nblib is imported lazily
# below), nor of what the tests' subprocesses import (`python -m nblib`, tools/).
# Only this file's own cache, tests/__pycache__/conftest.*.pyc, is written before
# it runs; PYTHONDONTWRITEBYTECODE=1 in the environment avoids that one too.
sys.dont_write_bytecode = True
os.environ.setdefault("PYTHONDONTWRITEBYTECODE", "1")

# Hypothesis caches the constants it finds in the code under test in
# .hypothesis/constants of the working directory, whatever the database setting
# (it reads this variable when it first needs the directory, so here is in time):
# keep that, and any example database, out of the checkout.
os.environ.setdefault(
    "HYPOTHESIS_STORAGE_DIRECTORY",
    os.path.join(tempfile.gettempdir(), "nblib-hypothesis"),
)

# Figures are drawn off-screen (tests/plot); set before anything imports matplotlib,
# without importing it here (the core tests import no matplotlib).
os.environ.setdefault("MPLBACKEND", "Agg")

# CI (CI=true, as .ci/run sets it) draws the same examples on every run: a submission
# lands or not on its own merits, not on the draw. Every other run draws new ones, and
# what a draw finds becomes an @example beside the property (see test_geodata.py).
settings.register_profile("ci", derandomize=True)
if os.environ.get("CI") == "true":
    settings.load_profile("ci")

# `make test` runs the files on two workers, a file on one worker (--dist loadfile), handed out in
# the order of the collection (--no-loadscope-reorder; xdist's default hands out the files with the
# most tests first, which left the browser modules, few tests each but minutes long, for the end,
# where they ran beside each other and the load test). Longest first, then the rest as collected:
# seconds of each slow file alone on the quiet 2-core machine (`pytest FILE`, 2026-12-20; the
# course's in a clean-clone `make test`).
SLOW_FILES = {
    "tests/browser/test_widgets_e2e.py": 240,
    "tests/notebooks/test_exercises.py": 172,
    "tests/browser/test_load_e2e.py": 130,
    "tests/browser/test_geometry_e2e.py": 100,
    "tests/browser/test_book_e2e.py": 85,
    "tests/notebooks/test_course.py": 52,
    "tests/browser/test_coast_e2e.py": 40,
    "tests/browser/test_fallback_e2e.py": 41,
    "notebooks/06-de-boor-and-knot-insertion.ipynb": 18,
    "notebooks/13-real-data-the-salish-sea.ipynb": 18,
    "notebooks/14-neutrosophic-nurbs.ipynb": 13,
    "notebooks/15-from-surfaces-to-decisions.ipynb": 12,
    "notebooks/07-the-surface-as-a-curve-of-curves.ipynb": 11,
}


def pytest_collection_modifyitems(session, config, items):
    """The slow files first, longest first; every file's items stay together and in order."""
    root = config.rootpath

    def weight(item):
        try:
            rel = item.path.relative_to(root).as_posix()
        except ValueError:
            return 0
        return -SLOW_FILES.get(rel, 0)

    items.sort(
        key=weight
    )  # stable: a file's items (a notebook's cells) keep their order


# Property tests stay fast: few examples, no deadline (the machine is shared),
# no example database written into the working tree.
# NBLIB_PROPERTY_EXAMPLES=2000 make unit: a thorough hunt (every property, that many examples)
_EXAMPLES = int(os.environ.get("NBLIB_PROPERTY_EXAMPLES", "50"))
FAST = settings(
    max_examples=_EXAMPLES,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
# for the properties whose single example is costly (surfaces, explicit loops)
SURFACE = settings(FAST, max_examples=max(30, _EXAMPLES * 3 // 5))
FIELDS = ("x", "y", "truth", "indeterminacy", "falsity")
MEMBERSHIPS = ("truth", "indeterminacy", "falsity")


# -- refusals ----------------------------------------------------------------
def state_of(obj):
    """A deep, comparable picture of an object or an input.

    Arrays by dtype, shape and bytes (so ``nan`` equals ``nan`` and ``-0.0``
    differs from ``0.0``); objects that write themselves as JSON (nets,
    polygons) by that text; surfaces and curves by their parts; containers
    entry by entry; anything else by ``repr``.
    """
    from nblib import ControlNet, ControlPolygon, NBSplineCurve, NBSplineSurface

    if isinstance(obj, NBSplineCurve):
        return (
            "curve",
            state_of(obj.polygon),
            obj.order,
            state_of(obj.knots),
            state_of(obj.weights),
        )
    if isinstance(obj, (ControlNet, ControlPolygon)):
        return (type(obj).__name__, obj.to_json())
    if isinstance(obj, NBSplineSurface):
        return (
            "surface",
            obj.net.to_json(),
            obj.order_u,
            obj.order_w,
            state_of(obj.knots_u),
            state_of(obj.knots_w),
            state_of(obj.weights),
        )
    if isinstance(obj, np.ndarray):
        data = obj.tobytes() if obj.dtype != object else repr(obj.tolist())
        return ("array", obj.dtype.str, obj.shape, data)
    if isinstance(obj, dict):
        return ("dict", tuple((k, state_of(v)) for k, v in obj.items()))
    if isinstance(obj, (list, tuple)):
        return (type(obj).__name__, tuple(state_of(v) for v in obj))
    return ("value", repr(obj))


def refused(call, exc_type, *texts, unchanged=()):
    """Assert that ``call()`` refuses: exactly ``exc_type``, one line naming every text, nothing changed.

    The house rule for bad input (CONTRIBUTING, "Validation"): ONE
    ``TypeError``/``ValueError`` (``NetIndexError`` for an index out of
    range), of exactly that class (not a subclass, not a wrapper), whose
    one-line message holds every fragment in ``texts`` (the argument's name,
    the index, the value, what was expected); every object in ``unchanged``
    (the caller's inputs, the objects it holds) is the same, bit for bit,
    after the call as before (see :func:`state_of`).  Returns the message.
    """
    before = [state_of(v) for v in unchanged]
    with pytest.raises(Exception) as info:
        call()
    error = info.value
    assert type(error) is exc_type, (
        f"expected {exc_type.__name__}, got {type(error).__name__}: {error}"
    )
    message = str(error)
    assert "\n" not in message, f"a message of more than one line: {message!r}"
    for text in texts:
        assert text in message, f"{text!r} not in {message!r}"
    after = [state_of(v) for v in unchanged]
    for k, (old, new) in enumerate(zip(before, after)):
        assert old == new, f"the refused call changed unchanged[{k}]"
    return message


# -- knot vectors ------------------------------------------------------------
def random_knots(rng, n_ctrl, order, clamped=None, max_mult=None):
    """A random valid knot vector of length ``n_ctrl + order`` on a small integer grid.

    Knots are drawn from multiples of 1/4 so that repeated knots repeat
    exactly; interior multiplicities go up to ``max_mult`` (default
    ``order``, i.e. discontinuous basis functions are included).  With
    ``clamped`` the end knots have multiplicity ``order``.
    """
    if clamped is None:
        clamped = bool(rng.integers(2))
    max_mult = order if max_mult is None else max_mult
    n_knots = n_ctrl + order
    while True:
        if clamped:
            n_inner = n_ctrl - order
            inner = []
            while len(inner) < n_inner:
                value = int(rng.integers(1, 40))
                mult = int(rng.integers(1, max_mult + 1))
                if value in inner:
                    continue
                inner += [value] * min(mult, n_inner - len(inner))
            grid = [0] * order + sorted(inner) + [40] * order
        else:
            grid = []
            while len(grid) < n_knots:
                value = int(rng.integers(-20, 60))
                mult = int(rng.integers(1, max_mult + 1))
                if value in grid:
                    continue
                grid += [value] * min(mult, n_knots - len(grid))
            grid.sort()
        knots = np.array(grid, dtype=float) / 4.0
        if knots[order - 1] < knots[n_ctrl]:
            return knots


@st.composite
def knot_vectors(draw, min_order=1, max_order=5, max_extra=4, clamped=None):
    """Hypothesis strategy: ``(knots, order)`` for a valid (possibly unclamped) knot vector."""
    order = draw(st.integers(min_order, max_order))
    n_ctrl = order + draw(st.integers(0, max_extra))
    seed = draw(st.integers(0, 2**32 - 1))
    is_clamped = draw(st.booleans()) if clamped is None else clamped
    return random_knots(
        np.random.default_rng(seed), n_ctrl, order, clamped=is_clamped
    ), order


def params_in_range(knots, order, n=25, rng=None, include_knots=True):
    """Parameters covering the range: both ends, every knot inside it, and random points."""
    lo, hi = float(knots[order - 1]), float(knots[len(knots) - order])
    pts = [lo, hi]
    if include_knots:
        pts += [float(v) for v in knots if lo <= v <= hi]
    rng = np.random.default_rng(0) if rng is None else rng
    pts += list(rng.uniform(lo, hi, n))
    return np.array(sorted(pts))


# -- control nets -----------------------------------------------------------
unit = st.floats(0.0, 1.0, allow_nan=False, allow_infinity=False)
coord = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)


@st.composite
def control_nets(
    draw, n_u=None, n_w=None, max_points=6, coords=coord, memberships=unit
):
    """Hypothesis strategy: a ControlNet of shape ``(n_u, n_w)`` (drawn when None)."""
    from nblib import ControlNet

    n_u = draw(st.integers(1, max_points)) if n_u is None else n_u
    n_w = draw(st.integers(1, max_points)) if n_w is None else n_w

    def grid(elements):
        return draw(
            st.lists(
                st.lists(elements, min_size=n_w, max_size=n_w),
                min_size=n_u,
                max_size=n_u,
            )
        )

    return ControlNet(
        x=grid(coords),
        y=grid(coords),
        truth=grid(memberships),
        indeterminacy=grid(memberships),
        falsity=grid(memberships),
    )


def simple_net(n_u=4, n_w=4, seed=0):
    """A deterministic valid net for the error tests."""
    from nblib import ControlNet

    rng = np.random.default_rng(seed)
    return ControlNet(
        x=rng.normal(size=(n_u, n_w)),
        y=rng.normal(size=(n_u, n_w)),
        truth=rng.uniform(size=(n_u, n_w)),
        indeterminacy=rng.uniform(size=(n_u, n_w)),
        falsity=rng.uniform(size=(n_u, n_w)),
    )


def F(num, den=1):
    """Shorthand for :class:`fractions.Fraction`."""
    return Fraction(num, den)


def case_id(value):
    """A parametrize id that is the same in every process: ``repr`` without memory addresses.

    pytest-xdist refuses a run whose workers collected different ids, and the repr of a plain
    object, a generator or a class instance names its address (``<object object at 0x7f...>``).
    """
    import re

    return re.sub(r" at 0x[0-9a-fA-F]+", "", repr(value))


# -- the repository's tools --------------------------------------------------
REPO = __import__("pathlib").Path(__file__).resolve().parents[1]


def load_tool(name):
    """``tools/<name>.py`` (a script, not a package) as a module, loaded once per process.

    It is registered in ``sys.modules`` under its name, so a tool that imports another by
    name (``build_book`` imports ``nbtool``) and the tests share one instance.
    """
    import importlib.util

    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, REPO / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        del sys.modules[name]
        raise
    return module
