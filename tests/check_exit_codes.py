#!/usr/bin/env python3
"""check_exit_codes.py ANCF SRC OUT [--sanitized] - every exit code of `ancf`
is provoked and is the one documented, and the documentation agrees:

  0  ok                 `ancf check` of a valid case
  1  solve stopped      a load jump the static solver cannot follow
                        (tests/cases/solve_failure_load_jump.yaml)
  2  bad input          an unknown key, and an unknown option
  3  out of tolerance   the cantilever with E x 1.01 against its closed form;
                        an upright pendulum under stability.require_stable
                        (tests/cases/stability_pendulum.yaml)
  4  output error       -o under a path that is not a directory (/dev/null/x)
  5  out of memory      a 1e6-element beam under `ulimit -v 120000` (skipped
                        with --sanitized: AddressSanitizer reserves more
                        virtual memory than that limit allows by itself)
  6  internal error     not reachable from any input (it marks a violated
                        invariant of the library); its row is checked in the
                        tables only

The table of `ancf --help` and the one in README.md must list exactly these
codes with the same numbers. Also: every verb answers --help, --version
prints the version, and compare refuses a missing table before it runs.
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
sanitized = "--sanitized" in sys.argv
os.makedirs(out, exist_ok=True)
fail = []


def expect(code, what, args, shell=False):
    r = subprocess.run(args, capture_output=True, text=True, shell=shell,
                       timeout=600)
    ok = r.returncode == code
    print(f"{'ok  ' if ok else 'FAIL'} exit {r.returncode} (want {code}): {what}")
    if not ok:
        fail.append(f"{what}: exit {r.returncode}, expected {code}; stderr: "
                    f"{r.stderr.strip()[:300]}")
    return r


cases = os.path.join(src, "cases")
ref = os.path.join(src, "tests", "reference")
expect(0, "check of a valid case",
       [ancf, "check", os.path.join(cases, "paper", "semicircle_beam.yaml")])
expect(1, "a solve that stops",
       [ancf, "run", os.path.join(src, "tests", "cases",
                                  "solve_failure_load_jump.yaml"),
        "-o", os.path.join(out, "solve"), "--quiet"])
expect(2, "an unknown key",
       [ancf, "check", os.path.join(src, "tests", "bad_input",
                                    "02_unknown_body_key.yaml")])
expect(2, "an unknown option", [ancf, "run", "--no-such-option"])
expect(3, "out of tolerance",
       [ancf, "compare", os.path.join(cases, "benchmarks",
                                      "cantilever_tip_load.yaml"),
        os.path.join(ref, "cantilever_tip_load_closed_form.csv"),
        "-o", os.path.join(out, "tolerance"), "--set",
        "materials.steel.E=1.01*E"])
expect(3, "an unstable static equilibrium under require_stable",
       [ancf, "run", os.path.join(src, "tests", "cases",
                                  "stability_pendulum.yaml"),
        "-o", os.path.join(out, "unstable"), "--quiet", "--set",
        "stability.require_stable=true"])
r = expect(4, "an output directory that cannot be made",
           [ancf, "run", os.path.join(cases, "paper", "semicircle_beam.yaml"),
            "-o", "/dev/null/x", "--quiet"])
if "results up to" in r.stderr:
    fail.append("after an output error the CLI still points at the results")
if sanitized:
    print("skip exit 5 (out of memory): ulimit -v and AddressSanitizer do "
          "not go together")
else:
    # the set-up checks off (limits.*), so that the allocation itself fails
    cmd = ("ulimit -v 120000; exec '%s' run '%s' --set bodies.0.elements=1000000 "
           "--set limits.check_geometry=false --set limits.max_memory=1e18 "
           "-o '%s' --quiet" % (ancf, os.path.join(cases, "paper",
                                                   "semicircle_beam.yaml"),
                                os.path.join(out, "memory")))
    expect(5, "out of memory (1e6 elements under ulimit -v 120000)",
           ["bash", "-c", cmd])

# the tables: --help and README.md
want = {0, 1, 2, 3, 4, 5, 6}
helptext = subprocess.run([ancf, "--help"], capture_output=True,
                          text=True).stdout
block = helptext.split("exit codes:")[1].split("\n\n")[0]
help_codes = {int(m) for m in re.findall(r"^\s+(\d+)\s+\S", block, re.M)}
readme = open(os.path.join(src, "README.md"), encoding="utf-8").read()
table = readme.split("Exit codes")[1].split("\n\n")[1]
readme_codes = {int(m) for m in re.findall(r"^\|\s*(\d+)\s*\|", table, re.M)}
print(f"--help lists {sorted(help_codes)}, README.md lists "
      f"{sorted(readme_codes)}")
if help_codes != want:
    fail.append(f"ancf --help lists exit codes {sorted(help_codes)}")
if readme_codes != want:
    fail.append(f"README.md lists exit codes {sorted(readme_codes)}")

# every verb has --help (exit 0, its usage on stdout); --version
for verb in ("run", "check", "compare", "bench"):
    r = subprocess.run([ancf, verb, "--help"], capture_output=True, text=True)
    if r.returncode != 0 or not r.stdout.startswith(f"usage: ancf {verb}"):
        fail.append(f"ancf {verb} --help: exit {r.returncode}, "
                    f"{(r.stdout + r.stderr)[:120]!r}")
r = subprocess.run([ancf, "--version"], capture_output=True, text=True)
if r.returncode != 0 or not re.match(r"ancf \d+\.\d+\.\d+$", r.stdout.strip()):
    fail.append(f"ancf --version: {r.stdout!r}")
# compare refuses a missing table before it runs the case (nothing written)
nowhere = os.path.join(out, "compare_missing_table")
r = subprocess.run([ancf, "compare", os.path.join(cases, "paper",
                                                  "semicircle_beam.yaml"),
                    os.path.join(out, "missing.csv"), "-o", nowhere],
                   capture_output=True, text=True)
print(f"compare with a missing table: exit {r.returncode}")
if r.returncode != 2 or "missing.csv" not in r.stderr or \
        os.path.exists(nowhere):
    fail.append("ancf compare with a missing table: not refused before the "
                f"run (exit {r.returncode})")
finish(fail)
