// The image's direction matrix, which vtkFixedPointVolumeRayCastMapper ignores, against
// vtkGPUVolumeRayCastMapper (which honours it; under Xvfb it runs on Mesa's software OpenGL):
// the Colin27 head with an oblique direction matrix, from a perspective and a parallel view.
// The same comparison with the identity direction gives the two mappers' difference alone;
// the oblique one must reach 33 dB, come within 3 dB of it, and be a different image from the
// identity's (the rotation shows).
//
// Usage: TestSliceCastDirection COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkVolume.h>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
  {
    return 1;
  }
  auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  gpu->SetInputData(head.Data);
  gpu->AutoAdjustSampleDistancesOff();
  gpu->SetSampleDistance(0.5);
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 300, 280, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();

  int failures = 0;
  double straight[2] = { 0.0, 0.0 };
  std::vector<unsigned char> straightImage[2];
  for (int oblique = 0; oblique < 2; ++oblique)
  {
    if (oblique)
    {
      auto rotation = vtkSmartPointer<vtkTransform>::New();
      rotation->RotateWXYZ(35.0, 0.3, 1.0, 0.2);
      auto direction = vtkSmartPointer<vtkMatrix3x3>::New();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          direction->SetElement(i, j, rotation->GetMatrix()->GetElement(i, j));
      head.Data->SetDirectionMatrix(direction);
      head.Data->Modified();
    }
    for (int parallel = 0; parallel < 2; ++parallel)
    {
      slicecast::SetupCamera(renderer, head.Volume, 30.0, 15.0, parallel != 0);
      const slicecast::testing::MapperComparison m =
        slicecast::testing::CompareMappers(window, renderer, head.Volume, gpu, head.Mapper);
      const char* view = parallel ? "parallel" : "perspective";
      if (!oblique)
      {
        straight[parallel] = m.WholePSNR;
        straightImage[parallel] = m.Candidate;
        std::printf("identity direction, %s: PSNR %.2f dB against the GPU mapper, %ld lit\n", view,
          m.WholePSNR, m.LitChannels);
        continue;
      }
      const double moved =
        slicecast::testing::PSNR(straightImage[parallel], m.Candidate, m.Width, m.Height);
      const bool ok = m.WholePSNR >= 33.0 && m.WholePSNR >= straight[parallel] - 3.0 &&
        m.LitChannels > long(m.Width) * m.Height / 20 && moved < 25.0;
      std::printf("oblique direction, %s: PSNR %.2f dB against the GPU mapper (floor 33, and "
                  "within 3 dB of the "
                  "identity's %.2f); %.2f dB against the identity's image (below 25): %s\n",
        view, m.WholePSNR, straight[parallel], moved, ok ? "ok" : "FAIL");
      failures += ok ? 0 : 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
