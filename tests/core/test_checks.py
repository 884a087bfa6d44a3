"""nblib._checks, the one validation layer, tested exhaustively: every category of bad value.

The entry points of the library go through these checks; their own tests
(test_hostile, test_errors, test_states, test_hostile_curves, the widgets'
test_hostile_widgets) give ONE bad value per entry point and per kind of check,
to show that the entry point goes through the layer and names its argument.
Here each check meets every category: bools, numpy bools, floats used as
integers, complex numbers, strings, bytes, ``None``, ``Decimal``, ``Fraction``,
sympy numbers, arbitrary objects, unordered collections, masked and
``__array__`` inputs, ragged and deep nesting, NaN, infinities, integers too
large for a float, values just outside a bound, and the good values that must
pass unchanged in value (with the returned type stated).
"""

from __future__ import annotations

import numbers
from decimal import Decimal
from fractions import Fraction
from types import MappingProxyType

import numpy as np
import pytest
import sympy
from conftest import case_id, refused

from nblib import _checks
from nblib._checks import NetIndexError

NAN, INF = float("nan"), float("inf")


class _BrokenReal(numbers.Real):
    """A registered real number whose conversion to float fails (a broken third-party type)."""

    def __float__(self):
        raise ValueError("cannot convert")

    # the abstract methods of numbers.Real, none of them used
    __abs__ = __add__ = __ceil__ = __floor__ = __floordiv__ = __le__ = __lt__ = (
        __mod__
    ) = __mul__ = __neg__ = __pos__ = __pow__ = __radd__ = __rfloordiv__ = __rmod__ = (
        __rmul__
    ) = __round__ = __rpow__ = __rtruediv__ = __truediv__ = __trunc__ = __eq__ = (
        lambda self, *args: NotImplemented
    )
    __hash__ = object.__hash__


class _ArrayLike:
    """What pandas/xarray objects look like to numpy: an ``__array__`` method."""

    def __init__(self, values, dtype=None):
        self.values = np.asarray(values, dtype=dtype)

    def __array__(self, dtype=None, copy=None):
        return self.values if dtype is None else self.values.astype(dtype)


# the values that are not real numbers, with how the message shows them
NOT_REAL = [
    (True, "True", "bool"),
    (np.True_, "True", "bool"),
    (1 + 0j, "(1+0j)", "complex"),
    (np.complex128(0.5), "0.5", "complex128"),
    ("0.5", "'0.5'", "str"),
    (b"0.5", "b'0.5'", "bytes"),
    (None, "None", "NoneType"),
    (Decimal("0.5"), "Decimal('0.5')", "Decimal"),
    (object(), "object", "object"),
    (sympy.Symbol("u"), "u", "Symbol"),
    (sympy.I, "I", "ImaginaryUnit"),
    (_BrokenReal(), "_BrokenReal", "_BrokenReal"),
]
REAL = [
    (0, 0.0),
    (3, 3.0),
    (np.int8(-2), -2.0),
    (np.uint8(200), 200.0),
    (np.float32(0.5), 0.5),
    (np.float64(0.25), 0.25),
    (Fraction(1, 4), 0.25),
    (sympy.Rational(3, 4), 0.75),
    (sympy.Float(0.125), 0.125),
    (sympy.sqrt(2), 2**0.5),
    (sympy.pi, 3.141592653589793),
    (2**53 + 1, float(2**53 + 1)),
    (-(10**300), -1e300),
]
NOT_INTEGER = [
    (3.0, "(float)"),
    (np.float64(2.0), "(float64)"),
    ("3", "(str)"),
    (None, "(NoneType)"),
    (3 + 0j, "(complex)"),
    (Fraction(3, 1), "(Fraction)"),
    ([3], "(list)"),
    (Decimal(3), "(Decimal)"),
]
INTEGER = [
    3,
    np.int64(3),
    np.uint8(3),
    np.int8(3),
    sympy.Integer(3),
]


# -- integer ------------------------------------------------------------------------
@pytest.mark.parametrize("value", INTEGER, ids=case_id)
def test_integer_accepts_integral_values_as_int(value):
    out = _checks.integer(value, "order")
    assert out == 3 and type(out) is int


