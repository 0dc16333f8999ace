#!/usr/bin/env bash
# SliceCast in ParaView: sets up Debian 12's ParaView 5.11 beside Debian's VTK 9.1, builds the
# plugin of Plugins/ParaView against it and runs the plugin's tests (pvbatch under mpiexec,
# pvserver with a Python client).
#
#   scripts/paraview.sh            install, set up, build the plugin, run its tests
#   scripts/paraview.sh --no-test  install, set up, build the plugin
#   scripts/paraview.sh --env      print the exports that pvbatch needs (eval them)
#
# Everything it makes goes under SLICECAST_PARAVIEW_BUILD_DIR (default build-paraview). Needs
# the main build (scripts/setup.sh) for the tests, whose data the slicecast tool converts.
#
# Why more than `apt-get install paraview paraview-dev`:
#  - paraview recommends python3-paraview, and python3-paraview conflicts with python3-vtk9:
#    both ship vtkmodules/ and vtk.py in /usr/lib/python3/dist-packages. Installing it would
#    remove libvtk9-dev and python3-vtk9, which SliceCast itself builds against. So ParaView is
#    installed without recommends, and python3-paraview is only unpacked (dpkg-deb -x) into
#    BUILD/python3-paraview: pvbatch and python3 find ParaView's Python there through
#    PYTHONPATH. Debian's own VTK and its Python stay as they were.
#  - paraview-dev's CMake config refers to files of python3-paraview (vtkmodules/*.so, the
#    wrapping hierarchy files, bin/pvpython) under /usr, and stops when they are missing. The
#    plugin is configured against BUILD/paraview-prefix instead: a stand-in for /usr made of
#    links to the real files, with python3-paraview's files where the config looks for them.
#  - Debian's pvpython cannot run beside python3-vtk9 as it is: it puts
#    /usr/lib/python3/dist-packages first on its path, where VTK 9.1's vtkmodules shadow
#    ParaView's, and crashes on import. A ParaView client is python3 with ParaView's Python on
#    PYTHONPATH (the same paraview.simple), or, as root, pvpython in a mount namespace of its
#    own where ParaView's vtkmodules cover VTK 9.1's (the pvserver test runs both).
set -euo pipefail
# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
root="$(slicecast_root)"
cd "$root"

# gdb: check.py prints a hung run's stacks with it.
PARAVIEW_PACKAGES=(paraview paraview-dev openmpi-bin gdb)
build_dir="${SLICECAST_PARAVIEW_BUILD_DIR:-build-paraview}"
mkdir -p "$build_dir"
build_dir="$(cd "$build_dir" && pwd)"
python_root="$build_dir/python3-paraview"
prefix="$build_dir/paraview-prefix"
multiarch="$(dpkg-architecture -qDEB_HOST_MULTIARCH 2> /dev/null || echo x86_64-linux-gnu)"

log() { echo "paraview.sh: $*" >&2; }

