#!/usr/bin/env bash
# run.sh - malformed-input tests for `ancf check`.
#
# usage: run.sh /path/to/ancf /path/to/tests/bad_input
#
# Every NN_*.yaml (or NNN_*.yaml) in the directory holds exactly one mistake and two header
# lines:
#   # expect-where: LINE:COLUMN   position the message must carry (1-based)
#   # expect: SUBSTRING           a distinctive piece of the message
# For each one, `timeout 20 ancf check FILE` must exit with code 2 (a code
# >= 124 is a hang or a crash), print exactly one line on stderr, that line
# must start with `FILE:LINE:COLUMN: ` and contain SUBSTRING.
# Also: valid_base.yaml must pass (exit 0), and
# `--set solver.steps=abc` on it must exit 2 with `--set solver.steps=abc: ...`.
# Prints one line per check and ends with `N passed, M failed`; exits 0 only
# if M == 0.
set -u

if [ $# -ne 2 ]; then
  echo "usage: $0 /path/to/ancf /path/to/tests/bad_input" >&2
  exit 2
fi
ANCF=$1
DIR=${2%/}
TIMEOUT=20

# The binary may be rebuilt by someone else while we run: wait for it a bit.
for _ in 1 2 3; do
  [ -x "$ANCF" ] && break
  echo "waiting 30 s for $ANCF to appear..." >&2
  sleep 30
done
if [ ! -x "$ANCF" ]; then
  echo "$ANCF: not an executable" >&2
  echo "0 passed, 1 failed"
  exit 1
fi
if [ ! -d "$DIR" ]; then
  echo "$DIR: not a directory" >&2
  echo "0 passed, 1 failed"
  exit 1
fi

ERR=$(mktemp)
trap 'rm -f "$ERR"' EXIT
passed=0
failed=0

pass() { passed=$((passed + 1)); echo "ok   $1: $2"; }
fail() { failed=$((failed + 1)); echo "FAIL $1: $2"; }

# Shorten a message for display (some inputs are huge).
short() {
  local s=$1
  if [ ${#s} -gt 240 ]; then s="${s:0:200}...[${#s} chars]"; fi
  printf '%s' "$s"
}

# Describe an abnormal exit code.
describe_rc() {
  local rc=$1
  if [ "$rc" -eq 124 ]; then echo "hang: killed after ${TIMEOUT} s (timeout)"
  elif [ "$rc" -eq 137 ]; then echo "hang or crash: exit 137 (SIGKILL)"
  elif [ "$rc" -gt 128 ]; then echo "crash: killed by signal $((rc - 128)) (exit $rc)"
  elif [ "$rc" -ge 124 ]; then echo "timeout/exec problem: exit $rc"
  else echo "exit code $rc, expected 2"
  fi
}

# run_check NAME EXPECTED_PREFIX SUBSTRING ARGS... : expects exit 2 and one
# stderr line starting with EXPECTED_PREFIX and containing SUBSTRING.
run_check() {
  local name=$1 prefix=$2 sub=$3
  shift 3
  timeout "$TIMEOUT" "$ANCF" check "$@" >/dev/null 2>"$ERR"
  local rc=$?
  local first nlines
  first=$(head -n 1 "$ERR" | tr -d '\r')
  nlines=$(grep -c '' "$ERR")
  if [ "$rc" -ne 2 ]; then
    fail "$name" "$(describe_rc "$rc"); stderr: $(short "$first")"
  elif [ "${first#"$prefix"}" = "$first" ]; then
    fail "$name" "wrong position/prefix: expected '$prefix...', got: $(short "$first")"
  elif [[ "$first" != *"$sub"* ]]; then
    fail "$name" "message lacks '$sub': $(short "$first")"
  elif [ "$nlines" -ne 1 ]; then
    fail "$name" "$nlines lines on stderr (expected one): $(short "$first")"
  else
    pass "$name" "$(short "$first")"
  fi
}

shopt -s nullglob
files=("$DIR"/[0-9][0-9]_*.yaml "$DIR"/[0-9][0-9][0-9]_*.yaml)
if [ ${#files[@]} -eq 0 ]; then
  fail "$DIR" "no NN_*.yaml test files"
fi
for f in "${files[@]}"; do
  name=$(basename "$f")
  where=$(sed -n 's/^# expect-where: *\([0-9][0-9]*:[0-9][0-9]*\) *$/\1/p' "$f" | head -n 1)
  sub=$(sed -n 's/^# expect: \(.*[^ ]\) *$/\1/p' "$f" | head -n 1)
  if [ -z "$where" ] || [ -z "$sub" ]; then
    fail "$name" "missing '# expect-where: LINE:COLUMN' or '# expect: ...' header"
    continue
  fi
  run_check "$name" "$f:$where: " "$sub" "$f"
done

# The valid base must pass.
base="$DIR/valid_base.yaml"
if [ ! -f "$base" ]; then
  fail valid_base.yaml "missing"
else
  timeout "$TIMEOUT" "$ANCF" check "$base" >/dev/null 2>"$ERR"
  rc=$?
  if [ "$rc" -eq 0 ]; then
    pass valid_base.yaml "exit 0"
  else
    fail valid_base.yaml "$(describe_rc "$rc" | sed 's/expected 2/expected 0/'); stderr: $(short "$(head -n 1 "$ERR")")"
  fi
  # A bad --set override names the override, not a file position.
  run_check "valid_base.yaml --set solver.steps=abc" "--set solver.steps=abc: " \
    "steps" "$base" --set solver.steps=abc
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
