"""Neutrosophic points and the neutrosophic control net (NCNR, Definitions 4–6).

A neutrosophic control point carries a position ``(x, y)`` and three
independent membership degrees, each in [0, 1]: ``truth``, ``indeterminacy``
and ``falsity``.  Their sum is therefore in [0, 3] (equation (4)); no other
constraint ties them together.

The paper prints its tuples as ``<(x, y); T, F, I>`` (falsity before
indeterminacy, see notebook 16, item 9), while Definition 1 writes
``<T, I, F>``.  Everything here is stored and accessed **by name**; the
tuple readers require the order to be stated.
"""

from __future__ import annotations

import csv
import io
import json
import re
import types
from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks
from ._checks import NetIndexError
from ._frozen import Frozen, frozen

__all__ = [
    "MEMBERSHIP_NAMES",
    "FIELDS",
    "NeutrosophicPoint",
    "ControlNet",
    "check_membership",
    "parse_membership_order",
    "NetIndexError",
    "check_fields",
    "check_provenance",
    "check_entry",
    "as_point",
    "parse_tuple",
    "parse_number",
    "check_csv_header",
]

MembershipName = Literal["truth", "indeterminacy", "falsity"]
FieldName = Literal["x", "y", "truth", "indeterminacy", "falsity"]
MEMBERSHIP_NAMES = ("truth", "indeterminacy", "falsity")
"""The three memberships, in the order of Definition 1 (the one tuple of their names)."""
FIELDS = ("x", "y") + MEMBERSHIP_NAMES
"""The five fields of a control point: the position and the three memberships."""
_LETTERS = {"T": "truth", "I": "indeterminacy", "F": "falsity"}
PROVENANCE_KINDS = ("printed", "corrected", "reconstructed", "user")
FORMAT_VERSION = 1  # of the JSON document written by ControlNet.to_json
_MAX_FIELD = 1000  # characters in one CSV cell or tuple slot


def check_membership(value: object, name: str = "membership") -> float:
    """Return ``float(value)`` if it is a real number in [0, 1], else raise.

    Examples
    --------
    >>> check_membership(0.3, "truth")
    0.3
    >>> check_membership(1.5, "truth")
    Traceback (most recent call last):
    ...
    ValueError: truth = 1.5 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1
    """
    return _checks.membership(value, name)


def _membership_order(order: object, name: str = "order") -> tuple[str, ...]:
    """The three membership names in the stated order (letters or names)."""
    if order is None:
        raise TypeError(
            f"{name} is required: say what the tuple slots are, e.g. 'TFI' (truth, falsity, indeterminacy)"
        )
    if isinstance(order, (set, frozenset, Mapping)) or type(order).__name__.startswith(
        "dict_"
    ):
        raise TypeError(
            f"{name} = {_checks._describe(order)} is unordered ({type(order).__name__}); "
            "give a string such as 'TFI' or an ordered sequence (list or tuple)"
        )
    if isinstance(order, str):
        items = [c for c in re.split(r"[\s,<>]+", order) if c]
        if len(items) == 1 and len(items[0]) == 3:
            items = list(items[0])
    elif isinstance(order, (list, tuple)):
        items = list(order)
        for i, it in enumerate(items):
            if not isinstance(it, str):
                raise TypeError(
                    f"{name}[{i}] = {_checks._describe(it)} is not a string; expected 'T', 'I', 'F' or a name"
                )
    else:
        raise TypeError(
            f"{name} = {_checks._describe(order)} ({type(order).__name__}); "
            "expected a string such as 'TFI' or a list/tuple of letters or names"
        )
    names = tuple(
        _LETTERS.get(it.upper(), it.lower()) if len(it) == 1 else it.lower()
        for it in items
    )
    if sorted(names) != sorted(MEMBERSHIP_NAMES):
        raise ValueError(
            f"{name} = {order!r}; expected a permutation of T, I, F "
            f"(e.g. 'TFI' for the paper's <(x, y); T, F, I> tuples)"
        )
    return names


