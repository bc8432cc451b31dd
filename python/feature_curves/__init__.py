"""feature_curves: the ridges, valleys and junctions of 3D point clouds.

The Python binding of CGAL::Feature_curves (a header-only C++17 library):
numpy arrays in and out, the named parameters of the C++ functions as
keywords of the same names, the C++ messages in ValueError and TypeError.

    >>> import feature_curves as fc
    >>> points, normals = fc.read_points("fandisk.off")
    >>> network = fc.detect(points, normals)
    >>> network.polylines[0]          # (n, 3) float64
    >>> network.write("fandisk.ply")  # ridges red, valleys blue

detect() runs the four phases; resolve_detection_parameters() gives the
parameters of a cloud as numbers (a DetectionParameters), and each phase is
also a function of its own that takes them (compute_principal_curvatures,
select_feature_candidates, filter_feature_candidates, grow_feature_curves,
chain_feature_curves): called one after the other, they give exactly what
detect() gives.  chain_polylines() chains polylines alone, and
fit_parametric() fits lines, arcs and B-splines to the curves.  The C++ runs
with the GIL released; a callback gets the progress on the calling thread,
and Ctrl-C stops the run (KeyboardInterrupt).
"""

from . import _core
from ._api import (chain_feature_curves, chain_polylines, compute_principal_curvatures, detect,
                   filter_feature_candidates, fit_parametric, from_open3d, grow_feature_curves, keywords, read_points,
                   read_polylines, resolve_detection_parameters, select_feature_candidates)
from ._core import GrowingSphereNeighborhood, InputError, OrientedEllipsoidNeighborhood, OutputError
from ._results import (DetectionParameters, FeatureType, Network, ParametricNetwork, ParametricType, PointResults,
                       PrincipalCurvatures)

__version__ = _core.__version__

__all__ = ["detect", "resolve_detection_parameters", "compute_principal_curvatures", "select_feature_candidates",
           "filter_feature_candidates", "grow_feature_curves", "chain_feature_curves", "chain_polylines",
           "fit_parametric", "read_points", "read_polylines", "from_open3d", "keywords", "DetectionParameters",
           "Network", "ParametricNetwork", "PrincipalCurvatures", "PointResults", "FeatureType", "ParametricType",
           "OrientedEllipsoidNeighborhood", "GrowingSphereNeighborhood", "InputError", "OutputError"]
