// Out of memory is a VTK error and a frame not drawn, never an abort: RenderImage of
// 46341 x 46341 (more pixels than an int counts), an image too large for the address space
// the test allows itself, and a shaded volume whose gradients do not fit. After each, with
// the memory back, the same mapper renders the same image as before. No window.
//
// The limits come from setrlimit(RLIMIT_AS), which the sanitizers' shadow memory does not
// survive: under ASan the test says so and passes the size check only.
#include "Sanitizers.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{

int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
}

struct Errors
{
  std::vector<std::string> Texts;
  bool Has(const std::string& text) const
  {
    for (const std::string& e : this->Texts)
      if (e.find(text) != std::string::npos)
        return true;
    return false;
  }
};

void Collect(vtkObject*, unsigned long, void* clientData, void* callData)
{
  static_cast<Errors*>(clientData)
    ->Texts.push_back(callData ? static_cast<const char*>(callData) : "");
}

// The process's virtual memory now, from /proc/self/status (VmSize, kB).
long long VirtualBytes()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  long long kb = 0;
  while (status >> key)
  {
    if (key == "VmSize:")
    {
      status >> kb;
      return kb * 1024;
    }
    std::getline(status, key);
  }
  return 0;
}

void LimitAddressSpace(rlim_t bytes)
{
  rlimit limit;
  getrlimit(RLIMIT_AS, &limit);
  limit.rlim_cur = bytes;
  setrlimit(RLIMIT_AS, &limit);
}

void UnlimitAddressSpace()
{
  rlimit limit;
  getrlimit(RLIMIT_AS, &limit);
  limit.rlim_cur = limit.rlim_max;
  setrlimit(RLIMIT_AS, &limit);
}

// An n^3 sphere of unsigned char, 200 inside.
vtkSmartPointer<vtkImageData> Sphere(int n)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  const double c = 0.5 * (n - 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        *p++ = (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c) < 0.16 * n * n ? 200 : 0;
  return image;
}

std::vector<unsigned char> Pixels(vtkImageData* image)
{
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  const int* d = image->GetDimensions();
  return std::vector<unsigned char>(p, p + std::size_t(d[0]) * d[1] * 4);
}

} // namespace

int main()
{
  Errors errors;
  auto collect = vtkSmartPointer<vtkCallbackCommand>::New();
  collect->SetCallback(Collect);
  collect->SetClientData(&errors);
  auto mapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  mapper->AddObserver(vtkCommand::ErrorEvent, collect);
  mapper->SetNumberOfThreads(2);
  const int n = 400; // 64 MB of voxels; shaded, their gradients need 3 bytes each (192 MB)
  mapper->SetInputData(Sphere(n));
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(100, 0.0);
  opacity->AddPoint(200, 0.3);
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(0, 1.0, 0.8, 0.6);
  color->AddRGBPoint(255, 1.0, 0.8, 0.6);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetFocalPoint(0.5 * n, 0.5 * n, 0.5 * n);
  camera->SetPosition(0.5 * n + 2.0 * n, 0.5 * n + 1.0 * n, 0.5 * n + 3.0 * n);
  camera->SetClippingRange(100.0, 5.0 * n);
  auto output = vtkSmartPointer<vtkImageData>::New();

  // More pixels than vtkImageData counts: refused before anything is allocated.
  errors.Texts.clear();
  Check(!mapper->RenderImage(volume, camera, 46341, 46341, output) && errors.Has("too large"),
    "RenderImage of 46341 x 46341: error 'too large'");

  Check(mapper->RenderImage(volume, camera, 64, 64, output), "64 x 64, unshaded");
  const std::vector<unsigned char> unshaded = Pixels(output);
  long lit = 0;
  for (std::size_t i = 3; i < unshaded.size(); i += 4)
    lit += unshaded[i] > 0;
  Check(lit > 500, "64 x 64, unshaded: the sphere is drawn (" + std::to_string(lit) + " pixels)");
  property->ShadeOn();
  Check(mapper->RenderImage(volume, camera, 64, 64, output), "64 x 64, shaded");
  const std::vector<unsigned char> shaded = Pixels(output);

#ifdef SLICECAST_ASAN
  std::printf("skipped: the address-space limits (ASan's shadow memory needs no limit)\n");
#else
  // A new mapper of the same volume, so that the gradients are not built yet; the limit
  // leaves it 96 MB beyond what the process holds now: enough for the octree and a frame,
  // not for 192 MB of gradients, nor for a 6000 x 6000 image (576 MB of float RGBA).
  auto fresh = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  fresh->AddObserver(vtkCommand::ErrorEvent, collect);
  fresh->SetNumberOfThreads(2);
  fresh->SetInputData(mapper->GetInput());
  volume->SetMapper(fresh);
  property->ShadeOff();
  Check(fresh->RenderImage(volume, camera, 64, 64, output) && Pixels(output) == unshaded,
    "a second mapper: the unshaded image");
  const long long headroom = 96ll << 20;
  LimitAddressSpace(static_cast<rlim_t>(VirtualBytes() + headroom));
  errors.Texts.clear();
  const bool huge = fresh->RenderImage(volume, camera, 6000, 6000, output);
  UnlimitAddressSpace();
  Check(!huge && errors.Has("Out of memory"), "a 6000 x 6000 image beyond the limit: error");
  property->ShadeOn();
  LimitAddressSpace(static_cast<rlim_t>(VirtualBytes() + headroom));
  errors.Texts.clear();
  const bool gradients = fresh->RenderImage(volume, camera, 64, 64, output);
  UnlimitAddressSpace();
  Check(!gradients && errors.Has("Out of memory"), "shaded, gradients beyond the limit: error");
  errors.Texts.clear();
  Check(fresh->RenderImage(volume, camera, 64, 64, output) && errors.Texts.empty() &&
      Pixels(output) == shaded,
    "the memory back: the same shaded image as before");
  property->ShadeOff();
  Check(fresh->RenderImage(volume, camera, 64, 64, output) && Pixels(output) == unshaded,
    "and the same unshaded image");
#endif
  std::printf("%d failure%s\n", failures, failures == 1 ? "" : "s");
  return failures == 0 ? 0 : 1;
}
