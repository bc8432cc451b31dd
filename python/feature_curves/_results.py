"""The result classes: DetectionParameters, Network, PrincipalCurvatures,
PointResults, ParametricNetwork."""

import dataclasses
import enum
import os
import textwrap

import numpy as np

from . import _core

__all__ = ["FeatureType", "ParametricType", "DetectionParameters", "PrincipalCurvatures", "PointResults", "Network",
           "ParametricNetwork"]


class FeatureType(enum.IntEnum):
    """The type of a curve or a point, as the uint8 arrays hold it (the C++ Feature_type)."""

    NONE = _core.feature_type_values["NONE"]
    RIDGE = _core.feature_type_values["RIDGE"]  #: convex crease (positive curvature for outward normals)
    VALLEY = _core.feature_type_values["VALLEY"]  #: concave crease


class ParametricType(enum.IntEnum):
    """The type of a fitted segment (the C++ Parametric_curve_type)."""

    LINE = _core.parametric_type_values["LINE"]
    CIRCULAR_ARC = _core.parametric_type_values["CIRCULAR_ARC"]
    CUBIC_BSPLINE = _core.parametric_type_values["CUBIC_BSPLINE"]


_TYPE_NAMES = {FeatureType.NONE: "none", FeatureType.RIDGE: "ridge", FeatureType.VALLEY: "valley"}

_FIELD_TYPES = {"float": float, "int": int, "bool": bool}


def _detection_parameters_class():
    """The dataclass of the C++ struct Detection_parameters, from the fields
    the module reports (_core.detection_parameter_fields()): the same names,
    in the same order, with the defaults of a default-constructed struct (a
    value that no phase accepts)."""
    rows = _core.detection_parameter_fields()
    fields = [(name, _FIELD_TYPES[kind], dataclasses.field(default=default))
              for name, kind, default, _ in rows]
    cls = dataclasses.make_dataclass("DetectionParameters", fields, namespace={"__module__": __name__})
    lines = ["The parameters of a detection as numbers (CGAL::Feature_curves::Detection_parameters):",
             "the scale measured on the cloud and every default resolved from it, or the",
             "value given.  resolve_detection_parameters() computes them, each phase",
             "function takes them, and detect() reports those of its run in",
             "``statistics['parameters']``.  The phases use the values as they are:",
             "``dataclasses.replace(p, ridge_threshold=...)`` changes one, but derives",
             "nothing from it (resolve_detection_parameters() with the keyword does).",
             "", "Attributes", "----------"]
    for name, kind, _, meaning in rows:
        lines.append(f"{name} : {kind}")
        lines.extend(textwrap.wrap(meaning, 76, initial_indent="    ", subsequent_indent="    "))
    cls.__doc__ = "\n".join(lines)
    return cls


DetectionParameters = _detection_parameters_class()


def _statistics(d):
    """The statistics of the core as a dict, 'parameters' as a DetectionParameters."""
    statistics = dict(d or {})
    if isinstance(statistics.get("parameters"), dict):
        statistics["parameters"] = DetectionParameters(**statistics["parameters"])
    return statistics


def _rows(values, columns=3, name="an array"):
    """`values` as an (n, columns) float64 array; ValueError for another shape."""
    a = np.asarray(values, dtype=np.float64)
    if a.size == 0:
        return a.reshape(0, columns)
    if a.ndim != 2 or a.shape[1] != columns:
        raise ValueError(f"{name} must be an (n, {columns}) array, not of shape {a.shape}")
    return a


class PrincipalCurvatures:
    """Per-point curvatures and directions of phase 1, one row per input point.

    Attributes
    ----------
    curvatures : (N, 2) float64, the principal curvatures k_max, k_min
        (positive where the surface bends away from the normal: convex for
        outward normals).
    d_max, d_min : (N, 3) float64, their unit principal directions.
    normals : (N, 3) float64, the unit normals, consistently oriented.
    valid : (N,) bool, whether the fit succeeded (False: zero curvatures).
    local_scale : (N,) float64, the spacing of the cloud around each point
        over its average spacing: omega, delta and the thresholds of the
        later phases are scaled by it (1 where not given).
    interrupted : bool, the callback stopped the computation (the arrays are then empty).
    """

    def __init__(self, curvatures, d_max, d_min, normals, valid, local_scale=None, interrupted=False):
        self.curvatures = _rows(curvatures, 2)
        self.d_max = _rows(d_max)
        self.d_min = _rows(d_min)
        self.normals = _rows(normals)
        self.valid = np.asarray(valid, dtype=bool).reshape(-1)
        self.local_scale = (np.ones(len(self.valid)) if local_scale is None
                            else np.asarray(local_scale, dtype=np.float64).reshape(-1))
        self.interrupted = bool(interrupted)

    @property
    def k_max(self):
        """The larger principal curvature, (N,)."""
        return self.curvatures[:, 0]

    @property
    def k_min(self):
        """The smaller principal curvature, (N,)."""
        return self.curvatures[:, 1]

    def __len__(self):
        return len(self.curvatures)

    def __repr__(self):
        return f"{type(self).__name__}({len(self)} points)"


