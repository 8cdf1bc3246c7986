#!/usr/bin/env bash
# Builds the case-loader fuzzer with clang (libFuzzer + ASan + UBSan) and
# runs it from a seed corpus of every case file of the project.
# Usage: tests/fuzz/run.sh [RUNS] (default 100000). Needs clang and
# libclang-rt-14-dev (Debian 12).
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-100000}
out=${FUZZ_OUT:-build-fuzz}
mkdir -p "$out/corpus"
cp cases/*/*.yaml tests/bad_input/*.yaml tests/cases/*.yaml "$out/corpus/" 2>/dev/null
# the two large bad inputs are not useful seeds
rm -f "$out/corpus/37_expression_minus_chain.yaml" "$out/corpus/38_deep_nesting.yaml"
src=$(ls engine/*.c elements/*.c constraints/*.c | grep -v engine/main.c)
clang -std=c11 -D_DEFAULT_SOURCE -g -O1 -fsanitize=fuzzer,address,undefined \
  -fno-sanitize-recover=undefined -I. -Iengine -I/usr/include/suitesparse \
  tests/fuzz/fuzz_case_loader.c $src -o "$out/fuzz_case_loader" \
  -lsundials_kinsol -lsundials_ida -lsundials_sunlinsolklu -lsundials_sunmatrixsparse \
  -lsundials_nvecserial -lklu -lyaml -lm
# a crash, leak, timeout (20 s per input: a hang) or out-of-memory ends the
# fuzzer with a non-zero status and the input in $out/crash-*; the run fails
log="$out/fuzz.log"
if ! "$out/fuzz_case_loader" -runs="$runs" -max_len=8192 -timeout=20 \
  -rss_limit_mb=6000 -malloc_limit_mb=6000 -artifact_prefix="$out/" \
  "$out/corpus" >"$log" 2>&1; then
  tail -40 "$log"
  echo "FUZZ FAIL: see $log and $out/crash-* / leak-* / timeout-*" >&2
  exit 1
fi
tail -3 "$log"
echo "fuzz: $runs inputs, no crash, leak or hang"
