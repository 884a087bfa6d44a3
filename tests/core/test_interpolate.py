"""Interpolation through a data grid: exactness, parameters and knots, validity flags, bad input.

Reference values come from hand derivations (quadratic Bezier through three
points), the NURBS Book's example 9.1 (chord-length parameters and averaged
knots) and scipy's BSpline (an independent evaluator).
"""

import warnings
from fractions import Fraction

import numpy as np
import pytest

import nblib
from nblib import ControlNet, NBSplineSurface
from nblib.interpolate import (
    ControlGrid,
    InterpolatedSurface,
    NeutrosophicValidityWarning,
    Violation,
    averaged_knots,
    interpolate_surface,
    interpolation_params,
)


def grid_data(n_u, n_w, seed=0, jitter=0.3):
    rng = np.random.default_rng(seed)
    xs = np.cumsum(rng.uniform(0.5, 2.0, n_u))
    ys = np.cumsum(rng.uniform(0.5, 2.0, n_w))
    x, y = np.meshgrid(xs, ys, indexing="ij")
    x = x + rng.uniform(-jitter, jitter, x.shape) * 0.2
    y = y + rng.uniform(-jitter, jitter, y.shape) * 0.2
    m = {name: rng.uniform(0, 1, (n_u, n_w)) for name in nblib.MEMBERSHIP_NAMES}
    return ControlNet(x, y, **m)


