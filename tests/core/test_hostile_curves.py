"""Hostile input for curves, de Boor, refinement, degree elevation, hodographs and control polygons.

The categories of the robustness issue, each with several inputs.  Every
refusal asserts the exception type, that the message names the argument (and
index) and the value, and that nothing was changed (the objects and the
caller's inputs compare equal, bit for bit, before and after).  Expected
values come from mathematics (exact Fractions, a power-of-two rescaling of
the same curve, hand-derived numbers) or from scipy.
"""

from __future__ import annotations

import copy
import math
import pickle
import types
from fractions import Fraction

import numpy as np
import pytest
from conftest import refused, state_of
from scipy.interpolate import BSpline

from nblib import ControlPolygon, NBSplineCurve, NBSplineSurface, de_boor, paper_example
from nblib.refine import clamp, elevate_degree, hodograph, insert_knot, refine
from nblib.surface import isocurve

FIELDS = ("x", "y", "truth", "indeterminacy", "falsity")


def _polygon(n=4):
    return ControlPolygon(
        x=list(range(n)),
        y=[0, 1, 1, 0, 2, 1][:n],
        truth=[0.9, 0.5, 0.4, 0.2, 0.3, 0.1][:n],
        indeterminacy=[0.1, 0.2, 0.3, 0.1, 0.2, 0.1][:n],
        falsity=[0.0, 0.3, 0.5, 0.8, 0.1, 0.2][:n],
    )


# -- silent wrong results --------------------------------------------------------------------------
TINY_RATIOS = [
    ([5e-324, 1, 1, 1], "weights[0] = 5e-324"),
    ([1, 1, 1e-310, 1], "weights[2] = 1e-310"),
    ([1e-300, 1e300, 1, 1], "weights[0] = 1e-300"),
    ([1, 1e200, 1e-200, 1], "weights[2] = 1e-200"),
]


@pytest.mark.parametrize("weights, named", TINY_RATIOS)
def test_a_weight_ratio_that_cannot_be_evaluated_is_refused(weights, named):
    poly = _polygon()
    w = list(weights)
    refused(
        lambda: NBSplineCurve(poly, 3, weights=w),
        ValueError,
        named,
        "times the largest weight",
        unchanged=[poly, w],
    )
    refused(
        lambda: insert_knot(
            [0, 0, 0, 0.5, 1, 1, 1], 3, poly.as_array(), 0.25, weights=w
        ),
        ValueError,
        named,
        unchanged=[w],
    )
    # the surface refuses the same ratio with the same words (the weights as the first row of its net)
    net_w = np.ones((4, 4))
    net_w[0] = weights
    refused(
        lambda: NBSplineSurface(paper_example(), 4, 3, weights=net_w),
        ValueError,
        named.replace("[", "[0, ").replace("weights[0, 0]", "weights[0, 0]"),
        "times the largest weight",
        unchanged=[net_w],
    )


def test_a_small_but_representable_weight_ratio_evaluates_exactly():
    # weights (1e-300, 1, 1, 1): the first point has essentially no pull; compare with the exact quotient
    poly, w = _polygon(), [1e-300, 1.0, 1.0, 1.0]
    t = np.array([0.0, 0.3, 0.7, 1.0])
    got = NBSplineCurve(poly, 3, weights=w).evaluate(t)
    knots = [0, 0, 0, 0.5, 1, 1, 1]
    for f in FIELDS:
        num = BSpline(knots, np.asarray(w) * poly.field(f), 2)(t)
        den = BSpline(knots, np.asarray(w), 2)(t)
        assert np.allclose(got[f], num / den, rtol=1e-14, atol=1e-14), f


A, B = (
    Fraction(1, 3) + Fraction(1, 10**30),
    Fraction(1, 3),
)  # a > b, and float(a) == float(b)
EXACT_DISORDER = [
    ("de_boor", lambda k, P: de_boor(k, 3, P, Fraction(1, 2))),
    ("insert_knot", lambda k, P: insert_knot(k, 3, P, Fraction(1, 2))),
    ("refine", lambda k, P: refine(k, 3, P, [Fraction(1, 2), Fraction(3, 4)])),
    ("elevate_degree", lambda k, P: elevate_degree(k, 3, P)),
    ("clamp", lambda k, P: clamp(k, 3, P)),
    ("hodograph", lambda k, P: hodograph(k, 3, P)),
]


