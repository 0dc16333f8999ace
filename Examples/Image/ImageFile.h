// Image files for the slicecast tool and the image tests: RGB bytes in and out.
//
// Two back ends, chosen when SliceCast is configured (SLICECAST_USE_OPENIMAGEIO):
// - OpenImageIO, the default with Debian's VTK: any format OpenImageIO writes, chosen by
//   the file's extension.
// - VTK's own vtkPNGReader / vtkPNGWriter, the default with the OSMesa VTK of
//   scripts/build-osmesa-vtk.sh: PNG only. Debian's OpenImageIO links ffmpeg and OpenCV,
//   which load the X libraries; a headless build must not.
#ifndef SliceCast_ImageFile_h
#define SliceCast_ImageFile_h

#include <string>
#include <vector>

namespace slicecast
{

/// Writes an image of `channels` bytes a pixel (3 or 4; only the first three are written),
/// rows bottom to top as VTK and the engine keep them. False, with `error` set, when it
/// cannot.
bool WriteImageFile(const std::string& path, const unsigned char* pixels, int width, int height,
  int channels, std::string& error);

/// Reads an image of three or more channels into RGB bytes, rows bottom to top. False, with
/// `error` set, when it cannot.
bool ReadImageFile(const std::string& path, std::vector<unsigned char>& rgb, int& width,
  int& height, std::string& error);

/// Whether this build can write the format that `path`'s extension names; false, with
/// `error` set, when it cannot (so that a tool can say so before a long render).
bool CanWriteImageFile(const std::string& path, std::string& error);

/// Which back end this build uses: "OpenImageIO" or "VTK PNG".
const char* ImageFileBackend();

} // namespace slicecast

#endif
