"""Hostile input, systematically: each category with several inputs, one clear error or a correct result.

The categories follow issue 10: real-number arguments, indices, integer
arguments, membership orders, knot vectors, tuple text, JSON, CSV, big
integers, overflow from finite input, immutability, sizes that would
exhaust memory.  Every refusal must be exactly one exception type (TypeError,
ValueError, or NetIndexError for an index outside its range), with a message
naming the argument (and the position of the first bad entry) and the value;
nothing the caller passed in or already holds may change.  Expected values
of the cases that must *compute* come from mathematics (scale invariance of
the rational quotient, linearity of the surface in its control values,
exact powers of two), not from the code under test.

The generic checks themselves (nblib._checks) meet every category of bad
value in test_checks.py; here each entry point gets one bad value per kind of
check it makes (the values rotate through the categories), to show that it
goes through the layer and that the message names the caller's argument.
"""

import copy
import json
import operator
import pickle
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
from conftest import refused

import nblib
from nblib import (
    ControlNet,
    NBSplineSurface,
    NeutrosophicPoint,
    basis_matrix,
    clamped_knots,
    find_spans,
    greville,
    nonzero_basis,
    paper_example,
    parameter_range,
    score,
    support,
    uniform_knots,
    validate_knots,
)
from nblib._checks import NetIndexError
from nblib.knots import validate_knots_for_order

W = [0, 0, 0, 0.5, 1, 1, 1]  # order 3, four functions
FIELDS = ("x", "y", "truth", "indeterminacy", "falsity")


def refused_change(call, *fragments):
    """An AttributeError (FrozenInstanceError is one) saying the object is immutable."""
    with pytest.raises(AttributeError) as info:
        call()
    message = str(info.value)
    for fragment in ("immutable", *fragments):
        assert fragment in message, f"{fragment!r} not in {message!r}"


@pytest.fixture(scope="module")
def surface():
    return NBSplineSurface(paper_example(), order_u=4, order_w=3)


def grid_lists(value=0.5, at=None, entry=None):
    rows = [[value] * 4 for _ in range(4)]
    if at is not None:
        rows[at[0]][at[1]] = entry
    return rows


# -- 1. real-number arguments: nothing is coerced --------------------------------------------------
NOT_REAL = [
    (True, "True"),
    (np.True_, "True"),
    (1 + 0j, "(1+0j)"),
    (np.complex128(0.5), "0.5"),
    ("0.5", "'0.5'"),
    (b"0.5", "b'0.5'"),
    (None, "None"),
    (Decimal("0.5"), "Decimal('0.5')"),
    (object(), "object"),
]


REAL_CALLS = [
    ("u", lambda s, v: s.evaluate([0.1, v], [0.5]), "u[1] = "),
    ("w", lambda s, v: s.evaluate_at([0.5, 0.5], [0.2, v]), "w[1] = "),
    ("params", lambda s, v: basis_matrix([0.0, 0.2, v], W, 3), "params[2] = "),
    (
        "knots",
        lambda s, v: validate_knots([0, 0, 0, v, 1, 1, 1], 4, 3),
        "knots[3] = ",
    ),
    (
        "knots_w",
        lambda s, v: NBSplineSurface(
            paper_example(), 4, 3, knots_w=[0, 0, 0, v, 1, 1, 1]
        ),
        "knots_w[3] = ",
    ),
    ("domain", lambda s, v: clamped_knots(4, 3, (0.0, v)), "domain[1] = "),
    (
        "membership",
        lambda s, v: paper_example().replace("truth", 1, 2, v),
        "truth[1, 2] = ",
    ),
    (
        "coordinate",
        lambda s, v: paper_example().replace("y", 0, 3, v),
        "y[0, 3] = ",
    ),
    ("point", lambda s, v: NeutrosophicPoint(0.0, v, 0.5, 0.5, 0.5), "y = "),
    (
        "net entry",
        lambda s, v: ControlNet(
            *(
                grid_lists(0.5, (2, 1), v) if f == "falsity" else grid_lists()
                for f in FIELDS
            )
        ),
        "falsity[2, 1] = ",
    ),
    (
        "weights",
        lambda s, v: NBSplineSurface(
            paper_example(), 4, 3, weights=grid_lists(1.0, (3, 0), v)
        ),
        "weights[3, 0] = ",
    ),
    ("score", lambda s, v: score([0.5, v], 0.1, 0.2), "truth[1] = "),
]


@pytest.mark.parametrize(
    "where, call, fragment, value, shown",
    [(*entry, *NOT_REAL[k % len(NOT_REAL)]) for k, entry in enumerate(REAL_CALLS)],
    ids=[entry[0] for entry in REAL_CALLS],
)
def test_real_arguments_refuse_non_reals(surface, where, call, fragment, value, shown):
    # one non-real per entry point, rotating through the categories (all of them: test_checks)
    message = refused(
        lambda: call(surface, value), TypeError, fragment, "is not a real number"
    )
    assert shown in message


