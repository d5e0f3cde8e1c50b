#!/usr/bin/python3
"""The one generator of the evidence: docs/RESULTS.md, the tables and quoted figures of the
README and docs/, and the figures, from the sweeps' results.

usage:
  results.py                 render from the snapshots in docs/data/
  results.py --collect [OUT] snapshot each sweep's results.csv found under OUT (default
                             out/) into docs/data/, draw the figures from its runs, render
  results.py --collect OUT --only NAME...
                             the same for the named sweeps alone (no figures)
  results.py --check         render in memory; exit 1, naming each difference, if a file
                             is not what the snapshots give (the drift test)

A generated table sits between <!--t:NAME--> and <!--/t:NAME-->, a quoted figure between
<!--f:KEY--> and <!--/f-->, in any Markdown file of the README and docs/. Nothing between
the markers is typed by hand.
"""
import argparse
import glob
import json
import math
import os
import re
import sys

import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweeplib import tables as declared  # noqa: E402  (this folder's scripts)
from sweeplib.spec import load_spec  # noqa: E402
from evidence import (column, completed, falls, fmt, fmt_stats, median, median_worst, number,  # noqa: E402
                      settle_times, settled_median, stats, vector)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "data")
FIGURES = os.path.join(ROOT, "docs", "figures")
# each sweep whose table feeds the evidence: its name and the folder reproduce.sh runs it in
SWEEPS = {
    "reproduce_tuned": "reproduce",
    "reproduce_paper": "reproduce",
    "reproduce_ablation": "reproduce",
    "load_grid": "sweeps/load_grid",
    "gains_attitude_pi": "sweeps/gains_attitude_pi",
    "gains_l1_adaptive": "sweeps/gains_l1_adaptive",
    "walking": "sweeps/walking",
    "rocking": "sweeps/rocking",
    "mit": "sweeps/mit",
    "robots": "sweeps/robots",
    "adaptation": "sweeps/adaptation",
    "adaptation_mit": "sweeps/adaptation_mit",
    "faults": "sweeps/faults",
}


def declared_sweeps():
    """The sweeps whose specs declare their tables (scripts/sweeplib/tables.py): name -> the spec's
    tables; each runs in out/sweeps/NAME."""
    out = {}
    for path in sorted(glob.glob(os.path.join(ROOT, "experiments", "sweeps", "**", "*.yaml"), recursive=True)):
        spec = load_spec(path)
        if spec.tables:
            out[spec.name] = spec.tables
    return out


DECLARED = declared_sweeps()
SWEEPS.update({name: f"sweeps/{name}" for name in DECLARED if name not in SWEEPS})
# the columns a snapshot keeps
KEEP = re.compile(r"^(point|name|seed|status|grid\..*|steady\..*|windows\.\d+\..*|motor_map\..*|"
                  r"(load|push)_events\.\d+\..*|motor_faults\.\d+\..*|terrain_passes\.\d+\..*|safety\..*|mpc_failures|wbic_failures|"
                  r"constant_force\..*|attitude_pi\..*|l1_adaptive\..*|mit_integral\..*)$")


class Figures:
    """The tables and quoted figures being rendered, by name."""

    def __init__(self):
        self.tables, self.quotes = {}, {}

    def table(self, name, lines):
        self.tables[name] = "\n".join(lines)
        return lines

    def quote(self, key, text):
        self.quotes[key] = text
        return text


# --- the data ---------------------------------------------------------------------------------

class Data:
    def __init__(self, folder):
        self.frames = {}
        for name in SWEEPS:
            path = os.path.join(folder, name + ".csv")
            if os.path.isfile(path):
                self.frames[name] = pd.read_csv(path, low_memory=False)

    def has(self, sweep):
        return sweep in self.frames

    def rows(self, sweep, point=None, **grid):
        """The rows of a sweep's point (its name without the grid labels), at grid values."""
        df = self.frames.get(sweep)
        if df is None:
            return pd.DataFrame()
        if point is not None:
            df = df[df["name"] == point]
        for axis, value in grid.items():
            df = df[df["grid." + axis].astype(str) == str(value)]
        return df


def mean_abs(rows, key):
    """The mean over the completed runs of each run's |value|."""
    return stats([abs(x) for x in column(completed(rows), key)])[0]


def cut(base, rows, key="steady.mean_pitch_deg"):
    """The percentage by which rows' per-seed |value| is below base's."""
    b, m = mean_abs(base, key), mean_abs(rows, key)
    return 100.0 * (1.0 - m / b) if number(b) and number(m) and b > 0 else float("nan")


# the whole-attitude columns of a table row, as the declared tables have them
ATTITUDE = declared.GROUPS["attitude"]
ATTITUDE_HEAD = [c["head"] for c in ATTITUDE]


def attitude_cells(rows):
    ok = completed(rows)
    if ok.empty:
        return ["-"] * len(ATTITUDE)
    return [fmt_stats(column(ok, c["metric"]), absolute=c["value"] == "abs") for c in ATTITUDE]


def row(cells):
    return "| " + " | ".join(str(c) for c in cells) + " |"


