"""The geometry chapters' widgets in a real browser: JupyterLab driven in headless Chromium.

Like a student, each test opens its notebook (the harness's throw-away copy) on a
fresh kernel, runs all cells, waits for an idle kernel and then works the widget:

* 05 curve editor (``nblib.widgets.curve_editor``, a plotly ``CurveView``): drag a
  control point in the plane with the mouse. The graph div's ``data`` must show
  the kernel's answer: the polygon trace has the point where it was dropped, the
  "moved point" basis trace is ``N_i``, and the curve moved by exactly
  ``N_i(t) * (P_i new - P_i old)`` (linearity of ``C(t) = sum_i N_i(t) P_i``).
  Then drag a truth handle above 1: the message names it, the handle jumps back
  and the curve keeps its last good state. Then one keyboard step of the order
  slider: the status line shows the new order and the curve changes. (While notebook 05 has no editor yet,
  the same library widget is driven in a scratch notebook written into the
  server's copy, and a warning says so.) An accepted drag clears the message.
* 06 de Boor: one ArrowRight on the ``t`` slider of the ``interact``: the kernel
  gets it, the figure (``<img>`` data URL in ``.widget-output``) changes once.
* 07 sweep: one ArrowRight on the ``u`` slider: the isocurve traces of the plotly
  3-D view change and its control points are ``Q_j(u) = sum_i B_i,3(u) P_ij``
  (Bernstein weights written out here; the net is the paper's 4 x 4 example).
  Then a mouse drag on the 3-D view: ``layout.scene.camera`` changes and is
  synced to the kernel, and another sweep step keeps the camera. (Since notebook
  07 draws its sweep with matplotlib through ``interact``, that slider is
  stepped like 06's instead, u by 0.05, and a warning says so.)

Any console error, page error, "Error displaying widget", error output or kernel
``error`` message (the harness's ``PageMonitor``) fails the test. Screenshots of
each widget before and after every step go to ``e2e-artifacts/geometry/<notebook>/``.
One Lab server and browser for the module (fixture ``e2e`` of ``e2e_harness.py``).
Run with ``pytest -m browser tests/browser/test_geometry_e2e.py``.
"""

from __future__ import annotations

import hashlib
import json
import re
import time
import warnings
from math import comb

import nbformat
import numpy as np
import pytest
from e2e_harness import FNV_JS, NOTEBOOK_STATE_JS, e2e, open_and_run_all  # noqa: F401  (e2e: the fixture; a conftest.py here would clash with tests/conftest.py)

pytestmark = pytest.mark.browser

QUIET_S = 0.6  # the figure must be unchanged this long, with the kernel idle, to count as settled
SCRATCH_05 = "zz-geometry-curve-editor.ipynb"  # written into the server's copy only, never into notebooks/

# what a plotly graph div shows: every trace's name and data, the shapes' anchors, the camera
_PLOTLY_JS = """(gd) => {
  if (!gd || !gd.data || !gd._fullLayout) return null;
  const arr = a => (a === undefined || a === null) ? [] : Array.from(a, v => (v === null ? null : +v));
  const traces = {};
  for (const d of gd.data) traces[d.name] = {x: arr(d.x), y: arr(d.y), z: d.type === 'surface' ? null : arr(d.z)};
  const shapes = (gd.layout.shapes || []).map(s => [s.xref, +s.xanchor, +s.yanchor]);
  const scene = gd.layout.scene;
  return {traces, shapes, camera: scene && scene.camera ? JSON.stringify(scene.camera) : null};
}"""

_SLIDER_JS = """(h) => {
  const w = h.closest('.widget-slider');
  const r = w && w.querySelector('.widget-readout');
  return (r ? r.textContent.trim() : '') + ' @' + h.getAttribute('aria-valuenow');
}"""

_IMG_JS = (
    """(box) => {
  """
    + FNV_JS
    + """
  const imgs = [...box.querySelectorAll('.widget-output img')];
  if (!imgs.length || imgs.some(i => !i.complete || !i.naturalWidth)) return null;
  return imgs.map(i => fnv(i.src)).join('|');
}"""
)


def _digest(value) -> str:
    return hashlib.sha1(json.dumps(value, sort_keys=True).encode()).hexdigest()[:12]


