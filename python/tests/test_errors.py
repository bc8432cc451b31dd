"""Every error path: ValueError and TypeError with the library's message."""
import dataclasses
import re

import numpy as np
import pytest

import feature_curves as fc


@pytest.fixture(scope="module")
def points(cube):
    return cube[0]


@pytest.mark.parametrize("bad, message", [
    (np.zeros((10, 2)), r"points must be an \(N, 3\) array, not of shape \(10, 2\)"),
    (np.zeros(30), r"points must be an \(N, 3\) array, not of shape \(30,\)"),
    (np.zeros((2, 5, 3)), r"not of shape \(2, 5, 3\)"),
])
def test_wrong_shapes_are_value_errors(bad, message):
    with pytest.raises(ValueError, match=message):
        fc.detect(bad)


@pytest.mark.parametrize("bad, message", [
    (np.array([["a", "b", "c"]]), "points must be an array of real numbers, not of dtype <U1"),
    (np.zeros((5, 3), dtype=complex), "not of dtype complex128"),
    (np.zeros((5, 3), dtype=bool), "not of dtype bool"),
    (None, r"points must be an \(N, 3\) array, not None"),
])
def test_wrong_dtypes_are_type_errors(bad, message):
    with pytest.raises(TypeError, match=message):
        fc.detect(bad)


def test_empty_input():
    with pytest.raises(ValueError, match="^Feature_curves: the input point range is empty$"):
        fc.detect(np.zeros((0, 3)))


def test_too_few_points():
    with pytest.raises(ValueError, match="Feature_curves: the input has 3 distinct points; a jet of degree 2 needs "
                                         "at least 6"):
        fc.detect(np.eye(3))


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_points(points, value):
    p = points.copy()
    p[7, 1] = value
    with pytest.raises(ValueError, match=r"^Feature_curves: input point 7 has a non-finite coordinate"):
        fc.detect(p)
    with pytest.raises(ValueError, match=r"input point 7 has a non-finite coordinate"):
        fc.compute_principal_curvatures(p)


def test_non_finite_normals(cube):
    normals = cube[1].copy()
    normals[3, 0] = np.nan
    with pytest.raises(ValueError, match="^Feature_curves: input normal 3 has a non-finite coordinate$"):
        fc.detect(cube[0], normals)


def test_normals_of_another_size(cube):
    with pytest.raises(ValueError, match="normals must have one row per point: 5 rows for 2400 points"):
        fc.detect(cube[0], cube[1][:5])
    with pytest.raises(ValueError, match=r"normals must be an \(N, 3\) array"):
        fc.detect(cube[0], cube[1][:, :2])


@pytest.mark.parametrize("keyword, value, message", [
    ("ridge_threshold", -1.0, "ridge_threshold must be positive (+infinity: no ridges), got -1"),
    ("ridge_threshold", np.nan, "ridge_threshold must be positive (+infinity: no ridges), got nan"),
    ("valley_threshold", 0.5, "valley_threshold must be negative (-infinity: no valleys), got 0.5"),
    ("number_of_neighbors", 3, "number_of_neighbors must be an integer in [6, 10000]: a jet of degree 2 needs that "
                               "many points, got 3"),
    ("number_of_neighbors", 24.5, "number_of_neighbors must be an integer in [6, 10000]: a jet of degree 2 needs "
                                  "that many points, got 24.5"),
    ("degree_fitting", 5, "degree_fitting must be an integer in [2, 4], got 5"),
    ("degree_monge", 3, "degree_monge must be an integer in [2, degree_fitting], got 3"),
    ("neighbor_radius", 0.0, "neighbor_radius must be a positive finite length, got 0"),
    ("neighbor_radius", np.inf, "neighbor_radius must be a positive finite length, got inf"),
    ("neighbor_radius_factor", -2.0, "neighbor_radius_factor must be positive and finite, got -2"),
    ("correlation_threshold", 1.5, "correlation_threshold must be in [0, 1], got 1.5"),
    ("correlation_radius", -1.0, "correlation_radius must be a positive finite length, got -1"),
    ("ellipsoid_ratio", 0.0, "ellipsoid_ratio must be in (0, 1], got 0"),
    ("gap_cone_angle", 90.0, "gap_cone_angle must be in (0, 90) degrees, got 90"),
    ("maximum_gap_length", np.nan, "maximum_gap_length must be a positive finite length, got nan"),
    ("join_t_junctions", 2, "join_t_junctions must be true or false, got 2"),
    ("minimum_curve_length", -1.0, "minimum_curve_length must be a non-negative finite length, got -1"),
])
def test_parameters_out_of_range_are_value_errors_with_the_cpp_message(points, keyword, value, message):
    """The library's message, which repeats the value; detect() and
    resolve_detection_parameters() refuse alike."""
    expected = "^Feature_curves: " + re.escape(message) + "$"
    with pytest.raises(ValueError, match=expected):
        fc.detect(points, **{keyword: value})
    with pytest.raises(ValueError, match=expected):
        fc.resolve_detection_parameters(points, **{keyword: value})


