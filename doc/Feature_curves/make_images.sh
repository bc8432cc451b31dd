#!/usr/bin/env bash
# Renders the pictures of the README and the manual (doc/Feature_curves/images)
# with the feature_curves tool itself, from the models that scripts/setup.sh
# unpacks.  The test feature_curves_manual_commands runs it into the build tree,
# so that every command line the manual shows from here keeps working.
#   doc/Feature_curves/make_images.sh [OUTPUT_DIR [BUILD_DIR [MODELS_DIR]]]
# Defaults: doc/Feature_curves/images, build, build/models.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$here/doc/Feature_curves/images}
build=${2:-$here/build}
models=${3:-$build/models}
PATH="$build/tools/feature_curves:$build/examples/Feature_curves:$PATH"
mkdir -p "$out"
cd "$out"

# [bunny]
# The Stanford bunny is y-up: --up-axis y; two views, 30 degrees to the left
# and 45 degrees to the right of the front.
feature_curves "$models/bunny00.off" -o bunny.polylines.txt --ply bunny_curves.ply \
    --render bunny.png --up-axis y --view 30,15 --view -45,25 --render-size 500
# [bunny]

# [armadillo]
feature_curves "$models/armadillo.off" -o armadillo.polylines.txt --json armadillo.json \
    --render armadillo.png --up-axis y --view 150,15 --view 210,15 --render-size 500
# [armadillo]

# [fandisk]
feature_curves "$models/fandisk.off" -o fandisk.polylines.txt --types fandisk.types \
    --obj fandisk_curves.obj --points fandisk_points.ply \
    --render fandisk.png --view 300,30 --view 30,30 --render-size 500
# [fandisk]

# One picture per phase, on fandisk.
# [phases]
# Phase 1: the candidates, ridges red and valleys blue.
feature_curves "$models/fandisk.off" --quiet --render phase1_candidates.png \
    --render-points candidates --render-curves none --view 300,30 --render-size 500
# Phase 2: the feature points; the candidates that phase 2 rejects are pale.
feature_curves "$models/fandisk.off" --quiet --render phase2_features.png \
    --render-points features --render-curves none --view 300,30 --render-size 500
# Phase 3: the polylines grown through the feature points, before chaining;
# the example feature_curves_phase_by_phase writes them.
feature_curves_phase_by_phase "$models/fandisk.off" fandisk_phases
feature_curves "$models/fandisk.off" --quiet --render phase3_grown.png \
    --render-curves fandisk_phases_grown.polylines.txt --render-curve-types fandisk_phases_grown.types \
    --view 300,30 --render-size 500
# Phase 4: the chained curves; junctions are the black dots.
feature_curves "$models/fandisk.off" --quiet --render phase4_curves.png --view 300,30 --render-size 500
# Every point coloured by the last phase it reached, as --points writes them.
feature_curves "$models/fandisk.off" --quiet --render phases.png --render-points phase \
    --view 300,30 --render-size 500
# [phases]

# The lines, arcs and B-splines fitted to fandisk's curves and sampled back;
# the example fit_parametric_curves writes them with their types.
# [parametric]
fit_parametric_curves "$models/fandisk.off" fandisk_parametric
feature_curves "$models/fandisk.off" --quiet --render parametric.png \
    --render-curves fandisk_parametric.polylines.txt --render-curve-types fandisk_parametric.types \
    --view 300,30 --view 30,30 --render-size 500
# [parametric]

# Only the pictures are kept in the source tree.
if [ "$out" = "$here/doc/Feature_curves/images" ]; then
  rm -f -- *.polylines.txt *.types *.ply *.obj *.json
fi
echo "make_images: pictures in $out"
