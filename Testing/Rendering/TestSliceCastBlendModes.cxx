// The blend modes other than compositing on the Colin27 head, from a perspective and a
// parallel view: maximum and minimum (inside the head) intensity against
// vtkFixedPointVolumeRayCastMapper;
// additive and average intensity against vtkGPUVolumeRayCastMapper (VTK 9.1's fixed-point
// mapper has no average mode, and its "additive" composites without the opacity correction,
// which is not what vtkVolumeMapper documents). Each image must also differ from the
// composite one, and the average must change with AverageIPScalarRange.
//
// Usage: TestSliceCastBlendModes COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkColorTransferFunction.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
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
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
  {
    return 1;
  }
  double range[2];
  head.Data->GetScalarRange(range);
  const double span = range[1] - range[0];
  // Every scalar visible, so that the minimum shows too: colour and opacity ramps.
  vtkVolumeProperty* property = head.Volume->GetProperty();
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(range[0], 0.02);
  opacity->AddPoint(range[0] + 0.4 * span, 0.3);
  opacity->AddPoint(range[1], 0.9);
  auto colour = vtkSmartPointer<vtkColorTransferFunction>::New();
  colour->AddRGBPoint(range[0], 0.1, 0.1, 0.3);
  colour->AddRGBPoint(range[0] + 0.5 * span, 0.9, 0.5, 0.2);
  colour->AddRGBPoint(range[1], 1.0, 1.0, 0.9);
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);

  vtkSmartPointer<vtkVolumeMapper> fixedMapper =
    slicecast::MakeMapper(slicecast::MapperKind::FixedPoint);
  fixedMapper->SetInputData(head.Data);
  auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  gpu->SetInputData(head.Data);
  gpu->AutoAdjustSampleDistancesOff();
  gpu->SetSampleDistance(0.5);
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 300, 280, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();

  int failures = 0;
  auto check = [&](const char* what, int mode, vtkVolumeMapper* reference,
                 const char* referenceName) {
    for (bool parallel : { false, true })
    {
      slicecast::SetupCamera(renderer, head.Volume, 35.0, 20.0, parallel);
      head.Mapper->SetBlendModeToComposite();
      reference->SetBlendModeToComposite();
      const slicecast::testing::MapperComparison composite =
        slicecast::testing::CompareMappers(window, renderer, head.Volume, reference, head.Mapper);
      head.Mapper->SetBlendMode(mode);
      reference->SetBlendMode(mode);
      const slicecast::testing::MapperComparison m =
        slicecast::testing::CompareMappers(window, renderer, head.Volume, reference, head.Mapper);
      // The GPU mapper draws the whole box, so its comparison is over the whole window.
      const double psnr = reference == gpu.GetPointer() ? m.WholePSNR : m.PSNR;
      const double apart =
        slicecast::testing::PSNR(composite.Candidate, m.Candidate, m.Width, m.Height);
      const bool ok = psnr >= 33.0 && m.LitChannels > long(m.Width) * m.Height / 20 && apart < 40.0;
      std::printf("%s, %s: PSNR %.2f dB against the %s mapper (floor 33); %.2f dB against the "
                  "composite image "
                  "(below 40: not the same): %s\n",
        what, parallel ? "parallel" : "perspective", psnr, referenceName, apart,
        ok ? "ok" : "FAIL");
      failures += ok ? 0 : 1;
    }
  };
  check("maximum intensity", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, fixedMapper, "fixed-point");
  // Every ray through the whole head meets the air around it, whose minimum hides the rest:
  // the minimum is taken inside the head, the middle of the volume cropped out.
  double bounds[6], planes[6];
  head.Data->GetBounds(bounds);
  for (int a = 0; a < 3; ++a)
  {
    planes[2 * a] = bounds[2 * a] + 0.3 * (bounds[2 * a + 1] - bounds[2 * a]);
    planes[2 * a + 1] = bounds[2 * a] + 0.7 * (bounds[2 * a + 1] - bounds[2 * a]);
  }
  for (vtkVolumeMapper* m :
    { static_cast<vtkVolumeMapper*>(head.Mapper), fixedMapper.GetPointer() })
  {
    m->SetCroppingRegionPlanes(planes);
    m->SetCroppingRegionFlagsToSubVolume();
    m->CroppingOn();
  }
  check("minimum intensity inside the head", vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, fixedMapper,
    "fixed-point");
  for (vtkVolumeMapper* m :
    { static_cast<vtkVolumeMapper*>(head.Mapper), fixedMapper.GetPointer() })
    m->CroppingOff();
  check("additive", vtkVolumeMapper::ADDITIVE_BLEND, gpu, "GPU");
  check("average intensity", vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, gpu, "GPU");
  // The average over the upper half of the scalars only.
  const double upper[2] = { range[0] + 0.5 * span, range[1] };
  const slicecast::testing::MapperComparison whole =
    slicecast::testing::CompareMappers(window, renderer, head.Volume, gpu, head.Mapper);
  head.Mapper->SetAverageIPScalarRange(upper[0], upper[1]);
  gpu->SetAverageIPScalarRange(upper[0], upper[1]);
  check(
    "average intensity of the upper half", vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, gpu, "GPU");
  const slicecast::testing::MapperComparison half =
    slicecast::testing::CompareMappers(window, renderer, head.Volume, gpu, head.Mapper);
  const double moved =
    slicecast::testing::PSNR(whole.Candidate, half.Candidate, half.Width, half.Height);
  std::printf("AverageIPScalarRange: %.2f dB against the whole range's image (below 40): %s\n",
    moved, moved < 40.0 ? "ok" : "FAIL");
  failures += moved < 40.0 ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