class Session:
    """One open notebook: page, monitor, waiting, screenshots, error checks and timings."""

    def __init__(self, e2e, nb: str):
        self.e2e, self.nb = e2e, nb
        self.timeout_s = e2e.timeout_ms / 1000
        self.t = e2e.timings.setdefault(f"geometry/{nb}", {})
        self.outdir = e2e.artifacts / "geometry" / nb.removesuffix(".ipynb")
        self.outdir.mkdir(parents=True, exist_ok=True)
        for old in self.outdir.glob("*.png"):
            old.unlink()
        self.n = 0
        self.page, self.mon = e2e.new_page()

    # ---- waiting
    def wait(self, cond, what: str, timeout_s: float | None = None):
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            v = cond()
            if v:
                return v
            if time.monotonic() > deadline:
                self.check_clean(f"timed out waiting for {what}")
                raise AssertionError(
                    f"{self.nb}: timed out waiting for {what} "
                    f"(kernel {self.mon.state}, {len(self.mon.pending)} pending)"
                )
            self.page.wait_for_timeout(50)  # lets Playwright deliver websocket events

    def settle(self, read, what: str):
        """Kernel idle with nothing pending and ``read()`` unchanged (and not None) for QUIET_S."""
        last, since = object(), time.monotonic()

        def quiet():
            nonlocal last, since
            v = read()
            if v is None or v != last or not self.mon.idle:
                last, since = v, time.monotonic()
                return None
            return v if time.monotonic() - since >= QUIET_S else None

        return self.wait(quiet, f"a settled view ({what})")

    def handled(self, sent_before: int, what: str):
        self.wait(
            lambda: self.mon.sent > sent_before,
            f"the kernel to receive {what} (nothing was sent)",
        )
        self.wait(lambda: self.mon.idle, f"the kernel to go idle after {what}")

    # ---- checks and records
    def check_clean(self, where: str):
        problems = list(self.mon.new_problems())
        broken = self.page.locator(".jupyter-widgets-error-widget")
        if broken.count():
            problems.append(f"{broken.count()} widget(s) failed to render")
        bad = self.page.get_by_text(re.compile("Error displaying widget"))
        if bad.count():
            problems.append(f'"{bad.first.inner_text()[:200]}" shown')
        errs = self.page.locator(
            '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]'
        )
        for k in range(errs.count()):
            text = errs.nth(k).inner_text()
            if "Traceback" in text or "Error" in text:
                problems.append(f"error output: {text[:500]}")
                break
        assert not problems, f"{self.nb} ({where}):\n" + "\n".join(problems)

    def shot(self, box, step: str):
        self.n += 1
        box.scroll_into_view_if_needed()
        box.screenshot(path=str(self.outdir / f"{self.n:02d}-{step}.png"))

    # ---- open and run all
    def open_and_run(self):
        page = self.page
        self.t["open_s"], _ = open_and_run_all(page, self.e2e.server, self.nb, self.mon)
        t1 = time.monotonic()

        def ran():
            s = page.evaluate(NOTEBOOK_STATE_JS)
            if s and s["errors"]:
                return s
            return (
                s
                if s and s["pending"] == 0 and s["kernel"] == "idle" and self.mon.idle
                else None
            )

        s = self.wait(ran, "all cells to run")
        self.t["run_all_s"] = round(time.monotonic() - t1, 2)
        assert not s["errors"], f"{self.nb}: cell error output(s): {s['errors']}"
        for expected in s[
            "expected"
        ]:  # shown on purpose by cells tagged raises-exception
            if expected in self.mon.kernel_errors:
                self.mon.kernel_errors.remove(expected)

    def reveal(self, marker: str, selector: str):
        """Scroll the notebook to the first code cell whose source contains ``marker`` and return the
        locator of ``selector`` there. (Lab 4 renders only the cells near the viewport: after run-all
        the notebook sits at its end and a widget further up may not be in the page at all.)"""
        found = self.page.evaluate(
            """async (marker) => {
              const nb = window.jupyterapp.shell.currentWidget.content;
              const k = nb.widgets.findIndex(c => c.model.type === 'code'
                                             && c.model.sharedModel.getSource().includes(marker));
              if (k < 0) return -1;
              nb.activeCellIndex = k;
              await nb.scrollToItem(k, 'start');
              return k;
            }""",
            marker,
        )
        assert found >= 0, f"{self.nb}: no code cell containing {marker!r}"
        loc = self.page.locator(selector).first
        loc.wait_for(state="attached")
        loc.scroll_into_view_if_needed()
        loc.wait_for(state="visible")
        return loc

    def close(self, failed: bool):
        if failed:
            self.page.screenshot(
                path=str(self.outdir / "FAILED-page.png"), full_page=True
            )
        if self.mon.blocked:
            self.t["blocked_outside_requests"] = sorted(set(self.mon.blocked))[:20]
        self.e2e.close_page(self.page)
        (self.e2e.artifacts / "timings.json").write_text(
            json.dumps(self.e2e.timings, indent=2)
        )


