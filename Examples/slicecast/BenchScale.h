// `slicecast bench --scale`: the scale and latency table (BenchScale.cxx).
#ifndef SliceCast_BenchScale_h
#define SliceCast_BenchScale_h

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

} // namespace slicecast

#endif
