// Renders one scene with two mappers in the same window and compares the images.
#ifndef SliceCast_MapperComparison_h
#define SliceCast_MapperComparison_h

#include "vtkSliceCastVolumeMapper.h"

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <string>
#include <vector>

class vtkRenderer;
class vtkVolumeMapper;

namespace slicecast
{
namespace testing
{

struct MapperComparison
{
  std::vector<unsigned char> Reference, Candidate; // RGB, rows bottom to top
  int Width = 0, Height = 0;
  /// PSNR off a 2.5-pixel band around the silhouette of the volume's bounding box, which
  /// vtkFixedPointVolumeRayCastMapper leaves unrendered (its ComputeRowBounds trims each
  /// row's span by one to two pixels there), and over the whole window.
  double PSNR = 0.0, WholePSNR = 0.0;
  long LitChannels = 0; // channels of the reference above 8
};

/// The volume named by argv[1] (the tests take the data set's path as their first
/// argument); prints the usage or the reader's error and returns nullptr when it cannot.
vtkSmartPointer<vtkImageData> ReadVolumeArgument(int argc, char* argv[], const char* usage);

/// The head of argv[1] in a vtkVolume with a vtkSliceCastVolumeMapper and the MRI skin
/// preset, as most glue tests start; empty (Data null) when ReadVolumeArgument fails.
struct HeadScene
{
  vtkSmartPointer<vtkImageData> Data;
  vtkSmartPointer<vtkSliceCastVolumeMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
};
HeadScene MakeHeadScene(int argc, char* argv[]);

/// Renders `volume` in `window` with `reference` and then with `candidate` (both given the
/// volume's input already) and compares the two images. Against the fixed-point mapper,
/// SliceCast's image (drawn texel on pixel) is first resampled as the display helper shows
/// the fixed-point mapper's (AsDisplayed, over the rectangle its rays covered), so that the
/// renderers, not the displays, are compared.
MapperComparison CompareMappers(vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume,
  vtkVolumeMapper* reference, vtkVolumeMapper* candidate);

/// The feature tests' scene: the head (MakeHeadScene) and vtkFixedPointVolumeRayCastMapper
/// on the same data, in an offscreen 300 x 280 window; Head.Data null when
/// ReadVolumeArgument fails.
struct HeadComparison
{
  HeadScene Head;
  vtkSmartPointer<vtkVolumeMapper> FixedPoint;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;

  /// Points the renderer's camera at the head (SetupCamera).
  void View(double azimuth, double elevation, bool parallel) const;
  /// CompareMappers with the fixed-point mapper as the reference and SliceCast's as the
  /// candidate.
  MapperComparison Compare() const;
};
HeadComparison MakeHeadComparison(int argc, char* argv[]);

/// The verdict of a feature test (clipping, cropping, intermixed geometry): `with` compares
/// the feature's image with the fixed-point mapper's, which must reach 33 dB off the box
/// silhouette with more than width * height / litDivisor lit channels; `without` is the same
/// scene with the feature off, whose SliceCast image must differ (below 40 dB), so that the
/// feature shows. Prints one line naming `what` and `offName`; true when it passed.
bool FeatureShowsAndMatches(const std::string& what, const MapperComparison& with,
  const MapperComparison& without, const char* offName, long litDivisor);

} // namespace testing
} // namespace slicecast

#endif
