"""The checks of lesson 06 (run-up): exercise id -> Check."""
import math

import projlib as pl

from ...paper import runup
from .core import (
    Check,
    curve_judge,
    optimum,
)


def _eq20_cancels(bad):
    """06.2: wrong only at small or large gamma is the cancellation of Eq. 20."""
    if bad and all(g < 0.01 or g > 50 for g, _ in bad):
        return ("right where gamma is moderate, but wrong at small or large gamma: Eq. 20 as "
                "printed cancels there (2 cos(phi/3) - 1 with phi near pi); rewrite it, e.g. "
                "phi = pi - delta, or solve the cubic Eq. 19 by Newton")
    if bad and all(abs(g - 1.0) < 1e-9 and z == 0.0 for g, z in bad):
        return "wrong only at gamma = 1, zeta = 0: there the arccos argument rounds past 1; clip it"
    return None


def _runup_curves():
    return [("theta_opt (deg)", lambda g: runup.optimum(g, 0.0).theta_deg),
            ("psi_opt (deg)", lambda g: runup.optimum(g, 0.0).psi_deg)]


CHECKS = {
    "06.1": Check(
        "launch_speed(gamma, theta): Eq. 18", "function", runup.launch_speed,
        atol=1e-12, rtol=1e-12, probes=((0.6, 0.3), (1.0, 0.7), (0.0, 0.5), (2.0, 0.4)),
        mistakes=lambda: [
            (lambda g, th: -g * math.cos(th) + math.sqrt(1 - (g * math.sin(th)) ** 2),
             "sign error: the run-up adds to the launch speed, +gamma cos(theta)"),
            (lambda g, th: g * math.cos(th) + 1 - (g * math.sin(th)) ** 2,
             "the square root is missing in Eq. 18"),
            (lambda g, th: g * math.cos(th) + math.sqrt(1 - (g * math.cos(th)) ** 2),
             "sin and cos swapped under the square root")],
        fallback="not yet: Eq. 18, with speeds in units of w"),
    "06.2": Check(
        "psi_opt(gamma, zeta): Eq. 20 without cancellation (radians)", "function",
        lambda g, z: runup.optimum(g, z).psi, unit="rad", atol=1e-13, rtol=1e-10,
        probes=((1e-8, 0.0), (1e-4, -0.3), (0.6, -0.3), (1.0, 0.0), (10.0, 0.2), (100.0, -1.0)),
        where_wrong=_eq20_cancels,
        mistakes=lambda: [
            (lambda g, z: runup.optimum(g, z).theta,
             "that is theta_opt over the ground (Eq. 21); psi is the angle relative to the platform")],
        fallback="not yet: psi_opt solves the cubic Eq. 19; Eq. 20 is its closed form"),
    "06.3": Check(
        "shot put: theta_opt at your gamma and zeta (degrees)", "number",
        lambda my: runup.optimum(my.gamma, my.zeta).theta_deg, unit="deg", atol=0.01, varies=True,
        mistakes=lambda my: [
            (runup.optimum(my.gamma, my.zeta).psi_deg,
             "that is psi_opt (relative to the platform); theta is the angle over the ground"),
            (optimum(pl.Vacuum(), zeta=my.zeta).theta_deg,
             "right without a run-up: include your gamma"),
            (runup.optimum(0.6, -0.3).theta_deg,
             "that is the example's gamma = 0.6, zeta = -0.3: use your own (my.gamma, my.zeta)")],
        fallback="not yet: the run-up optimum at the task's gamma and zeta, in degrees"),
    "06.4": Check(
        "figure: theta_opt and psi_opt (degrees) against gamma, zeta = 0", "figure", None,
        judge=curve_judge(_runup_curves, x_unit_deg=False, what="curve")),
}
