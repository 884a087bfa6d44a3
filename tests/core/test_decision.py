"""Score, accuracy and certainty; score surfaces; region ranking.

Expected values are hand computed (exact fractions) or exact sympy integrals
of the surface polynomials; nothing is copied from the code's own output.
"""

import functools
import re
from fractions import Fraction

import numpy as np
import pytest
import sympy

import nblib
from nblib import (
    NBSplineSurface,
    accuracy,
    basis_matrix,
    certainty,
    paper_example,
    rank_regions,
    score,
)
from nblib.symbolic import surface_polynomials

# -- hand-computed values -----------------------------------------------------------------


@pytest.mark.parametrize(
    "t, i, f, s, a",
    [
        (1, 0, 0, Fraction(1), Fraction(1)),  # the ideal alternative
        (0, 1, 1, Fraction(0), Fraction(-1)),  # the worst
        (0.5, 0.5, 0.5, Fraction(1, 2), Fraction(0)),
        (
            0.5,
            0.25,
            0.125,
            Fraction(17, 24),
            Fraction(3, 8),
        ),  # (2 + 1/2 - 1/4 - 1/8)/3 = (17/8)/3
        (
            0.4,
            0.2,
            0.7,
            Fraction(1, 2),
            Fraction(-3, 10),
        ),  # P_00 of the paper: <T, F, I> = <0.4, 0.7, 0.2>
        (0.7, 0.3, 0.3, Fraction(7, 10), Fraction(2, 5)),  # P_30
        (Fraction(1, 3), Fraction(1, 3), Fraction(1, 3), Fraction(5, 9), Fraction(0)),
    ],
)
def test_score_and_accuracy_hand_values(t, i, f, s, a):
    assert score(t, i, f) == pytest.approx(float(s), abs=1e-15)
    assert accuracy(t, i, f) == pytest.approx(float(a), abs=1e-15)
    assert certainty(t, i, f) == pytest.approx(float(t), abs=0)
    assert isinstance(score(t, i, f), float)


def test_vectorised_and_broadcast():
    t = np.array([[1.0, 0.5], [0.0, 0.25]])
    s = score(t, 0.5, [0.0, 1.0])
    expected = (2 + t - 0.5 - np.array([0.0, 1.0])[None, :]) / 3
    np.testing.assert_allclose(s, expected, rtol=0, atol=1e-15)
    assert s.shape == (2, 2)
    np.testing.assert_array_equal(
        accuracy(t, 0.5, [0.0, 1.0]), t - np.array([0.0, 1.0])
    )
    assert score([], [], []).shape == (0,)


def test_ranges():
    rng = np.random.default_rng(11)
    t, i, f = rng.uniform(0, 1, (3, 1000))
    s, a = score(t, i, f), accuracy(t, i, f)
    assert s.min() >= 0 and s.max() <= 1 and a.min() >= -1 and a.max() <= 1


def test_indeterminacy_changes_the_score_ranking_but_not_the_accuracy():
    # same truth and falsity, more indeterminacy: equal accuracy, lower score
    a, b = (0.8, 0.1, 0.1), (0.8, 0.6, 0.1)
    assert accuracy(*a) == accuracy(*b)
    assert score(*a) - score(*b) == pytest.approx(0.5 / 3, abs=1e-15)
    # accuracy prefers c, score prefers d, because of d's lower indeterminacy
    c, d = (0.9, 0.9, 0.1), (0.7, 0.0, 0.1)
    assert accuracy(*c) > accuracy(*d)  # 0.8 > 0.6
    assert score(*d) > score(*c)  # 2.6/3 > 1.9/3


