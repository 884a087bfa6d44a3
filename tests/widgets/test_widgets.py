"""nblib.widgets without a browser: the verdicts, refusals and last-good-state rules.

Expected values are hand-derived (set membership by the stated conventions,
knot vectors written out, the example's printed degrees), never read from
the widgets' own output.
"""

from __future__ import annotations

import pytest

pytest.importorskip("ipywidgets")
import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from conftest import refused  # noqa: E402

from nblib import paper_example, widgets  # noqa: E402


# -- triple_report ------------------------------------------------------------
@pytest.mark.parametrize(
    "triple, kinds",
    [
        (
            (1.0, 0.0, 0.0),
            ("fuzzy", "intuitionistic fuzzy", "neutrosophic"),
        ),  # a full member
        ((0.25, 0.0, 0.75), ("fuzzy", "intuitionistic fuzzy", "neutrosophic")),
        ((0.2, 0.5, 0.3), ("intuitionistic fuzzy", "neutrosophic")),  # I = 1 - T - F
        ((0.2, 0.4, 0.3), ("neutrosophic",)),  # T + F <= 1, I not the hesitation
        ((0.6, 0.0, 0.6), ("neutrosophic",)),  # T + F > 1
        ((1.0, 1.0, 1.0), ("neutrosophic",)),  # the far corner, sum 3
        ((0.0, 0.0, 0.0), ("neutrosophic",)),  # sum 0, T + F = 0 != 1, I = 0 != 1
    ],
)
def test_triple_kinds(triple, kinds):
    assert widgets.triple_report(*triple).kinds == kinds


def test_slider_sums_within_tolerance():
    # 0.55 + 0.3 + 0.15 is 1.0000000000000002 in floating point: still intuitionistic
    assert widgets.triple_report(0.55, 0.3, 0.15).intuitionistic


@pytest.mark.parametrize(
    "bad, error",
    [((1.5, 0, 0), ValueError), ((0, -0.1, 0), ValueError), ((0, 0, "x"), TypeError)],
)
def test_triple_out_of_range_refused(bad, error):
    with pytest.raises(error):
        widgets.triple_report(*bad)


def test_triple_checker_follows_its_sliders():
    box = widgets.triple_checker(0.5, 0.3, 0.2)
    assert "nblib-triple" in box._dom_classes
    box.controls["falsity"].value = 0.5
    assert box.state.kinds == ("neutrosophic",) and box.message.value == ""


# -- basis explorer ------------------------------------------------------------
def test_basis_state_custom_knots_written_out():
    assert widgets.basis_state(2, 4, "custom", [0.25, 0.25]).knots == (
        0,
        0,
        0.25,
        0.25,
        1,
        1,
    )


def test_basis_state_refuses_a_triple_knot_of_order_two():
    with pytest.raises(ValueError, match="repeated 3 times"):
        widgets.basis_state(2, 5, "custom", [0.5, 0.5, 0.5])


def test_basis_explorer_refuses_and_reverts():
    box = widgets.basis_explorer(3, 5, "custom", [0.33, 0.67])
    good = box.state
    box.controls["knot_4"].value = 0.1  # below its left neighbour 0.33
    assert box.controls["knot_4"].value == 0.67 and box.state == good
    assert "smaller than its left neighbour" in box.message.value
    box.controls["order"].value = 7  # more than n_ctrl = 5
    assert box.controls["order"].value == 3 and box.state == good
    assert "order = 7 is larger than the number of control points" in box.message.value
    # accepted: three interior knots now, which the two custom ones cannot fill, so the explorer
    # starts again from its documented custom default (basis_setup.showcase_interior): of the
    # n_inner - 1 = 2 equally spaced knots 1/3, 2/3 (to the slider step: 0.33, 0.67) the middle one,
    # index (n_inner - 2) // 2 = 0, is doubled
    box.controls["n_ctrl"].value = 6
    assert box.message.value == "" and box.state.knots == (
        0,
        0,
        0,
        0.33,
        0.33,
        0.67,
        1,
        1,
        1,
    )
    assert sorted(k for k in box.controls if k.startswith("knot_")) == [
        "knot_3",
        "knot_4",
        "knot_5",
    ]


