"""Network.graph(): the graph of make_feature_curve_graph() on hand-made
networks whose graph is known, its invariants on the networks of the
detection, the phases, the chainer and the fitter, the cube's own graph, and
the same graph as the C++ one that the tool writes in its --json summary."""
import json
import os
import subprocess

import numpy as np
import pytest

import feature_curves as fc
from conftest import CUBE_HALF, cube_corners, cube_points, required_path, write_xyz

FRONT, BACK, THROUGH = fc.IncidenceKind.FRONT, fc.IncidenceKind.BACK, fc.IncidenceKind.THROUGH


def straight(a, b, step=1.0):
    """The polyline from a to b, vertices `step` apart (a and b included exactly)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    n = int(round(np.linalg.norm(b - a) / step))
    p = a + np.linspace(0.0, 1.0, n + 1)[:, None] * (b - a)
    p[0], p[-1] = a, b
    return p


def star(n):
    """`n` straight curves from the origin outwards at angles 2 pi k / n, the
    odd ones reversed so that they end there (the C++ test's star)."""
    curves = []
    for k in range(n):
        a = 2 * np.pi * k / n
        p = straight([0, 0, 0], [3 * np.cos(a), 3 * np.sin(a), 0])
        curves.append(p[::-1].copy() if k % 2 else p)
    return curves


def network(polylines, junctions):
    return fc.Network(polylines, [fc.FeatureType.RIDGE] * len(polylines), junctions)


def key(p):
    return tuple(np.asarray(p, dtype=np.float64).tolist())


def assert_invariants(net, g):
    """What any graph satisfies, checked against the coordinates of the
    network itself: each end junction of a curve lists that end once, with
    its vertex; each listed curve has that vertex at the junction and names
    the junction back; and the degrees add up to the curve ends lying at a
    junction point plus twice the interior vertices lying at one (counted
    from the coordinates alone, not from the graph)."""
    j, m = len(net.junctions), len(net.polylines)
    assert g.junctions.tobytes() == net.junctions.tobytes()
    assert g.degrees.shape == (j,) and g.degrees.dtype == np.int64
    assert g.kinds.shape == (j,) and g.kinds.dtype == np.uint8
    assert len(g.curves) == j and all(rows.ndim == 2 and rows.shape[1] == 3 for rows in g.curves)
    assert g.curve_ends.shape == (m, 2) and g.curve_ends.dtype == np.int64
    assert np.all((g.curve_ends >= -1) & (g.curve_ends < j))
    for c, p in enumerate(net.polylines):
        for e, vertex, kind in ((0, 0, FRONT), (1, len(p) - 1, BACK)):
            at = g.curve_ends[c, e]
            if at < 0:
                continue
            rows = g.curves[at]
            listed = rows[(rows[:, 0] == c) & (rows[:, 2] == kind)]
            assert listed.tolist() == [[c, vertex, kind]], (c, e)
            assert p[vertex].tobytes() == net.junctions[at].tobytes(), (c, e)
    for at, rows in enumerate(g.curves):
        assert len(rows) > 0, at
        for c, vertex, kind in rows.tolist():
            assert net.polylines[c][vertex].tobytes() == net.junctions[at].tobytes(), at
            if kind == THROUGH:
                assert 0 < vertex < len(net.polylines[c]) - 1, at
            else:
                assert g.curve_ends[c, int(kind == BACK)] == at, at
        assert g.degrees[at] == np.count_nonzero(rows[:, 2] != THROUGH) + 2 * np.count_nonzero(rows[:, 2] == THROUGH)
    points = {key(q) for q in net.junctions}
    ends_at_junctions = sum((key(p[0]) in points) + (key(p[-1]) in points) for p in net.polylines)
    interior_at_junctions = sum(key(q) in points for p in net.polylines for q in p[1:-1])
    assert int(g.degrees.sum()) == ends_at_junctions + 2 * interior_at_junctions


def assert_graph_of_detection(net):
    """The graph of a network of the chainer: consistent, every junction a
    corner of degree 3 or more, the end junctions those of Network.ends
    (found in Python), and a curve end at a junction exactly where it shares
    its point with two or more other curve ends."""
    g = net.graph()
    assert_invariants(net, g)
    assert np.all(g.kinds == fc.JunctionKind.CORNER)
    assert np.all(g.degrees >= 3)
    assert g.curve_ends.tolist() == net.ends.tolist()
    ends_at = {}
    for p in net.polylines:
        for q in (p[0], p[-1]):
            ends_at[key(q)] = ends_at.get(key(q), 0) + 1
    for c, p in enumerate(net.polylines):
        assert (g.curve_ends[c, 0] >= 0) == (ends_at[key(p[0])] >= 3), c
        assert (g.curve_ends[c, 1] >= 0) == (ends_at[key(p[-1])] >= 3), c
    return g


def test_the_enums_match_the_cpp_values():
    assert fc._core.junction_kind_values == {"CORNER": 0, "T_JUNCTION": 1, "CLOSING_POINT": 2}
    assert fc._core.incidence_kind_values == {"FRONT": 0, "BACK": 1, "THROUGH": 2}
    assert [int(k) for k in fc.JunctionKind] == [0, 1, 2]
    assert [int(k) for k in fc.IncidenceKind] == [0, 1, 2]


def test_a_stem_on_the_inside_of_a_bar_is_a_t():
    bar = straight([-2, 0, 0], [2, 0, 0])
    stem = straight([0, 3, 0], [0, 0, 0])
    assert bar[2].tolist() == [0, 0, 0]
    net = network([bar, stem], [[0, 0, 0]])
    g = net.graph()
    assert_invariants(net, g)
    assert g.kinds.tolist() == [fc.JunctionKind.T_JUNCTION] and g.kind_names == ["t_junction"]
    assert g.degrees.tolist() == [3]
    assert g.curves[0].tolist() == [[0, 2, THROUGH], [1, 3, BACK]]
    assert g.curve_ends.tolist() == [[-1, -1], [-1, 0]]


def test_a_closed_loop_alone_makes_a_closing_point_and_a_tail_a_corner():
    square = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 0]], dtype=np.float64)
    loop = network([square], [[0, 0, 0]])
    g = loop.graph()
    assert_invariants(loop, g)
    assert g.kind_names == ["closing_point"] and g.degrees.tolist() == [2]
    assert g.curves[0].tolist() == [[0, 0, FRONT], [0, 4, BACK]]
    assert g.curve_ends.tolist() == [[0, 0]]
    tail = network([square, straight([-2, -2, 0], [0, 0, 0], 2 ** 0.5)], [[0, 0, 0]])
    h = tail.graph()
    assert_invariants(tail, h)
    assert h.kind_names == ["corner"] and h.degrees.tolist() == [3]


