#!/usr/bin/env bash
# Installs missing Debian packages, then configures and builds homap into ./build (Release).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh "$@"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHOMAP_WERROR=ON >/dev/null
cmake --build build -j "$(nproc)"
