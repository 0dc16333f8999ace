#!/usr/bin/env bash
# Builds SliceCast as VTK's own build builds a remote module, and uses it from a program:
#   1. this checkout (its tracked and untracked, not ignored, files: no build folders) is
#      copied to Remote/SliceCast of the VTK source tree that scripts/build-osmesa-vtk.sh
#      unpacked and keeps (building it first when it is not cached);
#   2. that VTK build tree is configured again with
#      -DVTK_MODULE_ENABLE_VTK_RenderingSliceCast=YES and ..._RenderingSliceCastOpenGL2=YES
#      (the mapper's OpenGL display, RenderingOpenGL2/vtk.module), and built: only the two
#      modules compile, and nothing is installed, so the cached OSMesa prefix stays as it was;
#   3. Testing/Downstream/project is configured against the VTK build tree with
#      -DSLICECAST_FROM_VTK=ON (VTK::RenderingSliceCast is one of VTK's modules now), built
#      and run with no display: RenderImage and an OSMesa window must show the volume.
#
#   scripts/check-remote-module.sh
#
# scripts/test.sh runs it after the OSMesa build's tests. Exits non-zero when a step fails.
set -euo pipefail
# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
root="$(slicecast_root)"
cd "$root"

log() { echo "check-remote-module: $*" >&2; }

prefix="$(bash scripts/build-osmesa-vtk.sh | tail -n 1)"
work="${SLICECAST_OSMESA_WORK:-$prefix.build}"
source_tree="$work/vtk9"
build_tree="$work/build"
if [[ ! -f "$build_tree/build.ninja" || ! -d "$source_tree/Remote" ]]; then
  log "no VTK source and build trees in $work"
  exit 1
fi

# 1. The checkout as Remote/SliceCast.
remote="$source_tree/Remote/SliceCast"
rm -rf "$remote"
mkdir -p "$remote"
if git -C "$root" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  git -C "$root" ls-files -z --cached --others --exclude-standard |
    tar -C "$root" --null -T - -cf - | tar -C "$remote" -xf -
else
  tar -C "$root" --exclude='./build*' --exclude='./.git' -cf - . | tar -C "$remote" -xf -
fi
log "copied $(find "$remote" -type f | wc -l) files to $remote"

# 2. VTK with the module.
log "configuring $build_tree with VTK::RenderingSliceCast"
cmake -S "$source_tree" -B "$build_tree" -DVTK_MODULE_ENABLE_VTK_RenderingSliceCast=YES \
  -DVTK_MODULE_ENABLE_VTK_RenderingSliceCastOpenGL2=YES \
  > "$work/remote-configure.log" || {
  tail -n 40 "$work/remote-configure.log" >&2
  exit 1
}
ninja -C "$build_tree" -j "${SLICECAST_OSMESA_JOBS:-2}"
library="$(find "$build_tree/lib" -maxdepth 1 -name 'libvtkRenderingSliceCast-9.1.so*' -type f | head -n 1)"
if [[ -z "$library" ]]; then
  log "VTK's build made no libvtkRenderingSliceCast-9.1.so"
  exit 1
fi
display="$(find "$build_tree/lib" -maxdepth 1 -name 'libvtkRenderingSliceCastOpenGL2-9.1.so*' -type f | head -n 1)"
if [[ -z "$display" ]]; then
  log "VTK's build made no libvtkRenderingSliceCastOpenGL2-9.1.so"
  exit 1
fi
log "built $library and $display"

# 3. A program against that VTK, with no display.
downstream="$work/remote-downstream"
rm -rf "$downstream"
# VTK 9.1's build-tree config does not remember its GLEW either (build-osmesa-vtk.sh): the
# OSMesa GLEW, not the system's GLX one, is named here.
cmake -G Ninja -S Testing/Downstream/project -B "$downstream" -DCMAKE_BUILD_TYPE=Release \
  -DVTK_DIR="$build_tree/lib/cmake/vtk-9.1" -DSLICECAST_FROM_VTK=ON \
  -DGLEW_INCLUDE_DIR="$prefix/include/glew-osmesa" -DGLEW_LIBRARY="$prefix/lib/libglew-osmesa.so" \
  > "$work/remote-downstream.log" || {
  tail -n 40 "$work/remote-downstream.log" >&2
  exit 1
}
ninja -C "$downstream"
env -u DISPLAY -u XAUTHORITY -u WAYLAND_DISPLAY "$downstream/SliceCastDownstream"
log "passed: VTK::RenderingSliceCast built inside VTK and used from a program"
