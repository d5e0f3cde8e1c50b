"""Tables declared in a sweep's spec, beside its points: which rows (points, and a grid
axis or a set of values they are crossed with), which columns (a statistic of a summary
value over each row's seeds), which paper figure. sweep.py checks a declaration when it
loads the spec; results.py renders each one between <!--t:NAME--> and <!--/t:NAME--> from
the sweep's snapshot, and the ones with a title into docs/RESULTS.md. The format is in
docs/SWEEPS.md.

A declaration:
  tables:
    - name: NAME                   # the markers' name
      title: TEXT                  # optional, its heading in docs/RESULTS.md (level: 2 to 4)
      caption: TEXT                # optional, a paragraph above the table; {F} is figure F
      figures: {F: CELL, ...}      # its figures, each a cell with its point, quoted as NAME.F
      where: {AXIS: VALUE, ...}    # optional, the runs at these grid values only
      across: {axis: KEY, head: TEXT, labels: {VALUE: TEXT, ...}, section: TEXT}   # optional
      rows:
        - {label: TEXT, point: POINT, where: {AXIS: VALUE}, key: TEXT, FIELD: VALUE, ...}
      columns:
        - {head: TEXT, key: KEY, hidden: BOOL, ...CELL}
        - {group: attitude}        # the seven columns of the whole attitude
  a CELL: {value: KIND, metric: KEY or [KEY, ...], of: ROLE, point: POINT or [POINT, ...],
           where: {AXIS: VALUE}, seed: N, base: ROLE, digits: N, spread: BOOL, all: BOOL,
           together: BOOL, event: N, events: PREFIX, text: TEXT, zero: TEXT, parts: {P: CELL},
           missing: TEXT, if_fell: TEXT, map: ROLE}

Points are templates: {across} is the `across` value, {FIELD} the row's field. Kinds:
label (the row's label), across (the value's label), text (the row's field `of`, as
written), seeds (runs that completed), runs (every run), falls (`text` with {fell} and
{runs}, default "{fell} of {runs}"; `zero` where none fell; with `map: ROLE`, the falls of
runs that deployed the map of a run of ROLE's point that fell, at the same seed, are
counted after it), fell (k), stats (mean ± sd
over the completed runs; the mean alone with spread false), abs (the same of each run's
magnitude), cut (100 (1 - mean|m| / mean|m_base|) against the point the row names under
`base`), worst (the largest value over the completed runs, or every run with `all`; of
each metric joined by " / ", or of them all with `together`), settle (event N's settle
time under PREFIX, default load_events: median / worst over the runs), settled (the
median over the runs that settled, and how many never did) and template (`text`
with each {P} replaced by the cell of part P, which reads the template's runs unless it
names its own). A metric KEY[i] is element i of a list
(evidence.column). A cell's missing `value`, `metric`, `digits`, `event` and `events` come
from the row. It reads the row's `point`, the point the row names under its `of`, or its
own `point` (a list: their runs together), at the table's, the row's and its own `where`,
and of one `seed` if it names one; with no runs it shows `missing` ("-"), and `if_fell`
instead of its value where a run fell. Without `axis`, `across` only sets {across}. With
`section`, each value is a table of its own under the heading `section` ({label} its
label); a value with no row is left out. A hidden column makes no cell. A column with a
`key` lends each of its cells to the prose, as the figure NAME.VALUE.ROW.KEY (VALUE the
`across` value, if any; ROW the row's `key`, else its point): <!--f:...--> and <!--/f-->
around it in a document.
"""
import math
import re

from evidence import (column, completed, falls, fmt, fmt_stats, median_worst, settle_times, settled_median,
                      stats)

KINDS = ("label", "across", "text", "seeds", "runs", "falls", "fell", "stats", "abs", "cut", "worst", "settle",
         "settled", "template")
