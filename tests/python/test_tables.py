"""Tables declared in a sweep spec (scripts/sweeplib/tables.py), rendered from a small set of runs
whose statistics are worked out by hand below."""
import os
import sys

import pandas as pd
import pytest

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


# a load step: the map's four runs settle after 0.5 s, 1.5 s and never, and one fell
NAN = float("nan")
EVENTS = pd.DataFrame([
    {"name": "alone", "grid.event": "a", "seed": 1, "status": "completed", "load_events.0.settle_s": 2.0,
     "load_events.0.peak_abs_pitch_deg": 3.0, "load_events.0.peak_abs_roll_deg": 1.0, "steady.m": 4.0},
    {"name": "map", "grid.event": "a", "seed": 1, "status": "completed", "load_events.0.settle_s": 0.5,
     "load_events.0.peak_abs_pitch_deg": 1.0, "load_events.0.peak_abs_roll_deg": 0.5, "steady.m": 0.2},
    {"name": "map", "grid.event": "a", "seed": 2, "status": "completed", "load_events.0.settle_s": NAN,
     "load_events.0.peak_abs_pitch_deg": 2.0, "load_events.0.peak_abs_roll_deg": 0.25, "steady.m": -0.4},
    {"name": "map", "grid.event": "a", "seed": 3, "status": "fell", "load_events.0.settle_s": 0.1,
     "load_events.0.peak_abs_pitch_deg": 9.0, "load_events.0.peak_abs_roll_deg": 9.5, "steady.m": 9.0},
    {"name": "map", "grid.event": "a", "seed": 4, "status": "completed", "load_events.0.settle_s": 1.5,
     "load_events.0.peak_abs_pitch_deg": 1.5, "load_events.0.peak_abs_roll_deg": 0.75, "steady.m": 0.6},
    {"name": "alone", "grid.event": "b", "seed": 1, "status": "completed", "load_events.0.settle_s": NAN,
     "load_events.0.peak_abs_pitch_deg": 5.0, "load_events.0.peak_abs_roll_deg": 2.0, "steady.m": -2.0},
])
PEAKS = ["load_events.0.peak_abs_pitch_deg", "load_events.0.peak_abs_roll_deg"]
SECTIONS = {
    "name": "t",
    "across": {"axis": "event", "section": "### {label}", "labels": {"a": "A", "b": "B"}},
    "rows": [{"label": "alone", "point": "alone"}, {"label": "map", "point": "map"}],
    "columns": [{"head": "what", "value": "label"}, {"head": "settle", "value": "settle"},
                {"head": "peaks", "value": "worst", "metric": PEAKS},
                {"head": "peak", "value": "worst", "metric": PEAKS, "all": True, "together": True},
                {"head": "m", "value": "template", "text": "{m}{f}",
                 "parts": {"m": {"value": "abs", "metric": "steady.m", "spread": False},
                           "f": {"value": "falls", "text": " **{fell} fell**", "zero": ""}}},
                {"head": "runs", "value": "runs"},
                {"head": "hidden", "value": "abs", "metric": "steady.m", "spread": False, "hidden": True,
                 "key": "m"}],
}


def test_sections_events_peaks_and_templates():
    tables.check([SECTIONS], ["alone", "map"], ["event"])
    lines, quotes = tables.render(SECTIONS, EVENTS)
    head = ["| what | settle | peaks | peak | m | runs |", "|---|---|---|---|---|---|"]
    assert lines == ["### A", ""] + head + [
        "| alone | 2.00 s | 3.00 / 1.00 | 3.00 | 4.00 | 1 |",
        # the completed runs' settle times 0.5, 1.5, never: median 1.5, worst never; the
        # peaks of the completed runs per metric, then of every run over both; |0.2|, |-0.4|,
        # |0.6| average 0.4
        "| map | 1.50 s / never (1 of 3 never) | 2.00 / 0.75 | 9.50 | 0.40 **1 fell** | 4 |",
        # B has no map: its section holds the one row
        "", "### B", ""] + head + ["| alone | never | 5.00 / 2.00 | 5.00 | 2.00 | 1 |"]
    assert quotes == {"t.a.alone.m": "4.00", "t.a.map.m": "0.40", "t.b.alone.m": "2.00"}


# two points, each row a statistic, each column a point named from the row's field
TRANSPOSED = pd.DataFrame([
    {"name": "a_in", "seed": 1, "status": "completed", "steady.m": 1.0},
    {"name": "b_in", "seed": 1, "status": "completed", "steady.m": -3.0},
    {"name": "b_in", "seed": 2, "status": "completed", "steady.m": 5.0},
])
ROWS_AS_STATISTICS = {
    "name": "s",
    "caption": "B ran {n} times.",
    "figures": {"n": {"value": "runs", "point": "b_in"}},
    "rows": [{"label": "pitch", "at": "in", "point": "a_{at}", "value": "abs", "metric": "steady.m"},
             {"label": "falls", "at": "in", "point": "a_{at}", "value": "fell"}],
    "columns": [{"head": "what", "value": "label"}, {"head": "A", "point": "a_{at}"}, {"head": "B", "point": "b_{at}"},
                {"head": "both", "point": ["a_{at}", "b_{at}"]}, {"head": "B, seed 2", "point": "b_{at}", "seed": 2}],
}


