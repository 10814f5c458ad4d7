"""Reference optima for the benchmark cases, at the tightest tolerances.

Independent of projlib's algorithms (projlib is used for nothing here but the
model classes) and of the baselines' code:

* Range: scipy DOP853 at rtol = 2.3e-14 (scipy's floor is 100 eps = 2.2e-14),
  atol = 1e-18, on (x, y, u, v) of Eq. 4 (quadratic), Eq. 9 (linearized) or
  the vacuum equations, launch velocity (gamma + cos psi, sin psi).  The
  landing time is located by a terminal event on y = zeta, direction -1
  (scipy: brentq on the dense output to 4 eps), then refined: the flight is
  integrated again from 0 to exactly that time (so the final state comes
  from a step, not from the interpolant) and one Newton step on
  y(T) = zeta moves T to the crossing, x by u dT.  At t = 0 the landing
  event returns the sign the flight has just after launch (see
  baselines.py for why an exact 0 there is a trap).
* Optimum: a coarse scan of the range over psi in [0, pi/2] (33 angles)
  picks the basin of the global maximum; the optimum is then the root of the
  sixth-order central difference
      L'(psi) ~ [-L(-3h) + 9L(-2h) - 45L(-h) + 45L(h) - 9L(2h) + L(3h)] / (60h)
  found by brentq to xtol 1e-15, for h = 0.01 and h = 0.005, and
  Richardson-extrapolated: psi = psi(h/2) + (psi(h/2) - psi(h))/63 (the
  root's truncation error goes as h^6: measured, it falls 64-fold per
  halving, ~1e-10 rad at h = 0.01).  The integration noise of L (~5e-14,
  measured) gives ~1.8 * 5e-14/h ~ 2e-11 in L', i.e. ~1e-11 rad in the
  angle at h = 0.005: the error estimate is |psi(h/2) - psi(h)|/63 + 1e-11.
  Maximising L directly would only find the angle to about
  sqrt(precision of L) ~ 1e-7 rad: a flat maximum.
* Where a case matches an entry of the committed high-precision mpmath
  reference (tests/reference/reference_values.json: same model, parameters,
  zeta and gamma), that value is used instead, and the difference to this
  route is kept as a check of it.

Results are cached in benchmarks/results/reference.json (keyed by case name
and parameters), so repeat runs are quick.

Run alone: ``.venv/bin/python benchmarks/reference.py [--force]``.
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import projlib as pl

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
RESULTS = os.path.join(HERE, "results")
CACHE = os.path.join(RESULTS, "reference.json")
MPMATH_JSON = os.path.join(ROOT, "tests", "reference", "reference_values.json")
#: Bump when the route changes: cached values of an older version are recomputed.
VERSION = 2

RTOL, ATOL = 2.3e-14, 1e-18
T_MAX = 200.0
H_COARSE, H_FINE = 0.01, 0.005
NOISE_FLOOR = 1e-11
SCAN = 33
HALF_PI = 0.5 * math.pi
_FD6 = ((-3, -1.0), (-2, 9.0), (-1, -45.0), (1, 45.0), (2, -9.0), (3, 1.0))


def model_spec(model):
    """(class name, params dict) of a projlib model, as in the mpmath JSON."""
    if isinstance(model, pl.QuadraticAero):
        return "QuadraticAero", {"eps_d": float(model.eps_d), "eps_l": float(model.eps_l)}
    if isinstance(model, pl.LinearAero):
        return "LinearAero", {"alpha": float(model.alpha), "beta": float(model.beta)}
    if isinstance(model, pl.Vacuum):
        return "Vacuum", {}
    raise TypeError(f"unknown model {model!r}")


def _rhs(model):
    name, p = model_spec(model)
    if name == "QuadraticAero":
        cd, cl = p["eps_d"], p["eps_l"]

        def rhs(t, s):
            u, v = s[2], s[3]
            q = math.hypot(u, v)
            return [u, v, -cd * q * u - cl * q * v, -cd * q * v + cl * q * u - 1.0]
    elif name == "LinearAero":
        a, b = p["alpha"], p["beta"]

        def rhs(t, s):
            u, v = s[2], s[3]
            return [u, v, -a * u - b * v, -a * v + b * u - 1.0]
    else:
        def rhs(t, s):
            return [s[2], s[3], 0.0, -1.0]
    return rhs


def _landing_event(zeta):
    start = 1.0 if zeta == 0.0 else -zeta

    def event(t, s):
        return s[1] - zeta if t > 0.0 else start
    event.terminal = True
    event.direction = -1
    return event


def ref_range(model, psi, zeta=0.0, gamma=0.0, refine=True):
    """Range at projection angle psi (tightest DOP853); None if it never lands."""
    rhs = _rhs(model)
    s0 = [0.0, 0.0, gamma + math.cos(psi), math.sin(psi)]
    opts = {"method": "DOP853", "rtol": RTOL, "atol": ATOL}
    events = [_landing_event(zeta)]
    if zeta > 0.0:
        def past(t, s):
            return s[1] - (zeta - 1.0)
        past.terminal = True
        past.direction = -1
        events.append(past)
    sol = solve_ivp(rhs, (0.0, T_MAX), s0, events=events, **opts)
    if len(sol.t_events[0]) == 0:
        return None
    T = float(sol.t_events[0][0])
    if not refine or T == 0.0:
        return float(sol.y_events[0][0][0])
    end = solve_ivp(rhs, (0.0, T), s0, **opts)
    x, y, u, v = end.y[:, -1]
    dT = -(y - zeta) / v
    return float(x + u * dT)


def _slope(model, zeta, gamma, h):
    def d(psi):
        acc = 0.0
        for k, c in _FD6:
            r = ref_range(model, psi + k * h, zeta, gamma)
            if r is None:
                raise ValueError(f"no landing at psi = {psi + k * h}")
            acc += c * r
        return acc / (60.0 * h)
    return d


def ref_optimum(model, zeta=0.0, gamma=0.0):
    """psi, theta, range and error estimate by the route of the module docstring."""
    psis = np.linspace(0.0, HALF_PI, SCAN)
    rng = [ref_range(model, p, zeta, gamma, refine=False) for p in psis]
    rng = np.array([-np.inf if r is None else r for r in rng])
    k = int(np.argmax(rng))
    if k in (0, SCAN - 1):
        raise ValueError("the reference scan found the maximum at a boundary")
    a, b = psis[k - 1], psis[k + 1]
    roots = [brentq(_slope(model, zeta, gamma, h), a, b, xtol=1e-15, rtol=8.9e-16,
                    maxiter=200) for h in (H_COARSE, H_FINE)]
    psi = roots[1] + (roots[1] - roots[0]) / 63.0

    def ground(p):
        return math.atan2(math.sin(p), gamma + math.cos(p))
    theta = ground(psi)
    return {"psi": psi, "theta": theta, "range": ref_range(model, psi, zeta, gamma),
            "psi_h": {str(H_COARSE): roots[0], str(H_FINE): roots[1]},
            "error_estimate": abs(ground(roots[1]) - ground(roots[0])) / 63.0 + NOISE_FLOOR}


def mpmath_entries(path=MPMATH_JSON):
    """{(model, params, zeta, gamma): {quantity: float}} from the committed mpmath JSON."""
    try:
        with open(path) as fh:
            data = json.load(fh)
    except OSError:
        return {}
    out = {}
    for e in data.get("entries", []):
        if e.get("kind") != "optimum":
            continue
        key = (e["model"], tuple(sorted((k, float(v)) for k, v in e["params"].items())),
               float(e["zeta"]), float(e["gamma"]))
        out.setdefault(key, {"case": e["case"]})[e["quantity"]] = float(e["value"])
        out[key][e["quantity"] + "_error"] = float(e["error"])
    return out


def case_key(case):
    name, params = model_spec(case["model"])
    return {"model": name, "params": params, "zeta": float(case["zeta"]),
            "gamma": float(case["gamma"]), "version": VERSION}


def _load_cache():
    try:
        with open(CACHE) as fh:
            return json.load(fh)
    except (OSError, ValueError):
        return {}


def references(cases, force=False, log=print):
    """{case name: reference dict}; computes what the cache lacks, saves the cache."""
    cache = {} if force else _load_cache()
    mp = mpmath_entries()
    changed = False
    out = {}
    for case in cases:
        key = case_key(case)
        hit = cache.get(case["name"])
        if hit is not None and hit.get("key") == key:
            out[case["name"]] = hit
            continue
        log(f"  reference for {case['name']} ...", end=" ", flush=True)
        t0 = time.perf_counter()
        own = ref_optimum(case["model"], case["zeta"], case["gamma"])
        entry = {"key": key, "own_route": own, "seconds": round(time.perf_counter() - t0, 2)}
        mkey = (key["model"], tuple(sorted(key["params"].items())), key["zeta"], key["gamma"])
        m = mp.get(mkey)
        if m is not None and "optimum_theta" in m:
            psi = m.get("optimum_psi", m["optimum_theta"])
            entry.update(source=f"mpmath ({os.path.relpath(MPMATH_JSON, ROOT)}: {m['case']})",
                         theta=m["optimum_theta"], psi=psi,
                         error_estimate=m["optimum_theta_error"],
                         own_minus_mpmath_theta=own["theta"] - m["optimum_theta"])
        else:
            entry.update(source="DOP853 rtol 2.3e-14 atol 1e-18, brentq on 6th-order "
                                "central differences, Richardson h = 0.01/0.005",
                         theta=own["theta"], psi=own["psi"],
                         error_estimate=own["error_estimate"])
        out[case["name"]] = cache[case["name"]] = entry
        changed = True
        log(f"{entry['seconds']:.1f} s")
    if changed:
        os.makedirs(RESULTS, exist_ok=True)
        with open(CACHE, "w") as fh:
            json.dump(cache, fh, indent=1, sort_keys=True)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description="compute / show the benchmark references")
    parser.add_argument("--force", action="store_true", help="recompute, ignore the cache")
    args = parser.parse_args(argv)
    sys.path.insert(0, HERE)
    from cases import CASES
    refs = references(CASES, force=args.force)
    for c in CASES:
        r = refs[c["name"]]
        extra = ""
        if "own_minus_mpmath_theta" in r:
            extra = f"  own route - mpmath = {r['own_minus_mpmath_theta']:+.1e} rad"
        print(f"{c['name']:24s} theta = {r['theta']:.15f} rad  +- {r['error_estimate']:.0e}"
              f"  ({r['source'][:6]}){extra}")


if __name__ == "__main__":
    main()