@pytest.mark.parametrize(
    "value", [Fraction(1, 2), np.float32(0.5), np.int8(0), 0, 1, np.float64(0.25)]
)
def test_real_arguments_accept_every_real_type(surface, value):
    float_value = float(value)
    g = surface.evaluate([value], [value])
    assert g.truth.shape == (1, 1)
    assert (
        float(paper_example().replace("truth", 1, 2, value).truth[1, 2]) == float_value
    )


# -- 2. indices: bools and floats are not indices; out of range is NetIndexError -------------------
INDEX_CALLS = [
    ("i", lambda s, v: s.net.point(v, 0)),
    ("j", lambda s, v: s.net.point(0, v)),
    ("i", lambda s, v: s.net.replace("truth", v, 0, 0.5)),
    ("j", lambda s, v: s.net.replace("truth", 0, v, 0.5)),
    ("i", lambda s, v: s.influence(v, 0)),
    ("j", lambda s, v: s.influence(0, v)),
    ("i", lambda s, v: support(W, 3, v)),
]


NOT_INDEX = [True, 1.0, np.float64(2.0), "1", None, Fraction(1, 1), 1.5]
OUTSIDE = [4, -1, 10**100, -(10**100)]


@pytest.mark.parametrize(
    "name, call, value",
    [(*c, NOT_INDEX[k % len(NOT_INDEX)]) for k, c in enumerate(INDEX_CALLS)],
)
def test_indices_refuse_bools_and_non_integers(surface, name, call, value):
    refused(lambda: call(surface, value), TypeError, f"{name} = ", unchanged=[surface])


@pytest.mark.parametrize(
    "name, call, value",
    [(*c, OUTSIDE[k % len(OUTSIDE)]) for k, c in enumerate(INDEX_CALLS)],
)
def test_indices_outside_the_range(surface, name, call, value):
    refused(lambda: call(surface, value), NetIndexError, str(value), f"0 <= {name} < 4")


@pytest.mark.parametrize("value", [np.int64(1), np.uint8(2), 3])
def test_numpy_integers_are_indices(surface, value):
    assert surface.net.point(value, value).x == float(
        surface.net.x[int(value), int(value)]
    )


# -- 3. integer arguments: orders, derivatives, counts ---------------------------------------------
INTEGER_CALLS = [
    ("order", lambda v: basis_matrix([0.5], W, v)),
    ("order", lambda v: find_spans([0.5], W, v)),
    ("order", lambda v: parameter_range(W, v)),
    ("order", lambda v: greville(W, v)),
    ("order", lambda v: clamped_knots(4, v)),
    ("n_ctrl", lambda v: uniform_knots(v, 2)),
    ("derivative", lambda v: basis_matrix([0.5], W, 3, v)),
    ("order_u", lambda v: NBSplineSurface(paper_example(), v, 3)),
    (
        "dw",
        lambda v: NBSplineSurface(paper_example(), 4, 3).evaluate([0.5], [0.5], dw=v),
    ),
    ("n_u", lambda v: NBSplineSurface(paper_example(), 4, 3).params(v)),
    (
        "samples",
        lambda v: nblib.rank_regions(
            NBSplineSurface(paper_example(), 4, 3), 2, samples=v
        ),
    ),
]


NOT_INTEGER = [3.0, True, "3", None, 3 + 0j, Fraction(3, 1), [3]]


@pytest.mark.parametrize(
    "name, call, value",
    [(*c, NOT_INTEGER[k % len(NOT_INTEGER)]) for k, c in enumerate(INTEGER_CALLS)],
    ids=[f"{c[0]}-{k}" for k, c in enumerate(INTEGER_CALLS)],
)
def test_integer_arguments_refuse_non_integers(name, call, value):
    refused(lambda: call(value), TypeError, f"{name} = ")


@pytest.mark.parametrize(
    "call, fragments",
    [
        (lambda: clamped_knots(4, 0), ["order = 0", "order >= 1"]),
        (
            lambda: clamped_knots(4, 10**30),
            ["order = 1000000000000000000000000000000", "n_ctrl = 4"],
        ),
        (lambda: basis_matrix([0.5], W, 3, -1), ["derivative = -1"]),
        (
            lambda: basis_matrix([0.5], W, 3, 3),
            ["derivative = 3", "degree = order - 1 = 2"],
        ),
        (lambda: parameter_range(W, 7), ["7 knots cannot carry a basis of order 7"]),
        (lambda: greville(W, 0), ["order = 0"]),
        (
            lambda: find_spans([0.5], [0, 1], 5),
            ["2 knots cannot carry a basis of order 5"],
        ),
    ],
)
def test_integer_arguments_out_of_range(call, fragments):
    refused(call, ValueError, *fragments)


# -- 4. membership orders: only ordered, complete statements ----------------------------------------
TUPLE_ROW = [["<(-16, 16); 0.4, 0.7, 0.2>"]]


@pytest.mark.parametrize(
    "order",
    [
        {"T", "F", "I"},
        frozenset("TFI"),
        {"T": 0, "F": 1, "I": 2},
        {"T": 0, "F": 1, "I": 2}.keys(),
        {0: "T", 1: "F", 2: "I"}.values(),
        None,
        123,
        (c for c in "TFI"),
        np.array(["T", "F", "I"]),
        ["T", "F", 1],
    ],
    ids=[
        "set",
        "frozenset",
        "dict",
        "dict_keys",
        "dict_values",
        "None",
        "int",
        "generator",
        "ndarray",
        "non-str",
    ],
)
def test_unordered_or_wrongly_typed_orders(order):
    refused(lambda: ControlNet.from_tuples(TUPLE_ROW, order=order), TypeError, "order")


