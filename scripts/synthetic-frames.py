#!/usr/bin/python3
"""Frame times of vtkSliceCastVolumeMapper.RenderImage on two synthetic volumes, one thread,
for comparing two builds of the library side by side (run it alternately with and without
LD_LIBRARY_PATH pointing at the other build's lib/). Needs the build's Python package
(build/lib/python3/dist-packages) and numpy.

  scripts/synthetic-frames.py phantom   587x341x1878 uint16 (the Visible-Human size), 200x680,
                                        three frames from a fresh mapper: the first is mostly
                                        the preparation (ranges, octree builds), the others
                                        draw next to nothing (see the camera below)
  scripts/synthetic-frames.py fine-ct   512x512x432 int16 of 0.478 mm voxels (z spacing
                                        --z-spacing), 512x512 perspective, six views 60 degrees
                                        apart from azimuth 30, elevation 15: the median of
                                        the last five, the samples and N of the last
"""
import argparse
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "build", "lib", "python3", "dist-packages"))

from vtkmodules.util.numpy_support import numpy_to_vtk  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction,  # noqa: E402
                                         vtkRenderer, vtkVolume, vtkVolumeProperty)
from slicecast import vtkSliceCastVolumeMapper  # noqa: E402


def scene(values, spacing, opacity, colour):
    image = vtkImageData()
    image.SetDimensions(values.shape[2], values.shape[1], values.shape[0])
    image.SetSpacing(*spacing)
    image.GetPointData().SetScalars(numpy_to_vtk(values.ravel(), deep=1))
    op, col = vtkPiecewiseFunction(), vtkColorTransferFunction()
    for point in opacity:
        op.AddPoint(*point)
    for point in colour:
        col.AddRGBPoint(*point)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(op)
    prop.SetColor(col)
    prop.SetInterpolationTypeToLinear()
    mapper = vtkSliceCastVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetNumberOfThreads(1)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.ResetCamera()
    return mapper, volume, renderer.GetActiveCamera()


def frame(mapper, volume, camera, width, height):
    out = vtkImageData()
    start = time.perf_counter()
    mapper.RenderImage(volume, camera, width, height, out)
    return (time.perf_counter() - start) * 1000.0


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("volume", choices=["phantom", "fine-ct"])
    parser.add_argument("--z-spacing", type=float, default=0.478)
    options = parser.parse_args()
    if options.volume == "phantom":
        nx, ny, nz = 587, 341, 1878
        z, y, x = np.ogrid[0:nz, 0:ny, 0:nx]
        inside = ((x - nx / 2) / (nx * 0.4)) ** 2 + ((y - ny / 2) / (ny * 0.4)) ** 2 < 1.0
        values = np.broadcast_to(np.where(inside, 950 + x % 50, 0).astype(np.uint16),
                                 (nz, ny, nx))
        mapper, volume, camera = scene(values, (1, 1, 1),
                                       [(0, 0), (900, 0), (1000, 0.2), (3000, 0.2)],
                                       [(0, 0, 0, 0), (1000, 1, 0.8, 0.6)])
        # From the front (-y), 3000 units from the centre, the body's length upright, with a
        # fresh camera's clipping range (0.01 to 1000.01), which leaves the volume beyond the
        # far plane: the frames after the first draw next to nothing, and the first is mostly
        # the mapper's preparation (ranges, octrees).
        camera = vtkCamera()
        c = [(nx - 1) / 2, (ny - 1) / 2, (nz - 1) / 2]
        camera.SetFocalPoint(*c)
        camera.SetPosition(c[0], c[1] - 3000, c[2])
        camera.SetViewUp(0, 0, 1)
        for i in range(3):
            print("frame %d: %.0f ms" % (i, frame(mapper, volume, camera, 200, 680)))
    else:
        nx, ny, nz = 512, 512, 432
        z, y, x = np.ogrid[0:nz, 0:ny, 0:nx]
        r = ((x - 256) / 200.0) ** 2 + ((y - 256) / 230.0) ** 2 + ((z - 216) / 200.0) ** 2
        values = np.where(r < 1.0, np.where(r > 0.8, 1200, 40), -1000).astype(np.int16)
        mapper, volume, camera = scene(values, (0.478, 0.478, options.z_spacing),
                                       [(-1000, 0), (-200, 0), (0, 0.05), (1000, 0.05),
                                        (1200, 0.8)],
                                       [(-1000, 0, 0, 0), (1200, 1, 1, 0.9)])
        camera.Azimuth(30)
        camera.Elevation(15)
        camera.OrthogonalizeViewUp()
        times = []
        for _ in range(6):
            times.append(frame(mapper, volume, camera, 512, 512))
            camera.Azimuth(60)
        print("median %.1f ms, %d samples, N %d" % (sorted(times[1:])[2],
              mapper.GetLastSampleCount(), mapper.GetLastSamplesPerSlice()))


if __name__ == "__main__":
    main()
