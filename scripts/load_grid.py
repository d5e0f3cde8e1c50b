#!/usr/bin/env python3
"""Runs the load grid of experiments/loads/grid.yaml over seeds, in parallel over the cores,
and writes its tables into docs/RESULTS.md (between the load_grid markers).

usage: load_grid.py [--seeds N] [--jobs N] [--out DIR] [--results FILE]
The binary is build/bin/cheetah-mmc, or $CHEETAH_MMC_CLI.

A point whose summary.json exists is not run again, so an interrupted grid continues where
it stopped. A fall is a result (exit 1); any other failure stops the grid.
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LOADS = os.path.join(ROOT, "experiments", "loads")
CLI = os.environ.get("CHEETAH_MMC_CLI", os.path.join(ROOT, "build", "bin", "cheetah-mmc"))
BEGIN, END = "<!-- load_grid:begin -->", "<!-- load_grid:end -->"
SPEC_KEYS = {"base", "seeds", "cases", "settings", "methods", "step", "structures"}
# the tolerance of "never worse than MPC-WBIC alone", deg
WORSE_TOL_DEG = 0.1
# the full-attitude target: |mean pitch| and |mean roll| after settling, deg, per setting;
# a setting not named here has none
TARGET_DEG = {"in_place": 0.3, "walk_1mps": 0.5}


def fail(msg):
    print(f"load_grid: {msg}", file=sys.stderr)
    sys.exit(2)


METHOD_KEYS = {"set", "learns", "map"}
STEP_KEYS = {"scenario", "map_from", "set", "methods"}
STRUCTURE_KEYS = {"cases", "setting", "methods"}


def check_keys(path, field, node, allowed, required=()):
    if not isinstance(node, dict):
        fail(f"{path}: field '{field}' must be a map")
    unknown = set(node) - set(allowed)
    if unknown:
        fail(f"{path}: unknown field(s) {sorted(unknown)} in '{field}'; allowed: {sorted(allowed)}")
    missing = set(required) - set(node)
    if missing:
        fail(f"{path}: field '{field}' needs {sorted(missing)}")


def read_spec(path):
    try:
        with open(path) as f:
            spec = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        fail(f"{path}: {e}")
    check_keys(path, "<root>", spec, SPEC_KEYS, SPEC_KEYS)
    if not isinstance(spec["seeds"], int) or spec["seeds"] < 1:
        fail(f"{path}: field 'seeds' must be an integer >= 1")
    methods = {**spec["methods"], **(spec["step"] or {}).get("methods", {})}
    for name, m in methods.items():
        check_keys(path, f"methods.{name}", m, METHOD_KEYS, {"set", "learns"})
        if m.get("map", name) not in methods:
            fail(f"{path}: field 'methods.{name}.map' names no method")
    check_keys(path, "step", spec["step"], STEP_KEYS, STEP_KEYS - {"methods"})
    check_keys(path, "structures", spec["structures"], STRUCTURE_KEYS, STRUCTURE_KEYS)
    for case in spec["structures"]["cases"] + spec["step"]["map_from"][:1]:
        if case not in spec["cases"]:
            fail(f"{path}: '{case}' is not one of the cases {sorted(spec['cases'])}")
    for setting in [spec["structures"]["setting"], spec["step"]["map_from"][1]]:
        if setting not in spec["settings"]:
            fail(f"{path}: '{setting}' is not one of the settings {sorted(spec['settings'])}")
    return spec


def load_overrides(load):
    """The --set overrides of a case's load section."""
    out = []
    for key, value in load.items():
        out.append(f"load.{key}={json.dumps(value)}")
    return out


class Point:
    def __init__(self, out, scenario, sets, seed):
        self.out, self.scenario, self.sets, self.seed = out, scenario, sets, seed

    def done(self):
        return os.path.exists(os.path.join(self.out, "summary.json"))

    def run(self):
        os.makedirs(os.path.dirname(self.out), exist_ok=True)
        args = [CLI, "run", self.scenario, "--set", f"seed={self.seed}",
                "--set", f"motor_map.map.seed={self.seed}"]
        for s in self.sets:
            args += ["--set", s]
        args += ["--out", self.out]
        with open(self.out + ".stdout", "w") as log:
            rc = subprocess.call(args, stdout=log, stderr=subprocess.STDOUT)
        if rc not in (0, 1):
            raise RuntimeError(f"{' '.join(args)} exited {rc}; see {self.out}.stdout")


