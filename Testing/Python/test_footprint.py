"""Which pixels SliceCast draws: those whose centre's ray meets the volume, and no others.

The scene is VTK's TestMinIntensityRendering with a real volume in place of ironProt: a
67 x 67 x 8 slab clipped from Colin27, minimum intensity, an opacity of 1 at 0 falling to 0.1
at 256, so that every ray with a sample shows. Each view faces the slab, so its silhouette is
the front face, which lies on the first slice: a ray through a pixel centre inside it has a
sample, one outside has none. The silhouette is the convex hull of the slab's eight corners
projected by the renderer (WorldToDisplay; pixel i spans [i, i + 1)). Pixels whose centre is
within MARGIN of the hull's edge may go either way.

Both the window and RenderImage are checked, perspective and parallel, at sizes and zooms
that put the edges at different fractions of a pixel.

The fixed-point mapper's counts are printed beside ours, not tested: VTK 9.1 starts each row
of rays at int(x + 1.5) of where the hull's edge crosses it and ends it at int(x - 1.0)
(ComputeRowBounds), so it casts no ray through up to a column at each side that the volume
covers; its display helper then maps the first and last texel centres onto the image's edges,
squeezing the image by one texel, so that each edge column is half blended with the empty
one beyond. A reference drawn with that mapper, however fine its sampling, has those edges.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        test_footprint.py /usr/share/mricron/templates/ch2.nii.gz
"""
import sys
import unittest

import numpy
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (the display helper)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkImagingCore import vtkImageClip
from vtkmodules.vtkIOImage import vtkNIFTIImageReader
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper

from slicecast import vtkSliceCastVolumeMapper

COLIN27 = sys.argv.pop(1) if len(sys.argv) > 1 else "/usr/share/mricron/templates/ch2.nii.gz"
MARGIN = 0.01  # pixels

# (width, height, parallel, zoom)
VIEWS = [(300, 300, False, 1.0), (300, 200, False, 1.37), (257, 301, True, 1.0),
         (300, 300, True, 1.21)]


def slab():
    reader = vtkNIFTIImageReader()
    reader.SetFileName(COLIN27)
    clip = vtkImageClip()
    clip.SetInputConnection(reader.GetOutputPort())
    clip.SetOutputWholeExtent(60, 126, 70, 136, 80, 87)
    clip.ClipDataOn()
    clip.Update()
    return clip.GetOutput()


def scene(mapper, data, width, height, parallel, zoom):
    opacity = vtkPiecewiseFunction()
    opacity.AddSegment(0, 1.0, 256, 0.1)
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(0, 1, 1, 1)
    colour.AddRGBPoint(255, 1, 1, 1)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    prop.SetInterpolationTypeToLinear()
    mapper.SetBlendModeToMinimumIntensity()
    mapper.SetInputData(data)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddViewProp(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(width, height)
    camera = renderer.GetActiveCamera()
    camera.SetParallelProjection(parallel)
    renderer.ResetCamera()
    camera.Zoom(zoom)
    renderer.ResetCameraClippingRange()
    return window, renderer, volume


def window_image(window):
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, 0]


def hull(renderer, volume):
    """The projected corners' convex hull, counter-clockwise, in display coordinates."""
    b = volume.GetBounds()
    points = []
    for x in b[0:2]:
        for y in b[2:4]:
            for z in b[4:6]:
                renderer.SetWorldPoint(x, y, z, 1.0)
                renderer.WorldToDisplay()
                points.append(renderer.GetDisplayPoint()[:2])
    points = sorted(set(points))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in points:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(points):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def signed_distance(polygon, width, height):
    """For each pixel centre, its distance inside the polygon's edges (negative outside)."""
    x, y = numpy.meshgrid(numpy.arange(width) + 0.5, numpy.arange(height) + 0.5)
    inside = numpy.full((height, width), numpy.inf)
    for i, (ax, ay) in enumerate(polygon):
        bx, by = polygon[(i + 1) % len(polygon)]
        length = numpy.hypot(bx - ax, by - ay)
        inside = numpy.minimum(inside, ((bx - ax) * (y - ay) - (by - ay) * (x - ax)) / length)
    return inside


def misses(image, distance):
    """Pixels inside by more than MARGIN left empty, and outside by more than it drawn."""
    return (int(numpy.count_nonzero((distance > MARGIN) & (image == 0))),
            int(numpy.count_nonzero((distance < -MARGIN) & (image > 0))))


class Footprint(unittest.TestCase):
    def test_pixels_drawn_are_those_whose_centre_ray_meets_the_volume(self):
        data = slab()
        for width, height, parallel, zoom in VIEWS:
            with self.subTest(size=(width, height), parallel=parallel, zoom=zoom):
                mapper = vtkSliceCastVolumeMapper()
                window, renderer, volume = scene(mapper, data, width, height, parallel, zoom)
                ours = window_image(window)
                distance = signed_distance(hull(renderer, volume), width, height)
                inside = int(numpy.count_nonzero(distance > MARGIN))
                self.assertGreater(inside, width * height // 10)
                self.assertGreater(numpy.count_nonzero(distance < -MARGIN), width * height // 10)
                output = vtkImageData()
                self.assertTrue(mapper.RenderImage(volume, renderer.GetActiveCamera(), width,
                                                   height, output))
                offscreen = vtk_to_numpy(output.GetPointData().GetScalars()).reshape(
                    height, width, 4)[:, :, 3]
                fixed_window, _, _ = scene(vtkFixedPointVolumeRayCastMapper(), data, width,
                                           height, parallel, zoom)
                fixed = window_image(fixed_window)
                print("%dx%d %s zoom %.2f: %d pixels inside; empty inside / drawn outside: "
                      "SliceCast window %d / %d, RenderImage %d / %d, fixed point %d / %d"
                      % ((width, height, "parallel" if parallel else "perspective", zoom, inside)
                         + misses(ours, distance) + misses(offscreen, distance)
                         + misses(fixed, distance)))
                self.assertEqual(misses(ours, distance), (0, 0))
                self.assertEqual(misses(offscreen, distance), (0, 0))


if __name__ == "__main__":
    unittest.main()
