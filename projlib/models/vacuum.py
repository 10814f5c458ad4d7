"""Vacuum: gravity only, in closed form (Eq. 10 for the optimum)."""
import math
from dataclasses import dataclass

from ..core.variational import Kernel
from .base import Model

__all__ = ["Vacuum"]


#: No aerodynamic force, to every order (see projlib.core.variational.Kernel).
_NO_FORCE = Kernel((), ("ax = ay = 0.0", "ax = ay = jx = jy = 0.0",
                        "ax = ay = jx = jy = kx = ky = 0.0"))


@dataclass(frozen=True)
class Vacuum(Model):
    """Projectile in vacuum: gravity only (du/dt = 0, dv/dt = -1)."""


    @property
    def label(self):
        return "vacuum"

    def acceleration(self, u, v):
        return 0.0, 0.0

    def jacobian(self, u, v):
        return (0.0, 0.0), (0.0, 0.0)

    def hessian(self, u, v):
        return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)

    def kernel(self):
        return _NO_FORCE

    def time_bound(self, zeta):
        return 2.0 + math.sqrt(2.0 * abs(zeta))

    lift = 0.0
