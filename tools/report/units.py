"""Time units for the report's tables and axes: s, min or h, chosen by the values' magnitude."""
import math

import numpy as np

SECONDS, MINUTES, HOURS = ("s", 1.0), ("min", 60.0), ("h", 3600.0)


def time_unit(seconds):
    """(name, seconds per unit) for values in seconds: s when the median of the non-zero values
    is below 2 min, min when it is below 2 h, h above."""
    v = [abs(x) for x in seconds if x is not None and math.isfinite(x) and x != 0]
    if not v:
        return SECONDS
    median = float(np.median(v))
    return SECONDS if median < 120 else MINUTES if median < 7200 else HOURS


def time_decimals(unit, fine=False):
    """Decimals for a time in unit; fine for short durations such as planner times."""
    return {"s": 3 if fine else 1, "min": 2 if fine else 1, "h": 2}[unit[0]]
