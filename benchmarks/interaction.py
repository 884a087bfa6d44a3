"""How fast the worked-example explorer answers the mouse and the keyboard, in real JupyterLab.

Drives JupyterLab in headless Chromium (the browser test's harness,
``tests/browser/e2e_harness.py``; software WebGL: ``--use-gl=swiftshader
--enable-webgl --ignore-gpu-blocklist``) on a throw-away notebook holding two
explorers of the paper's example side by side:

* **new** -- ``nblib.widgets.surface_explorer`` (live plotly view, arrays sent
  into the same WebGL scene);
* **png** -- the previous path: the same controller and state, drawn by
  ``nblib.plot.plot_explorer`` into a matplotlib figure, rendered to a PNG in
  the kernel and shown in an ``Output`` widget.

For each slider (``point i``: the highlighted patch moves; ``order_w``: every
surface changes) it presses an arrow key on the slider handle, alternately on
the new and on the png explorer (interleaved, so load on the shared machine
hits both alike), and times key press -> new frame painted:

* new: plotly's ``plotly_afterplot`` on the view, then the next animation
  frame (the WebGL canvas is painted by then);
* png: the new ``<img>`` in the Output decoded, then the next animation frame.

Then it drags the 3-D view with the mouse (left button, 60 moves) and times the
frames: plotly emits ``plotly_relayouting`` for each redraw of the scene with a
new camera.  Prints a table and, last, ``interaction: new <ms> ms, png <ms> ms,
ratio <new/png>`` (medians over all slider steps).

With ``--all`` it times instead every explorer the collection has, each in
its own box on one page: control -> painted frame for surface_explorer (09),
coast_explorer (13, a typed scale), curve_editor (05, a control point dragged
with the mouse), nurbs_explorer (14), decision_explorer (15), basis_explorer
(03), triple_checker (01) and fit_explorer (12, synthetic data), plus the 07
view build (re-running the cell that builds the sweep view -> its first painted
frame) and 07's 4 x 4 bump figure (re-running the cell -> picture painted). Each
step of an explorer is followed by one step of the baseline -- the worked
example's PNG path, as above -- so both see the same load; the table gives each
median, the baseline's median over the same run and the ratio.

Usage: ``.venv/bin/python benchmarks/interaction.py [--steps 20] [--json out.json]``
       ``.venv/bin/python benchmarks/interaction.py --all [--steps 6] [--only coast,fit] [--json out.json]``
       ``.venv/bin/python benchmarks/interaction.py --all --only fit --profile fit.cpuprofile`` (where the page's time goes)
       ``.venv/bin/python benchmarks/interaction.py --kernel [--steps 20] [--only coast,fit]`` (no browser)
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))
TOOL = "benchmarks/interaction.py"  # recorded in every file it writes, so a rerun may replace its own


def writable(path: str, option: str) -> str:
    """``path`` when this tool may write it: new, or a file it wrote before; exit 2 with one line otherwise.

    ``--json`` and ``--profile`` name a file; one that is there already is replaced only when it is
    JSON carrying ``"tool": "benchmarks/interaction.py"`` (what this tool writes), never a user's file,
    a link or a folder.  Checked before the run, so a long run is not lost at the end.
    """

    def refuse(why: str):
        print(f"{option} {path!r} {why}", file=sys.stderr)
        sys.exit(2)

    p = Path(path)
    if p.is_symlink() or (p.exists() and not p.is_file()):
        refuse("is a link or a folder; expected a file name")
    if p.exists():
        try:
            own = json.loads(p.read_text(encoding="utf-8")).get("tool") == TOOL
        except (ValueError, OSError, AttributeError):
            own = False
        if not own:
            refuse(
                f"exists and was not written by {TOOL}; choose a new file name (nothing was run)"
            )
    if not p.parent.is_dir():
        refuse(f"is in {str(p.parent)!r}, a folder that does not exist")
    return path


def write_json(path: str, data: dict, indent: int | None = 2) -> None:
    """Write ``data`` (with this tool's name) to ``path``, checked by :func:`writable` before the run."""
    Path(path).write_text(json.dumps({"tool": TOOL, **data}, indent=indent))


SETUP = """\
import ipywidgets as ipw
from IPython.display import display
from matplotlib.figure import Figure
from nblib import paper_example, widgets
from nblib.widgets import explorer_state, plot_explorer
from nblib.widgets._controller import _Controller, _message_widget, _plot_widget, _show
net = paper_example()
"""
NEW = """\
new = widgets.surface_explorer(net)
new.add_class("nblib-bench-new")
new.layout.width = "1150px"
"""
PNG = """\
def png_explorer(net):
    # the pre-plotly explorer: same state, drawn by matplotlib and shown as a PNG
    controls = {"i": ipw.IntSlider(value=1, min=0, max=3, description="point i", continuous_update=False),
                "order_w": ipw.IntSlider(value=3, min=1, max=4, description="order_w", continuous_update=False)}
    message, out = _message_widget(), _plot_widget()

    def compute(i, order_w):
        return explorer_state(net, 4, order_w, "clamped", "truth", i, 3)

    def render(state):
        fig = Figure(figsize=(7.2, 5.6))
        plot_explorer(state, ax=fig.add_subplot(projection="3d"))
        _show(out, fig)

    ctl = _Controller(controls, compute, render, message)
    ctl.start()
    box = ipw.VBox([ipw.HBox(list(controls.values())), message, out], layout=ipw.Layout(width="1000px"))
    box.add_class("nblib-bench-png")
    return box

ipw.HBox([new, png_explorer(net)])  # side by side: both in view, painted alike
"""

INSTRUMENT_JS = """() => {
  const B = window.__bench = {kd: 0, frames: [], moves: []};
  document.addEventListener('keydown', () => { B.kd = performance.now(); }, true);
  const gd = document.querySelector('.nblib-bench-new .js-plotly-plot');
  gd.on('plotly_afterplot', () => requestAnimationFrame(() => B.frames.push(['new', performance.now()])));
  gd.on('plotly_relayouting', () => B.moves.push(performance.now()));
  const out = document.querySelector('.nblib-bench-png .nblib-plot');
  let last = null;
  new MutationObserver(() => {
    const img = out.querySelector('img');
    if (img && img.src !== last) {
      last = img.src;
      img.decode().then(() => requestAnimationFrame(() => B.frames.push(['png', performance.now()])));
    }
  }).observe(out, {childList: true, subtree: true, attributes: true});
  return !!gd.on;
}"""


def write_notebook(folder: Path):
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in (SETUP, NEW, PNG)]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    nbformat.write(nb, folder / "interaction.ipynb")


