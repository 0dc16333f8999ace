// `slicecast convert`: one volume, in any format the tool reads, to VTK's XML image data
// (.vti), which ParaView and every VTK reader open (the SliceCast plugin's tests read the CT
// head so).
#ifndef SliceCast_ConvertCommand_h
#define SliceCast_ConvertCommand_h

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
};

/// Declares the command's options on `command` (CLI11), writing into `options`.
void AddConvertOptions(CLI::App& command, ConvertOptions& options);

/// Runs the command; returns the process exit code.
int RunConvert(const ConvertOptions& options);

} // namespace slicecast

#endif
