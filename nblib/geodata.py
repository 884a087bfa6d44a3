r"""Gridded height data as neutrosophic data: projection, a membership rule, maps.

Three steps take a topographic-bathymetric grid (heights in metres, positive
up, negative below sea level) to data that :func:`nblib.fit_surface` can fit:

1. **Projection** (:func:`project_lonlat`).  Longitude and latitude become
   kilometres with the *local equirectangular* projection

   .. math:: x = R\,\Delta\lambda\,\cos\varphi_0, \qquad y = R\,\Delta\varphi

   (angles in radians, :math:`\Delta` measured from an origin,
   :math:`\varphi_0` the latitude of true scale, ``R`` the mean Earth radius).
   It keeps north-south distances exact on the sphere and east-west distances
   exact on the parallel :math:`\varphi_0`; at latitude :math:`\varphi` the
   map shows east-west lengths times :math:`\cos\varphi_0 / \cos\varphi`
   (about :math:`1 + \tan\varphi_0\,(\varphi - \varphi_0)`: 2 % too long one
   degree north of 49° N, 2 % too short one degree south).  Enough for a map a
   few hundred kilometres across; not a survey-grade projection.

2. **A rule** (:func:`level_memberships`, :func:`sea_memberships`).  For a
   proposition about the height ``h`` such as *"this place is sea"*
   (``h`` below the level 0 m) the signed margin ``d`` (``level - h`` for
   "below", ``h - level`` for "above") is read as evidence, with four scales:

   .. math::
      T = \min\bigl(1, \max(d, 0)/s_T\bigr), \qquad
      F = \min\bigl(1, \max(-d, 0)/s_F\bigr),

   .. math::
      I = \max\bigl(I_\text{border}, I_\text{coarse}\bigr), \quad
      I_\text{border} = \max\bigl(0, 1 - |d|/s_B\bigr), \quad
      I_\text{coarse} = [\,lo < \text{level} < hi\,]\;\min\bigl(1, (hi - lo)/s_R\bigr),

   where ``lo`` and ``hi`` are the lowest and highest heights among the grid
   point and its eight neighbours (the four grid cells that meet at the
   point).  Truth grows with the margin on the "true" side, falsity with the
   margin on the other; indeterminacy is 1 exactly at the level and, where
   the level passes through the neighbouring cells, grows with their relief:
   there the grid is too coarse to say where the border lies.  This reading
   of the data is a *modelling choice*, not a property of the data; the
   scales are parameters so that it can be changed and its effect seen.

The maps of these grids and memberships are in :mod:`nblib.plot.maps`
(matplotlib); this module needs only numpy.

:func:`load_topobathy` reads matplotlib's sample grid ``topobathy.npz``
(heights over 126°-122° W, 48°-50° N: southern Vancouver Island, the Strait of
Georgia and the mainland coast) at run time; nothing is copied.

Orientation: a height grid is stored as matplotlib draws it,
``height[j, i]`` at latitude ``lat[j]`` and longitude ``lon[i]`` (rows = y).
A fitted surface evaluated on ``(x, y)`` returns arrays indexed ``[i, j]``
(rows = x): transpose one to compare it with the other.

Examples
--------
>>> import numpy as np
>>> m = sea_memberships([[-100.0, 10.0, 300.0]], depth_scale=200, height_scale=200,
...                     border_scale=50, relief_scale=1000)
>>> m.truth.tolist(), m.falsity.tolist()         # 100/200; 10/200 and 300/200 clipped to 1
([[0.5, 0.0, 0.0]], [[0.0, 0.05, 1.0]])
>>> m.border.tolist()                            # 1 - |h|/50, at least 0
[[0.0, 0.8, 0.0]]
>>> m.coarse.tolist()      # 0 m inside the neighbourhoods of the first two points: relief 110, 400 (/1000)
[[0.11, 0.4, 0.0]]
>>> m.indeterminacy.tolist()
[[0.11, 0.8, 0.0]]
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _checks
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

SEA_RULE_DEFAULTS = {"depth_scale": 200.0, "height_scale": 200.0, "border_scale": 50.0, "relief_scale": 1000.0}
"""Default scales (metres) of :func:`sea_memberships`."""

SIDES = ("below", "above")


# --------------------------------------------------------------------------- checks
def _array(values, name):
    """A float64 array of finite reals of any dimension (0-d allowed), checked by ``_checks.reals``."""
    try:
        ndim = np.ndim(values)
    except ValueError:  # numpy 2: an inhomogeneous (ragged) nested sequence
        raise ValueError(f"{name} is ragged: its rows have different lengths") from None
    if ndim == 0:
        return np.asarray(_checks.real(values, name), dtype=np.float64)
    return _checks.reals(values, name, ndim=ndim)


def _positive(value, name, finite=True):
    out = _checks.real(value, name, finite=finite)
    if np.isnan(out) or not out > 0:
        raise ValueError(f"{name} = {out!r}; expected a {'finite ' if finite else ''}number > 0")
    return out


def _latitudes(lat, name):
    bad = np.argwhere(np.abs(lat) > 90)
    if bad.size:
        idx = tuple(int(v) for v in bad[0])
        where = f"{name}[{', '.join(map(str, idx))}]" if idx else name
        raise ValueError(f"{where} = {float(lat[idx])!r} is not a latitude; expected -90 <= {name} <= 90")
    return lat


# --------------------------------------------------------------------------- projection
def _projection(origin, true_scale_lat, radius_km):
    """The checked parameters of the equirectangular projection: ``lon0, lat0, phi_s, radius``."""
    if isinstance(origin, (str, bytes)) or not hasattr(origin, "__len__") or len(origin) != 2:
        raise TypeError(f"origin = {origin!r}; expected a pair (lon0, lat0) in degrees")
    lon0 = _checks.real(origin[0], "origin[0] (lon0)")
    lat0 = _checks.real(origin[1], "origin[1] (lat0)", minimum=-90, maximum=90)
    phi_s = _checks.real(true_scale_lat, "true_scale_lat")
    if not -90 < phi_s < 90:
        raise ValueError(f"true_scale_lat = {phi_s!r}; expected -90 < true_scale_lat < 90 (cos > 0)")
    radius = _positive(radius_km, "radius_km")
    return lon0, lat0, phi_s, radius


def project_lonlat(lon, lat, origin, true_scale_lat, radius_km=EARTH_RADIUS_KM):
    r"""Longitude/latitude in degrees to kilometres, local equirectangular projection.

    .. math:: x = R\,(\lambda - \lambda_0)\cos\varphi_s, \qquad y = R\,(\varphi - \varphi_0)

    Parameters
    ----------
    lon, lat : array_like
        Degrees (any shapes that broadcast).  Longitudes may use either
        convention (-180..180 or 0..360): differences are taken modulo 360,
        in [-180, 180).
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
        Kilometres east and north of the origin.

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
    """
    lon = _array(lon, "lon")
    lat = _latitudes(_array(lat, "lat"), "lat")
    lon0, lat0, phi_s, radius = _projection(origin, true_scale_lat, radius_km)
    try:
        lon, lat = np.broadcast_arrays(lon, lat)
    except ValueError:
        raise ValueError(f"lon has shape {np.shape(lon)} and lat {np.shape(lat)}; they must broadcast") from None
    dlon = (lon - lon0 + 180.0) % 360.0 - 180.0
    x = radius * np.deg2rad(dlon) * math.cos(math.radians(phi_s))
    y = radius * np.deg2rad(lat - lat0)
    return x, y


def unproject_xy(x, y, origin, true_scale_lat, radius_km=EARTH_RADIUS_KM):
    """The inverse of :func:`project_lonlat`: kilometres back to longitude/latitude in degrees.

    Longitudes come back in the convention of ``origin[0]`` (e.g. 0..360 east for
    ``topobathy.npz``), without wrapping.

    Examples
    --------
    >>> lon, lat = unproject_xy(72.951, 111.195, origin=(235.0, 48.0), true_scale_lat=49.0)
    >>> round(float(lon), 3), round(float(lat), 3)
    (236.0, 49.0)
    """
    x = _array(x, "x")
    y = _array(y, "y")
    lon0, lat0, phi_s, radius = _projection(origin, true_scale_lat, radius_km)
    try:
        x, y = np.broadcast_arrays(x, y)
    except ValueError:
        raise ValueError(f"x has shape {np.shape(x)} and y {np.shape(y)}; they must broadcast") from None
    lon = lon0 + np.rad2deg(x / (radius * math.cos(math.radians(phi_s))))
    lat = lat0 + np.rad2deg(y / radius)
    return lon, lat


# --------------------------------------------------------------------------- the grid
@dataclass(frozen=True)
class ElevationGrid:
    """A height grid with its geographic and projected coordinates.

    Attributes
    ----------
    lon : numpy.ndarray, shape (n_lon,)
        Longitudes, degrees (as stored: ``topobathy.npz`` uses 0..360 east).
    lat : numpy.ndarray, shape (n_lat,)
        Latitudes, degrees north.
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
    """

    lon: np.ndarray
    lat: np.ndarray
    height: np.ndarray
    x: np.ndarray
    y: np.ndarray
    origin: tuple
    true_scale_lat: float
    source: str = ""

    @property
    def shape(self):
        """``height.shape`` = ``(n_lat, n_lon)``."""
        return self.height.shape

    @property
    def spacing_km(self):
        """Mean grid steps ``(dx, dy)`` in kilometres."""
        return float(np.mean(np.diff(self.x))), float(np.mean(np.diff(self.y)))

    def samples(self, values=None, step=1):
        """Flattened ``(x, y, values)`` of every ``step``-th grid point, ready for :func:`nblib.fit_surface`.

        ``values`` defaults to ``height``; any array of the grid's shape works
        (e.g. a membership).
        """
        step = _checks.integer(step, "step", minimum=1)
        values = self.height if values is None else _checks.reals(values, "values", ndim=2, shape=self.shape)
        xx, yy = np.meshgrid(self.x[::step], self.y[::step])
        return xx.ravel(), yy.ravel(), values[::step, ::step].ravel()


def elevation_grid(lon, lat, height, origin=None, true_scale_lat=None, source=""):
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
    lon = _checks.reals(lon, "lon")
    lat = _latitudes(_checks.reals(lat, "lat"), "lat")
    for name, v in (("lon", lon), ("lat", lat)):
        if v.size < 2:
            raise ValueError(f"{name} has {v.size} value(s); expected at least 2")
        drops = np.flatnonzero(np.diff(v) <= 0)
        if drops.size:
            a = int(drops[0]) + 1
            raise ValueError(f"{name} must increase, but {name}[{a}] = {float(v[a])!r} <= "
                             f"{name}[{a - 1}] = {float(v[a - 1])!r}")
    height = _checks.reals(height, "height", ndim=2, shape=(lat.size, lon.size))
    if origin is None:
        origin = (float(lon[0]), float(lat[0]))
    if true_scale_lat is None:
        true_scale_lat = float(lat[0] + lat[-1]) / 2
    x, _ = project_lonlat(lon, np.full(lon.size, float(lat[0])), origin, true_scale_lat)
    _, y = project_lonlat(np.full(lat.size, float(lon[0])), lat, origin, true_scale_lat)
    return ElevationGrid(lon=lon, lat=lat, height=height, x=x, y=y,
                         origin=(float(origin[0]), float(origin[1])),
                         true_scale_lat=float(true_scale_lat), source=str(source))


def load_topobathy(origin=(234.0, 48.0), true_scale_lat=49.0):
    """matplotlib's sample grid ``topobathy.npz`` as an :class:`ElevationGrid` (read at run time).

    91 x 120 heights in metres (stored as float32, here float64) over
    longitude 234.0-238.0 (126-122 W) and latitude 48.0-50.0 N.  matplotlib
    ships it as sample data for its examples and documentation (its user
    guide uses it for ``TwoSlopeNorm``) and documents no source, resolution
    or vertical datum.  The projection's origin defaults to the corner
    (126° W, 48° N) and its true-scale latitude to 49° N, the middle.

    Examples
    --------
    >>> g = load_topobathy()
    >>> g.shape, float(g.height.min()), float(g.height.max())
    ((91, 120), -1437.0, 2205.0)
    >>> round(float(g.x[-1] - g.x[0]), 1), round(float(g.y[-1] - g.y[0]), 1)   # km across and up
    (289.4, 218.8)
    """
    from matplotlib import cbook

    with cbook.get_sample_data("topobathy.npz") as data:
        lon, lat, topo = data["longitude"], data["latitude"], data["topo"]
    return elevation_grid(lon.astype(np.float64), lat.astype(np.float64), topo.astype(np.float64),
                          origin=origin, true_scale_lat=true_scale_lat,
                          source="matplotlib sample data topobathy.npz")


# --------------------------------------------------------------------------- the rule
@dataclass(frozen=True)
class GridMemberships:
    """Truth, indeterminacy and falsity of a proposition at every grid point (one shape throughout).

    ``border`` and ``coarse`` are the two terms whose maximum is the
    indeterminacy; ``relief`` is ``hi - lo`` over each point's 3 x 3
    neighbourhood; ``rule`` states the rule and its scales in words.
    ``m["truth"]`` works as well as ``m.truth``.
    """

    truth: np.ndarray
    indeterminacy: np.ndarray
    falsity: np.ndarray
    border: np.ndarray
    coarse: np.ndarray
    relief: np.ndarray
    rule: str

    def __getitem__(self, name):
        if name not in MEMBERSHIP_NAMES:
            raise KeyError(f"{name!r}; expected one of {MEMBERSHIP_NAMES}")
        return getattr(self, name)


def _window_range(h):
    """Lowest and highest value over each point's 3 x 3 neighbourhood (clipped at the edges)."""
    p = np.pad(h, 1, mode="edge")  # a repeated edge value changes neither the min nor the max
    n_r, n_c = h.shape
    stack = np.stack([p[a:a + n_r, b:b + n_c] for a in range(3) for b in range(3)])
    return stack.min(axis=0), stack.max(axis=0)


