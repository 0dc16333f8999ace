// `slicecast convert`: one volume, in any format the tool reads, to VTK's XML image data
// (.vti), which ParaView and every VTK reader open (the SliceCast plugin's tests read the CT
// head so).
#ifndef SliceCast_ConvertCommand_h
#define SliceCast_ConvertCommand_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>

namespace CLI
{
class App;
}

namespace slicecast
{

struct ConvertOptions
{
  std::string Input;
  std::string Output;
  std::array<int, 3> Dimensions{ 0, 0, 0 }; // resampled to these first; 0: as read
};

/// `image` resampled linearly (vtkImageResize with a linear vtkImageInterpolator) to
/// `dimensions` voxels over the same bounds, so the spacing changes; null when it has no
/// scalars, or the result would take more than half of the machine's memory or cannot be
/// allocated.
vtkSmartPointer<vtkImageData> ResizedLinearly(
  vtkImageData* image, const std::array<int, 3>& dimensions);

/// Declares the command's options on `command` (CLI11), writing into `options`.
void AddConvertOptions(CLI::App& command, ConvertOptions& options);

/// Runs the command; returns the process exit code.
int RunConvert(const ConvertOptions& options);

} // namespace slicecast

#endif
