// Our own baseline images (Testing/Data/Baseline), compared with VTK's regression-image
// test: catches any change in what the mapper draws, view by view.
//
// Usage: TestSliceCastBaseline VIEW COLIN27 CRANIUM -V BASELINE.png -T TEMPDIR
// VIEW: colin27-front | colin27-oblique-parallel | cranium-bone-side
#include "SceneSetup.h"
#include "VolumeReaders.h"

#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::fprintf(stderr, "usage: %s VIEW COLIN27 CRANIUM -V BASELINE.png -T TEMPDIR\n", argv[0]);
    return 2;
  }
  const std::string view = argv[1];
  const bool cranium = view == "cranium-bone-side";
  std::string error;
  vtkSmartPointer<vtkImageData> image = slicecast::ReadVolume(cranium ? argv[3] : argv[2], error);
  if (!image)
  {
    std::fprintf(stderr, "cannot read the data: %s\n", error.c_str());
    return 1;
  }
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetProperty(slicecast::MakeProperty(
    cranium ? slicecast::Preset::CTBone : slicecast::Preset::MRISkin, true));
  vtkSmartPointer<vtkVolumeMapper> mapper = slicecast::MakeMapper(slicecast::MapperKind::SliceCast);
  mapper->SetInputData(image);
  volume->SetMapper(mapper);
  // Odd, non-power-of-two size on purpose.
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(volume, 301, 300, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  if (view == "colin27-front")
    slicecast::SetupCamera(renderer, volume, 0.0, 0.0, false);
  else if (view == "colin27-oblique-parallel")
    slicecast::SetupCamera(renderer, volume, 35.0, 25.0, true);
  else if (cranium)
    slicecast::SetupCamera(renderer, volume, 90.0, 10.0, false);
  else
  {
    std::fprintf(stderr, "unknown view %s\n", view.c_str());
    return 2;
  }
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? 0 : 1;
}
