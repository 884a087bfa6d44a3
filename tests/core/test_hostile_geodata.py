"""nblib.geodata against hostile input: one clear error naming the argument and value, nothing changed.

Categories (issue 22): silent wrong results, NaN/inf from finite input, immutability that holds,
messages that name the caller's argument, bools and non-numbers, nothing changed on refusal, memory
that stays a few grid-sized arrays.  Expected values come from hand derivations written beside them.
"""

from __future__ import annotations

import copy
import math
import pickle
import tracemalloc

import numpy as np
import pytest
from conftest import refused

from nblib import geodata
from nblib.geodata import (
    elevation_grid,
    level_memberships,
    load_topobathy,
    project_lonlat,
    sea_memberships,
    unproject_xy,
)

ORIGIN = (235.0, 48.0)
KM_PER_DEG = (
    geodata.EARTH_RADIUS_KM * math.pi / 180
)  # 111.195 km per degree of latitude


def small_grid():
    return elevation_grid(
        [0.0, 0.1, 0.2], [0.0, 0.1], [[-300.0, -1.0, 80.0], [-500.0, 20.0, 400.0]]
    )


# --------------------------------------------------------------------------- silent wrong results
@pytest.mark.parametrize(
    "lon, lat, texts",
    [
        (
            0.0,
            1000.0,
            ["lat = 1000.0 is not a latitude", "-90 <= lat <= 90"],
        ),  # a scalar (0-d) latitude
        (np.float64(0.0), np.float32(-90.5), ["lat = -90.5"]),
        ([0.0, 1.0], [0.0, 91.0], ["lat[1] = 91.0"]),
        ([[0.0], [1.0]], [[10.0], [-95.0]], ["lat[1, 0] = -95.0"]),
        (1000.0, 0.0, ["lon = 1000.0 is not a longitude", "-360 <= lon <= 360"]),
        ([10.0, -361.0], 0.0, ["lon[1] = -361.0"]),
    ],
)
def test_project_refuses_degrees_that_are_not_coordinates(lon, lat, texts):
    refused(
        lambda: project_lonlat(lon, lat, origin=(0.0, 0.0), true_scale_lat=0.0),
        ValueError,
        *texts,
    )


@pytest.mark.parametrize(
    "origin, texts",
    [
        ((1e308, 48.0), ["origin[0] (lon0) = 1e+308", "<= 360"]),
        ((235.0, 100.0), ["origin[1] (lat0) = 100.0"]),
        ((235.0, math.nan), ["origin[1] (lat0) = nan is not finite"]),
    ],
)
def test_origins_outside_the_globe_are_refused(origin, texts):
    refused(
        lambda: project_lonlat(0.0, 0.0, origin=origin, true_scale_lat=49.0),
        ValueError,
        *texts,
    )
    refused(
        lambda: unproject_xy(0.0, 0.0, origin=origin, true_scale_lat=49.0),
        ValueError,
        *texts,
    )


@pytest.mark.parametrize(
    "x, y, texts",
    [
        (
            0.0,
            1e6,
            ["y = 1000000.0 km is latitude 9041.2;", "expected -90 <= latitude <= 90"],
        ),
        (0.0, [0.0, -20000.0], ["y[1] = -20000.0 km"]),
        (
            1e7,
            0.0,
            [
                "x = 10000000.0 km is",
                "degrees of longitude from the origin; expected at most 180",
            ],
        ),
        ([0.0, 0.0, -1e300], 0.0, ["x[2] = -1e+300 km"]),
    ],
)
def test_unproject_refuses_points_no_coordinates_project_to(x, y, texts):
    refused(
        lambda: unproject_xy(x, y, origin=ORIGIN, true_scale_lat=49.0),
        ValueError,
        *texts,
    )


def test_unproject_accepts_the_poles_and_half_a_turn_exactly():
    # y of the north pole: (90 - 48) degrees of latitude; x of 180 degrees east at cos 49 deg
    lon, lat = unproject_xy(
        [180 * KM_PER_DEG * math.cos(math.radians(49))],
        [42 * KM_PER_DEG],
        origin=ORIGIN,
        true_scale_lat=49.0,
    )
    assert lat[0] == pytest.approx(90.0, abs=1e-9) and lon[0] == pytest.approx(
        235.0 + 180.0, abs=1e-9
    )


