"""Notebook 13's coast widget in a real browser: JupyterLab driven in headless Chromium.

Like a student: open ``13-real-data-the-salish-sea.ipynb`` (the harness's throw-away
copy) on a fresh kernel, run all cells, then

1. type a new depth scale into the rule's ``depth scale (m)`` field: the kernel must
   receive it, the maps (the PNG in ``.nblib-coast .nblib-plot``) must change and the
   message line must stay empty;
2. type an invalid reach (``1.5`` grid steps; the rule needs ``0 < reach <= 1``): the
   message must name it, the field must show its last good value again and the maps
   must not change.

Any console error, page error, "Error displaying widget", error output or kernel
``error`` message (read from the kernel websocket by the harness's ``PageMonitor``)
fails the test. Screenshots go to ``e2e-artifacts/13-real-data-the-salish-sea/``.
The server, the browser and the process bookkeeping are the harness's
(``e2e_harness.py``, fixture ``e2e``).
"""

from __future__ import annotations

import hashlib
import json
import re
import time

import pytest
from e2e_harness import FNV_JS, NOTEBOOK_STATE_JS, e2e, open_and_run_all  # noqa: F401  (e2e: the fixture)

pytestmark = pytest.mark.browser

NOTEBOOK = "13-real-data-the-salish-sea.ipynb"
BOX = ".nblib-coast"
QUIET_S = 0.6

_PICTURE_JS = (
    """(box) => {
  """
    + FNV_JS
    + """
  const imgs = [...box.querySelectorAll('.nblib-plot img')];
  if (!imgs.length) return null;
  if (imgs.some(i => !i.complete || !i.naturalWidth)) return null;
  return imgs.map(i => fnv(i.src)).join('|');
}"""
)


class Coast:
    def __init__(self, page, mon, e2e):
        self.page, self.mon = page, mon
        self.timeout_s = e2e.timeout_ms / 1000
        self.box = page.locator(BOX).first
        self.outdir = e2e.artifacts / NOTEBOOK.removesuffix(".ipynb")
        self.outdir.mkdir(parents=True, exist_ok=True)
        for old in self.outdir.glob("*.png"):
            old.unlink()
        self.n = 0

    def wait(self, cond, what):
        deadline = time.monotonic() + self.timeout_s
        while True:
            v = cond()
            if v:
                return v
            if time.monotonic() > deadline:
                raise AssertionError(
                    f"timed out after {self.timeout_s:.0f}s waiting for {what} "
                    f"(kernel {self.mon.state}, {len(self.mon.pending)} pending)"
                )
            self.page.wait_for_timeout(50)

    def picture(self):
        data = self.box.evaluate(_PICTURE_JS)
        return hashlib.sha1(data.encode()).hexdigest() if data else None

    def settle(self, what):
        """Kernel idle with nothing pending and the picture unchanged for QUIET_S."""
        last, since = object(), time.monotonic()

        def quiet():
            nonlocal last, since
            fp = self.picture()
            if fp is None or fp != last or not self.mon.idle:
                last, since = fp, time.monotonic()
                return None
            return fp if time.monotonic() - since >= QUIET_S else None

        return self.wait(quiet, f"a settled picture ({what})")

    def message(self):
        loc = self.box.locator(".nblib-message")
        return " ".join(loc.first.inner_text().split()) if loc.count() else ""

    def field(self, key):
        loc = self.box.locator(f".nblib-ctl-{key} input")
        assert loc.count() == 1, f"no input for .nblib-ctl-{key} inside {BOX}"
        return loc.first

    def type(self, key, text):
        field = self.field(key)
        field.scroll_into_view_if_needed()
        sent = self.mon.sent
        field.fill(text)
        field.press("Enter")
        self.wait(
            lambda: self.mon.sent > sent, f"the kernel to receive {key} = {text!r}"
        )
        self.wait(
            lambda: self.mon.idle, f"the kernel to go idle after {key} = {text!r}"
        )

    def shot(self, name):
        self.n += 1
        self.box.scroll_into_view_if_needed()
        self.box.screenshot(path=str(self.outdir / f"{self.n:02d}-{name}.png"))

    def check_clean(self, where):
        problems = list(self.mon.new_problems())
        if self.page.locator(".jupyter-widgets-error-widget").count():
            problems.append("a widget failed to render")
        bad = self.page.get_by_text(re.compile("Error displaying widget"))
        if bad.count():
            problems.append(f'"{bad.first.inner_text()[:200]}" shown')
        errs = self.box.locator('[data-mime-type="application/vnd.jupyter.stderr"]')
        if errs.count():
            problems.append(
                f"error output inside the widget: {errs.first.inner_text()[:500]}"
            )
        assert not problems, f"{NOTEBOOK} ({where}):\n" + "\n".join(problems)


