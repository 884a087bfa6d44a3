"""Harness for the real-browser widget tests: JupyterLab + headless Chromium.

What it provides (fixture ``e2e``, one per test module):

* a JupyterLab server on 127.0.0.1 (free port, random token), serving a
  throw-away copy of ``notebooks/`` with private Jupyter config, data,
  runtime, IPython, settings and workspace directories (news toast off);
* Debian's Chromium (``/usr/bin/chromium``) driven by Playwright for Python,
  with every request that is not for 127.0.0.1 aborted;
* a ``PageMonitor`` per page that records console errors, page errors and the
  kernel's own messages, read from the kernel websocket (status, ``error``,
  stderr), so exceptions inside widget callbacks are caught too;
* a process ledger: every process the harness started (server, kernels,
  Playwright driver, Chromium) is stopped by PID, and teardown asserts that
  none of them is still running.

The servers are started lazily from inside the first test that needs them, so
a missing browser or Playwright is reported by that test: a clear skip with
the install hint, or a failure when ``NBLIB_REQUIRE_BROWSER=1`` (``.ci/run``).

Environment (all optional):
``NBLIB_CHROMIUM`` browser binary (default /usr/bin/chromium);
``NBLIB_E2E_NOTEBOOKS`` folder of notebooks to serve (default notebooks/);
``NBLIB_E2E_ARTIFACTS`` screenshots, logs, timings (default e2e-artifacts/);
``NBLIB_E2E_TIMEOUT_MS`` per-step timeout (default 120000).
"""

from __future__ import annotations

import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
import warnings
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
NOTEBOOKS = Path(os.environ.get("NBLIB_E2E_NOTEBOOKS", REPO / "notebooks"))
ARTIFACTS = Path(os.environ.get("NBLIB_E2E_ARTIFACTS", REPO / "e2e-artifacts"))
CHROMIUM = os.environ.get("NBLIB_CHROMIUM", "/usr/bin/chromium")
# Generous: two cores shared with other jobs, a cold kernel importing matplotlib.
TIMEOUT_MS = int(os.environ.get("NBLIB_E2E_TIMEOUT_MS", 120_000))
CHROMIUM_ARGS = [
    "--no-sandbox",  # CI runs as root
    "--disable-gpu",
    "--disable-dev-shm-usage",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
    # software WebGL (SwiftShader) for the live plotly views of nblib.widgets.views
    "--use-gl=swiftshader",
    "--enable-webgl",
    "--ignore-gpu-blocklist",
]
INSTALL_HINT = "apt-get install -y --no-install-recommends chromium"


def browser_required() -> bool:
    return os.environ.get("NBLIB_REQUIRE_BROWSER") == "1"


def unavailable(reason: str):
    """Skip with the reason, or fail when CI requires the browser tests to run."""
    if browser_required():
        pytest.fail(
            f"{reason} (NBLIB_REQUIRE_BROWSER=1, so this is a failure)", pytrace=False
        )
    pytest.skip(reason)


