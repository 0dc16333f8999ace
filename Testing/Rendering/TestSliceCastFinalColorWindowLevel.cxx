// FinalColorWindow / FinalColorLevel against vtkFixedPointVolumeRayCastMapper with the same
// window and level on the Colin27 head, from a perspective and a parallel view: a window
// that raises the contrast and one that inverts the colours. Each must also change the image
// (against the default window and level), and apply to RenderImage as to the window.
//
// Usage: TestSliceCastFinalColorWindowLevel COLIN27
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
  {
    return 1;
  }
  vtkSmartPointer<vtkVolumeMapper> reference =
    slicecast::MakeMapper(slicecast::MapperKind::FixedPoint);
  reference->SetInputData(head.Data);
  auto* fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(reference);
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 301, 280, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  vtkSliceCastVolumeMapper* mapper = head.Mapper;

  int failures = 0;
  struct Setting
  {
    const char* Name;
    double Window, Level;
  };
  for (const Setting& s : { Setting{ "window 0.6, level 0.35", 0.6, 0.35 },
         Setting{ "window -1.2, level 0.55", -1.2, 0.55 } })
    for (bool parallel : { false, true })
    {
      slicecast::SetupCamera(renderer, head.Volume, 40.0, 20.0, parallel);
      mapper->SetFinalColorWindow(1.0);
      mapper->SetFinalColorLevel(0.5);
      fixed->SetFinalColorWindow(1.0f);
      fixed->SetFinalColorLevel(0.5f);
      const slicecast::testing::MapperComparison plain =
        slicecast::testing::CompareMappers(window, renderer, head.Volume, reference, mapper);
      mapper->SetFinalColorWindow(s.Window);
      mapper->SetFinalColorLevel(s.Level);
      fixed->SetFinalColorWindow(static_cast<float>(s.Window));
      fixed->SetFinalColorLevel(static_cast<float>(s.Level));
      const slicecast::testing::MapperComparison windowed =
        slicecast::testing::CompareMappers(window, renderer, head.Volume, reference, mapper);
      const bool ok = slicecast::testing::FeatureShowsAndMatches(
        std::string(s.Name) + ", " + (parallel ? "parallel" : "perspective"), windowed, plain,
        "the default window and level", 20);
      failures += ok ? 0 : 1;
    }

  // RenderImage: the same window and level change its bytes too.
  auto plainImage = vtkSmartPointer<vtkImageData>::New();
  auto windowedImage = vtkSmartPointer<vtkImageData>::New();
  vtkCamera* camera = renderer->GetActiveCamera();
  mapper->SetFinalColorWindow(1.0);
  mapper->SetFinalColorLevel(0.5);
  const bool a = mapper->RenderImage(head.Volume, camera, 120, 110, plainImage);
  mapper->SetFinalColorWindow(0.6);
  mapper->SetFinalColorLevel(0.35);
  const bool b = mapper->RenderImage(head.Volume, camera, 120, 110, windowedImage);
  long changed = 0;
  const auto* p = static_cast<unsigned char*>(plainImage->GetScalarPointer());
  const auto* q = static_cast<unsigned char*>(windowedImage->GetScalarPointer());
  for (int i = 0; a && b && i < 120 * 110 * 4; ++i)
    changed += p[i] != q[i];
  const bool ok = a && b && changed > 1000;
  std::printf("RenderImage: %ld of %d channels changed by the window and level: %s\n", changed,
    120 * 110 * 4, ok ? "ok" : "FAIL");
  failures += ok ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
