"""The aerodynamic models, as frozen validated dataclasses, and their protocol.

All quantities are dimensionless (speeds in units of the launch speed, lengths
in q_i**2/g, times in q_i/g), exactly as in the paper's Eq. 4.

Every model is a :class:`Model`: it carries its own physics, and the solvers
(:mod:`projlib.flight`, :mod:`projlib.optimum`) ask it, never its type.  A new
force model is one subclass that defines :meth:`Model.rhs` (the right-hand
side with its Jacobian for the variational equations) and
:meth:`Model.time_bound`; everything else has a default.  :class:`Wind` is
the example.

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
