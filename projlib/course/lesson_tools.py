"""Physics helpers the lessons use to show a step (no plotting, no sympy).

* the dimensional side of the paper (Eqs. 1-3, 6): from a real ball to eps_D;
* the paper's own numerical method (RK4, dt = 1e-3, a 1.8 degree grid);
* Eq. 15 exactly as printed (principal branch) and where it jumps;
* Taylor coefficients of an optimum angle in a small force, from a few optima.

>>> round(length_unit(14.0), 2)              # q_i**2/g of a 14 m/s shot, metres
19.99
>>> [round(a, 2) for a in eq15_jump_angles_deg(0.9)]
[6.78, 83.22]
"""
import math

import numpy as np

from ..core.validate import check_angle, check_real
from ..models.quadratic import quadratic_acceleration

#: Standard gravity, m/s^2 (CGPM 1901; NIST SP 330, 2019).
STANDARD_GRAVITY = 9.80665
#: Air density at sea level, 15 degrees C, kg/m^3 (ISO 2533:1975 standard atmosphere).
SEA_LEVEL_AIR_DENSITY = 1.225

#: The paper's grid (Sec. 3.2): 51 angles from pi/4 in steps of pi/100 (1.8 degrees).
PAPER_GRID = np.clip(0.25 * np.pi + np.arange(-25, 26) * (np.pi / 100.0), 0.0, 0.5 * np.pi)
PAPER_DT = 1e-3


def length_unit(speed, g=STANDARD_GRAVITY):
    """The paper's unit of length q_i**2/g in metres (Sec. 2.1).

    Parameters
    ----------
    speed : float
        Launch speed q_i in m/s, > 0.
    g : float
        Gravitational acceleration in m/s^2, > 0.
    """
    speed = check_real("speed", speed, 0.0, low_open=True)
    g = check_real("g", g, 0.0, low_open=True)
    return speed * speed / g


def time_unit(speed, g=STANDARD_GRAVITY):
    """The paper's unit of time q_i/g in seconds (Sec. 2.1)."""
    speed = check_real("speed", speed, 0.0, low_open=True)
    g = check_real("g", g, 0.0, low_open=True)
    return speed / g


def force_to_weight(mass, diameter, coefficient, speed, air_density=SEA_LEVEL_AIR_DENSITY,
                    g=STANDARD_GRAVITY):
    """Drag- or lift-to-weight ratio of a ball, Eqs. 3 and 6: (rho A C / 2) q_i**2 / (m g).

    Parameters
    ----------
    mass : float
        kg, > 0.
    diameter : float
        m, > 0 (A = pi d**2 / 4).
    coefficient : float
        C_D (for eps_D) or C_L (for eps_L), >= 0.
    speed : float
        Launch speed q_i, m/s, > 0.
    air_density : float
        kg/m^3, >= 0.
    g : float
        m/s^2, > 0.

    Returns
    -------
    float
        eps_D (or eps_L), dimensionless.

    Examples
    --------
    >>> round(force_to_weight(1.0, 0.1, 0.5, 0.0 + 10.0, air_density=1.0, g=10.0), 6)
    0.019635
    """
    mass = check_real("mass", mass, 0.0, low_open=True)
    diameter = check_real("diameter", diameter, 0.0, low_open=True)
    coefficient = check_real("coefficient", coefficient, 0.0)
    speed = check_real("speed", speed, 0.0, low_open=True)
    air_density = check_real("air_density", air_density, 0.0)
    g = check_real("g", g, 0.0, low_open=True)
    k = 0.5 * air_density * (math.pi * diameter ** 2 / 4.0) * coefficient      # Eq. 3
    return k * speed ** 2 / (mass * g)                                          # Eq. 6


def _quadratic_rhs(state, eps_d, eps_l):
    _, _, u, v = state
    ax, ay = quadratic_acceleration(eps_d, eps_l, u, v)      # every grid angle at once
    return np.array([u, v, ax, ay - 1.0])