@pytest.mark.parametrize("value", [True, False, np.True_, np.False_], ids=case_id)
def test_integer_refuses_bools(value):
    refused(
        lambda: _checks.integer(value, "order"),
        TypeError,
        f"order = {value!r} is a bool; expected an integer",
    )


@pytest.mark.parametrize("value, kind", NOT_INTEGER, ids=case_id)
def test_integer_refuses_what_is_not_integral(value, kind):
    refused(
        lambda: _checks.integer(value, "order"),
        TypeError,
        "order = ",
        kind,
        "not an integer",
    )


def test_integer_bounds_are_inclusive_and_named():
    assert _checks.integer(1, "n", minimum=1, maximum=1) == 1
    refused(
        lambda: _checks.integer(0, "n", minimum=1), ValueError, "n = 0; expected n >= 1"
    )
    refused(
        lambda: _checks.integer(10**30, "n", maximum=5),
        ValueError,
        f"n = {10**30}; expected n <= 5",
    )


# -- index --------------------------------------------------------------------------
@pytest.mark.parametrize(
    "value", [0, 3, np.int64(1), np.uint8(2), sympy.Integer(3)], ids=case_id
)
def test_index_accepts_integers_in_range(value):
    out = _checks.index(value, "i", 4)
    assert out == int(value) and type(out) is int


@pytest.mark.parametrize("value", [True, False, np.True_], ids=case_id)
def test_index_refuses_bools(value):
    refused(
        lambda: _checks.index(value, "i", 4),
        TypeError,
        f"i = {value!r} is a bool, not an integer index",
    )


@pytest.mark.parametrize("value, kind", [*NOT_INTEGER, (1.5, "(float)")], ids=case_id)
def test_index_refuses_what_is_not_integral(value, kind):
    refused(
        lambda: _checks.index(value, "j", 4),
        TypeError,
        "j = ",
        kind,
        "is not an integer index",
    )


@pytest.mark.parametrize("value", [4, -1, 10**100, -(10**100)])
def test_index_outside_the_range_is_a_net_index_error(value):
    message = refused(
        lambda: _checks.index(value, "i", 4),
        NetIndexError,
        f"i = {value} is out of range",
        "expected 0 <= i < 4",
    )
    assert isinstance(NetIndexError(message), IndexError) and isinstance(
        NetIndexError(message), ValueError
    )


# -- real / membership / positive ------------------------------------------------------
@pytest.mark.parametrize("value, expected", REAL, ids=case_id)
def test_real_accepts_every_real_type_as_float(value, expected):
    out = _checks.real(value, "u")
    assert out == expected and type(out) is float


@pytest.mark.parametrize("value, shown, kind", NOT_REAL, ids=lambda v: type(v).__name__)
def test_real_refuses_what_is_not_a_real_number(value, shown, kind):
    message = refused(
        lambda: _checks.real(value, "u"),
        TypeError,
        "u = ",
        "is not a real number",
        shown,
    )
    if kind != "bool":
        assert f"({kind})" in message


@pytest.mark.parametrize(
    "value", [10**400, -(10**400), Fraction(10**400, 3)], ids=lambda v: str(v)[:8]
)
def test_real_refuses_numbers_too_large_for_a_float_without_printing_them(value):
    message = refused(
        lambda: _checks.real(value, "x"), ValueError, "x = ", "too large for a float"
    )
    assert len(message) < 120


@pytest.mark.parametrize("value", [NAN, INF, -INF, np.float32("nan")], ids=case_id)
def test_real_refuses_non_finite_values_unless_told(value):
    refused(
        lambda: _checks.real(value, "u"),
        ValueError,
        "is not finite; expected a finite real number",
    )
    out = _checks.real(value, "u", finite=False)
    assert np.isnan(out) if np.isnan(value) else out == value


def test_real_bounds_are_inclusive_and_nan_fails_them():
    assert _checks.real(0, "u", minimum=0, maximum=0) == 0.0
    refused(
        lambda: _checks.real(-0.5, "u", minimum=0),
        ValueError,
        "u = -0.5; expected u >= 0",
    )
    refused(
        lambda: _checks.real(1.5, "u", maximum=1),
        ValueError,
        "u = 1.5; expected u <= 1",
    )
    refused(
        lambda: _checks.real(NAN, "u", minimum=0, finite=False),
        ValueError,
        "u = nan; expected u >= 0",
    )
    refused(
        lambda: _checks.real(NAN, "u", maximum=0, finite=False),
        ValueError,
        "u = nan; expected u <= 0",
    )


