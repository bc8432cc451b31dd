"""resolve_detection_parameters(), each phase as a function of its own,
chain_polylines() and fit_parametric()."""
import dataclasses
import os

import numpy as np
import pytest

import feature_curves as fc
from conftest import CUBE_HALF, cube_corners, cube_points, distance_to_cube_edges


def noisy_cube(sigma=0.25, seed=11):
    """The cube of spacing 1 with Gaussian noise of `sigma` spacings, and its
    outward normals: above 0.1 spacings the noise raises k."""
    points, normals = cube_points(cells=40)
    return points + np.random.default_rng(seed).normal(scale=sigma, size=points.shape), normals


def run_phases(points, normals=None, policy="ellipsoid", **keywords):
    """The five phase calls after resolve_detection_parameters(), as the manual shows them."""
    p = fc.resolve_detection_parameters(points, normals, **keywords)
    curvatures = fc.compute_principal_curvatures(points, p, normals=normals)
    candidates = fc.select_feature_candidates(curvatures, p)
    features = fc.filter_feature_candidates(points, curvatures, candidates, p, policy=policy)
    grown = fc.grow_feature_curves(points, curvatures, features, p)
    chained = fc.chain_feature_curves(points, candidates, grown, p)
    return dict(parameters=p, curvatures=curvatures, candidates=candidates, features=features, grown=grown,
                chained=chained)


def assert_phases_are_detect(points, normals=None, policy="ellipsoid", **keywords):
    """The phases one by one give what detect() gives, bit for bit: every
    per-point value, every vertex, junction and type, the counts of phase 4
    and the parameters."""
    detected = fc.detect(points, normals, policy=policy, per_point=True, **keywords)
    phases = run_phases(points, normals, policy, **keywords)
    r, c = detected.point_results, phases["curvatures"]
    for name in ("curvatures", "d_max", "d_min", "normals", "valid"):
        assert getattr(c, name).tobytes() == getattr(r, name).tobytes(), name
    assert phases["candidates"].tobytes() == r.candidates.tobytes()
    assert phases["features"].tobytes() == r.features.tobytes()
    chained = phases["chained"]
    assert len(detected) > 0
    assert len(chained.polylines) == len(detected.polylines)
    for mine, theirs in zip(chained.polylines, detected.polylines):
        assert mine.shape == theirs.shape and mine.tobytes() == theirs.tobytes()
    assert chained.types.tobytes() == detected.types.tobytes()
    assert chained.junctions.tobytes() == detected.junctions.tobytes()
    s = detected.statistics
    assert phases["grown"].statistics["grown_polylines"] == s["grown_polylines"]
    for name in ("gaps_bridged", "t_junctions", "short_curves_removed"):
        assert chained.statistics[name] == s[name], name
    assert phases["parameters"] == s["parameters"] == chained.statistics["parameters"]
    return detected, phases


@pytest.fixture(scope="module")
def noisy():
    return noisy_cube()


def test_the_phases_are_detect_on_a_noisy_cube(noisy):
    detected, phases = assert_phases_are_detect(noisy[0])
    p = phases["parameters"]
    assert p.number_of_neighbors > 24  # the noise raised k: the adaptive path
    assert len(detected) >= 12


def test_the_phases_are_detect_with_normals_keywords_and_the_sphere(noisy):
    assert_phases_are_detect(noisy[0], noisy[1])
    assert_phases_are_detect(noisy[0], policy="sphere", correlation_threshold=0.7, join_t_junctions=False)
    doubled = np.vstack([noisy[0], noisy[0][:3000]])  # duplicates, which every phase merges
    assert_phases_are_detect(doubled, number_of_neighbors=40)


def test_the_phases_are_detect_on_fandisk(models_dir):
    points, normals = fc.read_points(os.path.join(models_dir, "fandisk.off"))
    detected, _ = assert_phases_are_detect(points, normals)
    assert detected.statistics["t_junctions"] > 0


