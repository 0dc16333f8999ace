// Scalars of several components built from the Colin27 head, from a perspective and a
// parallel view: two and four independent components (each with its own colour, opacity and
// weight) against vtkFixedPointVolumeRayCastMapper; colour and opacity from two dependent
// components, and four dependent unsigned char components read as RGBA, against
// vtkGPUVolumeRayCastMapper (the fixed-point mapper's dependent images carry blocks that
// neither of the others has: 32 to 35 dB from the GPU mapper's, where SliceCast's reach 40,
// and its independent components are combined as SliceCast combines them, unlike the GPU
// mapper's). Each image must also differ from the one of the first component alone.
//
// Usage: TestSliceCastComponents COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{

// The head's voxels, scaled to [0, 255], in `count` unsigned char components: the first the
// head, the others variations of it (its complement inside the head, a ramp along x, the head
// again for RGBA's opacity).
vtkSmartPointer<vtkImageData> Components(vtkImageData* head, int count)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(head);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, count);
  vtkDataArray* from = head->GetPointData()->GetScalars();
  vtkDataArray* to = out->GetPointData()->GetScalars();
  double range[2];
  from->GetRange(range, 0);
  int dims[3];
  head->GetDimensions(dims);
  for (vtkIdType id = 0; id < from->GetNumberOfTuples(); ++id)
  {
    const double v = 255.0 * (from->GetComponent(id, 0) - range[0]) / (range[1] - range[0]);
    const double x = static_cast<double>(id % dims[0]) / (dims[0] - 1);
    const double values[4] = { v, v > 20.0 ? 255.0 - v : 0.0, v > 20.0 ? 255.0 * x : 0.0, v };
    for (int c = 0; c < count; ++c)
      to->SetComponent(id, c, std::clamp(std::round(values[c]), 0.0, 255.0));
  }
  return out;
}

// Component c's functions: a colour of its own, opacity rising over the upper part of the range.
void SetFunctions(vtkVolumeProperty* property, int c, double r, double g, double b, double top)
{
  auto colour = vtkSmartPointer<vtkColorTransferFunction>::New();
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(255.0, r, g, b);
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(60.0, 0.0);
  opacity->AddPoint(255.0, top);
  property->SetColor(c, colour);
  property->SetScalarOpacity(c, opacity);
}

} // namespace

