"""The optimum projection angle: the launch angle of the longest flight (the search: search.py)."""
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