def _notebook(e2e, pattern: str) -> str:
    found = sorted(
        p.name
        for p in e2e.server.root.glob(pattern)
        if not p.name.endswith("-checkpoint.ipynb")
    )
    if not found:
        pytest.fail(f"no notebook matching notebooks/{pattern}", pytrace=False)
    return found[0]


def _session(e2e, pattern_or_name: str):
    e2e.start()  # a clear skip -- or a failure under NBLIB_REQUIRE_BROWSER=1 -- if tools are missing
    nb = (
        pattern_or_name
        if "*" not in pattern_or_name
        else _notebook(e2e, pattern_or_name)
    )
    e2e.server.delete_sessions()  # Lab reuses a path's kernel: start from none
    return Session(e2e, nb)


def _run(e2e, nb_pattern, body):
    s = _session(e2e, nb_pattern)
    t0, failed = time.monotonic(), True
    try:
        body(s)
        failed = False
    finally:
        s.t["total_s"] = round(time.monotonic() - t0, 2)
        s.close(failed)


# --------------------------------------------------------------------------- 05: curve editor
def _curve_notebook(e2e) -> str:
    """Notebook 05 if it shows the curve editor; else a scratch notebook showing the library's editor."""
    e2e.start()
    nb05 = _notebook(e2e, "05-*.ipynb")
    source = "\n".join(
        c.source
        for c in nbformat.read(e2e.server.root / nb05, 4).cells
        if c.cell_type == "code"
    )
    if "curve_editor" in source:
        return nb05
    warnings.warn(
        f"notebooks/{nb05} shows no curve_editor yet: the browser test drove "
        f"nblib.widgets.curve_editor() in a scratch notebook instead",
        stacklevel=2,
    )
    scratch = nbformat.v4.new_notebook()
    scratch.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    scratch.cells = [
        nbformat.v4.new_code_cell(
            "from nblib.widgets import curve_editor\ncurve_editor(order=3)"
        )
    ]
    nbformat.write(scratch, e2e.server.root / SCRATCH_05)
    return SCRATCH_05


def _view(s: Session, gd, needs=()):
    """The graph div's data, or None while any trace named in ``needs`` is missing or empty
    (plotly's front end draws after the kernel went idle: its bundle loads on first use)."""
    v = gd.evaluate(_PLOTLY_JS)
    if v is None or any(not (v["traces"].get(name) or {}).get("x") for name in needs):
        return None
    return v


def _drag(page, x0, y0, x1, y1):
    page.mouse.move(x0, y0)
    page.mouse.down()
    page.mouse.move(x1, y1, steps=10)
    page.mouse.up()


def test_05_curve_editor_drag(e2e):
    nb = _curve_notebook(e2e)
    _run(e2e, nb, _drive_curve_editor)