def parse_membership_order(order: str | Sequence[str]) -> tuple[str, ...]:
    """Normalise a stated tuple order to a tuple of membership names.

    Accepts a string of letters (``"TFI"``, ``"T,F,I"``) or an ordered
    sequence (list or tuple) of letters or names.  Unordered collections
    (``set``, dict views) and ``None`` are a ``TypeError``: the slots would
    depend on hash order.

    Examples
    --------
    >>> parse_membership_order("TFI")
    ('truth', 'falsity', 'indeterminacy')
    >>> parse_membership_order(("truth", "indeterminacy", "falsity"))
    ('truth', 'indeterminacy', 'falsity')
    """
    return _membership_order(order)


@frozen
class NeutrosophicPoint(Frozen):
    """One neutrosophic control point ``<(x, y); truth, indeterminacy, falsity>``.

    Examples
    --------
    >>> NeutrosophicPoint(-16, 16, truth=0.4, indeterminacy=0.2, falsity=0.7)
    NeutrosophicPoint(x=-16.0, y=16.0, truth=0.4, indeterminacy=0.2, falsity=0.7)
    """

    x: float
    y: float
    truth: float
    indeterminacy: float
    falsity: float

    def __post_init__(self) -> None:
        for name in ("x", "y"):
            object.__setattr__(self, name, _checks.real(getattr(self, name), name))
        for name in MEMBERSHIP_NAMES:
            object.__setattr__(self, name, check_membership(getattr(self, name), name))
        super().__post_init__()

    def as_tuple(self, order: str | Sequence[str] = "TIF") -> tuple[Any, ...]:
        """``((x, y), m1, m2, m3)`` with memberships in the stated order."""
        return ((self.x, self.y),) + tuple(
            getattr(self, n) for n in parse_membership_order(order)
        )


_TUPLE_RE = re.compile(
    r"^\s*<?\s*\(\s*(?P<x>[^,()]+?)\s*,\s*(?P<y>[^,()]+?)\s*\)\s*;\s*(?P<rest>[^<>]*?)\s*>?\s*$"
)


def parse_number(text: str | None, where: str) -> float:
    """``float(text)`` of one CSV cell or tuple slot; ``where`` names it in the message."""
    if text is None:  # e.g. a CSV row with fewer cells than the header
        raise ValueError(f"{where}: the value is missing")
    if not text.strip():
        raise ValueError(f"{where}: the value is empty")
    if len(text) > _MAX_FIELD:
        raise ValueError(
            f"{where}: a field of {len(text)} characters is too long for a number"
        )
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"{where}: {text!r} is not a number") from None


