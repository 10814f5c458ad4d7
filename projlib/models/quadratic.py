"""QuadraticAero: drag and lift proportional to the speed squared (Eq. 4 of the paper)."""
import math
from dataclasses import dataclass

import numpy as np

from ..core.limits import MAX_COEFFICIENT, MAX_DOWNFORCE
from ..core.validate import check_real
from .base import Model

__all__ = ["QuadraticAero", "quadratic_acceleration"]


def _quadratic_jets(eps_d, eps_l, wind=0.0, sqrt=math.sqrt):
    """The force law of Eq. 4 on the air-relative velocity (r, v) = (u - wind, v),

        a = -eps_d q (r, v) + eps_l q (-v, r),   q = |(r, v)|,

    as the acceleration and its jets (see projlib.core.variational): the
    directional derivatives J (a, b) and J (c, d) + H[(a, b), (a, b)].  Along
    d = (a, b), with s = (r a + v b) / q, the derivatives of q r and q v are
    q a + s r and q b + s v, their second derivatives r (|d|^2 - s^2) / q + 2 s a
    and v (|d|^2 - s^2) / q + 2 s b; the acceleration's follow as
    -eps_d (.,.) + eps_l (-., .).
    """
    def acc(u, v):
        r = u - wind
        q = sqrt(r * r + v * v)
        return -eps_d * q * r - eps_l * q * v, -eps_d * q * v + eps_l * q * r

    def jet1(u, v, a, b):
        r = u - wind
        q = sqrt(r * r + v * v)
        if q > 0.0:
            uu, uv, vv = r * r / q, r * v / q, v * v / q
        else:
            uu = uv = vv = 0.0
        a11 = -eps_d * (q + uu) - eps_l * uv
        a12 = -eps_d * uv - eps_l * (q + vv)
        a21 = -eps_d * uv + eps_l * (q + uu)
        a22 = -eps_d * (q + vv) + eps_l * uv
        return (-eps_d * q * r - eps_l * q * v, -eps_d * q * v + eps_l * q * r,
                a11 * a + a12 * b, a21 * a + a22 * b)

    def jet2(u, v, a, b, c, d):
        r = u - wind
        q = sqrt(r * r + v * v)
        if q > 0.0:
            uq, vq = r / q, v / q
            s = uq * a + vq * b
            perp = (a * a + b * b - s * s) / q
            hu = r * perp + 2.0 * s * a          # second derivative of q r along (a, b)
            hv = v * perp + 2.0 * s * b          # and of q v
            qa, qb = q * a + s * r, q * b + s * v
            sc = uq * c + vq * d
            qc, qd = q * c + sc * r, q * d + sc * v
        else:
            hu = hv = qa = qb = qc = qd = 0.0
        return (-eps_d * q * r - eps_l * q * v, -eps_d * q * v + eps_l * q * r,
                -eps_d * qa - eps_l * qb, -eps_d * qb + eps_l * qa,
                -eps_d * (qc + hu) - eps_l * (qd + hv), -eps_d * (qd + hv) + eps_l * (qc + hu))
    return acc, jet1, jet2


def quadratic_acceleration(eps_d, eps_l, u, v, wind=0.0):
    """The acceleration of Eq. 4 (without gravity) on floats, complex numbers or
    numpy arrays of (u, v) alike (e.g. many launch angles at once)."""
    return _quadratic_jets(eps_d, eps_l, wind, np.sqrt)[0](u, v)


def _quadratic_jacobian(eps_d, eps_l, u, v, wind=0.0):
    jet1 = _quadratic_jets(eps_d, eps_l, wind)[1]
    (_, _, a11, a21), (_, _, a12, a22) = jet1(u, v, 1.0, 0.0), jet1(u, v, 0.0, 1.0)
    return (a11, a12), (a21, a22)


def _quadratic_hessian(eps_d, eps_l, u, v, wind=0.0):
    """Second derivatives from the jets: H[e, e] along e = (1, 0), (0, 1), (1, 1)."""
    jet2 = _quadratic_jets(eps_d, eps_l, wind)[2]
    (*_, xuu, yuu), (*_, xvv, yvv) = jet2(u, v, 1.0, 0.0, 0.0, 0.0), jet2(u, v, 0.0, 1.0, 0.0, 0.0)
    *_, xs, ys = jet2(u, v, 1.0, 1.0, 0.0, 0.0)
    return (xuu, 0.5 * (xs - xuu - xvv), xvv), (yuu, 0.5 * (ys - yuu - yvv), yvv)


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


@dataclass(frozen=True)
class QuadraticAero(Model):
    """Drag and lift proportional to the speed squared, Eq. 4 of the paper.

    du/dt = -eps_d q u - eps_l q v,  dv/dt = -eps_d q v + eps_l q u - 1.
    The force law is written here once (``_quadratic_jets``); the solvers
    integrate it (drag alone: the hodograph quadrature of projlib.flight, no ODE).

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

    def acceleration(self, u, v):
        return quadratic_acceleration(self.eps_d, self.eps_l, u, v)

    def jacobian(self, u, v):
        return _quadratic_jacobian(self.eps_d, self.eps_l, u, v)

    def hessian(self, u, v):
        return _quadratic_hessian(self.eps_d, self.eps_l, u, v)

    def _jets(self):
        return _quadratic_jets(self.eps_d, self.eps_l)

    def time_bound(self, zeta):
        return _quadratic_time_bound(self.eps_d, self.eps_l, zeta)

    @property
    def lift(self):
        return abs(self.eps_l)           # downforce (topspin) loops too

    @property
    def conservative(self):
        return self.eps_d == 0.0

    #: d(q**2/2 + y)/dt = -eps_d q**3 (Eq. 4)
    energy_decays = True
