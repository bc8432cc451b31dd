#!/usr/bin/env bash
# The speed benchmark: installs what is missing (Google Benchmark included),
# builds benchmark_speed in its own build folder, runs it, and writes the
# figures (tables, CSV, the scaling plot) into benchmark/Feature_curves/results/.
#   scripts/run_benchmarks.sh [benchmark_speed options...]
# e.g. --quick (a smoke test of a minute or two), --no-peers, or Google
# Benchmark's --benchmark_filter=REGEX.  The whole run takes about 15-20
# minutes on 2 cores.  Environment: FEATURE_CURVES_BENCHMARK_BUILD_DIR (default
# build-benchmarks/), FEATURE_CURVES_BENCHMARK_OUT (default
# benchmark/Feature_curves/results/).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="${FEATURE_CURVES_BENCHMARK_BUILD_DIR:-$here/build-benchmarks}"
out="${FEATURE_CURVES_BENCHMARK_OUT:-$here/benchmark/Feature_curves/results}"

"$here/scripts/setup.sh" libbenchmark-dev
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFEATURE_CURVES_BUILD_BENCHMARKS=ON \
      -DFEATURE_CURVES_BUILD_TESTS=OFF -DFEATURE_CURVES_BUILD_EXAMPLES=OFF \
      -DFEATURE_CURVES_MODELS_DIR="$here/build/models" >/dev/null
cmake --build "$build" --target benchmark_speed --parallel "$(nproc)"

mkdir -p "$out"
# What is measured: the commit and whether the library's sources differ from it.
label="commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)"
changed=$( (git -C "$here" status --porcelain -- include 2>/dev/null || true) | wc -l)
[ "$changed" -gt 0 ] && label="$label, with $changed uncommitted file(s) under include/"
echo "run_benchmarks: running benchmark_speed (log: $out/speed_log.txt)"
"$build/benchmark/Feature_curves/benchmark_speed" --out "$out" --benchmark_color=false \
    --benchmark_out="$out/speed_benchmark.json" --benchmark_out_format=json --label "$label" "$@" 2>&1 | tee "$out/speed_log.txt"
echo "run_benchmarks: figures in $out (speed_results.md, speed_results.csv, speed_scaling.svg)"