def header(cells):
    return [row(cells), "|" + "---|" * len(cells)]


# --- the reproduction (tuned, paper, ablation) ------------------------------------------------

# every method of the comparison, as the declared table of each setting names them
METHODS = [(r["key"], r["label"]) for t in DECLARED["reproduce_tuned"] if t["name"] == "settings" for r in t["rows"]]


def tuned(d, point):
    return d.rows("reproduce_tuned", point)


def targets(d, f):
    """The paper's targets and this project's whole-attitude targets, measured."""
    lines = ["## Against the targets", "", "The recommended map of the tuned profile, 10 seeds, front legs x2.", ""]
    lines += header(["target", "measured", "met"])

    def add(text, value, ok):
        lines.append(row([text, value, "yes" if ok else "**no**"]))

    def rms(point):
        return mean_abs(tuned(d, point), "steady.rms_attitude_deg")

    if tuned(d, "inplace_map").empty:
        return []
    c = cut(tuned(d, "inplace_mpc"), tuned(d, "inplace_map"))
    add("in place: mean-pitch cut >= 95% (the paper: 4.5 -> -0.1 deg, 98%)",
        f"{fmt(mean_abs(tuned(d, 'inplace_mpc'), 'steady.mean_pitch_deg'))} -> "
        f"{fmt(mean_abs(tuned(d, 'inplace_map'), 'steady.mean_pitch_deg'))} deg per seed: "
        f"{f.quote('inplace.cut', fmt(c, 0) + '%')}", c >= 95)
    c = cut(tuned(d, "walk_mpc"), tuned(d, "walk_map"))
    add("walking 1 m/s: mean-pitch cut >= 86% (the paper: 5 -> 0.7 deg)",
        f"{fmt(mean_abs(tuned(d, 'walk_mpc'), 'steady.mean_pitch_deg'))} -> "
        f"{fmt(mean_abs(tuned(d, 'walk_map'), 'steady.mean_pitch_deg'))} deg: {f.quote('walk.cut', fmt(c, 0) + '%')}",
        c >= 86)
    for key, limit in (("inplace", 0.5), ("walk", 0.5), ("slopes", 0.8)):
        value = rms(f"{key}_map")
        add(f"{key}: RMS attitude error <= {limit} deg", f"{fmt(value)} deg (MPC-WBIC alone {fmt(rms(key + '_mpc'))}, "
            f"PI {fmt(rms(key + '_pi'))})", value <= limit)
    for key in ("inplace", "walk"):
        ratio = mean_abs(tuned(d, f"{key}_map"), "steady.ripple_roll_deg") / \
            mean_abs(tuned(d, f"{key}_mpc"), "steady.ripple_roll_deg")
        add(f"{key}: roll ripple with the map <= 1.3x MPC-WBIC alone's", f"{fmt(ratio)}x", ratio <= 1.3)
    if not tuned(d, "walk_map").empty:
        v0 = stats(column(tuned(d, "walk_mpc"), "steady.mean_vx_mps"))[0]
        v1 = stats(column(tuned(d, "walk_map"), "steady.mean_vx_mps"))[0]
        add("walking: the forward speed changes by < 5%", f"{fmt(v0, 3)} -> {fmt(v1, 3)} m/s", abs(v1 / v0 - 1) < 0.05)
    mapped = [p for p in d.frames["reproduce_tuned"]["name"].unique()
              if any(p.endswith(s) for s in ("_map", "_onoff", "_100hz", "_500hz", "_fresh")) or p.startswith("learn")]
    runs = pd.concat([tuned(d, p) for p in mapped])
    n_falls = falls(runs)
    add("no falls with the maps of the tuned profile", f"{f.quote('falls.tuned', str(n_falls))} of {len(runs)} runs",
        n_falls == 0)
    nominal = mean_abs(tuned(d, "nominal_map"), "steady.mean_pitch_deg")
    add("no disturbance: the map changes the mean pitch by < 0.2 deg",
        f"{fmt(mean_abs(tuned(d, 'nominal_mpc'), 'steady.mean_pitch_deg'))} -> {fmt(nominal)} deg",
        abs(nominal - mean_abs(tuned(d, "nominal_mpc"), "steady.mean_pitch_deg")) < 0.2)
    lines.append("")
    return lines


def bench_times(d):
    """Median controller time per control period [us] of each method (bench_control)."""
    path = os.path.join(DATA, "bench_control.json")
    if not os.path.exists(path):
        return {}
    with open(path) as fp:
        runs = json.load(fp)["benchmarks"]
    return {r["label"]: r["per_control_period"] * 1e6 for r in runs if r.get("aggregate_name") == "median"}


def step_cell(rows, k):
    """Event k of the payload step: mean peak |pitch| / |roll|, median settle, never-settled."""
    ok = completed(rows)
    if ok.empty or f"load_events.{k}.peak_abs_pitch_deg" not in ok:
        return "-"
    return (f"{fmt(stats(column(ok, f'load_events.{k}.peak_abs_pitch_deg'))[0])} / "
            f"{fmt(stats(column(ok, f'load_events.{k}.peak_abs_roll_deg'))[0])}, "
            f"{settled_median(settle_times(ok, k))}")


