"""Speed of the explorers and of ``python -m projlib figures``, printed as a table.

For each explorer the update function is called over ~20 states (its first
control swept from minimum to maximum, the others at their defaults), after
one warm-up call at the defaults (which fills the explorers' caches and, for
the perturbation explorer, derives its series with sympy).  Reported: the
median time of the update alone (the physics and the drawing commands; the
target is <= 100 ms) and of the update plus rendering the PNG the explorer
displays.  Then the wall time of ``python -m projlib figures --out <tmp>``
(target <= 15 s).

With ``--levers``, each explorer's update plus PNG is also timed with one latency lever
undone at a time (the explorers' caches emptied before each call; zlib level 6 instead of 1)
and the way a student would draw the same picture (a new figure each call, saved as
``%matplotlib inline`` does: ``bbox_inches="tight"``, default PNG compression).

Run: ``.venv/bin/python benchmarks/widgets_bench.py [--calls 20] [--no-figures] [--levers]``
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("MPLBACKEND", "Agg")

UPDATE_TARGET_MS = 100.0
FIGURES_TARGET_S = 15.0


def sweep(control, n):
    """n values of a control from its minimum to its maximum (on its step grid)."""
    if control.kind == "toggle":
        return [control.options[k % len(control.options)] for k in range(n)]
    values = []
    for k in range(n):
        x = control.min + (control.max - control.min) * k / (n - 1)
        if control.step:
            x = control.min + round((x - control.min) / control.step) * control.step
        values.append(int(round(x)) if control.kind == "int" else round(x, 10))
    return values


def bench_explorers(calls):
    from projlib import widgets as W
    rows = []
    for name, update in W.UPDATES.items():
        controls = W.CONTROLS[name]
        default = {c.name: c.default for c in controls}
        fig = W.new_figure(name)
        t0 = time.perf_counter()
        update(fig, **default)
        first = time.perf_counter() - t0
        first_control = controls[0]
        states = [{**default, first_control.name: v} for v in sweep(first_control, calls)]
        upd, full = [], []
        for st in states:
            t0 = time.perf_counter()
            update(fig, **st)
            t1 = time.perf_counter()
            W.render_png(fig)
            t2 = time.perf_counter()
            upd.append(t1 - t0)
            full.append(t2 - t0)
        rows.append((name, first_control.name, first, statistics.median(upd), max(upd),
                     statistics.median(full)))
    return rows


def _clear_caches(W):
    from projlib.course import curves
    curves.cache_clear()
    for name in dir(W):
        f = getattr(W, name)
        if callable(f) and hasattr(f, "cache_clear") and name.startswith("_"):
            f.cache_clear()


def bench_levers(calls):
    """Median ms of update + PNG per explorer: all levers, each one undone, the baseline."""
    import io

    from matplotlib.figure import Figure

    from projlib import widgets as W

    def student(name, st):
        fig = Figure(figsize=W.SPECS[name].figsize)
        W.SPECS[name].update(fig, **st)
        fig.savefig(io.BytesIO(), format="png", dpi=W.WIDGET_DPI, bbox_inches="tight")

    rows = []
    for name, spec in W.SPECS.items():
        default = {c.name: c.default for c in spec.controls}
        states = [{**default, spec.controls[0].name: v} for v in sweep(spec.controls[0], calls)]
        fig = W.new_figure(name)
        spec.update(fig, **default)
        variants = {
            "all levers": lambda st, spec=spec, fig=fig: W.render_png(spec.update(fig, **st) and fig),
            "no caches": lambda st, spec=spec, fig=fig: (_clear_caches(W), W.render_png(spec.update(fig, **st) and fig)),
            "zlib 6": lambda st, spec=spec, fig=fig: W.render_png(spec.update(fig, **st) and fig, compress_level=6),
            "student": lambda st, name=name: student(name, st),
        }
        out = {}
        for label, run in variants.items():
            times = []
            for st in states:
                t0 = time.perf_counter()
                run(st)
                times.append(1e3 * (time.perf_counter() - t0))
            out[label] = statistics.median(times)
        rows.append((name, out))
    return rows


def bench_figures():
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "projlib", "figures", "--out", tmp],
                              capture_output=True, text=True)
        wall = time.perf_counter() - t0
        if proc.returncode != 0:
            raise SystemExit(f"projlib figures failed:\n{proc.stderr}")
        files = len(os.listdir(tmp))
    return wall, files


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=20, help="update calls per explorer")
    parser.add_argument("--levers", action="store_true",
                        help="also time each latency lever undone, and the student's way")
    parser.add_argument("--no-figures", action="store_true",
                        help="skip timing python -m projlib figures")
    args = parser.parse_args(argv)
    print(f"machine: {os.cpu_count()} cores, load average "
          f"{', '.join(f'{x:.2f}' for x in os.getloadavg())}")
    rows = bench_explorers(args.calls)
    print()
    print(f"{'explorer':13s} {'swept':10s} {'first call':>11s} {'update median':>14s} "
          f"{'update max':>11s} {'+ render PNG':>13s}  target")
    ok = True
    for name, swept, first, med, worst, full in rows:
        good = med * 1e3 <= UPDATE_TARGET_MS
        ok &= good
        print(f"{name:13s} {swept:10s} {first * 1e3:9.0f} ms {med * 1e3:11.1f} ms "
              f"{worst * 1e3:8.1f} ms {full * 1e3:10.1f} ms  "
              f"{'ok' if good else 'SLOW'} (<= {UPDATE_TARGET_MS:.0f} ms)")
    if args.levers:
        rows = bench_levers(args.calls)
        labels = list(rows[0][1])
        print()
        print("update + PNG, median ms: " + ", ".join(labels))
        print(f"{'explorer':13s}" + "".join(f"{x:>13s}" for x in labels) + f"{'student/ours':>14s}")
        for name, out in rows:
            print(f"{name:13s}" + "".join(f"{out[x]:13.0f}" for x in labels)
                  + f"{out['student'] / out['all levers']:13.1f}x")
    if not args.no_figures:
        wall, files = bench_figures()
        good = wall <= FIGURES_TARGET_S
        ok &= good
        print()
        print(f"python -m projlib figures --out <tmp>: {wall:.1f} s wall, {files} files  "
              f"{'ok' if good else 'SLOW'} (<= {FIGURES_TARGET_S:.0f} s)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
