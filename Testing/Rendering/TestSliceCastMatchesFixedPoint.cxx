// Renders one data set from several views with vtkSliceCastVolumeMapper and with
// vtkFixedPointVolumeRayCastMapper (SampleDistance 1, AutoAdjustSampleDistances off) in
// the same window, and requires the PSNR between them to reach a floor.
//
// The fixed-point mapper leaves the outermost pixels of the volume's projected bounding box
// unrendered (its ComputeRowBounds trims each row's span by one to two pixels at the box's
// silhouette), which shows wherever the data reach the volume's boundary, as at Colin27's
// neck cut. The floor therefore applies to the PSNR outside a band of 2.5 pixels around the
// silhouette of the bounding box; the PSNR over the whole image is printed beside it.
//
// Usage: TestSliceCastMatchesFixedPoint DATA PRESET WIDTH HEIGHT linear|nearest MIN_PSNR
//        VIEW... [--mid-slices] [--save DIR]
// where each VIEW is azimuth,elevation,p|o (perspective or orthographic); --mid-slices turns
// on vtkSliceCastVolumeMapper's MidSlices.
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc < 8)
  {
    std::fprintf(stderr,
      "usage: %s DATA PRESET WIDTH HEIGHT linear|nearest MIN_PSNR VIEW... [--save DIR]\n", argv[0]);
    return 2;
  }
  const std::string path = argv[1];
  slicecast::Preset preset;
  if (!slicecast::ParsePreset(argv[2], preset))
  {
    std::fprintf(stderr, "unknown preset %s\n", argv[2]);
    return 2;
  }
  const int width = std::atoi(argv[3]), height = std::atoi(argv[4]);
  const bool linear = std::string(argv[5]) == "linear";
  const double minPSNR = std::atof(argv[6]);
  std::vector<std::string> views;
  std::string saveDir;
  bool midSlices = false;
  for (int i = 7; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--save" && i + 1 < argc)
      saveDir = argv[++i];
    else if (std::string(argv[i]) == "--mid-slices")
      midSlices = true;
    else
      views.push_back(argv[i]);
  }

  std::string error;
  vtkSmartPointer<vtkImageData> image = slicecast::ReadVolume(path, error);
  if (!image)
  {
    std::fprintf(stderr, "cannot read %s: %s\n", path.c_str(), error.c_str());
    return 1;
  }
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetProperty(slicecast::MakeProperty(preset, linear));
  auto ours = slicecast::MakeMapper(slicecast::MapperKind::SliceCast);
  auto fixed = slicecast::MakeMapper(slicecast::MapperKind::FixedPoint);
  ours->SetInputData(image);
  fixed->SetInputData(image);
  vtkSliceCastVolumeMapper::SafeDownCast(ours)->SetMidSlices(midSlices);
  volume->SetMapper(fixed);
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(volume, width, height, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();

  int failures = 0;
  for (const std::string& view : views)
  {
    double azimuth = 0.0, elevation = 0.0;
    char kind = 'p';
    if (std::sscanf(view.c_str(), "%lf,%lf,%c", &azimuth, &elevation, &kind) != 3)
    {
      std::fprintf(stderr, "bad view %s\n", view.c_str());
      return 2;
    }
    slicecast::SetupCamera(renderer, volume, azimuth, elevation, kind == 'o');
    const slicecast::testing::MapperComparison m =
      slicecast::testing::CompareMappers(window, renderer, volume, fixed, ours);
    const double psnr = m.PSNR, whole = m.WholePSNR;
    const long lit = m.LitChannels;
    const std::vector<unsigned char>&reference = m.Reference, &candidate = m.Candidate;
    const bool ok = psnr >= minPSNR && lit > long(width) * height / 20;
    std::printf("%s %s %dx%d %s view %s: PSNR %.2f dB off the box silhouette (floor %.1f), "
                "%.2f dB whole image, %ld lit channels %s\n",
      path.c_str(), argv[2], width, height, linear ? "linear" : "nearest", view.c_str(), psnr,
      minPSNR, whole, lit, ok ? "ok" : "FAIL");
    if (!saveDir.empty())
    {
      std::ostringstream name;
      name << saveDir << "/" << argv[2] << "_" << width << "x" << height << "_"
           << (linear ? "linear" : "nearest") << "_" << azimuth << "_" << elevation << "_" << kind;
      slicecast::testing::WritePNG(name.str() + "_fixedpoint.png", reference, width, height);
      slicecast::testing::WritePNG(name.str() + "_slicecast.png", candidate, width, height);
    }
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