def every_method(d, f):
    if tuned(d, "inplace_mpc").empty:
        return []
    times = bench_times(d)
    lines = ["## Every method, one table", "",
             "The tuned profile, front legs x2 on the paper's scenarios (in place with the maps at 10 kHz, "
             "1 m/s, +-14 deg slopes at 0.5 m/s) and the payload step while walking at 0.8 m/s (3 kg at "
             "(0.10, 0.03, 0.06) m on at 10 s, off at 25 s). RMS attitude error and roll ripple in deg, "
             "averaged over seeds (10 for a method that learns, 1 for a deterministic one); the step's peak "
             "|pitch| / |roll| and its median settle time (the stride-averaged attitude within 0.5 deg for 2 s). "
             "Time: the controller's median time per 2 ms control period (`bench_control`, "
             "BM_ControllerPeriod).", ""]
    lines += header(["method", "in place: RMS attitude, roll ripple", "1 m/s", "slopes", "step attach: peak, settle",
                     "step removal", "falls", "us per control period"])
    for m, label in METHODS:
        runs = {s: tuned(d, f"{s}_{m}") for s in ("inplace", "walk", "slopes", "step")}
        if runs["inplace"].empty:
            continue

        def att(rows):
            ok = completed(rows)
            if ok.empty:
                return "-"
            return (f"{fmt(stats(column(ok, 'steady.rms_attitude_deg'))[0])}, "
                    f"{fmt(stats(column(ok, 'steady.ripple_roll_deg'))[0])}")

        every = pd.concat(list(runs.values()))
        t = times.get(m)
        if f"{m}_learning" in times:
            t = f"{times[m]:.1f} / {times[m + '_learning']:.1f} learning"
        elif t is not None:
            t = f"{t:.1f}"
        lines.append(row([label, att(runs["inplace"]), att(runs["walk"]), att(runs["slopes"]),
                          step_cell(runs["step"], 0), step_cell(runs["step"], 1), f"{falls(every)} of {len(every)}",
                          t or "-"]))
    lines.append("")
    return lines


def profiles(d, f):
    """The paper profile's headline runs beside the tuned profile's, whole attitude."""
    if not d.has("reproduce_paper"):
        return []
    lines = ["## The two profiles (maps at 10 kHz, front legs x2)", "",
             "The map on, its whole attitude; the mean-pitch cut against MPC-WBIC alone; falls in every run "
             "with the map (always on and on/off).", ""]
    lines += header(["profile", "setting", "MPC alone -> map: abs(mean pitch) (cut)", *ATTITUDE_HEAD, "falls"])
    for profile in ("paper", "tuned"):
        for label, base, mapped, onoff in (("in place", "inplace_mpc", "inplace_map", "inplace_onoff"),
                                           ("0.5 m/s", "walk0.5_mpc", "walk0.5_map", None),
                                           ("1 m/s", "walk1.0_mpc", "walk1.0_map", "walk_onoff"),
                                           ("1.5 m/s", "walk1.5_mpc", "walk1.5_map", None)):
            if profile == "paper":
                get = lambda p: d.rows("reproduce_paper", "paper_" + p)
            else:
                get = lambda p: tuned(d, p.replace("walk1.0", "walk"))
            b, m = get(base), get(mapped)
            if b.empty or m.empty:
                continue
            extra = get(onoff) if onoff else pd.DataFrame()
            c = cut(b, m)
            lines.append(row([profile, label, f"{fmt(mean_abs(b, 'steady.mean_pitch_deg'))} -> "
                              f"{fmt(mean_abs(m, 'steady.mean_pitch_deg'))} ({fmt(c, 0)}%)"] + attitude_cells(m) +
                             [f"{falls(m) + falls(extra)} of {len(m) + len(extra)}"]))
            if profile == "paper" and label == "in place":
                f.quote("paper.inplace.rms_attitude_deg", fmt(mean_abs(m, "steady.rms_attitude_deg")))
    lines.append("")
    learn = {"paper": d.rows("reproduce_paper", "paper_learn"), "tuned": tuned(d, "learn")}
    walk = {"paper": d.rows("reproduce_paper", "paper_walk1.0_map"), "tuned": tuned(d, "walk_map")}
    lines += ["Coverage of the Kohonen layer (the fraction of inputs within one lattice spacing of their winner) "
              "and its span (the 2nd to 98th percentile of the input weights, mean over seeds) against the "
              "paper's Fig. 5 (about [-1, 3.5] deg x [-25, 5] deg/s):", ""]
    lines += header(["profile", "coverage, last 20 s of learning", "coverage walking at 1 m/s",
                     "pitch error span [deg]", "pitch rate span [deg/s]"])
    for profile in ("paper", "tuned"):
        rows = learn[profile]
        if rows.empty:
            continue
        spans = [vector(v) for v in rows.get("motor_map.input_span.0", [])]
        rates = [vector(v) for v in rows.get("motor_map.input_span.1", [])]
        span = lambda vs: "[" + ", ".join(fmt(stats([v[k] for v in vs if v])[0], 2) for k in (0, 1)) + "]"
        lines.append(row([profile, fmt_stats([100 * x for x in column(rows, "motor_map.coverage")], 0) + "%",
                          fmt_stats([100 * x for x in column(walk[profile], "motor_map.coverage")], 0) + "%",
                          span(spans), span(rates)]))
    lines.append("")
    return lines


