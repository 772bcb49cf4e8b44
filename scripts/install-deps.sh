#!/usr/bin/env bash
# Installs the Debian 12 packages PointDetail builds and tests with (see ../shared/TOOLCHAIN.md).
# Idempotent: does nothing when every package is already installed.
set -euo pipefail

packages=(
  build-essential cmake git ca-certificates pkg-config
  paraview paraview-dev python3-paraview python3-numpy python3-pytest
  libcgal-dev libcgal-demo libeigen3-dev
  qtbase5-dev libqt5svg5-dev qttools5-dev qtxmlpatterns5-dev-tools libqt5opengl5-dev
  libboost-dev libhdf5-openmpi-dev libnetcdf-dev mpi-default-dev mpi-default-bin python3-mpi4py
  libutfcpp-dev libdouble-conversion-dev libgl2ps-dev libglew-dev libtheora-dev libgdal-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libexpat1-dev libfreetype-dev
  libjpeg-dev liblz4-dev liblzma-dev libxml2-dev libpng-dev libtiff-dev zlib1g-dev libx11-dev
  python3-dev xvfb xauth libgl1-mesa-dri
  libgtest-dev libbenchmark-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
