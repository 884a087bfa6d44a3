"""Neutrosophic NURBS: weights, exact conics, convex hull, symbolic rational basis.

Expected values come from mathematics: the circle x^2 + y^2 = r^2, exact
sympy expressions, and the convex-combination bound; never from printed
output of the code under test.
"""

import re

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

import nblib
from nblib import ControlNet, NBSplineSurface, paper_example
from nblib.neutrosophic import FIELDS, MEMBERSHIP_NAMES
from nblib.nurbs import QUARTER_CIRCLE_WEIGHTS, rational_basis

PARAMS = np.linspace(0.0, 1.0, 57)


# -- weights all ones (or any constant) give exactly the B-spline surface ------------------


@pytest.mark.parametrize("orders", [(4, 3), (3, 3), (2, 2), (4, 4), (1, 2)])
@pytest.mark.parametrize("knots", ["clamped", "uniform"])
@pytest.mark.parametrize("constant", [1.0, 1, 0.3, 7.5])
def test_equal_weights_give_exactly_the_bspline_surface(orders, knots, constant):
    net = paper_example()
    plain = NBSplineSurface(net, *orders, knots_u=knots, knots_w=knots)
    weighted = NBSplineSurface(
        net, *orders, knots_u=knots, knots_w=knots, weights=np.full((4, 4), constant)
    )
    assert weighted.weights is None  # equal weights cancel: stored as the B-spline case
    # and the B-spline case is the rational quotient written out (dense Cox-de Boor basis)
    u, w = plain.params(23, 19)
    N = nblib.basis_matrix(u, weighted.knots_u, weighted.order_u)
    M = nblib.basis_matrix(w, weighted.knots_w, weighted.order_w)
    W = np.full((4, 4), float(constant))
    b = weighted.evaluate(u, w)
    pb = weighted.evaluate_at(u[:19], w)
    for f in FIELDS:
        P = np.asarray(net.field(f))
        quotient = (N @ (W * P) @ M.T) / (N @ W @ M.T)
        np.testing.assert_allclose(
            b[f], quotient, rtol=1e-13, atol=1e-13 * np.abs(P).max()
        )
        np.testing.assert_allclose(
            pb[f], np.diag(quotient[:19]), rtol=1e-13, atol=1e-13 * np.abs(P).max()
        )


def test_unequal_weights_are_kept_read_only_and_change_the_surface():
    weights = np.ones((4, 4))
    weights[1, 1] = 5.0
    s = NBSplineSurface(paper_example(), 4, 3, weights=weights)
    assert s.weights is not None and not s.weights.flags.writeable
    weights[1, 1] = 1.0  # the caller's array is copied
    assert s.weights[1, 1] == 5.0
    plain = NBSplineSurface(paper_example(), 4, 3)
    assert not np.allclose(
        s.evaluate(PARAMS, PARAMS).truth, plain.evaluate(PARAMS, PARAMS).truth
    )
    assert "rational" in repr(s)


def test_rational_corners_still_interpolated():
    rng = np.random.default_rng(7)
    s = NBSplineSurface(paper_example(), 4, 3, weights=rng.uniform(0.2, 5.0, (4, 4)))
    g = s.evaluate([0.0, 1.0], [0.0, 1.0])
    for f in FIELDS:
        P = s.net.field(f)
        expected = np.array([[P[0, 0], P[0, -1]], [P[-1, 0], P[-1, -1]]])
        np.testing.assert_allclose(g[f], expected, rtol=0, atol=1e-14)


def test_rational_derivatives_refused():
    s = NBSplineSurface(
        paper_example(), 4, 3, weights=np.arange(1.0, 17.0).reshape(4, 4)
    )
    with pytest.raises(ValueError, match="derivatives of a rational"):
        s.evaluate([0.5], [0.5], du=1)


# -- bad weights --------------------------------------------------------------------------


def _weights_with(value, at=(2, 1)):
    w = np.ones((4, 4), dtype=object)
    w[at] = value
    return w.tolist()


