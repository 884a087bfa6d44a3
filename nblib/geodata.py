r"""Gridded height data as neutrosophic data: projection, a membership rule, the sample grid.

Three steps take a topographic-bathymetric grid (heights in metres, positive
up, negative below sea level) to data that :func:`nblib.fit_surface` can fit:

1. **Projection** (:func:`project_lonlat`, :func:`unproject_xy`).  Longitude
   and latitude become kilometres with the *local equirectangular* projection

   .. math:: x = R\,\Delta\lambda\,\cos\varphi_s, \qquad y = R\,\Delta\varphi

   (angles in radians, :math:`\Delta` measured from an origin,
   :math:`\varphi_s` the latitude of true scale, ``R`` the mean Earth radius).
   It keeps north-south distances exact on the sphere and east-west distances
   exact on the parallel :math:`\varphi_s`; at latitude :math:`\varphi` the
   map shows east-west lengths times :math:`\cos\varphi_s / \cos\varphi`
   (about :math:`1 + \tan\varphi_s\,(\varphi - \varphi_s)`: 2 % too long one
   degree north of 49° N, 2 % too short one degree south).  Enough for a map a
   few hundred kilometres across; not a survey-grade projection.

2. **A rule** (:func:`level_memberships`, :func:`sea_memberships`).  For a
   proposition about the height ``h`` of a grid point, such as *"this place
   is sea"* (``h`` below 0 m), with the margin ``d`` (``level - h`` for
   "below", ``h - level`` for "above"):

   .. math::
      e = \min\bigl(1, |d| / s\bigr), \qquad
      I = 1 - (1 - c)(1 - f), \qquad
      T = e\,(1 - I)\ [d > 0], \qquad F = e\,(1 - I)\ [d < 0],

   where ``s`` is the scale of the side ``d`` is on, ``c`` is 1 where the
   level line of the grid's linear interpolant runs through the point and
   falls to 0 at ``reach`` grid steps from it, and ``f`` is the
   indeterminacy of a *flagged* value (a placeholder height, not a
   measurement; 0 elsewhere).  In words: ``I`` is the share of the verdict
   the data leave open (the level passes through the cell: the grid's
   resolution cannot say which side the place is on; or the value is a
   placeholder), and truth and falsity share the rest according to how
   decisive the height is.  Hence :math:`T + I + F = 1 - (1 - e)(1 - I) \le
   1`, with the shortfall ``(1 - e)(1 - I)`` only at unflagged points within one
   scale of the level (and not on it), and ``T = 1`` only where ``I = 0``.
   The rule is a *modelling choice*, not a property of the data; its
   parameters are arguments so that it can be changed and its effect seen.

The maps of these grids and memberships are in :mod:`nblib.plot.maps`
(matplotlib); this module needs only numpy (and matplotlib's ``cbook`` to
find its sample file).

:func:`load_topobathy` reads matplotlib's sample grid ``topobathy.npz``
(heights over 126°-122° W, 48°-50° N: southern Vancouver Island, the Strait of
Georgia and the mainland coast) at run time; nothing is copied.

Orientation: a height grid is stored as matplotlib draws it,
``height[j, i]`` at latitude ``lat[j]`` and longitude ``lon[i]`` (rows = y).
A fitted surface evaluated on ``(x, y)`` returns arrays indexed ``[i, j]``
(rows = x): transpose one to compare it with the other.

Examples
--------
Two rows by hand with the default sea rule (scales 20 m, reach half a step,
flag -1 m with ``f = 1/2``): 40 m deep and 10 m high above; the flag value
-1 m and 90 m deep below.  The point 10 m high has the coast on two of its
grid lines: 10/50 = 1/5 of a step towards the -40 m point and 10/100 = 1/10
towards the -90 m point; the nearer one is inside its cell, so
``c = 1 - (1/10)/(1/2) = 4/5``.  The other crossings (4/5 and 9/10 of a step
from the sea points) lie outside their cells.

>>> m = sea_memberships([[-40.0, 10.0], [-1.0, -90.0]])
>>> m.crossing.round(12).tolist(), m.flagged.tolist()
([[0.0, 0.8], [0.0, 0.0]], [[False, False], [True, False]])
>>> m.indeterminacy.round(12).tolist()       # c; at the flag 1 - (1 - 0)(1 - 1/2)
[[0.0, 0.8], [0.5, 0.0]]
>>> m.truth.round(12).tolist(), m.falsity.round(12).tolist()   # e (1 - I): 1; 1/2; 1 and (10/20)(1/5)
([[1.0, 0.0], [0.5, 1.0]], [[0.0, 0.1], [0.0, 0.0]])
>>> (m.truth + m.indeterminacy + m.falsity).round(12).tolist()   # 1 - (1 - e)(1 - I) = 1 - (1/2)(1/5)
[[1.0, 0.9], [1.0, 1.0]]
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _checks
from ._frozen import Frozen, frozen, readonly
from .neutrosophic import MEMBERSHIP_NAMES

__all__ = [
    "EARTH_RADIUS_KM",
    "SEA_RULE_DEFAULTS",
    "ElevationGrid",
    "GridMemberships",
    "project_lonlat",
    "unproject_xy",
    "elevation_grid",
    "load_topobathy",
    "level_memberships",
    "sea_memberships",
]

EARTH_RADIUS_KM = 6371.0088
"""Mean Earth radius (IUGG arithmetic mean radius R1), kilometres."""

SEA_RULE_DEFAULTS = {
    "depth_scale": 20.0,
    "height_scale": 20.0,
    "reach": 0.5,
    "flag_value": -1.0,
    "flag_indeterminacy": 0.5,
}
"""Default parameters of :func:`sea_memberships` (scales in metres, ``reach`` in grid steps)."""

SIDES = ("below", "above")
_TINY = float(np.finfo(np.float64).tiny)


# --------------------------------------------------------------------------- checks
def _array(values: ArrayLike, name: str) -> NDArray[np.float64]:
    """A new float64 array of finite reals of any dimension (0-d allowed), checked by ``_checks.reals``."""
    try:
        ndim = np.ndim(values)
    except ValueError:  # numpy 2: an inhomogeneous (ragged) nested sequence
        raise ValueError(f"{name} is ragged: its rows have different lengths") from None
    if ndim == 0:
        return np.asarray(_checks.real(values, name), dtype=np.float64)
    return _checks.reals(values, name, ndim=ndim)


def _where(name: str, values: NDArray[Any], idx: Sequence[int]) -> str:
    return f"{name}[{', '.join(map(str, idx))}]" if values.ndim else name


def _first_outside(
    values: NDArray[np.float64], lo: float, hi: float
) -> tuple[int, ...] | None:
    """Index (a tuple, ``()`` for 0-d) of the first entry outside ``[lo, hi]``, or None."""
    bad = np.argwhere(np.atleast_1d(~((values >= lo) & (values <= hi))))
    if not bad.size:
        return None
    return tuple(int(v) for v in bad[0]) if values.ndim else ()


def _degrees(
    values: NDArray[np.float64], name: str, lo: float, hi: float, what: str
) -> NDArray[np.float64]:
    idx = _first_outside(values, lo, hi)
    if idx is not None:
        raise ValueError(
            f"{_where(name, values, idx)} = {float(values[idx])!r} is not a {what}; "
            f"expected {lo:g} <= {name} <= {hi:g}"
        )
    return values


def _latitudes(lat: NDArray[np.float64], name: str) -> NDArray[np.float64]:
    return _degrees(lat, name, -90.0, 90.0, "latitude")


def _longitudes(lon: NDArray[np.float64], name: str) -> NDArray[np.float64]:
    return _degrees(
        lon, name, -360.0, 360.0, "longitude in degrees (either -180..180 or 0..360)"
    )


# --------------------------------------------------------------------------- projection
def _projection(
    origin: Sequence[float], true_scale_lat: float, radius_km: float
) -> tuple[float, float, float, float]:
    """The checked projection: ``lon0, lat0, kx, ky`` (kilometres per degree east on the map, and north)."""
    if (
        isinstance(origin, (str, bytes))
        or not hasattr(origin, "__len__")
        or len(origin) != 2
    ):
        raise TypeError(
            f"origin = {_checks._describe(origin)}; expected a pair (lon0, lat0) in degrees"
        )
    lon0 = _checks.real(origin[0], "origin[0] (lon0)", minimum=-360, maximum=360)
    lat0 = _checks.real(origin[1], "origin[1] (lat0)", minimum=-90, maximum=90)
    phi_s = _checks.real(true_scale_lat, "true_scale_lat")
    if not -90 < phi_s < 90:
        raise ValueError(
            f"true_scale_lat = {phi_s!r}; expected -90 < true_scale_lat < 90 (cos > 0)"
        )
    radius = _checks.positive(radius_km, "radius_km")
    ky = radius * (math.pi / 180.0)
    if not (ky >= _TINY and math.isfinite(ky * 360.0)):
        raise ValueError(
            f"radius_km = {radius!r} is outside the range a float can project with; expected "
            f"{_TINY * 180 / math.pi:.3g} <= radius_km <= {np.finfo(float).max / 2 / math.pi:.3g}"
        )
    kx = ky * math.cos(math.radians(phi_s))
    if not kx >= _TINY:
        raise ValueError(
            f"true_scale_lat = {phi_s!r} with radius_km = {radius!r} makes a degree of longitude "
            f"{kx!r} km, below the smallest normal float; take a latitude further from the pole"
        )
    return lon0, lat0, kx, ky


def project_lonlat(
    lon: ArrayLike,
    lat: ArrayLike,
    origin: Sequence[float],
    true_scale_lat: float,
    radius_km: float = EARTH_RADIUS_KM,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Longitude/latitude in degrees to kilometres, local equirectangular projection.

    .. math:: x = R\,(\lambda - \lambda_0)\cos\varphi_s, \qquad y = R\,(\varphi - \varphi_0)

    Parameters
    ----------
    lon, lat : array_like
        Degrees (any shapes that broadcast).  Longitudes in [-360, 360], in
        either convention (-180..180 or 0..360): differences are taken modulo
        360, in [-180, 180).  Latitudes in [-90, 90].
    origin : (float, float)
        ``(lon0, lat0)`` of the point mapped to ``(0, 0)``.
    true_scale_lat : float
        Latitude :math:`\varphi_s` (degrees, strictly between -90 and 90) on
        which east-west distances are exact; take the middle of the region.
    radius_km : float, optional
        Sphere radius, default :data:`EARTH_RADIUS_KM`.

    Returns
    -------
    x, y : numpy.ndarray
        Kilometres east and north of the origin (always finite).

    Raises
    ------
    TypeError
        Non-numeric coordinates or parameters, ``origin`` not a pair.
    ValueError
        NaN/inf, a latitude outside [-90, 90] or a longitude outside
        [-360, 360] (the first is named, scalars too), shapes that do not
        broadcast, ``true_scale_lat`` at a pole, a radius a float cannot
        project with.

    Notes
    -----
    North-south distances are exact on the sphere; east-west distances at
    latitude :math:`\varphi` are scaled by :math:`\cos\varphi_s/\cos\varphi`
    relative to the truth.  For two points a few kilometres apart with
    :math:`\varphi_s` their mean latitude the distance agrees with the
    great-circle (haversine) distance to about one part in :math:`10^5`.

    Examples
    --------
    >>> x, y = project_lonlat([235.0, 236.0], [49.0, 49.0], origin=(235.0, 48.0), true_scale_lat=49.0)
    >>> [round(float(v), 3) for v in x], [round(float(v), 3) for v in y]   # R pi/180 cos 49 deg; R pi/180
    ([0.0, 72.951], [111.195, 111.195])
    >>> project_lonlat(1.0, 0.0, origin=(359.0, 0.0), true_scale_lat=0.0)[0].round(3)   # across 0/360
    np.float64(222.39)
    >>> project_lonlat(0.0, 1000.0, origin=(0.0, 0.0), true_scale_lat=0.0)
    Traceback (most recent call last):
    ...
    ValueError: lat = 1000.0 is not a latitude; expected -90 <= lat <= 90
    """
    lon = _longitudes(_array(lon, "lon"), "lon")
    lat = _latitudes(_array(lat, "lat"), "lat")
    lon0, lat0, kx, ky = _projection(origin, true_scale_lat, radius_km)
    try:
        lon, lat = np.broadcast_arrays(lon, lat)
    except ValueError:
        raise ValueError(
            f"lon has shape {np.shape(lon)} and lat {np.shape(lat)}; they must broadcast"
        ) from None
    dlon = (lon - lon0 + 180.0) % 360.0 - 180.0  # in [-180, 180): |x| <= 180 kx, finite
    return kx * dlon, ky * (lat - lat0)


