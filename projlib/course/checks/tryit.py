"""The checks of the lessons' "Try it" tasks (notebooks/NN_*.ipynb): id "NN.Tk" -> Check, and of
their "your turn" cells: id "NN.Yk".

Ungraded: the graded exercises ("NN.k") come only from exercises/source.  Each
reference is computed here with projlib when the check runs (no stored answer); the
tolerance is the precision the task text asks for; no hint holds a call to type, a
formula to type or the value.
"""
import cmath
import math

import numpy as np
import sympy as sp
from scipy.optimize import brentq, minimize_scalar

import projlib as pl

from ... import sports
from ...paper import formulas, perturbation, runup
from ..lesson_tools import taylor_coefficients
from . import build01_02, build04_07
from .build03_05 import CHECKS as BUILT_03_05
from .core import (
    Check,
    Sampled,
    as_number,
    close,
    generic_hint,
    rounded_hint_to,
    sympy_values,
)

#: The hint for an answer still ``None`` (the student's cell not filled in yet).
UNANSWERED = ("not answered yet: replace None in the cell above with your answer, run it, then run "
              "this cell")


def _root(f, a, b):
    return brentq(f, a, b, xtol=1e-14, rtol=1e-14)


# ------------------------------------------------------------------------- 01 vacuum
def _zeta_for(angle_deg):
    return _root(lambda z: formulas.vacuum_optimum_angle(z) - math.radians(angle_deg), -10.0, 0.49)


def _farther_at_minus_03():
    far = [pl.flight_range(pl.Vacuum(), math.radians(a), zeta=-0.3) for a in (30, 60)]
    return 30 if far[0] > far[1] else 60


_EQ10_NOT_ZERO = ("your function is not zero at the optimum angle for every zeta: check the "
                  "derivative and the squaring")
_EQ10_ZERO_EVERYWHERE = ("your function vanishes away from the optimum too: it must be zero only "
                         "where dL/dtheta = 0")
_EQ10_PROBES = (-1.0, -0.3, 0.0, 0.2)


def _judge_eq10(f):
    if not callable(f):
        return False, f"expected a function of (theta, zeta), got {type(f).__name__}"
    try:
        at_opt = [float(f(formulas.vacuum_optimum_angle(z), z)) for z in _EQ10_PROBES]
        away = [float(f(0.3, z)) for z in _EQ10_PROBES]
    except Exception as exc:  # the student's error, as a hint
        return False, f"your function raised {type(exc).__name__} at the probe angles: {exc}"
    if not all(abs(v) < 1e-9 for v in at_opt):
        return False, _EQ10_NOT_ZERO
    if not all(abs(v) > 1e-6 for v in away):
        return False, _EQ10_ZERO_EVERYWHERE
    return True, None


#: Your turn 01.Y1: (theta, zeta) at which my_range is compared with projlib (every apex above zeta)
_RANGE_PROBES = ((0.3, 0.0), (0.7, -0.3), (1.2, -1.0), (0.9, 0.2), (0.5, -2.0), (1.4, 0.1))
_RANGE_LEVEL = "your range ignores zeta: the flight ends at the height zeta on the way down"
_RANGE_SIGN = ("the sign of zeta is flipped: zeta is the landing height minus the release height, "
               "so a ball released above the ground it lands on has zeta < 0 and flies longer")
_RANGE_EARLY = "that is the first time the ball is at height zeta; it lands at the later one"
_RANGE_RADIANS = "theta is already in radians: do not convert it again"
#: Your turn 01.Y2: the landing heights at which my_best_angle is compared (zeta <= 0: any angle
#: lands)
_BEST_PROBES = ((0.0,), (-0.3,), (-1.0,), (-3.0,), (-0.05,))
_BEST_45 = "that is 45 degrees for every zeta: search the range at the zeta you are given"
_BEST_RANGE = "that is the largest range; return the angle at which it is reached"


def _vacuum_range(theta, zeta):
    return pl.flight_range(pl.Vacuum(), theta, zeta=zeta)


def _own_range(theta, zeta, sign=1.0, root=1.0):
    u, v = math.cos(theta), math.sin(theta)
    return u * (v + root * math.sqrt(v * v - 2.0 * sign * zeta))


def _range_where_wrong(bad):
    if all(z != 0.0 for _, z in bad) and len(bad) < len(_RANGE_PROBES):
        return ("right on level ground (zeta = 0) but not for other landing heights: check how "
                "zeta enters")
    return None


# --------------------------------------------------------------------------- 02 drag
def _quadratic_drag(e):
    return pl.optimum_angle(pl.QuadraticAero(eps_d=e)).theta


def _linear_drag(a):
    return pl.optimum_angle(pl.LinearAero(alpha=a)).theta


def _drags_for_42():
    target = math.radians(42)
    return (_root(lambda e: _quadratic_drag(e) - target, 0.1, 2.0),
            _root(lambda a: _linear_drag(a) - target, 0.01, 1.0))


def _effective_alpha():
    return _root(lambda a: _linear_drag(a) - _quadratic_drag(1.0), 0.1, 1.0)


# --------------------------------------------------------------------------- 03 lift
def _behind_beta(angle_deg=60.0):
    # positive at weak lift, negative once the flight lands behind: bracket the first sign change
    return _root(lambda b: formulas.lift_only_range(b, math.radians(angle_deg)), 0.1, 2.0)


def _no_jump_beta():
    best = minimize_scalar(lambda t: -(math.sin(t) + math.cos(t)), bounds=(0.0, math.pi / 2),
                           method="bounded", options={"xatol": 1e-10})
    return 1.0 / -best.fun


def _branch_beta():
    def beta_t(b):
        return b * formulas.lift_only_flight_time(b, formulas.lift_only_optimum_angle(b))
    return _root(lambda b: beta_t(b) - math.pi / 2, 0.5, 0.95)


