// Gradient opacity against vtkFixedPointVolumeRayCastMapper on the Colin27 head: a ramp
// that hides the flat insides of tissue and keeps its boundaries, unshaded and shaded, from
// a perspective and a parallel view. Each image must also differ from the one with the
// gradient opacity off (DisableGradientOpacity), and turning it off must give back the
// image without it.
//
// Usage: TestSliceCastGradientOpacity COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cstdio>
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
  double range[2];
  head.Data->GetScalarRange(range);
  const double span = range[1] - range[0];
  auto ramp = vtkSmartPointer<vtkPiecewiseFunction>::New();
  ramp->AddPoint(0.0, 0.0);
  ramp->AddPoint(0.02 * span, 0.0);
  ramp->AddPoint(0.08 * span, 1.0);
  ramp->AddPoint(span, 1.0);
  property->SetGradientOpacity(ramp);

  int failures = 0;
  auto check = [&](const std::string& what) {
    for (bool parallel : { false, true })
    {
      scene.View(35.0, 20.0, parallel);
      property->DisableGradientOpacityOn();
      const slicecast::testing::MapperComparison off = scene.Compare();
      property->DisableGradientOpacityOff();
      const slicecast::testing::MapperComparison on = scene.Compare();
      const std::string label = what + ", " + (parallel ? "parallel" : "perspective");
      failures +=
        slicecast::testing::FeatureShowsAndMatches(label, on, off, "the image without it", 20) ? 0
                                                                                               : 1;
      // Off again: the image without gradient opacity, exactly.
      property->DisableGradientOpacityOn();
      const slicecast::testing::MapperComparison again = scene.Compare();
      const bool same = again.Candidate == off.Candidate;
      std::printf("%s, turned off again: %s\n", label.c_str(),
        same ? "the image without it, ok" : "a different image, FAIL");
      failures += same ? 0 : 1;
    }
  };
  check("gradient opacity");
  property->ShadeOn();
  check("gradient opacity, shaded");
  return failures == 0 ? 0 : 1;
}
