"""The aerodynamic models, as frozen validated dataclasses, and their protocol.

All quantities are dimensionless (speeds in units of the launch speed, lengths
in q_i**2/g, times in q_i/g), exactly as in the paper's Eq. 4.

Every model is a :class:`Model`: it carries its own physics, and the solvers
(:mod:`projlib.flight`, :mod:`projlib.optimum`) ask it, never its type.  A new
force model is one subclass that defines :meth:`Model.rhs` (the right-hand
side with its Jacobian for the variational equations) and
:meth:`Model.time_bound`; everything else has a default.  :class:`Wind` is
the example.
"""
import math
from dataclasses import dataclass

import numpy as np

from . import _hodograph, _linear, _second_order, formulas, runup
from ._landing import Landing, Status
from ._limits import MAX_COEFFICIENT, MAX_DOWNFORCE, ZETA_MAX, ZETA_MIN
from ._validate import check_real

__all__ = ["Model", "Vacuum", "LinearAero", "QuadraticAero", "Wind", "MODELS",
           "MAX_COEFFICIENT", "MAX_WIND"]

#: Largest wind speed accepted, in units of the launch speed.
MAX_WIND = 10.0


class Model:
    """The protocol every aerodynamic model follows (a base class with defaults).

    Required of a new model: :meth:`rhs` and :meth:`time_bound`.  Optional:
    the exact fast paths :meth:`exact_landing`, :meth:`exact_states`,
    :meth:`exact_ranges` and :meth:`exact_optimum`, and
    the facts the optimum search uses (:attr:`lift`, :attr:`conservative`,
    :attr:`closed_form`, :attr:`no_forces`, :attr:`guess_shift`,
    :attr:`tight_report`).
    """

    #: True when the flights are exact closed forms (cheap, no integration).
    closed_form = False

    @property
    def label(self):
        """A short name with the parameters, for titles and messages."""
        return type(self).__name__

    def exact_ranges(self, thetas, zeta):
        """Ranges at many launch angles at once from a closed form, NaN where the flight
        never comes down to zeta; None (the default) when the model has no such form."""
        return None

    def rhs(self, with_sens):
        """``f(t, s)`` -> ds/dt for the state s = (x, y, u, v), or with
        ``with_sens`` (x, y, u, v, x_p, y_p, u_p, v_p) including the
        variational equations d(u_p, v_p)/dt = J (u_p, v_p) (J the Jacobian of
        the acceleration).  Lists in, lists out (it is called per ODE step)."""
        raise NotImplementedError

    def time_bound(self, zeta):
        """A time by which every flight that lands at ``zeta`` has landed."""
        raise NotImplementedError

    def landing_second_order(self, w0, dw0, ddw0, zeta, rtol):
        """The landing with d2L/dp2 and d2T/dp2 (a ``_second_order.Flight2``) for
        Newton steps of the optimum search, ``dw0``, ``ddw0`` the derivatives of
        the launch velocity in p; None (the default) when the model has no such
        path or the flight is not a plain landing (the search then brackets)."""
        return None

    @property
    def lift(self):
        """Size of the lift (0: one apex per flight, no loops, a smooth range)."""
        return 0.0

    @property
    def conservative(self):
        """True when nothing but lift acts besides gravity (no drag): the height
        then moves periodically and a looping flight's dips repeat."""
        return False

    @property
    def no_forces(self):
        """True when only gravity acts: the optimum is Eq. 10 in closed form."""
        return False

    @property
    def energy_decays(self):
        """True when the energy q**2/2 + y never grows (lift does no work, drag
        only takes energy): a flight whose energy is below zeta cannot reach
        zeta again, which proves that it never lands."""
        return False

    @property
    def guess_shift(self):
        """First-order lowering of the optimum angle below vacuum's (rad): the
        optimum search starts there."""
        return 0.0

    @property
    def tight_report(self):
        """True when the optimum search's loose flights (SEARCH_RTOL) must be
        recomputed at full tolerance for the reported range."""
        return False

    def exact_landing(self, w0, zeta, dw0=None):
        """A Landing from an exact fast path, or None to integrate :meth:`rhs`."""
        return None

    def exact_states(self, w0, t):
        """(z, w) complex arrays at the times t from a closed form, or None."""
        return None

    def negligible_air(self, zeta, gamma):
        """True when the air changes every flight of launch speed <= 1 + gamma down
        to zeta by less than rounding (1e-17 relative): the vacuum's optimum holds."""
        return False

    def exact_optimum(self, zeta, gamma, guess):
        """A verified stationary maximum of the range from a closed-form fast path:
        (launch parameter p, its Landing, flights computed), or None (the default)
        for the general search.  ``guess()`` returns the search's own first guess of p."""
        return None


