"""The functions: detect(), resolve_detection_parameters() and each phase,
chain_polylines(), fit_parametric(), the readers and Open3D.

The keywords of each function come from the C++ table (_core.parameter_table()):
its signature (what help() and inspect show) and its docstring are made here
from that table, and the stubs (__init__.pyi) by tools/make_stub.py.
"""

import dataclasses
import errno
import inspect
import os
import textwrap

import numpy as np

from . import _core
from ._results import DetectionParameters, Network, ParametricNetwork, PointResults, PrincipalCurvatures  # noqa: F401

__all__ = ["detect", "resolve_detection_parameters", "compute_principal_curvatures", "select_feature_candidates",
           "filter_feature_candidates", "grow_feature_curves", "chain_feature_curves", "chain_polylines",
           "fit_parametric", "read_points", "read_polylines", "from_open3d", "keywords"]

_TYPES = {"float": float, "int": int, "bool": bool}


def keywords(function):
    """The keywords of the table that `function` (a name, e.g. 'detect')
    takes: a list of (name, type, default, meaning)."""
    return [(name, _TYPES[kind], default, meaning)
            for name, kind, functions, default, meaning in _core.parameter_table() if function in functions]


def _keyword_doc(function):
    lines = []
    for name, kind, default, meaning in keywords(function):
        lines.append(f"{name} : {kind.__name__} or None, default {default!r}")
        lines.extend(textwrap.wrap(meaning, 76, initial_indent="    ", subsequent_indent="    "))
    return "\n".join(lines)


def _document(function, name=None):
    """Gives `function` the keywords of the table for `name` in its
    signature, and their meanings where its docstring says {keywords}."""
    name = name or function.__name__
    signature = inspect.signature(function)
    kept = [p for p in signature.parameters.values() if p.kind != inspect.Parameter.VAR_KEYWORD]
    for keyword, kind, default, _ in keywords(name):
        kept.append(inspect.Parameter(keyword, inspect.Parameter.KEYWORD_ONLY, default=default,
                                      annotation=f"{kind.__name__} | None"))
    function.__signature__ = signature.replace(parameters=kept)
    function.__doc__ = function.__doc__.replace("{keywords}", textwrap.indent(_keyword_doc(name), "    ").lstrip())
    return function


def detect(points, normals=None, *, policy="ellipsoid", callback=None, per_point=False, **parameters):
    """Detects the ridge and valley curves of a point cloud
    (CGAL::Feature_curves::detect_feature_curves()).

    Parameters
    ----------
    points : (N, 3) array of float64 or float32
        The points; a C-contiguous float64 or float32 array is read in
        place, anything else is converted once to float64.
    normals : (N, 3) array or None
        Normals fixing the orientation (ridge = convex for them) and keeping
        each fit on its side of a thin wall.  None: the fitted normals are
        oriented along a minimum spanning tree, outward on closed surfaces.
    policy : 'ellipsoid', 'sphere', OrientedEllipsoidNeighborhood or GrowingSphereNeighborhood
        The neighbourhood of the linearity test (phase 2): the thesis'
        oriented ellipsoid, or the growing sphere of Pang & Pang.
    callback : callable or None
        Called with the advancement in [0, 1], from the calling thread;
        returning False stops the run (the result is then empty, with
        ``interrupted`` True).  An exception it raises, and Ctrl-C, stop the
        run too and propagate.
    per_point : bool
        Also return the per-point results (``Network.point_results``): the
        principal curvatures and directions, the candidates and the feature
        points.
    {keywords}

    Returns
    -------
    Network
        The curves, their types, junctions and statistics.

    Raises
    ------
    ValueError
        Bad input (empty, too few points, NaN, a wrong shape) or a parameter
        out of range, with the library's message.
    TypeError
        An unknown keyword, or a value or array of the wrong type.
    """
    return Network._from_core(_core.detect(points, normals, policy, callback, per_point, parameters))


