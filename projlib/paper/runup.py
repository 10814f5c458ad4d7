"""The extended projection model: a throw or jump from a moving platform (Sec. 4).

A point mass is projected with speed ``w`` at the *projection angle* ``psi``
from a platform moving horizontally at speed ``V >= 0`` (the run-up).  Its
velocity over the ground is the vector sum (Eq. 17), so the *initial angle*
``theta`` and the launch speed ``q_i`` both depend on ``psi`` (Eqs. 18, 21).
Flight is in vacuum.

Units (erratum 12): everything is in units of the relative speed ``w`` --
speeds in ``w``, lengths in ``w**2/g``, times in ``w/g``; the landing height
``zeta`` (landing minus launch height) is in ``w**2/g`` too.  The run-up enters
only through the speed ratio ``gamma = V/w >= 0``; ``gamma = 0`` is the
ordinary projection model.  Angles are radians.

The optimum projection angle solves the cubic Eq. 19 for ``c = cos(psi)``::

    2 gamma c**3 + (gamma**2 + 2 - 2 zeta) c**2 + 2 zeta - 1 = 0.

On ``0 <= c <= 1`` (for ``gamma >= 0`` and ``zeta < 1/2``) its left side rises
strictly from ``2 zeta - 1 < 0`` to ``(1 + gamma)**2 > 0`` (its derivative
``6 gamma c**2 + 2 (gamma**2 + 2 - 2 zeta) c`` is positive for ``c > 0``), so
there is exactly one root there, and it is the optimum.  The paper's closed
form Eq. 20 gives this root, but it is 0/0 at ``gamma = 0``, loses digits
when its arccos argument is near -1 (small or large ``gamma``, very negative
``zeta``), and near +1 (``gamma`` near 1 with ``zeta`` near 0) that argument
rounds past 1 and gives NaN unless clipped (erratum 13).
:func:`optimum` therefore uses Eq. 20 only where it was measured to be
accurate to a few units in the last place and a safeguarded Newton iteration
on Eq. 19 elsewhere.

Its limits GAMMA_MAX and ZETA_MIN are projlib.core.limits', shared with optimum_angle.  It
imports no other projlib physics (and scipy only lazily, in
:func:`brute_force_optimum`).
"""
import math
from dataclasses import dataclass

from ..core.limits import (  # one range per parameter, shared with optimum
    EQ20_GAMMA_MIN,
    GAMMA_MAX,
    ZETA_MIN,
)
from ..core.validate import check_angle, check_real, fmt
from ..errors import ConvergenceError, NoLandingError, ParameterError

__all__ = [
    "GAMMA_MAX", "ZETA_MIN", "RunUpOptimum",
    "launch_velocity", "launch_angle", "projection_angle", "launch_speed",
    "max_launch_angle", "flight_time_for_psi", "range_for_psi", "range_slope",
    "stationary_cubic", "eq20_cos_psi", "eq20_is_accurate",
    "optimum", "brute_force_optimum",
]


# Eq. 20 is used where x = cos(phi) + 1 = 54 gamma**2 (1 - 2 zeta) /
# (gamma**2 + 2 - 2 zeta)**3, which lies in (0, 2], is at least _EQ20_X_LOW
# (x -> 0 is phi -> pi, where 2 cos(phi/3) - 1 cancels; x = 2 only at gamma = 1,
# zeta = 0, harmless once the arccos argument is clipped to 1).  Chosen by
# measurement against a 40-digit root over gamma in [1e-10, 1e4] and
# zeta in [-5, 0.49]: Eq. 20 is within 4 ulps of the true psi for x >= 0.8
# (5.5 ulps from x = 0.5, 26 from 0.2, 1e4 from 1e-3, 1e12 below 1e-8); the Newton
# route is within 3 ulps everywhere.
_EQ20_X_LOW = 0.8


def _gamma(gamma):
    return check_real("gamma", gamma, 0.0, GAMMA_MAX)


def _zeta(zeta):
    """zeta for an optimum: strictly below 1/2."""
    z = check_real("zeta", zeta, ZETA_MIN, math.inf, allowed=f"[{fmt(ZETA_MIN)}, 0.5)")
    if z >= 0.5:
        raise ParameterError(
            "zeta must be < 0.5 (in units of w**2/g: a landing at or above the apex "
            f"w**2/(2g) of a vertical projection has no optimum), got {z!r}")
    return z


