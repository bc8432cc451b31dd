"""Readers and writers: the tool's formats, read and written by its own code."""
import json

import numpy as np
import pytest

import feature_curves as fc
from conftest import write_xyz


@pytest.fixture(scope="module")
def cube_curves(cube):
    return fc.detect(cube[0])


def test_read_points_of_every_format(tmp_path, cube):
    points, normals = cube
    xyz = write_xyz(tmp_path / "cube.xyz", points)
    pwn = write_xyz(tmp_path / "cube.pwn", points, normals)
    off = tmp_path / "cube.off"
    off.write_text(f"OFF\n{len(points)} 0 0\n" + "".join("%.17g %.17g %.17g\n" % tuple(p) for p in points))
    ply = tmp_path / "cube.ply"
    ply.write_text("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
                   "property double z\nproperty double nx\nproperty double ny\nproperty double nz\nend_header\n"
                   % len(points) + "".join("%.17g %.17g %.17g %g %g %g\n" % tuple(r) for r in np.hstack(cube)))
    obj = tmp_path / "cube.obj"
    obj.write_text("".join("v %.17g %.17g %.17g\n" % tuple(p) for p in points))
    for path, has_normals in [(xyz, False), (pwn, True), (off, False), (ply, True), (obj, False)]:
        read, read_normals = fc.read_points(path)
        assert read.dtype == np.float64 and read.shape == points.shape, path
        assert read.tobytes() == points.tobytes(), path
        if has_normals:
            assert read_normals.tobytes() == normals.tobytes(), path
        else:
            assert read_normals is None, path
    assert ".ply" in fc._core.input_extensions()


def test_polylines_round_trip_exactly(tmp_path, cube_curves):
    path = tmp_path / "cube.polylines.txt"
    cube_curves.write(path)
    back = fc.read_polylines(path)
    assert len(back) == 12
    assert all(a.tobytes() == b.tobytes() for a, b in zip(back, cube_curves.polylines))
    lines = path.read_text().splitlines()
    assert len(lines) == 12 and int(lines[0].split()[0]) == len(cube_curves.polylines[0])
    # .txt is the same format.
    cube_curves.write(tmp_path / "cube.txt")
    assert (tmp_path / "cube.txt").read_text() == path.read_text()


def test_ply_and_obj(tmp_path, cube_curves):
    ascii_ply = tmp_path / "ascii.ply"
    cube_curves.write(ascii_ply, binary=False)
    text = ascii_ply.read_text()
    vertices = {tuple(p) for line in cube_curves.polylines for p in line.tolist()}
    edges = sum(len(p) - 1 for p in cube_curves.polylines)
    assert f"element vertex {len(vertices)}\n" in text and f"element edge {edges}\n" in text
    body = text.split("end_header\n")[1].splitlines()
    assert len(body) == len(vertices) + edges
    assert body[0].split()[3:] == ["200", "30", "30"]  # ridges red
    binary_ply = tmp_path / "binary.ply"
    cube_curves.write(binary_ply)
    assert b"format binary_little_endian 1.0" in binary_ply.read_bytes()[:100]
    obj = tmp_path / "cube.obj"
    cube_curves.write(obj)
    lines = obj.read_text().splitlines()
    assert sum(line.startswith("v ") for line in lines) == len(vertices)
    assert sum(line.startswith("l ") for line in lines) == 12 and "g ridges" in lines


def test_parametric_json(tmp_path, cube_curves):
    fitted = fc.fit_parametric(cube_curves)
    path = tmp_path / "cube.json"
    fitted.write(path)
    data = json.loads(path.read_text())
    assert data["version"] == 1 and len(data["segments"]) == 12 and len(data["junctions"]) == 8
    assert all(s["type"] == "line" and s["feature"] == "ridge" for s in data["segments"])
    assert [s["source"] for s in data["segments"]] == fitted.source.tolist()
    fitted.write(tmp_path / "sampled.polylines.txt")
    assert len(fc.read_polylines(tmp_path / "sampled.polylines.txt")) == 12


def test_network_from_arrays(tmp_path):
    a = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]])
    b = [[2.0, 0, 0], [2, 1, 0]]
    c = [[2.0, 0, 0], [2, -1, 0]]
    net = fc.Network([a, b, c], [1, 2, 2], junctions=[[2.0, 0, 0]])
    assert net.ends.tolist() == [[-1, 0], [0, -1], [0, -1]]
    assert net.curves_at(0) == [(0, -1), (1, 0), (2, 0)]
    assert net.type_names == ["ridge", "valley", "valley"]
    assert repr(net) == "Network(3 curves: 1 ridges, 2 valleys; 1 junctions)"
    net.write(tmp_path / "net.polylines.txt")
    assert [p.tolist() for p in fc.read_polylines(tmp_path / "net.polylines.txt")] == [a.tolist(), b, c]
