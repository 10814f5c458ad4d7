"""Exceptions raised by projlib.

Every bad input raises :class:`ParameterError` (a ``ValueError``) naming the
parameter, the value received and the allowed range.  A flight that never
returns to the landing height raises :class:`NoLandingError`; a numerical
method that fails raises :class:`ConvergenceError` with the solver's message.
"""


class ProjlibError(Exception):
    """Base class of every projlib exception."""


class ParameterError(ProjlibError, ValueError):
    """An argument is of the wrong type or outside its allowed range."""


class NoLandingError(ProjlibError):
    """The flight never comes back down to the landing height ``zeta``."""


class ConvergenceError(ProjlibError, RuntimeError):
    """A numerical solver did not converge; the message carries its reason."""
