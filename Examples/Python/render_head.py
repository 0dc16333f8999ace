#!/usr/bin/python3
"""Renders a head offscreen to a PNG with SliceCast, the way a VTK Python script does.

    /usr/bin/python3 Examples/Python/render_head.py [VOLUME.nii.gz] [-o head.png] [--size N]
        [--azimuth DEG] [--shade] [--no-gl]

VOLUME defaults to Debian's Colin27 T1 MRI head (package mricron-data). The script is
plain VTK: a reader, a vtkVolumeProperty, a vtkRenderer in an offscreen window, and
vtkWindowToImageFilter into vtkPNGWriter (an X display, or Xvfb, with Debian's VTK). With
--no-gl there is no window: the mapper's RenderImage renders into a vtkImageData, with no
display and no OpenGL at all. Only the mapper is SliceCast's; to compare with
VTK's own CPU mapper, import vtkFixedPointVolumeRayCastMapper from
vtkmodules.vtkRenderingVolume instead (the one-line change that the Python.SwapMapper test
makes).

Needs PYTHONPATH to hold SliceCast's Python package where it is not installed:
build/lib/python3/dist-packages in the build tree.
"""
import argparse

# noqa comments: these imports register VTK's OpenGL render window and volume helpers.
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkImagingCore import vtkImageExtractComponents
from vtkmodules.vtkIOImage import vtkNIFTIImageReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)
from slicecast import vtkSliceCastVolumeMapper as VolumeMapper

COLIN27 = "/usr/share/mricron/templates/ch2.nii.gz"


def skin_property(shade=False):
    """T1 MRI: scalp and skin above about 40 (the tool's mri-skin preset)."""
    opacity = vtkPiecewiseFunction()
    for value, alpha in ((0, 0.0), (35, 0.0), (60, 0.12), (110, 0.35), (255, 0.6)):
        opacity.AddPoint(value, alpha)
    color = vtkColorTransferFunction()
    for value, r, g, b in ((0, 0, 0, 0), (40, 0.55, 0.3, 0.2), (80, 0.9, 0.65, 0.5),
                           (140, 1.0, 0.9, 0.8), (255, 1, 1, 1)):
        color.AddRGBPoint(value, r, g, b)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetInterpolationTypeToLinear()
    prop.SetShade(1 if shade else 0)
    return prop


def head_scene(path, mapper, shade=False):
    """The volume of `path` (NIfTI) through a reader into `mapper`, in a vtkVolume with the
    skin property, in a renderer of its own: (reader, volume, renderer)."""
    reader = vtkNIFTIImageReader()
    reader.SetFileName(path)
    mapper.SetInputConnection(reader.GetOutputPort())
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(skin_property(shade))
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    return reader, volume, renderer


def face(renderer, azimuth, elevation=0.0):
    """Points the renderer's camera at the head's face (Colin27's nose points along +y, its
    top along +z), then turns it by `azimuth` and `elevation` degrees; returns the camera."""
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 1, 0)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()
    return camera


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("volume", nargs="?", default=COLIN27)
    parser.add_argument("-o", "--output", default="head.png")
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--azimuth", type=float, default=30.0)
    parser.add_argument("--shade", action="store_true")
    parser.add_argument("--no-gl", action="store_true",
                        help="no window: RenderImage (SliceCast only)")
    args = parser.parse_args()

    mapper = VolumeMapper()
    reader, volume, renderer = head_scene(args.volume, mapper, args.shade)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(args.size, args.size)
    window.AddRenderer(renderer)
    camera = face(renderer, args.azimuth)

    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    if args.no_gl:
        # Premultiplied RGBA over black: its first three components are the picture.
        image = vtkImageData()
        if not mapper.RenderImage(volume, camera, args.size, args.size, image):
            raise SystemExit("RenderImage failed")
        rgb = vtkImageExtractComponents()
        rgb.SetInputData(image)
        rgb.SetComponents(0, 1, 2)
        writer.SetInputConnection(rgb.GetOutputPort())
    else:
        window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print(f"{mapper.GetClassName()}: wrote {args.output}")


if __name__ == "__main__":
    main()