@pytest.mark.parametrize(
    "order", ["TF", "TFII", "TFX", "", "T F I F", ("truth", "falsity"), ["t", "f", "f"]]
)
def test_incomplete_orders(order):
    refused(
        lambda: ControlNet.from_tuples(TUPLE_ROW, order=order),
        ValueError,
        "order = ",
        "permutation of T, I, F",
    )


@pytest.mark.parametrize(
    "order",
    [
        "TFI",
        "T, F, I",
        "<T,F,I>",
        ["T", "F", "I"],
        ("truth", "falsity", "indeterminacy"),
    ],
)
def test_every_stated_order_gives_the_same_net(order):
    net = ControlNet.from_tuples(TUPLE_ROW, order=order)
    assert (
        float(net.truth[0, 0]),
        float(net.falsity[0, 0]),
        float(net.indeterminacy[0, 0]),
    ) == (0.4, 0.7, 0.2)


# -- 5. knot vectors and the functions that read them ----------------------------------------------
BAD_KNOTS = [
    (None, TypeError, ["knots must be a sequence of numbers, got NoneType"]),
    ("0011", TypeError, ["got str"]),
    (3, TypeError, ["got int"]),
    ({0, 1}, TypeError, ["ordered sequence", "set"]),
    ([[0, 0], [1, 1], 2, 3, 4], ValueError, ["one-dimensional", "knots[0]"]),
    (np.zeros((3, 3)), ValueError, ["one-dimensional", "(3, 3)"]),
    ([0, 0, 0, 0.7, 0.5, 1, 1], ValueError, ["knots[4] = 0.5 < knots[3] = 0.7"]),
    ([0, 0, 0, np.nan, 1, 1, 1], ValueError, ["knots[3] = nan is not finite"]),
    ([0, 0, 0, np.inf, 1, 1, 1], ValueError, ["knots[3] = inf is not finite"]),
    ([0, 0, 0, 0, 1, 1, 1], ValueError, ["knot 0.0 is repeated 4 times"]),
    ([0, 0, 1], ValueError, ["3 knots cannot carry a basis of order 3"]),
    ([0.5] * 7, ValueError, ["repeated 7 times"]),
]
KNOT_CALLS = [
    ("basis_matrix", lambda kn: basis_matrix([0.5], kn, 3)),
    ("find_spans", lambda kn: find_spans([0.5], kn, 3)),
    ("nonzero_basis", lambda kn: nonzero_basis([0.5], kn, 3)),
    ("parameter_range", lambda kn: parameter_range(kn, 3)),
    ("greville", lambda kn: greville(kn, 3)),
    ("support", lambda kn: support(kn, 3, 0)),
]


@pytest.mark.parametrize("knots, exc, fragments", BAD_KNOTS)
def test_the_knot_rule_refuses_every_kind_of_bad_vector(knots, exc, fragments):
    # the one rule every reader of a knot vector goes through (nblib.knots)
    refused(lambda: validate_knots_for_order(knots, 3), exc, *fragments)


@pytest.mark.parametrize(
    "call, knots, exc, fragments",
    [(c[1], *BAD_KNOTS[(3 * k) % len(BAD_KNOTS)]) for k, c in enumerate(KNOT_CALLS)],
    ids=[c[0] for c in KNOT_CALLS],
)
def test_invalid_knot_vectors_everywhere(call, knots, exc, fragments):
    # one bad vector per reader, each a different kind
    refused(lambda: call(knots), exc, *fragments)


@pytest.mark.parametrize(
    "knots, order, fragment",
    [
        (
            [0, 0, 0, 1e-310, 1, 1, 1],
            3,
            "knots[3] - knots[2] = 1e-310 is a subnormal knot span",
        ),
        ([0, 0, 0, 5e-324, 1, 1, 1], 3, "subnormal knot span"),
        (
            [0, 0, 1e-320, 1, 1],
            2,
            "knots[2] - knots[1] = 1e-320 is a subnormal knot span",
        ),
        ([-1e308, -1e308, 1e308, 1e308], 2, "wider than the largest float"),
        ([-1.5e308, -1, 1, 1.5e308], 2, "wider than the largest float"),
    ],
)
def test_knot_vectors_a_float_cannot_carry(knots, order, fragment):
    refused(
        lambda: validate_knots(knots, len(knots) - order, order), ValueError, fragment
    )


