// InteractiveSampleDistance on the Colin27 head in a window: used exactly in interactive
// frames with AutoAdjustSampleDistances on (the allocated render time below one second), as
// in vtkFixedPointVolumeRayCastMapper, where it replaces the ray step; here it is the stride
// in slices. Minimum and MaximumImageSampleDistance are both 1, so that the image sample
// distance stays 1 and the stride is the only difference between the frames.
//
// Usage: TestSliceCastInteractiveSampleDistance COLIN27
#include "ImageComparison.h"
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

struct Frame
{
  std::vector<unsigned char> Pixels;
  int Stride = 0;
  double Distance = 0.0;
  unsigned long long Samples = 0;
};

} // namespace

int main(int argc, char* argv[])
{
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
  {
    return 1;
  }
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 241, 223, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  slicecast::SetupCamera(renderer, head.Volume, 25.0, 15.0, false);
  vtkSliceCastVolumeMapper* mapper = head.Mapper;
  mapper->SetMinimumImageSampleDistance(1.0);
  mapper->SetMaximumImageSampleDistance(1.0);
  const int w = window->GetSize()[0], h = window->GetSize()[1];

  auto render = [&](double rate) {
    window->SetDesiredUpdateRate(rate);
    window->Render();
    Frame f;
    f.Pixels = slicecast::ReadPixels(window);
    f.Stride = mapper->GetLastSliceStride();
    f.Distance = mapper->GetLastImageSampleDistance();
    f.Samples = mapper->GetLastSampleCount();
    return f;
  };
  const double interactive = 10000.0, still = 0.0001;

  // Still frames sample every slice, whatever InteractiveSampleDistance is.
  const Frame full = render(still);
  Check(full.Stride == 1 && full.Distance == 1.0, "still: every slice");

  // Interactive, the default 2: every second slice, about half the samples, a close image that
  // is not the still one.
  const Frame two = render(interactive);
  const double ratio = double(two.Samples) / full.Samples;
  const double psnr = slicecast::testing::PSNR(full.Pixels, two.Pixels, w, h);
  std::printf("interactive, stride 2: %.2f of the still frame's samples, PSNR %.2f dB against it\n",
    ratio, psnr);
  Check(two.Stride == 2 && two.Distance == 1.0,
    "interactive: the default 2 samples every second slice");
  Check(ratio > 0.4 && ratio < 0.6, "interactive, stride 2: about half the samples");
  Check(
    psnr > 25.0 && psnr < 45.0, "interactive, stride 2: close to the still image, not the same");

  // 3 rounds to every third slice; 1.4 rounds to every slice, and that frame is the still one.
  mapper->SetInteractiveSampleDistance(3.0);
  const Frame three = render(interactive);
  Check(three.Stride == 3 && three.Samples < two.Samples, "interactive, 3: every third slice");
  mapper->SetInteractiveSampleDistance(1.4);
  const Frame one = render(interactive);
  Check(
    one.Stride == 1 && one.Pixels == full.Pixels, "interactive, 1.4: every slice, the still image");

  // MidSlices are left out of interactive frames with a stride, as the fixed-point mapper
  // gives up quality there: the image is the one without them.
  mapper->SetInteractiveSampleDistance(2.0);
  mapper->MidSlicesOn();
  const Frame mid = render(interactive);
  Check(mid.Stride == 2 && mid.Pixels == two.Pixels && mid.Samples == two.Samples,
    "interactive with MidSlices: stride 2 without mid-slice samples");
  const Frame midStill = render(still);
  Check(
    midStill.Stride == 1 && midStill.Samples > full.Samples, "still with MidSlices: they are back");
  mapper->MidSlicesOff();

  // AutoAdjustSampleDistances off: never used, as in the fixed-point mapper.
  mapper->AutoAdjustSampleDistancesOff();
  const Frame off = render(interactive);
  Check(off.Stride == 1 && off.Pixels == full.Pixels,
    "AutoAdjustSampleDistances off: every slice, the still image");
  Check(full.Samples > 100000, "the head is drawn");
  return failures == 0 ? 0 : 1;
}
