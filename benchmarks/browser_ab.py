"""Explorers of two or more projlib trees side by side in JupyterLab + headless chromium.

    python benchmarks/browser_ab.py [--rounds N] [--explorers 02,05,06] NAME=DIR NAME=DIR ...

Each DIR holds a ``projlib/`` (a checkout, or a copy of one with a change to measure).  One
JupyterLab per tree, its kernel importing that tree's projlib, one notebook with the chosen
explorers and the browser suite's ``interact`` + pyplot baseline (tests/browser/test_lessons.py).
The trees take turns round by round (order rotated), each round moving every control of every
explorer and of the baseline once, as the browser suite does (tests/browser/pages.py: release
to the final picture; round k makes the suite's move number k mod MOVES).  So a shared
machine's load falls on all trees alike.

Prints, per tree and explorer: moves, median and noise (2 standard errors of the median), mean
and its standard error, each one's factor over the same tree's baseline, the final picture's
time in the kernel and the rest (medians), and the mean number of pictures after a release;
``--out`` writes every sample as JSON.  Fails on no duration.
"""
import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.browser import pages
from tests.browser.conftest import TOKEN, Server, _noise, chromium, free_port, lab_argv
from tests.browser.test_lessons import BASELINE, MOVES

#: Lesson number -> the cell that shows its explorer.
EXPLORERS = {"01": "W.vacuum_explorer()", "02": "W.drag_explorer()", "03": "W.lift_explorer()",
             "04": "W.combined_explorer()", "05": "W.perturbation_explorer()",
             "06": "W.runup_explorer()", "07": "sw.sports_explorer()"}
SETUP = "from projlib import widgets as W\nfrom projlib.course import sports_widgets as sw\n"


def notebook(explorers):
    import nbformat
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(SETUP + EXPLORERS[k]) for k in explorers] + [
        nbformat.v4.new_code_cell(BASELINE)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    return nb


def start_lab(name, tree, explorers, base):
    import nbformat
    home, nbdir = base / name / "home", base / name / "notebooks"
    tracker = home / ".jupyter/lab/user-settings/@jupyterlab/notebook-extension"
    tracker.mkdir(parents=True)
    (tracker / "tracker.jupyterlab-settings").write_text('{"windowingMode": "none"}')
    nbdir.mkdir(parents=True)
    nbformat.write(notebook(explorers), nbdir / "ab.ipynb")
    port = free_port()
    log = open(base / f"{name}.log", "w")
    return Server(lab_argv(port, nbdir), port, home, f"/api/status?token={TOKEN}", log,
                  extra_env={"PYTHONPATH": str(tree)})


def targets(page, explorers):
    """(label, scope locator, picture selector) of each explorer and of the baseline."""
    found = page.locator(f"{pages.NB} {pages.EXPLORER}")
    out = [(k, found.nth(i), pages.PICTURE) for i, k in enumerate(explorers)]
    box = page.locator(f"{pages.NB} .widget-interact").first
    return out + [("baseline", box, pages.OUTPUT_PICTURE)]


def _disabled(scope, index):
    return scope.locator(".widget-slider").nth(index).locator("[disabled]").count() > 0


def one_round(page, explorers, step, log):
    for label, scope, selector in targets(page, explorers):
        for kind, index, control in pages.controls(scope):
            if kind == "slider" and _disabled(scope, index):   # 07's spin, for some sports
                continue
            ms = pages.move(page, scope, kind, index, step, selector=selector)
            if ms is None:
                print(f"  {label}: no picture after moving {control!r}", flush=True)
                continue
            sample = {"control": control, "ms": round(ms, 1), **pages.LAST_MOVE}
            if label != "baseline":
                sample.update(pages.kernel_timings(scope))
            log.setdefault(label, []).append(sample)


def table(results):
    """Per tree and explorer: median (a mix of moves with one picture after the release and
    moves that first finish a stale one, so it jumps between the two), mean and its standard
    error, and each one's factor over the same tree's baseline."""
    print(f"{'tree':<12}{'explorer':<10}{'n':>4}{'median':>8}{'noise':>7}{'x base':>8}"
          f"{'mean':>7}{'se':>5}{'x base':>8}{'kernel':>8}{'rest':>7}{'after':>6}")
    for name, log in results.items():
        base = [s["ms"] for s in log["baseline"]]
        for label, samples in log.items():
            ms = [s["ms"] for s in samples]
            med, mean = statistics.median(ms), statistics.fmean(ms)
            se = statistics.stdev(ms) / len(ms) ** 0.5 if len(ms) > 1 else float("nan")
            split = [s for s in samples if "kernel_ms" in s]
            kernel = statistics.median(s["kernel_ms"] for s in split) if split else float("nan")
            rest = statistics.median(s["ms"] - s["kernel_ms"] for s in split) if split else \
                float("nan")
            after = statistics.fmean(s.get("after_release", 0) for s in samples)
            print(f"{name:<12}{label:<10}{len(ms):>4}{med:>8.0f}{_noise(ms):>7.0f}"
                  f"{_ratio(statistics.median(base), med):>8.2f}{mean:>7.0f}{se:>5.0f}"
                  f"{_ratio(statistics.fmean(base), mean):>8.2f}{kernel:>8.0f}{rest:>7.0f}"
                  f"{after:>6.2f}")


def _ratio(base, ms):
    return base / ms if ms else float("inf")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trees", nargs="+", help="NAME=DIR (DIR holds projlib/)")
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--explorers", default="02,05,06")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    trees = dict(t.split("=", 1) for t in args.trees)
    explorers = args.explorers.split(",")
    base = Path(tempfile.mkdtemp(prefix="projlib-ab-"))
    labs, tabs, results = {}, {}, {name: {} for name in trees}
    try:
        for name, tree in trees.items():
            labs[name] = start_lab(name, Path(tree).resolve(), explorers, base)
        with chromium("projlib-ab-chromium-") as ctx:
            for name, lab in labs.items():
                tabs[name] = ctx.new_page()
                pages.open_notebook(tabs[name], lab.port, TOKEN, "ab")
                pages.run_all(tabs[name])
            names = list(trees)
            for r in range(args.rounds):
                order = names[r % len(names):] + names[:r % len(names)]
                for name in order:
                    tabs[name].bring_to_front()
                    time.sleep(0.5)
                    one_round(tabs[name], explorers, r % MOVES, results[name])
                print(f"round {r + 1}/{args.rounds} done, load {os.getloadavg()[0]:.1f}",
                      flush=True)
    finally:
        for lab in labs.values():
            lab.stop()
    table(results)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    if args.out:
        args.out.write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