def _delta(zeta):
    return (pl.optimum_angle(pl.QuadraticAero(eps_l=0.5), zeta=zeta).theta_deg
            - pl.optimum_angle(pl.LinearAero(beta=0.5), zeta=zeta).theta_deg)


#: Your turn 03.Y1: (beta, theta) at which my_landing is compared; the last five fly past beta T =
#: pi/2
_LANDING_PROBES = ((0.3, 0.7), (0.5, 1.2), (0.9, 1.48), (0.9, 0.6), (0.9, 1.2), (1.5, 1.05),
                   (1.5, 0.2), (2.0, 0.5))
_LANDING_SWAPPED = "the two are swapped: the flight time first, then the range"
_LANDING_DOWN = "your lift points down: backspin lift turns a forward-flying ball upwards"
_LANDING_LAUNCH = ("your landing is the launch itself (T = 0): look for the later time at which y "
                   "= 0")
_LANDING_BRANCH = ("right while beta T < pi/2 but wrong beyond: a landing time that comes "
                   "out of an arctan needs the branch that keeps T growing with the flight "
                   "(section 2)")
_LANDING_NEAR = "close, but not to 1e-6: tighten the integrator's or the root finder's tolerances"


def _lift_landing(beta, theta):
    model = pl.LinearAero(alpha=0.0, beta=beta)
    return pl.flight_time(model, theta), pl.flight_range(model, theta)


def _lift_landing_down(beta, theta):
    # lift turning the velocity clockwise: w = u + iv turns at -beta about -1/beta, and lands
    # (|w| = 1 again) when it reaches the mirror image of its launch value
    c = -1.0 / beta
    a = complex(math.cos(theta) - c, math.sin(theta))
    t = 2.0 * cmath.phase(a) / beta
    return t, (c * t + a * (cmath.exp(-1j * beta * t) - 1.0) / (-1j * beta)).real


def _short_flight(beta, theta):
    return beta * pl.flight_time(pl.LinearAero(alpha=0.0, beta=beta), theta) < math.pi / 2


def _landing_where_wrong(bad):
    if bad and all(not _short_flight(*args) for args in bad) and len(bad) < len(_LANDING_PROBES):
        return _LANDING_BRANCH
    return None


# ----------------------------------------------------------------------- 04 combined
def _linear(alpha, r):
    return pl.optimum_angle(pl.LinearAero(alpha=alpha, beta=r * alpha)).theta


def _quadratic(eps, r):
    return pl.optimum_angle(pl.QuadraticAero(eps_d=eps, eps_l=r * eps)).theta


def _eq13_root():
    return max(np.roots([-1 / 8, 1 / 6, 1 / 9]).real)      # c2 = 1/9 + r/6 - r^2/8 = 0


def _alpha_coefficient(k, angle_of=_linear, r=None):
    r = _eq13_root() if r is None else r
    return taylor_coefficients(lambda e: angle_of(e, r), h=0.01, degree=4, angle0=math.pi / 4)[k]


def _r_below_30(angle_of, alpha=0.5):
    return _root(lambda r: angle_of(alpha, r) - math.radians(30), 0.0, 3.0)


_PAIR_SWAPPED = "the two are swapped: the linearized model first, then the quadratic law"
_PAIR_BETA = "these look like beta = r alpha (half of r at alpha = 0.5): enter the ratio r"
_PAIR_LINEAR = "the linearized model's r is right; the quadratic law's is not yet"
_PAIR_QUADRATIC = "the quadratic law's r is right; the linearized model's is not yet"
_PAIR_SHAPE = "expected two numbers, (r for the linearized model, r for the quadratic law)"


def _pair():
    return _r_below_30(_linear), _r_below_30(_quadratic)


def _judge_pair(answer):
    if answer is None:
        return False, UNANSWERED
    try:
        values = [as_number(x) for x in answer]
    except TypeError:
        return False, _PAIR_SHAPE
    if isinstance(answer, str) or len(values) != 2:
        return False, _PAIR_SHAPE
    if any(hint for _, hint in values):
        return False, next(hint for _, hint in values if hint)
    (lin, _), (quad, _) = values
    want = _pair()
    ok = [abs(lin - want[0]) <= 1e-3, abs(quad - want[1]) <= 1e-3]
    if all(ok):
        return True, None
    rounded = [None if good else rounded_hint_to(3, v, w, 1e-3)
               for v, w, good in zip((lin, quad), want, ok)]
    if all(good or hint for good, hint in zip(ok, rounded)):
        return False, next(hint for hint in rounded if hint)
    if close([lin, quad], want[::-1], 1e-3, 0.0):
        return False, _PAIR_SWAPPED
    if close([lin, quad], [0.5 * w for w in want], 1e-3, 0.0):
        return False, _PAIR_BETA
    if ok[0] or ok[1]:
        return False, _PAIR_LINEAR if ok[0] else _PAIR_QUADRATIC
    return False, ("not yet: both at alpha = 0.5, the ratio r at which the optimum reaches 30 "
                   "degrees")


#: Your turn 04.Y1: the lift-to-drag ratio of the fit; Eq. 13's alpha^2 coefficient there is the
#: reference
_FIT_R = 0.5
_FIT_NEAR = ("close, but not to 4 decimals: your fit still feels the higher powers of alpha "
             "(fit smaller alpha, or with a higher degree)")


def _eq13_coefficient(k, r=_FIT_R):
    ser = perturbation.series(k)
    return float(ser.theta_coefficients[k].subs(ser.symbols.r, r))


# ------------------------------------------------------------------ 05 perturbation
def _numerical_error_deg(n):
    num = pl.optimum_angle(pl.LinearAero(alpha=0.5, beta=0.25)).theta
    return abs(math.degrees(perturbation.optimum_angle(0.5, 0.5, order=n) - num))


def _lowest_order():
    return next(n for n in range(9) if _numerical_error_deg(n) < 0.1)