def resolve_detection_parameters(points, normals=None, **parameters):
    """Measures the scale of a cloud (its average spacing and its noise, on
    its distinct points) and resolves from it every parameter of the
    detection: the value given, checked, or its default
    (CGAL::Feature_curves::resolve_detection_parameters()).  Each phase
    function takes the result, so that

        p = resolve_detection_parameters(points, normals, **keywords)
        curvatures = compute_principal_curvatures(points, p, normals=normals)
        candidates = select_feature_candidates(curvatures, p)
        features = filter_feature_candidates(points, curvatures, candidates, p)
        grown = grow_feature_curves(points, curvatures, features, p)
        network = chain_feature_curves(points, candidates, grown, p)

    gives exactly the curves of ``detect(points, normals, **keywords)``, bit
    for bit.

    Parameters
    ----------
    points : (N, 3) array
    normals : (N, 3) array or None
        As for detect(): they keep the fits that measure the noise on their
        side of a thin wall.
    {keywords}

    Returns
    -------
    DetectionParameters
        The same values as ``detect(...).statistics['parameters']``.

    Raises
    ------
    ValueError
        Bad input, or a keyword out of range, with the library's message
        (which repeats the value).
    """
    return DetectionParameters(**_core.resolve_detection_parameters(points, normals, parameters))


def _fields(parameters):
    """The fields of `parameters` for the C++ core; TypeError unless a DetectionParameters."""
    if not isinstance(parameters, DetectionParameters):
        raise TypeError("parameters must be a DetectionParameters (of resolve_detection_parameters()), not "
                        f"{type(parameters).__name__}")
    return dataclasses.asdict(parameters)


def compute_principal_curvatures(points, parameters=None, *, normals=None, callback=None):
    """Phase 1: the principal curvatures and directions of every point, by
    fitting a jet to its k nearest neighbours, with the normals oriented
    consistently (CGAL::Feature_curves::compute_principal_curvatures()).

    Parameters
    ----------
    points : (N, 3) array
    parameters : DetectionParameters or None
        Of resolve_detection_parameters() on `points` (k and the degrees are
        read); None: ``resolve_detection_parameters(points, normals)``.
    normals : (N, 3) array or None
        As for detect(); pass the same as to resolve_detection_parameters().
    callback : callable or None
        As for detect(); False stops the run and the arrays are then empty.

    Returns
    -------
    PrincipalCurvatures
        One row per input point; exact duplicates get the values of their
        first occurrence.
    """
    if parameters is None:
        parameters = resolve_detection_parameters(points, normals)
    d = _core.compute_principal_curvatures(points, _fields(parameters), normals, callback)
    return PrincipalCurvatures(**d)


def select_feature_candidates(curvatures, parameters):
    """End of phase 1: FeatureType.RIDGE where the dominant curvature
    exceeds ``parameters.ridge_threshold`` (> 0, inf for no ridges), VALLEY
    where it is below ``parameters.valley_threshold`` (< 0, -inf for no
    valleys), NONE elsewhere and where the fit failed
    (CGAL::Feature_curves::select_feature_candidates()).  Other thresholds:
    ``dataclasses.replace(parameters, ridge_threshold=...)``.

    Returns
    -------
    (N,) uint8 array of FeatureType values.
    """
    return _core.select_feature_candidates(curvatures, _fields(parameters))


def filter_feature_candidates(points, curvatures, candidates, parameters, *, policy="ellipsoid", callback=None):
    """Phase 2: keeps the candidates whose neighbourhood among the candidates
    of their type is linear: linearity at least
    ``parameters.correlation_threshold`` in a neighbourhood of size
    ``parameters.correlation_radius`` (CGAL::Feature_curves::filter_feature_candidates()).

    Parameters
    ----------
    points : (N, 3) array
    curvatures : PrincipalCurvatures
        Of compute_principal_curvatures() on `points`.
    candidates : (N,) uint8 array
        Of select_feature_candidates().
    parameters : DetectionParameters
        Of resolve_detection_parameters() on `points`.
    policy, callback
        As for detect(); a callback returning False stops the run and the
        result is then empty.

    Returns
    -------
    (N,) uint8 array of FeatureType values: the type of each point that passes.
    """
    return _core.filter_feature_candidates(points, curvatures, candidates, _fields(parameters), policy,
                                           callback)["features"]


def grow_feature_curves(points, curvatures, features, parameters):
    """Phase 3: polylines grown through the feature points, ridges and
    valleys apart, at the scale ``parameters.neighbor_radius``
    (CGAL::Feature_curves::grow_feature_curves()).

    Parameters
    ----------
    points : (N, 3) array
    curvatures : PrincipalCurvatures
    features : (N,) uint8 array
        Of filter_feature_candidates().
    parameters : DetectionParameters
        Of resolve_detection_parameters() on `points`.

    Returns
    -------
    Network
        The polylines, not yet chained (no junctions); its statistics hold
        'grown_polylines' and 'parameters'.
    """
    return Network._from_core(_core.grow_feature_curves(points, curvatures, features, _fields(parameters)))


