"""Linear drag without lift in closed form (Lambert W, beyond the paper), against two
independent routes: projlib's numerical landing of Eq. 9 and a 40-digit mpmath evaluation."""
import math

import mpmath as mp
import pytest

import projlib as pl
from projlib import lambert
from projlib.errors import NoLandingError, ParameterError

ALPHAS = (1e-9, 1e-6, 1e-3, 0.01, 0.1, 0.5, 1.0, 3.0, 10.0, 100.0, 1000.0)
ANGLES = (0.0, 0.001, 0.05, 0.3, 0.7, 1.2, math.pi / 2)
ZETAS = (0.0, -0.3, -5.0, 0.02, 0.4, -1000.0)


def _exact_range(a, th, z):
    with mp.workdps(40):
        a, th, z = mp.mpf(a), mp.mpf(th), mp.mpf(z)
        v = mp.sin(th)
        c = 1 + a * v
        b = c - a * a * z
        s = b + mp.lambertw(-c * mp.e ** (-b), 0)
        return mp.cos(th) * (1 - mp.e ** (-s)) / a


def _exact_optimum(a):
    with mp.workdps(40):
        a = mp.mpf(a)
        p = mp.findroot(lambda q: (1 + q) * mp.log(1 + q) - q - a * a,
                        mp.sqrt(2) * a if a < 0.1 else mp.e ** (1 + mp.lambertw((a * a - 1) / mp.e)) - 1)
        return mp.asin(a / p)


@pytest.mark.parametrize("alpha", ALPHAS)
def test_the_closed_form_range_agrees_with_the_numerical_landing_of_eq9(alpha):
    for th in ANGLES:
        for z in ZETAS:
            try:
                numerical = pl.flight_range(pl.LinearAero(alpha=alpha), th, z)
            except NoLandingError:
                with pytest.raises(NoLandingError):
                    lambert.linear_drag_range(alpha, th, z)
                continue
            closed = lambert.linear_drag_range(alpha, th, z)
            assert abs(closed - numerical) <= 2e-13 * abs(numerical) + 1e-300, (alpha, th, z)


@pytest.mark.parametrize("case", [(0.5, 0.001, 0.0), (1.0, 0.001, 0.0), (0.1, 0.7, -0.3),
                                  (1e-6, 0.3, 0.02), (100.0, 1.2, -5.0), (3.0, 0.3, 0.02)])
def test_the_closed_form_range_is_right_to_the_last_digits(case):
    exact = float(_exact_range(*case))
    assert abs(lambert.linear_drag_range(*case) - exact) <= 1e-15 * abs(exact)


@pytest.mark.parametrize("alpha", ALPHAS)
def test_the_closed_form_optimum_agrees_with_the_numerical_optimum_and_mpmath(alpha):
    closed = lambert.linear_drag_optimum_angle(alpha)
    assert abs(closed - pl.optimum_angle(pl.LinearAero(alpha=alpha)).theta) <= 1e-13
    assert abs(closed - float(_exact_optimum(alpha))) <= 5e-16


def test_no_drag_is_the_vacuum_and_bad_input_is_refused():
    assert lambert.linear_drag_range(0.0, 0.6, -0.3) == pl.formulas.vacuum_range(0.6, -0.3)
    assert lambert.linear_drag_optimum_angle(0.0) == math.pi / 4
    for bad in (-1.0, math.nan, math.inf, 1e4, "1"):
        with pytest.raises(ParameterError, match="alpha"):
            lambert.linear_drag_range(bad, 0.5)
    with pytest.raises(NoLandingError, match="apex"):
        lambert.linear_drag_landing_time(1.0, 0.1, 0.3)
