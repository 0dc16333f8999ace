#!/usr/bin/env bash
# Builds a minimal VTK 9.1 for pure OSMesa (no X, no GLX) from Debian's own source package
# and installs it into a prefix outside the repository, once per Debian version of vtk9:
#
#   scripts/build-osmesa-vtk.sh     # builds or finds the prefix; prints it on its last line
#   cmake -G Ninja -S . -B build-osmesa -DVTK_DIR="$prefix/lib/cmake/vtk-9.1"
#
# SLICECAST_OSMESA_PREFIX  where to install (default ~/.cache/slicecast/vtk-9.1-osmesa-VERSION)
# SLICECAST_OSMESA_WORK    where to unpack and build (default PREFIX.build)
# SLICECAST_OSMESA_JOBS    ninja -j (default 2)
#
# The source and build trees are kept in the work folder: scripts/check-remote-module.sh
# builds SliceCast as a remote module of that same VTK there (only the module is compiled;
# nothing is installed into the prefix again). A prefix whose .slicecast-complete names this
# recipe (RECIPE below) and whose work folder still holds its build tree is taken as built,
# and the script exits at once; anything else is built afresh.
# Runs apt-get as root (through sudo where it is not root). Three traps, each seen:
# - Debian's tarball has no bundled GLEW and Debian's libGLEW is a GLX build: under OSMesa
#   glewInit fails ("Missing GL version"). We compile glew.c from Debian's glew source
#   package with -DGLEW_OSMESA into PREFIX/lib/libglew-osmesa.so and point VTK at it.
# - VTK 9.1's installed config does not remember GLEW_LIBRARY, so a consumer's
#   find_package(VTK) would pick the system GLX GLEW again: the installed vtk-config.cmake
#   is made to set it (and VTK_OPENGL_HAS_OSMESA, which 9.1 does not export either).
# - dpkg-source -x applies Debian's patch series; without its expat patch
#   vtkXMLImageDataReader reads 0 points from appended-data .vti files.
set -euo pipefail
# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"   # as_root

log() { echo "build-osmesa-vtk: $*" >&2; }

version="$(apt-cache show --no-all-versions libvtk9-dev 2> /dev/null | sed -n 's/^Version: //p' | head -n 1)"
if [[ -z "$version" ]]; then
  log "apt knows no libvtk9-dev (run apt-get update; is this Debian 12?)"
  exit 1
fi
prefix="${SLICECAST_OSMESA_PREFIX:-$HOME/.cache/slicecast/vtk-9.1-osmesa-$version}"
work="${SLICECAST_OSMESA_WORK:-$prefix.build}"
# 2: the build tree is kept for the remote-module build (1 removed it).
RECIPE=2
if [[ "$(cat "$prefix/.slicecast-complete" 2> /dev/null)" == "recipe $RECIPE" &&
  -f "$work/build/build.ninja" ]]; then
  log "cached: $prefix (build tree $work/build)"
  echo "$prefix"
  exit 0
fi
jobs="${SLICECAST_OSMESA_JOBS:-2}"
start=$SECONDS

# 1. Sources: a deb-src entry for bookworm main where the machine has none.
if ! apt-cache showsrc vtk9 2> /dev/null | grep -qx "Version: $version"; then
  log "adding deb-src for bookworm main"
  as_root tee /etc/apt/sources.list.d/slicecast-deb-src.sources > /dev/null << 'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  as_root apt-get update -qq
fi

# 2. Build dependencies: those of the modules we build, not the whole of vtk9's list.
as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build dpkg-dev xz-utils libosmesa6-dev \
  libdouble-conversion-dev libeigen3-dev libexpat1-dev libfreetype-dev libjpeg-dev \
  libjsoncpp-dev liblz4-dev liblzma-dev libpng-dev libtiff-dev libutfcpp-dev zlib1g-dev \
  > /dev/null

