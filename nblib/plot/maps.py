"""Maps of the real-data chapter (notebook 13): heights, membership fields, the rule's three maps.

Matplotlib only; the data, the projection and the membership rule are in
:mod:`nblib.geodata` (numpy only).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _checks
from ..geodata import (  # noqa: F401 (elevation_grid, sea_memberships: doctests)
    MEMBERSHIP_NAMES,
    ElevationGrid,
    GridMemberships,
    elevation_grid,
    sea_memberships,
)

if TYPE_CHECKING:  # matplotlib itself is imported where it draws
    from matplotlib.axes import Axes
    from matplotlib.colors import Colormap

__all__ = ["membership_cmap", "plot_heights", "plot_classes", "plot_field", "plot_rule"]


def membership_cmap(name: str) -> Colormap:
    """A sequential colormap from white (0) to the membership's colour in :data:`nblib.style.COLORS` (1).

    >>> membership_cmap("truth")(1.0)[:3] == tuple(int("004488"[k:k + 2], 16) / 255 for k in (0, 2, 4))
    True
    """
    from matplotlib.colors import LinearSegmentedColormap

    from ..style import COLORS

    name = _checks.choice(name, "name", MEMBERSHIP_NAMES)
    return LinearSegmentedColormap.from_list(f"nblib-{name}", ["#ffffff", COLORS[name]])


def _check_ax(ax: object) -> None:
    from matplotlib.axes import Axes

    _checks.instance(ax, "ax", (Axes, type(None)), "a matplotlib axes or None")


def _check_grid(grid: object) -> None:
    _checks.instance(grid, "grid", ElevationGrid, "an ElevationGrid")


def _check_text(value: object, name: str) -> None:
    _checks.instance(value, name, (str, type(None)), "a string or None")


def _axes(ax: Axes | None, figsize: tuple[float, float]) -> Axes:
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=figsize, layout="constrained")
    return ax


def _km_labels(ax: Axes, grid: ElevationGrid | None = None) -> None:
    if grid is not None:
        lon0, lat0 = grid.origin
        east = (lon0 + 180.0) % 360.0 - 180.0
        ew = f"{-east:.4g}° W" if east < 0 else f"{east:.4g}° E"
        ns = f"{lat0:.4g}° N" if lat0 >= 0 else f"{-lat0:.4g}° S"
        ax.set_xlabel(f"x (km east of {ew})")
        ax.set_ylabel(f"y (km north of {ns})")
    else:
        ax.set_xlabel("x (km)")
        ax.set_ylabel("y (km)")
    ax.set_aspect("equal", adjustable="box")


def _height_cmap() -> Colormap:
    """Blues below 0 m, the land half of ``terrain`` above (as many colours each side)."""
    import matplotlib
    from matplotlib.colors import LinearSegmentedColormap

    terrain = matplotlib.colormaps["terrain"]
    sea = terrain(np.linspace(0.0, 0.17, 128))
    land = terrain(np.linspace(0.25, 1.0, 128))
    return LinearSegmentedColormap.from_list("nblib-heights", np.vstack([sea, land]))


def plot_heights(
    grid: ElevationGrid,
    ax: Axes | None = None,
    coastline: bool = True,
    colorbar: bool = True,
    **options: Any,
) -> Axes:
    """The height map of an :class:`ElevationGrid` in km, the 0 m contour in black, with a colorbar.

    Land and sea get separate colour ramps around 0 m (``TwoSlopeNorm``).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> ax = plot_heights(elevation_grid([0.0, 0.1, 0.2], [0.0, 0.1], [[-5.0, 1.0, 9.0], [-8.0, -1.0, 4.0]]))
    >>> ax.get_xlabel(), len(ax.figure.axes)     # the map and its colorbar
    ('x (km east of 0° E)', 2)
    >>> plt.close(ax.figure)
    """
    from matplotlib.colors import TwoSlopeNorm

    _check_grid(grid)
    _checks.flag(coastline, "coastline")
    _checks.flag(colorbar, "colorbar")
    _check_ax(ax)
    ax = _axes(ax, (7, 4.6))
    h = grid.height
    lo, hi = float(h.min()), float(h.max())
    norm = TwoSlopeNorm(vcenter=0.0, vmin=min(lo, -1.0), vmax=max(hi, 1.0))
    mesh = ax.pcolormesh(
        grid.x,
        grid.y,
        h,
        **{
            "cmap": _height_cmap(),
            "norm": norm,
            "shading": "nearest",
            "rasterized": True,
            **options,
        },
    )
    if coastline and lo < 0 < hi:
        ax.contour(grid.x, grid.y, h, levels=[0.0], colors="k", linewidths=0.8)
    if colorbar:
        ax.figure.colorbar(mesh, ax=ax, shrink=0.85, label="height (m)")
    _km_labels(ax, grid)
    return ax


def plot_classes(
    grid: ElevationGrid,
    flag_value: float = -1.0,
    ax: Axes | None = None,
    legend: bool = True,
) -> Axes:
    """Grid points by kind: sea below the flag value, the flag value itself, 0 m, land; with a legend.

    A look at a file before a rule reads it: ``topobathy.npz`` holds exactly
    -1 m at about one point in six, a band along the shores and the whole of
    the narrow inlets.  Each point is drawn as its grid cell; the black line
    is the 0 m contour of the grid's linear interpolant.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> g = elevation_grid([0.0, 0.1, 0.2], [0.0, 0.1], [[-50.0, -1.0, 90.0], [-80.0, -1.0, 0.0]])
    >>> ax = plot_classes(g)
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['sea below -1 m: 2 points', 'exactly -1 m: 2', 'exactly 0 m: 1', 'land: 1']
    >>> plt.close(ax.figure)
    """
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    _check_grid(grid)
    flag = _checks.real(flag_value, "flag_value")
    _checks.flag(legend, "legend")
    _check_ax(ax)
    ax = _axes(ax, (7, 4.6))
    h = grid.height
    kinds = np.select([h == flag, h == 0, h < 0, h > 0], [1, 2, 0, 3])
    colours = ["#1f4e8c", "#8fd3e8", "#000000", "#e8d8a8"]
    ax.pcolormesh(
        grid.x,
        grid.y,
        kinds,
        cmap=ListedColormap(colours),
        norm=BoundaryNorm([-0.5, 0.5, 1.5, 2.5, 3.5], 4),
        shading="nearest",
        rasterized=True,
    )
    if h.min() < 0 < h.max():
        ax.contour(grid.x, grid.y, h, levels=[0.0], colors="k", linewidths=0.6)
    if legend:
        counts = [int(np.sum(kinds == k)) for k in range(4)]
        labels = [
            f"sea below {flag:g} m: {counts[0]} points",
            f"exactly {flag:g} m: {counts[1]}",
            f"exactly 0 m: {counts[2]}",
            f"land: {counts[3]}",
        ]
        ax.legend(
            [Patch(facecolor=c, edgecolor="0.3") for c in colours],
            labels,
            loc="upper right",
            fontsize=8,
            framealpha=0.9,
        )
    _km_labels(ax, grid)
    return ax


def plot_field(
    x: ArrayLike,
    y: ArrayLike,
    values: ArrayLike,
    field: str | None = None,
    ax: Axes | None = None,
    coastline: ArrayLike | None = None,
    colorbar: bool = True,
    vmin: float | None = None,
    vmax: float | None = None,
    title: str | None = None,
    label: str | None = None,
    **options: Any,
) -> Axes:
    """A map of ``values[j, i]`` at ``(x[i], y[j])`` (image orientation), with a colorbar.

    ``field`` (``"truth"``, ``"indeterminacy"``, ``"falsity"``) picks the
    membership's colormap and the range [0, 1]; otherwise ``viridis`` and the
    data range (or ``cmap``, ``vmin``, ``vmax`` given).  ``coastline``: a
    height array of the same shape whose 0 m contour is drawn in black.

    Examples
    --------
    >>> import numpy as np, matplotlib.pyplot as plt
    >>> ax = plot_field([0.0, 1.0, 2.0], [0.0, 1.0], np.full((2, 3), 0.5), field="truth")
    >>> ax.collections[0].get_clim(), ax.get_title()
    ((0.0, 1.0), 'truth T')
    >>> plt.close(ax.figure)
    >>> plot_field([0.0, 1.0, 2.0], [0.0, 1.0], np.zeros((3, 2)))     # values[j, i]: rows along y
    Traceback (most recent call last):
    ...
    ValueError: values has shape (3, 2), expected (2, 3)
    """
    from ..style import LABELS

    x = _checks.reals(x, "x")
    y = _checks.reals(y, "y")
    _checks.integer(x.size, "len(x)", minimum=1)
    _checks.integer(y.size, "len(y)", minimum=1)
    values = _checks.reals(
        values, "values", ndim=2, shape=(y.size, x.size), finite=False
    )  # NaN: blank cells
    if field is not None:
        field = _checks.choice(field, "field", MEMBERSHIP_NAMES)
    if coastline is not None:
        coastline = _checks.reals(
            coastline, "coastline", ndim=2, shape=values.shape, finite=False
        )
    _checks.flag(colorbar, "colorbar")
    if vmin is not None:
        vmin = _checks.real(vmin, "vmin")
    if vmax is not None:
        vmax = _checks.real(vmax, "vmax", minimum=vmin)
    _check_text(title, "title")
    _check_text(label, "label")
    _check_ax(ax)
    ax = _axes(ax, (6, 4.2))
    if field is not None:
        options.setdefault("cmap", membership_cmap(field))
        vmin = 0.0 if vmin is None else vmin
        vmax = 1.0 if vmax is None else vmax
    mesh = ax.pcolormesh(
        x,
        y,
        values,
        **{
            "cmap": "viridis",
            "vmin": vmin,
            "vmax": vmax,
            "shading": "nearest",
            "rasterized": True,
            **options,
        },
    )
    if coastline is not None:
        c = np.asarray(coastline)
        if c.min() < 0 < c.max():
            ax.contour(x, y, c, levels=[0.0], colors="k", linewidths=0.7)
    if colorbar:
        ax.figure.colorbar(mesh, ax=ax, shrink=0.85, label=label)
    ax.set_title(title if title is not None else (LABELS[field] if field else ""))
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km)")
    ax.set_aspect("equal", adjustable="box")
    return ax


def plot_rule(
    grid: ElevationGrid,
    memberships: GridMemberships,
    axes: Sequence[Axes] | None = None,
    coastline: bool = True,
) -> Sequence[Axes]:
    """The three membership maps of a :class:`GridMemberships` over ``grid``, side by side.

    ``axes``: three axes to draw on (default: a new 1 x 3 figure).  Returns the axes.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> g = elevation_grid([0.0, 0.1, 0.2], [0.0, 0.1], [[-50.0, 1.0, 90.0], [-80.0, -1.0, 40.0]])
    >>> axes = plot_rule(g, sea_memberships(g.height))
    >>> [a.get_title() for a in axes]
    ['truth T', 'indeterminacy I', 'falsity F']
    >>> plt.close(axes[0].figure)
    """
    from matplotlib.axes import Axes

    _check_grid(grid)
    _checks.instance(memberships, "memberships", GridMemberships, "a GridMemberships")
    _checks.flag(coastline, "coastline")
    if axes is not None:
        _checks.instance(axes, "axes", (list, tuple, np.ndarray), "three axes or None")
        _checks.integer(len(axes), "len(axes)", minimum=3, maximum=3)
        for a, ax in enumerate(axes):
            _checks.instance(ax, f"axes[{a}]", Axes, "a matplotlib axes")
    if axes is None:
        import matplotlib.pyplot as plt

        _, axes = plt.subplots(1, 3, figsize=(14, 3.9), layout="constrained")
    for ax, name in zip(axes, MEMBERSHIP_NAMES):
        plot_field(
            grid.x,
            grid.y,
            memberships[name],
            field=name,
            ax=ax,
            coastline=grid.height if coastline else None,
        )
    return axes
