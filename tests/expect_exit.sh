#!/usr/bin/env bash
# expect_exit.sh CODE COMMAND...: passes if COMMAND exits with exactly CODE
# (so a crash or a different failure does not count as the expected failure).
set -u
want=$1; shift
"$@"; got=$?
if [ "$got" -ne "$want" ]; then
  echo "FAIL: expected exit code $want, got $got from: $*"; exit 1
fi
echo "PASS: exit code $got as expected"
