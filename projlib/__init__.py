"""projlib: the optimum projection angle of sports projectiles, after Tsuboi.

Dimensionless models (Vacuum, LinearAero Eq. 9, QuadraticAero Eq. 4), their
flights and optimum angles, the paper's closed forms and perturbation series,
and the run-up (extended projection) model.  See DESIGN.md for the API.

>>> import projlib as pl
>>> round(pl.optimum_angle(pl.Vacuum()).theta_deg, 9)
45.0
"""
import importlib

from . import errors
from .errors import ConvergenceError, NoLandingError, ParameterError
from .flight import Trajectory, flight_range, flight_time, trajectory
from .models import LinearAero, QuadraticAero, Vacuum
from .optimum import Optimum, initial_slope, optimum_angle

__version__ = "0.1.0"

# submodules load on first use (perturbation, plotting and widgets import
# sympy, matplotlib or ipywidgets, which the physics modules never need)
_LAZY = ("formulas", "runup", "perturbation", "plotting", "widgets", "sports")


def __getattr__(name):
    if name in _LAZY:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'projlib' has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + list(_LAZY))


__all__ = [
    "Vacuum", "LinearAero", "QuadraticAero", "Trajectory", "Optimum",
    "trajectory", "flight_range", "flight_time", "optimum_angle", "initial_slope",
    "ParameterError", "NoLandingError", "ConvergenceError",
    "errors", *_LAZY,
]
