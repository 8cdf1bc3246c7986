#!/usr/bin/env bash
# The README's set-up command: installs the Debian packages that are
# missing (tools/install-deps.sh), builds ancf (Release, with the Python
# package: -DANCF_PYTHON=ON), installs the library, its header, ancf.pc,
# the CMake package, the `ancf` command and the Python package `ancf` into
# PREFIX (default /usr/local: Debian's python3 finds the package there;
# via sudo unless root), then runs the default case.
# Usage: tools/setup.sh [PREFIX]
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=${1:-/usr/local}
tools/install-deps.sh
cmake -S . -B build -DANCF_PYTHON=ON
cmake --build build -j2
sudo=""
[ "$(id -u)" -ne 0 ] && [ ! -w "$prefix" ] && sudo="sudo"
$sudo cmake --install build --prefix "$prefix"
# the installed libancf.so.0 in the dynamic linker's cache (programs linked
# with -lancf and no rpath find it)
if [ "$prefix" = /usr/local ] || [ "$prefix" = /usr ]; then
  $sudo ldconfig
fi
./build/ancf run cases/paper/semicircle_beam.yaml
