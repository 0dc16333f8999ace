#include "MapperComparison.h"

#include "ImageComparison.h"
#include "ImageQuality.h"
#include "SceneSetup.h"
#include "VolumeReaders.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkVolume.h>
#include <vtkVolumeMapper.h>

#include <array>
#include <cstdio>
#include <string>

namespace slicecast
{
namespace testing
{

vtkSmartPointer<vtkImageData> ReadVolumeArgument(int argc, char* argv[], const char* usage)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s %s\n", argv[0], usage);
    return nullptr;
  }
  std::string error;
  vtkSmartPointer<vtkImageData> image = ReadVolume(argv[1], error);
  if (!image)
  {
    std::fprintf(stderr, "cannot read %s: %s\n", argv[1], error.c_str());
  }
  return image;
}

HeadScene MakeHeadScene(int argc, char* argv[])
{
  HeadScene h;
  h.Data = ReadVolumeArgument(argc, argv, "COLIN27");
  if (!h.Data)
  {
    return h;
  }
  h.Mapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  h.Mapper->SetInputData(h.Data);
  h.Volume = vtkSmartPointer<vtkVolume>::New();
  h.Volume->SetMapper(h.Mapper);
  h.Volume->SetProperty(MakeProperty(Preset::MRISkin, true));
  return h;
}

HeadComparison MakeHeadComparison(int argc, char* argv[])
{
  HeadComparison c;
  c.Head = MakeHeadScene(argc, argv);
  if (!c.Head.Data)
  {
    return c;
  }
  c.FixedPoint = MakeMapper(MapperKind::FixedPoint);
  c.FixedPoint->SetInputData(c.Head.Data);
  c.Window = MakeWindow(c.Head.Volume, 300, 280, true);
  c.Renderer = c.Window->GetRenderers()->GetFirstRenderer();
  return c;
}

void HeadComparison::View(double azimuth, double elevation, bool parallel) const
{
  SetupCamera(this->Renderer, this->Head.Volume, azimuth, elevation, parallel);
}

MapperComparison HeadComparison::Compare() const
{
  return CompareMappers(
    this->Window, this->Renderer, this->Head.Volume, this->FixedPoint, this->Head.Mapper);
}

MapperComparison CompareMappers(vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume,
  vtkVolumeMapper* reference, vtkVolumeMapper* candidate)
{
  MapperComparison r;
  const int* size = window->GetSize();
  r.Width = size[0];
  r.Height = size[1];
  volume->SetMapper(reference);
  window->Render();
  r.Reference = ReadPixels(window);
  // The rectangle of the window that the fixed-point mapper's rays covered (the whole window
  // where its image is not of the window's size: ImageSampleDistance other than 1).
  std::array<int, 4> region{ 0, 0, r.Width, r.Height };
  auto* fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(reference);
  if (fixed)
    FixedPointRayRegion(fixed, r.Width, r.Height, region);
  volume->SetMapper(candidate);
  window->Render();
  r.Candidate = ReadPixels(window);
  // The fixed-point mapper's image reaches the window resampled between texels by the display
  // helper, SliceCast's texel on pixel: the renderers are compared as the same display would
  // show them, SliceCast's image resampled alike, over the same rectangle.
  if (fixed && vtkSliceCastVolumeMapper::SafeDownCast(candidate))
    r.Candidate = AsDisplayed(r.Candidate.data(), 3, r.Width, r.Height, region);
  r.WholePSNR = PSNR(r.Reference, r.Candidate, r.Width, r.Height);

  std::vector<std::array<double, 2>> corners;
  const double* b = volume->GetBounds();
  for (int c = 0; c < 8; ++c)
  {
    renderer->SetWorldPoint(b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    corners.push_back({ d[0], d[1] });
  }
  const std::vector<unsigned char> band = HullBoundaryBand(corners, r.Width, r.Height, 2.5);
  r.PSNR = MaskedPSNR(r.Reference, r.Candidate, band, r.Width, r.Height);
  for (unsigned char c : r.Reference)
    r.LitChannels += c > 8;
  return r;
}

bool FeatureShowsAndMatches(const std::string& what, const MapperComparison& with,
  const MapperComparison& without, const char* offName, long litDivisor)
{
  const double apart = PSNR(without.Candidate, with.Candidate, with.Width, with.Height);
  const bool ok = with.PSNR >= 33.0 &&
    with.LitChannels > long(with.Width) * with.Height / litDivisor && apart < 40.0;
  std::printf("%s: PSNR %.2f dB against the fixed-point mapper off the box silhouette (floor 33), "
              "%.2f dB whole; "
              "%.2f dB against %s (below 40: not the same): %s\n",
    what.c_str(), with.PSNR, with.WholePSNR, apart, offName, ok ? "ok" : "FAIL");
  return ok;
}

} // namespace testing
} // namespace slicecast