def chain_feature_curves(points, candidates, network, parameters):
    """Phase 4: joins the polylines of grow_feature_curves() into a curve
    graph, as detect() does: gaps bridged, corners and T-junctions joined,
    short isolated curves dropped, and junctions that the rays of nearly
    parallel ends put in the air moved onto the nearest candidate
    (CGAL::Feature_curves::chain_feature_curves()).  `network` is left as it
    is; the chained curves are returned.

    Parameters
    ----------
    points : (N, 3) array
    candidates : (N,) uint8 array
        Of select_feature_candidates() on `points`: they hold the surface.
    network : Network
        Of grow_feature_curves().
    parameters : DetectionParameters
        Of resolve_detection_parameters() on `points`.

    Returns
    -------
    Network
        Its statistics hold the counts of phase 4 ('gaps_bridged',
        't_junctions', 'short_curves_removed') and 'parameters'.
    """
    return Network._from_core(_core.chain_feature_curves(points, candidates, network.polylines, network.types,
                                                         _fields(parameters)))


def chain_polylines(network, **parameters):
    """Phase 4 on polylines alone, without the cloud: as
    chain_feature_curves() but for its last step (junctions moved onto the
    surface), with the lengths given as keywords
    (CGAL::Feature_curves::chain_feature_curves(network, np)), for curves
    that did not come from this package.  `network` is left as it is; the
    chained curves are returned.

    Parameters
    ----------
    network : Network
    {keywords}
        neighbor_radius is needed unless both maximum_gap_length and
        minimum_curve_length are given.

    Returns
    -------
    Network
        Its statistics hold the counts of phase 4.
    """
    return Network._from_core(_core.chain_polylines(network.polylines, network.types, parameters))


def fit_parametric(network, *, average_spacing=None, **parameters):
    """Fits lines, circular arcs and cubic B-splines to the curves of
    `network`, keeping its junctions (CGAL::Feature_curves::fit_parametric_curves()):
    the first junctions of the result are those of ``network.graph()``, in its
    order, so that a segment end at junction j < len(network.junctions) is the
    end of a curve that the graph puts at junction j.

    Parameters
    ----------
    network : Network
    average_spacing : float or None
        The unit of the tolerance; None: that of the detection
        (``network.statistics['parameters'].average_spacing``).
    {keywords}

    Returns
    -------
    ParametricNetwork
    """
    if average_spacing is None:
        used = network.statistics.get("parameters")
        average_spacing = used.average_spacing if used is not None else 0.0
        if not average_spacing:
            raise ValueError("fit_parametric: the network has no average spacing of its detection; "
                             "pass average_spacing=")
    core = _core.fit_parametric(network.polylines, network.types, network.junctions, float(average_spacing),
                                parameters)
    return ParametricNetwork(core)


for _function in (detect, resolve_detection_parameters, chain_polylines, fit_parametric):
    _document(_function)


def _existing(path):
    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), path)
    return path


def read_points(path):
    """Reads the points of a file as the command-line tool does, the format
    by the extension: .xyz, .pwn (with normals), .ply (ASCII or binary,
    normals kept), .off, .obj (the vertices; normals when given).

    Returns
    -------
    (points, normals) : (N, 3) float64 array, and (N, 3) float64 array or None.

    Raises
    ------
    FileNotFoundError, or ValueError naming the file (and the line) it cannot read.
    """
    return _core.read_points(_existing(path))


def read_polylines(path):
    """Reads a ``.polylines.txt`` file (one polyline per line, ``n x1 y1 z1
    ... xn yn zn``): a list of (n, 3) float64 arrays."""
    return _core.read_polylines(_existing(path))


def from_open3d(point_cloud):
    """The points and normals of an ``open3d.geometry.PointCloud``, for
    detect(): ``detect(*from_open3d(cloud))``.

    Returns
    -------
    (points, normals) : (N, 3) float64 arrays; normals is None when the cloud has none.
    """
    points = np.asarray(point_cloud.points, dtype=np.float64)
    normals = np.asarray(point_cloud.normals, dtype=np.float64) if point_cloud.has_normals() else None
    return points, normals
