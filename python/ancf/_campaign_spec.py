"""What a campaign runs: the campaign file, the command line's and the
Python API's axes, and the plan of runs they make (docs/campaigns.md).

A campaign is a case plus overrides. Its axes multiply: every key of
`grid:` is one axis (its list of values), `zip:` is one axis (its lists
taken together, all of one length), `samples:` is one axis (`count`
seeded random draws, every key drawn from its distribution); the runs are
the product of the axes, in the order they are given, the last varying
fastest. `set:` holds overrides common to every run.

Every value is kept as the text the campaign gives (YAML's scalar as
written, a Python float as repr), so it reaches `ancf run --set` without a
digit lost, and expressions of the case's parameters (`1.5*E`) work.
Every mistake raises AncfError (code 2) with its position: the campaign
file's line:column from PyYAML's composer (a real YAML parser), or the
command-line option it came from.
"""
import hashlib
import itertools
import json
import math
import os

import yaml

from ._common import AncfError

#: the kinds of collected values (the table's columns KIND.NAME)
COLLECT_KINDS = ("summary", "final", "max", "min")
#: the distributions of samples: their parameters, in order
DISTRIBUTIONS = {"uniform": ("low", "high"), "normal": ("mean", "std"),
                 "lognormal": ("mean", "sigma"), "integers": ("low", "high"),
                 "choice": None}
CAMPAIGN_KEYS = ("case", "name", "set", "grid", "zip", "samples", "collect",
                 "timeout", "vtk")


def fail(where, message):
    raise AncfError("%s: %s" % (where, message), 2)


class Value:
    """One override value: its text and where it was given."""
    __slots__ = ("text", "where")

    def __init__(self, text, where):
        self.text, self.where = text, where


class Axis:
    """keys, and rows: one list of Values (one per key) per point."""

    def __init__(self, keys, rows, where):
        self.keys, self.rows, self.where = keys, rows, where


