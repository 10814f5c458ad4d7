"""The checks of lesson 01 (vacuum): exercise id -> Check."""
import math

import projlib as pl

from ...paper import formulas
from .core import (
    Check,
    curve_judge,
    optimum,
)


def _vacuum_curves():
    return [(f"zeta = {z:g}", (lambda th, z=z: formulas.vacuum_range(th, z))) for z in (0.0, -0.3)]


CHECKS = {
    "01.1": Check(
        "optimum angle in vacuum at your landing height zeta (degrees)", "number",
        lambda my: optimum(pl.Vacuum(), zeta=my.zeta).theta_deg, unit="deg", atol=0.01,
        mistakes=lambda my: [
            (45.0, "that is the level-ground optimum (zeta = 0); pass your landing height zeta"),
            (optimum(pl.Vacuum(), zeta=-my.zeta).theta_deg,
             "sign of zeta: landing below the launch point is zeta < 0"),
            (optimum(pl.Vacuum(), zeta=-0.3).theta_deg,
             "that is the example's landing height: use your own zeta (my.zeta)")],
        varies=True,
        fallback="not yet: the vacuum model with the task's landing height, in degrees"),
    "01.2": Check(
        "vacuum_range(theta, zeta): range with a landing height", "function",
        formulas.vacuum_range, unit=None, atol=1e-10, rtol=1e-10,
        probes=((0.3, 0.0), (0.7, -0.3), (1.2, 0.1), (0.5, -1.0), (1.0, -0.05)),
        mistakes=lambda: [
            (lambda th, z: math.sin(2 * th), "your range ignores the landing height zeta"),
            (lambda th, z: math.cos(th) * (math.sin(th) + math.sqrt(math.sin(th) ** 2 + 2 * z)),
             "sign error under the square root: the flight lasts longer when it lands below (zeta < 0)"),
            (lambda th, z: math.cos(th) * (math.sin(th) - math.sqrt(math.sin(th) ** 2 - 2 * z)),
             "that is the first crossing of y = zeta; the landing is the later root of y(t) = zeta"),
            (lambda th, z: formulas.vacuum_range(math.radians(th), z),
             "theta is already in radians: do not convert it again")],
        fallback="not yet: the landing is the later root of y(T) = zeta; the range is x at that time"),
    "01.3": Check(
        "landing height at which the vacuum optimum is your target angle", "number",
        lambda my: __import__("scipy.optimize").optimize.brentq(
            lambda z: formulas.vacuum_optimum_angle(z) - math.radians(my.angle_deg), -10.0, 0.0,
            xtol=1e-15),
        atol=1e-4,
        mistakes=lambda my: [(1.0 - 1.0 / (2.0 * math.sin(my.angle_deg) ** 2),
                              "math.sin takes radians: convert the degrees first (math.radians)")],
        varies=True,
        fallback="not yet: start from Eq. 10 and solve it for zeta (with the angle in radians)"),
    "01.4": Check(
        "figure: range against angle for zeta = 0 and zeta = -0.3", "figure", None,
        judge=curve_judge(_vacuum_curves, what="range curve")),
    "01.5": Check(
        "at zeta = -0.3, which flies farther: 30 or 60 degrees?", "choice",
        lambda: 30 if formulas.vacuum_range(math.radians(30), -0.3)
        > formulas.vacuum_range(math.radians(60), -0.3) else 60,
        fallback="not this one: compare the two ranges with zeta = -0.3"),
}
