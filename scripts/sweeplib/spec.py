"""A sweep's spec, loaded and checked: its points crossed with its grid and seeds as tasks,
in stage order, and its tables and plots. The format is in docs/SWEEPS.md; a bad spec
raises SpecError naming the file and the field."""
import dataclasses
import itertools
import json
import os
import re

import yaml

from sweeplib import tables as declared

SEED_KEYS = ["seed", "motor_map.map.seed"]
# {point:NAME} or {point:NAME@axis=label,...}: NAME's folder for this task's seed and grid
# combination, with the named axes set to those labels
REF = re.compile(r"\{point:([A-Za-z0-9_.-]+)(?:@([^}]*))?\}")
PLOT_KEYS = {"metric", "metrics", "x", "hue", "file", "title", "ylabel", "absolute", "points", "cut_from"}


@dataclasses.dataclass(frozen=True)
class Task:
    """One run: a point at one grid combination and seed."""
    index: int
    stage: int       # it runs after every task of the stages before
    point: str       # the point's name with its grid labels
    base: str        # the point's name as the spec gives it
    seed: int
    scenario: str    # an absolute path
    overrides: list  # KEY=VALUE, with {out} for the sweep's folder
    dir: str         # its folder under the sweep's
    grid: dict       # axis -> value


@dataclasses.dataclass(frozen=True)
class Spec:
    path: str
    name: str
    tasks: list
    seed_keys: list
    axes: list            # the grid's axes, in the spec's order
    table: list           # results.md's metrics, or None for the defaults
    table_absolute: bool
    plots: list
    tables: list          # the declared tables (sweeplib/tables.py)


class SpecError(Exception):
    pass


def fail(path, field, message):
    """Raises the SpecError of `field` of the spec at `path`."""
    raise SpecError(f"{path}: field '{field}' {message}")


def _check_keys(path, where, node, allowed):
    if not isinstance(node, dict):
        fail(path, where or "(top)", "must be a map")
    for key in node:
        if key not in allowed:
            known = ", ".join(sorted(allowed))
            fail(path, f"{where}.{key}" if where else key, f"is not a known key (known keys here: {known})")


def _overrides(path, field, value):
    """A list of KEY=VALUE strings; nested lists (YAML aliases of shared lists) flatten."""
    if value is None:
        return []
    if not isinstance(value, list):
        fail(path, field, "must be a list of KEY=VALUE overrides")
    out = []
    for i, item in enumerate(value):
        if isinstance(item, list):
            out += _overrides(path, f"{field}[{i}]", item)
        elif isinstance(item, str) and "=" in item:
            out.append(item)
        else:
            fail(path, f"{field}[{i}]", f"is {item!r}: an override is KEY=VALUE")
    return out


def _seeds(path, field, value):
    if isinstance(value, int) and not isinstance(value, bool) and value >= 1:
        return list(range(1, value + 1))
    if isinstance(value, list) and value and all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in value):
        return list(value)
    fail(path, field, "must be a count N >= 1 (seeds 1..N) or a non-empty list of seeds >= 0")