_ORDER_LOW = "too low: that order is still more than 0.1 degrees from the numerical optimum"
_ORDER_HIGH = "that order is within 0.1 degrees, but a lower one is too"


def _judge_order(answer):
    if answer is None:
        return False, UNANSWERED
    value, hint = as_number(answer)
    if hint:
        return False, hint.replace("a number", "a whole number (the order)")
    if value != int(value) or not 0 <= value <= 8:
        return False, "expected an order, a whole number from 0 to 8"
    n, want = int(value), _lowest_order()
    if n == want:
        return True, None
    return False, _ORDER_LOW if n < want else _ORDER_HIGH


def _theta1(zeta, r):
    # order 1 is theta0 + alpha theta1 exactly: theta1 is its slope in alpha
    return (perturbation.optimum_angle(1.0, r, order=1, zeta=zeta)
            - perturbation.optimum_angle(0.0, r, order=1, zeta=zeta))


def _theta0(zeta):
    return perturbation.optimum_angle(0.0, 0.0, order=0, zeta=zeta)


def _lift_ratio(k=8, pure_lift=True):
    ser = perturbation.series(8)
    j = (lambda n: n) if pure_lift else (lambda n: 0)
    return abs(
        float(ser.coefficient("theta_opt", k, j(k)) / ser.coefficient("theta_opt", k - 1, j(k - 1)))
    )


#: Your turn 05.Y1: (theta, r, zeta) at which my_T1 is compared with projlib's series (the later
#: landing
#: exists at each); the fourth lands level, so a level-landing T_1 is right there only
_T1_POINTS = ((0.3, 0.0, -0.3), (0.8, 1.0, 0.1), (1.1, 2.5, -1.0), (0.6, 0.5, 0.0), (1.3, 0.7, 0.4))
_T1_SAMPLES = tuple((math.cos(th), math.sin(th), r, z) for th, r, z in _T1_POINTS)
_T1_NAMES = ("u", "v", "r", "zeta")
_T1_LEVEL = ("right for a level landing only: landing at the height zeta changes both T_0 and the "
             "condition that fixes T_1")
_T1_Y1 = "that is y_1 at T_0, not yet the time shift: how fast is the ball falling when it lands?"
_T1_EARLY = "your T_0 is the earlier time at the height zeta: the ball lands at the later one"
_T1_SYMBOLS = "use only the symbols u, v, r and zeta of the lesson (u = cos theta, v = sin theta)"
_T1_LEFT = {"t": "your T_1 still depends on t: evaluate at the landing time",
            "alpha": "your T_1 still contains alpha: keep only the coefficient of alpha"}


def _t1_level_parts():
    ser = perturbation.series(1)
    y = sp.expand(ser.y)
    s = ser.symbols
    return s, y.coeff(s.alpha, 0), y.coeff(s.alpha, 1)


def _t1_reference():
    return perturbation.series(1, zeta=sp.Symbol("zeta")).T_coefficients[1]


def _t1_mistakes():
    s, y0, y1 = _t1_level_parts()
    zeta = sp.Symbol("zeta")
    later, earlier = (s.v + sign * sp.sqrt(s.v ** 2 - 2 * zeta) for sign in (1, -1))
    return [(perturbation.series(1).T_coefficients[1], _T1_LEVEL),
            (y1.subs(s.t, later), _T1_Y1),
            (-y1.subs(s.t, earlier) / sp.diff(y0, s.t).subs(s.t, earlier), _T1_EARLY)]


def _t1_values(expr):
    """The values of a sympy expression in u, v, r, zeta at _T1_SAMPLES (matched by symbol name)."""
    return sympy_values(expr, _T1_NAMES, _T1_SAMPLES, _T1_LEFT, _T1_SYMBOLS,
                        "at some u, v, r, zeta")


def _judge_t1(answer):
    if answer is None:
        return False, UNANSWERED
    if isinstance(answer, (int, float)) and not isinstance(answer, bool):
        answer = sp.Float(answer)
    if isinstance(answer, (list, tuple)) and any(isinstance(x, sp.Expr) for x in answer):
        return False, ("your answer is a list (as sympy's solve returns): enter the one expression "
                       "for T_1")
    if not isinstance(answer, (sp.Expr, Sampled)):
        return (
            False,
            f"expected a sympy expression in u, v, r and zeta, got {type(answer).__name__}",
        )
    try:
        mine = _t1_values(answer)
    except (TypeError, ValueError) as exc:
        return False, str(exc)
    want = _t1_values(_t1_reference())
    if close(mine, want, 1e-9, 1e-9):
        return True, None
    for wrong, hint in _t1_mistakes():
        if close(mine, _t1_values(wrong), 1e-9, 1e-9):
            return False, hint
    level = [k for k, (_, _, z) in enumerate(_T1_POINTS) if z == 0.0]
    if close([mine[k] for k in level], [want[k] for k in level], 1e-9, 1e-9):
        return False, _T1_LEVEL
    return False, (generic_hint(mine, want, None, 1e-9, 1e-9)
                   or "not yet: expand y(T_0 + alpha T_1) = zeta to first order in alpha and "
                      "solve for T_1")


# ----------------------------------------------------------------------- 06 run-up
def _gamma_for_20(zeta=-0.3):
    return _root(lambda g: runup.optimum(g, zeta).theta_deg - 20.0, 0.5, 100.0)


_GAMMA, _PSI = sp.symbols("gamma psi")       # section 2's g_ and psi_
_L_SAMPLES = ((0.3, 0.4), (1.0, 0.9), (2.5, 1.2), (0.05, 0.2))
_L_ZETA = ("your L depends on psi_ and g_ but is not the range at zeta = 0: compare u_i and v_i "
           "with Eq. 17")
_L_HALF = "off by a factor of 2: at zeta = 0 the range is twice u_i v_i"
_L_SYMBOLS = "use the symbols g_ (gamma) and psi_ of section 2, and no others"


