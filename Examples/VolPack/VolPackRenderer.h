// VolPackRenderer: the benchmark's VolPack peer. Renders a SliceCast scene with Lacroute's
// shear-warp library (VolPack 1.0, Debian libvolpack1-dev) so that its images and times
// can be set beside SliceCast's for the same camera.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace slicecast
{

/// The volume and transfer function, in the form the benchmark already holds them.
struct VolPackScene
{
  const unsigned char* Scalars = nullptr; ///< 8-bit voxels, x fastest, then y, then z
  int Dims[3] = { 0, 0, 0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 }; ///< voxel spacing in data units (may be anisotropic)
  float Color[256][3] = {};              ///< RGB in [0,1] per 8-bit value
  float Opacity[256] = {};               ///< opacity per unit data distance, in [0,1]
};

/// A parallel camera, as VTK composes it.
struct VolPackView
{
  double IndexToWorld[16]; ///< row-major 4x4: voxel index (i,j,k,1) -> world
  double WorldToClip[16];  ///< row-major 4x4, VTK's composite projection (NDC in [-1,1]^3)
  int Width = 0;           ///< image size in pixels; pixel (s,t) has its centre at
  int Height = 0;          ///< (s+0.5, t+0.5), t upward (bottom row first)
};

enum class VolPackMode
{
  DynamicOctree, ///< min-max octree + vpRenderRawVolume (classification at render time)
  PreClassified  ///< vpClassifyVolume once + vpRenderClassifiedVolume
};

/// Renders with VolPack's shear-warp factorisation.
///
/// Conventions (see VolPackRenderer.cxx for the derivations):
/// - Registration: VolPack's image coordinates put pixel x's sample at x (integer), and its
///   viewport maps NDC [-1,1] onto [0,Width]. The projection is shifted by half a pixel so
///   that VolPack's pixel x is this interface's pixel s = x, centre (s+0.5); the image is
///   rendered at exactly Width x Height and needs no crop. VolPack's image row 0 is NDC
///   y = -1, which is the bottom row asked for here.
/// - Shading: none. A one-material lookup shader is indexed by the scalar itself, with the
///   transfer function's colour as the table, so each voxel's colour is its table colour.
/// - Opacity: VolPack corrects opacity for the view, alpha' = 1-(1-alpha)^|d|, |d| the ray
///   length per slice in voxel-index units. The table handed to VolPack is therefore
///   1-(1-Opacity)^r, r = data distance per index unit along the ray, which makes the
///   per-slice opacity 1-(1-Opacity)^(data distance per slice), as a ray caster with
///   opacity per unit distance composites it.
///
/// Limits: parallel projection only (VolPack 1.0 has no perspective factorisation); 8-bit
/// scalars; opacities are quantised to 8 bits by VolPack; VolPack samples every slice of
/// the principal axis with bilinear interpolation inside the slice and warps the
/// intermediate image bilinearly, so edges are softer than a ray caster's trilinear ones.
/// With anisotropic spacing, r depends on the view: the dynamic mode rebuilds its 256-entry
/// table per view, the pre-classified mode reclassifies when r changes (isotropic volumes
/// are classified once, in SetScene). Early ray termination at the same opacity as
/// SliceCast's default. Single threaded; not thread safe (VolPack contexts are not).
class VolPackRenderer
{
public:
  VolPackRenderer();
  ~VolPackRenderer();
  VolPackRenderer(const VolPackRenderer&) = delete;
  VolPackRenderer& operator=(const VolPackRenderer&) = delete;

  /// Copies the voxels and the transfer function, builds the min-max octree (dynamic mode)
  /// and the classified volume (pre-classified mode).
  bool SetScene(const VolPackScene& scene, std::string* error);

  /// Renders Width x Height RGB bytes, rows bottom to top, composited over black.
  bool Render(
    const VolPackView& view, VolPackMode mode, std::vector<unsigned char>& rgb, std::string* error);

  /// The vpRender* call alone, of the last successful Render.
  double LastRenderMilliseconds() const;
  /// The last vpClassifyVolume call (pre-classified mode).
  double ClassifyMilliseconds() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace slicecast
