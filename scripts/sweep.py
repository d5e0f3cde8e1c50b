#!/usr/bin/python3
"""Sweeps: scenarios over lists and grids of --set overrides and seeds, run on this machine
with GNU parallel or on a Slurm cluster as job arrays, then gathered into one CSV, Markdown
tables and plots. The spec's format is in docs/SWEEPS.md.

usage:
  sweep.py run SPEC.yaml [--engine local|slurm] [--out DIR] [--seeds N] [--jobs N]
                         [--wait] [--sbatch ARG]...
  sweep.py aggregate SPEC.yaml [--out DIR]
  sweep.py list SPEC.yaml [--out DIR] [--seeds N]
  sweep.py task SPEC.yaml INDEX [--out DIR] [--seeds N]     (what every job runs)

Bad specs exit 2 with the file, the field and what is allowed.
"""
import argparse
import csv
import fcntl
import io
import itertools
import json
import math
import os
import re
import shlex
import signal
import subprocess
import sys

import yaml

from evidence import number, stats  # noqa: E402  (this folder's scripts)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SEED_KEYS = ["seed", "motor_map.map.seed"]
TIMING = ("wall_time_s", "real_time_factor")  # differ between runs of the same point
# {point:NAME} or {point:NAME@axis=label,...}: NAME's folder for this task's seed and grid
# combination, with the named axes set to those labels
REF = re.compile(r"\{point:([A-Za-z0-9_.-]+)(?:@([^}]*))?\}")
PLOT_KEYS = {"metric", "metrics", "x", "hue", "file", "title", "ylabel", "absolute", "points", "cut_from"}


class SpecError(Exception):
    pass


# --- the spec -------------------------------------------------------------------------------

def _fail(path, field, message):
    raise SpecError(f"{path}: field '{field}' {message}")


def _check_keys(path, where, node, allowed):
    if not isinstance(node, dict):
        _fail(path, where or "(top)", "must be a map")
    for key in node:
        if key not in allowed:
            known = ", ".join(sorted(allowed))
            _fail(path, f"{where}.{key}" if where else key, f"is not a known key (known keys here: {known})")


def _overrides(path, field, value):
    """A list of KEY=VALUE strings; nested lists (YAML aliases of shared lists) flatten."""
    if value is None:
        return []
    if not isinstance(value, list):
        _fail(path, field, "must be a list of KEY=VALUE overrides")
    out = []
    for i, item in enumerate(value):
        if isinstance(item, list):
            out += _overrides(path, f"{field}[{i}]", item)
        elif isinstance(item, str) and "=" in item:
            out.append(item)
        else:
            _fail(path, f"{field}[{i}]", f"is {item!r}: an override is KEY=VALUE")
    return out


def _seeds(path, field, value):
    if isinstance(value, int) and not isinstance(value, bool) and value >= 1:
        return list(range(1, value + 1))
    if isinstance(value, list) and value and all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in value):
        return list(value)
    _fail(path, field, "must be a count N >= 1 (seeds 1..N) or a non-empty list of seeds >= 0")


