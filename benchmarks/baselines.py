"""Two baselines for projlib's ``optimum_angle``, for the same physics.

Both use the dimensionless equations of the paper (Tsuboi, "Projection Angles
of Projectiles in Sports"):

* quadratic law, Eq. 4:  du/dt = -eps_D q u - eps_L q v,
                         dv/dt = -eps_D q v + eps_L q u - 1,   q = |(u, v)|;
* linearized law, Eq. 9: du/dt = -alpha u - beta v,  dv/dt = -alpha v + beta u - 1
  (integrated numerically here too, as the paper did for its Figure 1);
* vacuum: du/dt = 0, dv/dt = -1.

Launch from (0, 0) with velocity (gamma + cos psi, sin psi) (gamma = V/w, the
run-up model of Sec. 4, Eq. 17; gamma = 0 is the ordinary launch at angle
theta = psi with speed 1).  Landing is the first downward crossing of
y = zeta.  The optimum is taken over psi in [0, pi/2]; the ground angle is
theta = atan2(sin psi, gamma + cos psi) (Eq. 21).

``paper_method``
    The paper's numerical method (Sec. 3.2, the paragraph on Figure 1):
    classical fourth-order Runge-Kutta with dt = 1e-3, the projection angle
    varied from pi/4 in steps of pi/100 (1.8 deg) over [0, pi/2] (51 angles),
    the optimum being the grid angle of largest range.  Implementation:
    vectorised numpy -- the 51 flights are stepped together as arrays of
    shape (51,), one RK4 step for all angles per loop iteration, until every
    flight has landed.  The landing point is the linear interpolation between
    the two steps bracketing the downward crossing of y = zeta
    (y_n >= zeta > y_{n+1}).  A flight that goes down (v < 0) while below
    zeta without ever having reached it (zeta > 0, apex too low) never lands
    and is excluded.

``straightforward``
    What one writes with scipy: ``solve_ivp`` (RK45 at its default
    tolerances rtol = 1e-3, atol = 1e-6; or DOP853 with rtol = 1e-12,
    atol = 1e-14 when ``tight``) with a terminal landing event on
    y - zeta, direction -1, and ``minimize_scalar(method="bounded",
    bounds=(0, pi/2))`` on -range (xatol = scipy's default 1e-5, or 1e-10
    when ``tight``).

    The landing event at t = 0.  When zeta = 0 the event function y - zeta is
    exactly 0 at launch.  scipy fires a direction -1 event only across a step
    whose start has g >= 0 and whose end has g <= 0, so an ascending flight
    does not trigger it at t = 0; but a flight that lands within the first
    step (a grazing launch) would, and the root finder (brentq on the dense
    output, started at g(0) = 0) would then return t = 0, i.e. a range of 0.
    Our choice: the event function returns the sign the flight has just
    after launch instead of the exact 0 at t = 0 (+1: it starts at y = zeta
    going up or level; for zeta != 0 the true value -zeta is returned).  The
    root finder then brackets the true landing inside the first step, and
    nothing changes for t > 0: no offset of zeta, no second integration.
    Flights that never reach zeta > 0 are stopped by a second terminal
    event at y = zeta - 1 (falling past), and count as range 0 for the
    minimiser (every feasible range here is positive).
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

import projlib as pl

HALF_PI = 0.5 * math.pi
#: The paper's grid: from pi/4 in steps of pi/100 over [0, pi/2] -> 51 angles.
PAPER_GRID = np.clip(0.25 * np.pi + np.arange(-25, 26) * (np.pi / 100.0), 0.0, HALF_PI)
PAPER_DT = 1e-3
#: Give up a flight of the paper's method after this long (dimensionless time).
PAPER_T_MAX = 200.0
#: End of the time span given to solve_ivp (a terminal event ends it long before).
IVP_T_MAX = 200.0

DEFAULT = {"method": "RK45"}                                   # rtol 1e-3, atol 1e-6
TIGHT = {"method": "DOP853", "rtol": 1e-12, "atol": 1e-14}
TIGHT_XATOL = 1e-10


@dataclass(frozen=True)
class BaselineOptimum:
    """Result of a baseline: optimum angles (rad), range at the optimum, cost."""

    theta: float          # ground launch angle
    psi: float            # projection angle (= theta when gamma = 0)
    range: float
    evaluations: int      # number of flights integrated
    method: str


def _coefficients(model):
    """(kind, drag, lift) of a projlib model."""
    if isinstance(model, pl.QuadraticAero):
        return "quadratic", float(model.eps_d), float(model.eps_l)
    if isinstance(model, pl.LinearAero):
        return "linear", float(model.alpha), float(model.beta)
    if isinstance(model, pl.Vacuum):
        return "vacuum", 0.0, 0.0
    raise TypeError(f"model must be Vacuum, LinearAero or QuadraticAero, got {model!r}")


def ground_angle(psi, gamma):
    """theta = atan2(sin psi, gamma + cos psi) (Eq. 21)."""
    return math.atan2(math.sin(psi), gamma + math.cos(psi))


# ---------------------------------------------------------------------------
# (a) the paper's method: RK4, dt = 1e-3, 51-angle grid, vectorised over angles
# ---------------------------------------------------------------------------

def _accel(kind, cd, cl):
    """Vectorised right-hand side (du/dt, dv/dt) as a function of arrays u, v."""
    if kind == "quadratic":
        def f(u, v):
            q = np.sqrt(u * u + v * v)
            return -q * (cd * u + cl * v), q * (cl * u - cd * v) - 1.0
    elif kind == "linear":
        def f(u, v):
            return -cd * u - cl * v, cl * u - cd * v - 1.0
    else:
        def f(u, v):
            return np.zeros_like(u), -np.ones_like(v)
    return f


def paper_ranges(model, zeta=0.0, gamma=0.0, psis=PAPER_GRID, dt=PAPER_DT,
                 t_max=PAPER_T_MAX):
    """Ranges of the flights launched at the projection angles ``psis``.

    Classical RK4 with step ``dt`` on (x, y, u, v), all angles at once;
    landing by linear interpolation between the two steps bracketing the
    downward crossing of y = zeta.  Returns an array of ranges, with -inf
    for flights that never land (within ``t_max``).
    """
    kind, cd, cl = _coefficients(model)
    f = _accel(kind, cd, cl)
    psis = np.asarray(psis, dtype=float)
    u = gamma + np.cos(psis)
    v = np.sin(psis)
    x = np.zeros_like(u)
    y = np.zeros_like(u)
    rng = np.full_like(u, -np.inf)
    active = np.ones(u.shape, dtype=bool)
    h2, h6 = 0.5 * dt, dt / 6.0
    for _ in range(int(math.ceil(t_max / dt))):
        a1u, a1v = f(u, v)
        u2 = u + h2 * a1u
        v2 = v + h2 * a1v
        a2u, a2v = f(u2, v2)
        u3 = u + h2 * a2u
        v3 = v + h2 * a2v
        a3u, a3v = f(u3, v3)
        u4 = u + dt * a3u
        v4 = v + dt * a3v
        a4u, a4v = f(u4, v4)
        xn = x + h6 * (u + 2.0 * (u2 + u3) + u4)
        yn = y + h6 * (v + 2.0 * (v2 + v3) + v4)
        u = u + h6 * (a1u + 2.0 * (a2u + a3u) + a4u)
        v = v + h6 * (a1v + 2.0 * (a2v + a3v) + a4v)
        landed = active & (y >= zeta) & (yn < zeta)
        if landed.any():
            s = (y[landed] - zeta) / (y[landed] - yn[landed])
            rng[landed] = x[landed] + s * (xn[landed] - x[landed])
            active &= ~landed
        # never reached zeta (> 0) and already going down below it: no landing
        active &= ~((yn < zeta) & (v < 0.0) & (y < zeta))
        x, y = xn, yn
        if not active.any():
            break
    return rng


def paper_method(model, zeta=0.0, gamma=0.0):
    """The paper's optimum: grid angle (pi/4 +- k pi/100) of the longest RK4 flight."""
    rng = paper_ranges(model, zeta, gamma)
    k = int(np.argmax(rng))
    if not np.isfinite(rng[k]):
        raise pl.NoLandingError(f"no grid angle lands at zeta = {zeta:g}")
    psi = float(PAPER_GRID[k])
    return BaselineOptimum(theta=ground_angle(psi, gamma), psi=psi, range=float(rng[k]),
                           evaluations=len(PAPER_GRID), method="paper: RK4 dt=1e-3, 1.8 deg grid")


