"""Quadratic drag without lift: the classical hodograph solution (no ODE).

With the slope s = tan(phi) of the velocity as the variable, Eq. 4 with
eps_l = 0 integrates once in closed form (Euler's solution):

    1/u(s)^2 = 1/u0^2 + 2 k (G(s0) - G(s)),   G(s) = (s sqrt(1+s^2) + asinh s)/2,

with k = eps_d and u the horizontal speed, and the flight follows by quadrature
from the launch slope s0 down to the landing slope s_L < s0:

    t = int u ds,   x = int u^2 ds,   y = int u^2 s ds   (over [s_L, s0]).

Landing solves y(s_L) = zeta by Newton's method (dy/ds_L = -u_L^2 s_L).  The
integrals use Gauss-Legendre panels graded towards the integrand's
singularities (s = +-i, and a pole just beyond s0 for strong drag), so they
are accurate to rounding.  The derivative of the range with respect to a
launch parameter p follows by differentiating under the integrals.
"""
import math

import numpy as np

from ..core.landing import Landing, Status, never

__all__ = ["DragFlight", "land_drag_only"]

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(16)


def _G(s):
    return 0.5 * (s * np.sqrt(1.0 + s * s) + np.arcsinh(s))


def _breaks(s_lo, s_hi, pole):
    """Panel ends from s_hi down to s_lo: no panel wider than its distance to
    the nearest singularity (the pole at ``pole`` > s_hi, and s = +-i)."""
    pts = [s_hi]
    s = s_hi
    while s > s_lo:
        width = min(pole - s, math.sqrt(1.0 + s * s), max(abs(s), 1.0))
        s = max(s - width, s_lo)
        pts.append(s)
    return np.array(pts[::-1])


class DragFlight:
    """One quadratic-drag flight from the launch velocity w0 (complex)."""

    def __init__(self, k, w0):
        self.k = k
        self.u0, v0 = w0.real, w0.imag
        self.s0 = v0 / self.u0
        s0 = self.s0
        self.C = 1.0 / self.u0 ** 2 + k * (s0 * math.sqrt(1.0 + s0 * s0) + math.asinh(s0))
        # 1/u^2 = C - 2 k G(s) vanishes just beyond s0: a real pole there
        rate = 2.0 * k * self.u0 ** 2 * math.sqrt(1.0 + self.s0 ** 2)
        self.pole = self.s0 + 1.0 / rate if rate > 0.0 else math.inf

    def u2(self, s):
        return 1.0 / (self.C - 2.0 * self.k * _G(s))

    def u2_scalar(self, s):
        return 1.0 / (self.C - self.k * (s * math.sqrt(1.0 + s * s) + math.asinh(s)))

    def nodes(self, s_lo, s_hi):
        """Quadrature nodes and weights over [s_lo, s_hi] (graded Gauss-Legendre panels)."""
        b = _breaks(s_lo, s_hi, self.pole)
        a, c = b[:-1, None], b[1:, None]
        half = 0.5 * (c - a)
        return (0.5 * (a + c) + half * _NODES).ravel(), (half * _WEIGHTS).ravel()

    def integrals(self, s_lo, s_hi, powers=False):
        """int u ds, int u^2 ds, int u^2 s ds (and int u^4, int u^4 s) over [s_lo, s_hi]."""
        s, w = self.nodes(s_lo, s_hi)
        u2 = self.u2(s)
        wu2 = w * u2
        out = [float(w @ np.sqrt(u2)), float(wu2.sum()), float(wu2 @ s)]
        if powers:
            wu4 = wu2 * u2
            out += [float(wu4.sum()), float(wu4 @ s)]
        return out

    def apex(self):
        """(t, x, y) at the top (s = 0), or the launch point if s0 <= 0."""
        if self.s0 <= 0.0:
            return 0.0, 0.0, 0.0
        t, x, y = self.integrals(0.0, self.s0)
        return t, x, y

    def landing_slope(self, zeta, y_apex):
        """Landing slope s_L < 0 with y(s_L) = zeta, by safeguarded Newton."""
        # y(s) = y_apex - int_s^0 u^2 s' ds' for s < 0 (s0 > 0); start from vacuum
        top = min(self.s0, 0.0)
        drop = y_apex - zeta                       # height to fall below the top
        if drop <= 0.0:
            return top
        u_top2 = self.u2_scalar(top)
        s = top - math.sqrt(top * top + 2.0 * drop / u_top2)   # vacuum from the top
        lo, hi = -math.inf, top
        for _ in range(100):
            fall = self.integrals(s, top)[2]       # int_s^top u^2 s ds (< 0)
            g = -fall - drop                       # fallen height minus the drop
            if g > 0.0:
                lo = s
            else:
                hi = s
            d = -self.u2_scalar(s) * s             # d(fallen)/d(-s) > 0
            s_new = s + g / d
            if not (lo < s_new < hi):
                s_new = 0.5 * (lo + hi) if math.isfinite(lo) else 2.0 * s - 1.0
            # quadratic convergence: once the step is below 1e-8 the next
            # one is at rounding level
            if abs(s_new - s) <= 1e-8 * abs(s):                 # relative: tiny slopes too
                return s_new + (self._correction(s_new, top, drop))
            s = s_new
        return s

    def _correction(self, s, top, drop):
        """One last Newton step from s (its error is far below rounding)."""
        g = -self.integrals(s, top)[2] - drop
        return g / (-self.u2_scalar(s) * s)


def land_drag_only(k, w0, zeta, dw0=None):
    """Landing of a quadratic-drag flight (drag k = eps_d > 0, no lift, u0 > 0).

    A Landing; its ``dL`` is dL/dp when ``dw0`` = dw0/dp is given.
    """
    fl = DragFlight(k, w0)
    t_ap, x_ap, y_ap = fl.apex()
    apex = (t_ap, x_ap, y_ap)
    if zeta > y_ap:
        return never(zeta, apex)
    if zeta == y_ap and fl.s0 <= 0.0:
        return Landing(Status.LANDED, 0.0, 0.0, w0.real, w0.imag, zeta=zeta)
    s_L = fl.landing_slope(zeta, y_ap)
    T, X, _, I4, I4s = fl.integrals(s_L, fl.s0, powers=True)
    u_L = math.sqrt(fl.u2_scalar(s_L))
    dL = math.nan
    if dw0 is not None:
        u0, s0, k = fl.u0, fl.s0, fl.k
        du0 = dw0.real
        ds0 = (dw0.imag * u0 - w0.imag * du0) / (u0 * u0)
        dC = -2.0 * du0 / u0 ** 3 + 2.0 * k * math.sqrt(1.0 + s0 * s0) * ds0
        x_p = u0 * u0 * ds0 - dC * I4                 # at fixed landing slope
        y_p = u0 * u0 * s0 * ds0 - dC * I4s
        uL2 = u_L * u_L
        ds_L = y_p / (uL2 * s_L) if s_L != 0.0 else math.nan   # from y(s_L, p) = zeta
        dL = x_p - uL2 * ds_L
    return Landing(Status.LANDED, T, X, u_L, u_L * s_L, t_ap, x_ap, y_ap, dL=dL, zeta=zeta)
