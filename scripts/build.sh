#!/usr/bin/env bash
# Configures and builds Feature_curves in build/ (Release), with the tests.
#   scripts/build.sh [extra cmake options...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$here/build" --parallel "$(nproc)"