rm -rf "$work"
mkdir -p "$work"
cd "$work"
apt-get source --download-only "vtk9=$version" glew > /dev/null 2>&1
dpkg-source --no-check -x vtk9_*.dsc vtk9 > /dev/null
dpkg-source --no-check -x glew_*.dsc glew > /dev/null
grep -qx '09_newer_expat.patch' vtk9/debian/patches/series # the patch we rely on

# 3. GLEW for OSMesa, under a name of its own so that it cannot be taken for the system's.
mkdir -p "$prefix/lib" "$prefix/include/glew-osmesa/GL"
cc -O2 -fPIC -shared -DGLEW_OSMESA -DGLEW_BUILD -DGLEW_NO_GLU -Iglew/include \
  -Wl,-soname,libglew-osmesa.so -o "$prefix/lib/libglew-osmesa.so" glew/src/glew.c -lOSMesa
cp glew/include/GL/glew.h "$prefix/include/glew-osmesa/GL/"

# 4. VTK: OSMesa only; the modules SliceCast, its tool and its tests use, and their
# dependencies; the third-party libraries that the DFSG tarball removed taken from Debian.
options=()
for module in RenderingVolumeOpenGL2 RenderingVolume RenderingOpenGL2 TestingRendering \
  IOImage IOXML IOXMLParser IOLegacy InteractionStyle ImagingCore CommonColor CommonMisc \
  FiltersSources; do
  options+=("-DVTK_MODULE_ENABLE_VTK_$module=YES")
done
for library in doubleconversion eigen expat freetype gl2ps glew hdf5 jpeg jsoncpp libproj \
  libxml2 lz4 lzma netcdf ogg png sqlite theora tiff utf8 zlib; do
  options+=("-DVTK_MODULE_USE_EXTERNAL_VTK_$library=ON")
done
for group in Imaging MPI Qt Rendering StandAlone Views Web; do
  options+=("-DVTK_GROUP_ENABLE_$group=DONT_WANT")
done
cmake -S vtk9 -B build -G Ninja \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_INSTALL_RPATH="$prefix/lib" \
  -DBUILD_SHARED_LIBS=ON \
  -DBUILD_TESTING=OFF \
  -DVTK_BUILD_ALL_MODULES=OFF \
  -DVTK_WRAP_PYTHON=OFF -DVTK_WRAP_JAVA=OFF \
  -DVTK_USE_X=OFF \
  -DVTK_OPENGL_HAS_OSMESA=ON \
  -DVTK_DEFAULT_RENDER_WINDOW_OFFSCREEN=ON \
  -DVTK_USE_MPI=OFF -DVTK_SMP_IMPLEMENTATION_TYPE=STDThread \
  -DGLEW_INCLUDE_DIR="$prefix/include/glew-osmesa" \
  -DGLEW_LIBRARY="$prefix/lib/libglew-osmesa.so" \
  "${options[@]}" > cmake.log
ninja -C build -j "$jobs"
ninja -C build install > /dev/null

# 5. The installed config remembers this GLEW (VTK 9.1's forgets it; FORCE, because a
# consumer's cache may already hold the system's GLX GLEW).
config="$prefix/lib/cmake/vtk-9.1/vtk-config.cmake"
{
  cat << 'EOF'
# Added by SliceCast's scripts/build-osmesa-vtk.sh: this VTK is built for OSMesa against the
# OSMesa GLEW in this prefix, which VTK 9.1's config does not remember.
get_filename_component(_slicecast_osmesa_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
set(GLEW_INCLUDE_DIR "${_slicecast_osmesa_prefix}/include/glew-osmesa" CACHE PATH "OSMesa GLEW headers" FORCE)
set(GLEW_LIBRARY "${_slicecast_osmesa_prefix}/lib/libglew-osmesa.so" CACHE FILEPATH "OSMesa GLEW library" FORCE)
set(VTK_OPENGL_HAS_OSMESA ON)
EOF
  cat "$config"
} > "$config.new"
mv "$config.new" "$config"

echo "recipe $RECIPE" > "$prefix/.slicecast-complete"
log "built in $((SECONDS - start)) s; $(du -sh "$prefix" | cut -f1) installed in $prefix"
echo "$prefix"
