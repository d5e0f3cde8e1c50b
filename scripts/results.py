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
from evidence import column, completed, falls, fmt, fmt_stats, number, stats  # noqa: E402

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
    for path in sorted(glob.glob(os.path.join(ROOT, "experiments", "sweeps", "*.yaml"))):
        spec = load_spec(path)
        if spec.tables:
            out[spec.name] = spec.tables
    return out


DECLARED = declared_sweeps()
SWEEPS.update({name: f"sweeps/{name}" for name in DECLARED})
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


def vector(text):
    """A list the flattening wrote as JSON text, or None."""
    try:
        v = json.loads(text)
        return v if isinstance(v, list) else None
    except (TypeError, ValueError):
        return None


def mean_abs(rows, key):
    """The mean over the completed runs of each run's |value|."""
    return stats([abs(x) for x in column(completed(rows), key)])[0]


def cut(base, rows, key="steady.mean_pitch_deg"):
    """The percentage by which rows' per-seed |value| is below base's."""
    b, m = mean_abs(base, key), mean_abs(rows, key)
    return 100.0 * (1.0 - m / b) if number(b) and number(m) and b > 0 else float("nan")


# the whole-attitude columns of a table row: per-seed |mean pitch|, pitch ripple, |mean
# roll|, roll ripple, peak |roll|, RMS attitude error, over the seeds
ATTITUDE_HEAD = ["abs(mean pitch)", "pitch ripple", "abs(mean roll)", "roll ripple", "peak abs(pitch)",
                 "peak abs(roll)", "RMS attitude error"]
ATTITUDE_COLS = len(ATTITUDE_HEAD)


def attitude_cells(rows, prefix="steady."):
    ok = completed(rows)
    if ok.empty:
        return ["-"] * ATTITUDE_COLS
    return [fmt_stats(column(ok, prefix + "mean_pitch_deg"), absolute=True),
            fmt_stats(column(ok, prefix + "ripple_pitch_deg")),
            fmt_stats(column(ok, prefix + "mean_roll_deg"), absolute=True),
            fmt_stats(column(ok, prefix + "ripple_roll_deg")),
            fmt_stats(column(ok, prefix + "peak_abs_pitch_deg")),
            fmt_stats(column(ok, prefix + "peak_abs_roll_deg")),
            fmt_stats(column(ok, prefix + "rms_attitude_deg"))]


def row(cells):
    return "| " + " | ".join(str(c) for c in cells) + " |"


def header(cells):
    return [row(cells), "|" + "---|" * len(cells)]


# --- the reproduction (tuned, paper, ablation) ------------------------------------------------

SETTINGS = [
    ("inplace", "In place, front legs x2 (maps at 10 kHz)"),
    ("walk0.5", "Walking 0.5 m/s, front legs x2 (maps learned in place)"),
    ("walk", "Walking 1 m/s, front legs x2 (maps learned in place)"),
    ("walk1.5", "Walking 1.5 m/s, front legs x2 (maps learned in place)"),
    ("slopes", "Alternating +-14 deg slopes at 0.5 m/s, front legs x2 (never-ending learning)"),
    ("nominal", "No disturbance, in place (maps learned on the nominal robot)"),
]
METHODS = [
    ("mpc", "MPC-WBIC alone"),
    ("integral", "MIT's speed-gated integral"),
    ("pi", "attitude PI"),
    ("l1", "L1-adaptive"),
    ("l1_pi", "L1-adaptive + attitude PI"),
    ("oracle", "oracle (knows the load)"),
    ("raw", "pitch motor map, forces as the paper applies them"),
    ("map", "pitch motor map, recommended (stance projection, stride filter)"),
    ("att", "attitude motor map"),
    ("rt", "attitude motor map, 25 Hz, roll torque"),
    ("map_pi", "pitch motor map + attitude PI"),
]
LABEL = dict(METHODS)


def tuned(d, point):
    return d.rows("reproduce_tuned", point)


def setting_tables(d, f):
    lines = []
    for key, title in SETTINGS:
        present = [(m, label) for m, label in METHODS if not tuned(d, f"{key}_{m}").empty]
        if not present:
            continue
        lines += ["## " + title, ""] + header(["method", "seeds", *ATTITUDE_HEAD, "mean forward speed [m/s]",
                                               "falls"])
        for m, label in present:
            rows = tuned(d, f"{key}_{m}")
            lines.append(row([label, len(rows)] + attitude_cells(rows) +
                             [fmt_stats(column(completed(rows), "steady.mean_vx_mps"), 3), falls(rows)]))
            for metric in ("rms_attitude_deg", "ripple_roll_deg", "mean_pitch_deg"):
                f.quote(f"{key}.{m}.{metric}", fmt(mean_abs(rows, "steady." + metric)))
        lines.append("")
    rates = [("10 kHz", "inplace_map"), ("500 Hz", "inplace_map_500hz"), ("100 Hz", "inplace_map_100hz")]
    if not tuned(d, "inplace_map_100hz").empty:
        lines += ["## Deployment rate (in place, front legs x2, the same recommended maps)", ""]
        lines += header(["map looked up at", *ATTITUDE_HEAD, "falls"])
        for label, point in rates:
            rows = tuned(d, point)
            lines.append(row([label] + attitude_cells(rows) + [falls(rows)]))
        lines.append("")
    learn = tuned(d, "learn")
    if not learn.empty:
        r = stats(column(learn, "motor_map.mean_reward"))
        lines += ["## Learning in place (1000 epochs, 100 s)", "",
                  f"Mean reward over the last 20 s of learning: {f.quote('learn.reward', fmt(r[0]))} ± {fmt(r[1])} "
                  f"over {len(learn)} seeds (the paper: about -0.5). While it learns, the recommended map's whole "
                  "attitude over the same 20 s:", ""]
        lines += header(["map", *ATTITUDE_HEAD])
        for point, label in (("learn_raw", LABEL["raw"]), ("learn", LABEL["map"])):
            lines.append(row([label] + attitude_cells(tuned(d, point))))
        lines.append("")
    return lines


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
    settles = pd.to_numeric(ok[f"load_events.{k}.settle_s"], errors="coerce")
    settled = sorted(x for x in settles if number(x))
    never = len(ok) - len(settled)
    text = "never" if not settled else f"{settled[len(settled) // 2]:.2f} s"
    if settled and never:
        text += f" ({never} of {len(ok)} never)"
    return (f"{fmt(stats(column(ok, f'load_events.{k}.peak_abs_pitch_deg'))[0])} / "
            f"{fmt(stats(column(ok, f'load_events.{k}.peak_abs_roll_deg'))[0])}, {text}")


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


