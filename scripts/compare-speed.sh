#!/usr/bin/env bash
# Times both mappers side by side in one run: the Colin27 head at 512x512, an orbit of 24
# frames (azimuth steps of 15 degrees, crossing principal-axis changes), median ms per frame.
#
#   scripts/compare-speed.sh [INPUT] [extra slicecast render options...]
#
# Needs a built tree (scripts/setup.sh) and a display for the window paths (run it under
# xvfb-run -a when there is none). SLICECAST_BUILD_DIR overrides the build folder.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
tool="${SLICECAST_BUILD_DIR:-build}/Examples/slicecast/slicecast"
input="${1:-/usr/share/mricron/templates/ch2.nii.gz}"
shift || true
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
common=(render "$input" --size 512x512 --frames 24 -o "$out/frame.png" "$@")
run() {
  local label="$1"
  shift
  local median
  median="$("$tool" "${common[@]}" "$@" | sed -n 's/^median \([0-9.]*\) ms.*/\1/p')"
  printf '| %-44s | %8s |\n' "$label" "$median"
}
echo "| renderer ($(basename "$input"), 512x512, 24-frame orbit) | median ms |"
echo "|---|---|"
for threads in 1 "$(nproc)"; do
  run "vtkSliceCastVolumeMapper, window, $threads thread(s)" --mapper slicecast --threads "$threads"
  run "vtkSliceCastVolumeMapper, --no-gl, $threads thread(s)" --mapper slicecast --no-gl --threads "$threads"
  run "vtkFixedPointVolumeRayCastMapper, $threads thread(s)" --mapper fixedpoint --threads "$threads"
done
