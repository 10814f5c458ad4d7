"""Vacuum: gravity only, in closed form (Eq. 10 for the optimum)."""
import math
from dataclasses import dataclass

from .base import Model

__all__ = ["Vacuum"]


def _zero_jets():
    def acc(u, v):
        return 0.0, 0.0

    def jet1(u, v, a, b):
        return 0.0, 0.0, 0.0, 0.0

    def jet2(u, v, a, b, c, d):
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    return acc, jet1, jet2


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

    def _jets(self):
        return _zero_jets()

    def time_bound(self, zeta):
        return 2.0 + math.sqrt(2.0 * abs(zeta))

    lift = 0.0
