"""QuadraticAero: drag and lift proportional to the speed squared (Eq. 4 of the paper)."""
import math
from dataclasses import dataclass

import numpy as np

from ..core.landing import Landing, Status
from ..core.limits import MAX_COEFFICIENT, MAX_DOWNFORCE
from ..core.validate import check_real
from ..flight import hodograph as _hodograph
from ..flight import linear as _linear
from ..flight import second_order as _second_order
from .base import Model

__all__ = ["QuadraticAero"]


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
