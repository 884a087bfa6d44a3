"""Knot insertion, degree elevation, hodograph (nblib.refine and the curve/surface methods).

Expected values: scipy's FITPACK knot insertion (``scipy.interpolate.insert``),
the unique spline on the elevated knot vector solved independently with scipy
(interpolation at the Greville abscissae), exact rationals (the NURBS Book's
example 5.1, Bernstein elevation by hand), scipy's ``BSpline.derivative``,
and evaluation of the unrefined object.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from conftest import (
    FAST,
    SURFACE,
    F,
    control_nets,
    knot_vectors,
    params_in_range,
    random_knots,
)
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline, insert, make_interp_spline

from nblib import (
    ControlPolygon,
    NBSplineCurve,
    NBSplineSurface,
    basis_matrix,
    cylinder_patch,
    de_boor,
    greville,
    paper_example,
)
from nblib.refine import (
    clamp,
    elevate_degree,
    hodograph,
    insert_knot,
    multiplicity,
    refine,
)

MEMBERSHIPS = ("truth", "indeterminacy", "falsity")


def _evaluate(knots, order, control, t):
    return basis_matrix(t, np.asarray(knots, dtype=float), order) @ np.asarray(
        control, dtype=float
    )


# -- knot insertion -----------------------------------------------------------------
def test_nurbs_book_example_5_1():
    # Piegl & Tiller, ex. 5.1: degree 3, U = {0,0,0,0,1,2,3,4,5,5,5,5}, insert u = 5/2 (span 5):
    # alpha_3 = 5/6, alpha_4 = 1/2, alpha_5 = 1/6;  Q_3 = 5/6 P_3 + 1/6 P_2,  Q_4 = 1/2 P_4 + 1/2 P_3,
    # Q_5 = 1/6 P_5 + 5/6 P_4, Q_0..2 = P_0..2, Q_6..8 = P_5..7.
    knots = [0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5]
    P = np.eye(
        8, dtype=int
    ).tolist()  # unit control points: the rows are the coefficients
    new = insert_knot(knots, 4, P, F(5, 2))
    Q = np.array(new.control)
    expected = np.zeros((9, 8), dtype=object)
    for i in range(3):
        expected[i, i] = 1
    expected[3, 2], expected[3, 3] = F(1, 6), F(5, 6)
    expected[4, 3], expected[4, 4] = F(1, 2), F(1, 2)
    expected[5, 4], expected[5, 5] = F(5, 6), F(1, 6)
    for i in range(6, 9):
        expected[i, i - 1] = 1
    assert (Q == expected).all()
    assert list(new.knots) == [0, 0, 0, 0, 1, 2, F(5, 2), 3, 4, 5, 5, 5, 5]


def test_insertion_points_are_the_first_de_boor_level():
    knots, P, t = [0, 0, 0, 1, 2, 3, 3, 3], [F(v) for v in (1, 5, -2, 7, 4)], F(3, 2)
    scheme = de_boor(knots, 3, P, t)
    new = insert_knot(knots, 3, P, t)
    s, p = scheme.span, 2
    assert list(new.control[s - p + 1 : s + 1]) == list(scheme[1])
    # inserting degree times gives the curve point itself as a control point
    full = insert_knot(knots, 3, P, t, times=2)
    assert scheme.point in list(full.control)


@FAST
@given(knot_vectors(min_order=2, max_order=6, clamped=True), st.integers(0, 2**32 - 1))
def test_insertion_against_fitpack(kv, seed):
    knots, order = kv
    degree = order - 1
    n_ctrl = len(knots) - order
    rng = np.random.default_rng(seed)
    c = rng.normal(size=n_ctrl)
    lo, hi = knots[order - 1], knots[n_ctrl]
    t = float(rng.uniform(lo, hi))
    if (
        multiplicity(knots, t) + 1 > degree
    ):  # FITPACK's insert needs multiplicity <= degree afterwards
        return
    t_new, c_new, _ = insert(t, (knots, np.concatenate([c, np.zeros(order)]), degree))
    ours = insert_knot(knots, order, c, t)
    assert np.array_equal(ours.knots, t_new)
    assert np.allclose(
        ours.control, c_new[: n_ctrl + 1], rtol=0, atol=1e-12 * (1 + np.abs(c).max())
    )


@FAST
@given(knot_vectors(max_order=5), st.integers(0, 2**32 - 1), st.integers(1, 3))
def test_insertion_keeps_the_curve(kv, seed, times):
    knots, order = kv
    n_ctrl = len(knots) - order
    rng = np.random.default_rng(seed)
    P = rng.normal(size=(n_ctrl, 2))
    lo, hi = knots[order - 1], knots[n_ctrl]
    t = float(
        rng.choice(
            [rng.uniform(lo, hi), knots[int(rng.integers(order - 1, n_ctrl + 1))]]
        )
    )
    if multiplicity(knots, t) + times > order:
        with pytest.raises(ValueError, match="multiplicity"):
            insert_knot(knots, order, P, t, times)
        return
    new = insert_knot(knots, order, P, t, times)
    assert len(new.knots) == len(knots) + times and new.control.shape == (
        n_ctrl + times,
        2,
    )
    assert multiplicity(new.knots, t) == multiplicity(knots, t) + times
    params = params_in_range(knots, order, n=20, rng=rng)
    assert np.allclose(
        _evaluate(new.knots, order, new.control, params),
        _evaluate(knots, order, P, params),
        rtol=0,
        atol=1e-12 * (1 + np.abs(P).max()),
    )


def test_insertion_exact_with_fractions():
    knots = [0, 0, 0, F(1, 3), 1, 1, 1]
    P = [F(1, 2), F(3, 4), F(1, 5), F(9, 10)]
    new = insert_knot(knots, 3, P, F(2, 3), times=2)
    for t in (F(1, 7), F(1, 2), F(5, 6)):
        assert (
            de_boor(list(new.knots), 3, list(new.control), t).point
            == de_boor(knots, 3, P, t).point
        )


def test_rational_insertion_keeps_the_quarter_circle():
    w = np.array([1.0, np.sqrt(0.5), 1.0])
    P = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    knots = [0, 0, 0, 1, 1, 1]
    new = insert_knot(knots, 3, P, 0.3, times=2, weights=w)
    t = np.linspace(0, 1, 101)
    Nw = basis_matrix(t, new.knots, 3) * new.weights
    xy = (Nw @ new.control) / Nw.sum(axis=1)[:, None]
    assert np.abs(np.hypot(xy[:, 0], xy[:, 1]) - 1).max() < 1e-15
    assert np.all(new.weights > 0)


@pytest.mark.parametrize(
    "call, error, text",
    [
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], 1.5),
            ValueError,
            "outside the parameter range",
        ),
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], -0.1),
            ValueError,
            "outside the parameter range",
        ),
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], 1.0),
            ValueError,
            "multiplicity <= order = 2",
        ),
        (
            lambda: insert_knot([0, 0, 0.5, 1, 1], 2, [0.0, 1.0, 2.0], 0.5, 2),
            ValueError,
            "multiplicity",
        ),
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], 0.5, 0),
            ValueError,
            "times = 0",
        ),
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], 0.5, True),
            TypeError,
            "times",
        ),
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], "0.5"),
            TypeError,
            "t = '0.5'",
        ),
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], 0.5, weights=[1, 0]),
            ValueError,
            "weights[1]",
        ),
        (
            lambda: elevate_degree([0, 0, 1, 1], 2, [0.0, 1.0], 0),
            ValueError,
            "times = 0",
        ),
        (
            lambda: elevate_degree([0, 0, 1, 1], 2, [0.0, 1.0], 10**9),
            ValueError,
            "order + times <= 128",
        ),
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], float("nan")),
            ValueError,
            "t = nan",
        ),
        (
            lambda: insert_knot([0, 0, 1, 1], 2, [0.0, 1.0], 0.5, 10**9),
            ValueError,
            "multiplicity",
        ),
        (
            lambda: refine([0, 0, 1, 1], 2, [0.0, 1.0], [0.5, 2.0]),
            ValueError,
            "values[1] = 2.0",
        ),
        (lambda: hodograph([0, 1], 1, [3.0]), ValueError, "order >= 2"),
    ],
)
def test_bad_input(call, error, text):
    with pytest.raises(error) as info:
        call()
    assert text in str(info.value)


# -- degree elevation ---------------------------------------------------------------
def test_bernstein_elevation_by_hand():
    # cubic Bezier 0, 3, 3, 0 -> quartic: Q_i = i/4 P_{i-1} + (1 - i/4) P_i = 0, 9/4, 3, 9/4, 0
    new = elevate_degree([0, 0, 0, 0, 1, 1, 1, 1], 4, [0, 3, 3, 0])
    assert list(new.control) == [0, F(9, 4), 3, F(9, 4), 0]
    twice = elevate_degree([0, 0, 0, 0, 1, 1, 1, 1], 4, [0, 3, 3, 0], times=2)
    assert list(twice.control) == list(
        elevate_degree(list(new.knots), 5, list(new.control)).control
    )


def _elevated_knots(knots, times):
    out = []
    for v in dict.fromkeys(knots):
        out += [v] * (multiplicity(knots, v) + times)
    return np.array(out, dtype=float)


@FAST
@given(
    knot_vectors(min_order=2, max_order=5, clamped=True),
    st.integers(0, 2**32 - 1),
    st.integers(1, 2),
)
def test_elevation_is_the_unique_spline_on_the_elevated_knots(kv, seed, times):
    """Independent solution: interpolate the original curve at the elevated Greville points with scipy."""
    knots, order = kv
    if (
        max(multiplicity(knots, v) for v in knots[order:-order])
        if len(knots) > 2 * order
        else 0
    ):
        if max(multiplicity(knots, v) for v in knots[order:-order]) >= order:
            return  # a discontinuous curve: scipy's interpolation cannot represent the jump
    n_ctrl = len(knots) - order
    rng = np.random.default_rng(seed)
    P = rng.normal(size=(n_ctrl, 2))
    ours = elevate_degree(knots, order, P, times)
    expected_knots = _elevated_knots(list(knots), times)
    assert np.array_equal(ours.knots, expected_knots)
    g = greville(expected_knots, order + times)
    g[-1] = np.nextafter(g[-1], -np.inf) if g[-1] == expected_knots[-1] else g[-1]
    data = _evaluate(knots, order, P, np.clip(g, knots[0], knots[-1]))
    solved = make_interp_spline(g, data, k=order + times - 1, t=expected_knots)
    assert np.allclose(
        ours.control, solved.c, rtol=0, atol=1e-9 * (1 + np.abs(P).max())
    )
    params = params_in_range(knots, order, n=20, rng=rng)
    assert np.allclose(
        _evaluate(ours.knots, order + times, ours.control, params),
        _evaluate(knots, order, P, params),
        rtol=0,
        atol=1e-11 * (1 + np.abs(P).max()),
    )


@FAST
@given(knot_vectors(max_order=4), st.integers(0, 2**32 - 1))
def test_elevation_keeps_any_curve(kv, seed):
    """Unclamped and discontinuous knot vectors included: the curve on its range is unchanged."""
    knots, order = kv
    n_ctrl = len(knots) - order
    rng = np.random.default_rng(seed)
    P = rng.normal(size=n_ctrl)
    ours = elevate_degree(knots, order, P)
    assert np.array_equal(ours.knots, _elevated_knots(list(knots), 1))
    params = params_in_range(knots, order, n=20, rng=rng)
    # the range of the elevated knots can be wider: where the old range ended at a knot of full
    # multiplicity, the old curve takes its left limit there and the new one (now inside) its right value
    params = params[params < knots[n_ctrl]]
    assert np.allclose(
        _evaluate(ours.knots, order + 1, ours.control, params),
        _evaluate(knots, order, P, params),
        rtol=0,
        atol=1e-10 * (1 + np.abs(P).max()),
    )
    kept = elevate_degree(knots, order, P, keep_range=True)
    lo, hi = knots[order - 1], knots[n_ctrl]
    assert list(kept.knots[: order + 1]) == [lo] * (order + 1) and list(
        kept.knots[-order - 1 :]
    ) == [hi] * (order + 1)
    params = params_in_range(knots, order, n=20, rng=rng)
    assert np.allclose(
        _evaluate(kept.knots, order + 1, kept.control, params),
        _evaluate(knots, order, P, params),
        rtol=0,
        atol=1e-10 * (1 + np.abs(P).max()),
    )


@FAST
@given(knot_vectors(max_order=5), st.integers(0, 2**32 - 1))
def test_clamp_keeps_the_curve(kv, seed):
    knots, order = kv
    n_ctrl = len(knots) - order
    P = np.random.default_rng(seed).normal(size=(n_ctrl, 2))
    new = clamp(knots, order, P)
    lo, hi = knots[order - 1], knots[n_ctrl]
    assert multiplicity(new.knots, lo) == order == multiplicity(new.knots, hi)
    assert new.knots[0] == lo and new.knots[-1] == hi
    params = params_in_range(knots, order, n=20)
    assert np.allclose(
        _evaluate(new.knots, order, new.control, params),
        _evaluate(knots, order, P, params),
        rtol=0,
        atol=1e-10 * (1 + np.abs(P).max()),
    )


def test_elevation_exact_with_fractions():
    knots = [0, 0, 0, F(1, 4), F(1, 4), F(2, 3), 1, 1, 1]
    P = [F(1, 2), F(3, 4), F(1, 5), F(9, 10), F(0), F(1)]
    new = elevate_degree(knots, 3, P, times=2)
    assert [multiplicity(new.knots, v) for v in (0, F(1, 4), F(2, 3), 1)] == [
        5,
        4,
        3,
        5,
    ]
    for t in (F(1, 7), F(1, 4), F(1, 2), F(5, 6), F(1)):
        assert (
            de_boor(list(new.knots), 5, list(new.control), t).point
            == de_boor(knots, 3, P, t).point
        )


# -- the convex-combination theorem -------------------------------------------------------
def _coefficients(operation, knots, order, n_ctrl, *args):
    """The matrix A of a refinement (new control = A @ old), from the unit control points."""
    return np.asarray(operation(knots, order, np.eye(n_ctrl), *args).control)


@FAST
@given(knot_vectors(max_order=5), st.integers(0, 2**32 - 1))
def test_refinement_matrices_are_stochastic(kv, seed):
    knots, order = kv
    n_ctrl = len(knots) - order
    rng = np.random.default_rng(seed)
    lo, hi = knots[order - 1], knots[n_ctrl]
    matrices = [_coefficients(elevate_degree, knots, order, n_ctrl, 1)]
    t = float(rng.uniform(lo, hi))
    if multiplicity(knots, t) < order:
        matrices.append(_coefficients(insert_knot, knots, order, n_ctrl, t))
    clamped = (
        multiplicity(knots, knots[0]) == order
        and multiplicity(knots, knots[-1]) == order
    )
    for A in matrices:
        assert A.min() >= -1e-12
        assert A.sum(axis=1).max() <= 1 + 1e-12
        if (
            clamped or A is matrices[-1] and len(matrices) == 2
        ):  # insertion rows always sum to one
            assert np.allclose(A.sum(axis=1), 1.0, rtol=0, atol=1e-12)


@FAST
@given(knot_vectors(max_order=5), st.integers(0, 2**32 - 1))
def test_refinement_keeps_a_valid_polygon_valid(kv, seed):
    knots, order = kv
    n_ctrl = len(knots) - order
    rng = np.random.default_rng(seed)
    m = (
        rng.choice([0.0, 1.0, 0.5, 0.999999], size=(3, n_ctrl))
        if seed % 2
        else rng.uniform(size=(3, n_ctrl))
    )
    poly = ControlPolygon(rng.normal(size=n_ctrl), rng.normal(size=n_ctrl), *m)
    curve = NBSplineCurve(poly, order, knots)
    t = float(rng.uniform(*curve.range))
    refined = [curve.elevate_degree(int(rng.integers(1, 3)))]
    if multiplicity(knots, t) < order:
        refined.append(curve.insert_knot(t))
    for new in refined:  # constructing the new ControlPolygon already checked [0, 1]
        for name in MEMBERSHIPS:
            old = poly.field(name)
            assert old.min() - 1e-12 <= new.polygon.field(name).min()
            assert new.polygon.field(name).max() <= old.max() + 1e-12


def test_refinement_converges_to_the_curve():
    """Halving every span: the distance from the control points to the curve falls like h^2."""
    rng = np.random.default_rng(3)
    poly = ControlPolygon(*rng.uniform(size=(5, 7)))
    curve = NBSplineCurve(poly, 4)
    gaps = []
    for _ in range(7):
        g = greville(curve.knots, curve.order)
        c = curve.evaluate(g)
        gaps.append(
            max(
                np.abs(curve.polygon.field(f) - c[f]).max() for f in ("x", "y", "truth")
            )
        )
        inner = np.unique(curve.knots)
        curve = curve.refine((inner[:-1] + inner[1:]) / 2)
    ratios = np.array(gaps[:-1]) / np.array(gaps[1:])
    assert np.all(ratios > 2.0) and ratios[-1] > 3.6, (
        ratios
    )  # second order: tends to 4 per halving


# -- hodograph and derivatives ------------------------------------------------------------
@FAST
@given(knot_vectors(min_order=2, max_order=5), st.integers(0, 2**32 - 1))
def test_hodograph_against_scipy(kv, seed):
    knots, order = kv
    n_ctrl = len(knots) - order
    P = np.random.default_rng(seed).normal(size=n_ctrl)
    d = hodograph(knots, order, P)
    try:
        spline = BSpline(np.asarray(knots), P, order - 1).derivative()
    except (
        ValueError
    ):  # scipy refuses a knot of full multiplicity inside; covered in test_curve
        return
    lo, hi = knots[order - 1], knots[n_ctrl]
    t = np.linspace(lo, hi, 15)[1:-1]
    t = t[~np.isin(t, knots)]  # derivatives jump at knots of full multiplicity
    if t.size:
        assert np.allclose(
            _evaluate(d.knots, order - 1, d.control, t),
            spline(t),
            rtol=0,
            atol=1e-9
            * (1 + np.abs(P).max())
            * max(1, 1 / np.diff(np.unique(knots)).min()),
        )


# -- surfaces -------------------------------------------------------------------------
def _same_surface(a, b, n=9):
    u = np.linspace(*a.range_u, n)
    w = np.linspace(*a.range_w, n)
    ga, gb = a.evaluate(u, w), b.evaluate(u, w)
    return max(np.abs(ga[f] - gb[f]).max() for f in ("x", "y") + MEMBERSHIPS)


@pytest.mark.parametrize("direction", ["u", "w"])
def test_surface_insertion_and_elevation_on_the_worked_example(direction):
    s = NBSplineSurface(paper_example(), 4, 3)
    inserted = s.insert_knot(0.3, direction=direction, times=2)
    elevated = s.elevate_degree(direction=direction, times=2)
    n_u, n_w = s.net.shape
    if direction == "u":
        assert inserted.net.shape == (n_u + 2, n_w) and elevated.order_u == 6
        assert elevated.net.shape == (6, 4) and np.array_equal(
            elevated.knots_w, s.knots_w
        )
    else:
        assert inserted.net.shape == (n_u, n_w + 2) and elevated.order_w == 5
        assert elevated.knots_w.tolist() == [
            0,
            0,
            0,
            0,
            0,
            0.5,
            0.5,
            0.5,
            1,
            1,
            1,
            1,
            1,
        ]
    assert _same_surface(s, inserted) < 1e-13
    assert _same_surface(s, elevated) < 1e-13


@SURFACE
@given(
    control_nets(max_points=5), st.integers(0, 2**32 - 1), st.sampled_from(["u", "w"])
)
def test_surface_refinement_property(net, seed, direction):
    rng = np.random.default_rng(seed)
    n_u, n_w = net.shape
    order_u, order_w = int(rng.integers(1, n_u + 1)), int(rng.integers(1, n_w + 1))
    s = NBSplineSurface(
        net,
        order_u,
        order_w,
        random_knots(rng, n_u, order_u),
        random_knots(rng, n_w, order_w),
    )
    lo, hi = s.range_u if direction == "u" else s.range_w
    t = float(rng.uniform(lo, hi))
    knots, order = (s.knots_u, order_u) if direction == "u" else (s.knots_w, order_w)
    results = [s.elevate_degree(direction)]
    if multiplicity(knots, t) < order:
        results.append(s.insert_knot(t, direction))
    for new in results:
        scale = 1 + max(np.abs(net.x).max(), np.abs(net.y).max())
        assert _same_surface(s, new, n=5) < 1e-9 * scale
        for name in MEMBERSHIPS:  # convex combinations: inside the old [min, max]
            assert net.field(name).min() - 1e-12 <= new.net.field(name).min()
            assert new.net.field(name).max() <= net.field(name).max() + 1e-12


def test_rational_surface_refinement():
    patch = cylinder_patch(radius=2.0, height=3.0, n_w=4)
    s = patch.surface
    for new in (
        s.insert_knot(0.4, "u"),
        s.insert_knot(0.7, "w", times=2),
        s.elevate_degree("u"),
        s.elevate_degree("w", 2),
    ):
        assert new.weights is not None
        assert _same_surface(s, new) < 1e-13
        g = new.evaluate(np.linspace(0, 1, 11), np.linspace(0, 1, 5))
        assert np.abs(np.hypot(g.x, g.y) - 2.0).max() < 1e-14


def test_surface_refinement_errors():
    s = NBSplineSurface(paper_example(), 4, 3)
    with pytest.raises(ValueError, match="direction"):
        s.insert_knot(0.5, direction="v")
    with pytest.raises(ValueError, match="outside the parameter range"):
        s.insert_knot(1.5, direction="w")
    with pytest.raises(ValueError, match="multiplicity"):
        s.insert_knot(0.5, direction="w", times=3)
    with pytest.raises(TypeError, match="times"):
        s.elevate_degree("u", times=1.0)


def test_max_errors_for_the_report():
    """Refinement error on a random cubic curve and the worked example (figures quoted in the report)."""
    rng = np.random.default_rng(2026)
    knots = np.concatenate([[0, 0, 0, 0], np.sort(rng.uniform(0, 1, 8)), [1, 1, 1, 1]])
    P = rng.uniform(size=(len(knots) - 4, 5))
    t = np.linspace(0, 1, 2001)
    base = _evaluate(knots, 4, P, t)
    ins = insert_knot(knots, 4, P, 0.37, 3)
    ele = elevate_degree(knots, 4, P, 2)
    assert np.abs(_evaluate(ins.knots, 4, ins.control, t) - base).max() < 1e-15
    assert np.abs(_evaluate(ele.knots, 6, ele.control, t) - base).max() < 1e-14


# -- many knots at once (the Oslo / blossom form) and its exactness ---------------------------
def _values_in_range(rng, knots, order, count):
    """Insertion values on the knot grid (quarters, so repeats are exact) and off it, inside the range."""
    lo, hi = float(knots[order - 1]), float(knots[len(knots) - order])
    grid = [v / 8 for v in range(int(np.ceil(lo * 8)), int(np.floor(hi * 8)) + 1)]
    out = [
        float(rng.choice(grid)) if rng.integers(2) else float(rng.uniform(lo, hi))
        for _ in range(count)
    ]
    return out


def _insert_one_by_one(knots, order, control, values, weights=None):
    """The lesson's Boehm insertion, one value at a time (the reference for `refine`)."""
    new = None
    for v in sorted(values):
        new = insert_knot(knots, order, control, v, weights=weights)
        knots, control, weights = list(new.knots), np.asarray(new.control), new.weights
    return new