def quiet(fn, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", NeutrosophicValidityWarning)
        return fn(*args, **kwargs)


@pytest.mark.parametrize("parameterization", ["chord", "centripetal", "uniform"])
@pytest.mark.parametrize(
    "shape,orders",
    [((4, 4), (4, 3)), ((6, 5), (3, 2)), ((7, 7), (4, 4)), ((5, 3), (2, 3))],
)
def test_passes_through_every_data_point(parameterization, shape, orders):
    data = grid_data(*shape, seed=sum(shape))
    s = quiet(interpolate_surface, data, *orders, parameterization=parameterization)
    g = s.evaluate(s.params_u, s.params_w)
    for name in nblib.neutrosophic.FIELDS:
        assert np.abs(g[name] - data.field(name)).max() < 1e-10, name


def test_invalid_interpolant_is_not_a_surface_and_matches_scipy():
    from scipy.interpolate import BSpline

    data = grid_data(6, 5, seed=4)
    s = quiet(interpolate_surface, data, 4, 3)
    # control values outside [0, 1]: not an NBSplineSurface (it could not honour insert_knot, isocurve...)
    assert isinstance(s, InterpolatedSurface) and not isinstance(s, NBSplineSurface)
    assert not s.valid and s.surface is None
    # independent evaluation with scipy (degree = order - 1) of the tensor product
    P = np.asarray(s.control.truth)
    u, w = 0.37, 0.81
    Nu = np.array(
        [
            BSpline.basis_element(s.knots_u[i : i + 5], extrapolate=False)(u)
            for i in range(6)
        ]
    )
    Mw = np.array(
        [
            BSpline.basis_element(s.knots_w[j : j + 4], extrapolate=False)(w)
            for j in range(5)
        ]
    )
    expected = np.nan_to_num(Nu) @ P @ np.nan_to_num(Mw)
    assert abs(s.evaluate_at([u], [w])["truth"][0] - expected) < 1e-12
    assert abs(s.evaluate([u], [w]).truth[0, 0] - expected) < 1e-12


def test_chord_params_and_averaged_knots_nurbs_book_example_9_1():
    # P&T Example 9.1: points (0,0), (3,4), (-1,4), (-4,0), (-4,-3); chords 5, 4, 5, 3 (total 17)
    px = np.array([0.0, 3.0, -1.0, -4.0, -4.0])
    py = np.array([0.0, 4.0, 4.0, 0.0, -3.0])
    x = np.stack(
        [px, px + 10.0], axis=1
    )  # two translated copies: same chords in both columns
    y = np.stack([py, py + 2.0], axis=1)
    z = np.full((5, 2), 0.5)
    data = ControlNet(x, y, z, z, z)
    pu, pw = interpolation_params(data, "chord")
    expected = [
        Fraction(0),
        Fraction(5, 17),
        Fraction(9, 17),
        Fraction(14, 17),
        Fraction(1),
    ]
    assert np.allclose(pu, [float(v) for v in expected], atol=1e-15)
    knots = averaged_knots(pu, 4)
    assert np.allclose(
        knots, [0, 0, 0, 0, float(Fraction(28, 51)), 1, 1, 1, 1], atol=1e-15
    )
    s = interpolate_surface(data, 4, 2)
    assert np.allclose(s.knots_u, knots) and np.allclose(s.params_u, pu)
    assert s.parameterization == "chord"


def test_uniform_params():
    data = grid_data(5, 4)
    pu, pw = interpolation_params(data, "uniform")
    assert pu.tolist() == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert np.allclose(pw, [0, 1 / 3, 2 / 3, 1])
    assert averaged_knots(pu, 3).tolist() == [
        0.0,
        0.0,
        0.0,
        0.375,
        0.625,
        1.0,
        1.0,
        1.0,
    ]


def line_data(truth_u, falsity_u=None, indeterminacy=0.5):
    """Data constant along w (2 columns) with the given memberships along u at x = 0, 1, 2, ..."""
    n = len(truth_u)
    x, y = np.meshgrid(np.arange(n, dtype=float), [0.0, 1.0], indexing="ij")
    t = np.repeat(np.asarray(truth_u, float)[:, None], 2, axis=1)
    f = (
        np.zeros((n, 2))
        if falsity_u is None
        else np.repeat(np.asarray(falsity_u, float)[:, None], 2, axis=1)
    )
    return ControlNet(x, y, t, np.full((n, 2), indeterminacy), f)


def test_valid_case_has_a_control_net_and_no_warning():
    data = line_data(
        [0.1, 0.4, 0.7]
    )  # linear data: the quadratic's middle control value is 0.4
    with warnings.catch_warnings():
        warnings.simplefilter("error", NeutrosophicValidityWarning)
        s = interpolate_surface(data, 3, 2)
    assert s.valid and s.surface_valid and s.violations == ()
    assert isinstance(s.net, ControlNet)
    assert np.allclose(s.net.truth[:, 0], [0.1, 0.4, 0.7])


def test_control_invalid_but_surface_valid():
    # quadratic Bezier through 0, 1, 0 at u = 0, 1/2, 1: P1 / 2 = 1 -> P1 = 2, S(u) = 4u(1-u) <= 1
    data = line_data([0.0, 1.0, 0.0])
    with pytest.warns(
        NeutrosophicValidityWarning, match=r"truth.*outside \[0, 1\].*stays in \[0, 1\]"
    ):
        s = interpolate_surface(data, 3, 2)
    assert not s.valid and s.surface_valid
    assert [(v.where, v.field, v.index) for v in s.violations] == [
        ("control", "truth", (1, 0)),
        ("control", "truth", (1, 1)),
    ]
    assert all(abs(v.value - 2.0) < 1e-12 and v.bound == 1.0 for v in s.violations)
    assert isinstance(s.net, ControlGrid) and not isinstance(s.net, ControlNet)
    with pytest.raises(ValueError, match=r"truth\[1, 0\] = 2.* is outside \[0, 1\]"):
        s.net.to_control_net()
    # still an NBSplineSurface: evaluates over the unchecked values
    assert abs(s.evaluate([0.5], [0.3]).truth[0, 0] - 1.0) < 1e-12
    assert abs(s.evaluate([0.25], [0.3]).truth[0, 0] - 0.75) < 1e-12


def test_surface_leaves_the_unit_interval():
    # uniform u = 0, 1/2, 1; truth 0, 1, 1 -> P = (0, 3/2, 1), S = 3u - 2u^2, max 9/8 at u = 3/4
    # falsity 1, 0, 0 -> P = (1, -1/2, 0), S = 1 - 3u + 2u^2, min -1/8 at u = 3/4
    data = line_data([0.0, 1.0, 1.0], falsity_u=[1.0, 0.0, 0.0])
    with pytest.warns(NeutrosophicValidityWarning, match="surface itself leaves"):
        s = interpolate_surface(data, 3, 2, parameterization="uniform")
    assert not s.valid and not s.surface_valid
    control = {
        (v.field, v.index): v.value for v in s.violations if v.where == "control"
    }
    assert control == pytest.approx(
        {
            ("truth", (1, 0)): 1.5,
            ("truth", (1, 1)): 1.5,
            ("falsity", (1, 0)): -0.5,
            ("falsity", (1, 1)): -0.5,
        }
    )
    surf = {v.field: v for v in s.violations if v.where == "surface"}
    assert set(surf) == {"truth", "falsity"}
    assert surf["truth"].value == pytest.approx(9 / 8) and surf["truth"].bound == 1.0
    assert surf["truth"].index[0] == pytest.approx(0.75)
    assert (
        surf["falsity"].value == pytest.approx(-1 / 8) and surf["falsity"].bound == 0.0
    )
    assert surf["falsity"].index[0] == pytest.approx(0.75)
    assert "surface truth(u=0.75" in str(surf["truth"]) and "> 1" in str(surf["truth"])
    assert isinstance(surf["truth"], Violation)


def test_warn_false_keeps_the_flags():
    data = line_data([0.0, 1.0, 0.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        s = interpolate_surface(data, 3, 2, warn=False)
    assert not s.valid and len(s.violations) == 2
    with (
        warnings.catch_warnings()
    ):  # a filter on UserWarning (what users set) reaches it
        warnings.simplefilter("error", UserWarning)
        with pytest.raises(NeutrosophicValidityWarning):
            interpolate_surface(data, 3, 2)


def test_rounding_level_excursions_are_not_violations():
    data = line_data(
        [1.0, 1.0, 1.0, 1.0]
    )  # constant 1: control values 1 up to rounding
    s = interpolate_surface(data, 4, 2)
    assert s.valid and float(np.max(s.net.truth)) <= 1.0


@pytest.mark.parametrize(
    "call,exc,message",
    [
        (
            lambda d: interpolate_surface({"x": 1}, 3, 3),
            TypeError,
            "data must be a ControlNet",
        ),
        (
            lambda d: interpolate_surface(d, 1, 3),
            ValueError,
            r"order_u = 1; .*2 <= order_u <= 5",
        ),
        (
            lambda d: interpolate_surface(d, 3, 5),
            ValueError,
            r"order_w = 5; expected 2 <= order_w <= 4 \(the number of data points along w\)",
        ),
        (
            lambda d: interpolate_surface(d, 3.0, 3),
            TypeError,
            r"order_u = 3.0 \(float\) is not an integer",
        ),
        (
            lambda d: interpolate_surface(d, 3, True),
            TypeError,
            "order_w = True is a bool",
        ),
        (
            lambda d: interpolate_surface(d, 3, 3, parameterization="arc"),
            ValueError,
            "parameterization = 'arc'",
        ),
        (lambda d: interpolate_surface(d, 3, 3, tol=-1), ValueError, "tol = -1"),
        (
            lambda d: interpolate_surface(d, 3, 3, samples_per_span=0),
            ValueError,
            "samples_per_span = 0",
        ),
    ],
)
def test_bad_input(call, exc, message):
    data = grid_data(5, 4)
    with pytest.raises(exc, match=message):
        call(data)


def test_coincident_points_are_named():
    x, y = np.meshgrid([0.0, 1.0, 1.0, 2.0], [0.0, 1.0], indexing="ij")
    z = np.full((4, 2), 0.5)
    with pytest.raises(ValueError, match=r"data points 1 and 2 along u coincide"):
        interpolate_surface(ControlNet(x, y, z, z, z), 3, 2)
    x0 = np.zeros((4, 2))
    with pytest.raises(
        ValueError, match=r"along u: chord-length parameters are undefined"
    ):
        interpolate_surface(ControlNet(x0, np.zeros((4, 2)), z, z, z), 3, 2)
    s = interpolate_surface(
        ControlNet(x0, np.zeros((4, 2)), z, z, z), 3, 2, parameterization="uniform"
    )
    assert s.valid  # uniform parameters do not need distinct positions


# -- the contract: a valid interpolant is a genuine surface, an invalid one claims nothing it cannot keep --------
def test_valid_interpolant_offers_every_surface_method_through_its_surface():
    xs, ys = np.meshgrid([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0], indexing="ij")
    data = ControlNet(
        xs,
        ys,
        truth=0.2 + 0.1 * xs,
        indeterminacy=0.1 + 0.05 * ys,
        falsity=np.full((4, 3), 0.5),
    )
    s = interpolate_surface(data, 3, 3)
    assert s.valid and isinstance(s.surface, NBSplineSurface) and s.surface.net is s.net
    u, w = s.params(9, 7)
    direct = s.evaluate(u, w)
    for (
        name
    ) in nblib.neutrosophic.FIELDS:  # the interpolant and its surface are one surface
        np.testing.assert_allclose(
            s.surface.evaluate(u, w)[name], direct[name], rtol=0, atol=1e-14
        )
    finer = s.surface.insert_knot(0.3)  # knot insertion keeps the surface (Boehm)
    np.testing.assert_allclose(
        finer.evaluate(u, w).truth, direct.truth, rtol=0, atol=1e-14
    )
    curve = s.surface.isocurve(
        u=0.5
    )  # the truth of x = 0.2 + 0.1 x is linear: hand value at any w
    assert curve.evaluate([0.25]).truth[0] == pytest.approx(
        float(s.evaluate([0.5], [0.25]).truth[0, 0]), abs=1e-14
    )


def test_invalid_interpolant_evaluates_outside_the_unit_interval_and_has_no_surface_methods():
    # quadratic Bezier through 0, 1, 0 at u = 0, 1/2, 1: control 0, 2, 0 (hand derivation)
    xs, ys = np.meshgrid([0.0, 1.0, 2.0], [0.0, 1.0], indexing="ij")
    t = np.array([[0.0, 0.0], [1.0, 1.0], [0.0, 0.0]])
    s = quiet(
        interpolate_surface,
        ControlNet(xs, ys, t, np.zeros((3, 2)), np.zeros((3, 2))),
        3,
        2,
    )
    assert not s.valid and s.surface is None and isinstance(s.net, ControlGrid)
    assert s.control.truth[:, 0].tolist() == pytest.approx([0.0, 2.0, 0.0], abs=1e-14)
    assert s.evaluate([0.25], [0.0]).truth[0, 0] == pytest.approx(
        0.75, abs=1e-14
    )  # 2 * 2 * (1/4)(3/4)
    for method in ("insert_knot", "elevate_degree", "isocurve"):
        assert not hasattr(s, method)


def test_interpolant_is_immutable_and_copies_through_the_constructor():
    import copy
    import pickle

    s = quiet(interpolate_surface, grid_data(5, 4, seed=3), 3, 3)
    for arr in (s.control.truth, s.knots_u, s.params_u, s.check_params[0]):
        with pytest.raises(ValueError, match="cannot set WRITEABLE"):
            arr.flags.writeable = True
    with pytest.raises(AttributeError):
        s.valid = True
    for twin in (copy.copy(s), copy.deepcopy(s), pickle.loads(pickle.dumps(s))):
        assert twin.valid == s.valid and len(twin.violations) == len(s.violations)
        np.testing.assert_array_equal(twin.control.truth, s.control.truth)
