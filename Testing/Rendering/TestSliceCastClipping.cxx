// vtkVolumeMapper's clipping planes against vtkFixedPointVolumeRayCastMapper on the Colin27
// head: one plane through the head, two planes at an angle, and the same under a vtkVolume
// matrix (the planes are in world space), from a perspective and a parallel view each. Each
// view must also show the cut: the clipped image differs from the unclipped one.
//
// Usage: TestSliceCastClipping COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkPlane.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{

vtkSmartPointer<vtkPlane> Plane(const double origin[3], double nx, double ny, double nz)
{
  auto plane = vtkSmartPointer<vtkPlane>::New();
  plane->SetOrigin(origin[0], origin[1], origin[2]);
  plane->SetNormal(nx, ny, nz);
  return plane;
}

} // namespace

int main(int argc, char* argv[])
{
  const slicecast::testing::HeadComparison scene =
    slicecast::testing::MakeHeadComparison(argc, argv);
  const slicecast::testing::HeadScene& head = scene.Head;
  if (!head.Data)
  {
    return 1;
  }

  int failures = 0;
  auto check = [&](const std::string& what, const std::vector<vtkSmartPointer<vtkPlane>>& planes) {
    for (bool parallel : { false, true })
    {
      scene.View(35.0, 20.0, parallel);
      head.Mapper->RemoveAllClippingPlanes();
      scene.FixedPoint->RemoveAllClippingPlanes();
      const slicecast::testing::MapperComparison whole = scene.Compare();
      for (const auto& p : planes)
      {
        head.Mapper->AddClippingPlane(p);
        scene.FixedPoint->AddClippingPlane(p);
      }
      const slicecast::testing::MapperComparison m = scene.Compare();
      const bool ok = slicecast::testing::FeatureShowsAndMatches(
        what + ", " + (parallel ? "parallel" : "perspective"), m, whole, "the unclipped image", 20);
      failures += ok ? 0 : 1;
    }
    head.Mapper->RemoveAllClippingPlanes();
    scene.FixedPoint->RemoveAllClippingPlanes();
  };

  double centre[3];
  const double* c = head.Volume->GetCenter();
  std::copy(c, c + 3, centre);
  check("one plane through the centre", { Plane(centre, 1.0, 0.2, 0.1) });
  const double above[3] = { centre[0], centre[1], centre[2] + 20.0 };
  check("two planes", { Plane(centre, -0.3, 1.0, 0.0), Plane(above, 0.2, 0.1, -1.0) });
  head.Volume->SetOrientation(10.0, 25.0, -15.0);
  head.Volume->SetPosition(5.0, -8.0, 2.0);
  c = head.Volume->GetCenter();
  std::copy(c, c + 3, centre);
  check("one plane, rotated volume", { Plane(centre, 0.5, -1.0, 0.3) });
  return failures == 0 ? 0 : 1;
}