def test_basis_explorer_kind_switch_drops_the_knot_sliders():
    box = widgets.basis_explorer(3, 5, "custom")
    box.controls["kind"].value = "uniform"
    assert box.state.kind == "uniform"
    assert box.state.knots == pytest.approx(
        [-2 / 3, -1 / 3, 0, 1 / 3, 2 / 3, 1, 4 / 3, 5 / 3]
    )
    assert not [k for k in box.controls if k.startswith("knot_")]


# -- surface explorer ------------------------------------------------------------
def test_explorer_refuses_bad_degrees_and_keeps_the_net():
    box = widgets.surface_explorer(point=(1, 2))
    net = box.state.net
    for typed in ("1.5", "-0.2", "abc", "nan", ""):
        box.controls["truth"].value = typed
        assert box.state.net == net, typed
        assert (
            box.controls["truth"].value == "0.75"
        )  # reconstructed truth of P_12: (0.8 + 0.7) / 2
        assert "Refused" in box.message.value and "truth[1, 2]" in box.message.value
    box.controls["truth"].value = "1.5"
    assert "truth[1, 2] = 1.5 is outside [0, 1]" in box.message.value


def test_explorer_edit_then_reset():
    box = widgets.surface_explorer(point=(0, 0))
    box.controls["falsity"].value = "0.1"
    assert float(box.state.net.falsity[0, 0]) == 0.1 and box.message.value == ""
    box.controls["reset"].click()
    assert box.state.net == paper_example()
    assert box.controls["falsity"].value == "0.7"  # printed F of P_00


def test_explorer_selection_and_settings():
    box = widgets.surface_explorer()
    box.controls["i"].value, box.controls["j"].value = 3, 0
    assert box.controls["truth"].value == "0.7"  # printed T of P_30
    box.controls["knots"].value = "uniform"
    box.controls["order_u"].value = 2
    s = box.state
    assert (s.knot_kind, s.surface.order_u, s.point) == ("uniform", 2, (3, 0))
    # uniform knots: u -1/3, 0, 1/3, 2/3, 1, 4/3 (N_3 on [2/3, 4/3]); w -1, -1/2, 0, ... (M_0 on [-1, 1/2])
    assert s.influence[0] == pytest.approx((2 / 3, 1.0)) and s.influence[
        1
    ] == pytest.approx((0.0, 0.5))


def test_callbacks_never_raise():
    """Every explorer runs on the one controller: an unexpected error while drawing becomes the
    message, the control goes back and the state stays the last good one (nothing raises into the
    widget's callback)."""
    import ipywidgets

    from nblib.widgets._controller import _Controller

    slider = ipywidgets.IntSlider(value=4, min=1, max=9)
    message = ipywidgets.HTML()
    drawn = []

    def render(state):
        if state == 2:
            raise RuntimeError("drawing failed")
        drawn.append(state)

    ctl = _Controller({"order_u": slider}, lambda order_u: order_u, render, message)
    ctl.update(None)
    assert ctl.state == 4 and drawn == [4]
    slider.value = 2  # must not raise
    assert (
        "unexpected RuntimeError" in message.value and "drawing failed" in message.value
    )
    assert slider.value == 4 and ctl.state == 4 and drawn == [4]
    slider.value = 3  # and the next good value is drawn again
    assert message.value == "" and ctl.state == 3 and drawn == [4, 3]


def test_bad_start_raises_plain_text():
    with pytest.raises(ValueError, match=r"^order_u = 5; expected") as info:
        widgets.surface_explorer(order_u=5)
    assert "<span" not in str(info.value)  # no HTML in the error


# -- live views: in place, camera kept, hide/show, stored picture -----------------------
def _truth_surface(box):
    k = [layer.label for layer in box.view.layers].index("truth T")
    return box.view.figure.data[k]


