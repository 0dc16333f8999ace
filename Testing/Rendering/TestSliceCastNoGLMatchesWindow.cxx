// The GL-free path (vtkSliceCastVolumeMapper::RenderImage, what `slicecast render --no-gl`
// uses) and the window path give the same image: at ImageSampleDistance 1 the mapper draws
// the engine's image texel on pixel, so the two agree to 60 dB or more. At
// ImageSampleDistance 2 the half-size image is stretched over the window, a coarser image of
// the same head. Both displays: VTK::RenderingSliceCastOpenGL2's (a texture of the image's
// size, drawn nearest), then, with that override disabled in VTK's object factory, VTK's
// display helper (which on its own would resample the image between texels; the mapper
// hands it a texture of twice the size).
//
// Usage: TestSliceCastNoGLMatchesWindow COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastImageDisplay.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <cstdio>
#include <string>
#include <vector>

namespace
{

// The window against RenderImage, texel on pixel and stretched, from a fresh mapper whose
// GetImageDisplay must be of class `display` ("(none)": no display, the helper drew).
int CompareWindow(vtkImageData* image, const char* display)
{
  auto mapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  mapper->SetInputData(image);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(slicecast::MakeProperty(slicecast::Preset::MRISkin, true));
  const int w = 257, h = 203;
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(volume, w, h, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  int failures = 0;
  for (const double azimuth : { 0.0, 65.0 })
  {
    slicecast::SetupCamera(renderer, volume, azimuth, 10.0, azimuth > 0.0);
    window->Render();
    const std::vector<unsigned char> shown = slicecast::ReadPixels(window);
    auto output = vtkSmartPointer<vtkImageData>::New();
    if (!mapper->RenderImage(volume, renderer->GetActiveCamera(), w, h, output))
    {
      std::printf("FAIL: RenderImage\n");
      return 1;
    }
    const auto* rgba = static_cast<const unsigned char*>(output->GetScalarPointer());
    std::vector<unsigned char> raw(std::size_t(w) * h * 3);
    for (std::size_t i = 0; i < raw.size() / 3; ++i)
      for (int c = 0; c < 3; ++c)
        raw[i * 3 + c] = rgba[i * 4 + c];
    const double psnr = slicecast::testing::PSNR(raw, shown, w, h);
    long lit = 0;
    for (unsigned char c : shown)
      lit += c > 8;
    bool ok = psnr >= 60.0 && lit > long(w) * h / 10;
    std::printf("%s, azimuth %.0f: window vs GL-free %.2f dB (floor 60), %ld lit channels: %s\n",
      display, azimuth, psnr, lit, ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
    mapper->SetImageSampleDistance(2.0);
    mapper->AutoAdjustSampleDistancesOff();
    window->Render();
    const double coarse = slicecast::testing::PSNR(shown, slicecast::ReadPixels(window), w, h);
    mapper->SetImageSampleDistance(1.0);
    mapper->AutoAdjustSampleDistancesOn();
    ok = coarse > 25.0 && coarse < 50.0;
    std::printf("%s, azimuth %.0f: ImageSampleDistance 2, stretched: %.2f dB against it: %s\n",
      display, azimuth, coarse, ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  }
  vtkSliceCastImageDisplay* drew = mapper->GetImageDisplay();
  const bool named = std::string(drew ? drew->GetClassName() : "(none)") == display;
  std::printf("the display is %s: %s\n", display, named ? "ok" : "FAIL");
  return failures + (named ? 0 : 1);
}

} // namespace

int main(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> image =
    slicecast::testing::ReadVolumeArgument(argc, argv, "COLIN27");
  if (!image)
  {
    return 1;
  }
  int failures = CompareWindow(image, "vtkOpenGLSliceCastImageDisplay");
  // Without the override: the display helper.
  vtkObjectFactory::SetAllEnableFlags(0, "vtkSliceCastImageDisplay");
  failures += CompareWindow(image, "(none)");
  return failures == 0 ? 0 : 1;
}