def check_tools():
    """Chromium binary, Playwright and psutil present, or skip/fail with how to get them."""
    if not (os.path.isfile(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        unavailable(
            f"no Chromium at {CHROMIUM}: {INSTALL_HINT}  (or set NBLIB_CHROMIUM)"
        )
    for module, package in [
        ("playwright.sync_api", "playwright"),
        ("psutil", "psutil"),
    ]:
        try:
            __import__(module)
        except ImportError:
            unavailable(
                f"Python package {package!r} missing: "
                f"pip install -r requirements-test.txt (never `playwright install`; "
                f"the test drives Debian's chromium: {INSTALL_HINT})"
            )


# --------------------------------------------------------------------------- processes
class ProcessLedger:
    """Every process started on our behalf, by (pid, create_time), so PIDs are never confused."""

    def __init__(self):
        import psutil

        self.psutil = psutil
        self.me = psutil.Process(os.getpid())
        self.baseline = {self._key(p) for p in self._descendants()}
        self.seen: dict[tuple[int, float], str] = {}

    def _descendants(self):
        try:
            return self.me.children(recursive=True)
        except self.psutil.Error:
            return []

    def _key(self, p):
        try:
            return (p.pid, p.create_time())
        except self.psutil.Error:
            return (p.pid, -1.0)

    def snapshot(self, roots=()):
        """Remember every current descendant (and the trees under `roots`): kernels run in
        their own session and would be missed by a process-group kill or a late look."""
        procs = list(self._descendants())
        for pid in roots:
            try:
                root = self.psutil.Process(pid)
                procs += [root, *root.children(recursive=True)]
            except self.psutil.Error:
                pass
        for p in procs:
            key = self._key(p)
            if key in self.baseline or key in self.seen:
                continue
            try:
                self.seen[key] = " ".join(p.cmdline()[:3])[:120] or p.name()
            except self.psutil.Error:
                self.seen[key] = "?"

    def alive(self):
        out = []
        for (pid, ctime), what in self.seen.items():
            try:
                p = self.psutil.Process(pid)
                if p.create_time() == ctime and p.status() != self.psutil.STATUS_ZOMBIE:
                    out.append((p, what))
            except self.psutil.Error:
                pass
        return out

    def survivors(self) -> list[str]:
        """Processes we started that still run: remembered ones, and any child of ours not in
        the baseline (started by the harness after the last snapshot)."""
        left = {p.pid: what for p, what in self.alive()}
        for p in self._descendants():
            try:
                if (
                    self._key(p) not in self.baseline
                    and p.status() != self.psutil.STATUS_ZOMBIE
                ):
                    left.setdefault(p.pid, " ".join(p.cmdline()[:3])[:120])
            except self.psutil.Error:
                pass
        return sorted(f"{pid} {what}" for pid, what in left.items())

    def reap(self, grace_s: float = 20.0) -> list[str]:
        """Wait for everything we started to end; SIGKILL survivors by PID. Returns the killed."""
        procs = [p for p, _ in self.alive()]
        _, still = self.psutil.wait_procs(procs, timeout=grace_s)
        killed = []
        for p in still:
            try:
                killed.append(f"{p.pid} {self.seen.get(self._key(p), '?')}")
                p.kill()
            except self.psutil.Error:
                pass
        self.psutil.wait_procs(still, timeout=5)
        return killed


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def isolated_env(base: Path) -> dict:
    """Environment with private Jupyter/IPython dirs, so nothing from ~ or an earlier run leaks in."""
    env = dict(os.environ)
    for var in ("JUPYTER_PATH", "JUPYTER_CONFIG_PATH", "MPLBACKEND", "JUPYTER_TOKEN"):
        env.pop(var, None)
    for var, sub in [
        ("JUPYTER_CONFIG_DIR", "config"),
        ("JUPYTER_DATA_DIR", "data"),
        ("JUPYTER_RUNTIME_DIR", "runtime"),
        ("IPYTHONDIR", "ipython"),
        ("JUPYTERLAB_SETTINGS_DIR", "lab-settings"),
        ("JUPYTERLAB_WORKSPACES_DIR", "lab-workspaces"),
    ]:
        (base / sub).mkdir(parents=True, exist_ok=True)
        env[var] = str(base / sub)
    env["JUPYTER_PLATFORM_DIRS"] = "1"
    # JupyterLab 4 asks about news in a toast and checks for updates: both off.
    notif = base / "lab-settings" / "@jupyterlab" / "apputils-extension"
    notif.mkdir(parents=True, exist_ok=True)
    (notif / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False})
    )
    return env


