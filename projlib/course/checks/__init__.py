"""Feedback for the exercises: ``check("02.3", answer)`` prints ✓ or a hint.

A hint names the likely mistake -- degrees where radians are expected, a sign
error, a factor of 2 or g, right in vacuum but not with drag, the optimum of the
wrong model, a grid too coarse, the wrong shape or type -- and never shows the
expected value.  Expected values are computed by projlib when ``check`` runs;
none is stored here.

>>> import math
>>> check("01.1", 45.0)
✗ 01.1: that is the level-ground optimum (zeta = 0); pass the landing height zeta = -0.3
False
>>> check("01.1", pl.optimum_angle(pl.Vacuum(), zeta=-0.3).theta_deg)
✓ 01.1: correct
True
"""
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

import projlib as pl
from projlib import formulas, runup, sports

__all__ = ["CHECKS", "check", "feedback"]

#: g in m/s^2: a dimensional formula is off by this factor (or by its inverse).
_G_SI = 9.81
_G_REL = 0.01            # 9.80665 and 9.8 count as "g" too

_NOT_DONE = "not done yet: replace `raise NotImplementedError()` with your code"


# --------------------------------------------------------------------------- helpers
def _close(a, e, atol, rtol):
    a, e = np.asarray(a, dtype=float), np.asarray(e, dtype=float)
    if a.shape != e.shape:
        return False
    both_nan = np.isnan(a) & np.isnan(e)
    with np.errstate(invalid="ignore"):
        ok = np.abs(a - e) <= atol + rtol * np.abs(e)
    return bool(np.all(ok | both_nan))


def _ratio_close(a, e, factor, rel):
    """Whether a = factor * e elementwise, within a relative tolerance (e nonzero)."""
    a, e = np.asarray(a, dtype=float), np.asarray(e, dtype=float)
    if a.shape != e.shape or not np.all(np.isfinite(a)) or np.any(np.abs(e) < 1e-12):
        return False
    return bool(np.all(np.abs(a / e / factor - 1.0) <= rel))


def _as_number(answer):
    """(float, None) or (None, hint) for an answer that should be one real number."""
    if isinstance(answer, (bool, np.bool_)):
        return None, f"expected a number, got a bool ({answer!r})"
    if answer is None:
        return None, "expected a number, got None: did the cell assign the variable (not just print it)?"
    if isinstance(answer, str):
        return None, "expected a number, got a string: do not format it, assign the float itself"
    if callable(answer):
        return None, "expected a number, got a function: call it and pass the result"
    if isinstance(answer, complex) or np.iscomplexobj(answer):
        return None, "expected a real number, got a complex one: a square root of a negative number?"
    if isinstance(answer, (list, tuple, np.ndarray)):
        arr = np.asarray(answer)
        if arr.size != 1:
            return None, (f"expected one number, got {type(answer).__name__} of shape {arr.shape}:"
                          " pick the single value asked for")
        answer = arr.reshape(()).item()
    try:
        value = float(answer)
    except (TypeError, ValueError):
        return None, f"expected a number, got {type(answer).__name__}"
    if math.isnan(value):
        return None, "your answer is NaN: look for 0/0, sqrt or arccos of an out-of-range value"
    if math.isinf(value):
        return None, "your answer is infinite: look for a division by zero"
    return value, None


def _generic_hint(answer, expected, unit, atol, rtol):
    """Hints that fit every numerical answer: units, sign, factor 2 or g."""
    deg = 180.0 / math.pi
    if unit == "rad" and _close(answer, np.asarray(expected) * deg, atol * deg, rtol):
        return "these look like degrees; radians are expected (use math.radians or .theta)"
    if unit == "deg" and _close(answer, np.asarray(expected) / deg, atol / deg, rtol):
        return "these look like radians; degrees are expected (use math.degrees or .theta_deg)"
    if unit == "rad" and _close(answer, math.pi / 2 - np.asarray(expected), atol, rtol):
        return "this is the complement (90 deg minus the angle): measure the angle from the horizontal"
    if unit == "deg" and _close(answer, 90.0 - np.asarray(expected), atol, rtol):
        return "this is the complement (90 deg minus the angle): measure the angle from the horizontal"
    if np.any(np.abs(np.asarray(expected)) > 1e-12):
        if _close(answer, -np.asarray(expected), atol, rtol):
            return "the sign is wrong: check the direction (up/down, forward/back) of each term"
        for f, text in ((2.0, "twice"), (0.5, "half")):
            if _ratio_close(answer, expected, f, max(rtol, 1e-6)):
                return f"off by a factor of 2 (yours is {text} what it should be)"
        for f in (_G_SI, 1.0 / _G_SI):
            if _ratio_close(answer, expected, f, _G_REL):
                return ("off by a factor of g: in the paper's dimensionless units g = 1 "
                        "(lengths in q_i^2/g, times in q_i/g)")
    return None


@dataclass(frozen=True)
class Check:
    """One exercise's check.

    kind : "number" (answer is a float), "function" (answer is called at the
    ``probes``), "figure" (a matplotlib Figure, judged by ``judge``) or
    "choice" (answer compared for equality).
    expected : callable returning the expected value (number), or for a
    function check the reference function; evaluated at check time.
    mistakes : callable returning [(wrong value or function, hint), ...].
    near : (tolerance, hint): an answer within this tolerance but not within
    atol/rtol gets the hint (e.g. "grid too coarse").
    """

    title: str
    kind: str
    expected: Callable
    unit: str = None
    atol: float = 1e-9
    rtol: float = 1e-9
    probes: tuple = ()
    mistakes: Callable = None
    near: tuple = None
    fallback: str = "not yet: check your derivation against the lesson"
    judge: Callable = None
    labels: tuple = field(default=())
    where_wrong: Callable = None


