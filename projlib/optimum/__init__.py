"""The optimum projection angle: the launch angle of the longest flight.

``optimum_angle`` (search.py) tries its strategies in order; the one to read
first is the bracket/secant path on the exact dL/dp, readable.py
(``projlib.optimum.readable.optimum_angle`` runs it alone).  newton.py holds
the Newton accelerator, scan.py the global scan for strong lift, problem.py the
flights as functions of the launch angle, result.py what is returned.
"""
from .search import (
    GLOBAL_LIFT,
    MAX_EVALUATIONS,
    SCAN_POINTS,
    Method,
    Optimum,
    initial_slope,
    optimum_angle,
)

__all__ = ["Optimum", "Method", "optimum_angle", "initial_slope", "SCAN_POINTS",
           "GLOBAL_LIFT", "MAX_EVALUATIONS"]
