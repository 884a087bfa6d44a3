"""Every kind of bad input: the error TYPE, a message that names the culprit, and nothing changed.

Each case lists the exception type and fragments that must appear in the
message (plain substrings: the offending name/index, its value, or what was
expected).  The generic checks meet every category of bad value in
test_checks.py; an entry point here gets one bad value per kind of check.
"""

import copy
import json

import numpy as np
import pytest
from conftest import FIELDS, refused, simple_net

from nblib import (
    ControlNet,
    NBSplineSurface,
    NeutrosophicPoint,
    basis_matrix,
    clamped_knots,
    find_spans,
    paper_example,
    support,
    uniform_knots,
    validate_knots,
)
from nblib.knots import validate_order
from nblib.neutrosophic import NetIndexError

W = [0, 0, 0, 0.5, 1, 1, 1]  # the example's w knots (order 3, four points)
OK = np.full((4, 4), 0.5)


def with_entry(value, i=2, j=1):
    """A nested list of 0.5 with one entry replaced (lists keep non-float values as they are)."""
    rows = [[0.5] * 4 for _ in range(4)]
    rows[i][j] = value
    return rows


# -- ControlNet constructor ------------------------------------------------------
BAD_MEMBERSHIPS = [
    (1.2, ValueError, ["[2, 1] = 1.2 is outside [0, 1]"]),
    (-0.1, ValueError, ["[2, 1] = -0.1 is outside [0, 1]"]),
    (
        1.0000000000000002,
        ValueError,
        ["[2, 1] = 1.0000000000000002 is outside [0, 1]"],
    ),
    (float("nan"), ValueError, ["[2, 1] = nan is not finite"]),
    (float("inf"), ValueError, ["[2, 1] = inf is not finite"]),
    (-float("inf"), ValueError, ["[2, 1] = -inf is not finite"]),
    ("0.5", TypeError, ["[2, 1] = '0.5' is not a real number"]),
    (None, TypeError, ["[2, 1] = None is not a real number"]),
    (True, TypeError, ["[2, 1] = True is not a real number"]),
    (np.bool_(False), TypeError, ["[2, 1] =", "is not a real number"]),
    (0.5 + 0j, TypeError, ["[2, 1] =", "is not a real number"]),
]


@pytest.mark.parametrize(
    "name, value, exc_type, fragments",
    [
        (name, *BAD_MEMBERSHIPS[k * 4 % len(BAD_MEMBERSHIPS)])
        for k, name in enumerate(["truth", "indeterminacy", "falsity"])
    ],
)
def test_bad_membership_entry(name, value, exc_type, fragments):
    arrays = {f: OK.copy() for f in FIELDS}
    arrays[name] = with_entry(value)
    # the caller's input is untouched
    refused(
        lambda: ControlNet(**arrays), exc_type, name, *fragments, unchanged=[arrays]
    )


BAD_COORDINATES = [
    (float("nan"), ValueError, "[2, 1] = nan is not finite"),
    (float("inf"), ValueError, "[2, 1] = inf is not finite"),
    ("a", TypeError, "[2, 1] = 'a' is not a real number"),
    (False, TypeError, "[2, 1] = False is not a real number"),
    ([1, 2], ValueError, "is ragged"),
]


@pytest.mark.parametrize(
    "name, value, exc_type, fragment",
    [("x", *BAD_COORDINATES[0]), ("y", *BAD_COORDINATES[4])],
)
def test_bad_coordinate_entry(name, value, exc_type, fragment):
    arrays = {f: OK.copy() for f in FIELDS}
    arrays[name] = with_entry(value)
    refused(lambda: ControlNet(**arrays), exc_type, name, fragment)


def test_coordinates_may_be_any_finite_value():
    arrays = {f: OK.copy() for f in FIELDS}
    arrays["x"] = np.full((4, 4), -1e308)
    assert ControlNet(**arrays).x[0, 0] == -1e308