@pytest.mark.parametrize("keyword, value, message", [
    ("ridge_threshold", "1.0", "ridge_threshold must be a number, not str"),
    ("ridge_threshold", True, "ridge_threshold must be a number, not bool"),
    ("number_of_neighbors", [24], "number_of_neighbors must be a number, not list"),
    ("join_t_junctions", 1.0, r"join_t_junctions must be True or False \(or 0 or 1\), not float"),
    ("join_t_junctions", "no", r"join_t_junctions must be True or False \(or 0 or 1\), not str"),
])
def test_values_of_the_wrong_type_are_type_errors(points, keyword, value, message):
    with pytest.raises(TypeError, match=message):
        fc.detect(points, **{keyword: value})


def test_numpy_scalars_are_numbers_and_none_is_the_default(points):
    a = fc.detect(points, ridge_threshold=np.float32(0.1), number_of_neighbors=np.int64(24),
                  join_t_junctions=np.bool_(True), correlation_radius=None)
    assert a.statistics["parameters"].number_of_neighbors == 24
    assert a.statistics["parameters"].ridge_threshold == float(np.float32(0.1))
    # join_t_junctions takes 0 and 1 as the C++ does.
    assert fc.detect(points, join_t_junctions=0).statistics["parameters"].join_t_junctions is False
    assert fc.resolve_detection_parameters(points, join_t_junctions=np.int8(1)).join_t_junctions is True


def test_unknown_keywords_are_type_errors(points):
    with pytest.raises(TypeError, match="^detect\\(\\) got an unexpected keyword argument 'ridge_treshold'$"):
        fc.detect(points, ridge_treshold=1.0)
    # A keyword of another function.
    with pytest.raises(TypeError, match="detect\\(\\) got an unexpected keyword argument 'fitting_tolerance'"):
        fc.detect(points, fitting_tolerance=1.0)
    with pytest.raises(TypeError, match="resolve_detection_parameters\\(\\) got an unexpected keyword argument "
                                        "'fitting_tolerance'"):
        fc.resolve_detection_parameters(points, fitting_tolerance=1.0)
    with pytest.raises(TypeError, match="chain_polylines\\(\\) got an unexpected keyword argument "
                                        "'correlation_threshold'"):
        fc.chain_polylines(fc.Network([], []), correlation_threshold=0.5)
    # The phases take the resolved parameters, no keywords.
    with pytest.raises(TypeError, match="unexpected keyword argument 'ridge_threshold'"):
        fc.compute_principal_curvatures(points, ridge_threshold=1.0)


def test_bad_policies(points):
    with pytest.raises(ValueError, match="policy must be 'ellipsoid' or 'sphere' .*, not 'cube'"):
        fc.detect(points, policy="cube")
    with pytest.raises(TypeError, match="policy must be .*, not int"):
        fc.detect(points, policy=3)
    with pytest.raises(ValueError, match=r"initial_fraction must be in \(0, 1\]"):
        fc.GrowingSphereNeighborhood(initial_fraction=0.0)
    with pytest.raises(ValueError, match="number_of_steps must be at least 1"):
        fc.GrowingSphereNeighborhood(number_of_steps=0)


def test_callback_must_be_callable(points):
    with pytest.raises(TypeError, match="callback must be callable or None"):
        fc.detect(points, callback=3)


