#!/usr/bin/env bash
# The bundled example: installs what the `homap` CLI needs (scripts/install-deps.sh, no test packages), builds
# only the CLI, generates two genus-2 surfaces and a map that twists one handle, infers the homology map and
# writes result.json and an interactive report.html into ./example.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target homap_cli
OUT=example
build/homap example --out "$OUT"
build/homap infer "$OUT/A.obj" "$OUT/B.obj" --vtpm "$OUT/twist.vtpm" -o "$OUT/result.json" --report "$OUT/report.html"