# -- 6. tuple text: every slot present, nothing shifted ---------------------------------------------
@pytest.mark.parametrize(
    "text, fragments",
    [
        ("<(0, 0); 0.1,, 0.2, 0.3>", ["slot 2", "empty"]),
        ("<(0, 0); 0.1, 0.2, 0.3,>", ["slot 4", "empty"]),
        ("<(0, 0); , 0.2, 0.3>", ["slot 1", "empty"]),
        ("<(0, 0); 0.1, 0.2>", ["2 membership values"]),
        ("<(0, 0); 0.1, 0.2, 0.3, 0.4>", ["4 membership values"]),
        ("<(0, 0); 0.1, abc, 0.3>", ["'abc' is not a number"]),
        ("<(0, 0; 0.1, 0.2, 0.3>", ["is not of the form"]),
        ("<(0, (0)); 0.1, 0.2, 0.3>", ["is not of the form"]),
        ("<(0, 0); 0.1, " + "9" * 5000 + ", 0.3>", ["too long"]),
        ("<(0, 0); 0.1, nan, 0.3>", ["nan is not finite"]),
        ("<(0, 0); 0.1, 1e400, 0.3>", ["inf is not finite"]),
        ("<(0, 0); 0.1, 0.2, 1.5>", ["1.5 is outside [0, 1]"]),
    ],
)
def test_bad_tuple_text(text, fragments):
    refused(
        lambda: ControlNet.from_tuples([[text]], order="TFI"), ValueError, *fragments
    )


@pytest.mark.parametrize(
    "rows, exc, fragment",
    [
        ("<(0, 0); 0.1, 0.2, 0.3>", TypeError, "rows must be a nested sequence"),
        (None, TypeError, "rows must be a nested sequence"),
        ([], ValueError, "rows is empty"),
        ([None], TypeError, "rows[0] = None"),
        (
            [[((0, 0), 0.1, 0.2, 0.3)], [((0, 0), 0.1, 0.2, True)]],
            TypeError,
            "P[1, 0].indeterminacy = True",
        ),
        ([[((0, 0), 0.1, 0.2, 10**400)]], ValueError, "too large for a float"),
        ([[((0, 0, 0), 0.1, 0.2, 0.3)]], ValueError, "expected a pair (x, y)"),
    ],
)
def test_bad_tuple_rows(rows, exc, fragment):
    refused(lambda: ControlNet.from_tuples(rows, order="TFI"), exc, fragment)


# -- 7. JSON -----------------------------------------------------------------------------------
GOOD_JSON = paper_example().to_json()


def json_with(**changes):
    doc = json.loads(GOOD_JSON)
    doc.update(changes)
    return json.dumps(doc)


@pytest.mark.parametrize(
    "text, exc, fragments",
    [
        ("[" * 100_000 + "]" * 100_000, ValueError, ["nested too deeply"]),
        (
            json_with(x=json.loads("[" * 50 + "0" + "]" * 50)),
            ValueError,
            ["x is nested", "levels deep"],
        ),
        (
            GOOD_JSON.replace('"version": 1', '"version": 1, "version": 1'),
            ValueError,
            ["repeats the keys ['version']"],
        ),
        (
            GOOD_JSON.replace('"truth": [', '"truth": [], "truth": [', 1),
            ValueError,
            ["repeats the keys ['truth']"],
        ),
        (json_with(version=2), ValueError, ["version = 2", "reads version 1"]),
        (json_with(version=True), ValueError, ["version = True"]),
        (json_with(version="1"), ValueError, ["version = '1'"]),
        (json_with(weights=[[1]]), ValueError, ["unknown keys ['weights']"]),
        (
            json_with(provenance=[1, 2]),
            TypeError,
            ["provenance must be a mapping", "list"],
        ),
        (
            json_with(provenance="printed"),
            TypeError,
            ["provenance must be a mapping", "str"],
        ),
        (json_with(format="other"), ValueError, ["not an nblib.ControlNet document"]),
        (json_with(shape=[3, 3]), ValueError, ["shape [3, 3]"]),
        (
            json_with(truth=[[10**400] * 4] * 4),
            ValueError,
            ["truth[0, 0]", "too large for a float"],
        ),
        (
            json_with(truth=[["0.5"] * 4] * 4),
            TypeError,
            ["truth[0, 0] = '0.5' is not a real number"],
        ),
        (
            json_with(falsity=[[True] * 4] * 4),
            TypeError,
            ["falsity[0, 0] = True is not a real number"],
        ),
        (GOOD_JSON.replace("0.4", "NaN", 1), ValueError, ["is not finite"]),
        ("[1, 2]", ValueError, ["not an nblib.ControlNet document"]),
        ("{", ValueError, ["not valid JSON"]),
        ("", ValueError, ["not valid JSON"]),
    ],
)
def test_bad_json(text, exc, fragments):
    refused(lambda: ControlNet.from_json(text), exc, *fragments)


@pytest.mark.parametrize("text", [42, None, ["{}"]])
def test_json_text_must_be_text(text):
    refused(lambda: ControlNet.from_json(text), TypeError, "text must be a str")


@pytest.mark.parametrize(
    "text",
    [
        "\ufeff" + GOOD_JSON,
        GOOD_JSON.encode("utf-8"),
        b"\xef\xbb\xbf" + GOOD_JSON.encode("utf-8"),
    ],
)
def test_json_with_a_byte_order_mark_or_as_bytes_is_read(text):
    assert ControlNet.from_json(text) == paper_example()


# -- 8. CSV ------------------------------------------------------------------------------------
GOOD_CSV = paper_example().to_csv()
HEADER = GOOD_CSV.splitlines()[0]


