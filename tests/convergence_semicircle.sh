#!/usr/bin/env bash
# Mesh convergence of the semicircular cantilever (seed paper Sect. 6.2):
# runs cases/paper/semicircle_beam.yaml with 5, 10, 20, 40, 80 elements and
# prints the largest tip error (fraction of the arc length l, over
# lambda = 0.05 ... 1) against
#   - the inextensible closed form (tests/reference/semicircle_beam_closed_form.csv)
#   - the exact solution of the paper's extensible model, Eq. (19)
#     (tests/reference/semicircle_beam_extensible.csv).
# Checks: the error against the model's exact solution falls at every
# refinement; 10 elements are within 1% of l of the closed form (the beam
# issue's acceptance). Usage: convergence_semicircle.sh ANCF SOURCE_DIR OUT_DIR
set -u
ancf=$1 src=$2 out=$3
case_file=$src/cases/paper/semicircle_beam.yaml
closed=$src/tests/reference/semicircle_beam_closed_form.csv
exact=$src/tests/reference/semicircle_beam_extensible.csv
max_error() { # $1 = reference, $2 = run dir
  "$ancf" compare "$case_file" "$1" --results "$2" 2>/dev/null |
    awk '$7=="yes"||$7=="NO"{if($5+0>m)m=$5+0} END{printf "%.3e", m}'
}
printf '%9s %22s %26s\n' elements "error vs closed form" "error vs exact Eq. (19)"
prev="" fail=0
for n in 5 10 20 40 80; do
  dir=$out/semicircle_n$n
  if ! "$ancf" run "$case_file" -o "$dir" --quiet --set bodies.0.elements=$n; then
    echo "run with $n elements failed"; exit 1
  fi
  ec=$(max_error "$closed" "$dir") ee=$(max_error "$exact" "$dir")
  printf '%9d %22s %26s\n' "$n" "$ec" "$ee"
  if [ -n "$prev" ] && ! awk -v a="$ee" -v b="$prev" 'BEGIN{exit !(a < b)}'; then
    echo "FAIL: the error against the exact solution did not fall from $prev to $ee"; fail=1
  fi
  if [ "$n" = 10 ] && ! awk -v a="$ec" 'BEGIN{exit !(a <= 0.01)}'; then
    echo "FAIL: 10 elements are $ec of l from the closed form (limit 0.01)"; fail=1
  fi
  prev=$ee
done
[ $fail = 0 ] && echo "PASS: error falls with refinement" || exit 1
