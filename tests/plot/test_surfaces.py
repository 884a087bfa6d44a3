"""nblib.plot.surfaces: nets, basis functions, membership surfaces, the paper's figures, static pictures.

Each public helper takes ``ax=None`` (a new figure) or an axes it draws on and
returns; it draws what it says (counted artists, faces and segments), in the
colours, markers and labels of :mod:`nblib.style`; bad input is one
``ValueError``/``TypeError`` naming the argument.  Expected drawn values come
from mathematics: a constant net gives a flat surface (partition of unity),
the NURBS Book's basis values at u = 5/2 are 1/8, 6/8, 1/8, the linear
B-splines on [0, 1] are 1 - u and u.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from conftest import refused
from matplotlib.colors import to_rgb, to_rgba_array

from nblib import ControlNet, NBSplineSurface, paper_example, style
from nblib.curve import ControlPolygon
from nblib.explore import curve_state, explorer_state
from nblib.plot import surfaces as S
from nblib.triples import triple_report

MEMBERSHIPS = ("truth", "indeterminacy", "falsity")


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def surface():
    return NBSplineSurface(paper_example(), 4, 3)


def _flat(value=0.3, n_u=4, n_w=3):
    xs, ys = np.meshgrid(
        np.arange(n_u, dtype=float), np.arange(n_w, dtype=float), indexing="ij"
    )
    t = np.full((n_u, n_w), value)
    return ControlNet(xs, ys, t, t / 2, 1 - t)


def _kinds(ax):
    return [type(c).__name__ for c in ax.collections]


def _drawn(ax):
    ax.figure.canvas.draw()  # 3-D artists project their segments when drawn
    return ax


def _same_colour(rgba, colour):
    return np.allclose(to_rgba_array(rgba)[:, :3], to_rgb(colour))


# -- axes3d --------------------------------------------------------------------------------
def test_axes3d_makes_a_3d_axes_or_returns_the_one_given():
    ax = S.axes3d()
    assert ax.name == "3d"
    assert S.axes3d(ax) is ax


# -- plot_net ------------------------------------------------------------------------------
@pytest.mark.parametrize("field", MEMBERSHIPS)
def test_plot_net_draws_every_point_in_the_membership_style_and_a_grey_polygon(field):
    net = _flat(n_u=4, n_w=3)
    ax = _drawn(S.plot_net(net, field))
    assert ax.name == "3d" and _kinds(ax) == ["Line3DCollection", "Path3DCollection"]
    polygon, points = ax.collections
    assert len(polygon.get_segments()) == 4 + 3  # one line per row, one per column
    assert _same_colour(polygon.get_color(), style.NET_COLOR)
    assert len(points.get_offsets()) == 4 * 3
    assert _same_colour(points.get_facecolor(), style.COLORS[field])
    assert ax.get_zlabel() == style.LABELS[field]


def test_plot_net_draws_on_the_given_axes_and_lets_the_caller_choose():
    ax = S.axes3d()
    assert S.plot_net(paper_example(), "truth", ax=ax, color="k") is ax
    assert _same_colour(
        ax.collections[-1].get_facecolor(), "k"
    )  # the caller's colour wins
    ax = S.plot_net(paper_example(), "truth", points=False)
    assert _kinds(ax) == ["Line3DCollection"]
    ax = S.plot_net(paper_example(), "truth", polygon=False)
    assert _kinds(ax) == ["Path3DCollection"]


def test_plot_net_refuses_a_field_it_does_not_have():
    refused(
        lambda: S.plot_net(paper_example(), "colour"), ValueError, "field = 'colour'"
    )


def test_plot_net_refuses_what_is_not_a_net():
    refused(lambda: S.plot_net("net"), TypeError, "net")


# -- plot_surface / plot_memberships -----------------------------------------------------------
@pytest.mark.parametrize("field", MEMBERSHIPS)
def test_plot_surface_draws_one_surface_of_n_minus_one_squared_faces(surface, field):
    ax = S.plot_surface(surface, field, n=6)
    assert _kinds(ax) == ["Poly3DCollection", "Line3DCollection", "Path3DCollection"]
    faces = ax.collections[0]
    assert len(faces.get_facecolor()) == 5 * 5
    assert _same_colour(faces.get_edgecolor()[0], style.COLORS[field])
    assert ax.get_zlabel() == style.LABELS[field]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("x", "y")
    assert ax.get_legend() is None


def test_plot_surface_of_a_constant_net_is_flat_at_that_constant():
    # the basis is a partition of unity: every point of the surface is 0.3
    ax = S.plot_surface(NBSplineSurface(_flat(0.3), 3, 2), "truth", n=5, show_net=False)
    assert _kinds(ax) == ["Poly3DCollection"]
    lo, hi = ax.get_zlim()
    assert lo <= 0.3 <= hi and hi - lo < 0.1  # matplotlib pads a flat surface's range


def test_plot_surface_options_legend_and_given_axes(surface):
    ax = S.axes3d()
    out = S.plot_surface(surface, "truth", ax=ax, n=4, color="k", legend=True)
    assert out is ax
    assert _same_colour(
        ax.collections[0].get_facecolor(), "k"
    )  # the caller's colour wins
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "truth T",
        "control points",
        "control net",
    ]
    ax = S.plot_surface(surface, "truth", n=4, show_net=False, legend=True)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["truth T"]


def test_plot_surface_draws_a_given_grid(surface):
    grid = surface.evaluate(*surface.params(3))
    ax = S.plot_surface(surface, "falsity", grid=grid, show_net=False)
    assert len(ax.collections[0].get_facecolor()) == 2 * 2


def test_plot_surface_refuses_a_field_it_does_not_have(surface):
    refused(lambda: S.plot_surface(surface, "colour"), ValueError, "field = 'colour'")


def test_plot_surface_refuses_a_grid_size_that_is_not_an_integer(surface):
    refused(lambda: S.plot_surface(surface, n=1.5), TypeError, "1.5", "not an integer")


def test_plot_memberships_draws_the_three_surfaces_in_their_colours(surface):
    ax = S.plot_memberships(surface, n=4)
    faces = [c for c in ax.collections if type(c).__name__ == "Poly3DCollection"]
    assert len(faces) == 3
    for c, field in zip(faces, MEMBERSHIPS):
        assert _same_colour(c.get_edgecolor()[0], style.COLORS[field])
    assert ax.get_zlabel() == "membership degree"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "truth T",
        "indeterminacy I",
        "falsity F",
        "control points",
        "control net",
    ]
    ax = S.plot_memberships(
        surface, ax=S.axes3d(), fields=("falsity",), n=4, show_net=False, legend=False
    )
    assert _kinds(ax) == ["Poly3DCollection"] and ax.get_legend() is None


def test_plot_memberships_refuses_a_field_it_does_not_have(surface):
    refused(
        lambda: S.plot_memberships(surface, fields=("truth", "colour")),
        ValueError,
        "colour",
    )


# -- plot_basis -------------------------------------------------------------------------------
def test_plot_basis_draws_one_curve_per_function_with_the_nurbs_book_values():
    knots = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]  # order 3, eight functions
    ax = S.plot_basis(knots, 3, n=11)  # u = 0, 0.5, ..., 5: u = 5/2 is sample 5
    curves, marks = ax.lines[:8], ax.lines[8]
    assert len(ax.lines) == 8 + 1  # and the knot marks
    at = [float(line.get_ydata()[5]) for line in curves]
    np.testing.assert_allclose(at, [0, 0, 1 / 8, 6 / 8, 1 / 8, 0, 0, 0], atol=1e-15)
    for i, line in enumerate(curves):
        colour, dash = style.SERIES[i % len(style.SERIES)]
        assert _same_colour(line.get_color(), colour)
        assert line.get_label() == f"$N_{{{i},3}}(u)$"
    assert sorted(marks.get_xdata()) == [0, 1, 2, 3, 4, 5]
    assert ax.get_xlim() == (0.0, 5.0) and ax.get_xlabel() == "u"


def test_plot_basis_derivative_of_the_linear_functions_on_the_given_axes():
    _, ax = plt.subplots()
    assert S.plot_basis([0, 0, 1, 1], 2, ax=ax, n=5) is ax
    t = np.linspace(0, 1, 5)
    np.testing.assert_allclose(ax.lines[0].get_ydata(), 1 - t, atol=1e-15)
    np.testing.assert_allclose(ax.lines[1].get_ydata(), t, atol=1e-15)
    ax = S.plot_basis([0, 0, 1, 1], 2, n=5, derivative=1, name="M", param="w")
    np.testing.assert_allclose(ax.lines[0].get_ydata(), -1.0)
    np.testing.assert_allclose(ax.lines[1].get_ydata(), 1.0)
    assert ax.lines[1].get_label() == "$M_{1,2}'(w)$" and ax.get_xlabel() == "w"


def test_plot_basis_refuses_an_order_its_knots_cannot_carry():
    refused(lambda: S.plot_basis([0, 0, 1, 1], 5), ValueError, "order 5")


# -- paper_figure ----------------------------------------------------------------------------
@pytest.mark.parametrize(
    "number, fields",
    [(1, ["truth"]), (2, ["falsity"]), (3, ["indeterminacy"]), (4, list(MEMBERSHIPS))],
)
def test_paper_figure_draws_the_figures_memberships(surface, number, fields):
    ax = S.paper_figure(number, surface, n=4)
    faces = [c for c in ax.collections if type(c).__name__ == "Poly3DCollection"]
    assert len(faces) == len(fields)
    for c, field in zip(faces, fields):
        assert _same_colour(c.get_edgecolor()[0], style.COLORS[field])
    assert ax.get_title().startswith(f"Figure {number}: NB-sSA")
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == [style.LABELS[f] for f in fields] + [
        "control points",
        "control net",
    ]


def test_paper_figure_refuses_a_figure_the_paper_does_not_have(surface):
    refused(
        lambda: S.paper_figure(5, surface),
        ValueError,
        "number = 5",
        "expected one of (1, 2, 3, 4)",
    )


def test_paper_figure_refuses_a_bool(surface):
    refused(lambda: S.paper_figure(True, surface), TypeError, "number = True")


# -- plot_layers ----------------------------------------------------------------------------
def test_plot_layers_draws_each_layer_kind():
    from nblib.widgets.views import Layer

    g = np.linspace(0, 1, 3)
    X, Y = np.meshgrid(g, g, indexing="ij")
    layers = [
        Layer(
            "surface",
            "truth",
            "truth T",
            style.COLORS["truth"],
            legend=True,
            x=X,
            y=Y,
            z=X * Y,
        ),
        Layer(
            "points",
            "truth",
            "points",
            style.COLORS["truth"],
            net=True,
            legend=True,
            x=g,
            y=g,
            z=g,
        ),
        Layer(
            "lines",
            "truth",
            "net",
            net=True,
            x=[0, 1, np.nan, 0, 1],
            y=[0, 0, np.nan, 1, 1],
            z=[0, 0, np.nan, 1, 1],
        ),
        Layer("surface", "falsity", "empty"),  # nothing to draw: skipped
    ]
    ax = _drawn(S.plot_layers(layers, title="three layers", zrange=(0.0, 2.0)))
    assert _kinds(ax) == ["Poly3DCollection", "Path3DCollection", "Line3DCollection"]
    assert len(ax.collections[0].get_facecolor()) == 2 * 2
    assert len(ax.collections[1].get_offsets()) == 3
    assert len(ax.collections[2].get_segments()) == 2  # NaN breaks the line in two
    assert _same_colour(ax.collections[2].get_color(), style.NET_COLOR)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "truth T",
        "points",
        "control net",
    ]
    assert ax.get_title() == "three layers" and ax.get_zlim() == (0.0, 2.0)
    given = S.axes3d()
    assert S.plot_layers([], ax=given) is given and given.get_legend() is None


# -- plot_triple_cube -----------------------------------------------------------------------
def test_plot_triple_cube_draws_the_cube_the_regions_and_the_triple():
    ax = S.plot_triple_cube(triple_report(0.5, 0.3, 0.2))
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()) == (
        "truth T",
        "indeterminacy I",
        "falsity F",
    )
    edges = [line for line in ax.lines if line.get_label().startswith("_")]
    assert len(edges) >= 12  # the cube's twelve edges (and the triple's drop line)
    assert len(ax.get_legend().get_texts()) == 3
    assert ax.get_title().startswith("(0.5, 0.3, 0.2): ")
    given = S.axes3d()
    assert S.plot_triple_cube(ax=given, regions=False) is given
    assert given.get_legend() is None and given.get_title() == ""


# -- plot_explorer / plot_curve_state ----------------------------------------------------------
def test_plot_explorer_draws_each_membership_and_the_influenced_patch():
    ax = S.plot_explorer(explorer_state(membership="all"), n=9)
    faces = [c for c in ax.collections if type(c).__name__ == "Poly3DCollection"]
    assert len(faces) == 3 and len(faces[0].get_facecolor()) == 8 * 8
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == [style.LABELS[f] for f in MEMBERSHIPS] + ["influenced by P[1, 3]"]
    one = S.plot_explorer(
        explorer_state(membership="falsity"), ax=S.axes3d(), n=9, highlight=False
    )
    assert one.get_zlabel() == style.LABELS["falsity"] and one.get_legend() is None


def test_plot_curve_state_draws_the_plane_the_memberships_and_the_basis():
    poly = ControlPolygon(
        [0, 1, 3, 4], [0, 2, 0, 1], [0.2, 0.8, 0.4, 0.6], [0.1] * 4, [0.5] * 4
    )
    plane, mem, bas = S.plot_curve_state(curve_state(poly, 3), selected=1)
    assert [a.get_title() for a in (plane, mem, bas)] == [
        "the plane",
        "memberships along the curve",
        "basis functions",
    ]
    assert len(bas.lines) == 4  # one per control point
    assert [line.get_linewidth() for line in bas.lines] == [
        1,
        2.5,
        1,
        1,
    ]  # the selected one thick
    assert [t.get_text() for t in mem.get_legend().get_texts()] == [
        style.LABELS[f] for f in MEMBERSHIPS
    ]
    fig = plt.figure()
    assert (
        S.plot_curve_state(curve_state(poly, 3), fig=fig, memberships=False)[0].figure
        is fig
    )