def _vacuum_ranges(thetas, zeta):
    """L_0 at each angle, NaN where sin^2(theta) < 2 zeta (the apex stays below zeta)."""
    thetas = np.asarray(thetas, dtype=float)
    out = np.full(thetas.shape, np.nan)
    ok = np.sin(thetas) ** 2 >= 2.0 * zeta
    if ok.any():
        out[ok] = formulas.vacuum_range(thetas[ok], zeta)
    return out


@dataclass(frozen=True)
class Vacuum(Model):
    """Projectile in vacuum: gravity only (du/dt = 0, dv/dt = -1)."""

    closed_form = True

    @property
    def label(self):
        return "vacuum"

    def rhs(self, with_sens):
        def f(t, s):
            out = [s[2], s[3], 0.0, -1.0]
            return out + [s[6], s[7], 0.0, 0.0] if with_sens else out
        return f

    def time_bound(self, zeta):
        return 2.0 + math.sqrt(2.0 * abs(zeta))

    @property
    def no_forces(self):
        return True

    def exact_landing(self, w0, zeta, dw0=None):
        return _linear.land_vacuum(w0, zeta, dw0)

    def exact_optimum(self, zeta, gamma, guess):
        if gamma == 0.0:
            return None                      # Eq. 10, the search's closed form
        # with a run-up: the cubic of Eqs. 19-20 (<= 4 ulp), no search
        p = runup.optimum(gamma, zeta).psi
        e = complex(math.cos(p), math.sin(p))
        return p, self.exact_landing(gamma + e, zeta, 1j * e), 1

    def exact_states(self, w0, t):
        return _linear.states(0.0, 0.0, w0, t)

    def exact_ranges(self, thetas, zeta):
        return _vacuum_ranges(thetas, zeta)


@dataclass(frozen=True)
class LinearAero(Model):
    """Linearized drag and lift, Eq. 9 of the paper.

    du/dt = -alpha u - beta v,  dv/dt = -alpha v + beta u - 1,
    with constant alpha = eps_D q ~ eps_D and beta = eps_L q ~ eps_L (Eq. 8).
    Solved in closed form in time.

    Parameters
    ----------
    alpha : float
        Linearized drag parameter, in [0, 1000].
    beta : float
        Linearized lift parameter (backspin > 0), in [0, 1000].

    Examples
    --------
    >>> LinearAero(alpha=0.1, beta=0.05).r
    0.5
    """

    alpha: float = 0.0
    beta: float = 0.0
    closed_form = True

    def __post_init__(self):
        object.__setattr__(self, "alpha", check_real("alpha", self.alpha, 0.0, MAX_COEFFICIENT))
        object.__setattr__(self, "beta", check_real("beta", self.beta, 0.0, MAX_COEFFICIENT))

    @property
    def r(self):
        """Lift-to-drag ratio r = beta/alpha (inf when alpha = 0 < beta, 0 when both are 0)."""
        if self.alpha == 0.0:
            return math.inf if self.beta > 0.0 else 0.0
        return self.beta / self.alpha

    @property
    def label(self):
        return f"linearized (α = {self.alpha:g}, β = {self.beta:g})"

    def rhs(self, with_sens):
        a, b = self.alpha, self.beta

        def f(t, s):
            u, v = s[2], s[3]
            out = [u, v, -a * u - b * v, -a * v + b * u - 1.0]
            if with_sens:
                us, vs = s[6], s[7]
                out += [us, vs, -a * us - b * vs, -a * vs + b * us]
            return out
        return f

    def time_bound(self, zeta):
        return 60.0 + 6.0 * abs(zeta) * (1.0 + self.alpha)

    @property
    def lift(self):
        return self.beta

    @property
    def conservative(self):
        return self.alpha == 0.0

    @property
    def no_forces(self):
        return self.alpha == 0.0 and self.beta == 0.0

    @property
    def guess_shift(self):
        return math.sqrt(2.0) / 6.0 * self.alpha / (1.0 + self.alpha) + math.sqrt(2.0) / 4.0 * self.beta

    def exact_landing(self, w0, zeta, dw0=None):
        if self.no_forces:
            return _linear.land_vacuum(w0, zeta, dw0)
        return _linear.land_linear(self.alpha, self.beta, w0, zeta, dw0)

    def exact_states(self, w0, t):
        return _linear.states(self.alpha, self.beta, w0, t)

    def negligible_air(self, zeta, gamma):
        s = 1.0 + gamma                 # alpha T, beta T with T <= s + sqrt(s^2 + 2|zeta|)
        return (self.alpha + self.beta) * (s + math.sqrt(s * s + 2.0 * abs(zeta))) < 1e-17

    def exact_optimum(self, zeta, gamma, guess):
        if self.no_forces:
            return None
        return _linear.optimum_linear(self.alpha, self.beta, zeta, gamma, guess)

    def exact_ranges(self, thetas, zeta):
        if self.alpha == 0.0 and self.beta == 0.0:
            return _vacuum_ranges(thetas, zeta)
        if self.alpha == 0.0 and zeta == 0.0:        # lift alone: Eq. 15, continuous branch
            return formulas.lift_only_range(self.beta, thetas)
        thetas = formulas._check_angles("theta", np.asarray(thetas, dtype=float))
        zeta = check_real("zeta", zeta, ZETA_MIN, ZETA_MAX)
        return _linear.ranges(self.alpha, self.beta, thetas, zeta)


