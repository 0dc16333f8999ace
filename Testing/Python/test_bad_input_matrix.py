"""The bad-input matrix: bad and extreme inputs at vtkSliceCastVolumeMapper, one row each, and
what each must give: a VTK error that names the problem, or a correct image (with a warning
where something is ignored or replaced), never a crash, a hang or garbage.

Each row builds its scene from a small sphere volume and changes one thing: the scalar type
and range, the extent, the geometry, the components, NaN and infinite scalars, the property,
clipping and cropping, the blend mode, the camera, the image size, the mapper's settings. It
renders twice, through RenderImage (no window) and in an offscreen window, and checks:

- "error": RenderImage returns false with an ErrorEvent holding the row's text, and the
  window's render gives an ErrorEvent too, or (where the row says "culled") draws nothing
  and says nothing: VTK's renderer does not hand the mapper a volume with no input or with
  bounds that are not finite (the fixed-point mapper is not called either);
- "image": both renders give no error, the image shows something, and no premultiplied
  colour exceeds its opacity (garbage from NaN, overflow or a missed clamp does; several
  independent components excepted, which VTK mixes so); the window draws too; a row
  may also want a warning holding its text, or the image of a reference scene (PSNR);
- "blank": no error, nothing drawn.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        test_bad_input_matrix.py
"""
import math
import sys

import numpy
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import (VTK_CHAR, VTK_DOUBLE, VTK_FLOAT, VTK_INT, VTK_LONG,
                                      VTK_LONG_LONG, VTK_SHORT, VTK_SIGNED_CHAR,
                                      VTK_UNSIGNED_CHAR, VTK_UNSIGNED_INT, VTK_UNSIGNED_LONG,
                                      VTK_UNSIGNED_LONG_LONG, VTK_UNSIGNED_SHORT, vtkCommand)
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

from slicecast import vtkSliceCastVolumeMapper

N = 20  # the sphere's edge in voxels
SIZE = 32  # the images' edge in pixels

# numpy's type for each VTK scalar type, with its range.
TYPES = {
    "char": (VTK_CHAR, numpy.int8),
    "signed char": (VTK_SIGNED_CHAR, numpy.int8),
    "unsigned char": (VTK_UNSIGNED_CHAR, numpy.uint8),
    "short": (VTK_SHORT, numpy.int16),
    "unsigned short": (VTK_UNSIGNED_SHORT, numpy.uint16),
    "int": (VTK_INT, numpy.int32),
    "unsigned int": (VTK_UNSIGNED_INT, numpy.uint32),
    "long": (VTK_LONG, numpy.int64),
    "unsigned long": (VTK_UNSIGNED_LONG, numpy.uint64),
    "long long": (VTK_LONG_LONG, numpy.int64),
    "unsigned long long": (VTK_UNSIGNED_LONG_LONG, numpy.uint64),
    "float": (VTK_FLOAT, numpy.float32),
    "double": (VTK_DOUBLE, numpy.float64),
}


def sphere_values(n=N):
    """A ball of values falling from 100 at its centre to 60 at its edge, 0 around it (z, y, x)."""
    c = 0.5 * (n - 1)
    k, j, i = numpy.mgrid[0:n, 0:n, 0:n]
    r = numpy.sqrt((i - c) ** 2 + (j - c) ** 2 + (k - c) ** 2)
    return numpy.where(r < 0.4 * n, 100.0 - 40.0 * r / (0.4 * n), 0.0)


def image_of(values, vtk_type, components=1, dims=None):
    """vtkImageData of `values` (z, y, x), the same values in each component."""
    image = vtkImageData()
    shape = values.shape
    image.SetDimensions(*(dims or (shape[2], shape[1], shape[0])))
    flat = numpy.ascontiguousarray(numpy.repeat(values.reshape(-1, 1), components, axis=1))
    array = numpy_to_vtk(flat, deep=True, array_type=vtk_type)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    return image


def sphere(type_name="unsigned char", offset=0.0, components=1):
    vtk_type, dtype = TYPES[type_name]
    return image_of((sphere_values() + offset).astype(dtype), vtk_type, components)


