#!/usr/bin/env bash
# A static scene pays only for what it uses: summary.json of a static beam
# run must show mass_matrix false and multipliers 0, status ok, and count
# the elements by type. Usage: check_static_summary.sh ANCF CASE OUT_DIR
set -u
ancf=$1 case_file=$2 out=$3
"$ancf" run "$case_file" -o "$out" --quiet || { echo "FAIL: run failed"; exit 1; }
s=$out/summary.json
fail=0
for pat in '"mass_matrix": false' '"multipliers": 0' '"status": "ok"' '"solver": "static"' '"beam": '; do
  if grep -q -- "$pat" "$s"; then echo "ok: $pat"; else echo "FAIL: $s lacks $pat"; fail=1; fi
done
python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$s" 2>/dev/null || { command -v python3 >/dev/null && { echo "FAIL: $s is not valid JSON"; fail=1; }; }
exit $fail