@pytest.mark.parametrize(
    "arrays, exc_type, fragments",
    [
        ({"x": [[0, 1], [2]]}, ValueError, ["x is ragged"]),
        (
            {"truth": [[0.5] * 4, [0.5] * 3, [0.5] * 4, [0.5] * 4]},
            ValueError,
            ["truth is ragged"],
        ),
        ({"y": np.zeros((3, 4))}, ValueError, ["y has shape (3, 4), expected (4, 4)"]),
        (
            {"falsity": np.zeros((4, 5))},
            ValueError,
            ["falsity has shape (4, 5), expected (4, 4)"],
        ),
        ({"x": np.zeros(4)}, ValueError, ["x must be two-dimensional", "(4,)"]),
        (
            {"indeterminacy": np.zeros((4, 4, 1))},
            ValueError,
            ["indeterminacy must be two-dimensional"],
        ),
        (
            {"x": np.zeros((0, 4))},
            ValueError,
            ["x has shape (0, 4)", "at least one point"],
        ),
        ({"x": "abcd"}, TypeError, ["x must be a 2-D array of real numbers"]),
        (
            {"truth": np.full((4, 4), True)},
            TypeError,
            ["truth[0, 0]", "is not a real number"],
        ),
        ({"y": np.full((4, 4), "1.0")}, TypeError, ["y[0, 0]", "is not a real number"]),
    ],
)
def test_bad_shapes_and_dtypes(arrays, exc_type, fragments):
    full = {f: OK.copy() for f in FIELDS} | arrays
    refused(lambda: ControlNet(**full), exc_type, *fragments)


def test_bad_provenance():
    base = {f: OK.copy() for f in FIELDS}
    labels = {f: np.full((4, 4), "printed", dtype=object) for f in FIELDS}
    refused(
        lambda: ControlNet(**base, provenance={**labels, "colour": labels["x"]}),
        ValueError,
        "'colour'",
    )
    bad = {**labels, "truth": labels["truth"].copy()}
    bad["truth"][1, 3] = "guessed"
    refused(
        lambda: ControlNet(**base, provenance=bad),
        ValueError,
        "provenance['truth'][1, 3] = 'guessed'",
    )
    refused(
        lambda: ControlNet(**base, provenance={"x": labels["x"]}),
        ValueError,
        "missing fields",
        "'falsity'",
    )
    refused(
        lambda: ControlNet(**base, provenance={**labels, "y": labels["y"][:2]}),
        ValueError,
        "provenance['y']",
        "(2, 4)",
    )


# -- ControlNet.replace: errors, and the net is unchanged -----------------------------
@pytest.mark.parametrize(
    "args, exc_type, fragments",
    [
        (("truth", 2, 1, 1.2), ValueError, ["truth[2, 1] = 1.2 is outside [0, 1]"]),
        (
            ("falsity", 0, 3, -0.5),
            ValueError,
            ["falsity[0, 3] = -0.5 is outside [0, 1]"],
        ),
        (
            ("indeterminacy", 1, 1, float("nan")),
            ValueError,
            ["indeterminacy[1, 1] = nan is not finite"],
        ),
        (("truth", 1, 1, True), TypeError, ["truth[1, 1] = True"]),
        (("truth", 1, 1, "0.5"), TypeError, ["truth[1, 1] = '0.5'"]),
        (("x", 3, 2, float("inf")), ValueError, ["x[3, 2] = inf is not finite"]),
        (("x", 3, 2, "abc"), TypeError, ["x[3, 2] = 'abc' is not a real number"]),
        (("x", 3, 2, "1.5"), TypeError, ["x[3, 2] = '1.5' is not a real number"]),
        (("y", 0, 0, None), TypeError, ["y[0, 0] = None is not a real number"]),
        (("y", 0, 0, True), TypeError, ["y[0, 0] = True is not a real number"]),
        (("colour", 0, 0, 0.5), ValueError, ["field = 'colour'", "expected one of"]),
        (
            ("truth", 4, 0, 0.5),
            NetIndexError,
            ["P[4, 0] is outside the net of shape (4, 4)"],
        ),
        (("truth", 0, -1, 0.5), NetIndexError, ["P[0, -1] is outside"]),
    ],
)
def test_failed_replace_changes_nothing(args, exc_type, fragments):
    net = paper_example()
    before = ControlNet.from_json(net.to_json())
    refused(lambda: net.replace(*args), exc_type, *fragments)
    assert net == before
    assert all(not net.field(f).flags.writeable for f in FIELDS)