def test_explorer_updates_the_same_view_in_place():
    box = widgets.surface_explorer(point=(0, 0))
    fig, traces = box.view.figure, len(box.view.figure.data)
    box.controls["truth"].value = "0.1"
    # a clamped surface passes through its corner control values: S(0, 0) = P_00
    assert box.view.figure is fig and len(fig.data) == traces
    assert float(_truth_surface(box).z[0][0]) == pytest.approx(0.1, abs=1e-12)
    box.controls["knots"].value = "uniform"
    assert box.view.figure is fig and len(fig.data) == traces


def test_camera_the_student_left_is_kept():
    box = widgets.surface_explorer()
    eye = {"x": 0.3, "y": -2.0, "z": 0.9}
    cam = {
        "eye": eye,
        "center": {"x": 0, "y": 0, "z": 0},
        "up": {"x": 0, "y": 0, "z": 1},
    }
    box.view.figure._js2py_relayout = {
        "relayout_data": {"scene.camera": cam},
        "source_view_id": "test",
    }  # a drag
    box.controls["order_w"].value = 2
    box.controls["membership"].value = "all"
    assert box.view.camera["eye"] == eye


def test_hide_and_show_memberships_and_net():
    box = widgets.surface_explorer(membership="all")
    assert box.view.visible_groups() == ("truth", "indeterminacy", "falsity")
    box.controls["membership"].value = "falsity"
    assert box.view.visible_groups() == ("falsity",)
    box.controls["net"].value = False
    nets = [
        t
        for layer, t in zip(box.view.layers, box.view.figure.data)
        if layer.net and layer.group != "net"
    ]
    assert nets and all(t.visible is False for t in nets)


def test_displays_carry_a_static_png():
    for box in (
        widgets.surface_explorer(),
        widgets.triple_checker(),
        widgets.basis_explorer(),
        widgets.nurbs_explorer(),
        widgets.decision_explorer(),
    ):
        bundle = box._repr_mimebundle_()
        assert {"application/vnd.jupyter.widget-view+json", "image/png"} <= set(bundle)
        import base64

        assert base64.b64decode(bundle["image/png"])[:4] == b"\x89PNG"


def test_nurbs_large_weight_pulls_the_surface_to_the_point():
    net = paper_example()
    box = widgets.nurbs_explorer(point=(1, 1), weight=1.0, weight_range=(0.05, 1e6))
    box.controls["weight"].value = 1e6
    v = box.state.values
    # with w_11 -> infinity the rational surface at the Greville point tends to P_11
    assert v["truth"] == pytest.approx(float(net.truth[1, 1]), abs=1e-3)
    assert (v["x"], v["y"]) == pytest.approx(
        (float(net.x[1, 1]), float(net.y[1, 1])), abs=1e-3
    )


def test_decision_explorer_scores_and_refusal():
    net = paper_example()
    box = widgets.decision_explorer(point=(0, 1))
    box.controls["indeterminacy"].value = 0.9
    k = [layer.label for layer in box.view.layers].index("edited point")
    t, f = float(net.truth[0, 1]), float(net.falsity[0, 1])
    assert float(box.view.figure.data[k].z[0]) == pytest.approx(
        (2 + t - 0.9 - f) / 3
    )  # the score formula
    good = box.state
    box.controls["point"].value = (3, 3)
    assert box.state.point == (3, 3) and box.controls["indeterminacy"].value == float(
        net.indeterminacy[3, 3]
    )
    assert good.point == (0, 1)


def test_fit_explorer_refits_in_the_same_view():
    rng = np.random.default_rng(1)
    px, py = rng.uniform(0, 1, 300), rng.uniform(0, 1, 300)
    box = widgets.fit_explorer(px, py, 0.5 + 0 * px, 0.2 + 0 * px, 0.3 + 0 * px, n_u=4)
    fig = box.view.figure
    box.controls["n_u"].value = 10
    assert (
        box.state.net.shape == (10, 6) and box.view.figure is fig
    )  # n_w = round(0.6 * 10)
    box.controls["zero"].value = True
    assert box.state.smoothing == 0.0 and box.message.value == ""


