// A soak: N frames (default 600) of RenderImage with an edit before each (camera, transfer
// function, shading, blend mode, interpolation, clipping, cropping, thread count, image
// size, and every 100 frames a new input array), and the process's resident memory must
// stay flat: after the first 100 frames (every cache built once), it may grow by no more
// than 8 MB (not judged under ASan, whose quarantine holds freed memory). No window.
//
// Usage: TestSliceCastSoak [FRAMES]
#include "Sanitizers.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace
{

// Resident memory in bytes (/proc/self/statm).
long long ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  long long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

vtkSmartPointer<vtkImageData> Blob(int n, int seed)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* p = static_cast<short*>(image->GetScalarPointer());
  const double c = 0.5 * (n - 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        *p++ = static_cast<short>(r < 0.4 * n ? 1000 - 10 * r + ((i + j + k + seed) % 7) * 20 : 0);
      }
  return image;
}

} // namespace

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::max(200, std::atoi(argv[1])) : 600;
  const int n = 96;
  auto mapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  mapper->SetInputData(Blob(n, 0));
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(1000, 1.0, 0.9, 0.8);
  auto gradient = vtkSmartPointer<vtkPiecewiseFunction>::New();
  gradient->AddPoint(0, 0.2);
  gradient->AddPoint(200, 1.0);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  auto camera = vtkSmartPointer<vtkCamera>::New();
  auto plane = vtkSmartPointer<vtkPlane>::New();
  auto output = vtkSmartPointer<vtkImageData>::New();
  const int blends[] = { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND,
    vtkVolumeMapper::AVERAGE_INTENSITY_BLEND };
  long long settled = 0, largest = 0;
  int failures = 0;
  for (int f = 0; f < frames; ++f)
  {
    // The edits, each on its own period, so that their combinations vary.
    const double angle = f * 0.37;
    const double c = 0.5 * (n - 1);
    camera->SetFocalPoint(c, c, c);
    camera->SetPosition(
      c + 3 * n * std::cos(angle), c + n * std::sin(0.7 * angle), c + 3 * n * std::sin(angle));
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelProjection(f % 3 == 0);
    camera->SetParallelScale(0.6 * n);
    camera->SetClippingRange(1.0, 10.0 * n);
    opacity->RemoveAllPoints();
    opacity->AddPoint(0, 0.0);
    opacity->AddPoint(200 + (f % 11) * 30, 0.0);
    opacity->AddPoint(1000, 0.2 + 0.05 * (f % 5));
    property->SetShade(f % 4 == 1);
    property->SetGradientOpacity(f % 6 == 2 ? gradient : nullptr);
    property->SetDisableGradientOpacity(f % 6 != 2);
    property->SetInterpolationType(
      f % 5 == 3 ? VTK_NEAREST_INTERPOLATION : VTK_LINEAR_INTERPOLATION);
    mapper->SetBlendMode(blends[(f / 3) % 5]);
    mapper->SetNumberOfThreads(1 + f % 3);
    mapper->RemoveAllClippingPlanes();
    if (f % 7 == 4)
    {
      plane->SetOrigin(c, c, c);
      plane->SetNormal(std::cos(angle), 0.3, std::sin(angle));
      mapper->AddClippingPlane(plane);
    }
    mapper->SetCropping(f % 9 == 5);
    mapper->SetCroppingRegionPlanes(10, 80, 5, 70, 20, 90);
    mapper->SetMidSlices(f % 10 == 7);
    mapper->SetSampleDistance(f % 8 == 6 ? 0.5f : 1.0f);
    if (f % 100 == 50)
      mapper->SetInputData(Blob(n, f));
    const int size = 48 + (f % 4) * 16;
    if (!mapper->RenderImage(volume, camera, size, size, output))
    {
      std::printf("FAIL: frame %d did not render\n", f);
      ++failures;
    }
    const long long resident = ResidentBytes();
    if (f == 99)
      settled = resident;
    if (f >= 99)
      largest = std::max(largest, resident);
    if (f % 100 == 99)
      std::printf("frame %d: %.1f MB resident\n", f + 1, resident / 1048576.0);
  }
  const double growth = (largest - settled) / 1048576.0;
#ifdef SLICECAST_ASAN
  // ASan keeps freed memory in quarantine, and its leak check covers what this would.
  const bool flat = true;
  std::printf("(under ASan the growth is not judged)\n");
#else
  const bool flat = growth <= 8.0;
#endif
  std::printf("%s: %d frames, resident memory grew %.2f MB after frame 100 (at most 8)\n",
    flat ? "ok  " : "FAIL", frames, growth);
  return failures == 0 && flat ? 0 : 1;
}