# -- tuples, points, JSON, CSV -------------------------------------------------------
@pytest.mark.parametrize(
    "rows, exc_type, fragments",
    [
        (
            [["<(1, 2); 0.4, 0.7>"]],
            ValueError,
            ["P[0, 0] has 2 membership values", "expected 3"],
        ),
        (
            [["<(1, 2); 0.4, 0.7, 0.1, 0.3>"]],
            ValueError,
            ["P[0, 0] has 4 membership values"],
        ),
        ([[((1, 2), 0.4, 0.7)]], ValueError, ["P[0, 0] has 2 membership values"]),
        (
            [[((1, 2), 0.4, 0.7, 0.1), ((1, 2), 0.4, 0.7, 0.1, 0.0)]],
            ValueError,
            ["P[0, 1] has 4 membership values"],
        ),
        (
            [[((1, 2, 3), 0.4, 0.7, 0.1)]],
            ValueError,
            ["P[0, 0] has position (1, 2, 3)", "pair (x, y)"],
        ),
        (
            [[(1, 0.4, 0.7, 0.1)]],
            ValueError,
            ["P[0, 0] = (1, 0.4, 0.7, 0.1) is not a tuple"],
        ),
        ([["(1 2) 0.4"]], ValueError, ["P[0, 0] = '(1 2) 0.4' is not of the form"]),
        ([["<(a, 2); 0.4, 0.7, 0.1>"]], ValueError, ["P[0, 0]", "'a' is not a number"]),
        ([["<(1, 2); 0.4, x, 0.1>"]], ValueError, ["P[0, 0]", "'x' is not a number"]),
        ([[((1, 2), True, 0.7, 0.1)]], TypeError, ["P[0, 0].truth = True"]),
        ([[((1, 2), 0.4, "0.7", 0.1)]], TypeError, ["P[0, 0].falsity = '0.7'"]),
        ([[((None, 2), 0.4, 0.7, 0.1)]], TypeError, ["P[0, 0].x = None"]),
        (
            [["<(1, 2); 0.4, 0.7, 0.1>"], ["<(1, 2); 0.4, 0.7, 1.2>"]],
            ValueError,
            ["indeterminacy[1, 0] = 1.2 is outside [0, 1]"],
        ),
        (
            [["<(1, 2); 0.4, 0.7, nan>"]],
            ValueError,
            ["indeterminacy[0, 0] = nan is not finite"],
        ),
        (
            [["<(1, 2); 0.4, 0.7, 0.1>"] * 2, ["<(1, 2); 0.4, 0.7, 0.1>"]],
            ValueError,
            ["row 1 has 1 tuples, row 0 has 2"],
        ),
        ([], ValueError, ["rows is empty"]),
    ],
)
def test_bad_tuples(rows, exc_type, fragments):
    refused(lambda: ControlNet.from_tuples(rows, order="TFI"), exc_type, *fragments)


@pytest.mark.parametrize("order", ["TTF", "TF", "TIFX", "abc", ("truth", "falsity")])
def test_bad_tuple_order(order):
    refused(
        lambda: ControlNet.from_tuples([["<(1, 2); 0.4, 0.7, 0.1>"]], order=order),
        ValueError,
        f"order = {order!r}",
    )


