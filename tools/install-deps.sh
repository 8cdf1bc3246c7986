#!/usr/bin/env bash
# Installs the Debian 12 packages ancf needs that are missing (and only
# those; with --test also the fuzzer's clang, with --matplotlib also the
# plotting library of the Python examples). Uses sudo when not run as root.
# Idempotent: does nothing when all are present.
set -eu
# python3-cffi python3-numpy python3-pytest: the Python package python/ancf
# (cffi ABI mode over libancf.so, docs/python.md) and its tests
# zlib1g-dev: the compressed binary VTU output (engine/output/vtu_writer.c)
# libarpack2-dev: ARPACK-ng, the eigensolver of solver.type: modal
# python3-yaml: campaign files (`ancf sweep`, python/ancf/campaign.py; PyYAML's
# composer gives the line:column of every mistake); python3-distributed: the
# Dask executor of campaigns (and Dask's scheduler and worker commands);
# python3-pandas: ancf.sweep's table as a DataFrame (else NumPy arrays)
# libopenblas0-pthread: OpenBLAS, which Debian's alternatives then make the
# libblas.so.3 under CHOLMOD's and UMFPACK's dense kernels (the engine sets
# its threads: solver.blas_threads; docs/performance.md)
packages="cmake make gcc pkg-config python3 libsundials-dev libsuitesparse-dev libyaml-dev zlib1g-dev libarpack2-dev libopenblas0-pthread gnuplot-nox python3-cffi python3-numpy python3-pytest python3-yaml python3-distributed python3-pandas"
for option in "$@"; do
  case "$option" in
    # what the full test suite needs (tools/test-all.sh): clang with its
    # sanitizer and libFuzzer runtime for tests/fuzz/run.sh
    # and python3-meshio python3-vtk9: tests/check_vtk_output.py reads
    # the VTU files with both; slurm-wlm and munge: the campaign test that
    # starts a single-node Slurm (tests/check_campaign_slurm.py, label slurm)
    --test) packages="$packages clang libclang-rt-14-dev python3-meshio python3-vtk9 slurm-wlm munge" ;;
    # optional: the plot of examples/param_study_semicircle.py (without it
    # the example prints its table only)
    --matplotlib) packages="$packages python3-matplotlib" ;;
    *) echo "usage: $0 [--test] [--matplotlib]" >&2; exit 2 ;;
  esac
done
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
