#!/usr/bin/env bash
# Installs hotpress's build, test and run dependencies from Debian 12
# packages. Idempotent: packages already present are left alone; any failure
# stops the script with a message (set -e) instead of continuing with a
# half-installed tool chain. It refuses (exit code 3, nothing changed) when a
# package that cannot live beside libvtk9-dev is installed, or when
# installing what is missing would remove a package hotpress needs.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libdeal.ii-dev        # deal.II 9.4.1 with Trilinos, SUNDIALS, p4est, MPI
  libeigen3-dev         # the DEM core's small-vector algebra
  libvtk9-dev           # VTK 9.1: particle/contact writers (XML) and the offscreen picture (OpenGL)
  nlohmann-json3-dev    # JSON: summary.json written and read, ParameterHandler's listing
  libgtest-dev          # unit tests
  gnuplot-nox           # PNG plots of the history curves
  openmpi-bin           # mpirun for the parallel FEM tests
  xvfb xauth            # a virtual X server for 'hotpress snapshot' without a display
  libgl1-mesa-dri       # Mesa's software OpenGL, which Xvfb renders with
  fonts-dejavu-core     # the font of the picture's captions and colour bars
)

# ParaView's Python conflicts with python3-vtk9, on which libvtk9-dev depends:
# installing it removes the build dependency (lammps installed with its
# recommendations brings it in). hotpress draws its pictures itself.
conflicting=(python3-paraview)

installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

refuse() {
  echo "install_dependencies: REFUSED: $*" >&2
  exit 3
}

for p in "${conflicting[@]}"; do
  if installed "$p"; then
    refuse "$p is installed. On Debian 12 it conflicts with python3-vtk9, which libvtk9-dev" \
      "(hotpress's build dependency) depends on, so the two cannot be installed together." \
      "Remove it first ('apt-get remove $p'; if it came with lammps, reinstall lammps with" \
      "--no-install-recommends), or build hotpress on another machine or container." \
      "ParaView is not needed: 'hotpress snapshot DIR' renders the standard picture, and the" \
      "ParaView series in DIR/vtk/ open in any ParaView elsewhere."
  fi
done

missing=()
for p in "${packages[@]}"; do
  installed "$p" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install_dependencies: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi

echo "install_dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q || { echo "install_dependencies: apt-get update failed" >&2; exit 1; }

# a dry run first: apt resolves conflicts by removing packages, which must not
# take away anything installed (e.g. libvtk9-dev, or the user's own packages)
simulation="$($SUDO apt-get install -s --no-install-recommends "${missing[@]}" 2>&1)" \
  || { echo "$simulation" >&2; echo "install_dependencies: apt-get cannot install: ${missing[*]}" >&2; exit 1; }
removed="$(echo "$simulation" | awk '/^Remv /{print $2}' | tr '\n' ' ')"
if [ -n "$removed" ]; then
  refuse "installing ${missing[*]} would remove: $removed(apt-get install -s shows why)." \
    "Nothing was changed. Remove the conflicting packages yourself if you want them gone," \
    "then run this script again."
fi

$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" \
  || { echo "install_dependencies: apt-get install failed for: ${missing[*]}" >&2; exit 1; }
echo "install_dependencies: done"