def test_five_curves_meet_in_a_corner_of_degree_five():
    net = network(star(5), [[0, 0, 0]])
    g = net.graph()
    assert_invariants(net, g)
    assert g.kind_names == ["corner"] and g.degrees.tolist() == [5]
    assert g.curves[0].tolist() == [[k, 3 if k % 2 else 0, BACK if k % 2 else FRONT] for k in range(5)]
    assert g.curve_ends.tolist() == [[-1, 0] if k % 2 else [0, -1] for k in range(5)]
    assert repr(g) == "CurveGraph(1 junctions: 1 corners, 0 T-junctions, 0 closing points; 5 curves, 5 free ends)"


def test_matching_is_exact_and_a_curve_away_from_every_junction_has_none():
    curves = star(4)
    curves[3][-1] = [np.nextafter(0.0, 1.0), 0, 0]
    curves.append(straight([10, 0, 0], [10, 5, 0]))
    net = network(curves, [[0, 0, 0]])
    g = net.graph()
    assert_invariants(net, g)
    assert g.degrees.tolist() == [3]
    assert g.curve_ends[3].tolist() == [-1, -1] and g.curve_ends[4].tolist() == [-1, -1]
    lone = network(curves[4:], None).graph()
    assert lone.junctions.shape == (0, 3) and lone.degrees.shape == (0,) and lone.curves == []
    assert lone.curve_ends.tolist() == [[-1, -1]]
    empty = fc.Network([], []).graph()
    assert empty.curve_ends.shape == (0, 2) and len(empty.curves) == 0


@pytest.mark.parametrize("polylines, junctions, message", [
    ([], [[0, 0, 0]], r"junction 0 is no junction: 0 curve end\(s\) and 0 curve\(s\) passing through"),
    ([straight([-2, 0, 0], [2, 0, 0])], [[2, 0, 0]], r"junction 0 is no junction: 1 curve end\(s\)"),
    (star(2), [[0, 0, 0]], r"junction 0 is no junction: 2 curve end\(s\) and 0"),
    ([straight([-2, 0, 0], [2, 0, 0]), straight([0, -2, 0], [0, 2, 0])], [[0, 0, 0]],
     r"junction 0 is no junction: 0 curve end\(s\) and 2 curve\(s\) passing through"),
    (star(3), [[0, 0, 0], [0, 0, 0]], r"junctions 0 and 1 are the same point"),
    ([straight([-2, 0, 0], [2, 0, 0]), np.zeros((1, 3))], [], r"curve 1 has fewer than two vertices"),
    (star(3), [[0, 0, 0], [np.nan, 0, 0]], r"junction 1 has a non-finite coordinate"),
])
def test_networks_that_are_no_graph_are_refused_with_the_librarys_message(polylines, junctions, message):
    with pytest.raises(ValueError, match="^Feature_curves: make_feature_curve_graph: " + message):
        network(polylines, junctions).graph()


