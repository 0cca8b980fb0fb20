#!/usr/bin/env bash
# Installs every Debian package pscreep needs to build, test and plot.
# Run as root (or with sudo) on Debian 12. Idempotent: already-installed packages are skipped.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  clang-format              # the C++ style (scripts/format.sh; CI checks it)
  libdeal.ii-dev            # deal.II 9.4: contact_fem
  libeigen3-dev             # sparse Newton of the DEM
  libsuitesparse-dev libtbb-dev   # CHOLMOD and threads of the DEM (also pulled in by deal.II)
  libopenblas0-pthread      # an optimised BLAS for CHOLMOD's supernodes (Debian's alternative for
                            # libblas.so.3; without it the reference BLAS makes the 1e4 creep 2.9x slower)
  libgsl-dev                # nonlinear least squares of the calibration, Bessel functions
  libhdf5-openmpi-dev       # results.h5, checkpoints (the HDF5 deal.II is built with)
  openmpi-bin               # mpirun: the mpi tests, and calibrate, study and aggregate over ranks
  libgtest-dev googletest   # unit tests
  libbenchmark-dev          # benchmark target
  nlohmann-json3-dev        # summary.json
  python3 python3-numpy python3-h5py python3-matplotlib   # plotting scripts, report
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install_dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
# dpkg without an fsync per file (as Debian's container images do): the unpacking of the ~590
# packages of a fresh machine takes about a quarter less time; the risk is only to this
# transaction, on a crash while it runs.
$SUDO apt-get install -y -q --no-install-recommends -o Dpkg::Options::=--force-unsafe-io "${missing[@]}"