ABLATION = [
    ("paper", "paper profile (the method as written)"),
    ("mirror", "+ left/right mirrored forces"),
    ("alpha", "+ exploration (2, 0, 10) N"),
    ("scale", "+ pitch rate weighed 1/10 in the winner search"),
    ("mpc_weights", "+ MPC roll/pitch weights 3, alpha 1e-5"),
    ("projection", "+ forces projected for the stance feet onto pitch"),
    ("filter", "+ the deployed output smoothed over a gait cycle"),
    ("linear", "+ linear instead of geometric schedules"),
    ("epochs_980", "+ 980 epochs (learning 98 s of the 100 s run)"),
    ("tuned", "tuned profile (all of the first six)"),
    ("tuned_no_mirror", "tuned, - mirroring (12 independent outputs)"),
    ("tuned_alpha", "tuned, - exploration back to (1, 1, 5) N"),
    ("tuned_scale", "tuned, - winner search back to raw units"),
    ("tuned_mpc_weights", "tuned, - MPC weights back to MIT's"),
    ("tuned_no_projection", "tuned, - stance projection"),
    ("tuned_no_filter", "tuned, - stride filter"),
]


def ablation(d, f):
    if not d.has("reproduce_ablation"):
        return []
    lines = ["## Ablation: from the paper profile one deviation at a time, and from the tuned one one choice "
             "undone at a time", "",
             "Each row learns 1000 epochs in place (front legs x2) and is tested at 2 ms physics with the map at "
             "500 Hz: per-seed |mean pitch|, MPC-WBIC alone -> with the map (cut); the RMS attitude error and the "
             "roll ripple with the map, deg; falls in the learning and test runs. Seeds: "
             f"{d.frames['reproduce_ablation']['seed'].nunique()}.", ""]
    lines += header(["row", "in place: pitch (cut)", "in place: RMS attitude, roll ripple", "1 m/s: pitch (cut)",
                     "1 m/s: RMS attitude, roll ripple", "falls"])
    for key, label in ABLATION:
        get = lambda p: d.rows("reproduce_ablation", p, row=key)
        im, ib, wm, wb, learned = (get(p) for p in ("inplace_map", "inplace_mpc", "walk_map", "walk_mpc", "learn"))
        if im.empty:
            continue

        def pc(base, mapped):
            return (f"{fmt(mean_abs(base, 'steady.mean_pitch_deg'))} -> {fmt(mean_abs(mapped, 'steady.mean_pitch_deg'))} "
                    f"({fmt(cut(base, mapped), 0)}%)")

        def att(rows):
            return (f"{fmt(mean_abs(rows, 'steady.rms_attitude_deg'))}, "
                    f"{fmt(mean_abs(rows, 'steady.ripple_roll_deg'))}")

        lines.append(row([label, pc(ib, im), att(im), pc(wb, wm), att(wm),
                          f"{falls(im) + falls(wm) + falls(learned)} of {len(im) + len(wm) + len(learned)}"]))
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


def load_grid(d, f):
    if not d.has("load_grid"):
        return []
    df = d.frames["load_grid"]
    cases = list(dict.fromkeys(df["grid.case"].dropna()))
    settings = list(dict.fromkeys(df["grid.setting"].dropna()))
    methods = [m for m in dict.fromkeys(df["name"]) if not m.startswith(("step_", "structure_")) and m != "mpc"]
    lines = ["## Load grid", "",
             "`experiments/sweeps/load_grid.yaml`. Each point: 2 s of MPC-WBIC alone, then 100 s of never-ending "
             "learning from a fresh map; the last 20 s measured. Per-seed |mean pitch| / |mean roll| and the RMS "
             f"attitude error, deg, mean over seeds. Seeds: {seed_counts(df)}.", ""]
    for setting in settings:
        lines += [f"### {setting}", ""] + header(["case", "MPC-WBIC: pitch / roll, RMS att."] +
                                                 [f"{m}: pitch / roll, RMS att., falls" for m in methods])
        for case in cases:
            cells = [case]
            for m in ["mpc"] + methods:
                rows = d.rows("load_grid", m, case=case, setting=setting)
                ok = completed(rows)
                text = (f"{fmt(mean_abs(ok, 'steady.mean_pitch_deg'))} / {fmt(mean_abs(ok, 'steady.mean_roll_deg'))}, "
                        f"{fmt(mean_abs(ok, 'steady.rms_attitude_deg'))}")
                cells.append(text if m == "mpc" else f"{text}, {falls(rows)}")
            lines.append(row(cells))
        lines.append("")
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
    lines.append("")
    structure = df[df["name"] == "structure_joint"]
    if not structure.empty:
        lines += ["### The attitude map's structure", "",
                  "In place: one map over (pitch, pitch rate, roll, roll rate) against a pitch map and a roll map "
                  "whose forces add (`attitude_map`).", ""] + header(["case", "structure", *ATTITUDE_HEAD, "falls"])
        for case in dict.fromkeys(structure["grid.case"]):
            for m, label in (("attitude_map", "split"), ("structure_joint", "joint")):
                rows = d.rows("load_grid", m, case=case, setting="in_place")
                lines.append(row([case, label] + attitude_cells(rows) + [falls(rows)]))
        lines.append("")
    steps = [m for m in dict.fromkeys(df["name"]) if m.startswith("step_")]
    if steps:
        lines += ["### The payload step while walking", "",
                  "`experiments/loads/payload_step_walk.yaml`; each map starts from the one it learned on the "
                  "unloaded robot at 1 m/s and keeps learning. Peak |pitch| / |roll| after each event, deg; settle: "
                  "until the stride-averaged pitch and roll stay within 0.5 deg for 2 s (median over seeds).", ""]
        lines += header(["method", "attach: peak, settle", "removal: peak, settle", "falls"])
        for m in steps:
            rows = d.rows("load_grid", m)
            lines.append(row([m[len("step_"):], step_cell(rows, 0), step_cell(rows, 1), falls(rows)]))
        lines.append("")
    return lines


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


