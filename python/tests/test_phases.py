"""Each phase as a function of its own, and fit_parametric()."""
import numpy as np
import pytest

import feature_curves as fc
from conftest import CUBE_HALF, cube_corners, distance_to_cube_edges


@pytest.fixture(scope="module")
def pipeline(cube):
    """The four phases in turn, with the scale and thresholds that detect() used."""
    points = cube[0]
    detected = fc.detect(points, per_point=True)
    used = detected.statistics["parameters"]
    omega = used["neighbor_radius"]
    curvatures = fc.compute_principal_curvatures(points)
    candidates = fc.select_feature_candidates(curvatures, used["ridge_threshold"], used["valley_threshold"])
    features = fc.filter_feature_candidates(points, curvatures, candidates, neighbor_radius=omega)
    grown = fc.grow_feature_curves(points, curvatures, features, neighbor_radius=omega)
    chained = fc.chain_feature_curves(grown, neighbor_radius=omega)
    return dict(points=points, detected=detected, curvatures=curvatures, candidates=candidates, features=features,
                grown=grown, chained=chained, omega=omega)


def test_the_phases_give_what_detect_gives(pipeline):
    r = pipeline["detected"].point_results
    c = pipeline["curvatures"]
    for name in ("curvatures", "d_max", "d_min", "normals", "valid"):
        assert getattr(c, name).tobytes() == getattr(r, name).tobytes(), name
    assert pipeline["candidates"].tobytes() == r.candidates.tobytes()
    assert pipeline["features"].tobytes() == r.features.tobytes()
    # The curves: the same graph.  (Not the same vertices: detect() grows on
    # its points in spatial order, grow_feature_curves() in input order.)
    detected, chained = pipeline["detected"], pipeline["chained"]
    assert len(chained) == len(detected) == 12
    assert len(chained.junctions) == len(detected.junctions) == 8
    assert np.abs(np.sort(chained.junctions, axis=0) - np.sort(detected.junctions, axis=0)).max() < 1.0


def test_growing_gives_open_polylines_that_chaining_joins(pipeline):
    grown, chained = pipeline["grown"], pipeline["chained"]
    assert len(grown) >= 12 and grown.junctions.shape == (0, 3) and np.all(grown.ends == -1)
    for p in grown.polylines:
        assert distance_to_cube_edges(p).max() < 0.5
    assert len(chained.junctions) == 8 and np.all(chained.ends >= 0)
    # The input network is left as it was.
    assert grown.junctions.shape == (0, 3)


def test_chaining_parameters(pipeline):
    grown = pipeline["grown"]
    # No gap bridged and every short curve kept: the grown polylines stay apart.
    apart = fc.chain_feature_curves(grown, maximum_gap_length=1e-6, minimum_curve_length=0.0)
    assert len(apart) == len(grown) and len(apart.junctions) == 0
    with pytest.raises(ValueError, match=r"gap_cone_angle must be in \(0, 90\) degrees"):
        fc.chain_feature_curves(grown, neighbor_radius=pipeline["omega"], gap_cone_angle=0.0)


def test_fit_parametric_gives_the_twelve_edges_as_lines(pipeline):
    fitted = fc.fit_parametric(pipeline["detected"])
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
    assert fitted.average_spacing == pipeline["detected"].statistics["average_spacing"]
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