def test_fit_explorer_draws_every_knot_span():
    # 33 grid lines, or one more than the knot spans where a net has more than 32: a cubic net of
    # n_u = 40 has 40 - 4 + 1 = 37 spans in u (38 lines) and, n_w = round(0.6 * 40) = 24, 21 in w (33)
    rng = np.random.default_rng(2)
    px, py = rng.uniform(0, 1, 3000), rng.uniform(0, 1, 3000)
    data = (px, py, 0.5 + 0.3 * px, 0.2 + 0 * px, 0.4 - 0.2 * py)
    box = widgets.fit_explorer(*data, n_u=16, smoothing=1e-4)
    assert box.view.layer("truth surface").z.shape == (33, 33)
    box.controls["n_u"].value = 40
    assert box.message.value == "" and box.state.net.shape == (40, 24)
    assert box.view.layer("truth surface").z.shape == (38, 33)
    assert widgets.fit_explorer(*data, n_u=16, n=9).view.layer(
        "truth surface"
    ).z.shape == (9, 9)
    # None is the default; any other value is still checked before anything is built
    refused(
        lambda: widgets.fit_explorer(*data, n=1), ValueError, "n = 1; expected n >= 2"
    )
    refused(
        lambda: widgets.fit_explorer(*data, n=True), TypeError, "n = True is a bool"
    )


# -- curve editor (notebook 05) ------------------------------------------------------------
def test_curve_editor_local_control_and_end_interpolation():
    box = widgets.curve_editor(
        order=3
    )  # 5 points, clamped knots 0, 0, 0, 1/3, 2/3, 1, 1, 1
    before = box.state
    assert box.move("point", 0, x=-1.0, y=3.0)
    after = box.state
    # clamped: the curve starts at P_0; N_0 vanishes for t >= 1/3, so the curve there does not move
    assert (after.values["x"][0], after.values["y"][0]) == (-1.0, 3.0)
    far = before.t >= 1 / 3
    assert np.array_equal(after.values["y"][far], before.values["y"][far])
    assert not np.array_equal(after.values["y"][~far], before.values["y"][~far])


def test_curve_editor_refuses_a_membership_outside_the_unit_interval():
    box = widgets.curve_editor()
    good = box.state
    assert not box.move("falsity", 4, y=-0.3)
    assert (
        box.state is good and "falsity[4] = -0.3 is outside [0, 1]" in box.message.value
    )
    # the handle in the view is back at the last good value (0.8, the example's F of P_4)
    shape = box.view.figure.layout.shapes[box.view.handle_index("falsity", 4)]
    assert shape.yanchor == 0.8
    assert box.move("falsity", 4, y=0.5) and box.message.value == ""


def test_curve_editor_drag_from_the_browser():
    box = widgets.curve_editor()
    k = box.view.handle_index("point", 3)
    box.view.figure._js2py_relayout = {
        "relayout_data": {f"shapes[{k}].xanchor": 4.0, f"shapes[{k}].yanchor": -1.0},
        "source_view_id": "test",
    }  # what plotly sends after a drag
    assert float(box.state.polygon.y[3]) == -1.0 and box.message.value == ""


def test_legend_click_on_the_net_moves_the_checkbox():
    box = widgets.surface_explorer()
    k = [layer.group for layer in box.view.layers].index("net")
    box.view.figure._js2py_restyle = {
        "style_data": {"visible": ["legendonly"]},
        "style_traces": [k],
        "source_view_id": "test",
    }  # what plotly sends after the click
    assert box.controls["net"].value is False
    box.controls["order_w"].value = 2  # a later redraw keeps the net hidden
    nets = [
        t
        for layer, t in zip(box.view.layers, box.view.figure.data)
        if layer.net and layer.group != "net"
    ]
    assert all(t.visible is False for t in nets)


