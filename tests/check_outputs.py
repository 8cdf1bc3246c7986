#!/usr/bin/env python3
"""Checks a run's outputs are complete and readable: summary.json parses and
says ok, probes.csv has one row per converged step (steps + the initial
state) with finite numbers, the .pvd lists VTU files that exist and read
(tests/vtu_read.py: ASCII or appended zlib) with the declared number of
points and cells.
Usage: check_outputs.py ANCF CASE OUT_DIR [--set KEY=VALUE ...]"""
import json, math, os, subprocess, sys
import xml.etree.ElementTree as ET
from checklib import finish
from vtu_read import read_vtu

ancf, case, out = sys.argv[1:4]
r = subprocess.run([ancf, "run", case, "-o", out, "--quiet"] + sys.argv[4:])
fail = []
if r.returncode != 0:
    fail.append(f"run exit code {r.returncode}")
s = json.load(open(os.path.join(out, "summary.json")))
if s["status"] != "ok":
    fail.append("status " + s["status"])
rows = [l.strip().split(",") for l in open(os.path.join(out, "probes.csv"))]
header, data = rows[0], rows[1:]
if len(data) != s["steps"] + 1:
    fail.append(f"probes.csv has {len(data)} rows, expected steps+1 = {s['steps'] + 1}")
for row in data:
    if len(row) != len(header) or not all(math.isfinite(float(v)) for v in row):
        fail.append("bad probes.csv row: " + ",".join(row))
        break
vtk = os.path.join(out, "vtk")
pvd = [f for f in os.listdir(vtk) if f.endswith(".pvd")]
if len(pvd) != 1:
    fail.append(f"expected one .pvd in {vtk}, found {pvd}")
else:
    sets = ET.parse(os.path.join(vtk, pvd[0])).getroot().find("Collection").findall("DataSet")
    if len(sets) != len(data):
        fail.append(f"pvd lists {len(sets)} files for {len(data)} steps")
    for d in sets:
        v = read_vtu(os.path.join(vtk, d.get("file")))
        npts, ncells = v["npoints"], v["ncells"]
        pts = v["arrays"]["Points"]["Points"][1]
        types = v["arrays"]["Cells"]["types"][1]
        if len(pts) != 3 * npts or len(types) != ncells or ncells == 0:
            fail.append(f"{d.get('file')}: {len(pts)} coordinates for {npts} points, {len(types)} types for {ncells} cells")
            break
print(f"{case}: {len(data)} probe rows, {len(pvd) and len(sets)} VTU files checked")
finish(fail)
