#!/usr/bin/env bash
# Makes the README's opening picture, Documentation/images/head-slicecast-fixedpoint.png:
# the InVesalius CT head (Debian invesalius-examples), shaded skin, rendered by
# vtkSliceCastVolumeMapper (left) and vtkFixedPointVolumeRayCastMapper (right) with the
# slicecast tool in a window, side by side, and prints the PSNR between the two halves.
#
#   scripts/make-readme-picture.sh     (after scripts/setup.sh; opens its own Xvfb)
set -euo pipefail
# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh" # XVFB_SERVER_ARGS
cd "$(dirname "${BASH_SOURCE[0]}")/.."
tool="${SLICECAST_BUILD_DIR:-build}/Examples/slicecast/slicecast"
cranium=/usr/share/doc/invesalius-examples/examples/Cranium.inv3
out=Documentation/images/head-slicecast-fixedpoint.png
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for mapper in slicecast fixedpoint; do
  xvfb-run -a -s "$XVFB_SERVER_ARGS" "$tool" render "$cranium" --preset ct-skin --shade \
    --azimuth 35 --elevation 10 --zoom 1.35 --size 420x420 --mapper "$mapper" -o "$work/$mapper.png" > /dev/null
done
/usr/bin/python3 - "$work/slicecast.png" "$work/fixedpoint.png" "$out" << 'PY'
import math
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

readers = []
for path in sys.argv[1:3]:
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    readers.append(reader)
a, b = (vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(float) for r in readers)
mse = (((a - b) / 255.0) ** 2).mean()
print(f"SliceCast vs fixed point: PSNR {-10 * math.log10(mse):.1f} dB over the whole image")
append = vtkImageAppend()
append.SetAppendAxis(0)
for r in readers:
    append.AddInputConnection(r.GetOutputPort())
writer = vtkPNGWriter()
writer.SetFileName(sys.argv[3])
writer.SetInputConnection(append.GetOutputPort())
writer.Write()
print(f"wrote {sys.argv[3]}")
PY