@pytest.mark.parametrize(
    "name, call", EXACT_DISORDER, ids=[c[0] for c in EXACT_DISORDER]
)
def test_exact_knots_out_of_order_are_refused(name, call):
    assert float(A) == float(B) and A > B
    knots, P = [0, 0, 0, A, B, 1, 1, 1], [0, 1, 2, 3, 4]
    refused(
        lambda: call(knots, P),
        ValueError,
        "knots must be non-decreasing",
        "knots[4] = 1/3",
        "knots[3] = ",
        unchanged=[knots, P],
    )


def test_exact_knots_in_order_still_work_exactly():
    knots, P = [0, 0, 0, B, A, 1, 1, 1], [0, 1, 2, 3, 4]
    new = insert_knot(knots, 3, P, Fraction(1, 2))
    t = Fraction(2, 3)
    assert (
        de_boor(list(new.knots), 3, list(new.control), t).point
        == de_boor(knots, 3, P, t).point
    )


def _json_with(poly, old, new):
    text = poly.to_json()
    assert old in text
    return text.replace(old, new, 1)


JSON_CASES = [
    ('"version": 1', '"version": 2', "version = 2"),
    ('"version": 1', '"version": true', "version = True"),
    ('"version": 1', '"version": "1"', "version = '1'"),
    ('"length": 4', '"length": 4, "colour": "red"', "unknown keys ['colour']"),
    ('"length": 4', '"length": 4, "weights": [1, 1, 1, 1]', "unknown keys ['weights']"),
    ('"length": 4', '"length": 4, "length": 4', "repeats the keys ['length']"),
    ('"length": 4', '"length": 4, "truth": [0, 0, 0, 0]', "repeats the keys ['truth']"),
    ('"length": 4', '"length": 5', "length 5"),
]


@pytest.mark.parametrize("old, new, named", JSON_CASES)
def test_polygon_json_refuses_what_the_net_refuses(old, new, named):
    poly = _polygon()
    text = _json_with(poly, old, new)
    refused(
        lambda: ControlPolygon.from_json(text),
        ValueError,
        named,
        unchanged=[poly, text],
    )


PROVENANCE = [
    {f: ["printed", "corrected", "user", "reconstructed"] for f in FIELDS},
    {f: ["user"] * 4 for f in FIELDS},
    {
        **{f: ["printed"] * 4 for f in FIELDS},
        "truth": ["corrected", "printed", "printed", "user"],
    },
]


@pytest.mark.parametrize("provenance", PROVENANCE)
def test_polygon_round_trips_are_exact_with_provenance(provenance):
    base = _polygon()
    poly = ControlPolygon(
        *(
            base.field(f) + (np.float64(0.1) if f in ("x", "y") else 0.0)
            for f in FIELDS
        ),
        provenance=provenance,
    )
    for back in (
        ControlPolygon.from_json(poly.to_json()),
        ControlPolygon.from_csv(poly.to_csv()),
    ):
        assert back == poly
        assert all(back.provenance[f].tolist() == list(provenance[f]) for f in FIELDS)
        assert all(
            np.array_equal(back.field(f).view(np.uint64), poly.field(f).view(np.uint64))
            for f in FIELDS
        )
    edited = poly.replace("falsity", 2, 0.125)
    assert ControlPolygon.from_csv(edited.to_csv()).provenance["falsity"][2] == "user"


BAD_VALUES = [
    (
        {0.5: "x"},
        TypeError,
        "values must be an ordered sequence of real numbers, got dict",
    ),
    ({0.25, 0.5}, TypeError, "got set"),
    ("0.5", TypeError, "values must be a sequence of numbers, got str"),
    ([0.25, True], TypeError, "values[1] = True"),
    ([0.25, "0.5"], TypeError, "values[1] = '0.5'"),
    ([0.25, float("nan")], ValueError, "values[1] = nan"),
    (0.5, TypeError, "values must be a sequence of numbers, got float"),
]


