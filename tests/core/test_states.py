"""The widget states and builders' states (explore, basis_setup, triples): hostile input, systematically.

Categories (issue 22), several inputs each: raw exceptions turned into the
library's one TypeError/ValueError naming the caller's argument and value;
indices (NetIndexError, exported as ``nblib.NetIndexError``); bools refused
where numbers are expected; arguments that would be ignored or clipped;
immutability that holds (frozen arrays, read-only mappings, copies through
the constructor); nothing changed by a refused call.  Expected values of the
good cases are hand derivations.
"""

import copy
import pickle
from fractions import Fraction

import numpy as np
import pytest
from conftest import refused

import nblib
from nblib import NBSplineSurface, NetIndexError, paper_example
from nblib.basis_setup import KNOT_KINDS, BasisState, basis_state, default_interior
from nblib.curve import ControlPolygon
from nblib.explore import (
    EXPLORER_MEMBERSHIPS,
    CurveState,
    curve_state,
    decision_state,
    edit_membership,
    explorer_state,
    nurbs_state,
    param_grid,
)
from nblib.triples import triple_report


@pytest.fixture(scope="module")
def net():
    return paper_example()


@pytest.fixture(scope="module")
def polygon():
    return ControlPolygon(
        [0, 1, 3, 4], [0, 2, 0, 1], [0.2, 0.8, 0.4, 0.6], [0.1] * 4, [0.5] * 4
    )


def snapshot(net):
    return {f: np.array(net.field(f)) for f in nblib.FIELDS}


def unchanged(net, before):
    return all(np.array_equal(net.field(f), before[f]) for f in nblib.FIELDS)


# -- 1. one membership tuple, one knot-kind tuple ------------------------------------------------------
def test_one_definition_of_the_names():
    assert nblib.MEMBERSHIP_NAMES == ("truth", "indeterminacy", "falsity")
    assert nblib.FIELDS == ("x", "y", *nblib.MEMBERSHIP_NAMES)
    assert EXPLORER_MEMBERSHIPS == (*nblib.MEMBERSHIP_NAMES, "all")
    assert KNOT_KINDS[:-1] == nblib.KNOT_KINDS and KNOT_KINDS[-1] == "custom"
    assert explorer_state(membership="all").memberships == nblib.MEMBERSHIP_NAMES