def _name(path, field, value):
    if not isinstance(value, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", value):
        _fail(path, field, f"is {value!r}: a name of letters, digits, '_', '.', '-'")
    return value


def _text(value):
    """A grid value as an override writes it: YAML's true, 2, [1, 2]."""
    return value if isinstance(value, str) else json.dumps(value)


def _label(value):
    return re.sub(r"[^A-Za-z0-9_.-]+", "", _text(value).replace(",", "_"))


def _point_grid(path, field, value, axes):
    """The grid axes and values a point is crossed with: all of them (true), none (false),
    or a map of axis -> the values kept (a named variant's value is its label)."""
    every = {key: [v["value"] for _, v in variants] for key, variants in axes}
    if value is True:
        return every
    if value is False:
        return {}
    if not isinstance(value, dict):
        _fail(path, field, "must be true, false or a map of grid axes to the labels kept")
    for key, labels in value.items():
        if key not in every:
            _fail(path, f"{field}.{key}", f"names no grid axis (axes: {', '.join(every) or 'none'})")
        if not isinstance(labels, list) or not labels:
            _fail(path, f"{field}.{key}", "must be a non-empty list of the axis's values")
        for label in labels:
            if _text(label) not in every[key]:
                _fail(path, f"{field}.{key}", f"holds {label!r}, which is no value of the axis "
                      f"({', '.join(every[key])})")
    return {key: ([_text(v) for v in value[key]] if key in value else every[key]) for key in every}


def load_spec(path, seeds=None):
    """The spec as tasks: one per (point, grid combination, seed), in stage order."""
    try:
        with open(path) as f:
            spec = yaml.safe_load(f)
    except OSError as e:
        raise SpecError(f"{path}: cannot read ({e.strerror})")
    except yaml.YAMLError as e:
        raise SpecError(f"{path}: not valid YAML ({e})")
    _check_keys(path, "", spec, {"name", "description", "defs", "scenario", "set", "seeds", "seed_keys",
                                 "layout", "grid", "points", "table", "table_absolute", "plots"})
    here = os.path.dirname(os.path.abspath(path))
    name = _name(path, "name", spec.get("name"))
    base_set = _overrides(path, "set", spec.get("set"))
    all_seeds = list(range(1, seeds + 1)) if seeds else _seeds(path, "seeds", spec.get("seeds", 1))
    seed_keys = spec.get("seed_keys", SEED_KEYS)
    if not isinstance(seed_keys, list) or not all(isinstance(k, str) for k in seed_keys):
        _fail(path, "seed_keys", "must be a list of scenario keys")
    layout = spec.get("layout", "{point}/seed_{seed}")
    if not isinstance(layout, str) or "{point}" not in layout or "{seed}" not in layout:
        _fail(path, "layout", "must be a folder pattern holding {point} and {seed}")

    # the grid: each axis is KEY: [values] (KEY=value overrides) or LABEL: {name: overrides}
    axes = []
    grid = spec.get("grid") or {}
    if not isinstance(grid, dict):
        _fail(path, "grid", "must be a map of axes")
    for key, values in grid.items():
        field = f"grid.{key}"
        if isinstance(values, list) and values:
            short = key.split(".")[-1]
            axes.append((key, [(f"{short}={_label(v)}", {"set": [f"{key}={_text(v)}"], "points": {}, "value": _text(v)})
                               for v in values]))
        elif isinstance(values, dict) and values:
            variants = []
            for label, v in values.items():
                _name(path, f"{field}.{label}", label)
                if isinstance(v, dict):
                    _check_keys(path, f"{field}.{label}", v, {"set", "points"})
                    extra = v.get("points") or {}
                    if not isinstance(extra, dict):
                        _fail(path, f"{field}.{label}.points", "must map point names to overrides")
                    variants.append((label, {"set": _overrides(path, f"{field}.{label}.set", v.get("set")),
                                             "points": {p: _overrides(path, f"{field}.{label}.points.{p}", o)
                                                        for p, o in extra.items()},
                                             "value": label}))
                else:
                    variants.append((label, {"set": _overrides(path, f"{field}.{label}", v), "points": {},
                                             "value": label}))
            axes.append((key, variants))
        else:
            _fail(path, field, "must be a non-empty list of values or a map of named override lists")

    points = spec.get("points")
    unnamed = points is None  # a grid alone: its points are named by their values
    if unnamed:
        points = [{"name": "run"}]
    if not isinstance(points, list) or not points:
        _fail(path, "points", "must be a non-empty list")
    parsed = []
    for i, p in enumerate(points):
        field = f"points[{i}]"
        _check_keys(path, field, p, {"name", "scenario", "set", "seeds", "grid"})
        pname = _name(path, f"{field}.name", p.get("name"))
        scenario = p.get("scenario", spec.get("scenario"))
        if not isinstance(scenario, str):
            _fail(path, f"{field}.scenario", "must be given (here or at the top): a scenario file")
        scenario = os.path.normpath(os.path.join(here, scenario))
        if not os.path.isfile(scenario):
            _fail(path, f"{field}.scenario", f"names {scenario}: no such file")
        pseeds = _seeds(path, f"{field}.seeds", p["seeds"]) if "seeds" in p else all_seeds
        parsed.append({"name": pname, "scenario": scenario,
                       "set": _overrides(path, f"{field}.set", p.get("set")),
                       "seeds": [s for s in pseeds if s in all_seeds] if seeds else pseeds,
                       "grid": _point_grid(path, f"{field}.grid", p.get("grid", True), axes)})
    names = [p["name"] for p in parsed]
    for n in set(names):
        if names.count(n) > 1:
            _fail(path, "points", f"names '{n}' twice")
    for key, variants in axes:
        for label, v in variants:
            for p in v["points"]:
                if p not in names:
                    _fail(path, f"grid.{key}.{label}.points.{p}", f"names no point (points: {', '.join(names)})")

    # stages: a point runs after the points whose folders its overrides name
    stage = {}

    def stage_of(p, trail=()):
        if p["name"] in trail:
            _fail(path, "points", "reference each other in a cycle: " + " -> ".join(trail + (p["name"],)))
        if p["name"] not in stage:
            refs = {r for o in p["set"] for r, _ in REF.findall(o)}
            for axis_variants in axes:
                for _, v in axis_variants[1]:
                    refs |= {r for o in v["points"].get(p["name"], []) for r, _ in REF.findall(o)}
            for r in refs:
                if r not in names:
                    _fail(path, f"points.{p['name']}.set", f"refers to {{point:{r}}}, which is no point")
            stage[p["name"]] = 1 + max([stage_of(parsed[names.index(r)], trail + (p["name"],)) for r in refs],
                                       default=-1)
        return stage[p["name"]]

    for p in parsed:
        stage_of(p)

    tasks = []
    for p in sorted(parsed, key=lambda p: stage[p["name"]]):
        point_axes = [(key, [(label, v) for label, v in variants if v["value"] in p["grid"][key]])
                      for key, variants in axes if key in p["grid"]]
        combos = list(itertools.product(*[variants for _, variants in point_axes])) if point_axes else [()]
        for combo in combos:
            labels = {key: label for (key, _), (label, _) in zip(point_axes, combo)}
            point = "_".join(([] if unnamed else [p["name"]]) + list(labels.values())) or p["name"]
            # a layout naming an axis places the combination itself; otherwise its label does
            in_layout = any("{" + key + "}" in layout for key in labels)
            for seed in p["seeds"]:
                fmt = dict(labels, point=p["name"] if in_layout else point, seed=seed)
                try:
                    folder = layout.format(**fmt)
                except (KeyError, AttributeError, IndexError, ValueError) as e:
                    _fail(path, "layout", f"cannot be filled ({e!r}): it may name {{point}}, {{seed}} and grid axes")
                # the spec's, the grid's, the point's, then the grid's for this point alone
                overrides = list(base_set)
                for _, v in combo:
                    overrides += v["set"]
                overrides += p["set"]
                for _, v in combo:
                    overrides += v["points"].get(p["name"], [])
                tasks.append({"index": len(tasks), "stage": stage[p["name"]], "point": point, "base": p["name"],
                              "seed": seed, "scenario": p["scenario"], "overrides": overrides,
                              "dir": folder,
                              "grid": {key: v["value"] for (key, _), (_, v) in zip(point_axes, combo)}})

    folders = {}
    for t in tasks:
        if t["dir"] in folders:
            _fail(path, "layout", f"gives {t['point']} and {folders[t['dir']]} the same folder {t['dir']}: "
                  "name every grid axis in it, or none")
        folders[t["dir"]] = t["point"]
    table = spec.get("table")
    if table is not None and not (isinstance(table, list) and all(isinstance(m, str) for m in table)):
        _fail(path, "table", "must be a list of summary values, e.g. [steady.mean_pitch_deg]")
    table_absolute = spec.get("table_absolute", False)
    if not isinstance(table_absolute, bool):
        _fail(path, "table_absolute", "must be true or false")
    plots = spec.get("plots") or []
    if not isinstance(plots, list):
        _fail(path, "plots", "must be a list of plots")
    for i, plot in enumerate(plots):
        _check_keys(path, f"plots[{i}]", plot, PLOT_KEYS)

    # {point:NAME} is NAME's folder for the same seed and grid combination; @axis=label
    # names a combination's axes, which is how a point outside a grid refers into it
    by_key = {(t["base"], t["seed"], json.dumps(t["grid"], sort_keys=True)): t for t in tasks}
    point_of = {p["name"]: p for p in parsed}
    for t in tasks:
        def folder(m, t=t):
            name, at = m.group(1), m.group(2)
            want = {}
            for item in (at.split(",") if at else []):
                key, sep, label = item.partition("=")
                if not sep or key not in point_of[name]["grid"]:
                    _fail(path, f"points.{t['base']}.set", f"refers to {m.group(0)}: '{item}' names no grid axis "
                          f"of {name} (its axes: {', '.join(point_of[name]['grid']) or 'none'})")
                want[key] = label
            grid = {}
            for key in point_of[name]["grid"]:
                if key not in want and key not in t["grid"]:
                    _fail(path, f"points.{t['base']}.set", f"refers to {m.group(0)}, which must name {name}'s "
                          f"axis '{key}' (@{key}=LABEL)")
                grid[key] = want.get(key, t["grid"].get(key))
            ref = by_key.get((name, t["seed"], json.dumps(grid, sort_keys=True)))
            if ref is None:
                _fail(path, f"points.{t['base']}.set", f"refers to {m.group(0)}, which has no seed {t['seed']} "
                      f"at {grid or 'its point'}")
            return "{out}/" + ref["dir"]
        t["overrides"] = [REF.sub(folder, o) for o in t["overrides"]]
    return {"path": os.path.abspath(path), "name": name, "tasks": tasks, "seed_keys": seed_keys,
            "axes": [key for key, _ in axes], "table": table, "table_absolute": table_absolute,
            "plots": plots}


# --- running one task -------------------------------------------------------------------------

def cli():
    return os.environ.get("CHEETAH_MMC_CLI") or os.path.join(ROOT, "build", "bin", "cheetah-mmc")


def status(folder):
    """The run's summary status, or None: no summary, or a run stopped by a signal."""
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            st = json.load(f).get("status")
    except (OSError, ValueError):
        return None
    return None if st == "interrupted" else st


def task_args(spec, out, t):
    """The scenario and the overrides of task t's run."""
    args = [t["scenario"]]
    for key in spec["seed_keys"]:
        args += ["--set", f"{key}={t['seed']}"]
    for o in t["overrides"]:
        args += ["--set", o.replace("{out}", out).replace("{seed}", str(t["seed"]))]
    return args


def run_task(spec, out, index):
    """Runs one task's scenario; one whose run was stopped (a Ctrl-C, a cluster's time
    limit) continues from its checkpoint. FOLDER.task records what it runs.

    The run holds FOLDER.lock for as long as it lives, and a task starts only once it has
    the lock: a run whose task was killed (GNU parallel kills a task that outlives a
    Ctrl-C by 375 ms) may still be writing its checkpoint, and a rerun waits for it rather
    than write into the same folder."""
    t = spec["tasks"][index]
    folder = os.path.join(out, t["dir"])
    os.makedirs(os.path.dirname(folder), exist_ok=True)
    lock = os.open(folder + ".lock", os.O_CREAT | os.O_RDWR, 0o644)
    fcntl.flock(lock, fcntl.LOCK_EX)
    args = [cli(), "run", "--quiet"]
    task = task_args(spec, out, t)
    if os.path.isfile(os.path.join(folder, "checkpoint.bin")) and holds(folder, task):
        args += ["--resume", folder]
    else:
        write_atomically(folder + ".task", json.dumps(task) + "\n")
        args += task[:1] + ["--out", folder] + task[1:]
    # a Ctrl-C or a scheduler's SIGTERM reaches the run too, which then saves its
    # checkpoint and ends: wait for it rather than leave it behind
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, signal.SIG_IGN)
    with open(folder + ".stdout", "w") as log:
        child = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, pass_fds=(lock,),
                                 preexec_fn=lambda: [signal.signal(s, signal.SIG_DFL)
                                                     for s in (signal.SIGINT, signal.SIGTERM)])
        rc = child.wait()
    # a fall or a divergence is a result (exit 1 with a summary); anything else is not
    ok = rc in (0, 1) and status(folder) is not None
    print(f"{t['dir']}: exit {rc}" + ("" if ok else f" (see {folder}.stdout)"))
    return 0 if ok else (rc or 1)


