#!/usr/bin/env python3
"""check_probe_kinds.py ANCF SRC OUT - the probe kinds of
docs/case-format.md ("probes") against closed forms and identities:

  1. tangent: on the semicircular cantilever closed into a circle by its
     end moment (cases/paper/semicircle_beam.yaml; Liu 2012 Sect. 6.2) the
     inextensible closed form bends the beam into an arc of constant
     curvature, so the tangent at arc length s turns by (1 + lambda) pi s/l
     from the root's +x: at the tip it points along
     (cos phi, sin phi, 0), phi = (1 + lambda) pi. Bound: 1e-2 rad, the
     reference table's 1% of l (tests/reference/semicircle_beam_closed_form.csv)
     taken as an angle;
  2. a tangent inside an element is d r / d xi of the element's own
     interpolation: it equals the direction of the central difference of
     two position probes at xi +- 1e-4 (difference error ~1e-9);
  3. normal: on the double shell pendulum (two half cylinders about y,
     cases/paper/double_shell_pendulum_6x4.yaml) the reference normal is
     radial: at a node exactly (|n . e_r| = 1 to 1e-12: the nodal
     gradients are the cylinder's), inside an element within the cubic
     Hermite interpolation's tangent error, angle <= c1 theta^3, c1 =
     sqrt(3)/216 (Birkhoff & Priver 1967), theta = pi/4 the element's arc;
     n is a unit vector orthogonal to the tangent at every row;
  4. reaction: the cantilever pinned at its loaded tip
     (tests/cases/cantilever_tip_load_pinned.yaml): the pin carries the
     whole load (the tip cannot move, the clamp carries nothing), so the
     force the joint applies to the beam is (0, +P, 0);
  5. nearest: {body, nearest: [x, y, z]} is the material point nearest to
     a position: on the semicircle (centre c = (0, R), R = 0.5, nodes every
     18 deg from -90 deg) a point on the inner normal of node 3 (-36 deg),
     c + 0.2 (cos, sin), has that node as its nearest point (the curve
     passes through the node with the arc's exact tangent and curvature
     radius R > 0.3), to the precision a minimisation of the distance
     has in double precision: d^2 changes by (1 - D/R) s^2 for a shift s,
     so s ~ D sqrt(eps / (1 - D/R)) = 7e-9 m for D = 0.3: bound 1e-8 m;
  6. bad input: a normal of a beam, a reaction of an unknown joint, an
     unknown kind: exit 2 at the probe's position.
"""
import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
fail = []


def with_probes(case, extra, name):
    text = open(os.path.join(src, case)).read()
    i = text.index("\nprobes:\n") + len("\nprobes:\n")
    path = os.path.join(out, name + ".yaml")
    # relative paths of the case (none here) would resolve against out/
    open(path, "w").write(text[:i] + extra + text[i:])
    return path