def slider_handle(page, box, label):
    return page.locator(
        f'{box} .widget-slider:has(> .widget-label:text-is("{label}")) .noUi-handle[role=slider]'
    ).first


def step(page, mon, handle, kind, direction, timeout_s=60):
    """Press one arrow key on ``handle``; ms from key press to the next painted frame of ``kind``."""
    now, low, high = (
        handle.get_attribute(f"aria-value{a}") for a in ("now", "min", "max")
    )
    if (
        direction[0] == "ArrowRight"
        and now == high
        or direction[0] == "ArrowLeft"
        and now == low
    ):
        direction[0] = "ArrowLeft" if direction[0] == "ArrowRight" else "ArrowRight"
    n_frames = page.evaluate("() => window.__bench.frames.length")
    handle.focus()
    handle.press(direction[0])
    deadline = time.monotonic() + timeout_s
    while True:
        got = page.evaluate(
            """([n, kind]) => { const B = window.__bench;
            const f = B.frames.slice(n).find(f => f[0] === kind && f[1] > B.kd); return f ? f[1] - B.kd : null; }""",
            [n_frames, kind],
        )
        if got is not None:
            break
        if time.monotonic() > deadline:
            raise RuntimeError(f"no {kind} frame within {timeout_s} s of the key press")
        page.wait_for_timeout(10)
    settle(page, mon)
    return got


def settle(page, mon, quiet_s=0.4):
    """Kernel idle, nothing pending, no new frame for ``quiet_s``."""
    t_end = time.monotonic() + 60
    last, since = None, time.monotonic()
    while time.monotonic() < t_end:
        n = page.evaluate("() => window.__bench ? window.__bench.frames.length : 0")
        if n != last or not mon.idle:
            last, since = n, time.monotonic()
        elif time.monotonic() - since >= quiet_s:
            return
        page.wait_for_timeout(50)