# --- the walking study and the rocking study ---------------------------------------------------

WALK_FIXES = [
    ("fix_both_off", "before: lever arms held, stance feet damped to zero velocity"),
    ("fix_damping_only", "stance feet damped to their expected velocity only"),
    ("fix_arms_only", "predicted lever arms only"),
    ("fix_no_damping_held_arms", "no stance damping, lever arms held"),
    ("fix_both_on", "after: predicted lever arms, damping to the expected velocity (default)"),
    ("fix_mpc_only", "after, MPC-only mode (no WBIC)"),
]


def walking(d, f):
    if not d.has("walking"):
        return []
    df = d.frames["walking"]
    speeds = sorted({float(v) for v in df["grid.locomotion.command.vx_mps"].dropna()})

    def pitch(name, speed, stack=None):
        g = {"locomotion.command.vx_mps": speed}
        if stack:
            g["stack"] = stack
        rows = d.rows("walking", name, **g)
        if rows.empty:
            return "-"
        if falls(rows):
            return "fell"
        r = rows.iloc[0]
        tracked = "" if speed == 0 or abs(r["steady.mean_vx_mps"] / speed - 1) <= 0.05 else \
            f" (vx {r['steady.mean_vx_mps']:.2f})"
        return f"{r['steady.mean_pitch_deg']:.2f}{tracked}"

    lines = ["Mean pitch [deg, + nose-down] of the unloaded trot, last 8 s of 12 (the speed shown where it misses "
             "the command by more than 5%):", ""] + header(["controller"] + [f"{v:g} m/s" for v in speeds])
    for name, label in WALK_FIXES:
        lines.append(row([label] + [pitch(name, v) for v in speeds]))
    lines += ["", "The MPC's planned pitch moment about its COM and the ground's actual moment about the robot's "
              "COM [N m, in B, mean], at 1 m/s:", ""] + header(["controller", "planned", "actual", "mean pitch [deg]"])
    for name, label in WALK_FIXES:
        rows = d.rows("walking", name, **{"locomotion.command.vx_mps": 1.0})
        if rows.empty:
            continue
        r = rows.iloc[0]
        lines.append(row([label, fmt(r["steady.mean_planned_my_B_nm"]), fmt(r["steady.mean_ground_my_B_nm"]),
                          fmt(r["steady.mean_pitch_deg"])]))
    lines += ["", "Other candidates, one at a time at 1 m/s: mean pitch [deg] on the stack before and after the fix:",
              ""] + header(["candidate", "before", "after"])
    for name in dict.fromkeys(df["name"]):
        if name.startswith("cand_"):
            lines.append(row([name[len("cand_"):].replace("_", " "), pitch(name, 1.0, "before"),
                              pitch(name, 1.0, "after")]))
    return lines


ROCKING = [
    ("mpc", "MPC-WBIC alone"),
    ("map_raw", "the map, forces as the paper applies them"),
    ("raw_no_fz", "  the same, its f_z zeroed"),
    ("raw_fx_only", "  the same, f_x only"),
    ("raw_one_pair", "  the same, on one diagonal pair (FR, HL) only"),
    ("raw_filtered", "  the same, smoothed over a gait cycle"),
    ("couple", "a constant 15 N fore-aft couple of vertical forces"),
    ("couple_projected", "  the same, projected for the stance feet onto pitch"),
    ("map_projected_only", "the map learned and applied with the stance projection"),
    ("map", "  and smoothed over a gait cycle (recommended)"),
    ("att_raw", "the attitude map, forces as the paper applies them"),
    ("att", "the attitude map, projected and smoothed"),
]


def rocking(d, f):
    if not d.has("rocking"):
        return []
    lines = ["In place, front legs x2, tuned profile, the map always on (3 seeds where it learns): the whole "
             "attitude, deg, and the mean roll moment of the map's (or the couple's) stance forces about the COM, "
             "N m.", ""]
    gaits = ["trot", "pace", "bound"]
    for gait in gaits:
        present = [(p, l) for p, l in ROCKING if not d.rows("rocking", p, **{"locomotion.gait": gait}).empty]
        if not present:
            continue
        lines += [f"**{gait}**", ""] + header(["run", "seeds", *ATTITUDE_HEAD, "falls"])
        for point, label in present:
            rows = d.rows("rocking", point, **{"locomotion.gait": gait})
            lines.append(row([label, len(rows)] + attitude_cells(rows) + [falls(rows)]))
            f.quote(f"rocking.{gait}.{point}.ripple_roll_deg", fmt(mean_abs(rows, "steady.ripple_roll_deg")))
            f.quote(f"rocking.{gait}.{point}.rms_attitude_deg", fmt(mean_abs(rows, "steady.rms_attitude_deg")))
        lines.append("")
    return lines


MIT_STACKS = [("ours", "ours"), ("mit", "MIT's")]
MIT_MAPS = [("mpc", "alone"), ("map", "+ pitch map"), ("att", "+ attitude map")]