def why_paper_rolls(d, f):
    rows = completed(d.rows("reproduce_paper", "paper_inplace_map"))
    if rows.empty or "motor_map.mean_f_B_n.FL" not in rows:
        return []
    lines = ["## Why the paper profile rolls", "",
             "In place with the map (paper profile): the mean left-minus-right vertical force of the learned map "
             "(f_z,FL + f_z,HL - f_z,FR - f_z,HR), and the mean roll. The reward sees pitch only, so the "
             "left-right difference of 12 independent outputs is a random walk: its sign and size change from "
             "seed to seed, and the roll follows it.", ""]
    lines += header(["seed", "left - right f_z [N]", "mean roll [deg]", "roll ripple [deg]"])
    xs, ys = [], []
    for _, r in rows.sort_values("seed").iterrows():
        fz = {leg: vector(r[f"motor_map.mean_f_B_n.{leg}"])[2] for leg in ("FR", "FL", "HR", "HL")}
        diff = fz["FL"] + fz["HL"] - fz["FR"] - fz["HR"]
        xs.append(diff)
        ys.append(r["steady.mean_roll_deg"])
        lines.append(row([int(r["seed"]), fmt(diff, 1), fmt(r["steady.mean_roll_deg"]), fmt(r["steady.ripple_roll_deg"])]))
    if len(xs) > 2:
        mx, my = stats(xs)[0], stats(ys)[0]
        sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
        sxx, syy = sum((x - mx) ** 2 for x in xs), sum((y - my) ** 2 for y in ys)
        if sxx > 0 and syy > 0:
            lines += ["", f"Correlation over seeds: {fmt(sxy / math.sqrt(sxx * syy))}; roll per newton of "
                      f"difference: {fmt(sxy / sxx)} deg/N."]
    lines.append("")
    return lines


def slopes_fresh(d, f):
    rows = tuned(d, "slopes_fresh")
    if rows.empty or "terrain_passes.0.rms_pitch_deg" not in rows:
        return []
    passes = sorted({int(c.split(".")[1]) for c in rows.columns if c.startswith("terrain_passes.")})
    first = column(rows, "terrain_passes.0.rms_attitude_deg")
    later = [x for k in passes[1:] for x in column(rows, f"terrain_passes.{k}.rms_attitude_deg")]
    first_p = column(rows, "terrain_passes.0.rms_pitch_deg")
    later_p = [x for k in passes[1:] for x in column(rows, f"terrain_passes.{k}.rms_pitch_deg")]
    return ["## Slopes from a fresh map (never-ending learning from the first step)", "",
            f"RMS pitch and RMS attitude error [deg] over the first pass (one climb and one descent) and over every "
            f"later pass, mean ± sd over seeds and passes; {falls(rows)} falls in {len(rows)} runs.", ""] + \
        header(["", "first pass", "later passes"]) + \
        [row(["RMS pitch", fmt_stats(first_p), fmt_stats(later_p)]),
         row(["RMS attitude error", fmt_stats(first), fmt_stats(later)]), ""]


# --- the load grid -----------------------------------------------------------------------------

GRID_TARGET_DEG = {"in_place": 0.3, "walk_1mps": 0.5}


def seed_counts(df):
    """'N' when every point ran N seeds, else each count with the points that ran it."""
    per = df.groupby("name", sort=False)["seed"].nunique()
    if per.nunique() == 1:
        return str(per.iloc[0])
    return "; ".join(f"{n} for {', '.join(per[per == n].index)}" for n in sorted(per.unique()))  # |mean pitch| and |mean roll|, after settling


def load_grid(d, f, parts):
    """The load grid's section: its declared tables (experiments/sweeps/load_grid.yaml), with
    its caption and its targets, which count over the grid."""
    if not d.has("load_grid"):
        return []
    df = d.frames["load_grid"]
    cases = list(dict.fromkeys(df["grid.case"].dropna()))
    settings = list(dict.fromkeys(df["grid.setting"].dropna()))
    methods = [m for m in dict.fromkeys(df["name"]) if not m.startswith(("step_", "structure_")) and m != "mpc"]
    lines = ["## Load grid", "",
             "`experiments/sweeps/load_grid.yaml`. Each point: 2 s of MPC-WBIC alone, then 100 s of never-ending "
             "learning from a fresh map; the last 20 s measured. Per-seed |mean pitch| / |mean roll| and the RMS "
             f"attitude error, deg, mean over seeds. Seeds: {seed_counts(df)}.", ""] + parts["load_grid"]
    counted = [s for s in settings if s in GRID_TARGET_DEG]
    lines += ["### Against the targets", "",
              "Grid settings (case x " + " / ".join(counted) + ") within " +
              ", ".join(f"{GRID_TARGET_DEG[s]} deg {s}" for s in counted) +
              " on |mean pitch| and |mean roll|; falls over every grid run of the method.", ""]
    lines += header(["method", "every seed within", "mean within", "falls"])
    for m in methods:
        every = within = total = fell = settings_n = 0
        for case in cases:
            for setting in counted:
                rows = d.rows("load_grid", m, case=case, setting=setting)
                ok, limit = completed(rows), GRID_TARGET_DEG[setting]
                p = [abs(x) for x in column(ok, "steady.mean_pitch_deg")]
                r = [abs(x) for x in column(ok, "steady.mean_roll_deg")]
                settings_n += 1
                total += len(rows)
                fell += falls(rows)
                every += not falls(rows) and all(v <= limit for v in p + r)
                within += bool(p) and stats(p)[0] <= limit and stats(r)[0] <= limit
        lines.append(row([m, f"{every} of {settings_n}", f"{within} of {settings_n}", f"{fell} of {total}"]))
    return lines + [""] + parts.get("load_grid.structure", []) + parts.get("load_grid.steps", [])


