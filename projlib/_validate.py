"""Argument checks shared by every public function (no NaN ever gets through)."""
import math
import numbers

from .errors import ParameterError


def _fmt(x):
    return f"{x:.6g}" if isinstance(x, float) else repr(x)


def check_real(name, value, low=-math.inf, high=math.inf, *,
               low_open=False, high_open=False, allowed=None):
    """Return ``value`` as a float, or raise ParameterError naming it.

    ``low``/``high`` are the bounds of the allowed interval; ``*_open`` makes
    that end exclusive.  Booleans, strings, None, arrays, NaN and infinities
    are rejected.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(
            f"{name} must be a real number, got {value!r} of type {type(value).__name__}")
    x = float(value)
    lo = "(" if low_open else "["
    hi = ")" if high_open else "]"
    allowed = allowed or f"{lo}{_fmt(float(low))}, {_fmt(float(high))}{hi}"
    if not math.isfinite(x):
        raise ParameterError(f"{name} must be a finite number in {allowed}, got {x!r}")
    if (x < low) or (low_open and x == low) or (x > high) or (high_open and x == high):
        raise ParameterError(f"{name} must be in {allowed}, got {_fmt(x)}")
    return x


def check_angle(name, value):
    """A launch or projection angle in radians, in [0, pi/2]."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        x = float(value)
        if math.isfinite(x) and not (0.0 <= x <= math.pi / 2):
            raise ParameterError(
                f"{name} must be in [0, pi/2] radians (0 to 90 degrees), got {x:.6g} rad"
                f" ({math.degrees(x):.4g} deg)")
    return check_real(name, value, 0.0, math.pi / 2, allowed="[0, pi/2] radians")


def check_int(name, value, low, high):
    """An integer in [low, high]."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ParameterError(
            f"{name} must be an integer in [{low}, {high}], got {value!r}")
    v = int(value)
    if not low <= v <= high:
        raise ParameterError(f"{name} must be an integer in [{low}, {high}], got {v}")
    return v