@frozen(eq=False, repr=False)
class ControlNet(Frozen):
    """The neutrosophic control net relation (NCNR): a grid of neutrosophic points.

    Five arrays of one shape ``(n+1, m+1)``; index ``i`` runs along u and
    ``j`` along w, so ``truth[i, j]`` is the truth degree of ``P_ij``.  The
    arrays are copied on construction into immutable memory (:mod:`nblib._frozen`:
    even ``net.truth.flags.writeable = True`` is refused) and attributes
    cannot be set: a net never changes after it is built (use
    :meth:`replace` for an edited copy).  ``copy``, ``deepcopy`` and
    ``pickle`` go through the constructor and its checks.

    Parameters
    ----------
    x, y : array_like, shape (n+1, m+1)
        Finite coordinates of the control points.
    truth, indeterminacy, falsity : array_like, shape (n+1, m+1)
        Membership degrees, each finite and in [0, 1].
    provenance : dict, optional
        Per-entry origin labels, ``{field: array of str}`` with fields from
        ``("x", "y", "truth", "indeterminacy", "falsity")``; each label one of
        ``"printed"``, ``"corrected"``, ``"reconstructed"``, ``"user"``.

    Raises
    ------
    ValueError, TypeError
        Naming the first offending entry, e.g. ``truth[2, 1] = 1.2 is outside [0, 1]``.

    Examples
    --------
    >>> net = ControlNet([[0, 0], [1, 1]], [[0, 1], [0, 1]],
    ...                  truth=[[0.1, 0.2], [0.3, 0.4]],
    ...                  indeterminacy=[[0.0, 0.0], [0.5, 0.5]],
    ...                  falsity=[[0.9, 0.8], [0.7, 0.6]])
    >>> net.shape
    (2, 2)
    >>> float(net.truth[1, 0])
    0.3
    >>> net.replace("truth", 1, 0, 1.2)
    Traceback (most recent call last):
    ...
    ValueError: truth[1, 0] = 1.2 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1
    """

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    truth: NDArray[np.float64]
    indeterminacy: NDArray[np.float64]
    falsity: NDArray[np.float64]
    provenance: types.MappingProxyType[str, NDArray[np.object_]] | None = None

    if (
        TYPE_CHECKING
    ):  # what the constructor accepts (the fields hold the checked arrays)

        def __init__(
            self,
            x: ArrayLike,
            y: ArrayLike,
            truth: ArrayLike,
            indeterminacy: ArrayLike,
            falsity: ArrayLike,
            provenance: Any = None,  # a mapping {field: labels} or None (checked at run time)
        ) -> None: ...

    def __post_init__(self) -> None:
        data = check_fields({f: getattr(self, f) for f in FIELDS}, 2, "control net")
        for name, arr in data.items():
            object.__setattr__(self, name, arr)
        prov = check_provenance(self.provenance, data["x"].shape)
        object.__setattr__(self, "provenance", prov)
        super().__post_init__()  # read-only arrays in immutable memory, provenance a read-only mapping

    @property
    def shape(self) -> tuple[int, int]:
        """``(n+1, m+1)``: points along u, points along w."""
        return self.x.shape

    def field(self, name: str) -> NDArray[np.float64]:
        """One of the five arrays by name (``"x"``, ``"y"``, ``"truth"``, ...)."""
        return getattr(self, _checks.choice(name, "field", FIELDS))

    def as_dict(self) -> dict[str, NDArray[np.float64]]:
        """The five arrays (read-only views) keyed by field name."""
        return {f: getattr(self, f) for f in FIELDS}

    def point(self, i: int, j: int) -> NeutrosophicPoint:
        """The control point ``P_ij`` as a :class:`NeutrosophicPoint`."""
        i, j = self._index(i, j)
        return NeutrosophicPoint(*(float(getattr(self, f)[i, j]) for f in FIELDS))

    def _index(self, i: int, j: int) -> tuple[int, int]:
        """``(int(i), int(j))`` of a control point; bools and floats are a TypeError naming i or j."""
        n, m = self.shape
        i = _checks.integer(i, "i")
        j = _checks.integer(j, "j")
        if not (0 <= i < n and 0 <= j < m):
            raise NetIndexError(
                f"P[{i}, {j}] is outside the net of shape {self.shape}; expected 0 <= i < {n}, 0 <= j < {m}"
            )
        return i, j

    def points(self) -> list[NeutrosophicPoint]:
        """All control points, row by row (i major), as NeutrosophicPoint objects."""
        n, m = self.shape
        return [self.point(i, j) for i in range(n) for j in range(m)]

    def replace(
        self, field: str, i: int, j: int, value: float, label: str = "user"
    ) -> ControlNet:
        """A new net with one entry changed; this net is left unchanged.

        Invalid values raise the same errors as the constructor.
        """
        _checks.choice(field, "field", FIELDS)
        i, j = self._index(i, j)
        value = check_entry(field, value, f"{field}[{i}, {j}]")
        if self.provenance is not None:
            _checks.choice(label, "label", PROVENANCE_KINDS)
        data: dict[str, Any] = {f: np.array(getattr(self, f)) for f in FIELDS}
        data[field][i, j] = value
        prov = None
        if self.provenance is not None:
            prov = {f: np.array(a) for f, a in self.provenance.items()}
            prov[field][i, j] = label
        return ControlNet(**data, provenance=prov)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ControlNet):
            return NotImplemented
        same = all(
            getattr(self, f).shape == getattr(other, f).shape
            and np.array_equal(
                getattr(self, f).view(np.uint64), getattr(other, f).view(np.uint64)
            )
            for f in FIELDS
        )
        if self.provenance is None or other.provenance is None:
            return same and self.provenance is other.provenance
        return same and all(
            np.array_equal(self.provenance[f], other.provenance[f]) for f in FIELDS
        )

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"ControlNet(shape={self.shape}, provenance={'yes' if self.provenance else 'no'})"

    # -- constructors ----------------------------------------------------
    @classmethod
    def from_points(
        cls,
        points: Iterable[NeutrosophicPoint | Mapping[str, float]],
        shape: Sequence[int],
    ) -> ControlNet:
        """Build a net from ``(n+1)*(m+1)`` points listed row by row (i major).

        Each point is a :class:`NeutrosophicPoint` or a mapping with the keys
        ``x, y, truth, indeterminacy, falsity``.

        Examples
        --------
        >>> p = NeutrosophicPoint(0, 0, truth=1, indeterminacy=0, falsity=0)
        >>> ControlNet.from_points([p, p, p, p], (2, 2)).shape
        (2, 2)
        """
        if (
            isinstance(shape, (str, bytes))
            or not hasattr(shape, "__len__")
            or len(shape) != 2
        ):
            raise TypeError(f"shape must be a pair (n+1, m+1), got {shape!r}")
        n, m = (
            _checks.integer(v, f"shape[{a}]", minimum=1) for a, v in enumerate(shape)
        )
        if isinstance(points, (str, bytes)):
            raise TypeError(
                "points must be a sequence of NeutrosophicPoint or mappings, got a string"
            )
        points = list(points)
        if len(points) != n * m:
            raise ValueError(
                f"got {len(points)} points for a net of shape {shape}; expected {n * m}"
            )
        cols: dict[str, Any] = {f: np.empty((n, m)) for f in FIELDS}
        for k, p in enumerate(points):
            i, j = divmod(k, m)
            p = as_point(p, f"points[{k}]", f" (P[{i}, {j}])")
            for f in FIELDS:
                cols[f][i, j] = getattr(p, f)
        return cls(**cols)

    @classmethod
    def from_tuples(
        cls, rows: Sequence[Sequence[Any]], *, order: str | Sequence[str]
    ) -> ControlNet:
        """Build a net from the paper's tuples ``<(x, y); a, b, c>``.

        Parameters
        ----------
        rows : nested sequence, shape (n+1, m+1)
            ``rows[i][j]`` is ``((x, y), a, b, c)`` or the string
            ``"<(x, y); a, b, c>"``.
        order : str or sequence, keyword-only, required
            What ``a, b, c`` are, e.g. ``"TFI"`` for the paper's section 4
            (truth, falsity, indeterminacy).  There is no default on purpose.

        Examples
        --------
        >>> net = ControlNet.from_tuples([["<(-16, 16); 0.4, 0.7, 0.2>"]], order="TFI")
        >>> float(net.truth[0, 0]), float(net.falsity[0, 0]), float(net.indeterminacy[0, 0])
        (0.4, 0.7, 0.2)
        """
        names = _membership_order(order)
        if isinstance(rows, (str, bytes)) or not hasattr(rows, "__iter__"):
            raise TypeError(
                f"rows must be a nested sequence of tuples, got {type(rows).__name__}"
            )
        rows = list(rows)
        if not rows:
            raise ValueError("rows is empty; expected (n+1) rows of (m+1) tuples")
        for i, row in enumerate(rows):
            if isinstance(row, (str, bytes)) or not hasattr(row, "__len__"):
                raise TypeError(f"rows[{i}] = {row!r:.60} is not a sequence of tuples")
        m = len(rows[0])
        cols: dict[str, Any] = {f: np.empty((len(rows), m)) for f in FIELDS}
        for i, row in enumerate(rows):
            if len(row) != m:
                raise ValueError(
                    f"rows is ragged: row {i} has {len(row)} tuples, row 0 has {m}"
                )
            for j, item in enumerate(row):
                for f, v in parse_tuple(item, names, f"P[{i}, {j}]").items():
                    cols[f][i, j] = v
        return cls(**cols)

    # -- JSON and CSV -----------------------------------------------------
    def to_json(self, indent: int | None = 1) -> str:
        """JSON text; floats are written by repr, so reading it back is bit-exact.

        Examples
        --------
        >>> from nblib import paper_example
        >>> ControlNet.from_json(paper_example().to_json()) == paper_example()
        True
        """
        doc = {
            "format": "nblib.ControlNet",
            "version": FORMAT_VERSION,
            "shape": list(self.shape),
            "index": "P[i][j]: i along u, j along w",
        }
        for f in FIELDS:
            doc[f] = getattr(self, f).tolist()
        if self.provenance is not None:
            doc["provenance"] = {f: self.provenance[f].tolist() for f in FIELDS}
        return json.dumps(doc, indent=indent, allow_nan=False)

    @classmethod
    def from_json(cls, text: str | bytes) -> ControlNet:
        """Read :meth:`to_json` output; no value is coerced (ints are fine, strings are not).

        A UTF-8 byte-order mark is accepted; duplicated keys, an unknown
        ``version``, nesting deeper than a net needs and non-numeric entries
        are refused with a ``ValueError``/``TypeError``.
        """
        text = _checks.text(text, "text")
        try:
            doc = json.loads(text, object_pairs_hook=_checks.unique_keys)
        except json.JSONDecodeError as exc:
            raise ValueError(f"not valid JSON: {exc}") from None
        except RecursionError:
            raise ValueError(
                "not a ControlNet document: JSON nested too deeply"
            ) from None
        if not isinstance(doc, dict) or doc.get("format") != "nblib.ControlNet":
            raise ValueError(
                "JSON is not an nblib.ControlNet document (missing 'format': 'nblib.ControlNet')"
            )
        version = doc.get("version", FORMAT_VERSION)
        if isinstance(version, bool) or version != FORMAT_VERSION:
            raise ValueError(
                f"JSON version = {version!r}; this nblib reads version {FORMAT_VERSION}"
            )
        missing = [f for f in FIELDS if f not in doc]
        if missing:
            raise ValueError(f"JSON lacks the fields {missing}")
        unknown = sorted(
            set(doc)
            - set(FIELDS)
            - {"format", "version", "shape", "index", "provenance"}
        )
        if unknown:
            raise ValueError(
                f"JSON has unknown keys {unknown[:5]}; an nblib.ControlNet document has {list(FIELDS)}, "
                "format, version, shape, index and provenance"
            )
        provenance = doc.get("provenance")
        if provenance is not None:
            _checks.mapping(provenance, "provenance")
        net = cls(**{f: doc[f] for f in FIELDS}, provenance=provenance)
        if "shape" in doc and list(net.shape) != doc["shape"]:
            raise ValueError(
                f"JSON says shape {doc['shape']!r:.60} but the arrays have shape {list(net.shape)}"
            )
        return net

    def to_csv(self) -> str:
        """CSV text, one row per point: ``i, j, x, y, truth, indeterminacy, falsity``.

        Provenance, if present, adds one ``<field>_source`` column per field.
        Floats are written by repr (bit-exact round trip).
        """
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        header = ["i", "j", *FIELDS]
        if self.provenance is not None:
            header += [f"{f}_source" for f in FIELDS]
        writer.writerow(header)
        n, m = self.shape
        for i in range(n):
            for j in range(m):
                row = [i, j] + [repr(float(getattr(self, f)[i, j])) for f in FIELDS]
                if self.provenance is not None:
                    row += [self.provenance[f][i, j] for f in FIELDS]
                writer.writerow(row)
        return buf.getvalue()

    @classmethod
    def from_csv(cls, text: str | bytes) -> ControlNet:
        """Read :meth:`to_csv` output; every (i, j) must appear exactly once."""
        text = _checks.text(text, "text")
        reader = csv.DictReader(io.StringIO(text, newline=""))
        try:
            header = reader.fieldnames or []
            rows = list(reader)
        except csv.Error as exc:
            raise ValueError(f"CSV line {reader.line_num}: {exc}") from None
        has_prov = check_csv_header(list(header), ("i", "j"))
        if not rows:
            raise ValueError("CSV has a header but no points")
        idx = []
        for k, row in enumerate(rows, start=2):
            if None in row:
                raise ValueError(
                    f"CSV line {k} has more cells than the header ({len(header)})"
                )
            if any(v is None for v in row.values()):
                raise ValueError(
                    f"CSV line {k} has fewer cells than the header ({len(header)})"
                )
            try:
                idx.append((int(row["i"]), int(row["j"])))
            except (TypeError, ValueError):
                raise ValueError(
                    f"CSV line {k}: i = {row['i']!r}, j = {row['j']!r} are not integers"
                ) from None
        n = max(i for i, _ in idx) + 1
        m = max(j for _, j in idx) + 1
        if (
            len(set(idx)) != len(idx)
            or len(idx) != n * m
            or min(min(p) for p in idx) < 0
        ):
            raise ValueError(
                f"CSV must list every (i, j) of a {n} x {m} grid exactly once"
            )
        cols: dict[str, Any] = {f: np.empty((n, m)) for f in FIELDS}
        prov = {f: np.empty((n, m), dtype=object) for f in FIELDS} if has_prov else None
        for k, ((i, j), row) in enumerate(zip(idx, rows), start=2):
            for f in FIELDS:
                cols[f][i, j] = parse_number(row[f], f"CSV line {k}, column {f}")
                if prov is not None:
                    prov[f][i, j] = row[f"{f}_source"]
        return cls(**cols, provenance=prov)


