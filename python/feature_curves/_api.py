"""The functions: detect(), each phase, fit_parametric(), the readers and Open3D.

The keywords of each function come from the C++ table (_core.parameter_table()):
its signature (what help() and inspect show) and its docstring are made here
from that table, and the stubs (__init__.pyi) by tools/make_stub.py.
"""

import errno
import inspect
import os
import textwrap

import numpy as np

from . import _core
from ._results import Network, ParametricNetwork, PointResults, PrincipalCurvatures  # noqa: F401

__all__ = ["detect", "compute_principal_curvatures", "select_feature_candidates", "filter_feature_candidates",
           "grow_feature_curves", "chain_feature_curves", "fit_parametric", "read_points", "read_polylines",
           "from_open3d", "keywords"]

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


def compute_principal_curvatures(points, normals=None, *, callback=None, **parameters):
    """Phase 1: the principal curvatures and directions of every point, by
    fitting a jet to its k nearest neighbours, with the normals oriented
    consistently (CGAL::Feature_curves::compute_principal_curvatures()).

    Parameters
    ----------
    points : (N, 3) array
    normals : (N, 3) array or None
        As for detect().
    callback : callable or None
        As for detect(); False stops the run and the arrays are then empty.
    {keywords}

    Returns
    -------
    PrincipalCurvatures
        One row per input point; exact duplicates get the values of their
        first occurrence.
    """
    d = _core.compute_principal_curvatures(points, normals, callback, parameters)
    return PrincipalCurvatures(**d)


def select_feature_candidates(curvatures, ridge_threshold, valley_threshold):
    """End of phase 1: FeatureType.RIDGE where the dominant curvature
    exceeds `ridge_threshold` (> 0, inf for no ridges), VALLEY where it is
    below `valley_threshold` (< 0, -inf for no valleys), NONE elsewhere and
    where the fit failed (CGAL::Feature_curves::select_feature_candidates()).

    Returns
    -------
    (N,) uint8 array of FeatureType values.
    """
    return _core.select_feature_candidates(curvatures, float(ridge_threshold), float(valley_threshold))


def filter_feature_candidates(points, curvatures, candidates, *, policy="ellipsoid", callback=None, **parameters):
    """Phase 2: keeps the candidates whose neighbourhood among the candidates
    of their type is linear (CGAL::Feature_curves::filter_feature_candidates()).

    Parameters
    ----------
    points : (N, 3) array
    curvatures : PrincipalCurvatures
        Of compute_principal_curvatures() on `points`.
    candidates : (N,) uint8 array
        Of select_feature_candidates().
    policy, callback
        As for detect(); a callback returning False stops the run and the
        result is then empty.
    {keywords}

    Returns
    -------
    (N,) uint8 array of FeatureType values: the type of each point that passes.
    """
    return _core.filter_feature_candidates(points, curvatures, candidates, policy, callback, parameters)["features"]


def grow_feature_curves(points, curvatures, features, **parameters):
    """Phase 3: polylines grown through the feature points, ridges and
    valleys apart (CGAL::Feature_curves::grow_feature_curves()).

    Parameters
    ----------
    points : (N, 3) array
    curvatures : PrincipalCurvatures
    features : (N,) uint8 array
        Of filter_feature_candidates().
    {keywords}

    Returns
    -------
    Network
        The polylines, not yet chained (no junctions).
    """
    return Network._from_core(_core.grow_feature_curves(points, curvatures, features, parameters))


def chain_feature_curves(network, **parameters):
    """Phase 4: joins the polylines of grow_feature_curves() into a curve
    graph: gaps bridged, corners and T-junctions joined
    (CGAL::Feature_curves::chain_feature_curves()).  `network` is left as it
    is; the chained curves are returned.

    Parameters
    ----------
    network : Network
    {keywords}
        neighbor_radius is needed unless both maximum_gap_length and
        minimum_curve_length are given.

    Returns
    -------
    Network
    """
    return Network._from_core(_core.chain_feature_curves(network.polylines, network.types, parameters))


def fit_parametric(network, *, average_spacing=None, **parameters):
    """Fits lines, circular arcs and cubic B-splines to the curves of
    `network`, keeping its junctions (CGAL::Feature_curves::fit_parametric_curves()).

    Parameters
    ----------
    network : Network
    average_spacing : float or None
        The unit of the tolerance; None: that of the detection
        (``network.statistics['average_spacing']``).
    {keywords}

    Returns
    -------
    ParametricNetwork
    """
    if average_spacing is None:
        average_spacing = network.statistics.get("average_spacing", 0.0)
        if not average_spacing:
            raise ValueError("fit_parametric: the network has no average spacing of its detection; "
                             "pass average_spacing=")
    core = _core.fit_parametric(network.polylines, network.types, float(average_spacing), parameters)
    return ParametricNetwork(core)


for _function in (detect, compute_principal_curvatures, filter_feature_candidates, grow_feature_curves,
                  chain_feature_curves, fit_parametric):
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