def test_bad_points():
    p = NeutrosophicPoint(0, 0, truth=1, indeterminacy=0, falsity=0)
    refused(
        lambda: ControlNet.from_points([p] * 3, (2, 2)),
        ValueError,
        "got 3 points for a net of shape (2, 2); expected 4",
    )
    refused(
        lambda: ControlNet.from_points([p, 5, p, p], (2, 2)), TypeError, "points[1] = 5"
    )
    good = {"x": 0, "y": 0, "truth": 1, "indeterminacy": 0, "falsity": 0}
    short = {k: v for k, v in good.items() if k != "falsity"}
    refused(
        lambda: ControlNet.from_points([good, good, short, good], (2, 2)),
        ValueError,
        "points[2] lacks ['falsity']",
    )
    refused(
        lambda: ControlNet.from_points(
            [good, good, good, good | {"truth": 1.5}], (2, 2)
        ),
        ValueError,
        "points[3] (P[1, 1])",
        "truth = 1.5 is outside [0, 1]",
    )
    refused(
        lambda: NeutrosophicPoint(0, 0, truth=0.5, indeterminacy=0.5, falsity=-0.1),
        ValueError,
        "falsity = -0.1",
    )
    refused(
        lambda: NeutrosophicPoint("a", 0, truth=0.5, indeterminacy=0.5, falsity=0.1),
        TypeError,
        "x = 'a'",
    )
    refused(
        lambda: NeutrosophicPoint(
            0, float("nan"), truth=0.5, indeterminacy=0.5, falsity=0.1
        ),
        ValueError,
        "y = nan",
    )


def _doc():
    return json.loads(simple_net().to_json())


@pytest.mark.parametrize(
    "edit, exc_type, fragments",
    [
        (lambda d: "{", ValueError, ["not valid JSON"]),
        (
            lambda d: json.dumps([1, 2]),
            ValueError,
            ["not an nblib.ControlNet document"],
        ),
        (
            lambda d: json.dumps({k: v for k, v in d.items() if k != "falsity"}),
            ValueError,
            ["lacks the fields ['falsity']"],
        ),
        (
            lambda d: json.dumps(d | {"shape": [3, 4]}),
            ValueError,
            ["shape [3, 4]", "[4, 4]"],
        ),
        (
            lambda d: (d["truth"][1].__setitem__(2, "0.5"), json.dumps(d))[1],
            TypeError,
            ["truth[1, 2] = '0.5' is not a real number"],
        ),
        (
            lambda d: (d["falsity"][0].__setitem__(1, True), json.dumps(d))[1],
            TypeError,
            ["falsity[0, 1] = True"],
        ),
        (
            lambda d: (d["x"][3].__setitem__(0, None), json.dumps(d))[1],
            TypeError,
            ["x[3, 0] = None"],
        ),
        (
            lambda d: (d["y"][0].__setitem__(0, float("nan")), json.dumps(d))[1],
            ValueError,
            ["y[0, 0] = nan is not finite"],
        ),
        (
            lambda d: (d["truth"][2].__setitem__(1, 1.2), json.dumps(d))[1],
            ValueError,
            ["truth[2, 1] = 1.2 is outside [0, 1]"],
        ),
        (
            lambda d: (d["truth"][2].pop(), json.dumps(d))[1],
            ValueError,
            ["truth is ragged"],
        ),
    ],
)
def test_bad_json(edit, exc_type, fragments):
    refused(lambda: ControlNet.from_json(edit(_doc())), exc_type, *fragments)


def _csv_lines():
    return simple_net().to_csv().splitlines()


def _set_cell(line, column, value):
    cells = line.split(",")
    cells[column] = value
    return ",".join(cells)


@pytest.mark.parametrize(
    "edit, exc_type, fragments",
    [
        (
            lambda ls: [ls[0].replace("falsity", "f")] + ls[1:],
            ValueError,
            ["CSV lacks the columns ['falsity']"],
        ),
        (
            lambda ls: ls[:3] + [_set_cell(ls[3], 6, "abc")] + ls[4:],
            ValueError,
            ["CSV line 4, column falsity: 'abc' is not a number"],
        ),
        (
            lambda ls: ls[:3] + [_set_cell(ls[3], 4, "1.2")] + ls[4:],
            ValueError,
            ["truth[0, 2] = 1.2 is outside [0, 1]"],
        ),
        (
            lambda ls: ls[:3] + [_set_cell(ls[3], 2, "True")] + ls[4:],
            ValueError,
            ["CSV line 4, column x: 'True' is not a number"],
        ),
        (
            lambda ls: ls[:3] + [",".join(ls[3].split(",")[:5])] + ls[4:],
            ValueError,
            ["CSV line 4 has fewer cells than the header"],
        ),
        (
            lambda ls: ls[:3] + [_set_cell(ls[3], 0, "one")] + ls[4:],
            ValueError,
            ["CSV line 4", "'one'"],
        ),
        (
            lambda ls: ls[:3] + [ls[2]] + ls[4:],
            ValueError,
            ["every (i, j) of a 4 x 4 grid exactly once"],
        ),
        (lambda ls: ls[:-1], ValueError, ["exactly once"]),
        (lambda ls: ls[:1], ValueError, ["no points"]),
    ],
)
def test_bad_csv(edit, exc_type, fragments):
    refused(
        lambda: ControlNet.from_csv("\n".join(edit(_csv_lines())) + "\n"),
        exc_type,
        *fragments,
    )