def _zeta_flight(zeta):
    """zeta for a single flight: at most 1/2 (higher is never reached)."""
    return check_real("zeta", zeta, ZETA_MIN, 0.5)


# --------------------------------------------------------------------------
# Kinematics of the launch: Eqs. 17, 18, 21
# --------------------------------------------------------------------------

def launch_velocity(gamma, psi):
    """Initial velocity over the ground, Eq. 17.

    u_i = gamma + cos(psi),  v_i = sin(psi)   (in units of w).

    Parameters
    ----------
    gamma : float
        Speed ratio V/w, in [0, 1000].
    psi : float
        Projection angle relative to the platform, radians, in [0, pi/2].

    Returns
    -------
    (u_i, v_i) : tuple of float
        Horizontal and vertical launch velocity, in units of w.

    Examples
    --------
    >>> launch_velocity(0.5, 0.0)
    (1.5, 0.0)
    """
    g = _gamma(gamma)
    p = check_angle("psi", psi)
    return (g + math.cos(p), math.sin(p))


def launch_angle(gamma, psi):
    """Initial angle theta over the ground for projection angle psi, Eq. 21.

    tan(theta) = sin(psi) / (gamma + cos(psi)), evaluated with atan2.

    Parameters
    ----------
    gamma : float
        Speed ratio V/w, in [0, 1000].
    psi : float
        Projection angle, radians, in [0, pi/2].

    Returns
    -------
    float
        theta in radians, in [0, atan(1/gamma)]; theta <= psi, equal when gamma = 0.

    Examples
    --------
    >>> round(math.degrees(launch_angle(1.0, math.pi / 2)), 6)
    45.0
    """
    g = _gamma(gamma)
    p = check_angle("psi", psi)
    return math.atan2(math.sin(p), g + math.cos(p))


def max_launch_angle(gamma):
    """Largest initial angle reachable with psi in [0, pi/2]: atan(1/gamma).

    theta rises strictly with psi (d theta/d psi has the sign of 1 + gamma cos psi),
    so psi = pi/2 gives the largest theta: pi/2 at gamma = 0, 45 deg at gamma = 1.

    Examples
    --------
    >>> round(math.degrees(max_launch_angle(1.0)), 6)
    45.0
    """
    g = _gamma(gamma)
    return math.atan2(1.0, g)


def _theta(gamma, theta):
    t = check_angle("theta", theta)
    t_max = math.atan2(1.0, gamma)
    if t > t_max:
        raise ParameterError(
            f"theta must be in [0, atan(1/gamma)] = [0, {t_max!r}] rad "
            f"(0 to {math.degrees(t_max)!r} deg) for gamma = {gamma!r}, the initial angles "
            f"reachable with psi in [0, pi/2]; got {t!r} rad ({math.degrees(t)!r} deg)")
    return t


def projection_angle(gamma, theta):
    """Projection angle psi giving the initial angle theta: the inverse of Eq. 21.

    From the velocity triangle, sin(psi - theta) = gamma sin(theta), so
    psi = theta + asin(gamma sin(theta)).

    Parameters
    ----------
    gamma : float
        Speed ratio V/w, in [0, 1000].
    theta : float
        Initial angle, radians, in [0, atan(1/gamma)] (see :func:`max_launch_angle`).

    Returns
    -------
    float
        psi in radians, in [0, pi/2].

    Examples
    --------
    >>> round(math.degrees(projection_angle(1.0, math.pi / 4)), 6)
    90.0
    """
    g = _gamma(gamma)
    t = _theta(g, theta)
    return min(t + math.asin(min(1.0, g * math.sin(t))), math.pi / 2)


def launch_speed(gamma, theta):
    """Launch speed over the ground as a function of the initial angle, Eq. 18.

    q_i(theta) = gamma cos(theta) + sqrt(1 - gamma**2 sin(theta)**2)   (units of w),

    a decreasing function of theta: the run-up helps most a flat launch.

    Parameters
    ----------
    gamma : float
        Speed ratio V/w, in [0, 1000].
    theta : float
        Initial angle, radians, in [0, atan(1/gamma)]; larger angles need psi > pi/2
        and raise ParameterError.

    Returns
    -------
    float
        q_i in units of w, between sqrt(1 + gamma**2) and 1 + gamma.

    Examples
    --------
    >>> launch_speed(0.5, 0.0)
    1.5
    >>> round(launch_speed(1.0, math.pi / 4), 12) == round(math.sqrt(2), 12)
    True
    """
    g = _gamma(gamma)
    t = _theta(g, theta)
    gs = g * math.sin(t)
    return g * math.cos(t) + math.sqrt(max(0.0, (1.0 - gs) * (1.0 + gs)))


