"""vtkSliceCastVolumeMapper from Python (Debian's python3-vtk9): the import styles, a
pipeline fed by a VTK reader against vtkFixedPointVolumeRayCastMapper in one window, the
GL-free RenderImage, pre-integration against a fine image, setters and getters, PrintSelf,
and a VTK error (not a crash) with no input.

    PYTHONPATH=build/lib/python3/dist-packages:Examples/Python xvfb-run -a /usr/bin/python3 \
        test_mapper.py COLIN27
"""
import math
import sys
import unittest

import numpy
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkVolume,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkRenderingVolume import (vtkFixedPointVolumeRayCastMapper,
                                           vtkVolumeMapper)

from slicecast import vtkSliceCastVolumeMapper

# The example's scene (Examples/Python on PYTHONPATH): the reader, property and camera.
from render_head import face, head_scene, skin_property

COLIN27 = sys.argv.pop(1) if len(sys.argv) > 1 else "/usr/share/mricron/templates/ch2.nii.gz"


def psnr(a, b):
    """PSNR in dB of two byte arrays, values scaled to [0, 1]."""
    mse = numpy.mean(((a.astype(float) - b.astype(float)) / 255.0) ** 2)
    return math.inf if mse == 0 else -10.0 * math.log10(mse)


class Scene:
    """Colin27 through a vtkNIFTIImageReader, in an offscreen window facing the head."""

    def __init__(self, mapper, size=(301, 300)):
        self.reader, self.volume, self.renderer = head_scene(COLIN27, mapper)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*size)
        self.window.AddRenderer(self.renderer)
        face(self.renderer, 30.0, 15.0)

    def render(self):
        """Renders and returns the window's RGB bytes as an array."""
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.Update()
        return vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, :3].copy()


