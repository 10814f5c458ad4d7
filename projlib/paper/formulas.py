"""Closed-form results of the paper, in plain numpy/math.

Everything is dimensionless as in the paper's Eq. 4: speeds in units of the
launch speed q_i, lengths in q_i**2/g, times in q_i/g.  Angles are radians.

=====================================  =========================================
function                               paper
=====================================  =========================================
:func:`vacuum_optimum_angle`           Eq. 10 (zeroth order, any height zeta)
:func:`vacuum_range`                   L_0 = u_i (v_i + sqrt(v_i**2 - 2 zeta))
:func:`vacuum_flight_time`             T_0 = v_i + sqrt(v_i**2 - 2 zeta)
:func:`vacuum_max_range`               L_0 at the angle of Eq. 10
:func:`lift_only_flight_time`          Eq. 15 (branch corrected, erratum 5)
:func:`lift_only_range`                Eq. 15 (branch corrected, erratum 5)
:func:`lift_only_optimum_angle`        Eq. 16 (exact; 0 for beta >= 1)
:func:`cohen_angle`                    Eq. 14 (Cohen et al.)
:func:`perturbation_optimum_angle`     Eq. 13 (second-order perturbation)
=====================================  =========================================

Functions of a launch angle accept a scalar or an array of angles; a scalar
argument gives a plain Python ``float``.
"""
import math

import numpy as np

from ..core.limits import MAX_COEFFICIENT, ZETA_MIN
from ..core.validate import check_angle, check_real
from ..errors import NoLandingError, ParameterError

__all__ = [
    "vacuum_optimum_angle", "vacuum_range", "vacuum_flight_time", "vacuum_max_range",
    "lift_only_flight_time", "lift_only_range", "lift_only_optimum_angle",
    "cohen_angle", "perturbation_optimum_angle",
]

#: |z| below which (atan z - z)/z**3 is summed as a series (error < 1e-17 there).
_ATAN_SERIES_RADIUS = 0.5
_ATAN_SERIES_TERMS = 27


# ----------------------------------------------------------------- helpers
def _sqrt_minus_2zeta(a, zeta):
    """sqrt(a - 2 zeta) (a scalar or array); zeta >= ZETA_MIN, so 2 zeta cannot overflow."""
    return np.sqrt(a - 2.0 * zeta)


def _check_zeta(zeta):
    """Landing height: in [ZETA_MIN, 1/2], the range every solver accepts.

    The closed forms would be exact far below ZETA_MIN (-1000), but one range
    per parameter is the library's rule: a vacuum formula and
    ``flight_range(Vacuum(), ...)`` accept the same heights, and a landing
    1000 q_i**2/g below the launch (2000 vacuum apex heights of a vertical
    launch) is outside every sport.
    """
    return check_real("zeta", zeta, ZETA_MIN, 0.5)


def _check_coefficient(name, value):
    return check_real(name, value, 0.0, MAX_COEFFICIENT)


def check_angles(name, value):
    """A scalar angle (-> float) or an array of angles in [0, pi/2] (-> float array)."""
    if isinstance(value, (np.ndarray, list, tuple)):
        try:
            arr = np.asarray(value)
        except (ValueError, TypeError, RecursionError):
            raise ParameterError(f"{name} must be a real number or an array of real numbers "
                                 f"in [0, pi/2], got a ragged or recursive {type(value).__name__}"
                                 ) from None
        if arr.dtype == bool or not (np.issubdtype(arr.dtype, np.integer)
                                     or np.issubdtype(arr.dtype, np.floating)):
            raise ParameterError(
                f"{name} must be a real number or an array of real numbers in [0, pi/2],"
                f" got an array of dtype {arr.dtype}")
        arr = arr.astype(float)
        bad = ~(np.isfinite(arr) & (arr >= 0.0) & (arr <= math.pi / 2))
        if bad.any():
            first = arr[bad].flat[0]
            raise ParameterError(
                f"{name} must be in [0, pi/2] radians (0 to 90 degrees), got {first!r}"
                f" ({int(bad.sum())} of {arr.size} values outside)")
        return arr + 0.0                                 # -0.0 -> +0.0 (atan2 branch)
    return check_angle(name, value) + 0.0




