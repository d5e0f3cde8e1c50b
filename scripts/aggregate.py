#!/usr/bin/python3
"""Tables of the multi-seed runs of reproduce.sh: usage aggregate.py RUN_ROOT OUT.md"""
import glob
import json
import math
import os
import re
import sys

import yaml

SETTINGS = [
    ("In place, front legs x2 (10 kHz map)", "inplace"),
    ("Walking 0.5 m/s, front legs x2 (map trained in place)", "walk0.5"),
    ("Walking 1 m/s, front legs x2 (map trained in place)", "walk"),
    ("Walking 1.5 m/s, front legs x2 (map trained in place)", "walk1.5"),
    ("Alternating +-14 deg slopes, 0.5 m/s, front legs x2 (never-ending learning)", "slopes"),
    ("No disturbance, in place (map learned on the nominal robot)", "nominal"),
]
CONTROLLERS = [
    ("mpc", "MPC-WBIC alone"),
    ("integral", "MPC-WBIC + MIT pitch/roll integral"),
    ("oracle", "oracle: MPC-WBIC knowing the load"),
    ("map", "MPC-WBIC + motor map"),
]


def absval(x):
    """|x|, or None for the figure of a run that fell before its window (counted as a fall)."""
    return None if x is None else abs(x)


def stats(values):
    """Mean and sample standard deviation of the finite numbers among values."""
    values = [v for v in values if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)]
    if not values:
        return float("nan"), float("nan")
    m = sum(values) / len(values)
    s = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else 0.0
    return m, s


def load(root, run):
    out = []
    for path in sorted(glob.glob(os.path.join(root, "seed_*", run, "summary.json"))):
        with open(path) as f:
            out.append(json.load(f))
    return out


def cut_of(base, mapped):
    """Per-seed abs(mean pitch), MPC alone -> with the map, and the cut in percent."""
    if not base or not mapped:
        return None
    b = stats([absval(r["steady"]["mean_pitch_deg"]) for r in base])[0]
    m = stats([absval(r["steady"]["mean_pitch_deg"]) for r in mapped])[0]
    return b, m, 100.0 * (1.0 - m / b)


def fmt_cut(c):
    return "n/a" if c is None else "%.2f -> %.2f (%.0f%%)" % c


def mm_stat(runs, field):
    return stats([r.get("motor_map", {}).get(field) for r in runs])


def falls_of(runs):
    return sum(r["status"] == "fell" for r in runs)


# the ablation: rows from the paper profile towards the tuned one
ABLATION = [
    ("paper", "paper profile (the method as written)"),
    ("mirror", "+ left/right mirrored forces"),
    ("alpha", "+ exploration (2, 0, 10) N"),
    ("scale", "+ pitch rate weighed 1/10 in the winner search"),
    ("mpc_weights", "+ MPC roll/pitch weights 3, alpha 1e-5"),
    ("linear", "+ linear instead of geometric schedules"),
    ("epochs_980", "+ 980 epochs (learning 98 s of the 100 s run)"),
    ("tuned", "tuned profile (all of the first four)"),
    ("tuned_no_mirror", "tuned, - mirroring (12 independent outputs)"),
    ("tuned_alpha", "tuned, - exploration back to (1, 1, 5) N"),
    ("tuned_scale", "tuned, - winner search back to raw units"),
    ("tuned_mpc_weights", "tuned, - MPC weights back to MIT's"),
]


# the comparison: every method on the paper's scenarios and on the payload step, all
# with the tuned profile; (run suffix, label), as experiments/sweeps/reproduce names them
COMPARISON = [
    ("mpc", "MPC-WBIC alone"),
    ("integral", "MIT's speed-gated integral"),
    ("pi", "attitude PI"),
    ("l1", "L1-adaptive"),
    ("l1_pi", "L1-adaptive + attitude PI"),
    ("oracle", "oracle (knows the load)"),
    ("map", "pitch motor map (the paper's)"),
    ("att", "attitude motor map"),
    ("rt", "attitude motor map, 25 Hz, roll torque"),
    ("map_pi", "pitch motor map + attitude PI"),
]


