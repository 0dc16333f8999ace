/**
 * @class   vtkOpenGLSliceCastImageDisplay
 * @brief   OpenGL implementation of vtkSliceCastImageDisplay
 *
 * Uploads the image as a texture of its own size and draws it as one quad over the viewport:
 * nearest-filtered at the viewport's size, so that each screen pixel shows its own image
 * pixel; linearly filtered when stretched, its first and last texel centres on the
 * viewport's edges as vtkRayCastImageDisplayHelper draws them for the fixed-point mapper.
 * Premultiplied blending, the depth buffer tested and not written, and the blend and depth
 * state restored afterwards.
 */
#ifndef vtkOpenGLSliceCastImageDisplay_h
#define vtkOpenGLSliceCastImageDisplay_h

#include "vtkRenderingSliceCastOpenGL2Module.h" // For export macro
#include "vtkSliceCastImageDisplay.h"

class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkTextureObject;

class VTKRENDERINGSLICECASTOPENGL2_EXPORT vtkOpenGLSliceCastImageDisplay
  : public vtkSliceCastImageDisplay
{
public:
  static vtkOpenGLSliceCastImageDisplay* New();
  vtkTypeMacro(vtkOpenGLSliceCastImageDisplay, vtkSliceCastImageDisplay);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  bool Draw(
    vtkRenderer* ren, int width, int height, const unsigned char* rgba, float depth) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkOpenGLSliceCastImageDisplay();
  ~vtkOpenGLSliceCastImageDisplay() override;

private:
  vtkOpenGLSliceCastImageDisplay(const vtkOpenGLSliceCastImageDisplay&) = delete;
  void operator=(const vtkOpenGLSliceCastImageDisplay&) = delete;

  vtkTextureObject* Texture;
  vtkOpenGLVertexArrayObject* VAO;
  vtkShaderProgram* Program = nullptr; // the shader cache's; the VAO is bound to it
};

#endif