STATISTICS = ("stats", "abs", "cut", "worst")
TABLE_KEYS = {"name", "title", "level", "caption", "figures", "where", "across", "rows", "columns"}
CELL_KEYS = {"value", "metric", "of", "point", "base", "digits", "spread", "event", "events", "text", "parts", "zero",
             "all", "together", "missing", "where", "seed", "if_fell", "map"}
COLUMN_KEYS = CELL_KEYS | {"head", "key", "hidden"}
ROW_DEFAULTS = ("value", "metric", "digits", "event", "events")
ACROSS_KEYS = {"axis", "head", "labels", "section"}
# the whole attitude, as most studies show it
GROUPS = {"attitude": [
    {"head": "abs(mean pitch)", "value": "abs", "metric": "steady.mean_pitch_deg"},
    {"head": "pitch ripple", "value": "stats", "metric": "steady.ripple_pitch_deg"},
    {"head": "abs(mean roll)", "value": "abs", "metric": "steady.mean_roll_deg"},
    {"head": "roll ripple", "value": "stats", "metric": "steady.ripple_roll_deg"},
    {"head": "peak abs(pitch)", "value": "stats", "metric": "steady.peak_abs_pitch_deg"},
    {"head": "peak abs(roll)", "value": "stats", "metric": "steady.peak_abs_roll_deg"},
    {"head": "RMS attitude error", "value": "stats", "metric": "steady.rms_attitude_deg"},
]}
FIELD = re.compile(r"{(\w+)}")


class TableError(Exception):
    """A bad declaration: the field and what is wrong (the caller adds the file)."""

    def __init__(self, field, message):
        super().__init__(f"field '{field}' {message}")


def _map(node, field, allowed):
    if not isinstance(node, dict):
        raise TableError(field, "must be a map")
    for key in node:
        if key not in allowed:
            raise TableError(f"{field}.{key}", f"is not a known key (known keys here: {', '.join(sorted(allowed))})")
    return node


def _text(node, field):
    if not isinstance(node, str) or not node:
        raise TableError(field, "must be a non-empty text")
    return node


def _where(node, field, axes):
    if not isinstance(node, dict) or not node:
        raise TableError(field, "must map grid axes to their values")
    for axis in node:
        if axis not in axes:
            raise TableError(f"{field}.{axis}", f"is no grid axis (axes: {', '.join(axes) or 'none'})")
    return node


def _int(node, field, lo, hi, what):
    if not isinstance(node, int) or isinstance(node, bool) or not lo <= node <= hi:
        raise TableError(field, f"is {node!r}, allowed: {what}, {lo} to {hi}")
    return node


def columns(table):
    """The table's columns, groups expanded and nested lists flattened."""
    out = []
    for c in table["columns"]:
        if isinstance(c, list):
            out += columns({"columns": c})
        elif isinstance(c, dict) and set(c) == {"group"}:
            if c["group"] not in GROUPS:
                raise TableError("columns.group", f"is {c['group']!r}, allowed: {', '.join(GROUPS)}")
            out += GROUPS[c["group"]]
        else:
            out.append(c)
    return out


def _fields(r):
    """A row's fields that a point template may name."""
    return {k: str(v) for k, v in r.items() if isinstance(v, (str, int, float))}


def _point(name, field, r, values, points):
    """A point a template names must be one of the spec's for some `across` value (a row
    is left out where its point has no runs)."""
    fields = _fields(r)
    for one in name if isinstance(name, list) else [name]:
        _text(one, field)
        try:
            got = [one.format(**fields, across=value) for value in values]
        except (KeyError, IndexError, ValueError):
            raise TableError(field, f"is {one!r}, whose {{...}} names no field of the row")
        if not set(got) & set(points):
            raise TableError(field, f"is {got[0]!r}" + (" (or the same at another `across` value)" if len(got) > 1
                                                        else "") + ", which is no point of the spec")


