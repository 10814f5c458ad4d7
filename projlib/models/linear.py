"""LinearAero: linearized drag and lift (Eq. 9 of the paper), in closed form."""
import math
from dataclasses import dataclass

from ..core.limits import MAX_COEFFICIENT
from ..core.validate import check_real
from ..core.variational import Kernel
from .base import Model

#: The linear force law of Eq. 9 and its (constant) Jacobian, as statements
#: (see projlib.core.variational.Kernel).
_FORCE = """
ax = -alpha * u - beta * v
ay = -alpha * v + beta * u
"""
_JET = _FORCE + """
jx = -alpha * a - beta * b
jy = -alpha * b + beta * a
"""
_JET2 = _JET + """
kx = -alpha * c - beta * d
ky = -alpha * d + beta * c
"""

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

    def acceleration(self, u, v):
        return -self.alpha * u - self.beta * v, -self.alpha * v + self.beta * u

    def jacobian(self, u, v):
        return (-self.alpha, -self.beta), (self.beta, -self.alpha)

    def hessian(self, u, v):
        return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)

    def kernel(self):
        return Kernel((("alpha", self.alpha), ("beta", self.beta)), (_FORCE, _JET, _JET2))

    def time_bound(self, zeta):
        return 60.0 + 6.0 * abs(zeta) * (1.0 + self.alpha)

    @property
    def lift(self):
        return self.beta

    @property
    def conservative(self):
        return self.alpha == 0.0
