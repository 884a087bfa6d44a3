"""Live views under the load that made them come up blank (issue 22), reproduced on demand.

On a loaded 2-core machine anywidget 0.11's front end gave a plotly view 2 s to
load plotly's 5 MB bundle; when it took longer the view showed empty axes for
good (``[anywidget] Failed to initialize model.``). Busy loops alone did not
reproduce it; other JupyterLab servers with Chromium running notebooks at once
did. This module starts ``NBLIB_LOAD_PAIRS`` (default 3) such background pairs
(``e2e_harness.BackgroundLoad``: separate processes, bounded in runs and
seconds, stopped by PID at the end, each stopping its own server, kernels and
browser), then, like two students at once, runs notebook 07 (the sweep) and
notebook 09 (the worked-example explorer), each in a page of its own, and
asserts for each live view that it

* rendered with the kernel's data (the surface has values, the curves points), or
* fell back to the stored picture with its one-line retry
  (``.nblib-live-fallback``), and the retry brings the live view back;

and then that one control step reaches the browser (the drawn data change).
A view that stays blank -- traces without data -- fails, with how long it was
waited for. ``timings.json`` (in the artifacts folder) records per view what
happened (``rendered`` / ``fallback+retry``), the seconds, and how many notebook
runs the background pairs finished meanwhile.
"""

from __future__ import annotations

import os
import time
import warnings

import pytest
from e2e_harness import (  # noqa: F401  (e2e: the fixture)
    NOTEBOOK_STATE_JS,
    BackgroundLoad,
    e2e,
    finish_open_and_run_all,
)

pytestmark = pytest.mark.browser

PAIRS = int(os.environ.get("NBLIB_LOAD_PAIRS", "3"))
LOAD_S = float(os.environ.get("NBLIB_LOAD_SECONDS", "150"))
BLANK_S = 60.0  # a view may take this long, kernel idle, to show data or its fallback

# every plotly view in the output area: how many traces have data, and whether a fallback is shown
_VIEWS_JS = """(area) => {
  const out = [];
  for (const gd of area.querySelectorAll('.js-plotly-plot')) {
    const n = a => (a && a.length) ? a.length : 0;
    const data = gd.data || [];
    const filled = data.filter(d => n(d.x) > 0 || n(d.z) > 0).length;
    const sig = data.map(d => String(n(d.x)) + ':' + (d.x && d.x.length ? String(d.x[d.x.length >> 1]) : '')
                                + ':' + (d.y && d.y.length ? String(d.y[d.y.length >> 1]) : '')).join(',');
    out.push({traces: data.length, filled, sig});
  }
  return {views: out, fallback: area.querySelectorAll('.nblib-live-fallback').length,
          retry: area.querySelectorAll('.nblib-live-retry').length,
          starting: area.querySelectorAll('.nblib-live-starting').length};
}"""


@pytest.fixture(scope="module")
def load(e2e):
    from e2e_harness import check_tools

    check_tools()  # a clear skip -- or a failure under NBLIB_REQUIRE_BROWSER=1 -- before any load starts
    bg = BackgroundLoad(
        PAIRS, LOAD_S, e2e.artifacts / "load"
    )  # they warm up while our server starts
    try:
        e2e.start()
        busy = bg.wait_busy(120)
        e2e.timings["load"] = {
            "pairs": PAIRS,
            "busy": busy,
            "load_average": os.getloadavg()[0],
        }
        yield bg
    finally:
        e2e.timings.setdefault("load", {})["background_runs_finished"] = bg.runs()
        killed, left = bg.stop()
        e2e.timings["load"]["background_sigkilled"] = killed
        assert not left, (
            f"the background pairs left processes running even after SIGKILL: {left}"
        )
        if killed:
            warnings.warn(
                f"background pairs did not stop within the grace time; SIGKILLed {killed}",
                stacklevel=2,
            )


NOTEBOOKS = {"07": "07-*.ipynb", "09": "09-*.ipynb"}