# --- the baselines' parameter sweeps -----------------------------------------------------------

def gains(d, f, sweep, title, rule):
    if not d.has(sweep):
        return []
    df = d.frames[sweep]
    axes = [c[len("grid."):] for c in df.columns if c.startswith("grid.")]
    lines = [f"## {title}", "",
             f"`experiments/sweeps/gains/{sweep[len('gains_'):]}.yaml`: MPC-WBIC with the method and no map, front "
             "legs x2 on the paper's scenarios: |mean pitch| / |mean roll| and the RMS attitude error, deg (slopes: "
             "the RMS attitude error); the payload step's peak |pitch| / |roll| and settle time.", ""]
    lines += header([a.split(".")[-1] for a in axes] + ["in place", "1 m/s", "slopes", "step attach", "step removal",
                                                         "falls"])
    points = df.groupby([f"grid.{a}" for a in axes], sort=False)
    candidates = []
    for values, rows in points:
        values = values if isinstance(values, tuple) else (values,)
        get = lambda n: rows[rows["name"] == n]

        def steady(n):
            ok = completed(get(n))
            return (f"{fmt(mean_abs(ok, 'steady.mean_pitch_deg'))} / {fmt(mean_abs(ok, 'steady.mean_roll_deg'))}, "
                    f"{fmt(mean_abs(ok, 'steady.rms_attitude_deg'))}")

        n_falls = falls(rows)
        lines.append(row([str(v) for v in values] + [steady("in_place"), steady("walk_1mps"),
                                                     fmt(mean_abs(get("slopes"), "steady.rms_attitude_deg")),
                                                     step_cell(get("step"), 0), step_cell(get("step"), 1), n_falls]))
        if n_falls:
            continue
        worst = max(mean_abs(get(n), k) for n in ("in_place", "walk_1mps")
                    for k in ("steady.mean_pitch_deg", "steady.mean_roll_deg"))
        step = completed(get("step"))
        settles = [stats(column(step, f"load_events.{k}.settle_s"))[0] for k in (0, 1)]
        peaks = sum(stats(column(step, f"load_events.{k}.peak_abs_{a}_deg"))[0] for k in (0, 1) for a in ("pitch", "roll"))
        candidates.append((dict(zip(axes, values)), worst, max(settles) if all(map(number, settles)) else None, peaks))
    lines.append("")
    if rule == "settle":
        ok = [c for c in candidates if c[1] <= 0.1 and c[2] is not None]
        best = min(ok, key=lambda c: c[2]) if ok else None
        why = best and f"slower settle {best[2]:.2f} s"
    else:
        floor = min((c[1] for c in candidates), default=0.0)
        ok = [c for c in candidates if c[1] <= floor + 0.05]
        best = min(ok, key=lambda c: c[3]) if ok else None
        why = best and f"worst steady |mean| {best[1]:.2f} deg, best {floor:.2f}; step peaks summed {best[3]:.2f} deg"
    if best is None:
        lines.append("No point met the criterion.")
    else:
        lines.append("Chosen: " + ", ".join(f"{k.split('.')[-1]} {v}" for k, v in best[0].items()) + f" ({why}).")
    lines.append("")
    return lines


def mit_bench(f):
    """The controller's time per tick, ours and MIT's, from bench_control in build-mit
    (docs/MIT_BACKEND.md): a benchmark, not a sweep."""
    bench = os.path.join(DATA, "bench_mit.json")
    if not os.path.exists(bench):
        return []
    with open(bench) as fp:
        med = {b["run_name"]: b for b in json.load(fp)["benchmarks"]}
    ours_tick = med["BM_ControllerPeriod/0"]["per_control_period"] * 1e6
    ours_loop, mit_loop = med["BM_ControlPeriod"]["real_time"], med["BM_MitControlPeriod"]["real_time"]
    lines = ["The controller's time per 2 ms tick [us], loaded, at 1 m/s, from one run of `bench_control` "
             "in build-mit (medians of 10 repetitions). Ours is timed directly (a copy of the running "
             "controller); MIT's cannot be copied, so its tick is ours plus the difference of the two closed "
             "loops' periods (4 physics steps and one tick each, on the same plant):", ""] + \
        header(["stack", "closed-loop period", "controller tick"])
    lines.append(row(["ours", fmt(ours_loop, 1), fmt(ours_tick, 1)]))
    lines.append(row(["MIT's", fmt(mit_loop, 1), fmt(ours_tick + mit_loop - ours_loop, 1)]))
    f.quote("mit.bench.ours", fmt(ours_tick, 0))
    f.quote("mit.bench.mit", fmt(ours_tick + mit_loop - ours_loop, 0))
    return lines


