"""Fixtures of the browser suite: a JupyterLab (and a Voilà) server over a copy of notebooks/,
headless Debian chromium driven by playwright, the screenshot directory and the latency log.

Every server is started here and stopped here by its PID.  Without chromium or playwright the
suite is skipped with a one-line reason, except under CI (``CI`` set), where that fails.
"""
import contextlib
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

    def __init__(self, argv, port, home, ready_path, log, extra_env=None):
        self.port, self.log = port, log
        settings = Path(home) / ".jupyter" / "lab" / "user-settings"
        # the kernels import this tree's projlib (not an installed copy of another checkout)
        path = os.pathsep.join([str(ROOT)] + [p for p in [os.environ.get("PYTHONPATH")] if p])
        env = dict(os.environ, HOME=str(home), MPLBACKEND="Agg", PYTHONUNBUFFERED="1",
                   JUPYTERLAB_SETTINGS_DIR=str(settings), PYTHONPATH=path,
                   JUPYTER_CONFIG_PATH=os.pathsep.join(      # as make lab
                       [str(ROOT / "jupyter" / "student"), str(ROOT / "jupyter" / "server")]),
                   PROJLIB_EXPLORER_TIMINGS="1")  # the explorers say how long a picture took
        for name in ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR"):
            env.pop(name, None)
        env.update(extra_env or {})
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

    def wait_quiet(self, quiet=1.5, timeout=120):
        """Wait until the server and its kernels (its descendants) have used no CPU for
        ``quiet`` seconds: a pre-heated kernel has run its notebook."""
        def ticks():
            stats = {}
            for stat in Path("/proc").glob("[0-9]*/stat"):
                try:
                    fields = stat.read_text().rsplit(")", 1)[1].split()
                except OSError:
                    continue
                stats[int(stat.parent.name)] = (int(fields[1]), int(fields[11]) + int(fields[12]))
            mine, grew = {self.proc.pid}, True
            while grew:                       # the server and its descendants (the kernels)
                new = {pid for pid, (ppid, _) in stats.items() if ppid in mine} - mine
                mine |= new
                grew = bool(new)
            return sum(stats[p][1] for p in mine if p in stats)
        deadline, last, since = time.monotonic() + timeout, ticks(), time.monotonic()
        while time.monotonic() < deadline:
            time.sleep(0.25)
            now = ticks()
            if now != last:
                last, since = now, time.monotonic()
            elif time.monotonic() - since >= quiet:
                return
        raise TimeoutError(f"server {self.proc.pid} still busy after {timeout} s")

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


#: Voilà's configuration and the course's template (jupyter/present/), as ``make present``.
PRESENT_ENV = {"JUPYTER_CONFIG_PATH": os.pathsep.join(
    [str(ROOT / "jupyter" / "present"), str(ROOT / "jupyter" / "student"),
     str(ROOT / "jupyter" / "server")]),
    "JUPYTER_PATH": str(ROOT / "jupyter" / "present")}


@pytest.fixture(scope="session")
def course(workdir):
    """The course tree that ``make present`` serves (the root of the Voilà servers): built by
    projlib.course.present, its Markdown pages (course map, errata) as notebooks."""
    from projlib.course import present
    return present.build(workdir[1].parent / "course", ROOT)


def voila_argv(port, root, preheat=()):
    """``make present``'s command (its NB pre-heated: ``preheat``), on ``port``.  With
    ``preheat`` the pool is refilled at once (``make present`` waits 10 s, jupyter/present/),
    so that each measured load finds a kernel that has run the lesson."""
    pools = {f"notebooks/{nb}.ipynb": {"pool_size": 1} for nb in preheat}
    pools["default"] = {"pool_size": 0}
    return [_bin("voila"), "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1",
            f"--Voila.root_dir={root}", "--show_tracebacks=True",
            f"--VoilaKernelManager.kernel_pools_config={json.dumps(pools)}"] + (
        ["--VoilaKernelManager.fill_delay=0"] if preheat else [])


def start_voila(workdir, course, tmp_path_factory, name, preheat=()):
    port = free_port()
    log = open(tmp_path_factory.mktemp("logs") / f"{name}.log", "w")
    return Server(voila_argv(port, course, preheat), port, workdir[0], "/", log,
                  extra_env=PRESENT_ENV)


@pytest.fixture(scope="session")
def voila(workdir, course, tmp_path_factory):
    """Voilà as ``make present`` starts it, without a pre-heated kernel."""
    server = start_voila(workdir, course, tmp_path_factory, "voila")
    yield server
    server.stop()
    server.log.close()


