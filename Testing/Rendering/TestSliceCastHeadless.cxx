// The OSMesa build renders with no display and no X library in the process. With DISPLAY
// removed from the environment first, the head is rendered through a VTK render window by
// SliceCast and by the fixed-point mapper; the images must match (as in MatchesFixedPoint),
// the window must be VTK's OSMesa one, and after rendering /proc/self/maps must hold no X
// library (libX11, libxcb, libXext, libGLX, ...), also none that a library opened by itself.
// Built and run only against a VTK for OSMesa.
//
// Usage: TestSliceCastHeadless COLIN27
#include "MapperComparison.h"
#include "SceneSetup.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace
{

// The X client libraries (and GLX, which needs them) mapped into this process.
std::set<std::string> MappedXLibraries(std::size_t& mapped)
{
  const std::regex x(R"((^|/)lib(X[A-Za-z0-9]*|xcb[A-Za-z0-9-]*|GLX[A-Za-z_]*|X11-xcb)\.so)");
  std::set<std::string> libraries, found;
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
  {
    const std::size_t slash = line.find('/');
    if (slash != std::string::npos)
      libraries.insert(line.substr(slash));
  }
  for (const std::string& path : libraries)
    if (std::regex_search(path, x))
      found.insert(path);
  mapped = libraries.size();
  return found;
}

} // namespace

int main(int argc, char* argv[])
{
  // No display to fall back on, whatever the caller's environment holds.
  unsetenv("DISPLAY");
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
    return 1;
  const int w = 301, h = 300;
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, w, h, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  slicecast::SetupCamera(renderer, head.Volume, 30.0, 15.0, false);
  auto fixedPoint = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  fixedPoint->SetInputData(head.Data);
  const slicecast::testing::MapperComparison c =
    slicecast::testing::CompareMappers(window, renderer, head.Volume, fixedPoint, head.Mapper);

  int failures = 0;
  const bool matches = c.PSNR >= 35.0 && c.LitChannels > long(w) * h / 10;
  std::printf("SliceCast vs fixed point, no display: %.2f dB off the box silhouette (floor 35), "
              "%ld lit channels: %s\n",
    c.PSNR, c.LitChannels, matches ? "ok" : "FAIL");
  failures += matches ? 0 : 1;

  const std::string windowClass = window->GetClassName();
  const bool osmesa = windowClass == "vtkOSOpenGLRenderWindow";
  std::printf("render window: %s: %s\n", windowClass.c_str(), osmesa ? "ok" : "FAIL (not OSMesa)");
  failures += osmesa ? 0 : 1;

  std::size_t mapped = 0;
  const std::set<std::string> x = MappedXLibraries(mapped);
  for (const std::string& path : x)
    std::printf("X library mapped: %s\n", path.c_str());
  std::printf(
    "%zu files mapped, %zu of them X libraries: %s\n", mapped, x.size(), x.empty() ? "ok" : "FAIL");
  failures += x.empty() ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