def _rhs_quadratic(eps_d, eps_l, with_sens, wind=0.0):
    """Right-hand side of Eq. 4 on the air-relative velocity (u - wind, v), and
    of its variational equations if asked.

    State (x, y, u, v) or (x, y, u, v, x_p, y_p, u_p, v_p) with ``_p`` the
    derivative with respect to a launch parameter p.
    """
    def rhs(t, s):
        if not isinstance(s, list):
            s = s.tolist()
        u, v = s[2], s[3]
        q = math.sqrt(u * u + v * v)
        du = -eps_d * q * u - eps_l * q * v
        dv = -eps_d * q * v + eps_l * q * u - 1.0
        if not with_sens:
            return [u, v, du, dv]
        us, vs = s[6], s[7]
        if q > 0.0:
            uu, uv, vv = u * u / q, u * v / q, v * v / q
        else:
            uu = uv = vv = 0.0
        a11 = -eps_d * (q + uu) - eps_l * uv
        a12 = -eps_d * uv - eps_l * (q + vv)
        a21 = -eps_d * uv + eps_l * (q + uu)
        a22 = -eps_d * (q + vv) + eps_l * uv
        return [u, v, du, dv, us, vs, a11 * us + a12 * vs, a21 * us + a22 * vs]

    def rhs_wind(t, s):
        if not isinstance(s, list):
            s = s.tolist()
        u, v = s[2], s[3]
        r = u - wind                      # the air-relative velocity is (r, v)
        q = math.sqrt(r * r + v * v)
        du = -eps_d * q * r - eps_l * q * v
        dv = -eps_d * q * v + eps_l * q * r - 1.0
        if not with_sens:
            return [u, v, du, dv]
        us, vs = s[6], s[7]
        if q > 0.0:
            uu, uv, vv = r * r / q, r * v / q, v * v / q
        else:
            uu = uv = vv = 0.0
        a11 = -eps_d * (q + uu) - eps_l * uv
        a12 = -eps_d * uv - eps_l * (q + vv)
        a21 = -eps_d * uv + eps_l * (q + uu)
        a22 = -eps_d * (q + vv) + eps_l * uv
        return [u, v, du, dv, us, vs, a11 * us + a12 * vs, a21 * us + a22 * vs]
    return rhs if wind == 0.0 else rhs_wind


def _quadratic_time_bound(eps_d, eps_l, zeta):
    """A time by which any flight that will land has landed (drag > 0).

    With lift the flight ends in a steady glide that sinks at
    q_t eps_d / |eps| with q_t = |eps|^(-1/2), |eps| = sqrt(eps_d^2 + eps_l^2).
    """
    base = 60.0 + 6.0 * abs(zeta) * (1.0 + math.sqrt(eps_d))
    if eps_l == 0.0 or eps_d == 0.0:
        return base
    e = math.hypot(eps_d, eps_l)
    sink = (eps_d / e) / math.sqrt(e)          # no underflow of e**1.5
    return base + 20.0 * (1.0 + abs(zeta)) / sink