# ---------------------------------------------------------------------- the verdicts
def _mistake_hint(candidates, value, atol, rtol):
    for wrong, hint in candidates:
        if wrong is not None and _close(value, wrong, atol, rtol):
            return hint
    return None


def _call_all(func, probes):
    """Student's function at every probe: (values, first error) or (None, hint).

    A probe at which the function raises gives NaN (and its error is reported
    unless a known mistake explains the whole pattern).
    """
    values, error = [], None
    for args in probes:
        try:
            r = func(*args)
        except NotImplementedError:
            return None, _NOT_DONE
        except Exception as exc:  # noqa: BLE001 (the student's bug, reported, not raised)
            error = error or f"your function raised {type(exc).__name__} at {_args(args)}: {exc}"
            values.append(None)
            continue
        if isinstance(r, (bool, np.bool_)) or r is None or isinstance(r, str):
            return None, f"your function returned {type(r).__name__}; it should return numbers"
        if np.iscomplexobj(r):
            return None, "your function returned complex numbers: return real numbers (x, y)"
        try:
            values.append(np.asarray(r, dtype=float))
        except (TypeError, ValueError):
            return None, f"your function returned {type(r).__name__}; it should return numbers"
    return values, error


def _at_probes(func, probes):
    out = []
    for args in probes:
        try:
            out.append(np.asarray(func(*args), dtype=float))
        except Exception:  # noqa: BLE001 (a mistake that cannot be evaluated there: a raise)
            out.append(None)
    return out


def _same(values, cand, atol, rtol):
    for v, w in zip(values, cand):
        if v is None or w is None:
            if v is not w:
                return False
        elif not _close(v, w, atol, rtol):
            return False
    return True


def _args(args):
    return ", ".join(np.array2string(np.asarray(a), precision=4, threshold=4)
                     if isinstance(a, np.ndarray) else repr(a) for a in args)


def _verdict_number(c, answer):
    value, hint = _as_number(answer)
    if hint:
        return False, hint
    expected = c.expected()
    if _close(value, expected, c.atol, c.rtol):
        return True, None
    candidates = c.mistakes() if c.mistakes else []
    hint = (_mistake_hint(candidates, value, c.atol, c.rtol)
            or _generic_hint(value, expected, c.unit, c.atol, c.rtol))
    if hint:
        return False, hint
    if c.near and _close(value, expected, c.near[0], 0.0):
        return False, c.near[1]
    return False, c.fallback


def _verdict_function(c, func):
    if not callable(func):
        return False, f"expected a function (def ...), got {type(func).__name__}"
    values, error = _call_all(func, c.probes)
    if values is None:
        return False, error
    expected = [np.asarray(c.expected(*args), dtype=float) for args in c.probes]
    for args, v, e in zip(c.probes, values, expected):
        if v is not None and v.shape != e.shape:
            return False, (f"wrong shape at {_args(args)}: yours is {v.shape}, expected {e.shape}"
                           + (" (return x and y as two arrays)" if e.ndim == 2 else ""))
    if _same(values, expected, c.atol, c.rtol):
        return True, None
    for wrong, hint in (c.mistakes() if c.mistakes else []):
        if _same(values, _at_probes(wrong, c.probes), c.atol, c.rtol):
            return False, hint
    if error:
        return False, error
    bad = [args for args, v, e in zip(c.probes, values, expected) if not _close(v, e, c.atol, c.rtol)]
    if c.where_wrong:
        hint = c.where_wrong(bad)
        if hint:
            return False, hint
    flat_v = np.concatenate([v.ravel() for v in values])
    flat_e = np.concatenate([e.ravel() for e in expected])
    hint = _generic_hint(flat_v, flat_e, c.unit, c.atol, c.rtol)
    if hint:
        return False, hint
    nan = [args for args, v, e in zip(c.probes, values, expected)
           if np.any(np.isnan(v) & ~np.isnan(e))]
    if nan:
        return False, f"your function returns NaN at {_args(nan[0])}, where the answer is a number"
    if c.near and all(_close(v, e, c.near[0], c.near[0]) for v, e in zip(values, expected)):
        return False, c.near[1]
    if len(bad) < len(c.probes):
        where = "; ".join(_args(a) for a in bad[:3])
        return False, f"right at some inputs but wrong at {where}. {c.fallback}"
    return False, c.fallback


def _eq20_cancels(bad):
    """06.2: wrong only at small or large gamma is the cancellation of Eq. 20."""
    if bad and all(g < 0.01 or g > 50 for g, _ in bad):
        return ("right where gamma is moderate, but wrong at small or large gamma: Eq. 20 as "
                "printed cancels there (2 cos(phi/3) - 1 with phi near pi); rewrite it, e.g. "
                "phi = pi - delta, or solve the cubic Eq. 19 by Newton")
    if bad and all(abs(g - 1.0) < 1e-9 and z == 0.0 for g, z in bad):
        return "wrong only at gamma = 1, zeta = 0: there the arccos argument rounds past 1; clip it"
    return None


def _verdict_choice(c, answer):
    expected = c.expected()
    if isinstance(answer, str) and isinstance(expected, str):
        if answer.strip().lower() == expected:
            return True, None
        if answer.strip().lower() not in c.labels:
            return False, "answer with one of: " + ", ".join(repr(x) for x in c.labels)
        return False, c.fallback
    if isinstance(answer, (bool, np.bool_)) != isinstance(expected, bool):
        return False, f"expected {type(expected).__name__}, got {type(answer).__name__}"
    if answer == expected:
        return True, None
    return False, c.fallback


def feedback(exercise, answer):
    """(passed, message) for an exercise; the message never contains the expected value."""
    if exercise not in CHECKS:
        raise pl.ParameterError(
            f"exercise must be one of {', '.join(sorted(CHECKS))}, got {exercise!r}")
    c = CHECKS[exercise]
    verdict = {"number": _verdict_number, "function": _verdict_function,
               "choice": _verdict_choice, "figure": lambda c, a: c.judge(a),
               "custom": lambda c, a: c.judge(a)}[c.kind]
    try:
        ok, hint = verdict(c, answer)
    except NotImplementedError:
        ok, hint = False, _NOT_DONE
    return ok, ("correct" if ok else hint)