@pytest.mark.parametrize(
    "weights, exc, message",
    [
        (
            np.zeros((4, 4)),
            ValueError,
            r"weights[0, 0] = 0.0; expected a finite weight > 0",
        ),
        (
            _weights_with(-2.0),
            ValueError,
            r"weights[2, 1] = -2.0; expected a finite weight > 0",
        ),
        (
            _weights_with(float("nan")),
            ValueError,
            r"weights[2, 1] = nan; expected a finite weight > 0",
        ),
        (
            _weights_with(float("inf")),
            ValueError,
            r"weights[2, 1] = inf; expected a finite weight > 0",
        ),
        (
            np.ones((3, 4)),
            ValueError,
            r"weights has shape (3, 4), expected (4, 4) (one per control point)",
        ),
        (np.ones((4, 4, 1)), ValueError, r"weights must be two-dimensional"),
        (np.ones(16), ValueError, r"weights must be two-dimensional"),
        (np.ones((4, 4), dtype=bool), TypeError, r"weights[0, 0] = "),
        (
            _weights_with(True),
            TypeError,
            r"weights[2, 1] = True is not a real number (bool)",
        ),
        (
            _weights_with(None),
            TypeError,
            r"weights[2, 1] = None is not a real number (NoneType)",
        ),
        (
            _weights_with("2"),
            TypeError,
            r"weights[2, 1] = '2' is not a real number (str)",
        ),
        (
            _weights_with(1j),
            TypeError,
            r"weights[2, 1] = 1j is not a real number (complex)",
        ),
        (
            [[1, 1, 1, 1], [1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 1]],
            ValueError,
            r"weights is ragged",
        ),
        (
            "ones",
            TypeError,
            r"weights must be a 2-D array of real numbers, got a string",
        ),
    ],
)
def test_bad_weights_raise_one_clear_error(weights, exc, message):
    with pytest.raises(exc, match=re.escape(message)):
        NBSplineSurface(paper_example(), 4, 3, weights=weights)


# -- exact conics -------------------------------------------------------------------------


@pytest.mark.parametrize("radius", [1.0, 2.5, 1e-3, 1e4])
def test_quarter_circle_radius_error_is_rounding(radius):
    s = nblib.quarter_circle(radius)
    u = np.linspace(0.0, 1.0, 20001)
    g = s.evaluate(u, [0.0])
    rel = np.abs(np.hypot(g.x, g.y) - radius) / radius
    # measured: at most 2.2e-16 to 4.4e-16 (one or two units in the last place)
    assert rel.max() <= 1e-15
    assert g.x.min() >= 0 and g.y.min() >= 0  # the arc stays in the first quadrant
    # 45 degrees at u = 1/2 (symmetric weights), the end points at 0 and 90 degrees
    h = s.evaluate([0.0, 0.5, 1.0], [0.0])
    np.testing.assert_allclose(
        h.x.ravel(), radius * np.array([1.0, np.sqrt(0.5), 0.0]), rtol=1e-15, atol=0
    )
    np.testing.assert_allclose(
        h.y.ravel(), radius * np.array([0.0, np.sqrt(0.5), 1.0]), rtol=1e-15, atol=0
    )


def test_quarter_circle_angle_matches_the_rational_parametrisation():
    # The exact parametrisation from the quadratic Bernstein polynomials and weights 1, sqrt(2)/2, 1:
    # sympy proves it lies on the unit circle; the numeric surface follows it to rounding.
    u = sympy.Symbol("u")
    c = sympy.sqrt(2) / 2
    b0, b1, b2 = (1 - u) ** 2, 2 * u * (1 - u), u**2
    den = b0 + c * b1 + b2
    x, y = (b0 + c * b1) / den, (c * b1 + b2) / den
    assert sympy.simplify(x**2 + y**2 - 1) == 0
    fx, fy = sympy.lambdify(u, x), sympy.lambdify(u, y)
    g = nblib.quarter_circle().evaluate(PARAMS, [0.0])
    np.testing.assert_allclose(
        g.x.ravel(), [fx(t) for t in PARAMS], rtol=0, atol=4.5e-16
    )
    np.testing.assert_allclose(
        g.y.ravel(), [fy(t) for t in PARAMS], rtol=0, atol=4.5e-16
    )


def test_other_middle_weights_are_not_circles():
    net, _ = nblib.quarter_circle_net()
    for middle in (0.5, 1.0, 2.0):
        s = NBSplineSurface(net, 3, 1, weights=[[1.0], [middle], [1.0]])
        g = s.evaluate([0.5], [0.0])
        # at u = 1/2 the Bernstein values are 1/4, 1/2, 1/4: x = (1/4 + middle/2) / (1/2 + middle/2) = y
        expected = (0.25 + middle / 2) / (0.5 + middle / 2)
        assert g.x[0, 0] == pytest.approx(expected, rel=1e-15)
        assert abs(np.hypot(g.x[0, 0], g.y[0, 0]) - 1.0) > 1e-3