@pytest.mark.parametrize(
    "values, exc, named", BAD_VALUES, ids=[repr(v[0]) for v in BAD_VALUES]
)
def test_refine_refuses_values_that_are_not_a_sequence_of_numbers(values, exc, named):
    curve = NBSplineCurve(_polygon(), 3)
    refused(lambda: curve.refine(values), exc, named, unchanged=[curve, values])
    refused(
        lambda: refine([0, 0, 1, 1], 2, [0.0, 1.0], values),
        exc,
        named,
        unchanged=[values],
    )


@pytest.mark.parametrize("keep_range", ["no", "", 1, 0.0, None, np.array([True])])
def test_elevate_degree_keep_range_must_be_a_bool(keep_range):
    knots, P = [0, 0, 1, 1], [0.0, 1.0]
    refused(
        lambda: elevate_degree(knots, 2, P, keep_range=keep_range),
        TypeError,
        f"keep_range = {keep_range!r}",
        "expected True or False",
        unchanged=[knots, P],
    )


BOOLS = [
    (
        lambda c: NBSplineCurve(c.polygon, 3, weights=[True, 1, 1, 1]),
        TypeError,
        "weights[0] = True",
    ),
    (
        lambda c: NBSplineCurve(
            c.polygon, 3, weights=np.array([1, 1, 1, 1], dtype=bool)
        ),
        TypeError,
        "weights[0] = True",
    ),
    (lambda c: NBSplineCurve(c.polygon, True), TypeError, "order = True"),
    (lambda c: c.evaluate([0.5], derivative=True), TypeError, "derivative = True"),
    (lambda c: c.evaluate(False), TypeError, "t = False"),
    (lambda c: c.insert_knot(True), TypeError, "t = True"),
    (lambda c: c.insert_knot(0.5, times=True), TypeError, "times = True"),
    (lambda c: c.elevate_degree(True), TypeError, "times = True"),
    (lambda c: c.polygon.replace("truth", 1, True), TypeError, "truth[1] = True"),
    (lambda c: c.polygon.replace("x", True, 0.5), TypeError, "i = True"),
]


@pytest.mark.parametrize("call, exc, named", BOOLS)
def test_bools_are_refused_where_numbers_are_expected(call, exc, named):
    curve = NBSplineCurve(_polygon(), 3)
    refused(lambda: call(curve), exc, named, unchanged=[curve])


# -- NaN or inf from finite input --------------------------------------------------------------------
def _huge_polygon(values):
    n = len(values)
    return ControlPolygon(values, [0.0] * n, [0.5] * n, [0.5] * n, [0.5] * n)


@pytest.mark.parametrize(
    "x",
    [
        [1.7e308, 1.7e308, -1.7e308, 1.7e308],
        [np.finfo(float).max] * 4,
        [
            -np.finfo(float).max,
            np.finfo(float).max,
            -np.finfo(float).max,
            np.finfo(float).max,
        ],
        [1e308, 1.5e308, 1.7e308, 1.79e308],
    ],
)
@pytest.mark.parametrize("weights", [None, [1.0, 2.0, 0.5, 1.0]])
def test_values_near_the_largest_float_are_finite_and_right(x, weights):
    curve = NBSplineCurve(_huge_polygon(x), 3, weights=weights)
    t = np.linspace(0.0, 1.0, 41)
    got = curve.evaluate(t).x
    assert np.isfinite(got).all()
    # the same curve on control values scaled by 2**-1024 (exact), evaluated by scipy, scaled back
    small = np.ldexp(np.asarray(x), -1024)
    knots = [0, 0, 0, 0.5, 1, 1, 1]
    w = np.ones(4) if weights is None else np.asarray(weights)
    with np.errstate(
        over="ignore"
    ):  # the largest float itself: rounds past it by a hair
        expected = np.ldexp(
            BSpline(knots, w * small, 2)(t) / BSpline(knots, w, 2)(t), 1024
        )
    top = np.finfo(float).max
    assert np.allclose(got, np.clip(expected, -top, top), rtol=1e-13, atol=0)
    # refinement and elevation keep them finite too
    for new in (
        curve.insert_knot(0.3),
        curve.refine([0.2, 0.6, 0.6]),
        curve.elevate_degree(),
    ):
        assert np.isfinite(new.polygon.x).all()
        assert np.allclose(new.evaluate(t).x, got, rtol=1e-12, atol=1e-13 * top)