def check(exercise, answer):
    """Print ✓ or a hint for ``answer`` to ``exercise`` ("NN.k"); return True if correct.

    Never prints or returns the expected value.
    """
    ok, message = feedback(exercise, answer)
    print(f"{'✓' if ok else '✗'} {exercise}: {message}")
    return ok


# ------------------------------------------------------------------ reference values
def _opt(model, zeta=0.0, gamma=0.0):
    return pl.optimum_angle(model, zeta=zeta, gamma=gamma)


def _rhs_eq4(t, s, eps_d, eps_l, drag_power=1.0, lift_sign=1.0, gravity=1.0):
    u, v = float(s[2]), float(s[3])
    q = math.hypot(u, v) ** drag_power
    return [u, v, -eps_d * q * u - lift_sign * eps_l * q * v,
            -gravity - eps_d * q * v + lift_sign * eps_l * q * u]


def _linear_xy(alpha, beta, theta, t, lift_sign=1.0):
    """Eq. 9 in closed form: w' = -(alpha - i beta) w - i, z = x + i y."""
    t = np.asarray(t, dtype=float)
    kappa = complex(alpha, -lift_sign * beta)
    w0 = complex(math.cos(theta), math.sin(theta))
    if kappa == 0:
        z = w0 * t - 0.5j * t * t
    else:
        z = (w0 + 1j / kappa) * (-np.expm1(-kappa * t)) / kappa - 1j * t / kappa
    return np.array([z.real, z.imag])


def _eq16_no_clip(beta):
    with np.errstate(invalid="ignore"):
        return float(np.arccos((beta + math.sqrt(beta * beta + 8.0)) / 4.0))


def _eq13_first_order(alpha, r):
    return math.pi / 4 - alpha * (math.sqrt(2) / 6 + math.sqrt(2) / 4 * r)


def _slope(angle_of, h):
    return (angle_of(h) - angle_of(0.0)) / h


def _quadratic_drag_theta(e):
    return _opt(pl.QuadraticAero(eps_d=e)).theta


def _loop_beta(theta):
    from scipy.optimize import brentq
    return brentq(lambda b: formulas.lift_only_range(b, theta), 0.05, 1.0, xtol=1e-14)


def _lowest_order(alpha, r, tol_deg):
    numerical = _opt(pl.LinearAero(alpha=alpha, beta=r * alpha)).theta_deg
    for n in range(1, 9):
        if abs(math.degrees(pl.perturbation.optimum_angle(alpha, r, order=n)) - numerical) < tol_deg:
            return n
    return None


def _order_of_error(r, a1=0.01):
    def err(a):
        return abs(formulas.perturbation_optimum_angle(a, r)
                   - _opt(pl.LinearAero(alpha=a, beta=r * a)).theta)
    return math.log2(err(2 * a1) / err(a1))


def _straight_line_r():
    ser = pl.perturbation.series(2)
    coeffs = [float(ser.coefficient("theta_opt", 2, k)) for k in (2, 1, 0)]
    return float(max(np.roots(coeffs).real))


def _sympy_at(expr, points):
    """A sympy expression in u, v, r evaluated at points (matched by symbol name)."""
    import sympy as sp
    if not isinstance(expr, sp.Basic):
        raise TypeError(f"expected a sympy expression, got {type(expr).__name__}")
    names = {s.name: s for s in expr.free_symbols}
    unknown = set(names) - {"u", "v", "r"}
    if unknown:
        raise ValueError(f"unexpected symbols {sorted(unknown)}: use only u, v and r")
    out = []
    for u, v, r in points:
        subs = {names[k]: val for k, val in (("u", u), ("v", v), ("r", r)) if k in names}
        out.append(float(expr.subs(subs)))
    return np.array(out)


_UVR = ((math.cos(0.3), math.sin(0.3), 0.0), (math.cos(0.8), math.sin(0.8), 1.0),
        (math.cos(1.1), math.sin(1.1), 2.5), (0.6, 0.8, 0.5))


def _sympy_check(reference, mistakes):
    def judge(answer):
        import sympy as sp
        if answer is None or not isinstance(answer, (sp.Basic, int, float)):
            return False, f"expected a sympy expression in u, v, r, got {type(answer).__name__}"
        try:
            value = _sympy_at(sp.sympify(answer), _UVR)
        except NotImplementedError:
            return False, _NOT_DONE
        except (TypeError, ValueError) as exc:
            return False, str(exc)
        expected = _sympy_at(reference(), _UVR)
        if _close(value, expected, 1e-12, 1e-12):
            return True, None
        for wrong, hint in mistakes():
            if _close(value, _sympy_at(wrong, _UVR), 1e-12, 1e-12):
                return False, hint
        return False, (_generic_hint(value, expected, None, 1e-12, 1e-12)
                       or "not yet: solve y(T0 + alpha T1) = 0 to first order in alpha for T1")
    return judge


def _series1():
    return pl.perturbation.series(1)


def _t1():
    return _series1().T_coefficients[1]


def _t1_mistakes():
    s = _series1()
    y1 = sp_coeff(s.y, s.symbols.alpha, 1)
    return [(y1.subs(s.symbols.t, s.T_coefficients[0]),
             "that is y_1(T_0); divide by -dy_0/dt at T_0 to get T_1")]


def sp_coeff(expr, symbol, k):
    import sympy as sp
    return sp.expand(expr).coeff(symbol, k)


def _eq16_taylor(k):
    import sympy as sp
    b = sp.Symbol("b")
    return float(sp.series(sp.acos((b + sp.sqrt(b ** 2 + 8)) / 4), b, 0, k + 1)
                 .removeO().coeff(b, k))