@pytest.mark.parametrize(
    "value",
    [0, 1, 0.5, Fraction(1, 3), np.float32(1.0), sympy.Rational(1, 2)],
    ids=case_id,
)
def test_membership_accepts_the_unit_interval(value):
    assert _checks.membership(value, "truth") == float(value)


@pytest.mark.parametrize(
    "value, exc, text",
    [
        (
            1.0000000000000002,
            ValueError,
            "truth = 1.0000000000000002 is outside [0, 1]",
        ),
        (-0.0001, ValueError, "truth = -0.0001 is outside [0, 1]"),
        (2, ValueError, "truth = 2.0 is outside [0, 1]"),
        (NAN, ValueError, "truth = nan is not finite; expected a number in [0, 1]"),
        (-INF, ValueError, "truth = -inf is not finite"),
        (10**400, ValueError, "too large for a float"),
        *[(v, TypeError, "is not a real number") for v, _, _ in NOT_REAL],
    ],
    ids=case_id,
)
def test_membership_refuses_every_category(value, exc, text):
    refused(lambda: _checks.membership(value, "truth"), exc, "truth = ", text)


@pytest.mark.parametrize(
    "value, finite, exc, text",
    [
        (0, True, ValueError, "radius = 0.0; expected a finite number > 0"),
        (-1, True, ValueError, "radius = -1.0; expected a finite number > 0"),
        (-0.0, True, ValueError, "radius = -0.0"),
        (INF, True, ValueError, "radius = inf is not finite"),
        (NAN, False, ValueError, "radius = nan; expected a number > 0"),
        (-INF, False, ValueError, "radius = -inf; expected a number > 0"),
        (True, True, TypeError, "radius = True is not a real number"),
        ("2", True, TypeError, "radius = '2' is not a real number"),
    ],
)
def test_positive_refuses_every_category(value, finite, exc, text):
    refused(lambda: _checks.positive(value, "radius", finite=finite), exc, text)


def test_positive_accepts_small_and_infinite_when_told():
    assert _checks.positive(5e-324, "r") == 5e-324
    assert _checks.positive(INF, "r", finite=False) == INF
    assert _checks.positive(Fraction(1, 2), "r") == 0.5


# -- reals / memberships (arrays) -----------------------------------------------------
def test_reals_returns_a_new_float_array_and_leaves_the_input():
    a = np.array([1, 2, 3], dtype=np.int32)
    out = _checks.reals(a, "params")
    assert out.dtype == np.float64 and out.tolist() == [1.0, 2.0, 3.0]
    b = np.array([0.5, 0.25])
    out = _checks.reals(b, "params")
    assert out is not b and not np.shares_memory(out, b)
    assert _checks.reals(
        [Fraction(1, 2), sympy.Rational(1, 4), np.float32(1)], "p"
    ).tolist() == [0.5, 0.25, 1.0]
    assert _checks.reals(0.5, "p").tolist() == [0.5]  # a scalar for ndim=1
    assert _checks.reals(0.5, "p", ndim=None).shape == ()
    assert _checks.reals([[1, 2], [3, 4]], "P", ndim=2, shape=(2, 2)).tolist() == [
        [1, 2],
        [3, 4],
    ]
    assert _checks.reals(_ArrayLike([0.0, 0.25]), "p").tolist() == [0.0, 0.25]
    assert _checks.reals(np.ma.masked_array([0.5, 0.7]), "p").tolist() == [
        0.5,
        0.7,
    ]  # nothing masked
    assert np.isnan(_checks.reals([NAN], "p", finite=False)[0])


@pytest.mark.parametrize(
    "value, shown, kind",
    [c for c in NOT_REAL if not isinstance(c[0], (str, bytes)) and c[0] is not None],
    ids=lambda v: type(v).__name__,
)
def test_reals_names_the_first_entry_that_is_not_a_real_number(value, shown, kind):
    # (a string or None as the whole argument: the next test)
    refused(
        lambda: _checks.reals([0.5, value], "params"),
        TypeError,
        "params[1] = ",
        shown,
        "is not a real number",
    )
    refused(
        lambda: _checks.reals([[0.5, 0.5], [0.5, value]], "P", ndim=2),
        TypeError,
        "P[1, 1] = ",
        shown,
    )
    refused(lambda: _checks.reals(value, "u", ndim=None), TypeError, "u = ", shown)