@pytest.fixture(scope="module")
def opened(e2e, load):
    """Notebooks 07 and 09 opened in two pages of their own and run at the same time, under the load.

    Both Run Alls overlap (as two students of one lab machine would), which loads the machine
    further and keeps the module's load window short: the other tests of the suite share the
    machine with it. Yields ``{"07": (name, page, monitor, timings), "09": ...}``.
    """
    e2e.server.delete_sessions()
    pages = {}
    try:
        started = {}
        for key, pattern in NOTEBOOKS.items():  # both pages load Lab at once
            nb = sorted(p.name for p in e2e.server.root.glob(pattern))[0]
            page, mon = e2e.new_page()
            t = e2e.timings.setdefault(f"load/{nb}", {})
            pages[key] = (nb, page, mon, t)
            started[key] = time.monotonic()
            page.goto(e2e.server.url(nb), wait_until="commit")
        for key, (nb, page, mon, t) in pages.items():
            t["open_s"], _ = finish_open_and_run_all(
                page, nb, mon, wait=False, t0=started[key]
            )
            t["run_started"] = time.monotonic()
        running = dict(pages)
        while running:
            for key, (nb, page, mon, t) in list(running.items()):
                state = page.evaluate(NOTEBOOK_STATE_JS)
                if state and (
                    state["errors"]
                    or (
                        state["pending"] == 0 and state["kernel"] == "idle" and mon.idle
                    )
                ):
                    assert not state["errors"], (
                        f"{nb}: cell errors under load: {state['errors']}"
                    )
                    t["run_all_s"] = round(time.monotonic() - t.pop("run_started"), 2)
                    del running[key]
                else:
                    assert (
                        time.monotonic() - t["run_started"] < e2e.timeout_ms / 1000
                    ), f"{nb}: Run All did not finish: {state}"
            next(iter(pages.values()))[1].wait_for_timeout(100)
        yield pages
    finally:
        for _nb, page, _mon, t in pages.values():
            t["background_runs"] = load.runs()
            t.pop("run_started", None)
            e2e.close_page(page)


def _area(page, marker):
    """The output area of the first code cell whose source contains ``marker`` (scrolled into view)."""
    k = page.evaluate(
        """async (marker) => {
        const nb = window.jupyterapp.shell.currentWidget.content;
        const k = nb.widgets.findIndex(c => c.model.type === 'code' && c.model.sharedModel.getSource().includes(marker));
        if (k >= 0) { nb.activeCellIndex = k; await nb.scrollToItem(k, 'start'); }
        return k; }""",
        marker,
    )
    assert k >= 0, f"no code cell containing {marker!r}"
    area = page.locator(".jp-Notebook .jp-Cell").nth(k).locator(".jp-OutputArea").first
    area.wait_for(state="attached")
    return area


def _filled(view):
    """A view showing the kernel's data: most traces have points (a blank one has only the one-point
    legend entry of the control net, which is there from construction)."""
    return view["filled"] >= max(2, view["traces"] // 2)


def _live_or_fallback(page, area, t, what):
    """Wait until the view has data, or the fallback shows (then retry it); fail on a blank view."""
    t0, seen = time.monotonic(), None
    while time.monotonic() - t0 < BLANK_S:
        v = area.evaluate(_VIEWS_JS)
        seen = v
        if v["views"] and all(_filled(x) for x in v["views"]) and not v["fallback"]:
            t[what] = "rendered"
            t[f"{what}_s"] = round(time.monotonic() - t0, 2)
            return v
        if v["fallback"] and v["retry"]:
            t[what] = "fallback+retry"
            t[f"{what}_fallback_s"] = round(time.monotonic() - t0, 2)
            area.locator(".nblib-live-retry").first.click()
            t1 = time.monotonic()
            while time.monotonic() - t1 < BLANK_S:
                v = area.evaluate(_VIEWS_JS)
                if (
                    v["views"]
                    and all(_filled(x) for x in v["views"])
                    and not v["fallback"]
                ):
                    t[f"{what}_retry_s"] = round(time.monotonic() - t1, 2)
                    return v
                page.wait_for_timeout(250)
            pytest.fail(
                f"{what}: the retry did not bring the live view back in {BLANK_S:.0f}s: {v}"
            )
        page.wait_for_timeout(250)
    t[what] = "blank"
    pytest.fail(
        f"{what}: the live view stayed blank for {BLANK_S:.0f}s after Run All under load "
        f"(no data, no fallback): {seen}"
    )


def _changes(page, area, before, what, act):
    act()
    t0 = time.monotonic()
    while time.monotonic() - t0 < BLANK_S:
        v = area.evaluate(_VIEWS_JS)
        if [x["sig"] for x in v["views"]] != [x["sig"] for x in before["views"]]:
            return round(time.monotonic() - t0, 2)
        page.wait_for_timeout(200)
    pytest.fail(f"{what}: a control step did not reach the live view in {BLANK_S:.0f}s")


@pytest.mark.parametrize(
    "key, marker, what",
    [
        ("07", "LiveBox(", "sweep"),
        ("09", "explorer = widgets.surface_explorer(", "explorer"),
    ],
    ids=["07-sweep", "09-explorer"],
)
def test_live_view_under_load(e2e, opened, key, marker, what):
    """The view shows the kernel's data (or its fallback, whose retry brings it back); a step reaches it."""
    nb, page, mon, t = opened[key]
    area = _area(page, marker)
    v = _live_or_fallback(page, area, t, f"{what} view")
    handle = area.locator(".noUi-handle[role=slider]").first

    def step():
        handle.focus()
        handle.press("ArrowRight")

    t[f"{what}_step_s"] = _changes(page, area, v, f"{nb} {what}", step)
