#!/usr/bin/env bash
# Installs the Debian 12 packages ancf needs that are missing (and only
# those; with --test also the fuzzer's clang). Uses sudo when not run as root. Idempotent: does nothing when all
# are present.
set -eu
packages="cmake make gcc pkg-config python3 libsundials-dev libsuitesparse-dev libyaml-dev gnuplot-nox"
# --test: also what the full test suite needs (tools/test-all.sh): clang
# with its sanitizer and libFuzzer runtime for tests/fuzz/run.sh
if [ "${1:-}" = "--test" ]; then
  packages="$packages clang libclang-rt-14-dev"
fi
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "installing:$missing" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends $missing
