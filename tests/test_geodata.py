"""nblib.geodata: projection, the sea/level membership rule, the sample grid, maps, the coast widget.

Expected values are derived by hand (the rule on small arrays, written out
entry by entry), from the haversine great-circle distance, or read from the
sample file with numpy directly -- never from the functions under test.
"""
from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import given  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from hypothesis.extra.numpy import arrays  # noqa: E402

from conftest import FAST  # noqa: E402
from nblib import geodata  # noqa: E402
from nblib.plot import maps  # noqa: E402
from nblib.geodata import (  # noqa: E402
    EARTH_RADIUS_KM,
    elevation_grid,
    level_memberships,
    load_topobathy,
    project_lonlat,
    sea_memberships,
)

R = EARTH_RADIUS_KM


def haversine_km(lon1, lat1, lon2, lat2, radius=R):
    """Great-circle distance on a sphere (the haversine formula), written out independently."""
    p1, p2 = math.radians(lat1), math.radians(lat2)
    dp, dl = p2 - p1, math.radians(lon2 - lon1)
    a = math.sin(dp / 2) ** 2 + math.cos(p1) * math.cos(p2) * math.sin(dl / 2) ** 2
    return 2 * radius * math.asin(math.sqrt(a))


# --------------------------------------------------------------------------- projection
def test_one_degree_on_the_equator_and_a_meridian():
    x, y = project_lonlat([1.0, 0.0], [0.0, 1.0], origin=(0.0, 0.0), true_scale_lat=0.0)
    one_degree = R * math.pi / 180
    assert x.tolist() == pytest.approx([one_degree, 0.0], rel=1e-15, abs=1e-12)
    assert y.tolist() == pytest.approx([0.0, one_degree], rel=1e-15, abs=1e-12)


def test_east_west_scale_is_cos_of_the_true_scale_latitude():
    x, _ = project_lonlat(236.0, 49.0, origin=(235.0, 49.0), true_scale_lat=60.0)
    assert float(x) == pytest.approx(R * math.pi / 180 * 0.5, rel=1e-12)  # cos 60 deg = 1/2


def test_longitude_difference_wraps_across_0_and_360():
    a, _ = project_lonlat(1.0, 0.0, origin=(359.0, 0.0), true_scale_lat=0.0)
    b, _ = project_lonlat(-126.0, 48.0, origin=(234.0, 48.0), true_scale_lat=49.0)  # 234 E = 126 W
    assert float(a) == pytest.approx(2 * R * math.pi / 180, rel=1e-12)
    assert float(b) == pytest.approx(0.0, abs=1e-9)


def test_short_spans_agree_with_the_haversine_distance():
    rng = np.random.default_rng(7)
    for _ in range(200):
        lon1, lat1 = rng.uniform(234, 238), rng.uniform(48, 50)
        bearing, dist = rng.uniform(0, 2 * np.pi), rng.uniform(0.5, 20.0)   # up to 20 km
        lat2 = lat1 + math.degrees(dist * math.cos(bearing) / R)
        lon2 = lon1 + math.degrees(dist * math.sin(bearing) / (R * math.cos(math.radians(lat1))))
        mid = (lat1 + lat2) / 2
        x, y = project_lonlat([lon1, lon2], [lat1, lat2], origin=(234.0, 48.0), true_scale_lat=mid)
        planar = math.hypot(x[1] - x[0], y[1] - y[0])
        assert planar == pytest.approx(haversine_km(lon1, lat1, lon2, lat2), rel=1e-4)


