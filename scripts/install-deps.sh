#!/usr/bin/env bash
# Installs homap's Debian 12 packages (idempotent). What each costs a new user: docs/dependencies.md.
# Usage: scripts/install-deps.sh [--python] [--dev]     (default: only what the `homap` CLI needs)
#        scripts/install-deps.sh --print GROUP           (lists the packages of core, python or dev)
set -euo pipefail
# The CLI and library: compiler, build tools, Eigen, CHOLMOD, OpenBLAS (only its runtime: CHOLMOD's BLAS through
# Debian's libblas.so.3 alternative; homap links no BLAS itself), Embree (ray casting for projections; brings
# TBB), Spectra, nanoflann, CLI11, nlohmann-json, fmt.
CORE=(build-essential cmake ninja-build pkg-config
      libeigen3-dev libsuitesparse-dev libopenblas0-pthread libembree-dev libspectra-dev libnanoflann-dev
      libcli11-dev nlohmann-json3-dev libfmt-dev)
# The Python package (pybind11 extension; numpy arrays in and out).
PYTHON=(pybind11-dev python3-dev python3-numpy)
# Tests and benchmarks only: GoogleTest, Benchmark, pytest, scipy (the Python tests' reference computations),
# Chromium (the report's browser test). Node.js and npm (report viewer rebuild, browser test) are added below.
DEV=(libgtest-dev libgmock-dev libbenchmark-dev python3-pytest python3-scipy chromium
     python3-venv python3-setuptools python3-wheel python3-pip)  # the last four: the pip-install test

PKGS=("${CORE[@]}")
for arg in "$@"; do
  case "$arg" in
    --python) PKGS+=("${PYTHON[@]}") ;;
    --dev) PKGS+=("${PYTHON[@]}" "${DEV[@]}")
           command -v npm >/dev/null 2>&1 || PKGS+=(nodejs npm) ;;  # keep an existing (e.g. NodeSource) Node.js
    --print) ;;
    core|python|dev) declare -n group="${arg^^}"; printf '%s\n' "${group[@]}"; exit 0 ;;
    *) echo "usage: $0 [--python] [--dev] | --print core|python|dev" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get install -y --no-install-recommends "${missing[@]}" \
    || { $SUDO apt-get update && $SUDO apt-get install -y --no-install-recommends "${missing[@]}"; }
fi