def test_a_representable_derivative_of_huge_values_is_computed():
    # x = (1.5e308, -1.5e308, 1.5e308) on spans of length 1e10: the differences overflow, the derivative is -3e298
    curve = NBSplineCurve(
        _huge_polygon([1.5e308, -1.5e308, 1.5e308]), 2, [0, 0, 1e10, 2e10, 2e10]
    )
    for got in (
        curve.evaluate([0.5e10, 1.5e10], derivative=1).x,
        curve.hodograph().evaluate([0.5e10, 1.5e10]).x,
    ):
        assert got.tolist() == [-3e298, 3e298]


OVERFLOWS = [
    # (x values, order, knots, derivative): the true derivative is beyond the largest float
    ([1.7e308, -1.7e308, 1.7e308, -1.7e308], 3, None, 1),
    ([0.0, 1.0, 0.0, 1.0], 3, [0, 0, 0, 1e-300, 2e-300, 2e-300, 2e-300], 2),
    ([0.0, 1e10, 0.0, 1e10], 4, [0, 0, 0, 0, 1e-300, 1e-300, 1e-300, 1e-300], 3),
]


@pytest.mark.parametrize("x, order, knots, derivative", OVERFLOWS)
def test_a_derivative_beyond_the_float_range_is_refused(x, order, knots, derivative):
    curve = NBSplineCurve(_huge_polygon(x), order, knots)
    lo, hi = curve.range
    t = [lo, (lo + hi) / 2]
    refused(
        lambda: curve.evaluate(t, derivative=derivative),
        ValueError,
        "evaluate: the x values",
        "overflow the float range",
        unchanged=[curve, t],
    )
    if derivative == 1:
        refused(
            curve.hodograph,
            ValueError,
            "hodograph: the x values",
            "overflow",
            unchanged=[curve],
        )
        refused(
            lambda: hodograph(curve.knots, order, np.asarray(x)),
            ValueError,
            "overflow the float range",
            unchanged=[x],
        )


# -- immutability that holds ----------------------------------------------------------------------------
def _arrays_of_results():
    curve = NBSplineCurve(_polygon(), 3, weights=[1.0, 2.0, 1.0, 1.0])
    plain = NBSplineCurve(_polygon(), 3)
    surface = NBSplineSurface(paper_example(), 4, 3)
    scheme = plain.de_boor(0.3)
    exact = refine([0, 0, 1, 1], 2, [0, 1], [Fraction(1, 2)])
    floats = refine([0, 0, 1, 1], 2, [0.0, 1.0], [0.5], weights=[1.0, 2.0])
    hodo = plain.hodograph()
    points = curve.evaluate([0.2, 0.4])
    grid = surface.evaluate([0.1, 0.2], [0.3])
    paired = surface.evaluate_at([0.1], [0.3])
    yield "curve.knots", curve.knots
    yield "curve.weights", curve.weights
    yield "polygon.truth", curve.polygon.truth
    yield "polygon.as_net().truth", curve.polygon.as_net().truth
    for f in ("t",) + FIELDS:
        yield f"CurvePoints.{f}", points[f] if f != "t" else points.t
    for f in FIELDS:
        yield f"SurfaceGrid.{f}", grid[f]
        yield f"SurfacePoints.{f}", paired[f]
    yield "SurfaceGrid.u", grid.u
    yield "surface.knots_u", surface.knots_u
    yield "DeBoorScheme.levels[0]", scheme.levels[0]
    yield "DeBoorScheme.alphas[1]", scheme.alphas[1]
    yield "Refinement.knots (float)", floats.knots
    yield "Refinement.control (float)", floats.control
    yield "Refinement.weights", floats.weights
    yield "Refinement.knots (exact)", exact.knots
    yield "Refinement.control (exact)", exact.control
    yield "Hodograph.knots", hodo.knots
    yield "Hodograph.control['truth']", hodo.control["truth"]
    yield "curve.insert_knot(0.4).knots", plain.insert_knot(0.4).knots


