#!/usr/bin/env bash
# Times both mappers side by side in one run: the Colin27 head at 512x512, an orbit of 24
# frames (azimuth steps of 15 degrees, crossing principal-axis changes). Each renderer's
# median ms per frame is taken ROUNDS times (default 3), the renderers taking turns within
# each round so that the machine's noise falls on all of them alike; the table gives the
# median of those medians.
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
rounds="${ROUNDS:-3}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
common=(render "$input" --size 512x512 --frames 24 -o "$out/frame.png" "$@")

labels=()
options=()
for threads in 1 "$(nproc)"; do
  labels+=("vtkSliceCastVolumeMapper, window, $threads thread(s)")
  options+=("--mapper slicecast --threads $threads")
  labels+=("vtkSliceCastVolumeMapper, --no-gl, $threads thread(s)")
  options+=("--mapper slicecast --no-gl --threads $threads")
  labels+=("vtkFixedPointVolumeRayCastMapper, $threads thread(s)")
  options+=("--mapper fixedpoint --threads $threads")
done

for ((round = 0; round < rounds; ++round)); do
  for i in "${!options[@]}"; do
    # shellcheck disable=SC2086 # the options are words on purpose
    "$tool" "${common[@]}" ${options[$i]} | sed -n 's/^median \([0-9.]*\) ms.*/\1/p' >> "$out/$i"
  done
done

median() { sort -g "$1" | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "| renderer ($(basename "$input"), 512x512, 24-frame orbit) | median ms | rounds |"
echo "|---|---|---|"
for i in "${!options[@]}"; do
  printf '| %s | %s | %s |\n' "${labels[$i]}" "$(median "$out/$i")" "$(paste -sd' ' "$out/$i")"
done