# -- the rules of a grid of points (a net: ndim 2; a polygon: ndim 1) ------------------
def check_fields(
    values: Mapping[str, ArrayLike], ndim: int, what: str
) -> dict[str, NDArray[np.float64]]:
    """The five arrays of a net (``ndim=2``) or a polygon (``ndim=1``), checked and copied.

    Each entry is a real number (``TypeError`` otherwise), all five have the
    shape of ``x``, which has at least one point, every entry is finite and
    every membership is in [0, 1] (``ValueError``); the first bad entry is
    named with its index, ``truth[2, 1]`` in a net, ``truth[2]`` in a polygon.

    Examples
    --------
    >>> check_fields(dict(x=[0], y=[1], truth=[2], indeterminacy=[0], falsity=[0]), 1, "polygon")
    Traceback (most recent call last):
    ...
    ValueError: truth[0] = 2.0 is outside [0, 1]; a membership degree must satisfy 0 <= value <= 1
    """
    data = {"x": _checks.reals(values["x"], "x", ndim=ndim, finite=False)}
    shape = data["x"].shape
    if 0 in shape:
        raise ValueError(f"x has shape {shape}; a {what} needs at least one point")
    for name in FIELDS[1:]:
        data[name] = _checks.reals(
            values[name], name, ndim=ndim, shape=shape, finite=False
        )
    for name in FIELDS:
        arr = data[name]
        bad = np.argwhere(~np.isfinite(arr))
        if bad.size:
            idx = tuple(int(v) for v in bad[0])
            raise ValueError(
                f"{_checks.entry(name, idx)} = {float(arr[idx])!r} is not finite"
            )
    for name in MEMBERSHIP_NAMES:
        _checks.memberships(data[name], name, ndim=ndim)
    return data