@pytest.mark.parametrize(
    "name, arr", list(_arrays_of_results()), ids=[n for n, _ in _arrays_of_results()]
)
def test_result_arrays_stay_read_only(name, arr):
    before = arr.copy()
    with pytest.raises(ValueError, match="read-only"):
        arr[0] = arr[-1]
    with pytest.raises(ValueError, match="cannot set WRITEABLE flag"):
        arr.flags.writeable = True
    assert np.array_equal(arr, before)


def _objects():
    plain = NBSplineCurve(_polygon(), 3)
    yield "NBSplineCurve", plain
    yield "rational NBSplineCurve", NBSplineCurve(_polygon(), 3, weights=[1, 2, 1, 1])
    yield "ControlPolygon", _polygon()
    yield (
        "ControlPolygon with provenance",
        ControlPolygon(
            *(_polygon().field(f) for f in FIELDS), provenance=PROVENANCE[0]
        ),
    )
    yield "Hodograph", plain.hodograph()
    yield "DeBoorScheme", plain.de_boor(0.3)
    yield "CurvePoints", plain.evaluate([0.1, 0.9])
    yield "Refinement", refine([0, 0, 1, 1], 2, [0, 1], [Fraction(1, 2)])


def _same(a, b):
    if isinstance(a, NBSplineCurve):
        return state_of(a) == state_of(b)
    if isinstance(a, ControlPolygon):
        return a == b and a.to_json() == b.to_json()
    names = a.__dataclass_fields__

    def plain(v):
        return dict(v) if isinstance(v, types.MappingProxyType) else v

    return all(
        state_of(plain(getattr(a, n))) == state_of(plain(getattr(b, n))) for n in names
    )


@pytest.mark.parametrize("name, obj", list(_objects()), ids=[n for n, _ in _objects()])
@pytest.mark.parametrize("how", ["copy", "deepcopy", "pickle"])
def test_copies_and_pickles_work_and_stay_frozen(name, obj, how):
    twin = {
        "copy": copy.copy,
        "deepcopy": copy.deepcopy,
        "pickle": lambda o: pickle.loads(pickle.dumps(o)),
    }[how](obj)
    assert type(twin) is type(obj) and _same(obj, twin)
    with pytest.raises(AttributeError):
        twin.order = 7
    arrays = [
        v
        for v in (
            getattr(twin, n, None)
            for n in ("knots", "t", "truth", "control", "weights", "x")
        )
        if isinstance(v, np.ndarray)
    ]
    if isinstance(twin, NBSplineCurve):
        arrays += [twin.polygon.truth]
    for arr in arrays:
        with pytest.raises(ValueError, match="cannot set WRITEABLE flag"):
            arr.flags.writeable = True


def test_a_result_mapping_cannot_be_edited():
    hodo = NBSplineCurve(_polygon(), 3).hodograph()
    with pytest.raises(TypeError):
        hodo.control["truth"] = np.zeros(3)
    points = NBSplineCurve(_polygon(), 3).evaluate([0.5])
    with pytest.raises(AttributeError):
        points.truth = np.zeros(1)


