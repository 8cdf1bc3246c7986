#!/usr/bin/env python3
"""check_layers.py SRC_DIR - the include graph of the project follows its
layers (docs/architecture.md):

    0  engine/base                      status, options, timing, time functions
    1  elements, constraints,           element types, constraint kinds,
       engine/linalg                    sparse direct solvers
    2  engine/core                      scene, constraint set, assembly
    3  engine/solvers                   the solvers and their registry
    4  engine/case                      case loader, YAML tree, expressions,
                                        mesh generators
    5  engine/output                    probes, summary, VTU/PVD, checkpoints
    6  include/ancf                     the installed header (it includes
                                        nothing of the engine)
    7  engine/api                       one run of a case (ancf.h), the
                                        stepping interface (sim.c)
    8  engine/cli                       the `ancf` command

A source or header may include ("...") headers of its own folder and of
lower layers only: an include that goes up a layer, or sideways into
another folder of the same layer (elements <-> constraints <-> linalg), is
reported, and so is any cycle among the project's headers. Exits 1 on any
finding, 0 otherwise. `--self-test` also checks that an added back edge
(a core header including a solver header) is found.
"""
import os
import re
import sys

LAYERS = [
    ("engine/base", 0),
    ("elements", 1),
    ("constraints", 1),
    ("engine/linalg", 1),
    ("engine/core", 2),
    ("engine/solvers", 3),
    ("engine/case", 4),
    ("engine/output", 5),
    ("include/ancf", 6),
    ("engine/api", 7),
    ("engine/cli", 8),
]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def folder_of(path):
    for prefix, layer in LAYERS:
        if path == prefix or path.startswith(prefix + "/"):
            return prefix, layer
    return None, None


def project_files(src):
    out = []
    for prefix, _ in LAYERS:
        root = os.path.join(src, prefix)
        for dirpath, _, names in os.walk(root):
            for n in names:
                if n.endswith((".c", ".h")):
                    out.append(os.path.relpath(os.path.join(dirpath, n), src))
    return sorted(out)


def includes(src, path, extra):
    text = extra.get(path)
    if text is None:
        with open(os.path.join(src, path), encoding="utf-8") as f:
            text = f.read()
    return INCLUDE.findall(text)


def check(src, extra=None):
    """Findings (list of strings) for the tree at src; extra maps a path to
    replacement text (the self-test's back edge)."""
    extra = extra or {}
    findings, graph = [], {}
    for path in project_files(src):
        folder, layer = folder_of(path)
        graph[path] = []
        for inc in includes(src, path, extra):
            if not os.path.exists(os.path.join(src, inc)):
                findings.append(f"{path}: includes \"{inc}\", which is not a "
                                "project path (includes are root-relative)")
                continue
            f2, l2 = folder_of(inc)
            if f2 is None:
                findings.append(f"{path}: includes \"{inc}\", outside the layers")
                continue
            graph[path].append(inc)
            if l2 > layer:
                findings.append(f"{path} (layer {layer}, {folder}) includes "
                                f"\"{inc}\" (layer {l2}, {f2}): an include "
                                "that goes up a layer")
            elif l2 == layer and f2 != folder:
                findings.append(f"{path} ({folder}) includes \"{inc}\" ({f2}): "
                                "two folders of the same layer must not "
                                "depend on each other")
    # cycles among headers (depth-first search, colours)
    colour, stack = {}, []

    def visit(node):
        colour[node] = 1
        stack.append(node)
        for nxt in graph.get(node, []):
            if colour.get(nxt) == 1:
                cyc = stack[stack.index(nxt):] + [nxt]
                findings.append("include cycle: " + " -> ".join(cyc))
            elif colour.get(nxt) is None:
                visit(nxt)
        stack.pop()
        colour[node] = 2

    for node in sorted(graph):
        if colour.get(node) is None:
            visit(node)
    return findings


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    src = args[0] if args else os.path.join(os.path.dirname(__file__), "..")
    findings = check(src)
    for f in findings:
        print("FAIL:", f)
    print(f"{len(project_files(src))} files checked against {len(LAYERS)} "
          f"folders in {len({l for _, l in LAYERS})} layers: {len(findings)} finding(s)")
    ok = not findings
    if "--self-test" in sys.argv:
        # the check must see a back edge: the scene including a solver header
        path = "engine/core/scene.h"
        with open(os.path.join(src, path), encoding="utf-8") as f:
            text = f.read()
        bad = text.replace('#include "engine/base/status.h"',
                           '#include "engine/base/status.h"\n'
                           '#include "engine/solvers/solver.h"', 1)
        seen = check(src, {path: bad})
        up = [f for f in seen if f.startswith(path) and "up a layer" in f]
        cyc = [f for f in seen if f.startswith("include cycle")]
        print(f"self-test: a back edge {path} -> engine/solvers/solver.h "
              f"gives {len(up)} up-a-layer and {len(cyc)} cycle finding(s)")
        if not up or not cyc:
            print("FAIL: the self-test's back edge was not found")
            ok = False
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