def mit_side_by_side(d, f):
    """MIT's Cheetah-Software beside our stack on the same plant (docs/MIT_BACKEND.md)."""
    if not d.has("mit"):
        return []
    rows = lambda name: d.rows("mit", name)  # noqa: E731
    cols = [(s, m) for s, _ in MIT_STACKS for m, _ in MIT_MAPS]
    head = ["front legs x2 (deg)", "paper (MIT's stack)"] + [f"{sl} {ml}" for s, sl in MIT_STACKS for m, ml in MIT_MAPS]
    lines = ["Front legs' mass x2, 10 seeds for a map (mean ± sd over seeds), one run without; in place the "
             "last 25 s, at 1 m/s the last 8 s (ours) and 16 s (MIT's):", ""] + header(head)
    for key, label, paper in (("inplace", "in place", "4.5 -> -0.1"), ("walk", "1 m/s", "5 -> 0.7 ± 0.5")):
        for metric, name, absolute, quoted in (("mean_pitch_deg", "abs(mean pitch)", True, paper),
                                               ("rms_attitude_deg", "RMS attitude error", False, "-"),
                                               ("ripple_roll_deg", "roll ripple", False, "-"),
                                               ("peak_abs_roll_deg", "peak abs(roll)", False, "-"),
                                               ("mean_vx_mps", "mean vx [m/s]", False, "-")):
            cells = [fmt_stats(column(completed(rows(f"{s}_{key}_{m}")), "steady." + metric), absolute=absolute)
                     for s, m in cols]
            lines.append(row([f"{label}: {name}", quoted] + cells))
        lines.append(row([f"{label}: falls", "-"] + [falls(rows(f"{s}_{key}_{m}")) for s, m in cols]))
        for s, m in cols:
            f.quote(f"mit.{s}.{key}.{m}.falls", str(falls(rows(f"{s}_{key}_{m}"))))
        for s, _ in MIT_STACKS:
            for m in ("map", "att"):
                f.quote(f"mit.{s}.{key}.{m}.cut", f"{cut(rows(f'{s}_{key}_mpc'), rows(f'{s}_{key}_{m}')):.0f}%")
                f.quote(f"mit.{s}.{key}.{m}.rms_cut",
                        f"{cut(rows(f'{s}_{key}_mpc'), rows(f'{s}_{key}_{m}'), 'steady.rms_attitude_deg'):.0f}%")
                f.quote(f"mit.{s}.{key}.{m}.pitch", fmt_stats(
                    column(completed(rows(f"{s}_{key}_{m}")), "steady.mean_pitch_deg"), absolute=True))
            f.quote(f"mit.{s}.{key}.mpc.pitch", fmt(mean_abs(rows(f"{s}_{key}_mpc"), "steady.mean_pitch_deg")))
    lines += ["", "The maps beside MIT's controller switched on at 9 s, 2.5 s into its trot, rather than with its "
              "first step (the table above); measured from 10 s (in place) and 12 s (1 m/s):", ""] + \
        header(["MIT's stack, front legs x2", "abs(mean pitch)", "RMS attitude error", "roll ripple", "peak abs(roll)",
                "falls"])
    for key, label in (("inplace", "in place"), ("walk", "1 m/s")):
        for m, ml in (("map", "pitch map"), ("att", "attitude map")):
            r = rows(f"mit_{key}_{m}_late")
            ok = completed(r)
            lines.append(row([f"{label}, {ml}", fmt_stats(column(ok, "steady.mean_pitch_deg"), absolute=True),
                              fmt_stats(column(ok, "steady.rms_attitude_deg")),
                              fmt_stats(column(ok, "steady.ripple_roll_deg")),
                              fmt_stats(column(ok, "steady.peak_abs_roll_deg")), falls(r)]))
            f.quote(f"mit.late.{key}.{m}.falls", str(falls(r)))
    speeds = ["0", "0.5", "1", "1.5"]
    lines += ["", "Unloaded, each stack alone: mean pitch [deg] (mean vx [m/s]), the last 8 s (ours) and 16 s "
              "(MIT's) of the run:", ""] + header(["stack"] + [f"{v} m/s" for v in speeds])
    for s, sl in MIT_STACKS:
        cells = []
        for v in speeds:
            r = completed(rows(f"{s}_speed_{v}"))
            cells.append("fell" if falls(rows(f"{s}_speed_{v}")) else "-" if r.empty else
                         f"{r['steady.mean_pitch_deg'].iloc[0]:.2f} ({r['steady.mean_vx_mps'].iloc[0]:.2f})")
            if not r.empty:
                f.quote(f"mit.{s}.speed_{v}.pitch", fmt(r["steady.mean_pitch_deg"].iloc[0]))
        lines.append(row([sl] + cells))
    lines += ["", "While each map learns in place (the last 20 s of its 100 s), mean ± sd over 10 seeds:", ""] + \
        header(["stack, map", "abs(mean pitch)", "roll sd", "peak abs(roll)", "RMS attitude error", "falls"])
    for s, sl in MIT_STACKS:
        for m, ml, point in (("map", "pitch map", "learn"), ("att", "attitude map", "learn_att")):
            r = completed(rows(f"{s}_{point}"))
            lines.append(row([f"{sl}, {ml}", fmt_stats(column(r, "steady.mean_pitch_deg"), absolute=True),
                              fmt_stats(column(r, "steady.std_roll_deg")),
                              fmt_stats(column(r, "steady.peak_abs_roll_deg")),
                              fmt_stats(column(r, "steady.rms_attitude_deg")), falls(rows(f"{s}_{point}"))]))
            f.quote(f"mit.{s}.{point}.std_roll_deg", fmt(stats(column(r, "steady.std_roll_deg"))[0]))
            f.quote(f"mit.{s}.{point}.falls", str(falls(rows(f"{s}_{point}"))))
    bench = os.path.join(DATA, "bench_mit.json")
    if os.path.exists(bench):
        with open(bench) as fp:
            med = {b["run_name"]: b for b in json.load(fp)["benchmarks"]}
        ours_tick = med["BM_ControllerPeriod/0"]["per_control_period"] * 1e6
        ours_loop, mit_loop = med["BM_ControlPeriod"]["real_time"], med["BM_MitControlPeriod"]["real_time"]
        lines += ["", "The controller's time per 2 ms tick [us], loaded, at 1 m/s, from one run of `bench_control` "
                  "in build-mit (medians of 10 repetitions). Ours is timed directly (a copy of the running "
                  "controller); MIT's cannot be copied, so its tick is ours plus the difference of the two closed "
                  "loops' periods (4 physics steps and one tick each, on the same plant):", ""] + \
            header(["stack", "closed-loop period", "controller tick"])
        lines.append(row(["ours", fmt(ours_loop, 1), fmt(ours_tick, 1)]))
        lines.append(row(["MIT's", fmt(mit_loop, 1), fmt(ours_tick + mit_loop - ours_loop, 1)]))
        f.quote("mit.bench.ours", fmt(ours_tick, 0))
        f.quote("mit.bench.mit", fmt(ours_tick + mit_loop - ours_loop, 0))
    f.quote("mit.falls", str(falls(d.frames["mit"])))
    f.quote("mit.runs", str(len(d.frames["mit"])))
    return lines


