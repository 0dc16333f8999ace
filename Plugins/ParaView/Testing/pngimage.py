"""PNG images as numpy arrays, and their PSNR, for the plugin's tests. Works with whichever
VTK's Python is on the path: Debian's, or ParaView's through PYTHONPATH."""

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def read_png(path):
    """The image at `path` as an array of height x width x channels, uint8, bottom row first."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or width == 0:
        raise ValueError("%s: not a readable PNG image" % path)
    return vtk_to_numpy(scalars).reshape(height, width, -1)


def psnr(a, b):
    """PSNR in dB of the RGB channels of two images of one size (inf when identical)."""
    if a.shape[:2] != b.shape[:2]:
        raise ValueError("images of different sizes: %s and %s" % (a.shape, b.shape))
    difference = a[..., :3].astype(numpy.float64) - b[..., :3].astype(numpy.float64)
    mse = numpy.mean(difference ** 2)
    return float("inf") if mse == 0 else 10.0 * numpy.log10(255.0 ** 2 / mse)