def _cell_spec(c, field, roles, has_across, axes):
    kind = c.get("value")
    if kind is None:
        return  # the row gives it
    if kind not in KINDS:
        raise TableError(f"{field}.value", f"is {kind!r}, allowed: {', '.join(KINDS)}")
    if kind == "across" and not has_across:
        raise TableError(f"{field}.value", "is across, but the table has no `across`")
    if kind in STATISTICS and "metric" in c:
        metrics = c["metric"]
        for k, m in enumerate(metrics if isinstance(metrics, list) and kind == "worst" else [metrics]):
            _text(m, f"{field}.metric" + (f"[{k}]" if isinstance(metrics, list) else ""))
    if kind == "cut":
        roles.add(_text(c.get("base"), f"{field}.base"))
    if kind == "text":
        _text(c.get("of"), f"{field}.of")
    elif "of" in c:
        roles.add(_text(c["of"], f"{field}.of"))
    if kind == "falls" and "text" in c:
        _text(c["text"], f"{field}.text")
    if "map" in c:
        if kind != "falls":
            raise TableError(f"{field}.map", f"is for a falls cell; this one is {kind}")
        roles.add(_text(c["map"], f"{field}.map"))
    if "zero" in c and not isinstance(c["zero"], str):
        raise TableError(f"{field}.zero", "must be a text")
    for key in ("missing", "if_fell"):
        if key in c and not isinstance(c[key], str):
            raise TableError(f"{field}.{key}", "must be a text")
    if kind == "template":
        _text(c.get("text"), f"{field}.text")
        parts = c.get("parts")
        if not isinstance(parts, dict) or not parts:
            raise TableError(f"{field}.parts", "must map each {P} of the text to a cell")
        for name in FIELD.findall(c["text"]):
            if name not in parts:
                raise TableError(f"{field}.text", f"names {{{name}}}, which is no part")
        for name, part in parts.items():
            _map(part, f"{field}.parts.{name}", CELL_KEYS)
            _cell_spec(part, f"{field}.parts.{name}", roles, has_across, axes)
    if "digits" in c:
        _int(c["digits"], f"{field}.digits", 0, 6, "digits")
    if "event" in c:
        _int(c["event"], f"{field}.event", 0, 99, "an event index")
    if "events" in c:
        _text(c["events"], f"{field}.events")
    if "where" in c:
        _where(c["where"], f"{field}.where", axes)
    if "seed" in c:
        _int(c["seed"], f"{field}.seed", 1, 10**6, "a seed")
    for key in ("spread", "hidden", "all", "together"):
        if key in c and not isinstance(c[key], bool):
            raise TableError(f"{field}.{key}", "must be true or false")


def _column_points(c, field):
    """The column's own points, with where they are declared, parts included."""
    out = [(c["point"], f"{field}.point")] if "point" in c else []
    for name, part in (c.get("parts") or {}).items():
        out += _column_points(part, f"{field}.parts.{name}")
    return out