# --- rendering ---------------------------------------------------------------------------------

# --- adaptation: load steps with the maps learning on ---------------------------------------

def adaptation(d, f, parts):
    """The adaptation study's section: its declared tables (experiments/sweeps/adaptation.yaml,
    adaptation_mit.yaml), then its targets."""
    if not d.has("adaptation"):
        return []
    return parts["adaptation"] + parts["adaptation.none"] + parts.get("adaptation_mit", []) + adaptation_targets(d, f)


def adaptation_rows(d, point, event):
    return d.rows("adaptation", point, event=event)


def adaptation_targets(d, f):
    """The never-ending map's targets, measured for the pitch map of the tuned profile under
    the paper's rule and in the recommended never-ending setting."""
    lines = ["### Against the adaptation targets", "",
             "Never-ending maps of the tuned profile: the pitch map as the paper's rule learns (`map_*`), and the "
             "pitch map and the attitude map in the recommended never-ending setting (`rec_*`, `att_rec_*`; "
             "`--set profile=never_ending`, with `motor_map.axes=roll_pitch` for the attitude map). The test "
             "`AdaptationLoopTest` checks two of the targets the recommended pitch map meets in CI: the attach from "
             "an empty map in place, and the unloaded robot.", ""]
    lines += header(["target", "setting", "measured", "met"])

    def add(text, setting, value, ok):
        lines.append(row([text, setting, value, "yes" if ok else "**no**"]))

    for setting in ("map", "rec", "att_rec"):
        for start, med, worst in (("prev", 1.0, 2.0), ("empty", 2.0, 4.0)):
            point = f"{setting}_{start}"
            for event in ("inplace", "walk"):
                for k, what in ((0, "attach"), (1, "removal")):
                    times = settle_times(adaptation_rows(d, point, event), k)
                    if times:
                        add(f"{event}, {what}, from {'the previous load' + chr(39) + 's' if start == 'prev' else 'an empty'}"
                            f" map: settle median <= {med} s, worst <= {worst} s", f"`{point}`", median_worst(times),
                            median(times) <= med and times[-1] <= worst)
        for event in ("inplace", "walk"):
            pi = column(adaptation_rows(d, "pi", event), "load_events.0.peak_abs_pitch_deg")
            peaks = column(adaptation_rows(d, f"{setting}_prev", event), "load_events.0.peak_abs_pitch_deg")
            if pi and peaks:
                add(f"{event}, attach: peak abs(pitch) <= the attitude PI's ({fmt(pi[0])} deg)", f"`{setting}_prev`",
                    f"worst seed {fmt(max(peaks))} deg", max(peaks) <= pi[0])
        alone = column(adaptation_rows(d, "mpc", "none"), "steady.rms_attitude_deg")
        maps = column(adaptation_rows(d, f"{setting}_prev", "none"), "steady.rms_attitude_deg")
        if alone and maps:
            add("no load, 60 s: RMS attitude error <= MPC-WBIC alone's + 0.05 deg", f"`{setting}_prev`",
                f"{fmt(max(maps))} deg worst seed (alone {fmt(alone[0])})", max(maps) <= alone[0] + 0.05)
    for point in ("pitch_map_never_ending", "attitude_map_never_ending"):
        if d.has("load_grid") and (line := grid_never_worse(d, f, point)):
            lines.append(line)
    if d.has("adaptation_mit"):
        times = [settle_times(d.rows("adaptation_mit", "rec_prev"), k) for k in (0, 1)]
        fell = falls(d.rows("adaptation_mit", "rec_prev"))
        add("beside MIT's controller, from the previous load's map: median settle <= 1.5 s, no falls",
            "`rec_prev`", f"attach {median_worst(times[0])}, removal {median_worst(times[1])}, {fell} falls",
            all(t and median(t) <= 1.5 for t in times) and fell == 0)
    every = d.frames["adaptation"]
    add("0 falls in every run of the study", "every method",
        f.quote("adaptation.falls", f"{falls(every)} of {len(every)} runs"), falls(every) == 0)
    lines.append("")
    return lines


