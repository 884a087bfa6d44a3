"""The collection's widgets in a real browser: JupyterLab driven in headless Chromium.

nbval proves the kernel side only. A student meets the widgets in JupyterLab,
where the failures that matter -- "Error displaying widget", a control that
does not redraw, an exception in a callback that reaches only the log console
-- pass nbval silently. For each interactive notebook this test, like a
student, opens the notebook (a throw-away copy) on a fresh kernel, runs all
cells and then works the widget step by step (``CASES``), asserting after
every step that the kernel received the input and went idle and that the
figure (the image in ``.nblib-plot``) changed:

* 06 explorer: keyboard slider (point i), a typed truth degree, 1.5 typed
  (refused: ``.nblib-message`` names it, figure and field keep their last good
  state), a valid value again, the membership shown (Dropdown), the knot kind;
* 03 basis: n_ctrl slider, knot kind (ToggleButtons), a custom knot slider,
  an order beyond n_ctrl (refused as above), a valid order again;
* 01 triple: the T and F sliders, and 1.5 typed into a slider readout (the
  slider clamps it to 1, so it cannot be refused: it must show 1.00), the
  cube turned with the mouse;
* 12 fit, 14 NURBS, 15 decisions: their sliders, dropdowns, toggles and checkbox;
* every live 3-D view (``.nblib-view3d``, plotly WebGL): dragged with the
  mouse -- the camera must change in the browser *and* in Python (plotly
  syncs it back; read through the kernel) while the data stay; in 09 a click
  on the legend's "control net" hides the nets;
* 05 curve editor, when present: a control point dragged in the plane, a
  membership handle dragged above 1 (refused: message, handles and curve
  keep their last good state), the order slider.

A live view's "figure" is a hash of its plotly data (arrays, visibility),
title and handles; an inline picture's is its ``<img>`` data URL.

Any browser console error, page error, "Error displaying widget", error output
or kernel ``error`` message (read from the kernel websocket) fails the test.
Screenshots of every step go to ``e2e-artifacts/<notebook>/`` (not committed).
The harness (server, browser, process bookkeeping) is in ``e2e_harness.py``; its
module-scoped fixture ``e2e`` is imported below.
Run only these tests with ``pytest -m browser``.
"""

from __future__ import annotations

import hashlib
import json
import re
import time
from dataclasses import dataclass

import pytest
from e2e_harness import FNV_JS, NOTEBOOK_STATE_JS, e2e, open_and_run_all  # noqa: F401  (e2e: the fixture; a conftest.py here would clash with tests/conftest.py)

pytestmark = pytest.mark.browser

QUIET_S = 0.6  # the figure must be unchanged this long, with the kernel idle, to count as settled
INVALID = "1.5"  # a membership degree outside [0, 1]


def labelled(kind: str, label: str, inner: str = "") -> str:
    """Selector of an ipywidgets 8 control by its description, e.g. the Text "T (truth)"."""
    return f'.{kind}:has(> .widget-label:text-is("{label}")) {inner}'.strip()


def slider(label):
    return labelled("widget-slider", label, ".noUi-handle[role=slider]")


@dataclass(frozen=True)
class Step:
    """One interaction with a widget and what it must do.

    kind    ``key`` (focus a slider handle, press ``value``; ArrowRight turns
            into ArrowLeft at the maximum), ``drag3d`` (drag the live 3-D view
            ``target`` with the mouse), ``legend`` (click the legend entry
            ``value`` of the view ``target``), ``dragshape`` (drag the handle
            ``value`` = ``"point:2:dx:dy"`` / ``"truth:1:dx:dy"``, pixels, of the
            curve editor's view ``target``), ``fill`` (type ``value`` into an
            input and press Enter; ``"valid"`` = a membership far from the
            current and the last typed ones), ``readout`` (type ``value`` into a
            slider's editable readout), ``check`` (click a Checkbox), ``select`` (a Dropdown: option
            ``value`` or the first other one), ``toggle`` (ToggleButtons: button
            ``value`` or the first unselected one).
    optional  skip the step when ``target`` is not in the box (a notebook
            still on the previous, PNG-only widget).
    expect  ``change``: the kernel handles it and the figure changes;
            ``camera``: the figure's data stay, its camera changes (in the
            browser and in Python);
            ``refuse``: the message matches ``message`` (a regex), the figure
            and the control keep their last good state.
    """

    name: str
    kind: str
    target: str
    value: str | None = None
    expect: str = "change"
    message: str | None = None
    optional: bool = False