def check_provenance(
    provenance: object, shape: tuple[int, ...]
) -> dict[str, NDArray[np.object_]] | None:
    """Per-entry origin labels ``{field: array of labels of shape}``, checked, or None.

    Every field has its labels, each one of :data:`PROVENANCE_KINDS`; the
    first bad label is named with its index.

    Examples
    --------
    >>> check_provenance({f: ["user", "typo"] for f in FIELDS}, (2,))
    Traceback (most recent call last):
    ...
    ValueError: provenance['x'][1] = 'typo'; expected one of ('printed', 'corrected', 'reconstructed', 'user')
    """
    if provenance is None:
        return None
    out = {}
    for name, labels in _checks.mapping(provenance, "provenance").items():
        if name not in FIELDS:
            raise ValueError(f"provenance field {name!r}; expected one of {FIELDS}")
        if isinstance(labels, str):
            raise TypeError(
                f"provenance[{name!r}] is a string; expected an array of labels of shape {shape}"
            )
        try:
            arr = np.array(labels, dtype=object)
        except ValueError:
            raise ValueError(
                f"provenance[{name!r}] is ragged; expected shape {shape}"
            ) from None
        if arr.shape != shape:
            raise ValueError(
                f"provenance[{name!r}] has shape {arr.shape}, expected {shape}"
            )
        for idx, lab in np.ndenumerate(arr):
            if not isinstance(lab, str) or lab not in PROVENANCE_KINDS:
                raise ValueError(
                    f"{_checks.entry(f'provenance[{name!r}]', idx)} = {lab!r}; "
                    f"expected one of {PROVENANCE_KINDS}"
                )
        out[name] = arr
    missing = [f for f in FIELDS if f not in out]
    if missing:
        raise ValueError(
            f"provenance is missing fields {missing}; give all of {FIELDS}"
        )
    return out