def test_phase_functions_check_their_inputs(points):
    p = fc.resolve_detection_parameters(points)
    c = fc.compute_principal_curvatures(points, p)
    with pytest.raises(ValueError, match=r"ridge_threshold must be positive \(or \+infinity to find no ridges\), got 0$"):
        fc.select_feature_candidates(c, dataclasses.replace(p, ridge_threshold=0.0))
    with pytest.raises(ValueError, match="valley_threshold must be negative .*, got 1$"):
        fc.select_feature_candidates(c, dataclasses.replace(p, valley_threshold=1.0))
    candidates = fc.select_feature_candidates(c, p)
    with pytest.raises(ValueError, match="the curvatures have 2400 rows for 100 points"):
        fc.filter_feature_candidates(points[:100], c, candidates[:100], p)
    with pytest.raises(ValueError, match=r"candidates must be a one-dimensional array of one label per point \(2400\)"):
        fc.filter_feature_candidates(points, c, candidates[:10], p)
    bad = candidates.copy()
    bad[0] = 7
    with pytest.raises(ValueError, match=r"candidates must hold FeatureType values \(0, 1, 2\)"):
        fc.filter_feature_candidates(points, c, bad, p)
    with pytest.raises(ValueError, match="features must be a one-dimensional array"):
        fc.grow_feature_curves(points, c, candidates[:5], p)
    grown = fc.grow_feature_curves(points, c, candidates, p)
    with pytest.raises(ValueError, match="candidates must be a one-dimensional array"):
        fc.chain_feature_curves(points, candidates[:5], grown, p)


def test_phases_refuse_parameters_that_were_never_resolved(points):
    """A DetectionParameters() of zeros: each phase refuses it with the library's message."""
    p = fc.resolve_detection_parameters(points)
    c = fc.compute_principal_curvatures(points, p)
    candidates = fc.select_feature_candidates(c, p)
    grown = fc.grow_feature_curves(points, c, candidates, p)
    empty = fc.DetectionParameters()
    with pytest.raises(ValueError, match=r"^Feature_curves: parameters: degree_fitting must be in \[2, 4\]"):
        fc.compute_principal_curvatures(points, empty)
    with pytest.raises(ValueError, match="^Feature_curves: ridge_threshold must be positive .*, got 0$"):
        fc.select_feature_candidates(c, empty)
    with pytest.raises(ValueError, match="^Feature_curves: correlation_radius must be a positive finite length, got 0$"):
        fc.filter_feature_candidates(points, c, candidates, empty)
    with pytest.raises(ValueError, match="^Feature_curves: neighbor_radius must be a positive finite length, got 0$"):
        fc.grow_feature_curves(points, c, candidates, empty)
    with pytest.raises(ValueError, match="^Feature_curves: maximum_gap_length must be a positive finite length, got 0$"):
        fc.chain_feature_curves(points, candidates, grown, empty)


def test_parameters_of_the_wrong_type(points):
    p = fc.resolve_detection_parameters(points)
    c = fc.compute_principal_curvatures(points, p)
    with pytest.raises(TypeError, match=r"parameters must be a DetectionParameters \(of resolve_detection_parameters\(\)\), "
                                        "not dict"):
        fc.select_feature_candidates(c, dataclasses.asdict(p))
    with pytest.raises(TypeError, match="parameters must be a DetectionParameters .*, not ndarray"):
        fc.compute_principal_curvatures(points, points)  # normals passed where the parameters go
    with pytest.raises(TypeError, match="DetectionParameters.number_of_neighbors must be an int, not float"):
        fc.compute_principal_curvatures(points, dataclasses.replace(p, number_of_neighbors=24.0))
    with pytest.raises(ValueError, match="DetectionParameters.number_of_neighbors must be a non-negative integer, "
                                         "got -1"):
        fc.compute_principal_curvatures(points, dataclasses.replace(p, number_of_neighbors=-1))
    with pytest.raises(TypeError, match="DetectionParameters.join_t_junctions must be True or False, not int"):
        fc.chain_feature_curves(points, fc.select_feature_candidates(c, p), fc.Network([], []),
                                dataclasses.replace(p, join_t_junctions=1))
    with pytest.raises(TypeError, match="DetectionParameters.ridge_threshold must be a number, not str"):
        fc.select_feature_candidates(c, dataclasses.replace(p, ridge_threshold="1"))