def _drive_curve_editor(s: Session):
    s.t["notebook"] = s.nb
    s.open_and_run()
    box = s.reveal("curve_editor(", ".nblib-curve")
    gd = box.locator(".js-plotly-plot").first
    message = box.locator(".nblib-message").first
    status = box.locator(".nblib-status").first
    v0 = s.settle(lambda: _view(s, gd, ("control polygon", "curve")), "after run all")
    s.shot(box, "ready")
    s.check_clean("after run all")
    # (a notebook may demonstrate a refusal from code right after the editor: its message may show)
    s.t["message_at_start"] = " ".join(message.inner_text().split())
    status0 = " ".join(status.inner_text().split())
    assert re.search(r"\d+ control points, order \d+", status0), (
        f"status line: {status0!r}"
    )
    poly0, curve0 = v0["traces"]["control polygon"], v0["traces"]["curve"]
    n_ctrl = len(poly0["x"])
    assert n_ctrl >= 3 and len(curve0["x"]) > 50, (
        f"{s.nb}: polygon {n_ctrl} points, curve {len(curve0['x'])}"
    )
    assert len(v0["shapes"]) >= n_ctrl and all(
        sh[0] == "x" for sh in v0["shapes"][:n_ctrl]
    )

    # 1. drag the middle control point in the plane, 40 px up and 12 px right
    i = n_ctrl // 2
    handle = box.locator(f'.shapelayer path[data-index="{i}"]').first
    b = handle.bounding_box()
    assert b, f"{s.nb}: no handle for P_{i} (.shapelayer path[data-index={i}])"
    cx, cy = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
    sent, t0 = s.mon.sent, time.monotonic()
    _drag(s.page, cx, cy, cx + 12, cy - 40)
    s.handled(sent, f"the drag of P_{i}")
    s.wait(
        lambda: _view(s, gd)["traces"]["curve"] != curve0,
        f"the curve to move after dragging P_{i}",
    )
    v1 = s.settle(lambda: _view(s, gd), f"after dragging P_{i}")
    s.t["drag_point_s"] = round(time.monotonic() - t0, 2)
    s.shot(box, f"dragged-P{i}")
    s.check_clean(f"after dragging P_{i}")
    _, new_x, new_y = v1["shapes"][i]
    old_x, old_y = poly0["x"][i], poly0["y"][i]
    s.t["drag_point"] = (
        f"P_{i} ({old_x:.4g}, {old_y:.4g}) -> ({new_x:.4g}, {new_y:.4g})"
    )
    assert new_y > old_y + 0.05 and new_x > old_x, (
        f"{s.nb}: P_{i} did not follow the mouse: {s.t['drag_point']}"
    )
    poly1 = v1["traces"]["control polygon"]
    # the kernel redrew the polygon with the dropped point (only Python writes this trace)
    assert abs(poly1["x"][i] - new_x) < 1e-9 and abs(poly1["y"][i] - new_y) < 1e-9, (
        f"{s.nb}: polygon trace P_{i} = ({poly1['x'][i]}, {poly1['y'][i]}), handle at ({new_x}, {new_y})"
    )
    for k in range(n_ctrl):
        if k != i:
            assert (poly1["x"][k], poly1["y"][k]) == (poly0["x"][k], poly0["y"][k]), (
                f"P_{k} moved too"
            )
    basis_i = v1["traces"][f"N_{i}"]
    moved = v1["traces"].get("N of the moved point")
    if moved is not None:
        assert np.allclose(moved["y"], basis_i["y"]), (
            f"{s.nb}: the thick basis function is not N_{i}"
        )
    # C(t) = sum_k N_k(t) P_k, so moving P_i moves the curve by N_i(t) (P_i new - P_i old), nothing else
    curve1 = v1["traces"]["curve"]
    n_i = np.asarray(basis_i["y"], float)
    assert len(n_i) == len(curve1["x"]), (
        "basis and curve are drawn on different parameter grids"
    )
    for axis, delta in (("x", new_x - old_x), ("y", new_y - old_y)):
        got = np.asarray(curve1[axis], float) - np.asarray(curve0[axis], float)
        assert np.allclose(got, n_i * delta, atol=1e-9), (
            f"{s.nb}: the curve's {axis} moved by {np.abs(got - n_i * delta).max():.3g} more than "
            f"N_{i}(t) * {delta:.4g}"
        )
    assert not message.inner_text().strip(), (
        f"message after an accepted drag: {message.inner_text()!r}"
    )
    assert " ".join(status.inner_text().split()) == status0, (
        "status line changed although order/knots did not"
    )

    # 2. drag a truth handle above 1: refused, the handle jumps back, the curve keeps its state
    truth_k = 1
    j = (
        n_ctrl * 1 + truth_k
    )  # shapes: n plane points, then n truth, n indeterminacy, n falsity handles
    if len(v1["shapes"]) < 2 * n_ctrl:
        pytest.fail(
            f"{s.nb}: the editor shows no membership handles ({len(v1['shapes'])} shapes)"
        )
    value = v1["shapes"][j][2]
    th = box.locator(f'.shapelayer path[data-index="{j}"]').first
    b = th.bounding_box()
    cx, cy = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
    # pixel of membership 1.3 on the handle's y axis (plotly's own axis mapping)
    top = gd.evaluate(
        "(gd) => { const ax = gd._fullLayout.yaxis2; const r = gd.getBoundingClientRect();"
        " return r.top + ax._offset + ax.l2p(1.3); }"
    )
    sent, t0 = s.mon.sent, time.monotonic()
    _drag(s.page, cx, cy, cx, top)
    s.handled(sent, f"the drag of truth[{truth_k}] above 1")
    pattern = rf"truth\[{truth_k}\] = [\d.]+ is outside \[0, 1\]"
    shown = s.wait(
        lambda: (
            (m := " ".join(message.inner_text().split()))
            and re.search(pattern, m)
            and m
        ),
        f"a message matching {pattern!r}",
    )
    v2 = s.settle(lambda: _view(s, gd), "after the refused drag")
    s.t["refuse_s"] = round(time.monotonic() - t0, 2)
    s.t["refuse_message"] = shown
    s.shot(box, f"refused-truth{truth_k}")
    s.check_clean("after the refused drag")
    assert abs(v2["shapes"][j][2] - value) < 1e-9, (
        f"{s.nb}: truth[{truth_k}] handle at {v2['shapes'][j][2]} "
        f"after the refusal, last good {value}"
    )
    assert v2["traces"] == v1["traces"], (
        f"{s.nb}: the view changed although the drag was refused"
    )
    assert v2["shapes"] == v1["shapes"], (
        f"{s.nb}: a handle moved although the drag was refused"
    )

    # 3. the order slider, one step by keyboard: the status line and the curve follow
    handle = box.locator(
        ".widget-slider:has(> .widget-label:text-is('order')) .noUi-handle[role=slider]"
    ).first
    order = round(float(handle.get_attribute("aria-valuenow")))
    key, want = (
        ("ArrowLeft", order - 1)
        if order == round(float(handle.get_attribute("aria-valuemax")))
        else ("ArrowRight", order + 1)
    )
    sent, t0 = s.mon.sent, time.monotonic()
    handle.focus()
    handle.press(key)
    s.handled(sent, f"the order step ({key})")
    s.wait(
        lambda: f"order {want} (degree {want - 1})" in status.inner_text(),
        f"the status to show order {want}",
    )
    v3 = s.settle(
        lambda: _view(s, gd, ("control polygon", "curve")), "after the order step"
    )
    s.t["order_s"] = round(time.monotonic() - t0, 2)
    s.t["order"] = f"{order} -> {want}: {' '.join(status.inner_text().split())}"
    s.shot(box, f"order-{want}")
    s.check_clean("after the order step")
    assert v3["traces"]["curve"] != v2["traces"]["curve"], (
        f"{s.nb}: the curve did not change with the order"
    )
    assert v3["traces"]["control polygon"] == v2["traces"]["control polygon"], (
        "the order step moved the polygon"
    )
    assert not message.inner_text().strip(), (
        f"message after an accepted order step: {message.inner_text()!r}"
    )


