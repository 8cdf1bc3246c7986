#!/usr/bin/env python3
"""check_capabilities.py SRC - the case loader decides what the active
solver can take in one place, engine/case/case_capability.c
(case_require_solver), so that a new solver's flags (engine/solvers/
solver.h) decide everything the loader and `ancf check` accept: no other
loader file tests a capability flag (ANCF_SOLVER_DYNAMIC,
ANCF_SOLVER_HANDLES_*, ANCF_SOLVER_REPORTS_*) of a solver for acceptance. The tests that are not
acceptance decisions are listed here with their reason; a new one fails
this check until it goes through case_require_solver or is listed.
`--self-test` checks that an added test is found.
"""
import os
import re
import sys

FLAG = re.compile(r"flags\s*&\s*(ANCF_SOLVER_(?:DYNAMIC|HANDLES_\w+|REPORTS_\w+))")
# (file, flag, a piece of its line): not an acceptance decision
ALLOWED = [
    ("case_contacts.c", "ANCF_SOLVER_DYNAMIC",
     "the contact law's default damping depends on it"),
    ("case_solver.c", "ANCF_SOLVER_DYNAMIC",
     "bench solvers: a solver named in bench:, not the active one"),
]


def findings(src, extra=None):
    out = []
    folder = os.path.join(src, "engine", "case")
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".c") or name == "case_capability.c":
            continue
        with open(os.path.join(folder, name), encoding="utf-8") as f:
            text = f.read()
        if extra and name in extra:
            text += extra[name]
        flags = FLAG.findall(text)
        allowed = [a for a in ALLOWED if a[0] == name]
        for flag in sorted(set(flags)):
            n = flags.count(flag)
            ok = sum(1 for a in allowed if a[1] == flag)
            if n > ok:
                out.append(f"engine/case/{name}: tests {flag} {n} time(s), "
                           f"{ok} listed: decide capabilities through "
                           "case_require_solver (case_capability.c)")
    return out


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "."
    found = findings(src)
    for f in found:
        print("FAIL:", f)
    ok = not found
    extra = {"case_joints.c": "\nif (S->flags & ANCF_SOLVER_HANDLES_JOINTS)"}
    caught = findings(src, extra)
    print(f"self-test: an added flag test in case_joints.c gives "
          f"{len(caught) - len(found)} finding(s)")
    ok = ok and len(caught) == len(found) + 1
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


sys.exit(main())
