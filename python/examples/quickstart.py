"""The examples of the manual's Python page (doc/Feature_curves/python.md),
run by the tests (python/tests/test_docs.py).

    python3 quickstart.py [MODEL] [OUTPUT_FOLDER]

MODEL defaults to build/models/fandisk.off, OUTPUT_FOLDER to the current one.
"""
import os
import sys

import numpy as np

## [Detect]
import feature_curves as fc

model = sys.argv[1] if len(sys.argv) > 1 else "build/models/fandisk.off"
out = sys.argv[2] if len(sys.argv) > 2 else "."
points, normals = fc.read_points(model)  # (N, 3) float64, and None: an .off has no normals
network = fc.detect(points, normals)
print(network)  # Network(19 curves: 15 ridges, 4 valleys; 8 junctions)
for polyline, name in zip(network.polylines, network.type_names):
    assert polyline.shape[1] == 3 and name in ("ridge", "valley")
network.write(os.path.join(out, "fandisk.ply"))  # ridges red, valleys blue
network.write(os.path.join(out, "fandisk.polylines.txt"))
## [Detect]

## [Graph]
# ends[i] = the junctions at the first and the last vertex of curve i (-1: none).
for j in range(len(network.junctions)):
    curves = network.curves_at(j)  # [(curve, 0 or -1), ...]
    assert all(network.polylines[c][end].tolist() == network.junctions[j].tolist() for c, end in curves)
s = network.statistics
used = s["parameters"]  # a DetectionParameters: the scale measured, every parameter as used
print(f"{s['input_points']} points, spacing {used.average_spacing:.4g}, {s['candidates']} candidates, "
      f"{s['feature_points']} feature points, omega {used.neighbor_radius:.4g}")
print("seconds per phase:", s["phase_seconds"])
## [Graph]

## [Keywords]
# Every named parameter of detect_feature_curves() is a keyword of the same name;
# None (the default of those that follow the data) means the library's default.
strict = fc.detect(points, correlation_threshold=0.85, minimum_curve_length=0.2, policy="sphere")
assert strict.statistics["parameters"].correlation_threshold == 0.85
try:
    fc.detect(points, ridge_threshold=-1.0)
except ValueError as error:
    print(error)  # Feature_curves: ridge_threshold must be positive (+infinity: no ridges), got -1
## [Keywords]

## [PerPoint]
detailed = fc.detect(points, normals, per_point=True)
r = detailed.point_results
k_max, k_min = r.curvatures.T  # (N,) each; r.d_max, r.d_min, r.normals: (N, 3)
ridge_candidates = np.count_nonzero(r.candidates == fc.FeatureType.RIDGE)
feature_points = np.count_nonzero(r.features)
assert feature_points == detailed.statistics["feature_points"]
## [PerPoint]

## [Callback]
def progress(advancement):
    print(f"\r{100 * advancement:5.1f} %", end="", file=sys.stderr)
    return True  # False stops the run (Ctrl-C too, with KeyboardInterrupt)


network = fc.detect(points, normals, callback=progress)
print(file=sys.stderr)
stopped = fc.detect(points, callback=lambda advancement: advancement < 0.5)
assert stopped.interrupted and len(stopped) == 0
## [Callback]

## [Phases]
# The parameters of this cloud as numbers, then each phase with them: the
# same curves as detect(points, normals), bit for bit.
p = fc.resolve_detection_parameters(points, normals)  # any keyword of detect()
curvatures = fc.compute_principal_curvatures(points, p, normals=normals)  # .curvatures (N, 2), .d_max, ...
candidates = fc.select_feature_candidates(curvatures, p)
features = fc.filter_feature_candidates(points, curvatures, candidates, p)
grown = fc.grow_feature_curves(points, curvatures, features, p)
chained = fc.chain_feature_curves(points, candidates, grown, p)
assert all(a.tobytes() == b.tobytes() for a, b in zip(chained.polylines, network.polylines))
print(p.number_of_neighbors, p.neighbor_radius, grown, "->", chained)
## [Phases]

## [Fit]
fitted = fc.fit_parametric(network, fitting_tolerance=2.0)
print(fitted)  # ParametricNetwork(... lines, ... arcs, ... B-splines; ... junctions)
for i in fitted.arcs:
    center, radius, angle = fitted.center[i], fitted.radius[i], fitted.angle[i]
for i in fitted.bsplines:
    control_points, knots = fitted.control_points[i], fitted.knots[i]  # (c, 3), (c + 4,)
fitted.write(os.path.join(out, "fandisk.parametric.json"))
## [Fit]
