// Shading against vtkFixedPointVolumeRayCastMapper on the Colin27 head: the property's
// ambient, diffuse, specular and specular power under the renderer's headlight, then with a
// second, coloured light from the side and one-sided lighting, then under a vtkVolume
// matrix, each from a perspective and a parallel view. Each shaded image must also differ
// from the unshaded one.
//
// Usage: TestSliceCastShading COLIN27
#include "MapperComparison.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkLight.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <string>

int main(int argc, char* argv[])
{
  const slicecast::testing::HeadComparison scene =
    slicecast::testing::MakeHeadComparison(argc, argv);
  const slicecast::testing::HeadScene& head = scene.Head;
  if (!head.Data)
  {
    return 1;
  }
  vtkVolumeProperty* property = head.Volume->GetProperty();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.4);
  property->SetSpecularPower(20.0);

  int failures = 0;
  auto check = [&](const std::string& what) {
    for (bool parallel : { false, true })
    {
      scene.View(35.0, 20.0, parallel);
      property->ShadeOff();
      const slicecast::testing::MapperComparison flat = scene.Compare();
      property->ShadeOn();
      const slicecast::testing::MapperComparison m = scene.Compare();
      failures +=
        slicecast::testing::FeatureShowsAndMatches(
          what + ", " + (parallel ? "parallel" : "perspective"), m, flat, "the unshaded image", 20)
        ? 0
        : 1;
    }
  };

  check("headlight");
  auto side = vtkSmartPointer<vtkLight>::New();
  side->SetLightTypeToSceneLight();
  side->SetPosition(head.Volume->GetCenter()[0] + 500.0, head.Volume->GetCenter()[1],
    head.Volume->GetCenter()[2] + 200.0);
  side->SetFocalPoint(head.Volume->GetCenter());
  side->SetColor(1.0, 0.6, 0.3);
  side->SetIntensity(0.7);
  side->SetAmbientColor(1.0, 1.0, 1.0);
  scene.Renderer->AddLight(side);
  scene.Renderer->TwoSidedLightingOff();
  check("headlight and a coloured side light, one-sided");
  scene.Renderer->TwoSidedLightingOn();
  head.Volume->SetOrientation(10.0, 25.0, -15.0);
  head.Volume->SetPosition(5.0, -8.0, 2.0);
  check("two lights, rotated volume");
  return failures == 0 ? 0 : 1;
}
