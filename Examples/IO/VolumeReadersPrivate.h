// Format readers behind slicecast::ReadVolume. Not installed; each returns
// nullptr and sets `error` to one line on failure, like ReadVolume itself.
#ifndef SliceCast_VolumeReadersPrivate_h
#define SliceCast_VolumeReadersPrivate_h

#include "VolumeReaders.h" // ReadProgress

#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>

namespace slicecast
{

// Catches the errors a VTK object reports (vtkErrorMacro and friends), so they
// become the one-line `error` of a failed read instead of console output.
// Keeps the first message, without its "ERROR: In file, line" preamble and
// "vtkClass (0x...): " prefix.
class ErrorCapture : public vtkCommand
{
public:
  vtkTypeMacro(ErrorCapture, vtkCommand);
  static ErrorCapture* New();

  // Observes ErrorEvent on `object` and, for an algorithm, on its executive.
  void Watch(vtkObject* object);
  void Execute(vtkObject* caller, unsigned long eventId, void* callData) override;

  std::string FirstMessage;

protected:
  ErrorCapture() = default;
};

// VolPack .den density file (DenReader.cxx).
vtkSmartPointer<vtkImageData> ReadDen(
  const std::string& path, std::string& error, const ReadProgress& progress);

// InVesalius 3 .inv3 project (InVesaliusReader.cxx).
vtkSmartPointer<vtkImageData> ReadInVesalius(
  const std::string& path, std::string& error, const ReadProgress& progress);

// Whether the data behind a MetaImage or NRRD header (raw encoding) holds the
// `imageBytes` its reader needed; VTK 9.1 does not report short data for
// these two (PayloadCheck.cxx). Sets `error` when it does not.
bool MetaImagePayloadIsComplete(
  const std::string& header, std::uint64_t imageBytes, std::string& error);
bool NrrdPayloadIsComplete(const std::string& header, std::uint64_t imageBytes, std::string& error);

// Checks made before VTK's reader sees the file (PayloadCheck.cxx), which trusts the header:
// it allocates what the header claims, and VTK 9.1's MetaIO crashes on NDims 4. A MetaImage
// header of 2 or 3 dimensions, sizes of at least 1, and image bytes that fit in its data
// (raw, or at deflate's largest ratio for compressed data, which must also inflate); a
// NIfTI-1 file's positive dims and image bytes within the file (for a .nii.gz, within
// deflate's largest ratio of its size).
// False, with `error` set, when not.
bool MetaImageHeaderIsSupported(const std::string& header, std::string& error);
bool NiftiHeaderIsSupported(const std::string& path, std::string& error);
// A NRRD header whose sizes match its dimension and whose image bytes fit in its data (raw,
// or at deflate's largest ratio for gzip).
bool NrrdHeaderIsSupported(const std::string& header, std::string& error);
// A .vti without String arrays, on which VTK 9.1's reader crashes.
bool VTIHeaderIsSupported(const std::string& path, std::string& error);
// Whether the DICOM slices of a folder can be stacked: every file named as a slice (no
// extension, .dcm, .ima) is DICOM, none is cut short, and all have the rows, columns, bits
// and samples of the first (VTK 9.1's vtkDICOMImageReader crashes on a slice of another
// size or lying Rows, and drops corrupt or empty slices without a word). Files in transfer
// syntaxes other than explicit or implicit VR little endian are left to the reader.
bool DICOMFolderIsConsistent(const std::string& folder, std::string& error);

} // namespace slicecast

#endif
