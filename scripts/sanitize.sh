#!/usr/bin/env bash
# Builds the whole project (library tests, examples, the command-line tool and
# its end-to-end tests) with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize/, then runs the whole CTest suite there.  Any report of either
# sanitizer aborts the test that triggered it (-fno-sanitize-recover=all), so
# the suite passes only when it is clean.
#   scripts/sanitize.sh [extra ctest options...]
#
# Compiler: clang++ (its UBSan also checks float-to-integer overflow), installed
# through scripts/setup.sh.  Optimisation -O1 with -g and without NDEBUG, so
# that CGAL's and the package's assertions stay on and the suite runs in a few
# minutes on two cores.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build-sanitize"
jobs=$(nproc)

"$here/scripts/setup.sh" clang libclang-rt-14-dev llvm

flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
start=$(date +%s)
cmake -S "$here" -B "$build" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DFEATURE_CURVES_MODELS_DIR="$here/build/models" >/dev/null
cmake --build "$build" --parallel "$jobs"
built=$(date +%s)

# halt_on_error: the first report fails the test.  detect_leaks: a leak fails
# it too.  print_stacktrace: UBSan gives the call chain.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
symbolizer=$(command -v llvm-symbolizer || ls /usr/bin/llvm-symbolizer-* 2>/dev/null | head -n 1 || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"

cd "$build"
export FEATURE_CURVES_REQUIRE_MODELS=1
status=0
ctest --output-on-failure --parallel "$jobs" --timeout 900 "$@" || status=$?
end=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((end - built)) s, status $status"
exit $status