@pytest.mark.parametrize(
    "text, fragments",
    [
        (
            GOOD_CSV.replace("0.4", "9" * 200_000, 1),
            ["CSV line", "field larger than field limit"],
        ),
        (GOOD_CSV.replace("0.4", "0.4" + "9" * 5000, 1), ["too long for a number"]),
        (GOOD_CSV.replace("0.4", '"0.4', 1), ["CSV line"]),
        (GOOD_CSV.replace("0.4", "0.\x004", 1), ["CSV line"]),
        (HEADER + ",x\n", ["repeats the columns ['x']"]),
        (
            GOOD_CSV.replace("printed\n", "printed,extra\n", 1),
            ["more cells than the header"],
        ),
        (
            GOOD_CSV.replace(",printed\n", "\n", 1),
            ["CSV line 2 has fewer cells than the header"],
        ),
        (GOOD_CSV.replace("\n0,0,", "\nzero,0,", 1), ["i = 'zero'"]),
        (GOOD_CSV.replace("\n0,0,", "\n-1,0,", 1), ["exactly once"]),
        (GOOD_CSV.replace("\n0,1,", "\n0,0,", 1), ["exactly once"]),
        (
            GOOD_CSV.replace("\n0,0,", "\n" + "9" * 5000 + ",0,", 1),
            ["are not integers"],
        ),
        (HEADER.replace("i,j", "i,j,colour") + "\n", ["unknown columns ['colour']"]),
        (
            HEADER.split(",y_source")[0] + "\n0,0,0,0,0.5,0.5,0.5,printed\n",
            ["provenance columns ['x_source']"],
        ),
        ("", ["CSV lacks the columns"]),
        (HEADER + "\n", ["header but no points"]),
        (GOOD_CSV.replace("0.4", "1e400", 1), ["is not finite"]),
        (GOOD_CSV.replace("0.4", " ", 1), ["the value is empty"]),
    ],
)
def test_bad_csv(text, fragments):
    refused(lambda: ControlNet.from_csv(text), ValueError, *fragments)


@pytest.mark.parametrize(
    "text",
    [
        "\ufeff" + GOOD_CSV,
        GOOD_CSV.replace("\n", "\r\n"),
        ("\ufeff" + GOOD_CSV).encode("utf-8"),
    ],
    ids=["bom", "crlf", "bom-bytes"],
)
def test_csv_as_spreadsheets_write_it_is_read(text):
    assert ControlNet.from_csv(text) == paper_example()


# -- 9. big integers -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    "call, exc, fragment",
    [
        (
            lambda: paper_example().replace("x", 0, 0, 10**400),
            ValueError,
            "x[0, 0] = 1000",
        ),
        (
            lambda: paper_example().replace("truth", 0, 0, 10**400),
            ValueError,
            "truth[0, 0] = 1000",
        ),
        (lambda: basis_matrix([10**400], W, 3), ValueError, "params[0] = 1000"),
        (
            lambda: validate_knots([0, 0, 0, 1, 10**400, 10**400, 10**400], 4, 3),
            ValueError,
            "knots[4] = 1000",
        ),
        (lambda: clamped_knots(4, 3, (0, 10**400)), ValueError, "domain[1] = 1000"),
        (lambda: NeutrosophicPoint(-(10**400), 0, 0, 0, 0), ValueError, "x = -1000"),
        (lambda: score(10**400, 0, 0), ValueError, "truth = 1000"),
    ],
)
def test_integers_too_large_for_a_float(call, exc, fragment):
    message = refused(call, exc, fragment, "too large for a float")
    assert len(message) < 300  # the number is not printed in full


@pytest.mark.parametrize("value", [2**53 + 1, 10**300, -(10**300)])
def test_large_integers_that_fit_are_read_as_floats(value):
    assert paper_example().replace("x", 0, 0, value).x[0, 0] == float(value)


# -- 10. overflow from finite input ---------------------------------------------------------------
@pytest.mark.parametrize(
    "call, fragment",
    [
        (lambda: clamped_knots(4, 3, (-1e308, 1e308)), "wider than the largest float"),
        (lambda: uniform_knots(4, 3, (-1e308, 1e308)), "wider than the largest float"),
        (lambda: uniform_knots(4, 3, (0.0, 1e308)), "overflow the float range"),
        (lambda: clamped_knots(4, 3, (0.0, 1e-310)), "subnormal knot span"),
        (
            lambda: NBSplineSurface(
                paper_example(), 4, 3, weights=grid_lists(1.0, (1, 1), 1e-310)
            ),
            "cannot be evaluated",
        ),
        (
            lambda: NBSplineSurface(
                paper_example(), 4, 3, weights=grid_lists(1e300, (1, 1), 1e-10)
            ),
            "cannot be evaluated",
        ),
    ],
)
def test_overflow_refused_clearly(call, fragment):
    refused(call, ValueError, fragment)