# --------------------------------------------------------------------------
# Vacuum flight with the launch velocity of Eq. 17
# --------------------------------------------------------------------------

def flight_time_for_psi(gamma, psi, zeta=0.0):
    """Flight time in vacuum to the landing height zeta, for projection angle psi.

    T = v_i + sqrt(v_i**2 - 2 zeta)   (units of w/g), with v_i = sin(psi) (Eq. 17):
    the later (descending) crossing of y = zeta.

    Parameters
    ----------
    gamma : float
        Speed ratio V/w, in [0, 1000] (T does not depend on it; validated for symmetry).
    psi : float
        Projection angle, radians, in [0, pi/2].
    zeta : float
        Landing minus launch height in units of w**2/g, in [-1000, 0.5].

    Raises
    ------
    NoLandingError
        If the apex v_i**2/2 is below zeta.

    Examples
    --------
    >>> round(flight_time_for_psi(0.0, math.pi / 2), 12)
    2.0
    """
    _gamma(gamma)
    p = check_angle("psi", psi)
    z = _zeta_flight(zeta)
    v = math.sin(p)
    disc = v * v - 2.0 * z
    if disc < 0.0:
        raise NoLandingError(
            f"the flight with psi = {p!r} rad ({math.degrees(p)!r} deg) rises only to "
            f"{v * v / 2!r} w**2/g and never comes down to zeta = {z!r}")
    return v + math.sqrt(disc)


def range_for_psi(gamma, psi, zeta=0.0):
    """Horizontal range in vacuum for projection angle psi (zeroth order of Sec. 2).

    L = u_i (v_i + sqrt(v_i**2 - 2 zeta))   (units of w**2/g),
    with (u_i, v_i) = (gamma + cos psi, sin psi) from Eq. 17.

    Parameters
    ----------
    gamma : float
        Speed ratio V/w, in [0, 1000].
    psi : float
        Projection angle, radians, in [0, pi/2].
    zeta : float
        Landing minus launch height in units of w**2/g, in [-1000, 0.5].

    Returns
    -------
    float
        The range, in units of w**2/g, measured over the ground from the release point.

    Raises
    ------
    NoLandingError
        If the apex sin(psi)**2/2 is below zeta.

    Examples
    --------
    >>> round(range_for_psi(0.0, math.pi / 4), 12)
    1.0
    """
    u, _ = launch_velocity(gamma, psi)
    return u * flight_time_for_psi(gamma, psi, zeta)


def range_slope(gamma, psi, zeta=0.0):
    """dL/dpsi of :func:`range_for_psi`, analytic.

    With s = sqrt(v**2 - 2 zeta):  dL/dpsi = (v + s) (u cos(psi) - s sin(psi)) / s.
    Its zero is the stationary condition Eq. 10 before squaring, hence Eq. 19.

    Raises
    ------
    NoLandingError
        If the flight does not reach zeta, or grazes it (s = 0, infinite slope).

    Examples
    --------
    >>> abs(range_slope(0.0, math.pi / 4)) < 1e-15
    True
    """
    g = _gamma(gamma)
    p = check_angle("psi", psi)
    z = _zeta_flight(zeta)
    c, v = math.cos(p), math.sin(p)
    disc = v * v - 2.0 * z
    if disc <= 0.0:
        raise NoLandingError(
            f"the flight with psi = {p!r} rad does not come down through zeta = {z!r} "
            "(dL/dpsi is undefined there)")
    s = math.sqrt(disc)
    return (v + s) * ((g + c) * c - s * v) / s


def _slope_sign_function(gamma, zeta):
    """A function with the sign of dL/dpsi and the same zero, finite on the feasible set."""
    def h(p):
        c, v = math.cos(p), math.sin(p)
        s = math.sqrt(max(0.0, v * v - 2.0 * zeta))
        return (gamma + c) * c - s * v
    return h


# --------------------------------------------------------------------------
# The optimum: Eqs. 19-21
# --------------------------------------------------------------------------

