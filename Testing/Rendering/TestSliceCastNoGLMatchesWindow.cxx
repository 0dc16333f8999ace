// The GL-free path (vtkSliceCastVolumeMapper::RenderImage, what `slicecast render --no-gl`
// uses) and the window path give the same image. The window path goes through VTK's
// vtkOpenGLRayCastImageDisplayHelper, which draws the image as a linearly filtered texture
// whose coordinates run from the first texel centre to the last: each screen pixel x
// samples the image at (x + 1/2)(N - 1)/N texels. The test applies the same resampling to
// the GL-free image and then requires near equality (8-bit rounding in the texture unit),
// and also prints the raw PSNR.
//
// Usage: TestSliceCastNoGLMatchesWindow COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> image =
    slicecast::testing::ReadVolumeArgument(argc, argv, "COLIN27");
  if (!image)
  {
    return 1;
  }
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
    const double rawPSNR = slicecast::testing::PSNR(raw, shown, w, h);
    const double psnr =
      slicecast::testing::PSNR(slicecast::testing::AsDisplayed(rgba, 4, w, h), shown, w, h);
    long lit = 0;
    for (unsigned char c : shown)
      lit += c > 8;
    const bool ok = psnr >= 50.0 && lit > long(w) * h / 10;
    std::printf("azimuth %.0f: window vs GL-free %.2f dB raw, %.2f dB after the display "
                "helper's resampling (floor 50), %ld lit channels: %s\n",
      azimuth, rawPSNR, psnr, lit, ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
