// SampleDistance and InteractiveSampleDistance on the Colin27 head (1 mm voxels) in a window,
// seen obliquely, so that its rays cross the slices 1.1 (centre) to 1.5 mm (corners) apart. As in
// vtkFixedPointVolumeRayCastMapper, still frames sample at most SampleDistance apart and
// interactive frames (AutoAdjustSampleDistances on, the allocated render time below one
// second) at most InteractiveSampleDistance apart: below the slices' spacing the rays also
// sample between the slices, above twice it they skip slices. Minimum and
// MaximumImageSampleDistance are both 1, so that the image sample distance stays 1 and the
// sampling along the rays is the only difference between the frames.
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
  int PerSlice = 0, Stride = 0;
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
    f.PerSlice = mapper->GetLastSamplesPerSlice();
    f.Stride = mapper->GetLastSliceStride();
    f.Distance = mapper->GetLastImageSampleDistance();
    f.Samples = mapper->GetLastSampleCount();
    return f;
  };
  auto describe = [](const char* what, const Frame& f, const Frame& still) {
    std::printf("%s: %d sample(s) per spacing, stride %d, %.2f of the still frame's samples\n",
      what, f.PerSlice, f.Stride, double(f.Samples) / still.Samples);
  };
  const double interactive = 10000.0, still = 0.0001;

  // Still, the default SampleDistance 1: the slices lie about 1.1 apart along the rays, so
  // two samples per spacing.
  const Frame full = render(still);
  describe("still, SampleDistance 1", full, full);
  Check(full.PerSlice == 2 && full.Stride == 1 && full.Distance == 1.0,
    "still: samples between the slices");

  // SampleDistance 0 or less: one sample per slice, about half the samples.
  mapper->SetSampleDistance(0.0f);
  const Frame slices = render(still);
  describe("still, SampleDistance 0", slices, full);
  Check(slices.PerSlice == 1 && slices.Stride == 1 && slices.Samples < full.Samples * 0.6,
    "still, SampleDistance 0: one sample per slice");
  mapper->SetSampleDistance(1.0f);

  // Interactive, the default 2: one sample per slice (the slices lie less than 2 apart, and
  // more than 1), close to the still image, not the same.
  const Frame two = render(interactive);
  describe("interactive, InteractiveSampleDistance 2", two, full);
  const double psnr = slicecast::testing::PSNR(full.Pixels, two.Pixels, w, h);
  std::printf("   PSNR %.2f dB against the still frame\n", psnr);
  Check(two.PerSlice == 1 && two.Stride == 1 && two.Distance == 1.0 && two.Pixels == slices.Pixels,
    "interactive, 2: one sample per slice, the image of SampleDistance 0");
  Check(psnr > 30.0 && psnr < 60.0, "interactive, 2: close to the still image, not the same");

  // 4: more than twice the largest spacing, every second slice; 1: the still frame's sampling
  // and image.
  mapper->SetInteractiveSampleDistance(4.0f);
  const Frame four = render(interactive);
  describe("interactive, InteractiveSampleDistance 4", four, full);
  Check(four.Stride == 2 && four.Samples < two.Samples * 0.6, "interactive, 4: every second slice");
  mapper->SetInteractiveSampleDistance(1.0f);
  const Frame one = render(interactive);
  Check(one.PerSlice == 2 && one.Pixels == full.Pixels, "interactive, 1: the still image");

  // MidSlices are for still frames only: the interactive frame is the one without them.
  mapper->SetInteractiveSampleDistance(2.0f);
  mapper->MidSlicesOn();
  const Frame mid = render(interactive);
  Check(mid.PerSlice == 1 && mid.Pixels == two.Pixels && mid.Samples == two.Samples,
    "interactive with MidSlices: without them");
  mapper->SetSampleDistance(0.0f);
  const Frame midStill = render(still);
  Check(midStill.PerSlice == 2 && midStill.Pixels == full.Pixels,
    "still with MidSlices and SampleDistance 0: two samples per spacing, as at SampleDistance 1");
  mapper->MidSlicesOff();
  mapper->SetSampleDistance(1.0f);

  // LockSampleDistanceToInputSpacing: half the mean spacing (a volume of more than a million
  // voxels), 0.5: up to four samples per spacing (the corners'); interactive, twice that: the
  // still image of SampleDistance 1.
  mapper->LockSampleDistanceToInputSpacingOn();
  const Frame locked = render(still);
  describe("still, locked to the spacing", locked, full);
  Check(
    locked.PerSlice == 4 && locked.Samples > full.Samples * 1.3, "locked: half the spacing apart");
  const Frame lockedInteractive = render(interactive);
  Check(lockedInteractive.PerSlice == 2 && lockedInteractive.Pixels == full.Pixels,
    "locked, interactive: the spacing apart, the still image of SampleDistance 1");
  Check(mapper->GetSampleDistance() == 1.0f && mapper->GetInteractiveSampleDistance() == 2.0f,
    "locked: SampleDistance and InteractiveSampleDistance as they were set");
  mapper->LockSampleDistanceToInputSpacingOff();

  // AutoAdjustSampleDistances off: InteractiveSampleDistance is never used, as in the
  // fixed-point mapper.
  mapper->AutoAdjustSampleDistancesOff();
  const Frame off = render(interactive);
  Check(off.PerSlice == 2 && off.Pixels == full.Pixels,
    "AutoAdjustSampleDistances off: the still image");
  Check(full.Samples > 100000, "the head is drawn");
  return failures == 0 ? 0 : 1;
}