def stationary_cubic(gamma, zeta, c):
    """Left side of Eq. 19 at c = cos(psi).

    2 gamma c**3 + (gamma**2 + 2 - 2 zeta) c**2 + 2 zeta - 1.

    Zero at the optimum; negative for smaller c (larger psi), positive for larger.

    Examples
    --------
    >>> abs(stationary_cubic(0.0, 0.0, math.sqrt(0.5))) < 1e-15
    True
    """
    g = _gamma(gamma)
    z = _zeta(zeta)
    c = check_real("c", c, 0.0, 1.0)
    return (2.0 * g * c + (g * g + 2.0 - 2.0 * z)) * c * c - (1.0 - 2.0 * z)


def _eq20_x(g, z):
    """54 gamma**2 (1 - 2 zeta) / (gamma**2 + 2 - 2 zeta)**3 = cos(phi) + 1, in (0, 2]."""
    b = g * g + 2.0 - 2.0 * z
    return 54.0 * g * g * (1.0 - 2.0 * z) / (b * b * b)


def eq20_cos_psi(gamma, zeta=0.0):
    """cos(psi_opt) by the paper's closed form Eq. 20, evaluated literally in floating point.

    cos(psi) = (gamma**2 + 2 - 2 zeta) / (6 gamma) (2 cos(phi/3) - 1),
    cos(phi) = 54 gamma**2 (1 - 2 zeta) / (gamma**2 + 2 - 2 zeta)**3 - 1.

    Kept for teaching: it shows erratum 13.  The only repair is that an arccos
    argument rounded past +1 or -1 is clipped (it is <= 1 in exact arithmetic,
    equal to 1 only at gamma = 1, zeta = 0).  Use :func:`optimum` for numbers.

    Parameters
    ----------
    gamma : float
        Speed ratio V/w, in [1e-100, 1000]; gamma = 0 is 0/0 (the vacuum limit is
        cos(psi)**2 = (1 - 2 zeta)/(2 - 2 zeta)).
    zeta : float
        Landing height in units of w**2/g, in [-1000, 0.5).

    Examples
    --------
    >>> round(eq20_cos_psi(1.0, 0.0), 12)      # psi = 60 deg
    0.5
    """
    g = check_real("gamma", gamma, EQ20_GAMMA_MIN, GAMMA_MAX)
    z = _zeta(zeta)
    b = g * g + 2.0 - 2.0 * z
    cos_phi = 54.0 * g * g * (1.0 - 2.0 * z) / b ** 3 - 1.0
    phi = math.acos(min(1.0, max(-1.0, cos_phi)))
    return b / (6.0 * g) * (2.0 * math.cos(phi / 3.0) - 1.0)


def eq20_is_accurate(gamma, zeta=0.0):
    """Whether :func:`optimum` uses Eq. 20 at (gamma, zeta): the switching rule.

    True when x >= 0.8, where x = cos(phi) + 1 = 54 gamma**2 (1 - 2 zeta) /
    (gamma**2 + 2 - 2 zeta)**3 is in (0, 2]; that is, when the arccos argument in
    Eq. 20 is at least -0.2.  At zeta = 0 this is 0.383 <= gamma <= 2.22.
    As x -> 0 (gamma -> 0 or infinity, zeta -> -infinity) phi -> pi and
    2 cos(phi/3) - 1 cancels catastrophically: measured errors in psi of 26 ulps
    at x = 0.2, 1e4 ulps at x = 1e-3 and 1e12 ulps (0.4 deg at gamma = 1e-8,
    zeta = 0) below.  Near x = 2 (gamma = 1, zeta = 0) the arccos argument rounds
    past 1 (by up to 4 ulps), which would give NaN; clipped to 1 the formula is
    accurate there, because cos(phi/3) is flat where arccos is steep.  Inside the
    band psi is within 4 ulps of a 40-digit reference.

    Examples
    --------
    >>> eq20_is_accurate(0.5), eq20_is_accurate(1.0), eq20_is_accurate(1e-8)
    (True, True, False)
    """
    g = _gamma(gamma)
    z = _zeta(zeta)
    if g == 0.0:
        return False
    return _eq20_x(g, z) >= _EQ20_X_LOW


def _newton(f, df, lo, hi, x, maxiter=200):
    """Safeguarded Newton for a monotone f with a sign change on [lo, hi].

    Keeps a bracket (f(lo) and f(hi) of opposite sign); a Newton step that
    leaves it is replaced by bisection.  Stops when the iterate no longer moves
    or the bracket is a single ulp wide.
    """
    flo = f(lo)
    inc = flo < 0.0  # f increasing
    for _ in range(maxiter):
        fx = f(x)
        if fx == 0.0:
            return x
        if (fx < 0.0) == inc:
            lo = x
        else:
            hi = x
        d = df(x)
        x_new = x - fx / d if d != 0.0 else 0.5 * (lo + hi)
        if not (lo < x_new < hi):
            x_new = 0.5 * (lo + hi)
        if x_new == x or hi - lo <= 2.0 * math.ulp(max(abs(lo), abs(hi))):
            # pick the better of the two neighbours
            return min((x_new, lo, hi, x), key=lambda t: abs(f(t)))
        x = x_new
    raise ConvergenceError(f"Newton iteration on Eq. 19 did not converge in {maxiter} steps "
                           f"(bracket [{lo!r}, {hi!r}])")