@dataclass(frozen=True)
class Case:
    """One interactive notebook: its widget box (CSS class) and the steps that drive it.

    ``errors_only``: the box's ``.nblib-message`` is empty while all is well
    (the nblib.widgets contract), so it must be empty after every accepted step.
    """

    pattern: str
    box: str
    steps: tuple
    required: bool = True
    errors_only: bool = True
    uses: str | None = (
        None  # a not-required case runs only when the notebook's source mentions this
    )


TRUTH_FIELD = labelled("widget-text", "T (truth)", "input")
VIEW3D = ".nblib-view3d"
ROTATE = Step("rotate", "drag3d", VIEW3D, expect="camera", optional=True)
CASES = [
    # 06 -- nblib.widgets.surface_explorer
    Case(
        "09-*.ipynb",
        ".nblib-explorer",
        (
            Step("slider", "key", slider("point i"), "ArrowRight"),
            Step("membership", "fill", TRUTH_FIELD, "valid"),
            Step(
                "invalid",
                "fill",
                TRUTH_FIELD,
                INVALID,
                expect="refuse",
                message=r"1\.5 is outside \[0, 1\]",
            ),
            Step("recover", "fill", TRUTH_FIELD, "valid"),
            Step(
                "switch",
                "select",
                labelled("widget-dropdown", "show", "select"),
                "falsity",
            ),
            Step(
                "knots", "toggle", labelled("widget-toggle-buttons", "knots"), "uniform"
            ),
            Step("rotate", "drag3d", VIEW3D, expect="camera"),
            Step("net", "legend", VIEW3D, "control net"),
            Step("order", "key", slider("order_w"), "ArrowLeft"),
            Step("rotate again", "drag3d", VIEW3D, expect="camera"),
        ),
    ),
    # 03 -- nblib.widgets.basis_explorer (no memberships: knots and order instead)
    Case(
        "03-*.ipynb",
        ".nblib-basis",
        (
            Step("slider", "key", slider("n_ctrl"), "ArrowRight"),
            Step(
                "switch",
                "toggle",
                labelled("widget-toggle-buttons", "knots"),
                "uniform",
            ),
            Step(
                "custom", "toggle", labelled("widget-toggle-buttons", "knots"), "custom"
            ),
            Step(
                "knot",
                "key",
                ".widget-slider:has(> .widget-label:text-matches('^t_')) "
                ".noUi-handle[role=slider]",
                "ArrowLeft",
            ),
            Step(
                "invalid",
                "key",
                slider("order"),
                "End",
                expect="refuse",
                message=r"order = \d+ is larger than the number of control points",
            ),
            Step("recover", "key", slider("order"), "ArrowLeft"),
        ),
    ),
    # 01 -- nblib.widgets.triple_checker (memberships are sliders: 1.5 is clamped to 1)
    Case(
        "01-*.ipynb",
        ".nblib-triple",
        (
            Step("slider", "key", slider("T (truth)"), "ArrowRight"),
            Step("membership", "key", slider("F (falsity)"), "ArrowLeft"),
            Step(
                "clamped",
                "readout",
                labelled("widget-slider", "I (indet.)", ".widget-readout"),
                INVALID,
            ),
            ROTATE,
        ),
    ),
    # 12 -- nblib.widgets.fit_explorer (earlier: written in the notebook, summary in .nblib-message)
    Case(
        "12-*.ipynb",
        ".nblib-fit",
        (
            Step("slider", "key", slider("net n_u"), "ArrowRight"),
            Step("smoothing", "key", slider("smoothing"), "ArrowRight"),
            Step("check", "check", ".widget-checkbox input[type=checkbox]"),
            ROTATE,
        ),
        required=False,
        errors_only=False,
    ),
    # 14 -- nblib.widgets.nurbs_explorer
    Case(
        "14-*.ipynb",
        ".nblib-nurbs",
        (
            Step("slider", "key", slider("weight"), "ArrowRight"),
            Step(
                "switch",
                "select",
                labelled("widget-dropdown", "membership", "select"),
                "falsity",
            ),
            Step("point", "select", labelled("widget-dropdown", "point", "select")),
            ROTATE,
        ),
        required=False,
        errors_only=False,
    ),
    # 15 -- nblib.widgets.decision_explorer
    Case(
        "15-*.ipynb",
        ".nblib-decision",
        (
            Step("slider", "key", slider("I"), "ArrowRight"),
            Step(
                "key",
                "toggle",
                labelled("widget-toggle-buttons", "rank by"),
                "accuracy",
            ),
            Step("point", "select", labelled("widget-dropdown", "point", "select")),
            ROTATE,
        ),
        required=False,
        errors_only=False,
    ),
    # 05 -- nblib.widgets.curve_editor (handles dragged with the mouse)
    Case(
        "05-*.ipynb",
        ".nblib-curve",
        (
            Step("drag point", "dragshape", ".nblib-view2d", "point:2:0:-60"),
            Step(
                "too true",
                "dragshape",
                ".nblib-view2d",
                "truth:1:0:-400",
                expect="refuse",
                message=r"truth\[1\] = [\d.]+ is outside \[0, 1\]",
            ),
            Step("drag value", "dragshape", ".nblib-view2d", "falsity:3:0:30"),
            Step("order", "key", slider("order"), "ArrowRight"),
        ),
        required=False,
        uses="curve_editor",
    ),
]