# --- rendering ---------------------------------------------------------------------------------

ROBOTS = [("aliengo", "Unitree Aliengo (24.6 kg)"), ("hyqreal", "IIT HyQReal (107.6 kg)"),
          ("go1", "Unitree Go1 (12.7 kg)"), ("a1", "Unitree A1 (12.5 kg)")]


def robots(d, f):
    """Third-party quadrupeds from their published MJCFs (docs/ROBOTS.md)."""
    if not d.has("robots"):
        return []
    lines = ["Unloaded, no map, one run each: in place the last 25 s of 30, walking the last 14 s of 20; "
             "abs(mean pitch) [deg] (mean vx [m/s]), RMS attitude error [deg], falls:", ""] + \
        header(["robot", "in place", "0.5 m/s", "1 m/s", "RMS attitude (in place, 0.5, 1)", "falls"])
    for r, label in ROBOTS:
        cells, rms, fell = [], [], 0
        for point in ("trot", "walk_0.5", "walk_1"):
            ok = completed(d.rows("robots", point, robot=r))
            fell += falls(d.rows("robots", point, robot=r))
            if ok.empty:
                cells.append("-")
                rms.append("-")
                continue
            pitch, vx = abs(ok["steady.mean_pitch_deg"].iloc[0]), ok["steady.mean_vx_mps"].iloc[0]
            cells.append(f"{pitch:.2f} ({vx:.2f})")
            rms.append(fmt(ok["steady.rms_attitude_deg"].iloc[0]))
            f.quote(f"robots.{r}.{point}.pitch", fmt(pitch))
            f.quote(f"robots.{r}.{point}.vx", fmt(vx, 3))
        lines.append(row([label] + cells + [", ".join(rms), fell]))
    seeds = len(completed(d.rows("robots", "inplace_map", robot="aliengo")))
    lines += ["", f"Front legs' mass x2, the pitch map learned in place for 100 s, {seeds} seeds (mean ± sd over seeds; "
              "one run without a map), the last 25 s in place and the last 7 s at 0.5 m/s; the cut is of the "
              "mean over seeds of abs(mean pitch), and of the RMS attitude error:", ""] + \
        header(["robot, setting", "map"] + ATTITUDE_HEAD + ["cut of pitch", "cut of RMS", "falls"])
    for r, label in ROBOTS:
        for key, where in (("inplace", "in place"), ("walk", "0.5 m/s")):
            base = d.rows("robots", f"{key}_mpc", robot=r)
            variants = [("mpc", "none"), ("map", "pitch map")] + \
                ([("filt", "pitch map, stride filter")] if key == "inplace" else []) + \
                [("clip", "pitch map, weights within the clamp")]
            for m, ml in variants:
                rr = d.rows("robots", f"{key}_{m}", robot=r)
                c = "-" if m == "mpc" else f"{cut(base, rr):.0f}%"
                c_rms = "-" if m == "mpc" else f"{cut(base, rr, 'steady.rms_attitude_deg'):.0f}%"
                lines.append(row([f"{label}, {where}", ml] + attitude_cells(rr) + [c, c_rms, falls(rr)]))
                if m != "mpc":
                    f.quote(f"robots.{r}.{key}.{m}.cut", c)
                    f.quote(f"robots.{r}.{key}.{m}.rms_cut", c_rms)
                    f.quote(f"robots.{r}.{key}.{m}.pitch", fmt_stats(column(completed(rr), "steady.mean_pitch_deg"),
                                                                     absolute=True))
            f.quote(f"robots.{r}.{key}.mpc.pitch", fmt(mean_abs(base, "steady.mean_pitch_deg")))
    lines += ["", "While the map learns (the last 20 s of its 100 s), per seed: abs(mean pitch) [deg]:", ""] + \
        header(["robot"] + [f"seed {k}" for k in range(1, seeds + 1)] + ["roll sd (mean ± sd)", "falls"])
    for r, label in ROBOTS:
        for point, ml in (("learn", ""), ("learn_clip", ", weights within the clamp")):
            rr = completed(d.rows("robots", point, robot=r)).sort_values("seed")
            lines.append(row([label + ml] + [fmt(abs(x)) for x in rr["steady.mean_pitch_deg"]] +
                             [fmt_stats(column(rr, "steady.std_roll_deg")), falls(d.rows("robots", point, robot=r))]))
    short = header(["front legs x2 (deg)", "paper (Mini Cheetah)"] +
                   [f"{label.split(' (')[0]}: no map -> map" for _, label in ROBOTS])
    for key, label, paper in (("inplace", "in place", "4.5 -> -0.1"), ("walk", "0.5 m/s", "-")):
        for m, ml in (("map", ""), ("clip", ", weights within the clamp")):
            cells = []
            for r, _ in ROBOTS:
                cells.append(f"{f.quotes.get(f'robots.{r}.{key}.mpc.pitch', '-')} -> "
                             f"{f.quotes.get(f'robots.{r}.{key}.{m}.pitch', '-')} "
                             f"(cut {f.quotes.get(f'robots.{r}.{key}.{m}.cut', '-')})")
            short.append(row([f"{label}{ml}: abs(mean pitch)", paper] + cells))
    f.table("robots.readme", short)
    return lines


# --- adaptation: load steps with the maps learning on ---------------------------------------