int main(int argc, char* argv[])
{
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
  {
    return 1;
  }
  vtkSmartPointer<vtkVolumeMapper> fixedMapper;
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 300, 280, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetInterpolationTypeToLinear();
  head.Volume->SetProperty(property);

  int failures = 0;
  std::vector<unsigned char> alone[2];
  auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  gpu->AutoAdjustSampleDistancesOff();
  gpu->SetSampleDistance(0.5);
  auto check = [&](const std::string& what, vtkImageData* data, bool againstGPU) {
    head.Mapper->SetInputData(data);
    // A new fixed-point mapper for each input: VTK 9.1's crashes in its space-leaping filter
    // when the number of components of its input changes.
    fixedMapper = slicecast::MakeMapper(slicecast::MapperKind::FixedPoint);
    fixedMapper->SetInputData(data);
    gpu->SetInputData(data);
    fixedMapper->SetBlendMode(head.Mapper->GetBlendMode());
    gpu->SetBlendMode(head.Mapper->GetBlendMode());
    for (int parallel = 0; parallel < 2; ++parallel)
    {
      slicecast::SetupCamera(renderer, head.Volume, 35.0, 20.0, parallel != 0);
      slicecast::testing::MapperComparison m =
        slicecast::testing::CompareMappers(window, renderer, head.Volume,
          againstGPU ? static_cast<vtkVolumeMapper*>(gpu) : fixedMapper.GetPointer(), head.Mapper);
      if (againstGPU)
      {
        // The GPU mapper draws the whole box: the whole window counts. The fixed-point
        // mapper's image, for the record, against the same reference.
        const slicecast::testing::MapperComparison f =
          slicecast::testing::CompareMappers(window, renderer, head.Volume, gpu, fixedMapper);
        std::printf("%s%s: the fixed-point mapper's image is %.2f dB from the GPU mapper's\n",
          what.c_str(), parallel ? ", parallel" : ", perspective", f.WholePSNR);
        m.PSNR = m.WholePSNR;
      }
      const char* reference = againstGPU ? "GPU" : "fixed-point";
      const std::string label = what + (parallel ? ", parallel" : ", perspective");
      if (alone[parallel].empty())
      {
        alone[parallel] = m.Candidate;
        std::printf("%s: PSNR %.2f dB against the %s mapper (floor 33): %s\n", label.c_str(),
          m.PSNR, reference, m.PSNR >= 33.0 ? "ok" : "FAIL");
        failures += m.PSNR >= 33.0 ? 0 : 1;
        continue;
      }
      const double apart =
        slicecast::testing::PSNR(alone[parallel], m.Candidate, m.Width, m.Height);
      const bool ok =
        m.PSNR >= 33.0 && m.LitChannels > long(m.Width) * m.Height / 20 && apart < 40.0;
      std::printf("%s: PSNR %.2f dB against the %s mapper (floor 33), %.2f dB whole; %.2f dB "
                  "against the first "
                  "component alone (below 40: not the same): %s\n",
        label.c_str(), m.PSNR, reference, m.WholePSNR, apart, ok ? "ok" : "FAIL");
      failures += ok ? 0 : 1;
    }
  };

  SetFunctions(property, 0, 1.0, 0.8, 0.6, 0.4);
  check("one component", Components(head.Data, 1), false);
  SetFunctions(property, 1, 0.2, 0.5, 1.0, 0.3);
  property->SetComponentWeight(1, 0.6);
  check("two independent components", Components(head.Data, 2), false);
  SetFunctions(property, 2, 0.2, 1.0, 0.3, 0.2);
  SetFunctions(property, 3, 1.0, 0.2, 0.2, 0.25);
  property->SetComponentWeight(3, 0.8);
  check("four independent components", Components(head.Data, 4), false);
  // Shaded, each component with its own material, one with gradient opacity.
  property->ShadeOn();
  property->SetSpecular(1, 0.6);
  property->SetSpecularPower(1, 30.0);
  property->SetDiffuse(2, 0.4);
  auto ramp = vtkSmartPointer<vtkPiecewiseFunction>::New();
  ramp->AddPoint(0.0, 0.0);
  ramp->AddPoint(8.0, 1.0);
  ramp->AddPoint(255.0, 1.0);
  property->SetGradientOpacity(3, ramp);
  check("four independent components, shaded", Components(head.Data, 4), false);
  property->ShadeOff();
  property->DisableGradientOpacityOn(3);
  head.Mapper->SetBlendModeToMaximumIntensity();
  check("two independent components, maximum intensity", Components(head.Data, 2), false);
  head.Mapper->SetBlendModeToComposite();
  property->IndependentComponentsOff();
  // Dependent: function 0 gives the colour over the first component and the opacity over the
  // last.
  auto colour = vtkSmartPointer<vtkColorTransferFunction>::New();
  colour->AddRGBPoint(0.0, 0.1, 0.2, 0.8);
  colour->AddRGBPoint(128.0, 0.9, 0.4, 0.1);
  colour->AddRGBPoint(255.0, 1.0, 1.0, 0.8);
  property->SetColor(0, colour);
  check("colour and opacity from two components", Components(head.Data, 2), true);
  check("RGBA", Components(head.Data, 4), true);
  head.Mapper->SetBlendModeToMaximumIntensity();
  check("RGBA, maximum intensity", Components(head.Data, 4), true);
  head.Mapper->SetBlendModeToComposite();
  return failures == 0 ? 0 : 1;
}