def test_cylinder_patch_is_on_the_cylinder_and_linear_in_height():
    patch = nblib.cylinder_patch(radius=3.0, height=2.0, n_w=4)
    u, w = np.linspace(0, 1, 41), np.linspace(0, 1, 17)
    grid, z = patch.evaluate(u, w)
    assert np.abs(np.hypot(grid.x, grid.y) - 3.0).max() <= 3.0 * 1e-15
    # control heights at the Greville abscissae (0, 1/4, 3/4, 1) * height: linear precision, z = height * w
    np.testing.assert_allclose(z, np.broadcast_to(2.0 * w, z.shape), rtol=0, atol=1e-14)
    for name in MEMBERSHIP_NAMES:
        P = patch.surface.net.field(name)
        assert (
            P.min() - 1e-15 <= grid[name].min() and grid[name].max() <= P.max() + 1e-15
        )


def test_cylinder_and_circle_inputs_are_checked():
    with pytest.raises(
        ValueError, match=re.escape("radius = 0.0; expected a finite number > 0")
    ):
        nblib.quarter_circle_net(0.0)
    with pytest.raises(TypeError, match="radius = True is not a real number"):
        nblib.quarter_circle_net(True)
    with pytest.raises(ValueError, match=re.escape("n_w = 1; expected n_w >= 2")):
        nblib.cylinder_patch(n_w=1)
    with pytest.raises(
        ValueError, match=re.escape("truth has shape (3, 2), expected (3,) or (3, 3)")
    ):
        nblib.cylinder_patch(truth=[[0.1, 0.2]] * 3)
    with pytest.raises(
        ValueError, match=re.escape("falsity[1, 0] = 1.5 is outside [0, 1]")
    ):
        nblib.quarter_circle_net(falsity=[0.1, 1.5, 0.2])


def test_rational_field():
    s = nblib.quarter_circle()
    np.testing.assert_array_equal(
        nblib.rational_field(s, np.ones((3, 1)), PARAMS, [0.0]), 1.0
    )
    g = s.evaluate(PARAMS, [0.0])
    np.testing.assert_allclose(
        nblib.rational_field(s, s.net.x, PARAMS, [0.0]), g.x, rtol=0, atol=1e-15
    )
    with pytest.raises(
        ValueError, match=re.escape("values has shape (2, 1), expected (3, 1)")
    ):
        nblib.rational_field(s, [[1.0], [2.0]], PARAMS, [0.0])


# -- convex hull: rational memberships stay inside the net's [min, max] --------------------

unit = st.floats(0.0, 1.0, allow_nan=False)


@settings(max_examples=25, deadline=None)
@given(
    data=st.data(),
    n_u=st.integers(2, 5),
    n_w=st.integers(2, 5),
)
def test_rational_memberships_inside_the_net_range(data, n_u, n_w):
    order_u = data.draw(st.integers(1, n_u))
    order_w = data.draw(st.integers(1, n_w))
    shape = (n_u, n_w)
    grid = st.lists(
        st.lists(unit, min_size=n_w, max_size=n_w), min_size=n_u, max_size=n_u
    )
    weights = data.draw(
        st.lists(
            st.lists(st.floats(1e-3, 1e3), min_size=n_w, max_size=n_w),
            min_size=n_u,
            max_size=n_u,
        )
    )
    x, y = np.meshgrid(
        np.arange(n_u, dtype=float), np.arange(n_w, dtype=float), indexing="ij"
    )
    net = ControlNet(x, y, *(np.array(data.draw(grid)) for _ in MEMBERSHIP_NAMES))
    s = NBSplineSurface(net, order_u, order_w, weights=weights)
    assert np.array(weights).shape == shape
    g = s.evaluate(PARAMS, PARAMS)
    for f in FIELDS:
        P = net.field(f)
        slack = 1e-12 * max(1.0, np.abs(P).max())
        assert P.min() - slack <= g[f].min() and g[f].max() <= P.max() + slack, f


# -- symbolic rational basis --------------------------------------------------------------