def _solve_cubic(g, z):
    """cos(psi) and sin(psi) at the optimum, each to full relative precision.

    Eq. 19 in c = cos(psi) is solved by safeguarded Newton from an upper bound
    of the root (the cubic is increasing and convex on c >= 0, so the iterates
    fall monotonically); its terms at the root are positive and sum to
    1 - 2 zeta, so c comes out with relative error near one ulp.  When c is
    near 1 (psi small: very negative zeta), sin(psi) = sqrt(1 - c**2) would
    cancel, so S = sin(psi)**2 is refined from the same equation written in S:
    gamma**2 + 1 + 2 gamma (1 - S)**1.5 - (gamma**2 + 2 - 2 zeta) S = 0.
    """
    a = 1.0 - 2.0 * z            # > 0
    b = g * g + 2.0 - 2.0 * z    # > 1
    # upper bound of the root: each positive term alone reaches a there
    c0 = min(1.0, math.sqrt(a / b))
    if g > 0.0:
        c0 = min(c0, (a / (2.0 * g)) ** (1.0 / 3.0))

    def f(c):
        return (2.0 * g * c + b) * c * c - a

    def df(c):
        return (6.0 * g * c + 2.0 * b) * c

    c = _newton(f, df, 0.0, 1.0, c0)
    if c * c <= 0.5:
        return c, math.sqrt((1.0 - c) * (1.0 + c))

    # psi < 45 deg: refine S = sin(psi)**2 from the S-form (decreasing, convex).
    def fs(s):
        return g * g + 1.0 + 2.0 * g * (1.0 - s) ** 1.5 - b * s

    def dfs(s):
        return -3.0 * g * math.sqrt(1.0 - s) - b

    s0 = (1.0 - c) * (1.0 + c)
    s2 = _newton(fs, dfs, 0.0, 0.5 + 2 ** -10, min(max(s0, 1e-300), 0.5))
    return c, math.sqrt(s2)


@dataclass(frozen=True)
class RunUpOptimum:
    """The optimum of the extended projection model (Eqs. 19-21), vacuum flight.

    Attributes
    ----------
    psi, theta : float
        Optimum projection angle (relative to the platform) and initial angle
        (over the ground), radians.
    psi_deg, theta_deg : float
        The same in degrees.
    range : float
        Maximum range, units of w**2/g.
    flight_time : float
        Flight time of that throw, units of w/g.
    speed : float
        Launch speed over the ground q_i (Eq. 18), units of w.
    gamma, zeta : float
        The inputs: speed ratio V/w and landing height (units of w**2/g).
    method : str
        How psi was found: "vacuum-limit" (gamma = 0, closed form),
        "eq20" (the paper's closed form), "cubic-newton" (safeguarded Newton
        on Eq. 19) or "brute-force" (:func:`brute_force_optimum`).
    """

    psi: float
    theta: float
    psi_deg: float
    theta_deg: float
    range: float
    flight_time: float
    speed: float
    gamma: float
    zeta: float
    method: str


def _result(g, z, c, s, method, psi=None):
    if psi is None:
        psi = math.atan2(s, c)
    u, v = g + c, s
    theta = psi if g == 0.0 else math.atan2(v, u)
    t = v + math.sqrt(max(0.0, v * v - 2.0 * z))
    return RunUpOptimum(
        psi=float(psi), theta=float(theta),
        psi_deg=math.degrees(psi), theta_deg=math.degrees(theta),
        range=float(u * t), flight_time=float(t), speed=math.hypot(u, v),
        gamma=g, zeta=z, method=method)