install_paraview() {
  local package missing=()
  for package in "${PARAVIEW_PACKAGES[@]}"; do
    if [[ "$(dpkg-query -W -f='${db:Status-Status}' "$package" 2> /dev/null)" != installed ]]; then
      missing+=("$package")
    fi
  done
  if [[ ${#missing[@]} -eq 0 ]]; then
    return
  fi
  log "installing ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get update
  # --no-install-recommends keeps python3-paraview (and its conflict) out.
  as_root env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${PARAVIEW_PACKAGES[@]}"
  # What SliceCast itself builds against must still be there.
  for package in libvtk9-dev python3-vtk9; do
    if [[ "$(dpkg-query -W -f='${db:Status-Status}' "$package" 2> /dev/null)" != installed ]]; then
      log "installing ParaView removed $package"
      return 1
    fi
  done
}

# python3-paraview of the installed ParaView's version, unpacked, not installed.
unpack_python() {
  local version deb stamp="$python_root/.version"
  version="$(dpkg-query -W -f='${Version}' paraview)"
  if [[ -f "$stamp" && "$(cat "$stamp")" == "$version" ]]; then
    return
  fi
  log "unpacking python3-paraview $version into $python_root"
  rm -rf "$python_root" "$build_dir"/python3-paraview_*.deb
  (cd "$build_dir" && apt-get download "python3-paraview=$version" 2>&1 |
    grep -v "couldn't be accessed by user '_apt'" || true)
  deb="$(ls "$build_dir"/python3-paraview_*.deb)"
  dpkg-deb -x "$deb" "$python_root"
  rm -f "$deb"
  echo "$version" > "$stamp"
}

# Makes DIR a real folder whose entries link to those of SOURCE, except the names given.
mirror() {
  local source="$1" dir="$2" entry name skip
  shift 2
  mkdir -p "$dir"
  for entry in "$source"/*; do
    name="$(basename "$entry")"
    for skip in "$@"; do
      [[ "$name" == "$skip" ]] && continue 2
    done
    ln -sfn "$entry" "$dir/$name"
  done
}

# The stand-in for /usr that paraview-dev's CMake config is read from. The config computes
# its prefix from where it lies, so a copy of /usr/lib/MULTIARCH/cmake/paraview-5.11 made of
# links, under PREFIX/lib/MULTIARCH, takes every path relative to PREFIX: links to /usr's
# files, and python3-paraview's files where it expects them.
stand_in_prefix() {
  local config pv_cmake python_lib="$python_root/usr/lib"
  pv_cmake="$(ls -d /usr/lib/"$multiarch"/cmake/paraview-* | tail -n 1)"
  config="$(basename "$pv_cmake")"
  rm -rf "$prefix"
  mkdir -p "$prefix/lib"
  ln -s /usr/include "$prefix/include"
  ln -s /usr/share "$prefix/share"
  mirror /usr/bin "$prefix/bin"
  ln -sfn "$python_root/usr/bin/pvpython" "$prefix/bin/pvpython"
  ln -s "$python_lib/python3" "$prefix/lib/python3"
  mirror "/usr/lib/$multiarch" "$prefix/lib/$multiarch" cmake vtk
  mirror "/usr/lib/$multiarch/cmake" "$prefix/lib/$multiarch/cmake" "$config"
  mirror "$pv_cmake" "$prefix/lib/$multiarch/cmake/$config" vtk
  mirror "$pv_cmake/vtk" "$prefix/lib/$multiarch/cmake/$config/vtk"
  mkdir -p "$prefix/lib/$multiarch/vtk"
  if [[ -d "/usr/lib/$multiarch/vtk" ]]; then
    mirror "/usr/lib/$multiarch/vtk" "$prefix/lib/$multiarch/vtk" hierarchy
  fi
  mirror "$python_lib/$multiarch/vtk/hierarchy" "$prefix/lib/$multiarch/vtk/hierarchy"
  if [[ -d "/usr/lib/$multiarch/vtk/hierarchy" ]]; then
    mirror "/usr/lib/$multiarch/vtk/hierarchy" "$prefix/lib/$multiarch/vtk/hierarchy" ParaView
  fi
  echo "$prefix/lib/$multiarch/cmake/$config"
}

# What pvbatch and a Python client need: ParaView's Python first, the plugin found by name.
paraview_env() {
  echo "export PYTHONPATH=$python_root/usr/lib/python3/dist-packages\${PYTHONPATH:+:\$PYTHONPATH}"
  echo "export SLICECAST_PARAVIEW_PLUGIN=$build_dir/lib/paraview-5.11/plugins/SliceCast/SliceCast.so"
}

build_plugin() {
  local config_dir tool
  tool="$root/$(slicecast_build_dir)/Examples/slicecast/slicecast"
  if [[ ! -x "$tool" ]]; then
    log "$tool is missing: run scripts/setup.sh first (the plugin's tests convert their data with it)"
    return 1
  fi
  config_dir="$(stand_in_prefix)"
  log "configuring $build_dir against $config_dir"
  cmake -G Ninja -S Plugins/ParaView -B "$build_dir" -DCMAKE_BUILD_TYPE=Release \
    -DParaView_DIR="$config_dir" -DPython3_EXECUTABLE=/usr/bin/python3 \
    -DSLICECAST_TOOL="$tool" \
    -DSLICECAST_PARAVIEW_PYTHONPATH="$python_root/usr/lib/python3/dist-packages" \
    > "$build_dir/configure.log" || {
    tail -n 40 "$build_dir/configure.log" >&2
    return 1
  }
  log "building $build_dir"
  ninja -C "$build_dir"
}

if [[ "${1:-}" == --env ]]; then
  paraview_env
  exit 0
fi
install_paraview
unpack_python
build_plugin
if [[ "${1:-}" == --no-test ]]; then
  exit 0
fi
eval "$(paraview_env)"
xvfb-run -a -s "$XVFB_SERVER_ARGS" \
  ctest --test-dir "$build_dir" --output-on-failure
