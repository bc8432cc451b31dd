#!/usr/bin/env bash
# The benchmark of tiled, out-of-core runs (issue 25): samples N points on the
# fandisk mesh straight into a binary PLY (constant memory), runs the tool on
# it with --tiles auto under /usr/bin/time -v, and prints the wall time, the
# peak resident memory and the F1 at 1, 2 and 4 s of the curves against the
# fandisk's creases.  With --whole, the tool also runs on the cloud in memory,
# and tiles_benchmark compares the two in one process (feature points one by
# one, F1 at 1 s between the curves, junctions within 1 s).
#   scripts/run_tiles.sh N [--whole] [--tile-points M]
# Environment: FEATURE_CURVES_BUILD_DIR (default build/, configured with the
# tool; the two benchmark programs are built there), FEATURE_CURVES_TILES_WORK
# (default /tmp/feature_curves_tiles: the cloud, its tile files and outputs;
# it needs about 100 bytes a point), FEATURE_CURVES_MODELS_DIR (fandisk.off;
# default: the build's).  A 10M-point run takes 2-4 minutes on 2 cores, a
# 100M one about 10 times that.  Not a test: nothing here is asserted.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="${FEATURE_CURVES_BUILD_DIR:-$here/build}"
work="${FEATURE_CURVES_TILES_WORK:-/tmp/feature_curves_tiles}"
[ $# -ge 1 ] || { echo "usage: $0 N [--whole] [--tile-points M]" >&2; exit 1; }
n=$1
shift
whole=0
tile_options=(--tiles auto)
while [ $# -gt 0 ]; do
  case $1 in
    --whole) whole=1 ;;
    --tile-points) tile_options=(--tile-points "$2"); shift ;;
    *) echo "$0: unknown option $1" >&2; exit 1 ;;
  esac
  shift
done
models="${FEATURE_CURVES_MODELS_DIR:-$(sed -n 's/^FEATURE_CURVES_MODELS_DIR:PATH=//p' "$build/CMakeCache.txt")}"
mesh="$models/fandisk.off"
[ -f "$mesh" ] || { echo "$0: no $mesh (run scripts/setup.sh)" >&2; exit 1; }
cmake --build "$build" --target feature_curves sample_mesh_ply tiles_benchmark -j2 >/dev/null
tool="$build/tools/feature_curves/feature_curves"
bench="$build/benchmark/Feature_curves"
mkdir -p "$work"
cloud="$work/fandisk_$n.ply"

# The wall time (s) and the peak resident memory (GB) of a command, from
# /usr/bin/time -v, printed as "LABEL wall W s peak P GB".
measure() {
  local label=$1
  shift
  /usr/bin/time -v "$@" 2>"$work/$label.time" >"$work/$label.log" || { cat "$work/$label.time" >&2; exit 1; }
  awk -v label="$label" '
    /Elapsed \(wall clock\)/ { n = split($NF, t, ":"); w = 0; for (i = 1; i <= n; ++i) w = 60 * w + t[i] }
    /Maximum resident set size/ { m = $NF / 1048576 }
    END { printf "%s wall %.1f s peak %.2f GB\n", label, w, m }' "$work/$label.time"
}

spacing_of() { sed -n 's/.*"average_spacing": \([0-9.e+-]*\).*/\1/p' "$1" | head -1; }

echo "machine: $(nproc) cores, $(awk '/MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)," \
     "$(. /etc/os-release && echo "$PRETTY_NAME"), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "commit: $(git -C "$here" rev-parse --short HEAD)"
[ -f "$cloud" ] || measure sample "$bench/sample_mesh_ply" "$mesh" "$n" "$cloud"
measure tiled "$tool" "$cloud" -o "$work/tiled.polylines.txt" --json "$work/tiled.json" "${tile_options[@]}" \
  --tile-dir "$work/tiles" --keep-tiles
s=$(spacing_of "$work/tiled.json")
grep -E "^(input|scale|phase|total|curves)" "$work/tiled.log"
"$bench/tiles_benchmark" halos "$work/tiles" >"$work/halos.txt"
echo "tiles $(($(wc -l <"$work/halos.txt") - 2)), $(tail -1 "$work/halos.txt") (per tile: $work/halos.txt)"
rm -rf "$work/tiles"
echo "tiled $("$bench/tiles_benchmark" score "$work/tiled.polylines.txt" "$s" "$mesh")"
if [ "$whole" = 1 ]; then
  measure whole "$tool" "$cloud" -o "$work/whole.polylines.txt" --json "$work/whole.json"
  echo "whole $("$bench/tiles_benchmark" score "$work/whole.polylines.txt" "$(spacing_of "$work/whole.json")" "$mesh")"
  if cmp -s "$work/tiled.polylines.txt" "$work/whole.polylines.txt"; then
    echo "outputs: the polylines files of the tiled and the whole run are identical"
  else
    echo "outputs: the polylines files of the tiled and the whole run differ"
  fi
  measure compare "$bench/tiles_benchmark" compare "$cloud" "$work/compare_tiles" \
    "${tile_options[1]/auto/0}"
  cat "$work/compare.log"
fi