#: Relative effect of the air below which a closed form is exact to rounding.
_NEGLIGIBLE = 1e-17


def _negligible_air_landing(eps_d, eps_l, w0, zeta, dw0=None):
    """A closed-form landing where the air's effect is below rounding, else None.

    Slow launches (every force per weight, eps q**2, below rounding) fly as in
    vacuum; flat launches at zeta = 0 (tiny v0) keep u = |w0| and feel the
    constant net vertical force eps_l |w0|**2 - 1, so T = 2 v0/(1 - eps_l |w0|**2):
    the limits range -> 2 theta/(1 - eps_l) and -> speed**2 sin(2 theta) of
    Eq. 4.  The neglected terms are O(eps |w0| T) and O((v0/|w0|)**2) relative.
    """
    eps = eps_d + abs(eps_l)
    speed, v0 = abs(w0), w0.imag
    descent = _linear._descent(v0, zeta)
    if descent is not None and eps * (speed + v0 + descent) ** 2 <= _NEGLIGIBLE:
        return _linear.land_vacuum(w0, zeta, dw0)
    if dw0 is None and zeta == 0.0 and 0.0 < v0 <= 3e-9 * speed:
        net = 1.0 - eps_l * speed * speed          # downward force per unit weight
        if net >= 1e-3:
            T = 2.0 * v0 / net
            if eps * speed * T <= _NEGLIGIBLE and eps_d * speed * v0 <= _NEGLIGIBLE * net:
                return Landing(Status.LANDED, T, w0.real * T, w0.real, -v0, T / 2,
                               w0.real * T / 2, v0 * v0 / (2.0 * net), zeta=zeta)
    return None


@dataclass(frozen=True)
class QuadraticAero(Model):
    """Drag and lift proportional to the speed squared, Eq. 4 of the paper.

    du/dt = -eps_d q u - eps_l q v,  dv/dt = -eps_d q v + eps_l q u - 1.
    Integrated numerically (drag alone: the hodograph quadrature, no ODE).

    Parameters
    ----------
    eps_d : float
        Drag-to-weight ratio k q_i^2/(m g) (Eq. 6), in [0, 1000].
    eps_l : float
        Lift-to-weight ratio l q_i^2/(m g) (Eq. 6), in [-5, 1000]: negative is
        a downforce (topspin; it loops too when it is strong and the drag weak).

    Examples
    --------
    >>> QuadraticAero(eps_d=0.5).eps_l
    0.0
    """

    eps_d: float = 0.0
    eps_l: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "eps_d", check_real("eps_d", self.eps_d, 0.0, MAX_COEFFICIENT))
        object.__setattr__(self, "eps_l", check_real("eps_l", self.eps_l, -MAX_DOWNFORCE,
                                                     MAX_COEFFICIENT))

    @property
    def label(self):
        return f"quadratic law (ε_D = {self.eps_d:g}, ε_L = {self.eps_l:g})"

    def rhs(self, with_sens):
        return _rhs_quadratic(self.eps_d, self.eps_l, with_sens)

    def time_bound(self, zeta):
        return _quadratic_time_bound(self.eps_d, self.eps_l, zeta)

    def negligible_air(self, zeta, gamma):
        s = 1.0 + gamma                 # as in _negligible_air_landing: eps (s + v0 + descent)^2
        return ((self.eps_d + abs(self.eps_l)) * (2.0 * s + math.sqrt(s * s + 2.0 * abs(zeta))) ** 2
                <= _NEGLIGIBLE)

    def landing_second_order(self, w0, dw0, ddw0, zeta, rtol):
        if self.eps_l != 0.0:                       # lift or downforce: integrated
            return _second_order.land2(_second_order.rhs_quadratic2(self.eps_d, self.eps_l),
                                       w0, dw0, ddw0, zeta, self.time_bound(zeta), rtol)
        if self.eps_d > 0.0 and w0.real > 1e-3 * abs(w0):
            try:                       # as in exact_landing: the hodograph may overflow
                with np.errstate(over="raise", divide="raise", invalid="raise"):
                    return _second_order.land_drag2(self.eps_d, w0, dw0, ddw0, zeta)
            except (FloatingPointError, ZeroDivisionError, OverflowError):
                return None
        return None

    @property
    def lift(self):
        return abs(self.eps_l)           # downforce (topspin) loops too

    @property
    def conservative(self):
        return self.eps_d == 0.0

    @property
    def energy_decays(self):
        return True          # d(q**2/2 + y)/dt = -eps_d q**3 (Eq. 4)

    @property
    def guess_shift(self):
        return 0.105 * self.eps_d / (1.0 + self.eps_d) + 0.36 * self.eps_l

    @property
    def tight_report(self):
        return self.eps_l != 0.0

    def exact_landing(self, w0, zeta, dw0=None):
        closed = _negligible_air_landing(self.eps_d, self.eps_l, w0, zeta, dw0)
        if closed is not None:
            return closed
        if self.eps_l == 0.0 and self.eps_d > 0.0 and w0.real > 1e-3 * abs(w0):
            try:
                # strong drag and a deep landing send the landing slope v/u to
                # -inf (u decays exponentially): the hodograph's variable
                # overflows, and the flight is integrated in time instead
                with np.errstate(over="raise", divide="raise", invalid="raise"):
                    return _hodograph.land_drag_only(self.eps_d, w0, zeta, dw0)
            except (FloatingPointError, ZeroDivisionError, OverflowError):
                return None
        return None