def recorded(folder):
    """The scenario and overrides FOLDER.task says the folder's run had; None if unknown."""
    try:
        with open(folder + ".task") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def holds(folder, task):
    """The folder's run is of `task` (task_args) as the spec now states it; a folder with no
    record, from before records were kept, counts as the task's."""
    return recorded(folder) in (None, task)


def done(spec, out, t):
    """The task's folder holds a finished run of the task."""
    folder = os.path.join(out, t["dir"])
    return status(folder) is not None and holds(folder, task_args(spec, out, t))


# --- engines ---------------------------------------------------------------------------------

def meta_dir(spec, out):
    d = os.path.join(out, "_sweep", spec["name"])
    os.makedirs(d, exist_ok=True)
    return d


def task_command(spec, out, seeds, index):
    cmd = [sys.executable, os.path.abspath(__file__), "task", spec["path"], index, "--out", out]
    return cmd + (["--seeds", str(seeds)] if seeds else [])


def stages(spec):
    out = {}
    for t in spec["tasks"]:
        out.setdefault(t["stage"], []).append(t)
    return [out[k] for k in sorted(out)]


def run_local(spec, out, jobs, seeds):
    """GNU parallel, one stage after the other, with a joblog per stage. As on Slurm, a task
    whose folder holds a summary is not run again: a rerun retries the failed and the new
    tasks, also after the spec gained points (a joblog's sequence numbers would shift)."""
    meta = meta_dir(spec, out)
    failed = 0
    for k, tasks in enumerate(stages(spec)):
        tasks = [t for t in tasks if not done(spec, out, t)]
        if not tasks:
            continue
        cmd = ["parallel", "--will-cite", "--joblog", os.path.join(meta, f"joblog.stage{k}"),
               "--halt", "never"]
        if jobs:
            cmd += ["--jobs", str(jobs)]
        if sys.stderr.isatty():
            cmd.append("--bar")
        cmd += task_command(spec, out, seeds, "{}") + [":::"] + [str(t["index"]) for t in tasks]
        rc = subprocess.call(cmd, stdout=subprocess.DEVNULL if sys.stderr.isatty() else None)
        if rc:
            failed += rc  # parallel's exit code: the number of tasks that failed
    return failed


