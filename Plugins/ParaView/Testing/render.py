"""Renders one scene with the SliceCast plugin in ParaView and saves it as a PNG.

Run by pvbatch (under mpiexec for several ranks), or by python3 with ParaView's Python on
PYTHONPATH as the client of a pvserver (--connect):

  mpiexec -n 2 pvbatch --force-offscreen-rendering render.py --plugin SliceCast.so \
      --data colin27.vti --scene mri --out colin27.png

Scenes (each with its own transfer functions, fixed, not rescaled to the data):
  mri    T1 MRI: the skin of the head (Colin27)
  ct     CT in Hounsfield units: bone under translucent skin (the InVesalius head)
  ranks  each point coloured by the rank that holds it (ParaView's Process Ids filter): rank 0
         red, 1 green, 2 blue, dense enough that the nearest piece covers those behind it

--representation 'Volume' draws with ParaView's own volume mapper instead (for the bench,
with --render-mode 'Ray Cast Only': its CPU ray caster). --frames N renders N more frames
after the first, turning the camera a degree each, and prints their median time.
"""

import argparse
import statistics
import sys
import time

from paraview.simple import (
    Connect,
    GetActiveCamera,
    GetColorTransferFunction,
    GetOpacityTransferFunction,
    LoadPlugin,
    ProcessIdScalars,
    Render,
    SaveScreenshot,
    Show,
    Wavelet,
    XMLImageDataReader,
    ColorBy,
    CreateView,
)

SCENES = {
    # (colour points: value r g b ..., opacity points: value alpha ...)
    "mri": (
        [0, 0, 0, 0, 40, 0.55, 0.3, 0.2, 80, 0.9, 0.65, 0.5, 140, 1, 0.9, 0.8, 255, 1, 1, 1],
        [0, 0, 35, 0, 60, 0.12, 110, 0.35, 255, 0.6],
    ),
    "ct": (
        [-1024, 0, 0, 0, -500, 0.7, 0.45, 0.35, 100, 0.9, 0.65, 0.5, 300, 0.9, 0.85, 0.75,
         3071, 1, 1, 1],
        [-1024, 0, -600, 0, -400, 0.04, 100, 0.04, 250, 0, 300, 0, 700, 0.8, 3071, 0.95],
    ),
    "ranks": (
        [0, 1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1],
        [0, 0.5, 2, 0.5],
    ),
}


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--plugin", required=True, help="the plugin's SliceCast.so")
    parser.add_argument("--out", required=True, help="the PNG to write")
    parser.add_argument("--data", help="a .vti file (else ParaView's Wavelet source)")
    parser.add_argument("--wavelet", type=int, default=64, help="the Wavelet's size")
    parser.add_argument("--scene", choices=sorted(SCENES), default="mri")
    parser.add_argument("--representation", default="SliceCast Volume")
    parser.add_argument("--render-mode", help="the Volume representation's VolumeRenderingMode")
    parser.add_argument("--shade", action="store_true")
    parser.add_argument("--blend", default="Composite",
                        help="ParaView's BlendMode: Composite, Maximum Intensity, ...")
    parser.add_argument("--crop", action="store_true",
                        help="crop to the lower half along x and y")
    parser.add_argument("--azimuth", type=float, default=30.0)
    parser.add_argument("--elevation", type=float, default=20.0)
    parser.add_argument("--view-axis", choices=["x", "y", "z", "-x", "-y", "-z"],
                        help="look along this axis instead (from its positive side for x, y, z)")
    parser.add_argument("--parallel", action="store_true", help="a parallel projection")
    parser.add_argument("--threads", type=int, default=1, help="SliceCast threads per rank")
    parser.add_argument("--size", type=int, default=300)
    parser.add_argument("--frames", type=int, default=0)
    parser.add_argument("--connect", help="HOST:PORT of a pvserver")
    return parser.parse_args(argv)


