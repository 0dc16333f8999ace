// A program outside SliceCast, built against its installed CMake package (or a VTK that
// carries it as a remote module): renders a small procedural sphere with
// vtkSliceCastVolumeMapper twice, once with no window (RenderImage) and once in an offscreen
// vtkRenderWindow, and checks that both images show it: a lit centre and a black corner.
// Exits non-zero otherwise, or when the mapper reports an error. It times the renders with
// vtkTimerLog, of a VTK module (CommonSystem) that only the program's own find_package(VTK)
// asks for.
#include "vtkSliceCastImageDisplay.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTimerLog.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <string>

namespace
{
constexpr int VolumeSize = 32;
constexpr int ImageSize = 64;

// A solid ball of value 200 and radius 12 voxels in the middle of a 32^3 block of zeros.
void MakeSphere(vtkImageData* image)
{
  image->SetDimensions(VolumeSize, VolumeSize, VolumeSize);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxels = static_cast<unsigned char*>(image->GetScalarPointer());
  const double centre = (VolumeSize - 1) / 2.0;
  for (int z = 0; z < VolumeSize; ++z)
  {
    for (int y = 0; y < VolumeSize; ++y)
    {
      for (int x = 0; x < VolumeSize; ++x)
      {
        const double dx = x - centre, dy = y - centre, dz = z - centre;
        *voxels++ = dx * dx + dy * dy + dz * dz <= 12.0 * 12.0 ? 200 : 0;
      }
    }
  }
}

// Whether pixel (x, y) of an image of unsigned char scalars has any non-zero colour channel.
bool IsLit(vtkImageData* image, int x, int y)
{
  auto* pixel = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
  return pixel[0] != 0 || pixel[1] != 0 || pixel[2] != 0;
}

bool Check(const char* what, vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != ImageSize || dims[1] != ImageSize || image->GetScalarType() != VTK_UNSIGNED_CHAR ||
    image->GetNumberOfScalarComponents() < 3)
  {
    std::fprintf(
      stderr, "%s: expected a %dx%d unsigned char RGB(A) image\n", what, ImageSize, ImageSize);
    return false;
  }
  auto* centre =
    static_cast<unsigned char*>(image->GetScalarPointer(ImageSize / 2, ImageSize / 2, 0));
  std::printf("%s: centre pixel %d %d %d\n", what, centre[0], centre[1], centre[2]);
  bool ok = true;
  if (!IsLit(image, ImageSize / 2, ImageSize / 2))
  {
    std::fprintf(stderr, "%s: the centre pixel is black, the sphere was not drawn\n", what);
    ok = false;
  }
  if (IsLit(image, 0, 0))
  {
    std::fprintf(stderr, "%s: the corner pixel is not black\n", what);
    ok = false;
  }
  return ok;
}

void CountError(vtkObject*, unsigned long, void* clientData, void*)
{
  ++*static_cast<int*>(clientData);
}
}

int main()
{
  vtkNew<vtkImageData> sphere;
  MakeSphere(sphere);

  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(200.0, 1.0, 0.9, 0.8);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(200.0, 0.5);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();

  int errors = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(CountError);
  onError->SetClientData(&errors);

  vtkNew<vtkSliceCastVolumeMapper> mapper;
  mapper->AddObserver(vtkCommand::ErrorEvent, onError);
  mapper->SetInputData(sphere);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  renderer->GetActiveCamera()->Azimuth(30.0);
  renderer->GetActiveCamera()->Elevation(20.0);
  renderer->ResetCamera();

  // 1. No window: the mapper's own image, premultiplied RGBA.
  vtkNew<vtkImageData> noGL;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  bool ok = mapper->RenderImage(volume, renderer->GetActiveCamera(), ImageSize, ImageSize, noGL);
  timer->StopTimer();
  std::printf("RenderImage: %.1f ms\n", 1000.0 * timer->GetElapsedTime());
  if (!ok)
  {
    std::fprintf(stderr, "RenderImage failed\n");
  }
  else
  {
    ok = Check("RenderImage", noGL);
  }

  // 2. An offscreen window: the image drawn by VTK::RenderingSliceCastOpenGL2's display.
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(ImageSize, ImageSize);
  window->AddRenderer(renderer);
  timer->StartTimer();
  window->Render();
  timer->StopTimer();
  std::printf("vtkRenderWindow: %.1f ms\n", 1000.0 * timer->GetElapsedTime());
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  ok = Check("vtkRenderWindow", grab->GetOutput()) && ok;
  vtkSliceCastImageDisplay* display = mapper->GetImageDisplay();
  if (!display || std::string(display->GetClassName()) != "vtkOpenGLSliceCastImageDisplay")
  {
    std::fprintf(stderr, "the window's frame was not drawn by vtkOpenGLSliceCastImageDisplay\n");
    ok = false;
  }

  if (errors > 0)
  {
    std::fprintf(stderr, "the mapper reported %d error(s)\n", errors);
    ok = false;
  }
  std::printf("%s\n", ok ? "SliceCast downstream: OK" : "SliceCast downstream: FAILED");
  return ok ? 0 : 1;
}
