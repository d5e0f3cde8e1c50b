"""What the sweep engine and the results generator share: the statistics of a group of
runs and how a figure is written. A run is a row of a sweep's results.csv (sweep.py
flattens each summary.json into it); a group is the rows of one point."""
import json
import math
import re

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


def vector(text):
    """A list the flattening wrote as JSON text, or None."""
    try:
        v = json.loads(text)
        return v if isinstance(v, list) else None
    except (TypeError, ValueError):
        return None


def column(rows, key):
    """The values of a column of rows (a DataFrame), as floats; empty if it is absent.
    KEY[i] is element i of a column whose cells are lists (JSON text)."""
    element = re.fullmatch(r"(.+)\[(\d+)\]", key)
    if element:
        key, i = element.group(1), int(element.group(2))
        if key not in rows:
            return []
        lists = [vector(x) for x in rows[key]]
        return [float(v[i]) for v in lists if v and len(v) > i and number(v[i])]
    if key not in rows:
        return []
    return [float(x) for x in pd.to_numeric(rows[key], errors="coerce") if number(x)]


def completed(rows):
    return rows[rows["status"] == "completed"] if "status" in rows else rows


def falls(rows):
    return int((rows["status"] == "fell").sum()) if "status" in rows else 0


def settle_times(rows, k, events="load_events"):
    """Event k's settle time of each completed run, inf where it never settled."""
    ok = completed(rows)
    return sorted(float(x) if number(x) else math.inf
                  for x in pd.to_numeric(ok.get(f"{events}.{k}.settle_s", pd.Series(dtype=float)), errors="coerce"))


def median(sorted_values):
    """The median of sorted values (inf counts as the largest), nan for none."""
    n = len(sorted_values)
    if not n:
        return math.nan
    return sorted_values[n // 2] if n % 2 else 0.5 * (sorted_values[n // 2 - 1] + sorted_values[n // 2])


def median_worst(times):
    """'median / worst' over seeds, in s ('median s' for one run); never for a run that did not settle."""
    if not times:
        return "-"

    def one(x):
        return "never" if math.isinf(x) else f"{x:.2f} s"

    if len(times) == 1:
        return one(times[0])
    never = sum(math.isinf(x) for x in times)
    return f"{one(median(times))} / {one(times[-1])}" + (f" ({never} of {len(times)} never)" if never else "")


def settled_median(times):
    """The median of the runs that settled (sorted times, inf for never), and how many
    never did; 'never' when none did."""
    settled = [x for x in times if not math.isinf(x)]
    if not settled:
        return "never"
    never = len(times) - len(settled)
    return f"{settled[len(settled) // 2]:.2f} s" + (f" ({never} of {len(times)} never)" if never else "")