def test_coast_widget_in_jupyterlab(e2e):
    e2e.start()  # a clear skip -- or a failure under NBLIB_REQUIRE_BROWSER=1 -- if tools are missing
    if not (e2e.server.root / NOTEBOOK).exists():
        pytest.fail(f"{NOTEBOOK} missing from the served notebooks", pytrace=False)
    timings = e2e.timings.setdefault(NOTEBOOK, {})
    e2e.server.delete_sessions()
    page, mon = e2e.new_page()
    t0 = time.monotonic()
    try:
        _drive(page, mon, e2e, timings)
    except BaseException:
        page.screenshot(
            path=str(e2e.artifacts / f"FAILED-{NOTEBOOK.removesuffix('.ipynb')}.png"),
            full_page=True,
        )
        raise
    finally:
        timings["total_s"] = round(time.monotonic() - t0, 2)
        e2e.close_page(page)
        (e2e.artifacts / "timings.json").write_text(json.dumps(e2e.timings, indent=2))


def _drive(page, mon, e2e, t):
    coast = Coast(page, mon, e2e)
    t["open_s"], _ = open_and_run_all(page, e2e.server, NOTEBOOK, mon)
    t1 = time.monotonic()

    def ran():
        s = page.evaluate(NOTEBOOK_STATE_JS)
        if s and s["errors"]:
            return s
        return (
            s
            if s and s["pending"] == 0 and s["kernel"] == "idle" and mon.idle
            else None
        )

    s = coast.wait(ran, "all cells to run")
    t["run_all_s"] = round(time.monotonic() - t1, 2)
    assert not s["errors"], f"cell error output(s): {s['errors']}"
    coast.box.wait_for(state="visible")
    first = coast.settle("after run all")
    assert coast.message() == "", f"message after run all: {coast.message()!r}"
    coast.shot("ready")
    coast.check_clean("after run all")

    # 1. a valid change: depth scale 20 -> 400 redraws the maps
    t2 = time.monotonic()
    coast.type("depth-scale", "400")
    coast.wait(
        lambda: coast.picture() not in (None, first),
        "the maps to change after depth scale = 400",
    )
    changed = coast.settle("after depth scale = 400")
    t["change_s"] = round(time.monotonic() - t2, 2)
    assert changed != first
    assert coast.message() == "", (
        f"message after an accepted change: {coast.message()!r}"
    )
    assert float(coast.field("depth-scale").input_value()) == 400.0
    coast.shot("depth-scale-400")
    coast.check_clean("after depth scale = 400")

    # 2. an invalid value: reach 1.5 (grid steps; the rule needs 0 < reach <= 1) is refused; message shown,
    #    field and maps keep the last good state
    coast.type("reach", "1.5")
    msg = coast.wait(
        lambda: (m := coast.message()) and re.search(r"reach = 1\.5", m) and m,
        "the refusal message for reach = 1.5",
    )
    t["refusal_message"] = msg
    after = coast.settle("after the refused reach")
    assert after == changed, "the maps changed although reach = 1.5 was refused"
    coast.wait(
        lambda: coast.field("reach").input_value() == "0.5",
        "the reach field to show its last good value 0.5 again",
    )
    assert float(coast.field("depth-scale").input_value()) == 400.0
    coast.shot("reach-refused")
    coast.check_clean("after the refused reach")
