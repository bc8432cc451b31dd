"""detect() on shapes with analytic answers, its inputs and its outputs."""
import os

import numpy as np
import pytest

import feature_curves as fc
from conftest import CUBE_HALF, cube_corners, cube_points, distance_to_cube_edges, sphere_points

# The cube of cell centres has spacing 2: vertices placed on the crest lie
# within a fraction of it from the edge, junctions within one spacing of the corner.
SPACING = 2 * CUBE_HALF / 20


@pytest.fixture(scope="module")
def cube_network(cube):
    return fc.detect(cube[0], per_point=True)


def test_cube_has_12_ridges_meeting_at_8_corners(cube_network):
    net = cube_network
    assert len(net.polylines) == 12
    assert np.all(net.types == fc.FeatureType.RIDGE)
    assert net.type_names == ["ridge"] * 12
    assert net.junctions.shape == (8, 3)
    # Each junction is near one corner, each corner has one.
    d = np.linalg.norm(net.junctions[:, None, :] - cube_corners()[None, :, :], axis=2)
    assert sorted(d.argmin(axis=1).tolist()) == list(range(8))
    assert d.min(axis=1).max() < SPACING
    # Each curve runs from a junction to another: three ends at every junction.
    assert np.all(net.ends >= 0)
    assert np.bincount(net.ends.ravel(), minlength=8).tolist() == [3] * 8
    for j in range(8):
        for curve, end in net.curves_at(j):
            assert net.polylines[curve][end].tobytes() == net.junctions[j].tobytes()


def test_cube_curves_lie_on_its_edges(cube_network):
    for p in cube_network.polylines:
        assert p.dtype == np.float64 and p.ndim == 2 and p.shape[1] == 3
        assert distance_to_cube_edges(p[1:-1]).max() < 0.25 * SPACING
        # A curve spans its edge: from near one corner to near the other.
        assert np.linalg.norm(p[-1] - p[0]) > 2 * CUBE_HALF - 2 * SPACING


def test_inward_normals_turn_the_cube_into_valleys(cube):
    points, normals = cube
    net = fc.detect(points, -normals)
    assert len(net.polylines) == 12
    assert np.all(net.types == fc.FeatureType.VALLEY)
    outward = fc.detect(points, normals)
    assert np.all(outward.types == fc.FeatureType.RIDGE)


def test_statistics_count_the_phases_and_give_the_parameters_as_used(cube_network):
    s = cube_network.statistics
    n = len(cube_points()[0])
    assert s["input_points"] == n and s["distinct_points"] == n
    assert 0 < s["feature_points"] <= s["candidates"] < n
    assert s["interrupted"] is False and cube_network.interrupted is False
    assert set(s["phase_seconds"]) == {"curvatures", "linearity", "growing", "chaining"}
    assert all(t >= 0 for t in s["phase_seconds"].values())
    p = s["parameters"]
    assert isinstance(p, fc.DetectionParameters)
    assert p.average_spacing == pytest.approx(SPACING, rel=0.1) and p.noise >= 0
    assert p.scale_neighbors == 24  # k not given: the scale is measured with the default k
    omega = p.neighbor_radius
    # The documented defaults, from the measured scale.
    # (The cube's sharp edges raise its estimated noise, hence k above 24.)
    k = p.number_of_neighbors
    assert 24 <= k <= 256 and p.degree_fitting == 2 and p.degree_monge == 2
    assert omega == pytest.approx(2.5 * p.average_spacing * (k / 24) ** 0.5, rel=1e-12)
    assert p.ridge_threshold == pytest.approx(0.5 / omega * (k / 24) ** 0.25, rel=1e-12)
    assert p.valley_threshold == pytest.approx(-0.5 / omega * (k / 24) ** 0.25, rel=1e-12)
    assert p.correlation_radius == pytest.approx(3 * omega, rel=1e-12)
    assert p.maximum_gap_length == pytest.approx(4 * omega, rel=1e-12)
    assert p.minimum_curve_length == pytest.approx(3 * omega, rel=1e-12)
    assert (p.correlation_threshold, p.ellipsoid_ratio, p.gap_cone_angle) == (0.75, 0.5, 30.0)
    assert p.join_t_junctions is True


