"""ControlNet: immutability, constructors, bit-exact JSON/CSV, and the paper example's provenance."""

import json
import re

import numpy as np
import pytest
from conftest import FAST, FIELDS, MEMBERSHIPS, control_nets, simple_net
from hypothesis import given
from hypothesis import strategies as st

from nblib import (
    PAPER_ORDER,
    PRINTED_TUPLES,
    ControlNet,
    NeutrosophicPoint,
    paper_example,
)

# every finite double: subnormals, -0.0, the largest magnitudes
any_finite = st.floats(allow_nan=False, allow_infinity=False)
any_membership = st.floats(
    0.0, 1.0, allow_nan=False
)  # includes subnormals and both ends
nets_for_io = control_nets(max_points=4, coords=any_finite, memberships=any_membership)


def bits(arr):
    return np.ascontiguousarray(arr, dtype=np.float64).view(np.uint64)


def assert_bit_equal(a, b):
    assert a.shape == b.shape
    for f in FIELDS:
        np.testing.assert_array_equal(bits(a.field(f)), bits(b.field(f)), err_msg=f)


# -- immutability -------------------------------------------------------------
def test_arrays_are_read_only():
    net = simple_net(3, 2)
    for f in FIELDS:
        arr = net.field(f)
        assert not arr.flags.writeable
        with pytest.raises(ValueError):
            arr[0, 0] = 0.5
        with pytest.raises(ValueError):
            np.asarray(getattr(net, f))[0, 0] = 0.5
    for arr in net.as_dict().values():
        assert not arr.flags.writeable
    with pytest.raises(AttributeError):
        net.truth = np.zeros((3, 2))


def test_constructor_copies_its_input():
    truth = np.full((2, 2), 0.5)
    x_list = [[0.0, 1.0], [2.0, 3.0]]
    net = ControlNet(x_list, np.zeros((2, 2)), truth, np.zeros((2, 2)), np.ones((2, 2)))
    truth[0, 0] = 0.9
    x_list[0][0] = 99.0
    assert net.truth[0, 0] == 0.5 and net.x[0, 0] == 0.0
    assert truth.flags.writeable  # the caller's array is not frozen
    assert not np.shares_memory(net.truth, truth)


def test_replace_returns_a_new_net_and_leaves_the_old_one():
    net = paper_example()
    before = {f: net.field(f).copy() for f in FIELDS}
    edited = net.replace("truth", 1, 2, 0.25)
    assert edited is not net and edited.truth[1, 2] == 0.25
    assert edited.provenance["truth"][1, 2] == "user"
    for f in FIELDS:
        np.testing.assert_array_equal(net.field(f), before[f])
    assert net.provenance["truth"][1, 2] == "reconstructed"
    assert edited != net
    assert (
        edited.replace("truth", 1, 2, float(net.truth[1, 2]), label="reconstructed")
        == net
    )


def test_provenance_is_read_only():
    prov = paper_example().provenance
    with pytest.raises(ValueError):
        prov["x"][0, 0] = "user"


def test_equality_is_bitwise():
    a = ControlNet([[0.0]], [[0.0]], [[0.5]], [[0.5]], [[0.5]])
    b = ControlNet([[-0.0]], [[0.0]], [[0.5]], [[0.5]], [[0.5]])
    assert (
        a == a and a != b
    )  # -0.0 and 0.0 are different bits: a round trip must keep them apart


# -- constructors ---------------------------------------------------------------
def test_from_tuples_with_the_papers_order():
    # P_00 is printed <(-16, 16); 0.4, 0.7, 0.2>, read in the paper's order T, F, I (notebook 16, item 9):
    # truth 0.4, falsity 0.7, indeterminacy 0.2 as the paper's text states for P_00
    for item in ("<(-16, 16); 0.4, 0.7, 0.2>", ((-16, 16), 0.4, 0.7, 0.2)):
        net = ControlNet.from_tuples([[item]], order=PAPER_ORDER)
        assert (float(net.x[0, 0]), float(net.y[0, 0])) == (-16.0, 16.0)
        assert float(net.truth[0, 0]) == 0.4
        assert float(net.falsity[0, 0]) == 0.7
        assert float(net.indeterminacy[0, 0]) == 0.2