def check_entry(field: str, value: object, where: str) -> float:
    """One new entry of ``field`` (a membership in [0, 1], or a finite coordinate), as a float.

    Examples
    --------
    >>> check_entry("x", 2, "x[3]"), check_entry("truth", 0.5, "truth[3]")
    (2.0, 0.5)
    """
    if field in MEMBERSHIP_NAMES:
        return _checks.membership(value, where)
    return _checks.real(value, where)


def as_point(p: object, name: str, at: str = "") -> NeutrosophicPoint:
    """``p`` as a :class:`NeutrosophicPoint` (it is one, or a mapping with the five fields).

    ``name`` is what the caller calls ``p`` (``"points[3]"``); ``at`` is added
    to the messages about its values (``" (P[1, 1])"``).

    Examples
    --------
    >>> as_point({"x": 0, "y": 0, "truth": 1}, "points[2]")
    Traceback (most recent call last):
    ...
    ValueError: points[2] lacks ['indeterminacy', 'falsity']
    """
    if isinstance(p, NeutrosophicPoint):
        return p
    if not hasattr(p, "keys"):
        raise TypeError(f"{name} = {p!r} is neither a NeutrosophicPoint nor a mapping")
    values: Any = p
    missing = [f for f in FIELDS if f not in values]
    if missing:
        raise ValueError(f"{name} lacks {missing}")
    try:
        return NeutrosophicPoint(**{f: values[f] for f in FIELDS})
    except (TypeError, ValueError) as exc:
        raise type(exc)(f"{name}{at}: {exc}") from None