@pytest.mark.parametrize("scale", [1e300, 1e308, 1.7e308, 1e-300])
def test_huge_and_tiny_weights_give_the_quotient_of_the_moderate_ones(scale):
    rng = np.random.default_rng(0)
    w = rng.uniform(0.5, 2.0, (4, 4))
    base = NBSplineSurface(
        paper_example(), 4, 3, weights=w / w.max()
    )  # the quotient is scale-free
    big = NBSplineSurface(paper_example(), 4, 3, weights=w / w.max() * scale)
    u, v = base.params(9)
    for f in FIELDS:
        expected = base.evaluate(u, v)[f]
        got = big.evaluate(u, v)[f]
        assert np.all(np.isfinite(got))
        np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(
            big.evaluate_at(u, v)[f], base.evaluate_at(u, v)[f], rtol=1e-13, atol=1e-13
        )
        np.testing.assert_allclose(
            big.matrix_form(u, v, f).value, expected, rtol=1e-13, atol=1e-13
        )


@pytest.mark.parametrize(
    "power", [1000, 1015, -1000]
)  # |x|, |y| <= 16 = 2^4: 2^1019 * 16 is finite
def test_huge_coordinates_scale_exactly(power):
    # S(2^p P) = 2^p S(P): multiplying by a power of two is exact while nothing overflows
    net = paper_example()
    big = ControlNet(
        net.x * 2.0**power,
        net.y * 2.0**power,
        net.truth,
        net.indeterminacy,
        net.falsity,
    )
    s, b = NBSplineSurface(net, 4, 3), NBSplineSurface(big, 4, 3)
    u, w = s.params(11)
    np.testing.assert_array_equal(b.evaluate(u, w).x, s.evaluate(u, w).x * 2.0**power)
    np.testing.assert_array_equal(
        b.evaluate_at(u, w).y, s.evaluate_at(u, w).y * 2.0**power
    )


def test_derivative_that_overflows_is_refused():
    net = paper_example()
    big = ControlNet(net.x * 1e307, net.y, net.truth, net.indeterminacy, net.falsity)
    s = NBSplineSurface(big, 4, 3)
    refused(
        lambda: s.evaluate([0.5], [0.5], du=2),
        ValueError,
        "x values overflow the float range",
    )


@pytest.mark.parametrize("width", [1e-310, 5e-320])
def test_fit_over_a_subnormal_box_is_refused(width):
    rng = np.random.default_rng(0)
    x = rng.uniform(0, 1, 50) * width
    y = rng.uniform(0, 1, 50)
    t = np.full(50, 0.5)
    refused(
        lambda: nblib.fit_surface(x, y, t, t, t, n_ctrl=3, order=2),
        ValueError,
        "x spans",
        "too small",
    )


@pytest.mark.parametrize("lo, hi", [(-1e308, 1e308), (-1.7e308, 0.5e308)])
def test_fit_over_a_box_wider_than_a_float_is_refused(lo, hi):
    rng = np.random.default_rng(0)
    y = rng.uniform(0, 1, 50)
    x = rng.uniform(0, 1, 50)
    x[0], x[1] = lo, hi
    t = np.full(50, 0.5)
    refused(
        lambda: nblib.fit_surface(y, x, t, t, t, n_ctrl=3, order=2),
        ValueError,
        "y spans",
        "too large",
    )


# -- 11. immutability ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def fitted():
    rng = np.random.default_rng(2)
    x, y = rng.uniform(0, 1, 200), rng.uniform(0, 1, 200)
    t = np.clip(x, 0, 1)
    return nblib.fit_surface(x, y, t, np.full(200, 0.3), 1 - t, n_ctrl=4, order=3)


@pytest.fixture(scope="module")
def interpolated():
    xs, ys = np.meshgrid([0.0, 1.0, 2.0], [0.0, 1.0, 2.0], indexing="ij")
    t = np.full((3, 3), 0.5)
    return nblib.interpolate_surface(ControlNet(xs, ys, t, t, t), 2, 2)


@pytest.mark.parametrize(
    "name", ["order_u", "knots_u", "weights", "net", "new_attribute", "_frozen"]
)
@pytest.mark.parametrize("which", ["surface", "fitted", "interpolated"])
def test_surfaces_refuse_attribute_changes(request, which, name):
    obj = request.getfixturevalue(which)
    before = repr(obj)
    refused_change(lambda: setattr(obj, name, 2), repr(name))
    refused_change(lambda: delattr(obj, name))
    assert repr(obj) == before


@pytest.mark.parametrize(
    "name", ["bbox", "smoothing", "rms", "residuals", "active", "n_points"]
)
def test_fitted_diagnostics_are_frozen(fitted, name):
    refused_change(
        lambda: setattr(fitted, name, None)
    )  # FrozenInstanceError, an AttributeError


@pytest.mark.parametrize(
    "mutate",
    [
        lambda f: operator.setitem(f.rms, "truth", 0.0),
        lambda f: operator.setitem(f.active, "truth", 9),
        lambda f: f.residuals["truth"].__setitem__(0, 9.0),
        lambda f: f.unconstrained["truth"].__setitem__((0, 0), 9.0),
        lambda f: f.knots_u.__setitem__(0, 9.0),
        lambda f: f.net.truth.__setitem__((0, 0), 0.0),
    ],
)
def test_fitted_containers_are_read_only(fitted, mutate):
    with pytest.raises((TypeError, ValueError)):
        mutate(fitted)


