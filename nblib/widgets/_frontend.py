"""The browser side of the live views: plotly's widget bundle loaded once per page, behind a small loader.

Why this exists (measured in JupyterLab 4.6 + headless Chromium on the 2-core machine): anywidget 0.11's
front end creates a ``Runtime`` for every model and gives it 2 seconds (``AbortSignal.timeout(2000)`` in
its labextension) to import the model's ``_esm`` and run its ``initialize``.  plotly 7's ``_esm`` is its
whole 5 MB widget bundle, imported from a fresh ``blob:`` URL for *every* ``FigureWidget`` (so nothing
is cached between views).  Under load the import takes longer than 2 s; the runtime's ``ready`` promise
is then rejected for good and anywidget drops every later message from the kernel to that model
(``_handle_comm_msg`` awaits ``ready``): the view shows its first state -- empty axes -- and never
changes, re-running builds another model that loses the same race, and the console says
``[anywidget] Failed to initialize model.``.  No anywidget release after 0.11.0 exists (PyPI, Dec 2026) and
upstream added the timeout on purpose (manzt/anywidget#828), so the fix is on our side:

* the ``_esm`` of :class:`FigureWidget` is :data:`LOADER_ESM`, a few hundred bytes that import in
  milliseconds.  Its ``initialize`` returns at once (anywidget's 2 s budget is kept easily) and starts
  importing plotly's bundle *once per page*: the module promise is kept on ``globalThis`` under the
  bundle's hash, so a second view, a re-run cell or a rebuilt view reuses the parsed module instead
  of parsing 5 MB again.  The bundle's text is the state of one plain widget per kernel
  (:func:`bundle_holder`) that every view refers to, so it crosses the websocket once per kernel
  (each view used to carry it: 5 MB per view and per re-run cell);
* kernel messages that arrive while the bundle loads are recorded and replayed into plotly's model in
  order once it is there, so nothing is lost; ``render`` shows one line ("starting the live view ...")
  until then, never an empty box;
* a 3-D drag is committed wherever the mouse button is released: plotly stores the camera only on a
  ``mouseup`` *on the canvas*, so a quick drag released outside it (or a mouse-up lost on a busy page)
  left the layout's camera behind the one on screen, and the next update from the kernel snapped the
  view back.  The loader checks every 3-D scene after any ``mouseup``/``touchend``/``wheel`` on the page
  and after ``plotly_relayouting`` settles, and commits a camera that differs (``plotly_relayout``,
  which plotly's view also sends to Python).

The kernel side (the watchdog that falls back to the stored picture) is :class:`nblib.widgets.views.LiveBox`.
"""

from __future__ import annotations

import functools
import hashlib
import pathlib
from typing import Any

__all__ = ["LOADER_ESM", "FigureWidget", "bundle_holder", "plotly_bundle"]  # noqa: F822 (FigureWidget: module __getattr__)

LOADER_ESM = r"""
const PY2JS = ["_py2js_addTraces", "_py2js_deleteTraces", "_py2js_moveTraces", "_py2js_restyle",
  "_py2js_relayout", "_py2js_update", "_py2js_animate", "_py2js_removeLayoutProps", "_py2js_removeTraceProps"];

// the bundle's text, held once per kernel by a plain widget model that every view refers to
async function bundleText(model) {
  const id = String(model.get("_nblib_bundle_ref")).replace(/^IPY_MODEL_/, "");
  for (let tries = 0; ; tries++) {
    try {
      const holder = await model.widget_manager.get_model(id);
      return holder.get("text");
    } catch (e) {  // a page restoring its widgets may not have registered the holder yet
      if (tries >= 100) throw e;
      await new Promise((r) => setTimeout(r, 100));
    }
  }
}

function plotlyModule(model) {
  const key = "__nblib_plotly_" + model.get("_nblib_bundle_key");
  if (!globalThis[key]) {
    // a failed import is not kept: the next view (or "retry the live view") tries again
    globalThis[key] = bundleText(model).then((text) => {
      const url = URL.createObjectURL(new Blob([text], {type: "text/javascript"}));
      return import(/* webpackIgnore: true */ url).catch((e) => {
        URL.revokeObjectURL(url);
        throw e;
      });
    }).catch((e) => {
      delete globalThis[key];
      throw e;
    });
  }
  return globalThis[key];
}

function sameCamera(a, b) {
  if (!a || !b) return false;
  for (const k of ["eye", "center", "up"]) {
    for (const c of ["x", "y", "z"]) {
      if (!a[k] || !b[k] || Math.abs(a[k][c] - b[k][c]) > 1e-9) return false;
    }
  }
  return true;
}

// commit the camera on screen into the layout (and so to Python) when plotly did not
function commitCameras(gd) {
  const full = gd && gd._fullLayout;
  if (!full || !full._subplots || !gd.layout) return;
  for (const id of full._subplots.gl3d || []) {
    const scene = full[id] && full[id]._scene;
    if (!scene || !scene.camera) continue;
    let cam;
    try { cam = scene.getCamera(); } catch (e) { continue; }
    const kept = gd.layout[id] && gd.layout[id].camera;
    if (sameCamera(cam, kept)) continue;
    scene.saveLayout(gd.layout);
    gd.emit("plotly_relayout", {[id + ".camera"]: cam});
  }
}

function watchCamera(gd, signal) {
  let timer = null;
  const later = (ms) => { clearTimeout(timer); timer = setTimeout(() => commitCameras(gd), ms); };
  const opts = {capture: true, signal};
  for (const ev of ["mouseup", "pointerup", "touchend", "wheel"]) window.addEventListener(ev, () => later(120), opts);
  gd.on && gd.on("plotly_relayouting", () => later(400));
}

export default () => {
  let inner = null, ready = null;
  return {
    initialize({ model }) {
      const queue = [];
      const record = (name) => () => { const v = model.get(name); if (inner === null && v !== null) queue.push([name, v]); };
      const hooks = PY2JS.map((n) => [n, record(n)]);
      for (const [n, f] of hooks) model.on("change:" + n, f);
      // not awaited: anywidget gives initialize 2 s, the 5 MB bundle may need more on a loaded machine
      ready = plotlyModule(model).then((mod) => {
        for (const [n, f] of hooks) model.off("change:" + n, f);
        inner = mod.default();
        inner.initialize({ model });
        for (const [n, v] of queue) { model.set(n, v); model.set(n, null); }
      });
      ready.catch((e) => console.warn("[nblib] plotly's widget bundle did not load:", e));
    },
    async render({ model, el }) {
      const note = document.createElement("div");
      note.className = "nblib-live-starting";
      note.style.cssText = "padding:0.6em;color:#555;font-style:italic";
      note.textContent = "starting the live view ...";
      el.appendChild(note);
      try {
        await ready;
      } catch (e) {
        note.className = "nblib-live-failed";
        note.textContent = "the live view could not start (" + e + "); run the cell again";
        return;
      }
      note.remove();
      const controller = new AbortController();
      const cleanup = inner.render({ model, el });
      watchCamera(el, controller.signal);
      return () => { controller.abort(); if (typeof cleanup === "function") cleanup(); };
    },
  };
};
"""
"""The ``_esm`` of :class:`FigureWidget` (see the module docstring)."""