def drag(page, moves=60, dx=5):
    """Rotate the new view with the mouse; returns (frames, ms per frame median, fps)."""
    canvas = page.locator(
        ".nblib-bench-new .js-plotly-plot .gl-container canvas, "
        ".nblib-bench-new .js-plotly-plot canvas"
    ).first
    canvas.scroll_into_view_if_needed()
    box = canvas.bounding_box()
    x0, y0 = box["x"] + box["width"] * 0.4, box["y"] + box["height"] * 0.55
    page.evaluate("() => { window.__bench.moves = []; }")
    page.mouse.move(x0, y0)
    page.mouse.down()
    t0 = time.monotonic()
    for k in range(moves):
        page.mouse.move(x0 + dx * (k + 1), y0 + (k % 7 - 3))
    page.mouse.up()
    wall = time.monotonic() - t0
    page.wait_for_timeout(500)
    t = page.evaluate("() => window.__bench.moves")
    gaps = [b - a for a, b in zip(t, t[1:])]
    per = statistics.median(gaps) if gaps else float("nan")
    span = (t[-1] - t[0]) if len(t) > 1 else float("nan")
    fps = (len(t) - 1) / span * 1000 if len(t) > 1 and span > 0 else float("nan")
    return len(t), per, fps, wall


def spread(xs):
    q = (
        statistics.quantiles(xs, n=4)
        if len(xs) >= 4
        else [min(xs), statistics.median(xs), max(xs)]
    )
    return q[0], q[-1]


# --------------------------------------------------------------------------- --all: every explorer
ALL_SETUP = (
    SETUP
    + """\
import numpy as np
import matplotlib.pyplot as plt
%matplotlib inline
from nblib import NBSplineSurface
from nblib.widgets import (surface_explorer, coast_explorer, curve_editor, nurbs_explorer, decision_explorer,
                           basis_explorer, triple_checker, fit_explorer)
from nblib.widgets.views import LiveBox, MembershipView
surface = NBSplineSurface(net, 4, 3)
rng = np.random.default_rng(1)
fx, fy = rng.random(2000), rng.random(2000)
ft = 0.5 + 0.4 * np.sin(3 * fx) * np.cos(2 * fy)
"""
    + PNG.rsplit("\n\n", 1)[0]
    + "\n"
)
# (name, cell source, action, control); the cell's output holds the explorer
ALL_CASES = [
    ("png", "png_explorer(net)", "key", "point i"),
    ("surface", "surface_explorer(net)", "key", "point i"),
    ("coast", "coast_explorer()", "fill", "depth scale (m)"),
    ("curve", "curve_editor()", "drag", None),
    ("nurbs", "nurbs_explorer()", "key", "weight"),
    ("decision", "decision_explorer()", "key", "I"),
    ("basis", "basis_explorer()", "key", "n_ctrl"),
    ("triple", "triple_checker()", "key", "T (truth)"),
    ("fit", "fit_explorer(fx, fy, ft, 0.2 + 0.1 * fx, 1 - ft)", "key", "net n_u"),
    # the same with the previous default of 41 grid lines (the choice of 33 rests on this row)
    (
        "fit41",
        "fit_explorer(fx, fy, ft, 0.2 + 0.1 * fx, 1 - ft, n=41)",
        "key",
        "net n_u",
    ),
    (
        "view07",
        "view = MembershipView(fields=('truth',), title='truth surface and the isocurve at fixed u')\n"
        "view.set_surface(surface)\nLiveBox([view.figure], png=view.static_png)",
        "rerun",
        None,
    ),
    (  # notebook 07's cell of the sixteen bumps (one figure: the bumps as tiles of one image axes)
        "bump",
        "g = np.linspace(0, 1, 41)\nN, M = surface.basis(g, g)\n"
        "fig, ax = plt.subplots(figsize=(8, 7.4))\n"
        "for i, j in np.ndindex(4, 4):\n"
        "    x0, y0 = 1.15 * j, 1.15 * (3 - i)\n"
        "    bump = ax.imshow(np.outer(N[:, i], M[:, j]).T, origin='lower', extent=(x0, x0 + 1, y0, y0 + 1),\n"
        "                     cmap='viridis', vmin=0, vmax=1)\n"
        "    (u0, u1), (w0, w1) = surface.influence(i, j)\n"
        "    support = plt.Rectangle((x0 + u0, y0 + w0), u1 - u0, w1 - w0, fill=False)\n"
        "    ax.add_patch(support).set(edgecolor='w', linestyle='--')\n"
        "ticks = 1.15 * np.arange(4) + 0.5\n"
        "ax.set_xticks(ticks, [f'j = {j}' for j in range(4)])\n"
        "ax.set_yticks(ticks, [f'i = {i}' for i in (3, 2, 1, 0)])\n"
        "ax.set(xlim=(0, 4.45), ylim=(0, 4.45), xlabel='in each tile: u from 0 to 1 (right)')\n"
        "ax.set_ylabel('w from 0 to 1 (up)')\n"
        "ax.set_title(r'$N_{i,4}(u)\\,M_{j,3}(w)$ over the parameter square, support dashed')\n"
        "ax.spines[:].set_visible(False)\n"
        "fig.colorbar(bump, ax=ax, shrink=0.7, label='basis value (height of the bump)'); plt.show()",
        "rerun",
        None,
    ),
]

