"""Reads a PLY point cloud with Open3D, detects its feature curves and writes
them: OUTPUT.ply (an Open3D LineSet, ridges red and valleys blue) and
OUTPUT.polylines.txt.

    python3 detect_with_open3d.py INPUT.ply OUTPUT
"""
import sys

import open3d as o3d

import feature_curves as fc


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    ## [Open3D]
    cloud = o3d.io.read_point_cloud(argv[1])
    network = fc.detect(*fc.from_open3d(cloud))  # its normals, when it has some
    o3d.io.write_line_set(argv[2] + ".ply", network.to_open3d())
    network.write(argv[2] + ".polylines.txt")
    ## [Open3D]
    print(f"{len(cloud.points)} points: {network}")


if __name__ == "__main__":
    main(sys.argv)
