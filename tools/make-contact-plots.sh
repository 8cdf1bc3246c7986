#!/usr/bin/env bash
# Regenerates the plots of docs/contact.md from runs of the contact checks'
# cases (the same cases and settings as tests/check_contact.py):
#   docs/contact/capstan_ratio.svg      T2 / T1 at gross slip against
#                                       exp(mu theta), 6 cases
#   docs/contact/capstan_line_load.svg  the line load along the wrap
#                                       (mu = 0.3, theta = 180 deg) against
#                                       T1 exp(mu phi) / R
#   docs/contact/incline.svg            the rod's position against
#                                       g (sin - mu cos) t^2 / 2
# usage: tools/make-contact-plots.sh [BUILD_DIR]   (default build; about 10 s)
set -euo pipefail
cd "$(dirname "$0")/.."
ANCF=${1:-build}/ancf
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for mu in 0.1 0.3 0.5; do
  for th in 90 180; do
    sets=(--set parameters.mu=$mu --set parameters.theta_deg=$th
          --set parameters.pull=0.012)
    [ "$mu $th" = "0.3 180" ] && sets+=(--set output.vtk=true)
    "$ANCF" run cases/contact/capstan.yaml -o "$work/cap_${mu}_$th" --quiet "${sets[@]}"
  done
done
"$ANCF" run cases/contact/incline_slide.yaml -o "$work/incline" --quiet
/usr/bin/python3 - "$work" <<'PY'
import csv, glob, math, os, sys
sys.path.insert(0, "tests")
from vtu_read import read_vtu
work = sys.argv[1]
with open(os.path.join(work, "ratio.dat"), "w") as f:
    for mu in (0.1, 0.3, 0.5):
        for th in (90, 180):
            rows = list(csv.DictReader(open(os.path.join(work, f"cap_{mu}_{th}", "probes.csv"))))
            a1 = math.radians(90 - th)
            T2 = max(float(r["pulled.fx"]) * -math.cos(a1) + float(r["pulled.fz"]) * math.sin(a1) for r in rows)
            f.write(f"{mu * math.radians(th)} {T2 / 1000.0}\n")
rows = list(csv.DictReader(open(os.path.join(work, "cap_0.3_180", "probes.csv"))))
T2 = [-float(r["pulled.fz"]) for r in rows]
k = max(range(len(T2)), key=lambda i: T2[i])
v = read_vtu(sorted(glob.glob(os.path.join(work, "cap_0.3_180", "vtk", "*.vtu")))[k])
P = v["arrays"]["Points"][next(iter(v["arrays"]["Points"]))][1]
p = v["arrays"]["PointData"]["contact_pressure"][1]
with open(os.path.join(work, "load.dat"), "w") as f:
    for i in sorted(range(v["npoints"]), key=lambda i: math.atan2(P[3 * i], P[3 * i + 2])):
        phi = math.pi / 2 - math.atan2(P[3 * i], P[3 * i + 2])
        f.write(f"{math.degrees(phi)} {p[i]}\n")
rows = list(csv.DictReader(open(os.path.join(work, "incline", "probes.csv"))))
with open(os.path.join(work, "incline.dat"), "w") as f:
    for r in rows:
        f.write(f"{r['t']} {r['end.x']}\n")
PY
gnuplot <<EOF2
set terminal svg size 640,420 font "sans,12"
set output "docs/contact/capstan_ratio.svg"
set xlabel "mu theta"
set ylabel "T2 / T1 at gross slip"
set key top left
plot exp(x) title "exp(mu theta) (Euler-Eytelwein)" lw 2, \
     "$work/ratio.dat" with points pt 7 ps 1.2 title "ancf (capstan.yaml)"
set output "docs/contact/capstan_line_load.svg"
set xlabel "phi (deg from the held end)"
set ylabel "line load p (N/m)"
set xrange [0:180]
plot 1000*exp(0.3*x*pi/180)/0.505 title "T1 exp(mu phi) / R" lw 2, \
     "$work/load.dat" with points pt 7 ps 0.5 title "ancf contact_pressure (VTU)"
set output "docs/contact/incline.svg"
set xlabel "t (s)"
set ylabel "x of the rod's end (m)"
set xrange [*:*]
set key top left
a = 9.81*(sin(pi/6) - 0.3*cos(pi/6))
plot a*x**2/2 title "g (sin alpha - mu cos alpha) t^2 / 2" lw 2, \
     "$work/incline.dat" with points pt 7 ps 0.6 title "ancf (incline_slide.yaml)"
EOF2
echo "docs/contact/*.svg written" >&2
