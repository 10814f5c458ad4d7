"""Smoke test of the benchmark baselines (benchmarks/baselines.py).

One cheap case (quadratic drag alone, eps_D = 1, zeta = 0): each baseline's
optimum angle is within its expected accuracy of projlib's.  The benchmark
itself (timings, targets) runs with ``make bench``, never in the tests.
"""
import math
import os
import sys

import pytest

import projlib as pl

BENCH = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "benchmarks")


@pytest.fixture(scope="module")
def baselines():
    sys.path.insert(0, BENCH)
    try:
        import baselines
    finally:
        sys.path.remove(BENCH)
    return baselines


@pytest.fixture(scope="module")
def projlib_optimum():
    return pl.optimum_angle(pl.QuadraticAero(eps_d=1.0))


MODEL = pl.QuadraticAero(eps_d=1.0)


def test_paper_method_is_within_one_degree_of_projlib(baselines, projlib_optimum):
    res = baselines.paper_method(MODEL)
    assert abs(math.degrees(res.theta - projlib_optimum.theta)) < 1.0
    # the answer is a point of the paper's grid pi/4 + k pi/100
    k = (res.psi - math.pi / 4) / (math.pi / 100)
    assert abs(k - round(k)) < 1e-9


def test_straightforward_default_is_within_a_hundredth_of_a_degree(baselines, projlib_optimum):
    res = baselines.straightforward(MODEL)
    assert abs(math.degrees(res.theta - projlib_optimum.theta)) < 0.01


def test_straightforward_tight_is_within_1e_4_degree(baselines, projlib_optimum):
    res = baselines.straightforward(MODEL, tight=True)
    assert abs(math.degrees(res.theta - projlib_optimum.theta)) < 1e-4


def test_straightforward_range_at_zeta_zero_is_not_cut_at_launch(baselines):
    # the landing event is exactly 0 at t = 0 when zeta = 0: a grazing launch
    # that lands within the first solver step must still get its true range
    # (a plain event y - zeta returns 0 here: brentq stops at t = 0)
    theta = 1e-3
    r = baselines.ivp_range(pl.Vacuum(), theta, 0.0, first_step=0.05)
    assert r == pytest.approx(math.sin(2 * theta), rel=1e-6)
