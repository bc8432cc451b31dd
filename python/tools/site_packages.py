"""Prints where a package goes under an installation prefix, relative to it:
the folder of site.getsitepackages() that lies under the prefix (Debian's
/usr/local/lib/python3.X/dist-packages for /usr/local), else the platlib of
sysconfig's posix_prefix scheme (lib/python3.X/site-packages).

    python3 site_packages.py PREFIX
"""
import os
import site
import sys
import sysconfig


def relative_site_packages(prefix):
    prefix = os.path.abspath(prefix)
    for folder in site.getsitepackages():
        if os.path.commonpath([prefix, os.path.abspath(folder)]) == prefix:
            return os.path.relpath(folder, prefix)
    platlib = sysconfig.get_path("platlib", "posix_prefix", vars={"platbase": prefix, "base": prefix})
    return os.path.relpath(platlib, prefix)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: site_packages.py PREFIX")
    print(relative_site_packages(sys.argv[1]))
