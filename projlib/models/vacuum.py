"""Vacuum: gravity only, in closed form (Eq. 10 for the optimum)."""
import math
from dataclasses import dataclass

import numpy as np

from ..flight import linear as _linear
from ..paper import formulas, runup
from .base import Model

__all__ = ["Vacuum"]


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