def _range_at_level(g, psi):
    u, v = runup.launch_velocity(g, psi)
    return u * (v + math.sqrt(v * v))


def _judge_l(answer):
    if answer is None:
        return False, UNANSWERED
    if not isinstance(answer, sp.Expr):
        return False, f"expected a sympy expression in g_ and psi_, got {type(answer).__name__}"
    names = {s.name: s for s in answer.free_symbols}
    if not set(names) <= {"gamma", "psi"}:
        return False, _L_SYMBOLS
    g_, psi_ = names.get("gamma", _GAMMA), names.get("psi", _PSI)
    try:
        mine = [float(answer.subs({g_: g, psi_: p})) for g, p in _L_SAMPLES]
    except (TypeError, ValueError):
        return False, ("your expression does not evaluate to a real number for gamma > 0, 0 < psi "
                       "< 90 degrees")
    want = [_range_at_level(g, p) for g, p in _L_SAMPLES]
    if close(mine, want, 1e-9, 1e-9):
        return True, None
    if close(mine, [w / 2 for w in want], 1e-9, 1e-9) or close(
        mine, [2 * w for w in want], 1e-9, 1e-9
    ):
        return False, _L_HALF
    return False, _L_ZETA


#: Your turn 06.Y1: (psi, gamma, zeta) at which my_runup_range is compared (every flight reaches
#: zeta)
_RUNUP_PROBES = ((0.3, 0.6, -0.3), (0.9, 1.6, -0.3), (1.2, 0.2, 0.0), (0.5, 3.0, -1.0),
                 (1.5, 0.0, 0.25), (0.05, 1.0, -0.05))
_RUNUP_NO_V = "your range ignores the run-up: the athlete's speed V adds to the horizontal velocity"
_RUNUP_LEVEL = "your range ignores zeta: the flight ends at the landing height zeta on the way down"
_RUNUP_SIGN = ("the sign of zeta is flipped: zeta < 0 is a landing below the release, a longer "
               "flight")
_RUNUP_SWAP = "sine and cosine are swapped: psi is measured from the horizontal"
_RUNUP_RADIANS = "psi is already in radians: do not convert it again"
#: Your turn 06.Y2: (gamma, zeta) at which my_best_psi is compared (zeta <= 0: every psi lands)
_BEST_PSI_PROBES = ((0.6, -0.3), (1.6, -0.3), (0.1, 0.0), (3.0, -1.0), (1.0, 0.0), (0.3, -2.0))
_BEST_PSI_THETA = "that is the initial angle theta over the ground; return the projection angle psi"
_BEST_PSI_FIXED = "your optimum does not move with gamma: does your range feel the run-up?"
_BEST_PSI_RANGE = "that is the largest range; return the angle psi at which it is reached"
_BEST_PSI_NEAR = ("close, but not to 1e-4 rad: refine the grid of psi or tighten the optimizer's "
                  "tolerance")


def _runup_range(psi, gamma, zeta):
    return runup.range_for_psi(gamma, psi, zeta)


def _runup_range_own(psi, gamma, zeta, run=1.0, sign=1.0, swap=False):
    u, v = (math.sin(psi), math.cos(psi)) if swap else (math.cos(psi), math.sin(psi))
    return (run * gamma + u) * (v + math.sqrt(v * v - 2.0 * sign * zeta))


# ------------------------------------------------------------------ 07 real sports
_FLY_BALL = {"projectile": "baseball (batted)", "speed": 46.0, "spin": 2000.0}


def _fly_gain(altitude, at_angle=None, spin=_FLY_BALL["spin"]):
    """Metres the lesson's fly ball gains at ``altitude`` over sea level: at its optimum,
    or at a fixed ``at_angle`` (degrees)."""
    def far(z):
        air = sports.Air(altitude=z)
        if at_angle is None:
            return sports.optimum(_FLY_BALL["projectile"], _FLY_BALL["speed"], air=air,
                                  spin=spin).range
        return sports.flight(_FLY_BALL["projectile"], _FLY_BALL["speed"], at_angle, air=air,
                             spin=spin, n=2).range
    return far(altitude) - far(0.0)


def _altitude_for_gain(gain=10.0, **kw):
    try:
        return _root(lambda z: _fly_gain(z, **kw) - gain, 0.0, 11000.0)
    except ValueError:               # that mistake never reaches the gain: no hint for it
        return None


def _heavy_ball_angle(mass_factor=2.0, release_height=1.0):
    ball = sports.PRESETS["baseball (batted)"]
    mine = sports.Projectile(name="heavy ball", mass=mass_factor * ball.mass,
                             diameter=ball.diameter, drag_coefficient=ball.drag_coefficient,
                             speed=46.0, angle_deg=28.0, release_height=release_height)
    return sports.optimum(mine).angle_deg


def _eps_d_si(mass, c_d, diameter, rho, speed, g):
    """Eqs. 3, 6 by projlib: a projectile of these numbers in air of density rho."""
    body = sports.Projectile(name="probe", mass=mass, diameter=diameter, drag_coefficient=c_d,
                             speed=speed, angle_deg=45.0)
    air = sports.Air(g=g)
    return sports.dimensionless(body, speed, air=air).eps_d * rho / air.density


#: (mass kg, C_D, diameter m, rho kg/m^3, speed m/s, g m/s^2): golf at sea level, a shot in
#: Denver, a fly ball in Mexico City on the equator, a volleyball serve near the pole
_EPS_PROBES = ((0.04593, 0.25, 0.04267, 1.2250, 74.7, 9.80665),
               (7.26, 0.47, 0.120, 1.0497, 13.7, 9.80665),
               (0.145, 0.35, 0.0737, 0.9825, 46.0, 9.7803),
               (0.27, 0.40, 0.210, 1.2250, 20.0, 9.8322))
