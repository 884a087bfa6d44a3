"""nblib.geodata: projection, the sea/level membership rule, the sample grid (the maps: tests/plot).

Expected values are derived by hand (the rule on small arrays, written out
entry by entry), from the haversine great-circle distance, or read from the
sample file with numpy directly -- never from the functions under test.
"""

from __future__ import annotations

import importlib.util
import math
import os
from fractions import Fraction

import numpy as np
import pytest
from conftest import FAST
from hypothesis import example, given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from nblib import geodata
from nblib.geodata import (
    EARTH_RADIUS_KM,
    elevation_grid,
    level_memberships,
    load_topobathy,
    project_lonlat,
    sea_memberships,
)

R = EARTH_RADIUS_KM


def _sample_file():
    """The raw topobathy.npz in matplotlib's sample data, found without importing matplotlib."""
    (package,) = importlib.util.find_spec("matplotlib").submodule_search_locations
    return os.path.join(package, "mpl-data", "sample_data", "topobathy.npz")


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
    assert float(x) == pytest.approx(
        R * math.pi / 180 * 0.5, rel=1e-12
    )  # cos 60 deg = 1/2


def test_longitude_difference_wraps_across_0_and_360():
    a, _ = project_lonlat(1.0, 0.0, origin=(359.0, 0.0), true_scale_lat=0.0)
    b, _ = project_lonlat(
        -126.0, 48.0, origin=(234.0, 48.0), true_scale_lat=49.0
    )  # 234 E = 126 W
    assert float(a) == pytest.approx(2 * R * math.pi / 180, rel=1e-12)
    assert float(b) == pytest.approx(0.0, abs=1e-9)


def test_short_spans_agree_with_the_haversine_distance():
    rng = np.random.default_rng(7)
    for _ in range(200):
        lon1, lat1 = rng.uniform(234, 238), rng.uniform(48, 50)
        bearing, dist = rng.uniform(0, 2 * np.pi), rng.uniform(0.5, 20.0)  # up to 20 km
        lat2 = lat1 + math.degrees(dist * math.cos(bearing) / R)
        lon2 = lon1 + math.degrees(
            dist * math.sin(bearing) / (R * math.cos(math.radians(lat1)))
        )
        mid = (lat1 + lat2) / 2
        x, y = project_lonlat(
            [lon1, lon2], [lat1, lat2], origin=(234.0, 48.0), true_scale_lat=mid
        )
        planar = math.hypot(x[1] - x[0], y[1] - y[0])
        assert planar == pytest.approx(haversine_km(lon1, lat1, lon2, lat2), rel=1e-4)


def test_north_south_distances_are_exact_and_the_documented_distortion_holds():
    _, y = project_lonlat(
        [235.0, 235.0], [48.0, 50.0], origin=(234.0, 48.0), true_scale_lat=49.0
    )
    assert y[1] - y[0] == pytest.approx(haversine_km(235, 48, 235, 50), rel=1e-12)
    # one degree south of the true-scale parallel east-west lengths shrink by about tan(49 deg) * 1 deg
    x, _ = project_lonlat(
        [235.0, 235.1], [48.0, 48.0], origin=(234.0, 48.0), true_scale_lat=49.0
    )
    ratio = (x[1] - x[0]) / haversine_km(235.0, 48.0, 235.1, 48.0)
    assert ratio - 1 == pytest.approx(
        math.cos(math.radians(49)) / math.cos(math.radians(48)) - 1, rel=1e-3
    )
    assert -0.021 < ratio - 1 < -0.019


def test_unproject_inverts_project():
    rng = np.random.default_rng(3)
    lon, lat = rng.uniform(234, 238, 50), rng.uniform(48, 50, 50)
    x, y = project_lonlat(lon, lat, origin=(234.0, 48.0), true_scale_lat=49.0)
    back_lon, back_lat = geodata.unproject_xy(
        x, y, origin=(234.0, 48.0), true_scale_lat=49.0
    )
    np.testing.assert_allclose(back_lon, lon, rtol=0, atol=1e-10)
    np.testing.assert_allclose(back_lat, lat, rtol=0, atol=1e-10)
    with pytest.raises(ValueError, match="true_scale_lat = -90.0"):
        geodata.unproject_xy(0.0, 0.0, origin=(0.0, 0.0), true_scale_lat=-90.0)


