// AutoAdjustSampleDistances on the Colin27 head in a window. At an interactive update rate
// whose frame time no frame can meet, the image sample distance grows frame by frame, by at
// most a factor of 1.5 a frame, up to MaximumImageSampleDistance; at the still update rate
// the next frame is back at ImageSampleDistance, and its image is the one with the setting
// off; with it off, the distance never moves.
//
// Usage: TestSliceCastLevelOfDetail COLIN27
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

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

int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", what.c_str(), ok ? "ok" : "FAIL");
  failures += ok ? 0 : 1;
}

} // namespace

int main(int argc, char* argv[])
{
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
  {
    return 1;
  }
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 240, 220, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  slicecast::SetupCamera(renderer, head.Volume, 30.0, 10.0, false);
  vtkSliceCastVolumeMapper* mapper = head.Mapper;
  mapper->SetMaximumImageSampleDistance(4.0);

  // Interactive: 10000 frames a second is more than any frame can do.
  window->SetDesiredUpdateRate(10000.0);
  std::vector<double> distances;
  for (int frame = 0; frame < 8; ++frame)
  {
    window->Render();
    distances.push_back(mapper->GetLastImageSampleDistance());
  }
  bool smooth = true, grew = true;
  for (std::size_t i = 1; i < distances.size(); ++i)
  {
    smooth = smooth && distances[i] <= distances[i - 1] * 1.5 + 1e-9;
    grew = grew && distances[i] >= distances[i - 1];
  }
  std::string list;
  for (double d : distances)
    list += " " + std::to_string(d);
  Check(smooth && grew && distances.back() == 4.0 && distances[1] > 1.0,
    "interactive: the distance grows smoothly to the maximum (" + list + " )");

  // Still: back to ImageSampleDistance, and the image of a render with the setting off.
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  Check(mapper->GetLastImageSampleDistance() == mapper->GetImageSampleDistance(),
    "still: full resolution");
  slicecast::testing::MapperComparison still =
    slicecast::testing::CompareMappers(window, renderer, head.Volume, mapper, mapper);
  mapper->AutoAdjustSampleDistancesOff();
  window->SetDesiredUpdateRate(10000.0);
  for (int frame = 0; frame < 3; ++frame)
    window->Render();
  Check(mapper->GetLastImageSampleDistance() == mapper->GetImageSampleDistance(),
    "off: the distance stays");
  const slicecast::testing::MapperComparison off =
    slicecast::testing::CompareMappers(window, renderer, head.Volume, mapper, mapper);
  Check(still.Candidate == off.Candidate && still.LitChannels > 1000,
    "still frame equals the frame with it off");
  return failures == 0 ? 0 : 1;
}