@dataclass(frozen=True)
class Wind(Model):
    """The quadratic law (Eq. 4) in a steady horizontal wind.

    Drag and lift act on the velocity relative to the air, (u - wind, v):

    du/dt = -eps_d q_r (u - wind) - eps_l q_r v,
    dv/dt = -eps_d q_r v + eps_l q_r (u - wind) - 1,   q_r = |(u - wind, v)|.

    The wind is in units of the launch speed q_i; positive is a tailwind
    (blowing in the direction of the throw), negative a headwind.  With
    ``wind = 0`` it is QuadraticAero(eps_d, eps_l), bit for bit.

    Parameters
    ----------
    eps_d, eps_l : float
        As in :class:`QuadraticAero`, for the air speed q_i (Eq. 6), in [0, 1000].
    wind : float
        Wind speed in units of q_i, in [-10, 10].

    Examples
    --------
    A headwind shortens a throw with drag and lowers its best angle:

    >>> import projlib as pl
    >>> calm = pl.optimum_angle(pl.QuadraticAero(eps_d=0.5))
    >>> head = pl.optimum_angle(pl.Wind(eps_d=0.5, wind=-0.2))
    >>> head.theta < calm.theta and head.range < calm.range
    True
    """

    eps_d: float = 0.0
    eps_l: float = 0.0
    wind: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "eps_d", check_real("eps_d", self.eps_d, 0.0, MAX_COEFFICIENT))
        object.__setattr__(self, "eps_l", check_real("eps_l", self.eps_l, 0.0, MAX_COEFFICIENT))
        object.__setattr__(self, "wind", check_real("wind", self.wind, -MAX_WIND, MAX_WIND))

    @property
    def label(self):
        return f"quadratic law in wind (ε_D = {self.eps_d:g}, ε_L = {self.eps_l:g}, W = {self.wind:g})"

    @property
    def calm(self):
        """The same ball without wind, a QuadraticAero."""
        return QuadraticAero(self.eps_d, self.eps_l)

    def rhs(self, with_sens):
        return _rhs_quadratic(self.eps_d, self.eps_l, with_sens, self.wind)

    def time_bound(self, zeta):
        # the height moves as without wind at the air-relative launch speed <= 1 + |wind|
        return (1.0 + abs(self.wind)) * _quadratic_time_bound(self.eps_d, self.eps_l, zeta)

    @property
    def lift(self):
        return self.eps_l

    @property
    def conservative(self):
        return self.eps_d == 0.0

    @property
    def guess_shift(self):
        return self.calm.guess_shift

    @property
    def tight_report(self):
        return self.eps_l > 0.0 or self.wind != 0.0

    def exact_landing(self, w0, zeta, dw0=None):
        return self.calm.exact_landing(w0, zeta, dw0) if self.wind == 0.0 else None

    def landing_second_order(self, w0, dw0, ddw0, zeta, rtol):
        if self.wind != 0.0:
            return None               # no second-order equations with wind yet: bracketing
        return self.calm.landing_second_order(w0, dw0, ddw0, zeta, rtol)


MODELS = (Vacuum, LinearAero, QuadraticAero, Wind)