def test_rational_basis_partition_of_unity_and_numeric_agreement():
    u, w = sympy.symbols("u w")
    knots_u, knots_w = (
        [0, 0, 0, 1, 1, 1],
        [0, 0, 0.5, 1, 1],
    )  # orders 3 and 2, interior knot in w
    weights = [[1, 2, 1], [0.5, 1, 3], [1, 0.25, 1]]
    R = rational_basis(knots_u, 3, knots_w, 2, weights, u, w)
    assert sorted(R) == [
        ((0, 1), (0, sympy.Rational(1, 2))),
        ((0, 1), (sympy.Rational(1, 2), 1)),
    ]
    rng = np.random.default_rng(3)
    values = rng.uniform(0, 1, (3, 3))
    net = ControlNet(
        rng.uniform(-5, 5, (3, 3)), rng.uniform(-5, 5, (3, 3)), values, values, values
    )
    s = NBSplineSurface(net, 3, 2, knots_u=knots_u, knots_w=knots_w, weights=weights)
    for (iu, iw), Rm in R.items():
        assert sympy.simplify(sum(Rm) - 1) == 0
        uu = np.linspace(float(iu[0]), float(iu[1]), 7)
        ww = (
            np.linspace(float(iw[0]), float(iw[1]), 5)[:-1]
            if iw[0] == 0
            else np.linspace(float(iw[0]), 1, 5)
        )
        f = sympy.lambdify(
            (u, w),
            sum(
                Rm[i, j] * sympy.Float(values[i, j], 17)
                for i in range(3)
                for j in range(3)
            ),
        )
        expected = np.array([[f(a, b) for b in ww] for a in uu])
        np.testing.assert_allclose(
            s.evaluate(uu, ww).truth, expected, rtol=0, atol=1e-14
        )
        # the library's symbolic surface (quotient of two tensor products) agrees exactly
        polys = nblib.surface_polynomials(s, "truth", u, w)
        diff = sympy.simplify(
            polys[(iu, iw)]
            - sum(
                Rm[i, j] * sympy.Rational(repr(float(values[i, j])))
                for i in range(3)
                for j in range(3)
            )
        )
        assert diff == 0


def test_rational_basis_quarter_circle_exact():
    u, w = sympy.symbols("u w")
    [R] = rational_basis(
        [0, 0, 0, 1, 1, 1], 3, [0, 1], 1, [[1], [sympy.sqrt(2) / 2], [1]], u, w
    ).values()
    x = R[0, 0] + R[1, 0]
    y = R[1, 0] + R[2, 0]
    assert sympy.simplify(x**2 + y**2 - 1) == 0
    assert sympy.simplify(x.subs(u, sympy.Rational(1, 2)) - sympy.sqrt(2) / 2) == 0
    # float weight sqrt(2)/2 rounded: the numeric surface agrees with the exact one to rounding
    fx = sympy.lambdify(u, x)
    g = nblib.quarter_circle().evaluate(PARAMS, [0.0])
    np.testing.assert_allclose(
        g.x.ravel(), [fx(t) for t in PARAMS], rtol=0, atol=4.5e-16
    )
    assert QUARTER_CIRCLE_WEIGHTS[1] == np.sqrt(2) / 2


def test_rational_basis_bad_weights():
    u, w = sympy.symbols("u w")
    with pytest.raises(
        ValueError, match=re.escape("weights has shape (2, 1), expected (3, 1)")
    ):
        rational_basis([0, 0, 0, 1, 1, 1], 3, [0, 1], 1, [[1], [1]], u, w)
    with pytest.raises(
        ValueError, match=re.escape("weights[1, 0] = -1; expected a weight > 0")
    ):
        rational_basis([0, 0, 0, 1, 1, 1], 3, [0, 1], 1, [[1], [-1], [1]], u, w)
    with pytest.raises(
        ValueError,
        match=re.escape("weights[1, 0] = -sqrt(2); expected a positive real weight"),
    ):
        rational_basis(
            [0, 0, 0, 1, 1, 1], 3, [0, 1], 1, [[1], [-sympy.sqrt(2)], [1]], u, w
        )
    with pytest.raises(
        TypeError, match=re.escape("weights[0, 0] = True is not a real number (bool)")
    ):
        rational_basis([0, 0, 0, 1, 1, 1], 3, [0, 1], 1, [[True], [1], [1]], u, w)
