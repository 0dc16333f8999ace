// Opaque geometry inside the volume against vtkFixedPointVolumeRayCastMapper on the Colin27
// head: a sphere actor half inside the head, IntermixIntersectingGeometry on for both mappers,
// from a perspective and a parallel view. The sphere must cut the volume: with intermixing
// off, SliceCast's image is a different one.
//
// Usage: TestSliceCastIntermix COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkActor.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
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
  vtkSmartPointer<vtkVolumeMapper> fixedMapper =
    slicecast::MakeMapper(slicecast::MapperKind::FixedPoint);
  auto* fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(fixedMapper);
  fixed->SetInputData(head.Data);
  fixed->IntermixIntersectingGeometryOn();
  head.Mapper->IntermixIntersectingGeometryOn();
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 300, 280, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();

  // A sphere centred on the head's front surface: half of it inside the head.
  double bounds[6];
  head.Data->GetBounds(bounds);
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetCenter(0.5 * (bounds[0] + bounds[1]), bounds[3] - 0.2 * (bounds[3] - bounds[2]),
    0.5 * (bounds[4] + bounds[5]) + 10.0);
  sphere->SetRadius(0.22 * (bounds[1] - bounds[0]));
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  auto sphereMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(sphereMapper);
  actor->GetProperty()->SetColor(0.2, 0.5, 0.9);
  renderer->AddActor(actor);

  int failures = 0;
  for (bool parallel : { false, true })
  {
    // From in front of the face (+y), a little above.
    slicecast::SetupCamera(renderer, head.Volume, 20.0, 15.0, parallel);
    const slicecast::testing::MapperComparison m =
      slicecast::testing::CompareMappers(window, renderer, head.Volume, fixed, head.Mapper);
    head.Mapper->IntermixIntersectingGeometryOff();
    const slicecast::testing::MapperComparison off =
      slicecast::testing::CompareMappers(window, renderer, head.Volume, fixed, head.Mapper);
    head.Mapper->IntermixIntersectingGeometryOn();
    const bool ok = slicecast::testing::FeatureShowsAndMatches(
      std::string("sphere half inside, ") + (parallel ? "parallel" : "perspective"), m, off,
      "intermixing off", 20);
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
