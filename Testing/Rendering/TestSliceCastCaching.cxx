// The caches follow VTK's MTimes: the octree is built once per data change, the
// classification tables once per property change; moving the camera rebuilds nothing,
// editing the transfer function rebuilds the tables but not the octree. A frame sets
// TimeToDraw.
//
// Usage: TestSliceCastCaching COLIN27
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  const slicecast::testing::HeadScene scene = slicecast::testing::MakeHeadScene(argc, argv);
  if (!scene.Data)
  {
    return 1;
  }
  vtkImageData* head = scene.Data;
  vtkSliceCastVolumeMapper* mapper = scene.Mapper;
  vtkVolume* volume = scene.Volume;
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(volume, 96, 96, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  slicecast::SetupCamera(renderer, volume, 0.0, 0.0, false);

  int failures = 0;
  auto expect = [&](const char* what, int octrees, int tables) {
    const bool ok =
      mapper->GetOctreeBuildCount() == octrees && mapper->GetTransferFunctionBuildCount() == tables;
    std::printf("%s: %d octree builds (expected %d), %d table builds (expected %d): %s\n", what,
      mapper->GetOctreeBuildCount(), octrees, mapper->GetTransferFunctionBuildCount(), tables,
      ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  };
  window->Render();
  expect("first frame", 1, 1);
  const bool timed = mapper->GetTimeToDraw() > 0.0;
  std::printf(
    "TimeToDraw after a frame: %g s: %s\n", mapper->GetTimeToDraw(), timed ? "ok" : "FAIL");
  failures += timed ? 0 : 1;
  window->Render();
  expect("same frame again", 1, 1);
  renderer->GetActiveCamera()->Azimuth(40.0);
  window->Render();
  expect("camera moved", 1, 1);
  volume->RotateZ(10.0);
  window->Render();
  expect("volume matrix changed", 1, 1);
  volume->GetProperty()->GetScalarOpacity()->AddPoint(200.0, 0.9);
  window->Render();
  expect("opacity edited", 1, 2);
  head->GetPointData()->GetScalars()->Modified();
  window->Render();
  expect("scalars modified", 2, 3); // the tables follow the data range
  mapper->SetLeafSize(4);
  window->Render();
  expect("leaf size changed", 3, 4);
  return failures == 0 ? 0 : 1;
}
