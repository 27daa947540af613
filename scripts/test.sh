#!/usr/bin/env bash
# Builds everything and runs every test: C++ (ctest: GoogleTest suites, CLI tests, browser test) and Python.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --with-browser
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [[ -d python/tests ]]; then
  PYTHONPATH="$PWD/build/python" /usr/bin/python3 -m pytest -q python/tests
fi
