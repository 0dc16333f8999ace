#!/bin/sh
# Builds a minimal VTK 9.1 for pure OSMesa (no X, no GLX) from Debian's own source package
# and installs it into a prefix outside the repository, once per Debian version:
#
#   scripts/build-osmesa-vtk.sh            # prints the prefix on its last line
#   cmake -S . -B build-osmesa -G Ninja -DVTK_DIR=PREFIX/lib/cmake/vtk-9.1
#
# SLICECAST_OSMESA_PREFIX  where to install (default ~/.cache/slicecast/vtk-9.1-osmesa-VERSION)
# SLICECAST_OSMESA_WORK    where to unpack and build (default PREFIX.build, removed on success)
# SLICECAST_OSMESA_JOBS    ninja -j (default 2)
#
# A prefix that holds .slicecast-complete is taken as built and the script exits at once.
# Three traps, each seen:
# - Debian's tarball has no bundled GLEW and Debian's libGLEW is a GLX build: under OSMesa
#   glewInit fails ("Missing GL version"). We compile glew.c from Debian's glew source
#   package with -DGLEW_OSMESA into libglew-osmesa.so in the prefix and point VTK at it.
# - VTK 9.1's installed config does not remember GLEW_LIBRARY, so a consumer's
#   find_package(VTK) would pick the system GLX GLEW again: we make the installed
#   vtk-config.cmake set it.
# - dpkg-source -x applies Debian's patch series; without its expat patch
#   vtkXMLImageDataReader reads 0 points from appended-data .vti files.
set -eu

log() { printf '%s\n' "build-osmesa-vtk: $*" >&2; }
SUDO=
[ "$(id -u)" -eq 0 ] || SUDO=sudo

version=$(apt-cache show --no-all-versions libvtk9-dev 2>/dev/null | sed -n 's/^Version: //p' | head -n 1)
[ -n "$version" ] || { log "no libvtk9-dev in the apt lists (run apt-get update)"; exit 1; }
prefix=${SLICECAST_OSMESA_PREFIX:-$HOME/.cache/slicecast/vtk-9.1-osmesa-$version}
if [ -f "$prefix/.slicecast-complete" ]; then
  log "cached: $prefix"
  printf '%s\n' "$prefix"
  exit 0
fi
work=${SLICECAST_OSMESA_WORK:-$prefix.build}
jobs=${SLICECAST_OSMESA_JOBS:-2}
start=$(date +%s)

# 1. Sources: a deb-src line for bookworm main where the machine has none.
if ! apt-cache showsrc vtk9 2>/dev/null | grep -q "^Version: $version\$"; then
  log "adding deb-src for bookworm main"
  $SUDO tee /etc/apt/sources.list.d/slicecast-deb-src.sources >/dev/null <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  $SUDO apt-get update -qq
fi

# 2. Build dependencies: only those of the modules we build, not vtk9's whole list.
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build dpkg-dev xz-utils libosmesa6-dev \
  libdouble-conversion-dev libeigen3-dev libexpat1-dev libfreetype-dev libjpeg-dev \
  libjsoncpp-dev liblz4-dev liblzma-dev libpng-dev libtiff-dev libutfcpp-dev zlib1g-dev \
  >/dev/null

rm -rf "$work"
mkdir -p "$work"
cd "$work"
apt-get source --download-only "vtk9=$version" glew >/dev/null 2>&1
dpkg-source --no-check -x vtk9_*.dsc vtk9 >/dev/null
dpkg-source --no-check -x glew_*.dsc glew >/dev/null
grep -q '^09_newer_expat.patch' vtk9/debian/patches/series   # the patch we rely on

# 3. GLEW for OSMesa, under its own name so it cannot be mistaken for the system's.
mkdir -p "$prefix/lib" "$prefix/include/glew-osmesa/GL"
cc -O2 -fPIC -shared -DGLEW_OSMESA -DGLEW_BUILD -DGLEW_NO_GLU -Iglew/include \
  -Wl,-soname,libglew-osmesa.so -o "$prefix/lib/libglew-osmesa.so" glew/src/glew.c -lOSMesa
cp glew/include/GL/glew.h "$prefix/include/glew-osmesa/GL/"
glew_library=$prefix/lib/libglew-osmesa.so
glew_include=$prefix/include/glew-osmesa

# 4. VTK: OSMesa only, the modules SliceCast, its tool and its tests use (and their
# dependencies), the third-party libraries that the DFSG tarball removed taken from Debian.
set --
for m in RenderingVolumeOpenGL2 RenderingVolume RenderingOpenGL2 TestingRendering IOImage \
  IOXML IOXMLParser IOLegacy InteractionStyle ImagingCore CommonColor CommonMisc \
  FiltersSources; do
  set -- "$@" "-DVTK_MODULE_ENABLE_VTK_$m=YES"
done
for t in doubleconversion eigen expat freetype gl2ps glew hdf5 jpeg jsoncpp libproj libxml2 \
  lz4 lzma netcdf ogg png sqlite theora tiff utf8 zlib; do
  set -- "$@" "-DVTK_MODULE_USE_EXTERNAL_VTK_$t=ON"
done
for g in Imaging MPI Qt Rendering StandAlone Views Web; do
  set -- "$@" "-DVTK_GROUP_ENABLE_$g=DONT_WANT"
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
  -DGLEW_INCLUDE_DIR="$glew_include" -DGLEW_LIBRARY="$glew_library" \
  "$@" >cmake.log
ninja -C build -j "$jobs"
ninja -C build install >/dev/null

# 5. Make the installed config remember this GLEW (VTK 9.1's forgets it).
config=$prefix/lib/cmake/vtk-9.1/vtk-config.cmake
{
  printf '%s\n' '# SliceCast: this VTK is built against an OSMesa GLEW; VTK 9.1 does not remember it.' \
    'set(GLEW_INCLUDE_DIR "${CMAKE_CURRENT_LIST_DIR}/../../../include/glew-osmesa" CACHE PATH "OSMesa GLEW headers" FORCE)' \
    'set(GLEW_LIBRARY "${CMAKE_CURRENT_LIST_DIR}/../../libglew-osmesa.so" CACHE FILEPATH "OSMesa GLEW library" FORCE)'
  cat "$config"
} >"$config.new"
mv "$config.new" "$config"

cd /
rm -rf "$work"
touch "$prefix/.slicecast-complete"
end=$(date +%s)
log "built in $((end - start)) s, $(du -sh "$prefix" | cut -f1) installed"
printf '%s\n' "$prefix"