def level_memberships(heights, level=0.0, side="below", truth_scale=200.0, falsity_scale=200.0,
                      border_scale=50.0, relief_scale=1000.0):
    r"""Truth, indeterminacy and falsity of "the height is below (or above) ``level``" on a grid.

    With the margin ``d = level - h`` (``side="below"``) or ``d = h - level``
    (``side="above"``) and ``lo``/``hi`` the extremes over each point's
    3 x 3 neighbourhood:

    * ``truth = min(1, max(d, 0) / truth_scale)``
    * ``falsity = min(1, max(-d, 0) / falsity_scale)``
    * ``indeterminacy = max(border, coarse)`` with
      ``border = max(0, 1 - |d| / border_scale)`` and
      ``coarse = min(1, (hi - lo) / relief_scale)`` where ``lo < level < hi``, else 0.

    Parameters
    ----------
    heights : array_like, shape (n_rows, n_cols)
        Finite heights (any unit; the scales are in the same unit).
    level : float, optional
        The level of the proposition, default 0.
    side : {"below", "above"}, optional
        Which side of ``level`` makes the proposition true.
    truth_scale, falsity_scale, border_scale : float, optional
        Margins (> 0) at which truth reaches 1, falsity reaches 1 and the
        border term vanishes.
    relief_scale : float, optional
        Relief (> 0) of a neighbourhood crossed by the level at which the
        coarse-grid term reaches 1; ``math.inf`` switches that term off.

    Returns
    -------
    GridMemberships
        Arrays of the shape of ``heights``, every membership in [0, 1].

    Raises
    ------
    TypeError
        Non-numeric heights or scales, ``side`` not a string.
    ValueError
        Not 2-D, NaN/inf heights (the first is named), scales <= 0 or NaN,
        ``side`` not "below"/"above".

    Examples
    --------
    "Above 500 m" on one row of heights; the neighbourhoods of the last two points
    contain 500 m (reliefs 600 and 420), the first one's (300..480) does not:

    >>> m = level_memberships([[300.0, 480.0, 900.0]], level=500, side="above", truth_scale=400,
    ...                       falsity_scale=100, border_scale=40, relief_scale=1200)
    >>> m.truth.tolist(), m.falsity.tolist()
    ([[0.0, 0.0, 1.0]], [[1.0, 0.2, 0.0]])
    >>> m.border.tolist(), m.coarse.tolist()
    ([[0.0, 0.5, 0.0]], [[0.0, 0.5, 0.35]])
    >>> level_memberships([[0.0, 1.0]], border_scale=-5)
    Traceback (most recent call last):
    ...
    ValueError: border_scale = -5.0; expected a finite number > 0
    """
    h = _checks.reals(heights, "heights", ndim=2)
    if h.size == 0:
        raise ValueError(f"heights has shape {h.shape}; expected at least one value")
    level = _checks.real(level, "level")
    side = _checks.choice(side, "side", SIDES)
    s_t = _positive(truth_scale, "truth_scale")
    s_f = _positive(falsity_scale, "falsity_scale")
    s_b = _positive(border_scale, "border_scale")
    s_r = _positive(relief_scale, "relief_scale", finite=False)
    d = level - h if side == "below" else h - level
    truth = np.minimum(1.0, np.maximum(d, 0.0) / s_t)
    falsity = np.minimum(1.0, np.maximum(-d, 0.0) / s_f)
    border = np.maximum(0.0, 1.0 - np.abs(d) / s_b)
    lo, hi = _window_range(h)
    relief = hi - lo
    crossed = (lo < level) & (hi > level)
    coarse = np.where(crossed, np.minimum(1.0, relief / s_r), 0.0)
    indeterminacy = np.maximum(border, coarse)
    rule = (f"'height {side} {level:g}': truth = margin/{s_t:g}, falsity = -margin/{s_f:g} (each clipped "
            f"to [0, 1]); indeterminacy = max(1 - |margin|/{s_b:g}, relief/{s_r:g} where the level "
            f"crosses the 3 x 3 neighbourhood)")
    return GridMemberships(truth=truth, indeterminacy=indeterminacy, falsity=falsity, border=border,
                           coarse=coarse, relief=relief, rule=rule)


def sea_memberships(heights, depth_scale=200.0, height_scale=200.0, border_scale=50.0, relief_scale=1000.0,
                    sea_level=0.0):
    """The proposition *"this place is sea"*: :func:`level_memberships` below ``sea_level``.

    Evidence for sea is depth (``truth = depth / depth_scale``, clipped),
    evidence against is height (``falsity = height / height_scale``),
    indeterminacy is 1 at the shoreline level and fades over
    ``border_scale``, and is raised where the shoreline passes through a
    point's neighbouring cells with a relief comparable to ``relief_scale``
    (the grid is too coarse there to place the coast).  Defaults
    :data:`SEA_RULE_DEFAULTS`, in metres.

    Examples
    --------
    >>> m = sea_memberships([[-300.0, -25.0], [-30.0, -10.0]])   # all sea: no window crosses 0 m
    >>> m.truth.tolist()
    [[1.0, 0.125], [0.15, 0.05]]
    >>> m.indeterminacy.tolist()
    [[0.0, 0.5], [0.4, 0.8]]
    """
    return level_memberships(heights, level=sea_level, side="below", truth_scale=depth_scale,
                             falsity_scale=height_scale, border_scale=border_scale, relief_scale=relief_scale)
