// The mapper's own settings: their defaults, set and get round trips (with the clamps), and
// PrintSelf printing each as "Name: value". No window.
//
// Usage: TestSliceCastSettings
#include "vtkSliceCastVolumeMapper.h"

#include <vtkSmartPointer.h>

#include <cstdio>
#include <sstream>
#include <string>

namespace
{

int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", what.c_str(), ok ? "ok" : "FAIL");
  failures += ok ? 0 : 1;
}

std::string Printed(vtkSliceCastVolumeMapper* m)
{
  std::ostringstream os;
  m->Print(os);
  return os.str();
}

} // namespace

int main()
{
  auto m = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  Check(m->GetLeafSize() == 8 && m->GetEarlyRayTermination() == 1 && m->GetNumberOfThreads() == 0 &&
      m->GetFixedPointNearest() == 1 && m->GetMidSlices() == 0 && m->GetPreIntegration() == 0 &&
      m->GetIntermixIntersectingGeometry() == 1 && m->GetImageSampleDistance() == 1.0 &&
      m->GetTerminationOpacity() > 0.99 && m->GetTerminationOpacity() < 1.0 &&
      m->GetAutoAdjustSampleDistances() == 1 && m->GetMinimumImageSampleDistance() == 1.0 &&
      m->GetMaximumImageSampleDistance() == 10.0 && m->GetInteractiveSampleDistance() == 2.0f &&
      m->GetSampleDistance() == 1.0f && m->GetLockSampleDistanceToInputSpacing() == 0 &&
      m->GetLastSliceStride() == 1 && m->GetLastSamplesPerSlice() == 1 &&
      m->GetFinalColorWindow() == 1.0 && m->GetFinalColorLevel() == 0.5,
    "defaults");
  const std::string defaults = Printed(m);
  for (const char* line :
    { "LeafSize: 8", "EarlyRayTermination: On", "NumberOfThreads: 0", "FixedPointNearest: On",
      "MidSlices: Off", "PreIntegration: Off", "IntermixIntersectingGeometry: On",
      "ImageSampleDistance: 1", "TerminationOpacity: ", "AutoAdjustSampleDistances: On",
      "MinimumImageSampleDistance: 1", "MaximumImageSampleDistance: 10",
      "LastImageSampleDistance: 1", " SampleDistance: 1", "InteractiveSampleDistance: 2",
      "LockSampleDistanceToInputSpacing: Off", "LastSamplesPerSlice: 1", "LastSliceStride: 1",
      "FinalColorWindow: 1", "FinalColorLevel: 0.5", "LastFrame: " })
    Check(defaults.find(line) != std::string::npos, std::string("PrintSelf has '") + line + "'");

  m->SetLeafSize(4);
  m->EarlyRayTerminationOff();
  m->SetNumberOfThreads(3);
  m->FixedPointNearestOff();
  m->MidSlicesOn();
  m->PreIntegrationOn();
  m->IntermixIntersectingGeometryOff();
  m->SetImageSampleDistance(2.5);
  m->SetTerminationOpacity(0.9);
  m->AutoAdjustSampleDistancesOff();
  m->SetMinimumImageSampleDistance(2.0);
  m->SetMaximumImageSampleDistance(6.0);
  m->SetInteractiveSampleDistance(3.0);
  m->SetSampleDistance(0.25);
  m->LockSampleDistanceToInputSpacingOn();
  m->SetFinalColorWindow(-0.75);
  m->SetFinalColorLevel(0.25);
  Check(m->GetAutoAdjustSampleDistances() == 0 && m->GetMinimumImageSampleDistance() == 2.0 &&
      m->GetMaximumImageSampleDistance() == 6.0 && m->GetInteractiveSampleDistance() == 3.0f &&
      m->GetSampleDistance() == 0.25f && m->GetLockSampleDistanceToInputSpacing() == 1 &&
      m->GetFinalColorWindow() == -0.75 && m->GetFinalColorLevel() == 0.25,
    "set and get, level of detail, sample distances and window/level");
  Check(m->GetLeafSize() == 4 && m->GetEarlyRayTermination() == 0 && m->GetNumberOfThreads() == 3 &&
      m->GetFixedPointNearest() == 0 && m->GetMidSlices() == 1 && m->GetPreIntegration() == 1 &&
      m->GetIntermixIntersectingGeometry() == 0 && m->GetImageSampleDistance() == 2.5 &&
      m->GetTerminationOpacity() == 0.9,
    "set and get");
  const std::string set = Printed(m);
  for (const char* line :
    { "LeafSize: 4", "EarlyRayTermination: Off", "NumberOfThreads: 3", "FixedPointNearest: Off",
      "MidSlices: On", "PreIntegration: On", "IntermixIntersectingGeometry: Off",
      "ImageSampleDistance: 2.5", "TerminationOpacity: 0.9", "AutoAdjustSampleDistances: Off",
      "MinimumImageSampleDistance: 2", "MaximumImageSampleDistance: 6",
      "InteractiveSampleDistance: 3", " SampleDistance: 0.25",
      "LockSampleDistanceToInputSpacing: On", "FinalColorWindow: -0.75", "FinalColorLevel: 0.25" })
    Check(set.find(line) != std::string::npos, std::string("PrintSelf has '") + line + "'");

  m->SetNumberOfThreads(1000);
  m->SetImageSampleDistance(0.0);
  m->SetTerminationOpacity(2.0);
  m->SetIntermixIntersectingGeometry(5);
  m->SetLockSampleDistanceToInputSpacing(3);
  Check(m->GetNumberOfThreads() == 256 && m->GetImageSampleDistance() == 0.1 &&
      m->GetTerminationOpacity() == 1.0 && m->GetIntermixIntersectingGeometry() == 1 &&
      m->GetLockSampleDistanceToInputSpacing() == 1,
    "clamps");
  return failures == 0 ? 0 : 1;
}