def test_resolved_parameters_follow_the_rules_of_the_defaults(noisy):
    points = cube_points()[0]  # clean, spacing 2
    p = fc.resolve_detection_parameters(points)
    assert isinstance(p, fc.DetectionParameters)
    assert p == fc.detect(points).statistics["parameters"]
    assert p.average_spacing == pytest.approx(2 * CUBE_HALF / 20, rel=0.05)
    k = p.number_of_neighbors
    omega = p.neighbor_radius
    assert omega == pytest.approx(2.5 * p.average_spacing * max(1.0, k / 24) ** 0.5, rel=1e-12)
    assert p.ridge_threshold == pytest.approx(0.5 / omega * max(1.0, k / 24) ** 0.25, rel=1e-12)
    assert p.correlation_radius == pytest.approx(3 * omega, rel=1e-12)
    assert (p.degree_fitting, p.degree_monge, p.ellipsoid_ratio, p.correlation_threshold) == (2, 2, 0.5, 0.75)
    noisy_p = fc.resolve_detection_parameters(noisy[0])
    assert noisy_p.noise / noisy_p.average_spacing > 0.1 and noisy_p.number_of_neighbors > 24
    given = fc.resolve_detection_parameters(noisy[0], number_of_neighbors=30, neighbor_radius=0.75,
                                            correlation_radius=2.0, join_t_junctions=False, gap_cone_angle=20.0)
    assert (given.number_of_neighbors, given.scale_neighbors, given.neighbor_radius) == (30, 30, 0.75)
    assert (given.correlation_radius, given.join_t_junctions, given.gap_cone_angle) == (2.0, False, 20.0)
    assert given.maximum_gap_length == pytest.approx(4 * 0.75, rel=1e-15)


def test_the_fields_are_those_of_the_cpp_struct():
    names = [f.name for f in dataclasses.fields(fc.DetectionParameters)]
    assert names == ["average_spacing", "noise", "scale_neighbors", "number_of_neighbors", "degree_fitting",
                     "degree_monge", "neighbor_radius", "ridge_threshold", "valley_threshold", "correlation_radius",
                     "ellipsoid_ratio", "correlation_threshold", "maximum_gap_length", "gap_cone_angle",
                     "join_t_junctions", "minimum_curve_length", "local_scale"]
    # A default-constructed struct: no phase takes it.
    empty = fc.DetectionParameters()
    assert empty.number_of_neighbors == 0 and empty.neighbor_radius == 0.0 and empty.join_t_junctions is True
    assert "sigma_min" in fc.DetectionParameters.__doc__


@pytest.fixture(scope="module")
def pipeline(cube):
    return dict(points=cube[0], **run_phases(cube[0]))


def test_growing_gives_open_polylines_that_chaining_joins(pipeline):
    grown, chained = pipeline["grown"], pipeline["chained"]
    assert len(grown) >= 12 and grown.junctions.shape == (0, 3) and np.all(grown.ends == -1)
    for p in grown.polylines:
        assert distance_to_cube_edges(p).max() < 0.5
    assert len(chained) == 12 and len(chained.junctions) == 8 and np.all(chained.ends >= 0)
    # The input network is left as it was.
    assert grown.junctions.shape == (0, 3)


def test_the_phases_use_the_parameters_they_are_given(pipeline):
    points, c, p = pipeline["points"], pipeline["curvatures"], pipeline["parameters"]
    assert np.count_nonzero(fc.select_feature_candidates(c, dataclasses.replace(p, ridge_threshold=np.inf))) == 0
    none = fc.filter_feature_candidates(points, c, pipeline["candidates"], dataclasses.replace(p,
                                                                                               correlation_threshold=1.0))
    assert np.count_nonzero(none) == 0
    apart = fc.chain_feature_curves(points, pipeline["candidates"], pipeline["grown"],
                                    dataclasses.replace(p, maximum_gap_length=1e-6, minimum_curve_length=0.0))
    assert len(apart) == len(pipeline["grown"]) and len(apart.junctions) == 0
    cubic = fc.compute_principal_curvatures(points, dataclasses.replace(p, degree_fitting=3))
    assert cubic.curvatures.tobytes() != c.curvatures.tobytes()
    # Without parameters, phase 1 resolves the defaults itself.
    assert fc.compute_principal_curvatures(points).curvatures.tobytes() == c.curvatures.tobytes()


