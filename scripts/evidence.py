"""What the sweep engine and the results generator share: the statistics of a group of
runs and how a figure is written. A run is a row of a sweep's results.csv (sweep.py
flattens each summary.json into it); a group is the rows of one point."""
import math

import pandas as pd


def number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def stats(values):
    """Mean and sample standard deviation of the finite numbers among values (nan, nan
    for none; a standard deviation of 0 for one)."""
    v = [float(x) for x in values if number(x)]
    if not v:
        return float("nan"), float("nan")
    m = sum(v) / len(v)
    s = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
    return m, s


def fmt(x, digits=2):
    """A figure as the tables write it; '-' for none."""
    return "-" if not number(x) else f"{x:.{digits}f}"


def fmt_stats(values, digits=2, absolute=False):
    """'m ± sd' over the values (their magnitudes with absolute), 'm' for one, '-' for none."""
    v = [abs(x) if absolute else x for x in values if number(x)]
    if not v:
        return "-"
    m, s = stats(v)
    return fmt(m, digits) if len(v) == 1 else f"{fmt(m, digits)} ± {fmt(s, digits)}"


def column(rows, key):
    """The values of a column of rows (a DataFrame), as floats; empty if it is absent."""
    if key not in rows:
        return []
    return [float(x) for x in pd.to_numeric(rows[key], errors="coerce") if number(x)]


def completed(rows):
    return rows[rows["status"] == "completed"] if "status" in rows else rows


def falls(rows):
    return int((rows["status"] == "fell").sum()) if "status" in rows else 0