def test_north_south_distances_are_exact_and_the_documented_distortion_holds():
    _, y = project_lonlat([235.0, 235.0], [48.0, 50.0], origin=(234.0, 48.0), true_scale_lat=49.0)
    assert y[1] - y[0] == pytest.approx(haversine_km(235, 48, 235, 50), rel=1e-12)
    # one degree south of the true-scale parallel east-west lengths shrink by about tan(49 deg) * 1 deg
    x, _ = project_lonlat([235.0, 235.1], [48.0, 48.0], origin=(234.0, 48.0), true_scale_lat=49.0)
    ratio = (x[1] - x[0]) / haversine_km(235.0, 48.0, 235.1, 48.0)
    assert ratio - 1 == pytest.approx(math.cos(math.radians(49)) / math.cos(math.radians(48)) - 1, rel=1e-3)
    assert -0.021 < ratio - 1 < -0.019


def test_unproject_inverts_project():
    rng = np.random.default_rng(3)
    lon, lat = rng.uniform(234, 238, 50), rng.uniform(48, 50, 50)
    x, y = project_lonlat(lon, lat, origin=(234.0, 48.0), true_scale_lat=49.0)
    back_lon, back_lat = geodata.unproject_xy(x, y, origin=(234.0, 48.0), true_scale_lat=49.0)
    np.testing.assert_allclose(back_lon, lon, rtol=0, atol=1e-10)
    np.testing.assert_allclose(back_lat, lat, rtol=0, atol=1e-10)
    with pytest.raises(ValueError, match="true_scale_lat = -90.0"):
        geodata.unproject_xy(0.0, 0.0, origin=(0.0, 0.0), true_scale_lat=-90.0)


@pytest.mark.parametrize("kwargs, exc, text", [
    ({"lon": [0.0], "lat": [91.0]}, ValueError, "lat[0] = 91.0 is not a latitude"),
    ({"lon": [0.0, np.nan], "lat": [0.0, 0.0]}, ValueError, "lon[1] = nan is not finite"),
    ({"lon": [[0.0, 1.0], [2.0]], "lat": 0.0}, ValueError, "lon is ragged"),
    ({"lon": "0", "lat": 0.0}, TypeError, "lon = '0' is not a real number"),
    ({"lon": [0.0], "lat": [0.0], "true_scale_lat": 90.0}, ValueError, "true_scale_lat = 90.0"),
    ({"lon": [0.0], "lat": [0.0], "origin": 5.0}, TypeError, "origin = 5.0; expected a pair"),
    ({"lon": [0.0, 1.0], "lat": [0.0, 1.0, 2.0]}, ValueError, "they must broadcast"),
    ({"lon": [True], "lat": [0.0]}, TypeError, "lon"),
])
def test_projection_refuses_bad_input(kwargs, exc, text):
    args = {"origin": (0.0, 0.0), "true_scale_lat": 0.0, **kwargs}
    with pytest.raises(exc) as info:
        project_lonlat(**args)
    assert text in str(info.value)


# --------------------------------------------------------------------------- the rule, by hand
def test_sea_rule_on_a_three_by_three_grid_by_hand():
    h = np.array([[-400.0, -100.0, -20.0],
                  [-150.0, -1.0, 30.0],
                  [-60.0, 10.0, 500.0]])
    m = sea_memberships(h, depth_scale=200, height_scale=100, border_scale=40, relief_scale=800)
    # truth = depth / 200, clipped; falsity = height / 100, clipped
    assert m.truth.tolist() == [[1.0, 0.5, 0.1], [0.75, 0.005, 0.0], [0.3, 0.0, 0.0]]
    assert m.falsity.tolist() == [[0.0, 0.0, 0.0], [0.0, 0.0, 0.3], [0.0, 0.1, 1.0]]
    # border = max(0, 1 - |h| / 40)
    border = [[0.0, 0.0, 0.5], [0.0, 1 - 1 / 40, 0.25], [0.0, 0.75, 0.0]]
    np.testing.assert_allclose(m.border, border, rtol=0, atol=1e-15)
    # 3 x 3 neighbourhoods (clipped at the edges): lo, hi and whether 0 m lies strictly between
    # (0,0): {-400,-100,-150,-1}: no      (0,1): {-400,-100,-20,-150,-1,30}: yes, relief 430
    # (0,2): {-100,-20,-1,30}: yes, 130   (1,0): {-400,-100,-150,-1,-60,10}: yes, 410
    # (1,1): all nine: 900              (1,2): {-100,-20,-1,30,10,500}: 600
    # (2,0): {-150,-1,-60,10}: 160      (2,1): {-150,-1,30,-60,10,500}: 650   (2,2): {-1,30,10,500}: 501
    relief = [[399.0, 430.0, 130.0], [410.0, 900.0, 600.0], [160.0, 650.0, 501.0]]
    assert m.relief.tolist() == relief
    coarse = [[0.0, 430 / 800, 130 / 800], [410 / 800, 1.0, 600 / 800], [160 / 800, 650 / 800, 501 / 800]]
    np.testing.assert_allclose(m.coarse, coarse, rtol=1e-15, atol=0)
    np.testing.assert_allclose(m.indeterminacy, np.maximum(border, coarse), rtol=1e-15, atol=0)
    for name in ("truth", "indeterminacy", "falsity"):
        assert m[name] is getattr(m, name)