def test_bad_field_point_and_variant():
    net = simple_net()
    refused(lambda: net.field("T"), ValueError, "field = 'T'")
    refused(lambda: net.point(5, 0), NetIndexError, "P[5, 0]")
    for caught in (
        ValueError,
        IndexError,
    ):  # code catching either kind of input error catches it
        with pytest.raises(caught):
            net.replace("truth", 0, 9, 0.5)
    refused(
        lambda: paper_example("printed"), ValueError, "variant = 'printed'", "printed-y"
    )


# -- knots and orders ------------------------------------------------------------------
@pytest.mark.parametrize(
    "knots, n_ctrl, order, exc_type, fragments",
    [
        (
            [0, 0, 0, 0.7, 0.5, 1, 1],
            4,
            3,
            ValueError,
            ["non-decreasing", "knots[4] = 0.5 < knots[3] = 0.7"],
        ),
        (
            [1, 0, 0, 0.5, 1, 1, 1],
            4,
            3,
            ValueError,
            ["knots[1] = 0.0 < knots[0] = 1.0"],
        ),
        (
            [0, 0, 1, 1],
            4,
            3,
            ValueError,
            ["expected n_ctrl + order = 4 + 3 = 7 knots, got 4"],
        ),
        ([0, 0, 0, 0.5, 0.5, 1, 1, 1], 4, 3, ValueError, ["7 knots, got 8"]),
        (
            [0, 0, 0, np.nan, 1, 1, 1],
            4,
            3,
            ValueError,
            ["knots[3] = nan is not finite"],
        ),
        (
            [0, 0, 0, 0.5, 1, 1, np.inf],
            4,
            3,
            ValueError,
            ["knots[6] = inf is not finite"],
        ),
        (
            [0, 0, "a", 0.5, 1, 1, 1],
            4,
            3,
            TypeError,
            ["knots[2] = 'a' is not a real number"],
        ),
        (
            [0, 0, True, 0.5, 1, 1, 1],
            4,
            3,
            TypeError,
            ["knots[2] = True is not a real number"],
        ),
        ([0, 0, None, 0.5, 1, 1, 1], 4, 3, TypeError, ["knots[2] = None"]),
        (
            [[0, 0], [0, 0.5]],
            4,
            3,
            ValueError,
            ["one-dimensional", "knots[0] = [0, 0]"],
        ),
        (np.zeros((7, 1)), 4, 3, ValueError, ["one-dimensional", "(7, 1)"]),
        ("0001111", 4, 3, TypeError, ["knots must be a sequence of numbers, got str"]),
        (5, 4, 3, TypeError, ["knots must be a sequence of numbers, got int"]),
        (
            [0, 0, 0, 0, 1, 1, 1],
            4,
            3,
            ValueError,
            ["knot 0.0 is repeated 4 times", "<= order = 3"],
        ),
        (
            [0, 1, 1, 2],
            2,
            2,
            ValueError,
            ["empty parameter range", "knots[1] = 1.0", "knots[2] = 1.0"],
        ),
        (W, 4, 0, ValueError, ["order = 0", "order >= 1"]),
        (W, 4, -2, ValueError, ["order = -2"]),
        (
            W + [1, 1],
            4,
            5,
            ValueError,
            ["order = 5 is larger than the number of control points n_ctrl = 4"],
        ),
        (W, 4, 3.0, TypeError, ["order = 3.0 (float) is not an integer"]),
        (W, 4, True, TypeError, ["order = True is a bool"]),
        (W, 0, 3, ValueError, ["n_ctrl = 0"]),
    ],
)
def test_bad_knots(knots, n_ctrl, order, exc_type, fragments):
    snapshot = copy.deepcopy(knots)
    refused(lambda: validate_knots(knots, n_ctrl, order), exc_type, *fragments)
    assert repr(knots) == repr(snapshot)  # the caller's knots are untouched