def test_interact_with_picture_stores_the_first_picture(capsys):
    import base64

    import ipywidgets
    import matplotlib.pyplot as plt

    def draw(t=0.5):
        plt.plot([0, 1], [0, t])
        plt.show()

    box = widgets.interact_with_picture(
        draw, t=ipywidgets.FloatSlider(value=0.5, min=0, max=1)
    )
    bundle = box._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert base64.b64decode(bundle["image/png"])[:4] == b"\x89PNG"
    assert "nblib-interact" in box._dom_classes
    plt.close("all")


def test_triple_checker_moves_the_triple_in_its_live_cube():
    box = widgets.triple_checker(0.5, 0.3, 0.2)
    box.controls[
        "truth"
    ].value = 0.7  # 0.7 + 0.2 <= 1 but I = 0.3 is not 1 - 0.7 - 0.2 = 0.1
    marker = box.view.figure.data[4]
    assert (marker.x[0], marker.y[0], marker.z[0]) == (0.7, 0.3, 0.2)
    assert marker.marker.color == box.view.KIND_COLORS["neutrosophic"]


# -- coast explorer (notebook 13), on the one controller ------------------------------------------------
def _coast_grid():
    from nblib.geodata import elevation_grid

    # (0, 0) is 300 m deep and its neighbours -1 m and -500 m are sea too: no coast in its cells, so its
    # truth is the depth evidence alone, min(1, 300 / depth_scale)
    return elevation_grid(
        [0.0, 0.1, 0.2], [0.0, 0.1], [[-300.0, -1.0, 80.0], [-500.0, 20.0, 400.0]]
    )


def test_coast_explorer_fields_follow_the_sea_rule_and_its_defaults():
    from nblib import style
    from nblib.geodata import SEA_RULE_DEFAULTS

    box = widgets.coast_explorer(_coast_grid())
    assert "nblib-coast" in box._dom_classes
    assert "nblib-message" in box.message._dom_classes and box.message.value == ""
    assert (
        "nblib-plot" in box.plot._dom_classes
        and "nblib-status" in box.status._dom_classes
    )
    assert list(box.controls) == [
        "depth_scale",
        "height_scale",
        "reach",
        "flag_indeterminacy",
    ]
    for key, w in box.controls.items():
        assert f"nblib-ctl-{key.replace('_', '-')}" in w._dom_classes
        assert w.value == SEA_RULE_DEFAULTS[key]
    assert box.state.truth[0, 0] == 1.0  # 300 m deep, scale 20 m
    box.controls["height_scale"].value = 0.0
    assert style.ERROR_COLOR in box.message.value  # the style's colour, not its own


def test_coast_explorer_accepts_a_change_and_refuses_a_bad_value_keeping_the_last_good_state():
    box = widgets.coast_explorer(_coast_grid(), depth_scale=200.0)
    box.controls["depth_scale"].value = 600.0
    assert box.state.truth[0, 0] == 0.5 and box.message.value == ""  # 300 / 600
    good = box.state
    box.controls["height_scale"].value = -5.0
    assert "height_scale = -5.0" in box.message.value and "Refused" in box.message.value
    assert box.controls["height_scale"].value == 20.0 and box.state is good
    box.controls["depth_scale"].value = 400.0  # a good value clears the message
    assert box.message.value == "" and box.state.truth[0, 0] == 0.75  # 300 / 400


def test_coast_explorer_bad_start_raises_the_library_message():
    with pytest.raises(ValueError, match=r"^reach = 1\.5; expected 0 < reach <= 1"):
        widgets.coast_explorer(_coast_grid(), reach=1.5)
    with pytest.raises(TypeError, match="unexpected keyword argument 'relief_scale'"):
        widgets.coast_explorer(
            _coast_grid(), relief_scale=1000.0
        )  # the earlier rule's field is gone
