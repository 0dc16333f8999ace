// A mapper outlives its window: rendered in one window, then, after that window is gone,
// in a new one of another size; then its graphics resources are released and it renders
// again. No crash, no error, and the new window shows the volume.
//
// Usage: TestSliceCastNewWindow COLIN27
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <cstdio>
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
  int errors = 0;
  auto count = vtkSmartPointer<vtkCallbackCommand>::New();
  count->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  count->SetClientData(&errors);
  mapper->AddObserver(vtkCommand::ErrorEvent, count);
  long lit = 0;
  for (int round = 0; round < 3; ++round)
  {
    vtkSmartPointer<vtkRenderWindow> window =
      slicecast::MakeWindow(volume, 120 + 40 * round, 100 + 30 * round, true);
    slicecast::SetupCamera(
      window->GetRenderers()->GetFirstRenderer(), volume, 20.0 * round, 10.0, round == 1);
    window->Render();
    if (round == 1)
    {
      mapper->ReleaseGraphicsResources(window);
      window->Render();
    }
    lit = 0;
    for (unsigned char c : slicecast::ReadPixels(window))
      lit += c > 8;
    std::printf("window %d: %ld lit channels\n", round, lit);
  }
  const bool ok = errors == 0 && lit > 200 * 160 / 10;
  std::printf("%d errors: %s\n", errors, ok ? "ok" : "FAIL");
  return ok ? 0 : 1;
}
