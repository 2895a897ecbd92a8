#!/usr/bin/env bash
# Installs softgrasp's build and test dependencies from Debian packages (idempotent).
# Quick when everything is present: apt-get runs only when a package is missing.
set -euo pipefail

packages=(
  build-essential cmake          # C++20 compiler and build system
  libeigen3-dev                  # dense and sparse linear algebra (header-only, MPL-2.0)
  libqhull-dev                   # reentrant Qhull (Qhull::qhull_r): 6-D hulls for GWS volume
  libcli11-dev                   # command-line parsing for the softgrasp CLI
  nlohmann-json3-dev             # JSON input files and --json output
  libfmt-dev                     # message and table formatting
  libgtest-dev libgmock-dev      # unit tests
  libbenchmark-dev               # bench/ targets
  python3                        # bench/ report script (standard library only)
  libsuitesparse-dev             # CHOLMOD sparse Cholesky for the FEM (supernodal module: GPL)
  libopenblas-dev                # fast BLAS/LAPACK under CHOLMOD's supernodal factorization
  libassimp-dev                  # object meshes: OBJ, STL, PLY, OFF (softgrasp_io)
  liburdfdom-dev                 # URDF hand importer (softgrasp_io)
  libtinyxml2-dev                # GraspIt! robot/world XML importer (softgrasp_io)
  libcoin-dev                    # Open Inventor / VRML geometry of GraspIt! models (softgrasp_io)
  gmsh                           # tet meshing of user fingertip surfaces (run as a program)
  pybind11-dev python3-numpy     # the Python module (built for /usr/bin/python3)
  python3-pytest                 # Python module tests
  python3-matplotlib             # Python example: e_z against f_n plot (run by the tests)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all dependencies present"
fi
