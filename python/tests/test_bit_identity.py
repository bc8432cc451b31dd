"""The binding gives the C++ results bit for bit: against the C++ reference
program (tests/reference.cpp, detect_feature_curves() on the file read as the
tool reads it), and against the command-line tool's output."""
import os
import subprocess

import numpy as np
import pytest

import feature_curves as fc
from conftest import assert_same_network, cube_points, required_path, run_reference, write_xyz


def assert_same_points(network, reference):
    r = network.point_results
    values = np.hstack([r.curvatures, r.d_max, r.d_min, r.normals])
    expected = np.array(reference.points[:, :11], dtype=np.float64)
    assert values.tobytes() == expected.tobytes()
    assert r.valid.tolist() == [bool(v) for v in reference.points[:, 11]]
    assert r.candidates.tolist() == list(reference.points[:, 12])
    assert r.features.tolist() == list(reference.points[:, 13])


def noisy_cube(seed=7):
    points, normals = cube_points(cells=40)
    rng = np.random.default_rng(seed)
    return points + rng.normal(scale=0.08, size=points.shape), normals


CASES = {
    "cube": ([], {}),
    "cube_sphere_policy": (["--policy", "sphere"], {"policy": "sphere"}),
    "cube_parameters": (["number_of_neighbors=30", "correlation_threshold=0.7", "join_t_junctions=false",
                         "gap_cone_angle=25", "ridge_threshold=0.3"],
                        {"number_of_neighbors": 30, "correlation_threshold": 0.7, "join_t_junctions": False,
                         "gap_cone_angle": 25.0, "ridge_threshold": 0.3}),
}


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("with_normals", [False, True])
def test_noisy_cube_as_the_cpp_call(work_dir, case, with_normals):
    points, normals = noisy_cube()
    path = write_xyz(os.path.join(work_dir, f"noisy_cube_{with_normals:d}.{'pwn' if with_normals else 'xyz'}"),
                     points, normals if with_normals else None)
    arguments, keywords = CASES[case]
    reference, _ = run_reference(path, path + f".{case}.reference", *arguments)
    read, read_normals = fc.read_points(path)
    assert read.tobytes() == points.tobytes()  # 17 digits read back exactly
    net = fc.detect(read, read_normals, per_point=True, **keywords)
    assert len(net.polylines) >= 12
    assert_same_network(net, reference)
    assert_same_points(net, reference)


@pytest.mark.parametrize("model", ["fandisk.off", "bunny00.off"])
def test_models_as_the_cpp_call_with_the_fitted_curves(work_dir, models_dir, model):
    path = os.path.join(models_dir, model)
    reference, _ = run_reference(path, os.path.join(work_dir, model + ".reference"), "--fit")
    points, normals = fc.read_points(path)
    assert normals is None
    net = fc.detect(points, per_point=True)
    assert len(net.polylines) > 10
    assert_same_network(net, reference)
    assert_same_points(net, reference)
    fitted = fc.fit_parametric(net)
    assert len(fitted) == len(reference.segments) > 0
    assert fitted.junctions.tobytes() == np.array(reference.fit_junctions).reshape(-1, 3).tobytes()
    for i, row in enumerate(reference.segments):
        kind, feature, polyline = int(row[0]), int(row[1]), int(row[2])
        numbers = [float.fromhex(v) for v in row[3:9]] + [float(row[9]), float(row[10])] + \
            [float.fromhex(v) for v in row[11:20]]
        source, target = numbers[0:3], numbers[3:6]
        junctions = [int(numbers[6]), int(numbers[7])]
        center, normal, (radius, angle, error) = numbers[8:11], numbers[11:14], numbers[14:17]
        count = int(row[20])
        control = [float.fromhex(v) for v in row[21:21 + 3 * count]]
        knots = [float.fromhex(v) for v in row[22 + 3 * count:]]
        assert (fitted.types[i], fitted.feature_types[i], fitted.polyline[i]) == (kind, feature, polyline)
        assert fitted.source[i].tolist() == source and fitted.target[i].tolist() == target
        assert [fitted.source_junction[i], fitted.target_junction[i]] == junctions
        assert fitted.center[i].tolist() == center and fitted.normal[i].tolist() == normal
        assert (fitted.radius[i], fitted.angle[i], fitted.fitting_error[i]) == (radius, angle, error)
        assert fitted.control_points[i].ravel().tolist() == control
        assert fitted.knots[i].tolist() == knots


def test_float32_as_the_cpp_call_on_its_values(work_dir):
    points = noisy_cube(3)[0].astype(np.float32)
    path = write_xyz(os.path.join(work_dir, "noisy_cube_float32.xyz"), points.astype(np.float64))
    reference, _ = run_reference(path, path + ".reference")
    net = fc.detect(points, per_point=True)
    assert_same_network(net, reference)
    assert_same_points(net, reference)


def test_the_tool_writes_the_same_polylines(work_dir, models_dir):
    """The command-line tool's -o (17 digits) and --types, read back: the same curves."""
    tool = required_path("FEATURE_CURVES_TOOL")
    model = os.path.join(models_dir, "fandisk.off")
    out = os.path.join(work_dir, "fandisk_tool.polylines.txt")
    types = os.path.join(work_dir, "fandisk_tool.types.txt")
    done = subprocess.run([tool, model, "-o", out, "--types", types, "--quiet"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    net = fc.detect(*fc.read_points(model))
    from_tool = fc.read_polylines(out)
    assert len(from_tool) == len(net.polylines)
    assert all(a.tobytes() == b.tobytes() for a, b in zip(from_tool, net.polylines))
    with open(types) as f:
        assert f.read().split() == net.type_names
    # And what the binding writes is what the tool writes.
    mine = os.path.join(work_dir, "fandisk_binding.polylines.txt")
    net.write(mine)
    with open(mine) as a, open(out) as b:
        assert a.read() == b.read()
    mine = os.path.join(work_dir, "fandisk_binding.types.txt")
    net.write(mine)
    with open(mine) as a, open(types) as b:
        assert a.read() == b.read()
