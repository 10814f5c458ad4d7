"""The aerodynamic models, as frozen validated dataclasses, and their protocol.

All quantities are dimensionless (speeds in units of the launch speed, lengths
in q_i**2/g, times in q_i/g), exactly as in the paper's Eq. 4.

Every model is a :class:`Model`: it carries its physics only.  A new force
model is one subclass that defines :meth:`Model.acceleration` (the
aerodynamic acceleration; gravity is added by the library); a Jacobian and
declared facts are optional and only make it faster (see :class:`Model`).
The equations of motion and their variational equations are built from it
by :mod:`projlib.core.variational`; the closed-form fast paths of the
built-in models live with the solvers, in :mod:`projlib.flight.fast_paths`.

One file per force law: base.py (the protocol), vacuum.py, linear.py (Eq. 9),
quadratic.py (Eq. 4) and wind.py; a new force model is a new file here,
re-exported below.
"""
from ..core.limits import MAX_COEFFICIENT
from .base import Model
from .linear import LinearAero
from .quadratic import QuadraticAero
from .vacuum import Vacuum
from .wind import MAX_WIND, Wind

__all__ = ["Model", "Vacuum", "LinearAero", "QuadraticAero", "Wind", "MODELS",
           "MAX_COEFFICIENT", "MAX_WIND"]

MODELS = (Vacuum, LinearAero, QuadraticAero, Wind)