@pytest.mark.parametrize(
    "order, expected",
    [
        ("TIF", {"truth": 0.4, "indeterminacy": 0.7, "falsity": 0.2}),
        ("T,F,I", {"truth": 0.4, "falsity": 0.7, "indeterminacy": 0.2}),
        ("FIT", {"falsity": 0.4, "indeterminacy": 0.7, "truth": 0.2}),
        (
            ("truth", "falsity", "indeterminacy"),
            {"truth": 0.4, "falsity": 0.7, "indeterminacy": 0.2},
        ),
    ],
)
def test_from_tuples_parses_by_name(order, expected):
    net = ControlNet.from_tuples([["<(1, 2); 0.4, 0.7, 0.2>"]], order=order)
    assert {m: float(net.field(m)[0, 0]) for m in MEMBERSHIPS} == expected


def test_from_tuples_layout_is_i_along_u():
    rows = [[((i, j), 0.1 * i, 0.1 * j, 0.0) for j in range(3)] for i in range(2)]
    net = ControlNet.from_tuples(rows, order="TFI")
    assert net.shape == (2, 3)
    assert net.x.tolist() == [[0, 0, 0], [1, 1, 1]] and net.y.tolist() == [
        [0, 1, 2],
        [0, 1, 2],
    ]
    assert net.falsity[1, 2] == 0.1 * 2


def test_from_tuples_has_no_default_order():
    with pytest.raises(TypeError):
        ControlNet.from_tuples([["<(1, 2); 0.4, 0.7, 0.2>"]])


def test_from_points_row_major():
    pts = [
        NeutrosophicPoint(i, j, truth=0.1 * i, indeterminacy=0.2, falsity=0.05 * j)
        for i in range(3)
        for j in range(2)
    ]
    net = ControlNet.from_points(pts, (3, 2))
    assert net.shape == (3, 2)
    assert net.x.tolist() == [[0, 0], [1, 1], [2, 2]] and net.y.tolist() == [[0, 1]] * 3
    assert net.point(2, 1) == pts[5]
    assert net.points() == pts
    mappings = [
        {
            "x": p.x,
            "y": p.y,
            "truth": p.truth,
            "indeterminacy": p.indeterminacy,
            "falsity": p.falsity,
        }
        for p in pts
    ]
    assert ControlNet.from_points(mappings, (3, 2)) == net


def test_point_as_tuple_order():
    p = NeutrosophicPoint(-16, 16, truth=0.4, indeterminacy=0.2, falsity=0.7)
    assert p.as_tuple("TFI") == ((-16.0, 16.0), 0.4, 0.7, 0.2)
    assert p.as_tuple() == ((-16.0, 16.0), 0.4, 0.2, 0.7)


# -- JSON and CSV -----------------------------------------------------------------
@FAST
@given(nets_for_io)
def test_json_round_trip_is_bit_exact(net):
    text = net.to_json()
    back = ControlNet.from_json(text)
    assert_bit_equal(back, net)
    assert back == net and back.provenance is None
    assert json.loads(text)["shape"] == list(net.shape)


@FAST
@given(nets_for_io)
def test_csv_round_trip_is_bit_exact(net):
    back = ControlNet.from_csv(net.to_csv())
    assert_bit_equal(back, net)
    assert back == net


@FAST
@given(st.lists(any_finite, min_size=1, max_size=20))
def test_extreme_coordinates_round_trip(values):
    k = len(values)
    x = np.array(values).reshape(k, 1)
    net = ControlNet(
        x, x[::-1], np.zeros((k, 1)), np.full((k, 1), 5e-324), np.ones((k, 1))
    )
    assert_bit_equal(ControlNet.from_json(net.to_json()), net)
    assert_bit_equal(ControlNet.from_csv(net.to_csv()), net)


@pytest.mark.parametrize("variant", ["printed-y", "printed-label"])
def test_round_trips_keep_provenance(variant):
    net = paper_example(variant).replace("falsity", 0, 0, 2.5e-308)
    for back in (
        ControlNet.from_json(net.to_json()),
        ControlNet.from_csv(net.to_csv()),
    ):
        assert back == net
        for f in FIELDS:
            assert back.provenance[f].tolist() == net.provenance[f].tolist()