def test_above_500_m_by_hand():
    h = np.array([[300.0, 480.0, 900.0]])
    m = level_memberships(h, level=500, side="above", truth_scale=400, falsity_scale=100,
                          border_scale=40, relief_scale=1200)
    assert m.truth.tolist() == [[0.0, 0.0, 1.0]]          # (900 - 500) / 400
    np.testing.assert_allclose(m.falsity, [[1.0, 0.2, 0.0]], atol=1e-15)   # 200/100 -> 1; 20/100
    np.testing.assert_allclose(m.border, [[0.0, 0.5, 0.0]], atol=1e-15)    # 1 - 20/40
    # windows {300, 480} (500 not inside), {300, 480, 900} (relief 600), {480, 900} (relief 420)
    np.testing.assert_allclose(m.coarse, [[0.0, 0.5, 0.35]], atol=1e-15)
    np.testing.assert_allclose(m.indeterminacy, [[0.0, 0.5, 0.35]], atol=1e-15)


def test_the_level_itself_is_fully_indeterminate_and_infinite_relief_scale_switches_coarse_off():
    m = sea_memberships([[0.0, -300.0], [900.0, -50.0]], relief_scale=math.inf)
    assert m.indeterminacy[0, 0] == 1.0 and m.truth[0, 0] == 0.0 and m.falsity[0, 0] == 0.0
    assert m.coarse.tolist() == [[0.0, 0.0], [0.0, 0.0]]


heights = arrays(np.float64, st.tuples(st.integers(1, 6), st.integers(1, 6)),
                 elements=st.floats(-3000, 3000, allow_nan=False))
scale = st.floats(1e-3, 1e4)


@FAST
@given(heights, scale, scale, scale, scale, st.floats(-500, 500))
def test_memberships_are_in_the_unit_interval_and_truth_and_falsity_exclude_each_other(h, s1, s2, s3, s4, level):
    m = level_memberships(h, level=level, truth_scale=s1, falsity_scale=s2, border_scale=s3, relief_scale=s4)
    for name in ("truth", "indeterminacy", "falsity"):
        v = m[name]
        assert v.shape == h.shape and np.all((v >= 0) & (v <= 1))
    assert np.all(m.truth * m.falsity == 0)   # truth needs h < level, falsity h > level


@FAST
@given(heights, scale, scale)
def test_above_on_minus_h_is_below_on_h(h, s1, s2):
    below = level_memberships(h, 0.0, "below", truth_scale=s1, falsity_scale=s2)
    above = level_memberships(-h, 0.0, "above", truth_scale=s1, falsity_scale=s2)
    for name in ("truth", "indeterminacy", "falsity"):
        np.testing.assert_array_equal(below[name], above[name])


