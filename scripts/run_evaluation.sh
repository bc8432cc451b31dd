#!/usr/bin/env bash
# The accuracy evaluation: installs what is missing (matplotlib for the plots),
# builds evaluate_accuracy and the tool, runs the whole suite (every shape,
# every noise level, every method, the ABC clouds when ../shared/data has
# them), plots it and draws the curves of a few runs.  8 to 11 minutes on 2 cores.
#   scripts/run_evaluation.sh [evaluate_accuracy options...]
# Output: benchmark/Feature_curves/results/accuracy/ (accuracy.md, CSV, PNG).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out="${FEATURE_CURVES_ACCURACY_OUT:-$here/benchmark/Feature_curves/results/accuracy}"

"$here/scripts/setup.sh" python3-matplotlib
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$here/build" --target evaluate_accuracy feature_curves --parallel "$(nproc)"

mkdir -p "$out"
"$here/build/benchmark/Feature_curves/evaluate_accuracy" --out "$out" --write-curves "$@" 2>&1 | tee "$out/log.txt"
# Debian's interpreter, where python3-matplotlib lives (not a pyenv one).
/usr/bin/python3 "$here/benchmark/Feature_curves/plot_accuracy.py" "$out"

# Pictures: the detected curves (default method) on the noisy clouds.
tool="$here/build/tools/feature_curves/feature_curves"
draw() { # shape noise view...
  local stem="$out/curves/$1_noise$2"
  shift 2
  [ -f "${stem}_points.xyz" ] || return 0
  local views=()
  for v in "$@"; do views+=(--view "$v"); done
  "$tool" "${stem}_points.xyz" --quiet --render "$(basename "$stem").png" \
      --render-curves "${stem}_ellipsoid.polylines.txt" --render-curve-types "${stem}_ellipsoid.types.txt" \
      "${views[@]}" --render-size 420
}
cd "$out"
draw t_sphere 0.3 30,35 120,35
draw cube 0.6 35,30
draw fandisk 0.3 300,30 30,30
draw parallel_ridges 0.3 20,50
draw graded_cylinder 0.1 20,20
rm -rf "$out/curves"
echo "run_evaluation: results in $out"
