"""projlib: the optimum projection angle of sports projectiles, after Tsuboi.

Dimensionless models (Vacuum, LinearAero Eq. 9, QuadraticAero Eq. 4, Wind), their
flights and optimum angles, the paper's closed forms and perturbation series,
and the run-up (extended projection) model.  docs/architecture.md describes the
layers; README.md, "Using the library", the API.

>>> import projlib as pl
>>> round(pl.optimum_angle(pl.Vacuum()).theta_deg, 9)
45.0
"""
import importlib
import importlib.util

from . import errors
from .errors import ConvergenceError, NoLandingError, ParameterError
from .flight import Trajectory, flight_range, flight_time, trajectory
from .models import LinearAero, Model, QuadraticAero, Vacuum, Wind
from .optimum import Method, Optimum, initial_slope, optimum_angle

__version__ = "0.1.0"      # the only place: pyproject.toml reads it from here

# submodules load on first use (perturbation, plotting and widgets import
# sympy, matplotlib or ipywidgets, which the physics modules never need):
# public name -> its module in the package tree
_LAZY = {
    "formulas": ".paper.formulas",
    "runup": ".paper.runup",
    "perturbation": ".paper.perturbation",
    "lambert": ".paper.lambert",
    "plotting": ".course.plotting",
    "widgets": ".course.widgets",
    "sports": ".sports",
    "checks": ".course.checks",
}
# the lazy names ``from projlib import *`` gives (checks is reached as pl.checks only)
_STAR = ("formulas", "runup", "perturbation", "lambert", "plotting", "widgets", "sports")


def __getattr__(name):
    if name in _LAZY:
        module = importlib.import_module(_LAZY[name], __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'projlib' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "Vacuum", "LinearAero", "QuadraticAero", "Wind", "Model", "Trajectory", "Optimum",
    "Method", "trajectory", "flight_range", "flight_time", "optimum_angle", "initial_slope",
    "ParameterError", "NoLandingError", "ConvergenceError",
    "errors",
    # the submodules that exist in this installation (``from projlib import *``)
    *(name for name in _STAR if importlib.util.find_spec(_LAZY[name], __name__) is not None),
]