ALL_INSTRUMENT_JS = """(names) => {
  const B = window.__bench = {mark: 0, frames: []};
  const cells = document.querySelectorAll('.jp-Notebook .jp-Cell');
  names.forEach((n, k) => { if (n) cells[k].dataset.bench = n; });
  for (const ev of ['keydown', 'mouseup']) document.addEventListener(ev, () => { B.mark = performance.now(); }, true);
  const benchOf = (el) => { const c = el.closest('[data-bench]'); return c ? c.dataset.bench : null; };
  const paint = (name) => requestAnimationFrame(() => B.frames.push([name, performance.now()]));
  setInterval(() => {
    for (const gd of document.querySelectorAll('.js-plotly-plot')) {
      if (gd.__benchHooked || !gd.on) continue;
      gd.__benchHooked = true;
      gd.on('plotly_afterplot', () => { const n = benchOf(gd); if (n) paint(n); });
      // a view built by a re-run cell may have drawn before this hook (within 20 ms): its first frame
      // is then the one painted now (nblib's loader draws without plotly's 'plotlywidget-after-render')
      const n = benchOf(gd);
      if (n && gd._fullLayout && gd.querySelector('canvas')) paint(n);
    }
  }, 20);
  // a view drawn for the first time (a re-run cell): plotly's widget announces it
  document.addEventListener('plotlywidget-after-render', (e) => {
    const n = benchOf(e.detail.element); if (n) paint(n); });
  const seen = new WeakMap();
  new MutationObserver(() => {
    for (const img of document.querySelectorAll('[data-bench] img')) {
      if (seen.get(img) === img.src) continue;
      seen.set(img, img.src);
      const n = benchOf(img);
      img.decode().then(() => paint(n)).catch(() => {});
    }
  }).observe(document.body, {childList: true, subtree: true, attributes: true, attributeFilter: ['src']});
  return cells.length;
}"""


def _frame_after_mark(page, name, timeout_s=90):
    deadline = time.monotonic() + timeout_s
    while True:
        got = page.evaluate(
            """(name) => { const B = window.__bench;
            const f = B.frames.find(f => f[0] === name && f[1] > B.mark); return f ? f[1] - B.mark : null; }""",
            name,
        )
        if got is not None:
            return got
        if time.monotonic() > deadline:
            raise RuntimeError(f"{name}: no frame within {timeout_s} s")
        page.wait_for_timeout(10)


def _all_step(page, mon, case, k, state):
    """One action on explorer ``case``; ms from the action to its next painted frame."""
    name, _, action, control = case
    cell = f'[data-bench="{name}"]'
    settle(page, mon, 0.4)
    if action == "key":
        handle = page.locator(
            f'{cell} .widget-slider:has(> .widget-label:text-is("{control}")) '
            f".noUi-handle[role=slider]"
        ).first
        handle.scroll_into_view_if_needed()
        d = state.setdefault(name, ["ArrowRight"])
        now, low, high = (
            handle.get_attribute(f"aria-value{a}") for a in ("now", "min", "max")
        )
        if d[0] == "ArrowRight" and now == high or d[0] == "ArrowLeft" and now == low:
            d[0] = "ArrowLeft" if d[0] == "ArrowRight" else "ArrowRight"
        handle.focus()
        handle.press(d[0])
    elif action == "fill":
        box = page.locator(
            f'{cell} .widget-text:has(> .widget-label:text-is("{control}")) input'
        ).first
        box.scroll_into_view_if_needed()
        box.fill(str(200 + 10 * (k % 2)))
        box.press("Enter")
    elif action == "drag":
        shape = page.locator(f"{cell} .shapelayer path").first
        shape.scroll_into_view_if_needed()
        b = shape.bounding_box()
        x, y = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
        sign = 1 if k % 2 == 0 else -1
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x + 12 * sign, y + 8 * sign, steps=4)
        page.mouse.up()
    elif action == "rerun":
        index = state["index"][name]
        page.locator(cell).first.scroll_into_view_if_needed()
        page.evaluate(
            """(k) => { const nb = window.jupyterapp.shell.currentWidget.content; nb.activeCellIndex = k;
            window.__bench.mark = performance.now(); return window.jupyterapp.commands.execute('notebook:run-cell'); }""",
            index,
        )
    first = _frame_after_mark(page, name)
    if action != "drag":
        return first
    # a drag: plotly first redraws the moved handle itself; the frame that counts is the kernel's answer,
    # the last one before the page settles
    settle(page, mon, 0.6)
    return page.evaluate(
        """(name) => { const B = window.__bench;
        const f = B.frames.filter(f => f[0] === name && f[1] > B.mark); return f[f.length - 1][1] - B.mark; }""",
        name,
    )


