"""varied_example(): a valid 4 x 4 net whose T + I + F is not constant, on which
score and accuracy rank the 2 x 2 regions of the parameter domain differently.

Expected values are computed independently of nblib: region means of the
surface from scipy's B-spline integrals (mean over a rectangle of
sum_ij N_i(u) M_j(w) P_ij = sum_ij mean(N_i) mean(M_j) P_ij), the score
(2 + T - I - F)/3 and accuracy T - F written out here, and exact Fractions
for the control-point values.
"""

from fractions import Fraction

import numpy as np
import pytest
from scipy.interpolate import BSpline

import nblib
from nblib import ControlNet, paper_example, varied_example

KNOTS_U = [0, 0, 0, 0, 1, 1, 1, 1]  # order 4, 4 control points: one cubic span
KNOTS_W = [0, 0, 0, 0.5, 1, 1, 1]  # order 3, 4 control points: two quadratic spans


def basis_means(knots, degree, edges):
    """mean of each B-spline over each interval [edges[a], edges[a+1]] (scipy, exact up to rounding)."""
    n = len(knots) - degree - 1
    out = np.empty((len(edges) - 1, n))
    for i in range(n):
        c = np.zeros(n)
        c[i] = 1.0
        b = BSpline(np.asarray(knots, float), c, degree)
        for a in range(len(edges) - 1):
            out[a, i] = b.integrate(edges[a], edges[a + 1]) / (edges[a + 1] - edges[a])
    return out


def region_means(net, n=2):
    edges = np.linspace(0, 1, n + 1)
    mu, mw = basis_means(KNOTS_U, 3, edges), basis_means(KNOTS_W, 2, edges)
    return {
        f: mu @ np.asarray(net.field(f)) @ mw.T
        for f in ("truth", "indeterminacy", "falsity")
    }


def test_is_a_valid_net_on_the_paper_grid():
    net = varied_example()
    assert isinstance(net, ControlNet) and net.shape == (4, 4)
    for f in ("truth", "indeterminacy", "falsity"):
        values = np.asarray(net.field(f))
        assert np.all((0 <= values) & (values <= 1))
    assert np.array_equal(
        net.x, np.array([[-16.0] * 4, [-6.0] * 4, [6.0] * 4, [16.0] * 4])
    )
    assert np.array_equal(net.y, np.array([[16.0, 6.0, -6.0, -16.0]] * 4))
    assert np.array_equal(net.x, paper_example().x) and np.array_equal(
        net.y, paper_example().y
    )
    assert set(net.provenance["truth"].ravel()) == {"user"}
    # the function returns a fresh, equal net each time
    assert varied_example() == net


def test_sum_is_not_constant():
    net = varied_example()
    sums = {
        sum(
            Fraction(str(float(net.field(f)[i, j])))
            for f in ("truth", "indeterminacy", "falsity")
        )
        for i in range(4)
        for j in range(4)
    }
    assert len(sums) > 1
    assert min(sums) == Fraction(1) and max(sums) == Fraction(17, 10)
    # whereas the paper's net has 13/10 everywhere (the reason this net exists)
    paper = paper_example()
    paper_sums = {
        sum(
            Fraction(str(float(paper.field(f)[i, j]))).limit_denominator(1000)
            for f in ("truth", "indeterminacy", "falsity")
        )
        for i in range(4)
        for j in range(4)
    }
    assert paper_sums == {Fraction(13, 10)}


def test_two_points_differ_in_indeterminacy_only():
    net = varied_example()
    p = [
        Fraction(str(float(net.field(f)[1, 1])))
        for f in ("truth", "indeterminacy", "falsity")
    ]
    q = [
        Fraction(str(float(net.field(f)[2, 0])))
        for f in ("truth", "indeterminacy", "falsity")
    ]
    assert p[0] == q[0] and p[2] == q[2] and p[1] != q[1]
    assert (2 + p[0] - p[1] - p[2]) / 3 == Fraction(13, 15)
    assert (2 + q[0] - q[1] - q[2]) / 3 == Fraction(11, 15)


def test_score_and_accuracy_rank_the_regions_differently():
    means = region_means(varied_example(), n=2)
    t, i, f = means["truth"], means["indeterminacy"], means["falsity"]
    sc, ac = (2 + t - i - f) / 3, t - f
    cells = [(a, b) for a in range(2) for b in range(2)]
    by_score = sorted(cells, key=lambda ab: -sc[ab])
    by_accuracy = sorted(cells, key=lambda ab: -ac[ab])
    by_truth = sorted(cells, key=lambda ab: -t[ab])
    assert by_score == [(0, 0), (0, 1), (1, 0), (1, 1)]  # west first
    assert by_accuracy == [(1, 0), (1, 1), (0, 0), (0, 1)]  # east first
    assert by_truth[0] == (1, 0)
    # the library's ranking agrees with this independent one
    s = nblib.NBSplineSurface(varied_example(), **nblib.EXAMPLE_ORDERS)
    assert nblib.rank_regions(s, (2, 2)).order() == by_score
    assert nblib.rank_regions(s, (2, 2), key="accuracy").order() == by_accuracy
    best = nblib.rank_regions(s, (2, 2)).best
    assert best.score == pytest.approx(sc[0, 0], abs=1e-13)


def test_paper_net_scores_by_truth_alone():
    """The identity the second net is there to break: with T + I + F = 1.3,
    score = (0.7 + 2T)/3 and accuracy = 2T + I - 1.3."""
    net = paper_example()
    t, i, f = (np.asarray(net.field(m)) for m in ("truth", "indeterminacy", "falsity"))
    assert np.allclose(nblib.score(t, i, f), (0.7 + 2 * t) / 3, atol=1e-13)
    assert np.allclose(nblib.accuracy(t, i, f), 2 * t + i - 1.3, atol=1e-13)