ADAPTATION_EVENTS = [
    ("inplace", "in place, front legs x2.2 at 8 s, x1 at 20 s"),
    ("lateral", "in place, 4.5 kg at (0.05, -0.05, 0.06) m, 8 s to 20 s"),
    ("rear", "in place, rear legs x2, 8 s to 20 s"),
    ("walk", "0.8 m/s, 3 kg at (0.10, 0.03, 0.06) m, 10 s to 25 s"),
]
ADAPTATION_METHODS = [
    ("mpc", "MPC-WBIC alone"),
    ("integral", "MIT's speed-gated integral"),
    ("pi", "attitude PI"),
    ("l1", "L1-adaptive"),
    ("l1_pi", "L1-adaptive + attitude PI"),
    ("raw_empty", "pitch map as the paper applies it, from an empty map"),
    ("map_prev", "pitch map, from the previous load's map"),
    ("map_empty", "pitch map, from an empty map"),
    ("att_prev", "attitude map, from the previous load's map"),
    ("att_empty", "attitude map, from an empty map"),
    ("map_pi_prev", "pitch map + attitude PI, from the previous load's map"),
    ("rec_prev", "pitch map, recommended never-ending setting, from the previous load's map"),
    ("rec_empty", "pitch map, recommended never-ending setting, from an empty map"),
    ("att_rec_prev", "attitude map, recommended never-ending setting, from the previous load's map"),
    ("att_rec_empty", "attitude map, recommended never-ending setting, from an empty map"),
    ("rec_no_explore_prev", "ablation: the recommended setting, its exploration not scaled to the error"),
    ("rec_no_gain_prev", "ablation: the same, the gain floor at 0.5"),
    ("rec_no_radius_prev", "ablation: the same, the neighbourhood floor at 3"),
    ("rec_no_eta_prev", "ablation: the same, the output rate's floor at 0.2"),
    ("rec_no_alpha_prev", "ablation: the same, exploring (2, 0, 10) N"),
    ("rec_no_sagittal_prev", "ablation: the same, the stance projection with lateral forces (own_axis)"),
    ("rec_no_anti_prev", "ablation: the same, exploration not antithetic"),
    ("push_prev", "not taken: pitch map whose cells learned to push back, the paper's rule"),
    ("rec_push_prev", "not taken: the same in the recommended setting"),
]


def adaptation_rows(d, point, event):
    return d.rows("adaptation", point, event=event)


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


def event_cells(f, key, rows, k):
    """Event k's settle, peak and RMS cells, each quoted as KEY.K.settle|peak|rms."""
    ok = completed(rows)
    if ok.empty or f"load_events.{k}.peak_abs_pitch_deg" not in ok:
        return ["-", "-", "-"]
    peak = (f"{fmt(max(column(ok, f'load_events.{k}.peak_abs_pitch_deg')))} / "
            f"{fmt(max(column(ok, f'load_events.{k}.peak_abs_roll_deg')))}")
    return [f.quote(f"{key}.{k}.settle", median_worst(settle_times(rows, k))), f.quote(f"{key}.{k}.peak", peak),
            f.quote(f"{key}.{k}.rms", fmt_stats(column(ok, f"load_events.{k}.rms_attitude_10s_deg")))]


def adaptation(d, f):
    if not d.has("adaptation"):
        return []
    lines = ["## Adaptation: load steps with the maps learning", "",
             "`experiments/sweeps/adaptation.yaml`, the tuned profile. A load is attached and later removed; the "
             "controller is not told. Each map keeps learning (never-ending: the paper's rule, and beside it the "
             "recommended never-ending setting, `--set profile=never_ending` (docs/METHOD.md); the ablation rows undo "
             "its seven choices one at a time, and the rows marked not taken measure one more idea, with the paper's "
             "rule and in the recommended setting: a map whose cells away from zero error learned to push back, its "
             "reference moved within +-3 deg every second while it learned) "
             "from the previous load's map (learned 100 s on the unloaded robot, in the same setting) or from an "
             "empty map; 10 seeds for a "
             "map, one run for "
             "a deterministic method. Settle: until the stride-averaged pitch and roll stay within 0.5 deg for 2 s, "
             "median / worst seed (never: not within the run). Peak |pitch| / |roll|: the worst seed's, deg. RMS: "
             "the RMS attitude error over the 10 s after the event, mean ± sd over seeds, deg.", ""]
    for event, title in ADAPTATION_EVENTS:
        lines += [f"### {title}", ""]
        lines += header(["method", "attach: settle", "attach: peak", "attach: RMS 10 s", "removal: settle",
                         "removal: peak", "removal: RMS 10 s", "falls"])
        for m, label in ADAPTATION_METHODS:
            rows = adaptation_rows(d, m, event)
            if rows.empty:
                continue
            key = f"adaptation.{event}.{m}"
            lines.append(row([label] + event_cells(f, key, rows, 0) + event_cells(f, key, rows, 1) +
                             [f.quote(key + ".falls", f"{falls(rows)} of {len(rows)}")]))
        lines.append("")
    lines += ["### No load, 60 s", "",
              "In place on the unloaded robot for 64 s, measured from 4 s: a never-ending map must leave it as it is.",
              ""]
    lines += header(["method", "RMS attitude error", "roll ripple", "peak abs(roll)", "abs(mean pitch)", "falls"])
    for m, label in ADAPTATION_METHODS:
        rows = adaptation_rows(d, m, "none")
        if rows.empty:
            continue
        ok = completed(rows)
        key = f"adaptation.none.{m}"
        lines.append(row([label, f.quote(key + ".rms", fmt_stats(column(ok, "steady.rms_attitude_deg"))),
                          f.quote(key + ".ripple_roll", fmt_stats(column(ok, "steady.ripple_roll_deg"))),
                          f.quote(key + ".peak_roll", fmt_stats(column(ok, "steady.peak_abs_roll_deg"))),
                          fmt_stats(column(ok, "steady.mean_pitch_deg"), absolute=True), f"{falls(rows)} of {len(rows)}"]))
    lines.append("")
    lines += adaptation_mit(d, f)
    lines += adaptation_targets(d, f)
    return lines


