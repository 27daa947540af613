#!/usr/bin/env bash
# Installs homap's build and test dependencies from Debian 12 packages (idempotent).
# Usage: scripts/install-deps.sh [--with-browser]
set -euo pipefail
PKGS=(build-essential cmake ninja-build pkg-config
      libeigen3-dev libsuitesparse-dev libopenblas-dev libopenmesh-dev libembree-dev libspectra-dev libnanoflann-dev
      libcli11-dev nlohmann-json3-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev
      pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest)
# Node.js + npm only for the HTML report's build and browser test; keep an existing install.
command -v npm >/dev/null 2>&1 || PKGS+=(nodejs npm)
if [[ "${1:-}" == "--with-browser" ]]; then PKGS+=(chromium); fi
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