def ramp_property(offset=0.0):
    """Opacity from 0 at 50 to 0.8 at 100 (plus `offset`), colour warm to white."""
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(offset + 50.0, 0.0)
    opacity.AddPoint(offset + 100.0, 0.8)
    color = vtkColorTransferFunction()
    color.AddRGBPoint(offset + 50.0, 0.9, 0.4, 0.2)
    color.AddRGBPoint(offset + 100.0, 1.0, 1.0, 1.0)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetInterpolationTypeToLinear()
    return prop


def both(prop, count):
    """Components 1 .. count - 1 classified as component 0 (VTK's defaults for them are a dark
    ramp over 0 to 1024, drawn near black by either mapper)."""
    for k in range(1, count):
        prop.SetScalarOpacity(k, prop.GetScalarOpacity(0))
        prop.SetColor(k, prop.GetRGBTransferFunction(0))


class Scene:
    """A mapper, a volume and an offscreen window, errors and warnings collected."""

    def __init__(self):
        self.errors, self.warnings = [], []
        self.mapper = vtkSliceCastVolumeMapper()
        self.mapper.SetNumberOfThreads(1)
        self.mapper.AddObserver(vtkCommand.ErrorEvent, self.collect)
        self.mapper.AddObserver(vtkCommand.WarningEvent, self.collect)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(ramp_property())
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0.25, 0.5, 0.75)  # so that a black volume shows
        self.renderer.AddVolume(self.volume)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(SIZE, SIZE)
        self.window.AddRenderer(self.renderer)
        self.width = self.height = SIZE
        self.input = sphere()

    def collect(self, caller, event, text=None):
        (self.errors if event == "ErrorEvent" else self.warnings).append(str(text or ""))

    collect.CallDataType = "string0"

    def aim(self, bounds=None, azimuth=30.0, elevation=20.0):
        """The camera at `bounds` (the sphere's unless given) from `azimuth` and `elevation`."""
        bounds = bounds or sphere().GetBounds()
        camera = self.renderer.GetActiveCamera()
        camera.SetPosition(0, -1, 0)
        camera.SetFocalPoint(0, 0, 0)
        camera.SetViewUp(0, 0, 1)
        self.renderer.ResetCamera(bounds)
        camera.Azimuth(azimuth)
        camera.Elevation(elevation)
        camera.OrthogonalizeViewUp()
        self.renderer.ResetCameraClippingRange(bounds)

    def render_image(self):
        """RenderImage: (returned, RGBA array of height x width x 4 or None)."""
        output = vtkImageData()
        ok = self.mapper.RenderImage(self.volume, self.renderer.GetActiveCamera(), self.width,
                                     self.height, output)
        pixels = None
        if ok and output.GetPointData().GetScalars() is not None:
            pixels = vtk_to_numpy(output.GetPointData().GetScalars()).reshape(
                self.height, self.width, 4)
        return ok, pixels

    def render_window(self):
        """Renders the window; returns the number of its pixels that are not the background."""
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.Update()
        pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
        background = numpy.array([64, 128, 191])
        return int((numpy.abs(pixels - background) > 1).any(axis=-1).sum())


def psnr(a, b):
    mse = numpy.mean(((a.astype(float) - b.astype(float)) / 255.0) ** 2)
    return math.inf if mse == 0 else -10.0 * math.log10(mse)


# The rows: (name, set-up, expectation). A set-up changes a fresh Scene; an expectation is
# ("error", text), ("image", warning text or None[, reference set-up, floor dB]) or ("blank",).
ROWS = []


def row(name, expect):
    def register(setup):
        ROWS.append((name, setup, expect))
        return setup
    return register


def add(name, setup, expect):
    ROWS.append((name, setup, expect))


def with_input(image):
    def setup(s):
        s.input = image() if callable(image) else image
    return setup


