"""Wind: the quadratic law on the air-relative velocity, against independent routes."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import projlib as pl
from projlib.errors import ParameterError


def ivp_landing(ed, el, wind, theta, zeta=0.0):
    """Independent: solve_ivp DOP853 at its tightest, landing by a terminal event."""
    def rhs(t, s):
        r, v = s[2] - wind, s[3]
        q = math.hypot(r, v)
        return [s[2], v, -ed * q * r - el * q * v, -ed * q * v + el * q * r - 1.0]

    def land(t, s):
        return s[1] - zeta
    land.terminal, land.direction = True, -1
    sol = solve_ivp(rhs, (0.0, 200.0), [0.0, 0.0, math.cos(theta), math.sin(theta)],
                    method="DOP853", rtol=1e-13, atol=1e-15, events=land)
    return sol.t_events[0][0], sol.y_events[0][0][0]


def ivp_optimum(ed, el, wind, zeta, near, h=1e-3):
    """Independent optimum: root of the 4th-order central difference of the
    solve_ivp range (error ~h^4 + 1e-13/h, about 1e-10 rad) within 0.1 rad of ``near``."""
    def L(th):
        return ivp_landing(ed, el, wind, th, zeta)[1]

    def slope(th):
        return (8 * (L(th + h) - L(th - h)) - (L(th + 2 * h) - L(th - 2 * h))) / (12 * h)
    return brentq(slope, near - 0.1, near + 0.1, xtol=1e-12)


def outcome(f, *args):
    """f(*args), or the exception's type and text (both models must agree on either)."""
    try:
        return f(*args)
    except pl.errors.ProjlibError as exc:
        return type(exc), str(exc)


@pytest.mark.parametrize("ed,el,zeta", [(0.5, 0.0, 0.0), (0.5, 0.1, 0.0), (1.0, 0.0, -0.3),
                                        (0.2, 0.4, 0.1), (0.0, 0.3, 0.0), (3.0, 0.0, -1.0)])
def test_no_wind_reproduces_the_quadratic_law_bit_for_bit(ed, el, zeta):
    # Wind(wind=0) runs QuadraticAero's own code (its rhs, exact landing, time bound x 1.0):
    # the same operations in the same order, so the same bits on any CPU
    calm, still = pl.QuadraticAero(ed, el), pl.Wind(ed, el, 0.0)
    for th in (0.0, 0.3, 0.7, 1.2, math.pi / 2):
        assert outcome(pl.flight_range, still, th, zeta) == outcome(pl.flight_range, calm, th, zeta)
        assert outcome(pl.flight_time, still, th, zeta) == outcome(pl.flight_time, calm, th, zeta)
    a, b = pl.trajectory(still, 0.6, zeta, n=21), pl.trajectory(calm, 0.6, zeta, n=21)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.y, b.y) and a.apex_y == b.apex_y
    oa, ob = pl.optimum_angle(still, zeta), pl.optimum_angle(calm, zeta)
    assert (oa.theta, oa.range, oa.flight_time, oa.method) == (ob.theta, ob.range,
                                                               ob.flight_time, ob.method)


@settings(max_examples=15)
@given(ed=st.just(0.0) | st.floats(1e-6, 2.0), el=st.just(0.0) | st.floats(1e-6, 0.4),
       wind=st.floats(-0.5, 0.5),
       th=st.floats(0.2, 1.3), zeta=st.floats(-1.0, 0.0))
def test_wind_range_and_time_match_an_independent_integration(ed, el, wind, th, zeta):
    T, X = ivp_landing(ed, el, wind, th, zeta)
    m = pl.Wind(ed, el, wind)
    assert pl.flight_time(m, th, zeta) == pytest.approx(T, rel=1e-11)
    assert pl.flight_range(m, th, zeta) == pytest.approx(X, rel=1e-11, abs=1e-13)


@settings(max_examples=15)
@given(ed=st.floats(0.05, 3.0), wind=st.floats(-0.6, 0.3), th=st.floats(0.3, 1.3),
       zeta=st.floats(-1.0, 0.0))
def test_wind_is_calm_air_seen_from_a_moving_frame(ed, wind, th, zeta):
    # Galilean invariance: in the air's frame the ball flies the calm quadratic law
    # from the launch velocity w0 - W (here by the hodograph, no ODE); heights and
    # times agree, and x differs by W T
    w0 = complex(math.cos(th), math.sin(th)) - wind
    air = pl.QuadraticAero(ed)
    T_air = pl.flight_time(air, math.atan2(w0.imag, w0.real), zeta, speed=abs(w0))
    L_air = pl.flight_range(air, math.atan2(w0.imag, w0.real), zeta, speed=abs(w0))
    m = pl.Wind(ed, 0.0, wind)
    assert pl.flight_time(m, th, zeta) == pytest.approx(T_air, rel=1e-11)
    assert pl.flight_range(m, th, zeta) == pytest.approx(L_air + wind * T_air, rel=1e-11,
                                                         abs=1e-13)


def test_headwind_lowers_and_tailwind_raises_the_optimum_of_a_ball_with_drag():
    calm = pl.optimum_angle(pl.QuadraticAero(0.5))
    head = pl.optimum_angle(pl.Wind(0.5, 0.0, -0.2))
    tail = pl.optimum_angle(pl.Wind(0.5, 0.0, 0.2))
    assert head.theta < calm.theta < tail.theta
    assert head.range < calm.range < tail.range
    assert abs(head.theta - ivp_optimum(0.5, 0.0, -0.2, 0.0, head.theta)) < 1e-10


@pytest.mark.parametrize("ed,el,wind,zeta", [(1.0, 0.0, -0.3, 0.0), (0.3, 0.2, 0.15, -0.4),
                                             (2.0, 0.1, -0.1, 0.05)])
def test_wind_optimum_matches_an_independent_integration(ed, el, wind, zeta):
    opt = pl.optimum_angle(pl.Wind(ed, el, wind), zeta)
    assert opt.method == pl.Method.STATIONARY
    assert abs(opt.theta - ivp_optimum(ed, el, wind, zeta, opt.theta)) < 1e-10
    assert opt.range == pytest.approx(ivp_landing(ed, el, wind, opt.theta, zeta)[1], rel=1e-11)


def test_without_air_the_wind_does_nothing():
    assert pl.flight_range(pl.Wind(0.0, 0.0, -0.4), 0.6) == pytest.approx(math.sin(1.2),
                                                                           rel=1e-12)


@pytest.mark.parametrize("wind", [11.0, -10.5, math.nan, "1"])
def test_wind_outside_its_range_is_a_parameter_error_naming_it(wind):
    with pytest.raises(ParameterError, match="wind"):
        pl.Wind(0.5, 0.0, wind)