_EPS_RADIUS = "used the diameter as the radius: the cross-section is a circle of diameter d"
_EPS_G2 = "divided by g twice: Eq. 6 divides the drag by the weight m g once"
_EPS_HALF = "the 1/2 of Eq. 3 is missing (or doubled)"
_EPS_SQUARE = "Eq. 6 has the speed squared"


def _golf_drive():
    return next(m for m in sports.MEASURED if m.preset == "golf ball (driver)")


def _fitted_cd(model="quadratic", target=None, spin=None):
    """The C_D at which ``model`` carries the TrackMan drive its measured distance."""
    m = _golf_drive()
    goal = m.measured_range if target is None else target

    def carry(cd):
        return sports.flight(m.projectile, m.speed, m.angle_deg, spin=m.spin_rpm if spin is None
                             else spin, model=model, drag_coefficient=cd, n=2).range - goal
    try:
        return _root(carry, 0.01, 1.0)
    except ValueError:               # no C_D carries it that far: no hint for that mistake
        return None


def _shot_slope(name="shot put (women)", angle_deg=36.0):
    return sports.release_speed(name, angle_deg)[1]


# ---------------------------------------------------------------------- the table
def _t(title, expected, **kw):
    return Check(title, kw.pop("kind", "number"), expected, unanswered=UNANSWERED, **kw)


