#!/usr/bin/env bash
# Installs vfbeam's build dependencies from Debian's apt when any is missing (the compiler, CMake,
# Ninja, the C++ libraries, Ceres Solver, and pybind11 with Debian's python3, numpy, pytest, matplotlib, pip and setuptools for the
# Python package; Dask's distributed scheduler, Zarr, xarray and SciPy for its atlases, vfbeam.atlas).
# Usage: scripts/install-deps.sh [extra-package ...]
set -euo pipefail
packages=(g++ cmake make ninja-build libeigen3-dev libsuitesparse-dev libboost-dev catch2 zlib1g-dev
          nlohmann-json3-dev libcli11-dev libbenchmark-dev libceres-dev
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-pip python3-setuptools
          python3-distributed python3-zarr python3-xarray python3-scipy "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "vfbeam: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