def _output(values, scalar):
    return float(values) if scalar else values


def _atan_remainder(z):
    """h(z) = (atan z - z) / z**3, without cancellation for small |z|.

    h(z) = -1/3 + z**2/5 - z**4/7 + ...  (used for |z| < 0.5), and the direct
    formula elsewhere (its relative error is then below 12 machine epsilons).
    """
    z = np.asarray(z, dtype=float)
    z2 = z * z
    series = np.zeros_like(z)
    for k in reversed(range(_ATAN_SERIES_TERMS)):       # Horner in z**2
        series = series * z2 + (-1.0) ** (k + 1) / (2 * k + 3)
    small = np.abs(z) < _ATAN_SERIES_RADIUS
    safe_z = np.where(small, 1.0, z)
    direct = (np.arctan(safe_z) - safe_z) / safe_z ** 3
    return np.where(small, series, direct)


# ------------------------------------------------------------------ vacuum
def vacuum_optimum_angle(zeta=0.0):
    """Optimum launch angle in vacuum for landing height ``zeta`` (Eq. 10).

    The stationary condition Eq. 10 with u_i = cos(theta), v_i = sin(theta)
    reduces to ``sin(theta)**2 = 1/(2 - 2 zeta)``, i.e.
    ``cos(theta)**2 = (1 - 2 zeta)/(2 - 2 zeta)``.  It is evaluated as
    ``atan2(1, sqrt(1 - 2 zeta))``, which is exact at both ends.

    Parameters
    ----------
    zeta : float
        Landing height minus launch height, in units of q_i**2/g, in [-1000, 1/2]
        (``projlib.core.limits.ZETA_MIN`` to 1/2).
        At ``zeta = 1/2`` (the apex of a vertical launch) the only angle that
        reaches the landing height is pi/2, which is returned (with range 0).

    Returns
    -------
    float
        The optimum angle in radians, in (0, pi/2]; pi/4 at zeta = 0, tending
        to 0 as zeta -> -inf.

    Raises
    ------
    ParameterError
        If ``zeta > 1/2`` (no launch angle reaches that height) or is not finite.

    Examples
    --------
    >>> round(math.degrees(vacuum_optimum_angle(0.0)), 12)
    45.0
    >>> round(math.degrees(vacuum_optimum_angle(-0.3)), 4)
    38.3288
    """
    zeta = _check_zeta(zeta)
    return math.atan2(1.0, float(_sqrt_minus_2zeta(1.0, zeta)))


def _vacuum_descent(theta, zeta):
    """sqrt(sin(theta)**2 - 2 zeta), the vertical landing speed; NoLandingError if < 0."""
    sin_theta = np.sin(theta)
    radicand = sin_theta * sin_theta - 2.0 * zeta
    if np.any(radicand < 0.0):
        worst = float(np.min(np.asarray(theta)[radicand < 0.0]) if np.ndim(theta) else theta)
        apex = float(np.sin(worst) ** 2 / 2.0)
        raise NoLandingError(
            f"zeta must be <= apex height {apex!r} for theta = {worst!r} rad"
            f" ({math.degrees(worst)!r} deg), got {zeta!r}")
    return sin_theta, _sqrt_minus_2zeta(sin_theta * sin_theta, zeta)


def vacuum_flight_time(theta, zeta=0.0):
    """Flight time in vacuum, T_0 = v_i + sqrt(v_i**2 - 2 zeta).

    The zeroth order of the paper's Eq. 11 (which has zeta = 0, T_0 = 2 v_i).

    Parameters
    ----------
    theta : float or array_like
        Launch angle(s) in radians, in [0, pi/2].
    zeta : float
        Landing height in units of q_i**2/g, in [-1000, 1/2].

    Returns
    -------
    float or ndarray
        Time of the downward crossing of y = zeta, in units of q_i/g.

    Raises
    ------
    NoLandingError
        If the apex sin(theta)**2/2 is below ``zeta``.

    Examples
    --------
    >>> vacuum_flight_time(math.pi / 2)
    2.0
    """
    theta = check_angles("theta", theta)
    scalar = np.ndim(theta) == 0
    zeta = _check_zeta(zeta)
    sin_theta, descent = _vacuum_descent(theta, zeta)
    return _output(sin_theta + descent, scalar)