def parse_tuple(item: object, names: Sequence[str], where: str) -> dict[str, float]:
    """The five fields of one tuple ``((x, y), a, b, c)`` or ``"<(x, y); a, b, c>"``.

    ``names`` are the memberships the slots ``a, b, c`` hold (from
    :func:`parse_membership_order`); ``where`` names the tuple (``"P[1, 0]"``).

    Examples
    --------
    >>> parse_tuple("<(1, 2); 0.4, 0.7, 0.2>", ("truth", "falsity", "indeterminacy"), "P[0]")
    {'x': 1.0, 'y': 2.0, 'truth': 0.4, 'falsity': 0.7, 'indeterminacy': 0.2}
    """
    xy: Any
    mems: list[Any]
    if isinstance(item, str):
        match = _TUPLE_RE.match(item)
        if not match:
            raise ValueError(
                f"{where} = {item!r} is not of the form '<(x, y); a, b, c>'"
            )
        xy = (parse_number(match["x"], where), parse_number(match["y"], where))
        rest = match["rest"].split(",")
        mems = [
            parse_number(r.strip(), f"{where} slot {a + 1}") for a, r in enumerate(rest)
        ]
    else:
        try:
            xy, *mems = item  # type: ignore[misc]
            xy = tuple(xy)
        except (TypeError, ValueError):
            raise ValueError(
                f"{where} = {item!r} is not a tuple ((x, y), a, b, c)"
            ) from None
    if len(xy) != 2:
        raise ValueError(f"{where} has position {xy!r}; expected a pair (x, y)")
    if len(mems) != 3:
        raise ValueError(
            f"{where} has {len(mems)} membership values {tuple(mems)!r}; "
            f"expected 3 in the order {tuple(names)}"
        )
    out = {f: _checks.real(v, f"{where}.{f}", finite=False) for f, v in zip("xy", xy)}
    for name, v in zip(names, mems):
        out[name] = _checks.real(v, f"{where}.{name}", finite=False)
    return out


def check_csv_header(header: list[str], index: tuple[str, ...]) -> bool:
    """Check the header of a net's (``index=("i", "j")``) or a polygon's (``("i",)``) CSV.

    Returns whether it has the provenance columns ``<field>_source`` (all or
    none of them); a repeated, missing or unknown column is a ``ValueError``.

    Examples
    --------
    >>> check_csv_header(["i", "x", "y", "truth", "indeterminacy", "falsity"], ("i",))
    False
    """
    dup = sorted({c for c in header if header.count(c) > 1})
    if dup:
        raise ValueError(f"CSV header repeats the columns {dup}")
    missing = [c for c in (*index, *FIELDS) if c not in header]
    if missing:
        raise ValueError(f"CSV lacks the columns {missing}; header is {header}")
    sources = [f"{f}_source" for f in FIELDS]
    has_prov = all(c in header for c in sources)
    partial = [c for c in sources if c in header]
    if partial and not has_prov:
        raise ValueError(
            f"CSV has the provenance columns {partial} but not all of {sources}"
        )
    unknown = [c for c in header if c and c not in (*index, *FIELDS, *sources)]
    if unknown:
        raise ValueError(
            f"CSV has unknown columns {unknown[:5]}; expected {', '.join(index)}, "
            f"{', '.join(FIELDS)} and optionally the *_source columns"
        )
    return has_prov