def test_hand_written_json_and_csv_are_read():
    doc = {
        "format": "nblib.ControlNet",
        "x": [[0, 1]],
        "y": [[2, 3]],
        "truth": [[0, 1]],
        "indeterminacy": [[0.5, 0.25]],
        "falsity": [[1, 0]],
    }
    net = ControlNet.from_json(json.dumps(doc))
    assert net.shape == (1, 2) and net.indeterminacy.tolist() == [[0.5, 0.25]]
    csv_text = (
        "i,j,x,y,truth,indeterminacy,falsity\n0,1,1,3,1,0.25,0\n0,0,0,2,0,0.5,1\n"
    )
    assert ControlNet.from_csv(csv_text) == net  # rows in any order


# -- the paper's example -------------------------------------------------------------
_TUPLE = re.compile(
    r"<\((?P<x>[-\d.]+), (?P<y>[-\d.]+)\); (?P<t>[\d.]+), (?P<f>[\d.]+), (?P<i>[\d.]+)>"
)
GRID_X = [-16.0, -6.0, 6.0, 16.0]  # along i (notebook 16, "The damaged worked example")
GRID_Y = [16.0, 6.0, -6.0, -16.0]  # along j


def printed():
    """The printed tuples, read here independently: {(i, j_label): {field: value}} (order T, F, I)."""
    out = {}
    for label, text in PRINTED_TUPLES:
        i, j = (int(v) for v in re.fullmatch(r"P_\{(\d),(\d)\}", label).groups())
        m = _TUPLE.fullmatch(text)
        out[i, j] = {
            "x": float(m["x"]),
            "y": float(m["y"]),
            "truth": float(m["t"]),
            "falsity": float(m["f"]),
            "indeterminacy": float(m["i"]),
        }
    return out


def test_printed_tuples_show_the_damage_described_in_the_errata():
    p = printed()
    assert len(p) == 12 and {j for _, j in p} == {
        0,
        1,
        2,
    }  # the fourth column is missing
    assert [p[i, 0]["y"] for i in range(4)] == [16] * 4 and [
        p[i, 1]["y"] for i in range(4)
    ] == [6] * 4
    assert [p[i, 2]["y"] for i in range(4)] == [
        -16
    ] * 4  # labelled j = 2, printed y = -16
    assert [p[i, 2]["x"] for i in range(4)] == [
        -16,
        -6,
        16,
        16,
    ]  # x = 16 twice, the third needs 6
    assert p[0, 0] == {
        "x": -16,
        "y": 16,
        "truth": 0.4,
        "falsity": 0.7,
        "indeterminacy": 0.2,
    }


@pytest.mark.parametrize("variant", ["printed-y", "printed-label"])
def test_paper_example_values_and_provenance(variant):
    net = paper_example(variant)
    p = printed()
    prov = net.provenance
    assert net.shape == (4, 4) and set(prov) == set(FIELDS)
    block_j, recon_j = (3, 2) if variant == "printed-y" else (2, 3)
    # the grid after correction / reconstruction
    assert net.x.tolist() == [[v] * 4 for v in GRID_X]
    assert net.y.tolist() == [GRID_Y] * 4
    for i in range(4):
        for f in FIELDS:
            # columns 0 and 1: printed complete
            for j in (0, 1):
                assert prov[f][i, j] == "printed"
                assert float(net.field(f)[i, j]) == p[i, j][f]
            # the damaged block: printed memberships; corrections only where the errata say
            expected = "printed"
            if f == "x" and i == 2:
                expected = "corrected"  # printed 16, the grid needs 6
            if f == "y" and variant == "printed-label":
                expected = "corrected"  # printed -16, its label says y = -6
            assert prov[f][i, block_j] == expected, (f, i)
            if expected == "printed":
                assert float(net.field(f)[i, block_j]) == p[i, 2][f]
            # the missing column: reconstructed
            assert prov[f][i, recon_j] == "reconstructed"
        for f in MEMBERSHIPS:
            col1, block = p[i, 1][f], p[i, 2][f]
            if variant == "printed-y":
                expected = (
                    col1 + block
                ) / 2  # the mean of its neighbours (columns 1 and 3)
            else:
                expected = 2 * block - col1  # linear extrapolation from columns 1 and 2
            assert float(net.field(f)[i, recon_j]) == pytest.approx(expected, abs=1e-12)
            assert 0 <= float(net.field(f)[i, recon_j]) <= 1


def test_paper_example_default_is_printed_y():
    assert paper_example() == paper_example("printed-y")
    assert paper_example("printed-y") != paper_example("printed-label")