@functools.lru_cache(maxsize=1)
def plotly_bundle() -> tuple[str, str]:
    """plotly's widget bundle (the text its ``FigureWidget`` ships as ``_esm``) and a short hash of it."""
    from plotly.basewidget import BaseFigureWidget

    esm = BaseFigureWidget._esm
    text = (
        pathlib.Path(esm).read_text(encoding="utf-8")
        if isinstance(esm, pathlib.Path)
        else str(esm)
    )
    return text, hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


_HOLDER: dict[str, Any] = {}


def bundle_holder() -> Any:
    """The one widget of this kernel whose state is plotly's bundle (made on first use, remade if closed).

    Every live view refers to it (``_nblib_bundle_ref``) instead of carrying the 5 MB text in its own
    state: the bundle crosses the websocket once per kernel, not once per view and per re-run cell.

    >>> bundle_holder() is bundle_holder()
    True
    """
    import ipywidgets as widgets
    import traitlets

    holder = _HOLDER.get("widget")
    if holder is None or holder.comm is None:

        class _BundleHolder(widgets.Widget):
            _model_name = traitlets.Unicode("WidgetModel").tag(sync=True)
            _model_module = traitlets.Unicode("@jupyter-widgets/base").tag(sync=True)
            _model_module_version = traitlets.Unicode(
                widgets.__jupyter_widgets_base_version__
            ).tag(sync=True)
            text = traitlets.Unicode(plotly_bundle()[0]).tag(sync=True)

        holder = _HOLDER["widget"] = _BundleHolder()
    return holder


@functools.lru_cache(maxsize=1)
def _figure_widget_class():
    import ipywidgets as widgets
    import numpy as np
    import plotly.graph_objects as go
    import traitlets
    from plotly.basewidget import BaseFigureWidget

    key = plotly_bundle()[1]

    class FigureWidget(go.FigureWidget):
        """plotly's ``FigureWidget`` behind :data:`LOADER_ESM`; tolerates the browser's echo of an array.

        After some updates plotly's browser side reports a data array back as a
        mapping (``{"0": ..., "1": ...}``) where Python holds a numpy array, and
        plotly's Python side then fails comparing the two (a ValueError inside a
        comm handler: a kernel error, nothing on screen).  Such echoes carry no
        new information; they are dropped before plotly compares.
        """

        _esm = LOADER_ESM
        _nblib_bundle_ref = traitlets.Instance(widgets.Widget, allow_none=True).tag(
            sync=True, **widgets.widget_serialization
        )
        _nblib_bundle_key = traitlets.Unicode(key).tag(sync=True)

        @traitlets.default("_nblib_bundle_ref")
        def _holder(self) -> Any:
            return bundle_holder()

        def open(self) -> None:  # a rebuilt view (LiveBox) refers to a live holder
            if self._nblib_bundle_ref is None or self._nblib_bundle_ref.comm is None:
                self._nblib_bundle_ref = bundle_holder()
            super().open()

        @staticmethod
        def _remove_overlapping_props(input_data, delta_data, prop_path=()):
            if isinstance(input_data, dict) and isinstance(delta_data, dict):
                for k in [
                    k
                    for k, v in delta_data.items()
                    if isinstance(v, dict)
                    and isinstance(input_data.get(k), (np.ndarray, list, tuple))
                ]:
                    delta_data.pop(k)
            return BaseFigureWidget._remove_overlapping_props(
                input_data, delta_data, prop_path
            )

    return FigureWidget


def __getattr__(name: str) -> type:
    if name == "FigureWidget":
        return _figure_widget_class()
    raise AttributeError(name)
