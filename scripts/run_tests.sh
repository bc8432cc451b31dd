#!/usr/bin/env bash
# Set up, build, and run the whole test suite.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
"$here/scripts/build.sh"
cd "$here/build"
# The example models are set up above: a test that needs one fails without it.
export FEATURE_CURVES_REQUIRE_MODELS=1
ctest --output-on-failure --parallel "$(nproc)" "$@"