# ---------------------------------------------------------------------- figures
def _lines_of(fig):
    from matplotlib.figure import Figure
    if hasattr(fig, "figure") and not isinstance(fig, Figure):      # an Axes
        fig = fig.figure
    if not isinstance(fig, Figure):
        return None, f"expected a matplotlib Figure (return fig), got {type(fig).__name__}"
    axes = fig.get_axes()
    if not axes:
        return None, "your figure has no axes"
    ax = axes[0]
    if not ax.get_xlabel() or not ax.get_ylabel():
        return None, "label both axes (ax.set_xlabel, ax.set_ylabel), with units"
    lines = [ln for a in axes for ln in a.get_lines() if len(np.atleast_1d(ln.get_xdata())) > 5]
    if not lines:
        return None, "no curves found: draw them with ax.plot"
    return lines, None


def _curve_judge(curves, x_unit_deg=True, what="curve"):
    """A figure judge: each (name, f(x)) must be one line of the figure.

    x in degrees when ``x_unit_deg`` (f takes radians).
    """
    def judge(fig):
        lines, hint = _lines_of(fig)
        if hint:
            return False, hint
        data = [(np.asarray(ln.get_xdata(), dtype=float), np.asarray(ln.get_ydata(), dtype=float))
                for ln in lines]
        for name, f in curves():
            found = False
            for x, y in data:
                xr = np.radians(x) if x_unit_deg else x
                try:
                    ref = np.array([f(xi) for xi in xr])
                except Exception:  # noqa: BLE001, S112 (a curve that cannot be drawn there)
                    continue
                if _close(y, ref, 1e-6, 1e-6):
                    found = True
                    break
            if not found:
                if x_unit_deg and any(np.nanmax(x) <= math.pi / 2 + 1e-9 for x, _ in data):
                    return False, "the x axis should be the angle in degrees, not radians"
                return False, f"the {what} for {name} is missing or wrong"
        return True, None
    return judge


def _vacuum_curves():
    return [(f"zeta = {z:g}", (lambda th, z=z: formulas.vacuum_range(th, z))) for z in (0.0, -0.3)]


def _lift_curve():
    return [("beta = 1.5", lambda th: formulas.lift_only_range(1.5, th))]


def _runup_curves():
    return [("theta_opt (deg)", lambda g: runup.optimum(g, 0.0).theta_deg),
            ("psi_opt (deg)", lambda g: runup.optimum(g, 0.0).psi_deg)]


# ------------------------------------------------------------- 07 real sports (SI)
_GOLF, _BALL, _LOB = "golf ball (driver)", "baseball (batted)", "tennis ball (lob)"
_DENVER_M = 1580.0          # m, Coors Field (as in lesson 07)
_FLY = {"speed": 46.0, "angle_deg": 28.0, "spin": 2000.0}     # the lesson's fly ball


def _eps_d_by_hand(half=0.5, area_factor=1.0, mass_factor=1.0, g=None, speed_power=2):
    """Eqs. 3, 6 for the golf preset at sea level; the factors build typical mistakes."""
    p, air = sports.PRESETS[_GOLF], sports.Air()
    k = half * air.density * p.drag_coefficient * area_factor * p.area
    return k * p.speed ** speed_power / (p.mass * mass_factor * (air.g if g is None else g))


def _fly_range(altitude=0.0, model="quadratic", spin=_FLY["spin"], angle_deg=_FLY["angle_deg"]):
    return sports.flight(_BALL, _FLY["speed"], angle_deg, air=sports.Air(altitude=altitude),
                         spin=spin, model=model, n=2).range


def _denver_gain(**kw):
    altitude = kw.pop("altitude", _DENVER_M)
    return _fly_range(altitude, **kw) - _fly_range(0.0, **kw)


def _lob_range_m(model=pl.QuadraticAero, zeta=True, unit="length"):
    """The lob's dimensionless optimum range, converted back with q^2/g (or a wrong unit)."""
    d = sports.dimensionless(_LOB)
    m = pl.Vacuum() if model is pl.Vacuum else (
        pl.LinearAero(alpha=d.eps_d, beta=d.eps_l) if model is pl.LinearAero
        else pl.QuadraticAero(eps_d=d.eps_d, eps_l=d.eps_l))
    r = pl.optimum_angle(m, zeta=d.zeta if zeta else 0.0).range
    return r * {"length": d.length_unit, "none": 1.0, "time": d.time_unit, "speed": d.speed,
                "no_g": d.speed ** 2}[unit]


def _fly_ball_judge(fig):
    """07.4: the fly ball's SI trajectory, y against x in metres, on equal axes."""
    lines, hint = _lines_of(fig)
    if hint:
        return False, hint
    axes = fig.get_axes() if hasattr(fig, "get_axes") else [fig]
    data = [(np.asarray(ln.get_xdata(), dtype=float), np.asarray(ln.get_ydata(), dtype=float))
            for ln in lines]

    def drawn(f, offset=0.0):
        for x, y in data:
            if (x.size and np.all(np.isfinite(x)) and np.nanmax(x) >= 0.95 * f.range
                    and np.nanmax(x) <= f.range * 1.001 + 1e-9
                    and _close(y, np.interp(x, f.x, f.y) + offset, 0.05, 0.0)):
                return True
        return False

    fly = dict(_FLY)
    ref = sports.flight(_BALL, fly.pop("speed"), fly.pop("angle_deg"), n=4001, **fly)
    if not drawn(ref):
        wrong = [
            (sports.flight(_BALL, 46.0, 28.0, spin=2000.0, model="vacuum", n=4001), 0.0,
             "that is the vacuum flight: use the quadratic law (the default model)"),
            (sports.flight(_BALL, 46.0, 28.0, n=4001), 0.0,
             "that flight has no backspin: pass spin=2000 (rpm)"),
            (ref, -ref.dimensionless.release_height,
             "y is the height above the ground: SIFlight.y already includes the 1 m release height"),
        ]
        for f, offset, text in wrong:
            if drawn(f, offset):
                return False, text
        if all(x.size and np.nanmax(x) < 5.0 for x, _ in data):
            return False, ("these look like dimensionless lengths (units of q^2/g): plot the "
                           "SIFlight's x and y, in metres")
        return False, "the fly ball's trajectory (46 m/s, 28 deg, 2000 rpm, sea level) is missing or wrong"
    if not any(a.get_aspect() in ("equal", 1.0) for a in axes):
        return False, "use equal scales on both axes, ax.set_aspect('equal'): heights look right only then"
    return True, None