# ---------------------------------------------------------------------------
# (b) the straightforward scipy method: solve_ivp + event, minimize_scalar
# ---------------------------------------------------------------------------

def _rhs(kind, cd, cl):
    if kind == "quadratic":
        def rhs(t, s):
            u, v = s[2], s[3]
            q = math.sqrt(u * u + v * v)
            return [u, v, -q * (cd * u + cl * v), q * (cl * u - cd * v) - 1.0]
    elif kind == "linear":
        def rhs(t, s):
            u, v = s[2], s[3]
            return [u, v, -cd * u - cl * v, cl * u - cd * v - 1.0]
    else:
        def rhs(t, s):
            return [s[2], s[3], 0.0, -1.0]
    return rhs


def _events(zeta):
    at_launch = 1.0 if zeta == 0.0 else -zeta     # sign of y - zeta just after launch

    def landing(t, s):
        return s[1] - zeta if t > 0.0 else at_launch
    landing.terminal = True
    landing.direction = -1
    if zeta <= 0.0:
        return [landing]

    def falling_past(t, s):                      # never reached zeta > 0: give up
        return s[1] - (zeta - 1.0)
    falling_past.terminal = True
    falling_past.direction = -1
    return [landing, falling_past]


def ivp_range(model, psi, zeta=0.0, gamma=0.0, tight=False, **solver):
    """Range of one flight with solve_ivp and a terminal landing event.

    Returns ``None`` when the flight never comes down to zeta.
    """
    kind, cd, cl = _coefficients(model)
    opts = dict(TIGHT if tight else DEFAULT)
    opts.update(solver)
    s0 = [0.0, 0.0, gamma + math.cos(psi), math.sin(psi)]
    sol = solve_ivp(_rhs(kind, cd, cl), (0.0, IVP_T_MAX), s0, events=_events(zeta), **opts)
    if sol.status < 0:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    if len(sol.t_events[0]) == 0:
        return None
    return float(sol.y_events[0][0][0])


def straightforward(model, zeta=0.0, gamma=0.0, tight=False):
    """solve_ivp (RK45 default, or DOP853 1e-12/1e-14) + minimize_scalar(bounded)."""
    count = [0]

    def objective(psi):
        count[0] += 1
        r = ivp_range(model, psi, zeta, gamma, tight)
        return 0.0 if r is None else -r

    options = {"xatol": TIGHT_XATOL} if tight else {}
    res = minimize_scalar(objective, bounds=(0.0, HALF_PI), method="bounded", options=options)
    if not res.success:
        raise RuntimeError(f"minimize_scalar failed: {res.message}")
    psi = float(res.x)
    name = ("straightforward tight: DOP853 1e-12/1e-14, xatol 1e-10" if tight
            else "straightforward: RK45 default, bounded Brent default")
    return BaselineOptimum(theta=ground_angle(psi, gamma), psi=psi, range=float(-res.fun),
                           evaluations=count[0], method=name)


def straightforward_tight(model, zeta=0.0, gamma=0.0):
    return straightforward(model, zeta, gamma, tight=True)