def grid_points(spec, out, seeds):
    """(the grid's points, the structure study's points, the load steps' points)."""
    base = os.path.join(LOADS, spec["base"])
    grid, structures, steps = [], [], []
    for case, load in spec["cases"].items():
        for setting, setting_sets in spec["settings"].items():
            for method, m in spec["methods"].items():
                for seed in (range(1, seeds + 1) if m["learns"] else [1]):
                    grid.append(Point(f"{out}/{case}/{setting}/{method}/seed_{seed}", base,
                                      load_overrides(load) + setting_sets + m["set"], seed))
    st = spec["structures"]
    for case in st["cases"]:
        for name, sets in st["methods"].items():
            for seed in range(1, seeds + 1):
                structures.append(Point(f"{out}/structures/{case}/{name}/seed_{seed}", base,
                                        load_overrides(spec["cases"][case]) +
                                        spec["settings"][st["setting"]] + sets, seed))
    step = spec["step"]
    scenario = os.path.join(LOADS, step["scenario"])
    map_case, map_setting = step["map_from"]
    for method, m in step_methods(spec).items():
        for seed in (range(1, seeds + 1) if m["learns"] else [1]):
            sets = list(m["set"])
            if m["learns"]:
                learned = f"{out}/{map_case}/{map_setting}/{m.get('map', method)}/seed_{seed}/map.bin"
                sets += step["set"] + [f"motor_map.load_file={learned}"]
            steps.append(Point(f"{out}/step/{method}/seed_{seed}", scenario, sets, seed))
    return grid, structures, steps


def step_methods(spec):
    return {**spec["methods"], **spec["step"].get("methods", {})}


def run_all(points, jobs):
    todo = [p for p in points if not p.done()]
    print(f"load_grid: {len(points) - len(todo)} of {len(points)} points done, running {len(todo)}",
          flush=True)
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        for i, _ in enumerate(pool.map(Point.run, todo), 1):
            if i % 20 == 0 or i == len(todo):
                print(f"load_grid: {i}/{len(todo)}", flush=True)


def summary(point):
    with open(os.path.join(point, "summary.json")) as f:
        return json.load(f)


def seeds_of(folder):
    return sorted(os.path.join(folder, d) for d in os.listdir(folder)
                  if d.startswith("seed_") and os.path.isdir(os.path.join(folder, d)))


def steady_abs(runs, key):
    """Per-seed |mean| of steady[key] over the runs that completed."""
    return [abs(s["steady"][key]) for s in runs if s["status"] == "completed"]


def fmt(values):
    if not values:
        return "fell"
    if len(values) == 1:
        return f"{values[0]:.2f}"
    return f"{statistics.mean(values):.2f} ± {statistics.stdev(values):.2f}"


def falls(runs):
    return sum(s["status"] != "completed" for s in runs)


