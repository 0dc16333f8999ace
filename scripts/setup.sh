#!/usr/bin/env bash
# Sets SliceCast up on a fresh Debian 12 machine: installs every package it needs, configures
# and builds it, and renders the Colin27 head to colin27.png in the repository root.
#
#   scripts/setup.sh              install, configure, build, render
#   scripts/setup.sh --no-render  install, configure, build
#
# Runs as root (through sudo where it is not root and sudo exists). Safe to run again: apt
# only checks what is installed, cmake reconfigures in place and ninja rebuilds what changed.
# SLICECAST_BUILD_DIR overrides the build folder (default: build).
#
# scripts/test.sh sources this file for its functions; sourced, it runs nothing by itself.
set -euo pipefail

# Everything SliceCast needs to build, test and render. libvtk9-dev brings the VTK runtime;
# mricron-data (Colin27) and invesalius-examples (a CT head) are the real data sets of the
# image tests; libvolpack1-dev is VolPack, the shear-warp renderer the benchmarks compare with;
# python3-vtk9 (VTK's Python, which the module is wrapped for) and python3-numpy serve the
# Python tests and examples. The tool's options come from CLI11, the benchmark's JSON from
# nlohmann-json, InVesalius projects are read with libarchive; clang-format-14 checks the
# tree's format (a test); clang-14 and its libFuzzer runtime build the fuzz targets
# (scripts/fuzz.sh).
SLICECAST_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libvtk9-dev libglm-dev libopenimageio-dev openimageio-tools python3-imath
  python3-vtk9 python3-numpy
  libgtest-dev zlib1g-dev
  libcli11-dev nlohmann-json3-dev libarchive-dev
  clang-format-14 clang-14 libclang-rt-14-dev
  xvfb xauth
  libvolpack1-dev
  mricron-data invesalius-examples
)
SLICECAST_COLIN27=/usr/share/mricron/templates/ch2.nii.gz

# Xvfb's options, for every run of the scripts under it: xvfb-run -a -s "$XVFB_SERVER_ARGS".
#
# -noreset: by default an X server resets when its last client disconnects, and it drops a
# client that connects while it resets (xcb reads end of file; VTK says "bad X server
# connection"). Tests that open and close windows two at a time met that now and then, and so
# did pvbatch's ranks, which each probe the display before they open their windows. Three
# processes that each connected and disconnected 300 times lost 15 to 57 % of their
# connections without -noreset (xcb_connect; 4 to 8 % with XOpenDisplay), none with it.
# The pvbatch runs that hung (the ParaView tests' one failure, SliceCast.ParaView.Colin27Shaded)
# had each rank say that remote rendering was not available, which we take for ParaView's
# probe of the display dropped so; rank 0 then waited in the ordered compositing's collective
# while the others did not enter it. In 30 runs of three ranks without -noreset, one hung so
# and two could not connect; with it, none of 60 failed.
XVFB_SERVER_ARGS="-screen 0 1280x1024x24 -noreset"

slicecast_root() {
  cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd
}

slicecast_build_dir() {
  echo "${SLICECAST_BUILD_DIR:-build}"
}

# Runs a command as root: directly when we are root, else through sudo.
as_root() {
  if [[ "$(id -u)" -eq 0 ]]; then
    "$@"
  elif command -v sudo > /dev/null; then
    sudo "$@"
  else
    echo "setup.sh: '$*' needs root, and there is no sudo" >&2
    return 1
  fi
}

# Lists the packages of SLICECAST_PACKAGES that are not installed.
missing_packages() {
  local package
  for package in "${SLICECAST_PACKAGES[@]}"; do
    if [[ "$(dpkg-query -W -f='${db:Status-Status}' "$package" 2> /dev/null)" != installed ]]; then
      echo "$package"
    fi
  done
}

install_packages() {
  echo "== Installing Debian packages"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get update
  # Fail with a clear message when a name is unknown to apt (a typo, or not Debian 12).
  local package policy
  for package in "${SLICECAST_PACKAGES[@]}"; do
    policy="$(apt-cache policy "$package")"
    if [[ "$policy" != *"Candidate: "[!\(]* ]]; then
      echo "setup.sh: apt knows no package '$package' (is this Debian 12?)" >&2
      return 1
    fi
  done
  as_root env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${SLICECAST_PACKAGES[@]}"
}

# Installs the packages only when one of them is missing (no apt-get update otherwise).
install_packages_if_needed() {
  if [[ -n "$(missing_packages)" ]]; then
    install_packages
  else
    echo "== Debian packages: all installed"
  fi
}

configure() {
  local build
  build="$(slicecast_build_dir)"
  echo "== Configuring in $build"
  cmake -G Ninja -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
}

# Configures only when the build folder has not been configured yet; ninja reruns cmake
# by itself when a CMakeLists.txt changes.
configure_if_needed() {
  if [[ -f "$(slicecast_build_dir)/build.ninja" ]]; then
    echo "== Configured already: $(slicecast_build_dir)"
  else
    configure
  fi
}

build() {
  echo "== Building"
  ninja -C "$(slicecast_build_dir)"
}

render_colin27() {
  local build png
  build="$(slicecast_build_dir)"
  png="$PWD/colin27.png"
  echo "== Rendering Colin27"
  "$build/Examples/slicecast/slicecast" render "$SLICECAST_COLIN27" -o "$png" --no-gl
  echo "Colin27 rendered to $png"
}

main() {
  local render=1
  while [[ $# -gt 0 ]]; do
    case "$1" in
      --no-render) render=0 ;;
      -h | --help)
        sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
        return 0
        ;;
      *)
        echo "setup.sh: unknown option '$1' (try --help)" >&2
        return 2
        ;;
    esac
    shift
  done
  cd "$(slicecast_root)"
  install_packages
  configure
  build
  if [[ "$render" -eq 1 ]]; then
    render_colin27
  fi
}

if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
  main "$@"
fi