@FAST
@given(knot_vectors(max_order=5), st.integers(0, 2**32 - 1), st.integers(1, 8))
def test_refine_equals_boehm_one_by_one_exactly(kv, seed, count):
    knots, order = kv
    rng = np.random.default_rng(seed)
    n_ctrl = len(knots) - order
    exact_knots = [Fraction(v).limit_denominator(8) for v in knots]
    P = [
        [Fraction(int(rng.integers(-9, 10)), int(rng.integers(1, 9))) for _ in range(2)]
        for _ in range(n_ctrl)
    ]
    values = [
        Fraction(v).limit_denominator(64)
        for v in _values_in_range(rng, knots, order, count)
    ]
    merged = sorted(exact_knots + values)
    if max(merged.count(v) for v in merged) > order:
        with pytest.raises(
            ValueError, match=r"values\[\d+\] = .* expected multiplicity <= order"
        ):
            refine(exact_knots, order, P, values)
        return
    ours = refine(exact_knots, order, P, values)
    ref = _insert_one_by_one(exact_knots, order, np.array(P, dtype=object), values)
    assert list(ours.knots) == list(ref.knots) == merged
    assert (
        np.asarray(ours.control) == np.asarray(ref.control)
    ).all()  # exact rationals, equal


@FAST
@given(
    knot_vectors(min_order=2, max_order=6),
    st.integers(0, 2**32 - 1),
    st.integers(1, 30),
)
def test_refine_against_fitpack_one_by_one(kv, seed, count):
    knots, order = kv
    degree, n_ctrl = order - 1, len(knots) - order
    rng = np.random.default_rng(seed)
    c = rng.normal(size=n_ctrl)
    values = sorted(_values_in_range(rng, knots, order, count))
    merged = np.sort(np.concatenate([knots, values]))
    if (
        np.unique(merged, return_counts=True)[1].max() > degree
    ):  # FITPACK needs multiplicity <= degree
        return
    tck = (knots, np.concatenate([c, np.zeros(order)]), degree)
    for v in values:
        tck = insert(v, tck)
    ours = refine(knots, order, c, values)
    assert np.array_equal(ours.knots, tck[0])
    assert np.allclose(
        ours.control,
        tck[1][: n_ctrl + count],
        rtol=0,
        atol=1e-11 * (1 + np.abs(c).max()),
    )


