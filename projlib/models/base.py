"""The protocol every aerodynamic model follows: :class:`Model`, a base class with defaults.

All quantities are dimensionless (speeds in units of the launch speed, lengths
in q_i**2/g, times in q_i/g), exactly as in the paper's Eq. 4.
"""

__all__ = ["Model"]


class Model:
    """The protocol every aerodynamic model follows (a base class with defaults).

    Required of a new model: :meth:`rhs` and :meth:`time_bound`.  Optional:
    the exact fast paths :meth:`exact_landing`, :meth:`exact_states`,
    :meth:`exact_ranges` and :meth:`exact_optimum`, and
    the facts the optimum search uses (:attr:`lift`, :attr:`conservative`,
    :attr:`closed_form`, :attr:`no_forces`, :attr:`guess_shift`,
    :attr:`tight_report`).
    """

    #: True when the flights are exact closed forms (cheap, no integration).
    closed_form = False

    @property
    def label(self):
        """A short name with the parameters, for titles and messages."""
        return type(self).__name__

    def exact_ranges(self, thetas, zeta):
        """Ranges at many launch angles at once from a closed form, NaN where the flight
        never comes down to zeta; None (the default) when the model has no such form."""
        return None

    def rhs(self, with_sens):
        """``f(t, s)`` -> ds/dt for the state s = (x, y, u, v), or with
        ``with_sens`` (x, y, u, v, x_p, y_p, u_p, v_p) including the
        variational equations d(u_p, v_p)/dt = J (u_p, v_p) (J the Jacobian of
        the acceleration).  Lists in, lists out (it is called per ODE step)."""
        raise NotImplementedError

    def time_bound(self, zeta):
        """A time by which every flight that lands at ``zeta`` has landed."""
        raise NotImplementedError

    def landing_second_order(self, w0, dw0, ddw0, zeta, rtol):
        """The landing with d2L/dp2 and d2T/dp2 (a ``_second_order.Flight2``) for
        Newton steps of the optimum search, ``dw0``, ``ddw0`` the derivatives of
        the launch velocity in p; None (the default) when the model has no such
        path or the flight is not a plain landing (the search then brackets)."""
        return None

    @property
    def lift(self):
        """Size of the lift (0: one apex per flight, no loops, a smooth range)."""
        return 0.0

    @property
    def conservative(self):
        """True when nothing but lift acts besides gravity (no drag): the height
        then moves periodically and a looping flight's dips repeat."""
        return False

    @property
    def no_forces(self):
        """True when only gravity acts: the optimum is Eq. 10 in closed form."""
        return False

    @property
    def energy_decays(self):
        """True when the energy q**2/2 + y never grows (lift does no work, drag
        only takes energy): a flight whose energy is below zeta cannot reach
        zeta again, which proves that it never lands."""
        return False

    @property
    def guess_shift(self):
        """First-order lowering of the optimum angle below vacuum's (rad): the
        optimum search starts there."""
        return 0.0

    @property
    def tight_report(self):
        """True when the optimum search's loose flights (SEARCH_RTOL) must be
        recomputed at full tolerance for the reported range."""
        return False

    def exact_landing(self, w0, zeta, dw0=None):
        """A Landing from an exact fast path, or None to integrate :meth:`rhs`."""
        return None

    def exact_states(self, w0, t):
        """(z, w) complex arrays at the times t from a closed form, or None."""
        return None

    def negligible_air(self, zeta, gamma):
        """True when the air changes every flight of launch speed <= 1 + gamma down
        to zeta by less than rounding (1e-17 relative): the vacuum's optimum holds."""
        return False

    def exact_optimum(self, zeta, gamma, guess):
        """A verified stationary maximum of the range from a closed-form fast path:
        (launch parameter p, its Landing, flights computed), or None (the default)
        for the general search.  ``guess()`` returns the search's own first guess of p."""
        return None