def _start_profile(ctx, page):
    """Chromium's sampling profiler on the page's main thread (CDP), for ``--profile``."""
    cdp = ctx.new_cdp_session(page)
    cdp.send("Profiler.enable")
    cdp.send("Profiler.setSamplingInterval", {"interval": 500})  # microseconds
    cdp.send("Profiler.start")
    return cdp


def _stop_profile(cdp, path, top=20):
    """Stop the profiler, write the ``.cpuprofile`` (DevTools opens it), print the top self times."""
    import collections

    profile = cdp.send("Profiler.stop")["profile"]
    write_json(path, profile, indent=None)  # DevTools ignores the extra "tool" key
    nodes = {node["id"]: node["callFrame"] for node in profile["nodes"]}
    self_ms: collections.Counter = collections.Counter()
    for sample, delta in zip(profile["samples"], profile["timeDeltas"]):
        frame = nodes[sample]
        where = frame["url"].rsplit("/", 1)[-1][:40]
        key = f"{frame['functionName'] or '(anonymous)'} {where}:{frame['lineNumber']}:{frame['columnNumber']}"
        self_ms[key] += delta / 1000
    total = sum(self_ms.values())
    print(
        f"\nmain-thread profile ({path}): {total:.0f} ms sampled; self time, top {top}"
    )
    for key, ms in self_ms.most_common(top):
        print(f"{ms:8.0f} ms {100 * ms / total:5.1f} %  {key}")
    return {key: round(ms, 1) for key, ms in self_ms.most_common(top)}


