"""The live view's last line of defence, in a real browser: the stored picture and a retry that works.

When plotly's bundle cannot start in the page (here: blocked on purpose, as a browser extension, a
proxy or a broken cache might), ``LiveBox``'s kernel-side watchdog first rebuilds the view, then
shows the stored picture of the current state with one line, "retry the live view". This test

* blocks the bundle from the first page script on (an init script makes the bundle's blob URL
  unusable while ``window.__nblibBlockPlotly`` is set),
* runs a throw-away notebook holding the worked example's explorer, with ``NBLIB_LIVE_TIMEOUT``
  lowered so the watchdog acts within seconds,
* waits for the picture (a decoded PNG) and the retry button -- never an empty box --,
* lifts the block, sets the wait back to a minute (the watchdog reads it at every tick) and clicks
  retry: the live view must come back with the kernel's data (on the
  loader that kept its failed import, the retry came back as the same dead box), and
* moves a slider: the new data must reach the browser.
"""

from __future__ import annotations

import json
import time

import pytest
from e2e_harness import NOTEBOOK_STATE_JS, e2e, open_and_run_all  # noqa: F401

pytestmark = pytest.mark.browser

TIMEOUT_S = (
    4  # NBLIB_LIVE_TIMEOUT in the notebook: the watchdog's wait, idle-kernel seconds
)

# while the flag is set, the 5 MB plotly bundle's blob URL is replaced by one that cannot be imported
_BLOCK_JS = """
window.__nblibBlockPlotly = true;
window.__nblibBlocked = 0;
const realCreate = URL.createObjectURL.bind(URL);
URL.createObjectURL = (obj) => {
  if (window.__nblibBlockPlotly && obj && obj.size > 1000000 && String(obj.type).includes('javascript')) {
    window.__nblibBlocked += 1;
    return realCreate(new Blob(['throw new Error("blocked by the test");'], {type: 'text/javascript'}));
  }
  return realCreate(obj);
};
"""

_VIEW_JS = """(area) => {
  const gds = [...area.querySelectorAll('.js-plotly-plot')];
  const n = a => (a && a.length) ? a.length : 0;
  const img = area.querySelector('.nblib-live-fallback img');
  return {
    views: gds.length,
    filled: gds.map(gd => (gd.data || []).filter(d => n(d.x) > 0 || n(d.z) > 0).length),
    sig: gds.map(gd => JSON.stringify((gd.data || []).map(d => d.z ? d.z[1] : (d.x ? d.x[1] : null)))).join('|'),
    fallback: area.querySelectorAll('.nblib-live-fallback').length,
    retry: area.querySelectorAll('.nblib-live-retry').length,
    picture: img ? (img.complete && img.naturalWidth > 0) : false,
    failed: area.querySelectorAll('.nblib-live-failed').length,
  };
}"""


def _notebook():
    code = [
        f"import os\nos.environ['NBLIB_LIVE_TIMEOUT'] = '{TIMEOUT_S}'",
        "from nblib import paper_example\nfrom nblib.widgets import surface_explorer\n"
        "box = surface_explorer(paper_example())\nbox",
    ]
    later = "os.environ['NBLIB_LIVE_TIMEOUT'] = '60'"  # made a code cell and run by the test
    return {
        "cells": [
            {
                "cell_type": "code",
                "execution_count": None,
                "metadata": {},
                "outputs": [],
                "source": src,
            }
            for src in code
        ]
        + [{"cell_type": "markdown", "metadata": {}, "source": later}],
        "metadata": {
            "kernelspec": {
                "display_name": "Python 3 (ipykernel)",
                "language": "python",
                "name": "python3",
            }
        },
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def _wait(area, what, ok, seconds):
    t0, seen = time.monotonic(), None
    while time.monotonic() - t0 < seconds:
        seen = area.evaluate(_VIEW_JS)
        if ok(seen):
            return seen, round(time.monotonic() - t0, 2)
        time.sleep(0.25)
    pytest.fail(f"{what}: not within {seconds} s; last seen {seen}")


def test_blocked_view_shows_its_picture_and_the_retry_brings_it_back(e2e):
    e2e.start()
    name = "zz-fallback.ipynb"
    (e2e.server.root / name).write_text(json.dumps(_notebook()), encoding="utf-8")
    e2e.server.delete_sessions()
    page, mon = e2e.new_page()
    page.add_init_script(_BLOCK_JS)
    t = e2e.timings.setdefault("fallback", {})
    t["open_s"], _ = open_and_run_all(page, e2e.server, name, mon)
    page.wait_for_function(
        f"() => {{ const s = ({NOTEBOOK_STATE_JS})(); return s && s.pending === 0 && s.kernel === 'idle'; }}"
    )
    area = page.locator(".jp-Notebook .jp-Cell").nth(1).locator(".jp-OutputArea").first
    area.wait_for(state="attached")

    # blocked: first "starting"/"could not start", then (rebuild, second wait) the picture and the retry
    seen, t["fallback_s"] = _wait(
        area,
        "the stored picture with its retry line",
        lambda v: v["fallback"] and v["retry"] and v["picture"],
        6 * TIMEOUT_S + 60,
    )
    assert page.evaluate("window.__nblibBlocked") >= 2, (
        "the bundle was not blocked twice (first view and its rebuild)"
    )
    assert not any(seen["filled"]), f"a blocked view drew data: {seen}"

    # unblocked: the retry brings the live view back with the kernel's data. The watchdog's wait goes
    # back to a classroom's (it is read at every tick), so a slow import under load is not cut short.
    page.evaluate(
        """async () => {
        const nb = window.jupyterapp.shell.currentWidget.content;
        nb.activeCellIndex = 2;
        await window.jupyterapp.commands.execute('notebook:change-cell-to-code');
        await window.jupyterapp.commands.execute('notebook:run-cell');
    }"""
    )
    page.wait_for_function(
        f"() => {{ const s = ({NOTEBOOK_STATE_JS})(); return s && s.pending === 0 && s.kernel === 'idle'; }}"
    )
    page.evaluate("window.__nblibBlockPlotly = false")
    area.locator(".nblib-live-retry").first.click()
    seen, t["retry_s"] = _wait(
        area,
        "the live view after retry",
        lambda v: v["views"] and not v["fallback"] and all(f >= 2 for f in v["filled"]),
        60,
    )

    # and it is live: one slider step reaches the browser
    before = seen["sig"]
    page.locator(
        '.widget-slider:has(> .widget-label:text-is("order_w")) .noUi-handle[role=slider]'
    ).first.focus()
    page.keyboard.press("ArrowLeft")
    _wait(area, "a slider step after retry", lambda v: v["sig"] != before, 30)
    problems = [p for p in mon.new_problems() if "blocked by the test" not in p]
    assert not problems, problems
    e2e.close_page(page)
