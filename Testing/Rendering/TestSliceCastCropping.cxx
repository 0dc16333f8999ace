// vtkVolumeMapper's cropping regions against vtkFixedPointVolumeRayCastMapper on the Colin27
// head: VTK's five named flag sets (subvolume, fence, inverted fence, cross, inverted cross)
// with planes through the head, from a perspective and a parallel view each. Each view must
// also show the cropping: the cropped image differs from the uncropped one.
//
// Usage: TestSliceCastCropping COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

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

  // Planes at about a third and two thirds of the head along each axis, in data coordinates.
  double bounds[6];
  head.Data->GetBounds(bounds);
  double planes[6];
  for (int a = 0; a < 3; ++a)
  {
    planes[2 * a] = bounds[2 * a] + 0.37 * (bounds[2 * a + 1] - bounds[2 * a]);
    planes[2 * a + 1] = bounds[2 * a] + 0.71 * (bounds[2 * a + 1] - bounds[2 * a]);
  }
  struct Flags
  {
    const char* Name;
    void (vtkVolumeMapper::*Set)();
  };
  const Flags sets[] = { { "subvolume", &vtkVolumeMapper::SetCroppingRegionFlagsToSubVolume },
    { "fence", &vtkVolumeMapper::SetCroppingRegionFlagsToFence },
    { "inverted fence", &vtkVolumeMapper::SetCroppingRegionFlagsToInvertedFence },
    { "cross", &vtkVolumeMapper::SetCroppingRegionFlagsToCross },
    { "inverted cross", &vtkVolumeMapper::SetCroppingRegionFlagsToInvertedCross } };

  int failures = 0;
  for (const Flags& flags : sets)
    for (bool parallel : { false, true })
    {
      scene.View(35.0, 25.0, parallel);
      head.Mapper->CroppingOff();
      scene.FixedPoint->CroppingOff();
      const slicecast::testing::MapperComparison whole = scene.Compare();
      for (vtkVolumeMapper* m :
        { static_cast<vtkVolumeMapper*>(head.Mapper), scene.FixedPoint.GetPointer() })
      {
        m->CroppingOn();
        m->SetCroppingRegionPlanes(planes);
        (m->*flags.Set)();
      }
      const slicecast::testing::MapperComparison m = scene.Compare();
      const bool ok = slicecast::testing::FeatureShowsAndMatches(
        std::string(flags.Name) + ", " + (parallel ? "parallel" : "perspective"), m, whole,
        "the uncropped image", 50);
      failures += ok ? 0 : 1;
    }
  return failures == 0 ? 0 : 1;
}