def require_browser(suite):
    """Skip when chromium or playwright is missing (with the reason), but fail under CI."""
    reason = _missing_browser()
    if reason and os.environ.get("CI"):
        pytest.fail(f"{suite} under CI: {reason}", pytrace=False)
    if reason:
        pytest.skip(reason)


@contextlib.contextmanager
def chromium(prefix="projlib-chromium-"):
    """Headless Debian chromium driven by playwright: a persistent context (1400 x 1000) in a
    fresh profile, removed afterwards."""
    from playwright.sync_api import sync_playwright
    profile = tempfile.mkdtemp(prefix=prefix)
    try:
        with sync_playwright() as p:
            ctx = p.chromium.launch_persistent_context(
                profile, executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
                viewport={"width": 1400, "height": 1000})
            try:
                yield ctx
            finally:
                ctx.close()
    finally:
        shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture(scope="session")
def browser():
    require_browser("browser suite")
    with chromium() as ctx:
        yield ctx


@pytest.fixture(scope="session")
def screenshots():
    out = Path(os.environ.get("PROJLIB_SCREENSHOTS") or tempfile.mkdtemp(prefix="projlib-shots-"))
    out.mkdir(parents=True, exist_ok=True)
    SHOTS_DIR[:] = [out]
    return out


#: explorer -> list of {"control", "ms"}: filled by the tests, reported at the end.
LATENCY = {}
#: lesson -> seconds from Run All Cells to an idle kernel with every cell run (first pictures).
RUN_ALL = {}
SHOTS_DIR = []


@pytest.fixture(scope="session")
def latency():
    return LATENCY


def _noise(values):
    """About two standard errors of the median: 2 x 1.253 x 1.4826 x MAD / sqrt(n)."""
    import statistics
    med = statistics.median(values)
    mad = statistics.median(abs(v - med) for v in values)
    return 2 * 1.253 * 1.4826 * mad / len(values) ** 0.5


def latency_rows(log):
    """One row per measured explorer (kind "explorer", "drag" or "baseline")."""
    import statistics
    rows = []
    for name, s in log.items():
        if not s:
            continue
        ms = [x["ms"] for x in s]
        kind = "baseline" if name.startswith("baseline") else (
            "drag" if name.endswith(" drag") else "explorer")
        row = {"explorer": name, "kind": kind, "n": len(s),
               "median_ms": round(statistics.median(ms), 1), "worst_ms": round(max(ms), 1),
               "noise_ms": round(_noise(ms), 1)}
        split = [x for x in s if "kernel_ms" in x]
        if split:                      # the final picture's own time in the kernel, the rest
            for key in ("update_ms", "draw_ms", "encode_ms", "kernel_ms"):
                row[key] = round(statistics.median(x[key] for x in split), 1)
            row["rest_ms"] = round(statistics.median(x["ms"] - x["kernel_ms"] for x in split), 1)
            row["after_release"] = statistics.median(x["after_release"] for x in split)
        moved = [x for x in s if "to_sent_ms" in x and x["ms"] > 0]
        for key in ("to_sent_ms", "sent_to_received_ms", "received_to_shown_ms"):
            if moved:                  # the page's side of release -> picture
                row[key] = round(statistics.median(x[key] for x in moved), 1)
        rates = [x["pictures_per_s"] for x in s if "pictures_per_s" in x]
        if rates:
            row["pictures_per_s"] = min(rates)
        rows.append(row)
    return rows


summarise = latency_rows


def _speed(r, baseline):
    """What the table says of a row: no goal (benchmarks/browser_goals.py judges them)."""
    if r["kind"] == "drag":
        return f"{r.get('pictures_per_s', 0):.1f} pictures/s while dragging (min)"
    if r["kind"] == "baseline":
        return "the student's way"
    return f"{baseline / r['median_ms']:.1f}x the baseline's speed" if baseline and \
        r["median_ms"] else ""


#: Voilà page loads: {"kind", "response_s", "shown_s", "slider_s", "picture_s", ...} (seconds
#: from navigation start), filled by test_voila_present.py.
VOILA_LOADS = []
#: explorer -> (Tabs to reach its first slider, ms from ArrowRight's release to the picture)
KEYBOARD = {}


