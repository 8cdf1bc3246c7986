#!/usr/bin/env python3
"""check_docs_kinds.py ANCF SRC - every name a case file may use, as the
engine's registries give it (`ancf kinds`: element types, body types,
joints, loads, force elements, friction laws, contact primitives, solvers,
probe kinds), is documented in docs/case-format.md:
  - its "Kinds" table lists exactly the registries' names, category by
    category (a name missing there, or one no longer registered, fails;
    tools/make-kinds-table.sh prints the table from the registries);
  - every name also appears in a code span (`...`) of the rest of the
    document, where its keys are described.
Also, no table of docs/case-format.md is split by a blank line (a row after
a blank line that does not start a new table with its header and
separator does not render as part of the table above), and the messages
of the loader list the registries' names, never a list written by hand:
an unknown joint, body type, probe kind and solver each name every
registered kind. `--self-test` checks that a missing name and a split
table are found.
"""
import os
import re
import subprocess
import sys
import tempfile


def registry(ancf):
    out = subprocess.run([ancf, "kinds"], capture_output=True, text=True,
                         check=True).stdout
    kinds = {}
    for line in out.splitlines():
        cat, names = line.split(":", 1)
        kinds[cat.strip()] = [n.strip() for n in names.split(",") if n.strip()]
    return kinds


KINDS_ROW = re.compile(r"^\|\s*`(\w+)`\s*\|(.*?)\|")


def kinds_table(text):
    """{category: [names]} of the "## Kinds" section's table, and the text
    without that section."""
    start = text.find("\n## Kinds\n")
    if start < 0:
        return None, text
    end = text.find("\n## ", start + 1)
    section = text[start:end if end > 0 else len(text)]
    table = {}
    for line in section.splitlines():
        m = KINDS_ROW.match(line)
        if m:
            table[m.group(1)] = re.findall(r"`(\w+)`", m.group(2))
    return table, text[:start] + (text[end:] if end > 0 else "")


def findings(kinds, text):
    out = []
    table, rest = kinds_table(text)
    if table is None:
        return ["docs/case-format.md has no '## Kinds' section"]
    words = set()
    # the examples (fenced blocks) count whole; elsewhere the code spans,
    # line by line
    for block in re.findall(r"^```[^\n]*\n(.*?)^```", rest, re.M | re.S):
        words.update(re.findall(r"\w+", block))
    prose = re.sub(r"^```[^\n]*\n.*?^```", "", rest, flags=re.M | re.S)
    for line in prose.splitlines():
        for span in re.findall(r"`([^`]+)`", line):
            words.update(re.findall(r"\w+", span))
    for cat, names in kinds.items():
        listed = table.get(cat)
        if listed is None:
            out.append(f"the Kinds table has no row for '{cat}'")
        elif listed != names:
            out.append(f"the Kinds table's '{cat}' row lists {listed}, the "
                       f"registry {names}")
        for n in names:
            if n not in words:
                out.append(f"{cat} '{n}' is in the registry but in no code "
                           "span of docs/case-format.md outside the Kinds "
                           "table (document its keys)")
    for cat in table:
        if cat not in kinds:
            out.append(f"the Kinds table has a row '{cat}' that is not a "
                       "registry category")
    lines = text.splitlines()
    for i in range(2, len(lines)):
        if lines[i].startswith("|") and lines[i - 1].strip() == "" and \
                lines[i - 2].startswith("|"):
            sep = lines[i + 1] if i + 1 < len(lines) else ""
            if not re.match(r"^\|\s*:?-{3,}", sep):
                out.append(f"docs/case-format.md:{i + 1}: a table row after "
                           "a blank line: the table is split")
    return out


def message_lists(ancf, kinds):
    """The loader's messages for an unknown kind list every registered
    name (a list by hand goes stale)."""
    base = """case: kinds
materials: {m: {E: 1e9, nu: 0, rho: 1000}}
bodies:
  - {name: b, type: BODY, material: m, section: {A: 1e-4, I: 1e-10},
     start: [0, 0, 0], end: [1, 0, 0], elements: 2}
joints: [{type: JOINT, at: {point: [0, 0, 0]}, to: ground}]
solver: {type: SOLVER, t_end: 0.01, output_interval: 0.01}
probes: {p: {kind: PROBE, point: [1, 0, 0]}}
"""
    good = {"BODY": "beam_line", "JOINT": "spherical",
            "SOLVER": "generalized_alpha", "PROBE": "position"}
    cats = {"BODY": "body", "JOINT": "joint", "SOLVER": "solver",
            "PROBE": "probe"}
    out = []
    with tempfile.TemporaryDirectory() as d:
        for slot, cat in cats.items():
            text = base
            for k, v in good.items():
                text = text.replace(k, "no_such_kind" if k == slot else v)
            path = os.path.join(d, slot + ".yaml")
            with open(path, "w") as f:
                f.write(text)
            r = subprocess.run([ancf, "check", path], capture_output=True,
                               text=True)
            listed = ", ".join(kinds[cat])
            ok = r.returncode == 2 and listed in r.stderr
            print(f"{'ok  ' if ok else 'FAIL'} an unknown {cat} lists "
                  f"{listed}: {r.stderr.strip()[:200]}")
            if not ok:
                out.append(f"an unknown {cat}: the message does not list the "
                           f"registry's names: {r.stderr.strip()}")
    return out


def main():
    ancf, src = sys.argv[1], sys.argv[2]
    with open(os.path.join(src, "docs", "case-format.md"),
              encoding="utf-8") as f:
        text = f.read()
    kinds = registry(ancf)
    n = sum(len(v) for v in kinds.values())
    found = findings(kinds, text) + message_lists(ancf, kinds)
    for f in found:
        print("FAIL:", f)
    print(f"{n} names in {len(kinds)} categories checked against "
          f"docs/case-format.md: {len(found)} finding(s)")
    ok = not found
    if "--self-test" in sys.argv:
        extra = dict(kinds)
        extra["joint"] = kinds["joint"] + ["no_such_joint_kind"]
        split = text + "\n| a | b |\n| --- | --- |\n| 1 | 2 |\n\n| 3 | 4 |\n"
        caught = (len(findings(extra, text)) - len(findings(kinds, text)),
                  len(findings(kinds, split)) - len(findings(kinds, text)))
        print(f"self-test: a missing name gives {caught[0]}, a split table "
              f"{caught[1]} finding(s)")
        ok = ok and caught[0] >= 1 and caught[1] == 1
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


sys.exit(main())