# 1. Every scalar type: the sphere, the sphere far from zero (precision: it must render as
# the plain sphere does, with the property shifted alike), a constant volume, one slice, an
# empty extent, two components, five.
def far_offset(type_name):
    dtype = TYPES[type_name][1]
    if numpy.issubdtype(dtype, numpy.floating):
        return 1e9 if dtype == numpy.float64 else 1e4
    top = numpy.iinfo(dtype).max
    return float(top - 200) if top < 2 ** 40 else float(2 ** 40)


for name in TYPES:
    add(f"{name}: a sphere", with_input(lambda name=name: sphere(name)), ("image", None))
    offset = far_offset(name)

    def shifted(s, name=name, offset=offset):
        s.input = sphere(name, offset)
        s.volume.SetProperty(ramp_property(offset))
    add(f"{name}: a sphere at {offset:g}", shifted, ("image", None, None, 40.0))
    add(f"{name}: a constant volume",
        with_input(lambda name=name: image_of(numpy.full((N, N, N), 80, TYPES[name][1]),
                                              TYPES[name][0])),
        ("image", None))
    add(f"{name}: one slice thick",
        with_input(lambda name=name: image_of(sphere_values()[N // 2:N // 2 + 1].astype(
            TYPES[name][1]), TYPES[name][0])),
        ("error", "at least 2 voxels"))

    def empty(s, name=name):
        image = vtkImageData()
        image.SetExtent(0, -1, 0, -1, 0, -1)
        image.AllocateScalars(TYPES[name][0], 1)
        s.input = image
    add(f"{name}: an empty extent", empty, ("error", "extent is empty"))
    def two(s, name=name):
        s.input = sphere(name, components=2)
        both(s.volume.GetProperty(), 2)
    add(f"{name}: two independent components", two, ("image", None))
    add(f"{name}: five components", with_input(lambda name=name: sphere(name, components=5)),
        ("error", "1 to 4 components"))


# 2. Non-finite floating-point scalars, in every blend mode.
BLENDS = {"composite": 0, "maximum": 1, "minimum": 2, "average": 3, "additive": 4}