# ----------------------------------------------------------------------- the checks
_EQ16_CLIP = "for beta > 1 the arccos argument exceeds 1: there the best throw is flat, theta = 0"
_GRID = "close, but not to the tolerance: the grid is too coarse, refine around its best point"

CHECKS = {
    # ---------------------------------------------------------------- 01 vacuum
    "01.1": Check(
        "optimum angle in vacuum, zeta = -0.3 (degrees)", "number",
        lambda: _opt(pl.Vacuum(), zeta=-0.3).theta_deg, unit="deg", atol=1e-6,
        mistakes=lambda: [
            (45.0, "that is the level-ground optimum (zeta = 0); pass the landing height zeta = -0.3"),
            (_opt(pl.Vacuum(), zeta=0.3).theta_deg,
             "sign of zeta: landing below the launch point is zeta < 0")],
        fallback="not yet: use pl.optimum_angle with the Vacuum model and zeta"),
    "01.2": Check(
        "vacuum_range(theta, zeta): range with a landing height", "function",
        formulas.vacuum_range, unit=None, atol=1e-10, rtol=1e-10,
        probes=((0.3, 0.0), (0.7, -0.3), (1.2, 0.1), (0.5, -1.0), (1.0, -0.05)),
        mistakes=lambda: [
            (lambda th, z: math.sin(2 * th), "your range ignores the landing height zeta"),
            (lambda th, z: math.cos(th) * (math.sin(th) + math.sqrt(math.sin(th) ** 2 + 2 * z)),
             "sign error under the square root: the flight lasts longer when it lands below (zeta < 0)"),
            (lambda th, z: math.cos(th) * (math.sin(th) - math.sqrt(math.sin(th) ** 2 - 2 * z)),
             "that is the first crossing of y = zeta; the landing is the later root of y(t) = zeta"),
            (lambda th, z: formulas.vacuum_range(math.radians(th), z),
             "theta is already in radians: do not convert it again")],
        fallback="not yet: solve y(T) = v T - T^2/2 = zeta for the later root T, then L = u T"),
    "01.3": Check(
        "landing height at which the vacuum optimum is 40 degrees", "number",
        lambda: __import__("scipy.optimize").optimize.brentq(
            lambda z: formulas.vacuum_optimum_angle(z) - math.radians(40.0), -10.0, 0.0,
            xtol=1e-15),
        atol=1e-9,
        mistakes=lambda: [(1.0 - 1.0 / (2.0 * math.sin(40.0) ** 2),
                           "math.sin takes radians: convert 40 degrees first (math.radians)")],
        fallback="not yet: solve sin^2(theta) = 1/(2 - 2 zeta) for zeta"),
    "01.4": Check(
        "figure: range against angle for zeta = 0 and zeta = -0.3", "figure", None,
        judge=_curve_judge(_vacuum_curves, what="range curve")),
    "01.5": Check(
        "at zeta = -0.3, which flies farther: 30 or 60 degrees?", "choice",
        lambda: 30 if formulas.vacuum_range(math.radians(30), -0.3)
        > formulas.vacuum_range(math.radians(60), -0.3) else 60,
        fallback="not this one: compare the two ranges with zeta = -0.3"),
    # ---------------------------------------------------------------- 02 drag
    "02.1": Check(
        "rhs(t, s, eps_d, eps_l): Eq. 4", "function", _rhs_eq4, atol=1e-12, rtol=1e-12,
        probes=((0.0, (0.0, 0.0, 0.8, 0.6), 0.5, 0.0), (1.0, (1.0, 0.2, 0.5, -0.3), 0.3, 0.2),
                (0.5, (0.3, 0.4, 1.2, 0.9), 1.0, 0.7)),
        mistakes=lambda: [
            (lambda t, s, d, l: _rhs_eq4(t, s, d, l, drag_power=0.0),
             ("that is the linearized law (Eq. 9): in Eq. 4 the forces grow like q^2, "
              "so du/dt = -eps_D q u - eps_L q v with q = sqrt(u^2 + v^2)")),
            (lambda t, s, d, l: _rhs_eq4(t, s, d, l, lift_sign=-1.0),
             "sign error in the lift: backspin lifts, +eps_L q u in dv/dt (and -eps_L q v in du/dt)"),
            (lambda t, s, d, l: _rhs_eq4(t, s, d, l, gravity=0.0), "gravity is missing in dv/dt"),
            (lambda t, s, d, l: _rhs_eq4(t, s, d, l, gravity=_G_SI),
             "off by a factor of g: in the dimensionless Eq. 4 gravity is -1, not -9.81"),
            (lambda t, s, d, l: _rhs_eq4(t, s, d, l, drag_power=2.0),
             "the force is proportional to q^2: the components are q u and q v, not q^2 u")],
        fallback="not yet: return [u, v, du/dt, dv/dt] with Eq. 4 for du/dt and dv/dt"),
    "02.2": Check(
        "quadratic_range(eps_d, theta, zeta) with solve_ivp and a landing event", "function",
        lambda e, th, z: pl.flight_range(pl.QuadraticAero(eps_d=e), th, z),
        atol=1e-7, rtol=1e-6, probes=((0.5, 0.7, 0.0), (1.0, 0.6, -0.3), (0.2, 1.0, 0.1)),
        mistakes=lambda: [
            (lambda e, th, z: formulas.vacuum_range(th, z),
             "right in vacuum but not with drag: pass eps_d to your right-hand side"),
            (lambda e, th, z: pl.flight_range(pl.LinearAero(alpha=e), th, z),
             "that is the linearized model (Eq. 9); use the quadratic law Eq. 4"),
            (lambda e, th, z: 0.0,
             "your landing event fires at launch: give it direction = -1 and terminal = True"),
            (lambda e, th, z: pl.flight_range(pl.QuadraticAero(eps_d=e), th, 0.0),
             "your range ignores zeta: the event function is y - zeta")],
        near=(1e-2, ("close, but not to full precision: take the landing point from the event "
                     "(sol.y_events), not from a time grid, and use rtol=1e-10")),
        fallback="not yet: integrate rhs from t = 0 with an event y - zeta (terminal, "
                 "direction -1); the range is x at the event"),
    "02.3": Check(
        "optimum angle of the quadratic law at eps_D = 1 by grid-then-refine (radians)", "number",
        lambda: _opt(pl.QuadraticAero(eps_d=1.0)).theta, unit="rad", atol=1e-6,
        mistakes=lambda: [
            (math.pi / 4, "right in vacuum but not with drag: search the quadratic-law range"),
            (_opt(pl.LinearAero(alpha=1.0)).theta,
             "that is the optimum of the wrong model: the linearized Eq. 9, not the quadratic law"),
            (formulas.cohen_angle(1.0), "that is Cohen's approximation Eq. 14, not the optimum")],
        near=(math.radians(0.9), _GRID),
        fallback="not yet: the largest range over angles in [0, pi/2] of the quadratic law, eps_D = 1"),
    "02.4": Check(
        "initial slope dtheta_opt/deps_D of the quadratic law, Richardson, h = 0.01", "number",
        lambda: pl.initial_slope(_quadratic_drag_theta, h=0.01), unit="rad", atol=2e-5, rtol=0,
        mistakes=lambda: [
            (-0.08994, "that is the slope printed in the paper (erratum 8): compute it"),
            (0.08994, "that is the slope printed in the paper (erratum 8): compute it"),
            (-math.sqrt(2) / 6, "that is the slope of the wrong model: the linearized Eq. 13, -sqrt(2)/6"),
            (_slope(_quadratic_drag_theta, 0.01),
             ("that is a one-sided difference quotient, whose error is O(h): extrapolate, "
              "2 s(h) - s(2h)")),
            (_slope(_quadratic_drag_theta, 0.02),
             "that is the difference quotient s(2h); extrapolate: 2 s(h) - s(2h)")],
        fallback="not yet: s(h) = (theta(h) - theta(0))/h; Richardson: 2 s(h) - s(2h)"),
    "02.5": Check(
        "which model lowers the optimum more at eps = 1: 'linear' or 'quadratic'?", "choice",
        lambda: "linear" if _opt(pl.LinearAero(alpha=1.0)).theta
        < _opt(pl.QuadraticAero(eps_d=1.0)).theta else "quadratic",
        labels=("linear", "quadratic"),
        fallback="not this one: compare the two optima (lesson 02, section 4)"),
    # ---------------------------------------------------------------- 03 lift
    "03.1": Check(
        "eq16(beta): optimum angle with lift alone (radians)", "function",
        formulas.lift_only_optimum_angle, unit="rad", atol=1e-12, rtol=1e-12,
        probes=((0.1,), (0.5,), (0.9,), (1.0,), (1.5,)),
        mistakes=lambda: [
            (_eq16_no_clip, _EQ16_CLIP),
            (lambda b: math.acos((b + math.sqrt(b * b + 8.0)) / 4.0), _EQ16_CLIP),
            (lambda b: float(np.arccos((-b + math.sqrt(b * b + 8.0)) / 4.0)),
             "sign error: lift lowers the optimum, so theta_opt falls as beta grows")],
        fallback="not yet: Eq. 16, cos(theta_opt) = (beta + sqrt(beta^2 + 8))/4"),
    "03.2": Check(
        "linear_flight(alpha, beta, theta, t): Eq. 9 in closed form", "function",
        lambda a, b, th, t: _linear_xy(a, b, th, t), atol=1e-10, rtol=1e-10,
        probes=((0.3, 0.2, 0.8, np.linspace(0.0, 1.2, 7)), (0.0, 0.5, 0.5, np.linspace(0.0, 1.0, 5)),
                (0.5, 0.0, 1.0, np.linspace(0.0, 1.5, 4))),
        mistakes=lambda: [
            (lambda a, b, th, t: _linear_xy(a, b, th, t, lift_sign=-1.0),
             "sign error in the lift: backspin lifts, dv/dt = -alpha v + beta u - 1"),
            (lambda a, b, th, t: _linear_xy(0.0, 0.0, th, t),
             "right in vacuum but not with drag and lift: include alpha and beta"),
            (lambda a, b, th, t: _linear_xy(a, b, th, t)[::-1],
             "x and y are swapped: return (x, y)")],
        fallback="not yet: with w = u + iv, dw/dt = -(alpha - i beta) w - i; integrate twice"),
    "03.3": Check(
        "quadratic-law minus Eq. 16 optimum at eps_L = 0.5 (degrees)", "number",
        lambda: math.degrees(_opt(pl.QuadraticAero(eps_l=0.5)).theta
                             - formulas.lift_only_optimum_angle(0.5)),
        unit="deg", atol=1e-6,
        mistakes=lambda: [(0.0, ("the two optima are close but not equal: compute both to "
                                 "full precision and subtract"))],
        fallback="not yet: pl.optimum_angle(pl.QuadraticAero(eps_l=0.5)) minus Eq. 16 at beta = 0.5"),
    "03.4": Check(
        "smallest beta at which the 85-degree flight lands behind the thrower", "number",
        lambda: _loop_beta(math.radians(85.0)), atol=1e-8,
        near=(0.02, ("close, but not to the tolerance: the grid is too coarse, refine with a "
                     "root finder (scipy.optimize.brentq)")),
        fallback="not yet: find the root in beta of formulas.lift_only_range(beta, 85 deg)"),
    "03.5": Check(
        "figure: Eq. 15 range against angle for beta = 1.5", "figure", None,
        judge=_curve_judge(_lift_curve, what="range curve")),
    # ---------------------------------------------------------------- 04 combined
    "04.1": Check(
        "eq13(alpha, r): the second-order optimum angle (radians)", "function",
        formulas.perturbation_optimum_angle, unit="rad", atol=1e-12, rtol=1e-12,
        probes=((0.1, 0.0), (0.3, 1.0), (0.5, 2.0), (0.2, 0.5)),
        mistakes=lambda: [
            (_eq13_first_order, "only the first order: add the alpha^2 term of Eq. 13"),
            (lambda a, r: formulas.perturbation_optimum_angle(a, -r),
             "sign error in the lift terms (r): lift lowers the optimum at first order")],
        fallback="not yet: Eq. 13, pi/4 - alpha (sqrt2/6 + sqrt2/4 r) + alpha^2 (1/9 + r/6 - r^2/8)"),
    "04.2": Check(
        "the r at which Eq. 13 is a straight line in alpha", "number", _straight_line_r,
        atol=1e-9,
        mistakes=lambda: [(float(min(np.roots([-1 / 8, 1 / 6, 1 / 9]).real)),
                           "that root is negative; the lift-to-drag ratio r is positive")],
        fallback="not yet: solve 1/9 + r/6 - r^2/8 = 0 for r"),
    "04.3": Check(
        "optimum angle of the quadratic law, eps_D = eps_L = 0.5 (degrees)", "number",
        lambda: _opt(pl.QuadraticAero(eps_d=0.5, eps_l=0.5)).theta_deg, unit="deg", atol=1e-5,
        mistakes=lambda: [
            (_opt(pl.LinearAero(alpha=0.5, beta=0.5)).theta_deg,
             "that is the optimum of the wrong model: the linearized Eq. 9"),
            (math.degrees(formulas.perturbation_optimum_angle(0.5, 1.0)),
             "that is Eq. 13, an approximation for the linearized model"),
            (_opt(pl.QuadraticAero(eps_d=0.5)).theta_deg, "include the lift eps_L as well"),
            (45.0, "right in vacuum but not with drag and lift")],
        fallback="not yet: pl.optimum_angle of pl.QuadraticAero with both coefficients"),
    "04.4": Check(
        "measured order p of Eq. 13's error at r = 1 (alpha = 0.01, 0.02)", "number",
        lambda: _order_of_error(1.0), atol=1e-3,
        mistakes=lambda: [
            (_order_of_error(1.0) * math.log(2.0),
             "you used the natural log: alpha doubles, so p = log2(e(2 alpha)/e(alpha))"),
            (2.0 ** _order_of_error(1.0), "that is the ratio of the errors, not the exponent p")],
        fallback="not yet: p = log2(e(0.02)/e(0.01)), e = |Eq. 13 - numerical optimum|"),
    # ---------------------------------------------------------------- 05 perturbation
    "05.1": Check(
        "coefficient of alpha^2 in theta_opt at r = 1", "number",
        lambda: float(pl.perturbation.series(2).theta_coefficients[2].subs(
            pl.perturbation.series(2).symbols.r, 1)), atol=1e-12,
        mistakes=lambda: [(1 / 9, "that is the drag-only coefficient: substitute r = 1")],
        fallback="not yet: take theta_coefficients[2] of perturbation.series(2) at r = 1"),
    "05.2": Check(
        "T1: first-order flight time derived with sympy", "custom", None,
        judge=_sympy_check(_t1, _t1_mistakes)),
    "05.3": Check(
        "coefficient of beta^3 in the Taylor series of Eq. 16", "number",
        lambda: _eq16_taylor(3), atol=1e-12,
        mistakes=lambda: [(_eq16_taylor(2), "that is the beta^2 coefficient; expand one order more"),
                          (_eq16_taylor(1), "that is the beta^1 coefficient; expand to beta^3")],
        fallback="not yet: sympy.series(acos((b + sqrt(b**2 + 8))/4), b, 0, 4)"),
    "05.4": Check(
        "lowest order within 0.2 degree at alpha = 0.4, r = 0.5", "choice",
        lambda: _lowest_order(0.4, 0.5, 0.2),
        fallback="not this one: compare perturbation.optimum_angle(0.4, 0.5, order=n) with the "
                 "numerical optimum for n = 1, 2, 3, ..."),
    # ---------------------------------------------------------------- 06 run-up
    "06.1": Check(
        "launch_speed(gamma, theta): Eq. 18", "function", runup.launch_speed,
        atol=1e-12, rtol=1e-12, probes=((0.6, 0.3), (1.0, 0.7), (0.0, 0.5), (2.0, 0.4)),
        mistakes=lambda: [
            (lambda g, th: -g * math.cos(th) + math.sqrt(1 - (g * math.sin(th)) ** 2),
             "sign error: the run-up adds to the launch speed, +gamma cos(theta)"),
            (lambda g, th: g * math.cos(th) + 1 - (g * math.sin(th)) ** 2,
             "the square root is missing in Eq. 18"),
            (lambda g, th: g * math.cos(th) + math.sqrt(1 - (g * math.cos(th)) ** 2),
             "sin and cos swapped under the square root")],
        fallback="not yet: Eq. 18 in units of w, q = gamma cos(theta) + sqrt(1 - gamma^2 sin^2(theta))"),
    "06.2": Check(
        "psi_opt(gamma, zeta): Eq. 20 without cancellation (radians)", "function",
        lambda g, z: runup.optimum(g, z).psi, unit="rad", atol=1e-13, rtol=1e-10,
        probes=((1e-8, 0.0), (1e-4, -0.3), (0.6, -0.3), (1.0, 0.0), (10.0, 0.2), (100.0, -1.0)),
        where_wrong=_eq20_cancels,
        mistakes=lambda: [
            (lambda g, z: runup.optimum(g, z).theta,
             "that is theta_opt over the ground (Eq. 21); psi is the angle relative to the platform")],
        fallback="not yet: psi_opt solves the cubic Eq. 19; Eq. 20 is its closed form"),
    "06.3": Check(
        "shot put: theta_opt at gamma = 0.6, zeta = -0.3 (degrees)", "number",
        lambda: runup.optimum(0.6, -0.3).theta_deg, unit="deg", atol=1e-6,
        mistakes=lambda: [
            (runup.optimum(0.6, -0.3).psi_deg,
             "that is psi_opt (relative to the platform); theta is the angle over the ground"),
            (_opt(pl.Vacuum(), zeta=-0.3).theta_deg, "right without a run-up: include gamma = 0.6")],
        fallback="not yet: runup.optimum(gamma, zeta)"),
    "06.4": Check(
        "figure: theta_opt and psi_opt (degrees) against gamma, zeta = 0", "figure", None,
        judge=_curve_judge(_runup_curves, x_unit_deg=False, what="curve")),
    # ---------------------------------------------------------------- 07 real sports
    "07.1": Check(
        "eps_D of the golf preset at sea level by hand (Eqs. 3, 6)", "number",
        lambda: sports.dimensionless(_GOLF).eps_d, rtol=2e-3, atol=0.0,
        mistakes=lambda: [
            (_eps_d_by_hand(half=1.0), "forgot the 1/2 in k = rho C_D A / 2 (Eq. 3)"),
            (_eps_d_by_hand(area_factor=4.0),
             "used the diameter as the radius: A = pi (d/2)^2 = pi d^2/4"),
            (_eps_d_by_hand(area_factor=4.0 / math.pi),
             "the area is the ball's cross-section pi d^2/4, not d^2"),
            (_eps_d_by_hand(mass_factor=1000.0), "mass in grams: use kilograms (p.mass is in kg)"),
            (_eps_d_by_hand(mass_factor=1e-3), "mass in grams: use kilograms (p.mass is in kg)"),
            (_eps_d_by_hand(g=1.0),
             "divide k q^2 by the weight m g, with g in m/s^2 (sports.Air().g)"),
            (_eps_d_by_hand(speed_power=1), "eps_D = k q^2 / (m g): square the launch speed"),
            (_eps_d_by_hand(half=1.0, area_factor=4.0),
             "two slips: the 1/2 in k = rho C_D A / 2, and A = pi d^2/4 with the diameter d")],
        near=(0.15, ("close, but not within 0.2 %: use the standard sea-level air, "
                     "sports.Air().density, and g = sports.Air().g")),
        fallback="not yet: k = rho C_D A / 2 with A = pi d^2/4, then eps_D = k q^2/(m g)"),
    "07.2": Check(
        "metres a 46 m/s, 28 deg, 2000 rpm fly ball gains in Denver (1580 m)", "number",
        _denver_gain, atol=1e-6, rtol=1e-9,
        mistakes=lambda: [
            (0.0, "in vacuum the air does not matter: use the quadratic law (the default model)"),
            (_denver_gain(spin=0.0), "that fly ball has no backspin: pass spin=2000 (rpm)"),
            (_denver_gain(angle_deg=math.radians(28.0)),
             "sports.flight takes the angle in degrees (angle_deg=28), not radians"),
            (_denver_gain(altitude=_DENVER_M / 1000.0), "the altitude is in metres (1580), not km"),
            (_denver_gain(model="linear"),
             "that is the linearized model (Eq. 9); use the quadratic law (the default)"),
            (100.0 * _denver_gain() / _fly_range(),
             "that is the gain in per cent; the gain in metres is asked"),
            (_fly_range(_DENVER_M) / _fly_range(),
             "that is the ratio of the ranges; subtract them: Denver minus sea level"),
            (_fly_range(_DENVER_M), "that is the range in Denver; subtract the sea-level range")],
        fallback="not yet: the quadratic-law range at Air(altitude=1580) minus at Air()"),
    "07.3": Check(
        "the tennis lob's longest range in metres, from the dimensionless optimum", "number",
        lambda: sports.optimum(_LOB).range, rtol=1e-6, atol=0.0,
        mistakes=lambda: [
            (_lob_range_m(unit="none"),
             "that is the range in units of q^2/g: multiply by d.length_unit = q^2/g"),
            (_lob_range_m(unit="time"), "q/g is the unit of time; lengths are in q^2/g"),
            (_lob_range_m(unit="speed"), "lengths are in q^2/g: square the speed"),
            (_lob_range_m(unit="no_g"), "lengths are in q^2/g: divide by g too"),
            (_lob_range_m(zeta=False),
             "you ignored the release height: pass zeta = d.zeta (the lob lands 1 m below its release)"),
            (_lob_range_m(model=pl.LinearAero),
             "that is the linearized model (Eq. 9); use the quadratic law with eps_D, eps_L"),
            (_lob_range_m(model=pl.Vacuum), "that is the vacuum range: include the drag, eps_D")],
        fallback="not yet: pl.optimum_angle(pl.QuadraticAero(d.eps_d, d.eps_l), zeta=d.zeta).range "
                 "times q^2/g"),
    "07.4": Check(
        "figure: the fly ball's trajectory in metres, equal aspect", "figure", None,
        judge=_fly_ball_judge),
}