@pytest.mark.parametrize(
    "values, exc, text",
    [
        ("0.5", TypeError, "params must be real numbers, got a string '0.5'"),
        (b"01", TypeError, "params must be real numbers, got a string b'01'"),
        (None, TypeError, "params = None is not a real number (NoneType)"),
        (
            {0.5},
            TypeError,
            "params must be an ordered sequence of real numbers, got set",
        ),
        (frozenset([0.5]), TypeError, "got frozenset"),
        ({"u": 0.5}, TypeError, "got dict"),
        (MappingProxyType({"u": 0.5}), TypeError, "got mappingproxy"),
        ((v for v in [0.5]), TypeError, "params = <generator"),
        (np.array(["2020-01-01"], dtype="datetime64[D]"), TypeError, "params[0] = "),
        (np.array([1], dtype="timedelta64[s]"), TypeError, "params[0] = "),
        (np.array([0.5 + 0j]), TypeError, "params[0] = (0.5+0j) is not a real number"),
        (np.array([True, False]), TypeError, "params[0] = "),
        (_ArrayLike([True]), TypeError, "params[0] = "),
        (_ArrayLike(["0.5"]), TypeError, "params[0] = '0.5'"),
        (
            np.ma.masked_array([0.5, 0.7], mask=[False, True]),
            ValueError,
            "params[1] is masked",
        ),
        (np.ma.masked_array(0.5, mask=True), ValueError, "params is masked"),
        ([[0, 1], [2]], ValueError, "params is ragged"),
        ([0.5, [0.5]], ValueError, "params is ragged"),
        ([np.zeros((2, 2)), np.zeros((2, 3))], ValueError, "params is ragged"),
        ([0.5, {0.5}], ValueError, "params is ragged"),
        ([[[[[[[[[[0.5]]]]]]]]]], ValueError, "params is nested 10 levels deep"),
        ([0.5, 10**400], ValueError, "params[1] = 1000"),
        ([0.5, NAN], ValueError, "params[1] = nan is not finite"),
        (np.array([0.5, -INF]), ValueError, "params[1] = -inf is not finite"),
        ([[0.5]], ValueError, "params must be one-dimensional, got shape (1, 1)"),
    ],
    ids=case_id,
)
def test_reals_refuses_every_category_of_array(values, exc, text):
    refused(lambda: _checks.reals(values, "params"), exc, text)


def test_reals_refuses_nesting_deeper_than_python_can_follow():
    deep = [0.5]
    for _ in range(100_000):
        deep = [deep]
    refused(lambda: _checks.reals(deep, "params"), ValueError, "params is nested")


def test_reals_shapes_and_dimensions_are_named():
    refused(
        lambda: _checks.reals([1.0, 2.0], "P", ndim=2),
        ValueError,
        "P must be two-dimensional, got shape (2,)",
    )
    refused(
        lambda: _checks.reals(np.zeros((2, 2)), "P", ndim=3),
        ValueError,
        "P must be 3-dimensional",
    )
    refused(
        lambda: _checks.reals(np.zeros((3, 4)), "y", ndim=2, shape=(4, 4)),
        ValueError,
        "y has shape (3, 4), expected (4, 4)",
    )
    refused(
        lambda: _checks.reals(NAN, "u", ndim=None), ValueError, "u = nan is not finite"
    )
    refused(
        lambda: _checks.reals([[0.5, 0.5], [0.5, INF]], "P", ndim=2),
        ValueError,
        "P[1, 1] = inf is not finite",
    )


def test_memberships_checks_a_float_array_in_place_and_converts_the_rest():
    a = np.full((2, 2), 0.5)
    assert _checks.memberships(a, "truth") is a  # checked, not copied
    out = _checks.memberships([[0, 1], [Fraction(1, 2), 0.25]], "truth")
    assert out.dtype == np.float64 and out.tolist() == [[0, 1], [0.5, 0.25]]
    assert _checks.memberships(0.5, "t", ndim=None).shape == ()
    refused(
        lambda: _checks.memberships(np.zeros(3), "truth"),
        ValueError,
        "truth must be two-dimensional, got shape (3,)",
    )
    refused(
        lambda: _checks.memberships(np.zeros((2, 3)), "truth", shape=(2, 2)),
        ValueError,
        "truth has shape (2, 3), expected (2, 2)",
    )