# --------------------------------------------------------------------------- 06: de Boor slider
def test_06_de_boor_slider(e2e):
    _run(e2e, "06-*.ipynb", lambda s: _drive_interact(s, "t", 0.01))


def _drive_interact(s: Session, label: str, step: float):
    """One keyboard step on the ``interact`` slider ``label``: the figure in its output changes once."""
    if not s.t.get("ran"):
        s.open_and_run()
    box = s.reveal(
        "interact_with_picture(",
        f".widget-interact:has(.widget-slider:has(> .widget-label:text-is('{label}')))",
    )
    handle = box.locator(".noUi-handle[role=slider]").first
    before = s.settle(lambda: box.evaluate(_IMG_JS), "after run all")
    s.shot(box, "ready")
    s.check_clean("after run all")
    old = handle.evaluate(_SLIDER_JS)
    key = (
        "ArrowLeft"
        if handle.get_attribute("aria-valuenow")
        == handle.get_attribute("aria-valuemax")
        else "ArrowRight"
    )
    sent, t0 = s.mon.sent, time.monotonic()
    handle.focus()
    handle.press(key)
    s.wait(
        lambda: handle.evaluate(_SLIDER_JS) != old,
        f"the {label} slider to move on {key}",
    )
    s.handled(sent, f"the {label} slider step ({key})")
    s.wait(lambda: box.evaluate(_IMG_JS) not in (None, before), "the figure to change")
    after = s.settle(lambda: box.evaluate(_IMG_JS), f"after the {label} step")
    s.t["step_s"] = round(time.monotonic() - t0, 2)
    new = handle.evaluate(_SLIDER_JS)
    s.t["step"] = (
        f"{label} {old} -> {new} ({key}); image {_digest(before)} -> {_digest(after)}"
    )
    s.shot(box, "stepped")
    s.check_clean(f"after the {label} step")
    assert after != before
    moved = abs(float(new.split(" @")[0]) - float(old.split(" @")[0]))
    assert abs(moved - step) < 1e-9, f"one step is {step}: {old} -> {new}"
    assert box.locator(".widget-output img").count() == 1, (
        "the interact output should hold one figure"
    )