# -- 2. raw exceptions become the library's error, naming the argument and its value ------------------
@pytest.mark.parametrize(
    "call, exc, fragments",
    [
        (
            lambda: explorer_state(knots=np.array([0, 0, 0, 0, 1, 1, 1, 1.0])),
            TypeError,
            ["knots = array(", "ndarray"],
        ),
        (
            lambda: explorer_state(knots=None),
            TypeError,
            ["knots = None", "'clamped', 'uniform'"],
        ),
        (lambda: explorer_state(knots=3), TypeError, ["knots = 3 (int)"]),
        (
            lambda: explorer_state(knots="periodic"),
            ValueError,
            ["knots = 'periodic'", "('clamped', 'uniform')"],
        ),
        (
            lambda: explorer_state(membership="T"),
            ValueError,
            ["membership = 'T'", "'all'"],
        ),
        (
            lambda: explorer_state(membership=["truth"]),
            TypeError,
            ["membership = ['truth']"],
        ),
        (
            lambda: explorer_state(net="paper"),
            TypeError,
            ["net must be a ControlNet", "str"],
        ),
        (
            lambda: explorer_state(order_u=5),
            ValueError,
            ["order_u = 5", "1 <= order_u <= 4"],
        ),
        (lambda: explorer_state(order_w=2.0), TypeError, ["order_w = 2.0 (float)"]),
        (
            lambda: curve_state(
                ControlPolygon([0, 1, 2], [0, 1, 0], [0.5] * 3, [0.5] * 3, [0.5] * 3),
                knots=np.zeros(6),
            ),
            TypeError,
            ["knots = array("],
        ),
        (
            lambda: curve_state(
                ControlPolygon([0, 1, 2], [0, 1, 0], [0.5] * 3, [0.5] * 3, [0.5] * 3),
                knots="custom",
            ),
            ValueError,
            ["knots = 'custom'"],
        ),
        (
            lambda: curve_state(
                ControlPolygon([0, 1, 2], [0, 1, 0], [0.5] * 3, [0.5] * 3, [0.5] * 3),
                n=0,
            ),
            ValueError,
            ["n = 0", "n >= 2"],
        ),
        (
            lambda: curve_state(
                ControlPolygon([0, 1, 2], [0, 1, 0], [0.5] * 3, [0.5] * 3, [0.5] * 3),
                n=1.5,
            ),
            TypeError,
            ["n = 1.5 (float)"],
        ),
        (
            lambda: curve_state(
                ControlPolygon([0, 1, 2], [0, 1, 0], [0.5] * 3, [0.5] * 3, [0.5] * 3),
                n=10**9,
            ),
            ValueError,
            ["n = 1000000000", "n <= 100000"],
        ),
        (
            lambda: curve_state([[0, 0], [1, 1]]),
            TypeError,
            ["polygon must be a ControlPolygon", "list"],
        ),
        (
            lambda: basis_state(3, 5, "custom", [0.5, None]),
            TypeError,
            ["interior[1] = None", "not a real number"],
        ),
        (
            lambda: basis_state(3, 5, "custom", ["0.2", 0.5]),
            TypeError,
            ["interior[0] = '0.2'"],
        ),
        (
            lambda: basis_state(3, 5, "custom", 0.5),
            TypeError,
            ["interior = 0.5", "a sequence of 2 knots"],
        ),
        (
            lambda: basis_state(3, 5, "custom", (v for v in (0.2, 0.4))),
            TypeError,
            ["interior = <generator"],
        ),
        (
            lambda: basis_state(3, 5, "custom", [0.2, float("nan")]),
            ValueError,
            ["interior[1] = nan", "not finite"],
        ),
        (
            lambda: basis_state(3, 5, "custom", [0.2, 1.5]),
            ValueError,
            ["interior[1] = 1.5", "t_4", "[0, 1]"],
        ),
        (
            lambda: basis_state(3, 5, "custom", [-0.1, 0.5]),
            ValueError,
            ["interior[0] = -0.1", "t_3"],
        ),
        (
            lambda: basis_state(3, 5, "custom", [0.6, 0.3]),
            ValueError,
            ["interior[1] = 0.3", "interior[0] = 0.6", "must not cross"],
        ),
        (
            lambda: basis_state(3, 5, "custom", [0.2]),
            ValueError,
            ["interior has 1 knots", "n_ctrl - order = 2"],
        ),
        (
            lambda: basis_state(3, 5, "custom", [0.0, 0.5]),
            ValueError,
            ["knot 0.0 is repeated 4 times"],
        ),
        (lambda: basis_state(3, 5, np.array(["custom"])), TypeError, ["kind = array("]),
        (
            lambda: basis_state(3, 5, "Clamped"),
            ValueError,
            ["kind = 'Clamped'", "'custom'"],
        ),
        (lambda: basis_state(5, 4), ValueError, ["order = 5", "n_ctrl = 4"]),
        (lambda: basis_state(0, 4), ValueError, ["order = 0"]),
        (lambda: basis_state(3, "4"), TypeError, ["n_ctrl = '4' (str)"]),
        (lambda: default_interior(5, 6), ValueError, ["order = 6", "n_ctrl = 5"]),
        (
            lambda: param_grid(NBSplineSurface(paper_example(), 4, 3), n=1),
            ValueError,
            ["n = 1", "n >= 2"],
        ),
        (
            lambda: param_grid(NBSplineSurface(paper_example(), 4, 3), n=2.5),
            TypeError,
            ["n = 2.5 (float)"],
        ),
        (
            lambda: param_grid("surface"),
            TypeError,
            ["surface must be an NBSplineSurface", "str"],
        ),
        (
            lambda: decision_state(key="truth"),
            ValueError,
            ["key = 'truth'", "('score', 'accuracy')"],
        ),
        (lambda: decision_state(key=None), TypeError, ["key = None"]),
        (
            lambda: decision_state(surface=paper_example()),
            TypeError,
            ["surface must be an NBSplineSurface", "ControlNet"],
        ),
        (lambda: decision_state(n_regions=(2, 0)), ValueError, ["n_regions[1] = 0"]),
        (
            lambda: edit_membership(paper_example(), "x", 0, 0, "1"),
            ValueError,
            ["field = 'x'", "('truth', 'indeterminacy', 'falsity')"],
        ),
        (
            lambda: edit_membership(paper_example(), "truth", 0, 0, "half"),
            ValueError,
            ["truth[0, 0] = 'half'", "not a number"],
        ),
        (
            lambda: edit_membership(paper_example(), "truth", 0, 0, " 1.5"),
            ValueError,
            ["truth[0, 0] = 1.5", "outside [0, 1]"],
        ),
        (
            lambda: edit_membership({"truth": 1}, "truth", 0, 0, "0.5"),
            TypeError,
            ["net must be a ControlNet"],
        ),
        (lambda: triple_report(0.5, "0.3", 0.2), TypeError, ["indeterminacy = '0.3'"]),
        (
            lambda: triple_report(0.5, 0.3, float("inf")),
            ValueError,
            ["falsity = inf", "not finite"],
        ),
        (
            lambda: triple_report(-0.1, 0.3, 0.2),
            ValueError,
            ["truth = -0.1", "outside [0, 1]"],
        ),
    ],
)
def test_bad_arguments_are_named(call, exc, fragments):
    refused(call, exc, *fragments)


