"""nblib.plot.fit: sections, membership and residual maps, the GCV curve (notebooks 11 and 12).

Each helper takes ``ax=None`` or an axes it draws on and returns; it draws
what it says in the colours, line styles and markers of :mod:`nblib.style`;
bad input is one ``ValueError``/``TypeError`` naming the argument.  Expected
drawn values come from mathematics: a constant net gives a constant section
(partition of unity); a bilinear net on a unit grid reproduces x and y.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from conftest import refused
from matplotlib.colors import to_rgb, to_rgba_array

from nblib import ControlNet, NBSplineSurface, paper_example, style
from nblib.fit import GCVResult
from nblib.plot import fit as P

MEMBERSHIPS = ("truth", "indeterminacy", "falsity")


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _same_colour(rgba, colour):
    return np.allclose(to_rgba_array(rgba)[:, :3], to_rgb(colour))


def _constant_surface(value=0.3):
    xs, ys = np.meshgrid([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0], indexing="ij")
    t = np.full((4, 3), value)
    return NBSplineSurface(ControlNet(xs, ys, t, t / 2, 1 - t), 3, 2)


@pytest.fixture(scope="module")
def surface():
    return NBSplineSurface(paper_example(), 4, 3)


# -- unit_band ------------------------------------------------------------------------------
def test_unit_band_shades_zero_to_one_and_returns_the_axes():
    _, ax = plt.subplots()
    assert P.unit_band(ax) is ax
    (band,) = ax.patches
    y = band.get_path().vertices[:, 1]
    assert (y.min(), y.max()) == (0.0, 1.0)
    assert sorted(line.get_ydata()[0] for line in ax.lines) == [0.0, 1.0]


# -- plot_section ---------------------------------------------------------------------------
@pytest.mark.parametrize("field", MEMBERSHIPS)
def test_a_section_of_a_constant_surface_is_that_constant_in_the_fields_style(field):
    s = _constant_surface(0.3)
    expected = {"truth": 0.3, "indeterminacy": 0.15, "falsity": 0.7}[field]
    ax = P.plot_section(s, field, w=0.5, n=7)
    curve, control = ax.lines
    np.testing.assert_allclose(curve.get_xdata(), np.linspace(0, 1, 7))
    np.testing.assert_allclose(curve.get_ydata(), expected, atol=1e-15)
    assert _same_colour(curve.get_color(), style.COLORS[field])
    assert curve.get_linestyle() == style.LINESTYLES[field]
    assert curve.get_label() == f"{field} at w = 0.5"
    # the control values of the column nearest w = 0.5 (Greville 0.5, column 1), grey polygon
    np.testing.assert_allclose(control.get_ydata(), expected)
    assert _same_colour(control.get_color(), style.NET_COLOR)
    assert control.get_marker() == style.MARKERS[field]
    assert control.get_label() == "control values and polygon (column 1)"
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("u", field)


def test_plot_section_on_the_given_axes_with_data_and_the_callers_options(surface):
    _, ax = plt.subplots()
    out = P.plot_section(
        surface,
        "falsity",
        ax=ax,
        n=5,
        control=False,
        data=([0.5], [0.2]),
        label="mine",
        color="k",
    )
    assert out is ax and len(ax.lines) == 2  # the curve and the data
    assert _same_colour(ax.lines[0].get_color(), "k")
    assert ax.lines[0].get_label() == "mine" and ax.lines[1].get_label() == "data"
    w0 = surface.range_w[0]
    assert P.plot_section(surface, n=3).lines[0].get_label() == f"truth at w = {w0:.3g}"


def test_plot_section_refuses_a_w_outside_the_range(surface):
    refused(
        lambda: P.plot_section(surface, "truth", w=5.0),
        ValueError,
        "5.0 is outside the parameter range",
    )


def test_plot_section_refuses_a_field_it_does_not_have(surface):
    refused(lambda: P.plot_section(surface, "colour"), ValueError, "field = 'colour'")


# -- plot_membership_map --------------------------------------------------------------------
def test_the_membership_map_of_a_bilinear_position_covers_the_net_with_a_colorbar():
    s = _constant_surface(0.3)
    ax = P.plot_membership_map(s, "truth", n=5, units="m")
    (mesh,) = ax.collections
    assert mesh.get_clim() == (0.0, 1.0)
    np.testing.assert_allclose(np.asarray(mesh.get_array()).ravel(), 0.3, atol=1e-15)
    # x = u * 3 and y = w * 2 (linear precision): the mesh spans the net's box
    x0, y0, x1, y1 = mesh.get_datalim(ax.transData).extents
    np.testing.assert_allclose([x0, y0, x1, y1], [0, 0, 3, 2], atol=1e-12)
    assert len(ax.figure.axes) == 2  # the map and its colorbar
    assert (ax.get_title(), ax.get_xlabel(), ax.get_ylabel()) == (
        "truth",
        "x (m)",
        "y (m)",
    )
    assert mesh.get_cmap().name == P.CMAPS["truth"]


def test_the_membership_map_on_the_given_axes_without_a_colorbar(surface):
    _, ax = plt.subplots()
    out = P.plot_membership_map(
        surface, "falsity", ax=ax, n=4, colorbar=False, cmap="gray"
    )
    assert out is ax and len(ax.figure.axes) == 1
    assert ax.collections[0].get_cmap().name == "gray" and ax.get_xlabel() == "x"


def test_the_membership_map_refuses_a_field_it_does_not_have(surface):
    refused(
        lambda: P.plot_membership_map(surface, "colour"), ValueError, "field = 'colour'"
    )


# -- plot_residual_map ----------------------------------------------------------------------
def test_the_residual_map_is_centred_on_zero_with_the_largest_residual_as_limit():
    ax = P.plot_residual_map([0.0, 1.0, 2.0], [0.0, 1.0, 0.0], [-0.1, 0.05, 0.3])
    (points,) = ax.collections
    assert points.get_clim() == (-0.3, 0.3)
    assert len(points.get_offsets()) == 3 and len(ax.figure.axes) == 2
    assert ax.get_title() == "residual (data - fit)"
    _, given = plt.subplots()
    out = P.plot_residual_map(
        [0.0], [0.0], [0.0], ax=given, colorbar=False, limit=2, title="r", units="km"
    )
    assert out is given and given.collections[0].get_clim() == (-2.0, 2.0)
    assert (given.get_title(), given.get_xlabel()) == ("r", "x (km)")
    # all residuals zero: a unit scale, not an empty one
    assert P.plot_residual_map([0.0], [0.0], [0.0]).collections[0].get_clim() == (
        -1.0,
        1.0,
    )


def test_the_residual_map_refuses_residuals_that_do_not_match_the_points():
    refused(
        lambda: P.plot_residual_map([0.0, 1.0], [0.0, 1.0], [0.1]),
        ValueError,
        "residual",
    )


# -- plot_gcv -------------------------------------------------------------------------------
def test_plot_gcv_draws_the_scores_log_log_and_marks_the_minimum():
    r = GCVResult(
        np.array([0.0, 1e-6, 1e-4, 1e-2]),
        np.array([4.0, 3.0, 1.0, np.inf]),
        np.array([12.0, 9.0, 5.0, 3.0]),
        1e-4,
    )
    ax = P.plot_gcv(r)
    curve, best = ax.lines
    # smoothing 0 cannot sit on a log axis and an infinite score cannot be drawn: left out
    assert curve.get_xdata().tolist() == [
        1e-6,
        1e-4,
    ] and curve.get_ydata().tolist() == [3.0, 1.0]
    assert (best.get_xdata().tolist(), best.get_ydata().tolist()) == ([1e-4], [1.0])
    assert best.get_label() == "GCV minimum, smoothing = 0.0001"
    assert (ax.get_xscale(), ax.get_yscale()) == ("log", "log")
    _, given = plt.subplots()
    assert P.plot_gcv(r, ax=given, color="r") is given
    assert _same_colour(given.lines[0].get_color(), "r")
