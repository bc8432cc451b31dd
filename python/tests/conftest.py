"""Shared data of the Python tests: analytic shapes, the C++ reference, paths.

CTest (python/CMakeLists.txt) sets FEATURE_CURVES_REFERENCE (the C++
reference program), FEATURE_CURVES_TOOL, FEATURE_CURVES_MODELS_DIR,
FEATURE_CURVES_PYTHON_WORK_DIR and PYTHONPATH (the built package).
"""
import os
import subprocess

import numpy as np
import pytest

import feature_curves as fc

CUBE_HALF = 20.0


def cube_points(cells=20, half=CUBE_HALF):
    """The six faces of the cube [-half, half]^3 sampled on a cells x cells
    grid of cell centres (6 cells^2 distinct points, none on an edge), as
    the tool's end-to-end tests sample it; and the outward normals."""
    step = 2 * half / cells
    g = -half + step * (np.arange(cells) + 0.5)
    a, b = (x.ravel() for x in np.meshgrid(g, g, indexing="ij"))
    points, normals = [], []
    for axis in range(3):
        for side in (-1.0, 1.0):
            p = np.empty((a.size, 3))
            p[:, axis] = side * half
            p[:, (axis + 1) % 3] = a
            p[:, (axis + 2) % 3] = b
            n = np.zeros_like(p)
            n[:, axis] = side
            points.append(p)
            normals.append(n)
    return np.vstack(points), np.vstack(normals)


def cube_corners(half=CUBE_HALF):
    return np.array([[x, y, z] for x in (-half, half) for y in (-half, half) for z in (-half, half)])


def distance_to_cube_edges(p, half=CUBE_HALF):
    """Distance of each row of p to the nearest of the 12 edges of the cube."""
    p = np.atleast_2d(p)
    best = np.full(len(p), np.inf)
    for axis in range(3):
        others = [a for a in range(3) if a != axis]
        for s in (-half, half):
            for t in (-half, half):
                along = np.clip(p[:, axis], -half, half)
                d = np.sqrt((p[:, others[0]] - s) ** 2 + (p[:, others[1]] - t) ** 2 + (p[:, axis] - along) ** 2)
                best = np.minimum(best, d)
    return best


def sphere_points(n=4000, radius=2.0):
    """A Fibonacci sphere: n nearly uniform points of the sphere of `radius`."""
    i = np.arange(n) + 0.5
    phi = np.arccos(1 - 2 * i / n)
    theta = np.pi * (1 + 5 ** 0.5) * i
    return radius * np.c_[np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)]


@pytest.fixture(scope="session")
def cube():
    return cube_points()


@pytest.fixture(scope="session")
def work_dir(tmp_path_factory):
    folder = os.environ.get("FEATURE_CURVES_PYTHON_WORK_DIR")
    if folder:
        os.makedirs(folder, exist_ok=True)
        return folder
    return str(tmp_path_factory.mktemp("feature_curves"))


def required_path(variable):
    path = os.environ.get(variable)
    if not path or not os.path.exists(path):
        pytest.fail(f"{variable} is not set to an existing path (CTest sets it)")
    return path


@pytest.fixture(scope="session")
def models_dir():
    folder = required_path("FEATURE_CURVES_MODELS_DIR")
    for model in ("fandisk.off", "bunny00.off"):
        if not os.path.exists(os.path.join(folder, model)):
            pytest.fail(f"{model} is missing from {folder} (scripts/setup.sh unpacks it)")
    return folder


def write_xyz(path, points, normals=None):
    """Points (and normals: .pwn) with 17 significant digits, which read back exactly."""
    data = points if normals is None else np.hstack([points, normals])
    np.savetxt(path, data, fmt="%.17g")
    return path


class Reference:
    """The C++ result on a file: polylines, types, junctions, per-point values, fitted segments."""

    def __init__(self, path):
        self.polylines, self.types, self.junctions, self.points = [], [], [], []
        self.segments, self.fit_junctions = [], []
        with open(path) as f:
            for line in f:
                kind, *values = line.split()
                if kind == "polyline":
                    self.polylines.append(np.array([float.fromhex(v) for v in values[1:]]).reshape(-1, 3))
                elif kind == "type":
                    self.types.append(int(values[0]))
                elif kind == "junction":
                    self.junctions.append([float.fromhex(v) for v in values])
                elif kind == "point":
                    self.points.append([float.fromhex(v) for v in values[:11]] + [int(v) for v in values[11:]])
                elif kind == "segment":
                    self.segments.append(values)
                elif kind == "fit_junction":
                    self.fit_junctions.append([float.fromhex(v) for v in values])
        self.junctions = np.array(self.junctions).reshape(-1, 3)
        self.points = np.array(self.points, dtype=object).reshape(-1, 14)


def run_reference(input_path, output_path, *arguments):
    program = required_path("FEATURE_CURVES_REFERENCE")
    done = subprocess.run([program, input_path, output_path, *arguments], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return Reference(output_path), done.stdout


def assert_same_network(network, reference):
    """Every coordinate equal, bit for bit (0.0 and -0.0 told apart)."""
    assert len(network.polylines) == len(reference.polylines)
    for mine, theirs in zip(network.polylines, reference.polylines):
        assert mine.shape == theirs.shape
        assert mine.tobytes() == theirs.tobytes()
    assert network.types.tolist() == reference.types
    assert network.junctions.tobytes() == reference.junctions.tobytes()


@pytest.fixture
def fc_module():
    return fc
