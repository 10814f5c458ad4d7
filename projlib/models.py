"""The aerodynamic models of the paper, as frozen validated dataclasses.

All quantities are dimensionless (speeds in units of the launch speed, lengths
in q_i**2/g, times in q_i/g), exactly as in the paper's Eq. 4.
"""
import math
from dataclasses import dataclass

from ._validate import check_real

#: Largest aerodynamic coefficient accepted (a ball at 1000 times its weight
#: in drag is far outside sport; the limit keeps every solver bounded).
MAX_COEFFICIENT = 1000.0


@dataclass(frozen=True)
class Vacuum:
    """Projectile in vacuum: gravity only (du/dt = 0, dv/dt = -1)."""

    @property
    def label(self):
        return "vacuum"


@dataclass(frozen=True)
class LinearAero:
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
        return f"linearized (alpha={self.alpha:g}, beta={self.beta:g})"


@dataclass(frozen=True)
class QuadraticAero:
    """Drag and lift proportional to the speed squared, Eq. 4 of the paper.

    du/dt = -eps_d q u - eps_l q v,  dv/dt = -eps_d q v + eps_l q u - 1.
    Integrated numerically.

    Parameters
    ----------
    eps_d : float
        Drag-to-weight ratio k q_i^2/(m g) (Eq. 6), in [0, 1000].
    eps_l : float
        Lift-to-weight ratio l q_i^2/(m g) (Eq. 6), in [0, 1000].

    Examples
    --------
    >>> QuadraticAero(eps_d=0.5).eps_l
    0.0
    """

    eps_d: float = 0.0
    eps_l: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "eps_d", check_real("eps_d", self.eps_d, 0.0, MAX_COEFFICIENT))
        object.__setattr__(self, "eps_l", check_real("eps_l", self.eps_l, 0.0, MAX_COEFFICIENT))

    @property
    def label(self):
        return f"quadratic (eps_D={self.eps_d:g}, eps_L={self.eps_l:g})"


MODELS = (Vacuum, LinearAero, QuadraticAero)
