#!/usr/bin/env bash
# Builds and runs the benchmarks, then prints the ratio table of docs/performance.md.
# Usage: bash bench/run.sh [extra Google Benchmark flags]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target bench_wrench_space
out=build/release/bench/results.json
build/release/bench/bench_wrench_space --benchmark_min_time=0.5 \
  --benchmark_out="$out" --benchmark_out_format=json "$@"
/usr/bin/python3 bench/ratio_table.py "$out"