def test_given_parameters_are_reported_as_used(cube):
    net = fc.detect(cube[0], neighbor_radius=4.5, ridge_threshold=0.2, number_of_neighbors=30,
                    join_t_junctions=False, policy="sphere")
    p = net.statistics["parameters"]
    assert (p.neighbor_radius, p.ridge_threshold, p.number_of_neighbors, p.scale_neighbors) == (4.5, 0.2, 30, 30)
    assert p.correlation_radius == 3 * 4.5 and p.join_t_junctions is False


def test_per_point_results(cube_network, cube):
    r = cube_network.point_results
    n = len(cube[0])
    assert r.curvatures.shape == (n, 2) and r.curvatures.dtype == np.float64
    for a in (r.d_max, r.d_min, r.normals):
        assert a.shape == (n, 3)
    assert r.valid.dtype == bool and r.valid.all()
    assert r.candidates.shape == (n,) and r.candidates.dtype == np.uint8
    # Feature points are candidates of the same type.
    f = r.features != fc.FeatureType.NONE
    assert np.all(r.candidates[f] == r.features[f])
    assert np.count_nonzero(r.candidates) == cube_network.statistics["candidates"]
    assert np.count_nonzero(r.features) == cube_network.statistics["feature_points"]
    # Outward unit normals on the faces, away from the edges.
    interior = np.max(np.abs(cube[0]), axis=1) - np.sort(np.abs(cube[0]), axis=1)[:, 1] > 3 * SPACING
    assert np.allclose(r.normals[interior], cube[1][interior], atol=1e-9)
    assert np.allclose(np.linalg.norm(r.d_max, axis=1), 1) and np.allclose(np.einsum("ij,ij->i", r.d_max, r.d_min), 0,
                                                                          atol=1e-12)
    # Flat faces: zero curvature far from the edges; a ridge candidate is convex.
    assert np.abs(r.curvatures[interior]).max() < 1e-9
    ridge = r.candidates == fc.FeatureType.RIDGE
    assert np.all(r.curvatures[ridge, 0] > cube_network.statistics["parameters"].ridge_threshold)
    assert fc.detect(cube[0]).point_results is None


def test_sphere_curvatures_are_one_over_the_radius():
    points = sphere_points(6000, radius=2.0)
    c = fc.compute_principal_curvatures(points)
    assert c.valid.all()
    assert np.allclose(c.k_max, 0.5, rtol=0.01) and np.allclose(c.k_min, 0.5, rtol=0.01)
    # Outward normals: the normal is the direction of the point.
    assert np.allclose(c.normals, points / 2.0, atol=1e-3)
    # A smooth sphere has no creases.
    assert len(fc.detect(points).polylines) == 0


def test_float32_is_read_in_place_and_gives_the_curves_of_its_values(cube):
    single = cube[0].astype(np.float32) * np.float32(1.01)
    a = fc.detect(single)
    b = fc.detect(single.astype(np.float64))
    assert len(a.polylines) == 12
    assert all(x.tobytes() == y.tobytes() for x, y in zip(a.polylines, b.polylines))


def test_any_array_layout_or_sequence_gives_the_same_curves(cube):
    points = cube[0]
    reference = fc.detect(points)
    strided = np.hstack([points, points])[:, :3]
    assert not strided.flags.c_contiguous
    for other in (np.asfortranarray(points), strided, points.tolist()):
        net = fc.detect(other)
        assert len(net.polylines) == len(reference.polylines)
        assert all(x.tobytes() == y.tobytes() for x, y in zip(net.polylines, reference.polylines))


def test_integer_points_are_converted(cube):
    points = np.round(cube[0]).astype(np.int32) * 2 + 1  # odd integers: the same grid, doubled
    net = fc.detect(points)
    assert len(net.polylines) == 12 and len(net.junctions) == 8


def test_duplicates_get_the_values_of_their_first_occurrence(cube):
    points = np.vstack([cube[0], cube[0][:100]])
    net = fc.detect(points, per_point=True)
    assert net.statistics["input_points"] == len(points) and net.statistics["distinct_points"] == len(cube[0])
    r = net.point_results
    assert r.curvatures.shape == (len(points), 2)
    assert r.curvatures[-100:].tobytes() == r.curvatures[:100].tobytes()