def test_chain_polylines_needs_a_radius():
    net = fc.Network([np.array([[0.0, 0, 0], [1, 0, 0]])], [fc.FeatureType.RIDGE])
    with pytest.raises(ValueError, match="chain_feature_curves needs neighbor_radius, or both maximum_gap_length "
                                         "and minimum_curve_length"):
        fc.chain_polylines(net)
    bad = fc.Network([np.array([[0.0, 0, 0], [np.nan, 0, 0]])], [fc.FeatureType.RIDGE])
    with pytest.raises(ValueError, match="a polyline has a non-finite vertex"):
        fc.chain_polylines(bad, neighbor_radius=1.0)
    with pytest.raises(ValueError, match="1 types for 2 polylines"):
        fc.Network([np.zeros((2, 3)), np.zeros((2, 3))], [1])
    with pytest.raises(ValueError, match=r"polyline 1 must be an \(n, 3\) array, not of shape \(6, 2\)"):
        fc.Network([np.zeros((2, 3)), np.zeros((6, 2))], [1, 1])
    with pytest.raises(ValueError, match=r"junctions must be an \(n, 3\) array, not of shape \(3,\)"):
        fc.Network([np.zeros((2, 3))], [1], junctions=[1.0, 2.0, 3.0])


def test_fit_errors():
    net = fc.Network([np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]])], [fc.FeatureType.RIDGE])
    with pytest.raises(ValueError, match="the network has no average spacing of its detection; pass average_spacing="):
        fc.fit_parametric(net)
    with pytest.raises(ValueError, match="average_spacing must be a positive finite length"):
        fc.fit_parametric(net, average_spacing=-1.0)
    with pytest.raises(ValueError, match=r"corner_angle must be in \(0, 180\) degrees"):
        fc.fit_parametric(net, average_spacing=1.0, corner_angle=200.0)
    with pytest.raises(ValueError, match="fitting_tolerance must be positive and finite"):
        fc.fit_parametric(net, average_spacing=1.0, fitting_tolerance=0.0)
    with pytest.raises(ValueError, match="maximum_control_points must be at least 4"):
        fc.fit_parametric(net, average_spacing=1.0, maximum_control_points=3)
    point = fc.Network([np.zeros((3, 3))], [fc.FeatureType.RIDGE])
    with pytest.raises(ValueError, match="polyline 0 has fewer than two distinct vertices"):
        fc.fit_parametric(point, average_spacing=1.0)


def test_reading_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        fc.read_points(tmp_path / "missing.xyz")
    bad = tmp_path / "bad.xyz"
    bad.write_text("1 2 3\n4 five 6\n")
    with pytest.raises(ValueError, match="bad.xyz', line 2"):
        fc.read_points(bad)
    with pytest.raises(fc.InputError):
        fc.read_points(bad)
    unknown = tmp_path / "points.abc"
    unknown.write_text("1 2 3\n")
    with pytest.raises(ValueError, match="unknown file type '.abc'"):
        fc.read_points(unknown)
    lines = tmp_path / "bad.polylines.txt"
    lines.write_text("2 0 0 0 1 1\n")
    with pytest.raises(ValueError, match="read_polylines: .*bad.polylines.txt, line 1: expected 2 points"):
        fc.read_polylines(lines)


def test_writing_errors(tmp_path):
    net = fc.Network([np.array([[0.0, 0, 0], [1, 0, 0]])], [fc.FeatureType.RIDGE])
    with pytest.raises(ValueError, match="cannot tell the format of '.*curves.xyz' from its extension"):
        net.write(tmp_path / "curves.xyz")
    folder = tmp_path / "folder.ply"
    folder.mkdir()
    with pytest.raises(OSError, match="it is a folder"):
        net.write(folder)
    with pytest.raises(OSError):
        net.write(tmp_path / "no" / "such" / "folder" / "curves.ply")
    bad = fc.Network([np.array([[0.0, 0, 0], [np.inf, 0, 0]])], [fc.FeatureType.RIDGE])
    with pytest.raises(OSError, match="a coordinate is not finite"):
        bad.write(tmp_path / "bad.polylines.txt")
    assert not (tmp_path / "bad.polylines.txt").exists()
