/**
 * @class   vtkSliceCastEngineAccess
 * @brief   the mapper's engine, for this repository's own programs
 *
 * For programs that drive the engine (Module/Renderer.h) beside the mapper, such as the
 * benchmark, which renders the mapper's scene with the test oracles too. Not installed and
 * not wrapped: no part of the module's API.
 */
#ifndef vtkSliceCastEngineAccess_h
#define vtkSliceCastEngineAccess_h

#include "vtkRenderingSliceCastModule.h" // For export macro

class vtkCamera;
class vtkSliceCastVolumeMapper;
class vtkVolume;
class vtkVolumeProperty;
namespace slicecast
{
struct Camera;
struct FrameCounters;
class VolumeScene;
}

class VTKRENDERINGSLICECAST_EXPORT vtkSliceCastEngineAccess
{
public:
  /**
   * Brings the mapper's engine scene (volume, octree, transfer-function tables, the prop's
   * matrix) up to date for `volume` without rendering, and returns it, or nullptr with the
   * mapper's error when the input or property cannot be rendered. The scene stays valid
   * until the mapper's input, settings or `volume` change.
   */
  static const slicecast::VolumeScene* PrepareScene(
    vtkSliceCastVolumeMapper* mapper, vtkVolume* volume);
  /**
   * A VTK camera and image size (aspect: width / height of the viewport) in the engine's
   * terms, as the mapper translates them.
   */
  static slicecast::Camera ToEngineCamera(vtkCamera* camera, int width, int height, double aspect);
  /**
   * The counters of the mapper's last frame.
   */
  static const slicecast::FrameCounters& LastCounters(vtkSliceCastVolumeMapper* mapper);
  /**
   * Whether the mapper applies the property's gradient opacity to `component`: it is on,
   * and not the function of constant 1 that the fixed-point mapper's GetGradientOpacity
   * stores by default.
   */
  static bool UsesGradientOpacity(vtkVolumeProperty* property, int component = 0);
};

#endif
