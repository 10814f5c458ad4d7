"""The one internal result of every landing solver: a status, the landing and its slope."""
import enum
import math
from dataclasses import dataclass

from ..errors import NoLandingError, TooManyLoopsError, ZetaAboveApexError

__all__ = ["Status", "Landing", "never", "LEVEL_FLIGHT", "REPEATS"]

#: Reasons a flight never lands (completing "never comes back down to zeta").
LEVEL_FLIGHT = (": lift exactly balances gravity at this launch, the projectile flies level "
                "for ever")
REPEATS = ": its loops repeat without reaching it"


class Status(enum.Enum):
    """How a flight ends at the landing height zeta."""

    LANDED = "landed"             # first downward crossing of y = zeta
    TOUCHED = "touched"           # a lowest point within TOUCH_TOL of zeta
    NEVER = "never lands"         # stays above or below zeta for ever
    LOOP_LIMIT = "loop limit"     # loops more often than the solver follows


@dataclass(slots=True)       # not frozen: an internal value built per flight, kept cheap
class Landing:
    """Where and how a flight lands (plain floats; nan where unknown).

    ``slope`` is dL/dp for the launch parameter p whose launch-velocity
    derivative the solver was given.  When ``status`` is NEVER or LOOP_LIMIT
    only the apex and ``reason`` are meaningful; :meth:`error` is the
    exception the public functions raise for it.
    """

    status: Status
    T: float = math.nan
    x: float = math.nan
    u: float = math.nan
    v: float = math.nan
    apex_t: float = 0.0
    apex_x: float = 0.0
    apex_y: float = 0.0
    dx: float = math.nan    # d x(T)/dp at fixed T, for a launch parameter p
    dy: float = math.nan    # d y(T)/dp at fixed T
    dips: int = 0           # lowest points of y passed (above zeta) before landing
    dL: float = math.nan    # dL/dp when known directly (hodograph solution)
    reason: str = ""        # why a flight never lands, for the error message
    zeta: float = 0.0
    steps: int = 0          # integration steps taken (the work done), 0 if exact
    stiff: bool = False     # integrated by LSODA after DOP853 met stiffness

    @property
    def lands(self):
        return self.status is Status.LANDED or self.status is Status.TOUCHED

    @property
    def slope(self):
        """dL/dp = x_p + u(T) T_p with T_p = -y_p / v(T) (implicit function theorem)."""
        if not math.isnan(self.dL):
            return self.dL
        if self.v == 0.0:
            return math.nan
        return self.dx - self.u * self.dy / self.v

    def error(self):
        """The exception for a flight that does not land (None if it does)."""
        if self.lands:
            return None
        if self.status is Status.LOOP_LIMIT:
            return TooManyLoopsError(self.reason)
        if self.apex_y < self.zeta and self.reason is not LEVEL_FLIGHT:
            err = ZetaAboveApexError(
                f"zeta must be below the apex height {self.apex_y!r} of this flight, "
                f"got {self.zeta!r}")
            err.apex_y = self.apex_y
            return err
        return NoLandingError(
            f"the flight never comes back down to zeta = {self.zeta!r}{self.reason}")


def never(zeta, apex=(0.0, 0.0, 0.0), reason="", status=Status.NEVER):
    """A Landing for a flight that does not come down to zeta."""
    t, x, y = apex
    return Landing(status, apex_t=t, apex_x=x, apex_y=y, reason=reason, zeta=zeta)
