// VolPackRenderer: translates a SliceCast scene and VTK parallel camera into VolPack state.
//
// Registration. VolPack composes its view as
//   viewport * PROJECT * VIEW * MODEL * prematrix                      (vp_view.c)
// where prematrix maps voxel index (i,j,k) to a unit cube centred on the origin,
//   x' = (i - xlen/2) / maxdim,
// and viewport maps clip x in [-1,1] to image x in [0,Width] (likewise y; z to a left-handed
// depth). Voxel (i,j,k) is the point i,j,k of object space, the intermediate image samples
// at integer coordinates and the warp's bilinear filter is centred on integer output
// coordinates (vp_warp.c), so VolPack's pixel x shows the ray through image coordinate x,
// i.e. NDC 2x/Width - 1. This interface's pixel s shows NDC 2(s+0.5)/Width - 1: a shift of
// half a pixel, put into PROJECT as a translation of -1/Width, -1/Height in NDC. Then
//   MODEL   = IndexToWorld * prematrix^-1   (object space of VolPack -> world)
//   VIEW    = identity
//   PROJECT = halfPixel * WorldToClip       (vpWindow would build an orthographic matrix;
//                                            VTK has already composed the one it uses)
// and VolPack's pixel (x,y) is this interface's pixel (s,t) = (x,y). Row 0 of VolPack's
// image is image y = 0, NDC y = -1: the bottom row, which is the order asked for.
//
// Shading. vpSetLookupShader with one material and three channels indexes a colour table by
// a voxel field; the documented use is an encoded normal, but any shade field is allowed.
// Here the field is the scalar itself and the table is the transfer function's colour
// (times 255, VolPack's colour scale), so shading is the identity: a voxel's colour is its
// table colour. No lights, no depth cueing, no shadows.
//
// Opacity. VolPack classifies per voxel and corrects for the view: with shear factors
// (si, sj) of the principal axis, a sample's opacity a becomes 1-(1-a)^|d|,
// |d| = sqrt(1+si^2+sj^2), the ray length between two slices in voxel-index units
// (ComputeAffineOpacityCorrection, vp_view.c). Its opacity is thus per unit of index
// distance. The benchmark's is per unit of data distance, so the table given to VolPack is
//   a_vp = 1 - (1 - Opacity)^r,   r = |IndexToWorld3x3 * u| / |u|,
// u the ray direction in index space; per slice this gives 1-(1-Opacity)^(|d| r), and |d| r
// is the data distance between slices. For isotropic spacing r is the spacing; otherwise r
// depends on the view.
#include "VolPackRenderer.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

extern "C"
{
#include <volpack.h>
}

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace slicecast
{
namespace
{
// SliceCast's DefaultTerminationOpacity (vtkFixedPointVolumeRayCastMapper's threshold).
constexpr double TerminationOpacity = 1.0 - 255.0 / 32767.0;
// Voxels below this are skipped by both modes; VolPack quantises opacity to 1/255 anyway.
constexpr double MinVoxelOpacity = 0.5 / 255.0;
// vpMinMaxOctreeThreshold / vpCreateMinMaxOctree parameters, as in VolPack's examples:
// nodes whose scalar range is within 4 are not subdivided; leaves are 4^3 voxels.
constexpr int OctreeRangeThreshold = 4;
constexpr int OctreeBaseNodeSize = 4;
// VolPack's shade table is in 0..255 (vpShadeTable's scale; the warp clamps to 255).
constexpr float ShadeScale = 255.0f;

glm::dmat4 FromRowMajor(const double m[16])
{
  return glm::transpose(glm::make_mat4(m));
}

void ToVolPack(const glm::dmat4& m, vpMatrix4 out)
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[r][c] = m[c][r];
    }
  }
}

bool Fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}

bool Check(vpContext* vpc, vpResult code, const char* call, std::string* error)
{
  if (code == VP_OK)
  {
    return true;
  }
  (void)vpc;
  return Fail(error, std::string("VolPack ") + call + ": " + vpGetErrorString(code));
}

double Milliseconds(std::chrono::steady_clock::duration d)
{
  return std::chrono::duration<double, std::milli>(d).count();
}
} // namespace

