#!/usr/bin/env bash
# Renders the pictures of the README and the manual (doc/Feature_curves/images)
# with the feature_curves tool itself, from the models that scripts/setup.sh
# unpacks, and writes the numbers that the pages quote (figures.md, from the
# same runs).  The test feature_curves_manual_commands runs it into the build
# tree, so that every command line the manual shows from here keeps working;
# the test feature_curves_figures then fails when a committed picture or
# number differs from that fresh run.  After a change of the results, run it
# with no argument and commit what it wrote.
#   doc/Feature_curves/make_images.sh [OUTPUT_DIR [BUILD_DIR [MODELS_DIR]]]
# Defaults: doc/Feature_curves/images, build, build/models.  figures.md goes
# to doc/Feature_curves by default, into OUTPUT_DIR otherwise.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$here/doc/Feature_curves/images}
build=${2:-$here/build}
models=${3:-$build/models}
PATH="$build/tools/feature_curves:$build/examples/Feature_curves:$PATH"
mkdir -p "$out"
out=$(cd "$out" && pwd)
figures=$out/figures.md
[ "$out" = "$here/doc/Feature_curves/images" ] && figures=$here/doc/Feature_curves/figures.md
cd "$out"

# The report that the tool prints of each model also goes to MODEL.report,
# which the numbers of figures.md are read from.

{
# [bunny]
# The Stanford bunny is y-up: --up-axis y; two views, 30 degrees to the left
# and 45 degrees to the right of the front.
feature_curves "$models/bunny00.off" -o bunny.polylines.txt --ply bunny_curves.ply \
    --render bunny.png --up-axis y --view 30,15 --view -45,25 --render-size 500
# [bunny]
} | tee bunny.report

{
# [armadillo]
feature_curves "$models/armadillo.off" -o armadillo.polylines.txt --json armadillo.json \
    --render armadillo.png --up-axis y --view 150,15 --view 210,15 --render-size 500
# [armadillo]
} | tee armadillo.report

{
# [fandisk]
feature_curves "$models/fandisk.off" -o fandisk.polylines.txt --types fandisk.types \
    --obj fandisk_curves.obj --points fandisk_points.ply \
    --render fandisk.png --view 300,30 --view 30,30 --render-size 500
# [fandisk]
} | tee fandisk.report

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

# The numbers of figures.md: one row per model, and the tool's report on
# fandisk with the models' folder written as scripts/setup.sh makes it.
thousands() { sed -e ':a' -e 's/\B[0-9]\{3\}\>/,&/' -e 'ta' <<< "$1"; }
model_row() { # REPORT LABEL
  local points candidates features curves
  points=$(sed -n 's/^input .*: \([0-9]*\) points (.*/\1/p' "$1")
  candidates=$(sed -n 's/^phase 1 .*curvatures: \([0-9]*\) candidates$/\1/p' "$1")
  features=$(sed -n 's/^phase 2 .*linearity: \([0-9]*\) feature points$/\1/p' "$1")
  curves=$(sed -n 's/^curves *\([0-9]*\) polylines (\([0-9]*\) ridges*, \([0-9]*\) valleys*), \([0-9]*\) junctions*$/\1 | \2 | \3 | \4/p' "$1")
  if [ -z "$points" ] || [ -z "$candidates" ] || [ -z "$features" ] || [ -z "$curves" ]; then
    echo "make_images: cannot read the counts of $1" >&2
    exit 1
  fi
  echo "| $2 | $(thousands "$points") | $(thousands "$candidates") | $(thousands "$features") | $curves |"
}
{
  echo "<!-- The numbers that the manual quotes, written by make_images.sh from the"
  echo "     runs that draw its pictures: do not edit, run the script.  The pages"
  echo "     include each block with \\snippet; the test feature_curves_figures fails"
  echo "     when this file differs from a fresh one, the measured seconds aside. -->"
  echo "<!-- [models] -->"
  echo "| Model | Points | Candidates (phase 1) | Feature points (phase 2) | Curves | Ridges | Valleys | Junctions |"
  echo "|-------|-------:|-------:|-------:|-------:|-------:|-------:|-------:|"
  model_row bunny.report "bunny (\`bunny00.off\`)"
  model_row armadillo.report "armadillo (\`armadillo.off\`)"
  model_row fandisk.report "fandisk (\`fandisk.off\`)"
  echo "<!-- [models] -->"
  echo "<!-- [fandisk_report] -->"
  sed "s|$models/|build/models/|" fandisk.report
  echo "<!-- [fandisk_report] -->"
} > "$figures"

# Only the pictures and figures.md are kept in the source tree.
if [ "$out" = "$here/doc/Feature_curves/images" ]; then
  rm -f -- *.polylines.txt *.types *.ply *.obj *.json *.report
fi
echo "make_images: pictures in $out, numbers in $figures"