def paper_method(eps_d=0.0, eps_l=0.0, dt=PAPER_DT, grid=PAPER_GRID, t_max=50.0):
    """The paper's numerical optimum (Sec. 3.2): RK4 with step dt on each grid angle.

    All grid angles fly together (arrays); a flight lands between the two steps
    where y goes from >= 0 to < 0, located by linear interpolation.  The answer
    is the grid angle of largest range, so it can be no closer to the true
    optimum than half a grid step (0.9 degrees on the paper's grid).

    Parameters
    ----------
    eps_d, eps_l : float
        Drag- and lift-to-weight ratios of Eq. 4, in [0, 10].
    dt : float
        Time step, in (0, 0.1].
    grid : array_like
        Launch angles in radians, in (0, pi/2].
    t_max : float
        Give up after this time (a flight still up then raises ValueError).

    Returns
    -------
    (float, ndarray)
        The best grid angle (radians) and the range of every grid angle.
    """
    eps_d = check_real("eps_d", eps_d, 0.0, 10.0)
    eps_l = check_real("eps_l", eps_l, 0.0, 10.0)
    dt = check_real("dt", dt, 0.0, 0.1, low_open=True)
    grid = np.asarray(grid, dtype=float)
    for th in grid:
        check_angle("grid angle", float(th))
    state = np.array([np.zeros_like(grid), np.zeros_like(grid), np.cos(grid), np.sin(grid)])
    ranges = np.full(grid.shape, np.nan)
    t = 0.0
    while np.isnan(ranges).any():
        if t > t_max:
            raise ValueError(f"a flight is still up at t_max = {t_max!r}")
        k1 = _quadratic_rhs(state, eps_d, eps_l)
        k2 = _quadratic_rhs(state + 0.5 * dt * k1, eps_d, eps_l)
        k3 = _quadratic_rhs(state + 0.5 * dt * k2, eps_d, eps_l)
        k4 = _quadratic_rhs(state + dt * k3, eps_d, eps_l)
        new = state + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        landed = np.isnan(ranges) & (state[1] >= 0.0) & (new[1] < 0.0)
        frac = state[1, landed] / (state[1, landed] - new[1, landed])
        ranges[landed] = state[0, landed] + frac * (new[0, landed] - state[0, landed])
        state, t = new, t + dt
    return float(grid[np.argmax(ranges)]), ranges


def eq15_as_printed(beta, theta):
    """The paper's Eq. 15 for the range, literally: principal branch of tan^-1.

    Right only while beta*T < pi/2 (erratum 5); compare
    :func:`projlib.formulas.lift_only_range`.  Where the denominator of the
    tan^-1 argument vanishes the result is NaN (no RuntimeWarning).
    """
    beta = check_real("beta", beta, 0.0, 1000.0, low_open=True)
    theta = np.asarray(theta, dtype=float)
    s, c = np.sin(theta), np.cos(theta)
    num = 2 * beta * s * (beta * c - 1)
    den = (beta * c - 1) ** 2 - beta ** 2 * s ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        arg = np.where(den != 0.0, num / np.where(den != 0.0, den, 1.0), np.nan)
    out = -(2 * beta * s + np.arctan(arg)) / beta ** 2
    return float(out) if out.ndim == 0 else out


def eq15_jump_angles_deg(beta):
    """Launch angles (degrees) where the printed Eq. 15 jumps by pi/beta**2.

    There beta*T = pi/2, i.e. beta (sin theta + cos theta) = 1 (with
    tan(beta T / 2) = beta sin theta / (1 - beta cos theta)), so
    theta = arcsin(1/(sqrt 2 beta)) - 45 deg and 135 deg - arcsin(...).
    Returns the ones in [0, 90] degrees: none for beta < 1/sqrt 2.
    """
    beta = check_real("beta", beta, 0.0, 1000.0, low_open=True)
    x = 1.0 / (math.sqrt(2.0) * beta)
    if x > 1.0:
        return []
    a = math.degrees(math.asin(x))
    return [t for t in (a - 45.0, 135.0 - a) if 0.0 <= t <= 90.0]


def taylor_coefficients(angle_of, h=0.02, degree=3, angle0=None):
    """Coefficients c_0..c_degree of angle_of(eps) = sum c_k eps**k, from degree+1 values.

    The polynomial through eps = 0, h, 2h, ..., degree*h; its c_k is exact
    for a polynomial of that degree and has an error O(h**(degree + 1 - k))
    otherwise.  Used for the second-order coefficient of an optimum angle.

    Parameters
    ----------
    angle_of : callable
        eps -> float (radians).
    h : float
        Step, in (0, 0.1].
    degree : int
        2 to 6.
    angle0 : float, optional
        angle_of(0), if known.
    """
    h = check_real("h", h, 0.0, 0.1, low_open=True)
    degree = int(check_real("degree", degree, 2, 6))
    eps = h * np.arange(degree + 1)
    values = [angle_of(0.0) if angle0 is None else angle0] + [angle_of(e) for e in eps[1:]]
    return np.linalg.solve(np.vander(eps, increasing=True), np.array(values, dtype=float))