def _name(path, field, value):
    if not isinstance(value, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", value):
        fail(path, field, f"is {value!r}: a name of letters, digits, '_', '.', '-'")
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
        fail(path, field, "must be true, false or a map of grid axes to the labels kept")
    for key, labels in value.items():
        if key not in every:
            fail(path, f"{field}.{key}", f"names no grid axis (axes: {', '.join(every) or 'none'})")
        if not isinstance(labels, list) or not labels:
            fail(path, f"{field}.{key}", "must be a non-empty list of the axis's values")
        for label in labels:
            if _text(label) not in every[key]:
                fail(path, f"{field}.{key}", f"holds {label!r}, which is no value of the axis "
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
                                 "layout", "grid", "points", "table", "table_absolute", "plots", "tables"})
    here = os.path.dirname(os.path.abspath(path))
    name = _name(path, "name", spec.get("name"))
    base_set = _overrides(path, "set", spec.get("set"))
    all_seeds = list(range(1, seeds + 1)) if seeds else _seeds(path, "seeds", spec.get("seeds", 1))
    seed_keys = spec.get("seed_keys", SEED_KEYS)
    if not isinstance(seed_keys, list) or not all(isinstance(k, str) for k in seed_keys):
        fail(path, "seed_keys", "must be a list of scenario keys")
    layout = spec.get("layout", "{point}/seed_{seed}")
    if not isinstance(layout, str) or "{point}" not in layout or "{seed}" not in layout:
        fail(path, "layout", "must be a folder pattern holding {point} and {seed}")

    # the grid: each axis is KEY: [values] (KEY=value overrides) or LABEL: {name: overrides}
    axes = []
    grid = spec.get("grid") or {}
    if not isinstance(grid, dict):
        fail(path, "grid", "must be a map of axes")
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
                        fail(path, f"{field}.{label}.points", "must map point names to overrides")
                    variants.append((label, {"set": _overrides(path, f"{field}.{label}.set", v.get("set")),
                                             "points": {p: _overrides(path, f"{field}.{label}.points.{p}", o)
                                                        for p, o in extra.items()},
                                             "value": label}))
                else:
                    variants.append((label, {"set": _overrides(path, f"{field}.{label}", v), "points": {},
                                             "value": label}))
            axes.append((key, variants))
        else:
            fail(path, field, "must be a non-empty list of values or a map of named override lists")

    points = spec.get("points")
    unnamed = points is None  # a grid alone: its points are named by their values
    if unnamed:
        points = [{"name": "run"}]
    if not isinstance(points, list) or not points:
        fail(path, "points", "must be a non-empty list")
    parsed = []
    for i, p in enumerate(points):
        field = f"points[{i}]"
        _check_keys(path, field, p, {"name", "scenario", "set", "seeds", "grid"})
        pname = _name(path, f"{field}.name", p.get("name"))
        scenario = p.get("scenario", spec.get("scenario"))
        if not isinstance(scenario, str):
            fail(path, f"{field}.scenario", "must be given (here or at the top): a scenario file")
        scenario = os.path.normpath(os.path.join(here, scenario))
        if not os.path.isfile(scenario):
            fail(path, f"{field}.scenario", f"names {scenario}: no such file")
        pseeds = _seeds(path, f"{field}.seeds", p["seeds"]) if "seeds" in p else all_seeds
        parsed.append({"name": pname, "scenario": scenario,
                       "set": _overrides(path, f"{field}.set", p.get("set")),
                       "seeds": [s for s in pseeds if s in all_seeds] if seeds else pseeds,
                       "grid": _point_grid(path, f"{field}.grid", p.get("grid", True), axes)})
    names = [p["name"] for p in parsed]
    for n in set(names):
        if names.count(n) > 1:
            fail(path, "points", f"names '{n}' twice")
    for key, variants in axes:
        for label, v in variants:
            for p in v["points"]:
                if p not in names:
                    fail(path, f"grid.{key}.{label}.points.{p}", f"names no point (points: {', '.join(names)})")

    # stages: a point runs after the points whose folders its overrides name
    stage = {}

    def stage_of(p, trail=()):
        if p["name"] in trail:
            fail(path, "points", "reference each other in a cycle: " + " -> ".join(trail + (p["name"],)))
        if p["name"] not in stage:
            refs = {r for o in p["set"] for r, _ in REF.findall(o)}
            for axis_variants in axes:
                for _, v in axis_variants[1]:
                    refs |= {r for o in v["points"].get(p["name"], []) for r, _ in REF.findall(o)}
            for r in refs:
                if r not in names:
                    fail(path, f"points.{p['name']}.set", f"refers to {{point:{r}}}, which is no point")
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
                    fail(path, "layout", f"cannot be filled ({e!r}): it may name {{point}}, {{seed}} and grid axes")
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
            fail(path, "layout", f"gives {t['point']} and {folders[t['dir']]} the same folder {t['dir']}: "
                  "name every grid axis in it, or none")
        folders[t["dir"]] = t["point"]
    table = spec.get("table")
    if table is not None and not (isinstance(table, list) and all(isinstance(m, str) for m in table)):
        fail(path, "table", "must be a list of summary values, e.g. [steady.mean_pitch_deg]")
    table_absolute = spec.get("table_absolute", False)
    if not isinstance(table_absolute, bool):
        fail(path, "table_absolute", "must be true or false")
    plots = spec.get("plots") or []
    if not isinstance(plots, list):
        fail(path, "plots", "must be a list of plots")
    for i, plot in enumerate(plots):
        _check_keys(path, f"plots[{i}]", plot, PLOT_KEYS)
    try:
        tables = declared.check(spec.get("tables", []), names, [key for key, _ in axes])
    except declared.TableError as e:
        raise SpecError(f"{path}: {e}")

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
                    fail(path, f"points.{t['base']}.set", f"refers to {m.group(0)}: '{item}' names no grid axis "
                          f"of {name} (its axes: {', '.join(point_of[name]['grid']) or 'none'})")
                want[key] = label
            grid = {}
            for key in point_of[name]["grid"]:
                if key not in want and key not in t["grid"]:
                    fail(path, f"points.{t['base']}.set", f"refers to {m.group(0)}, which must name {name}'s "
                          f"axis '{key}' (@{key}=LABEL)")
                grid[key] = want.get(key, t["grid"].get(key))
            ref = by_key.get((name, t["seed"], json.dumps(grid, sort_keys=True)))
            if ref is None:
                fail(path, f"points.{t['base']}.set", f"refers to {m.group(0)}, which has no seed {t['seed']} "
                      f"at {grid or 'its point'}")
            return "{out}/" + ref["dir"]
        t["overrides"] = [REF.sub(folder, o) for o in t["overrides"]]
    return Spec(path=os.path.abspath(path), name=name, tasks=[Task(**t) for t in tasks], seed_keys=seed_keys,
                axes=[key for key, _ in axes], table=table, table_absolute=table_absolute, plots=plots,
                tables=tables)