def bench_times(root):
    """Median controller time per control period [us] of each method, from bench_control."""
    path = os.path.join(root, "bench_control.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        runs = json.load(f)["benchmarks"]
    return {r["label"]: r["per_control_period"] * 1e6 for r in runs
            if r.get("aggregate_name") == "median"}


def step_cell(runs, k):
    """Event k of the payload step: mean peak |pitch| / |roll|, median settle, never-settled."""
    events = [r["load_events"][k] for r in runs if r["status"] == "completed"]
    if not events:
        return "-"
    peak_p = stats([e["peak_abs_pitch_deg"] for e in events])[0]
    peak_r = stats([e["peak_abs_roll_deg"] for e in events])[0]
    settled = sorted(e["settle_s"] for e in events if e["settle_s"] is not None)
    never = len(events) - len(settled)
    settle = "never" if not settled else "%.2f s" % settled[len(settled) // 2]
    if settled and never:
        settle += " (%d of %d never)" % (never, len(events))
    return "%.2f / %.2f, %s" % (peak_p, peak_r, settle)


def comparison_section(root):
    times = bench_times(root)
    lines = ["## Every method, one table", "",
             "The tuned profile, front legs x2 on the paper's scenarios (in place with the 10 kHz "
             "map from 5 s, 1 m/s from 4 s, +-14 deg slopes at 0.5 m/s) and the payload step "
             "while walking at 0.8 m/s (the unloaded robot; 3 kg at (0.10, 0.03, 0.06) m on at "
             "10 s, off at 25 s). Steady per-seed |mean pitch| / |mean roll| in deg, averaged "
             "over seeds (10 for a method that learns, 1 for a deterministic one); the step's "
             "peak |pitch| / |roll| and the median settle time (within 0.5 deg for 2 s). Maps: "
             "the pitch and attitude maps learned in place are deployed in place and at 1 m/s "
             "and learn on over the slopes; the step's maps learn on from those learned on the "
             "unloaded robot. Time: the controller's median time per 2 ms control period "
             "(`bench_control`, BM_ControllerPeriod; maps fresh, deployed at 2 kHz, and learning "
             "for the rows that learn).", "",
             "| method | in place | 1 m/s | slopes | slopes RMS pitch | step attach: peak, settle | "
             "step removal: peak, settle | falls | us per control period |",
             "|---|---|---|---|---|---|---|---|---|"]
    for key, label in COMPARISON:
        runs = {s: load(root, f"{s}_{key}") for s in ("inplace", "walk", "slopes", "step")}
        if not runs["inplace"]:
            continue

        def steady(setting):
            rs = runs[setting]
            if not rs:
                return "-"
            p = stats([absval(r["steady"]["mean_pitch_deg"]) for r in rs])[0]
            r_ = stats([absval(r["steady"]["mean_roll_deg"]) for r in rs])[0]
            return "%.2f / %.2f" % (p, r_)

        slopes = stats([r["steady"]["rms_pitch_deg"] for r in runs["slopes"]])[0] \
            if runs["slopes"] else float("nan")
        all_runs = sum(runs.values(), [])
        t = times.get(key)
        if f"{key}_learning" in times:
            t = "%.1f / %.1f learning" % (t, times[f"{key}_learning"])
        elif t is not None:
            t = "%.1f" % t
        lines.append("| %s | %s | %s | %s | %.2f | %s | %s | %d of %d | %s |" % (
            label, steady("inplace"), steady("walk"), steady("slopes"), slopes,
            step_cell(runs["step"], 0) if runs["step"] else "n/a",
            step_cell(runs["step"], 1) if runs["step"] else "n/a",
            falls_of(all_runs), len(all_runs), t or "-"))
    lines.append("")
    return lines


def profile_section(root):
    """The paper profile's headline runs beside the tuned profile's."""
    lines = ["## The two profiles (10 kHz map, front legs x2)", "",
             "Per-seed abs(mean pitch) [deg], MPC-WBIC alone -> with the map (cut); per-seed "
             "abs(mean roll) with the map on [deg]; falls in every run with the map (always on and "
             "on/off).", "",
             "| profile | setting | pitch: MPC alone -> map (cut) | abs(mean roll), map on | "
             "forward speed MPC / map [m/s] | falls |", "|---|---|---|---|---|---|"]
    for profile, prefix in (("paper", "paper_"), ("tuned", "")):
        for label, base, mapped in (("in place", "inplace_mpc", "inplace_map"),
                                    ("0.5 m/s", "walk0.5_mpc", "walk0.5_map"),
                                    ("1 m/s", "walk1.0_mpc" if profile == "paper" else "walk_mpc",
                                     "walk1.0_map" if profile == "paper" else "walk_map"),
                                    ("1.5 m/s", "walk1.5_mpc", "walk1.5_map")):
            b, m = load(root, prefix + base), load(root, prefix + mapped)
            if not b or not m:
                continue
            roll = stats([absval(r["steady"]["mean_roll_deg"]) for r in m])
            vb = stats([r["steady"]["mean_vx_mps"] for r in b])[0]
            vm = stats([r["steady"]["mean_vx_mps"] for r in m])[0]
            onoff = load(root, prefix + ("inplace_onoff" if label == "in place" else "walk_onoff")) \
                if label in ("in place", "1 m/s") else []
            lines.append("| %s | %s | %s | %.2f +- %.2f | %.3f / %.3f | %d of %d |" % (
                profile, label, fmt_cut(cut_of(b, m)), roll[0], roll[1], vb, vm,
                falls_of(m) + falls_of(onoff), len(m) + len(onoff)))
    lines.append("")
    lines += ["Coverage of the Kohonen layer (fraction of inputs within one lattice spacing of "
              "their winner) and mean quantisation error (scaled input units):", "",
              "| profile | last 20 s of learning | walking 1 m/s (map trained in place) |",
              "|---|---|---|"]
    for profile, learn, walk_run in (("paper", "paper_learn", "paper_walk1.0_map"),
                                     ("tuned", "learn", "walk_map")):
        lr, wr = load(root, learn), load(root, walk_run)
        if not lr:
            continue
        lc, lq = mm_stat(lr, "coverage"), mm_stat(lr, "quantisation_error")
        wc, wq = mm_stat(wr, "coverage"), mm_stat(wr, "quantisation_error")
        lines.append("| %s | %.0f%% +- %.0f%% (q %.3f) | %.0f%% +- %.0f%% (q %.3f) |" % (
            profile, 100 * lc[0], 100 * lc[1], lq[0], 100 * wc[0], 100 * wc[1], wq[0]))
    lines += ["", "Span of the input weights after learning (2nd to 98th percentile, mean over seeds) "
              "against the paper's Fig. 5 (about [-1, 3.5] deg x [-25, 5] deg/s):", "",
              "| profile | pitch error [deg] | pitch rate [deg/s] |", "|---|---|---|"]
    for profile, learn in (("paper", "paper_learn"), ("tuned", "learn")):
        spans = [weight_span(p) for p in sorted(glob.glob(os.path.join(root, "seed_*", learn, "map_weights.csv")))]
        if spans:
            m = [sum(x[k] for x in spans) / len(spans) for k in range(4)]
            lines.append("| %s | [%.2f, %.2f] | [%.1f, %.1f] |" % (profile, m[0], m[1], m[2], m[3]))
    lines.append("")
    return lines


def weight_span(path):
    import csv
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = []
    for key in ("in_0", "in_1"):
        v = sorted(float(r[key]) for r in rows)
        out += [v[int(0.02 * (len(v) - 1))], v[int(0.98 * (len(v) - 1))]]
    return out


def ablation_section(root):
    if not load(root, "ablate_paper/inplace_map"):
        return []
    lines = ["## Ablation: from the paper profile one deviation at a time, and from the tuned one",
             "one choice undone at a time", "",
             "Each row learns 1000 epochs in place (front legs x2) and is tested at 2 ms physics "
             "with the map at 500 Hz: per-seed abs(mean pitch) [deg], MPC-WBIC alone -> with the map "
             "(cut); mean abs(roll) with the map [deg]; coverage over the last 20 s of learning; "
             "falls in the learning and test runs.", "",
             "| row | in place: pitch (cut) | in place: abs(roll) | 1 m/s: pitch (cut) | 1 m/s: abs(roll) | "
             "coverage | falls |", "|---|---|---|---|---|---|---|"]
    for key, label in ABLATION:
        d = "ablate_" + key
        im, ib = load(root, d + "/inplace_map"), load(root, d + "/inplace_mpc")
        wm, wb = load(root, d + "/walk_map"), load(root, d + "/walk_mpc")
        learned = load(root, d + "/learn")
        if not im:
            continue
        ir = stats([absval(r["steady"]["mean_roll_deg"]) for r in im])
        wr = stats([absval(r["steady"]["mean_roll_deg"]) for r in wm])
        cov = mm_stat(learned, "coverage")
        lines.append("| %s | %s | %.2f | %s | %.2f | %.0f%% | %d of %d |" % (
            label, fmt_cut(cut_of(ib, im)), ir[0], fmt_cut(cut_of(wb, wm)), wr[0], 100 * cov[0],
            falls_of(im) + falls_of(wm) + falls_of(learned), len(im) + len(wm) + len(learned)))
    lines.append("")
    return lines


def epoch_rewards(path):
    """A learning run's mean reward per epoch (0.1 s) while the map is on."""
    import csv
    bins = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            if float(r["mm_on"]) > 0:
                bins.setdefault(int(float(r["t"]) * 10 + 1e-6), []).append(float(r["mm_reward"]))
    return {k: sum(v) / len(v) for k, v in bins.items()}


def plot_learning(root, png):
    """Fig. 7: the reward per epoch while learning, its mean and its variance over seeds."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    curves = [epoch_rewards(p) for p in sorted(glob.glob(os.path.join(root, "seed_*", "learn", "log.csv")))]
    if len(curves) < 2:
        return
    keys = sorted(set.intersection(*[set(c) for c in curves]))
    first = keys[0]
    mean = [sum(c[k] for c in curves) / len(curves) for k in keys]
    var = [sum((c[k] - m) ** 2 for c in curves) / (len(curves) - 1) for k, m in zip(keys, mean)]
    epochs = [k - first + 1 for k in keys]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    a1.plot(epochs, mean, color="tab:purple", lw=0.8)
    a1.set_ylabel("reward mean")
    a1.set_title("learning in place, front legs x2: reward over %d seeds, per epoch" % len(curves))
    a2.plot(epochs, var, color="tab:gray", lw=0.8)
    a2.set_yscale("log")
    a2.set_ylabel("reward variance")
    a2.set_xlabel("epoch (10 iterations, 0.1 s)")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def roll_section(root):
    """Why the paper profile rolls: the left-right difference of the applied vertical force."""
    import csv
    rows = []
    seeds = glob.glob(os.path.join(root, "seed_*", "paper_inplace_map"))
    for path in sorted(seeds, key=lambda p: int(p.split("seed_")[1].split(os.sep)[0])):
        with open(os.path.join(path, "summary.json")) as f:
            summary = json.load(f)
        start = summary["steady"]["from_s"]
        diff, n = 0.0, 0
        with open(os.path.join(path, "log.csv")) as f:
            for r in csv.DictReader(f):
                if float(r["t"]) >= start:
                    diff += float(r["mm_fz_FL"]) + float(r["mm_fz_HL"]) - float(r["mm_fz_FR"]) - float(r["mm_fz_HR"])
                    n += 1
        if summary["status"] == "fell":
            continue  # a map that tips the robot over before the window: listed with the falls
        rows.append((os.path.basename(os.path.dirname(path)), diff / max(n, 1),
                     summary["steady"]["mean_roll_deg"]))
    if not rows:
        return []
    lines = ["## Why the paper profile rolls", "",
             "In place with the map (paper profile): the mean left-minus-right applied vertical force "
             "(f_z,FL + f_z,HL - f_z,FR - f_z,HR) of the learned map, and the mean roll. The reward sees "
             "pitch only, so the left-right difference of 12 independent outputs is a random walk: "
             "its sign and size change from seed to seed, and the roll follows it.", "",
             "| seed | left - right f_z [N] | mean roll [deg] |", "|---|---|---|"]
    for seed, d, roll in rows:
        lines.append("| %s | %.1f | %.2f |" % (seed.replace("seed_", ""), d, roll))
    if len(rows) > 2:
        xs, ys = [r[1] for r in rows], [r[2] for r in rows]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
        sxx = sum((x - mx) ** 2 for x in xs)
        syy = sum((y - my) ** 2 for y in ys)
        if sxx > 0 and syy > 0:
            lines += ["", "Correlation over seeds: %.2f; roll per newton of difference: %.2f deg/N." % (
                sxy / math.sqrt(sxx * syy), sxy / sxx)]
    lines.append("")
    return lines


def slopes_section(root):
    """Never-ending learning from a fresh map on the slopes: the first pass against the later ones."""
    import csv
    runs = sorted(glob.glob(os.path.join(root, "seed_*", "slopes_fresh")))
    if not runs:
        return []
    first, later, falls = [], [], 0
    for path in runs:
        with open(os.path.join(path, "scenario.resolved.yaml")) as f:
            terrain = yaml.safe_load(f)["terrain"]
        run_in, length = terrain["run_in_m"], terrain["slope_length_m"]
        with open(os.path.join(path, "summary.json")) as f:
            falls += json.load(f)["status"] == "fell"
        passes = {}
        with open(os.path.join(path, "log.csv")) as f:
            for r in csv.DictReader(f):
                x = float(r["x"]) - run_in
                if x >= 0:
                    passes.setdefault(int(x // (2 * length)), []).append((float(r["pitch"]) * 180 / math.pi) ** 2)
        rms = [math.sqrt(sum(v) / len(v)) for k, v in sorted(passes.items()) if len(v) > 10]
        if rms:
            first.append(rms[0])
            later.extend(rms[1:])
    f, l = stats(first), stats(later)
    return ["## Slopes from a fresh map (never-ending learning from the first step)", "",
            "RMS pitch [deg] over the first pass (one climb and one descent) and over every later "
            "pass, mean +- std over seeds and passes; %d falls in %d runs." % (falls, len(runs)), "",
            "| first pass | later passes |", "|---|---|", "| %.2f +- %.2f | %.2f +- %.2f |" % (f[0], f[1], l[0], l[1]), ""]


def main(root, md_path):
    lines = ["# Results", "",
             "Generated by `scripts/reproduce.sh` (`scripts/aggregate.py`); do not edit by hand.",
             "Each cell is mean +- std over seeds of the run's steady-window figure. A run without a",
             "map is deterministic, so it runs once (seed 1); a run with a map runs for every seed.",
             "Pitch is positive nose-down; the reference is 0. Unless a section says otherwise, the",
             "profile is `tuned`.", ""]
    headline = {}
    for title, key in SETTINGS:
        lines += ["## " + title, "",
                  "| controller | seeds | mean pitch [deg] | per-seed abs(mean pitch) [deg] | RMS pitch [deg] | mean roll [deg] | mean forward speed [m/s] | falls |",
                  "|---|---|---|---|---|---|---|---|"]
        for ckey, cname in CONTROLLERS:
            runs = load(root, key + "_" + ckey)
            if not runs:
                continue
            pitch = stats([r["steady"]["mean_pitch_deg"] for r in runs])
            abs_pitch = stats([absval(r["steady"]["mean_pitch_deg"]) for r in runs])
            rms = stats([r["steady"]["rms_pitch_deg"] for r in runs])
            vx = stats([r["steady"]["mean_vx_mps"] for r in runs])
            roll = stats([r["steady"]["mean_roll_deg"] for r in runs])
            falls = sum(r["status"] == "fell" for r in runs)
            headline[(key, ckey)] = (abs_pitch[0], rms[0], vx[0], falls, len(runs), pitch[0])
            lines.append("| %s | %d | %.2f +- %.2f | %.2f +- %.2f | %.2f +- %.2f | %.2f +- %.2f | %.3f +- %.3f | %d |" % (
                cname, len(runs), pitch[0], pitch[1], abs_pitch[0], abs_pitch[1], rms[0], rms[1],
                roll[0], roll[1], vx[0], vx[1], falls))
        lines.append("")
    rates = [("10 kHz", "inplace_map"), ("500 Hz", "inplace_map_500hz"), ("100 Hz", "inplace_map_100hz")]
    if load(root, "inplace_map_100hz"):
        lines += ["## Deployment rate (in place, front legs x2, the same maps)", "",
                  "| map evaluated at | per-seed abs(mean pitch) [deg] | RMS pitch [deg] | falls |",
                  "|---|---|---|---|"]
        for label, run in rates:
            runs = load(root, run)
            a = stats([absval(r["steady"]["mean_pitch_deg"]) for r in runs])
            rms = stats([r["steady"]["rms_pitch_deg"] for r in runs])
            lines.append("| %s | %.2f +- %.2f | %.2f +- %.2f | %d |" % (
                label, a[0], a[1], rms[0], rms[1], sum(r["status"] == "fell" for r in runs)))
        lines.append("")
    learn = load(root, "learn")
    if learn:
        reward = stats([r["motor_map"]["mean_reward"] for r in learn])
        lines += ["## Learning in place (1000 epochs, 100 s)", "",
                  "Mean reward over the last 20 s of learning: %.2f +- %.2f over %d seeds (paper: about -0.5)." % (
                      reward[0], reward[1], len(learn)), ""]
    lines += ["## Against the targets", "", "| target | measured |", "|---|---|"]

    def cut(key):
        base, mm = headline.get((key, "mpc")), headline.get((key, "map"))
        if not base or not mm:
            return "n/a"
        return "%.2f -> %.2f deg (per-seed abs(mean)): %.0f%%" % (base[0], mm[0], 100.0 * (1.0 - mm[0] / base[0]))

    lines.append("| in place: |mean pitch| cut >= 90%% (paper 4.5 -> 0.1 deg) | %s |" % cut("inplace"))
    lines.append("| walking 1 m/s: cut >= 86%% (paper 5 -> 0.7 deg) | %s |" % cut("walk"))
    lines.append("| walking 0.5 m/s: cut >= 80%% | %s |" % cut("walk0.5"))
    lines.append("| walking 1.5 m/s: cut >= 80%% | %s |" % cut("walk1.5"))
    if ("walk", "mpc") in headline and ("walk", "map") in headline:
        v0, v1 = headline[("walk", "mpc")][2], headline[("walk", "map")][2]
        lines.append("| walking: forward speed changes < 5%% | %.3f -> %.3f m/s (%.1f%%) |" % (
            v0, v1, 100.0 * abs(v1 - v0) / abs(v0)))
    with_map = [r for name in ("inplace_map", "inplace_onoff", "inplace_map_100hz", "inplace_map_500hz",
                               "walk0.5_map", "walk_map", "walk_onoff", "walk1.5_map", "slopes_map",
                               "nominal_map", "learn", "learn_nominal") for r in load(root, name)]
    lines.append("| falls with the map (tuned profile, every run with it): 0 | %d of %d runs |" % (
        falls_of(with_map), len(with_map)))
    if ("slopes", "mpc") in headline and ("slopes", "map") in headline:
        lines.append("| slopes: RMS pitch with the map below without | %.2f vs %.2f deg |" % (
            headline[("slopes", "map")][1], headline[("slopes", "mpc")][1]))
    if ("nominal", "mpc") in headline and ("nominal", "map") in headline:
        lines.append("| no disturbance: mean pitch changes < 0.2 deg | %.2f -> %.2f deg |" % (
            headline[("nominal", "mpc")][5], headline[("nominal", "map")][5]))
    lines.append("")
    lines += comparison_section(root) + profile_section(root) + roll_section(root) + ablation_section(root) + slopes_section(root)
    plot_learning(root, os.path.join(os.path.dirname(md_path), "learning_seeds.png"))
    os.makedirs(os.path.dirname(md_path), exist_ok=True)
    # other scripts (load_grid.py, gain_sweep.py) own the blocks between their markers
    old = open(md_path).read() if os.path.exists(md_path) else ""
    for tag in re.findall(r"<!-- (\w+):begin -->", old):
        begin, end = f"<!-- {tag}:begin -->", f"<!-- {tag}:end -->"
        if end in old:
            lines += ["", old[old.index(begin):old.index(end) + len(end)]]
    with open(md_path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(md_path + ".tmp", md_path)
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