def grid_never_worse(d, f, point):
    """The target row: on every load of the load grid, in place and at 1 m/s, a map's steady
    RMS attitude error (worst seed) at most MPC-WBIC alone's; None without its runs."""
    if d.rows("load_grid", point).empty:
        return None
    worse, fell = [], 0
    for case in d.frames["load_grid"]["grid.case"].dropna().unique():
        for setting in ("in_place", "walk_1mps"):
            rows = d.rows("load_grid", point, case=case, setting=setting)
            alone = column(d.rows("load_grid", "mpc", case=case, setting=setting), "steady.rms_attitude_deg")
            maps = column(completed(rows), "steady.rms_attitude_deg")
            fell += falls(rows)
            if alone and maps and max(maps) > alone[0]:
                worse.append(f"{case} {setting.replace('_', ' ')}: {fmt(max(maps))} against {fmt(alone[0])}")
    measured = ("worse on " + "; ".join(worse) if worse else "not worse on any of the 20") + f"; {fell} falls"
    measured = f.quote(f"adaptation.grid.{point}", measured)
    return row(["every load of the load grid, in place and at 1 m/s: steady RMS attitude error (worst seed) <= "
                "MPC-WBIC alone's, no falls", f"`{point}` (load grid)", measured,
                "yes" if not worse and not fell else "**no**"])


# --- faults: a real robot's imperfections, every method -----------------------------------


def fault_rows(d, method, fault, speed):
    """A method's runs under a fault: one point, or its 10-seed twin under a random fault."""
    rows = d.rows("faults", method, fault=fault, speed=speed)
    return rows if not rows.empty else d.rows("faults", method + "_r", fault=fault, speed=speed)


def worst(values):
    return max(values) if values else math.nan


def faults(d, f, parts):
    """The faults study's section: its declared tables (experiments/sweeps/faults.yaml), then
    its targets."""
    if not d.has("faults"):
        return []
    return parts["faults"] + parts["faults.recovery"] + faults_targets(d, f)


def faults_targets(d, f):
    """The faults study's targets, measured."""
    lines = ["### Against the faults targets", ""]
    lines += header(["target", "measured", "met"])

    def add(text, value, ok):
        lines.append(row([text, value, "yes" if ok else "**no**"]))

    for speed in ("inplace", "walk"):
        base, own = fault_rows(d, "mpc", "realistic", speed), fault_rows(d, "map_own", "realistic", speed)
        if own.empty:
            continue
        c = cut(base, own)
        rms = stats(column(completed(own), "steady.rms_attitude_deg"))[0]
        add(f"realistic profile, {speed}: the map learned under it cuts abs(mean pitch) >= 90 %, RMS <= 0.6 deg, "
            "no falls", f"cut {c:.0f} %, RMS {fmt(rms)} deg, {falls(own)} falls",
            c >= 90.0 and rms <= 0.6 and falls(own) == 0)
    worse = []
    for fault in d.frames["faults"]["grid.fault"].dropna().unique():
        for speed in ("inplace", "walk"):
            base = fault_rows(d, "mpc", fault, speed)
            if base.empty:
                continue
            base_peak = worst(column(base, "steady.peak_abs_pitch_deg") + column(base, "steady.peak_abs_roll_deg"))
            for m in ("map", "map_ne"):
                rows = fault_rows(d, m, fault, speed)
                if rows.empty:
                    continue
                peaks = [max(p, r) for p, r in zip(column(rows, "steady.peak_abs_pitch_deg"),
                                                   column(rows, "steady.peak_abs_roll_deg"))]
                spread = stats(peaks)[1]
                if falls(rows) > falls(base):
                    worse.append(f"{m} {fault} {speed}: {falls(rows)} of {len(rows)} fell")
                elif number(base_peak) and peaks and stats(peaks)[0] > base_peak + spread:
                    worse.append(f"{m} {fault} {speed}: peak {fmt(stats(peaks)[0])} > {fmt(base_peak)} + {fmt(spread)}")
    add("under every fault the map, static or never-ending, no worse than MPC-WBIC alone (falls; mean peak "
        "attitude within the seed spread of MPC alone's)", "; ".join(worse) or "no case worse", not worse)
    for fault in ("push", "ice"):
        fell = [f"{m} {falls(fault_rows(d, m, fault, 'walk'))} of {len(fault_rows(d, m, fault, 'walk'))}"
                for m in ("map", "map_ne") if not fault_rows(d, m, fault, "walk").empty]
        if fell:
            add(f"{fault} at 1 m/s: no fall with the map on", "falls: " + ", ".join(fell),
                all(x.split(" ")[1] == "0" for x in fell))
    every = d.frames["faults"]
    nonfinite = int(pd.to_numeric(every.get("safety.non_finite_steps", pd.Series(dtype=float)), errors="coerce").sum())
    add("NaN or inf never reaches a motor (the safety stage's count over the study)",
        f"{nonfinite} steps stopped in {len(every)} runs; {falls(every)} runs fell", nonfinite == 0)
    lines.append("")
    return lines


