// SliceCast volume readers: one call that turns a file or a folder into a
// vtkImageData for the renderer.
//
// Every reader returns a fresh image with exactly one point-scalar array, in
// the scalar type the file stores (no rescaling, no casting), with origin and
// spacing taken from the file. Dimensions are X x Y x Z with X fastest.
//
// Formats and what they yield:
//   .nii .nii.gz    vtkNIFTIImageReader; the reader's image as is: origin 0,
//                   spacing from pixdim, the qform/sform is not applied.
//   .mhd .mha       vtkMetaImageReader (TransformMatrix not applied)
//   .vti            vtkXMLImageDataReader
//   .nrrd .nhdr     vtkNrrdReader (raw, ascii, gzip); as in VTK, a first axis
//                   of 9 samples or fewer is read as vector components
//   folder          vtkDICOMImageReader on every DICOM file in the folder; its
//                   layout as is (rows flipped to VTK's bottom-up order,
//                   slices from the highest position down: a half turn about
//                   x), origin 0, in-plane spacing in x, y order
//   .den            VolPack density file (uint8, 62-byte header of shorts,
//                   either byte order); origin 0, spacing 1 (voxel units)
//   .inv3           InVesalius 3 project (gzipped tar): */matrix.dat with the
//                   shape, dtype and spacing of */main.plist; the plist's
//                   window_width and window_level are kept as one-value field
//                   data arrays named "WindowWidth" and "WindowLevel"
//
// Failures: VTK readers' errors are caught with ErrorEvent observers (on the
// reader, its executive and, for .vti, its XML parser) and become `error`
// instead of console output. VTK 9.1 reports no error for MetaImage or raw
// NRRD data that is cut short, so ReadVolume checks the data file's size
// itself. Warnings, vtkGenericWarningMacro output and MetaIO's own messages
// on std::cerr still print.
//
// Limits: the whole volume is read into memory; .inv3 matrices are assumed
// little-endian (numpy's layout on the x86 machines InVesalius runs on);
// a folder is read as one DICOM series, with no series selection.
#ifndef SliceCast_VolumeReaders_h
#define SliceCast_VolumeReaders_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>

namespace slicecast
{

// Told the fraction of a read done so far, 0 to 1, while it runs (on the
// calling thread): VTK's readers report it through ProgressEvent, the
// InVesalius reader by the compressed bytes read; a read that succeeds ends
// with 1.
using ReadProgress = std::function<void(double)>;

// Reads a volume file or folder into a new vtkImageData with one point-scalar
// array. Returns nullptr and sets `error` to a one-line reason on failure
// (missing file, unknown format, corrupt header, truncated data). `progress`,
// where given, hears how far the read is.
vtkSmartPointer<vtkImageData> ReadVolume(
  const std::string& path, std::string& error, const ReadProgress& progress = {});

// Lists the formats for --help text.
std::string SupportedVolumeFormats();

} // namespace slicecast

#endif
