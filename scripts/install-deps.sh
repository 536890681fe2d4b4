#!/usr/bin/env bash
# Installs the Debian 12 packages FragMesh needs to build, test and run. Idempotent: a package
# that is already installed is skipped, so a second run does not touch the network.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # imaging, meshing, GUI
  libinsighttoolkit5-dev libvtk9-dev libopenmesh-dev
  qt6-base-dev libqt6opengl6-dev libgl1-mesa-dri
  # small libraries
  nlohmann-json3-dev libcli11-dev libnanoflann-dev libtbb-dev zlib1g-dev libboost-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # headless display for the viewer and its tests, screenshots
  xvfb xauth xdotool imagemagick
  # the independent CGAL mesh validator used to cross-check our own validators
  libcgal-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run this script as root (or with sudo)" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
