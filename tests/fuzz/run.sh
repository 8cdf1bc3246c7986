#!/usr/bin/env bash
# Builds the fuzzers with clang (libFuzzer + ASan + UBSan) and runs each for
# RUNS inputs (default 100000), two at a time (the machine has two cores):
#   fuzz_case_loader  any case file text            (seeds: every case file,
#                     tests/fuzz/seeds/)
#   fuzz_set          --set overrides on three cases (seeds: tests/fuzz/sets.txt)
#   fuzz_checkpoint   --restart checkpoint files    (seeds: checkpoints of
#                     generalized-alpha and IDA runs of the flexible pendulum)
#   fuzz_compare      ancf compare's CSV tables     (seeds: tests/reference/,
#                     tests/compare/ (malformed tables),
#                     a probes.csv of the cantilever)
# Usage: [FUZZ_SEED=S] tests/fuzz/run.sh [RUNS]. Needs clang and libclang-rt-14-dev
# (Debian 12) and a built `ancf` (ANCF, default build/ancf) for the seeds.
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-100000}
out=${FUZZ_OUT:-build-fuzz}
ancf=${ANCF:-build/ancf}
mkdir -p "$out"

# -- the seed corpora ---------------------------------------------------------
rm -rf "$out"/corpus_*
mkdir -p "$out/corpus_case_loader" "$out/corpus_set" "$out/corpus_checkpoint" \
  "$out/corpus_compare"