class LabServer:
    """jupyter-lab on 127.0.0.1 serving a temp copy of the notebooks; stopped by PID."""

    def __init__(self, base: Path, ledger: ProcessLedger, log: Path):
        self.root = base / "root"
        shutil.copytree(
            NOTEBOOKS,
            self.root,
            ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"),
        )
        env = isolated_env(base)
        self.port, self.token = free_port(), secrets.token_hex(24)
        self.base = f"http://127.0.0.1:{self.port}"
        lab = Path(sys.executable).with_name("jupyter-lab")
        cmd = [str(lab)] if lab.exists() else [sys.executable, "-m", "jupyterlab"]
        argv = cmd + [
            "--no-browser",
            "--ip=127.0.0.1",
            f"--port={self.port}",
            "--ServerApp.port_retries=0",  # fail rather than move to another port
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={self.root}",
            "--LabApp.expose_app_in_browser=True",  # window.jupyterapp
            "--LabApp.news_url=None",
            "--LabApp.extension_manager=readonly",
            "--LabApp.check_for_updates_class=jupyterlab.handlers.announcements.NeverCheckForUpdate",
        ]
        if os.geteuid() == 0:
            argv.append("--allow-root")
        self.ledger, self.log_path = ledger, log
        self._log = open(log, "wb")
        t0 = time.monotonic()
        self.proc = subprocess.Popen(
            argv,
            env=env,
            cwd=self.root,
            stdin=subprocess.DEVNULL,
            stdout=self._log,
            stderr=subprocess.STDOUT,
        )
        ledger.snapshot([self.proc.pid])
        self._wait_ready(120)
        self.startup_s = time.monotonic() - t0

    def _wait_ready(self, timeout_s: float):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(
                    f"jupyter-lab exited with {self.proc.returncode}:\n{self.log_text()}"
                )
            try:
                if self.api("GET", "/api/status") is not None:
                    return
            except OSError:
                pass
            time.sleep(0.25)
        raise RuntimeError(
            f"jupyter-lab not ready after {timeout_s}s:\n{self.log_text()}"
        )

    def api(self, method: str, path: str):
        """Jupyter REST API with token auth (no XSRF cookie needed)."""
        req = urllib.request.Request(
            f"{self.base}{path}",
            method=method,
            headers={"Authorization": f"token {self.token}"},
        )
        with urllib.request.urlopen(req, timeout=15) as r:
            body = r.read()
        return json.loads(body) if body else {}

    def delete_sessions(self):
        """Lab reuses a path's session (and kernel): each test starts from no kernel at all."""
        for sess in self.api("GET", "/api/sessions"):
            self.api("DELETE", f"/api/sessions/{sess['id']}")

    def url(self, notebook: str) -> str:
        return f"{self.base}/lab/tree/{notebook}?reset&token={self.token}"

    def log_text(self) -> str:
        self._log.flush()
        return self.log_path.read_text(errors="replace")[-6000:]

    def stop(self):
        """SIGTERM by PID (the server shuts its kernels down), then wait; survivors are reaped
        by the ledger, which remembered the kernels' PIDs while they were still children."""
        self.ledger.snapshot([self.proc.pid])
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        self._log.close()


# --------------------------------------------------------------------------- monitoring
TRACKED = ("execute_request", "comm_msg")
LOCAL_URL = re.compile(r"^(https?|wss?)://127\.0\.0\.1(:\d+)?/")


def decode_kernel_frame(payload):
    """(channel, msg) from a kernel websocket frame: JupyterLab 4's binary
    'v1.kernel.websocket.jupyter.org' protocol or a legacy JSON text frame; None otherwise."""
    try:
        if isinstance(payload, str):
            m = json.loads(payload)
            return m.get("channel"), m
        n = int.from_bytes(payload[:8], "little")
        offs = [
            int.from_bytes(payload[8 * (i + 1) : 8 * (i + 2)], "little")
            for i in range(n)
        ]
        parts = [payload[offs[i] : offs[i + 1]] for i in range(n - 1)]
        msg = {
            "header": json.loads(parts[1]),
            "parent_header": json.loads(parts[2]),
            "content": json.loads(parts[4]),
        }
        return parts[0].decode(), msg
    except (ValueError, IndexError, UnicodeDecodeError, TypeError):
        return None


