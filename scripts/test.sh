#!/usr/bin/env bash
# The developer's set-up and every test: adds the Python package's and the test-only packages (GoogleTest,
# Benchmark, pytest, scipy, Chromium; Node.js and npm when missing) to the user's, builds everything and runs
# C++ (ctest: GoogleTest suites, CLI tests, viewer bundle and browser tests) and Python tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --dev
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [[ -d python/tests ]]; then
  PYTHONPATH="$PWD/build/python" /usr/bin/python3 -m pytest -q python/tests
fi