def check(tables, points, axes):
    """The declarations, checked against the spec's point names and grid axes."""
    if not isinstance(tables, list):
        raise TableError("tables", "must be a list of table declarations")
    names = set()
    for i, t in enumerate(tables):
        field = f"tables[{i}]"
        _map(t, field, TABLE_KEYS)
        name = _text(t.get("name"), f"{field}.name")
        if name in names:
            raise TableError(f"{field}.name", f"is '{name}', which an earlier table has")
        names.add(name)
        for key in ("title", "caption"):
            if key in t:
                _text(t[key], f"{field}.{key}")
        if "level" in t:
            _int(t["level"], f"{field}.level", 2, 4, "a heading level")
        if "where" in t:
            _where(t["where"], f"{field}.where", axes)
        values = [None]
        if "across" in t:
            a = _map(t["across"], f"{field}.across", ACROSS_KEYS)
            if "axis" in a and a["axis"] not in axes:
                raise TableError(f"{field}.across.axis", f"is {a['axis']!r}, allowed: {', '.join(axes) or 'no axes'}")
            for key in ("head", "section"):
                if key in a:
                    _text(a[key], f"{field}.across.{key}")
            if not isinstance(a.get("labels"), dict) or not a["labels"]:
                raise TableError(f"{field}.across.labels", "must map the values to their labels")
            values = [str(v) for v in a["labels"]]
        if not isinstance(t.get("columns"), list) or not t["columns"]:
            raise TableError(f"{field}.columns", "must be a non-empty list")
        roles, own = set(), []
        for j, c in enumerate(columns(t)):
            cf = f"{field}.columns[{j}]"
            _map(c, cf, COLUMN_KEYS)
            _text(c.get("head"), f"{cf}.head")
            _cell_spec(c, cf, roles, "across" in t, axes)
            if "key" in c:
                _text(c["key"], f"{cf}.key")
            own += _column_points(c, cf)
        figures = t.get("figures", {})
        if not isinstance(figures, dict):
            raise TableError(f"{field}.figures", "must map the caption's {F} to cells")
        for name in FIELD.findall(t.get("caption", "")):
            if name not in figures:
                raise TableError(f"{field}.caption", f"names {{{name}}}, which is no figure")
        for name, c in figures.items():
            _map(c, f"{field}.figures.{name}", CELL_KEYS)
            _cell_spec(c, f"{field}.figures.{name}", roles, False, axes)
            if "point" not in c:
                raise TableError(f"{field}.figures.{name}.point", "must name the figure's point")
        rows = t.get("rows")
        if not isinstance(rows, list) or not rows:
            raise TableError(f"{field}.rows", "must be a non-empty list")
        for j, r in enumerate(rows):
            rf = f"{field}.rows[{j}]"
            if not isinstance(r, dict):
                raise TableError(rf, "must be a map")
            _text(r.get("label"), f"{rf}.label")
            if "where" in r:
                _where(r["where"], f"{rf}.where", axes)
            _cell_spec({k: r[k] for k in ROW_DEFAULTS if k in r}, rf, set(), "across" in t, axes)
            for key in ["point"] + sorted(roles & set(r)):
                _point(r.get(key), f"{rf}.{key}", r, values, points)
            for p, pf in own:
                _point(p, pf, r, values, points)
            for k, c in enumerate(columns(t)):
                if "value" not in c and "value" not in r:
                    raise TableError(f"{rf}.value", f"is needed: column {k} ({c['head']}) takes its kind from the row")
        for name, c in figures.items():
            _point(c["point"], f"{field}.figures.{name}.point", {}, [None], points)
    return tables


def _fallen_map_falls(got, learned):
    """How many of the runs in `got` fell with the map of a run in `learned` that fell, at the
    same seed: a map saved as its run fell, and deployed."""
    if learned is None:
        return 0
    fallen = set(learned.loc[learned["status"] == "fell", "seed"])
    return int(((got["status"] == "fell") & got["seed"].isin(fallen)).sum())


