// Every VTK scalar type from char to double renders, and renders the same picture: the
// Colin27 head halved (0-127, so that it fits char) and cast to each type, against the
// unsigned char original. Integer types classify exactly alike (one table entry per
// value); float and double use 32768 entries over the range, so their images differ by
// rounding in the classification only. Then the wide types (int, unsigned int, 64-bit,
// double) at offsets of 1e9 to 1e13, with the functions moved with them.
//
// Usage: TestSliceCastScalarTypes COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkImageShiftScale.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

int main(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> head =
    slicecast::testing::ReadVolumeArgument(argc, argv, "COLIN27");
  if (!head)
  {
    return 1;
  }
  // The MRI preset on the halved scale.
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(17, 0.0);
  opacity->AddPoint(30, 0.12);
  opacity->AddPoint(55, 0.35);
  opacity->AddPoint(127, 0.6);
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(20, 0.55, 0.3, 0.2);
  color->AddRGBPoint(40, 0.9, 0.65, 0.5);
  color->AddRGBPoint(127, 1.0, 1.0, 1.0);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetProperty(property);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddVolume(volume);
  renderer->SetAspect(200.0 / 180.0, 1.0);

  // The same functions `offset` higher, for the data cast `offset` higher.
  auto shifted = [&](double offset) {
    auto p = vtkSmartPointer<vtkVolumeProperty>::New();
    p->DeepCopy(property);
    auto o = vtkSmartPointer<vtkPiecewiseFunction>::New();
    auto c = vtkSmartPointer<vtkColorTransferFunction>::New();
    double node[6];
    for (int i = 0; i < opacity->GetSize(); ++i)
    {
      opacity->GetNodeValue(i, node);
      o->AddPoint(node[0] + offset, node[1]);
    }
    for (int i = 0; i < color->GetSize(); ++i)
    {
      color->GetNodeValue(i, node);
      c->AddRGBPoint(node[0] + offset, node[1], node[2], node[3]);
    }
    p->SetScalarOpacity(o);
    p->SetColor(c);
    return p;
  };
  auto render = [&](int type, std::vector<unsigned char>& rgba, double offset = 0.0) {
    volume->SetProperty(offset == 0.0 ? property : shifted(offset));
    auto cast = vtkSmartPointer<vtkImageShiftScale>::New();
    cast->SetInputData(head);
    cast->SetShift(0.0);
    cast->SetScale(0.5);
    cast->SetOutputScalarType(type);
    cast->ClampOverflowOn();
    // Then the offset, added to the halved integers (which a shift before the halving would
    // round toward zero where it is negative).
    auto raise = vtkSmartPointer<vtkImageShiftScale>::New();
    raise->SetInputConnection(cast->GetOutputPort());
    raise->SetShift(offset);
    raise->SetScale(1.0);
    raise->SetOutputScalarType(type);
    auto mapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
    mapper->SetInputConnection(raise->GetOutputPort());
    volume->SetMapper(mapper);
    slicecast::SetupCamera(renderer, volume, 30.0, 20.0, false);
    auto out = vtkSmartPointer<vtkImageData>::New();
    if (!mapper->RenderImage(volume, renderer->GetActiveCamera(), 200, 180, out))
      return false;
    const auto* p = static_cast<const unsigned char*>(out->GetScalarPointer());
    rgba.assign(p, p + 200 * 180 * 4);
    return true;
  };
  auto rgb = [](const std::vector<unsigned char>& rgba) {
    std::vector<unsigned char> out(rgba.size() / 4 * 3);
    for (std::size_t i = 0; i < rgba.size() / 4; ++i)
      for (int c = 0; c < 3; ++c)
        out[i * 3 + c] = rgba[i * 4 + c];
    return out;
  };

  std::vector<unsigned char> reference;
  if (!render(VTK_UNSIGNED_CHAR, reference))
  {
    std::printf("FAIL: unsigned char does not render\n");
    return 1;
  }
  long lit = 0;
  for (unsigned char c : reference)
    lit += c > 8;
  int failures = lit > 200 * 180 / 5 ? 0 : 1;
  std::printf("unsigned char: %ld lit channels\n", lit);
  const int types[] = { VTK_CHAR, VTK_SIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT, VTK_INT,
    VTK_UNSIGNED_INT, VTK_LONG, VTK_UNSIGNED_LONG, VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG,
    VTK_ID_TYPE, VTK_FLOAT, VTK_DOUBLE };
  for (int type : types)
  {
    std::vector<unsigned char> image;
    const bool rendered = render(type, image);
    const bool floating = type == VTK_FLOAT || type == VTK_DOUBLE;
    const double psnr =
      rendered ? slicecast::testing::PSNR(rgb(reference), rgb(image), 200, 180) : 0.0;
    const double floor = floating ? 45.0 : INFINITY;
    const bool ok = rendered && psnr >= floor;
    std::printf("%s: PSNR %.2f dB against unsigned char (floor %s): %s\n",
      vtkImageScalarTypeNameMacro(type), psnr, floating ? "45" : "identical", ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  }
  // The wide types far from zero, where float32 cannot tell the values apart (they rendered
  // as a flat, mottled disc or nothing): sampled relative to the smallest value, they render
  // the same picture (integers: identical).
  const std::pair<int, double> offsets[] = { { VTK_INT, 1e9 }, { VTK_UNSIGNED_INT, 4.0e9 },
    { VTK_LONG_LONG, 1e12 }, { VTK_UNSIGNED_LONG_LONG, 1e13 }, { VTK_ID_TYPE, -1e12 },
    { VTK_DOUBLE, 1e9 }, { VTK_DOUBLE, -3.5e12 } };
  for (const auto& o : offsets)
  {
    std::vector<unsigned char> image;
    const bool rendered = render(o.first, image, o.second);
    const bool floating = o.first == VTK_DOUBLE;
    const double psnr =
      rendered ? slicecast::testing::PSNR(rgb(reference), rgb(image), 200, 180) : 0.0;
    const bool ok = rendered && psnr >= (floating ? 45.0 : INFINITY);
    std::printf("%s at an offset of %g: PSNR %.2f dB against unsigned char (floor %s): %s\n",
      vtkImageScalarTypeNameMacro(o.first), o.second, psnr, floating ? "45" : "identical",
      ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
