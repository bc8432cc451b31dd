#!/usr/bin/env bash
# The main job on a fresh machine: set up, build, and detect the feature curves
# of the Stanford bunny (bunny00.off from libcgal-demo) into build/bunny00.polylines.txt.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
# Only the tool: the tests and examples are built by scripts/run_tests.sh.
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$here/build" --target feature_curves --parallel "$(nproc)"
"$here/build/tools/feature_curves/feature_curves" "$here/build/models/bunny00.off" \
    -o "$here/build/bunny00.polylines.txt" "$@"
echo "curves written to build/bunny00.polylines.txt"
