"""A sweep's results gathered: each task's summary flattened into one CSV, a Markdown table
of each point's mean and standard deviation over seeds, and the spec's plots."""
import csv
import io
import json
import math
import os

from evidence import number, stats
from sweeplib.spec import fail

TIMING = ("wall_time_s", "real_time_factor")  # differ between runs of the same point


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
    for t in spec.tasks:
        row = {"point": t.point, "name": t.base, "seed": t.seed}
        row.update({f"grid.{k}": v for k, v in t.grid.items()})
        summary = os.path.join(out, t.dir, "summary.json")
        if os.path.isfile(summary):
            with open(summary) as f:
                row.update(flatten(json.load(f)))
        else:
            row["status"] = "missing"
        rows.append(row)
    return rows


def meta_dir(spec, out):
    """The sweep's own folder under `out`: the joblogs, the CSV, the tables, the plots."""
    d = os.path.join(out, "_sweep", spec.name)
    os.makedirs(d, exist_ok=True)
    return d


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

    metrics = spec.table or ["steady.mean_pitch_deg", "steady.mean_roll_deg", "steady.rms_pitch_deg"]
    absolute = spec.table_absolute
    what = "of each seed's |value|" if absolute else "over seeds"
    lines = [f"# {spec.name}", "", f"Mean and standard deviation {what}; falls counted.", "",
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
    for i, plot in enumerate(spec.plots):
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
        fail(path, f"{field}.cut_from", f"names '{base}', which has no results")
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

    path, field = spec.path, f"plots[{i}]"
    metrics = plot.get("metrics") or [plot.get("metric")]
    if not all(isinstance(m, str) for m in metrics):
        fail(path, f"{field}.metric", "must name a summary value, e.g. steady.mean_pitch_deg (or `metrics` a list)")
    if plot.get("cut_from"):
        rows = cuts(rows, plot["cut_from"], metrics, path, field)
    if plot.get("points"):  # only these points' rows
        rows = [r for r in rows if r["name"] in plot["points"]]
    groups = ["point"] + spec.axes

    def group_of(r, key):
        if key not in groups:
            fail(path, field, f"groups by '{key}'; allowed: {', '.join(groups)}")
        return r["name"] if key == "point" else str(r[f"grid.{key}"])

    x_key, hue_key = plot.get("x", "point"), plot.get("hue")
    if hue_key and len(metrics) > 1:
        fail(path, field, "takes `hue` or several `metrics`, not both")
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
    ax.set_title(plot.get("title", f"{spec.name}: {', '.join(metrics)}"), fontsize=10)
    if len(hues) > 1:
        ax.legend(title=hue_key, fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    name = plot.get("file", f"plot_{i}.png")
    tmp = os.path.join(meta, name + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, os.path.join(meta, name))
    plt.close(fig)
