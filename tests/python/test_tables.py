"""Tables declared in a sweep spec (scripts/sweeplib/tables.py), rendered from a small set of runs
whose statistics are worked out by hand below."""
import os
import sys

import pandas as pd

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from sweeplib import tables  # noqa: E402

# two points on two values of a grid axis; on `b`, one of the map's runs fell
RUNS = pd.DataFrame([
    {"name": "alone", "grid.engine": "a", "status": "completed", "steady.m": 4.0},
    {"name": "map", "grid.engine": "a", "status": "completed", "steady.m": -0.2},
    {"name": "map", "grid.engine": "a", "status": "completed", "steady.m": 0.6},
    {"name": "alone", "grid.engine": "b", "status": "completed", "steady.m": -2.0},
    {"name": "map", "grid.engine": "b", "status": "completed", "steady.m": 0.5},
    {"name": "map", "grid.engine": "b", "status": "fell", "steady.m": 9.0},
])
TABLE = {
    "name": "t",
    "across": {"axis": "engine", "head": "engine", "labels": {"b": "B", "a": "A"}},
    "rows": [{"label": "alone", "point": "alone", "paper": "4.5"},
             {"label": "with the map", "point": "map", "base": "alone"}],
    "columns": [{"head": "engine", "value": "across"}, {"head": "what", "value": "label"},
                {"head": "abs(m)", "value": "abs", "metric": "steady.m"},
                {"head": "m", "value": "stats", "metric": "steady.m", "digits": 1},
                {"head": "cut", "value": "cut", "metric": "steady.m", "base": "base", "key": "cut"},
                {"head": "paper", "value": "text", "of": "paper"},
                {"head": "falls", "value": "falls"}],
}


def test_a_declared_table_renders_each_axis_value_in_the_labels_order():
    tables.check([TABLE], ["alone", "map"], ["engine"])
    lines, quotes = tables.render(TABLE, RUNS)
    assert lines[0] == "| engine | what | abs(m) | m | cut | paper | falls |"
    assert lines[2:] == [
        "| B | alone | 2.00 | -2.0 | - | 4.5 | 0 of 1 |",
        # the fallen run is left out of the statistics and counted as a fall
        "| B | with the map | 0.50 | 0.5 | 75% | - | 1 of 2 |",
        "| A | alone | 4.00 | 4.0 | - | 4.5 | 0 of 1 |",
        # |-0.2| and |0.6| average 0.4: a cut of 90% from 4; their plain mean is 0.2 ± 0.57
        "| A | with the map | 0.40 ± 0.28 | 0.2 ± 0.6 | 90% | - | 0 of 2 |",
    ]
    # a column with a key lends its cells to the prose
    assert quotes == {"t.b.alone.cut": "-", "t.b.map.cut": "75%", "t.a.alone.cut": "-", "t.a.map.cut": "90%"}
