"""The fast paths of the live views (issue 20, "widgets where a student waits") keep what the slow ones showed.

Speed itself is measured by ``benchmarks/interaction.py`` (no timed unit tests); these tests check
that each shortcut draws the same thing as the straightforward path it replaced:

* the coast maps are repainted by blitting: the pixels equal a full redraw of the same figure;
* a refused value leaves the stored picture as it was;
* the fit explorer sends one message per accepted change (surfaces, nets and title together);
* the stored picture of a 3-D view keeps its legend beside the scene, outside the axes.
"""

from __future__ import annotations

import io

import numpy as np
import pytest

from nblib import NBSplineSurface, paper_example
from nblib.geodata import elevation_grid, sea_memberships
from nblib.widgets import coast_explorer, fit_explorer
from nblib.widgets.coast import _CoastPicture
from nblib.widgets.views import MembershipView


def _island():
    """A 12 x 16 grid: a round island (up to 90 m) in a sea 200 m deep, so every map has a coastline."""
    x, y = np.linspace(0.0, 1.5, 16), np.linspace(0.0, 1.1, 12)
    r = np.hypot(x[None, :] - 0.75, y[:, None] - 0.55)
    return elevation_grid(x, y, np.where(r < 0.35, 90.0 * (1 - r / 0.35), -200.0 * r))


def _full_redraw(picture, memberships):
    """The same figure drawn from scratch (every artist) with ``memberships`` in its meshes."""
    picture.pixels(memberships)  # sets the meshes' values
    picture.canvas.draw()
    return np.asarray(picture.canvas.buffer_rgba()).copy()


def test_coast_blit_gives_the_pixels_of_a_full_redraw():
    grid = _island()
    first = sea_memberships(grid.height, depth_scale=300.0)
    other = sea_memberships(grid.height, depth_scale=40.0, reach=0.9)
    picture = _CoastPicture(grid, first)
    before = picture.pixels(first).copy()
    blitted = picture.pixels(other).copy()
    full = _full_redraw(picture, other)
    assert blitted.shape == full.shape
    differ = np.abs(blitted.astype(int) - full.astype(int)).max(axis=-1)
    # the same picture; a frame or coastline pixel drawn twice over its own antialiased edge may darken a little
    assert np.mean(differ > 0) < 0.01 and differ.max() <= 64
    # and the maps did change: a deeper scale lowers truth over the sea
    changed = np.abs(before.astype(int) - blitted.astype(int)).max(axis=-1)
    assert np.mean(changed > 64) > 0.02


def test_coast_picture_is_a_png_of_the_canvas():
    from PIL import Image

    grid = _island()
    m = sea_memberships(grid.height)
    picture = _CoastPicture(grid, m)
    png = picture.png(m)
    decoded = np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))
    np.testing.assert_array_equal(decoded, picture.pixels(m))


def test_coast_canvas_holds_everything_drawn():
    """The canvas is cropped to what is drawn: nothing (e.g. the last colorbar's tick labels) reaches past it."""
    grid = _island()
    picture = _CoastPicture(grid, sea_memberships(grid.height))
    drawn = picture.figure.get_tightbbox(picture.canvas.get_renderer())  # inches
    width, height = picture.figure.get_size_inches()
    assert 0 <= drawn.x0 and drawn.x1 <= width and 0 <= drawn.y0 and drawn.y1 <= height


def test_coast_refusal_keeps_the_stored_picture():
    box = coast_explorer(_island(), depth_scale=200.0)
    box.controls["depth_scale"].value = 600.0
    good = box.plot._nblib_png()
    box.controls["reach"].value = 1.5  # refused: outside (0, 1]
    assert "reach = 1.5" in box.message.value
    assert box.plot._nblib_png() == good


def _count_messages(figure, monkeypatch):
    sent = []
    for name in ("_send_update_msg", "_send_restyle_msg", "_send_relayout_msg"):
        original = getattr(figure, name)

        def record(*args, _name=name, _original=original, **kwargs):
            sent.append(_name)
            return _original(*args, **kwargs)

        monkeypatch.setattr(figure, name, record)
    return sent


def test_fit_explorer_sends_one_message_per_change(monkeypatch):
    rng = np.random.default_rng(2)
    x, y = rng.uniform(0, 1, 600), rng.uniform(0, 1, 600)
    box = fit_explorer(x, y, 0.5 + 0.3 * x, 0.2 + 0 * x, 0.4 - 0.2 * y, n_u=6, n=9)
    sent = _count_messages(box.view.figure, monkeypatch)
    box.controls["n_u"].value = 7
    assert box.message.value == "" and box.state.net.shape[0] == 7
    assert sent == ["_send_update_msg"]
    assert box.view.figure.layout.title.text == "fitted surfaces, net 7 x 4"


@pytest.mark.parametrize("fields", [("truth",), ("truth", "indeterminacy", "falsity")])
def test_stored_picture_keeps_the_legend_outside_the_axes(fields):
    view = MembershipView(fields=fields, title="a title")
    view.set_surface(NBSplineSurface(paper_example(), 4, 3), n=9)
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = view.static_figure()
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    (ax,) = fig.axes
    assert ax.get_legend() is None
    (legend,) = fig.legends
    labels = [t.get_text() for t in legend.get_texts()]
    assert labels[: len(fields)] == [f"{f} {f[0].upper()}" for f in fields]
    assert labels[-1] == "control net"
    assert legend.get_window_extent(renderer).x0 >= ax.get_window_extent(renderer).x1
