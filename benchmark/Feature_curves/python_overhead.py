"""The overhead of the Python binding against the C++ call, on the armadillo
resampled to the thesis' 172,974 points: feature_curves.detect() and the C++
reference program (python/tests/reference.cpp: detect_feature_curves() on a
Point_set_3, with the per-point maps) on the same points, alternating runs,
medians (of the C++, the calls after the first of each process).  Not a
test: it prints the figures.

    /usr/bin/python3 benchmark/Feature_curves/python_overhead.py \
        [--build build] [--runs 7] [--points 172974]

The build folder must hold the module (target feature_curves_python) and the
reference (target feature_curves_python_reference).
"""
import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np


def read_off(path):
    """The vertices and triangles of an OFF mesh (triangles only, as armadillo.off)."""
    with open(path) as f:
        tokens = f.read().split()
    if tokens[0] != "OFF":
        raise SystemExit(f"{path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    v = np.array(tokens[4:4 + 3 * nv], dtype=np.float64).reshape(nv, 3)
    faces = np.array(tokens[4 + 3 * nv:4 + 3 * nv + 4 * nf], dtype=np.int64).reshape(nf, 4)
    if np.any(faces[:, 0] != 3):
        raise SystemExit(f"{path}: only triangles are supported")
    return v, faces[:, 1:]


def resample(vertices, triangles, count, seed):
    """`count` points uniform on the surface (area-weighted triangles, uniform barycentric)."""
    rng = np.random.default_rng(seed)
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    chosen = rng.choice(len(triangles), size=count, p=area / area.sum())
    u, v = rng.random(count), rng.random(count)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    return a[chosen] + u[:, None] * (b[chosen] - a[chosen]) + v[:, None] * (c[chosen] - a[chosen])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(root, "build"))
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--points", type=int, default=172974)
    parser.add_argument("--seed", type=int, default=172974)
    o = parser.parse_args()
    sys.path.insert(0, os.path.join(o.build, "python"))
    import feature_curves as fc

    reference = os.path.join(o.build, "python", "feature_curves_python_reference")
    model = os.path.join(o.build, "models", "armadillo.off")
    for path in (reference, model):
        if not os.path.exists(path):
            raise SystemExit(f"{path} is missing (build the targets feature_curves_python and "
                             "feature_curves_python_reference; scripts/setup.sh unpacks the models)")
    points = resample(*read_off(model), o.points, o.seed)
    with tempfile.TemporaryDirectory() as folder:
        xyz = os.path.join(folder, "armadillo.xyz")
        np.savetxt(xyz, points, fmt="%.17g")
        points, _ = fc.read_points(xyz)  # the doubles the C++ reads
        fc.detect(points)  # warm-up: first-touch of the pages, TBB's threads
        cpp, python, plain = [], [], []
        for _ in range(o.runs):
            out = subprocess.run([reference, xyz, os.path.join(folder, "out.txt"), "--repeat", "3"],
                                 capture_output=True, text=True, check=True).stdout
            # The calls after the first of the process: warm, as Python's.
            cpp.extend(tuple(float(x) for x in line.split()[1:]) for line in out.splitlines()[1:])
            python.append(timed(lambda: fc.detect(points, per_point=True)))
            plain.append(timed(lambda: fc.detect(points)))
        net = fc.detect(points)
    print(f"machine     {platform.node()}: {os.cpu_count()} cores, {platform.machine()}, load average "
          f"{os.getloadavg()[0]:.2f} at the end")
    print(f"input       armadillo.off resampled to {len(points)} points (seed {o.seed}); "
          f"{len(net.polylines)} curves, {len(net.junctions)} junctions; {o.runs} runs of each, alternating")
    rows = [("C++ detect_feature_curves(), per-point maps", cpp), ("Python detect(per_point=True)", python),
            ("Python detect()", plain)]
    print(f"{'':46} {'wall (s)':>9} {'CPU (s)':>9}   (medians)")
    for name, runs in rows:
        print(f"{name:46} {median(runs, 0):9.4f} {median(runs, 1):9.4f}")
    for i, what in enumerate(("wall", "CPU")):
        c, p = median(cpp, i), median(python, i)
        print(f"overhead    {what}: {100 * (p - c) / c:+.1f} % (target < 5 %)")


def timed(call):
    wall, cpu = time.perf_counter(), time.process_time()
    call()
    return time.perf_counter() - wall, time.process_time() - cpu


def median(runs, i):
    return statistics.median(r[i] for r in runs)


if __name__ == "__main__":
    main()