def _cell(c, r, runs, across_label):
    c = {**{k: r[k] for k in ROW_DEFAULTS if k in r}, **c}
    if "where" in c:
        r = {**r, "where": {**r.get("where", {}), **c["where"]}}
    kind = c["value"]
    if kind == "label":
        return r["label"]
    if kind == "across":
        return across_label
    if kind == "text":
        return str(r.get(c["of"], "-"))
    point = c["point"] if "point" in c else r.get(c.get("of", "point"))
    got = runs(point, r)
    if got is not None and "seed" in c:
        got = got[got["seed"] == c["seed"]]
        got = None if got.empty else got
    if got is None:
        return c.get("missing", "-")
    if "if_fell" in c and falls(got):
        return c["if_fell"]
    if kind == "template":
        def part(name):
            p = c["parts"][name]
            return _cell(p if "point" in p or "of" in p else {"point": point, **p}, r, runs, across_label)
        return FIELD.sub(lambda m: part(m.group(1)), c["text"])
    if kind == "seeds":
        return str(len(completed(got)))
    if kind == "runs":
        return str(len(got))
    if kind == "falls":
        text = c.get("text", "{fell} of {runs}")
        cell = (c.get("zero", text) if not falls(got) else text).format(fell=falls(got), runs=len(got))
        inherited = _fallen_map_falls(got, runs(r.get(c["map"]), r)) if "map" in c else 0
        return cell + (f" ({inherited} with the map of a learning run that fell)" if inherited else "")
    if kind == "fell":
        return str(falls(got))
    if kind in ("settle", "settled"):
        times = settle_times(got, c.get("event", 0), c.get("events", "load_events"))
        return median_worst(times) if kind == "settle" else settled_median(times)
    digits = c.get("digits", 2)
    if kind == "worst":
        metrics = c["metric"] if isinstance(c["metric"], list) else [c["metric"]]
        values = [column(got if c.get("all") else completed(got), m) for m in metrics]
        if c.get("together"):
            values = [[x for v in values for x in v]]
        return " / ".join(fmt(max(v), digits) if v else "-" for v in values)
    values = column(completed(got), c["metric"])
    if kind in ("stats", "abs"):
        if c.get("spread", True):
            return fmt_stats(values, digits, absolute=kind == "abs")
        return fmt(stats([abs(x) if kind == "abs" else x for x in values])[0], digits)
    base = runs(r.get(c["base"]), r)
    b = stats([abs(x) for x in column(completed(base), c["metric"])])[0] if base is not None else math.nan
    m = stats([abs(x) for x in values])[0]
    return fmt(100.0 * (1.0 - m / b), digits if "digits" in c else 0) + "%" if b > 0 and not math.isnan(m) else "-"


def _select(frame, where):
    for axis, value in where.items():
        frame = frame[frame["grid." + axis].astype(str) == str(value)]
    return frame


def render(table, frame):
    """The table's Markdown lines from a sweep's rows (a DataFrame), and its quoted
    figures by key."""
    across = table.get("across") or {}
    values = [(str(v), label) for v, label in across["labels"].items()] if across else [(None, None)]
    cols = columns(table)
    shown = [c for c in cols if not c.get("hidden")]
    frame = _select(frame, table.get("where", {}))

    def runs_at(value):
        def runs(point, r):
            if point is None:
                return None
            names = [p.format(**_fields(r), across=value) for p in (point if isinstance(point, list) else [point])]
            got = _select(frame[frame["name"].isin(names)], r.get("where", {}))
            if "axis" in across and value is not None:  # a caption's figure reads every value
                got = got[got["grid." + across["axis"]].astype(str) == value]
            return None if got.empty else got
        return runs

    lines = []
    figures = {k: _cell(c, {}, runs_at(None), None) for k, c in table.get("figures", {}).items()}
    if "caption" in table:
        lines += [FIELD.sub(lambda m: figures[m.group(1)], table["caption"]), ""]
    quotes, started = {f"{table['name']}.{k}": text for k, text in figures.items()}, False
    head = ["| " + " | ".join(c["head"] for c in shown) + " |", "|" + "---|" * len(shown)]
    for value, label in values:
        runs = runs_at(value)
        present = [r for r in table["rows"] if runs(r["point"], r) is not None]
        if "section" in across:
            if not present:
                continue
            lines += ([""] if started else []) + [across["section"].format(label=label), ""] + head
        elif not started:
            lines += head
        started = True
        for r in present:
            cells = [_cell(c, r, runs, label) for c in cols]
            lines.append("| " + " | ".join(cell for c, cell in zip(cols, cells) if not c.get("hidden")) + " |")
            if "key" in r:
                row_key = str(r["key"])
            else:
                first = r["point"][0] if isinstance(r["point"], list) else r["point"]
                row_key = first.format(**_fields(r), across=value)
            prefix = ".".join([table["name"]] + ([value] if across else []) + [row_key])
            quotes.update({f"{prefix}.{c['key']}": cell for c, cell in zip(cols, cells) if "key" in c})
    return lines, quotes


def titled(table, lines):
    """The table's lines as a part of docs/RESULTS.md: its heading, if any, before it and
    a blank line after it."""
    head = ["#" * table.get("level", 2) + " " + table["title"], ""] if "title" in table else []
    return head + lines + [""]
