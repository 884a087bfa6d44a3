"""The kernel side of the live views' watchdog (nblib.widgets.views.LiveBox) and loader, without a browser.

The browser is stood in for by what it sends: plotly's front end answers every
update with ``_js2py_traceDeltas`` carrying the update's number; a dead front end
(anywidget dropped the kernel's messages) answers with an old number or not at
all. The kernel's loop is a recorder of ``call_later`` callbacks, run by hand, so
nothing here depends on time.
"""

from __future__ import annotations

import ipywidgets as widgets
import pytest

from nblib import NBSplineSurface, paper_example
from nblib.widgets import views
from nblib.widgets._frontend import LOADER_ESM, bundle_holder, plotly_bundle


class FakeLoop:
    def __init__(self):
        self.calls = []

    def call_later(self, delay, fn):
        self.calls.append(fn)

    def run(self, n):
        for _ in range(int(n)):
            if not self.calls:
                return
            self.calls.pop(0)()


class FakeKernel:
    """What LiveBox's ``kernel=`` asks for: a loop, and whether a cell is running."""

    def __init__(self):
        self.io_loop = FakeLoop()
        self.nblib_activity = {"running": False, "last": 0.0}


@pytest.fixture
def kernel():
    return FakeKernel()


@pytest.fixture
def box(kernel):
    view = views.MembershipView(fields=("truth",))
    view.set_surface(NBSplineSurface(paper_example(), 4, 3), n=5)
    b = views.LiveBox(
        [widgets.Label("u"), view.figure], png=view.static_png, kernel=kernel
    )
    b._repr_mimebundle_()  # displayed: the watchdog is armed
    return b, view.figure, kernel.io_loop


def report(fig, edit_id):
    fig._js2py_traceDeltas = {
        "trace_deltas": [{"uid": t.uid} for t in fig.data],
        "trace_edit_id": edit_id,
    }


def test_loader_is_small_and_names_the_bundle():
    text, key = plotly_bundle()
    assert (
        len(LOADER_ESM) < 5000 < len(text)
    )  # the loader imports in milliseconds, the bundle is MBs
    fig, other = views._figure_widget(), views._figure_widget()
    # the views refer to one holder of the bundle; none carries the 5 MB itself
    assert fig._esm == LOADER_ESM and fig._nblib_bundle_key == key
    assert fig._nblib_bundle_ref is other._nblib_bundle_ref is bundle_holder()
    assert bundle_holder().text == text
    assert max(len(str(v)) for v in fig.get_state().values()) < 100_000
    bundle_holder().close()  # a closed holder is replaced, and a re-opened view refers to the new one
    fig.open()
    assert fig._nblib_bundle_ref is bundle_holder() and bundle_holder().comm is not None


def test_a_view_that_reports_the_latest_update_is_live(box):
    b, fig, loop = box
    report(fig, fig._last_trace_edit_id)
    assert list(b.live_status.values()) == ["live"]
    loop.run(30)
    assert fig in b.children  # nothing swapped


def test_a_view_behind_the_kernel_is_rebuilt_then_falls_back_to_the_picture_with_a_retry(
    box,
):
    b, fig, loop = box
    latest = fig._last_trace_edit_id
    assert latest > 0  # set_surface sent updates after the model opened (with number 0)
    first_id = fig.model_id
    report(
        fig, 0
    )  # rendered, but none of the kernel's updates arrived: it reports what it opened with
    assert fig._last_trace_edit_id == latest + 1  # a probe (empty restyle) was sent
    loop.run(views._LiveWatch.IDLE_S + 2)
    assert list(b.live_status.values()) == ["rebuilt"]
    assert (
        fig.model_id != first_id and fig in b.children
    )  # a new front-end model, same Python object
    loop.run(views._LiveWatch.UNSEEN_S + 2)  # the rebuilt view never reports either
    assert list(b.live_status.values()) == ["picture"]
    holder = b.children[1]
    assert fig not in b.children and "nblib-live-fallback" in holder._dom_classes
    image, line = holder.children
    assert image.value[:4] == b"\x89PNG"
    button = line.children[1]
    assert (
        "nblib-live-retry" in button._dom_classes
        and button.description == "retry the live view"
    )
    before = fig.model_id
    button.click()
    assert fig in b.children and fig.model_id != before
    report(fig, fig._last_trace_edit_id)  # the retried view comes up
    assert list(b.live_status.values()) == ["live"]


def test_a_view_behind_but_applying_updates_is_live(box):
    b, fig, loop = box
    report(
        fig, 1
    )  # an older update than the latest, but one sent after the model opened
    assert list(b.live_status.values()) == ["live"]


def test_no_verdict_while_a_cell_runs(box, kernel):
    b, fig, loop = box
    kernel.nblib_activity["running"] = (
        True  # Run All: the reports wait behind the cells
    )
    loop.run(100)
    assert fig in b.children and list(b.live_status.values()) == ["waiting"]


def test_rebuilt_model_carries_the_current_data(box):
    b, fig, loop = box
    z = [list(map(float, row)) for row in fig.data[0].z]
    views._reopen(fig)
    assert [list(map(float, row)) for row in fig._widget_data[0]["z"]] == z


def test_without_a_kernel_nothing_is_armed():
    b = views.LiveBox([widgets.Label("hi")], png=lambda: b"\x89PNG")
    b._repr_mimebundle_()
    assert b.live_status == {}
