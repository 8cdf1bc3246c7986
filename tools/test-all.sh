#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run calls exactly this):
#   1. installs what is missing (tools/install-deps.sh --test: the build
#      packages plus clang and its sanitizer/fuzzer runtime);
#   2. Release build in build/, every ctest test except the `slow` ones
#      (both cores);
#   3. ASan + UBSan build (-DANCF_SANITIZE=ON) in build-asan/, every ctest
#      test, the slow ones included: any address error, leak or undefined
#      behaviour aborts. The slow tests (fine meshes, long runs: 6.5 of the
#      10 CPU minutes of a full Release pass) run once, here: same compiler
#      and -O2, the instrumentation does not change the arithmetic;
#   4. the fuzzers (libFuzzer + ASan + UBSan, tests/fuzz/run.sh): case
#      files, --set overrides, checkpoints and compare's CSV tables, each
#      for FUZZ_RUNS inputs (default 100000), from the seed FUZZ_SEED
#      (default 1: a run repeats; 0 draws one).
# Any failure stops the script with a non-zero exit code.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh --test
cmake -S . -B build
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2 -LE slow
cmake -S . -B build-asan -DANCF_SANITIZE=ON
cmake --build build-asan -j2
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j2
tests/fuzz/run.sh "${FUZZ_RUNS:-100000}"
