#!/usr/bin/env python3
"""check_vtk_output.py ANCF SRC OUT - the VTU output reads in meshio and in
VTK (Debian's python3-meshio and python3-vtk9; exit 77, skipped, without
them) and holds what docs/case-format.md ("output") says:

  1. beams as VTK_LINE cells (meshio drops poly-lines), shells as quads;
     cell data body_id, element_id, element_type; point data displacement,
     velocity, the element types' strain measures and
     strain_energy_density; FieldData TimeValue = the row's t;
  2. the point at the end of the beam's last element is the tip probe of
     probes.csv (same run, same row);
  3. binary (appended, zlib; the default) and ASCII hold the same values
     (to ASCII's 10 significant digits);
  4. output.vtk_shells: surface gives one grid of (nx g + 1)(ny g + 1)
     points per shell body, at the same places as the per-element points;
  5. the velocity agrees with the central difference of the positions of
     the neighbouring rows (dt = 1e-3 s; the difference's error is
     O(dt^2 |r'''|): bound 1e-3 relative to the largest speed);
  6. a fresh run removes the .vtu / .pvd files an earlier run left in vtk/.
"""
import csv
import glob
import os
import shutil
import subprocess
import sys

try:
    import meshio
    import numpy as np
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as e:
    print(f"skip: {e} (install python3-meshio python3-vtk9 python3-numpy)")
    sys.exit(77)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checklib import finish  # noqa: E402

ancf, src, out = sys.argv[1:4]
fail = []
PENDULUM = os.path.join(src, "cases", "benchmarks", "flexible_pendulum.yaml")
SHELLS = os.path.join(src, "cases", "paper", "double_shell_pendulum_6x4.yaml")


def run(case, d, *sets, keep=False):
    if not keep:
        shutil.rmtree(d, ignore_errors=True)
    cmd = [ancf, "run", case, "-o", d, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        fail.append(f"{case} {sets}: exit {r.returncode}: {r.stderr[:300]}")
    return sorted(glob.glob(os.path.join(d, "vtk", "*.vtu")))


def vtk_read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


# -- 1., 2. beams ------------------------------------------------------------
d = os.path.join(out, "beam")
files = run(PENDULUM, d, "solver.t_end=0.05")
m = meshio.read(files[-1])
kinds = {c.type for c in m.cells}
if kinds != {"line"}:
    fail.append(f"beam cells in meshio: {kinds}, expected line")
for name in ("displacement", "velocity", "axial_strain", "curvature",
             "strain_energy_density"):
    if name not in m.point_data:
        fail.append(f"beam VTU: no point data '{name}' in meshio")
for name in ("body_id", "element_id", "element_type"):
    if name not in m.cell_data:
        fail.append(f"beam VTU: no cell data '{name}'")
g = vtk_read(files[-1])
if g.GetNumberOfCells() != m.cells[0].data.shape[0]:
    fail.append("VTK and meshio disagree on the number of cells")
rows = list(csv.DictReader(open(os.path.join(d, "probes.csv"))))
last = rows[-1]
tip = np.array([float(last[f"tip.{c}"]) for c in "xyz"])
pts = vtk_to_numpy(g.GetPoints().GetData())
t_field = vtk_to_numpy(g.GetFieldData().GetArray("TimeValue"))[0]
if abs(t_field - float(last["t"])) > 1e-12:
    fail.append(f"TimeValue {t_field} is not the last row's t {last['t']}")
# the last element's last sample point
err = np.linalg.norm(pts[-1] - tip)
print(f"beam: {g.GetNumberOfCells()} line cells; end point vs tip probe "
      f"{err:.2e} m")
if err > 1e-9:
    fail.append(f"the beam's end point is {err:.2e} m from the tip probe")

# -- 3. binary and ASCII -----------------------------------------------------
da = os.path.join(out, "beam_ascii")
files_a = run(PENDULUM, da, "solver.t_end=0.05", "output.vtk_format=ascii")
if open(files_a[-1], "rb").read().find(b'format="ascii"') < 0:
    fail.append("output.vtk_format=ascii did not write ASCII arrays")
ma = meshio.read(files_a[-1])
worst = 0.0
for name in m.point_data:
    a, b = np.asarray(ma.point_data[name]), np.asarray(m.point_data[name])
    scale = max(np.abs(b).max(), 1e-300)
    worst = max(worst, np.abs(a - b).max() / scale)
print(f"ASCII vs binary: largest difference {worst:.1e} of each field's size")
if worst > 1e-9:
    fail.append(f"ASCII and binary VTU differ by {worst:.1e}")
size_a = os.path.getsize(files_a[-1])
size_b = os.path.getsize(files[-1])
print(f"  sizes: ASCII {size_a} B, binary {size_b} B")

# -- 4. shells: per element and as surfaces ------------------------------------
de = os.path.join(out, "shell_elements")
fe = run(SHELLS, de, "solver.t_end=0.02")
ds = os.path.join(out, "shell_surface")
fs = run(SHELLS, ds, "solver.t_end=0.02", "output.vtk_shells=surface")
me, ms = meshio.read(fe[-1]), meshio.read(fs[-1])
g_per = 4  # vtk_samples 8 / 2
nx, ny = 6, 4
want = 2 * (nx * g_per + 1) * (ny * g_per + 1)
print(f"shells: {len(me.points)} points per element, {len(ms.points)} as "
      f"surfaces (expected {want})")
if len(ms.points) != want:
    fail.append(f"vtk_shells: surface has {len(ms.points)} points, expected "
                f"{want}")
if {c.type for c in ms.cells} != {"quad"} or \
        sum(c.data.shape[0] for c in ms.cells) != \
        sum(c.data.shape[0] for c in me.cells):
    fail.append("surface and per-element shells have different quads")
# every surface point is one of the per-element points
pe = np.round(me.points, 9)
known = {tuple(p) for p in pe}
missing = sum(tuple(p) not in known for p in np.round(ms.points, 9))
if missing:
    fail.append(f"{missing} surface points are not per-element points")
for name in ("membrane_strain_11", "curvature_22", "strain_energy_density"):
    if name not in ms.point_data:
        fail.append(f"shell VTU: no point data '{name}'")

# -- 5. velocity -------------------------------------------------------------
dv = os.path.join(out, "velocity")
fv = run(PENDULUM, dv, "solver.t_end=0.4", "solver.output_interval=1e-3",
         "output.vtk_every=1")
a, b, c = (meshio.read(fv[i]) for i in (299, 300, 301))
dt = 1e-3
fd = (c.points - a.points) / (2 * dt)
vel = np.asarray(b.point_data["velocity"])
rel = np.abs(fd - vel).max() / np.abs(vel).max()
print(f"velocity vs central difference of positions: {rel:.1e} of the "
      f"largest speed {np.abs(vel).max():.3f} m/s")
if rel > 1e-3:
    fail.append(f"the VTU velocity differs from the positions' central "
                f"difference by {rel:.1e}")

# -- 6. stale files ------------------------------------------------------------
stale = [os.path.join(d, "vtk", "older_000999.vtu"),
         os.path.join(d, "vtk", "older.pvd")]
for f in stale:
    open(f, "w").write("stale")
run(PENDULUM, d, "solver.t_end=0.02", keep=True)
left = [f for f in stale if os.path.exists(f)]
if left:
    fail.append(f"a fresh run left earlier files: {left}")

finish(fail)