# --------------------------------------------------------------------------- 07: sweep + 3-D camera
ISO_LABELS = ("isocurve polygon Q_j(u)", "Q_j(u)", "isocurve at u")


def _iso(v):
    return {k: v["traces"][k] for k in ISO_LABELS} if v else None


def test_07_sweep(e2e):
    _run(e2e, "07-*.ipynb", _drive_07)


def _drive_07(s: Session):
    """The plotly sweep (LiveBox + MembershipView) if the notebook shows it, else its interact slider."""
    s.open_and_run()
    s.t["ran"] = True
    live = s.page.evaluate("""() => window.jupyterapp.shell.currentWidget.content.widgets.some(
        c => c.model.type === 'code' && c.model.sharedModel.getSource().includes('LiveBox('))""")
    s.t["kind"] = "plotly view" if live else "interact (matplotlib)"
    if live:
        _drive_sweep(s)
    else:
        warnings.warn(
            f"{s.nb} shows no plotly sweep (LiveBox) any more: drove its interact slider "
            f"(matplotlib picture); no 3-D camera to drag",
            stacklevel=2,
        )
        _drive_interact(s, "u", 0.05)


def _drive_sweep(s: Session):
    box = s.reveal(
        "LiveBox(", ".jp-OutputArea-output:has(> .widget-vbox .nblib-view3d)"
    )
    gd = box.locator(".nblib-view3d.js-plotly-plot").first
    handle = box.locator(".noUi-handle[role=slider]").first
    v0 = s.settle(lambda: _view(s, gd, ISO_LABELS), "after run all")
    s.shot(box, "ready")
    s.check_clean("after run all")
    missing = [k for k in ISO_LABELS if k not in v0["traces"]]
    assert not missing, (
        f"{s.nb}: the 3-D view has no trace(s) {missing}; has {sorted(v0['traces'])}"
    )
    assert v0["camera"], f"{s.nb}: the 3-D view has no layout.scene.camera"
    assert gd.locator("canvas").count() > 0, f"{s.nb}: no WebGL canvas in the 3-D view"

    def step(what):
        old, before = handle.evaluate(_SLIDER_JS), _view(s, gd)
        key = (
            "ArrowLeft"
            if handle.get_attribute("aria-valuenow")
            == handle.get_attribute("aria-valuemax")
            else "ArrowRight"
        )
        sent, t0 = s.mon.sent, time.monotonic()
        handle.focus()
        handle.press(key)
        s.wait(
            lambda: handle.evaluate(_SLIDER_JS) != old, f"the u slider to move on {key}"
        )
        s.handled(sent, f"the u slider step ({key})")
        s.wait(
            lambda: _iso(_view(s, gd)) != _iso(before), f"the isocurve to move ({what})"
        )
        after = s.settle(lambda: _view(s, gd), f"after {what}")
        s.t[f"{what}_s"] = round(time.monotonic() - t0, 2)
        new = handle.evaluate(_SLIDER_JS)
        s.t[what] = f"u {old} -> {new} ({key})"
        s.shot(box, what)
        s.check_clean(f"after {what}")
        u = float(new.split(" @")[0])
        _check_isocurve(s, after, u)
        others = {k: v for k, v in after["traces"].items() if k not in ISO_LABELS}
        assert others == {
            k: v for k, v in before["traces"].items() if k not in ISO_LABELS
        }, f"{s.nb}: traces other than the isocurve changed on a sweep step"
        return before, after

    _, v1 = step("sweep")

    # drag the 3-D view with the mouse: the camera turns, plotly syncs it back to the kernel
    b = gd.bounding_box()
    cx, cy = b["x"] + b["width"] * 0.5, b["y"] + b["height"] * 0.55
    sent, t0 = s.mon.sent, time.monotonic()
    _drag(s.page, cx, cy, cx + 140, cy + 30)
    s.wait(
        lambda: _view(s, gd)["camera"] != v1["camera"],
        "layout.scene.camera to change after the drag",
    )
    s.handled(sent, "the camera of the dragged view")
    v2 = s.settle(lambda: _view(s, gd), "after the camera drag")
    s.t["rotate_s"] = round(time.monotonic() - t0, 2)
    eye0, eye2 = json.loads(v1["camera"])["eye"], json.loads(v2["camera"])["eye"]
    s.t["rotate"] = f"eye {eye0} -> {eye2}"
    moved = max(abs(eye2[a] - eye0[a]) for a in "xyz")
    assert moved > 0.05, f"{s.nb}: the camera hardly moved: {s.t['rotate']}"
    assert v2["traces"] == v1["traces"], f"{s.nb}: a camera drag changed the data"
    s.shot(box, "rotated")
    s.check_clean("after the camera drag")

    # the next sweep step keeps the student's camera (uirevision)
    _, v3 = step("sweep-after-rotate")
    assert json.loads(v3["camera"])["eye"] == eye2, (
        f"{s.nb}: the sweep reset the camera: "
        f"{eye2} -> {json.loads(v3['camera'])['eye']}"
    )

    # a quick drag released outside the 3-D canvas: plotly itself stores the camera only on a mouse-up
    # on the canvas, so the camera on screen was not kept and the next sweep step snapped the view back
    # (issue 22). The camera the student sees must be the one kept: in the layout, in Python, after a step.
    b = gd.bounding_box()
    cx, cy = b["x"] + b["width"] * 0.5, b["y"] + b["height"] * 0.55
    s.page.mouse.move(cx, cy)
    s.page.mouse.down()
    s.page.mouse.move(cx - 90, cy - 25, steps=3)
    s.page.mouse.move(
        max(2, b["x"] - 30), cy - 25, steps=2
    )  # out of the view, to the left
    s.page.mouse.up()
    s.wait(
        lambda: not _close(_seen_eye(gd), eye2, 1e-3), "the quick drag to turn the view"
    )
    s.page.wait_for_timeout(600)
    seen = _seen_eye(gd)
    s.t["quick_drag"] = f"eye {eye2} -> seen {seen}"
    s.wait(
        lambda: _close(json.loads(_view(s, gd)["camera"])["eye"], seen),
        "the camera on screen to be stored in the layout after a drag released outside the view",
    )
    _, v4 = step("sweep-after-quick-drag")
    after = _seen_eye(gd)
    assert _close(after, seen), (
        f"{s.nb}: the sweep snapped the view back after a quick drag: {seen} -> {after}"
    )
    assert _close(json.loads(v4["camera"])["eye"], seen), (
        f"{s.nb}: layout camera {v4['camera']} != seen {seen}"
    )