def unproject_xy(
    x: ArrayLike,
    y: ArrayLike,
    origin: Sequence[float],
    true_scale_lat: float,
    radius_km: float = EARTH_RADIUS_KM,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The inverse of :func:`project_lonlat`: kilometres back to longitude/latitude in degrees.

    Longitudes come back in the convention of ``origin[0]`` (e.g. 0..360 east for
    ``topobathy.npz``), without wrapping.  Points that no longitude/latitude
    projects to are refused: ``x`` more than half a turn (180° of longitude)
    from the origin, ``y`` beyond a pole.

    Examples
    --------
    >>> lon, lat = unproject_xy(72.951, 111.195, origin=(235.0, 48.0), true_scale_lat=49.0)
    >>> round(float(lon), 3), round(float(lat), 3)
    (236.0, 49.0)
    >>> unproject_xy(0.0, 1e6, origin=(235.0, 48.0), true_scale_lat=49.0)
    Traceback (most recent call last):
    ...
    ValueError: y = 1000000.0 km is latitude 9041.2; expected -90 <= latitude <= 90 (-15344.9 <= y <= 4670.19 km)
    """
    x = _array(x, "x")
    y = _array(y, "y")
    lon0, lat0, kx, ky = _projection(origin, true_scale_lat, radius_km)
    try:
        x, y = np.broadcast_arrays(x, y)
    except ValueError:
        raise ValueError(
            f"x has shape {np.shape(x)} and y {np.shape(y)}; they must broadcast"
        ) from None
    with np.errstate(over="ignore"):
        dlon = x / kx
        dlat = y / ky
    idx = _first_outside(dlon, -180.0, 180.0)
    if idx is not None:
        raise ValueError(
            f"{_where('x', x, idx)} = {float(x[idx])!r} km is {float(dlon[idx]):.6g} degrees of "
            f"longitude from the origin; expected at most 180, i.e. |x| <= {180 * kx:.6g} km"
        )
    lat = lat0 + dlat
    idx = _first_outside(lat, -90.0, 90.0)
    if idx is not None:
        raise ValueError(
            f"{_where('y', y, idx)} = {float(y[idx])!r} km is latitude {float(lat[idx]):.6g}; "
            f"expected -90 <= latitude <= 90 ({(-90 - lat0) * ky:.6g} <= y <= {(90 - lat0) * ky:.6g} km)"
        )
    return lon0 + dlon, lat


# --------------------------------------------------------------------------- the grid
def _increasing(v: NDArray[np.float64], name: str) -> NDArray[np.float64]:
    if v.size < 2:
        raise ValueError(f"{name} has {v.size} value(s); expected at least 2")
    drops = np.flatnonzero(~(np.diff(v) > 0))
    if drops.size:
        a = int(drops[0]) + 1
        raise ValueError(
            f"{name} must increase, but {name}[{a}] = {float(v[a])!r} <= "
            f"{name}[{a - 1}] = {float(v[a - 1])!r}"
        )
    return v


@frozen(eq=False)
class ElevationGrid(Frozen):
    """A height grid with its geographic and projected coordinates (immutable, checked when built).

    Attributes
    ----------
    lon : numpy.ndarray, shape (n_lon,)
        Longitudes, degrees (as stored: ``topobathy.npz`` uses 0..360 east), increasing.
    lat : numpy.ndarray, shape (n_lat,)
        Latitudes, degrees north, increasing.
    height : numpy.ndarray, shape (n_lat, n_lon)
        Metres above sea level (negative below), ``height[j, i]`` at
        ``(lon[i], lat[j])``.
    x, y : numpy.ndarray, shapes (n_lon,) and (n_lat,)
        Kilometres east and north of ``origin`` (:func:`project_lonlat`).
    origin : (float, float)
        ``(lon0, lat0)``, the grid's south-west corner by default.
    true_scale_lat : float
        Latitude of true scale, the middle latitude by default.
    source : str
        Where the grid came from.

    Every array is read-only for good (:mod:`nblib._frozen`); build one with
    :func:`elevation_grid`, which computes ``x`` and ``y``.
    """

    lon: NDArray[np.float64]
    lat: NDArray[np.float64]
    height: NDArray[np.float64]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    origin: tuple[float, float]
    true_scale_lat: float
    source: str = ""

    def __post_init__(self) -> None:
        lon = _increasing(_longitudes(_checks.reals(self.lon, "lon"), "lon"), "lon")
        lat = _increasing(_latitudes(_checks.reals(self.lat, "lat"), "lat"), "lat")
        height = _checks.reals(
            self.height, "height", ndim=2, shape=(lat.size, lon.size)
        )
        x = _checks.reals(self.x, "x", shape=(lon.size,))
        y = _checks.reals(self.y, "y", shape=(lat.size,))
        lon0, lat0, _, _ = _projection(
            self.origin, self.true_scale_lat, EARTH_RADIUS_KM
        )
        if not isinstance(self.source, str):
            raise TypeError(
                f"source = {_checks._describe(self.source)}; expected a string"
            )
        for name, value in (
            ("lon", lon),
            ("lat", lat),
            ("height", height),
            ("x", x),
            ("y", y),
            ("origin", (lon0, lat0)),
            ("true_scale_lat", float(self.true_scale_lat)),
        ):
            object.__setattr__(self, name, value)
        super().__post_init__()

    @property
    def shape(self) -> tuple[int, int]:
        """``height.shape`` = ``(n_lat, n_lon)``."""
        return self.height.shape

    @property
    def spacing_km(self) -> tuple[float, float]:
        """Mean grid steps ``(dx, dy)`` in kilometres."""
        return float(np.mean(np.diff(self.x))), float(np.mean(np.diff(self.y)))

    def samples(
        self, values: ArrayLike | None = None, step: int = 1
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """Flattened ``(x, y, values)`` of every ``step``-th grid point, ready for :func:`nblib.fit_surface`.

        ``values`` defaults to ``height``; any array of the grid's shape works
        (e.g. a membership).  The three arrays are new (writable) copies:
        changing them changes nothing in the grid.

        Examples
        --------
        >>> g = elevation_grid([0.0, 1.0], [0.0, 1.0], [[1.0, 2.0], [3.0, 4.0]])
        >>> x, y, v = g.samples()
        >>> v[0] = 99.0
        >>> v.tolist(), g.height.tolist()
        ([99.0, 2.0, 3.0, 4.0], [[1.0, 2.0], [3.0, 4.0]])
        """
        step = _checks.integer(step, "step", minimum=1)
        values = (
            self.height
            if values is None
            else _checks.reals(values, "values", ndim=2, shape=self.shape)
        )
        xx, yy = np.meshgrid(self.x[::step], self.y[::step])  # new arrays
        return (
            xx.ravel(),
            yy.ravel(),
            np.array(values[::step, ::step], dtype=np.float64).ravel(),
        )


def elevation_grid(
    lon: ArrayLike,
    lat: ArrayLike,
    height: ArrayLike,
    origin: Sequence[float] | None = None,
    true_scale_lat: float | None = None,
    source: str = "",
) -> ElevationGrid:
    """An :class:`ElevationGrid` from 1-D longitudes, latitudes and a ``(n_lat, n_lon)`` height array.

    ``origin`` defaults to ``(lon[0], lat[0])`` and ``true_scale_lat`` to the
    middle of the latitude range.  Both coordinate vectors must increase.

    Examples
    --------
    >>> g = elevation_grid([10.0, 10.5, 11.0], [0.0, 0.5], [[1.0, -2.0, 3.0], [0.0, 5.0, -1.0]])
    >>> g.shape, g.true_scale_lat, [round(v, 2) for v in g.spacing_km]
    ((2, 3), 0.25, [55.6, 55.6])
    >>> elevation_grid([0.0, 1.0], [0.0, 1.0], [[1.0, 2.0]])
    Traceback (most recent call last):
    ...
    ValueError: height has shape (1, 2), expected (2, 2)
    """
    lon = _increasing(_longitudes(_checks.reals(lon, "lon"), "lon"), "lon")
    lat = _increasing(_latitudes(_checks.reals(lat, "lat"), "lat"), "lat")
    height = _checks.reals(height, "height", ndim=2, shape=(lat.size, lon.size))
    if origin is None:
        origin = (float(lon[0]), float(lat[0]))
    if true_scale_lat is None:
        true_scale_lat = float(lat[0] + lat[-1]) / 2
    x, _ = project_lonlat(lon, np.full(lon.size, float(lat[0])), origin, true_scale_lat)
    _, y = project_lonlat(np.full(lat.size, float(lon[0])), lat, origin, true_scale_lat)
    if not isinstance(source, str):
        raise TypeError(f"source = {_checks._describe(source)}; expected a string")
    return ElevationGrid(
        lon=lon,
        lat=lat,
        height=height,
        x=x,
        y=y,
        origin=(float(origin[0]), float(origin[1])),
        true_scale_lat=float(true_scale_lat),
        source=source,
    )


def load_topobathy(
    origin: Sequence[float] = (234.0, 48.0), true_scale_lat: float = 49.0
) -> ElevationGrid:
    """matplotlib's sample grid ``topobathy.npz`` as an :class:`ElevationGrid` (read at run time).

    91 x 120 heights in metres (stored as float32, here float64) over
    longitude 234.0-238.0 (126-122 W) and latitude 48.0-50.0 N.  matplotlib
    ships it as sample data for its examples and documentation (its user
    guide uses it for ``TwoSlopeNorm``) and documents no source, resolution
    or vertical datum.  About one point in six holds exactly -1 m, a band
    along every shore and the whole of the narrow inlets: a placeholder for
    water of unknown depth (see :func:`sea_memberships`).  The projection's
    origin defaults to the corner (126° W, 48° N) and its true-scale latitude
    to 49° N, the middle.

    Examples
    --------
    >>> g = load_topobathy()
    >>> g.shape, float(g.height.min()), float(g.height.max()), int((g.height == -1).sum())
    ((91, 120), -1437.0, 2205.0, 1897)
    >>> round(float(g.x[-1] - g.x[0]), 1), round(float(g.y[-1] - g.y[0]), 1)   # km across and up
    (289.4, 218.8)
    """
    from matplotlib import cbook

    sample: Any = cbook.get_sample_data("topobathy.npz")  # an NpzFile
    with sample as data:
        lon, lat, topo = data["longitude"], data["latitude"], data["topo"]
    return elevation_grid(
        lon.astype(np.float64),
        lat.astype(np.float64),
        topo.astype(np.float64),
        origin=origin,
        true_scale_lat=true_scale_lat,
        source="matplotlib sample data topobathy.npz",
    )


# --------------------------------------------------------------------------- the rule
@frozen(eq=False)
class GridMemberships(Frozen):
    """Truth, indeterminacy and falsity of a proposition at every grid point, with the rule's parts.

    Every array has the grid's shape and is immutable (:mod:`nblib._frozen`).

    Attributes
    ----------
    truth, indeterminacy, falsity : numpy.ndarray
        The memberships, in [0, 1].
    evidence : numpy.ndarray
        ``e``: how strongly the height alone decides the proposition
        (``min(1, |margin| / scale)``; 1 at flagged points).
    crossing : numpy.ndarray
        ``c``: 1 where the level runs through the point, falling to 0 at
        ``reach`` grid steps from it (the level line of the grid's linear
        interpolant, along the grid lines); 0 where it passes further away.
    flagged : numpy.ndarray of bool
        Points holding the flag value (a placeholder, not a measurement).
    rule : str
        The rule and its parameters in words.

    ``m["truth"]`` works as well as ``m.truth``.
    """

    truth: NDArray[np.float64]
    indeterminacy: NDArray[np.float64]
    falsity: NDArray[np.float64]
    evidence: NDArray[np.float64]
    crossing: NDArray[np.float64]
    flagged: NDArray[np.bool_]
    rule: str

    def __getitem__(self, name: str) -> NDArray[np.float64]:
        if name not in MEMBERSHIP_NAMES:
            raise KeyError(f"{name!r}; expected one of {MEMBERSHIP_NAMES}")
        return getattr(self, name)


# the four grid lines from a point to its neighbours: (the point's slice, the neighbour's slice)
_NEIGHBOURS = (
    ((slice(None), slice(None, -1)), (slice(None), slice(1, None))),  # east
    ((slice(None), slice(1, None)), (slice(None), slice(None, -1))),  # west
    ((slice(None, -1), slice(None)), (slice(1, None), slice(None))),  # north (next row)
    ((slice(1, None), slice(None)), (slice(None, -1), slice(None))),  # south
)


def _crossing(
    sign: NDArray[np.int8], size: NDArray[np.float64], reach: float
) -> NDArray[np.float64]:
    """``max(0, 1 - t / reach)``, ``t`` (grid steps) the nearest level crossing along the four grid lines.

    ``sign`` (int8) and ``size`` (>= 0) are the sign and the magnitude of a
    scaled margin.  Between a point and a neighbour of the opposite sign the
    linear interpolant reaches the level at ``t = |d0| / (|d0| + |d1|)`` of
    the way; a point on the level has ``t = 0``.  One temporary array of a
    grid line's size at a time.
    """
    tmin = np.where(sign == 0, 0.0, np.inf)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for mine, theirs in _NEIGHBOURS:
            opposite = (sign[mine] * sign[theirs]) < 0
            t = np.add(size[mine], size[theirs])
            # both margins 0 after the quarter scaling (subnormal): the level runs through both points
            np.divide(size[mine], t, out=t, where=t > 0)
            t[~opposite] = np.inf
            np.minimum(tmin[mine], t, out=tmin[mine])
            del opposite, t
        np.divide(tmin, reach, out=tmin)  # a tiny reach may overflow: inf, then c = 0
    np.subtract(1.0, tmin, out=tmin)
    np.maximum(tmin, 0.0, out=tmin)
    return tmin


def _rule(
    heights: ArrayLike,
    level: float,
    side: Literal["below", "above"],
    scales: tuple[float, float],
    reach: float,
    flag_value: float | None,
    flag_indeterminacy: float,
    names: Mapping[str, str],
) -> GridMemberships:
    """The checked rule; ``names`` are the caller's parameter names (for messages and the rule text)."""
    h = _checks.reals(
        heights, names["heights"], ndim=2
    )  # a new float64 array: our work buffer
    if h.size == 0:
        raise ValueError(
            f"{names['heights']} has shape {h.shape}; expected at least one value"
        )
    level = _checks.real(level, names["level"])
    side = _checks.choice(side, "side", SIDES)
    s_true = _checks.positive(scales[0], names["true"])
    s_false = _checks.positive(scales[1], names["false"])
    reach = _checks.real(reach, "reach")
    if not 0 < reach <= 1:
        raise ValueError(f"reach = {reach!r}; expected 0 < reach <= 1 (grid steps)")
    if flag_value is not None:
        flag_value = _checks.real(flag_value, "flag_value")
    f = _checks.membership(flag_indeterminacy, "flag_indeterminacy")
    flagged = (
        (h == flag_value) if flag_value is not None else np.zeros(h.shape, dtype=bool)
    )
    # the margin's sign from comparisons (exact: a scaled margin of a subnormal height would underflow to 0)
    above, below = np.greater(h, level), np.less(h, level)
    if side == "above":
        above, below = below, above
    sign = below.view(np.int8) - above.view(np.int8)  # +1 where the proposition holds
    del above, below
    # the margin itself, a quarter of it only where level - h could overflow (|values| > 2**1022)
    quarter = max(abs(float(h.max())), abs(float(h.min())), abs(level)) > 2.0**1022
    scale = 0.25 if quarter else 1.0
    q = h
    del h
    if quarter:
        np.multiply(q, scale, out=q)
    if side == "below":
        np.subtract(scale * level, q, out=q)
    else:
        np.subtract(q, scale * level, out=q)
    size = np.abs(q, out=q)
    crossing = readonly(_crossing(sign, size, reach))
    # evidence of the height: min(1, |margin| / scale) = min(1, |q| / scale / (the quarter)), scale by side
    evidence = size
    del size, q
    with np.errstate(over="ignore"):
        true_side = sign > 0
        np.divide(evidence, s_true, out=evidence, where=true_side)
        np.logical_not(true_side, out=true_side)
        np.divide(evidence, s_false, out=evidence, where=true_side)
        del true_side
        if quarter:
            np.multiply(evidence, 4.0, out=evidence)
    np.minimum(evidence, 1.0, out=evidence)
    evidence[flagged & (sign != 0)] = (
        1.0  # a flag keeps its sign and loses its magnitude
    )
    evidence = readonly(evidence)
    # indeterminacy: either reason (the level in the cell, a flagged value) leaves the answer open
    indeterminacy = np.array(crossing)
    if f > 0 and flagged.any():
        indeterminacy[flagged] = 1.0 - (1.0 - crossing[flagged]) * (1.0 - f)
    indeterminacy = readonly(indeterminacy)
    # truth and falsity share what is decided, 1 - I, by the height's evidence on their side
    truth = np.subtract(1.0, indeterminacy)
    np.multiply(truth, evidence, out=truth)
    truth[sign <= 0] = 0.0
    truth = readonly(truth)
    falsity = np.subtract(1.0, indeterminacy)
    np.multiply(falsity, evidence, out=falsity)
    falsity[sign >= 0] = 0.0
    falsity = readonly(falsity)
    del sign
    flag_text = (
        f"; points at exactly {flag_value:g} are flagged (evidence 1 on their side, "
        f"I at least {f:g})"
        if flag_value is not None
        else ""
    )
    rule = (
        f"'height {side} {level:g}': e = min(1, |margin| / ({s_true:g} on the true side, {s_false:g} on "
        f"the false side)); c = 1 - t/{reach:g}, t the grid steps to the level line of the linear "
        f"interpolant{flag_text}; I = 1 - (1 - c)(1 - flag term); T = e (1 - I) where the margin is "
        f"positive, F = e (1 - I) where it is negative"
    )
    return GridMemberships(
        truth=truth,
        indeterminacy=indeterminacy,
        falsity=falsity,
        evidence=evidence,
        crossing=crossing,
        flagged=flagged,
        rule=rule,
    )


def level_memberships(
    heights: ArrayLike,
    level: float = 0.0,
    side: Literal["below", "above"] = "below",
    truth_scale: float = 20.0,
    falsity_scale: float = 20.0,
    reach: float = 0.5,
    flag_value: float | None = None,
    flag_indeterminacy: float = 0.5,
) -> GridMemberships:
    r"""Truth, indeterminacy and falsity of "the height is below (or above) ``level``" on a grid.

    The margin is ``d = level - h`` (``side="below"``) or ``d = h - level``
    (``side="above"``); positive means the proposition holds at the point.

    * **evidence** ``e = min(1, |d| / s)``, ``s = truth_scale`` where
      ``d > 0`` and ``falsity_scale`` where ``d < 0`` (1 at flagged points);
    * **crossing** ``c = max(0, 1 - t / reach)``: ``t`` is the distance, in
      grid steps along the lines to the four neighbours, from the point to
      the level line of the grid's linear interpolant (a neighbour of the
      other sign puts it at ``t = |d0| / (|d0| + |d1|)``; ``t = 0`` on the
      level); ``c = 0`` when no crossing lies within ``reach``;
    * ``I = 1 - (1 - c)(1 - f)`` with ``f = flag_indeterminacy`` at flagged
      points and 0 elsewhere (``I = c`` there);
    * ``T = e (1 - I)`` where ``d > 0``, ``F = e (1 - I)`` where ``d < 0``
      (both 0 on the level).

    So ``T + I + F = 1 - (1 - e)(1 - I) <= 1``: equal to 1 where the height
    is decisive (``e = 1``) or the answer fully open (``I = 1``); below 1 by
    the missing evidence ``(1 - e)(1 - I)`` at unflagged points within one
    scale of the level (not on it): what the height does not decide and
    the crossing does not leave open.  ``T = 1``
    needs ``I = 0``: the two never meet.

    Parameters
    ----------
    heights : array_like, shape (n_rows, n_cols)
        Finite heights on a regular grid (any unit; the scales are in the same unit).
    level : float, optional
        The level of the proposition, default 0.
    side : {"below", "above"}, optional
        Which side of ``level`` makes the proposition true.
    truth_scale, falsity_scale : float, optional
        Margins (finite, > 0) at which the height alone is full evidence for
        and against the proposition; default 20.
    reach : float, optional
        Grid steps (``0 < reach <= 1``) over which the crossing term falls from
        1 to 0; the default 0.5 marks the points whose own cell (half a step
        each way) the level line passes through.
    flag_value : float or None, optional
        A height that is a placeholder rather than a measurement (default
        None: no flag).
    flag_indeterminacy : float, optional
        ``f`` in [0, 1], the indeterminacy a flagged value adds; default 0.5.

    Returns
    -------
    GridMemberships
        Arrays of the shape of ``heights``, every membership in [0, 1].

    Raises
    ------
    TypeError
        Non-numeric heights or parameters, ``side`` not a string.
    ValueError
        Not 2-D or empty, NaN/inf heights (the first is named), scales not
        finite and > 0, ``reach`` outside (0, 1], ``flag_indeterminacy``
        outside [0, 1], ``side`` not "below"/"above".

    Examples
    --------
    "Above 500 m" on one row of heights, scales 400 (truth) and 100
    (falsity), ``reach=1``.  Margins ``h - 500`` = -200, -20, 400; the level
    lies between the last two points, ``20 / 420 = 1/21`` of a step from the
    second and ``20/21`` from the third, so ``c = 20/21`` and ``1/21``:

    >>> m = level_memberships([[300.0, 480.0, 900.0]], level=500, side="above", truth_scale=400,
    ...                       falsity_scale=100, reach=1.0)
    >>> m.evidence.tolist()                          # min(1, 200/100), 20/100, min(1, 400/400)
    [[1.0, 0.2, 1.0]]
    >>> m.indeterminacy.round(6).tolist()            # 0, 20/21, 1/21
    [[0.0, 0.952381, 0.047619]]
    >>> m.truth.round(6).tolist(), m.falsity.round(6).tolist()   # 20/21; 1 and 0.2 (1 - 20/21) = 1/105
    ([[0.0, 0.0, 0.952381]], [[1.0, 0.009524, 0.0]])
    >>> level_memberships([[0.0, 1.0]], reach=2)
    Traceback (most recent call last):
    ...
    ValueError: reach = 2.0; expected 0 < reach <= 1 (grid steps)
    """
    names = {
        "heights": "heights",
        "level": "level",
        "true": "truth_scale",
        "false": "falsity_scale",
    }
    return _rule(
        heights,
        level,
        side,
        (truth_scale, falsity_scale),
        reach,
        flag_value,
        flag_indeterminacy,
        names,
    )


def sea_memberships(
    heights: ArrayLike,
    depth_scale: float = 20.0,
    height_scale: float = 20.0,
    reach: float = 0.5,
    flag_value: float | None = -1.0,
    flag_indeterminacy: float = 0.5,
    sea_level: float = 0.0,
    *,
    border_scale: float | None = None,
    relief_scale: float | None = None,
) -> GridMemberships:
    """The proposition *"this place is sea"*: :func:`level_memberships` below ``sea_level``.

    Depth is evidence for sea and height evidence against, each full at
    ``depth_scale`` / ``height_scale`` metres (default 20 m: beyond that no
    tide, no choice of vertical datum and no averaging over a grid cell turns
    sea into land or land into sea); the indeterminacy is 1 where the grid's
    coastline runs through the point and falls to 0 at ``reach`` grid steps;
    values of exactly ``flag_value`` (default -1 m: the band of
    ``topobathy.npz`` where the depth is missing) count as sea without a
    depth and add ``flag_indeterminacy``.  Defaults :data:`SEA_RULE_DEFAULTS`.

    ``border_scale`` and ``relief_scale`` belonged to the earlier rule (depth
    / 200 m) and mean nothing here; they are accepted, ignored and warned
    about (``FutureWarning``) until :func:`nblib.widgets.coast_explorer`
    stops passing them.

    Examples
    --------
    One row, default rule: 300 m deep, the flag value -1 m, 30 m and 5 m high.
    The coast lies between the second and third points, ``1/31`` of a step
    from the second (inside its cell: ``c = 1 - (1/31)/0.5 = 29/31``) and
    ``30/31`` from the third (outside its cell: ``c = 0``).  The flagged point
    has ``I = 1 - (2/31)(1/2) = 30/31`` and ``T = 1 - I = 1/31``; the point
    5 m high has evidence ``5/20`` and nothing else, so ``T + I + F = 0.25``:

    >>> m = sea_memberships([[-300.0, -1.0, 30.0, 5.0]])
    >>> m.crossing.round(4).tolist(), m.flagged.tolist()
    ([[0.0, 0.9355, 0.0, 0.0]], [[False, True, False, False]])
    >>> m.indeterminacy.round(4).tolist()
    [[0.0, 0.9677, 0.0, 0.0]]
    >>> m.truth.round(4).tolist(), m.falsity.tolist()
    ([[1.0, 0.0323, 0.0, 0.0]], [[0.0, 0.0, 1.0, 0.25]])
    >>> sea_memberships([[0.0, 1.0]], depth_scale=-5)
    Traceback (most recent call last):
    ...
    ValueError: depth_scale = -5.0; expected a finite number > 0
    """
    legacy = [
        name
        for name, v in (("border_scale", border_scale), ("relief_scale", relief_scale))
        if v is not None
    ]
    if (
        border_scale is not None
    ):  # checked as before, so a widget still refuses what it refused
        _checks.positive(border_scale, "border_scale")
    if relief_scale is not None:
        _checks.positive(relief_scale, "relief_scale", finite=False)
    if legacy:
        warnings.warn(
            f"{' and '.join(legacy)} belonged to the earlier sea rule and are ignored; the rule's "
            f"parameters are depth_scale, height_scale, reach, flag_value, flag_indeterminacy",
            FutureWarning,
            stacklevel=2,
        )
    names = {
        "heights": "heights",
        "level": "sea_level",
        "true": "depth_scale",
        "false": "height_scale",
    }
    return _rule(
        heights,
        sea_level,
        "below",
        (depth_scale, height_scale),
        reach,
        flag_value,
        flag_indeterminacy,
        names,
    )