def main_all(args):
    import e2e_harness as H
    import nbformat
    from playwright.sync_api import sync_playwright

    base = Path(tempfile.mkdtemp(prefix="nblib-interaction-all-"))
    (base / "nb").mkdir()
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(ALL_SETUP)] + [
        nbformat.v4.new_code_cell(c[1]) for c in ALL_CASES
    ]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    nbformat.write(nb, base / "nb" / "all.ipynb")
    H.NOTEBOOKS = base / "nb"
    ledger = H.ProcessLedger()
    tracker = base / "lab" / "lab-settings" / "@jupyterlab" / "notebook-extension"
    tracker.mkdir(parents=True)
    (tracker / "tracker.jupyterlab-settings").write_text(
        json.dumps({"windowingMode": "none"})
    )
    server = H.LabServer(base / "lab", ledger, base / "lab.log")
    results = {"load_before": os.getloadavg()[0]}
    times: dict[str, list] = {}
    base_times: dict[str, list] = {}
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(
                executable_path=H.CHROMIUM, args=H.CHROMIUM_ARGS, headless=True
            )
            ledger.snapshot()
            ctx = browser.new_context(viewport={"width": 1600, "height": 1300})
            ctx.route(
                "**/*",
                lambda r: (
                    r.continue_()
                    if H.LOCAL_URL.match(r.request.url)
                    or r.request.url.startswith(("data:", "blob:"))
                    else r.abort()
                ),
            )
            page = ctx.new_page()
            mon = H.PageMonitor(page)
            page.goto(server.url("all.ipynb"))
            page.wait_for_function(
                "() => { const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;"
                " const k = w && w.sessionContext && w.sessionContext.session"
                " && w.sessionContext.session.kernel; return k && k.status === 'idle'; }",
                timeout=120_000,
            )
            names = [None] + [c[0] for c in ALL_CASES]
            assert page.evaluate(ALL_INSTRUMENT_JS, names) == len(names)
            page.evaluate(
                "() => window.jupyterapp.commands.execute('notebook:run-all-cells')"
            )
            page.wait_for_function(
                f"() => {{ const s = ({H.NOTEBOOK_STATE_JS})(); return s && s.pending === 0"
                f" && s.kernel === 'idle'; }}",
                timeout=300_000,
            )
            for name in names[
                1:
            ]:  # every explorer is on the page (a drawn plotly view or a picture)
                page.wait_for_function(
                    """(n) => { const c = document.querySelector(`[data-bench="${n}"]`);
                    if (!c) return false; const g = c.querySelector('.js-plotly-plot');
                    return (g && g._fullLayout && g.__benchHooked) || !!c.querySelector('.jp-OutputArea-output img'); }""",
                    arg=name,
                    timeout=180_000,
                )
            state = {"index": {n: k for k, n in enumerate(names) if n}}
            baseline = ALL_CASES[0]
            cdp = _start_profile(ctx, page) if args.profile else None
            for k in range(args.steps):
                for case in ALL_CASES[1:]:
                    if args.only and case[0] not in args.only:
                        continue
                    if case[2] == "rerun" and k >= max(2, args.steps // 2):
                        continue  # cell re-runs are slow: fewer of them
                    try:
                        times.setdefault(case[0], []).append(
                            _all_step(page, mon, case, k, state)
                        )
                    except Exception as e:  # noqa: BLE001 -- report, go on with the others
                        times.setdefault(case[0], []).append(float("nan"))
                        print(f"{case[0]}: {e}", file=sys.stderr)
                    base_times.setdefault(case[0], []).append(
                        _all_step(page, mon, baseline, k, state)
                    )
            if cdp is not None:
                results["profile"] = _stop_profile(cdp, args.profile)
            problems = mon.problems()
            page.screenshot(path=str(base / "all.png"), full_page=True)
            ctx.close()
            browser.close()
    finally:
        ledger.snapshot([server.proc.pid])
        server.stop()
        ledger.reap()
    results["load_after"] = os.getloadavg()[0]
    print(
        f"\nevery explorer in JupyterLab {'' if not problems else '(PROBLEMS: ' + '; '.join(problems)[:800] + ')'}"
    )
    print(
        f"load average {results['load_before']:.1f} -> {results['load_after']:.1f}; each step followed by one "
        "baseline step (worked example, PNG path); control -> frame painted"
    )
    print(
        f"| {'explorer':<9} | {'action':<28} | {'median ms':>9} | {'min-max ms':>13} | {'baseline ms':>11} | "
        f"{'ratio':>5} | n |"
    )
    print(
        "|-----------|------------------------------|-----------|---------------|-------------|-------|---|"
    )
    rows = []
    for name, _, action, control in ALL_CASES[1:]:
        if args.only and name not in args.only:
            continue
        xs = [x for x in times.get(name, []) if x == x]
        bs = base_times.get(name, [])
        if not xs:
            print(f"| {name:<9} | {action:<28} | {'failed':>9} |")
            continue
        med, bmed = statistics.median(xs), statistics.median(bs)
        what = f"{action} {control or ''}".strip()
        rows.append(
            {
                "explorer": name,
                "action": what,
                "median_ms": med,
                "min_ms": min(xs),
                "max_ms": max(xs),
                "baseline_ms": bmed,
                "ratio": med / bmed,
                "n": len(xs),
            }
        )
        print(
            f"| {name:<9} | {what:<28} | {med:9.0f} | {min(xs):5.0f} - {max(xs):5.0f} | {bmed:11.0f} | "
            f"{med / bmed:5.2f} | {len(xs)} |"
        )
    results.update(rows=rows, problems=problems, screenshot=str(base / "all.png"))
    if args.json:
        write_json(args.json, results)
    return 1 if problems else 0


def main_kernel(args):
    """Kernel side only (no browser): one control change of each explorer, median of ``--steps`` calls.

    The callback runs as in a kernel, picture included (the coast maps' PNG is made, as in
    JupyterLab); the baseline is the same change of the worked example's PNG path (matplotlib
    3-D figure to PNG), timed interleaved with each explorer's calls, so load hits both alike.
    """
    import matplotlib

    matplotlib.use("Agg")
    import numpy as np
    from matplotlib.figure import Figure

    from nblib import NBSplineSurface, paper_example
    from nblib.plot import figure_png
    from nblib.widgets import (
        coast_explorer,
        explorer_state,
        fit_explorer,
        nurbs_explorer,
        plot_explorer,
        surface_explorer,
    )
    from nblib.widgets.views import LiveBox, MembershipView

    net = paper_example()
    surface = NBSplineSurface(net, 4, 3)
    rng = np.random.default_rng(1)
    fx, fy = rng.random(2000), rng.random(2000)
    ft = 0.5 + 0.4 * np.sin(3 * fx) * np.cos(2 * fy)

    def png_path(k):
        fig = Figure(figsize=(7.2, 5.6))
        state = explorer_state(net, 4, 3, "clamped", "truth", k % 4, 3)
        figure_png(plot_explorer(state, ax=fig.add_subplot(projection="3d")).figure)

    def setter(box, key, values, then=None):
        def step(k):
            box.controls[key].value = values[k % len(values)]
            if then is not None:
                then(box)

        return step

    def view07(k):
        view = MembershipView(fields=("truth",), title="truth surface")
        view.set_surface(surface)
        LiveBox([view.figure], png=view.static_png)._repr_mimebundle_()

    cases = {
        "surface point i": lambda: setter(surface_explorer(net), "i", [2, 1]),
        "surface order_w": lambda: setter(surface_explorer(net), "order_w", [2, 3]),
        "coast depth scale": lambda: setter(
            coast_explorer(),
            "depth_scale",
            [210.0, 200.0],
            lambda b: b.plot._nblib_png(),
        ),
        "fit net n_u": lambda: setter(
            fit_explorer(fx, fy, ft, 0.2 + 0.1 * fx, 1 - ft), "n_u", [17, 16]
        ),
        "nurbs weight": lambda: setter(nurbs_explorer(), "weight", [4.5, 4.0]),
        "view07 build": lambda: view07,
    }
    print(f"kernel side, load average {os.getloadavg()[0]:.1f}; median of {args.steps}")
    print("| explorer | action | median ms | PNG baseline ms | ratio |")
    print("|---|---|---|---|---|")
    for name, make in cases.items():
        if args.only and name.split()[0] not in args.only:
            continue
        f = make()
        f(0)
        png_path(0)
        xs, bs = [], []
        for k in range(args.steps):
            for g, out in (
                ((f, xs), (png_path, bs)) if k % 2 else ((png_path, bs), (f, xs))
            ):
                t = time.perf_counter()
                g(k)
                out.append(time.perf_counter() - t)
        m, b = statistics.median(xs) * 1000, statistics.median(bs) * 1000
        who, _, what = name.partition(" ")
        print(f"| {who} | {what} | {m:.1f} | {b:.1f} | {m / b:.3f} |", flush=True)
    print(f"load average at the end {os.getloadavg()[0]:.1f}")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument(
        "--steps", type=int, default=20, help="key presses per slider and path"
    )
    ap.add_argument("--json", help="also write the numbers to this file")
    ap.add_argument(
        "--all",
        action="store_true",
        help="every explorer, each against the PNG baseline",
    )
    ap.add_argument(
        "--only",
        type=lambda text: set(text.split(",")),
        default=None,
        help="with --all: time only these explorers (comma-separated names, e.g. view07,bump)",
    )
    ap.add_argument(
        "--kernel",
        action="store_true",
        help="no browser: the kernel side of each explorer's change, against the PNG path",
    )
    ap.add_argument(
        "--profile",
        metavar="OUT.cpuprofile",
        help="with --all: profile the page's main thread over the steps (Chromium's sampling "
        "profiler), print the top self times and write the profile for DevTools",
    )
    args = ap.parse_args()
    for option in ("json", "profile"):
        if getattr(args, option):
            writable(getattr(args, option), f"--{option}")
    if args.kernel:
        return main_kernel(args)
    if args.all:
        return main_all(args)

    import e2e_harness as H
    from playwright.sync_api import sync_playwright

    base = Path(tempfile.mkdtemp(prefix="nblib-interaction-"))
    (base / "nb").mkdir()
    write_notebook(base / "nb")
    H.NOTEBOOKS = base / "nb"  # LabServer copies this folder
    ledger = H.ProcessLedger()
    # every cell in the DOM (JupyterLab 4 otherwise leaves cells out of view unrendered)
    tracker = base / "lab" / "lab-settings" / "@jupyterlab" / "notebook-extension"
    tracker.mkdir(parents=True)
    (tracker / "tracker.jupyterlab-settings").write_text(
        json.dumps({"windowingMode": "none"})
    )
    server = H.LabServer(base / "lab", ledger, base / "lab.log")
    results = {"load_before": os.getloadavg()[0]}
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(
                executable_path=H.CHROMIUM, args=H.CHROMIUM_ARGS, headless=True
            )
            ledger.snapshot()
            ctx = browser.new_context(viewport={"width": 2500, "height": 1300})
            ctx.route(
                "**/*",
                lambda r: (
                    r.continue_()
                    if H.LOCAL_URL.match(r.request.url)
                    or r.request.url.startswith(("data:", "blob:"))
                    else r.abort()
                ),
            )
            page = ctx.new_page()
            mon = H.PageMonitor(page)
            page.goto(server.url("interaction.ipynb"))
            page.wait_for_function(
                "() => { const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;"
                " const k = w && w.sessionContext && w.sessionContext.session"
                " && w.sessionContext.session.kernel; return k && k.status === 'idle'; }",
                timeout=120_000,
            )
            page.evaluate(
                "() => window.jupyterapp.commands.execute('notebook:run-all-cells')"
            )
            page.wait_for_selector(".nblib-bench-new .js-plotly-plot", timeout=120_000)
            try:
                page.wait_for_selector(
                    ".nblib-bench-png .nblib-plot img", timeout=120_000
                )
            except Exception:
                page.screenshot(path=str(base / "failed.png"), full_page=True)
                print("failed; screenshot", base / "failed.png", mon.problems())
                raise
            page.wait_for_function(
                "() => { const g = document.querySelector('.nblib-bench-new .js-plotly-plot');"
                " return g && g.on && g._fullLayout; }",
                timeout=60_000,
            )
            assert page.evaluate(INSTRUMENT_JS)
            settle(page, mon, 1.0)
            times = {}
            for label in ("point i", "order_w"):
                handles = {
                    "new": slider_handle(page, ".nblib-bench-new", label),
                    "png": slider_handle(page, ".nblib-bench-png", label),
                }
                dirs = {"new": ["ArrowRight"], "png": ["ArrowRight"]}
                for k in range(args.steps):
                    order = ("new", "png") if k % 2 == 0 else ("png", "new")
                    for kind in order:
                        handles[kind].scroll_into_view_if_needed()
                        times.setdefault((label, kind), []).append(
                            step(page, mon, handles[kind], kind, dirs[kind])
                        )
            page.locator(".nblib-bench-new").scroll_into_view_if_needed()
            frames, per, fps, wall = drag(page)
            page.locator(".nblib-bench-new").screenshot(path=str(base / "rotated.png"))
            problems = mon.problems()
            ctx.close()
            browser.close()
    finally:
        ledger.snapshot([server.proc.pid])
        server.stop()
        ledger.reap()
    results["load_after"] = os.getloadavg()[0]

    rows = []
    print(
        f"\nworked-example explorer in JupyterLab {'' if not problems else '(PROBLEMS: ' + '; '.join(problems) + ')'}"
    )
    print(
        f"load average {results['load_before']:.1f} -> {results['load_after']:.1f}; {args.steps} steps per slider "
        "and path, interleaved; key press -> frame painted"
    )
    print(
        f"| {'slider':<8} | {'path':<4} | {'median ms':>9} | {'quartiles ms':>15} | {'min-max ms':>13} |"
    )
    print("|----------|------|-----------|-----------------|---------------|")
    for (label, kind), xs in times.items():
        lo, hi = spread(xs)
        rows.append(
            {
                "slider": label,
                "path": kind,
                "median_ms": statistics.median(xs),
                "q1_ms": lo,
                "q3_ms": hi,
                "min_ms": min(xs),
                "max_ms": max(xs),
                "n": len(xs),
            }
        )
        print(
            f"| {label:<8} | {kind:<4} | {statistics.median(xs):9.0f} | {lo:6.0f} - {hi:6.0f} | "
            f"{min(xs):5.0f} - {max(xs):5.0f} |"
        )
    new = statistics.median(
        [x for (_, k), xs in times.items() if k == "new" for x in xs]
    )
    png = statistics.median(
        [x for (_, k), xs in times.items() if k == "png" for x in xs]
    )
    print(
        f"| rotate   | new  | {per:9.1f} | {frames} frames in a 60-move drag, {fps:.0f} frames/s "
        f"(drag took {wall * 1000:.0f} ms) |"
    )
    print(f"screenshot after the drag: {base / 'rotated.png'}")
    results.update(
        rows=rows,
        new_ms=new,
        png_ms=png,
        ratio=new / png,
        rotate_ms_per_frame=per,
        rotate_fps=fps,
        rotate_frames=frames,
        problems=problems,
        screenshot=str(base / "rotated.png"),
    )
    if args.json:
        write_json(args.json, results)
    print(f"interaction: new {new:.0f} ms, png {png:.0f} ms, ratio {new / png:.2f}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