@pytest.mark.parametrize("kwargs, exc, text", [
    ({"border_scale": 0.0}, ValueError, "border_scale = 0.0; expected a finite number > 0"),
    ({"truth_scale": -1}, ValueError, "truth_scale = -1.0"),
    ({"falsity_scale": math.nan}, ValueError, "falsity_scale = nan is not finite"),
    ({"relief_scale": math.nan}, ValueError, "relief_scale = nan"),
    ({"relief_scale": True}, TypeError, "relief_scale = True"),
    ({"side": "under"}, ValueError, "side = 'under'; expected one of ('below', 'above')"),
    ({"side": 1}, TypeError, "side = 1"),
    ({"level": "zero"}, TypeError, "level = 'zero' is not a real number"),
])
def test_rule_refuses_bad_parameters(kwargs, exc, text):
    with pytest.raises(exc) as info:
        level_memberships([[0.0, 1.0]], **kwargs)
    assert text in str(info.value)


@pytest.mark.parametrize("h, exc, text", [
    ([1.0, 2.0], ValueError, "heights must be"),
    ([[1.0, np.inf]], ValueError, "heights[0, 1] = inf is not finite"),
    ([[1.0], [2.0, 3.0]], ValueError, "heights is ragged"),
    ([["a", 1.0]], TypeError, "heights[0, 0]"),
    (np.zeros((0, 3)), ValueError, "heights has shape (0, 3)"),
])
def test_rule_refuses_bad_heights(h, exc, text):
    with pytest.raises(exc) as info:
        sea_memberships(h)
    assert text in str(info.value)


# --------------------------------------------------------------------------- grids
def test_elevation_grid_coordinates_and_samples():
    g = elevation_grid([10.0, 10.5, 11.0], [0.0, 0.5], [[1.0, -2.0, 3.0], [0.0, 5.0, -1.0]])
    dx = R * math.radians(0.5) * math.cos(math.radians(0.25))
    np.testing.assert_allclose(g.x, [0.0, dx, 2 * dx], rtol=1e-14)
    np.testing.assert_allclose(g.y, [0.0, R * math.radians(0.5)], rtol=1e-14)
    x, y, v = g.samples()
    # sample k is height[j, i] at (x[i], y[j]), rows (latitude) outer
    assert v.tolist() == [1.0, -2.0, 3.0, 0.0, 5.0, -1.0]
    np.testing.assert_allclose(x, [0, dx, 2 * dx] * 2, rtol=1e-14)
    assert y[:3].tolist() == [0.0, 0.0, 0.0] and y[3] == pytest.approx(R * math.radians(0.5))
    assert g.samples(step=2)[2].tolist() == [1.0, 3.0]


@pytest.mark.parametrize("lon, lat, h, text", [
    ([0.0, 0.0], [0.0, 1.0], [[1, 2], [3, 4]], "lon must increase, but lon[1] = 0.0 <= lon[0] = 0.0"),
    ([0.0, 1.0], [0.0, 95.0], [[1, 2], [3, 4]], "lat[1] = 95.0 is not a latitude"),
    ([0.0], [0.0, 1.0], [[1], [2]], "lon has 1 value(s); expected at least 2"),
    ([0.0, 1.0], [0.0, 1.0], [[1, 2]], "height has shape (1, 2), expected (2, 2)"),
])
def test_elevation_grid_refuses_bad_input(lon, lat, h, text):
    with pytest.raises(ValueError) as info:
        elevation_grid(lon, lat, h)
    assert text in str(info.value)