# --------------------------------------------------------------------------- page helpers
_FINGERPRINT_JS = (
    """(root) => {
  const plots = root.matches('.nblib-plot') ? [root] : [...root.querySelectorAll('.nblib-plot')];
  if (!plots.length) return {missing: true};
  const parts = [];
  """
    + FNV_JS
    + """
  const hash = fnv;
  for (const p of plots) {
    for (const img of p.querySelectorAll('img')) {
      if (!img.complete || !img.naturalWidth) return {loading: true};
      parts.push(hash(img.src));
    }
    // a live plotly view: its data, visibility, title and handles (a WebGL canvas cannot be read)
    const gds = p.matches('.js-plotly-plot') ? [p] : [...p.querySelectorAll('.js-plotly-plot')];
    for (const gd of gds) {
      if (!gd.data || !gd._fullLayout) return {loading: true};
      parts.push(hash(JSON.stringify(gd.data.map(t => [t.visible, t.x, t.y, t.z]))
                      + JSON.stringify((gd.layout.title || {}).text || '')
                      + JSON.stringify((gd.layout.shapes || []).map(s => [s.xanchor, s.yanchor]))));
    }
    for (const c of p.querySelectorAll('canvas')) {
      if (c.width && !c.closest('.js-plotly-plot')) parts.push(hash(c.toDataURL()));
    }
  }
  return parts.length ? {data: parts.join('|')} : {empty: true};
}"""
)

_CAMERA_JS = """(gd) => { const c = gd._fullLayout && gd._fullLayout.scene && gd._fullLayout.scene.camera;
  return c ? {x: c.eye.x, y: c.eye.y, z: c.eye.z} : null; }"""

# the cameras Python holds for every live 3-D view (plotly syncs the browser's camera back)
_PY_CAMERAS = (
    "import json as _j\n"
    "from ipywidgets.widgets.widget import _instances as _w\n"
    "print(_j.dumps([v.layout.scene.camera.eye.to_plotly_json() for v in list(_w.values())"
    " if type(v).__name__ == 'FigureWidget' and 'nblib-view3d' in v._dom_classes]))\n"
    "del _j, _w\n"
)

_KERNEL_RUN_JS = """async (code) => {
  const k = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
  const f = k.requestExecute({code, silent: false, store_history: false});
  let out = '';
  f.onIOPub = (m) => { if (m.header.msg_type === 'stream') out += m.content.text; };
  await f.done;
  return out;
}"""


# a slider handle's value as shown: the readout text (aria-valuenow is rounded to 0.1)
_SLIDER_JS = """(h) => {
  const w = h.closest('.widget-slider');
  const r = w && w.querySelector('.widget-readout');
  return (r ? r.textContent.trim() : '') + ' @' + h.getAttribute('aria-valuenow');
}"""