BAD_REQUESTS = [
    ((4, 0), ValueError, ["order = 0"]),
    (
        (4, 5),
        ValueError,
        ["order = 5 is larger than the number of control points n_ctrl = 4"],
    ),
    ((0, 1), ValueError, ["n_ctrl = 0"]),
    ((4.0, 3), TypeError, ["n_ctrl = 4.0 (float) is not an integer"]),
    ((4, 3, (1, 0)), ValueError, ["domain = (1.0, 0.0)", "start < end"]),
    ((4, 3, (0, 0)), ValueError, ["domain = (0.0, 0.0)"]),
    ((4, 3, (0, np.inf)), ValueError, ["domain[1] = inf is not finite"]),
    ((4, 3, 5), TypeError, ["domain must be a pair", "got 5"]),
    ((4, 3, ("a", 1)), TypeError, ["domain[0] = 'a' is not a real number"]),
]


@pytest.mark.parametrize("args, exc_type, fragments", BAD_REQUESTS)
def test_bad_knot_vector_requests(args, exc_type, fragments):
    refused(lambda: clamped_knots(*args), exc_type, *fragments)


@pytest.mark.parametrize(
    "args, exc_type, fragments", [BAD_REQUESTS[1], BAD_REQUESTS[6]]
)
def test_uniform_knots_goes_through_the_same_checks(args, exc_type, fragments):
    # one order and one domain: the checks uniform_knots shares with clamped_knots
    refused(lambda: uniform_knots(*args), exc_type, *fragments)


def test_validate_order_messages():
    refused(
        lambda: validate_order(5, 4),
        ValueError,
        "order = 5 is larger than the number of control points n_ctrl = 4",
    )
    refused(lambda: validate_order(0, 4, name="order_w"), ValueError, "order_w = 0")


# -- parameters and derivatives ------------------------------------------------------------
@pytest.mark.parametrize(
    "params, exc_type, fragments",
    [
        (
            [0.5, 1.5],
            ValueError,
            ["params[1] = 1.5 is outside the parameter range [0.0, 1.0]"],
        ),
        ([-0.5], ValueError, ["params[0] = -0.5 is outside"]),
        (
            [1.0000000000000002],
            ValueError,
            ["params[0] = 1.0000000000000002 is outside"],
        ),
        ([0.2, np.nan], ValueError, ["params[1] = nan"]),
        ([np.inf], ValueError, ["params[0] = inf"]),
        ("0.5", TypeError, ["params must be real numbers"]),
        (["a"], TypeError, ["params[0] = 'a' is not a real number"]),
        ([None], TypeError, ["params[0] = None is not a real number"]),
        ([True, False], TypeError, ["params", "bool"]),
        ([[0.5]], ValueError, ["params must be one-dimensional", "(1, 1)"]),
    ],
)
def test_bad_params(params, exc_type, fragments):
    refused(lambda: basis_matrix(params, W, 3), exc_type, *fragments)


@pytest.mark.parametrize(
    "derivative, exc_type, fragments",
    [
        (
            3,
            ValueError,
            ["derivative = 3", "0 <= derivative <= degree = order - 1 = 2"],
        ),
        (-1, ValueError, ["derivative = -1"]),
        (1.0, TypeError, ["derivative = 1.0 (float) is not an integer"]),
        (True, TypeError, ["derivative = True is a bool"]),
    ],
)
def test_bad_derivative_order(derivative, exc_type, fragments):
    refused(
        lambda: basis_matrix([0.5], W, 3, derivative=derivative), exc_type, *fragments
    )