ADAPTATION_MIT = [
    ("mpc", "MIT's stack alone"),
    ("map_prev", "pitch map, the paper's rule, from the previous load's map"),
    ("map_empty", "pitch map, the paper's rule, from an empty map"),
    ("rec_prev", "pitch map, recommended never-ending setting, from the previous load's map"),
    ("rec_empty", "pitch map, recommended never-ending setting, from an empty map"),
]


def adaptation_mit(d, f):
    """The load step in place beside MIT's controller, where its backend was built."""
    if not d.has("adaptation_mit"):
        return []
    lines = ["### Beside MIT's controller: in place, front legs x2.2 at 14 s, x1 at 26 s", "",
             "`experiments/sweeps/adaptation_mit.yaml`, `locomotion.backend: mit` (MIT's stack, its Kalman "
             "estimator, the map through MMC_Controller's hook); the map on from 10 s, learned beside MIT's "
             "controller for 100 s on the unloaded robot. The same columns as above.", ""]
    lines += header(["method", "attach: settle", "attach: peak", "attach: RMS 10 s", "removal: settle",
                     "removal: peak", "removal: RMS 10 s", "roll sd, 10-40 s", "falls"])
    for m, label in ADAPTATION_MIT:
        rows = d.rows("adaptation_mit", m)
        if rows.empty:
            continue
        key = f"adaptation_mit.{m}"
        lines.append(row([label] + event_cells(f, key, rows, 0) + event_cells(f, key, rows, 1) +
                         [f.quote(key + ".std_roll", fmt_stats(column(completed(rows), "steady.std_roll_deg"))),
                          f"{falls(rows)} of {len(rows)}"]))
    lines.append("")
    return lines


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


LABEL_ADAPTATION = dict(ADAPTATION_METHODS)


def adaptation_readme(d):
    """The README's lines of the adaptation study: settle times, median / worst seed."""
    if not d.has("adaptation"):
        return []
    points = ("mpc", "pi", "l1_pi", "map_prev", "rec_prev", "att_rec_prev")
    lines = header(["settle, median / worst seed", "MPC-WBIC alone", "attitude PI", "L1-adaptive + PI",
                    "pitch map, never-ending (the paper's rule)", "pitch map, recommended never-ending setting",
                    "attitude map, recommended never-ending setting"])
    for event, title in (("inplace", "in place, front legs x2.2"), ("walk", "0.8 m/s, 3 kg payload")):
        for k, what in ((0, "attach"), (1, "removal")):
            lines.append(row([f"{title}: {what}"] +
                             [median_worst(settle_times(adaptation_rows(d, p, event), k)) for p in points]))
    return lines


# --- faults: a real robot's imperfections, every method -----------------------------------

FAULTS = [
    ("ideal", "no fault (the Kalman estimator on perfect sensors)"),
    ("noise", "IMU white noise (0.005 rad/s, 0.005 m/s^2, 0.003 rad)"),
    ("gyro_bias", "gyro bias 0.02 rad/s about x and y"),
    ("mount", "IMU mounted pitched 0.035 rad (2 deg)"),
    ("encoders", "encoders: 98304 counts/rev, 0.05 rad/s rate noise"),
    ("delay", "2 ms of delay each way"),
    ("weak_motor", "left front knee at half torque from 8 s"),
    ("push", "push: 33.5 N (30 % of the weight) sideways for 0.1 s at 8 s"),
    ("ice", "ice (friction 0.2) under the start and over x in [8, 9] m"),
    ("realistic", "plant.profile: realistic"),
]
FAULT_METHODS = [
    ("mpc", "MPC-WBIC alone"),
    ("integral", "MIT's integral"),
    ("pi", "attitude PI"),
    ("l1", "L1-adaptive"),
    ("l1_pi", "L1 + PI"),
    ("map", "pitch map, static"),
    ("map_ne", "pitch map, never-ending"),
    ("map_own", "pitch map learned under the fault"),
]
FAULT_EVENTS = {"push": "push_events", "weak_motor": "motor_faults"}


def fault_rows(d, method, fault, speed):
    """A method's runs under a fault: one point, or its 10-seed twin under a random fault."""
    rows = d.rows("faults", method, fault=fault, speed=speed)
    return rows if not rows.empty else d.rows("faults", method + "_r", fault=fault, speed=speed)


def worst(values):
    return max(values) if values else math.nan


def faults(d, f):
    if not d.has("faults"):
        return []
    lines = ["## Faults: a real robot's sensors, motors and world", "",
             "`experiments/sweeps/faults.yaml`, the tuned profile with the Kalman estimator, front legs x2, 20 s; "
             "each fault alone (docs/MODEL.md) and the realistic profile. The maps were learned in place on the "
             "fault-free robot (`map_own`: under the realistic profile). 10 seeds for a map and under a random "
             "fault, one run otherwise. Each cell: the RMS attitude error (mean ± sd over seeds), then the worst "
             "seed's peak abs(pitch) / abs(roll), deg; falls in bold.", ""]
    for speed, title in (("inplace", "In place"), ("walk", "At 1 m/s")):
        lines += [f"### {title}", ""]
        present = [(m, label) for m, label in FAULT_METHODS
                   if any(not fault_rows(d, m, fault, speed).empty for fault, _ in FAULTS)]
        lines += header(["fault"] + [label for _, label in present])
        for fault, label in FAULTS:
            cells = []
            for m, _ in present:
                rows = fault_rows(d, m, fault, speed)
                if rows.empty:
                    cells.append("")
                    continue
                ok = completed(rows)
                cell = (f"{fmt_stats(column(ok, 'steady.rms_attitude_deg'))} "
                        f"({fmt(worst(column(rows, 'steady.peak_abs_pitch_deg')))} / "
                        f"{fmt(worst(column(rows, 'steady.peak_abs_roll_deg')))})")
                if falls(rows):
                    cell += f" **{falls(rows)} of {len(rows)} fell**"
                cells.append(f.quote(f"faults.{fault}.{speed}.{m}", cell))
            lines.append(row([label] + cells))
        lines.append("")
    lines += ["### Recovery after an event", "",
              "From the push, or the motor's weakening, until the stride-averaged pitch and roll stay within 0.5 deg "
              "for 2 s: median / worst seed; never: not within the run (the front legs' lean alone keeps MPC-WBIC "
              "alone outside the band).", ""]
    lines += header(["event", "speed"] + [label for _, label in FAULT_METHODS[:7]])
    for fault, events in FAULT_EVENTS.items():
        for speed in ("inplace", "walk"):
            cells = [f.quote(f"faults.{fault}.{speed}.{m}.settle",
                             median_worst(settle_times(fault_rows(d, m, fault, speed), 0, events)))
                     for m, _ in FAULT_METHODS[:7]]
            lines.append(row([fault, speed] + cells))
    lines.append("")
    lines += faults_targets(d, f)
    return lines


