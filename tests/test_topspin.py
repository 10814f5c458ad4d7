"""Topspin: the quadratic law (Eq. 4) with a downforce, eps_L < 0, against an independent
integration (scipy's LSODA, not the library's DOP853) and an independent optimum search."""
import math
import re

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

import projlib as pl
from projlib import sports
from projlib.core.limits import MAX_DOWNFORCE
from projlib.errors import NoLandingError, ParameterError, TooManyLoopsError


def _reference(eps_d, eps_l, theta, zeta):
    """(range, flight time) by LSODA with a landing event on y = zeta; None if it never lands."""
    def rhs(t, s):
        u, v = s[2], s[3]
        q = math.hypot(u, v)
        return [u, v, -eps_d * q * u - eps_l * q * v, -eps_d * q * v + eps_l * q * u - 1.0]

    def land(t, s):
        return s[1] - zeta
    land.terminal, land.direction = True, -1
    sol = solve_ivp(rhs, (0.0, 200.0), [0.0, 0.0, math.cos(theta), math.sin(theta)],
                    method="LSODA", events=land, rtol=1e-12, atol=1e-14)
    events = [t for t in sol.t_events[0] if t > 1e-9]
    if not events:
        return None
    i = list(sol.t_events[0]).index(events[0])
    return float(sol.y_events[0][i][0]), float(events[0])


# the topspin balls' region: drag present, downforce up to a few times the weight
BALLS = [(eps_d, eps_l) for eps_d in (0.5, 2.0) for eps_l in (-0.2, -1.0, -3.0, -5.0)]


@pytest.mark.parametrize("eps_d, eps_l", BALLS + [(0.0, -0.2), (0.0, -1.0)])
@pytest.mark.parametrize("zeta", [0.0, -0.3, 0.02])
def test_downforce_flights_match_an_independent_integration(eps_d, eps_l, zeta):
    model = pl.QuadraticAero(eps_d, eps_l)
    for deg in (5.0, 30.0, 60.0, 85.0):
        th = math.radians(deg)
        ref = _reference(eps_d, eps_l, th, zeta)
        if ref is None:
            with pytest.raises(NoLandingError):
                pl.trajectory(model, th, zeta, n=2)
            continue
        tr = pl.trajectory(model, th, zeta, n=2)
        assert tr.range == pytest.approx(ref[0], rel=1e-8, abs=1e-12), (deg, eps_d, eps_l)
        assert tr.flight_time == pytest.approx(ref[1], rel=1e-8), (deg, eps_d, eps_l)


@pytest.mark.parametrize("eps_d, eps_l, zeta", [(0.05, -3.0, -1.0), (0.0, -2.0, -3.0)])
def test_a_strong_downforce_with_little_drag_loops_and_is_refused_not_mis_solved(
        eps_d, eps_l, zeta):
    # the mirror image of a lifting flight launched backwards: it curls and climbs
    # (LSODA: the first case lands only after many loops, at x = -41, t = 84)
    th = math.radians(60.0)
    ref = _reference(eps_d, eps_l, th, zeta)
    try:
        r = pl.flight_range(pl.QuadraticAero(eps_d, eps_l), th, zeta)
    except TooManyLoopsError as exc:
        # refused, and said so; a flight given up lands, if at all, only after many loops
        # (a flight without loops comes down to zeta = -3 within t = 3)
        assert re.search(r"gave up after .* \(\d+ loops\).* may still land later", str(exc))
        assert ref is None or ref[1] > 10.0, ref
    except NoLandingError:
        assert ref is None
    else:
        assert r == pytest.approx(ref[0], rel=1e-8)


def test_the_balance_of_drag_and_downforce_is_not_taken_for_no_air():
    # eps_d + eps_l = 0: the forces do not cancel (drag acts along the velocity, the downforce
    # across it), so the flight is not the vacuum's and no closed form for no air applies
    th = math.radians(45.0)
    ref = _reference(0.5, -0.5, th, 0.0)
    assert pl.flight_range(pl.QuadraticAero(0.5, -0.5), th) == pytest.approx(ref[0], rel=1e-8)
    assert ref[0] < 0.9


@pytest.mark.parametrize("eps_d, eps_l, zeta",
                         [(0.0, -0.5, 0.0), (0.5, -0.5, 0.0), (2.0, -1.0, -0.3),
                          (1.0, -3.0, 0.0), (0.3, -3.0, -0.5), (3.0, -5.0, 0.0)])
def test_downforce_optimum_matches_an_independent_search(eps_d, eps_l, zeta):
    opt = pl.optimum_angle(pl.QuadraticAero(eps_d, eps_l), zeta)
    grid = np.radians(np.linspace(1.0, 89.0, 45))
    ranges = [(_reference(eps_d, eps_l, th, zeta) or (-1.0,))[0] for th in grid]
    i = int(np.argmax(ranges))
    best = minimize_scalar(lambda th: -_reference(eps_d, eps_l, th, zeta)[0],
                           bounds=(grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]),
                           method="bounded", options={"xatol": 1e-9})
    assert opt.theta == pytest.approx(best.x, abs=1e-6)
    assert opt.range == pytest.approx(-best.fun, rel=1e-9)


def test_downforce_shortens_and_lift_lengthens_a_flight():
    th = math.radians(30.0)
    down, none, up = (pl.flight_range(pl.QuadraticAero(0.5, e), th) for e in (-0.5, 0.0, 0.5))
    assert down < none < up
    # and lowers the optimum angle's range while raising the angle (a flatter path dives)
    o_down, o_none = pl.optimum_angle(pl.QuadraticAero(0.5, -0.5)), pl.optimum_angle(
        pl.QuadraticAero(0.5))
    assert o_down.range < o_none.range


def test_downforce_beyond_the_limit_is_refused_with_the_rule():
    with pytest.raises(ParameterError, match="eps_l") as exc:
        pl.QuadraticAero(0.5, -MAX_DOWNFORCE * 1.0001)
    assert str(-MAX_DOWNFORCE) in str(exc.value)


# --- in SI: topspin is a negative spin -------------------------------------------------
def test_topspin_lob_lands_shorter_than_a_flat_one_with_the_quadratic_law():
    flat = sports.flight("tennis ball (lob)", 20.0, 35.0)
    top = sports.flight("tennis ball (lob)", 20.0, 35.0, spin=-2000.0)
    assert top.dimensionless.eps_l < 0.0 and top.dimensionless.lift_coefficient < 0.0
    assert top.range < flat.range
    # Stepanek's relation is odd in S: topspin is backspin's lift reversed
    back = sports.flight("tennis ball (lob)", 20.0, 35.0, spin=2000.0)
    assert top.dimensionless.eps_l == pytest.approx(-back.dimensionless.eps_l, rel=1e-15)


def test_topspin_with_the_linearized_model_is_refused_with_the_reason():
    with pytest.raises(ParameterError, match="topspin"):
        sports.flight("tennis ball (lob)", 20.0, 35.0, spin=-2000.0, model="linear")