c="$out/corpus_case_loader"
cp cases/*/*.yaml tests/bad_input/*.yaml tests/cases/*.yaml "$c/" 2>/dev/null
# small seeds of the force elements, the torque load and point_force at points
# (named seed_*: no clash with a case file of the same name)
for f in tests/fuzz/seeds/*.yaml; do cp "$f" "$c/seed_$(basename "$f")"; done
# the two large bad inputs are not useful seeds
rm -f "$c/37_expression_minus_chain.yaml" "$c/38_deep_nesting.yaml"
# nor the alias bomb: its mutants take 2-3 s each under ASan before the
# expansion limit stops them, and a run that kept mutating them took 392 s
# for the 100k inputs instead of 80-140 s (tests/bad_input checks the limit)
rm -f "$c/33_alias_bomb.yaml"
# nor the fine meshes: building their models (up to 70 ms each for the
# 24x36 pull-out) would take most of the fuzzing time, and their text is
# that of the coarse mesh of the same case, which stays in the corpus
rm -f "$c"/*_24x36.yaml "$c"/*_16x24*.yaml "$c"/*_50x15.yaml \
  "$c"/*_20x6.yaml "$c"/*_24x16.yaml "$c"/*_12x8.yaml
# --set: one seed per line of sets.txt, "CASE<TAB>SET[<TAB>SET...]" with
# CASE the index of fuzz_set.c's case list (the byte 0 of the input)
i=0
while IFS=$'\t' read -r k rest; do
  case "$k" in ''|'#'*) continue ;; esac
  printf "\\x$(printf %02x "$k")%s" "$(printf '%s' "$rest" | tr '\t' '\n')" \
    >"$out/corpus_set/seed_$i"
  i=$((i + 1))
done <tests/fuzz/sets.txt
# checkpoints: mode byte (bit 0 identity, bit 1 checksum fixed up) + file
pend=cases/benchmarks/flexible_pendulum.yaml
for solver in generalized_alpha ida; do
  d="$out/seed_run_$solver"
  rm -rf "$d"
  "$ancf" run "$pend" -o "$d" --quiet --set solver.type=$solver \
    --set solver.t_end=0.2 --set output.checkpoint_every=0.1 --set output.vtk=false
  for mode in 00 03 07; do
    { printf "\\x$mode"; cat "$d/checkpoint.bin"; } >"$out/corpus_checkpoint/${solver}_$mode"
  done
done
# compare: mode byte (1: the input is the reference table) + CSV
d="$out/seed_run_cantilever"
rm -rf "$d"
"$ancf" run cases/benchmarks/cantilever_tip_load.yaml -o "$d" --quiet
export FUZZ_PROBES="$PWD/$d/probes.csv"
export FUZZ_REFERENCE="$PWD/tests/reference/cantilever_tip_load_closed_form.csv"
for f in tests/reference/*.csv; do
  { printf '\x01'; cat "$f"; } >"$out/corpus_compare/ref_$(basename "$f")"
done
# the malformed tables of tests/compare/ (no rows, non-finite tolerances, a
# byte order mark...): each is a refusal path; also as probes.csv
for f in tests/compare/*.csv; do
  { printf '\x01'; cat "$f"; } >"$out/corpus_compare/bad_$(basename "$f")"
  { printf '\x00'; cat "$f"; } >"$out/corpus_compare/bad_probes_$(basename "$f")"
done
{ printf '\x00'; cat "$d/probes.csv"; } >"$out/corpus_compare/probes"

# -- the build ------------------------------------------------------------------
# Coverage instrumentation only where the input is interpreted (the loader,
# mesh and model building, the checkpoint reader, compare); the element
# kernels that initialise reference data get ASan + UBSan but no coverage
# hooks: with them, comparison hooks in the kernels took 30% of the time
# (perf).
cflags="-std=c11 -D_DEFAULT_SOURCE -g -O2 -fsanitize=address,undefined -fno-sanitize-recover=undefined -I. -I/usr/include/suitesparse"
covered="$(echo engine/case/case*.c) engine/case/yaml_tree.c engine/case/expr.c engine/case/mesh.c engine/output/checkpoint.c engine/core/scene.c engine/base/options.c engine/base/strindex.c engine/cli/compare.c"
objs=""
for f in $(ls engine/*/*.c engine/*/*/*.c elements/*.c constraints/*.c | grep -v engine/cli/) engine/cli/compare.c; do
  o="$out/$(echo "$f" | tr / _).o"
  # rebuilt when its source, any header (a changed struct layout would
  # otherwise mix two layouts in one binary) or this script is newer
  if [ ! -e "$o" ] || [ "$f" -nt "$o" ] || [ tests/fuzz/run.sh -nt "$o" ] ||
     [ -n "$(find engine elements constraints include -name '*.h' -newer "$o" -print -quit)" ]; then
    case " $covered " in
      *" $f "*) clang $cflags -fsanitize=fuzzer-no-link -c "$f" -o "$o" ;;
      *) clang $cflags -c "$f" -o "$o" ;;
    esac
  fi
  objs="$objs $o"
done
libs="-lsundials_kinsol -lsundials_ida -lsundials_sunlinsolklu -lsundials_sunmatrixsparse -lsundials_nvecserial -lklu -larpack -lyaml -lz -lpthread -lm"
for t in case_loader set checkpoint compare; do
  clang $cflags -fsanitize=fuzzer "tests/fuzz/fuzz_$t.c" $objs -o "$out/fuzz_$t" $libs
done

# -- the runs -------------------------------------------------------------------
# short malloc stack traces: unwinding every allocation was 16% of the time
export ASAN_OPTIONS="${ASAN_OPTIONS:-malloc_context_size=4:detect_leaks=1}"
# a crash, leak, timeout (20 s per input: a hang) or out-of-memory ends a
# fuzzer with a non-zero status and the input in $out/<target>-crash-*
# A fixed seed (FUZZ_SEED, default 1) makes a CI run repeatable: the same
# commit mutates the same inputs, so a failure is the code's, not the
# draw's. FUZZ_SEED=0 draws one (libFuzzer's own default), for the longer
# exploratory runs that look for new defects (README.md).
seed=${FUZZ_SEED:-1}
fuzz() {
  local t=$1
  "$out/fuzz_$t" -seed="$seed" -runs="$runs" -max_len=8192 -timeout=20 \
    -rss_limit_mb=3000 -malloc_limit_mb=3000 -artifact_prefix="$out/$t-" \
    "$out/corpus_$t" >"$out/fuzz_$t.log" 2>&1
}
status=0
report() {
  if [ "$2" -ne 0 ]; then
    tail -40 "$out/fuzz_$1.log"
    echo "FUZZ FAIL: $1: see $out/fuzz_$1.log and $out/$1-crash-* / leak-* / timeout-*" >&2
    status=1
  else
    echo "fuzz_$1: $runs inputs, no crash, leak or hang ($(tail -1 "$out/fuzz_$1.log" | cut -c1-80))"
  fi
}
# two lanes of about equal length (100k inputs: set ~290 s; case_loader
# ~150 s, checkpoint ~70 s, compare ~90 s, measured with the other core busy)
lane() {
  local rc=0
  for t in "$@"; do
    fuzz "$t" || { rc=$?; echo "$t $rc" >>"$out/lane_failures"; }
  done
  return 0
}
: >"$out/lane_failures"
lane set & p1=$!
lane case_loader checkpoint compare & p2=$!
wait $p1 $p2
for t in case_loader set checkpoint compare; do
  rc=$(awk -v t="$t" '$1 == t { print $2 }' "$out/lane_failures")
  report "$t" "${rc:-0}"
done
exit $status