def _short(fp):
    return fp[:10] if fp else fp


class Driver:
    """One open notebook: its widget box, the monitor, screenshots and timings."""

    def __init__(self, page, mon, case: Case, name: str, timings: dict, e2e):
        self.page, self.mon, self.case, self.name, self.t = (
            page,
            mon,
            case,
            name,
            timings,
        )
        self.timeout_s = e2e.timeout_ms / 1000
        self.box = page.locator(case.box).first
        self.outdir = e2e.artifacts / name.removesuffix(".ipynb")
        self.outdir.mkdir(parents=True, exist_ok=True)
        for old in self.outdir.glob("*.png"):
            old.unlink()
        self.n = 0
        self.settled = None  # the fingerprint the last settle() ended on

    # ---- state
    def state(self):
        return self.page.evaluate(NOTEBOOK_STATE_JS)

    def fingerprint(self):
        r = self.box.evaluate(_FINGERPRINT_JS)
        if r.get("missing"):
            raise AssertionError(f"{self.case.box} has no .nblib-plot figure inside")
        data = r.get("data")
        return hashlib.sha1(data.encode()).hexdigest() if data else None

    def message(self) -> str:
        loc = self.page.locator(
            f"{self.case.box} .nblib-message, {self.case.box}.nblib-message"
        )
        if loc.count() == 0:
            return ""
        return " ".join(loc.first.inner_text().split())

    def wait(self, cond, what: str):
        timeout_s = self.timeout_s
        deadline = time.monotonic() + timeout_s
        while True:
            v = cond()
            if v:
                return v
            if time.monotonic() > deadline:
                raise AssertionError(
                    f"{self.name}: timed out after {timeout_s:.0f}s waiting for {what} "
                    f"(kernel {self.mon.state}, {len(self.mon.pending)} pending)"
                )
            self.page.wait_for_timeout(50)  # lets Playwright deliver websocket events

    def settle(self, what: str) -> str:
        """Kernel idle with nothing pending, and the figure painted and unchanged for QUIET_S."""
        last, since = object(), time.monotonic()

        def quiet():
            nonlocal last, since
            fp = self.fingerprint()
            if fp is None or fp != last or not self.mon.idle:
                last, since = fp, time.monotonic()
                return None
            return fp if time.monotonic() - since >= QUIET_S else None

        self.settled = self.wait(quiet, f"a settled figure ({what})")
        return self.settled

    def shot(self, step: str):
        self.n += 1
        self.box.scroll_into_view_if_needed()
        self.box.screenshot(path=str(self.outdir / f"{self.n:02d}-{step}.png"))

    def check_clean(self, where: str):
        """No widget render errors, no error output in the box, nothing new in the monitor."""
        problems = list(self.mon.new_problems())
        broken = self.page.locator(".jupyter-widgets-error-widget")
        if broken.count():
            problems.append(f"{broken.count()} widget(s) failed to render")
        bad = self.page.get_by_text(re.compile("Error displaying widget"))
        if bad.count():
            problems.append(f'"{bad.first.inner_text()[:200]}" shown')
        errs = self.box.locator('[data-mime-type="application/vnd.jupyter.stderr"]')
        if errs.count():
            problems.append(
                f"error output inside the widget: {errs.first.inner_text()[:500]}"
            )
        assert not problems, f"{self.name} ({where}):\n" + "\n".join(problems)

    # ---- controls
    def control(self, step: Step):
        loc = self.box.locator(step.target)
        assert loc.count() > 0, (
            f"{self.name}: step {step.name!r}: no control {step.target!r} in "
            f"{self.case.box} (changed widget? update CASES)"
        )
        loc = loc.first
        loc.scroll_into_view_if_needed()
        return loc

    def snapshot(self, step: Step):
        """What the control shows now (to check that a refused input is set back)."""
        loc = self.control(step)
        if step.kind in ("drag3d", "legend"):
            return None
        if (
            step.kind == "dragshape"
        ):  # where the handle is, in data units (pixels move with the page)
            return loc.evaluate(
                "(gd, k) => [gd.layout.shapes[k].xanchor, gd.layout.shapes[k].yanchor]",
                self._handle(step, index=True),
            )
        if step.kind == "key":
            return loc.evaluate(_SLIDER_JS)
        if step.kind == "fill":
            return loc.input_value()
        if step.kind == "readout":
            return loc.inner_text().strip()
        if step.kind == "check":
            return str(loc.is_checked())
        if step.kind == "select":
            return loc.evaluate("s => s.options[s.selectedIndex].textContent")
        return loc.locator("button.mod-active").first.inner_text()

    def run(self, step: Step, typed: list):
        """Do one step; returns (figure before, figure after, what was done)."""
        if step.optional and self.box.locator(step.target).count() == 0:
            self.t[step.name] = f"skipped: no {step.target} in {self.case.box}"
            return None
        # the previous step (or Run All) ended on a settled figure; if it is still the one shown,
        # with the kernel idle, it has been quiet since (screenshot, checks): no second QUIET_S
        now = self.fingerprint()
        if now is not None and now == self.settled and self.mon.idle:
            before = now
        else:
            before = self.settle(f"before {step.name}")
        shown = self.snapshot(step)
        camera = self.camera(step) if step.expect == "camera" else None
        sent = self.mon.sent
        t0 = time.monotonic()
        detail = getattr(self, f"_do_{step.kind}")(step, typed)
        self.wait(
            lambda: self.mon.sent > sent,
            f"the kernel to receive the {step.name} input ({detail}; nothing was sent)",
        )
        if step.expect == "change":
            self.wait(
                lambda: self.fingerprint() not in (None, before),
                f"the figure to change after {step.name} ({detail})",
            )
        elif step.expect == "camera":
            self.wait(
                lambda: self.camera(step) != camera,
                f"the camera to change after {step.name} ({detail})",
            )
        self.wait(lambda: self.mon.idle, f"the kernel to go idle after {step.name}")
        after = self.settle(f"after {step.name}")
        self.t[f"{step.name}_s"] = round(time.monotonic() - t0, 2)
        self.t[step.name] = detail
        msg = self.message()
        if step.expect == "refuse":

            def refused():
                m = self.message()
                return m if re.search(step.message, m) else None

            msg = self.wait(
                refused, f"a message matching {step.message!r} after {step.name}"
            )
            after = self.settle(f"after the refused {step.name}")
            self.t[f"{step.name}_message"] = msg
            assert after == before, (
                f"{self.name}: figure changed although {step.name} was refused "
                f"({detail}; {_short(before)} -> {_short(after)}; {msg!r})"
            )
            back = self.snapshot(step)
            assert back == shown, (
                f"{self.name}: the control was not set back after the refused "
                f"{step.name}: shows {back!r}, last good {shown!r}"
            )
        elif step.expect == "camera":
            assert after == before, (
                f"{self.name}: the data changed when only the camera should ({detail})"
            )
            now = self.camera(step)
            assert now != camera, (
                f"{self.name}: camera unchanged after {step.name} ({detail})"
            )
            synced = self.python_cameras()
            # on a loaded machine the front end commits the camera after the drag settles:
            # wait (bounded) until the kernel holds the camera the student sees
            deadline = time.monotonic() + 20
            while time.monotonic() < deadline and not any(
                all(abs(c.get(a, 0.0) - now[a]) < 1e-6 for a in "xyz") for c in synced
            ):
                self.page.wait_for_timeout(500)
                now = self.camera(step)
                synced = self.python_cameras()
            self.t[f"{step.name}_camera"] = {
                "before": camera,
                "after": now,
                "python": synced,
            }
            assert any(
                all(abs(c.get(a, 0.0) - now[a]) < 1e-6 for a in "xyz") for c in synced
            ), (
                f"{self.name}: Python does not see the camera left by {step.name}: browser {now}, python {synced}"
            )
        else:
            assert after != before, (
                f"{self.name}: figure unchanged after {step.name} ({detail})"
            )
            if self.case.errors_only:
                assert not msg, (
                    f"{self.name}: message after the accepted {step.name} ({detail}): {msg!r}"
                )
        self.shot(step.name)
        self.check_clean(step.name)
        return before, after, detail

    def camera(self, step: Step):
        return self.control(step).evaluate(_CAMERA_JS)

    def python_cameras(self):
        out = self.page.evaluate(_KERNEL_RUN_JS, _PY_CAMERAS)
        self.wait(lambda: self.mon.idle, "the kernel to answer the camera query")
        return json.loads(out.strip().splitlines()[-1]) if out.strip() else []

    def _do_drag3d(self, step: Step, typed):
        view = self.control(step)
        box = view.bounding_box()
        x0, y0 = box["x"] + box["width"] * 0.45, box["y"] + box["height"] * 0.6
        self.page.mouse.move(x0, y0)
        self.page.mouse.down()
        for k in range(8):
            self.page.mouse.move(x0 + 15 * (k + 1), y0 - 4 * (k + 1))
        self.page.mouse.up()
        return "dragged 120 px right, 32 px up"

    def _do_legend(self, step: Step, typed):
        item = (
            self.control(step)
            .locator(".legend .traces")
            .filter(has_text=step.value)
            .first
        )
        item.click()
        return f"legend entry {step.value!r} clicked"

    def _handle(self, step: Step, index=False):
        """The curve editor's handle named by ``step.value`` ("point:2:dx:dy" / "truth:1:dx:dy")."""
        kind, i, dx, dy = step.value.split(":")
        shapes = self.control(step).locator(".shapelayer path")
        n = shapes.count() // 4 if shapes.count() % 4 == 0 else shapes.count()
        fields = ("truth", "indeterminacy", "falsity")
        k = int(i) if kind == "point" else n * (1 + fields.index(kind)) + int(i)
        return k if index else (shapes.nth(k), float(dx), float(dy))

    def _do_dragshape(self, step: Step, typed):
        shape, dx, dy = self._handle(step)
        b = shape.bounding_box()
        x0, y0 = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
        self.page.mouse.move(x0, y0)
        self.page.mouse.down()
        for k in range(10):
            self.page.mouse.move(x0 + dx * (k + 1) / 10, y0 + dy * (k + 1) / 10)
        self.page.mouse.up()
        return f"handle {step.value} dragged"

    def _do_key(self, step: Step, typed):
        handle = self.control(step)
        old = handle.evaluate(_SLIDER_JS)
        now, low, high = (
            handle.get_attribute(f"aria-value{a}") for a in ("now", "min", "max")
        )
        key = step.value or "ArrowRight"
        if key == "ArrowRight" and now == high:
            key = "ArrowLeft"
        elif key == "ArrowLeft" and now == low:
            key = "ArrowRight"
        sent = self.mon.sent
        handle.focus()
        handle.press(key)
        # aria-valuenow has one decimal only (noUiSlider): compare the readout as well. A refused
        # value may be set back by the kernel before we look: then "sent to the kernel" counts.
        moved = self.wait(
            lambda: (
                (v := handle.evaluate(_SLIDER_JS)) != old and v or self.mon.sent > sent
            ),
            f"slider {step.target!r} to move on {key}",
        )
        return f"slider {old} -> {moved if isinstance(moved, str) else handle.evaluate(_SLIDER_JS)} ({key})"

    def _do_fill(self, step: Step, typed):
        field = self.control(step)
        old = field.input_value()
        text = step.value
        if text == "valid":  # far from what is shown and from what was typed before
            taken = []
            for v in (old, *typed):
                try:
                    taken.append(float(v))
                except ValueError:
                    pass
            text = next(
                c
                for c in ("0.25", "0.75", "0.5")
                if all(abs(float(c) - v) > 0.1 for v in taken)
            )
        typed.append(text)
        field.fill(text)
        field.press("Enter")
        return f"typed {text!r} over {old!r}"

    def _do_readout(self, step: Step, typed):
        readout = self.control(step)
        old = readout.inner_text().strip()
        readout.click()
        readout.fill(step.value)
        readout.press("Enter")
        self.page.wait_for_function(
            "([r, old]) => r.textContent.trim() !== old",
            arg=[readout.element_handle(), old],
        )
        return f"readout {old!r} -> typed {step.value!r} -> shows {readout.inner_text().strip()!r}"

    def _do_select(self, step: Step, typed):
        sel = self.control(step)
        labels = sel.evaluate("s => [...s.options].map(o => o.textContent)")
        cur = sel.evaluate("s => s.options[s.selectedIndex].textContent")
        new = (
            step.value
            if step.value and step.value != cur
            else next(o for o in labels if o != cur)
        )
        sel.select_option(label=new)
        return f"dropdown {cur!r} -> {new!r}"

    def _do_check(self, step: Step, typed):
        box = self.control(step)
        old = box.is_checked()
        box.click()
        return f"checkbox {old} -> {box.is_checked()}"

    def _do_toggle(self, step: Step, typed):
        group = self.control(step)
        buttons = group.locator("button")
        names = [buttons.nth(k).inner_text().strip() for k in range(buttons.count())]
        active = group.locator("button.mod-active").first.inner_text().strip()
        new = (
            step.value
            if step.value and step.value != active
            else next(n for n in names if n != active)
        )
        buttons.nth(names.index(new)).click()
        return f"toggle {active!r} -> {new!r}"


