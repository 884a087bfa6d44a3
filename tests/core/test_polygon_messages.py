"""ControlPolygon checks its own input: messages name polygon indices ``[i]``, never a net's ``[i, 0]``.

The polygon is stored as a one-column net, but it validates every argument
itself (with the generic checks of ``nblib._checks`` and the point rules of
``nblib.neutrosophic``) before the net is built, so no message is rewritten.
Each expected message below is written from the rule it states.
"""

from __future__ import annotations

import inspect
import math

import pytest

from nblib import ControlPolygon, NeutrosophicPoint
from nblib import curve as curve_module


def _poly(**change):
    base = dict(
        x=[0.0, 1.0, 2.0],
        y=[0.0, 1.0, 0.0],
        truth=[0.1, 0.2, 0.3],
        indeterminacy=[0.4, 0.5, 0.6],
        falsity=[0.7, 0.8, 0.9],
    )
    base.update(change)
    return ControlPolygon(**base)


FIELDS = ("x", "y", "truth", "indeterminacy", "falsity")
LABELS = {f: ["printed", "user", "corrected"] for f in FIELDS}
CSV = (
    "i,x,y,truth,indeterminacy,falsity\n0,0.0,0.0,0.1,0.4,0.7\n1,1.0,1.0,0.2,0.5,0.8\n"
)

CASES = [
    # constructor: type, finiteness, range, provenance
    (lambda: _poly(x=[0, True, 2]), TypeError, "x[1] = True is not a real number"),
    (lambda: _poly(y=[0, 1, math.nan]), ValueError, "y[2] = nan is not finite"),
    (
        lambda: _poly(truth=[0.1, 1.5, 0.3]),
        ValueError,
        "truth[1] = 1.5 is outside [0, 1]",
    ),
    (
        lambda: _poly(falsity=[-0.25, 0.5, 0.5]),
        ValueError,
        "falsity[0] = -0.25 is outside [0, 1]",
    ),
    (
        lambda: _poly(provenance={**LABELS, "truth": ["user", "user", "typo"]}),
        ValueError,
        "provenance['truth'][2] = 'typo'; expected one of",
    ),
    (
        lambda: _poly(provenance={**LABELS, "x": ["user", "user"]}),
        ValueError,
        "provenance['x'] has shape (2,), expected (3,)",
    ),
    (
        lambda: _poly(provenance={f: LABELS[f] for f in FIELDS[:4]}),
        ValueError,
        "provenance is missing fields ['falsity']",
    ),
    # replace: the entry is named by its polygon index
    (
        lambda: _poly().replace("truth", 1, 1.2),
        ValueError,
        "truth[1] = 1.2 is outside [0, 1]",
    ),
    (
        lambda: _poly().replace("y", 2, math.inf),
        ValueError,
        "y[2] = inf is not finite",
    ),
    (lambda: _poly().replace("x", 0, "1"), TypeError, "x[0] = '1' is not a real"),
    (lambda: _poly().replace("weight", 0, 1.0), ValueError, "field = 'weight'"),
    # from_points: points[k] is P_k
    (
        lambda: ControlPolygon.from_points(
            [
                NeutrosophicPoint(0, 0, truth=0.1, indeterminacy=0.2, falsity=0.3),
                {"x": 1, "y": 1, "truth": 2, "indeterminacy": 0, "falsity": 0},
            ]
        ),
        ValueError,
        "points[1]: truth = 2.0 is outside [0, 1]",
    ),
    (
        lambda: ControlPolygon.from_points(
            [{"x": 1, "y": 1, "truth": 0.5, "indeterminacy": 0}]
        ),
        ValueError,
        "points[0] lacks ['falsity']",
    ),
    (
        lambda: ControlPolygon.from_points([(1, 2)]),
        TypeError,
        "points[0] = (1, 2) is neither a NeutrosophicPoint nor a mapping",
    ),
    # from_tuples: the tuple is P[i]; memberships by their own index
    (
        lambda: ControlPolygon.from_tuples(
            ["<(0, 0); 0.1, 0.2, 0.3>", "<(1, 1); 0.1, 0.2>"], order="TIF"
        ),
        ValueError,
        "P[1] has 2 membership values",
    ),
    (
        lambda: ControlPolygon.from_tuples(
            ["<(0, 0); 0.1, 0.2, 0.3>", ((1, 1), 0.1, 0.2, 1.5)], order="TIF"
        ),
        ValueError,
        "falsity[1] = 1.5 is outside [0, 1]",
    ),
    (
        lambda: ControlPolygon.from_tuples(["<(0, zero); 0.1, 0.2, 0.3>"], order="TIF"),
        ValueError,
        "P[0]: 'zero' is not a number",
    ),
    # CSV: the lines of the text as given (blank lines counted), indices i
    (
        lambda: ControlPolygon.from_csv(
            CSV.replace("\n1,", "\n\n1,").replace("0.5", "abc")
        ),
        ValueError,
        "CSV line 4, column indeterminacy: 'abc' is not a number",
    ),
    (
        lambda: ControlPolygon.from_csv(CSV.replace("\n1,", "\n0,")),
        ValueError,
        "CSV must list every index i of 1 points exactly once",
    ),
    (
        lambda: ControlPolygon.from_csv(CSV.replace("\n1,", "\none,")),
        ValueError,
        "CSV line 3: i = 'one' is not an integer",
    ),
    (
        lambda: ControlPolygon.from_csv(CSV.replace(",0.2,0.5,", ",1.2,0.5,")),
        ValueError,
        "truth[1] = 1.2 is outside [0, 1]",
    ),
    (
        lambda: ControlPolygon.from_csv(CSV.replace(",0.4,0.7\n", ",0.4\n")),
        ValueError,
        "CSV line 2 has 5 cells; the header has 6",
    ),
    # JSON goes through the constructor's checks
    (
        lambda: ControlPolygon.from_json(_poly().to_json().replace("0.9", "1.9")),
        ValueError,
        "falsity[2] = 1.9 is outside [0, 1]",
    ),
]


@pytest.mark.parametrize("call, error, message", CASES)
def test_polygon_messages_name_polygon_indices(call, error, message):
    with pytest.raises(error) as info:
        call()
    text = str(info.value)
    assert message in text
    assert ", 0]" not in text and "grid" not in text and "net" not in text


def test_a_refused_replace_changes_nothing():
    poly = _poly()
    before = poly.to_json()
    with pytest.raises(ValueError, match=r"truth\[2\] = 7\.0"):
        poly.replace("truth", 2, 7)
    assert poly.to_json() == before


def test_polygon_checks_its_own_input_without_rewriting_messages():
    source = inspect.getsource(curve_module)
    assert "_as_polygon_message" not in source
    assert "import re\n" not in source and "re.sub" not in source


def test_good_input_still_builds_the_same_polygon():
    poly = _poly(provenance=LABELS)
    assert ControlPolygon.from_csv(poly.to_csv()) == poly
    assert ControlPolygon.from_json(poly.to_json()) == poly
    assert ControlPolygon.from_points(poly.points()) == _poly()
    assert poly.provenance["x"].tolist() == LABELS["x"]
    assert poly.replace("truth", 1, 0.25).truth.tolist() == [0.1, 0.25, 0.3]