def render(d):
    f = Figures()
    # the declared tables: in the documents by name, and as parts of docs/RESULTS.md
    parts = {}
    for name, tables in DECLARED.items():
        if d.has(name):
            for t in tables:
                lines, quotes = declared.render(t, d.frames[name])
                f.table(t["name"], lines)
                parts[t["name"]] = declared.titled(t, lines)
                for key, text in quotes.items():
                    f.quote(key, text)
    body = (parts.get("settings", []) + parts.get("rate", []) + parts.get("learning", []) + targets(d, f) + every_method(d, f) + profiles(d, f) + why_paper_rolls(d, f) +
            parts.get("ablation", []) + slopes_fresh(d, f) + load_grid(d, f, parts) +
            gains(d, f, "gains_attitude_pi", "The attitude PI's gains", "settle") +
            gains(d, f, "gains_l1_adaptive", "The L1-adaptive controller's parameters", "steady") +
            adaptation(d, f, parts) + faults(d, f, parts))
    results = ["# Results", "",
               "Generated by `python3 scripts/results.py` from the sweeps of `bash scripts/reproduce.sh` (snapshots "
               "in docs/data/); do not edit by hand. A run without a map is deterministic, so it runs once (seed 1); "
               "a run with a map runs for every seed. Pitch is positive nose-down; the reference is 0. The ripple is "
               "the standard deviation within each gait cycle about that cycle's mean; the RMS attitude error is "
               "sqrt(mean(roll^2 + pitch^2)). Unless a section says otherwise, the profile is `tuned`.", ""] + body
    f.table("mit.bench", mit_bench(f))
    return f, "\n".join(results).rstrip("\n") + "\n"


# a table's markers on lines of their own, with the table (or nothing yet) between them
BLOCK = re.compile(r"(<!--t:([\w.-]+)-->\n)(?:(.*?)\n)?(<!--/t:\2-->)", re.S)
QUOTE = re.compile(r"(<!--f:([\w.%-]+)-->)(.*?)(<!--/f-->)", re.S)


def fill(text, f, missing):
    text = BLOCK.sub(lambda m: m.group(1) + f.tables[m.group(2)] + "\n" + m.group(4)
                     if m.group(2) in f.tables or missing.append(("table", m.group(2))) else m.group(0), text)
    return QUOTE.sub(lambda m: m.group(1) + f.quotes.get(m.group(2), m.group(3)) + m.group(4)
                     if m.group(2) in f.quotes or missing.append(("figure", m.group(2))) else m.group(0), text)


def documents():
    return [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))


def collect(out_root, only=None):
    os.makedirs(DATA, exist_ok=True)
    for name, folder in SWEEPS.items():
        if only and name not in only:
            continue
        path = os.path.join(out_root, folder, "_sweep", name, "results.csv")
        if not os.path.isfile(path):
            continue
        df = pd.read_csv(path, low_memory=False)
        df = df[[c for c in df.columns if KEEP.match(c)]]
        df.to_csv(os.path.join(DATA, name + ".csv"), index=False, float_format="%.6g")
        print(f"results: {name}: {len(df)} runs from {path}")
    bench = os.path.join(out_root, "reproduce", "bench_control.json")
    if os.path.isfile(bench) and not only:
        with open(bench) as fp:
            j = json.load(fp)
        keep = [{k: b[k] for k in ("name", "label", "aggregate_name", "per_control_period") if k in b}
                for b in j["benchmarks"] if b.get("aggregate_name") == "median"]
        with open(os.path.join(DATA, "bench_control.json"), "w") as fp:
            json.dump({"benchmarks": keep}, fp, indent=1)
    bench = os.path.join(out_root, "sweeps", "mit", "bench_mit.json")
    if os.path.isfile(bench) and (not only or "mit" in only):
        with open(bench) as fp:
            j = json.load(fp)
        keep = [{k: b[k] for k in ("name", "run_name", "label", "aggregate_name", "real_time", "time_unit",
                                   "per_control_period") if k in b}
                for b in j["benchmarks"] if b.get("aggregate_name") == "median"]
        with open(os.path.join(DATA, "bench_mit.json"), "w") as fp:
            json.dump({"benchmarks": keep}, fp, indent=1)
    if only:
        return
    import figures  # noqa: E402  (this folder's scripts; needs the runs' logs)
    figures.draw_all(out_root, FIGURES)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--collect", nargs="?", const=os.path.join(ROOT, "out"), metavar="OUT")
    ap.add_argument("--only", nargs="+", choices=sorted(SWEEPS), metavar="NAME")
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    if a.only and not a.collect:
        ap.error("--only goes with --collect")
    if a.collect:
        collect(a.collect, a.only)
    f, results = render(Data(DATA))
    outputs = {os.path.join(ROOT, "docs", "RESULTS.md"): results}
    missing = []
    for path in documents():
        if path in outputs:
            continue
        with open(path) as fp:
            text = fp.read()
        outputs[path] = fill(text, f, missing)
    # RESULTS.md's own text may quote figures too
    outputs[os.path.join(ROOT, "docs", "RESULTS.md")] = fill(results, f, missing)
    bad = [f"{kind} '{key}' has no generated source" for kind, key in missing]
    for path, text in outputs.items():
        old = open(path).read() if os.path.exists(path) else ""
        if old == text:
            continue
        if a.check:
            bad.append(f"{os.path.relpath(path, ROOT)} differs from what docs/data gives "
                       "(run python3 scripts/results.py)")
        else:
            with open(path + ".tmp", "w") as fp:
                fp.write(text)
            os.replace(path + ".tmp", path)
            print(f"results: wrote {os.path.relpath(path, ROOT)}")
    for b in bad:
        print(f"results: {b}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
