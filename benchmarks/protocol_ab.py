"""A/B timing of two projlib trees on the integrated built-in models.

Usage: python benchmarks/protocol_ab.py BEFORE_DIR AFTER_DIR [ROUNDS]

Each round runs one worker process per tree (alternating which goes first);
a worker times every case CALLS times.  Printed: the median per call of each
tree over all rounds, and the ratio after/before.
"""
import json
import os
import statistics
import subprocess
import sys

CASES = {
    "optimum Q(0.5, 0.1)": "pl.optimum_angle(pl.QuadraticAero(0.5, 0.1))",
    "optimum Q(0.5, 0.1) zeta=-0.3": "pl.optimum_angle(pl.QuadraticAero(0.5, 0.1), -0.3)",
    "optimum Wind(0.5, wind=0.2)": "pl.optimum_angle(pl.Wind(0.5, wind=0.2))",
    "optimum Q(1.0, 0.3)": "pl.optimum_angle(pl.QuadraticAero(1.0, 0.3))",
    "optimum Q(0.3, 0.8) (global)": "pl.optimum_angle(pl.QuadraticAero(0.3, 0.8))",
    "looping flight Q(0.05, 1.5)": "pl.flight_range(pl.QuadraticAero(0.05, 1.5), 0.1, -0.5)",
    "flight_range Q(0.5, 0.1)": "pl.flight_range(pl.QuadraticAero(0.5, 0.1), 0.7)",
    "trajectory Q(0.5, 0.1)": "pl.trajectory(pl.QuadraticAero(0.5, 0.1), 0.7)",
}
CALLS = 5

WORKER = """
import json, sys, time
import projlib as pl
CALLS = int(sys.argv[2])
cases = json.loads(sys.argv[1])
out = {}
for name, expr in cases.items():
    eval(expr)                                   # warm up
    times = []
    for _ in range(CALLS):
        t0 = time.perf_counter()
        eval(expr)
        times.append(time.perf_counter() - t0)
    out[name] = times
print(json.dumps(out))
"""


def run(tree):
    env = dict(os.environ, PYTHONPATH=tree)
    res = subprocess.run([sys.executable, "-c", WORKER, json.dumps(CASES), str(CALLS)], env=env,
                         capture_output=True, text=True, check=True)
    return json.loads(res.stdout)


def main():
    before, after = sys.argv[1], sys.argv[2]
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    samples = {tree: {name: [] for name in CASES} for tree in (before, after)}
    for k in range(rounds):
        for tree in ((before, after) if k % 2 == 0 else (after, before)):
            for name, times in run(tree).items():
                samples[tree][name].extend(times)
    print(f"{'case':34s} {'before ms':>10s} {'after ms':>10s} {'ratio':>7s}  (median of "
          f"{rounds * CALLS} calls)")
    for name in CASES:
        b = statistics.median(samples[before][name]) * 1e3
        a = statistics.median(samples[after][name]) * 1e3
        print(f"{name:34s} {b:10.3f} {a:10.3f} {a / b:7.3f}")


if __name__ == "__main__":
    main()