@FAST
@given(
    knot_vectors(max_order=5),
    st.integers(0, 2**32 - 1),
    st.integers(1, 3),
    st.booleans(),
)
def test_elevation_exact_on_any_knots(kv, seed, times, keep_range):
    knots, order = kv
    rng = np.random.default_rng(seed)
    n_ctrl = len(knots) - order
    exact_knots = [Fraction(v).limit_denominator(8) for v in knots]
    P = [
        Fraction(int(rng.integers(-9, 10)), int(rng.integers(1, 9)))
        for _ in range(n_ctrl)
    ]
    new = elevate_degree(exact_knots, order, P, times, keep_range=keep_range)
    lo, hi = exact_knots[order - 1], exact_knots[n_ctrl]
    new_knots = list(new.knots)
    if keep_range:  # the range stays
        assert (
            new_knots[order + times - 1] == lo
            and new_knots[len(new_knots) - order - times] == hi
        )
    # (without keep_range the elevated range is wider: at the old right end a knot of multiplicity
    # `order` is then inside it, where the curve takes its right-hand piece; so hi only with keep_range)
    ends = [lo, hi] if keep_range else [lo]
    for t in ends + [
        lo + (hi - lo) * Fraction(int(a), 17) for a in rng.integers(0, 17, 6)
    ]:
        assert (
            de_boor(new_knots, order + times, list(new.control), t).point
            == de_boor(exact_knots, order, P, t).point
        )


