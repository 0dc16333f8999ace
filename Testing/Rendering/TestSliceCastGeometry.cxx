// The mapper's geometry and settings against vtkFixedPointVolumeRayCastMapper on the
// Colin27 head: the vtkVolume's matrix, a viewport that is part of the window, the scalar
// opacity unit distance, a gray colour function and ImageSampleDistance; and the image's
// direction matrix (which the fixed-point mapper ignores) against the same placement given
// by the vtkVolume's matrix.
//
// Usage: TestSliceCastGeometry COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkColorTransferFunction.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkVolume.h>

#include <cstdio>
#include <string>

namespace
{

int failures = 0;

void Report(const std::string& what, const slicecast::testing::MapperComparison& m, double floor)
{
  const bool ok = m.PSNR >= floor && m.LitChannels > long(m.Width) * m.Height / 20;
  std::printf("%s: PSNR %.2f dB off the box silhouette (floor %.1f), %.2f dB whole, %ld lit: %s\n",
    what.c_str(), m.PSNR, floor, m.WholePSNR, m.LitChannels, ok ? "ok" : "FAIL");
  failures += ok ? 0 : 1;
}

} // namespace

int main(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> head =
    slicecast::testing::ReadVolumeArgument(argc, argv, "COLIN27");
  if (!head)
  {
    return 1;
  }
  auto ours = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  vtkSmartPointer<vtkVolumeMapper> fixedMapper =
    slicecast::MakeMapper(slicecast::MapperKind::FixedPoint);
  auto* fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(fixedMapper);
  ours->SetInputData(head);
  fixed->SetInputData(head);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetProperty(slicecast::MakeProperty(slicecast::Preset::MRISkin, true));
  volume->SetMapper(ours);
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(volume, 320, 280, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  using slicecast::testing::CompareMappers;

  // The vtkVolume's matrix: rotated, moved and stretched.
  volume->SetOrientation(15.0, -20.0, 30.0);
  volume->SetPosition(10.0, -5.0, 3.0);
  volume->SetScale(1.1, 0.9, 1.0);
  for (bool parallel : { false, true })
  {
    slicecast::SetupCamera(renderer, volume, 20.0, 10.0, parallel);
    Report(std::string("volume matrix, ") + (parallel ? "parallel" : "perspective"),
      CompareMappers(window, renderer, volume, fixed, ours), 35.0);
  }
  volume->SetOrientation(0.0, 0.0, 0.0);
  volume->SetPosition(0.0, 0.0, 0.0);
  volume->SetScale(1.0, 1.0, 1.0);

  // A viewport that is part of the window.
  renderer->SetViewport(0.1, 0.15, 0.8, 0.95);
  for (bool parallel : { false, true })
  {
    slicecast::SetupCamera(renderer, volume, -35.0, 20.0, parallel);
    Report(std::string("part viewport, ") + (parallel ? "parallel" : "perspective"),
      CompareMappers(window, renderer, volume, fixed, ours), 35.0);
  }
  renderer->SetViewport(0.0, 0.0, 1.0, 1.0);

  // Scalar opacity unit distance.
  slicecast::SetupCamera(renderer, volume, 60.0, -10.0, false);
  volume->GetProperty()->SetScalarOpacityUnitDistance(3.0);
  Report("unit distance 3", CompareMappers(window, renderer, volume, fixed, ours), 35.0);
  volume->GetProperty()->SetScalarOpacityUnitDistance(1.0);

  // ImageSampleDistance 2 in both mappers.
  ours->SetImageSampleDistance(2.0);
  fixed->SetImageSampleDistance(2.0);
  Report("image sample distance 2", CompareMappers(window, renderer, volume, fixed, ours), 35.0);
  ours->SetImageSampleDistance(1.0);
  fixed->SetImageSampleDistance(1.0);

  // A gray colour function: against the fixed-point mapper, and against an RGB function
  // with equal channels (the same picture).
  auto gray = vtkSmartPointer<vtkPiecewiseFunction>::New();
  gray->AddPoint(0.0, 0.0);
  gray->AddPoint(80.0, 0.7);
  gray->AddPoint(255.0, 1.0);
  auto same = vtkSmartPointer<vtkColorTransferFunction>::New();
  same->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  same->AddRGBPoint(80.0, 0.7, 0.7, 0.7);
  same->AddRGBPoint(255.0, 1.0, 1.0, 1.0);
  volume->GetProperty()->SetColor(gray);
  Report("gray colour", CompareMappers(window, renderer, volume, fixed, ours), 35.0);
  const std::vector<unsigned char> grayImage =
    CompareMappers(window, renderer, volume, ours, ours).Candidate;
  volume->GetProperty()->SetColor(same);
  const slicecast::testing::MapperComparison rgb =
    CompareMappers(window, renderer, volume, ours, ours);
  const double grayVsRGB =
    slicecast::testing::PSNR(grayImage, rgb.Candidate, rgb.Width, rgb.Height);
  std::printf("gray vs equal-channel RGB: PSNR %.2f dB (floor 60): %s\n", grayVsRGB,
    grayVsRGB >= 60.0 ? "ok" : "FAIL");
  failures += grayVsRGB >= 60.0 ? 0 : 1;
  volume->SetProperty(slicecast::MakeProperty(slicecast::Preset::MRISkin, true));

  // The direction matrix: a rotated image renders where a vtkVolume matrix with the same
  // rotation and origin puts the unrotated one.
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->RotateWXYZ(35.0, 0.3, 1.0, 0.2);
  auto direction = vtkSmartPointer<vtkMatrix3x3>::New();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      direction->SetElement(r, c, transform->GetMatrix()->GetElement(r, c));
  auto oriented = vtkSmartPointer<vtkImageData>::New();
  oriented->ShallowCopy(head);
  oriented->SetOrigin(12.0, -7.0, 4.0);
  oriented->SetDirectionMatrix(direction);
  auto orientedMapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  orientedMapper->SetInputData(oriented);
  auto placed = vtkSmartPointer<vtkMatrix4x4>::New();
  placed->DeepCopy(transform->GetMatrix());
  placed->SetElement(0, 3, 12.0);
  placed->SetElement(1, 3, -7.0);
  placed->SetElement(2, 3, 4.0);
  auto placedVolume = vtkSmartPointer<vtkVolume>::New();
  placedVolume->SetUserMatrix(placed);
  placedVolume->SetProperty(volume->GetProperty());
  placedVolume->SetMapper(ours);
  renderer->RemoveVolume(volume);
  renderer->AddVolume(placedVolume);
  slicecast::SetupCamera(renderer, placedVolume, 25.0, 15.0, false);
  window->Render();
  const std::vector<unsigned char> byMatrix = slicecast::ReadPixels(window);
  renderer->RemoveVolume(placedVolume);
  volume->SetMapper(orientedMapper);
  renderer->AddVolume(volume);
  window->Render();
  const std::vector<unsigned char> byDirection = slicecast::ReadPixels(window);
  const double directionPSNR = slicecast::testing::PSNR(byMatrix, byDirection, 320, 280);
  long lit = 0;
  for (unsigned char c : byMatrix)
    lit += c > 8;
  const bool directionOk = directionPSNR >= 60.0 && lit > 320 * 280 / 20;
  std::printf(
    "direction matrix vs the same placement by the volume matrix: PSNR %.2f dB (floor 60), "
    "%ld lit: %s\n",
    directionPSNR, lit, directionOk ? "ok" : "FAIL");
  failures += directionOk ? 0 : 1;

  std::printf("%d failure%s\n", failures, failures == 1 ? "" : "s");
  return failures == 0 ? 0 : 1;
}