class PointResults(PrincipalCurvatures):
    """The per-point results of detect(per_point=True): the curvatures of
    phase 1 (see PrincipalCurvatures) and the labels of phases 1 and 2.

    Attributes
    ----------
    candidates : (N,) uint8, FeatureType of each point after phase 1 (the thresholds).
    features : (N,) uint8, FeatureType of each point after phase 2 (the linearity test).
    """

    def __init__(self, curvatures, d_max, d_min, normals, valid, local_scale, candidates, features):
        super().__init__(curvatures, d_max, d_min, normals, valid, local_scale)
        self.candidates = np.asarray(candidates, dtype=np.uint8).reshape(-1)
        self.features = np.asarray(features, dtype=np.uint8).reshape(-1)


def _import_open3d():
    try:
        import open3d
    except ImportError as e:
        raise ImportError("Open3D is not installed (Debian: apt-get install python3-open3d)") from e
    return open3d


_WRITE_FORMATS = {".polylines.txt": "polylines", ".types.txt": "types", ".txt": "polylines", ".ply": "ply",
                  ".obj": "obj"}


def _format_of(path, formats):
    name = os.fspath(path).lower()
    for extension, fmt in formats.items():
        if name.endswith(extension):
            return fmt
    raise ValueError(f"cannot tell the format of '{os.fspath(path)}' from its extension "
                     f"(expected {', '.join(formats)})")


class Network:
    """Feature curves as a graph, as detect() and the phases return them.

    Curves that meet share the identical point as an end point; a closed
    curve has ``polylines[i][0] == polylines[i][-1]``.

    Attributes
    ----------
    polylines : list of (n, 3) float64 arrays, the curves' vertices in order.
    types : (m,) uint8, the FeatureType of each curve (RIDGE or VALLEY).
    junctions : (j, 3) float64, the points where three or more curve ends meet.
    ends : (m, 2) int64, the junction at the first and at the last vertex of
        each curve (an index into junctions), -1 where that end is at none.
    statistics : dict, of detect(): the counts of each phase,
        'phase_seconds' ({'curvatures', 'linearity', 'growing', 'chaining'}),
        'interrupted', and 'parameters', the DetectionParameters of the run
        (the scale measured and every parameter as used; absent when
        interrupted); of a phase function: its counts and 'parameters'.
    point_results : PointResults or None, of detect(per_point=True).
    """

    def __init__(self, polylines, types, junctions=None, statistics=None, point_results=None):
        self.polylines = [_rows(p, name=f"polyline {i}") for i, p in enumerate(polylines)]
        self.types = np.asarray(types, dtype=np.uint8).reshape(-1)
        if len(self.types) != len(self.polylines):
            raise ValueError(f"{len(self.types)} types for {len(self.polylines)} polylines")
        self.junctions = _rows([] if junctions is None else junctions, name="junctions")
        self.statistics = dict(statistics or {})
        self.point_results = point_results
        self.ends = self._ends()

    @classmethod
    def _from_core(cls, d):
        points = d.get("point_results")
        return cls(d["polylines"], d["types"], d["junctions"], _statistics(d.get("statistics")),
                   PointResults(**points) if points is not None else None)

    def _ends(self):
        index = {tuple(j): k for k, j in enumerate(self.junctions.tolist())}
        ends = np.full((len(self.polylines), 2), -1, dtype=np.int64)
        for c, p in enumerate(self.polylines):
            if len(p):
                ends[c, 0] = index.get(tuple(p[0].tolist()), -1)
                ends[c, 1] = index.get(tuple(p[-1].tolist()), -1)
        return ends

    @property
    def interrupted(self):
        """Whether the callback (or Ctrl-C turned into False) stopped the run; the curves are then empty."""
        return bool(self.statistics.get("interrupted", False))

    @property
    def type_names(self):
        """'ridge' or 'valley' for each curve."""
        return [_TYPE_NAMES[FeatureType(t)] for t in self.types]

    def curves_at(self, junction):
        """The curve ends at junction `junction`: a list of (curve, end), end 0
        for the first vertex and -1 for the last."""
        return [(int(c), 0 if e == 0 else -1) for c, e in zip(*np.nonzero(self.ends == junction))]

    def __len__(self):
        return len(self.polylines)

    def __repr__(self):
        ridges = int(np.count_nonzero(self.types == FeatureType.RIDGE))
        state = ", interrupted" if self.interrupted else ""
        return (f"Network({len(self)} curves: {ridges} ridges, {len(self) - ridges} valleys; "
                f"{len(self.junctions)} junctions{state})")

    def write(self, path, *, binary=True):
        """Writes the curves, the format by the extension of `path`:
        ``.polylines.txt`` (or ``.txt``) CGAL's polylines, one per line
        (17 digits: read back exactly); ``.types.txt`` 'ridge' or 'valley' a
        line, as the tool's ``--types``; ``.ply`` vertices and edges, ridges
        red and valleys blue (binary unless ``binary=False``); ``.obj`` ``l``
        lines in the groups ``ridges`` and ``valleys``.  The file is written beside
        and renamed into place once complete."""
        fmt = _format_of(path, _WRITE_FORMATS)
        if fmt == "ply" and not binary:
            fmt = "ply_ascii"
        _core.write_curves(os.fspath(path), self.polylines, self.types, fmt)

    def to_open3d(self):
        """The curves as an ``open3d.geometry.LineSet``, ridges red and valleys
        blue; curves that meet share their vertex.  Needs Open3D."""
        o3d = _import_open3d()
        index, vertices, lines, colors = {}, [], [], []
        palette = {int(FeatureType.RIDGE): _core.colors["ridge"], int(FeatureType.VALLEY): _core.colors["valley"]}
        for polyline, t in zip(self.polylines, self.types):
            ids = []
            for p in polyline.tolist():
                ids.append(index.setdefault(tuple(p), len(vertices)))
                if ids[-1] == len(vertices):
                    vertices.append(p)
            color = np.asarray(palette.get(int(t), _core.colors["none"]), dtype=np.float64) / 255.0
            lines.extend(zip(ids[:-1], ids[1:]))
            colors.extend([color] * (len(ids) - 1))
        line_set = o3d.geometry.LineSet()
        line_set.points = o3d.utility.Vector3dVector(np.asarray(vertices, dtype=np.float64).reshape(-1, 3))
        line_set.lines = o3d.utility.Vector2iVector(np.asarray(lines, dtype=np.int32).reshape(-1, 2))
        line_set.colors = o3d.utility.Vector3dVector(np.asarray(colors, dtype=np.float64).reshape(-1, 3))
        return line_set