@pytest.mark.parametrize("which", ["valid", "violations", "params_u", "data"])
def test_interpolated_attributes_are_frozen(interpolated, which):
    refused_change(lambda: setattr(interpolated, which, None), repr(which))


def test_net_and_provenance_are_read_only():
    net = paper_example()
    with pytest.raises(AttributeError):
        net.truth = np.zeros((4, 4))
    with pytest.raises(ValueError):
        net.truth[0, 0] = 0.0
    with pytest.raises(TypeError):
        net.provenance["truth"] = None
    with pytest.raises(ValueError):
        net.provenance["truth"][0, 0] = "user"
    assert net == paper_example()


@pytest.mark.parametrize("which", ["surface", "fitted", "interpolated"])
def test_copies_and_pickles_stay_frozen(request, which):
    obj = request.getfixturevalue(which)
    for twin in (copy.deepcopy(obj), pickle.loads(pickle.dumps(obj)), copy.copy(obj)):
        assert repr(twin) == repr(obj)
        refused_change(lambda twin=twin: setattr(twin, "order_u", 1))
        with pytest.raises(ValueError):
            twin.knots_u[0] = 5.0
        u, w = obj.params(5)
        np.testing.assert_array_equal(
            twin.evaluate(u, w).truth, obj.evaluate(u, w).truth
        )
    net = pickle.loads(pickle.dumps(paper_example()))
    assert net == paper_example() and not net.truth.flags.writeable


def test_evaluation_results_are_frozen(surface):
    g = surface.evaluate([0.5], [0.5])
    p = surface.evaluate_at([0.5], [0.5])
    for result in (g, p):
        with pytest.raises(AttributeError):
            result.truth = None
        assert list(result) == list(FIELDS) and result["truth"] is result.truth


@pytest.mark.parametrize(
    "provenance, exc, fragment",
    [
        ("printed", TypeError, "provenance must be a mapping"),
        ([["printed"]], TypeError, "provenance must be a mapping"),
        (
            {f: np.full((4, 4), 1, dtype=object) for f in FIELDS},
            ValueError,
            "provenance['x'][0, 0] = 1",
        ),
        ({f: "printed" for f in FIELDS}, TypeError, "provenance['x'] is a string"),
    ],
)
def test_bad_provenance(provenance, exc, fragment):
    arrays = {f: np.full((4, 4), 0.5) for f in FIELDS}
    refused(lambda: ControlNet(**arrays, provenance=provenance), exc, fragment)


# -- 12. sizes that would only exhaust memory are refused before allocating ------------------------
@pytest.mark.parametrize(
    "call, fragment",
    [
        (lambda: clamped_knots(10**12, 3), "at most 10,000,000 control points"),
        (lambda: uniform_knots(10**9, 2), "at most 10,000,000 control points"),
        (
            lambda: NBSplineSurface(paper_example(), 4, 3).params(10**12),
            "n_u = 1000000000000",
        ),
        (
            lambda: nblib.rank_regions(NBSplineSurface(paper_example(), 4, 3), 10**5),
            "surface points",
        ),
        (
            lambda: nblib.interpolate_surface(
                paper_example(), 2, 2, samples_per_span=10**9
            ),
            "samples_per_span = 1000000000",
        ),
    ],
)
def test_sizes_that_would_exhaust_memory(call, fragment):
    refused(call, ValueError, fragment)


# -- 13. the caller's input is never changed --------------------------------------------------------
@pytest.mark.parametrize("bad", [1.5, -0.1, np.nan, "x", True])
def test_refused_input_is_left_as_it_was(bad):
    arrays = {f: grid_lists(0.5) for f in FIELDS}
    arrays["truth"][3][3] = bad
    arrays_np = {f: np.full((4, 4), 0.5) for f in FIELDS}
    snapshot = copy.deepcopy(arrays)
    with pytest.raises((TypeError, ValueError)):
        ControlNet(**arrays)
    assert repr(arrays) == repr(snapshot)
    net = ControlNet(**arrays_np)
    with pytest.raises((TypeError, ValueError)):
        net.replace("truth", 3, 3, bad)
    assert net == ControlNet(**arrays_np) and float(net.truth[3, 3]) == 0.5


# -- 14. objects of the wrong kind where a surface or a symbol is expected --------------------------
NOT_SURFACES = [None, paper_example(), "surface", {"truth": 1}]
SURFACE_CALLS = [
    ("score_surface", lambda s: nblib.score_surface(s, [0.5], [0.5])),
    ("rank_regions", lambda s: nblib.rank_regions(s, 2)),
    (
        "surface_polynomials",
        lambda s: nblib.surface_polynomials(
            s, "truth", *__import__("sympy").symbols("u w")
        ),
    ),
    ("rational_field", lambda s: nblib.rational_field(s, [[1.0]], [0.5], [0.5])),
    # a net's x array is not a net
    ("NBSplineSurface", lambda s: NBSplineSurface(getattr(s, "x", s), 2, 2)),
]


@pytest.mark.parametrize(
    "call, thing",
    [(c[1], NOT_SURFACES[k % len(NOT_SURFACES)]) for k, c in enumerate(SURFACE_CALLS)],
    ids=[c[0] for c in SURFACE_CALLS],
)
def test_a_surface_argument_must_be_a_surface(call, thing):
    refused(lambda: call(thing), TypeError, "must be a")