def array_ranges(indices):
    """0,1,2,5 -> '0-2,5'"""
    parts, start = [], None
    for i, x in enumerate(indices):
        if start is None:
            start = x
        if i + 1 == len(indices) or indices[i + 1] != x + 1:
            parts.append(f"{start}-{x}" if x > start else f"{x}")
            start = None
    return ",".join(parts)


def run_slurm(spec, out, wait, sbatch_args, seeds):
    """One job array per stage (its task ids are the tasks' indices), each after the one
    before; tasks whose summary.json exists are not submitted again. Without --wait, an
    aggregation job follows the last stage."""
    meta = meta_dir(spec, out)
    logs = os.path.join(meta, "slurm")
    os.makedirs(logs, exist_ok=True)
    job = None
    todo = [[t for t in tasks if not done(spec, out, t)] for tasks in stages(spec)]
    todo = [tasks for tasks in todo if tasks]
    for k, tasks in enumerate(todo):
        wrap = " ".join(shlex.quote(a) for a in task_command(spec, out, seeds, "INDEX"))
        wrap = wrap.replace(" INDEX ", " $SLURM_ARRAY_TASK_ID ")
        cmd = ["sbatch", "--parsable", "--job-name", f"{spec['name']}-{k}", "--array",
               array_ranges([t["index"] for t in tasks]), "--output", os.path.join(logs, "%A_%a.out"),
               "--cpus-per-task", "1"] + sbatch_args
        if job:
            cmd += ["--dependency", f"afterany:{job}"]
        last = k + 1 == len(todo)
        if wait and last:
            cmd.append("--wait")
        cmd += ["--wrap", wrap]
        result = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)
        if result.returncode and not (wait and last):
            sys.exit(f"sweep: sbatch failed ({result.returncode})")
        job = result.stdout.strip().split(";")[0] or job
        print(f"stage {k}: {len(tasks)} tasks, job array {job}", file=sys.stderr)
    if job and not wait:
        agg = [sys.executable, os.path.abspath(__file__), "aggregate", spec["path"], "--out", out]
        cmd = ["sbatch", "--parsable", "--job-name", f"{spec['name']}-aggregate", "--dependency",
               f"afterany:{job}", "--output", os.path.join(logs, "aggregate_%j.out")] + sbatch_args + \
              ["--wrap", " ".join(shlex.quote(a) for a in agg + (["--seeds", str(seeds)] if seeds else []))]
        print("aggregation: job " + subprocess.check_output(cmd, text=True).strip(), file=sys.stderr)
        return 0
    return sum(0 if done(spec, out, t) else 1 for t in spec["tasks"])