def tables(spec, out):
    lines = [BEGIN, "", "## Load grid", "",
             "Generated by `python3 scripts/load_grid.py` from `experiments/loads/grid.yaml`. Each",
             "point: 2 s of MPC-WBIC alone, then 100 s of never-ending learning from a fresh map;",
             "steady |mean pitch| / |mean roll| over the last 20 s, deg, per seed, then mean ± sd",
             f"over seeds. *Worse* counts the seeds where the map's |mean| pitch or roll exceeds",
             f"MPC-WBIC alone's by more than {WORSE_TOL_DEG} deg.", ""]
    methods = [m for m in spec["methods"] if spec["methods"][m]["learns"]]
    for setting in spec["settings"]:
        lines += [f"### {setting}", "",
                  "| case | MPC-WBIC pitch / roll | " +
                  " | ".join(f"{m} pitch | {m} roll | {m} falls, worse" for m in methods) + " |",
                  "|---|---|" + "---|---|---|" * len(methods)]
        for case in spec["cases"]:
            mpc = [summary(p) for p in seeds_of(f"{out}/{case}/{setting}/mpc")]
            row = [case, f"{fmt(steady_abs(mpc, 'mean_pitch_deg'))} / {fmt(steady_abs(mpc, 'mean_roll_deg'))}"
                   if not falls(mpc) else "fell"]
            ref_p = steady_abs(mpc, "mean_pitch_deg")
            ref_r = steady_abs(mpc, "mean_roll_deg")
            for m in methods:
                runs = [summary(p) for p in seeds_of(f"{out}/{case}/{setting}/{m}")]
                p = steady_abs(runs, "mean_pitch_deg")
                r = steady_abs(runs, "mean_roll_deg")
                worse = "-"
                if ref_p:
                    worse = sum(a > ref_p[0] + WORSE_TOL_DEG or b > ref_r[0] + WORSE_TOL_DEG
                                for a, b in zip(p, r))
                row += [fmt(p), fmt(r), f"{falls(runs)}, {worse}"]
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")

    lines += targets_table(spec, out, methods)

    st = spec["structures"]
    n_seeds = len(seeds_of(f"{out}/structures/{st['cases'][0]}/{next(iter(st['methods']))}"))
    lines += ["### The attitude map's structure", "",
              f"{st['setting']}, {n_seeds} seeds: "
              "one map over (pitch, pitch rate, roll, roll rate) against a pitch map and a roll map "
              "whose forces add.", "",
              "| case | structure | pitch | roll | falls |", "|---|---|---|---|---|"]
    for case in st["cases"]:
        for name in st["methods"]:
            runs = [summary(p) for p in seeds_of(f"{out}/structures/{case}/{name}")]
            lines.append(f"| {case} | {name} | {fmt(steady_abs(runs, 'mean_pitch_deg'))} | "
                         f"{fmt(steady_abs(runs, 'mean_roll_deg'))} | {falls(runs)} |")
    lines.append("")

    step = spec["step"]
    lines += ["### Load steps while walking", "",
              f"`experiments/loads/{step['scenario']}`; each map starts from the one it learned on "
              f"`{step['map_from'][0]}` at `{step['map_from'][1]}` and keeps learning (never-ending). "
              "Peak |pitch| / |roll| after each event, deg; settle time: until both stay within "
              "0.5 deg for 2 s (median and worst over seeds; *never* = not within the run).", "",
              "| method | event | peak pitch | peak roll | settle median, s | settle worst, s | never settled | falls |",
              "|---|---|---|---|---|---|---|---|"]
    for m in step_methods(spec):
        all_runs = [summary(p) for p in seeds_of(f"{out}/step/{m}")]
        runs = [r for r in all_runs if r["status"] == "completed"]
        if not runs:
            lines.append(f"| {m} | - | - | - | - | - | - | {falls(all_runs)} |")
            continue
        events = runs[0].get("load_events", [])
        for k, e in enumerate(events):
            peaks_p = [r["load_events"][k]["peak_abs_pitch_deg"] for r in runs if "load_events" in r]
            peaks_r = [r["load_events"][k]["peak_abs_roll_deg"] for r in runs if "load_events" in r]
            settles = [r["load_events"][k]["settle_s"] for r in runs if "load_events" in r]
            done = [s for s in settles if s is not None]
            settled = (f"{statistics.median(done):.2f} | {max(done):.2f}" if done else "- | -")
            lines.append(f"| {m} | {e['t_s']:g} s | {fmt(peaks_p)} | {fmt(peaks_r)} | {settled} | "
                         f"{len(settles) - len(done)} of {len(settles)} | {falls(all_runs)} |")
    lines += ["", END]
    return "\n".join(lines)


def targets_table(spec, out, methods):
    """Per method, over the grid's settings with a target: the settings where every seed
    stays up within it on both axes, where the mean over the seeds that stay up is within
    it, and the falls."""
    counted = [s for s in spec["settings"] if s in TARGET_DEG]
    lines = ["### Against the targets", "",
             "Grid settings (case x " + " / ".join(counted) + ") within " +
             ", ".join(f"{TARGET_DEG[s]} deg {s}" for s in counted) +
             " on |mean pitch| and |mean roll|; falls over every grid run of the method.", "",
             "| method | every seed within | mean within | falls |", "|---|---|---|---|"]
    for m in methods:
        every = mean = settings = runs_total = fell = 0
        for case in spec["cases"]:
            for setting in counted:
                runs = [summary(p) for p in seeds_of(f"{out}/{case}/{setting}/{m}")]
                limit = TARGET_DEG[setting]
                p, r = steady_abs(runs, "mean_pitch_deg"), steady_abs(runs, "mean_roll_deg")
                down = falls(runs)
                settings += 1
                runs_total += len(runs)
                fell += down
                every += not down and all(v <= limit for v in p + r)
                mean += bool(p) and statistics.mean(p) <= limit and statistics.mean(r) <= limit
        lines.append(f"| {m} | {every} of {settings} | {mean} of {settings} | {fell} of {runs_total} |")
    return lines + [""]


def write_block(path, block, begin=BEGIN, end=END):
    """Replaces the block between begin and end in the file at path, or appends it."""
    text = open(path).read() if os.path.exists(path) else ""
    if begin in text and end in text:
        text = text[:text.index(begin)] + block + text[text.index(end) + len(end):]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=None, help="default: the spec's")
    ap.add_argument("--jobs", type=int, default=os.cpu_count())
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "load_grid"))
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "RESULTS.md"))
    ap.add_argument("--spec", default=os.path.join(LOADS, "grid.yaml"))
    a = ap.parse_args()
    spec = read_spec(a.spec)
    seeds = a.seeds or spec["seeds"]
    if seeds < 1:
        fail(f"--seeds {seeds}: must be at least 1")
    grid, structures, steps = grid_points(spec, a.out, seeds)
    run_all(grid + structures, a.jobs)
    run_all(steps, a.jobs)  # they start from the grid's maps
    block = tables(spec, a.out)
    write_block(a.results, block)
    print(block)


if __name__ == "__main__":
    main()