# -- 15. array-likes: masks are not values, dtypes must be real ------------------------------------
@pytest.mark.parametrize(
    "params, exc, fragment",
    [
        (
            np.ma.masked_array([0.5, 0.7], mask=[False, True]),
            ValueError,
            "params[1] is masked",
        ),
        (np.array(["2020-01-01"], dtype="datetime64[D]"), TypeError, "params[0] = "),
        (np.array([1], dtype="timedelta64[s]"), TypeError, "params[0] = "),
        (np.array([0.5 + 0j]), TypeError, "params[0] = (0.5+0j) is not a real number"),
        (np.array([b"0.5"]), TypeError, "params[0] = b'0.5' is not a real number"),
        (
            np.array([0.5, None], dtype=object),
            TypeError,
            "params[1] = None is not a real number",
        ),
        ((v for v in [0.5]), TypeError, "is not a real number (generator)"),
        ({0.5}, TypeError, "ordered sequence"),
        ({"u": 0.5}, TypeError, "ordered sequence"),
    ],
)
def test_array_likes_that_are_not_real_parameters(params, exc, fragment):
    refused(lambda: basis_matrix(params, W, 3), exc, fragment)


class _ArrayLike:
    """What pandas/xarray objects look like to numpy: an ``__array__`` method."""

    def __init__(self, values, dtype=None):
        self.values = np.asarray(values, dtype=dtype)

    def __array__(self, dtype=None, copy=None):
        return self.values if dtype is None else self.values.astype(dtype)


def test_array_likes_are_judged_by_their_dtype():
    expected = basis_matrix([0.0, 0.25, 1.0], W, 3)
    np.testing.assert_array_equal(
        basis_matrix(_ArrayLike([0.0, 0.25, 1.0]), W, 3), expected
    )
    refused(
        lambda: basis_matrix(_ArrayLike([True, False]), W, 3),
        TypeError,
        "params[0] = ",
        "(bool)",
    )
    refused(
        lambda: basis_matrix(_ArrayLike(["0.5"]), W, 3), TypeError, "params[0] = '0.5'"
    )
    assert basis_matrix(np.ma.masked_array([0.5, 0.7]), W, 3).shape == (
        2,
        4,
    )  # nothing masked


# -- 16. errors name the caller's argument, not an inner function's --------------------------------
@pytest.mark.parametrize(
    "call, fragment",
    [
        (
            lambda f: f.predict([0.5, 2.0], [0.5, 0.5]),
            "x[1] = 2.0 is outside the parameter range",
        ),
        (
            lambda f: f.predict([0.5, 0.5], [0.5, -1.0]),
            "y[1] = -1.0 is outside the parameter range",
        ),
        (
            lambda f: f.predict([0.5, True], [0.5, 0.5]),
            "x[1] = True is not a real number",
        ),
        (lambda f: f.evaluate([0.5, 2.0], [0.5]), "u[1] = 2.0 is outside"),
        (lambda f: f.basis([0.5], [np.nan]), "w[0] = nan is outside"),
        (lambda f: f.matrix_form([0.5], [0.5], "colour"), "field = 'colour'"),
    ],
)
def test_errors_name_the_argument_the_caller_gave(fitted, call, fragment):
    message = refused(
        lambda: call(fitted),
        ValueError if "real number" not in fragment else TypeError,
        fragment,
    )
    assert "params" not in message and "x or y" not in message


@pytest.mark.parametrize("scale", [1e300, 0.5e308, 2.0**-1000])
def test_interpolation_of_huge_or_tiny_coordinates_uses_the_same_parameters(scale):
    # chord-length parameters are ratios of lengths: scaling every coordinate leaves them unchanged
    xs, ys = np.meshgrid([0.0, 1.0, 3.0], [0.0, 2.0], indexing="ij")
    t = np.full((3, 2), 0.5)
    small = nblib.interpolate_surface(ControlNet(xs, ys, t, t, t), 2, 2)
    big = nblib.interpolate_surface(ControlNet(xs * scale, ys * scale, t, t, t), 2, 2)
    np.testing.assert_allclose(big.params_u, small.params_u, rtol=1e-15)
    np.testing.assert_allclose(big.params_w, small.params_w, rtol=1e-15)
    g = big.evaluate(*big.params(5))
    assert np.isfinite(g.x).all() and np.isfinite(g.y).all()


@pytest.mark.parametrize(
    "params, order, exc, fragment",
    [
        (["0.5", 1.0], 2, TypeError, "params[0] = '0.5'"),
        ([0.0, True], 2, TypeError, "params[1] = True"),
        ([0.0, 1.0, 0.5], 2, ValueError, "params must be non-decreasing"),
        ([0.0, 1.0], True, TypeError, "order = True"),
        ([0.0, 1.0], 3, ValueError, "order = 3; expected order <= 2"),
    ],
)
def test_averaged_knots_inputs(params, order, exc, fragment):
    from nblib.interpolate import averaged_knots

    refused(lambda: averaged_knots(params, order), exc, fragment)