def run(path, d):
    r = subprocess.run([ancf, "run", path, "-o", d, "--quiet"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail.append(f"{path}: exit {r.returncode}: {r.stderr[:300]}")
        return []
    return list(csv.DictReader(open(os.path.join(d, "probes.csv"))))


def vec(row, name, comps):
    return [float(row[f"{name}.{c}"]) for c in comps]


# -- 1., 2. tangents on the semicircle ---------------------------------------
semi = with_probes("cases/paper/semicircle_beam.yaml",
                   "  tip_dir: {kind: tangent, body: beam, node: last}\n"
                   "  mid_dir: {kind: tangent, body: beam, element: 9, xi: [0.5]}\n"
                   "  mid_a: {body: beam, element: 9, xi: [0.4999]}\n"
                   "  mid_b: {body: beam, element: 9, xi: [0.5001]}\n"
                   "  near: {body: beam, nearest: [0.1618033988749895, 0.3824429495415054, 0]}\n",
                   "semicircle_tangents")
rows = run(semi, os.path.join(out, "semicircle"))
worst_angle = worst_fd = 0.0
for row in rows:
    lam = float(row["t"])
    phi = (1.0 + lam) * math.pi
    t = vec(row, "tip_dir", ["tx", "ty", "tz"])
    want = (math.cos(phi), math.sin(phi), 0.0)
    cosang = max(-1.0, min(1.0, sum(a * b for a, b in zip(t, want))))
    worst_angle = max(worst_angle, math.acos(cosang))
    a, b = vec(row, "mid_a", "xyz"), vec(row, "mid_b", "xyz")
    d = [y - x for x, y in zip(a, b)]
    n = math.sqrt(sum(x * x for x in d))
    m = vec(row, "mid_dir", ["tx", "ty", "tz"])
    worst_fd = max(worst_fd, max(abs(x / n - y) for x, y in zip(d, m)))
if rows:
    R, th = 0.5, math.radians(-36.0)
    want = (R * math.cos(th), R + R * math.sin(th), 0.0)
    got = vec(rows[0], "near", "xyz")
    d = math.dist(got, want)
    print(f"nearest point: {d:.2e} m from node 3 (bound 1e-8)")
    if d > 1e-8:
        fail.append(f"nearest point {got} is {d:.2e} m from node 3 {want}")
print(f"tangent at the tip vs the closed form: largest angle "
      f"{worst_angle:.2e} rad over {len(rows)} rows (bound 1e-2)")
print(f"tangent inside an element vs central difference of positions: "
      f"{worst_fd:.2e} (bound 1e-6)")
if not rows or worst_angle > 1e-2:
    fail.append(f"tip tangent {worst_angle:.2e} rad from the closed form")
if not rows or worst_fd > 1e-6:
    fail.append(f"element tangent differs from d r/d xi by {worst_fd:.2e}")

# -- 3. normals of the shells ----------------------------------------------------
shell = with_probes("cases/paper/double_shell_pendulum_6x4.yaml",
                    "  n_I: {kind: normal, body: shell_I, element: 5, xi: [0.3, 0.6]}\n"
                    "  t_I: {kind: tangent, body: shell_I, element: 5, xi: [0.3, 0.6]}\n"
                    "  p_I: {body: shell_I, element: 5, xi: [0.3, 0.6]}\n"
                    "  n_node: {kind: normal, body: shell_II, corner: i1j0}\n"
                    "  p_node: {body: shell_II, corner: i1j0}\n",
                    "shell_normals")
srows = run(shell, os.path.join(out, "shell"))
R = 0.15
if srows:
    r0 = srows[0]
    p = vec(r0, "p_I", "xyz")
    # shell_I: axis y through (R, ., 0): the radial direction in x-z
    er = [p[0] - R, 0.0, p[2]]
    ln = math.sqrt(er[0] ** 2 + er[2] ** 2)
    er = [x / ln for x in er]
    nI = vec(r0, "n_I", ["nx", "ny", "nz"])
    inside = math.acos(min(1.0, abs(sum(a * b for a, b in zip(nI, er)))))
    bound = math.sqrt(3) / 216 * (math.pi / 4) ** 3
    q = vec(r0, "p_node", "xyz")
    en = [q[0] - 3 * R, 0.0, q[2]]
    ln = math.sqrt(en[0] ** 2 + en[2] ** 2)
    nn = vec(r0, "n_node", ["nx", "ny", "nz"])
    radial = abs(sum(a * b / ln for a, b in zip(nn, en)))
    worst_orth = worst_unit = 0.0
    for row in srows:
        n = vec(row, "n_I", ["nx", "ny", "nz"])
        t = vec(row, "t_I", ["tx", "ty", "tz"])
        worst_unit = max(worst_unit, abs(math.sqrt(sum(x * x for x in n)) - 1))
        worst_orth = max(worst_orth, abs(sum(a * b for a, b in zip(n, t))))
    print(f"shell normal at t = 0: at a node |n . e_r| = {radial:.15f}; "
          f"inside an element {inside:.2e} rad from radial (bound "
          f"{bound:.2e}); over the run | |n| - 1 | <= {worst_unit:.1e}, "
          f"|n . t| <= {worst_orth:.1e}")
    if abs(radial - 1.0) > 1e-12 or inside > bound or worst_unit > 1e-12 \
            or worst_orth > 1e-12:
        fail.append("shell normal: not radial at t = 0, not unit or not "
                    "orthogonal to the tangent")

# -- 4. reaction of the pin ------------------------------------------------------
pinned = with_probes("tests/cases/cantilever_tip_load_pinned.yaml",
                     "  pin: {kind: reaction, joint: prop, body: beam}\n",
                     "pinned_reaction")
prow = run(pinned, os.path.join(out, "pinned"))
if prow:
    E, h, L = 2.1e11, 0.01, 1.0
    P = 1e-4 * E * h ** 4 / 12 / L ** 2
    f = vec(prow[-1], "pin", ["fx", "fy", "fz"])
    err = max(abs(f[0]), abs(f[1] - P), abs(f[2])) / P
    print(f"pin reaction {f} N, P = {P:.6g} N: relative error {err:.1e}")
    if err > 1e-8:
        fail.append(f"pin reaction {f} is not (0, {P}, 0)")

# -- 5. bad input -----------------------------------------------------------------
for label, extra, needle in (
        ("a normal of a beam",
         "  bad: {kind: normal, body: beam, element: 0, xi: [0.5]}\n",
         "has no cross-section frame"),
        ("a reaction of an unknown joint",
         "  bad: {kind: reaction, joint: nope, body: beam}\n",
         "no joint named 'nope'"),
        ("an unknown kind", "  bad: {kind: speed, body: beam, node: last}\n",
         "unknown probe kind 'speed'")):
    path = with_probes("tests/cases/cantilever_tip_load_pinned.yaml", extra,
                       "bad")
    r = subprocess.run([ancf, "check", path], capture_output=True, text=True)
    ok = r.returncode == 2 and needle in r.stderr and "bad.yaml:" in r.stderr
    print(f"{label}: exit {r.returncode}")
    if not ok:
        fail.append(f"{label}: exit {r.returncode}, {r.stderr.strip()[:200]}")

finish(fail)