def test_refine_refuses_non_numbers_and_names_the_callers_index():
    with pytest.raises(
        TypeError, match="values must be an ordered sequence of real numbers, got dict"
    ):
        refine([0, 0, 1, 1], 2, [0.0, 1.0], {0.5: "x"})
    with pytest.raises(
        ValueError, match=r"^values\[0\] = 2\.0 is outside the parameter range"
    ):
        refine([0, 0, 1, 1], 2, [0.0, 1.0], [2.0, 0.5])  # sorted it would be position 1
    with pytest.raises(TypeError, match="keep_range = 'no'"):
        elevate_degree([0, 0, 1, 1], 2, [0.0, 1.0], keep_range="no")


def test_refine_with_no_values_and_with_weights():
    same = refine([0, 0, 1, 1], 2, [0.0, 1.0], [])
    assert same.knots.tolist() == [0.0, 0.0, 1.0, 1.0] and same.control.tolist() == [
        0.0,
        1.0,
    ]
    w = [1.0, 2.0, 1.0]
    ours = refine(
        [0, 0, 0, 1, 1, 1],
        3,
        [[0.0, 1.0], [1.0, 0.0], [2.0, 1.0]],
        [0.25, 0.5, 0.5],
        weights=w,
    )
    ref = _insert_one_by_one(
        [0, 0, 0, 1, 1, 1],
        3,
        np.array([[0.0, 1.0], [1.0, 0.0], [2.0, 1.0]]),
        [0.25, 0.5, 0.5],
        weights=w,
    )
    assert np.allclose(ours.control, ref.control, rtol=0, atol=1e-14)
    # weights are scale-free (each step divides them by the largest): compare the ratios
    assert np.allclose(
        ours.weights / ours.weights.max(),
        ref.weights / ref.weights.max(),
        rtol=0,
        atol=1e-14,
    )