// A raw voxel as VolPack reads it. The lookup shader's index field must be 2 bytes
// (VPCheckShader), so the scalar is stored twice: as the colour index and as the byte the
// classifier tables and the min-max octree use. 4 bytes keep the short aligned.
struct Voxel
{
  uint16_t ColorIndex;
  uint8_t Scalar;
  uint8_t Pad;
};

// Two VolPack contexts, one per mode, over one copy of the voxels. VolPack keeps pointers to
// the voxels and to the classifier and shade tables, so they live here, beside the contexts.
struct VolPackRenderer::Internals
{
  std::vector<Voxel> Voxels; // x fastest
  int Dims[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  float OpacityPerUnit[256] = {};
  float Shade[256][1][3] = {}; // [scalar][material][channel], VolPack's layout
  float DynamicTable[256] = {};
  float ClassifiedTable[256] = {};
  double ClassifiedRatio = -1; // r the classified volume was built for
  vpContext* Dynamic = nullptr;
  vpContext* Classified = nullptr;
  std::vector<unsigned char> Image;
  double RenderMs = 0;
  double ClassifyMs = 0;

  ~Internals() { Release(); }

  void Release()
  {
    if (Dynamic)
    {
      vpDestroyContext(Dynamic);
      Dynamic = nullptr;
    }
    if (Classified)
    {
      vpDestroyContext(Classified);
      Classified = nullptr;
    }
    ClassifiedRatio = -1;
  }

  // a_vp = 1-(1-Opacity)^r: opacity per index unit from opacity per data unit.
  void FillTable(float table[256], double ratio) const
  {
    for (int v = 0; v < 256; ++v)
    {
      const double a = std::clamp(static_cast<double>(OpacityPerUnit[v]), 0.0, 1.0);
      table[v] = a >= 1.0 ? 1.0f : static_cast<float>(1.0 - std::pow(1.0 - a, ratio));
    }
  }

  bool CreateContext(vpContext** out, float* table, std::string* error)
  {
    vpContext* vpc = vpCreateContext();
    if (!vpc)
    {
      return Fail(error, "vpCreateContext failed");
    }
    *out = vpc;
    // Field 0 (the shade field) is the colour index, field 1 the classified scalar.
    const int size = static_cast<int>(sizeof(Voxel));
    return Check(vpc, vpSetVolumeSize(vpc, Dims[0], Dims[1], Dims[2]), "vpSetVolumeSize", error) &&
      Check(vpc, vpSetVoxelSize(vpc, size, 2, 1, 1), "vpSetVoxelSize", error) &&
      Check(vpc, vpSetVoxelField(vpc, 0, 2, offsetof(Voxel, ColorIndex), 255), "vpSetVoxelField",
        error) &&
      Check(
        vpc, vpSetVoxelField(vpc, 1, 1, offsetof(Voxel, Scalar), 255), "vpSetVoxelField", error) &&
      Check(vpc,
        vpSetRawVoxels(vpc, Voxels.data(), static_cast<int>(Voxels.size() * size), size,
          size * Dims[0], size * Dims[0] * Dims[1]),
        "vpSetRawVoxels", error) &&
      Check(vpc, vpSetClassifierTable(vpc, 0, 1, table, 256 * sizeof(float)),
        "vpSetClassifierTable", error) &&
      Check(vpc, vpSetLookupShader(vpc, 3, 1, 0, &Shade[0][0][0], sizeof(Shade), 0, nullptr, 0),
        "vpSetLookupShader", error) &&
      Check(vpc, vpSetd(vpc, VP_MIN_VOXEL_OPACITY, MinVoxelOpacity), "vpSetd", error) &&
      Check(vpc, vpSetd(vpc, VP_MAX_RAY_OPACITY, TerminationOpacity), "vpSetd", error);
  }

  bool Classify(double ratio, std::string* error)
  {
    FillTable(ClassifiedTable, ratio);
    if (!Check(Classified,
          vpSetClassifierTable(Classified, 0, 1, ClassifiedTable, 256 * sizeof(float)),
          "vpSetClassifierTable", error))
    {
      return false;
    }
    const auto start = std::chrono::steady_clock::now();
    const vpResult code = vpClassifyVolume(Classified);
    ClassifyMs = Milliseconds(std::chrono::steady_clock::now() - start);
    if (!Check(Classified, code, "vpClassifyVolume", error))
    {
      return false;
    }
    ClassifiedRatio = ratio;
    return true;
  }
};

VolPackRenderer::VolPackRenderer()
  : Impl(std::make_unique<Internals>())
{
}

VolPackRenderer::~VolPackRenderer() = default;

bool VolPackRenderer::SetScene(const VolPackScene& scene, std::string* error)
{
  Internals& s = *Impl;
  s.Release();
  if (!scene.Scalars)
  {
    return Fail(error, "VolPackRenderer: the scene has no scalars");
  }
  for (int a = 0; a < 3; ++a)
  {
    if (scene.Dims[a] < 2)
    {
      return Fail(error, "VolPackRenderer: each dimension must be at least 2 voxels");
    }
    if (!(scene.Spacing[a] > 0) || !std::isfinite(scene.Spacing[a]))
    {
      return Fail(error, "VolPackRenderer: spacing must be positive and finite");
    }
  }
  const size_t count = static_cast<size_t>(scene.Dims[0]) * scene.Dims[1] * scene.Dims[2];
  if (count > static_cast<size_t>(INT32_MAX))
  {
    return Fail(error, "VolPackRenderer: volume too large for VolPack (int sizes)");
  }
  s.Voxels.resize(count);
  for (size_t n = 0; n < count; ++n)
  {
    s.Voxels[n] = { scene.Scalars[n], scene.Scalars[n], 0 };
  }
  std::copy(scene.Dims, scene.Dims + 3, s.Dims);
  std::copy(scene.Spacing, scene.Spacing + 3, s.Spacing);
  for (int v = 0; v < 256; ++v)
  {
    s.OpacityPerUnit[v] = scene.Opacity[v];
    for (int c = 0; c < 3; ++c)
    {
      s.Shade[v][0][c] = std::clamp(scene.Color[v][c], 0.0f, 1.0f) * ShadeScale;
    }
  }

  // Dynamic mode: the octree holds each node's scalar range, independent of the transfer
  // function, which is looked up per render.
  s.FillTable(s.DynamicTable, scene.Spacing[0]);
  if (!s.CreateContext(&s.Dynamic, s.DynamicTable, error) ||
    !Check(s.Dynamic, vpMinMaxOctreeThreshold(s.Dynamic, 0, OctreeRangeThreshold),
      "vpMinMaxOctreeThreshold", error) ||
    !Check(s.Dynamic, vpCreateMinMaxOctree(s.Dynamic, 0, OctreeBaseNodeSize),
      "vpCreateMinMaxOctree", error))
  {
    s.Release();
    return false;
  }

  // Pre-classified mode: classified now when r is the same for every view (isotropic).
  if (!s.CreateContext(&s.Classified, s.ClassifiedTable, error))
  {
    s.Release();
    return false;
  }
  const bool isotropic =
    scene.Spacing[0] == scene.Spacing[1] && scene.Spacing[1] == scene.Spacing[2];
  if (isotropic && !s.Classify(scene.Spacing[0], error))
  {
    s.Release();
    return false;
  }
  return true;
}

bool VolPackRenderer::Render(
  const VolPackView& view, VolPackMode mode, std::vector<unsigned char>& rgb, std::string* error)
{
  Internals& s = *Impl;
  if (!s.Dynamic || !s.Classified)
  {
    return Fail(error, "VolPackRenderer: no scene");
  }
  if (view.Width <= 0 || view.Height <= 0)
  {
    return Fail(error, "VolPackRenderer: the image size must be positive");
  }

  // 1. The composite voxel-index -> clip map must be affine (a parallel camera).
  const glm::dmat4 indexToWorld = FromRowMajor(view.IndexToWorld);
  const glm::dmat4 worldToClip = FromRowMajor(view.WorldToClip);
  const glm::dmat4 indexToClip = worldToClip * indexToWorld;
  const glm::dvec4 lastRow(
    indexToClip[0][3], indexToClip[1][3], indexToClip[2][3], indexToClip[3][3]);
  if (std::abs(lastRow.x) > 1e-9 || std::abs(lastRow.y) > 1e-9 || std::abs(lastRow.z) > 1e-9 ||
    !(lastRow.w > 0))
  {
    return Fail(error, "VolPackRenderer: only parallel projection is supported");
  }

  // 2. Data distance per index unit along the ray: the ray is the index-space direction u
  //    along which clip x and y stay constant, u = row0 x row1 of the 3x3 part.
  const glm::dvec3 row0(indexToClip[0][0], indexToClip[1][0], indexToClip[2][0]);
  const glm::dvec3 row1(indexToClip[0][1], indexToClip[1][1], indexToClip[2][1]);
  const glm::dvec3 u = glm::cross(row0, row1);
  if (!(glm::length(u) > 0) || !std::isfinite(glm::length(u)))
  {
    return Fail(error, "VolPackRenderer: the view is singular");
  }
  const double ratio = glm::length(glm::dmat3(indexToWorld) * u) / glm::length(u);

  // 3. VolPack's matrices (see the top of this file).
  glm::dmat4 preInverse(1.0);
  const double maxdim = std::max({ s.Dims[0], s.Dims[1], s.Dims[2] });
  for (int a = 0; a < 3; ++a)
  {
    preInverse[a][a] = maxdim;
    preInverse[3][a] = 0.5 * s.Dims[a];
  }
  glm::dmat4 halfPixel(1.0);
  halfPixel[3][0] = -1.0 / view.Width;
  halfPixel[3][1] = -1.0 / view.Height;
  vpMatrix4 model, identity, project;
  ToVolPack(indexToWorld * preInverse, model);
  ToVolPack(glm::dmat4(1.0), identity);
  ToVolPack(halfPixel * worldToClip, project);

  vpContext* vpc = mode == VolPackMode::DynamicOctree ? s.Dynamic : s.Classified;
  if (mode == VolPackMode::DynamicOctree)
  {
    // Set again, not only refilled: VolPack then knows the table changed.
    s.FillTable(s.DynamicTable, ratio);
    if (!Check(vpc, vpSetClassifierTable(vpc, 0, 1, s.DynamicTable, 256 * sizeof(float)),
          "vpSetClassifierTable", error))
    {
      return false;
    }
  }
  else if (std::abs(ratio - s.ClassifiedRatio) > 1e-6 * ratio && !s.Classify(ratio, error))
  {
    return false;
  }

  s.Image.assign(static_cast<size_t>(view.Width) * view.Height * 3, 0);
  if (!Check(vpc, vpCurrentMatrix(vpc, VP_MODEL), "vpCurrentMatrix", error) ||
    !Check(vpc, vpSetMatrix(vpc, model), "vpSetMatrix", error) ||
    !Check(vpc, vpCurrentMatrix(vpc, VP_VIEW), "vpCurrentMatrix", error) ||
    !Check(vpc, vpSetMatrix(vpc, identity), "vpSetMatrix", error) ||
    !Check(vpc, vpCurrentMatrix(vpc, VP_PROJECT), "vpCurrentMatrix", error) ||
    !Check(vpc, vpSetMatrix(vpc, project), "vpSetMatrix", error) ||
    !Check(vpc, vpSetImage(vpc, s.Image.data(), view.Width, view.Height, view.Width * 3, VP_RGB),
      "vpSetImage", error))
  {
    return false;
  }

  // 4. Render; only this call is timed.
  const auto start = std::chrono::steady_clock::now();
  const vpResult code =
    mode == VolPackMode::DynamicOctree ? vpRenderRawVolume(vpc) : vpRenderClassifiedVolume(vpc);
  const double ms = Milliseconds(std::chrono::steady_clock::now() - start);
  if (!Check(vpc, code,
        mode == VolPackMode::DynamicOctree ? "vpRenderRawVolume" : "vpRenderClassifiedVolume",
        error))
  {
    return false;
  }
  s.RenderMs = ms;
  rgb = s.Image;
  return true;
}

double VolPackRenderer::LastRenderMilliseconds() const
{
  return Impl->RenderMs;
}

double VolPackRenderer::ClassifyMilliseconds() const
{
  return Impl->ClassifyMs;
}

} // namespace slicecast
