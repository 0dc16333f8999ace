// The bench's reference for shaded scenes is the fixed-point mapper's own ray image
// (FixedPointRayImage), not its window, which VTK's display helper draws squeezed by a texel
// and filtered. This test holds the reading of that image to what the window shows: the head,
// shaded and not, parallel and perspective, in a window of odd size. The ray image, resampled
// as the helper resamples it (AsDisplayed over the rectangle its rays covered), must give the
// window's image to 60 dB or more, with enough of it lit; the ray image itself must not be the
// window's (below 50 dB), or the squeeze this reference avoids would not be there. At an
// ImageSampleDistance of 2 there is no ray image of the window's size: it must be empty.
//
// Usage: TestFixedPointRayImage COLIN27
#include "ImageQuality.h"
#include "MapperComparison.h"
#include "SceneSetup.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <array>
#include <cstdio>

int main(int argc, char* argv[])
{
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
    return 1;
  const int w = 301, h = 280;
  auto fixed = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  fixed->SetInputData(head.Data);
  fixed->AutoAdjustSampleDistancesOff();
  head.Volume->SetMapper(fixed);
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, w, h, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  bool ok = true;
  for (bool shade : { false, true })
    for (bool parallel : { true, false })
    {
      head.Volume->GetProperty()->SetShade(shade);
      slicecast::SetupCamera(renderer, head.Volume, 30.0, 15.0, parallel);
      window->Render();
      const std::vector<unsigned char> shown = slicecast::ReadPixels(window);
      std::array<int, 4> region{};
      const std::vector<unsigned char> rays = slicecast::FixedPointRayImage(fixed, w, h, &region);
      if (rays.empty())
      {
        std::printf("%s, %s: no ray image: FAIL\n", shade ? "shaded" : "unshaded",
          parallel ? "parallel" : "perspective");
        ok = false;
        continue;
      }
      long lit = 0;
      for (unsigned char c : rays)
        lit += c > 8;
      const double asShown =
        slicecast::ImagePSNR(slicecast::AsDisplayed(rays.data(), 3, w, h, region), shown);
      const double itself = slicecast::ImagePSNR(rays, shown);
      const bool pass = asShown >= 60.0 && itself < 50.0 && lit > long(w) * h / 4;
      std::printf("%s, %s: rays over %dx%d from (%d, %d); as displayed against the window "
                  "%.2f dB (floor 60), the ray image itself %.2f dB (below 50), %ld lit: %s\n",
        shade ? "shaded" : "unshaded", parallel ? "parallel" : "perspective", region[2], region[3],
        region[0], region[1], asShown, itself, lit, pass ? "ok" : "FAIL");
      ok = ok && pass;
    }
  fixed->SetImageSampleDistance(2.0);
  window->Render();
  const bool none = slicecast::FixedPointRayImage(fixed, w, h).empty();
  std::printf("ImageSampleDistance 2: %s\n",
    none ? "no ray image of the window's size: ok" : "a ray image of the window's size: FAIL");
  return ok && none ? 0 : 1;
}
