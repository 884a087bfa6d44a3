"""Which kinds of set a membership triple (T, I, F) belongs to: neutrosophic, intuitionistic, fuzzy.

The verdict notebook 01 explains and its triple checker shows; it lives here,
beside the neutrosophic values it is about, and needs nothing but the
membership check of :mod:`nblib.neutrosophic`.
"""

from __future__ import annotations

from ._frozen import Frozen, frozen
from .neutrosophic import check_membership

__all__ = ["TOL", "TripleReport", "triple_report"]

TOL = 1e-9
"""Tolerance of the equalities T + F = 1, I = 0 and I = 1 - T - F (slider steps are floats)."""


@frozen
class TripleReport(Frozen):
    """Which kinds of set a membership triple ``(truth, indeterminacy, falsity)`` belongs to.

    Conventions (explained in notebook 01):

    * **neutrosophic**: each degree in [0, 1], hence ``0 <= T + I + F <= 3``;
      no other condition.
    * **intuitionistic fuzzy**: ``T + F <= 1`` *and* ``I = 1 - T - F``, i.e.
      indeterminacy is read as Atanassov's hesitation margin, which is not
      free.  ``ifs_pair`` says whether ``T + F <= 1`` holds on its own.
    * **fuzzy**: ``T + F = 1`` and ``I = 0`` (falsity is the complement of
      truth, no hesitation).

    Equalities are tested with the tolerance :data:`TOL`.  Fuzzy implies
    intuitionistic implies neutrosophic: in the (T, I, F) cube the fuzzy
    triples are a segment on the triangle ``T + I + F = 1`` of the
    intuitionistic ones, which lies inside the cube.
    """

    truth: float
    indeterminacy: float
    falsity: float
    total: float
    hesitation: float
    ifs_pair: bool
    neutrosophic: bool
    intuitionistic: bool
    fuzzy: bool

    @property
    def kinds(self) -> tuple[str, ...]:
        """The kinds of set, most special first, e.g. ``('intuitionistic fuzzy', 'neutrosophic')``."""
        names = []
        if self.fuzzy:
            names.append("fuzzy")
        if self.intuitionistic:
            names.append("intuitionistic fuzzy")
        if self.neutrosophic:
            names.append("neutrosophic")
        return tuple(names)

    @property
    def text(self) -> str:
        """The verdict in one or two sentences."""
        t, i, f = self.truth, self.indeterminacy, self.falsity
        lines = [
            f"(T, I, F) = ({t:g}, {i:g}, {f:g}); T + I + F = {self.total:.4g} (in [0, 3])."
        ]
        lines.append("Belongs to: " + ", ".join(self.kinds) + ".")
        if not self.fuzzy:
            why = []
            if abs(t + f - 1) > TOL:
                why.append(f"T + F = {t + f:.4g} is not 1")
            if abs(i) > TOL:
                why.append(f"I = {i:g} is not 0")
            lines.append("Not fuzzy: " + " and ".join(why) + ".")
        if not self.intuitionistic:
            if not self.ifs_pair:
                lines.append(f"Not intuitionistic: T + F = {t + f:.4g} > 1.")
            else:
                lines.append(
                    f"Not intuitionistic: T + F <= 1 holds, but I = {i:g} is not the hesitation "
                    f"1 - T - F = {self.hesitation:.4g}."
                )
        return " ".join(lines)

    def __str__(self) -> str:
        return self.text


def triple_report(truth: float, indeterminacy: float, falsity: float) -> TripleReport:
    """Classify a membership triple: neutrosophic, intuitionistic fuzzy, fuzzy.

    Parameters
    ----------
    truth, indeterminacy, falsity : float
        Degrees in [0, 1] (checked: anything else raises ``ValueError`` or
        ``TypeError`` naming the degree).

    Returns
    -------
    TripleReport

    Examples
    --------
    >>> r = triple_report(0.7, 0.0, 0.3)
    >>> r.kinds
    ('fuzzy', 'intuitionistic fuzzy', 'neutrosophic')
    >>> triple_report(0.5, 0.3, 0.2).kinds
    ('intuitionistic fuzzy', 'neutrosophic')
    >>> print(triple_report(0.9, 0.8, 0.7))
    (T, I, F) = (0.9, 0.8, 0.7); T + I + F = 2.4 (in [0, 3]). Belongs to: neutrosophic. Not fuzzy: T + F = 1.6 is not 1 and I = 0.8 is not 0. Not intuitionistic: T + F = 1.6 > 1.
    >>> triple_report(1.5, 0, 0)
    Traceback (most recent call last):
    ...
    ValueError: truth = 1.5 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1
    """
    t = check_membership(truth, "truth")
    i = check_membership(indeterminacy, "indeterminacy")
    f = check_membership(falsity, "falsity")
    hesitation = 1.0 - t - f
    ifs_pair = t + f <= 1 + TOL
    return TripleReport(
        truth=t,
        indeterminacy=i,
        falsity=f,
        total=t + i + f,
        hesitation=hesitation,
        ifs_pair=ifs_pair,
        neutrosophic=True,
        intuitionistic=ifs_pair and abs(i - hesitation) <= TOL,
        fuzzy=abs(t + f - 1) <= TOL and abs(i) <= TOL,
    )