# --- aggregation -----------------------------------------------------------------------------

def flatten(node, prefix=""):
    if isinstance(node, dict):
        items = node.items()
    elif isinstance(node, list) and any(isinstance(x, (dict, list)) for x in node):
        items = enumerate(node)
    else:
        return {prefix: json.dumps(node) if isinstance(node, list) else node}
    out = {}
    for k, v in items:
        if prefix == "" and k in TIMING:
            continue
        out.update(flatten(v, f"{prefix}.{k}" if prefix else str(k)))
    return out


def rows_of(spec, out):
    rows = []
    for t in spec["tasks"]:
        row = {"point": t["point"], "name": t["base"], "seed": t["seed"]}
        row.update({f"grid.{k}": v for k, v in t["grid"].items()})
        summary = os.path.join(out, t["dir"], "summary.json")
        if os.path.isfile(summary):
            with open(summary) as f:
                row.update(flatten(json.load(f)))
        else:
            row["status"] = "missing"
        rows.append(row)
    return rows


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def stats_of(values, absolute):
    """stats of the values, or of their magnitudes."""
    return stats([abs(v) if absolute and number(v) else v for v in values])


def aggregate(spec, out):
    rows = rows_of(spec, out)
    columns = []
    for r in rows:
        columns += [c for c in r if c not in columns]
    buf = io.StringIO()
    writer = csv.DictWriter(buf, columns, lineterminator="\n")
    writer.writeheader()
    for r in rows:
        writer.writerow({c: ("" if r.get(c) is None else r.get(c)) for c in columns})
    meta = meta_dir(spec, out)
    write_atomically(os.path.join(meta, "results.csv"), buf.getvalue())

    metrics = spec["table"] or ["steady.mean_pitch_deg", "steady.mean_roll_deg", "steady.rms_pitch_deg"]
    absolute = spec["table_absolute"]
    what = "of each seed's |value|" if absolute else "over seeds"
    lines = [f"# {spec['name']}", "", f"Mean and standard deviation {what}; falls counted.", "",
             "| point | seeds | falls | " + " | ".join(metrics) + " |",
             "|---|---|---|" + "---|" * len(metrics)]
    for point in dict.fromkeys(r["point"] for r in rows):
        group = [r for r in rows if r["point"] == point]
        cells = []
        for m in metrics:
            mean, sd = stats_of([r.get(m) for r in group], absolute)
            cells.append("n/a" if math.isnan(mean) else f"{mean:.3f} ± {sd:.3f}" if len(group) > 1 else f"{mean:.3f}")
        falls = sum(r.get("status") == "fell" for r in group)
        missing = sum(r.get("status") == "missing" for r in group)
        lines.append(f"| {point} | {len(group) - missing} | {falls} | " + " | ".join(cells) + " |")
    write_atomically(os.path.join(meta, "results.md"), "\n".join(lines) + "\n")
    for i, plot in enumerate(spec["plots"]):
        draw(spec, plot, i, rows, meta)
    return rows