def vacuum_range(theta, zeta=0.0):
    """Range in vacuum, L_0 = cos(theta) (sin(theta) + sqrt(sin(theta)**2 - 2 zeta)).

    The function whose stationary point is Eq. 10; for zeta = 0 it is
    sin(2 theta), the zeroth order of Eq. 12.

    Parameters
    ----------
    theta : float or array_like
        Launch angle(s) in radians, in [0, pi/2].
    zeta : float
        Landing height in units of q_i**2/g, in [-1000, 1/2].

    Returns
    -------
    float or ndarray
        Horizontal distance at landing, in units of q_i**2/g.

    Raises
    ------
    NoLandingError
        If the apex sin(theta)**2/2 is below ``zeta``.

    Examples
    --------
    >>> round(vacuum_range(math.pi / 4), 15)
    1.0
    >>> round(vacuum_range(0.0, zeta=-0.5), 15)
    1.0
    """
    theta = check_angles("theta", theta)
    scalar = np.ndim(theta) == 0
    zeta = _check_zeta(zeta)
    sin_theta, descent = _vacuum_descent(theta, zeta)
    return _output(np.cos(theta) * (sin_theta + descent), scalar)


def vacuum_max_range(zeta=0.0):
    """Largest range in vacuum, sqrt(1 - 2 zeta), reached at Eq. 10's angle.

    Parameters
    ----------
    zeta : float
        Landing height in units of q_i**2/g, in [-1000, 1/2].

    Returns
    -------
    float
        The maximum range in units of q_i**2/g (0 at zeta = 1/2).

    Examples
    --------
    >>> vacuum_max_range(0.0)
    1.0
    >>> round(vacuum_max_range(-1.5), 15)
    2.0
    """
    zeta = _check_zeta(zeta)
    return float(_sqrt_minus_2zeta(1.0, zeta))


# -------------------------------------------------------------- lift alone
def _lift_only(beta, theta):
    """Flight time and range of the linearized model with alpha = 0, zeta = 0.

    Solution of Eq. 9 with alpha = 0 (A = cos(theta) - 1/beta, s = sin(theta)):
        x(t) = t/beta - [s (1 - cos(beta t)) - A sin(beta t)]/beta
        y(t) = [A (1 - cos(beta t)) + s sin(beta t)]/beta
    y(T) = 0 gives tan(beta T/2) = -s/A, i.e. beta T = 2 psi with
    psi = atan2(beta s, 1 - beta cos(theta)) in (0, pi): the branch of the
    first landing, continuous in theta.  Then L = x(T) = 2 (psi - beta s)/beta**2.
    """
    s = np.sin(theta)
    c = np.cos(theta)
    # 1 - beta cos(theta), without cancellation near beta = 1, theta = 0
    denom = (1.0 - beta) + 2.0 * beta * np.sin(theta / 2.0) ** 2
    numer = beta * s
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.where(denom > 0.0, numer / np.where(denom > 0.0, denom, 1.0), np.inf)
        # small z: psi = z + z**3 h(z), so T and L need no division by beta
        h = _atan_remainder(np.where(np.abs(z) < _ATAN_SERIES_RADIUS, z, 0.0))
        time_series = 2.0 * (s / denom + beta * beta * s ** 3 * h / denom ** 3)
        range_series = 2.0 * (s * c / denom + beta * s ** 3 * h / denom ** 3)
        psi = np.arctan2(numer, denom)
        # theta -> 0+ at beta = 1: the limit of atan2(theta, theta**2/2) is pi/2
        psi = np.where((numer == 0.0) & (denom == 0.0), math.pi / 2, psi)
        safe_beta = beta if beta > 0.0 else 1.0
        time_direct = 2.0 * psi / safe_beta
        range_direct = 2.0 * (psi - numer) / safe_beta ** 2
    use_series = (denom > 0.0) & (np.abs(z) < _ATAN_SERIES_RADIUS)
    flight_time = np.where(use_series, time_series, time_direct)
    flight_range = np.where(use_series, range_series, range_direct)
    return flight_time, flight_range