@pytest.mark.parametrize(
    "args, exc, message",
    [
        (
            (1.2, 0.1, 0.1),
            ValueError,
            "truth = 1.2 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1",
        ),
        ((0.1, -0.1, 0.1), ValueError, "indeterminacy = -0.1 is outside [0, 1]"),
        ((0.1, 0.1, [0.2, 1.5]), ValueError, "falsity[1] = 1.5 is outside [0, 1]"),
        (
            (0.1, [[0.1, np.nan]], 0.1),
            ValueError,
            "indeterminacy[0, 1] = nan is not finite",
        ),
        ((True, 0.1, 0.1), TypeError, "truth = True is not a real number (bool)"),
        (
            ([0.5, True], 0.1, 0.1),
            TypeError,
            "truth[1] = True is not a real number (bool)",
        ),
        (
            (np.array([True, False]), 0.1, 0.1),
            TypeError,
            "truth[0] = True is not a real number (bool)",
        ),
        (
            (0.1, "0.5", 0.1),
            TypeError,
            "indeterminacy must be real numbers, got a string '0.5'",
        ),
        ((0.1, 0.1, None), TypeError, "falsity = None is not a real number (NoneType)"),
        ((0.1, 0.1, 0.5j), TypeError, "falsity = 0.5j is not a real number (complex)"),
        (([[0.1], [0.1, 0.2]], 0.1, 0.1), ValueError, "truth is ragged"),
        (
            ([0.1, 0.2], [0.1, 0.2, 0.3], 0.1),
            ValueError,
            "the memberships do not broadcast to one shape",
        ),
    ],
)
@pytest.mark.parametrize("function", [score, accuracy, certainty])
def test_bad_input(function, args, exc, message):
    with pytest.raises(exc, match=re.escape(message)):
        function(*args)


# -- score surfaces -----------------------------------------------------------------------


def test_score_surface_is_the_bspline_surface_of_the_control_scores():
    net = paper_example()
    s = NBSplineSurface(net, 4, 3)
    u, w = s.params(21, 17)
    g = nblib.score_surface(s, u, w)
    # linearity: build the surface of the control scores / accuracies directly from the basis
    S = (2 + net.truth - net.indeterminacy - net.falsity) / 3
    A = net.truth - net.falsity
    N, M = basis_matrix(u, s.knots_u, 4), basis_matrix(w, s.knots_w, 3)
    np.testing.assert_allclose(g.score, N @ S @ M.T, rtol=0, atol=1e-14)
    np.testing.assert_allclose(g.accuracy, N @ A @ M.T, rtol=0, atol=1e-14)
    assert g.score.shape == (21, 17) and g["truth"].shape == (21, 17)


def test_score_surface_of_a_rational_surface():
    rng = np.random.default_rng(5)
    weights = rng.uniform(0.2, 4.0, (4, 4))
    net = paper_example()
    s = NBSplineSurface(net, 4, 3, weights=weights)
    u, w = s.params(13, 11)
    g = nblib.score_surface(s, u, w)
    S = (2 + net.truth - net.indeterminacy - net.falsity) / 3
    N, M = basis_matrix(u, s.knots_u, 4), basis_matrix(w, s.knots_w, 3)
    expected = (N @ (weights * S) @ M.T) / (N @ weights @ M.T)
    np.testing.assert_allclose(g.score, expected, rtol=0, atol=1e-14)
    assert S.min() - 1e-15 <= g.score.min() and g.score.max() <= S.max() + 1e-15


# -- region ranking against exact integrals -----------------------------------------------

# The reference is computed once per module: the exact polynomial of each membership on every patch
# of the worked example (nblib.symbolic, exact rationals), integrated once in sympy into an exact
# antiderivative; a rectangle's mean is then four exact evaluations of it (cached per split).
_U, _W = sympy.symbols("u w")


@functools.cache
def _example_antiderivatives():
    """``{field: {(interval_u, interval_w): F}}`` with ``F`` the exact antiderivative in u and w on the patch."""
    surface = NBSplineSurface(paper_example(), 4, 3)
    return {
        f: {
            patch: sympy.Poly(expr, _U, _W).integrate(_U).integrate(_W)
            for patch, expr in surface_polynomials(surface, f, _U, _W).items()
        }
        for f in nblib.MEMBERSHIP_NAMES
    }


@functools.cache
def _exact_region_means(n_u, n_w):
    """Exact means over the ``n_u x n_w`` split of the worked example (orders 4 and 3)."""
    pieces_of = _example_antiderivatives()
    out = {}
    for a in range(n_u):
        for b in range(n_w):
            ua, ub = sympy.Rational(a, n_u), sympy.Rational(a + 1, n_u)
            wa, wb = sympy.Rational(b, n_w), sympy.Rational(b + 1, n_w)
            means = {}
            for f, pieces in pieces_of.items():
                total = sympy.Integer(0)
                for (iu, iw), F in pieces.items():
                    lo_u, hi_u, lo_w, hi_w = (
                        max(iu[0], ua),
                        min(iu[1], ub),
                        max(iw[0], wa),
                        min(iw[1], wb),
                    )
                    if lo_u < hi_u and lo_w < hi_w:
                        total += (
                            F(hi_u, hi_w)
                            - F(lo_u, hi_w)
                            - F(hi_u, lo_w)
                            + F(lo_u, lo_w)
                        )
                means[f] = total / ((ub - ua) * (wb - wa))
            means["score"] = (
                2 + means["truth"] - means["indeterminacy"] - means["falsity"]
            ) / 3
            means["accuracy"] = means["truth"] - means["falsity"]
            out[(a, b)] = means
    return out