def place_camera(view, bounds, options):
    centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    camera = GetActiveCamera()
    camera.SetFocalPoint(*centre)
    if options.view_axis:
        axis = "xyz".index(options.view_axis[-1])
        sign = -1.0 if options.view_axis.startswith("-") else 1.0
        position = list(centre)
        position[axis] += sign
        camera.SetPosition(*position)
        camera.SetViewUp(*([0, 0, 1] if axis != 2 else [0, 1, 0]))
    else:
        camera.SetPosition(centre[0], centre[1] - 1.0, centre[2])
        camera.SetViewUp(0, 0, 1)
        camera.Azimuth(options.azimuth)
        camera.Elevation(options.elevation)
        camera.OrthogonalizeViewUp()
    view.CameraParallelProjection = 1 if options.parallel else 0
    view.ResetCamera(False)


def main(argv):
    options = parse_arguments(argv)
    if options.connect:
        host, port = options.connect.rsplit(":", 1)
        Connect(host, int(port))
    # On the server too, where the representation is made.
    LoadPlugin(options.plugin, remote=bool(options.connect), ns=globals())
    if options.connect:
        LoadPlugin(options.plugin, remote=False, ns=globals())

    if options.data:
        source = XMLImageDataReader(FileName=[options.data])
        source.UpdatePipelineInformation()
        array = source.PointArrayStatus[0]
    else:
        size = options.wavelet
        source = Wavelet(WholeExtent=[0, size - 1, 0, size - 1, 0, size - 1])
        array = "RTData"
    if options.scene == "ranks":
        source = ProcessIdScalars(Input=source)
        array = "ProcessId"
    source.UpdatePipeline()
    bounds = source.GetDataInformation().GetBounds()

    view = CreateView("RenderView")
    view.ViewSize = [options.size, options.size]
    view.OrientationAxesVisibility = 0
    # ParaView 5.11 smooths edges with FXAA by default, on the composited image in one rank and
    # not over IceT: off, so that images of any rank count can be compared.
    view.UseFXAA = 0
    view.Background = [0.1, 0.1, 0.15]
    # ParaView 5.11 paints the background from its palette unless told otherwise.
    if "UseColorPaletteForBackground" in view.ListProperties():
        view.UseColorPaletteForBackground = 0

    display = Show(source, view)
    ColorBy(display, ("POINTS", array))
    display.SetRepresentationType(options.representation)
    colours, opacities = SCENES[options.scene]
    lut = GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = colours
    pwf = GetOpacityTransferFunction(array)
    pwf.Points = [x for value, alpha in zip(opacities[::2], opacities[1::2])
                  for x in (value, alpha, 0.5, 0.0)]
    display.LookupTable = lut
    display.ScalarOpacityFunction = pwf
    # Not ParaView's default, which it derives from the data's size.
    display.ScalarOpacityUnitDistance = 1.0
    display.Shade = 1 if options.shade else 0
    display.BlendMode = options.blend
    if options.shade:
        display.Ambient, display.Diffuse, display.Specular = 0.2, 0.7, 0.2
    if options.crop:
        # ParaView puts the planes at CroppingOrigin + bounds * CroppingScale: these keep the
        # lower half along x and y, all of z.
        keep = [0.5, 0.5, 1.0]
        display.CroppingScale = keep
        display.CroppingOrigin = [bounds[2 * i] * (1 - keep[i]) for i in range(3)]
        display.UseCropping = 1
    if options.representation == "SliceCast Volume":
        display.SliceCastThreads = options.threads
    elif options.render_mode:
        display.VolumeRenderingMode = options.render_mode

    place_camera(view, bounds, options)
    Render(view)
    times = []
    camera = GetActiveCamera()
    for _ in range(options.frames):
        camera.Azimuth(1.0)
        start = time.perf_counter()
        Render(view)
        times.append(time.perf_counter() - start)
    if times:
        print("render.py: %d frames, median %.1f ms per frame"
              % (len(times), 1000 * statistics.median(times)))
        camera.Azimuth(-float(options.frames))
        Render(view)
    SaveScreenshot(options.out, view, ImageResolution=[options.size, options.size],
                   TransparentBackground=0)
    print("render.py: wrote %s" % options.out)


if __name__ == "__main__":
    main(sys.argv[1:])
