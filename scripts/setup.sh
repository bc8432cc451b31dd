#!/usr/bin/env bash
# Installs what Feature_curves needs on Debian bookworm (as root, or through
# sudo), then unpacks the example models of Debian's libcgal-demo into
# build/models.  Safe to run again: it installs only what is missing.
#   scripts/setup.sh [extra Debian packages...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)

packages=(cmake make g++ libcgal-dev libcgal-demo libeigen3-dev libboost-dev libtbb-dev
          libgmp-dev libmpfr-dev libgtest-dev libpng-dev doxygen python3
          pybind11-dev python3-dev python3-numpy python3-pytest python3-open3d python3-distributed "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

models="$here/build/models"
archive=/usr/share/doc/libcgal-dev/data.tar.gz
if [ ! -f "$models/bunny00.off" ]; then
  [ -f "$archive" ] || { echo "setup: $archive is missing (package libcgal-demo)" >&2; exit 1; }
  mkdir -p "$models"
  tar -xzf "$archive" -C "$models" --strip-components=2 \
      data/meshes/bunny00.off data/meshes/armadillo.off data/meshes/fandisk.off
fi
echo "setup: ready (models in $models)"