def cuts(rows, base, metrics, path, field):
    """Each row's metrics as the percentage by which their magnitude is below the mean
    magnitude of point `base` in the same grid combination: 100 (1 - |m| / |m_base|)."""
    grid = lambda r: tuple(sorted((k, v) for k, v in r.items() if k.startswith("grid.")))
    ref = {}
    for r in rows:
        if r["name"] == base:
            for m in metrics:
                ref.setdefault((grid(r), m), []).append(abs(r[m]) if number(r.get(m)) else None)
    if not ref:
        _fail(path, f"{field}.cut_from", f"names '{base}', which has no results")
    out = []
    for r in rows:
        if r["name"] == base:
            continue
        r = dict(r)
        for m in metrics:
            b = stats(ref.get((grid(r), m), []))[0]
            r[m] = 100.0 * (1.0 - abs(r[m]) / b) if number(r.get(m)) and number(b) and b > 0 else None
        out.append(r)
    return out


def draw(spec, plot, i, rows, meta):
    """Bars of a metric's mean over seeds with its standard deviation as error bars, per x
    group (a grid axis, or `point`: the point's name), coloured by `hue` (another) or, with
    `metrics`, by metric; `points` keeps only the rows of those points; `cut_from` plots
    the cut from that point instead of the metric (see cuts)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path, field = spec["path"], f"plots[{i}]"
    metrics = plot.get("metrics") or [plot.get("metric")]
    if not all(isinstance(m, str) for m in metrics):
        _fail(path, f"{field}.metric", "must name a summary value, e.g. steady.mean_pitch_deg (or `metrics` a list)")
    if plot.get("cut_from"):
        rows = cuts(rows, plot["cut_from"], metrics, path, field)
    if plot.get("points"):  # only these points' rows
        rows = [r for r in rows if r["name"] in plot["points"]]
    groups = ["point"] + spec["axes"]

    def group_of(r, key):
        if key not in groups:
            _fail(path, field, f"groups by '{key}'; allowed: {', '.join(groups)}")
        return r["name"] if key == "point" else str(r[f"grid.{key}"])

    x_key, hue_key = plot.get("x", "point"), plot.get("hue")
    if hue_key and len(metrics) > 1:
        _fail(path, field, "takes `hue` or several `metrics`, not both")
    xs = list(dict.fromkeys(group_of(r, x_key) for r in rows))
    hues = list(dict.fromkeys(group_of(r, hue_key) for r in rows)) if hue_key else metrics
    width = 0.8 / len(hues)
    fig, ax = plt.subplots(figsize=(max(5.0, 0.5 * len(xs) * len(hues) + 2), 3.6))
    for h, hue in enumerate(hues):
        metric = metrics[0] if hue_key else hue
        means, sds = [], []
        for x in xs:
            vals = [r.get(metric) for r in rows
                    if group_of(r, x_key) == x and (not hue_key or group_of(r, hue_key) == hue)]
            mean, sd = stats_of(vals, plot.get("absolute"))
            means.append(mean)
            sds.append(0.0 if math.isnan(sd) else sd)
        pos = [j + (h - (len(hues) - 1) / 2) * width for j in range(len(xs))]
        ax.bar(pos, means, width, yerr=sds, capsize=3, label=hue if len(hues) > 1 else None)
    long = max(map(len, xs)) > 6
    ax.set_xticks(range(len(xs)))
    ax.set_xticklabels(xs, rotation=25 if long else 0, ha="right" if long else "center")
    ax.set_ylabel(plot.get("ylabel", metrics[0]))
    ax.set_title(plot.get("title", f"{spec['name']}: {', '.join(metrics)}"), fontsize=10)
    if len(hues) > 1:
        ax.legend(title=hue_key, fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    name = plot.get("file", f"plot_{i}.png")
    tmp = os.path.join(meta, name + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, os.path.join(meta, name))
    plt.close(fig)


# --- the command line --------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("command", choices=["run", "aggregate", "list", "task"])
    parser.add_argument("spec")
    parser.add_argument("index", nargs="?", type=int, help="task: the task's index")
    parser.add_argument("--out", help="output folder (default: out/sweeps/<name>)")
    parser.add_argument("--seeds", type=int, help="seeds 1..N instead of the spec's")
    parser.add_argument("--engine", choices=["local", "slurm"], default="local")
    parser.add_argument("--jobs", type=int, help="local: parallel tasks (default: one per core)")
    parser.add_argument("--wait", action="store_true", help="slurm: wait for the arrays, then aggregate here")
    parser.add_argument("--sbatch", action="append", default=[], metavar="ARG",
                        help="slurm: an extra sbatch argument, e.g. --sbatch=--partition=long")
    a = parser.parse_args()
    try:
        spec = load_spec(a.spec, a.seeds)
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    out = os.path.abspath(a.out or os.path.join("out", "sweeps", spec["name"]))
    try:
        if a.command == "list":
            for t in spec["tasks"]:
                print(f"{t['index']}\tstage {t['stage']}\t{t['dir']}\t{'done' if done(spec, out, t) else 'todo'}")
            return 0
        if a.command == "task":
            if a.index is None or not 0 <= a.index < len(spec["tasks"]):
                print(f"error: task: INDEX must be in [0, {len(spec['tasks']) - 1}]", file=sys.stderr)
                return 2
            return run_task(spec, out, a.index)
        if a.command == "run":
            os.makedirs(out, exist_ok=True)
            if a.engine == "local":
                failed = run_local(spec, out, a.jobs, a.seeds)
            else:
                failed = run_slurm(spec, out, a.wait, a.sbatch, a.seeds)
                if not a.wait:
                    return 0
        rows = aggregate(spec, out)
        bad = sum(r.get("status") == "missing" for r in rows)
        print(f"{len(rows) - bad} of {len(rows)} tasks have results; tables in "
              f"{os.path.join(out, '_sweep', spec['name'])}", file=sys.stderr)
        return 1 if bad or (a.command == "run" and failed) else 0
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