class PageMonitor:
    """Console/page errors and the kernel's traffic for one page.

    Besides errors it tracks what the kernel has still to answer: every shell
    message the page sends is pending until the kernel publishes ``idle`` for
    it on iopub, so "settled" means the kernel really handled the UI's input.
    """

    def __init__(self, page):
        self.console_errors: list[str] = []
        self.page_errors: list[str] = []
        self.external: list[str] = []
        self.blocked: list[str] = []
        self.kernel_errors: list[str] = []
        self.kernel_stderr: list[str] = []
        self.state = None
        self.sent = 0
        self.pending: set[str] = set()
        self._reported = 0
        page.on("console", self._on_console)
        page.on("pageerror", lambda e: self.page_errors.append(str(e)))
        page.on("websocket", self._on_websocket)

    def _on_console(self, msg):
        if msg.type != "error":
            return
        url = (msg.location or {}).get("url", "")
        text = msg.text
        if (
            (url and not LOCAL_URL.match(url))
            or "net::ERR_FAILED" in text
            and "127.0.0.1" not in text
        ):
            self.external.append(text)  # a resource from outside, aborted by our route
        else:
            self.console_errors.append(text)

    def _on_websocket(self, ws):
        if "/api/kernels/" in ws.url:
            ws.on("framesent", self._on_sent)
            ws.on("framereceived", self._on_received)

    def _on_sent(self, payload):
        d = decode_kernel_frame(payload)
        # only what the UI asks the kernel to do: cell executions and widget updates
        if d and d[0] == "shell" and d[1]["header"].get("msg_type") in TRACKED:
            self.sent += 1
            self.pending.add(d[1]["header"].get("msg_id"))

    def _on_received(self, payload):
        d = decode_kernel_frame(payload)
        if not d or d[0] != "iopub":
            return
        channel, msg = d
        kind, content = msg["header"].get("msg_type"), msg["content"]
        if kind == "status":
            self.state = content.get("execution_state")
            if self.state == "idle":
                self.pending.discard(msg["parent_header"].get("msg_id"))
        elif kind == "error":
            self.kernel_errors.append(
                f"{content.get('ename')}: {content.get('evalue')}"
            )
        elif kind == "stream" and content.get("name") == "stderr":
            self.kernel_stderr.append(content.get("text", ""))

    @property
    def idle(self) -> bool:
        return self.state == "idle" and not self.pending

    def problems(self) -> list[str]:
        tracebacks = [t for t in self.kernel_stderr if "Traceback" in t]
        return (
            [f"console error: {m}" for m in self.console_errors]
            + [f"page error: {m}" for m in self.page_errors]
            + [f"kernel error: {m}" for m in self.kernel_errors]
            + [f"kernel stderr traceback: {m}" for m in tracebacks]
        )

    def new_problems(self) -> list[str]:
        """Problems not reported before (so one failure is not repeated at every later check)."""
        probs = self.problems()
        new, self._reported = probs[self._reported :], len(probs)
        return new


# --------------------------------------------------------------------------- harness
# ----------------------------------------------------------------------------- notebook pages
# What the open notebook shows: kernel status, code cells not yet run, error outputs (those of
# cells tagged raises-exception apart), stderr outputs.
# FNV-1a of a string with its length, for the pictures' and plots' fingerprints: computed in the page,
# so a poll returns a few bytes instead of the PNG data URLs (hundreds of kB per poll, 20 polls a second)
FNV_JS = (
    "const fnv = (s) => { let h = 2166136261; for (let i = 0; i < s.length; i++) { h ^= s.charCodeAt(i);"
    " h = Math.imul(h, 16777619) >>> 0; } return h.toString(16) + ':' + s.length; };"
)

NOTEBOOK_STATE_JS = """() => {
  const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
  if (!w || !w.content || !w.sessionContext) return null;
  const kernel = w.sessionContext.session && w.sessionContext.session.kernel;
  const res = {path: w.context.path, kernel: kernel ? kernel.status : null,
               pending: 0, code: 0, errors: [], expected: [], stderr: []};
  for (const c of w.content.widgets) {
    if (c.model.type !== 'code') continue;
    res.code++;
    if (c.model.executionCount === null) res.pending++;
    const meta = c.model.getMetadata ? c.model.getMetadata('tags') : null;
    const tags = meta || [];
    for (const o of c.model.outputs.toJSON()) {
      if (o.output_type === 'error') {
        const e = o.ename + ': ' + o.evalue;
        (tags.includes('raises-exception') ? res.expected : res.errors).push(e);
      } else if (o.output_type === 'stream' && o.name === 'stderr') {
        res.stderr.push(String(o.text).slice(0, 300));
      }
    }
  }
  return res;
}"""

_OPENED_JS = (
    "(nb) => { const d = document.querySelector('.jp-Dialog');"
    " if (d) return 'dialog: ' + d.innerText.replace(/\\s+/g, ' ');"
    " const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;"
    " const k = w && w.context && w.context.path === nb && w.sessionContext.session"
    " && w.sessionContext.session.kernel; return !!k && k.status === 'idle' && 'idle'; }"
)


