"""The manual's Python page runs, and help() and the stubs list every keyword."""
import ast
import dataclasses
import inspect
import os
import pydoc
import re
import subprocess
import sys

import numpy as np
import pytest

import feature_curves as fc
from conftest import required_path

FUNCTIONS = ["detect", "resolve_detection_parameters", "chain_polylines", "fit_parametric"]
PHASES = ["compute_principal_curvatures", "select_feature_candidates", "filter_feature_candidates",
          "grow_feature_curves", "chain_feature_curves"]


def examples_dir():
    return required_path("FEATURE_CURVES_PYTHON_EXAMPLES")


def test_every_snippet_of_the_page_is_in_an_example():
    page = os.path.join(required_path("FEATURE_CURVES_DOC_DIR"), "python.md")
    with open(page) as f:
        snippets = re.findall(r"\\snippet (\S+) (\S+)", f.read())
    assert len(snippets) >= 8
    for file, tag in snippets:
        with open(os.path.join(examples_dir(), file)) as f:
            assert f.read().count(f"## [{tag}]") == 2, (file, tag)


def test_the_quickstart_runs(tmp_path, models_dir):
    script = os.path.join(examples_dir(), "quickstart.py")
    done = subprocess.run([sys.executable, script, os.path.join(models_dir, "fandisk.off"), str(tmp_path)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert re.fullmatch(r"Network\(\d+ curves: \d+ ridges, \d+ valleys; \d+ junctions\)", lines[0])
    assert "Feature_curves: ridge_threshold must be positive (+infinity: no ridges), got -1" in lines
    assert any(line.startswith("ParametricNetwork(") for line in lines)
    for name in ("fandisk.ply", "fandisk.polylines.txt", "fandisk.parametric.json"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert "100.0 %" in done.stderr


def test_the_open3d_example_runs(tmp_path, models_dir):
    o3d = pytest.importorskip("open3d", reason="Open3D is not installed (Debian: python3-open3d)")
    points, _ = fc.read_points(os.path.join(models_dir, "fandisk.off"))
    cloud = o3d.geometry.PointCloud()
    cloud.points = o3d.utility.Vector3dVector(points)
    ply = str(tmp_path / "fandisk.ply")
    assert o3d.io.write_point_cloud(ply, cloud)
    script = os.path.join(examples_dir(), "detect_with_open3d.py")
    done = subprocess.run([sys.executable, script, ply, str(tmp_path / "curves")], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    expected = fc.detect(points)
    assert done.stdout.strip() == f"{len(points)} points: {expected}"
    back = fc.read_polylines(tmp_path / "curves.polylines.txt")
    assert all(a.tobytes() == b.tobytes() for a, b in zip(back, expected.polylines))
    assert len(o3d.io.read_line_set(str(tmp_path / "curves.ply")).lines) == sum(len(p) - 1 for p in back)


@pytest.mark.parametrize("function", FUNCTIONS)
def test_help_lists_every_keyword_with_its_meaning(function):
    f = getattr(fc, function)
    signature = inspect.signature(f)
    text = pydoc.render_doc(f, renderer=pydoc.plaintext)
    rows = fc.keywords(function)
    assert rows
    for name, kind, default, meaning in rows:
        p = signature.parameters[name]
        assert p.kind == inspect.Parameter.KEYWORD_ONLY and p.default == default, name
        assert f"{name}: '{kind.__name__} | None' = {default!r}" in text, name
        assert f"{name} : {kind.__name__} or None, default {default!r}" in text, name
        assert " ".join(meaning.split()[:6]) in " ".join(text.split()), name
    assert "parameters" not in signature.parameters  # no bare **parameters left


def test_the_table_covers_every_named_parameter_of_detect():
    names = [name for name, *_ in fc.keywords("detect")]
    assert names == ["number_of_neighbors", "degree_fitting", "degree_monge", "neighbor_radius",
                     "neighbor_radius_factor", "ridge_threshold", "valley_threshold", "correlation_threshold",
                     "correlation_radius", "ellipsoid_ratio", "gap_cone_angle", "maximum_gap_length",
                     "join_t_junctions", "minimum_curve_length"]
    assert [name for name, *_ in fc.keywords("resolve_detection_parameters")] == names
    assert [name for name, *_ in fc.keywords("chain_polylines")] == ["neighbor_radius", "gap_cone_angle",
                                                                    "maximum_gap_length", "join_t_junctions",
                                                                    "minimum_curve_length"]
    assert [name for name, *_ in fc.keywords("fit_parametric")] == ["fitting_tolerance", "corner_angle",
                                                                   "maximum_control_points"]
    # The phases take the resolved parameters instead of keywords.
    for phase in PHASES:
        assert fc.keywords(phase) == []
        assert "parameters" in inspect.signature(getattr(fc, phase)).parameters


def test_the_defaults_shown_are_those_of_default_parameters():
    """The library's Default_parameters, as the C++ headers state them: in the
    keyword defaults and in the meanings of those that follow the data."""
    header = os.path.join(os.path.dirname(required_path("FEATURE_CURVES_DOC_DIR")), "..", "include", "CGAL",
                          "Feature_curves", "Default_parameters.h")
    with open(header) as f:
        text = f.read()
    constants = {name: float(value.rstrip("u")) for name, value in
                 re.findall(r"static constexpr [\w:]+ (\w+) = ([-\w.]+);", text) if value not in ("true", "false")}
    constants.update({name: value == "true" for name, value in
                      re.findall(r"static constexpr bool (\w+) = (true|false);", text)})
    defaults = {name: default for name, _, default, _ in fc.keywords("detect") + fc.keywords("fit_parametric")}
    for name in ("degree_fitting", "degree_monge", "neighbor_radius_factor", "correlation_threshold",
                 "ellipsoid_ratio", "gap_cone_angle", "join_t_junctions", "fitting_tolerance", "corner_angle",
                 "maximum_control_points"):
        assert defaults[name] == constants[name], name
    meanings = {name: meaning for name, _, _, meaning in fc.keywords("detect")}
    assert f"None: {constants['number_of_neighbors']:g}," in meanings["number_of_neighbors"]
    assert f"at most {constants['maximum_adaptive_neighbors']:g}" in meanings["number_of_neighbors"]
    assert f"None: {constants['ridge_threshold_factor']:g} / omega" in meanings["ridge_threshold"]
    assert f"None: {constants['valley_threshold_factor']:g} / omega" in meanings["valley_threshold"]
    assert f"None: {constants['correlation_radius_factor']:g} omega" in meanings["correlation_radius"]
    assert f"None: {constants['maximum_gap_factor']:g} omega" in meanings["maximum_gap_length"]
    assert f"None: {constants['minimum_curve_length_factor']:g} omega" in meanings["minimum_curve_length"]


def test_the_stubs_list_every_keyword():
    stub = os.path.join(os.path.dirname(fc.__file__), "__init__.pyi")
    with open(stub) as f:
        tree = ast.parse(f.read())
    functions = {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}
    for function in FUNCTIONS:
        node = functions[function]
        keywords = {a.arg: ast.literal_eval(d) for a, d in zip(node.args.kwonlyargs, node.args.kw_defaults)}
        doc = ast.get_docstring(node)
        for name, kind, default, meaning in fc.keywords(function):
            assert name in keywords and keywords[name] == default, (function, name)
            assert f"{name}: {kind.__name__} or None, default {default!r}" in doc, (function, name)
        python_keywords = [p.name for p in inspect.signature(getattr(fc, function)).parameters.values()
                           if p.kind == inspect.Parameter.KEYWORD_ONLY]
        assert list(keywords) == python_keywords, function
    classes = {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}
    stub_fields = [(node.target.id, ast.literal_eval(node.value)) for node in classes["DetectionParameters"].body
                   if isinstance(node, ast.AnnAssign)]
    assert stub_fields == [(f.name, f.default) for f in dataclasses.fields(fc.DetectionParameters)]
    for name in fc.__all__:
        assert any(getattr(node, "name", None) == name or
                   (isinstance(node, ast.Assign) and node.targets[0].id == name) for node in tree.body), name


def test_the_enums_match_the_cpp_values():
    assert [int(t) for t in fc.FeatureType] == [0, 1, 2]
    assert fc._core.feature_type_values == {"NONE": 0, "RIDGE": 1, "VALLEY": 2}
    assert fc._core.parametric_type_values == {"LINE": 0, "CIRCULAR_ARC": 1, "CUBIC_BSPLINE": 2}
    assert isinstance(fc.__version__, str) and fc.__version__.count(".") == 2
    assert np.dtype(np.uint8) == fc.detect(np.random.default_rng(1).random((50, 3))).types.dtype