# -- messages that name the caller's argument ---------------------------------------------------------
NAMED = [
    (
        lambda c, s: s.insert_knot(1.5),
        ValueError,
        "value = 1.5 is outside the parameter range",
    ),
    (
        lambda c, s: s.insert_knot(0.5, direction="w", times=4),
        ValueError,
        "value = 0.5 already has multiplicity 1",
    ),
    (lambda c, s: s.insert_knot("0.5"), TypeError, "value = '0.5'"),
    (lambda c, s: s.evaluate(1.5, [0.5]), ValueError, "u = 1.5 is outside"),
    (lambda c, s: s.evaluate([0.5], -0.25), ValueError, "w = -0.25 is outside"),
    (lambda c, s: s.evaluate([0.5, 1.5], [0.5]), ValueError, "u[1] = 1.5 is outside"),
    (lambda c, s: s.isocurve(u=1.5), ValueError, "u = 1.5 is outside"),
    (
        lambda c, s: isocurve("x", u=0.5),
        TypeError,
        "surface must be an NBSplineSurface, got str",
    ),
    (
        lambda c, s: c.evaluate(2.0),
        ValueError,
        "t = 2.0 is outside the parameter range [0.0, 1.0]",
    ),
    (lambda c, s: c.evaluate([0.1, 2.0]), ValueError, "t[1] = 2.0 is outside"),
    (lambda c, s: c.hodograph().evaluate(-1.0), ValueError, "t = -1.0 is outside"),
    (
        lambda c, s: c.insert_knot(1.5),
        ValueError,
        "t = 1.5 is outside the parameter range",
    ),
    (lambda c, s: c.refine([0.5, 2.0, 0.1]), ValueError, "values[1] = 2.0 is outside"),
    (
        lambda c, s: c.refine([0.5, 0.5, 0.5, 0.25]),
        ValueError,
        "values[0] = 0.5 already has multiplicity 1",
    ),
    (lambda c, s: ControlPolygon.from_points([]), ValueError, "points is empty"),
    (
        lambda c, s: ControlPolygon.from_points(5),
        TypeError,
        "points must be a sequence",
    ),
    (
        lambda c, s: ControlPolygon.from_csv(
            c.polygon.to_csv().replace("\n1,", "\n\n\n1,").replace(",0.5,", ",x5,")
        ),
        ValueError,
        "CSV line 5",
    ),
]


@pytest.mark.parametrize("call, exc, named", NAMED)
def test_messages_name_the_callers_argument(call, exc, named):
    curve, surface = (
        NBSplineCurve(_polygon(), 3),
        NBSplineSurface(paper_example(), 4, 3),
    )
    refused(lambda: call(curve, surface), exc, named, unchanged=[curve, surface])


# -- requests that grow without bound ---------------------------------------------------------------------
GROWTH = [
    (
        lambda c: c.elevate_degree(10**6),
        ValueError,
        "times = 1000000 would raise order 3",
    ),
    (
        lambda c: c.insert_knot(0.5, times=10**9),
        ValueError,
        "inserting it 1000000000 more times",
    ),
    (
        lambda c: c.evaluate([0.5], derivative=10**9),
        ValueError,
        "derivative = 1000000000",
    ),
    (
        lambda c: elevate_degree(c.knots, 3, c.polygon.as_array(), 10**12),
        ValueError,
        "order + times <= 128",
    ),
]


@pytest.mark.parametrize("call, exc, named", GROWTH)
def test_runaway_requests_are_refused_before_the_work(call, exc, named):
    curve = NBSplineCurve(_polygon(), 3)
    refused(lambda: call(curve), exc, named, unchanged=[curve])


def test_many_knots_at_once_equal_the_one_by_one_insertion():
    # near-linear refinement is measured in benchmarks/curve_bench.py; here: 2,000 knots, same curve as scipy
    rng = np.random.default_rng(7)
    curve = NBSplineCurve(_polygon(6), 4, [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1])
    values = rng.uniform(0, 1, 2000)
    new = curve.refine(values)
    assert len(new.polygon) == 6 + 2000 and math.isclose(new.knots[-1], 1.0)
    t = rng.uniform(0, 1, 101)
    for f in FIELDS:
        expected = BSpline(curve.knots, curve.polygon.field(f), 3)(t)
        assert np.allclose(new.evaluate(t)[f], expected, rtol=0, atol=1e-12)