def test_the_sample_grid_is_read_as_stored():
    from matplotlib import cbook

    with np.load(cbook.get_sample_data("topobathy.npz", asfileobj=False)) as raw:
        topo, lon, lat = raw["topo"], raw["longitude"], raw["latitude"]
    g = load_topobathy()
    assert g.shape == topo.shape == (91, 120)
    np.testing.assert_array_equal(g.height, topo.astype(np.float64))
    assert (g.height.min(), g.height.max()) == (-1437.0, 2205.0)       # the range stated in issue 14
    assert 234.0 < lon[0] < lon[-1] < 238.0 and 48.0 < lat[0] < lat[-1] < 50.0
    # one grid step east on the true-scale parallel 49 N is the great-circle distance of the step
    step = float(lon[-1]) - float(lon[-2])
    assert g.x[-1] - g.x[-2] == pytest.approx(haversine_km(236.0, 49.0, 236.0 + step, 49.0), rel=1e-6)
    assert g.y[-1] == pytest.approx(haversine_km(235.0, 48.0, 235.0, float(lat[-1])), rel=1e-12)


# --------------------------------------------------------------------------- maps
def test_maps_have_colorbars_km_labels_and_membership_colours():
    g = elevation_grid([0.0, 0.1, 0.2], [0.0, 0.1], [[-50.0, 1.0, 90.0], [-80.0, -1.0, 40.0]])
    ax = maps.plot_heights(g)
    assert "km" in ax.get_xlabel() and "km" in ax.get_ylabel() and len(ax.figure.axes) == 2
    plt.close(ax.figure)
    axes = maps.plot_rule(g, sea_memberships(g.height))
    assert len(axes[0].figure.axes) == 6                                # three maps, three colorbars
    for ax, colour in zip(axes, ("#004488", "#DDAA33", "#BB5566")):
        top = ax.collections[0].get_cmap()(1.0)
        assert matplotlib.colors.to_hex(top).lower() == colour.lower()
        assert ax.get_xlabel() == "x (km)"
    plt.close(axes[0].figure)
    with pytest.raises(ValueError, match="field = 'truthy'"):
        maps.plot_field([0, 1], [0, 1], np.zeros((2, 2)), field="truthy")


# --------------------------------------------------------------------------- the widget (kernel side)
def small_grid():
    return elevation_grid([0.0, 0.1, 0.2], [0.0, 0.1], [[-300.0, -1.0, 80.0], [-500.0, 20.0, 400.0]])


def test_coast_explorer_hooks_and_first_state():
    from nblib.widgets import coast_explorer

    box = coast_explorer(small_grid())
    assert "nblib-coast" in box._dom_classes
    assert "nblib-message" in box.message._dom_classes and box.message.value == ""
    assert "nblib-plot" in box.plot._dom_classes and "nblib-status" in box.status._dom_classes
    assert set(box.controls) == {"depth_scale", "height_scale", "border_scale", "relief_scale"}
    for key, w in box.controls.items():
        assert f"nblib-ctl-{key.replace('_', '-')}" in w._dom_classes
    assert box.state.truth[0, 0] == 1.0 and box.state.truth[1, 0] == 1.0      # 300 and 500 m deep, scale 200


def test_coast_explorer_accepts_a_change_and_refuses_a_bad_scale_keeping_the_last_good_state():
    from nblib.widgets import coast_explorer

    box = coast_explorer(small_grid())
    box.controls["depth_scale"].value = 600.0
    assert box.state.truth[0, 0] == 0.5 and box.state.truth[1, 0] == pytest.approx(500 / 600)
    assert box.message.value == ""
    good = box.state
    box.controls["border_scale"].value = -5.0
    assert "border_scale = -5.0" in box.message.value and "Refused" in box.message.value
    assert box.controls["border_scale"].value == 50.0                   # the field is set back
    assert box.state is good                                            # the maps are not redrawn
    box.controls["border_scale"].value = 100.0                          # a good value clears the message
    assert box.message.value == ""
    assert box.state.border[0, 1] == pytest.approx(1 - 1 / 100)         # 1 m deep, border scale 100


def test_coast_explorer_refuses_bad_initial_scales_with_the_library_message():
    from nblib.widgets import coast_explorer

    with pytest.raises(ValueError, match="relief_scale = 0.0"):
        coast_explorer(small_grid(), relief_scale=0.0)