@pytest.mark.parametrize(
    "knots, order, exc_type, fragments",
    [
        (W, 0, ValueError, ["order = 0"]),
        (
            W,
            4,
            ValueError,
            ["order = 4 is larger than the number of control points n_ctrl = 3"],
        ),
        (
            W,
            7,
            ValueError,
            ["7 knots cannot carry a basis of order 7", "at least order + 1 = 8 knots"],
        ),
        (W, 3.0, TypeError, ["order = 3.0 (float) is not an integer"]),
        ([0, 0, 0, 0.7, 0.5, 1, 1], 3, ValueError, ["knots[4] = 0.5 < knots[3] = 0.7"]),
    ],
)
def test_bad_basis_request(knots, order, exc_type, fragments):
    refused(lambda: basis_matrix([0.5], knots, order), exc_type, *fragments)


def test_bad_span_and_support_requests():
    refused(lambda: find_spans([2.0], W, 3), ValueError, "params[0] = 2.0 is outside")
    refused(lambda: support(W, 3, 4), NetIndexError, "i = 4", "0 <= i < 4")
    refused(lambda: support(W, 3, -1), NetIndexError, "i = -1")
    refused(lambda: support(W, 3, 1.0), TypeError, "i = 1.0", "not an integer index")
    refused(lambda: support(W, 3, True), TypeError, "i = True", "bool")


# -- the surface --------------------------------------------------------------------------
@pytest.fixture
def net():
    return simple_net(4, 4)


@pytest.mark.parametrize(
    "kwargs, exc_type, fragments",
    [
        ({"order_u": 0}, ValueError, ["order_u = 0", "1 <= order_u <= 4"]),
        ({"order_w": 5}, ValueError, ["order_w = 5", "1 <= order_w <= 4"]),
        ({"order_u": 4.0}, TypeError, ["order_u = 4.0 (float) is not an integer"]),
        ({"order_w": True}, TypeError, ["order_w = True is a bool"]),
        (
            {"knots_u": [0, 0, 0, 1, 1, 1]},
            ValueError,
            ["knots_u", "expected n_ctrl + order = 4 + 4 = 8 knots, got 6"],
        ),
        (
            {"knots_w": [0, 0, 0, 0.7, 0.5, 1, 1]},
            ValueError,
            ["knots_w[4] = 0.5 < knots_w[3] = 0.7"],
        ),
        ({"knots_w": [0, 0, 0, np.nan, 1, 1, 1]}, ValueError, ["knots_w[3] = nan"]),
        ({"knots_w": [0, 0, 0, "a", 1, 1, 1]}, TypeError, ["knots_w[3] = 'a'"]),
        (
            {"knots_w": "bezier"},
            ValueError,
            ["knots_w = 'bezier'", "'clamped', 'uniform'"],
        ),
        (
            {"weights": np.ones((4, 4)) * [1, 1, 0, 1]},
            ValueError,
            ["weights[0, 2] = 0.0", "finite weight > 0"],
        ),
        (
            {"weights": np.ones((4, 4)) * [1, 1, 1, -2]},
            ValueError,
            ["weights[0, 3] = -2.0"],
        ),
        (
            {"weights": np.where(np.eye(4) > 0, np.nan, 1.0)},
            ValueError,
            ["weights[0, 0] = nan"],
        ),
        (
            {"weights": np.where(np.eye(4)[::-1] > 0, np.inf, 1.0)},
            ValueError,
            ["weights[0, 3] = inf"],
        ),
        (
            {"weights": np.ones((4, 3))},
            ValueError,
            ["weights has shape (4, 3), expected (4, 4)"],
        ),
        (
            {"weights": np.ones(16)},
            ValueError,
            ["weights must be two-dimensional", "(16,)"],
        ),
        ({"weights": 2.0}, ValueError, ["weights must be two-dimensional"]),
        (
            {"weights": [[1, 1, 1, 1], [1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 1]]},
            ValueError,
            ["weights is ragged"],
        ),
        (
            {"weights": np.ones((4, 4), dtype=bool)},
            TypeError,
            ["weights[0, 0]", "is not a real number"],
        ),
        (
            {"weights": [[1, 1, 1, 1]] * 3 + [[1, "2", 1, 1]]},
            TypeError,
            ["weights[3, 1] = '2'"],
        ),
    ],
)
def test_bad_surface_definition(net, kwargs, exc_type, fragments):
    before = ControlNet.from_json(net.to_json())
    args = {"order_u": 4, "order_w": 3} | kwargs
    refused(lambda: NBSplineSurface(net, **args), exc_type, *fragments)
    assert net == before