CHECKS = {
    "01.T1": _t(
        "landing height zeta at which the vacuum optimum is 40 degrees (4 decimals)",
        lambda: _zeta_for(40),
        atol=1e-4,
        rtol=0.0,
        mistakes=lambda: [
            (
                1.0 - 1.0 / (2.0 * math.sin(40) ** 2),
                "math.sin takes radians: convert the 40 degrees first",
            ),
            (1.0 - 1.0 / (2.0 * math.sin(math.radians(40))), "the formula has sin squared"),
            (
                _zeta_for(50),
                "that is the landing height for 50 degrees: 40 is below 45, so zeta < 0",
            ),
        ],
        fallback="not yet: solve the optimum condition for zeta by hand, with the angle in radians",
    ),
    "01.T2": _t(
        "at zeta = -0.3, which flies farther: 30 or 60 degrees?",
        _farther_at_minus_03,
        kind="choice",
        fallback="not this one: compare the two ranges at zeta = -0.3; where is the optimum there?",
    ),
    "01.T3": _t(
        "my_eq10(theta, zeta): the left-hand side of Eq. 10, zero at the optimum",
        None,
        kind="custom",
        judge=_judge_eq10,
        mistakes=lambda: [
            (lambda th, z: math.sin(th) ** 2 - 0.5, _EQ10_NOT_ZERO),
            (lambda th, z: 0.0, _EQ10_ZERO_EVERYWHERE),
        ],
        fallback=_EQ10_NOT_ZERO,
    ),
    "01.Y1": _t(
        "my_range(theta, zeta): the vacuum range with a landing height, math and numpy only (1e-9)",
        _vacuum_range,
        kind="function",
        probes=_RANGE_PROBES,
        atol=1e-9,
        rtol=1e-9,
        mistakes=lambda: [
            (lambda th, z: math.sin(2.0 * th), _RANGE_LEVEL),
            (lambda th, z: _own_range(th, z, sign=-1.0), _RANGE_SIGN),
            (lambda th, z: _own_range(th, z, root=-1.0), _RANGE_EARLY),
            (lambda th, z: _own_range(math.radians(th), z), _RANGE_RADIANS),
        ],
        where_wrong=_range_where_wrong,
        fallback="not yet: the range is x at the time the ball comes down to the height zeta",
    ),
    "01.Y2": _t(
        "my_best_angle(zeta): the angle of the longest my_range flight, in radians (1e-6)",
        lambda z: pl.optimum_angle(pl.Vacuum(), zeta=z).theta,
        kind="function",
        unit="rad",
        probes=_BEST_PROBES,
        atol=1e-6,
        rtol=0.0,
        mistakes=lambda: [
            (lambda z: math.pi / 4, _BEST_45),
            (lambda z: formulas.vacuum_max_range(z), _BEST_RANGE),
        ],
        near=(1e-3, "close, but not to 1e-6: tighten the search's tolerance (xatol)"),
        fallback="not yet: maximise your my_range over the angle at the zeta given, with a "
        "bounded search",
    ),
    "02.T1": _t(
        "ratio quadratic drag / linearized drag at which each optimum is 42 degrees (2 decimals)",
        lambda: _drags_for_42()[0] / _drags_for_42()[1],
        atol=0.01,
        rtol=0.0,
        mistakes=lambda: [
            (
                _drags_for_42()[1] / _drags_for_42()[0],
                "the ratio is inverted: the quadratic law's drag on top",
            ),
            (
                _drags_for_42()[0],
                "that is the quadratic law's drag alone; divide by the linearized one",
            ),
            (
                _drags_for_42()[1],
                "that is the linearized model's drag alone; the ratio is asked for",
            ),
            (
                pl.initial_slope(_linear_drag) / pl.initial_slope(_quadratic_drag),
                "that is the ratio of the initial slopes; the task asks for the ratio of the drags "
                "at 42 degrees",
            ),
        ],
        fallback="not yet: find each drag where its optimum angle is 42 degrees (in radians), "
        "then divide",
    ),
    "02.T2": _t(
        "effective alpha: linearized optimum = quadratic-law optimum at eps_D = 1 (4 decimals)",
        _effective_alpha,
        atol=1e-4,
        rtol=0.0,
        mistakes=lambda: [
            (
                1.0,
                "that is eps_D itself; the linearized model needs a smaller alpha "
                "for the same angle",
            )
        ],
        fallback="not yet: vary alpha until the linearized optimum equals the quadratic law's at "
        "eps_D = 1",
    ),
    "02.T3": _t(
        "initial slope of the quadratic law from your closed form (5 decimals)",
        lambda: pl.initial_slope(_quadratic_drag),
        unit="rad",
        atol=1e-5,
        rtol=0.0,
        mistakes=lambda: [
            (
                pl.initial_slope(_linear_drag),
                "that is the linearized model's slope (Eq. 13), not the quadratic law's",
            ),
            (pl.initial_slope(formulas.cohen_angle), "that is Cohen's Eq. 14, an approximation"),
            (
                4 * pl.initial_slope(_quadratic_drag),
                "off by a factor of 4: divide L1'(pi/4) by -L0''(pi/4)",
            ),
        ],
        fallback="not yet: check L1 (the first-order range) and its derivative at pi/4",
    ),
    "03.T1": _t(
        "smallest beta at which the 60-degree flight lands behind the thrower (3 decimals)",
        _behind_beta,
        atol=5e-4,
        rtol=0.0,
        mistakes=lambda: [
            (
                1.0,
                "that is 2 cos 60 degrees, from which the flight flies backwards for part of "
                "its turn; landing behind the thrower takes more lift",
            ),
            (_behind_beta(85.0), "that is for 85 degrees; the task is about 60"),
            (
                _branch_beta(),
                "that is where the printed branch fails at the optimum (task 3), not "
                "where the flight turns back",
            ),
        ],
        fallback="not yet: find where the range at 60 degrees changes sign, with a bracket "
        "around it",
    ),
    "03.T2": _t(
        "largest beta below which the printed Eq. 15 never jumps (4 decimals)",
        _no_jump_beta,
        atol=1e-4,
        rtol=0.0,
        mistakes=lambda: [
            (
                1.0,
                "that is where it first jumps at 0 or 90 degrees; sin + cos is larger in between",
            ),
            (1.0 / _no_jump_beta(), "inverted: beta is 1 over the largest value of sin + cos"),
            (
                _branch_beta(),
                "that is where it jumps at the optimum angle (task 3), not at any angle",
            ),
        ],
        fallback="not yet: find the largest value of sin + cos between 0 and 90 degrees",
    ),
    "03.T3": _t(
        "beta where the principal branch first fails at the optimum, your closed form (8 decimals)",
        _branch_beta,
        atol=1e-8,
        rtol=0.0,
        mistakes=lambda: [
            (
                _no_jump_beta(),
                "that is task 2's bound (any angle); at the optimum the angle is tied to beta",
            ),
            (_branch_beta() ** 2, "that is beta squared: take the square root"),
            (math.sqrt(4 - _branch_beta() ** 2), "the other root: beta is below 1 here"),
        ],
        fallback="not yet: combine the two conditions on cos theta and eliminate theta",
    ),
    "03.T4": _t(
        "Delta at eps_L = beta = 0.5, zeta = -0.3, in degrees (3 decimals)",
        lambda: _delta(-0.3),
        unit="deg",
        atol=1e-3,
        rtol=0.0,
        mistakes=lambda: [(_delta(0.0), "that is at zeta = 0; land at zeta = -0.3")],
        fallback="not yet: the quadratic law minus the linearized model, both with lift 0.5 "
        "at zeta = -0.3",
    ),
    "03.Y1": _t(
        "my_landing(beta, theta): (flight time, range) of Eq. 9 with lift alone (1e-6)",
        _lift_landing,
        kind="function",
        probes=_LANDING_PROBES,
        atol=1e-6,
        rtol=1e-6,
        mistakes=lambda: [
            (lambda b, th: _lift_landing(b, th)[::-1], _LANDING_SWAPPED),
            (_lift_landing_down, _LANDING_DOWN),
            (lambda b, th: (0.0, 0.0), _LANDING_LAUNCH),
            (lambda b, th: _lift_landing(b, math.radians(th)), _RANGE_RADIANS),
        ],
        where_wrong=_landing_where_wrong,
        near=(1e-3, _LANDING_NEAR),
        fallback="not yet: fly Eq. 9 with alpha = 0 (section 1) from the launch until y is "
        "back at 0",
    ),
    "04.T1": _t(
        "alpha^2 coefficient of the numerical Eq. 9 optimum at r = eq13_root (4 decimals)",
        lambda: _alpha_coefficient(2),
        atol=1e-4,
        rtol=0.0,
        mistakes=lambda: [
            (
                _alpha_coefficient(1),
                "that is the alpha coefficient (first order); the alpha^2 one is next",
            ),
            (
                _alpha_coefficient(2, _quadratic),
                "that is the quadratic law; the task asks for Eq. 9",
            ),
            (_alpha_coefficient(2, r=0.0), "that is at r = 0; use r = eq13_root"),
        ],
        fallback="not yet: the coefficient of alpha^2 of the linearized model's optimum, at the "
        "ratio eq13_root",
    ),
    "04.T2": _t(
        "(r linearized, r quadratic law) at which the optimum at alpha = 0.5 is 30 degrees (3 "
        "decimals)",
        _pair,
        kind="custom",
        judge=_judge_pair,
        mistakes=lambda: [
            (_pair()[::-1], _PAIR_SWAPPED),
            ((0.5 * _pair()[0], 0.5 * _pair()[1]), _PAIR_BETA),
            ((_pair()[0], 0.0), _PAIR_LINEAR),
        ],
        fallback="not yet: both at alpha = 0.5, the ratio r at which the optimum reaches "
        "30 degrees",
    ),
    "04.T3": _t(
        "optimum of Eq. 9 at alpha = 0.1, r = 1, zeta = -0.3, in degrees (4 decimals)",
        lambda: pl.optimum_angle(pl.LinearAero(alpha=0.1, beta=0.1), zeta=-0.3).theta_deg,
        unit="deg",
        atol=1e-4,
        rtol=0.0,
        mistakes=lambda: [
            (
                pl.optimum_angle(pl.LinearAero(alpha=0.1, beta=0.1)).theta_deg,
                "that is at zeta = 0; the task lands at zeta = -0.3",
            ),
            (
                pl.optimum_angle(pl.LinearAero(alpha=0.1), zeta=-0.3).theta_deg,
                "that is without lift: r = 1 means beta = alpha",
            ),
            (
                pl.optimum_angle(pl.QuadraticAero(eps_d=0.1, eps_l=0.1), zeta=-0.3).theta_deg,
                "that is the quadratic law; the task asks for Eq. 9 (linearized)",
            ),
        ],
        near=(
            6e-3,
            "close, but not to 4 decimals: give the angle with four digits after the point",
        ),
        fallback="not yet: the linearized model with drag 0.1 and lift r times that, landing at "
        "zeta = -0.3",
    ),
    "04.Y1": _t(
        "your fit: the alpha^2 coefficient of the numerical Eq. 9 optimum at r = 0.5 (4 decimals)",
        lambda: _eq13_coefficient(2),
        unit="rad",
        atol=1e-4,
        rtol=0.0,
        mistakes=lambda: [
            (
                _eq13_coefficient(1),
                "that is the alpha coefficient (first order); the alpha^2 one is next",
            ),
            (
                2 * _eq13_coefficient(2),
                "that is the second derivative, twice the coefficient of alpha^2",
            ),
            (
                _eq13_coefficient(3),
                "that is the alpha^3 coefficient: np.polyfit lists the highest power first",
            ),
            (_eq13_coefficient(2, r=0.0), "that is drag alone (r = 0); the fit is at r = 0.5"),
            (
                _alpha_coefficient(2, _quadratic, r=_FIT_R),
                "that is the quadratic law; the task asks for Eq. 9",
            ),
        ],
        near=(0.03, _FIT_NEAR),
        fallback="not yet: fit the optima of Eq. 9 at r = 0.5 against alpha and read the "
        "alpha^2 term",
    ),
    "05.T1": _t(
        "lowest order within 0.1 degrees of the numerical optimum at alpha = 0.5, r = 0.5",
        _lowest_order,
        kind="custom",
        judge=_judge_order,
        mistakes=lambda: [(_lowest_order() - 1, _ORDER_LOW), (_lowest_order() + 1, _ORDER_HIGH)],
        fallback=_ORDER_LOW,
    ),
    "05.T2": _t(
        "theta_1 at zeta = -0.3, r = 0.5, in radians per unit alpha (6 decimals)",
        lambda: _theta1(-0.3, 0.5),
        unit="rad",
        atol=1e-6,
        rtol=0.0,
        mistakes=lambda: [
            (_theta1(0.0, 0.5), "that is at zeta = 0 (Eq. 13); the task lands at zeta = -0.3"),
            (_theta1(-0.3, 0.0), "that is at r = 0 (drag only); use r = 0.5"),
            (
                _theta0(-0.3),
                "that is theta_0, the vacuum angle; theta_1 is the coefficient of alpha",
            ),
        ],
        fallback="not yet: the coefficient of alpha in the series at zeta = -0.3, r = 0.5",
    ),
    "05.T3": _t(
        "|c_8 / c_7| of the pure-lift coefficients (6 decimals)",
        _lift_ratio,
        atol=1e-6,
        rtol=0.0,
        mistakes=lambda: [
            (1.0 / _lift_ratio(), "inverted: c_8 on top"),
            (
                _lift_ratio(pure_lift=False),
                "that is for drag (beta^0 terms); pure lift is the beta^k term of order k",
            ),
        ],
        fallback="not yet: the "
        "coefficients of "
        "beta^8 and beta^7 of theta_opt, their ratio, its absolute value",
    ),
    "05.Y1": _t(
        "your T_1: the first-order flight time for a landing height zeta, a sympy expression in "
        "u, v, r, zeta",
        None,
        kind="custom",
        judge=_judge_t1,
        symbols=_T1_NAMES,
        samples=_T1_SAMPLES,
        mistakes=_t1_mistakes,
        fallback="not yet: expand y(T_0 + alpha T_1) = zeta to first order in alpha",
    ),
    "06.T1": _t(
        "run-up gamma at which a long jumper's optimum initial angle is 20 degrees (3 decimals)",
        _gamma_for_20,
        atol=1e-3,
        rtol=0.0,
        mistakes=lambda: [
            (_gamma_for_20(0.0), "that is at zeta = 0; a long jumper lands at zeta = -0.3")
        ],
        near=(0.011, "close, but not to 3 decimals: give gamma with three digits after the point"),
        fallback="not yet: raise gamma until the optimum initial angle (theta, not psi) is 20 "
        "degrees at zeta = -0.3",
    ),
    "06.T2": _t(
        "L(psi) at zeta = 0 as a sympy expression in g_ and psi_",
        None,
        kind="custom",
        judge=_judge_l,
        mistakes=lambda: [
            (_GAMMA * sp.sin(_PSI), _L_ZETA),
            ((_GAMMA + sp.cos(_PSI)) * sp.sin(_PSI), _L_HALF),
            (sp.Symbol("x") * _PSI, _L_SYMBOLS),
        ],
        fallback=_L_ZETA,
    ),
    "06.Y1": _t(
        "my_runup_range(psi, gamma, zeta): the range of Eqs. 17-18 in units of w^2/g, your "
        "own code",
        _runup_range,
        kind="function",
        probes=_RUNUP_PROBES,
        atol=1e-9,
        rtol=1e-9,
        mistakes=lambda: [
            (lambda p, g, z: _runup_range_own(p, g, z, run=0.0), _RUNUP_NO_V),
            (lambda p, g, z: _runup_range_own(p, g, 0.0), _RUNUP_LEVEL),
            (lambda p, g, z: _runup_range_own(p, g, z, sign=-1.0), _RUNUP_SIGN),
            (lambda p, g, z: _runup_range_own(p, g, z, swap=True), _RUNUP_SWAP),
            (lambda p, g, z: _runup_range_own(math.radians(p), g, z), _RUNUP_RADIANS),
        ],
        fallback="not yet: compare your launch velocity with Eq. 17 and your flight time with "
        "lesson 01's, down to the height zeta",
    ),
    "06.Y2": _t(
        "my_best_psi(gamma, zeta): the projection angle of the longest run-up range, "
        "radians (1e-4)",
        lambda g, z: runup.optimum(g, z).psi,
        kind="function",
        probes=_BEST_PSI_PROBES,
        unit="rad",
        atol=1e-4,
        rtol=0.0,
        mistakes=lambda: [
            (lambda g, z: runup.optimum(g, z).theta, _BEST_PSI_THETA),
            (lambda g, z: runup.optimum(0.0, z).psi, _BEST_PSI_FIXED),
            (lambda g, z: runup.optimum(g, z).range, _BEST_PSI_RANGE),
        ],
        near=(0.01, _BEST_PSI_NEAR),
        fallback="not yet: search psi between 0 and 90 degrees for the largest value of your range",
    ),
    "07.T1": _t(
        "altitude (m) at which the 46 m/s, 2000 rpm fly ball at its optimum gains 10 m "
        "(nearest 10 m)",
        _altitude_for_gain,
        atol=10.0,
        rtol=0.0,
        mistakes=lambda: [
            (
                _altitude_for_gain(at_angle=28.0),
                "that is for the fixed 28-degree launch; the task "
                "asks for the fly ball at its optimum angle at each altitude",
            ),
            (_altitude_for_gain(spin=0.0), "that fly ball has no backspin: keep the 2000 rpm"),
            (_altitude_for_gain() / 1000.0, "the altitude is asked in metres, not km"),
        ],
        near=(
            60.0,
            "close, but not to the nearest 10 m: round the altitude to tens of metres, "
            "not hundreds",
        ),
        fallback="not yet: the longest range at the altitude minus the longest at sea level, "
        "both with 2000 rpm of backspin, must be 10 m",
    ),
    "07.T2": _t(
        "optimum angle (degrees) of a ball like the batted baseball but twice as heavy (2 "
        "decimals)",
        _heavy_ball_angle,
        unit="deg",
        atol=0.01,
        rtol=0.0,
        mistakes=lambda: [
            (_heavy_ball_angle(mass_factor=1.0), "that is the baseball itself: double its mass"),
            (_heavy_ball_angle(mass_factor=0.5), "that ball is half as heavy: double the mass"),
            (
                _heavy_ball_angle(release_height=0.0),
                "your ball leaves from the ground: give it the baseball's 1 m release height",
            ),
        ],
        near=(0.06, "close, but not to 2 decimals: give the angle with two digits after the point"),
        fallback="not yet: the quadratic-law optimum of your projectile, without spin",
    ),
    "07.T3": _t(
        "slope dq/dtheta of the run-up model, women's shot put at 36 degrees, m/s per radian (2 "
        "decimals)",
        _shot_slope,
        atol=0.01,
        rtol=0.0,
        mistakes=lambda: [
            (math.radians(_shot_slope()), "that is per degree; the task asks for m/s per radian"),
            (
                _shot_slope("shot put (men)", 37.0),
                "that is the men's shot at 37 degrees (section 5)",
            ),
            (
                _shot_slope(angle_deg=37.0),
                "that is at 37 degrees; the women's preset is thrown at 36",
            ),
        ],
        fallback="not yet: differentiate Eq. 18 (in SI, with the preset's V and w in m/s) with "
        "respect to the angle in radians, at 36 degrees",
    ),
    "07.Y1": _t(
        "my_eps_d(mass, c_d, diameter, rho, speed, g): eps_D of Eqs. 3 and 6 in SI",
        _eps_d_si,
        kind="function",
        atol=0.0,
        rtol=1e-9,
        probes=_EPS_PROBES,
        mistakes=lambda: [
            (lambda m, c, d, r, v, g: 4 * _eps_d_si(m, c, d, r, v, g), _EPS_RADIUS),
            (lambda m, c, d, r, v, g: _eps_d_si(m, c, d, r, v, g) / g, _EPS_G2),
            (lambda m, c, d, r, v, g: 2 * _eps_d_si(m, c, d, r, v, g), _EPS_HALF),
            (lambda m, c, d, r, v, g: _eps_d_si(m, c, d, r, v, g) / v, _EPS_SQUARE),
        ],
        fallback="not yet: Eq. 3 gives k from the air density, the drag coefficient and the "
        "cross-section; Eq. 6 compares k q^2 with the weight",
    ),
    "07.Y2": _t(
        "C_D that carries the TrackMan drive its measured 251.5 m by the quadratic law (3 "
        "decimals)",
        _fitted_cd,
        atol=1e-3,
        rtol=0.0,
        mistakes=lambda: [
            (
                _fitted_cd(model="linear"),
                "that is the linearized model's C_D; fit the quadratic law",
            ),
            (
                _fitted_cd(target=275.0),
                "275 is the carry in yards; the measured carry in metres is 251.5",
            ),
            (
                _fitted_cd(spin=2686.0 * 2 * math.pi / 60),
                "the spin goes in in rpm (2686), not in rad/s",
            ),
            (
                sports.PRESETS["golf ball (driver)"].drag_coefficient,
                "that is the preset's estimate: find the C_D at which the predicted carry is the "
                "measured one",
            ),
        ],
        near=(6e-3, "close, but not to 3 decimals: give C_D with three digits after the point"),
        fallback="not yet: vary drag_coefficient until the quadratic law's carry equals the "
        "measured one",
    ),
}

CHECKS.update(build01_02.checks(_t))  # lesson 02's Your-turn cells: the student builds the methods
CHECKS.update(build04_07.CHECKS)      # lessons 04, 06, 07: the checks that replace earlier ones
CHECKS.update(BUILT_03_05)            # lessons 03 and 05's method cells (build03_05.py)