def open_and_run_all(
    page, server, nb: str, mon, wait: bool = True
) -> tuple[float, list]:
    """Open ``nb`` in JupyterLab, wait for its idle kernel, clear the stored outputs, Run All.

    Stored outputs carry old execution counts; clearing them first means that "every code cell
    has a count" afterwards says this kernel ran it. Returns the seconds it took to open and what
    the monitor caught while opening (widget views stored without state may complain then).
    With ``wait`` the call returns when Lab's Run All has finished (its promise); without, as
    soon as it has started, so that several pages can run at once. Either way the caller checks
    the result (``NOTEBOOK_STATE_JS``: no cell left without a count, no error output).
    """
    t0 = time.monotonic()
    page.goto(server.url(nb))
    return finish_open_and_run_all(page, nb, mon, wait, t0)


def finish_open_and_run_all(page, nb: str, mon, wait: bool, t0: float):
    """The rest of :func:`open_and_run_all` once ``page`` is on its way to ``nb``'s URL (``t0``: when
    it went there); lets a caller start several pages loading first (``page.goto(url,
    wait_until="commit")`` each) and then finish them one by one."""
    for _ in range(20):
        opened = page.wait_for_function(_OPENED_JS, arg=nb).json_value()
        # a loaded machine: Lab asks whether to keep waiting for its loading screen -- a student waits
        if opened != "idle" and "Keep Waiting" in str(opened):
            from playwright.sync_api import TimeoutError as PlaywrightTimeoutError

            try:  # the dialog may close by itself before the click lands
                page.locator(".jp-Dialog button", has_text="Keep Waiting").first.click(
                    timeout=5000
                )
            except PlaywrightTimeoutError:
                pass
            page.wait_for_timeout(500)
            continue
        break
    assert opened == "idle", f"{nb}: JupyterLab did not open it: {opened}"
    open_s = round(time.monotonic() - t0, 2)
    page.evaluate(
        "() => window.jupyterapp.commands.execute('notebook:clear-all-cell-outputs')"
    )
    before = mon.new_problems()
    if wait:  # Playwright awaits the promise the command returns: the end of the run
        page.evaluate(
            "() => window.jupyterapp.commands.execute('notebook:run-all-cells')"
        )
    else:
        page.evaluate(
            "() => { window.jupyterapp.commands.execute('notebook:run-all-cells'); }"
        )
    return open_s, before


class Harness:
    """Lazily started server + browser shared by the browser tests of one module."""

    def __init__(self, tmp_factory):
        self._tmp_factory = tmp_factory
        self.notebooks, self.artifacts, self.timeout_ms = (
            NOTEBOOKS,
            ARTIFACTS,
            TIMEOUT_MS,
        )
        self.ledger = None
        self.server = None
        self._pw = None
        self.browser = None
        self.timings: dict[str, dict] = {}
        self._contexts = []

    def start(self):
        check_tools()  # skip, or fail under NBLIB_REQUIRE_BROWSER=1
        if self.browser is not None:
            return
        if not NOTEBOOKS.is_dir():
            pytest.fail(f"no notebooks folder at {NOTEBOOKS}")
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        self.ledger = ProcessLedger()
        self.server = LabServer(
            self._tmp_factory.mktemp("lab"), self.ledger, ARTIFACTS / "jupyterlab.log"
        )
        self.timings["server"] = {"startup_s": round(self.server.startup_s, 2)}
        from playwright.sync_api import sync_playwright

        t0 = time.monotonic()
        self._pw = sync_playwright().start()
        self.browser = self._pw.chromium.launch(
            executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True
        )
        self.ledger.snapshot()
        self.timings["browser"] = {"launch_s": round(time.monotonic() - t0, 2)}

    def new_page(self):
        """Fresh context (no cookies, storage or workspace), outside requests aborted."""
        self.start()
        ctx = self.browser.new_context(viewport={"width": 1400, "height": 1100})
        ctx.set_default_timeout(TIMEOUT_MS)

        def route(r):
            if LOCAL_URL.match(r.request.url) or r.request.url.startswith(
                ("data:", "blob:")
            ):
                r.continue_()
            else:
                mon.blocked.append(r.request.url)
                r.abort()

        ctx.route("**/*", route)
        page = ctx.new_page()
        mon = PageMonitor(page)
        self._contexts.append(ctx)
        return page, mon

    def close_page(self, page):
        ctx = page.context
        ctx.close()
        if ctx in self._contexts:
            self._contexts.remove(ctx)
        if self.ledger:
            self.ledger.snapshot([self.server.proc.pid] if self.server else [])

    def stop(self) -> list[str]:
        """Stop everything, by PID, and return what had to be SIGKILLed."""
        if self.ledger is None:
            return []
        self.ledger.snapshot([self.server.proc.pid] if self.server else [])
        errors = []
        for ctx in list(self._contexts):
            try:
                ctx.close()
            except Exception as e:  # noqa: BLE001 - report, keep stopping the rest
                errors.append(f"context close: {e}")
        if self.browser is not None:
            try:
                self.browser.close()
            except Exception as e:  # noqa: BLE001
                errors.append(f"browser close: {e}")
        if self._pw is not None:
            self._pw.stop()
        if self.server is not None:
            self.server.stop()
        self.ledger.snapshot()  # children started after the last look (none expected)
        killed = self.ledger.reap()
        if errors:
            warnings.warn("; ".join(errors), stacklevel=2)
        return killed