def test_chain_polylines(pipeline):
    grown = pipeline["grown"]
    omega = pipeline["parameters"].neighbor_radius
    chained = fc.chain_polylines(grown, neighbor_radius=omega)
    assert len(chained) == 12 and len(chained.junctions) == 8
    # No gap bridged and every short curve kept: the grown polylines stay apart.
    apart = fc.chain_polylines(grown, maximum_gap_length=1e-6, minimum_curve_length=0.0)
    assert len(apart) == len(grown) and len(apart.junctions) == 0
    assert apart.statistics == {"gaps_bridged": 0, "t_junctions": 0, "short_curves_removed": 0}
    with pytest.raises(ValueError, match=r"gap_cone_angle must be in \(0, 90\) degrees, got 0$"):
        fc.chain_polylines(grown, neighbor_radius=omega, gap_cone_angle=0.0)


def test_fit_parametric_gives_the_twelve_edges_as_lines(cube):
    detected = fc.detect(cube[0])
    fitted = fc.fit_parametric(detected)
    assert len(fitted) == 12 and len(fitted.lines) == 12 and len(fitted.arcs) == 0 and len(fitted.bsplines) == 0
    assert np.all(fitted.types == fc.ParametricType.LINE)
    assert np.all(fitted.feature_types == fc.FeatureType.RIDGE)
    assert fitted.junctions.shape == (8, 3)
    d = np.linalg.norm(fitted.junctions[:, None] - cube_corners()[None], axis=2)
    assert d.min(axis=1).max() < 1.0
    # Every end is at a junction, identical to it.
    for i in range(len(fitted)):
        assert fitted.source[i].tobytes() == fitted.junctions[fitted.source_junction[i]].tobytes()
        assert fitted.target[i].tobytes() == fitted.junctions[fitted.target_junction[i]].tobytes()
        assert fitted.length(i) == pytest.approx(2 * CUBE_HALF, abs=2.0)
        middle = fitted.point(i, 0.5)
        assert middle == pytest.approx((fitted.source[i] + fitted.target[i]) / 2)
        assert fitted.control_points[i].shape == (0, 3) and fitted.knots[i].shape == (0,)
    assert np.all(fitted.radius == 0) and np.all(fitted.fitting_error < fitted.tolerance)
    assert fitted.average_spacing == detected.statistics["parameters"].average_spacing
    sampled = fitted.sample()
    assert len(sampled) == 12 and len(sampled.junctions) == 8


def test_fit_parametric_finds_a_circle_and_splines():
    t = np.linspace(0, 2 * np.pi, 200)
    circle = np.c_[3 * np.cos(t), 3 * np.sin(t), np.zeros_like(t)]
    circle[-1] = circle[0]
    s = np.linspace(0, 4 * np.pi, 300)
    wave = np.c_[s, np.sin(s), 0.3 * s]
    fitted = fc.fit_parametric(fc.Network([circle, wave], [fc.FeatureType.RIDGE, fc.FeatureType.VALLEY]),
                               average_spacing=float(np.linalg.norm(circle[1] - circle[0])))
    arcs, splines = fitted.arcs, fitted.bsplines
    assert len(arcs) == 1 and len(splines) >= 1
    a = arcs[0]
    assert fitted.radius[a] == pytest.approx(3.0, rel=1e-3)
    assert fitted.angle[a] == pytest.approx(2 * np.pi)
    assert np.abs(fitted.center[a]).max() < 1e-3 and abs(abs(fitted.normal[a][2]) - 1) < 1e-9
    for i in splines:
        assert fitted.feature_types[i] == fc.FeatureType.VALLEY
        assert len(fitted.knots[i]) == len(fitted.control_points[i]) + 4
        assert fitted.control_points[i][0].tolist() == fitted.source[i].tolist()
    looser = fc.fit_parametric(fc.Network([wave], [fc.FeatureType.RIDGE]), average_spacing=0.05,
                               fitting_tolerance=20.0, maximum_control_points=6)
    assert all(len(c) <= 6 for c in looser.control_points)
