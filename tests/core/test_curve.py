"""ControlPolygon and NBSplineCurve: validation, immutability, I/O, evaluation, derivatives, isocurves.

Expected values: scipy's ``BSpline`` (evaluation and derivatives), sympy's
exact rational quarter circle, hand-derived Bézier values, and the surface
evaluation for isocurves (``NBSplineSurface`` is tested against scipy in
test_basis_scipy.py / test_properties.py).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy
from conftest import (
    FAST,
    SURFACE,
    control_nets,
    knot_vectors,
    params_in_range,
    random_knots,
)
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from nblib import (
    ControlNet,
    ControlPolygon,
    NBSplineCurve,
    NBSplineSurface,
    NeutrosophicPoint,
    clamped_knots,
    cylinder_patch,
    paper_example,
    quarter_circle,
)

FIELDS = ("x", "y", "truth", "indeterminacy", "falsity")
MEMBERSHIPS = FIELDS[2:]


def polygon(n=5, seed=0):
    rng = np.random.default_rng(seed)
    return ControlPolygon(
        rng.normal(size=n), rng.normal(size=n), *rng.uniform(size=(3, n))
    )


# -- ControlPolygon ------------------------------------------------------------------
def test_polygon_basics_and_immutability():
    p = ControlPolygon(
        [0, 1, 2], [0, 1, 0], [0.1, 0.2, 0.3], [0.4, 0.5, 0.6], [0.7, 0.8, 0.9]
    )
    assert (
        len(p) == 3
        and p.x.dtype == np.float64
        and p.falsity.tolist() == [0.7, 0.8, 0.9]
    )
    assert p.point(2) == NeutrosophicPoint(
        2, 0, truth=0.3, indeterminacy=0.6, falsity=0.9
    )
    assert p.as_array().shape == (3, 5) and p.as_net().shape == (3, 1)
    for name in FIELDS:
        with pytest.raises(ValueError):
            p.field(name)[0] = 0.5
    with pytest.raises(AttributeError):
        p.x = [1, 2, 3]
    q = p.replace("truth", 1, 0.9)
    assert p.truth[1] == 0.2 and q.truth[1] == 0.9 and q != p
    assert p == ControlPolygon(
        [0, 1, 2], [0, 1, 0], [0.1, 0.2, 0.3], [0.4, 0.5, 0.6], [0.7, 0.8, 0.9]
    )


def test_polygon_copies_its_input():
    x = np.array([0.0, 1.0])
    p = ControlPolygon(x, [0, 1], [0.1, 0.2], [0.3, 0.4], [0.5, 0.6])
    x[0] = 99.0
    assert p.x[0] == 0.0


@pytest.mark.parametrize(
    "kwargs, error, text",
    [
        (dict(truth=[0.1, 1.2, 0.3]), ValueError, "truth[1] = 1.2 is outside [0, 1]"),
        (
            dict(falsity=[0.1, 0.2, -0.1]),
            ValueError,
            "falsity[2] = -0.1 is outside [0, 1]",
        ),
        (dict(x=[0, float("inf"), 1]), ValueError, "x[1] = inf is not finite"),
        (dict(y=[0, 1]), ValueError, "y has length 2, expected 3"),
        (dict(x=[[0, 1, 2]]), ValueError, "x must be one-dimensional"),
        (dict(x=[0, True, 2]), TypeError, "x[1] = True"),
        (dict(indeterminacy=[0.1, "0.2", 0.3]), TypeError, "indeterminacy[1] = '0.2'"),
        (dict(x="abc"), TypeError, "x must be a sequence"),
        (dict(truth=[0.1, 1j, 0.3]), TypeError, "truth[1]"),
    ],
)
def test_polygon_validation(kwargs, error, text):
    base = dict(
        x=[0, 1, 2],
        y=[0, 1, 0],
        truth=[0.1, 0.2, 0.3],
        indeterminacy=[0.4, 0.5, 0.6],
        falsity=[0.7, 0.8, 0.9],
    )
    base.update(kwargs)
    with pytest.raises(error) as info:
        ControlPolygon(**base)
    assert text in str(info.value)


def test_polygon_index_errors():
    p = polygon(3)
    with pytest.raises(IndexError, match="i = 3"):
        p.point(3)
    with pytest.raises(ValueError, match="i = -1"):
        p.replace("x", -1, 0.0)
    with pytest.raises(TypeError, match="i = True"):
        p.point(True)
    with pytest.raises(TypeError, match="i = 1.0"):
        p.point(1.0)
    with pytest.raises(ValueError, match=r"truth\[0\] = 2"):
        p.replace("truth", 0, 2)


def test_polygon_tuples_json_csv():
    p = ControlPolygon.from_tuples(
        ["<(-16, 16); 0.4, 0.7, 0.2>", ((-6, 16), 0.5, 0.6, 0.1)], order="TFI"
    )
    assert p.truth.tolist() == [0.4, 0.5] and p.falsity.tolist() == [0.7, 0.6]
    assert p.indeterminacy.tolist() == [0.2, 0.1]
    q = polygon(6, seed=4)
    assert ControlPolygon.from_json(q.to_json()) == q
    assert ControlPolygon.from_csv(q.to_csv()) == q
    assert ControlPolygon.from_csv("\ufeff" + q.to_csv()) == q
    with pytest.raises(ValueError, match=r"P\[1\]"):
        ControlPolygon.from_tuples(
            ["<(0, 0); 0.1, 0.2, 0.3>", "<(0, 0); 0.1, 0.2>"], order="TIF"
        )
    with pytest.raises(TypeError, match="order"):
        ControlPolygon.from_tuples(["<(0, 0); 0.1, 0.2, 0.3>"], order={"T", "I", "F"})
    with pytest.raises(ValueError, match="nblib.ControlPolygon"):
        ControlPolygon.from_json(paper_example().to_json())
    with pytest.raises(ValueError, match="control net"):
        ControlPolygon.from_csv(paper_example().to_csv())
    with pytest.raises(ValueError, match="CSV line 2 has 5 cells; the header has 6"):
        ControlPolygon.from_csv("i,x,y,truth,indeterminacy,falsity\n0,1,2,0.5,0.5\n")


def test_polygon_from_net_and_points():
    net = paper_example()
    row = ControlPolygon.from_net(net, i=2)
    col = ControlPolygon.from_net(net, j=1)
    assert (
        row.truth.tolist() == net.truth[2].tolist()
        and col.y.tolist() == net.y[:, 1].tolist()
    )
    assert ControlPolygon.from_points(row.points()) == row
    with pytest.raises(ValueError, match="exactly one of i, j"):
        ControlPolygon.from_net(net)
    with pytest.raises(IndexError):
        ControlPolygon.from_net(net, j=4)


# -- NBSplineCurve ---------------------------------------------------------------------
def test_curve_defaults_and_immutability():
    c = NBSplineCurve(polygon(5), 3)
    assert (
        c.knots.tolist() == clamped_knots(5, 3).tolist()
        and c.weights is None
        and c.degree == 2
    )
    assert c.range == (0.0, 1.0)
    for name in ("order", "knots", "polygon", "weights", "anything"):
        with pytest.raises(AttributeError):
            setattr(c, name, 1)
    with pytest.raises(ValueError):
        c.knots[0] = 0.5
    assert (
        NBSplineCurve(polygon(5), 3, weights=[2.0] * 5).weights is None
    )  # equal weights cancel
    u = NBSplineCurve(polygon(5), 3, knots="uniform")
    assert np.allclose(np.diff(u.knots), np.diff(u.knots)[0])


@pytest.mark.parametrize(
    "call, error, text",
    [
        (
            lambda: NBSplineCurve(paper_example(), 2),
            TypeError,
            "polygon must be a ControlPolygon",
        ),
        (lambda: NBSplineCurve(polygon(3), 4), ValueError, "order = 4"),
        (lambda: NBSplineCurve(polygon(3), 0), ValueError, "order = 0"),
        (lambda: NBSplineCurve(polygon(3), 2.0), TypeError, "order"),
        (lambda: NBSplineCurve(polygon(3), 2, knots=[0, 0, 1, 1]), ValueError, "knots"),
        (
            lambda: NBSplineCurve(polygon(3), 2, knots=[0, 0, 0.7, 0.5, 1]),
            ValueError,
            "non-decreasing",
        ),
        (
            lambda: NBSplineCurve(polygon(3), 2, knots="open"),
            ValueError,
            "knots = 'open'",
        ),
        (
            lambda: NBSplineCurve(polygon(3), 2, weights=[1, 0, 1]),
            ValueError,
            "weights[1] = 0.0",
        ),
        (
            lambda: NBSplineCurve(polygon(3), 2, weights=[1, 1]),
            ValueError,
            "weights has shape",
        ),
        (
            lambda: NBSplineCurve(polygon(3), 2).evaluate([0.5, 1.5]),
            ValueError,
            "t[1] = 1.5",
        ),
        (
            lambda: NBSplineCurve(polygon(3), 2).evaluate([0.5], derivative=2),
            ValueError,
            "derivative",
        ),
        (
            lambda: NBSplineCurve(polygon(3), 2).evaluate([0.5], derivative=True),
            TypeError,
            "derivative",
        ),
        (lambda: NBSplineCurve(polygon(3), 2).influence(3), IndexError, "i = 3"),
    ],
)
def test_curve_errors(call, error, text):
    with pytest.raises(error) as info:
        call()
    assert text in str(info.value)


@FAST
@given(knot_vectors(max_order=5), st.integers(0, 2**32 - 1), st.integers(0, 4))
def test_evaluate_against_scipy(kv, seed, derivative):
    knots, order = kv
    derivative = min(derivative, order - 1)
    n_ctrl = len(knots) - order
    curve = NBSplineCurve(polygon(n_ctrl, seed), order, knots)
    t = params_in_range(
        knots, order, n=10, rng=np.random.default_rng(seed), include_knots=False
    )
    t = t[t < knots[n_ctrl]]  # scipy (extrapolate=False) leaves the right end out
    got = curve.evaluate(t, derivative=derivative)
    for name in FIELDS:
        spline = BSpline(
            np.asarray(knots), curve.polygon.field(name), order - 1, extrapolate=False
        )
        try:
            expected = spline.derivative(derivative)(t) if derivative else spline(t)
        except (
            ValueError
        ):  # scipy cannot differentiate across a knot of full multiplicity
            return
        scale = (1 + np.abs(curve.polygon.field(name)).max()) * max(
            1.0, 1 / np.diff(np.unique(knots)).min()
        ) ** derivative
        assert np.allclose(got[name], expected, rtol=0, atol=1e-10 * scale)


def test_bezier_by_hand():
    # quadratic Bezier: C(t) = (1-t)^2 P0 + 2t(1-t) P1 + t^2 P2;  C'(t) = 2(1-t)(P1-P0) + 2t(P2-P1)
    p = ControlPolygon(
        [0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]
    )
    c = NBSplineCurve(p, 3)
    t = np.array([0.0, 0.25, 0.5, 1.0])
    B = np.stack([(1 - t) ** 2, 2 * t * (1 - t), t**2], axis=1)
    dB = np.stack([-2 * (1 - t), 2 - 4 * t, 2 * t], axis=1)
    for name in FIELDS:
        assert np.allclose(c.evaluate(t)[name], B @ p.field(name), rtol=0, atol=1e-15)
        assert np.allclose(
            c.evaluate(t, derivative=1)[name], dB @ p.field(name), rtol=0, atol=1e-15
        )
        assert np.allclose(
            c.hodograph().evaluate(t)[name], dB @ p.field(name), rtol=0, atol=1e-15
        )


@FAST
@given(knot_vectors(min_order=2, max_order=5), st.integers(0, 2**32 - 1))
def test_hodograph_equals_first_derivative(kv, seed):
    knots, order = kv
    curve = NBSplineCurve(polygon(len(knots) - order, seed), order, knots)
    lo, hi = curve.range
    t = np.linspace(lo, hi, 13)
    t = t[~np.isin(t, knots)]
    h = curve.hodograph().evaluate(t)
    d = curve.evaluate(t, derivative=1)
    for name in FIELDS:
        assert np.allclose(h[name], d[name], rtol=1e-9, atol=1e-9)


def test_rational_quarter_circle_values_and_derivatives_against_sympy():
    arc = quarter_circle(1.0)
    poly = ControlPolygon.from_net(arc.net, j=0)
    weights = arc.weights[:, 0]
    curve = NBSplineCurve(poly, 3, weights=weights)
    s = sympy.Symbol("s")
    w = sympy.sqrt(2) / 2
    B = [(1 - s) ** 2, 2 * s * (1 - s), s**2]
    den = B[0] + w * B[1] + B[2]
    exact = {"x": (B[0] + w * B[1]) / den, "y": (w * B[1] + B[2]) / den}
    for name in MEMBERSHIPS:
        v = [sympy.nsimplify(float(val)) for val in poly.field(name)]
        exact[name] = (B[0] * v[0] + w * B[1] * v[1] + B[2] * v[2]) / den
    t = [0.0, 0.1, 0.5, 0.77, 1.0]
    for d in (0, 1, 2):
        got = curve.evaluate(t, derivative=d)
        for name, expr in exact.items():
            f = sympy.lambdify(s, sympy.diff(expr, s, d), "math")
            assert np.allclose(got[name], [f(v) for v in t], rtol=0, atol=1e-13), (
                name,
                d,
            )
    assert (
        np.abs(
            np.hypot(
                curve.evaluate(np.linspace(0, 1, 51)).x,
                curve.evaluate(np.linspace(0, 1, 51)).y,
            )
            - 1
        ).max()
        < 1e-15
    )
    with pytest.raises(ValueError, match="non-rational"):
        curve.hodograph()
    with pytest.raises(ValueError, match="non-rational"):
        curve.de_boor(0.5)


def test_curve_de_boor_and_influence():
    c = NBSplineCurve(polygon(6, 2), 4)
    scheme = c.de_boor(0.4)
    assert np.allclose(
        scheme.point, [c.evaluate([0.4])[f][0] for f in FIELDS], rtol=0, atol=1e-15
    )
    lo, hi = c.influence(0)
    outside = np.linspace(hi, 1.0, 7)
    moved = NBSplineCurve(c.polygon.replace("truth", 0, 1.0 - c.polygon.truth[0]), 4)
    assert np.array_equal(
        moved.evaluate(outside).truth, c.evaluate(outside).truth
    )  # local control


def test_refined_curve_methods_return_new_curves():
    c = NBSplineCurve(polygon(5, 1), 3, weights=[1, 2, 1, 3, 1])
    for new in (
        c.insert_knot(0.3),
        c.insert_knot(0.5, times=3),
        c.refine([0.1, 0.2]),
        c.elevate_degree(2),
    ):
        assert (
            isinstance(new, NBSplineCurve) and new is not c and new.weights is not None
        )
        t = np.linspace(0, 1, 41)
        for name in FIELDS:
            assert np.abs(new.evaluate(t)[name] - c.evaluate(t)[name]).max() < 1e-13
    assert len(c.polygon) == 5 and c.order == 3  # unchanged


# -- isocurves ----------------------------------------------------------------------------
@SURFACE
@given(control_nets(max_points=5), st.integers(0, 2**32 - 1))
def test_isocurves_lie_on_the_surface(net, seed):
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
    u0 = float(rng.uniform(*s.range_u))
    w0 = float(rng.uniform(*s.range_w))
    w = np.linspace(*s.range_w, 7)
    u = np.linspace(*s.range_u, 7)
    along_w = s.isocurve(u=u0)
    along_u = s.isocurve(w=w0)
    assert along_w.order == order_w and np.array_equal(along_w.knots, s.knots_w)
    assert along_u.order == order_u and np.array_equal(along_u.knots, s.knots_u)
    g1, g2 = s.evaluate([u0], w), s.evaluate(u, [w0])
    scale = 1 + max(np.abs(net.x).max(), np.abs(net.y).max())
    for name in FIELDS:
        assert np.allclose(
            along_w.evaluate(w)[name], g1[name][0], rtol=0, atol=1e-12 * scale
        )
        assert np.allclose(
            along_u.evaluate(u)[name], g2[name][:, 0], rtol=0, atol=1e-12 * scale
        )
    for name in MEMBERSHIPS:  # convex combinations of the net's memberships
        assert along_w.polygon.field(name).min() >= net.field(name).min() - 1e-12
        assert along_w.polygon.field(name).max() <= net.field(name).max() + 1e-12


def test_isocurve_of_a_rational_surface_and_errors():
    patch = cylinder_patch(radius=2.0, height=3.0, n_w=4)
    s = patch.surface
    arc = s.isocurve(w=0.6)  # a circle arc of radius 2
    assert arc.weights is not None
    g = arc.evaluate(np.linspace(0, 1, 21))
    assert np.abs(np.hypot(g.x, g.y) - 2.0).max() < 1e-14
    line = s.isocurve(u=0.3)  # a vertical line of the cylinder: x, y fixed
    g2 = s.evaluate([0.3], np.linspace(0, 1, 9))
    assert np.allclose(
        line.evaluate(np.linspace(0, 1, 9)).x, g2.x[0], rtol=0, atol=1e-14
    )
    with pytest.raises(ValueError, match="exactly one of u, w"):
        s.isocurve()
    with pytest.raises(ValueError, match="exactly one of u, w"):
        s.isocurve(u=0.1, w=0.2)
    with pytest.raises(ValueError, match="outside"):
        s.isocurve(u=1.5)
    with pytest.raises(TypeError, match="u = '0.5'"):
        s.isocurve(u="0.5")


def test_isocurve_of_the_worked_example_by_hand():
    # u = 0 on a clamped surface: N(0) = (1, 0, 0, 0), so the polygon is the net's first row P_0j
    s = NBSplineSurface(paper_example(), 4, 3)
    c = s.isocurve(u=0.0)
    net = paper_example()
    for name in FIELDS:
        assert c.polygon.field(name).tolist() == net.field(name)[0].tolist()
    # w = 1/2: M(1/2) = (0, 1/2, 1/2, 0) on W = 0,0,0,1/2,1,1,1
    c2 = s.isocurve(w=0.5)
    assert np.allclose(
        c2.polygon.truth, (net.truth[:, 1] + net.truth[:, 2]) / 2, rtol=0, atol=1e-15
    )
    assert isinstance(c.polygon.as_net(), ControlNet)


# -- span-local evaluation on many control points (no dense basis) against scipy ------------
@pytest.mark.parametrize("order", [1, 2, 3, 4, 6])
@pytest.mark.parametrize("rational", [False, True])
def test_span_by_span_evaluation_against_scipy(order, rational):
    rng = np.random.default_rng(order + 10 * rational)
    n_ctrl = 300
    # clamped (rational case) or not; interior knots on a grid of 1/64, some repeated
    grid = (
        np.sort(rng.choice(np.arange(1, 1000), size=n_ctrl + order, replace=False))
        / 64.0
    )
    reps = rng.integers(
        1, max(2, order - 1), size=grid.size
    )  # scipy differentiates up to multiplicity order - 2
    inner = np.repeat(grid, reps)[: n_ctrl + order - (2 * order if rational else 0)]
    knots = (
        np.concatenate([[0.0] * order, inner, [16.0] * order]) if rational else inner
    )
    assert knots.size == n_ctrl + order
    weights = rng.uniform(0.2, 5.0, n_ctrl) if rational else None
    curve = NBSplineCurve(polygon(n_ctrl, order), order, knots, weights)
    lo, hi = curve.range
    t = rng.uniform(lo, hi, 2000)  # unsorted, as a user may give them
    t = t[~np.isin(t, knots)]
    w = np.ones(n_ctrl) if weights is None else weights
    den = BSpline(knots, w, order - 1)
    for d in range(min(order, 3)):
        got = curve.evaluate(t, derivative=d)
        for name in FIELDS:
            num = BSpline(knots, w * curve.polygon.field(name), order - 1)
            # C = A / W and, differentiating A = C W, C^(d) = (A^(d) - sum_a binom(d, a) W^(a) C^(d-a)) / W
            C = [num(t) / den(t)]
            for k in range(1, d + 1):
                acc = num.derivative(k)(t) - sum(
                    math.comb(k, a) * den.derivative(a)(t) * C[k - a]
                    for a in range(1, k + 1)
                )
                C.append(acc / den(t))
            scale = (1 + np.abs(curve.polygon.field(name)).max()) * (
                1 / np.diff(np.unique(knots)).min()
            ) ** d
            assert np.allclose(got[name], C[d], rtol=0, atol=1e-9 * scale), (name, d)
