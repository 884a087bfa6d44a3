"""nblib.plot.maps: the real-data chapter's maps (heights, classes, membership fields, the rule).

Every helper takes ``ax=None`` and returns the axes it drew on; colours come
from :mod:`nblib.style`; labels are in km; bad input is one clear error.
Expected counts are written out by hand from the small grids below.
"""

from __future__ import annotations

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest
from conftest import refused

from nblib import style
from nblib.geodata import elevation_grid, sea_memberships
from nblib.plot import maps


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _grid():
    return elevation_grid(
        [0.0, 0.1, 0.2], [0.0, 0.1], [[-50.0, 1.0, 90.0], [-80.0, -1.0, 40.0]]
    )


def test_maps_have_colorbars_km_labels_and_membership_colours():
    g = _grid()
    ax = maps.plot_heights(g)
    assert "km" in ax.get_xlabel() and "km" in ax.get_ylabel()
    assert len(ax.figure.axes) == 2  # the map and its colorbar
    axes = maps.plot_rule(g, sea_memberships(g.height))
    assert len(axes[0].figure.axes) == 6  # three maps, three colorbars
    for ax, name in zip(axes, ("truth", "indeterminacy", "falsity")):
        top = ax.collections[0].get_cmap()(1.0)
        assert matplotlib.colors.to_hex(top).lower() == style.COLORS[name].lower()
        assert ax.get_xlabel() == "x (km)"


def test_the_helpers_draw_on_the_axes_they_are_given():
    g = _grid()
    _, ax = plt.subplots()
    assert maps.plot_heights(g, ax=ax) is ax
    _, ax = plt.subplots()
    assert maps.plot_classes(g, ax=ax) is ax
    _, ax = plt.subplots()
    assert maps.plot_field(g.x, g.y, g.height / 100 + 0.5, ax=ax) is ax


def test_membership_cmap_runs_from_white_to_the_membership_colour():
    for name in ("truth", "indeterminacy", "falsity"):
        cmap = maps.membership_cmap(name)
        assert matplotlib.colors.to_hex(cmap(0.0)) == "#ffffff"
        assert matplotlib.colors.to_hex(cmap(1.0)).lower() == style.COLORS[name].lower()
    refused(lambda: maps.membership_cmap("colour"), ValueError, "name = 'colour'")


def test_the_class_map_counts_each_kind_of_point():
    # by hand: -50, -80 are sea below the flag; two points at -1 m; one at 0 m; one land point
    g = elevation_grid(
        [0.0, 0.1, 0.2], [0.0, 0.1], [[-50.0, -1.0, 90.0], [-80.0, -1.0, 0.0]]
    )
    ax = maps.plot_classes(g)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "sea below -1 m: 2 points",
        "exactly -1 m: 2",
        "exactly 0 m: 1",
        "land: 1",
    ]
    kinds = ax.collections[0].get_array().reshape(2, 3)
    assert kinds.tolist() == [[0, 1, 3], [0, 1, 2]]
    assert "km" in ax.get_xlabel()
    refused(lambda: maps.plot_classes(g, flag_value="x"), TypeError, "flag_value = 'x'")


def test_plot_field_names_a_field_it_does_not_know():
    refused(
        lambda: maps.plot_field([0, 1], [0, 1], np.zeros((2, 2)), field="truthy"),
        ValueError,
        "field = 'truthy'",
    )


@pytest.mark.parametrize(
    "args, exc, texts",
    [
        (
            ([0.0, 1.0, 2.0], [0.0, 1.0], np.zeros((3, 2))),
            ValueError,
            ["values has shape (3, 2), expected (2, 3)"],
        ),
        (
            ([0.0, 1.0], [0.0, 1.0], np.zeros(4)),
            ValueError,
            ["values must be two-dimensional"],
        ),
        (
            ([0.0, np.inf], [0.0, 1.0], np.zeros((2, 2))),
            ValueError,
            ["x[1] = inf is not finite"],
        ),
        (
            ([0.0, 1.0], "01", np.zeros((2, 2))),
            TypeError,
            ["y must be real numbers, got a string"],
        ),
    ],
)
def test_plot_field_refuses_arrays_that_do_not_fit(args, exc, texts):
    refused(lambda: maps.plot_field(*args), exc, *texts, unchanged=list(args))


def test_plot_field_draws_nan_as_a_blank_cell():
    ax = maps.plot_field(
        [0.0, 1.0], [0.0, 1.0], [[0.0, np.nan], [1.0, 0.5]], field="truth"
    )
    drawn = ax.collections[0].get_array()
    assert np.ma.is_masked(drawn) or np.isnan(drawn).any()