class MapperTest(unittest.TestCase):
    def test_import_styles(self):
        import slicecast
        import slicecast.vtkRenderingSliceCast as wrapped
        import vtk  # the old all-in-one module, as many scripts still use it

        self.assertIs(slicecast.vtkSliceCastVolumeMapper, wrapped.vtkSliceCastVolumeMapper)
        mapper = vtkSliceCastVolumeMapper()
        self.assertIsInstance(mapper, vtkVolumeMapper)
        self.assertIsInstance(mapper, vtk.vtkVolumeMapper)
        self.assertTrue(mapper.IsA("vtkVolumeMapper"))
        # A whole scene from the old module: reader, volume, renderer and window all `vtk.`.
        reader = vtk.vtkNIFTIImageReader()
        reader.SetFileName(COLIN27)
        mapper.SetInputConnection(reader.GetOutputPort())
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(skin_property())
        self.assertEqual(volume.GetMapper().GetClassName(), "vtkSliceCastVolumeMapper")
        renderer = vtk.vtkRenderer()
        renderer.AddVolume(volume)
        window = vtk.vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetSize(96, 96)
        window.AddRenderer(renderer)
        face(renderer, 0.0)
        window.Render()
        self.assertGreater(mapper.GetLastSampleCount(), 0)

    def test_pipeline_matches_fixed_point(self):
        ours = vtkSliceCastVolumeMapper()
        scene = Scene(ours)
        candidate = scene.render()
        theirs = vtkFixedPointVolumeRayCastMapper()
        theirs.SetInputConnection(scene.reader.GetOutputPort())
        scene.volume.SetMapper(theirs)
        reference = scene.render()
        lit = int((reference > 8).sum())
        value = psnr(reference, candidate)
        print(f"\nSliceCast vs fixed point from Python: PSNR {value:.2f} dB over the whole "
              f"window (floor 35), {lit} lit channels")
        self.assertGreater(lit, reference.size // 10)
        self.assertGreaterEqual(value, 35.0)
        self.assertGreater(ours.GetLastSampleCount(), 0)
        # Importing slicecast registered the OpenGL display, which drew SliceCast's frame.
        self.assertIn("ImageDisplay: vtkOpenGLSliceCastImageDisplay\n", str(ours))
        self.assertEqual(ours.GetImageDisplay().GetClassName(), "vtkOpenGLSliceCastImageDisplay")

    def test_render_image_without_a_window(self):
        mapper = vtkSliceCastVolumeMapper()
        scene = Scene(mapper)
        scene.reader.Update()
        image = vtkImageData()
        self.assertTrue(mapper.RenderImage(scene.volume, scene.renderer.GetActiveCamera(),
                                           128, 96, image))
        self.assertEqual(image.GetDimensions(), (128, 96, 1))
        rgba = vtk_to_numpy(image.GetPointData().GetScalars())
        self.assertEqual(rgba.shape, (128 * 96, 4))
        self.assertGreater(int((rgba[:, 3] > 0).sum()), 128 * 96 // 10)

    def test_pre_integration_comes_closer_to_a_fine_image(self):
        """A thin shell of the transfer function (opacity only for scalars near 90), one sample
        per slice: pre-integrated, the segments that cross the shell between two slices show;
        classified at the samples' points, many do not. Both against SampleDistance 0.1."""
        mapper = vtkSliceCastVolumeMapper()
        scene = Scene(mapper)
        scene.reader.Update()
        shell = vtkPiecewiseFunction()
        for value, alpha in ((0, 0.0), (86, 0.0), (90, 0.5), (94, 0.0), (255, 0.0)):
            shell.AddPoint(value, alpha)
        scene.volume.GetProperty().SetScalarOpacity(shell)
        camera = scene.renderer.GetActiveCamera()

        def render(sample_distance, pre_integrate):
            mapper.SetSampleDistance(sample_distance)
            mapper.SetPreIntegration(pre_integrate)
            image = vtkImageData()
            self.assertTrue(mapper.RenderImage(scene.volume, camera, 160, 160, image))
            return vtk_to_numpy(image.GetPointData().GetScalars()).copy()

        fine = render(0.1, 0)
        points, segments = render(0.0, 0), render(0.0, 1)
        self.assertEqual(mapper.GetPreIntegration(), 1)
        plain_db, pre_db = psnr(fine, points), psnr(fine, segments)
        print(f"\nthin shell, one sample per slice: {plain_db:.2f} dB at the samples' points, "
              f"{pre_db:.2f} dB pre-integrated (against SampleDistance 0.1)")
        self.assertGreater(int((fine[:, 3] > 8).sum()), 160 * 160 // 10)
        self.assertGreater(pre_db, plain_db + 3.0)

    def test_setters_and_getters_round_trip(self):
        mapper = vtkSliceCastVolumeMapper()
        values = {
            "LeafSize": 4, "EarlyRayTermination": 0, "TerminationOpacity": 0.9,
            "NumberOfThreads": 3, "FixedPointNearest": 0, "IntermixIntersectingGeometry": 0,
            "MidSlices": 1, "PreIntegration": 1, "ImageSampleDistance": 2.5,
            "AutoAdjustSampleDistances": 0,
            "MinimumImageSampleDistance": 0.75, "MaximumImageSampleDistance": 6.0,
            "InteractiveSampleDistance": 3.0, "FinalColorWindow": 0.8,
            "FinalColorLevel": 0.4, "BlendMode": vtkVolumeMapper.MAXIMUM_INTENSITY_BLEND,
            "Cropping": 1, "CroppingRegionFlags": 0x2AAA,
        }
        for name, value in values.items():
            getattr(mapper, "Set" + name)(value)
        for name, value in values.items():
            with self.subTest(name=name):
                self.assertAlmostEqual(getattr(mapper, "Get" + name)(), value)
        # Clamped as in C++.
        mapper.SetTerminationOpacity(2.0)
        self.assertEqual(mapper.GetTerminationOpacity(), 1.0)
        mapper.SetImageSampleDistance(0.0)
        self.assertAlmostEqual(mapper.GetImageSampleDistance(), 0.1)
        mapper.SetCroppingRegionPlanes(1, 2, 3, 4, 5, 6)
        self.assertEqual(mapper.GetCroppingRegionPlanes(), (1, 2, 3, 4, 5, 6))

    def test_print_self(self):
        mapper = vtkSliceCastVolumeMapper()
        mapper.SetLeafSize(4)
        text = str(mapper)
        self.assertIn("vtkSliceCastVolumeMapper", text)
        for line in ("LeafSize: 4", "EarlyRayTermination: On", "MidSlices: Off", "PreIntegration: Off",
                     "ImageSampleDistance:", "FinalColorWindow:", "LastFrame:"):
            self.assertIn(line, text)

    def test_no_input_is_a_vtk_error(self):
        messages = []
        mapper = vtkSliceCastVolumeMapper()
        mapper.AddObserver("ErrorEvent", lambda caller, event: messages.append(event))
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(skin_property())
        renderer = vtkRenderer()
        renderer.AddVolume(volume)
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetSize(64, 64)
        window.AddRenderer(renderer)
        window.Render()  # nothing to draw, no crash
        image = vtkImageData()
        self.assertFalse(mapper.RenderImage(volume, renderer.GetActiveCamera(), 32, 32, image))
        self.assertTrue(messages, "no ErrorEvent for RenderImage with no input")


if __name__ == "__main__":
    unittest.main(verbosity=2)
