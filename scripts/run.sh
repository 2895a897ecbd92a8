#!/usr/bin/env bash
# Sets everything up and runs the main job: bash scripts/run.sh [softgrasp arguments...]
# Until the paper reproduction lands (`softgrasp reproduce`, the grasp pipeline issue), the main
# job evaluates the reference grasp of REFERENCES §2: two soft fingers on a 50 mm cube.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target softgrasp_app
if (($#)); then
  exec build/release/softgrasp "$@"
fi
exec build/release/softgrasp quality examples/cube_two_soft_fingers.json
