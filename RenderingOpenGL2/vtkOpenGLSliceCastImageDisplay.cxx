#include "vtkOpenGLSliceCastImageDisplay.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkOpenGLSliceCastImageDisplay);

namespace
{

const char* const VertexShader = "//VTK::System::Dec\n"
                                 "in vec4 vertexMC;\n"
                                 "in vec2 tcoordMC;\n"
                                 "out vec2 tcoordVC;\n"
                                 "void main()\n"
                                 "{\n"
                                 "  tcoordVC = tcoordMC;\n"
                                 "  gl_Position = vertexMC;\n"
                                 "}\n";

const char* const FragmentShader = "//VTK::System::Dec\n"
                                   "//VTK::Output::Dec\n"
                                   "in vec2 tcoordVC;\n"
                                   "uniform sampler2D source;\n"
                                   "void main()\n"
                                   "{\n"
                                   "  gl_FragData[0] = texture2D(source, tcoordVC);\n"
                                   "}\n";

} // namespace

vtkOpenGLSliceCastImageDisplay::vtkOpenGLSliceCastImageDisplay()
  : Texture(vtkTextureObject::New())
  , VAO(vtkOpenGLVertexArrayObject::New())
{
}

vtkOpenGLSliceCastImageDisplay::~vtkOpenGLSliceCastImageDisplay()
{
  this->Texture->Delete();
  this->VAO->Delete();
}

bool vtkOpenGLSliceCastImageDisplay::Draw(
  vtkRenderer* ren, int width, int height, const unsigned char* rgba, float depth)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("vtkOpenGLSliceCastImageDisplay draws only in an OpenGL render window, not in "
      << (ren->GetRenderWindow() ? ren->GetRenderWindow()->GetClassName() : "none"));
    return false;
  }
  vtkOpenGLClearErrorMacro();
  int viewportWidth = 0, viewportHeight = 0;
  ren->GetTiledSize(&viewportWidth, &viewportHeight);
  const bool texelOnPixel = width == viewportWidth && height == viewportHeight;
  this->Texture->SetContext(window);
  const int filter = texelOnPixel ? vtkTextureObject::Nearest : vtkTextureObject::Linear;
  this->Texture->SetMinificationFilter(filter);
  this->Texture->SetMagnificationFilter(filter);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  if (!this->Texture->Create2DFromRaw(static_cast<unsigned int>(width),
        static_cast<unsigned int>(height), 4, VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(rgba)))
  {
    vtkErrorMacro("Cannot create a " << width << " x " << height << " texture for the image");
    return false;
  }
  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(VertexShader, FragmentShader, "");
  if (!program)
  {
    vtkErrorMacro("Cannot compile the image's shader");
    return false;
  }
  if (program != this->Program)
  {
    this->Program = program;
    this->VAO->ShaderProgramChanged();
  }
  // Texel on pixel: the texture's edges on the viewport's, so that pixel x's centre samples
  // texel x's. Stretched: its first and last texel centres there, as the display helper.
  const float s = texelOnPixel ? 0.0f : 0.5f / static_cast<float>(width);
  const float t = texelOnPixel ? 0.0f : 0.5f / static_cast<float>(height);
  float tcoords[8] = { s, t, 1.0f - s, t, 1.0f - s, 1.0f - t, s, 1.0f - t };
  const float z = 2.0f * depth - 1.0f;
  float verts[12] = { -1.0f, -1.0f, z, 1.0f, -1.0f, z, 1.0f, 1.0f, z, -1.0f, 1.0f, z };

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  this->Texture->Activate();
  program->SetUniformi("source", this->Texture->GetTextureUnit());
  vtkOpenGLRenderUtilities::RenderQuad(verts, tcoords, program, this->VAO);
  this->Texture->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after drawing the image");
  return true;
}

void vtkOpenGLSliceCastImageDisplay::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
  this->VAO->ReleaseGraphicsResources();
  this->Program = nullptr;
}

void vtkOpenGLSliceCastImageDisplay::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