def test_bad_net_type():
    refused(
        lambda: NBSplineSurface({"x": 1}, 2, 2),
        TypeError,
        "net must be a ControlNet, got dict",
    )


@pytest.mark.parametrize(
    "call, exc_type, fragments",
    [
        (
            lambda s: s.evaluate([0.5], [1.5]),
            ValueError,
            ["w[0] = 1.5 is outside the parameter range"],
        ),
        (
            lambda s: s.evaluate([0.1, -1.5], [0.5]),
            ValueError,
            ["u[1] = -1.5 is outside the parameter range"],
        ),
        (lambda s: s.evaluate([np.nan], [0.5]), ValueError, ["u[0] = nan"]),
        (
            lambda s: s.evaluate(["a"], [0.5]),
            TypeError,
            ["u[0] = 'a' is not a real number"],
        ),
        (
            lambda s: s.evaluate([0.5], [[0.5]]),
            ValueError,
            ["w must be one-dimensional"],
        ),
        (lambda s: s.evaluate([0.5], [0.5], du=4), ValueError, ["du = 4", "3"]),
        (lambda s: s.evaluate([0.5], [0.5], dw=3), ValueError, ["dw = 3", "2"]),
        (lambda s: s.evaluate([0.5], [0.5], dw=-1), ValueError, ["dw = -1"]),
        (lambda s: s.evaluate([0.5], [0.5], du=0.5), TypeError, ["du = 0.5"]),
        (lambda s: s.evaluate([0.5], [0.5], du=True), TypeError, ["du = True"]),
        (
            lambda s: s.evaluate_at([0.5, 0.2], [0.5]),
            ValueError,
            ["same length", "2 and 1"],
        ),
        (lambda s: s.evaluate_at([0.5], [2.0]), ValueError, ["w[0] = 2.0 is outside"]),
        (lambda s: s.matrix_form([0.5], [0.5], "T"), ValueError, ["field = 'T'"]),
        (lambda s: s.matrix_form([0.5], [7.0], "truth"), ValueError, ["w[0] = 7.0"]),
        (lambda s: s.influence(4, 0), NetIndexError, ["i = 4"]),
        (lambda s: s.influence(0, 4), NetIndexError, ["j = 4"]),
    ],
)
def test_bad_evaluation(net, call, exc_type, fragments):
    surface = NBSplineSurface(net, 4, 3)
    refused(lambda: call(surface), exc_type, *fragments)


def test_rational_surface_has_no_derivatives(net):
    surface = NBSplineSurface(net, 4, 3, weights=np.arange(1, 17).reshape(4, 4))
    refused(
        lambda: surface.evaluate([0.5], [0.5], du=1),
        ValueError,
        "derivatives of a rational",
        "weights=None",
    )


# -- the symbolic module ------------------------------------------------------------------
def test_bad_symbolic_input():
    sympy = pytest.importorskip("sympy")
    from nblib.symbolic import exact_knots, surface_polynomials, to_rational

    refused(
        lambda: to_rational(True), TypeError, "value = True is not a real number (bool)"
    )
    refused(lambda: to_rational("0.5", "knots[2]"), TypeError, "knots[2] = '0.5'")
    refused(lambda: to_rational(float("inf")), ValueError, "value = inf is not finite")
    refused(lambda: to_rational(float("nan"), "P[1, 2]"), ValueError, "P[1, 2] = nan")
    refused(
        lambda: exact_knots([0, 0, 0, 0.7, 0.5, 1, 1], 3),
        ValueError,
        "knots[4] = 0.5 < knots[3] = 0.7",
    )
    refused(
        lambda: exact_knots([0, 0, 0, "a", 1, 1, 1], 3), TypeError, "knots[3] = 'a'"
    )
    surface = NBSplineSurface(simple_net(), 4, 3)
    u, w = sympy.symbols("u w")
    refused(
        lambda: surface_polynomials(surface, "T", u, w), ValueError, "membership = 'T'"
    )
