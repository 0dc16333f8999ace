// What the tool, the image tests and the benchmarks share: transfer-function presets,
// mappers by name, cameras by azimuth and elevation, and rendering a scene to pixels.
#ifndef SliceCast_SceneSetup_h
#define SliceCast_SceneSetup_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>
#include <vtkVolumeMapper.h>
#include <vtkVolumeProperty.h>

#include <array>
#include <string>
#include <vector>

class vtkFixedPointVolumeRayCastMapper;
class vtkRenderer;
class vtkRenderWindow;
class vtkVolume;

namespace slicecast
{

/// Transfer-function presets, in the data's own units: MRI T1 intensities (0-255) for the
/// skin preset, Hounsfield units for the CT ones, the phantom's units (MakePhantom) for the
/// phantom ones.
enum class Preset
{
  MRISkin,
  CTSkin,
  CTBone,
  CTBoneSkin,  // opaque bone under translucent skin (the paper's BONESKIN)
  PhantomBone, // the Visible-Human-sized phantom's bone (VHBONE)
  PhantomSkin, // the phantom's skin (VHSKIN)
  // What slice sampling aliases (the quality cases of the benchmark):
  MRISteep,      // T1 MRI: a ramp over 2 % of the range, from nothing to nearly opaque
  CTBoneSteep,   // Hounsfield units: bone by a ramp over 2 % of the range
  Plates,        // MakePlates: its one-voxel plates and shells, translucent
  PlatesGradient // the same, shaded, with gradient opacity (edges only)
};
bool ParsePreset(const std::string& name, Preset& preset);
const char* PresetName(Preset preset);
/// The preset a volume most likely wants: CT skin for signed data reaching below -500
/// (Hounsfield units), MRI skin otherwise.
Preset DefaultPreset(vtkImageData* image);

/// A property for `preset`, with linear or nearest interpolation; unshaded but for
/// PlatesGradient.
vtkSmartPointer<vtkVolumeProperty> MakeProperty(Preset preset, bool linear);

enum class MapperKind
{
  SliceCast,
  FixedPoint
};
bool ParseMapper(const std::string& name, MapperKind& kind);
const char* MapperName(MapperKind kind);
/// vtkSliceCastVolumeMapper, or vtkFixedPointVolumeRayCastMapper with SampleDistance 1
/// and AutoAdjustSampleDistances off, as the comparisons need.
vtkSmartPointer<vtkVolumeMapper> MakeMapper(MapperKind kind);

/// The camera: reset to frame the volume (from +y, looking along -y at the face of a head in RAS
/// order, z up), then turned by azimuth and elevation in degrees, parallel or perspective, zoomed
/// by `zoom`.
void SetupCamera(vtkRenderer* renderer, vtkVolume* volume, double azimuth, double elevation,
  bool parallel, double zoom = 1.0);

/// A deterministic CT-like phantom of the Visible Human's size, 587 x 341 x 1878 unsigned
/// short at 1 mm (or that size divided by `shrink`): a body of nested ellipsoids (skin,
/// fat, soft tissue) along z, a skull, a spine, ribs and two leg bones, with noise. Values:
/// air 0, skin about 950, tissue about 1050, bone 1500 to 2300.
vtkSmartPointer<vtkImageData> MakePhantom(int shrink = 1);

/// One-voxel-thick structures, 128^3 unsigned char at 1 mm: a plate perpendicular to z, an
/// oblique plate (normal (1, 1, 1)), a plate perpendicular to x, and a spherical shell of
/// radius 30, all of value 200 on 0, with their edges blurred over a voxel (trilinear
/// footprints of ideal planes). What samples taken only on slices miss or alias.
vtkSmartPointer<vtkImageData> MakePlates();

/// A render window of the given size (offscreen when asked) with one renderer, black
/// background, holding `volume` (none when it is null).
vtkSmartPointer<vtkRenderWindow> MakeWindow(
  vtkVolume* volume, int width, int height, bool offscreen);

/// Reads the window's colour buffer: RGB bytes, rows bottom to top.
std::vector<unsigned char> ReadPixels(vtkRenderWindow* window);

/// The fixed-point mapper's last ray-cast image, texel on pixel over a black background of
/// width x height: RGB bytes, rows bottom to top, each channel its 15-bit fixed-point value
/// scaled as VTK's display helper scales it (PixelScale 2, premultiplied). This is the image
/// its rays computed; the window shows it resampled (AsDisplayed: squeezed by one texel and
/// filtered). Empty when the ray image does not cover the window pixel for pixel (an
/// ImageSampleDistance other than 1). The rectangle its rays cover, where given
/// (FixedPointRayRegion).
std::vector<unsigned char> FixedPointRayImage(vtkFixedPointVolumeRayCastMapper* mapper, int width,
  int height, std::array<int, 4>* region = nullptr);
/// The rectangle the fixed-point mapper's last rays covered in a window of width x height: x, y,
/// width, height in pixels (AsDisplayed's region); false, and `region` as it was, when its ray
/// image does not cover the window pixel for pixel.
bool FixedPointRayRegion(
  vtkFixedPointVolumeRayCastMapper* mapper, int width, int height, std::array<int, 4>& region);

} // namespace slicecast

#endif