def _other_summaries(tr):
    from . import a11y
    lines = a11y.summary_lines()
    if lines:
        tr.section("accessibility: axe-core violations in the course's own output")
        for line in lines:
            tr.write_line(line)
    if KEYBOARD:
        tr.section("keyboard alone: Tab to the first slider, ArrowRight, the picture changes")
        for name, (tabs, ms) in sorted(KEYBOARD.items()):
            tr.write_line(f"{name:<34}" + ("Tab never reached a slider" if tabs is None else
                          f"{tabs} Tab(s), picture after {ms:.0f} ms" if ms is not None else
                          f"{tabs} Tab(s), NO new picture"))
    if VOILA_LOADS:
        tr.section("Voila: navigation start to ... (s)")
        tr.write_line(f"{'load':<34}{'HTML':>6}{'shown':>7}{'slider':>8}{'picture':>9}")
        for r in VOILA_LOADS:
            tr.write_line(f"{r['kind']:<34}{r['response_s']:>6.2f}{r['shown_s']:>7.2f}"
                          f"{r['slider_s']:>8.2f}{r['picture_s']:>9.2f}")


def _table(tr, intro, rows, columns):
    """Print ``intro`` and a row per explorer: columns of (heading, key, width, format)."""
    if not rows:
        return
    tr.write_line(intro)
    tr.write_line(f"{'explorer':<36}" + "".join(f"{h:>{w}}" for h, _, w, _ in columns))
    for r in rows:
        tr.write_line(f"{r['explorer']:<36}" + "".join(f"{r[k]:>{w}{f}}" for _, k, w, f in columns))


def results_path():
    """Where the run's measurements go: $PROJLIB_BROWSER_RESULTS, else build/ of the checkout."""
    return Path(os.environ.get("PROJLIB_BROWSER_RESULTS")
                or ROOT / "build" / "browser-results.json")


def _write_results():
    path = results_path()
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({
        "explorers": latency_rows(LATENCY), "samples": LATENCY, "run_all_s": RUN_ALL,
        "keyboard_ms": {k: ms for k, (_, ms) in KEYBOARD.items()}, "voila_loads": VOILA_LOADS,
        "load_average": os.getloadavg()[0], "cores": os.cpu_count()}, indent=1))
    return path


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    _other_summaries(terminalreporter)
    if not (LATENCY or VOILA_LOADS or KEYBOARD):
        return
    path = _write_results()
    rows = latency_rows(LATENCY)
    baseline = next((r["median_ms"] for r in rows if r["kind"] == "baseline"), None)
    tr = terminalreporter
    tr.section("explorer latency: control release to final picture (ms)")
    tr.write_line("measured, not judged: `make bench-browser` states the goals and the verdict; "
                  "noise = 2 standard errors of the median (from the MAD)")
    tr.write_line(f"{'explorer':<36}{'n':>4}{'median':>8}{'worst':>7}{'noise':>7}")
    for r in rows:
        tr.write_line(f"{r['explorer']:<36}{r['n']:>4}{r['median_ms']:>8.0f}"
                      f"{r['worst_ms']:>7.0f}{r['noise_ms']:>7.0f}  {_speed(r, baseline)}")
    _table(tr, "where the time goes, medians (ms): the final picture in the kernel (update: "
           "physics and drawing commands; draw: Agg; encode: PNG), and the rest of release -> "
           "picture (a picture of a value the drag passed still being drawn, the transfer, the "
           "browser showing it); pictures after the release",
           [r for r in rows if "kernel_ms" in r],
           [("update", "update_ms", 8, ".1f"), ("draw", "draw_ms", 6, ".1f"),
            ("encode", "encode_ms", 7, ".1f"), ("kernel", "kernel_ms", 7, ".1f"),
            ("rest", "rest_ms", 6, ".0f"), ("after", "after_release", 6, ".1f")])
    _table(tr, "the page's side, medians (ms, from its websocket): release -> the last value "
           "sent (ipywidgets sends the next value when the kernel has reported the last one "
           "handled), -> the final picture's message received, -> the picture decoded",
           [r for r in rows if "to_sent_ms" in r],
           [("to sent", "to_sent_ms", 8, ".1f"), ("to received", "sent_to_received_ms", 12, ".1f"),
            ("to shown", "received_to_shown_ms", 9, ".1f")])
    if RUN_ALL:
        tr.write_line("Run All Cells to every cell run, every explorer's first picture drawn (s): "
                      + ", ".join(f"{k[:2]} {v:.1f}" for k, v in sorted(RUN_ALL.items())))
    tr.write_line(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; "
                  f"written to {path}")