_SEEN_EYE_JS = """(gd) => { const sc = gd._fullLayout && gd._fullLayout.scene && gd._fullLayout.scene._scene;
  if (!sc) return null; const c = sc.getCamera(); return c.eye; }"""


def _seen_eye(gd):
    """The camera eye the student sees (the WebGL scene's own camera, not the layout's copy)."""
    return gd.evaluate(_SEEN_EYE_JS)


def _close(a, b, tol=1e-6):
    return (
        a is not None
        and b is not None
        and all(abs(float(a[k]) - float(b[k])) <= tol for k in "xyz")
    )


def _check_isocurve(s: Session, view, u: float):
    """Q_j(u) = sum_i B_i,3(u) P_ij (cubic Bezier in u: clamped knots, 4 rows) for x, y and truth."""
    from nblib import paper_example  # the paper's net: data, not the code under test

    net = paper_example()
    assert net.truth.shape == (4, 4), (
        "the paper's net is 4 x 4 (order_u = 4: one Bezier span in u)"
    )
    weights = np.array([comb(3, i) * u**i * (1 - u) ** (3 - i) for i in range(4)])
    want = {
        "x": weights @ np.asarray(net.x, float),
        "y": weights @ np.asarray(net.y, float),
        "z": weights @ np.asarray(net.truth, float),
    }
    for label in ("Q_j(u)", "isocurve polygon Q_j(u)"):
        got = view["traces"][label]
        for axis in "xyz":
            assert np.allclose(got[axis], want[axis], atol=1e-9), (
                f"{s.nb}: {label} {axis} at u = {u}: shown {np.round(got[axis], 6).tolist()}, "
                f"Bernstein {np.round(want[axis], 6).tolist()}"
            )