@pytest.mark.parametrize(
    "kwargs, exc, text",
    [
        ({"lon": [0.0], "lat": [91.0]}, ValueError, "lat[0] = 91.0 is not a latitude"),
        (
            {"lon": [0.0, np.nan], "lat": [0.0, 0.0]},
            ValueError,
            "lon[1] = nan is not finite",
        ),
        ({"lon": [[0.0, 1.0], [2.0]], "lat": 0.0}, ValueError, "lon is ragged"),
        ({"lon": "0", "lat": 0.0}, TypeError, "lon = '0' is not a real number"),
        (
            {"lon": [0.0], "lat": [0.0], "true_scale_lat": 90.0},
            ValueError,
            "true_scale_lat = 90.0",
        ),
        (
            {"lon": [0.0], "lat": [0.0], "origin": 5.0},
            TypeError,
            "origin = 5.0; expected a pair",
        ),
        (
            {"lon": [0.0, 1.0], "lat": [0.0, 1.0, 2.0]},
            ValueError,
            "they must broadcast",
        ),
        ({"lon": [True], "lat": [0.0]}, TypeError, "lon"),
    ],
)
def test_projection_refuses_bad_input(kwargs, exc, text):
    args = {"origin": (0.0, 0.0), "true_scale_lat": 0.0, **kwargs}
    with pytest.raises(exc) as info:
        project_lonlat(**args)
    assert text in str(info.value)


# --------------------------------------------------------------------------- the rule, by hand
F_ = Fraction


def test_sea_rule_on_a_three_by_three_grid_by_hand():
    h = np.array([[-400.0, -1.0, 30.0], [-60.0, -8.0, 12.0], [-1.0, -1.0, 500.0]])
    m = sea_memberships(h)  # defaults: scales 20 m, reach 1/2 step, flag -1 m, f = 1/2
    # margins d = -h; the coast crossings on the grid lines to the four neighbours, t = |d0| / (|d0| + |d1|):
    # (0,1) -1 | 30: t = 1/31 -> c = 1 - 2/31;   (0,2): t = 30/31 > 1/2 -> 0
    # (1,1) -8 | 12: t = 8/20 -> c = 1 - 4/5;    (1,2): t = 12/20 > 1/2 -> 0
    # (2,1) -1 | 500: t = 1/501 -> c = 1 - 2/501; (2,2): t = 500/501 -> 0; every other point: no crossing
    crossing = [[0, 1 - F_(2, 31), 0], [0, F_(1, 5), 0], [0, 1 - F_(2, 501), 0]]
    flagged = [[False, True, False], [False, False, False], [True, True, False]]
    # evidence min(1, |h| / 20); 1 at the flags: only (1,1) 8/20 and (1,2) 12/20 are below 1
    evidence = [[1, 1, 1], [1, F_(2, 5), F_(3, 5)], [1, 1, 1]]
    # I = c, at the flags 1 - (1 - c)(1 - 1/2)
    indeterminacy = [
        [0, 1 - F_(1, 31), 0],
        [0, F_(1, 5), 0],
        [F_(1, 2), 1 - F_(1, 501), 0],
    ]
    # T = e (1 - I) on the sea side, F = e (1 - I) on the land side
    truth = [[1, F_(1, 31), 0], [1, F_(2, 5) * F_(4, 5), 0], [F_(1, 2), F_(1, 501), 0]]
    falsity = [[0, 0, 1], [0, 0, F_(3, 5)], [0, 0, 1]]
    assert m.flagged.tolist() == flagged
    for name, expected in (
        ("crossing", crossing),
        ("evidence", evidence),
        ("indeterminacy", indeterminacy),
        ("truth", truth),
        ("falsity", falsity),
    ):
        np.testing.assert_allclose(
            getattr(m, name),
            np.array(expected, dtype=float),
            rtol=1e-14,
            atol=1e-15,
            err_msg=name,
        )
    total = m.truth + m.indeterminacy + m.falsity
    # 1 - (1 - e)(1 - I): below 1 only at (1,1): 1 - (3/5)(4/5) = 13/25, and at (1,2): 1 - (2/5) = 3/5
    np.testing.assert_allclose(
        total, [[1, 1, 1], [1, 13 / 25, 3 / 5], [1, 1, 1]], rtol=1e-14
    )
    for name in ("truth", "indeterminacy", "falsity"):
        assert m[name] is getattr(m, name)