# -- 3. indices: NetIndexError outside the net, TypeError for non-integers; named i or j ---------------
# one value outside and one non-integer per entry point (every category of index: test_checks.py)
INDEXED = [
    ("explorer_state", lambda i, j: explorer_state(i=i, j=j)),
    ("nurbs_state", lambda i, j: nurbs_state(i=i, j=j)),
    ("decision_state", lambda i, j: decision_state(i=i, j=j)),
    ("decision_state edit", lambda i, j: decision_state(i=i, j=j, indeterminacy=0.5)),
    (
        "edit_membership",
        lambda i, j: edit_membership(paper_example(), "truth", i, j, "0.5"),
    ),
]


OUTSIDE = [
    (-1, 0, "i", "i = -1"),
    (4, 0, "i", "i = 4"),
    (0, -1, "j", "j = -1"),
    (0, 4, "j", "j = 4"),
    (10**20, 0, "i", "i = 100000000000000000000"),
]


@pytest.mark.parametrize(
    "where, call, i, j, name, shown",
    [(*c, *OUTSIDE[k % len(OUTSIDE)]) for k, c in enumerate(INDEXED)],
    ids=[c[0] for c in INDEXED],
)
def test_indices_outside_the_net_are_a_net_index_error(where, call, i, j, name, shown):
    message = refused(lambda: call(i, j), NetIndexError, shown, f"0 <= {name} < 4")
    assert isinstance(NetIndexError(message), IndexError) and isinstance(
        NetIndexError(message), ValueError
    )


NOT_INDICES = [
    (1.5, 0, "i = 1.5 (float)"),
    (1.0, 0, "i = 1.0 (float)"),
    (True, 0, "i = True is a bool"),
    (0, np.float64(2.0), "j = np.float64(2.0) (float64)"),
    (0, "1", "j = '1' (str)"),
    (None, 0, "i = None"),
]


@pytest.mark.parametrize(
    "where, call, i, j, shown",
    [(*c, *NOT_INDICES[k % len(NOT_INDICES)]) for k, c in enumerate(INDEXED)],
    ids=[c[0] for c in INDEXED],
)
def test_non_integer_indices_are_a_type_error(where, call, i, j, shown):
    refused(lambda: call(i, j), TypeError, shown)


def test_integer_like_indices_are_accepted():
    state = explorer_state(i=np.int64(0), j=np.int8(2))
    assert state.point == (0, 2) and type(state.point[0]) is int