# --------------------------------------------------------------------------- NaN or inf from finite input
@pytest.mark.parametrize(
    "radius, texts",
    [
        (1e308, ["radius_km = 1e+308 is outside the range a float can project with"]),
        (5e-324, ["radius_km = 5e-324"]),
        (1e-310, ["radius_km = 1e-310"]),
        (math.inf, ["radius_km = inf is not finite"]),
        (0.0, ["radius_km = 0.0; expected a finite number > 0"]),
    ],
)
def test_radii_a_float_cannot_project_with_are_refused(radius, texts):
    refused(
        lambda: project_lonlat(
            [1.0], [1.0], origin=(0.0, 0.0), true_scale_lat=0.0, radius_km=radius
        ),
        ValueError,
        *texts,
    )
    refused(
        lambda: unproject_xy(
            [1.0], [1.0], origin=(0.0, 0.0), true_scale_lat=0.0, radius_km=radius
        ),
        ValueError,
        *texts,
    )


@pytest.mark.parametrize("radius", [1e-300, 1e-3, 1e300, 2e305])
def test_extreme_but_valid_radii_give_finite_exact_results(radius):
    # half a turn east and the north pole from (0, 0): x = pi R, y = pi R / 2 (true scale on the equator)
    x, y = project_lonlat(
        [179.0, 0.0],
        [0.0, 90.0],
        origin=(0.0, 0.0),
        true_scale_lat=0.0,
        radius_km=radius,
    )
    assert np.all(np.isfinite(x)) and np.all(np.isfinite(y))
    assert x[0] == pytest.approx(radius * math.radians(179.0), rel=1e-12)
    assert y[1] == pytest.approx(radius * math.pi / 2, rel=1e-12)
    lon, lat = unproject_xy(
        x, y, origin=(0.0, 0.0), true_scale_lat=0.0, radius_km=radius
    )
    np.testing.assert_allclose(lon, [179.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(lat, [0.0, 90.0], atol=1e-9)


def test_a_true_scale_latitude_next_to_the_pole_with_a_tiny_radius_is_refused():
    refused(
        lambda: unproject_xy(
            1.0,
            1.0,
            origin=(0.0, 0.0),
            true_scale_lat=89.99999999999999,
            radius_km=1e-292,
        ),
        ValueError,
        *["true_scale_lat = 89.99999999999999", "degree of longitude"],
    )


@pytest.mark.parametrize(
    "h, truth, falsity, ind",
    [
        # +-1e308: margins that overflow if subtracted naively; the coast is midway (t = 1/2): c = 0 at both
        ([[-1e308, 1e308]], [[1, 0]], [[0, 1]], [[0, 0]]),
        # 1e308 next to -1 m (a flag): t = 1 / (1 + 1e308) -> c = 1, I = 1 at the flag
        ([[-1.0, 1e308]], [[0, 0]], [[0, 1]], [[1, 0]]),
        # subnormal heights keep their sign: t = 1/2 between equal magnitudes, so c = 1 - (1/2)/0.5 = 0;
        # the evidence 5e-324 / 20 rounds to 0
        ([[-5e-324, 5e-324]], [[0, 0]], [[0, 0]], [[0, 0]]),
        # the same next to a height over 2**1022 (the margin is then taken a quarter at a time, and
        # 5e-324 / 4 is 0): t = 0 / (0 + 0) is read as the level through both points, c = 1
        ([[-5e-324, 5e-324, 1e308]], [[0, 0, 0]], [[0, 0, 1]], [[1, 1, 0]]),
        ([[-1e-300, 1e-300]], [[1e-301 / 2, 0]], [[0, 1e-301 / 2]], [[0, 0]]),
    ],
)
def test_extreme_heights_give_finite_memberships(h, truth, falsity, ind):
    m = sea_memberships(h)
    for name, expected in (
        ("truth", truth),
        ("falsity", falsity),
        ("indeterminacy", ind),
    ):
        v = m[name]
        assert np.all(np.isfinite(v)) and np.all((v >= 0) & (v <= 1)), name
        np.testing.assert_allclose(v, expected, rtol=1e-9, atol=1e-320, err_msg=name)


def test_a_subnormal_height_is_land_not_the_coast():
    # 5e-324 m is above sea level: land beside land, no crossing (I = 0), evidence 5e-324 / 20 = 0
    # (a margin taken a quarter at a time made it 0, "on the level", with I = 1: hypothesis found it)
    m = sea_memberships([[5e-324, 100.0]])
    assert m.indeterminacy[0, 0] == 0.0 and m.truth[0, 0] == 0.0
    assert m.falsity[0, 0] == 0.0 and m.falsity[0, 1] == 1.0
    m = level_memberships([[5e-324]], side="below", reach=1.0, flag_indeterminacy=0.0)
    assert (m.truth[0, 0], m.indeterminacy[0, 0], m.falsity[0, 0]) == (0.0, 0.0, 0.0)


@pytest.mark.parametrize(
    "kwargs",
    [
        {
            "depth_scale": 5e-324,
            "height_scale": 5e-324,
        },  # |h| / scale overflows to inf -> evidence 1
        {
            "depth_scale": 1e308,
            "height_scale": 1e308,
        },  # evidence underflows towards 0, never NaN
        {"reach": 5e-324},  # t / reach overflows -> c = 0 unless t = 0
        {"sea_level": 1e308},
        {"sea_level": -1e308},
    ],
)
def test_extreme_parameters_give_finite_memberships(kwargs):
    h = np.array([[-1e308, -30.0, 0.0], [-1.0, 12.0, 1e308]])
    m = sea_memberships(h, **kwargs)
    for name in ("truth", "indeterminacy", "falsity", "evidence", "crossing"):
        v = getattr(m, name)
        assert np.all(np.isfinite(v)) and np.all((v >= 0) & (v <= 1)), (name, v)
    np.testing.assert_allclose(
        m.truth + m.indeterminacy + m.falsity,
        1 - (1 - m.evidence) * (1 - m.indeterminacy),
        atol=1e-12,
    )


def test_tiny_scales_make_every_nonzero_margin_decisive():
    m = sea_memberships([[-30.0, -40.0], [-50.0, -60.0]], depth_scale=5e-324)
    assert m.evidence.tolist() == [[1.0, 1.0], [1.0, 1.0]] and m.truth.tolist() == [
        [1.0, 1.0],
        [1.0, 1.0],
    ]


# --------------------------------------------------------------------------- immutability that holds
GRID_FIELDS = ("lon", "lat", "height", "x", "y")
RULE_FIELDS = ("truth", "indeterminacy", "falsity", "evidence", "crossing", "flagged")


@pytest.mark.parametrize(
    "make, field",
    [(small_grid, f) for f in GRID_FIELDS]
    + [
        (lambda: sea_memberships([[-40.0, 10.0], [-1.0, -90.0]]), f)
        for f in RULE_FIELDS
    ],
    ids=[f"grid-{f}" for f in GRID_FIELDS] + [f"memberships-{f}" for f in RULE_FIELDS],
)
def test_geodata_arrays_cannot_be_written_or_unlocked(make, field):
    # an ElevationGrid and a GridMemberships alike: entries, the writeable flag and the attribute refused
    obj = make()
    arr = getattr(obj, field)
    before = arr.copy()
    with pytest.raises(ValueError):
        arr.flat[0] = 0
    with pytest.raises(ValueError):
        arr.flags.writeable = True
    with pytest.raises(AttributeError):
        setattr(obj, field, before)
    np.testing.assert_array_equal(getattr(obj, field), before)


def test_the_grid_keeps_its_own_copy_of_the_callers_arrays():
    lon, lat, h = (
        np.array([0.0, 0.1, 0.2]),
        np.array([0.0, 0.1]),
        np.array([[-3.0, 1.0, 2.0], [4.0, 5.0, 6.0]]),
    )
    g = elevation_grid(lon, lat, h)
    lon[0], lat[0], h[0, 0] = 9.0, 9.0, 9.0
    assert g.lon[0] == 0.0 and g.lat[0] == 0.0 and g.height[0, 0] == -3.0


@pytest.mark.parametrize(
    "kwargs", [{}, {"step": 1}, {"step": 2}, {"values": np.ones((2, 3))}]
)
def test_samples_are_new_arrays_not_views_of_the_grid(kwargs):
    g = small_grid()
    before = {f: np.array(getattr(g, f)) for f in GRID_FIELDS}
    for arr in g.samples(**kwargs):
        assert arr.flags.writeable and not np.shares_memory(arr, g.height)
        assert not np.shares_memory(arr, g.x) and not np.shares_memory(arr, g.y)
        arr[...] = -7.0
    for f in GRID_FIELDS:
        np.testing.assert_array_equal(getattr(g, f), before[f])


@pytest.mark.parametrize(
    "how", [copy.copy, copy.deepcopy, lambda o: pickle.loads(pickle.dumps(o))]
)
def test_copies_and_pickles_are_equal_checked_and_frozen(how):
    g = small_grid()
    m = sea_memberships(g.height)
    g2, m2 = how(g), how(m)
    for f in GRID_FIELDS:
        np.testing.assert_array_equal(getattr(g2, f), getattr(g, f))
        assert not getattr(g2, f).flags.writeable
    assert g2.origin == g.origin and g2.source == g.source
    for f in RULE_FIELDS:
        np.testing.assert_array_equal(getattr(m2, f), getattr(m, f))
        assert not getattr(m2, f).flags.writeable
    assert m2.rule == m.rule


@pytest.mark.parametrize(
    "change, texts",
    [
        ({"height": np.zeros((3, 3))}, ["height has shape (3, 3), expected (2, 3)"]),
        ({"x": np.zeros(2)}, ["x has shape (2,), expected (3,)"]),
        (
            {"lat": np.array([0.1, 0.0])},
            ["lat must increase, but lat[1] = 0.0 <= lat[0] = 0.1"],
        ),
        ({"lat": np.array([0.0, 95.0])}, ["lat[1] = 95.0 is not a latitude"]),
        (
            {"height": np.array([[1.0, np.nan, 2.0], [0.0, 0.0, 0.0]])},
            ["height[0, 1] = nan is not finite"],
        ),
        ({"true_scale_lat": 90.0}, ["true_scale_lat = 90.0"]),
    ],
)
def test_building_an_elevation_grid_directly_is_checked(change, texts):
    g = small_grid()
    fields = {
        f: getattr(g, f)
        for f in (
            "lon",
            "lat",
            "height",
            "x",
            "y",
            "origin",
            "true_scale_lat",
            "source",
        )
    }
    refused(lambda: geodata.ElevationGrid(**{**fields, **change}), ValueError, *texts)


# --------------------------------------------------------------------------- messages name the caller's argument
@pytest.mark.parametrize(
    "kwargs, exc, texts",
    [
        (
            {"depth_scale": 0.0},
            ValueError,
            ["depth_scale = 0.0; expected a finite number > 0"],
        ),
        ({"depth_scale": -3}, ValueError, ["depth_scale = -3.0"]),
        ({"height_scale": math.nan}, ValueError, ["height_scale = nan is not finite"]),
        (
            {"height_scale": "20"},
            TypeError,
            ["height_scale = '20' is not a real number"],
        ),
        ({"sea_level": math.inf}, ValueError, ["sea_level = inf is not finite"]),
        ({"sea_level": "0"}, TypeError, ["sea_level = '0'"]),
        ({"reach": 1.5}, ValueError, ["reach = 1.5; expected 0 < reach <= 1"]),
        ({"reach": math.nan}, ValueError, ["reach = nan is not finite"]),
        (
            {"flag_indeterminacy": -0.1},
            ValueError,
            ["flag_indeterminacy = -0.1 is outside [0, 1]"],
        ),
        ({"flag_value": math.nan}, ValueError, ["flag_value = nan is not finite"]),
        (
            {"flag_value": True},
            TypeError,
            ["flag_value = True is not a real number (bool)"],
        ),
        (
            {"border_scale": -5.0},
            ValueError,
            ["border_scale = -5.0"],
        ),  # the old keywords: checked as before
        ({"relief_scale": 0.0}, ValueError, ["relief_scale = 0.0"]),
    ],
)
def test_the_sea_rule_names_its_own_parameters(kwargs, exc, texts):
    message = refused(lambda: sea_memberships([[0.0, 1.0]], **kwargs), exc, *texts)
    assert "truth_scale" not in message and "falsity_scale" not in message
    assert not message.startswith("level")


def test_the_old_keywords_are_ignored_with_a_warning_that_says_so():
    with pytest.warns(
        FutureWarning,
        match="border_scale and relief_scale belonged to the earlier sea rule",
    ):
        m = sea_memberships([[-40.0, 10.0]], border_scale=50.0, relief_scale=1000.0)
    np.testing.assert_array_equal(m.truth, sea_memberships([[-40.0, 10.0]]).truth)


@pytest.mark.parametrize(
    "kwargs, exc, texts",
    [
        ({"truth_scale": 0.0}, ValueError, ["truth_scale = 0.0"]),
        ({"falsity_scale": -1.0}, ValueError, ["falsity_scale = -1.0"]),
        ({"level": math.nan}, ValueError, ["level = nan"]),
        ({"reach": "half"}, TypeError, ["reach = 'half' is not a real number"]),
        ({"flag_indeterminacy": True}, TypeError, ["flag_indeterminacy = True"]),
    ],
)
def test_the_level_rule_names_its_own_parameters(kwargs, exc, texts):
    message = refused(lambda: level_memberships([[0.0, 1.0]], **kwargs), exc, *texts)
    assert "depth_scale" not in message and "sea_level" not in message


@pytest.mark.parametrize(
    "fn, args, exc, texts",
    [
        (
            sea_memberships,
            ([[True, False]],),
            TypeError,
            ["heights[0, 0] = True is not a real number (bool)"],
        ),
        (sea_memberships, ([[1.0, None]],), TypeError, ["heights[0, 1] = None"]),
        (
            sea_memberships,
            ("[[1, 2]]",),
            TypeError,
            ["heights must be a 2-D array of real numbers, got a string"],
        ),
        (
            sea_memberships,
            ([[[1.0]]],),
            ValueError,
            ["heights must be two-dimensional, got shape (1, 1, 1)"],
        ),
        (
            project_lonlat,
            ([True], [0.0], (0.0, 0.0), 0.0),
            TypeError,
            ["lon[0] = True"],
        ),
        (
            project_lonlat,
            ([0.0], [0.0], "00", 0.0),
            TypeError,
            ["origin = '00'; expected a pair"],
        ),
        (
            project_lonlat,
            ([0.0], [0.0], (0.0, 0.0), True),
            TypeError,
            ["true_scale_lat = True"],
        ),
        (unproject_xy, (["1"], [0.0], (0.0, 0.0), 0.0), TypeError, ["x[0] = '1'"]),
        (
            unproject_xy,
            ([0.0], [np.inf], (0.0, 0.0), 0.0),
            ValueError,
            ["y[0] = inf is not finite"],
        ),
        (
            elevation_grid,
            ([0.0, 1.0], [0.0, 1.0], [[1.0, 2.0], [3.0, True]]),
            TypeError,
            ["height[1, 1] = True"],
        ),
        (
            elevation_grid,
            ([0.0, 400.0], [0.0, 1.0], [[1.0, 2.0], [3.0, 4.0]]),
            ValueError,
            ["lon[1] = 400.0"],
        ),
        (
            elevation_grid,
            ([0.0, 1.0], [0.0, 1.0], [[1.0, 2.0], [3.0, 4.0]], None, None, 5),
            TypeError,
            ["source = 5; expected a string"],
        ),
    ],
)
def test_bad_values_are_named_with_their_index(fn, args, exc, texts):
    refused(lambda: fn(*args), exc, *texts)


@pytest.mark.parametrize(
    "kwargs, exc, texts",
    [
        ({"step": 0}, ValueError, ["step = 0; expected step >= 1"]),
        ({"step": True}, TypeError, ["step = True is a bool"]),
        ({"step": 1.5}, TypeError, ["step = 1.5"]),
        (
            {"values": np.ones((3, 3))},
            ValueError,
            ["values has shape (3, 3), expected (2, 3)"],
        ),
        (
            {"values": [[1.0, 2.0, np.nan], [0, 0, 0]]},
            ValueError,
            ["values[0, 2] = nan is not finite"],
        ),
    ],
)
def test_samples_refuses_bad_arguments(kwargs, exc, texts):
    refused(lambda: small_grid().samples(**kwargs), exc, *texts)


# --------------------------------------------------------------------------- nothing changed
@pytest.mark.parametrize("kwargs", [{}, {"depth_scale": -1.0}, {"reach": 2.0}])
def test_the_callers_heights_are_never_changed(kwargs):
    h = np.array([[-40.0, 10.0], [-1.0, -90.0]])
    before = h.copy()
    try:
        sea_memberships(h, **kwargs)
    except ValueError:
        pass
    np.testing.assert_array_equal(h, before)
    assert h.flags.writeable


def test_coordinates_are_never_changed():
    lon, lat = np.array([235.0, 236.0]), np.array([48.0, 49.0])
    x, y = project_lonlat(lon, lat, origin=ORIGIN, true_scale_lat=49.0)
    xc, yc = x.copy(), y.copy()
    unproject_xy(x, y, origin=ORIGIN, true_scale_lat=49.0)
    with pytest.raises(ValueError):
        unproject_xy(x, y + 1e6, origin=ORIGIN, true_scale_lat=49.0)
    assert lon.tolist() == [235.0, 236.0] and lat.tolist() == [48.0, 49.0]
    np.testing.assert_array_equal(x, xc)
    np.testing.assert_array_equal(y, yc)


# --------------------------------------------------------------------------- memory: a few grid-sized arrays
def test_the_sea_rule_needs_a_few_grid_sized_arrays():
    # the result itself is five float arrays and one bool array (5.125 grids); the work adds about one
    # more (measured: peak 6.3 grids; the rule of the previous version peaked at 17)
    h = np.tile(np.array(load_topobathy().height), (2, 2))
    sea_memberships(h)
    tracemalloc.start()
    try:
        base = tracemalloc.get_traced_memory()[0]
        m = sea_memberships(h)
        peak = tracemalloc.get_traced_memory()[1] - base
    finally:
        tracemalloc.stop()
    assert m.truth.shape == h.shape
    assert peak <= 7.5 * h.nbytes, peak / h.nbytes