def test_exact_reference_by_hand():
    # the whole domain of the worked example: mean truth = sum_ij P_ij * (int N_i)(int M_j); every cubic
    # Bernstein function integrates to 1/4, the quadratic B-splines on [0,0,0,1/2,1,1,1] to 1/6, 1/3, 1/3, 1/6
    net = paper_example()
    int_n = [Fraction(1, 4)] * 4
    int_m = [Fraction(1, 6), Fraction(1, 3), Fraction(1, 3), Fraction(1, 6)]
    expected = sum(
        Fraction(repr(float(net.truth[i, j]))) * int_n[i] * int_m[j]
        for i in range(4)
        for j in range(4)
    )
    assert _exact_region_means(1, 1)[(0, 0)]["truth"] == sympy.Rational(
        expected.numerator, expected.denominator
    )


@pytest.mark.parametrize("n_regions", [(2, 2), (4, 4), (1, 2)])
def test_rank_regions_matches_exact_means(n_regions):
    s = NBSplineSurface(
        paper_example(), 4, 3
    )  # polynomial of degree 3 x 2 per patch: Gauss is exact
    exact = _exact_region_means(*n_regions)
    for key, other in (("score", "accuracy"), ("accuracy", "score")):
        ranking = rank_regions(s, n_regions=n_regions, key=key)
        expected_order = sorted(
            exact,
            key=lambda ab: (-exact[ab][key], -exact[ab][other], -exact[ab]["truth"]),
        )
        assert ranking.order() == expected_order
        for r in ranking.regions:
            for field in ("score", "accuracy", "truth", "indeterminacy", "falsity"):
                assert getattr(r, field) == pytest.approx(
                    float(exact[r.index][field]), abs=1e-14
                )
        assert [r.rank for r in ranking.regions] == list(range(1, len(exact) + 1))
        most_i = max(exact, key=lambda ab: exact[ab]["indeterminacy"])
        assert ranking.most_indeterminate.index == most_i
        assert ranking.best.index == expected_order[0]
    arr = rank_regions(s, n_regions=n_regions).as_array("rank")
    assert arr.shape == n_regions and sorted(arr.ravel().tolist()) == list(
        range(1, arr.size + 1)
    )


def test_score_and_accuracy_rankings_differ_on_the_worked_example():
    # from the exact means on a 4 x 4 split: region (2, 0) is 5th by accuracy but 12th by score
    s = NBSplineSurface(paper_example(), 4, 3)
    exact = _exact_region_means(4, 4)
    by_score = rank_regions(s, (4, 4), key="score").order()
    by_accuracy = rank_regions(s, (4, 4), key="accuracy").order()
    assert by_score != by_accuracy
    exact_acc = sorted(
        exact, key=lambda ab: (-exact[ab]["accuracy"], -exact[ab]["score"])
    )
    assert by_accuracy == exact_acc


def test_rank_regions_bad_arguments():
    s = NBSplineSurface(paper_example(), 4, 3)
    with pytest.raises(
        ValueError,
        match=re.escape("key = 'truth'; expected one of ('score', 'accuracy')"),
    ):
        rank_regions(s, key="truth")
    with pytest.raises(
        ValueError, match=re.escape("n_regions[1] = 0; expected n_regions[1] >= 1")
    ):
        rank_regions(s, n_regions=(2, 0))
    with pytest.raises(
        TypeError,
        match=re.escape("n_regions = (1, 2, 3); expected an integer or a pair"),
    ):
        rank_regions(s, n_regions=(1, 2, 3))
    with pytest.raises(TypeError, match=re.escape("samples = True is a bool")):
        rank_regions(s, samples=True)
    with pytest.raises(ValueError, match="would evaluate 400,000,000 surface points"):
        rank_regions(
            s, n_regions=1000, samples=20
        )  # refused before any memory is taken
    assert rank_regions(s, n_regions=3).shape == (3, 3)
    assert "rank" in rank_regions(s, 2).table().splitlines()[0]