# --------------------------------------------------------------------------- the test
def _notebook_for(case: Case, folder):
    found = sorted(
        p for p in folder.glob(case.pattern) if not p.name.endswith("-checkpoint.ipynb")
    )
    if not found:
        if case.required:
            pytest.fail(
                f"no notebook matching {folder}/{case.pattern} (the widget box "
                f"{case.box} must be driven)",
                pytrace=False,
            )
        pytest.skip(f"notebooks/{case.pattern} not written (yet)")
    if case.uses and case.uses not in found[0].read_text(encoding="utf-8"):
        pytest.skip(f"{found[0].name} does not use {case.uses} (yet)")
    return found[0].name


@pytest.mark.parametrize("case", CASES, ids=[c.box.lstrip(".") for c in CASES])
def test_widget_in_jupyterlab(case, e2e):
    e2e.start()  # a clear skip -- or a failure under NBLIB_REQUIRE_BROWSER=1 -- if tools are missing
    nb = _notebook_for(case, e2e.server.root)  # the server's copy, made when it started
    t = e2e.timings.setdefault(nb, {})
    e2e.server.delete_sessions()
    t0 = time.monotonic()
    page, mon = e2e.new_page()
    try:
        _drive(page, mon, case, nb, t, e2e)
    except BaseException:
        page.screenshot(
            path=str(e2e.artifacts / f"FAILED-{nb.removesuffix('.ipynb')}.png"),
            full_page=True,
        )
        raise
    finally:
        t["total_s"] = round(time.monotonic() - t0, 2)
        if mon.blocked:
            t["blocked_outside_requests"] = sorted(set(mon.blocked))[:20]
        e2e.close_page(page)
        (e2e.artifacts / "timings.json").write_text(json.dumps(e2e.timings, indent=2))


