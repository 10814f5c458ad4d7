"""LinearAero: linearized drag and lift (Eq. 9 of the paper), in closed form."""
import math
from dataclasses import dataclass

import numpy as np

from ..core.limits import MAX_COEFFICIENT, ZETA_MAX, ZETA_MIN
from ..core.validate import check_real
from ..flight import linear as _linear
from ..paper import formulas
from .base import Model
from .vacuum import _vacuum_ranges

__all__ = ["LinearAero"]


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
