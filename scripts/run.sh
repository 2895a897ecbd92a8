#!/usr/bin/env bash
# Sets everything up and runs the main job: bash scripts/run.sh [softgrasp arguments...]
# Without arguments the main job is the paper reproduction: `softgrasp reproduce --out
# out/reproduce` (report.md, report.json, CSV tables and SVG figures; about half a minute).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target softgrasp_app
if (($#)); then
  exec build/release/softgrasp "$@"
fi
exec build/release/softgrasp reproduce --out out/reproduce