_PARAMETRIC_FORMATS = {".json": "json", ".polylines.txt": "sampled", ".txt": "sampled", ".ply": "sampled",
                       ".obj": "sampled"}


class ParametricNetwork:
    """The lines, circular arcs and cubic B-splines of fit_parametric(), one
    row per segment, and the junctions where they meet.

    Attributes
    ----------
    types : (s,) uint8, ParametricType of each segment.
    feature_types : (s,) uint8, FeatureType of the curve it was fitted to.
    polyline : (s,) int64, the index of that curve in the network.
    source, target : (s, 3) float64, the end points.
    source_junction, target_junction : (s,) int64, index into junctions, -1 for a free end.
    center, normal : (s, 3) float64; radius, angle : (s,) float64 — arcs: the
        circle of center and radius in the plane through center orthogonal to
        the unit normal, from source counterclockwise around normal by angle
        radians (2 pi and source == target: a full circle); zero for the others.
    control_points : list of (c, 3) float64 arrays; knots : list of (c + 4,)
        float64 arrays — B-splines: the clamped cubic B-spline on [0, 1];
        empty for the others.
    fitting_error : (s,) float64, the largest distance between segment and vertices.
    number_of_vertices, number_of_outliers : (s,) int64.
    junctions : (j, 3) float64; average_spacing, tolerance : float.
    lines, arcs, bsplines : the indices of the segments of each type.
    """

    _ARRAYS = ("types", "feature_types", "polyline", "source", "target", "source_junction", "target_junction",
               "center", "normal", "radius", "angle", "control_points", "knots", "fitting_error",
               "number_of_vertices", "number_of_outliers", "junctions", "average_spacing", "tolerance")

    def __init__(self, core):
        self._core = core
        for name in self._ARRAYS:
            setattr(self, name, getattr(core, name))

    @property
    def lines(self):
        return np.flatnonzero(self.types == ParametricType.LINE)

    @property
    def arcs(self):
        return np.flatnonzero(self.types == ParametricType.CIRCULAR_ARC)

    @property
    def bsplines(self):
        return np.flatnonzero(self.types == ParametricType.CUBIC_BSPLINE)

    def __len__(self):
        return len(self.types)

    def __repr__(self):
        return (f"ParametricNetwork({len(self)} segments: {len(self.lines)} lines, {len(self.arcs)} arcs, "
                f"{len(self.bsplines)} B-splines; {len(self.junctions)} junctions)")

    def point(self, segment, t):
        """The point of segment `segment` at parameter t in [0, 1]."""
        return np.array(self._core.point(int(segment), float(t)))

    def length(self, segment):
        """The length of segment `segment`."""
        return self._core.length(int(segment))

    def sample(self, spacing=None):
        """The segments sampled back into a Network of polylines, vertices
        about `spacing` apart (default: the average spacing); its junctions
        are those where three or more segments meet."""
        return Network._from_core(self._core.sample(self.average_spacing if spacing is None else float(spacing)))

    def write(self, path, *, binary=True):
        """Writes the segments: ``.json`` the schema of the tool's
        ``--parametric`` (doc/Feature_curves/tool.md); ``.polylines.txt``,
        ``.ply``, ``.obj``: the segments sampled at the average spacing, as
        Network.write()."""
        if _format_of(path, _PARAMETRIC_FORMATS) == "json":
            _core.write_parametric_json(os.fspath(path), self._core)
        else:
            self.sample().write(path, binary=binary)
