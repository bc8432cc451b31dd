"""Open3D interop: from_open3d(), Network.to_open3d(), and a PLY round trip
through Open3D.  Skipped, with a message, where Open3D is not installed."""
import numpy as np
import pytest

import feature_curves as fc

o3d = pytest.importorskip("open3d", reason="Open3D is not installed (Debian: python3-open3d)")


def point_cloud(points, normals=None):
    cloud = o3d.geometry.PointCloud()
    cloud.points = o3d.utility.Vector3dVector(points)
    if normals is not None:
        cloud.normals = o3d.utility.Vector3dVector(normals)
    return cloud


def test_from_open3d_takes_points_and_normals(cube):
    points, normals = fc.from_open3d(point_cloud(*cube))
    assert points.tobytes() == cube[0].tobytes() and normals.tobytes() == cube[1].tobytes()
    points, normals = fc.from_open3d(point_cloud(cube[0]))
    assert normals is None
    a = fc.detect(*fc.from_open3d(point_cloud(cube[0], -cube[1])))
    assert len(a) == 12 and np.all(a.types == fc.FeatureType.VALLEY)


def test_to_open3d_gives_a_line_set_coloured_by_type(cube):
    net = fc.detect(cube[0])
    lines = net.to_open3d()
    assert isinstance(lines, o3d.geometry.LineSet)
    vertices = np.asarray(lines.points)
    edges = np.asarray(lines.lines)
    colors = np.asarray(lines.colors)
    assert len(edges) == sum(len(p) - 1 for p in net.polylines) == len(colors)
    # Curves that meet share the vertex: the 8 junctions are vertices once each.
    assert len(vertices) == len({tuple(p) for line in net.polylines for p in line.tolist()})
    for j in net.junctions:
        assert np.count_nonzero(np.all(vertices == j, axis=1)) == 1
    # The first curve's edges join its vertices in order.
    first = net.polylines[0]
    assert np.array_equal(vertices[edges[: len(first) - 1, 0]], first[:-1])
    assert np.allclose(colors, np.array([200, 30, 30]) / 255.0)
    mixed = fc.Network([[[0.0, 0, 0], [1, 0, 0]], [[1.0, 0, 0], [1, 1, 0]]], [fc.FeatureType.RIDGE,
                                                                             fc.FeatureType.VALLEY])
    assert np.allclose(np.asarray(mixed.to_open3d().colors), np.array([[200, 30, 30], [30, 80, 210]]) / 255.0)


def test_a_ply_read_by_open3d_detected_and_written(tmp_path, cube):
    ply = str(tmp_path / "cube.ply")
    assert o3d.io.write_point_cloud(ply, point_cloud(*cube), write_ascii=False)
    cloud = o3d.io.read_point_cloud(ply)
    points, normals = fc.from_open3d(cloud)
    net = fc.detect(points, normals)
    # The same curves as from the tool's reader of the same file.
    same = fc.detect(*fc.read_points(ply))
    assert all(a.tobytes() == b.tobytes() for a, b in zip(net.polylines, same.polylines))
    out = str(tmp_path / "curves.ply")
    assert o3d.io.write_line_set(out, net.to_open3d())
    back = o3d.io.read_line_set(out)
    assert np.asarray(back.points).tobytes() == np.asarray(net.to_open3d().points).tobytes()
    assert len(back.lines) == sum(len(p) - 1 for p in net.polylines)