def lift_only_flight_time(beta, theta):
    """Flight time with lift alone, linearized model (Eq. 15, first line).

    Solves y(T) = 0 for the linearized Eq. 9 with alpha = 0 and zeta = 0:
    ``beta*T = 2*atan2(beta*sin(theta), 1 - beta*cos(theta))``.  This is
    Eq. 15 with the branch of tan^-1 chosen so that T is continuous in theta
    (the paper's principal branch fails once beta*T > pi/2, erratum 5).

    Parameters
    ----------
    beta : float
        Linearized lift parameter (Eq. 8), in [0, 1000].  beta = 0 is vacuum
        (T = 2 sin(theta)); small beta is evaluated without cancellation.
    theta : float or array_like
        Launch angle(s) in radians, in [0, pi/2].

    Returns
    -------
    float or ndarray
        Flight time in units of q_i/g.  At theta = 0 it is 0 for beta < 1;
        for beta >= 1 the flight at theta = 0 only touches y = 0 (or, at
        beta = 1, skims along it), and the limit theta -> 0+ is returned:
        2 pi/beta for beta > 1 and pi at beta = 1.

    Examples
    --------
    >>> lift_only_flight_time(0.0, math.pi / 2)
    2.0
    >>> round(lift_only_flight_time(2.0, 0.0), 15) == round(math.pi, 15)
    True
    """
    beta = _check_coefficient("beta", beta)
    theta = check_angles("theta", theta)
    scalar = np.ndim(theta) == 0
    return _output(_lift_only(beta, theta)[0], scalar)


def lift_only_range(beta, theta):
    """Range with lift alone, linearized model (Eq. 15, second line).

    ``L = 2*(psi - beta*sin(theta))/beta**2`` with
    ``psi = atan2(beta*sin(theta), 1 - beta*cos(theta))`` (= beta*T/2), i.e.
    Eq. 15 with the tan^-1 branch that keeps T continuous (erratum 5: the
    printed principal branch is off by pi/beta**2 once beta*T > pi/2).
    Equivalently L = (T - 2 sin(theta))/beta.

    Parameters
    ----------
    beta : float
        Linearized lift parameter (Eq. 8), in [0, 1000].  beta = 0 gives the
        vacuum range sin(2 theta); small beta is evaluated without cancellation.
    theta : float or array_like
        Launch angle(s) in radians, in [0, pi/2].

    Returns
    -------
    float or ndarray
        Range in units of q_i**2/g (negative for looping flights near
        theta = pi/2 with strong lift).  At theta = 0 it is 0 for beta < 1 and
        the limit theta -> 0+ for beta >= 1: 2 pi/beta**2 (pi at beta = 1).

    Examples
    --------
    >>> round(lift_only_range(0.0, math.pi / 4), 15)
    1.0
    >>> round(lift_only_range(2.0, 0.0), 15) == round(math.pi / 2, 15)
    True
    """
    beta = _check_coefficient("beta", beta)
    theta = check_angles("theta", theta)
    scalar = np.ndim(theta) == 0
    return _output(_lift_only(beta, theta)[1], scalar)


def lift_only_optimum_angle(beta):
    """Optimum launch angle with lift alone, exact (Eq. 16).

    ``cos(theta_opt) = (beta + sqrt(beta**2 + 8))/4`` for beta < 1, and
    exactly 0 for beta >= 1, where the maximum of L sits at theta -> 0
    (erratum 6).  Computed from ``1 - cos = 2(1 - beta)/(4 - beta +
    sqrt(beta**2 + 8))`` so that angles near 0 keep full relative accuracy.

    Parameters
    ----------
    beta : float
        Linearized lift parameter (Eq. 8), in [0, 1000].

    Returns
    -------
    float
        The optimum angle in radians, in [0, pi/4].

    Examples
    --------
    >>> round(math.degrees(lift_only_optimum_angle(0.0)), 12)
    45.0
    >>> lift_only_optimum_angle(1.0)
    0.0
    """
    beta = _check_coefficient("beta", beta)
    if beta >= 1.0:
        return 0.0
    root = math.sqrt(beta * beta + 8.0)
    cos_opt = (beta + root) / 4.0
    one_minus_cos = 2.0 * (1.0 - beta) / (4.0 - beta + root)
    sin_opt = math.sqrt(one_minus_cos * (1.0 + cos_opt))
    return math.atan2(sin_opt, cos_opt)