def test_rows_give_the_statistic_and_columns_the_point():
    tables.check([ROWS_AS_STATISTICS], ["a_in", "b_in"], [])
    lines, quotes = tables.render(ROWS_AS_STATISTICS, TRANSPOSED)
    assert lines == ["B ran 2 times.", "", "| what | A | B | both | B, seed 2 |", "|---|---|---|---|---|",
                     # |-3| and |5|: 4 ± 1.41; with |1|: 3 ± 2
                     "| pitch | 1.00 | 4.00 ± 1.41 | 3.00 ± 2.00 | 5.00 |",
                     "| falls | 0 | 0 | 0 | 0 |"]
    assert quotes == {"s.n": "2"}


def test_a_bad_declaration_names_its_field():
    def error(table, points=("a_in", "b_in"), axes=()):
        with pytest.raises(tables.TableError) as e:
            tables.check([table], list(points), list(axes))
        return str(e.value)

    part = {**ROWS_AS_STATISTICS, "columns": [{"head": "x", "value": "template", "text": "{y}", "parts": {"z": {}}}]}
    assert "'tables[0].columns[0].text' names {y}, which is no part" in error(part)
    kindless = {**ROWS_AS_STATISTICS, "rows": [{"label": "r", "at": "in", "point": "a_in"}]}
    assert "'tables[0].rows[0].value' is needed: column 1 (A) takes its kind from the row" in error(kindless)
    template = {**ROWS_AS_STATISTICS, "columns": [{"head": "x", "point": "c_{at}"}]}
    assert "'tables[0].columns[0].point' is 'c_in', which is no point of the spec" in error(template)
    axis = {**SECTIONS, "rows": [{"label": "r", "point": "map", "where": {"speed": "fast"}}]}
    assert "'tables[0].rows[0].where.speed' is no grid axis (axes: event)" in error(axis, ["alone", "map"], ["event"])


def test_an_element_of_a_list_and_the_settled_runs_median():
    runs = pd.DataFrame([
        {"name": "p", "seed": 1, "status": "completed", "f": "[1.0, -4.0, 2.0]", "load_events.0.settle_s": 3.0},
        {"name": "p", "seed": 2, "status": "completed", "f": "[3.0, -6.0, 2.0]", "load_events.0.settle_s": NAN},
        {"name": "p", "seed": 3, "status": "completed", "f": "[5.0, -8.0, 2.0]", "load_events.0.settle_s": 1.0},
    ])
    table = {"name": "e", "rows": [{"label": "p", "point": "p"}],
             "columns": [{"head": "f_y", "value": "stats", "metric": "f[1]", "digits": 1},
                         {"head": "settled", "value": "settled"}, {"head": "settle", "value": "settle"}]}
    tables.check([table], ["p"], [])
    lines, _ = tables.render(table, runs)
    # -4, -6, -8: -6 ± 2; of 1 s and 3 s the upper median, one never; with it counted: 3 s / never
    assert lines[2] == "| -6.0 ± 2.0 | 3.00 s (1 of 3 never) | 3.00 s / never (1 of 3 never) |"


def test_falls_with_the_map_of_a_learning_run_that_fell():
    # learning fell at seed 2; its deployed run fell too, and so did seed 3's, whose learning
    # completed: two falls, one of them with a fallen run's map
    runs = pd.DataFrame([
        {"name": "learn", "seed": 1, "status": "completed"},
        {"name": "learn", "seed": 2, "status": "fell"},
        {"name": "learn", "seed": 3, "status": "completed"},
        {"name": "deploy", "seed": 1, "status": "completed"},
        {"name": "deploy", "seed": 2, "status": "fell"},
        {"name": "deploy", "seed": 3, "status": "fell"},
        {"name": "again", "seed": 1, "status": "completed"},
        {"name": "again", "seed": 2, "status": "completed"},
    ])
    table = {"name": "m", "rows": [{"label": "d", "point": "deploy", "learn": "learn"},
                                   {"label": "a", "point": "again", "learn": "learn"}],
             "columns": [{"head": "falls", "value": "falls", "map": "learn"},
                         {"head": "learning", "value": "falls", "of": "learn"}]}
    tables.check([table], ["learn", "deploy", "again"], [])
    lines, _ = tables.render(table, runs)
    # a run that deployed a fallen run's map and did not fall is no fall
    assert lines[2:] == ["| 2 of 3 (1 with the map of a learning run that fell) | 1 of 3 |",
                         "| 0 of 2 | 1 of 3 |"]
    bad = {**table, "columns": [{"head": "x", "value": "seeds", "map": "learn"}]}
    with pytest.raises(tables.TableError) as e:
        tables.check([bad], ["learn", "deploy", "again"], [])
    assert "'tables[0].columns[0].map' is for a falls cell; this one is seeds" in str(e.value)
