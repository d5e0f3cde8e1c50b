"""Tables declared in a sweep's spec, beside its points: which rows (points, and a grid
axis they are crossed with), which columns (a statistic of a summary value over each
row's seeds), which paper figure. sweep.py checks a declaration when it loads the spec;
results.py renders each one between <!--t:NAME--> and <!--/t:NAME--> from the sweep's
snapshot. The format is in docs/SWEEPS.md.

A declaration:
  tables:
    - name: NAME                   # the markers' name
      caption: TEXT                # optional, a paragraph above the table
      across: {axis: KEY, head: TEXT, labels: {VALUE: TEXT, ...}}   # optional
      rows:
        - {label: TEXT, point: POINT, ROLE: POINT or TEXT, ...}
      columns:
        - {head: TEXT, value: KIND, metric: KEY, of: ROLE, base: ROLE, digits: N, key: KEY}

Column kinds: label (the row's label), across (the axis value's label), seeds (runs
that completed), falls, stats (mean ± sd over the completed runs), abs (the same of each
run's magnitude), cut (100 (1 - mean|m| / mean|m_base|) against the point the row names
under `base`), text (the row's field `of`, as written). A statistic reads the row's
`point`, or the point it names under `of`. A column with a `key` lends each of its cells
to the prose, as the figure NAME.VALUE.POINT.KEY (VALUE the `across` value, if any):
<!--f:...--> and <!--/f--> around it in a document.
"""
import math

from evidence import column, completed, falls, fmt, fmt_stats, stats

KINDS = ("label", "across", "seeds", "falls", "stats", "abs", "cut", "text")
TABLE_KEYS = {"name", "caption", "across", "rows", "columns"}
COLUMN_KEYS = {"head", "value", "metric", "of", "base", "digits", "key"}
ACROSS_KEYS = {"axis", "head", "labels"}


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
        if "caption" in t:
            _text(t["caption"], f"{field}.caption")
        if "across" in t:
            a = _map(t["across"], f"{field}.across", ACROSS_KEYS)
            if a.get("axis") not in axes:
                raise TableError(f"{field}.across.axis", f"is {a.get('axis')!r}, allowed: {', '.join(axes) or 'no axes'}")
            _text(a.get("head"), f"{field}.across.head")
            if not isinstance(a.get("labels"), dict) or not a["labels"]:
                raise TableError(f"{field}.across.labels", "must map the axis's values to their labels")
        columns = t.get("columns")
        if not isinstance(columns, list) or not columns:
            raise TableError(f"{field}.columns", "must be a non-empty list")
        roles = set()
        for j, c in enumerate(columns):
            cf = f"{field}.columns[{j}]"
            _map(c, cf, COLUMN_KEYS)
            _text(c.get("head"), f"{cf}.head")
            if c.get("value") not in KINDS:
                raise TableError(f"{cf}.value", f"is {c.get('value')!r}, allowed: {', '.join(KINDS)}")
            if c["value"] == "across" and "across" not in t:
                raise TableError(f"{cf}.value", "is across, but the table has no `across`")
            if c["value"] in ("stats", "abs", "cut"):
                _text(c.get("metric"), f"{cf}.metric")
            if c["value"] == "cut":
                roles.add(_text(c.get("base"), f"{cf}.base"))
            if c["value"] == "text":
                _text(c.get("of"), f"{cf}.of")
            elif "of" in c:
                roles.add(_text(c["of"], f"{cf}.of"))
            if "key" in c:
                _text(c["key"], f"{cf}.key")
            digits = c.get("digits", 2)
            if not isinstance(digits, int) or isinstance(digits, bool) or not 0 <= digits <= 6:
                raise TableError(f"{cf}.digits", f"is {digits!r}, allowed: 0 to 6")
        rows = t.get("rows")
        if not isinstance(rows, list) or not rows:
            raise TableError(f"{field}.rows", "must be a non-empty list")
        for j, r in enumerate(rows):
            rf = f"{field}.rows[{j}]"
            if not isinstance(r, dict):
                raise TableError(rf, "must be a map")
            _text(r.get("label"), f"{rf}.label")
            for key in ["point"] + sorted(roles & set(r)):
                if r.get(key) not in points:
                    raise TableError(f"{rf}.{key}", f"is {r.get(key)!r}, which is no point of the spec")
    return tables


def _cell(c, r, runs, across_label):
    kind = c["value"]
    if kind == "label":
        return r["label"]
    if kind == "across":
        return across_label
    if kind == "text":
        return str(r.get(c["of"], "-"))
    got = runs(r.get(c.get("of", "point")))
    if got is None:
        return "-"
    if kind == "seeds":
        return str(len(completed(got)))
    if kind == "falls":
        return f"{falls(got)} of {len(got)}"
    values = column(completed(got), c["metric"])
    digits = c.get("digits", 2)
    if kind in ("stats", "abs"):
        return fmt_stats(values, digits, absolute=kind == "abs")
    base = runs(r.get(c["base"]))
    b = stats([abs(x) for x in column(completed(base), c["metric"])])[0] if base is not None else math.nan
    m = stats([abs(x) for x in values])[0]
    return fmt(100.0 * (1.0 - m / b), 0) + "%" if b > 0 and not math.isnan(m) else "-"


def render(table, frame):
    """The table's Markdown lines from a sweep's rows (a DataFrame), and its quoted
    figures by key."""
    across = table.get("across")
    values = list(across["labels"].items()) if across else [(None, None)]
    heads = [c["head"] for c in table["columns"]]
    lines = ([table["caption"], ""] if "caption" in table else []) + \
        ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    quotes = {}
    for value, label in values:
        def runs(point, value=value):
            if point is None:
                return None
            got = frame[frame["name"] == point]
            if across:
                got = got[got["grid." + across["axis"]].astype(str) == str(value)]
            return None if got.empty else got
        for r in table["rows"]:
            if runs(r["point"]) is None:
                continue
            cells = [_cell(c, r, runs, label) for c in table["columns"]]
            lines.append("| " + " | ".join(cells) + " |")
            prefix = ".".join([table["name"]] + ([str(value)] if across else []) + [r["point"]])
            quotes.update({f"{prefix}.{c['key']}": cell for c, cell in zip(table["columns"], cells) if "key" in c})
    return lines, quotes
