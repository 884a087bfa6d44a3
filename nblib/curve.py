r"""Neutrosophic B-spline curves: the control polygon (NCPR, Definition 5) and the curve.

A neutrosophic control polygon is a row of ``n + 1`` neutrosophic points
``<(x_i, y_i); truth_i, indeterminacy_i, falsity_i>``, ``i = 0 .. n`` -- the
one-dimensional sibling of the control net.  The curve of order ``k``
(``degree = k - 1``) evaluates every field with the same basis:

.. math:: C_f(t) = \sum_{i=0}^{n} N_{i,k}(t)\, P^f_i, \qquad
          f \in \{x, y, \text{truth}, \text{indeterminacy}, \text{falsity}\},

so the three membership curves run over one ``(x(t), y(t))`` path.  With
positive weights it is rational: ``C_f = sum(w_i N_i P^f_i) / sum(w_i N_i)``.

Everything is immutable: refinement (:meth:`NBSplineCurve.insert_knot`,
:meth:`NBSplineCurve.elevate_degree`) returns a new curve.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Iterable, Mapping, Sequence
from math import comb
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks, _spline
from . import refine as _refine
from ._frozen import Frozen, frozen
from ._results import CurvePoints
from .basis import basis_matrix, support
from .deboor import DeBoorScheme, de_boor
from .knots import KnotKind, KnotsLike, parameter_range, resolve_knots
from .neutrosophic import (  # noqa: F401 (the doctests use NeutrosophicPoint)
    FIELDS,
    ControlNet,
    FieldName,
    NeutrosophicPoint,
    as_point,
    check_csv_header,
    check_entry,
    check_fields,
    check_provenance,
    parse_membership_order,
    parse_number,
    parse_tuple,
)

__all__ = [
    "ControlPolygon",
    "NBSplineCurve",
    "CurvePoints",
    "Hodograph",
    "polygon_from_array",
]

_POLYGON_VERSION = 1
_POLYGON_KEYS = ("format", "version", "length", *FIELDS, "provenance")


def _check_index(i: object, n: int) -> int:
    return _checks.index(i, "i", n)


def _column_net(
    columns: dict[str, NDArray[np.float64]],
    provenance: dict[str, NDArray[np.object_]] | None,
) -> ControlNet:
    """The one-column net of checked polygon columns (it cannot refuse them)."""
    prov = None
    if provenance is not None:
        prov = {f: labels.reshape(-1, 1) for f, labels in provenance.items()}
    return ControlNet(**{f: columns[f].reshape(-1, 1) for f in FIELDS}, provenance=prov)


@frozen(init=False, eq=False, repr=False)
class ControlPolygon(Frozen):
    """The neutrosophic control polygon relation (NCPR): a row of neutrosophic points.

    Five one-dimensional arrays of one length ``n + 1``; ``truth[i]`` is the
    truth degree of ``P_i``.  Validation, immutability, tuples, JSON and CSV
    behave as for :class:`~nblib.ControlNet` (a polygon is stored as a
    one-column net, so the same checks apply); use :meth:`replace` for an
    edited copy.

    Parameters
    ----------
    x, y : array_like, shape (n+1,)
        Finite coordinates of the control points.
    truth, indeterminacy, falsity : array_like, shape (n+1,)
        Membership degrees, each finite and in [0, 1].
    provenance : dict, optional
        Per-point origin labels ``{field: sequence of n+1 labels}`` (as for
        :class:`~nblib.ControlNet`); kept by JSON and CSV.

    Raises
    ------
    ValueError, TypeError
        Naming the first offending entry, e.g. ``truth[2] = 1.2 is outside [0, 1]``.

    Examples
    --------
    >>> poly = ControlPolygon(x=[0, 1, 2, 3], y=[0, 2, 2, 0],
    ...                       truth=[0.9, 0.7, 0.4, 0.2],
    ...                       indeterminacy=[0.1, 0.3, 0.3, 0.1],
    ...                       falsity=[0.0, 0.2, 0.5, 0.8])
    >>> len(poly), poly.truth.tolist()
    (4, [0.9, 0.7, 0.4, 0.2])
    >>> poly.point(1)
    NeutrosophicPoint(x=1.0, y=2.0, truth=0.7, indeterminacy=0.3, falsity=0.2)
    >>> poly.replace("falsity", 3, 1.5)
    Traceback (most recent call last):
    ...
    ValueError: falsity[3] = 1.5 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1
    """

    _net: ControlNet  # the polygon is a one-column net (frozen by the net itself)

    def __init__(
        self,
        x: ArrayLike,
        y: ArrayLike,
        truth: ArrayLike,
        indeterminacy: ArrayLike,
        falsity: ArrayLike,
        provenance: Any = None,  # a mapping {field: labels} or None (checked at run time)
    ) -> None:
        columns = {}
        length = None
        for name, values in zip(FIELDS, (x, y, truth, indeterminacy, falsity)):
            if isinstance(values, (str, bytes)):
                raise TypeError(
                    f"{name} must be a sequence of real numbers, got a string"
                )
            arr = (
                np.asarray(values, dtype=object)
                if not isinstance(values, np.ndarray)
                else values
            )
            if arr.ndim != 1:
                raise ValueError(
                    f"{name} must be one-dimensional (n+1,), got shape {arr.shape}"
                )
            if length is None:
                length = arr.shape[0]
                if length == 0:
                    raise ValueError(
                        "x is empty; a control polygon needs at least one point"
                    )
            elif arr.shape[0] != length:
                raise ValueError(
                    f"{name} has length {arr.shape[0]}, expected {length} (the length of x)"
                )
            columns[name] = arr
        checked = check_fields(columns, 1, "control polygon")
        labels = check_provenance(provenance, checked["x"].shape)
        object.__setattr__(self, "_net", _column_net(checked, labels))

    # -- access ---------------------------------------------------------
    @property
    def x(self) -> NDArray[np.float64]:
        """x coordinates, shape (n+1,), read-only"""
        return self._net.x[:, 0]

    @property
    def y(self) -> NDArray[np.float64]:
        """y coordinates, shape (n+1,), read-only"""
        return self._net.y[:, 0]

    @property
    def truth(self) -> NDArray[np.float64]:
        """truth degrees in [0, 1]"""
        return self._net.truth[:, 0]

    @property
    def indeterminacy(self) -> NDArray[np.float64]:
        """indeterminacy degrees in [0, 1]"""
        return self._net.indeterminacy[:, 0]

    @property
    def falsity(self) -> NDArray[np.float64]:
        """falsity degrees in [0, 1]"""
        return self._net.falsity[:, 0]

    @property
    def provenance(self) -> dict[str, NDArray[np.object_]] | None:
        """Read-only mapping ``{field: labels of shape (n+1,)}``, or None without provenance."""
        prov = self._net.provenance
        return None if prov is None else {f: prov[f][:, 0] for f in FIELDS}

    def __len__(self) -> int:
        return self._net.shape[0]

    def __reduce__(
        self,
    ) -> tuple[Any, ...]:  # copy and pickle through the net (checked and frozen again)
        return (_polygon_from_net, (self._net,))

    def field(self, name: str) -> NDArray[np.float64]:
        """One of the five arrays by name (``"x"``, ``"y"``, ``"truth"``, ...)."""
        return self._net.field(name)[:, 0]

    def as_dict(self) -> dict[str, NDArray[np.float64]]:
        """The five arrays (read-only) keyed by field name."""
        return {f: self.field(f) for f in FIELDS}

    def as_array(self) -> NDArray[np.float64]:
        """A new ``(n+1, 5)`` float array, columns in the order ``x, y, truth, indeterminacy, falsity``."""
        return np.stack([self.field(f) for f in FIELDS], axis=1)

    def as_net(self) -> ControlNet:
        """The polygon as a one-column :class:`~nblib.ControlNet` of shape ``(n+1, 1)``."""
        return self._net

    def point(self, i: int) -> NeutrosophicPoint:
        """The control point ``P_i`` as a :class:`~nblib.NeutrosophicPoint`."""
        return self._net.point(_check_index(i, len(self)), 0)

    def points(self) -> list[NeutrosophicPoint]:
        """All control points as NeutrosophicPoint objects."""
        return [self.point(i) for i in range(len(self))]

    def replace(self, field: FieldName, i: int, value: float) -> ControlPolygon:
        """A new polygon with one entry changed; this one is left unchanged.

        Invalid values raise the same errors as the constructor.
        """
        i = _check_index(i, len(self))
        _checks.choice(field, "field", FIELDS)
        value = check_entry(field, value, f"{field}[{i}]")
        return ControlPolygon._from_net(self._net.replace(field, i, 0, value))

    @classmethod
    def _from_net(cls, net: ControlNet) -> ControlPolygon:
        poly = cls.__new__(cls)
        object.__setattr__(poly, "_net", net)
        return poly

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ControlPolygon):
            return NotImplemented
        return self._net == other._net

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"ControlPolygon({len(self)} points)"

    # -- constructors ----------------------------------------------------
    @classmethod
    def from_net(
        cls, net: ControlNet, *, i: int | None = None, j: int | None = None
    ) -> ControlPolygon:
        """Row ``i`` (points along w) or column ``j`` (points along u) of a control net.

        Examples
        --------
        >>> from nblib import paper_example
        >>> ControlPolygon.from_net(paper_example(), j=0).y.tolist()
        [16.0, 16.0, 16.0, 16.0]
        """
        if not isinstance(net, ControlNet):
            raise TypeError(f"net must be a ControlNet, got {type(net).__name__}")
        if (i is None) == (j is None):
            raise ValueError(f"give exactly one of i, j (got i = {i!r}, j = {j!r})")
        n, m = net.shape
        if i is not None:
            i = _check_index(i, n)
            cut: tuple[Any, Any] = (i, slice(None))
        else:
            j = _check_index(j, m)
            cut = (slice(None), j)
        columns: dict[str, Any] = {f: net.field(f)[cut] for f in FIELDS}
        return cls(**columns)

    @classmethod
    def from_points(
        cls, points: Iterable[NeutrosophicPoint | Mapping[str, float]]
    ) -> ControlPolygon:
        """Build a polygon from :class:`~nblib.NeutrosophicPoint` objects or mappings.

        Examples
        --------
        >>> p = NeutrosophicPoint(0, 0, truth=1, indeterminacy=0, falsity=0)
        >>> len(ControlPolygon.from_points([p, p, p]))
        3
        """
        if isinstance(points, (str, bytes)) or not hasattr(points, "__iter__"):
            raise TypeError(
                f"points must be a sequence of NeutrosophicPoint objects, got {type(points).__name__}"
            )
        points = [as_point(p, f"points[{i}]") for i, p in enumerate(points)]
        if not points:
            raise ValueError(
                "points is empty; a control polygon needs at least one point"
            )
        columns: dict[str, Any] = {f: [getattr(p, f) for p in points] for f in FIELDS}
        return cls(**columns)

    @classmethod
    def from_tuples(
        cls, items: Iterable[Any], *, order: str | Sequence[str]
    ) -> ControlPolygon:
        """Build a polygon from tuples ``<(x, y); a, b, c>`` with the memberships' ``order`` stated.

        Examples
        --------
        >>> poly = ControlPolygon.from_tuples(["<(0, 0); 0.4, 0.7, 0.2>", ((1, 2), 0.5, 0.1, 0.3)], order="TFI")
        >>> poly.falsity.tolist(), poly.indeterminacy.tolist()
        ([0.7, 0.1], [0.2, 0.3])
        """
        if isinstance(items, (str, bytes)):
            raise TypeError("items must be a sequence of tuples, got a single string")
        items = list(items)
        if not items:
            raise ValueError("items is empty; expected n+1 tuples")
        names = parse_membership_order(order)
        values = [parse_tuple(item, names, f"P[{i}]") for i, item in enumerate(items)]
        columns: dict[str, Any] = {f: [v[f] for v in values] for f in FIELDS}
        return cls(**columns)

    # -- JSON and CSV -----------------------------------------------------
    def to_json(self, indent: int | None = 1) -> str:
        """JSON text (floats by repr: the round trip is bit-exact, provenance included).

        Examples
        --------
        >>> poly = ControlPolygon([0, 1], [0, 1], [0.1, 0.2], [0.3, 0.4], [0.5, 0.6])
        >>> ControlPolygon.from_json(poly.to_json()) == poly
        True
        """
        doc = {
            "format": "nblib.ControlPolygon",
            "version": _POLYGON_VERSION,
            "length": len(self),
        }
        doc.update({f: self.field(f).tolist() for f in FIELDS})
        if self.provenance is not None:
            doc["provenance"] = {f: self.provenance[f].tolist() for f in FIELDS}
        return json.dumps(doc, indent=indent, allow_nan=False)

    @classmethod
    def from_json(cls, text: str | bytes) -> ControlPolygon:
        """Read :meth:`to_json` output.

        Duplicated keys, an unknown ``version`` and unknown keys are refused
        (``ValueError``), as :meth:`nblib.ControlNet.from_json` does.
        """
        text = _checks.text(text, "text")
        try:
            doc = json.loads(text, object_pairs_hook=_checks.unique_keys)
        except json.JSONDecodeError as exc:
            raise ValueError(f"not valid JSON: {exc}") from None
        except RecursionError:
            raise ValueError(
                "not a ControlPolygon document: JSON nested too deeply"
            ) from None
        if not isinstance(doc, dict) or doc.get("format") != "nblib.ControlPolygon":
            raise ValueError(
                "JSON is not an nblib.ControlPolygon document (missing 'format': 'nblib.ControlPolygon')"
            )
        version = doc.get("version", _POLYGON_VERSION)
        if isinstance(version, bool) or version != _POLYGON_VERSION:
            raise ValueError(
                f"JSON version = {version!r}; this nblib reads version {_POLYGON_VERSION}"
            )
        unknown = sorted(str(k) for k in set(doc) - set(_POLYGON_KEYS))
        if unknown:
            raise ValueError(
                f"JSON has unknown keys {unknown[:5]}; an nblib.ControlPolygon document has "
                f"{', '.join(_POLYGON_KEYS)}"
            )
        missing = [f for f in FIELDS if f not in doc]
        if missing:
            raise ValueError(f"JSON lacks the fields {missing}")
        provenance = doc.get("provenance")
        if provenance is not None:
            _checks.mapping(provenance, "provenance")
        poly = cls(**{f: doc[f] for f in FIELDS}, provenance=provenance)
        if "length" in doc and (
            isinstance(doc["length"], bool) or doc["length"] != len(poly)
        ):
            raise ValueError(
                f"JSON says length {doc['length']!r:.40} but the arrays have length {len(poly)}"
            )
        return poly

    def to_csv(self) -> str:
        """CSV text, one row per point: ``i, x, y, truth, indeterminacy, falsity`` (floats by repr).

        Examples
        --------
        >>> print(ControlPolygon([0, 1], [0, 1], [0.1, 0.2], [0.3, 0.4], [0.5, 0.6]).to_csv(), end="")
        i,x,y,truth,indeterminacy,falsity
        0,0.0,0.0,0.1,0.3,0.5
        1,1.0,1.0,0.2,0.4,0.6
        """
        # the net's CSV has an extra column j (always 0): drop it (provenance columns are kept)
        rows = list(csv.reader(io.StringIO(self._net.to_csv())))
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        for row in rows:
            writer.writerow(row[:1] + row[2:])
        return buffer.getvalue()

    @classmethod
    def from_csv(cls, text: str | bytes) -> ControlPolygon:
        """Read :meth:`to_csv` output; every index ``i`` must appear exactly once."""
        text = _checks.text(text, "text")
        try:
            reader = csv.reader(io.StringIO(text))
            table = [
                (reader.line_num, row) for row in reader if row
            ]  # the line numbers of the text
        except csv.Error as exc:
            raise ValueError(f"not valid CSV: {exc}") from None
        if not table:
            raise ValueError("CSV is empty")
        header = [h.strip() for h in table[0][1]]
        if "j" in header:
            raise ValueError(
                "CSV has a column j: that is a control net (use ControlNet.from_csv)"
            )
        if "i" not in header:
            raise ValueError(f"CSV lacks the column 'i'; header is {header}")
        has_prov = check_csv_header(header, ("i",))
        rows = []
        for number, cells in table[1:]:
            if len(cells) != len(header):
                raise ValueError(
                    f"CSV line {number} has {len(cells)} cells; the header has {len(header)}"
                )
            row = dict(zip(header, cells))
            try:
                i = int(row["i"])
            except ValueError:
                raise ValueError(
                    f"CSV line {number}: i = {row['i']!r} is not an integer"
                ) from None
            rows.append((i, number, row))
        if not rows:
            raise ValueError("CSV has a header but no points")
        n = max(i for i, _, _ in rows) + 1
        if sorted(i for i, _, _ in rows) != list(range(n)):
            raise ValueError(f"CSV must list every index i of {n} points exactly once")
        rows.sort(key=lambda r: r[0])
        columns = {
            f: [parse_number(row[f], f"CSV line {k}, column {f}") for _, k, row in rows]
            for f in FIELDS
        }
        provenance = None
        if has_prov:
            provenance = {f: [row[f"{f}_source"] for _, _, row in rows] for f in FIELDS}
        return cls(**columns, provenance=provenance)


def _polygon_from_net(net: ControlNet) -> ControlPolygon:
    return ControlPolygon._from_net(net)


@frozen(eq=False)
class Hodograph(Frozen):
    """The derivative of a (non-rational) curve as a B-spline of order ``order - 1``.

    ``control`` maps each field to its control values ``Q_i`` (differences of
    the curve's control values, see :func:`nblib.refine.hodograph`).  They are
    rates, not degrees, so the hodograph is not an :class:`NBSplineCurve`.
    Frozen: read-only arrays, a read-only mapping; copies and pickles work.
    """

    knots: NDArray[np.float64]
    order: int
    control: Mapping[str, NDArray[np.float64]]

    def evaluate(self, t: ArrayLike) -> CurvePoints:
        """The derivative ``C'(t)`` of every field, as :class:`CurvePoints`."""
        knots = np.asarray(self.knots, dtype=np.float64)
        params: NDArray[np.float64] = _spline.params(
            t, "t", *parameter_range(knots, self.order)
        )
        control = np.stack([self.control[f] for f in FIELDS], axis=1)
        e = _spline.scale_exponent(
            control
        )  # exact power-of-two scaling near the largest float
        with np.errstate(over="ignore", invalid="ignore"):
            values = np.ldexp(
                _spline.evaluate(params, knots, self.order, np.ldexp(control, -e)), e
            )
        _check_finite(values, "Hodograph.evaluate")
        return CurvePoints._adopt(t=params, **dict(zip(FIELDS, values)))


def _check_finite(values: NDArray[np.float64], where: str) -> None:
    _spline.check_finite(
        values,
        where,
        "the true values are larger than 1.8e308: control values near the largest float, or a derivative "
        "over very short knot spans); rescale the control polygon or the parameters",
    )


def polygon_from_array(control: ArrayLike) -> ControlPolygon:
    """A :class:`ControlPolygon` from an ``(n+1, 5)`` array (columns in FIELDS order).

    Memberships off [0, 1] by rounding only are clipped (see
    :func:`nblib.refine.clean_memberships`).
    """
    control = np.asarray(control, dtype=np.float64)
    return ControlPolygon(
        **_refine.clean_memberships({f: control[:, a] for a, f in enumerate(FIELDS)})
    )


@frozen(eq=False, repr=False)
class NBSplineCurve(Frozen):
    """A neutrosophic B-spline (optionally rational) curve over a control polygon.

    Parameters
    ----------
    polygon : ControlPolygon
        The ``n + 1`` neutrosophic control points.
    order : int
        Order ``k`` (``degree = k - 1``), ``1 <= order <= n + 1``.
    knots : array_like or {"clamped", "uniform"}, optional
        Knot vector of length ``n + 1 + order``; default clamped uniform on
        [0, 1] (the curve starts at ``P_0`` and ends at ``P_n``).
    weights : array_like, shape (n+1,), optional
        Positive weights (a rational curve); equal weights cancel and are
        stored as ``None``.

    Attributes
    ----------
    polygon, order, knots, weights
        Read-only; ``weights`` is ``None`` for a (non-rational) B-spline curve.

    Notes
    -----
    Evaluation is span by span, as for surfaces: at each parameter only the
    ``order`` basis functions of its knot span are computed and combined with
    their control points (no ``len(t) x (n+1)`` basis matrix; :meth:`basis`
    still gives that matrix for the lesson).  Control values near the largest
    float are rescaled by a power of two on the way, so finite input gives
    finite values; a derivative whose true value is beyond the float range is
    a ``ValueError``.

    Derivatives: ``evaluate(t, derivative=d)`` gives the d-th derivative of
    every field (rational curves too, by the quotient rule);
    :meth:`hodograph` gives the first derivative of a non-rational curve as a
    B-spline of its own (its control values are rates, not memberships, so it
    is a :class:`Hodograph`, not an ``NBSplineCurve``).

    Examples
    --------
    >>> poly = ControlPolygon(x=[0, 1, 2, 3], y=[0, 2, 2, 0],
    ...                       truth=[0.9, 0.7, 0.4, 0.2],
    ...                       indeterminacy=[0.1, 0.3, 0.3, 0.1],
    ...                       falsity=[0.0, 0.2, 0.5, 0.8])
    >>> curve = NBSplineCurve(poly, order=3)
    >>> curve.knots.tolist()
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    >>> c = curve.evaluate([0.0, 0.5, 1.0])
    >>> c.x.tolist(), c.truth.round(12).tolist()   # ends interpolated; N(0.5) = (0, 1/2, 1/2, 0)
    ([0.0, 1.5, 3.0], [0.9, 0.55, 0.2])

    Refinement gives a new curve with the same values:

    >>> finer = curve.insert_knot(0.25).elevate_degree()
    >>> finer.order, len(finer.polygon)
    (4, 8)
    >>> bool(np.allclose(finer.evaluate([0.1, 0.7]).truth, curve.evaluate([0.1, 0.7]).truth))
    True
    """

    polygon: ControlPolygon
    order: int
    knots: NDArray[np.float64] = None  # type: ignore[assignment]  # resolved by __post_init__
    weights: NDArray[np.float64] | None = None

    if (
        TYPE_CHECKING
    ):  # what the constructor accepts (the fields hold the checked values)

        def __init__(
            self,
            polygon: ControlPolygon,
            order: int,
            knots: KnotKind | KnotsLike | None = None,
            weights: ArrayLike | None = None,
        ) -> None: ...

    def __post_init__(self) -> None:
        if not isinstance(self.polygon, ControlPolygon):
            raise TypeError(
                f"polygon must be a ControlPolygon, got {type(self.polygon).__name__}"
            )
        n_ctrl = len(self.polygon)
        order, _ = _checks.order(self.order, n_ctrl)
        object.__setattr__(self, "order", order)
        object.__setattr__(self, "knots", resolve_knots(self.knots, n_ctrl, order))
        object.__setattr__(self, "weights", _spline.weights(self.weights, (n_ctrl,)))
        super().__post_init__()  # freezes the arrays; copies and pickles go through the constructor

    @property
    def degree(self) -> int:
        """``order - 1``."""
        return self.order - 1

    @property
    def range(self) -> tuple[float, float]:
        """Parameter range ``(t_{order-1}, t_{n+1})`` on which the basis sums to one."""
        return parameter_range(self.knots, self.order)

    def params(self, n: int = 101) -> NDArray[np.float64]:
        """``n`` equally spaced parameters over :attr:`range`."""
        lo, hi = self.range
        return np.linspace(lo, hi, n)

    def basis(self, t: ArrayLike, derivative: int = 0) -> NDArray[np.float64]:
        """The dense basis matrix ``N`` (``len(t) x (n+1)``) at ``t``.

        The lesson's matrix; :meth:`evaluate` does not need it.
        """
        return basis_matrix(t, self.knots, self.order, derivative, name="t")

    def influence(self, i: int) -> tuple[float, float]:
        """Parameter interval where control point ``P_i`` acts (local control).

        Examples
        --------
        >>> poly = ControlPolygon([0, 1, 2, 3], [0, 1, 1, 0], [0.5] * 4, [0.5] * 4, [0.5] * 4)
        >>> NBSplineCurve(poly, 3).influence(0)
        (0.0, 0.5)
        """
        return support(self.knots, self.order, _check_index(i, len(self.polygon)))

    def evaluate(self, t: ArrayLike, derivative: int = 0) -> CurvePoints:
        """Every field at the parameters ``t`` (or its ``derivative``-th derivative).

        Parameters
        ----------
        t : array_like
            Parameters inside :attr:`range`.
        derivative : int, optional
            ``0 <= derivative <= degree``.

        Returns
        -------
        CurvePoints
            ``x, y, truth, indeterminacy, falsity`` of shape ``(len(t),)``.

        Examples
        --------
        >>> poly = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
        >>> curve = NBSplineCurve(poly, 3)                     # a quadratic Bezier
        >>> curve.evaluate([0.0, 1.0], derivative=1).x.tolist()  # 2 (P1 - P0), 2 (P2 - P1)
        [2.0, 4.0]
        """
        derivative = _checks.integer(
            derivative, "derivative", minimum=0, maximum=self.degree
        )
        params: NDArray[np.float64] = _spline.params(t, "t", *self.range)
        values = self._values(params, derivative)
        return CurvePoints._adopt(t=params, **dict(zip(FIELDS, values)))

    def _values(self, t: NDArray[np.float64], derivative: int) -> NDArray[np.float64]:
        """``(5, len(t))`` values of every field (span by span; no dense basis matrix)."""
        P = self.polygon.as_array()
        rational = self.weights is not None
        if self.weights is not None:
            w = self.weights / np.max(
                self.weights
            )  # scale-free quotient; keeps w * P finite
            P = np.concatenate([P * w[:, None], w[:, None]], axis=1)
        e = _spline.scale_exponent(
            P[:, :5]
        )  # a power of two (exact); 0 unless near overflow
        if e:
            P[:, :5] = np.ldexp(P[:, :5], -e)
        with np.errstate(over="ignore", invalid="ignore"):
            if not rational:
                values = self._span_values(t, P, derivative)
            else:
                parts = [self._span_values(t, P, a) for a in range(derivative + 1)]
                # quotient rule: C^(d) = (A^(d) - sum_{a=1}^{d} binom(d, a) w^(a) C^(d-a)) / w
                C: list[NDArray[np.float64]] = []
                for d in range(derivative + 1):
                    value = parts[d][:-1] - sum(
                        comb(d, a) * parts[a][-1] * C[d - a] for a in range(1, d + 1)
                    )
                    C.append(value / parts[0][-1])
                values = C[derivative]
            if e:
                values = np.ldexp(values, e)
        if derivative == 0 and e:
            # a value is a convex combination of the control values: only rounding can pass them
            Pf = self.polygon.as_array()
            values = np.clip(values, Pf.min(axis=0)[:, None], Pf.max(axis=0)[:, None])
        elif derivative:
            _check_finite(values, "evaluate")
        return values

    def _span_values(
        self, t: NDArray[np.float64], P: NDArray[np.float64], derivative: int
    ) -> NDArray[np.float64]:
        """``(d, len(t))`` values of the ``derivative``-th derivative of the spline with control ``P``."""
        knots, order, control = self.knots, self.order, P
        if derivative:
            knots, order, control = _spline.derivative_control(
                np.asarray(knots), order, control, derivative
            )
        return _spline.evaluate(t, knots, order, control)

    def de_boor(self, t: float) -> DeBoorScheme:
        """De Boor's scheme at ``t`` for all fields at once (columns ``x, y, truth, indeterminacy, falsity``).

        Non-rational curves only (for a rational one, run :func:`nblib.de_boor`
        on the homogeneous points ``(w P, w)``).

        Examples
        --------
        >>> poly = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
        >>> NBSplineCurve(poly, 3).de_boor(0.5).point.tolist()
        [1.25, 1.0, 0.55, 0.1, 0.5]
        """
        if self.weights is not None:
            raise ValueError(
                "de_boor() is for non-rational curves; use nblib.de_boor on (w*P, w) for a rational one"
            )
        return de_boor(self.knots.tolist(), self.order, self.polygon.as_array(), t)

    def _from_refinement(self, result: _refine.Refinement, order: int) -> NBSplineCurve:
        return NBSplineCurve(
            polygon_from_array(result.control), order, result.knots, result.weights
        )

    def insert_knot(self, t: float, times: int = 1) -> NBSplineCurve:
        """The same curve with the knot ``t`` inserted ``times`` times (Boehm's algorithm).

        Raises
        ------
        ValueError
            ``t`` outside :attr:`range`, or its multiplicity would exceed the order.

        Examples
        --------
        >>> poly = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
        >>> new = NBSplineCurve(poly, 3).insert_knot(0.5)
        >>> new.knots.tolist(), new.polygon.x.tolist()
        ([0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0], [0.0, 0.5, 2.0, 3.0])
        """
        result = _refine.insert_knot(
            self.knots, self.order, self.polygon.as_array(), t, times, self.weights
        )
        return self._from_refinement(result, self.order)

    def refine(self, values: Iterable[float]) -> NBSplineCurve:
        """The same curve with every value of ``values`` inserted once (knot refinement).

        Examples
        --------
        >>> poly = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
        >>> len(NBSplineCurve(poly, 3).refine([0.25, 0.5, 0.75]).polygon)
        6
        """
        result = _refine.refine(
            self.knots, self.order, self.polygon.as_array(), values, self.weights
        )
        return self._from_refinement(result, self.order)

    def elevate_degree(self, times: int = 1) -> NBSplineCurve:
        """The same curve with the order raised by ``times`` (each distinct knot repeated ``times`` more).

        The range stays: an unclamped knot vector is first clamped to it
        (:func:`nblib.refine.clamp`), so the knots outside the range go.

        Examples
        --------
        >>> poly = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
        >>> cubic = NBSplineCurve(poly, 3).elevate_degree()
        >>> cubic.order, cubic.knots.tolist()
        (4, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0])
        >>> cubic.polygon.truth.round(12).tolist()   # (0.2, (0.2 + 2 * 0.8) / 3, (2 * 0.8 + 0.4) / 3, 0.4)
        [0.2, 0.6, 0.666666666667, 0.4]
        """
        times = _checks.integer(times, "times", minimum=1)
        result = _refine.elevate_degree(
            self.knots,
            self.order,
            self.polygon.as_array(),
            times,
            self.weights,
            keep_range=True,
        )
        return self._from_refinement(result, self.order + times)

    def hodograph(self) -> Hodograph:
        """The first derivative as a B-spline of order ``order - 1`` (non-rational curves).

        Examples
        --------
        >>> poly = ControlPolygon([0, 1, 3], [0, 2, 0], [0.2, 0.8, 0.4], [0.1] * 3, [0.5] * 3)
        >>> d = NBSplineCurve(poly, 3).hodograph()
        >>> d.order, d.control["x"].tolist(), d.control["truth"].round(12).tolist()
        (2, [2.0, 4.0], [1.2, -0.8])
        """
        if self.weights is not None:
            raise ValueError(
                "hodograph() is for non-rational curves; use evaluate(t, derivative=1) for a rational one"
            )
        P = self.polygon.as_array()
        e = _spline.scale_exponent(P)  # exact power of two; 0 unless near overflow
        result = _refine.hodograph(self.knots, self.order, np.ldexp(P, -e))
        with np.errstate(over="ignore", invalid="ignore"):
            control = np.ldexp(np.asarray(result.control, dtype=np.float64), e)
        _check_finite(control.T, "hodograph")
        return Hodograph(
            knots=np.asarray(result.knots, dtype=np.float64),
            order=self.order - 1,
            control={f: control[:, a] for a, f in enumerate(FIELDS)},
        )

    def __repr__(self) -> str:
        kind = "rational " if self.weights is not None else ""
        return f"NBSplineCurve({kind}{len(self.polygon)} points, order={self.order}, knots={self.knots.tolist()})"
