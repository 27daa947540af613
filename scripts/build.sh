#!/usr/bin/env bash
# Installs missing Debian packages, then configures and builds homap into ./build (Release).
# Usage: scripts/build.sh [--python] [--dev] [--target TARGET]   (options as scripts/install-deps.sh; without
# --target everything that was found is built: CLI, and with their packages the Python package, tests, benchmarks)
set -euo pipefail
cd "$(dirname "$0")/.."
deps=() targets=()
while (($#)); do
  case "$1" in
    --target) targets+=(--target "$2"); shift 2 ;;
    *) deps+=("$1"); shift ;;
  esac
done
bash scripts/install-deps.sh "${deps[@]}"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHOMAP_WERROR=ON >/dev/null
cmake --build build -j "$(nproc)" "${targets[@]}"
