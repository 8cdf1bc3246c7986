#!/usr/bin/env bash
# Regenerates the plots of docs/continuation.md (docs/continuation/*.svg,
# *.png): the snapping hinged roof (arc length) against Sze et al. (2004),
# and the pull-out cylinder near its snap, arc length against load control.
# Usage (after building into build/): tools/make-continuation-plots.sh [build/ancf]
# About two minutes on a 2-core machine (the two 16x24 pull-out runs).
set -eu
cd "$(dirname "$0")/.."
ancf=${1:-build/ancf}
out=out/continuation
mkdir -p "$out" docs/continuation
"$ancf" run cases/benchmarks/snapping_roof.yaml -o "$out/roof" --quiet
"$ancf" run cases/benchmarks/snapping_roof.yaml -o "$out/roof_thin" --quiet --set parameters.h=6.35
"$ancf" run cases/paper/pullout_cylinder_16x24_arc_length.yaml -o "$out/pullout_arc" --quiet
"$ancf" run cases/paper/pullout_cylinder_16x24.yaml -o "$out/pullout_load" --quiet --set output.vtk=false
# reference tables without comments, for gnuplot
grep -v '^#' tests/reference/sze2004_hinged_roof_h12.7.csv | tail -n +2 > "$out/roof_ref.dat"
grep -v '^#' tests/reference/sze2004_hinged_roof_h6.35.csv | tail -n +2 > "$out/roof_thin_ref.dat"
grep -v '^#' tests/reference/sze2004_pullout_cylinder_arc_length.csv | tail -n +2 > "$out/pullout_ref.dat"
col() { # probes.csv column number of a name
  head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1
}
cuz=$(col "$out/roof/probes.csv" C.uz)
bux=$(col "$out/pullout_arc/probes.csv" B.ux)
auz=$(col "$out/pullout_arc/probes.csv" A.uz)
cux=$(col "$out/pullout_arc/probes.csv" C.ux)
for term in svg png; do
  if [ $term = svg ]; then t="set terminal svg size 900,600"; else t="set terminal pngcairo size 900,600"; fi
  gnuplot <<GP
$t
set datafile separator ','
set termoption noenhanced
set grid
set key top left
set output 'docs/continuation/snapping_roof.$term'
set title 'Hinged cylindrical roof, h = 12.7, central load (Sze et al. 2004 test 3.8): arc length, 12x12 quarter'
set xlabel 'W_C, deflection of the centre'
set ylabel 'P / Pmax (Pmax = 3000)'
plot '$out/roof/probes.csv' every ::1 using (-\$$cuz):2 with linespoints pt 7 ps 0.4 lw 1.5 title 'ancf, arc length (one point per increment)', \
     '$out/roof_ref.dat' using 1:2 with points pt 6 ps 1.2 lw 1.5 title 'Sze et al. 2004 (ABAQUS S4R)'
set output 'docs/continuation/snapping_roof_h6.35.$term'
set title 'Hinged cylindrical roof, h = 6.35 (Sze et al. 2004 test 3.8): snap-through and snap-back, 12x12 quarter'
set key top left
plot '$out/roof_thin/probes.csv' every ::1 using (-\$$cuz):2 with linespoints pt 7 ps 0.4 lw 1.5 title 'ancf, arc length (one point per increment)', \
     '$out/roof_thin_ref.dat' using 1:2 with points pt 6 ps 1.2 lw 1.5 title 'Sze et al. 2004 (ABAQUS S4R)'
set output 'docs/continuation/pullout_snap.$term'
set title 'Pull-out cylinder near the snap (Sze et al. 2004 test 3.5), 16x24'
set xlabel 'displacement'
set ylabel 'P / Pmax (Pmax = 40000)'
set key at 3.42,0.49 right center box opaque
set xrange [2.35:4.3]
set yrange [0.47:0.56]
plot '$out/pullout_arc/probes.csv' every ::1 using (-\$$bux):2 with linespoints pt 7 ps 0.5 lc rgb '#1f77b4' title '-U_B, arc length', \
     '$out/pullout_load/probes.csv' every ::1 using (-\$$bux):2 with linespoints pt 4 ps 0.6 lc rgb '#ff7f0e' title '-U_B, load control (100 steps)', \
     '$out/pullout_ref.dat' using 3:1 with points pt 6 ps 1.4 lw 1.5 lc rgb 'black' title '-U_B, Sze et al. 2004', \
     '$out/pullout_arc/probes.csv' every ::1 using (\$$auz):2 with linespoints pt 7 ps 0.5 lc rgb '#2ca02c' title 'W_A, arc length', \
     '$out/pullout_ref.dat' using 2:1 with points pt 8 ps 1.4 lw 1.5 lc rgb 'black' title 'W_A, Sze et al. 2004', \
     '$out/pullout_arc/probes.csv' every ::1 using (-\$$cux):2 with linespoints pt 7 ps 0.5 lc rgb '#d62728' title '-U_C, arc length', \
     '$out/pullout_ref.dat' using 4:1 with points pt 12 ps 1.4 lw 1.5 lc rgb 'black' title '-U_C, Sze et al. 2004'
GP
done
echo "wrote docs/continuation/{snapping_roof,snapping_roof_h6.35,pullout_snap}.{svg,png}"