def test_a_featureless_cloud_gives_no_curves():
    g = np.linspace(0, 10, 40)
    x, y = (a.ravel() for a in np.meshgrid(g, g))
    net = fc.detect(np.c_[x, y, np.zeros_like(x)])
    assert len(net) == 0 and net.junctions.shape == (0, 3) and net.ends.shape == (0, 2)


def test_the_policies_as_objects(cube):
    a = fc.detect(cube[0], policy="sphere")
    b = fc.detect(cube[0], policy=fc.GrowingSphereNeighborhood())
    c = fc.detect(cube[0], policy=fc.OrientedEllipsoidNeighborhood())
    d = fc.detect(cube[0])
    assert len(a) == len(b) == len(c) == len(d) == 12
    assert all(x.tobytes() == y.tobytes() for x, y in zip(a.polylines, b.polylines))
    assert all(x.tobytes() == y.tobytes() for x, y in zip(c.polylines, d.polylines))
    s = fc.GrowingSphereNeighborhood(initial_fraction=0.25, number_of_steps=3)
    assert (s.initial_fraction, s.number_of_steps) == (0.25, 3)
    assert repr(s) == "GrowingSphereNeighborhood(initial_fraction=0.25, number_of_steps=3)"
    assert len(fc.detect(cube[0], policy=s)) == 12


def test_the_displayed_defaults_are_the_librarys(cube):
    """Passing each default that help() shows gives the curves of passing nothing."""
    reference = fc.detect(cube[0])
    for name, _, default, _ in fc.keywords("detect"):
        if default is None:
            continue
        net = fc.detect(cube[0], **{name: default})
        assert len(net.polylines) == len(reference.polylines), name
        assert all(x.tobytes() == y.tobytes() for x, y in zip(net.polylines, reference.polylines)), name
        # Every keyword but kappa (folded into omega) is a field of the parameters used.
        if name != "neighbor_radius_factor":
            assert getattr(net.statistics["parameters"], name) == default, name


def test_every_keyword_reaches_the_library(cube, models_dir):
    """A value of each keyword that must change the library's result does."""
    points = cube[0]
    base = fc.detect(points, per_point=True)
    b = base.statistics
    assert len(fc.detect(points, ridge_threshold=np.inf).polylines) == 0
    assert len(fc.detect(points, valley_threshold=-np.inf).polylines) == 12
    s = fc.detect(points, valley_threshold=-0.25).statistics
    assert s["parameters"].valley_threshold == -0.25
    assert fc.detect(points, number_of_neighbors=40).statistics["parameters"].number_of_neighbors == 40
    k = b["parameters"].number_of_neighbors
    omega = fc.detect(points, neighbor_radius_factor=3.0).statistics["parameters"].neighbor_radius
    assert omega == pytest.approx(3.0 * b["parameters"].average_spacing * (k / 24) ** 0.5, rel=1e-12)
    assert fc.detect(points, neighbor_radius=6.0).statistics["parameters"].neighbor_radius == 6.0
    assert fc.detect(points, correlation_threshold=1.0).statistics["feature_points"] == 0
    assert fc.detect(points, correlation_radius=1.0).statistics["feature_points"] != b["feature_points"]
    assert fc.detect(points, ellipsoid_ratio=0.05).statistics["feature_points"] != b["feature_points"]
    assert fc.detect(points, maximum_gap_length=1e-3).statistics["gaps_bridged"] == 0 < b["gaps_bridged"]
    short = fc.detect(points, minimum_curve_length=1e6, maximum_gap_length=1e-3).statistics
    assert short["short_curves_removed"] > 0 == b["short_curves_removed"]
    cubic = fc.detect(points, degree_fitting=3, per_point=True).point_results
    assert cubic.curvatures.tobytes() != base.point_results.curvatures.tobytes()
    # degree_monge changes no output of the package (the curvatures are of
    # order 2); that it reaches the library, test_errors shows: 3 > degree_fitting is refused.
    fandisk = fc.read_points(os.path.join(models_dir, "fandisk.off"))[0]
    f = fc.detect(fandisk).statistics
    assert f["t_junctions"] > 0
    assert fc.detect(fandisk, join_t_junctions=False).statistics["t_junctions"] == 0
    wide = fc.detect(fandisk, gap_cone_angle=80.0).statistics
    assert (wide["gaps_bridged"], wide["t_junctions"]) != (f["gaps_bridged"], f["t_junctions"])