# -- 4. bools are refused where a number is expected --------------------------------------------------
@pytest.mark.parametrize(
    "call, fragment",
    [
        (lambda: nurbs_state(weight=True), "weight = True"),
        (lambda: nurbs_state(weight=np.True_), "weight = np.True_"),
        (lambda: decision_state(indeterminacy=True), "indeterminacy[0, 1] = True"),
        (
            lambda: edit_membership(paper_example(), "falsity", 1, 1, False),
            "falsity[1, 1] = False",
        ),
        (lambda: basis_state(True, 4), "order = True"),
        (lambda: basis_state(3, 5, "custom", [True, 0.5]), "interior[0] = True"),
        (lambda: triple_report(True, 0.0, 0.0), "truth = True"),
        (lambda: explorer_state(order_u=True), "order_u = True"),
    ],
)
def test_bools_are_refused(call, fragment):
    refused(call, TypeError, fragment, "bool")


def test_polygon_moves_with_bools_are_refused(polygon):
    refused(lambda: polygon.replace("truth", 1, True), TypeError, "True", "bool")


# -- 5. weights: positive, finite, a ratio a float can carry, named as the caller gave it -------------
@pytest.mark.parametrize(
    "weight, exc, fragments",
    [
        (0.0, ValueError, ["weight = 0.0", "> 0"]),
        (-2, ValueError, ["weight = -2.0", "> 0"]),
        (float("nan"), ValueError, ["weight = nan", "not finite"]),
        (float("inf"), ValueError, ["weight = inf", "not finite"]),
        (1e-320, ValueError, ["weight = 1e-320", "ratio"]),
        (1e308, ValueError, ["weight = 1e+308", "ratio"]),
        ("4", TypeError, ["weight = '4'"]),
        (4 + 0j, TypeError, ["weight = (4+0j)"]),
        (None, TypeError, ["weight = None"]),
    ],
)
def test_nurbs_state_weight_is_checked_and_named(weight, exc, fragments):
    refused(lambda: nurbs_state(weight=weight), exc, *fragments)


def test_nurbs_state_good_weights_hand_values(net):
    # weight 1: every weight 1, so the rational surface is the B-spline surface (exactly the same sums)
    plain = NBSplineSurface(net, 4, 3)
    s = nurbs_state(net, weight=1)
    expected = plain.evaluate([s.greville[0]], [s.greville[1]])
    for f in nblib.FIELDS:
        assert s.values[f] == pytest.approx(float(expected[f][0, 0]), abs=1e-15)
    # a Fraction weight is a real number like any other
    assert nurbs_state(net, weight=Fraction(1, 2)).weight == 0.5


# -- 6. arguments that would be ignored or clipped are refused ------------------------------------------
def test_interior_knots_with_a_named_kind_are_refused_not_ignored():
    refused(
        lambda: basis_state(3, 5, "clamped", [0.2, 0.4]),
        ValueError,
        "interior = [0.2, 0.4]",
        "'custom'",
    )
    refused(
        lambda: basis_state(3, 5, "uniform", []),
        ValueError,
        "interior = []",
        "'uniform'",
    )


@pytest.mark.parametrize(
    "order, n_ctrl, fragment",
    [
        (3, 10, "n_ctrl = 10; expected n_ctrl <= 8"),
        (9, 9, "n_ctrl = 9; expected n_ctrl <= 8"),
    ],
)
def test_more_functions_than_the_explorer_offers_are_refused_not_clipped(
    order, n_ctrl, fragment
):
    refused(lambda: basis_state(order, n_ctrl, max_ctrl=8), ValueError, fragment)
    assert basis_state(3, 8, max_ctrl=8).n_ctrl == 8


def test_basis_state_good_set_ups_hand_values():
    # clamped order 3 on 5 functions: interior knots 1/3, 2/3
    assert basis_state(3, 5).knots == (0.0, 0.0, 0.0, 1 / 3, 2 / 3, 1.0, 1.0, 1.0)
    # uniform order 2 on 3 functions: step 1/2, range [0, 1]
    s = basis_state(2, 3, "uniform")
    assert s.knots == (-0.5, 0.0, 0.5, 1.0, 1.5) and s.parameter_range == (0.0, 1.0)
    custom = basis_state(
        3, 5, "custom", np.array([0.25, 0.25])
    )  # a double knot is allowed (<= order)
    assert custom.interior == (0.25, 0.25) and custom.kind == "custom"


