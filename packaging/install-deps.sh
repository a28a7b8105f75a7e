#!/usr/bin/env bash
# Installs every Debian (bookworm) package tfservo needs to build, test and run,
# package it (debhelper, help2man, lintian) and test the rawlogs in RawLogViewer,
# the 3D scenes in SceneViewer3D and tfservo-run --gui under Xvfb (xvfb, xauth,
# xdotool, xclip, imagemagick; libgl1-mesa-dri: the OpenGL software renderer);
# the printable targets' test rasterizes and parses them (librsvg2-bin,
# poppler-utils, libxml2-utils), run the campaign cluster test on a
# single-node Slurm (slurm-wlm, munge); clang and its runtime (libFuzzer) for
# `make fuzz`; clang-format and python3 for the lint test (ctest -L lint);
# liburdfdom-dev for the URDF arms and liborocos-kdl-dev (KDL, their tests'
# reference); pybind11-dev, python3-dev and python3-numpy for the Python
# package, dh-python to package it, python3-pytest for its tests,
# python3-matplotlib for its examples and python3-pandas for to_pandas();
# chromium for the report's browser test.
# Idempotent: when everything is present it installs nothing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache
  libmrpt-config-dev libmrpt-obs-dev libmrpt-io-dev libmrpt-img-dev
  libmrpt-poses-dev libmrpt-math-dev libmrpt-system-dev libmrpt-opengl-dev
  libmrpt-gui-dev libmrpt-tclap-dev mrpt-apps libx11-dev
  libsimbody-dev
  liburdfdom-dev liborocos-kdl-dev
  libopencv-dev
  libapriltag-dev
  libeigen3-dev
  nlohmann-json3-dev
  googletest libgtest-dev libbenchmark-dev
  gnuplot-nox
  libvisp-dev
  clang-14 libclang-rt-14-dev clang-format python3
  debhelper dpkg-dev fakeroot help2man lintian
  xvfb xauth xdotool xclip imagemagick libgl1-mesa-dri
  librsvg2-bin poppler-utils libxml2-utils
  slurm-wlm munge
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-pandas dh-python
  chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
