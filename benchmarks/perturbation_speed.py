"""Cold and warm times of projlib.perturbation (the target: an answer within 2 s, cold).

Each cold call runs in a fresh process: ``import projlib`` first (not counted),
then the call, which imports sympy and derives (or reads) the series; then the
same call again (warm).  CPU time (``time.process_time``) is reported beside
the wall time because on a shared machine the wall time mostly measures the
other processes.

    .venv/bin/python benchmarks/perturbation_speed.py [--orders 2 8] [--module NAME]

``--module`` times another implementation with the same API (e.g. an old
copy, for a before/after table).
"""
import argparse
import json
import subprocess
import sys

CALLS = {
    "optimum_angle": "P.optimum_angle(0.1, 0.5, order={order}, zeta={zeta})",
    "flight_range": "P.flight_range(0.1, 0.5, 0.7, order={order}, zeta={zeta})",
    "series": "P.series(order={order}, zeta={zeta})",
}
CHILD = """
import json, time
import projlib
import importlib
c0, w0 = time.process_time(), time.perf_counter()
P = importlib.import_module({module!r})
{call}
c1, w1 = time.process_time(), time.perf_counter()
{call}
w2 = time.perf_counter()
print(json.dumps({{"cpu": c1 - c0, "wall": w1 - w0, "warm": w2 - w1}}))
"""


def measure(module, call):
    code = CHILD.format(module=module, call=call)
    done = subprocess.run([sys.executable, "-W", "error", "-c", code], capture_output=True,
                          text=True, timeout=900, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--orders", type=int, nargs="+", default=list(range(2, 9)))
    parser.add_argument("--zetas", type=float, nargs="+", default=[0.0, -0.3])
    parser.add_argument("--calls", nargs="+", default=list(CALLS))
    parser.add_argument("--module", default="projlib.paper.perturbation")
    args = parser.parse_args(argv)
    print(f"{args.module}: first call in a fresh process (after import projlib), CPU s / wall s;"
          " then the warm call, microseconds")
    for name in args.calls:
        for zeta in args.zetas:
            cells = []
            for order in args.orders:
                r = measure(args.module, CALLS[name].format(order=order, zeta=zeta))
                cells.append(f"{order}: {r['cpu']:5.2f}/{r['wall']:5.2f} {r['warm'] * 1e6:6.0f}us")
            print(f"{name:13s} zeta={zeta:5g} | " + " | ".join(cells), flush=True)


if __name__ == "__main__":
    main()
