#!/usr/bin/env bash
# Times two builds of the SliceCast library against each other with the same tool: the
# build's `slicecast render --no-gl`, run alternately with the library of folder BASE (on
# LD_LIBRARY_PATH, which the tool's RUNPATH gives way to) and with the build's own. Each
# run's median ms per frame is taken RUNS times (default 5), alternating, so that the
# machine's noise falls on both alike; it prints the median of each side's medians. How a
# change to the engine is measured: copy build/lib/libvtkRenderingSliceCast.so* to BASE
# before rebuilding.
#
#   scripts/compare-libraries.sh BASE INPUT [slicecast render options...]
#   e.g. RUNS=5 scripts/compare-libraries.sh /tmp/baselib \
#          /usr/share/mricron/templates/ch2.nii.gz --size 512 --threads 1 --frames 6 --elevation 15
#
# SLICECAST_BUILD_DIR overrides the build folder.
set -euo pipefail
if [[ $# -lt 2 ]]; then
  sed -n '2,13p' "$0"
  exit 2
fi
base="$1"
input="$2"
shift 2
cd "$(dirname "${BASH_SOURCE[0]}")/.."
tool="${SLICECAST_BUILD_DIR:-build}/Examples/slicecast/slicecast"
if ! ls "$base"/libvtkRenderingSliceCast.so* > /dev/null 2>&1; then
  echo "compare-libraries: no libvtkRenderingSliceCast.so in $base" >&2
  exit 2
fi
runs="${RUNS:-5}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

for ((run = 0; run < runs; ++run)); do
  LD_LIBRARY_PATH="$base" "$tool" render "$input" --no-gl -o "$out/frame.png" "$@" |
    sed -n 's/^median \([0-9.]*\) ms.*/\1/p' >> "$out/base"
  "$tool" render "$input" --no-gl -o "$out/frame.png" "$@" |
    sed -n 's/^median \([0-9.]*\) ms.*/\1/p' >> "$out/build"
done

median() { sort -g "$1" | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
printf 'library in %s: %s ms a frame\n' "$base" "$(median "$out/base")"
printf 'library of the build: %s ms a frame\n' "$(median "$out/build")"
printf '(median of %d alternating runs each; slicecast render --no-gl %s %s)\n' "$runs" "$input" "$*"