@pytest.mark.parametrize(
    "entry, exc, text",
    [
        (1.2, ValueError, "truth[1, 0] = 1.2 is outside [0, 1]"),
        (-0.1, ValueError, "truth[1, 0] = -0.1 is outside [0, 1]"),
        (
            1.0000000000000002,
            ValueError,
            "truth[1, 0] = 1.0000000000000002 is outside [0, 1]",
        ),
        (
            NAN,
            ValueError,
            "truth[1, 0] = nan is not finite; expected a number in [0, 1]",
        ),
        (INF, ValueError, "truth[1, 0] = inf is not finite"),
        (-INF, ValueError, "truth[1, 0] = -inf is not finite"),
        (10**400, ValueError, "truth[1, 0] = 1000"),
        *[
            (v, TypeError, "truth[1, 0] = ")
            for v, _, _ in NOT_REAL
            if not isinstance(v, (str, bytes))
        ],
        ("0.5", TypeError, "truth[1, 0] = '0.5' is not a real number"),
        ([0.5], ValueError, "truth is ragged"),
    ],
    ids=case_id,
)
def test_memberships_refuses_every_category_of_entry(entry, exc, text):
    rows = [[0.5, 0.5], [entry, 0.5]]
    refused(lambda: _checks.memberships(rows, "truth"), exc, text)
    if not isinstance(entry, list):
        arr = np.full(
            (2, 2), 0.5, dtype=object if exc is TypeError or entry == 10**400 else float
        )
        arr[1, 0] = entry
        refused(lambda: _checks.memberships(arr, "truth"), exc, text, unchanged=[arr])


def test_memberships_of_any_shape_name_a_scalar_by_its_name():
    refused(
        lambda: _checks.memberships(1.5, "truth", ndim=None),
        ValueError,
        "truth = 1.5 is outside [0, 1]",
    )
    refused(
        lambda: _checks.memberships(np.float64(NAN), "truth", ndim=None),
        ValueError,
        "truth = nan is not finite",
    )


# -- choice / mapping / text / unique_keys --------------------------------------------
def test_choice():
    options = ("clamped", "uniform")
    assert _checks.choice("uniform", "knots_u", options) == "uniform"
    refused(
        lambda: _checks.choice("periodic", "knots_u", options),
        ValueError,
        "knots_u = 'periodic'; expected one of ('clamped', 'uniform')",
    )
    refused(
        lambda: _checks.choice(
            "periodic", "knots_u", options, alternative="a knot vector"
        ),
        ValueError,
        "expected one of ('clamped', 'uniform') or a knot vector",
    )
    for value in (None, 3, b"clamped", ["clamped"]):
        refused(
            lambda value=value: _checks.choice(value, "kind", options),
            TypeError,
            "kind = ",
            f"({type(value).__name__})",
        )
    assert _checks.choice(2, "number", (1, 2, 3)) == 2
    refused(
        lambda: _checks.choice("2", "number", (1, 2, 3)),
        ValueError,
        "number = '2'; expected one of (1, 2, 3)",
    )


def test_mapping():
    d = {"a": 1}
    assert _checks.mapping(d, "provenance") is d
    proxy = MappingProxyType(d)
    assert _checks.mapping(proxy, "provenance") is proxy
    for value in ([("a", 1)], "a", None):
        refused(
            lambda value=value: _checks.mapping(value, "provenance"),
            TypeError,
            "provenance must be a mapping (e.g. a dict), got",
        )


def test_text():
    assert _checks.text("x,y", "text") == "x,y"
    assert _checks.text("\ufeffx,y", "text") == "x,y"
    assert _checks.text(b"\xef\xbb\xbfx,y", "text") == "x,y"
    assert _checks.text(bytearray(b"x"), "text") == "x"
    refused(lambda: _checks.text(b"\xff\xfe", "text"), ValueError, "text is not UTF-8")
    for value in (3, None, ["x"]):
        refused(
            lambda value=value: _checks.text(value, "text"),
            TypeError,
            "text must be a str (or UTF-8 bytes), got",
        )