def non_finite(type_name, value, where="corner"):
    def make():
        values = sphere_values().astype(TYPES[type_name][1])
        if where == "corner":
            values[:3, :3, :3] = value
        elif where == "centre":
            values[N // 2, N // 2, N // 2] = value
        else:
            values[:] = value
        return image_of(values, TYPES[type_name][0])
    return make


for name in ("float", "double"):
    for value, text in ((math.nan, "NaN"), (math.inf, "infinite"), (-math.inf, "infinite")):
        for blend, mode in BLENDS.items():
            def setup(s, name=name, value=value, mode=mode):
                s.input = non_finite(name, value)()
                s.mapper.SetBlendMode(mode)
            # The minimum of the sphere is its empty background: nothing to show, but for the
            # rays that meet only the corner, whose +Inf shows as the largest finite value.
            add(f"{name}: {value} in a corner, {blend}", setup,
                ("blank", text) if blend == "minimum" and value != math.inf else ("image", text))
    add(f"{name}: +inf at the centre", with_input(non_finite(name, math.inf, "centre")),
        ("image", "infinite"))
    # Nothing finite to show: a warning, and nothing drawn.
    add(f"{name}: every voxel NaN", with_input(non_finite(name, math.nan, "all")),
        ("blank", "NaN"))
    add(f"{name}: every voxel +inf", with_input(non_finite(name, math.inf, "all")),
        ("blank", "infinite"))


# 3. The data's geometry and arrays.
def geometry(**changes):
    def setup(s):
        image = sphere()
        if "spacing" in changes:
            image.SetSpacing(*changes["spacing"])
        if "origin" in changes:
            image.SetOrigin(*changes["origin"])
        if "direction" in changes:
            image.SetDirectionMatrix(*changes["direction"])
        s.input = image
        bounds = image.GetBounds()
        if all(math.isfinite(b) for b in bounds) and bounds[1] > bounds[0]:
            s.aim(bounds)
    return setup


nan, inf = math.nan, math.inf
for axis in range(3):
    for bad in (0.0, nan, inf):
        spacing = [1.0, 1.0, 1.0]
        spacing[axis] = bad
        # Zero spacing keeps the bounds finite, so the window's render reaches the mapper.
        add(f"spacing {spacing}", geometry(spacing=spacing),
            ("error", "spacing", "error" if bad == 0.0 else "culled"))
add("negative spacing", geometry(spacing=(1.0, -1.0, 1.0)), ("image", None))
# SampleDistance is in world units: 1 is a million slices of this volume, so each ray takes
# one sample, on slice 0, the empty background (as the fixed-point mapper steps over it);
# with the distance locked to the spacing, and the opacity's unit distance alike, it shows.
add("tiny spacing 1e-6", geometry(spacing=(1e-6, 1e-6, 1e-6)), ("blank",))


@row("tiny spacing 1e-6, sample distance locked to it", ("image", None))
def tiny_locked(s):
    geometry(spacing=(1e-6, 1e-6, 1e-6))(s)
    s.mapper.LockSampleDistanceToInputSpacingOn()
    s.volume.GetProperty().SetScalarOpacityUnitDistance(1e-6)



add("huge spacing 1e6", geometry(spacing=(1e6, 1e6, 1e6)), ("image", None))
add("anisotropic spacing 1, 1, 5", geometry(spacing=(1.0, 1.0, 5.0)), ("image", None))
add("NaN origin", geometry(origin=(nan, 0.0, 0.0)), ("error", "origin", "culled"))
add("origin 1e12", geometry(origin=(1e12, 1e12, 1e12)), ("image", None))
add("singular direction", geometry(direction=(1, 0, 0, 1, 0, 0, 0, 0, 1)), ("error", "direction"))
add("rotated direction", geometry(direction=(0, -1, 0, 1, 0, 0, 0, 0, 1)), ("image", None))


@row("no input", ("error", "No input", "culled"))
def no_input(s):
    s.input = None


@row("no scalars", ("error", "no scalars"))
def no_scalars(s):
    image = vtkImageData()
    image.SetDimensions(N, N, N)
    s.input = image


@row("an array shorter than the extent", ("error", "too short"))
def short_array(s):
    image = sphere()
    image.SetDimensions(N, N, N + 5)
    s.input = image


@row("cell scalars", ("image", None))
def cell_scalars(s):
    image = vtkImageData()
    image.SetDimensions(N + 1, N + 1, N + 1)
    image.GetCellData().SetScalars(sphere().GetPointData().GetScalars())
    s.input = image


@row("cell scalars one cell thick", ("error", "at least 2 cells"))
def thin_cells(s):
    image = vtkImageData()
    image.SetDimensions(N + 1, N + 1, 2)
    image.GetCellData().SetScalars(image_of(numpy.full((1, N, N), 90, numpy.uint8),
                                            VTK_UNSIGNED_CHAR).GetPointData().GetScalars())
    s.input = image


@row("two voxels thick", ("image", None))
def two_thick(s):
    s.input = image_of(numpy.full((2, N, N), 90, numpy.uint8), VTK_UNSIGNED_CHAR)


@row("a 2x2x2 volume", ("image", None))
def tiny(s):
    s.input = image_of(numpy.full((2, 2, 2), 90, numpy.uint8), VTK_UNSIGNED_CHAR)


@row("a 1000x2x2 needle", ("image", None))
def needle(s):
    s.input = image_of(numpy.full((2, 2, 1000), 90, numpy.uint8), VTK_UNSIGNED_CHAR)


# 4. Components.
for count in (2, 3, 4):
    def dependent(s, count=count):
        s.input = sphere(components=count)
        s.volume.GetProperty().IndependentComponentsOff()
    add(f"{count} dependent components", dependent,
        ("image", None) if count in (2, 4) else ("error", "Dependent components"))
@row("4 independent components", ("image", None))
def four(s):
    s.input = sphere(components=4)
    both(s.volume.GetProperty(), 4)


@row("4 dependent components of float (RGBA wants unsigned char)", ("error", "unsigned char"))
def rgba_float(s):
    s.input = sphere("float", components=4)
    s.volume.GetProperty().IndependentComponentsOff()


# 5. The property.
@row("colours outside [0, 1]", ("image", None))
def bright(s):
    color = s.volume.GetProperty().GetRGBTransferFunction()
    color.RemoveAllPoints()
    color.AddRGBPoint(50.0, -0.5, 0.2, 1.8)
    color.AddRGBPoint(100.0, 2.5, 1.5, -1.0)


@row("opacity above 1", ("image", None))
def opaque(s):
    s.volume.GetProperty().GetScalarOpacity().AddPoint(100.0, 5.0)


@row("negative opacity", ("blank",))
def negative(s):
    opacity = s.volume.GetProperty().GetScalarOpacity()
    opacity.RemoveAllPoints()
    opacity.AddPoint(0.0, -1.0)
    opacity.AddPoint(100.0, -1.0)


@row("an empty opacity function", ("blank",))
def no_opacity(s):
    s.volume.GetProperty().GetScalarOpacity().RemoveAllPoints()


@row("an empty colour function", ("image", None))
def no_colour(s):
    s.volume.GetProperty().GetRGBTransferFunction().RemoveAllPoints()


@row("shaded, gradient opacity", ("image", None))
def shaded(s):
    prop = s.volume.GetProperty()
    prop.ShadeOn()
    gradient = vtkPiecewiseFunction()
    gradient.AddPoint(0.0, 0.2)
    gradient.AddPoint(20.0, 1.0)
    prop.SetGradientOpacity(gradient)


@row("shaded, NaN in a corner", ("image", "NaN"))
def shaded_nan(s):
    s.input = non_finite("float", math.nan)()
    s.volume.GetProperty().ShadeOn()


@row("scalar opacity unit distance 0", ("error", "unit distance"))
def unit_zero(s):
    s.volume.GetProperty().SetScalarOpacityUnitDistance(0.0)


@row("nearest interpolation", ("image", None))
def nearest(s):
    s.volume.GetProperty().SetInterpolationTypeToNearest()


# 6. Blend modes.
for blend, mode in BLENDS.items():
    def blended(s, mode=mode):
        s.mapper.SetBlendMode(mode)
    add(f"{blend} blend", blended, ("blank",) if blend == "minimum" else ("image", None))


@row("isosurface blend", ("error", "not supported"))
def iso(s):
    s.mapper.SetBlendModeToIsoSurface()


@row("average with a NaN AverageIPScalarRange", ("error", "AverageIPScalarRange"))
def average_nan(s):
    s.mapper.SetBlendModeToAverageIntensity()
    s.mapper.SetAverageIPScalarRange(math.nan, 100.0)


# Taken in either order (the mapper sorts the two ends).
@row("average with an inverted AverageIPScalarRange", ("image", None))
def average_inverted(s):
    s.mapper.SetBlendModeToAverageIntensity()
    s.mapper.SetAverageIPScalarRange(100.0, 0.0)


# 7. Clipping and cropping.
def planes(*specs):
    def setup(s):
        for normal, origin in specs:
            plane = vtkPlane()
            plane.SetNormal(*normal)
            plane.SetOrigin(*origin)
            s.mapper.AddClippingPlane(plane)
    return setup


middle = (N / 2.0,) * 3
add("a clipping plane with a zero normal", planes(((0, 0, 0), middle)), ("image", "is ignored"))
add("a clipping plane with a NaN normal", planes(((nan, 1, 0), middle)), ("image", "is ignored"))
add("a clipping plane with a NaN origin", planes(((1, 0, 0), (nan, 0, 0))), ("image", "is ignored"))
add("a clipping plane through the middle", planes(((1, 0, 0), middle)), ("image", None))
add("a clipping plane that keeps nothing", planes(((1, 0, 0), (1e6, 0, 0))), ("blank",))
add("seven clipping planes", planes(*[((1, 1, 1), (-1e3, -1e3, -1e3))] * 7),
    ("image", "first 6"))
add("two opposite clipping planes", planes(((1, 0, 0), middle), ((-1, 0, 0), middle)),
    ("blank",))


def cropping(bounds, flags=0x0002000):
    def setup(s):
        s.mapper.CroppingOn()
        s.mapper.SetCroppingRegionPlanes(*bounds)
        s.mapper.SetCroppingRegionFlags(flags)
    return setup


add("cropping to the centre", cropping((5, 15, 5, 15, 5, 15)), ("image", None))
add("cropping planes inverted", cropping((15, 5, 15, 5, 15, 5)), ("image", None))
add("cropping planes NaN", cropping((nan, 15, 5, 15, 5, 15)), ("image", None))
add("cropping planes outside the volume", cropping((-100, 200, -100, 200, -100, 200)),
    ("image", None))
add("cropping with no region drawn", cropping((5, 15, 5, 15, 5, 15), 0), ("blank",))
add("cropping with every region drawn", cropping((5, 15, 5, 15, 5, 15), 0x7ffffff),
    ("image", None))


# 8. The camera and the image.
def camera(**changes):
    def setup(s):
        c = s.renderer.GetActiveCamera()
        if "position" in changes:
            c.SetPosition(*changes["position"])
        if "focal" in changes:
            c.SetFocalPoint(*changes["focal"])
        if "up" in changes:
            c.SetViewUp(*changes["up"])
        if "angle" in changes:
            c.SetViewAngle(changes["angle"])
        if "parallel" in changes:
            c.SetParallelProjection(1)
            c.SetParallelScale(changes["parallel"])
        if "clip" in changes:
            c.SetClippingRange(*changes["clip"])
    return setup


add("parallel projection", camera(parallel=12.0), ("image", None))
add("the camera inside the volume", camera(position=middle, focal=(N / 2.0, N, N / 2.0),
                                           up=(0, 0, 1), angle=80.0, clip=(0.1, 100.0)),
    ("image", None))
add("the camera behind the volume, looking away",
    camera(position=(N / 2.0, -50.0, N / 2.0), focal=(N / 2.0, -100.0, N / 2.0),
           up=(0, 0, 1), clip=(0.1, 1000.0)),
    ("blank",))
# The sphere then covers far less than a pixel: no ray meets it.
add("a view angle of 179 degrees", camera(angle=179.0), ("blank",))
add("a view angle of 0.01 degrees", camera(angle=0.01), ("image", None))
add("a parallel scale of 1e-6", camera(parallel=1e-6), ("image", None))
add("a parallel scale of 1e6", camera(parallel=1e6), ("blank",))
add("the view up along the view direction", camera(up=(0, 1, 0), position=(N / 2.0, -50.0, N / 2.0),
                                                   focal=middle),
    ("error", "degenerate view"))
add("the position at the focal point", camera(position=middle, focal=middle),
    ("error", "degenerate view"))
add("a clipping range in front of the volume", camera(clip=(0.1, 1.0)), ("blank",))


def size(width, height):
    def setup(s):
        s.width, s.height = width, height
        s.window.SetSize(max(width, 1), max(height, 1))
    return setup


add("a 1x1 image", size(1, 1), ("image", None))
add("a 1x500 image", size(1, 500), ("image", None))
# The view angle is vertical: the one row spans 30 degrees and the sphere less than a pixel
# across.
add("a 500x1 image", size(500, 1), ("blank",))
# The window is 1x10 pixels then, and draws.
add("a 0x10 image", size(0, 10), ("error", "1x1", "image"))
add("a -5x10 image", size(-5, 10), ("error", "1x1", "image"))


@row("a zero-sized viewport", ("image", None))
def zero_viewport(s):
    # RenderImage does not use the viewport; the window must draw nothing and say nothing.
    s.renderer.SetViewport(0.25, 0.25, 0.25, 0.25)


# 9. The mapper's settings.
def setting(name, *values):
    def setup(s):
        getattr(s.mapper, name)(*values)
    return setup


for distance in (0.0, -1.0, 0.01, 0.3, 3.0, 1e6, nan, inf):
    # A million: one sample every million slices, only on slice 0, the empty background.
    add(f"SampleDistance {distance}", setting("SetSampleDistance", distance),
        ("blank",) if distance == 1e6 else ("image", None))
for distance in (0.1, 1e6):
    add(f"ImageSampleDistance {distance}", setting("SetImageSampleDistance", distance),
        ("image", None))
for threads in (0, 1, 7, 64):
    add(f"{threads} threads", setting("SetNumberOfThreads", threads), ("image", None))
for leaf in (2, 4, 8, 3, 100):
    add(f"leaf size {leaf}", setting("SetLeafSize", leaf),
        ("image", None) if leaf in (2, 4, 8) else ("error", "leaf size"))
add("early termination off", setting("SetEarlyRayTermination", 0), ("image", None))
add("termination opacity 0", setting("SetTerminationOpacity", 0.0), ("image", None))
add("MidSlices on", setting("SetMidSlices", 1), ("image", None))
add("LockSampleDistanceToInputSpacing on", setting("SetLockSampleDistanceToInputSpacing", 1),
    ("image", None))


def run_row(name, setup, expect):
    """Runs one row; returns a list of what went wrong (empty when it holds)."""
    s = Scene()
    s.aim()
    setup(s)
    if s.input is not None:
        s.mapper.SetInputData(s.input)
    problems = []
    ok, pixels = s.render_image()
    errors, warnings = list(s.errors), list(s.warnings)
    s.errors.clear()
    s.warnings.clear()
    window_lit = s.render_window()
    window_errors = list(s.errors)
    kind = expect[0]
    if kind == "error":
        text = expect[1]
        window = expect[2] if len(expect) > 2 else "error"
        if ok:
            problems.append("RenderImage succeeded")
        if not any(text in e for e in errors):
            problems.append(f"no error with {text!r} from RenderImage: {errors}")
        if window == "error" and not any(text in e for e in window_errors):
            problems.append(f"no error with {text!r} from the window: {window_errors}")
        if window == "culled" and (window_errors or window_lit):
            problems.append(f"the window drew {window_lit} pixels, errors {window_errors}")
        if window == "image" and (window_errors or not window_lit):
            problems.append(f"the window drew {window_lit} pixels, errors {window_errors}")
        return problems
    for label, found in (("RenderImage", errors), ("window", window_errors)):
        if found:
            problems.append(f"{label} errors: {found}")
    if not ok or pixels is None:
        return problems + ["RenderImage failed"]
    rgb, alpha = pixels[..., :3].astype(int), pixels[..., 3].astype(int)
    # Several independent components mix as the fixed-point mapper mixes them: colours added,
    # opacity the opacity-weighted mean, so that colour may exceed opacity there.
    if "independent components" not in name and (rgb > alpha[..., None]).any():
        problems.append(f"{int((rgb > alpha[..., None]).any(axis=-1).sum())} pixels have colour "
                        "above opacity")
    lit = int((pixels > 0).any(axis=-1).sum())
    warning = expect[1] if len(expect) > 1 else None
    if warning and not any(warning in w for w in warnings):
        problems.append(f"no warning with {warning!r}: {warnings}")
    if kind == "blank":
        if lit or window_lit:
            problems.append(f"{lit} pixels drawn ({window_lit} in the window), none expected")
        return problems
    if lit == 0:
        problems.append("nothing drawn")
    # The window draws the same scene: something too, unless its viewport is empty.
    if window_lit == 0 and s.renderer.GetViewport()[2] > s.renderer.GetViewport()[0]:
        problems.append("nothing drawn in the window")
    if len(expect) > 3:
        # The reference: the plain sphere, in the same view and property (unshifted).
        reference = Scene()
        reference.aim()
        reference.mapper.SetInputData(sphere())
        _, expected = reference.render_image()
        db = psnr(pixels, expected)
        if db < expect[3]:
            problems.append(f"{db:.1f} dB against the plain sphere, under {expect[3]}")
    return problems


def main():
    failures = 0
    for name, setup, expect in ROWS:
        problems = run_row(name, setup, expect)
        what = expect[0] + (f" {expect[1]!r}" if len(expect) > 1 and expect[1] else "")
        print(f"{'ok  ' if not problems else 'FAIL'} {name}: {what}"
              + ("" if not problems else "\n       " + "\n       ".join(problems)))
        failures += bool(problems)
    print(f"{len(ROWS)} rows, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