@pytest.fixture(scope="module")
def e2e(tmp_path_factory):
    h = Harness(tmp_path_factory)
    yield h
    killed = h.stop()
    if h.ledger is not None:
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        h.timings["teardown"] = {
            "sigkilled": killed,
            "processes_started": len(h.ledger.seen),
        }
        (ARTIFACTS / "timings.json").write_text(json.dumps(h.timings, indent=2))
        # final check: nothing the browser tests started is still running, whether it is
        # still our child or was orphaned (kernels live in their own sessions)
        left = h.ledger.survivors()
        assert not left, f"processes left running after the browser tests: {left}"
        if killed:
            warnings.warn(f"browser tests had to SIGKILL: {killed}", stacklevel=2)


# --------------------------------------------------------------------------- background load
# The mixed load that made live views come up blank (issue 22): other JupyterLab servers, each with a
# Chromium running notebooks at once, as on a shared lab machine or a small Binder. Busy loops alone did
# not reproduce it. Each pair is a separate process (this file run as a script), bounded in runs and
# seconds, stopped by PID; it stops its own server, kernels and browser (its own ProcessLedger).
LOAD_NOTEBOOKS = ("09-*.ipynb", "07-*.ipynb", "13-*.ipynb")


class BackgroundLoad:
    """``pairs`` background Lab+Chromium pairs running notebooks in a loop; ``stop()`` ends them by PID."""

    def __init__(
        self, pairs: int, seconds: float, log_dir: Path, notebooks=LOAD_NOTEBOOKS
    ):
        self.procs: list[subprocess.Popen] = []
        self.logs: list[Path] = []
        log_dir.mkdir(parents=True, exist_ok=True)
        for k in range(pairs):
            log = log_dir / f"load-{k}.log"
            nb = notebooks[k % len(notebooks)]
            argv = [
                sys.executable,
                str(Path(__file__).resolve()),
                "--load-worker",
                nb,
                "--seconds",
                str(seconds),
                "--runs",
                "50",
            ]
            out = open(log, "wb")
            self.procs.append(
                subprocess.Popen(
                    argv,
                    stdin=subprocess.DEVNULL,
                    stdout=out,
                    stderr=subprocess.STDOUT,
                    cwd=REPO,
                )
            )
            out.close()
            self.logs.append(log)

    def wait_busy(self, timeout_s: float = 90.0) -> int:
        """Wait until every pair has started running a notebook; returns how many have."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self.remember()
            started = sum(
                "run 1 started" in p.read_text(errors="replace")
                for p in self.logs
                if p.exists()
            )
            if started == len(self.logs):
                return started
            time.sleep(0.5)
        return sum(
            "run 1 started" in p.read_text(errors="replace")
            for p in self.logs
            if p.exists()
        )

    def remember(self):
        """Note every process under the pairs (servers, kernels, browsers) by (pid, create time)."""
        import psutil

        self.seen = getattr(self, "seen", set())
        for p in self.procs:
            try:
                root = psutil.Process(p.pid)
                for q in [root, *root.children(recursive=True)]:
                    self.seen.add((q.pid, q.create_time()))
            except psutil.Error:
                pass

    def survivors(self) -> list[int]:
        """PIDs of processes the pairs started that still run (after ``stop``: none expected)."""
        import psutil

        alive = []
        for pid, ctime in getattr(self, "seen", ()):
            try:
                q = psutil.Process(pid)
                if q.create_time() == ctime and q.status() != psutil.STATUS_ZOMBIE:
                    alive.append(pid)
            except psutil.Error:
                pass
        return alive

    def runs(self) -> list[int]:
        """Notebook runs each pair has finished so far."""
        return [p.read_text(errors="replace").count(" finished") for p in self.logs]

    def stop(self, grace_s: float = 40.0) -> tuple[list[int], list[int]]:
        """SIGTERM each pair by PID (it stops its own server, kernels and browser) and wait; a pair that
        is not done within ``grace_s`` (on a loaded machine its Chromium can take that long to close) is
        SIGKILLed, and so is everything it started, by (PID, create time).

        Returns ``(sigkilled, left)``: the PIDs that had to be SIGKILLed, and those still running
        after that (a leak: none expected).
        """
        import psutil

        self.remember()
        for p in self.procs:
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + grace_s
        for p in self.procs:
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                self.remember()  # its children, before they are orphaned
                p.kill()
                p.wait(10)
        killed = self.survivors()
        victims = []
        for pid in killed:
            try:
                q = psutil.Process(pid)
                q.kill()
                victims.append(q)
            except psutil.Error:
                pass
        psutil.wait_procs(victims, timeout=10)
        return killed, self.survivors()


def _load_worker(pattern: str, seconds: float, runs: int):
    """One background pair: a Lab server and a Chromium running ``pattern``'s notebook again and again."""
    import tempfile

    stop = {"now": False}

    def on_term(*_):
        stop["now"] = True
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_term)
    base = Path(tempfile.mkdtemp(prefix="nblib-load-"))
    ledger = ProcessLedger()
    server = pw = browser = None
    t_end = time.monotonic() + seconds
    try:
        server = LabServer(base, ledger, base / "jupyterlab.log")
        nb = sorted(p.name for p in server.root.glob(pattern))[0]
        from playwright.sync_api import sync_playwright

        pw = sync_playwright().start()
        browser = pw.chromium.launch(
            executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True
        )
        ledger.snapshot([server.proc.pid])
        for k in range(1, runs + 1):
            if stop["now"] or time.monotonic() > t_end:
                break
            print(f"run {k} started {nb}", flush=True)
            ctx = browser.new_context(viewport={"width": 1400, "height": 1100})
            ctx.set_default_timeout(90_000)
            ctx.route(
                "**/*",
                lambda r: (
                    r.continue_()
                    if LOCAL_URL.match(r.request.url)
                    or r.request.url.startswith(("data:", "blob:"))
                    else r.abort()
                ),
            )
            page = ctx.new_page()
            mon = PageMonitor(page)
            t0 = time.monotonic()
            try:
                open_and_run_all(page, server, nb, mon)
                page.wait_for_function(
                    f"() => {{ const s = ({NOTEBOOK_STATE_JS})(); return s && s.pending === 0 && s.kernel === 'idle'; }}",
                    timeout=max(1000, int(1000 * min(120, t_end - time.monotonic()))),
                )
                page.wait_for_timeout(1500)
                print(f"run {k} finished in {time.monotonic() - t0:.1f}s", flush=True)
            except KeyboardInterrupt:
                raise
            except Exception as e:  # noqa: BLE001 -- a load generator keeps going
                print(
                    f"run {k} gave up after {time.monotonic() - t0:.1f}s: {str(e)[:200]}",
                    flush=True,
                )
            finally:
                ctx.close()
                ledger.snapshot([server.proc.pid])
                server.delete_sessions()
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        for closer in (
            lambda: browser and browser.close(),
            lambda: pw and pw.stop(),
            lambda: server and server.stop(),
        ):
            try:
                closer()
            except Exception:  # noqa: BLE001
                pass
        ledger.snapshot()
        killed = ledger.reap(10)
        shutil.rmtree(base, ignore_errors=True)
        print(f"stopped; sigkilled {killed}", flush=True)


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(
        description="a background Lab+Chromium pair running a notebook in a loop"
    )
    ap.add_argument("--load-worker", required=True, metavar="PATTERN")
    ap.add_argument("--seconds", type=float, default=180)
    ap.add_argument("--runs", type=int, default=50)
    a = ap.parse_args()
    _load_worker(a.load_worker, a.seconds, a.runs)
