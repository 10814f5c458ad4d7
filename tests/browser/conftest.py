"""Fixtures of the browser suite: a JupyterLab (and a Voilà) server over a copy of notebooks/,
headless Debian chromium driven by playwright, the screenshot directory and the latency log.

Every server is started here and stopped here by its PID.  Without chromium or playwright the
suite is skipped with a one-line reason, except under CI (``CI`` set), where that fails.
"""
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = os.environ.get("PROJLIB_CHROMIUM", "/usr/bin/chromium")
TOKEN = "projlib-browser-suite"
#: Chromium flags: headless, root-safe, and quiet (no network beyond 127.0.0.1).
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--disable-dev-shm-usage"]


def _missing_browser():
    """Why the suite cannot run here, or '' when it can."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the playwright package is missing (pip install -e '.[browser]')"
    if not os.access(CHROMIUM, os.X_OK):
        return f"no chromium at {CHROMIUM} (apt-get install chromium)"
    return ""


def pytest_collection_modifyitems(config, items):
    """The suite runs only when asked for (``-m browser``): plain ``pytest`` stays the library's."""
    if "browser" in (config.option.markexpr or ""):
        return
    chosen = [item for item in items if "browser" not in item.keywords]
    if len(chosen) != len(items):
        config.hook.pytest_deselected(items=[i for i in items if "browser" in i.keywords])
        items[:] = chosen


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _bin(name):
    return str(Path(sys.executable).with_name(name))


class Server:
    """A Jupyter server process (JupyterLab or Voilà) on 127.0.0.1, stopped by its PID."""

    def __init__(self, argv, port, home, ready_path, log):
        self.port, self.log = port, log
        settings = Path(home) / ".jupyter" / "lab" / "user-settings"
        env = dict(os.environ, HOME=str(home), MPLBACKEND="Agg", PYTHONUNBUFFERED="1",
                   JUPYTERLAB_SETTINGS_DIR=str(settings),
                   JUPYTER_CONFIG_PATH=str(ROOT / "jupyter" / "student"))   # as make lab
        for name in ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR"):
            env.pop(name, None)
        self.proc = subprocess.Popen(argv, env=env, stdout=log, stderr=subprocess.STDOUT,
                                     start_new_session=True)
        url = f"http://127.0.0.1:{port}{ready_path}"
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"{argv[0]} exited with {self.proc.returncode}; see {log.name}")
            try:
                urllib.request.urlopen(url, timeout=2)
                return
            except OSError:
                time.sleep(0.3)
        self.stop()
        raise RuntimeError(f"{argv[0]} did not answer on {url} within 120 s")

    def shutdown_kernels(self, token):
        """Shut down every kernel of this server (through its REST API)."""
        base = f"http://127.0.0.1:{self.port}/api/kernels"
        with urllib.request.urlopen(f"{base}?token={token}", timeout=10) as r:
            kernels = json.load(r)
        for k in kernels:
            req = urllib.request.Request(f"{base}/{k['id']}?token={token}", method="DELETE")
            urllib.request.urlopen(req, timeout=30).close()

    def stop(self):
        """Stop the server and the kernels it started (its process group), by PID."""
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)     # the group of this PID only
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(15)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(5)


@pytest.fixture(scope="session")
def workdir(tmp_path_factory):
    """A scratch HOME and a copy of notebooks/ (JupyterLab autosaves executed notebooks)."""
    base = tmp_path_factory.mktemp("browser")
    home, nbdir = base / "home", base / "notebooks"
    # Every cell in the DOM (no windowing), so that the checks see the whole notebook.
    tracker = home / ".jupyter/lab/user-settings/@jupyterlab/notebook-extension"
    tracker.mkdir(parents=True)
    (tracker / "tracker.jupyterlab-settings").write_text('{"windowingMode": "none"}')
    shutil.copytree(ROOT / "notebooks", nbdir, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    return home, nbdir


def lab_argv(port, nbdir):
    return [_bin("jupyter"), "lab", "--no-browser", "--ip=127.0.0.1", f"--port={port}",
            f"--ServerApp.token={TOKEN}", f"--ServerApp.root_dir={nbdir}",
            "--ServerApp.open_browser=False"] + (
        ["--allow-root"] if os.geteuid() == 0 else [])


@pytest.fixture(scope="session")
def lab(workdir, tmp_path_factory):
    home, nbdir = workdir
    port = free_port()
    log = open(tmp_path_factory.mktemp("logs") / "lab.log", "w")
    server = Server(lab_argv(port, nbdir), port, home, f"/api/status?token={TOKEN}", log)
    yield server
    server.stop()
    log.close()


@pytest.fixture(scope="session")
def voila(workdir, tmp_path_factory):
    home, nbdir = workdir
    port = free_port()
    log = open(tmp_path_factory.mktemp("logs") / "voila.log", "w")
    argv = [_bin("voila"), "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1",
            f"--Voila.root_dir={nbdir}", "--show_tracebacks=True"]
    server = Server(argv, port, home, "/", log)
    yield server
    server.stop()
    log.close()


@pytest.fixture(scope="session")
def browser():
    reason = _missing_browser()
    if reason and os.environ.get("CI"):
        pytest.fail(f"browser suite under CI: {reason}", pytrace=False)
    if reason:
        pytest.skip(reason)
    from playwright.sync_api import sync_playwright
    profile = tempfile.mkdtemp(prefix="projlib-chromium-")
    with sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
            viewport={"width": 1400, "height": 1000})
        yield ctx
        ctx.close()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture(scope="session")
def screenshots():
    out = Path(os.environ.get("PROJLIB_SCREENSHOTS") or tempfile.mkdtemp(prefix="projlib-shots-"))
    out.mkdir(parents=True, exist_ok=True)
    SHOTS_DIR[:] = [out]
    return out


#: explorer -> list of {"control", "ms"}: filled by the tests, reported at the end.
LATENCY = {}
SHOTS_DIR = []


@pytest.fixture(scope="session")
def latency():
    return LATENCY


def summarise(log):
    import statistics
    return [{"explorer": name, "n": len(s),
             "median_ms": round(statistics.median(x["ms"] for x in s), 1),
             "worst_ms": round(max(x["ms"] for x in s), 1)} for name, s in log.items() if s]


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    if not LATENCY:
        return
    out = SHOTS_DIR[0] if SHOTS_DIR else Path(tempfile.gettempdir())
    path = Path(os.environ.get("PROJLIB_LATENCY_JSON") or out / "projlib-latency.json")
    rows = summarise(LATENCY)
    path.write_text(json.dumps({"explorers": rows, "samples": LATENCY}, indent=1))
    tr = terminalreporter
    tr.section("explorer latency: control release to new picture (ms)")
    tr.write_line(f"{'explorer':<34}{'n':>4}{'median':>9}{'worst':>9}")
    for r in rows:
        tr.write_line(f"{r['explorer']:<34}{r['n']:>4}{r['median_ms']:>9.0f}{r['worst_ms']:>9.0f}")
    tr.write_line(f"written to {path}")
