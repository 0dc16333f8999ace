/**
 * @class   vtkSliceCastImageDisplay
 * @brief   draws vtkSliceCastVolumeMapper's image into its renderer, texel on pixel
 *
 * The mapper's window frames end here: a w x h image of premultiplied RGBA bytes, drawn over
 * the renderer's viewport at a normalized depth, blended over what is there (source 1,
 * destination 1 - alpha), the depth buffer tested and left as it is. At the viewport's own
 * size each screen pixel shows its own image pixel (nearest texel); a smaller image is
 * stretched over the viewport, linearly filtered.
 *
 * This class is abstract and draws nothing: its implementation comes from an object-factory
 * override, vtkOpenGLSliceCastImageDisplay in VTK::RenderingSliceCastOpenGL2, which a
 * program initialises as it initialises VTK's own OpenGL modules (vtk_module_autoinit, or
 * importing the Python module). New() returns null where no module provides one; the mapper
 * then draws through vtkRayCastImageDisplayHelper, as vtkFixedPointVolumeRayCastMapper does,
 * with a texture of twice the image's size to keep texel on pixel. The mapper's own library
 * so needs no OpenGL.
 *
 * @sa vtkSliceCastVolumeMapper
 */
#ifndef vtkSliceCastImageDisplay_h
#define vtkSliceCastImageDisplay_h

#include "vtkObject.h"
#include "vtkRenderingSliceCastModule.h" // For export macro

class vtkRenderer;
class vtkWindow;

class VTKRENDERINGSLICECAST_EXPORT vtkSliceCastImageDisplay : public vtkObject
{
public:
  /// The override from VTK::RenderingSliceCastOpenGL2, or null where none is registered.
  static vtkSliceCastImageDisplay* New();
  vtkTypeMacro(vtkSliceCastImageDisplay, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Draws `rgba` (width x height pixels, four premultiplied bytes each, rows bottom up) over
   * ren's viewport at `depth` (normalized, 0 near to 1 far). False, with a VTK error, where
   * the renderer's window is not one the implementation can draw in.
   */
  virtual bool Draw(
    vtkRenderer* ren, int width, int height, const unsigned char* rgba, float depth) = 0;

  /// Frees what the implementation holds in `window`'s context.
  virtual void ReleaseGraphicsResources(vtkWindow* window) = 0;

protected:
  vtkSliceCastImageDisplay() = default;
  ~vtkSliceCastImageDisplay() override = default;

private:
  vtkSliceCastImageDisplay(const vtkSliceCastImageDisplay&) = delete;
  void operator=(const vtkSliceCastImageDisplay&) = delete;
};

#endif