# -- 7. immutability that holds -----------------------------------------------------------------------
def all_states(polygon):
    return {
        "explorer": explorer_state(),
        "nurbs": nurbs_state(),
        "decision": decision_state(n_regions=(2, 2)),
        "curve": curve_state(polygon, order=3, n=5),
        "basis": basis_state(3, 5, "custom"),
        "triple": triple_report(0.5, 0.3, 0.2),
    }


@pytest.mark.parametrize(
    "which", ["explorer", "nurbs", "decision", "curve", "basis", "triple"]
)
def test_states_refuse_attribute_changes(polygon, which):
    state = all_states(polygon)[which]
    name = next(iter(vars(state)))
    with pytest.raises(
        AttributeError,
        match=f"{type(state).__name__} is immutable: cannot set '{name}'",
    ):
        setattr(state, name, None)
    with pytest.raises(AttributeError, match="is immutable: cannot set 'extra'"):
        state.extra = 1
    with pytest.raises(AttributeError, match="is immutable: cannot delete"):
        delattr(state, name)


def test_curve_state_arrays_and_values_are_frozen_for_good(polygon):
    s = curve_state(polygon, order=3, n=5)
    assert isinstance(s, CurveState)
    for arr in (s.t, s.N, s.greville, *s.values.values()):
        with pytest.raises(ValueError):
            arr[0] = 9.0
        with pytest.raises(ValueError, match="cannot set WRITEABLE flag"):
            arr.flags.writeable = True
    with pytest.raises(TypeError):
        s.values["truth"] = np.zeros(5)
    with pytest.raises(TypeError):
        del s.values["x"]
    # what the curve is (hand value): a clamped quadratic on 4 points starts at P_0 and ends at P_3
    assert s.values["truth"][0] == 0.2 and s.values["truth"][-1] == pytest.approx(
        0.6, abs=1e-15
    )


def test_nurbs_values_are_a_read_only_mapping():
    s = nurbs_state()
    with pytest.raises(TypeError):
        s.values["truth"] = 0.0
    assert set(s.values) == set(nblib.FIELDS)


@pytest.mark.parametrize(
    "which", ["explorer", "nurbs", "decision", "curve", "basis", "triple"]
)
def test_states_copy_deepcopy_and_pickle(polygon, which):
    state = all_states(polygon)[which]
    for twin in (
        copy.copy(state),
        copy.deepcopy(state),
        pickle.loads(pickle.dumps(state)),
    ):
        assert type(twin) is type(state)
        assert twin.text == state.text
        for value in vars(twin).values():
            if isinstance(value, np.ndarray):
                assert not value.flags.writeable


# -- 8. a refused call changes nothing -----------------------------------------------------------------
def test_refused_edits_leave_the_net_unchanged(net):
    before = snapshot(net)
    for call in (
        lambda: edit_membership(net, "truth", 1, 1, "2"),
        lambda: edit_membership(net, "truth", 9, 1, "0"),
        lambda: explorer_state(net, i=-1),
        lambda: nurbs_state(net, weight=-1.0),
        lambda: decision_state(NBSplineSurface(net, 4, 3), indeterminacy=1.5),
    ):
        with pytest.raises((TypeError, ValueError)):
            call()
    assert unchanged(net, before) and net == paper_example()


def test_good_edit_returns_a_new_net_and_leaves_the_old_one(net):
    edited = edit_membership(net, "indeterminacy", 2, 3, "0.75")
    assert float(edited.indeterminacy[2, 3]) == 0.75 and net == paper_example()
    assert edited.provenance["indeterminacy"][2, 3] == "user"


def test_refused_curve_state_leaves_the_polygon_unchanged(polygon):
    before = {f: np.array(polygon.field(f)) for f in nblib.FIELDS}
    for bad in (dict(order=5), dict(knots="periodic"), dict(n=-3)):
        with pytest.raises((TypeError, ValueError)):
            curve_state(polygon, **bad)
    assert all(np.array_equal(polygon.field(f), before[f]) for f in nblib.FIELDS)


def test_basis_state_returns_a_basis_state_with_hand_checked_range():
    s = basis_state(4, 4)  # Bezier: no interior knot, range [0, 1]
    assert (
        isinstance(s, BasisState)
        and s.interior == ()
        and s.parameter_range == (0.0, 1.0)
    )