def test_unique_keys():
    assert _checks.unique_keys([("a", 1), ("b", 2)]) == {"a": 1, "b": 2}
    refused(
        lambda: _checks.unique_keys([("b", 1), ("a", 1), ("b", 2), ("a", 3)]),
        ValueError,
        "JSON repeats the keys ['a', 'b']; each key may appear once",
    )


# -- in_range / order / weights ---------------------------------------------------------
def test_in_range():
    _checks.in_range(np.array([0.0, 0.5, 1.0]), 0.0, 1.0, "u")  # both ends belong
    refused(
        lambda: _checks.in_range(np.array([0.5, 1.5]), 0.0, 1.0, "u"),
        ValueError,
        "u[1] = 1.5 is outside the parameter range [0.0, 1.0]",
    )
    refused(
        lambda: _checks.in_range(np.array([NAN]), 0.0, 1.0, "w", scalar=True),
        ValueError,
        "w = nan is outside",
    )
    refused(
        lambda: _checks.in_range(np.array([-INF]), 0.0, 1.0, "t", detail="; see range"),
        ValueError,
        "t[0] = -inf",
        "[0.0, 1.0]; see range",
    )


def test_order():
    assert _checks.order(3, 4, "order_u", along="u") == (3, 4)
    assert _checks.order(3, 4) == (3, 4) and _checks.order(
        np.int64(1), np.uint8(1)
    ) == (1, 1)
    refused(lambda: _checks.order(True, 4), TypeError, "order = True is a bool")
    refused(lambda: _checks.order(3.0, 4), TypeError, "order = 3.0 (float)")
    refused(lambda: _checks.order(3, 4.0), TypeError, "n_ctrl = 4.0 (float)")
    refused(
        lambda: _checks.order(1, 0),
        ValueError,
        "n_ctrl = 0; expected at least 1 control point",
    )
    refused(
        lambda: _checks.order(1, 10**12),
        ValueError,
        "at most 10,000,000 control points per direction",
    )
    refused(
        lambda: _checks.order(0, 4),
        ValueError,
        "order = 0; expected an order >= 1 (order = degree + 1)",
    )
    refused(
        lambda: _checks.order(2, 4, minimum=3),
        ValueError,
        "order = 2; expected an order >= 3",
    )
    refused(
        lambda: _checks.order(5, 4),
        ValueError,
        "order = 5 is larger than the number of control points n_ctrl = 4",
    )
    refused(
        lambda: _checks.order(5, 4, "order_u", along="u"),
        ValueError,
        "order_u = 5; expected 1 <= order_u <= 4 (the number of control points along u)",
    )
    refused(
        lambda: _checks.order(0, 4, "order_w", along="w", what="rows"),
        ValueError,
        "(the number of rows along w)",
    )


def test_weights():
    assert _checks.weights([[1, 2], [3, 4]], shape=(2, 2)).tolist() == [[1, 2], [3, 4]]
    assert _checks.weights([1e-300, 1.0], shape=(2,)).tolist() == [1e-300, 1.0]
    assert _checks.weights(np.ones((0, 0))).shape == (0, 0)
    refused(
        lambda: _checks.weights([[1.0, 1.0]], shape=(2, 1)),
        ValueError,
        "weights has shape (1, 2), expected (2, 1) (one per control point)",
    )
    refused(
        lambda: _checks.weights([1.0, 1.0]),
        ValueError,
        "weights must be two-dimensional",
    )
    for bad, shown in ((0.0, "0.0"), (-1.0, "-1.0"), (NAN, "nan"), (INF, "inf")):
        refused(
            lambda bad=bad: _checks.weights([[1.0, bad]]),
            ValueError,
            f"weights[0, 1] = {shown}; expected a finite weight > 0",
        )
    refused(lambda: _checks.weights([[1.0, True]]), TypeError, "weights[0, 1] = True")
    refused(
        lambda: _checks.weights([1.0, 5e-324], "w", shape=(2,)),
        ValueError,
        "w[1] = 5e-324 is",
        "times the largest weight 1.0",
    )
    refused(
        lambda: _checks.weights([[1e300, 1e-10]]),
        ValueError,
        "weights[0, 1] = 1e-10",
        "cannot be evaluated",
    )