def test_the_cube_has_eight_corners_of_degree_three_joined_by_its_twelve_edges(cube):
    net = fc.detect(cube[0])
    s = net.statistics["parameters"].average_spacing
    g = assert_graph_of_detection(net)
    assert len(g.junctions) == 8 and len(g.curve_ends) == 12
    assert g.kind_names == ["corner"] * 8 and g.degrees.tolist() == [3] * 8
    corners = cube_corners()
    d = np.linalg.norm(g.junctions[:, None, :] - corners[None, :, :], axis=2)
    corner_of = d.argmin(axis=1)
    assert sorted(corner_of.tolist()) == list(range(8))
    assert d.min(axis=1).max() <= 2 * s
    assert np.all(g.curve_ends >= 0)
    edges = set()
    for a, b in corner_of[g.curve_ends].tolist():
        assert np.linalg.norm(corners[a] - corners[b]) == pytest.approx(2 * CUBE_HALF, abs=1e-12), (a, b)
        edges.add((min(a, b), max(a, b)))
    assert len(edges) == 12
    assert repr(g) == "CurveGraph(8 junctions: 8 corners, 0 T-junctions, 0 closing points; 12 curves, 0 free ends)"


@pytest.mark.parametrize("sigma", [0.08, 0.25])
def test_noisy_cubes_keep_the_invariants(sigma):
    points, normals = cube_points(cells=40)
    noisy = points + np.random.default_rng(42).normal(scale=sigma, size=points.shape)
    net = fc.detect(noisy, normals)
    assert len(net.junctions) > 0
    assert_graph_of_detection(net)


@pytest.fixture(scope="module")
def fandisk(models_dir):
    path = os.path.join(models_dir, "fandisk.off")
    return path, fc.detect(*fc.read_points(path))


def test_fandisk_keeps_the_invariants_with_its_t_junctions(fandisk):
    net = fandisk[1]
    assert net.statistics["t_junctions"] > 0 and len(net.junctions) > 0
    g = assert_graph_of_detection(net)
    free = int(np.count_nonzero(g.curve_ends < 0))
    assert repr(g).endswith(f"; {len(net)} curves, {free} free ends)")


def test_the_phases_the_chainer_and_the_sampled_fit_keep_the_invariants(cube):
    p = fc.resolve_detection_parameters(cube[0])
    curvatures = fc.compute_principal_curvatures(cube[0], p)
    candidates = fc.select_feature_candidates(curvatures, p)
    features = fc.filter_feature_candidates(cube[0], curvatures, candidates, p)
    grown = fc.grow_feature_curves(cube[0], curvatures, features, p)
    g = grown.graph()  # not chained: no junction, every end free
    assert_invariants(grown, g)
    assert len(g.junctions) == 0 and np.all(g.curve_ends == -1) and len(g.curve_ends) == len(grown)
    for chained in (fc.chain_feature_curves(cube[0], candidates, grown, p),
                    fc.chain_polylines(grown, neighbor_radius=p.neighbor_radius)):
        assert len(assert_graph_of_detection(chained).junctions) == 8
    sampled = fc.fit_parametric(fc.detect(cube[0])).sample()
    h = sampled.graph()
    assert_invariants(sampled, h)
    assert h.degrees.tolist() == [3] * len(sampled.junctions) and len(sampled.junctions) == 8


def tool_graph(path, work_dir, name):
    """The graph of the tool's --json summary of its run on `path`."""
    tool = required_path("FEATURE_CURVES_TOOL")
    summary = os.path.join(work_dir, name + ".summary.json")
    done = subprocess.run([tool, path, "--json", summary, "--quiet"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with open(summary) as f:
        return json.load(f)["graph"]


def assert_same_as_the_tools(g, net, graph):
    """Every junction point (the JSON's shortest form reads back exactly),
    degree, kind and incidence, and every curve's end junctions."""
    junctions, curves = graph["junctions"], graph["curves"]
    assert [j["id"] for j in junctions] == list(range(len(g.junctions)))
    assert np.array([j["point"] for j in junctions]).reshape(-1, 3).tobytes() == g.junctions.tobytes()
    assert [j["degree"] for j in junctions] == g.degrees.tolist()
    assert [j["kind"] for j in junctions] == g.kind_names
    ends = {"front": FRONT, "back": BACK, "through": THROUGH}
    assert [[[i["curve"], i["vertex"], ends[i["end"]]] for i in j["curves"]] for j in junctions] == \
        [rows.tolist() for rows in g.curves]
    assert [c["id"] for c in curves] == list(range(len(g.curve_ends)))
    assert [[-1 if e is None else e for e in c["ends"]] for c in curves] == g.curve_ends.tolist()
    assert [c["type"] for c in curves] == net.type_names


def test_the_graph_is_the_tools_on_fandisk(fandisk, work_dir):
    path, net = fandisk
    graph = tool_graph(path, work_dir, "fandisk_graph")
    assert len(graph["junctions"]) > 0
    assert_same_as_the_tools(net.graph(), net, graph)


def test_the_graph_is_the_tools_on_the_cube(cube, work_dir):
    path = write_xyz(os.path.join(work_dir, "cube_graph.xyz"), cube[0])
    points, _ = fc.read_points(path)
    assert points.tobytes() == cube[0].tobytes()
    net = fc.detect(points)
    graph = tool_graph(path, work_dir, "cube_graph")
    assert len(graph["junctions"]) == 8
    assert_same_as_the_tools(net.graph(), net, graph)
