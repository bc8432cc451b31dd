#!/usr/bin/env bash
# Builds the fuzz targets of fuzz/ with clang (-fsanitize=fuzzer,address,undefined)
# in build-fuzz/ and fuzzes each in turn.
#   scripts/fuzz.sh [SECONDS] [TARGET...]   fuzz each target for SECONDS (default 300)
#   scripts/fuzz.sh --smoke                 CI's smoke run: every target for 8 s (under a minute)
#
# Each target first runs every input of its committed seed corpus
# fuzz/corpus/<target>/ (the regression inputs of fixed crashes among them), then
# mutates them; new interesting inputs go to build-fuzz/corpus/<target>/, never
# into the repository.  A crash, a sanitizer report, a leak, a timeout (20 s
# for one input) or running out of memory (2 GB) stops the script with a
# failure; the input that did it is saved as build-fuzz/artifacts/<target>-*,
# and replays with  build-fuzz/<target> build-fuzz/artifacts/<target>-...
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build-fuzz"
targets_all=(fuzz_read_polylines fuzz_configuration fuzz_command_line fuzz_point_readers fuzz_detect)

seconds=300
if [ "${1:-}" = "--smoke" ]; then
  seconds=8
  shift
elif [[ "${1:-}" =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${targets_all[@]}")

"$here/scripts/setup.sh" clang libclang-rt-14-dev llvm

start=$(date +%s)
cmake -S "$here/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target "${targets[@]}"
built=$(date +%s)
echo "fuzz: built in $((built - start)) s"

export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
mkdir -p "$build/artifacts"
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t"
  dict=()
  [ -f "$here/fuzz/dict/$t.dict" ] && dict=(-dict="$here/fuzz/dict/$t.dict")
  echo "fuzz: $t for $seconds s"
  "$build/$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=8192 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" "${dict[@]}" \
      "$build/corpus/$t" "$here/fuzz/corpus/$t" 2>"$build/$t.log" || {
    tail -n 60 "$build/$t.log"
    echo "fuzz: $t FAILED; the input is in $build/artifacts/" >&2
    exit 1
  }
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build/$t.log" | tr '\n' ' '
  echo
done
echo "fuzz: all targets clean, $(( $(date +%s) - built )) s of fuzzing"
