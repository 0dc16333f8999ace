// The mapper's image does not depend on NumberOfThreads: 1, 2 and 3 threads give the same
// bytes, parallel and perspective, on the Colin27 head.
//
// Usage: TestSliceCastThreads COLIN27
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <cstdio>
#include <cstring>
#include <vector>

int main(int argc, char* argv[])
{
  const slicecast::testing::HeadScene scene = slicecast::testing::MakeHeadScene(argc, argv);
  if (!scene.Data)
  {
    return 1;
  }
  vtkSliceCastVolumeMapper* mapper = scene.Mapper;
  vtkVolume* volume = scene.Volume;
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddVolume(volume);
  const int w = 203, h = 187;
  renderer->SetAspect(double(w) / h, 1.0);
  int failures = 0;
  for (bool parallel : { false, true })
  {
    slicecast::SetupCamera(renderer, volume, 50.0, 20.0, parallel);
    std::vector<unsigned char> first;
    for (int threads = 1; threads <= 3; ++threads)
    {
      mapper->SetNumberOfThreads(threads);
      auto out = vtkSmartPointer<vtkImageData>::New();
      if (!mapper->RenderImage(volume, renderer->GetActiveCamera(), w, h, out))
      {
        std::printf("FAIL: RenderImage with %d threads\n", threads);
        return 1;
      }
      const auto* p = static_cast<const unsigned char*>(out->GetScalarPointer());
      std::vector<unsigned char> bytes(p, p + w * h * 4);
      if (threads == 1)
      {
        long lit = 0;
        for (unsigned char c : bytes)
          lit += c > 8;
        const bool ok = lit > w * h / 5;
        std::printf("%s, 1 thread: %ld lit channels: %s\n", parallel ? "parallel" : "perspective",
          lit, ok ? "ok" : "FAIL");
        failures += ok ? 0 : 1;
        first = bytes;
        continue;
      }
      const bool same = bytes == first;
      std::printf("%s, %d threads: %s\n", parallel ? "parallel" : "perspective", threads,
        same ? "identical to 1 thread: ok" : "differs from 1 thread: FAIL");
      failures += same ? 0 : 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