def faults_readme(d):
    """The README's lines of the faults study: RMS attitude error and falls, a few faults."""
    if not d.has("faults"):
        return []
    methods = (("mpc", "MPC-WBIC alone"), ("pi", "attitude PI"), ("l1_pi", "L1 + PI"), ("map", "pitch map, static"),
               ("map_ne", "pitch map, never-ending"))
    lines = header(["front legs x2: RMS attitude error, mean ± sd (worst seed's peak abs(pitch) or abs(roll)), "
                    "deg; falls"] + [label for _, label in methods])
    for fault, speed, title in (("ideal", "inplace", "no fault, in place"), ("mount", "inplace", "IMU pitched 2 deg, in place"),
                                ("delay", "walk", "2 ms delay each way, 1 m/s"),
                                ("weak_motor", "inplace", "a knee at half torque, in place"),
                                ("push", "walk", "push of 30 % of the weight, 1 m/s"),
                                ("ice", "walk", "ice patch, 1 m/s"), ("realistic", "inplace", "realistic profile, in place"),
                                ("realistic", "walk", "realistic profile, 1 m/s")):
        cells = []
        for m, _ in methods:
            rows = fault_rows(d, m, fault, speed)
            ok = completed(rows)
            rms, peak = fmt_stats(column(ok, "steady.rms_attitude_deg")), fmt(worst(
                column(rows, "steady.peak_abs_pitch_deg") + column(rows, "steady.peak_abs_roll_deg")))
            cells.append("-" if rows.empty else f"{rms} (peak {peak}), {falls(rows)} of {len(rows)} fell")
        lines.append(row([title] + cells))
    return lines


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
    for fault, _ in FAULTS:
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
    body = (setting_tables(d, f) + targets(d, f) + every_method(d, f) + profiles(d, f) + why_paper_rolls(d, f) +
            ablation(d, f) + slopes_fresh(d, f) + load_grid(d, f) +
            gains(d, f, "gains_attitude_pi", "The attitude PI's gains", "settle") +
            gains(d, f, "gains_l1_adaptive", "The L1-adaptive controller's parameters", "steady") +
            adaptation(d, f) + faults(d, f))
    results = ["# Results", "",
               "Generated by `python3 scripts/results.py` from the sweeps of `bash scripts/reproduce.sh` (snapshots "
               "in docs/data/); do not edit by hand. A run without a map is deterministic, so it runs once (seed 1); "
               "a run with a map runs for every seed. Pitch is positive nose-down; the reference is 0. The ripple is "
               "the standard deviation within each gait cycle about that cycle's mean; the RMS attitude error is "
               "sqrt(mean(roll^2 + pitch^2)). Unless a section says otherwise, the profile is `tuned`.", ""] + body
    f.table("walking", walking(d, f))
    f.table("rocking", rocking(d, f))
    f.table("mit", mit_side_by_side(d, f))
    f.table("robots", robots(d, f))
    f.table("adaptation.readme", adaptation_readme(d))
    f.table("adaptation_mit", adaptation_mit(d, f)[2:])
    f.table("faults.readme", faults_readme(d))
    for name, tables in DECLARED.items():
        if d.has(name):
            for t in tables:
                lines, quotes = declared.render(t, d.frames[name])
                f.table(t["name"], lines)
                for key, text in quotes.items():
                    f.quote(key, text)
    headline(d, f)
    return f, "\n".join(results).rstrip("\n") + "\n"


def headline(d, f):
    """The README's one table: the paper's figures beside ours, whole attitude, with the
    spread over seeds and the points of the sweep that gave them."""
    if tuned(d, "inplace_mpc").empty:
        return
    methods = ("mpc", "pi", "raw", "map")
    lines = header(["setting, front legs x2 (deg)", "paper", "MPC-WBIC alone", "attitude PI",
                    "pitch map as the paper applies it", "pitch map, recommended", "points of `reproduce.sh`"])
    for key, label, paper in (("inplace", "in place", "4.5 -> -0.1"), ("walk", "1 m/s", "5 -> 0.7 ± 0.5"),
                              ("slopes", "+-14 deg slopes", "copes after one pass")):
        for metric, name, absolute, quoted in (("mean_pitch_deg", "abs(mean pitch)", True, paper),
                                               ("rms_attitude_deg", "RMS attitude error", False, "-"),
                                               ("ripple_roll_deg", "roll ripple", False, "-"),
                                               ("peak_abs_roll_deg", "peak abs(roll)", False, "-")):
            cells = [fmt_stats(column(completed(tuned(d, f"{key}_{m}")), "steady." + metric), absolute=absolute)
                     for m in methods]
            lines.append(row([f"{label}: {name}", quoted] + cells + [f"`{key}_*`"]))
        for m in ("map", "pi"):
            f.quote(f"cut.{key}.{m}.pitch", f"{cut(tuned(d, f'{key}_mpc'), tuned(d, f'{key}_{m}')):.0f}%")
            f.quote(f"cut.{key}.{m}.rms", f"{cut(tuned(d, f'{key}_mpc'), tuned(d, f'{key}_{m}'), 'steady.rms_attitude_deg'):.0f}%")
    f.table("headline", lines)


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