# ----------------------------------------------------------- quadratic drag
def cohen_angle(eps_d):
    """Approximate optimum angle under quadratic drag, Cohen et al. (Eq. 14).

    ``tan(theta) = sqrt(eps_d / ((1 + eps_d) log(1 + eps_d)))``, evaluated with
    ``log1p`` so that tiny eps_d keep full accuracy; the limit eps_d -> 0 is
    pi/4, with initial slope -1/8.

    Parameters
    ----------
    eps_d : float
        Drag-to-weight ratio (Eq. 6), in [0, 1000].

    Returns
    -------
    float
        The angle in radians.

    Examples
    --------
    >>> cohen_angle(0.0) == math.pi / 4
    True
    >>> round(math.degrees(cohen_angle(1.0)), 4)
    40.342
    """
    eps_d = _check_coefficient("eps_d", eps_d)
    if eps_d == 0.0:
        return math.pi / 4
    ratio = eps_d / math.log1p(eps_d)          # -> 1 + eps/2 - ..., no cancellation
    return math.atan(math.sqrt(ratio / (1.0 + eps_d)))


# ------------------------------------------------------ perturbation (Eq. 13)
def perturbation_optimum_angle(alpha, r=0.0, *, beta=None):
    """Second-order perturbation optimum angle of the linearized model (Eq. 13).

    ``theta_opt = pi/4 - alpha (sqrt(2)/6 + sqrt(2)/4 r)
    + alpha**2 (1/9 + r/6 - r**2/8)``, for zeta = 0.  With ``beta`` given
    (beta = r alpha) the same formula reads
    ``pi/4 - sqrt(2)/6 alpha - sqrt(2)/4 beta + alpha**2/9 + alpha beta/6 - beta**2/8``,
    which also allows alpha = 0 (lift alone, the broken curve of Fig. 2).
    The coefficients are derived, not just quoted, in
    :mod:`projlib.perturbation`.

    Parameters
    ----------
    alpha : float
        Linearized drag parameter (Eq. 8), in [0, 1000].
    r : float
        Lift-to-drag ratio beta/alpha, >= 0 (with beta = r alpha <= 1000).
    beta : float, optional
        Linearized lift parameter, in [0, 1000]; replaces ``r``.

    Returns
    -------
    float
        The angle in radians (a truncated series: meaningful for small alpha, beta).

    Raises
    ------
    ParameterError
        On invalid values, or if both a nonzero ``r`` and ``beta`` are given.

    Examples
    --------
    >>> perturbation_optimum_angle(0.0) == math.pi / 4
    True
    >>> round(math.degrees(perturbation_optimum_angle(0.1, 1.0)), 4)
    41.7113
    """
    alpha, beta = alpha_beta(alpha, r, beta)
    sqrt2 = math.sqrt(2.0)
    return (math.pi / 4 - sqrt2 / 6 * alpha - sqrt2 / 4 * beta
            + alpha * alpha / 9 + alpha * beta / 6 - beta * beta / 8)


def alpha_beta(alpha, r, beta):
    """Validate (alpha, r) or (alpha, beta) and return (alpha, beta)."""
    alpha = _check_coefficient("alpha", alpha)
    r = check_real("r", r, 0.0, math.inf)
    if beta is None:
        beta = r * alpha
        if beta > MAX_COEFFICIENT:
            raise ParameterError(
                f"beta = r*alpha must be in [0, {MAX_COEFFICIENT:g}], got r={r!r},"
                f" alpha={alpha!r} (beta={beta!r})")
        return alpha, beta
    if r != 0.0:
        raise ParameterError(
            f"give either r or beta, not both: got r={r!r} and beta={beta!r}")
    return alpha, _check_coefficient("beta", beta)