def optimum(gamma, zeta=0.0):
    """Optimum projection angle with run-up, Eqs. 19-21 (vacuum flight).

    Maximises the range L(psi) = u_i (v_i + sqrt(v_i**2 - 2 zeta)) with the launch
    velocity of Eq. 17.  The stationary point solves the cubic Eq. 19 in cos(psi);
    the paper's closed form Eq. 20 is used where it is accurate
    (:func:`eq20_is_accurate`), the vacuum limit cos(psi)**2 = (1 - 2 zeta)/(2 - 2 zeta)
    at gamma = 0, and a safeguarded Newton iteration on Eq. 19 elsewhere (erratum 13).
    The initial angle follows from Eq. 21.  At zeta = 0, psi + theta = 90 deg.

    Parameters
    ----------
    gamma : float
        Speed ratio V/w (platform speed over relative projection speed), in [0, 1000].
    zeta : float
        Landing minus launch height in units of w**2/g (erratum 12), in [-1000, 0.5).

    Returns
    -------
    RunUpOptimum
        psi, theta (radians and degrees), range (w**2/g), flight_time (w/g),
        speed (w), gamma, zeta, method.

    Raises
    ------
    ParameterError
        If gamma or zeta is not a finite real number in its range.

    Examples
    --------
    >>> opt = optimum(0.6, zeta=-0.3)        # a shot put
    >>> round(opt.theta_deg, 2), round(opt.psi_deg, 2)
    (31.12, 49.18)
    >>> round(optimum(1.0).psi_deg, 9)       # Eq. 20: cos(psi) = 1/2
    60.0
    """
    g = _gamma(gamma)
    z = _zeta(zeta)
    if g == 0.0:
        # Vacuum limit: cos^2 = (1 - 2z)/(2 - 2z), sin^2 = 1/(2 - 2z); tan(psi) = 1/sqrt(1 - 2z).
        k = 2.0 - 2.0 * z
        psi = math.atan2(1.0, math.sqrt(1.0 - 2.0 * z))
        return _result(g, z, math.sqrt((1.0 - 2.0 * z) / k), math.sqrt(1.0 / k),
                       "vacuum-limit", psi)
    if _eq20_x(g, z) >= _EQ20_X_LOW:
        c = eq20_cos_psi(g, z)
        psi = math.acos(c)
        return _result(g, z, c, math.sin(psi), "eq20", psi)
    c, s = _solve_cubic(g, z)
    return _result(g, z, c, s, "cubic-newton")


def brute_force_optimum(gamma, zeta=0.0):
    """Optimum by direct maximisation of :func:`range_for_psi` (no Eq. 19 or 20).

    scipy's bounded ``minimize_scalar`` on -L(psi) locates the maximum (only to
    about sqrt(machine epsilon) in angle, the maximum being flat); ``brentq`` on
    the analytic slope dL/dpsi (:func:`range_slope`, up to a positive factor)
    then polishes it to near full precision.  For checking Eq. 20 against an
    independent route.

    Parameters
    ----------
    gamma : float
        Speed ratio V/w, in [0, 1000].
    zeta : float
        Landing height in units of w**2/g, in [-1000, 0.5).

    Returns
    -------
    RunUpOptimum
        With ``method == "brute-force"``.

    Examples
    --------
    >>> abs(brute_force_optimum(0.6, -0.3).psi - optimum(0.6, -0.3).psi) < 1e-12
    True
    """
    from scipy import optimize

    g = _gamma(gamma)
    z = _zeta(zeta)
    lo = math.asin(math.sqrt(2.0 * z)) if z > 0.0 else 0.0
    hi = math.pi / 2

    def neg_range(p):
        c, v = math.cos(p), math.sin(p)
        return -(g + c) * (v + math.sqrt(max(0.0, v * v - 2.0 * z)))

    res = optimize.minimize_scalar(neg_range, bounds=(lo, hi), method="bounded",
                                   options={"xatol": 1e-12, "maxiter": 2000})
    if not res.success:
        raise ConvergenceError(f"minimize_scalar failed: {res.message}")
    h = _slope_sign_function(g, z)
    # h > 0 at lo (flat or rising launch), h < 0 at pi/2; narrow the bracket around res.x.
    a, b = lo, hi
    d = 1e-4
    if h(max(lo, res.x - d)) > 0.0 and h(min(hi, res.x + d)) < 0.0:
        a, b = max(lo, res.x - d), min(hi, res.x + d)
    psi, info = optimize.brentq(h, a, b, xtol=1e-300, rtol=8.9e-16, maxiter=500,
                                full_output=True, disp=False)
    if not info.converged:
        raise ConvergenceError(f"brentq on dL/dpsi failed: {info.flag}")
    return _result(g, z, math.cos(psi), math.sin(psi), "brute-force", psi)
