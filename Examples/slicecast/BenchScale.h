// `slicecast bench --scale`: the scale and latency table (BenchScale.cxx).
#ifndef SliceCast_BenchScale_h
#define SliceCast_BenchScale_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace slicecast
{

struct BenchOptions;

/// For a CT-sized 16-bit volume (the CT head resampled to 512 x 512 x 432) and the
/// Visible-Human-sized phantom (both divided by the options' PhantomShrink), unshaded and shaded,
/// per thread count of the options, each mapper from fresh: the first frame after loading (octree,
/// gradients), the median of six frames after it, the first frame after a transfer-function edit,
/// and the heap memory in use that the first frame and the six after it added, in bytes per
/// voxel. Writes scale.jsonl and
/// scale.md into the output folder and prints the table; returns the exit code.
int RunScaleTable(const BenchOptions& options);

/// The CT head (16-bit, 256 x 256 x 108 of 0.96 x 0.96 x 1.5 mm) resampled linearly to CT
/// size, 512 x 512 x 432 (0.48 x 0.48 x 0.37 mm), each dimension divided by `shrink`; null, with
/// `error`, when it cannot be read.
vtkSmartPointer<vtkImageData> CTSized(int shrink, std::string& error);

} // namespace slicecast

#endif
