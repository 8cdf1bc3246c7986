#!/usr/bin/env bash
# run.sh - reference tables that `ancf compare` must refuse, or read.
#
# usage: run.sh /path/to/ancf /path/to/tests/compare CASE.yaml OUT_DIR
#
# CASE is run once into OUT_DIR (the cantilever of
# cases/benchmarks/cantilever_tip_load.yaml: tip.uy = -3.3333e-05 at t = 1);
# then every NN_*.csv in the directory is compared with that run
# (`ancf compare CASE FILE --results OUT_DIR`). Each table says in its
# '#' header lines (which compare reads as citation text):
#   # expect-exit: CODE      2: refused, 0: passes, 3: out of tolerance
#   # expect-where: LINE     (for 2) the line the message must name
#   # expect: SUBSTRING      (for 2) a piece of the one line on stderr;
#                            (for 0 and 3) of the report's last line
# A refusal must be exactly one line on stderr starting `FILE:LINE: `.
# Prints one line per table and ends with `N passed, M failed`; exits 0
# only if M == 0.
set -u
if [ $# -ne 4 ]; then
  echo "usage: $0 /path/to/ancf /path/to/tests/compare CASE.yaml OUT_DIR" >&2
  exit 2
fi
ANCF=$1
DIR=${2%/}
CASE=$3
OUT=$4
TIMEOUT=20
ERR=$(mktemp)
REPORT=$(mktemp)
trap 'rm -f "$ERR" "$REPORT"' EXIT
passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $1: $2"; }
fail() { failed=$((failed + 1)); echo "FAIL $1: $2"; }

rm -rf "$OUT"
if ! timeout "$TIMEOUT" "$ANCF" run "$CASE" -o "$OUT" --quiet; then
  echo "FAIL: the run of $CASE did not finish"
  echo "0 passed, 1 failed"
  exit 1
fi

shopt -s nullglob
files=("$DIR"/[0-9][0-9]_*.csv)
[ ${#files[@]} -eq 0 ] && fail "$DIR" "no NN_*.csv tables"
for f in "${files[@]}"; do
  name=$(basename "$f")
  code=$(sed -n 's/^# expect-exit: *\([0-9]*\) *$/\1/p' "$f" | head -n 1)
  where=$(sed -n 's/^# expect-where: *\([0-9]*\) *$/\1/p' "$f" | head -n 1)
  sub=$(sed -n 's/^# expect: \(.*[^ ]\) *$/\1/p' "$f" | head -n 1)
  if [ -z "$code" ] || [ -z "$sub" ] || { [ "$code" = 2 ] && [ -z "$where" ]; }; then
    fail "$name" "missing '# expect-exit:', '# expect:' or (exit 2) '# expect-where:'"
    continue
  fi
  timeout "$TIMEOUT" "$ANCF" compare "$CASE" "$f" --results "$OUT" >"$REPORT" 2>"$ERR"
  rc=$?
  if [ "$code" = 2 ]; then
    got=$(head -n 1 "$ERR")
    lines=$(grep -c '' "$ERR")
  else
    got=$(tail -n 1 "$REPORT")
    lines=1
  fi
  if [ "$rc" -ne "$code" ]; then
    fail "$name" "exit $rc, expected $code: $(head -c 300 "$ERR") $(tail -n 1 "$REPORT")"
  elif [ "$code" = 2 ] && [ "${got#"$f:$where: "}" = "$got" ]; then
    fail "$name" "the message does not start with '$f:$where: ': $got"
  elif [[ "$got" != *"$sub"* ]]; then
    fail "$name" "lacks '$sub': $got"
  elif [ "$lines" -ne 1 ]; then
    fail "$name" "$lines lines on stderr (expected one): $got"
  else
    pass "$name" "$got"
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