def value_text(value):
    """A Python value as override text: repr for floats (no digit lost),
    true/false for bools, str otherwise."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):
        return value_text(value.item())             # a NumPy scalar
    return str(value)


# ---- the campaign file (PyYAML nodes keep line:column) -------------------

def _at(path, node):
    mark = node.start_mark
    return "%s:%d:%d" % (path, mark.line + 1, mark.column + 1)


def _mapping(path, node, what):
    if not isinstance(node, yaml.MappingNode):
        fail(_at(path, node), "%s must be a mapping" % what)
    seen = {}
    for key, value in node.value:
        if not isinstance(key, yaml.ScalarNode):
            fail(_at(path, key), "%s: a key must be a plain name" % what)
        if key.value in seen:
            fail(_at(path, key), "duplicate key '%s' in %s (first at %s)"
                 % (key.value, what, seen[key.value]))
        seen[key.value] = _at(path, key)
    return [(key.value, key, value) for key, value in node.value]


def _sequence(path, node, what):
    if not isinstance(node, yaml.SequenceNode):
        fail(_at(path, node), "%s must be a list [a, b, ...]" % what)
    return node.value


def _scalar(path, node, what):
    if not isinstance(node, yaml.ScalarNode) or node.value == "" or \
            node.tag == "tag:yaml.org,2002:null":
        fail(_at(path, node), "%s must be a single value" % what)
    return node.value


def _number(path, node, what, integer=False):
    text = _scalar(path, node, what)
    try:
        value = int(text) if integer else float(text)
    except ValueError:
        fail(_at(path, node), "%s must be %s, got '%s'"
             % (what, "a whole number" if integer else "a number", text))
    if not integer and not math.isfinite(value):
        fail(_at(path, node), "%s must be finite, got '%s'" % (what, text))
    return value


def _values(path, node, what):
    items = _sequence(path, node, what)
    if not items:
        fail(_at(path, node), "%s is an empty list: nothing to run" % what)
    return [Value(_scalar(path, item, what), _at(path, item))
            for item in items]


def _draw_spec(path, key, node):
    """{normal: [mean, std]} and the like: (name, parameters, where)."""
    entries = _mapping(path, node, "samples.draw.%s" % key)
    if len(entries) != 1 or entries[0][0] not in DISTRIBUTIONS:
        fail(_at(path, node), "samples.draw.%s must be one distribution: %s"
             % (key, ", ".join("{%s: [...]}" % d for d in DISTRIBUTIONS)))
    name, _, params_node = entries[0]
    what = "samples.draw.%s.%s" % (key, name)
    items = _sequence(path, params_node, what)
    if name == "choice":
        if not items:
            fail(_at(path, params_node), "%s is an empty list" % what)
        return name, [_scalar(path, i, what) for i in items], \
            _at(path, params_node)
    wanted = DISTRIBUTIONS[name]
    if len(items) != len(wanted):
        fail(_at(path, params_node), "%s takes [%s]"
             % (what, ", ".join(wanted)))
    params = [_number(path, i, "%s %s" % (what, w), name == "integers")
              for i, w in zip(items, wanted)]
    return name, params, _at(path, params_node)


def load_campaign_file(path):
    """The campaign of a campaign file: a dict of the arguments of
    make_plan (case made absolute, relative to the file's folder)."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        fail(path, "cannot read the campaign file: %s" % e.strerror)
    try:
        root = yaml.compose(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = "%s:%d:%d" % (path, mark.line + 1, mark.column + 1) \
            if mark else path
        fail(where, "not valid YAML: %s" % getattr(e, "problem", e))
    if root is None:
        fail(path, "empty campaign file (expected campaign: {case: ...})")
    top = dict((k, (kn, v)) for k, kn, v in _mapping(path, root, "the file"))
    if "campaign" not in top:
        fail(_at(path, root), "a campaign file holds campaign: {case: ..., "
             "grid: ...}")
    for key, (key_node, _) in top.items():
        if key != "campaign":
            fail(_at(path, key_node), "unknown key '%s' (a campaign file "
                 "holds only campaign:)" % key)
    block = top["campaign"][1]
    entries = _mapping(path, block, "campaign")
    got = {}
    for key, key_node, node in entries:
        if key not in CAMPAIGN_KEYS:
            fail(_at(path, key_node), "unknown key '%s' in campaign "
                 "(expected one of: %s)" % (key, ", ".join(CAMPAIGN_KEYS)))
        got[key] = (key_node, node)
    if "case" not in got:
        fail(_at(path, block), "campaign: needs case: (the case file)")
    case = _scalar(path, got["case"][1], "campaign.case")
    here = os.path.dirname(os.path.abspath(path))
    spec = {"case": os.path.normpath(os.path.join(here, case)),
            "case_where": _at(path, got["case"][1]), "axes": [],
            "fixed": [], "collect": []}
    if "name" in got:
        spec["name"] = _scalar(path, got["name"][1], "campaign.name")
    if "set" in got:
        for key, key_node, node in _mapping(path, got["set"][1],
                                            "campaign.set"):
            spec["fixed"].append((key, Value(_scalar(
                path, node, "campaign.set.%s" % key), _at(path, node))))
    if "grid" in got:
        grid = _mapping(path, got["grid"][1], "campaign.grid")
        if not grid:
            fail(_at(path, got["grid"][1]), "campaign.grid is empty: "
                 "nothing to run")
        for key, key_node, node in grid:
            spec["axes"].append(Axis([key], [[v] for v in _values(
                path, node, "campaign.grid.%s" % key)], _at(path, key_node)))
    if "zip" in got:
        spec["axes"].append(_zip_axis(path, got["zip"][1]))
    if "samples" in got:
        spec["axes"].append(_samples_axis(path, got["samples"][1]))
    if "collect" in got:
        spec["collect"] = _collect(path, got["collect"][1])
    if "timeout" in got:
        spec["timeout"] = _number(path, got["timeout"][1], "campaign.timeout")
        if spec["timeout"] <= 0:
            fail(_at(path, got["timeout"][1]), "campaign.timeout must be > 0")
    if "vtk" in got:
        text = _scalar(path, got["vtk"][1], "campaign.vtk")
        if text not in ("true", "false"):
            fail(_at(path, got["vtk"][1]), "campaign.vtk is true or false")
        spec["vtk"] = text == "true"
    spec["where"] = _at(path, block)
    return spec


def _zip_axis(path, node):
    lists = _mapping(path, node, "campaign.zip")
    if not lists:
        fail(_at(path, node), "campaign.zip is empty: nothing to run")
    columns = [(key, _values(path, value, "campaign.zip.%s" % key), key_node)
               for key, key_node, value in lists]
    first = columns[0]
    for key, values, key_node in columns[1:]:
        if len(values) != len(first[1]):
            fail(_at(path, key_node), "campaign.zip.%s has %d values, %s "
                 "has %d: lists taken together must be of one length"
                 % (key, len(values), first[0], len(first[1])))
    rows = [[column[1][i] for column in columns]
            for i in range(len(first[1]))]
    return Axis([c[0] for c in columns], rows, _at(path, node))


def _samples_axis(path, node):
    entries = dict((k, (kn, v)) for k, kn, v in
                   _mapping(path, node, "campaign.samples"))
    for key, (key_node, _) in entries.items():
        if key not in ("count", "seed", "draw"):
            fail(_at(path, key_node), "unknown key '%s' in campaign.samples "
                 "(expected count, seed, draw)" % key)
    for key in ("count", "draw"):
        if key not in entries:
            fail(_at(path, node), "campaign.samples needs %s:" % key)
    count = _number(path, entries["count"][1], "campaign.samples.count", True)
    if count < 1:
        fail(_at(path, entries["count"][1]),
             "campaign.samples.count must be at least 1")
    seed = _number(path, entries["seed"][1], "campaign.samples.seed", True) \
        if "seed" in entries else 0
    draws = [(key, _draw_spec(path, key, value)) for key, _, value in
             _mapping(path, entries["draw"][1], "campaign.samples.draw")]
    if not draws:
        fail(_at(path, entries["draw"][1]), "campaign.samples.draw is empty")
    return sample_axis(count, seed, draws, _at(path, node))


def _collect(path, node):
    pairs = []
    for kind, key_node, names in _mapping(path, node, "campaign.collect"):
        if kind not in COLLECT_KINDS:
            fail(_at(path, key_node), "unknown kind '%s' in campaign.collect "
                 "(expected one of: %s)" % (kind, ", ".join(COLLECT_KINDS)))
        for item in _sequence(path, names, "campaign.collect.%s" % kind):
            pairs.append((kind, _scalar(path, item, "campaign.collect.%s"
                                        % kind), _at(path, item)))
    return pairs


# ---- axes from the command line and the Python API -----------------------

def sample_axis(count, seed, draws, where):
    """count draws of every (key, (distribution, parameters, where)) with
    NumPy's PCG64 generator seeded by seed, key after key in order."""
    import numpy as np
    rng = np.random.default_rng(seed)
    columns = []
    for key, (name, params, at) in draws:
        if name == "uniform":
            column = [repr(float(x)) for x in rng.uniform(*params, count)]
        elif name == "normal":
            column = [repr(float(x)) for x in rng.normal(*params, count)]
        elif name == "lognormal":
            column = [repr(float(x)) for x in rng.lognormal(*params, count)]
        elif name == "integers":
            column = [str(int(x)) for x in
                      rng.integers(params[0], params[1], count,
                                   endpoint=True)]
        else:
            column = [params[int(i)] for i in
                      rng.integers(0, len(params), count)]
        columns.append([Value(text, "%s (sample %d of %s)" % (at, i, key))
                        for i, text in enumerate(column)])
    rows = [[column[i] for column in columns] for i in range(count)]
    return Axis([key for key, _ in draws], rows, where)


def _split_option(option, text):
    """"KEY=a,b,c" of --grid/--zip: (KEY, [a, b, c])."""
    key, sep, values = text.partition("=")
    if not sep or not key or not values:
        fail("%s %s" % (option, text), "expected %s KEY=VALUE,VALUE,..."
             % option)
    items = values.split(",")
    if any(not item.strip() for item in items):
        fail("%s %s" % (option, text), "an empty value")
    return key, [item.strip() for item in items]


def command_line_axes(grids=(), zips=(), draws=(), samples=None, seed=0):
    """Axes of --grid KEY=a,b (one axis each), --zip KEY=a,b (one axis
    together) and --sample KEY=DIST:p1,p2 with --samples N --seed S."""
    axes = []
    for text in grids:
        key, items = _split_option("--grid", text)
        where = "--grid %s" % text
        axes.append(Axis([key], [[Value(v, where)] for v in items], where))
    if zips:
        columns = [(_split_option("--zip", text), "--zip %s" % text)
                   for text in zips]
        n = len(columns[0][0][1])
        for (key, items), where in columns:
            if len(items) != n:
                fail(where, "%d values, but %s has %d: --zip lists are "
                     "taken together" % (len(items), columns[0][1], n))
        axes.append(Axis([c[0][0] for c in columns],
                         [[Value(c[0][1][i], c[1]) for c in columns]
                          for i in range(n)], columns[0][1]))
    if draws:
        if not samples:
            fail("--sample", "--samples N (how many draws) is needed")
        parsed = []
        for text in draws:
            where = "--sample %s" % text
            key, sep, rest = text.partition("=")
            name, _, params = rest.partition(":")
            if not sep or name not in DISTRIBUTIONS:
                fail(where, "expected KEY=DISTRIBUTION:P1,P2 with one of %s"
                     % ", ".join(DISTRIBUTIONS))
            items = [p.strip() for p in params.split(",") if p.strip()]
            if name != "choice":
                if len(items) != len(DISTRIBUTIONS[name]):
                    fail(where, "%s takes %s" % (name, ",".join(
                        DISTRIBUTIONS[name])))
                try:
                    items = [int(p) if name == "integers" else float(p)
                             for p in items]
                except ValueError:
                    fail(where, "its parameters must be numbers")
            elif not items:
                fail(where, "choice needs values")
            parsed.append((key, (name, items, where)))
        axes.append(sample_axis(samples, seed, parsed, "--samples"))
    elif samples:
        fail("--samples", "--sample KEY=DISTRIBUTION:P1,P2 says what to draw")
    return axes


def python_axes(grid=None, zip=None, samples=None):
    """Axes of ancf.sweep's grid={key: [values]}, zip={key: [values]},
    samples={"count": n, "seed": s, "draw": {key: ("normal", m, s)}}."""
    axes = []
    for key, values in (grid or {}).items():
        values = list(values)
        if not values:
            fail("grid[%r]" % key, "an empty list: nothing to run")
        axes.append(Axis([key], [[Value(value_text(v), "grid[%r]" % key)]
                                 for v in values], "grid"))
    if zip:
        lists = [(key, list(values)) for key, values in zip.items()]
        n = len(lists[0][1])
        for key, values in lists:
            if len(values) != n or not values:
                fail("zip[%r]" % key, "%d values, but zip[%r] has %d"
                     % (len(values), lists[0][0], n))
        axes.append(Axis([k for k, _ in lists],
                         [[Value(value_text(values[i]), "zip[%r]" % key)
                           for key, values in lists] for i in range(n)],
                         "zip"))
    if samples:
        draws = []
        for key, dist in samples.get("draw", {}).items():
            if isinstance(dist, dict) and len(dist) == 1:
                name, params = next(iter(dist.items()))
            else:
                name, params = dist[0], list(dist[1:])
            if name not in DISTRIBUTIONS:
                fail("samples['draw'][%r]" % key, "unknown distribution %r "
                     "(known: %s)" % (name, ", ".join(DISTRIBUTIONS)))
            draws.append((key, (name, list(params),
                                "samples['draw'][%r]" % key)))
        if not draws or int(samples.get("count", 0)) < 1:
            fail("samples", "needs count >= 1 and draw={key: (distribution, "
                 "parameters...)}")
        axes.append(sample_axis(int(samples["count"]),
                                int(samples.get("seed", 0)), draws,
                                "samples"))
    return axes


def collect_pairs(collect, where="collect"):
    """collect as [(kind, name, where)]: from {"final": ["tip.x"], ...} or a
    list of "KIND:NAME" strings (--collect final:tip.x)."""
    if collect is None:
        return []
    if isinstance(collect, dict):
        items = [(kind, name) for kind, names in collect.items()
                 for name in ([names] if isinstance(names, str) else names)]
    else:
        items = []
        for text in collect:
            kind, sep, name = str(text).partition(":")
            if not sep or not name:
                fail("%s %s" % (where, text), "expected KIND:NAME (KIND one "
                     "of %s)" % ", ".join(COLLECT_KINDS))
            items.append((kind, name))
    pairs = []
    for kind, name in items:
        if kind not in COLLECT_KINDS:
            fail("%s %s:%s" % (where, kind, name), "unknown kind '%s' "
                 "(expected one of: %s)" % (kind, ", ".join(COLLECT_KINDS)))
        pairs.append((kind, name, "%s %s:%s" % (where, kind, name)))
    return pairs


# ---- the plan -------------------------------------------------------------

def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def overrides_id(overrides):
    """The run folder's name: a short hash of the run's overrides."""
    text = json.dumps([list(kv) for kv in overrides], separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def identity(case_sha256, overrides, version, vtk):
    """A run's identity: the case file's bytes (their hash), the resolved
    overrides, the engine's version and whether it writes VTK files."""
    text = json.dumps({"case": case_sha256, "set": [list(kv) for kv in
                                                    overrides],
                       "ancf": version, "vtk": bool(vtk)},
                      separators=(",", ":"), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def make_runs(case, fixed, axes, out_dir, version, vtk):
    """The runs: every point of the product of the axes, with the fixed
    overrides first. A key given twice, or two runs with the same
    overrides, is refused at its position."""
    if not axes:
        fail("campaign", "no grid, zip or samples: nothing to sweep")
    seen = {}
    for key, value in fixed:
        if key in seen:
            fail(value.where, "the key %s is given twice (also at %s)"
                 % (key, seen[key]))
        seen[key] = value.where
    for axis in axes:
        for key, value in zip(axis.keys, axis.rows[0]):
            if key in seen:
                fail(value.where, "the key %s is given twice (also at %s)"
                     % (key, seen[key]))
            seen[key] = value.where
    case_sha = sha256_file(case)
    runs, ids = [], {}
    for index, point in enumerate(itertools.product(*[a.rows for a in axes])):
        values = [(key, value) for key, value in fixed]
        for axis, row in zip(axes, point):
            values += list(zip(axis.keys, row))
        overrides = [(key, value.text) for key, value in values]
        run_id = overrides_id(overrides)
        if run_id in ids:
            where = next((v.where for _, v in values[len(fixed):]), "")
            fail(where, "runs %d and %d have the same overrides (%s): a "
                 "value is listed twice" % (ids[run_id], index, ", ".join(
                     "%s=%s" % kv for kv in overrides)))
        ids[run_id] = index
        runs.append({"index": index, "id": run_id, "case": case,
                     "case_sha256": case_sha, "set": overrides,
                     "dir": os.path.join(out_dir, "runs", run_id),
                     "identity": identity(case_sha, overrides, version, vtk)})
    return runs


def distinct_values(fixed, axes, limit=32):
    """The (key, Value) pairs to check before any run: every distinct value
    of a grid or zip key; of a sampled key its distinct values when few,
    else its smallest and largest draws."""
    out = []
    for axis in axes:
        for k, key in enumerate(axis.keys):
            values = {}
            for row in axis.rows:
                values.setdefault(row[k].text, row[k])
            chosen = list(values.values())
            if len(chosen) > limit:
                numeric = [v for v in chosen if _float(v.text) is not None]
                numeric.sort(key=lambda v: _float(v.text))
                chosen = [numeric[0], numeric[-1]] if numeric else chosen[:2]
            out += [(key, value) for value in chosen]
    return out


def _float(text):
    try:
        return float(text)
    except ValueError:
        return None
