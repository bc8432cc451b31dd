#!/usr/bin/env bash
# The fitted parametric curves against their polylines over several draws of
# the noise: builds evaluate_accuracy, runs the synthetic shapes at 0.1, 0.3
# and 0.6% noise once per draw (the default method and its parametric fit,
# about 10 s a draw on 2 cores), and tabulates the paired differences of F1
# at 2 s with compare_parametric.py, the ABC models of results/accuracy too
# when that evaluation holds them.
#   scripts/run_draws.sh [DRAWS]      (default 10: draws 0 to 9; five hid a loss
#                                      that draws 5 to 9 showed)
# Output: benchmark/Feature_curves/results/draws/ (parametric_vs_polylines.md,
# and each draw's evaluation in draw_K/).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
draws="${1:-10}"
[[ "$draws" =~ ^[1-9][0-9]*$ ]] || { echo "run_draws: DRAWS must be a positive integer, not '$draws'" >&2; exit 2; }
results="$here/benchmark/Feature_curves/results"
out="${FEATURE_CURVES_DRAWS_OUT:-$results/draws}"

cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$here/build" --target evaluate_accuracy --parallel "$(nproc)"

mkdir -p "$out"
dirs=()
for ((k = 0; k < draws; ++k)); do
  "$here/build/benchmark/Feature_curves/evaluate_accuracy" --methods ellipsoid --no-abc --noise 0.1,0.3,0.6 \
      --draw "$k" --out "$out/draw_$k" >"$out/draw_$k.log" 2>&1 || { cat "$out/draw_$k.log" >&2; exit 1; }
  dirs+=("$out/draw_$k")
done
abc=()
[ -f "$results/accuracy/accuracy_abc.csv" ] && abc=(--abc "$results/accuracy")
{
  echo "F1 at 2 s of the fitted parametric curves against their polylines: $draws draws of the noise"
  echo "(scripts/run_draws.sh $draws, $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo "no git")), ABC from results/accuracy."
  echo
  python3 "$here/benchmark/Feature_curves/compare_parametric.py" "${abc[@]}" "${dirs[@]}"
} | tee "$out/parametric_vs_polylines.md"