def test_above_500_m_by_hand():
    m = level_memberships(
        [[300.0, 480.0, 900.0]],
        level=500,
        side="above",
        truth_scale=400,
        falsity_scale=100,
        reach=1.0,
    )
    # margins h - 500 = -200, -20, 400; the level 20/420 = 1/21 of a step from the middle point
    np.testing.assert_allclose(
        m.crossing, [[0, 20 / 21, 1 / 21]], rtol=1e-14, atol=1e-15
    )
    np.testing.assert_allclose(
        m.evidence, [[1, 0.2, 1]], rtol=1e-14
    )  # 200/100 -> 1; 20/100; 400/400
    np.testing.assert_allclose(m.truth, [[0, 0, 20 / 21]], rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(m.falsity, [[1, 0.2 / 21, 0]], rtol=1e-14, atol=1e-15)


def test_a_flag_on_the_false_side_and_a_flag_at_the_level():
    # "below 0" with the placeholder +3 (say, land of unknown height): evidence 1 against, I at least 1/4
    m = level_memberships(
        [[3.0, 3.0], [40.0, 50.0]], flag_value=3.0, flag_indeterminacy=0.25
    )
    assert m.flagged.tolist() == [[True, True], [False, False]]
    np.testing.assert_allclose(m.indeterminacy, [[0.25, 0.25], [0, 0]], atol=1e-15)
    np.testing.assert_allclose(m.falsity, [[0.75, 0.75], [1, 1]], atol=1e-15)
    assert not m.truth.any()
    # a flag exactly at the level: no side, so no evidence; the level runs through it (c = 1, I = 1)
    m = level_memberships([[0.0, -30.0]], flag_value=0.0)
    assert m.evidence.tolist() == [[0.0, 1.0]] and m.indeterminacy.tolist() == [
        [1.0, 0.0]
    ]
    assert m.truth.tolist() == [[0.0, 1.0]]


def test_reach_one_shares_each_crossing_between_its_two_points():
    # with reach = 1 the two points on either side of a crossing get c = 1 - t and t: together 1
    h = np.array([[-30.0, 10.0, 70.0]])
    m = level_memberships(h, reach=1.0)
    np.testing.assert_allclose(
        m.crossing, [[1 / 4, 3 / 4, 0]], rtol=1e-14
    )  # t = 30/40 from the first


def naive_rule(
    h, level=0.0, side="below", s_true=20.0, s_false=20.0, reach=0.5, flag=None, f=0.5
):
    """The rule written out point by point in plain Python (an independent implementation)."""
    rows, cols = len(h), len(h[0])
    out = {
        k: [[0.0] * cols for _ in range(rows)]
        for k in ("truth", "indeterminacy", "falsity")
    }
    for j in range(rows):
        for i in range(cols):
            d = level - h[j][i] if side == "below" else h[j][i] - level
            t_min = 0.0 if d == 0 else math.inf
            for dj, di in ((0, 1), (0, -1), (1, 0), (-1, 0)):
                if 0 <= j + dj < rows and 0 <= i + di < cols and d != 0:
                    d1 = (
                        level - h[j + dj][i + di]
                        if side == "below"
                        else h[j + dj][i + di] - level
                    )
                    if d * d1 < 0 or (d > 0 > d1) or (d < 0 < d1):
                        t_min = min(t_min, abs(d) / (abs(d) + abs(d1)))
            c = max(0.0, 1.0 - t_min / reach)
            flagged = flag is not None and h[j][i] == flag
            e = (
                (1.0 if d != 0 else 0.0)
                if flagged
                else min(1.0, abs(d) / (s_true if d > 0 else s_false))
            )
            ind = 1 - (1 - c) * (1 - (f if flagged else 0.0))
            out["indeterminacy"][j][i] = ind
            out["truth"][j][i] = e * (1 - ind) if d > 0 else 0.0
            out["falsity"][j][i] = e * (1 - ind) if d < 0 else 0.0
    return out


heights = arrays(
    np.float64,
    st.tuples(st.integers(1, 6), st.integers(1, 6)),
    elements=st.sampled_from([-1.0, 0.0]) | st.floats(-3000, 3000, allow_nan=False),
)
scale = st.floats(1e-3, 1e4)


@FAST
@given(
    heights,
    scale,
    scale,
    st.floats(0.01, 1.0),
    st.floats(0, 1),
    st.sampled_from(["below", "above"]),
    st.sampled_from([None, -1.0, 0.0]),
)
# found by hypothesis: a subnormal height lost its sign when the margin was taken a quarter at a time
@example(np.array([[5e-324]]), 1.0, 1.0, 1.0, 0.0, "below", None)
@example(np.array([[-5e-324, 5e-324]]), 1.0, 1.0, 0.75, 0.5, "above", 0.0)
def test_the_rule_agrees_with_a_plain_python_version(h, s1, s2, reach, f, side, flag):
    m = level_memberships(
        h,
        side=side,
        truth_scale=s1,
        falsity_scale=s2,
        reach=reach,
        flag_value=flag,
        flag_indeterminacy=f,
    )
    ref = naive_rule(h.tolist(), 0.0, side, s1, s2, reach, flag, f)
    for name in ("truth", "indeterminacy", "falsity"):
        np.testing.assert_allclose(
            m[name], ref[name], rtol=1e-12, atol=1e-12, err_msg=name
        )


@FAST
@given(heights, scale, scale, st.floats(-500, 500), st.floats(0.01, 1.0))
def test_memberships_in_the_unit_interval_and_what_the_rule_can_and_cannot_say(
    h, s1, s2, level, reach
):
    m = level_memberships(
        h, level=level, truth_scale=s1, falsity_scale=s2, reach=reach, flag_value=-1.0
    )
    for name in ("truth", "indeterminacy", "falsity", "evidence", "crossing"):
        v = getattr(m, name)
        assert v.shape == h.shape and np.all((v >= 0) & (v <= 1))
    assert np.all(m.truth * m.falsity == 0)  # truth needs h < level, falsity h > level
    total = m.truth + m.indeterminacy + m.falsity
    np.testing.assert_allclose(
        total, 1 - (1 - m.evidence) * (1 - m.indeterminacy), atol=1e-12
    )
    assert np.all(total <= 1 + 1e-12)
    assert not np.any((m.truth == 1) & (m.indeterminacy > 0))  # T = 1 needs I = 0
    assert not np.any((m.falsity == 1) & (m.indeterminacy > 0))


@FAST
@given(heights, scale, scale)
def test_above_on_minus_h_is_below_on_h_and_the_axes_are_alike(h, s1, s2):
    below = level_memberships(h, 0.0, "below", truth_scale=s1, falsity_scale=s2)
    above = level_memberships(-h, 0.0, "above", truth_scale=s1, falsity_scale=s2)
    turned = level_memberships(h.T, 0.0, "below", truth_scale=s1, falsity_scale=s2)
    flipped = level_memberships(
        h[::-1, ::-1], 0.0, "below", truth_scale=s1, falsity_scale=s2
    )
    for name in ("truth", "indeterminacy", "falsity"):
        np.testing.assert_array_equal(below[name], above[name])
        np.testing.assert_array_equal(below[name], turned[name].T)
        np.testing.assert_array_equal(below[name], flipped[name][::-1, ::-1])


@pytest.mark.parametrize(
    "kwargs, exc, text",
    [
        (
            {"truth_scale": 0.0},
            ValueError,
            "truth_scale = 0.0; expected a finite number > 0",
        ),
        ({"truth_scale": -1}, ValueError, "truth_scale = -1.0"),
        ({"falsity_scale": math.nan}, ValueError, "falsity_scale = nan is not finite"),
        ({"falsity_scale": math.inf}, ValueError, "falsity_scale = inf is not finite"),
        ({"reach": 0.0}, ValueError, "reach = 0.0; expected 0 < reach <= 1"),
        ({"reach": True}, TypeError, "reach = True"),
        (
            {"flag_indeterminacy": 1.5},
            ValueError,
            "flag_indeterminacy = 1.5 is outside [0, 1]",
        ),
        ({"flag_value": "x"}, TypeError, "flag_value = 'x' is not a real number"),
        (
            {"side": "under"},
            ValueError,
            "side = 'under'; expected one of ('below', 'above')",
        ),
        ({"side": 1}, TypeError, "side = 1"),
        ({"level": "zero"}, TypeError, "level = 'zero' is not a real number"),
    ],
)
def test_rule_refuses_bad_parameters(kwargs, exc, text):
    with pytest.raises(exc) as info:
        level_memberships([[0.0, 1.0]], **kwargs)
    assert text in str(info.value)


@pytest.mark.parametrize(
    "h, exc, text",
    [
        ([1.0, 2.0], ValueError, "heights must be two-dimensional"),
        ([[1.0, np.inf]], ValueError, "heights[0, 1] = inf is not finite"),
        ([[1.0], [2.0, 3.0]], ValueError, "heights is ragged"),
        ([["a", 1.0]], TypeError, "heights[0, 0]"),
        (np.zeros((0, 3)), ValueError, "heights has shape (0, 3)"),
    ],
)
def test_rule_refuses_bad_heights(h, exc, text):
    with pytest.raises(exc) as info:
        sea_memberships(h)
    assert text in str(info.value)


def test_the_sea_rule_on_the_salish_sea_by_numpy_alone():
    # the chapter's headline shares recomputed from the raw file with plain numpy (no nblib rule)
    with np.load(_sample_file()) as raw:
        h = raw["topo"].astype(np.float64)
    m = sea_memberships(load_topobathy().height)
    assert int((h == -1).sum()) == 1897 and m.flagged.sum() == 1897
    # T >= 0.8 needs e (1 - I) >= 0.8: away from the flags and the coast that is depth >= 16 m
    n_r, n_c = h.shape
    t_min = np.full(h.shape, np.inf)
    for j in range(n_r):
        for i in range(n_c):
            for dj, di in ((0, 1), (0, -1), (1, 0), (-1, 0)):
                jj, ii = j + dj, i + di
                if 0 <= jj < n_r and 0 <= ii < n_c and h[j, i] * h[jj, ii] < 0:
                    t_min[j, i] = min(
                        t_min[j, i], abs(h[j, i]) / (abs(h[j, i]) + abs(h[jj, ii]))
                    )
    c = np.maximum(0, 1 - 2 * t_min)
    c[h == 0] = 1
    ind = np.where(h == -1, 1 - (1 - c) / 2, c)
    e = np.where(h == -1, 1.0, np.minimum(1, np.abs(h) / 20))
    truth = np.where(h < 0, e * (1 - ind), 0.0)
    np.testing.assert_allclose(m.truth, truth, atol=1e-12)
    np.testing.assert_allclose(m.indeterminacy, ind, atol=1e-12)


# --------------------------------------------------------------------------- grids
def test_elevation_grid_coordinates_and_samples():
    g = elevation_grid(
        [10.0, 10.5, 11.0], [0.0, 0.5], [[1.0, -2.0, 3.0], [0.0, 5.0, -1.0]]
    )
    dx = R * math.radians(0.5) * math.cos(math.radians(0.25))
    np.testing.assert_allclose(g.x, [0.0, dx, 2 * dx], rtol=1e-14)
    np.testing.assert_allclose(g.y, [0.0, R * math.radians(0.5)], rtol=1e-14)
    x, y, v = g.samples()
    # sample k is height[j, i] at (x[i], y[j]), rows (latitude) outer
    assert v.tolist() == [1.0, -2.0, 3.0, 0.0, 5.0, -1.0]
    np.testing.assert_allclose(x, [0, dx, 2 * dx] * 2, rtol=1e-14)
    assert y[:3].tolist() == [0.0, 0.0, 0.0] and y[3] == pytest.approx(
        R * math.radians(0.5)
    )
    assert g.samples(step=2)[2].tolist() == [1.0, 3.0]


@pytest.mark.parametrize(
    "lon, lat, h, text",
    [
        (
            [0.0, 0.0],
            [0.0, 1.0],
            [[1, 2], [3, 4]],
            "lon must increase, but lon[1] = 0.0 <= lon[0] = 0.0",
        ),
        ([0.0, 1.0], [0.0, 95.0], [[1, 2], [3, 4]], "lat[1] = 95.0 is not a latitude"),
        ([0.0], [0.0, 1.0], [[1], [2]], "lon has 1 value(s); expected at least 2"),
        ([0.0, 1.0], [0.0, 1.0], [[1, 2]], "height has shape (1, 2), expected (2, 2)"),
    ],
)
def test_elevation_grid_refuses_bad_input(lon, lat, h, text):
    with pytest.raises(ValueError) as info:
        elevation_grid(lon, lat, h)
    assert text in str(info.value)


def test_the_sample_grid_is_read_as_stored():
    with np.load(_sample_file()) as raw:
        topo, lon, lat = raw["topo"], raw["longitude"], raw["latitude"]
    g = load_topobathy()
    assert g.shape == topo.shape == (91, 120)
    np.testing.assert_array_equal(g.height, topo.astype(np.float64))
    assert (g.height.min(), g.height.max()) == (
        -1437.0,
        2205.0,
    )  # the range stated in issue 14
    assert 234.0 < lon[0] < lon[-1] < 238.0 and 48.0 < lat[0] < lat[-1] < 50.0
    # one grid step east on the true-scale parallel 49 N is the great-circle distance of the step
    step = float(lon[-1]) - float(lon[-2])
    assert g.x[-1] - g.x[-2] == pytest.approx(
        haversine_km(236.0, 49.0, 236.0 + step, 49.0), rel=1e-6
    )
    assert g.y[-1] == pytest.approx(
        haversine_km(235.0, 48.0, 235.0, float(lat[-1])), rel=1e-12
    )
