"""The checks of lesson 04 (drag and lift combined): exercise id -> Check."""
import math

import numpy as np

import projlib as pl

from ...paper import formulas
from .core import (
    Check,
    optimum,
)


def _eq13_first_order(alpha, r):
    return math.pi / 4 - alpha * (math.sqrt(2) / 6 + math.sqrt(2) / 4 * r)


def _order_of_error(r, a1=0.01):
    def err(a):
        return abs(formulas.perturbation_optimum_angle(a, r)
                   - optimum(pl.LinearAero(alpha=a, beta=r * a)).theta)
    return math.log2(err(2 * a1) / err(a1))


def _straight_line_r():
    ser = pl.perturbation.series(2)
    coeffs = [float(ser.coefficient("theta_opt", 2, k)) for k in (2, 1, 0)]
    return float(max(np.roots(coeffs).real))


CHECKS = {
    "04.1": Check(
        "eq13(alpha, r): the second-order optimum angle (radians)", "function",
        formulas.perturbation_optimum_angle, unit="rad", atol=1e-12, rtol=1e-12,
        probes=((0.1, 0.0), (0.3, 1.0), (0.5, 2.0), (0.2, 0.5)),
        mistakes=lambda: [
            (_eq13_first_order, "only the first order: add the alpha^2 term of Eq. 13"),
            (lambda a, r: formulas.perturbation_optimum_angle(a, -r),
             "sign error in the lift terms (r): lift lowers the optimum at first order")],
        fallback="not yet: Eq. 13 has a first-order and a second-order term in alpha: compare each with the paper"),
    "04.2": Check(
        "the r at which Eq. 13 is a straight line in alpha", "number", _straight_line_r,
        atol=1e-4,
        mistakes=lambda: [(float(min(np.roots([-1 / 8, 1 / 6, 1 / 9]).real)),
                           "that root is negative; the lift-to-drag ratio r is positive")],
        fallback="not yet: a straight line in alpha has no alpha^2 term"),
    "04.3": Check(
        "optimum angle of the quadratic law, eps_D = eps_L = your eps (degrees)", "number",
        lambda my: optimum(pl.QuadraticAero(eps_d=my.eps, eps_l=my.eps)).theta_deg, unit="deg",
        atol=0.01, varies=True,
        mistakes=lambda my: [
            (optimum(pl.LinearAero(alpha=my.eps, beta=my.eps)).theta_deg,
             "that is the optimum of the wrong model: the linearized Eq. 9"),
            (math.degrees(formulas.perturbation_optimum_angle(my.eps, 1.0)),
             "that is Eq. 13, an approximation for the linearized model"),
            (optimum(pl.QuadraticAero(eps_d=my.eps)).theta_deg, "include the lift eps_L as well"),
            (optimum(pl.QuadraticAero(eps_d=0.5, eps_l=0.5)).theta_deg,
             "that is the example's 0.5: use your own (my.eps)"),
            (45.0, "right in vacuum but not with drag and lift")],
        fallback="not yet: the quadratic law with both coefficients at the task's values; the optimum in degrees"),
    "04.4": Check(
        "measured order p of Eq. 13's error at r = 1 (alpha = 0.01, 0.02)", "number",
        lambda: _order_of_error(1.0), atol=0.01,
        mistakes=lambda: [
            (_order_of_error(1.0) * math.log(2.0),
             "you used the natural log: alpha doubles from one to the other, so take the log to base 2"),
            (2.0 ** _order_of_error(1.0), "that is the ratio of the errors, not the exponent p")],
        fallback="not yet: compare Eq. 13's errors at the two alphas on a log scale: the order is the slope"),
}