def _open_and_run(page, mon, drv: Driver, nb: str, t: dict, e2e):
    t["open_s"], t["problems_before_run"] = open_and_run_all(page, e2e.server, nb, mon)
    t1 = time.monotonic()

    def ran():
        s = drv.state()
        if s and s["errors"]:
            return s  # a cell failed: stop waiting
        return (
            s
            if s and s["pending"] == 0 and s["kernel"] == "idle" and mon.idle
            else None
        )

    s = drv.wait(ran, "all cells to run")
    t["run_all_s"] = round(time.monotonic() - t1, 2)
    assert not s["errors"], f"{nb}: cell error output(s): {s['errors']}"
    if s["stderr"]:
        t["stderr_outputs"] = s["stderr"]
    for expected in s["expected"]:  # shown on purpose by cells tagged raises-exception
        if expected in mon.kernel_errors:
            mon.kernel_errors.remove(expected)
    drv.box.wait_for(state="visible")
    drv.settle("after run all")
    drv.shot("ready")
    drv.check_clean("after run all")


def _drive(page, mon, case: Case, nb: str, t: dict, e2e):
    drv = Driver(page, mon, case, nb, t, e2e)
    _open_and_run(page, mon, drv, nb, t, e2e)
    typed: list[str] = []
    for step in case.steps:
        drv.run(step, typed)
        if step.kind == "readout" and step.value == INVALID:
            shown = drv.snapshot(step)
            assert float(shown) <= 1.0, (
                f"{nb}: {INVALID} typed into a [0, 1] slider shows {shown!r}"
            )
    drv.check_clean("end")
