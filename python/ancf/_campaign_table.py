"""The campaign's table (docs/campaigns.md, "The table").

Two files in the campaign folder, rewritten whole after every finished run
through a temporary file, fsync and rename, so an interrupt leaves the
last complete table:

- campaign.csv: one row per finished run in the order of the plan;
  columns index, id, the override keys, status, exit_code, message,
  wall_seconds (measured inside the run: summary.json), elapsed_seconds
  (around its process), the collected values KIND.NAME, ancf_version,
  case_sha256, identity, host. Floats are written with repr (the shortest
  text that reads back as the same double), a missing value is empty.
- campaign.jsonl: the same rows as JSON objects, one a line, nested:
  "overrides": {key: text}, "collected": {kind: {name: value}}.
"""
import csv
import io
import json
import math
import os
import threading

FIRST = ("index", "id")
MIDDLE = ("status", "exit_code", "message", "wall_seconds",
          "elapsed_seconds")
LAST = ("ancf_version", "case_sha256", "identity", "host")


def columns(override_keys, collect):
    """The columns of campaign.csv."""
    return (list(FIRST) + list(override_keys) + list(MIDDLE) +
            ["%s.%s" % (kind, name) for kind, name in collect] + list(LAST))


def flat(row, collect):
    """A row as {column: value} (campaign.csv's columns)."""
    out = {key: row.get(key) for key in FIRST + MIDDLE + LAST}
    out.update(row.get("overrides", {}))
    for kind, name in collect:
        out["%s.%s" % (kind, name)] = row.get("collected", {}).get(
            kind, {}).get(name)
    return out


def cell(value):
    """A value as CSV text: repr for floats, true/false, '' for None."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (dict, list)):
        return json.dumps(value, separators=(",", ":"))
    return str(value)


def _write_atomic(path, text):
    tmp = "%s.tmp.%d.%d" % (path, os.getpid(), threading.get_ident())
    with open(tmp, "w", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write(directory, rows, override_keys, collect):
    """campaign.csv and campaign.jsonl of rows (any order: written in the
    order of their index)."""
    rows = sorted(rows, key=lambda r: r["index"])
    names = columns(override_keys, collect)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(names)
    for row in rows:
        values = flat(row, collect)
        writer.writerow([cell(values.get(name)) for name in names])
    _write_atomic(os.path.join(directory, "campaign.csv"), buffer.getvalue())
    lines = [json.dumps(row, allow_nan=True, separators=(", ", ": "))
             for row in rows]
    _write_atomic(os.path.join(directory, "campaign.jsonl"),
                  "".join(line + "\n" for line in lines))


def read_rows(directory):
    """The rows of campaign.jsonl (a list of dicts)."""
    path = os.path.join(directory, "campaign.jsonl")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def _as_number(text):
    if isinstance(text, bool) or text is None:
        return None
    if isinstance(text, (int, float)):
        return text
    try:
        return int(text)
    except (TypeError, ValueError):
        pass
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def _array(values):
    """A column as a NumPy array: int64 when every value is a whole number,
    float64 (NaN for missing) when every value is a number, else object."""
    import numpy as np
    numbers = [_as_number(v) for v in values]
    present = [n for n, v in zip(numbers, values) if v not in (None, "")]
    if values and all(n is not None or v in (None, "")
                      for n, v in zip(numbers, values)) and present:
        if all(isinstance(n, int) for n in numbers):
            return np.array(numbers, dtype=np.int64)
        return np.array([math.nan if n is None else float(n)
                         for n in numbers], dtype=np.float64)
    return np.array(values, dtype=object)


def as_table(rows, override_keys, collect, pandas=None):
    """rows as a pandas DataFrame (when python3-pandas is installed and
    pandas is not False) or a dict {column: NumPy array}, in the columns
    of campaign.csv. Override values that are all numbers become numeric
    columns; a missing value is NaN."""
    rows = sorted(rows, key=lambda r: r["index"])
    names = columns(override_keys, collect)
    flats = [flat(row, collect) for row in rows]
    data = {}
    for name in names:
        values = [f.get(name) for f in flats]
        if name in ("message", "status", "id", "identity", "case_sha256",
                    "host", "ancf_version"):
            import numpy as np
            data[name] = np.array(["" if v is None else v for v in values],
                                  dtype=object)
        else:
            data[name] = _array(values)
    if pandas is not False:
        try:
            import pandas as pd
        except ImportError:
            if pandas:
                raise
        else:
            return pd.DataFrame(data, columns=names)
    return data
