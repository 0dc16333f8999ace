#include "vtkSliceCastVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRayCastImageDisplayHelper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSliceCastImageDisplay.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vtkSliceCastEngineAccess.h"

#include "Renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSliceCastVolumeMapper);

namespace
{

// The largest image RenderImage makes: vtkImageData counts its points in int.
constexpr long long MaximumImagePixels = std::numeric_limits<int>::max();

bool ToScalarType(int vtkType, slicecast::ScalarType& type)
{
  using slicecast::ScalarType;
  switch (vtkType)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR: type = ScalarType::Int8; return true;
    case VTK_UNSIGNED_CHAR: type = ScalarType::UInt8; return true;
    case VTK_SHORT: type = ScalarType::Int16; return true;
    case VTK_UNSIGNED_SHORT: type = ScalarType::UInt16; return true;
    case VTK_INT: type = ScalarType::Int32; return true;
    case VTK_UNSIGNED_INT: type = ScalarType::UInt32; return true;
    case VTK_LONG: type = sizeof(long) == 8 ? ScalarType::Int64 : ScalarType::Int32; return true;
    case VTK_UNSIGNED_LONG:
      type = sizeof(unsigned long) == 8 ? ScalarType::UInt64 : ScalarType::UInt32;
      return true;
    case VTK_LONG_LONG:
    case VTK_ID_TYPE: type = ScalarType::Int64; return true;
    case VTK_UNSIGNED_LONG_LONG: type = ScalarType::UInt64; return true;
    case VTK_FLOAT: type = ScalarType::Float32; return true;
    case VTK_DOUBLE: type = ScalarType::Float64; return true;
    default: return false;
  }
}

glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 g(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      g[c][r] = m->GetElement(r, c);
  return g;
}

// VTK's camera and an image size (aspect: width / height of the viewport) in the engine's terms.
slicecast::Camera EngineCamera(vtkCamera* cam, int width, int height, double aspect)
{
  slicecast::Camera camera;
  camera.Width = width;
  camera.Height = height;
  camera.Parallel = cam->GetParallelProjection() != 0;
  camera.WorldToClip = ToGlm(cam->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
  return camera;
}

// True when a gradient opacity function has no effect: absent, or 1 everywhere (the
// default that vtkVolumeProperty creates on first use).
// A clipping plane the engine can use: a finite, non-zero normal through a finite origin.
bool UsablePlane(vtkPlane* plane)
{
  double n[3], o[3];
  plane->GetNormal(n);
  plane->GetOrigin(o);
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(n[i]) || !std::isfinite(o[i]))
      return false;
  return n[0] != 0.0 || n[1] != 0.0 || n[2] != 0.0;
}

bool IsConstantOne(vtkPiecewiseFunction* f)
{
  if (!f)
  {
    return true;
  }
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[1] != 1.0)
    {
      return false;
    }
  }
  return true;
}

// The property's transfer functions sampled at the mapping's table entries, the way
// vtkFixedPointVolumeRayCastMapper samples them (GetTable over the data range).
// Function `index` of the property (component `index` with independent components, else 0)
// sampled at `mapping`: its colour unless `colour` is false (white), its opacity unless
// `opacity` is false (1).
slicecast::TransferFunction SampleTransferFunction(vtkVolumeProperty* property, int index,
  const slicecast::ScalarMapping& mapping, bool colour = true, bool opacity = true)
{
  const int n = mapping.TableSize;
  const double lo = mapping.Minimum, hi = mapping.Maximum;
  slicecast::TransferFunction tf;
  tf.Opacity.assign(n, 1.0f);
  tf.Color.assign(n, glm::vec3(1.0f));
  if (opacity)
    property->GetScalarOpacity(index)->GetTable(lo, hi, n, tf.Opacity.data());
  if (colour && property->GetColorChannels(index) == 1)
  {
    std::vector<float> gray(n);
    property->GetGrayTransferFunction(index)->GetTable(lo, hi, n, gray.data());
    for (int i = 0; i < n; ++i)
      tf.Color[i] = glm::vec3(gray[i]);
  }
  else if (colour)
  {
    property->GetRGBTransferFunction(index)->GetTable(lo, hi, n, &tf.Color[0].x);
  }
  // Functions may hold values outside [0, 1] (a colour of 1.5); VTK's mappers clamp them, so
  // that the premultiplied colour never exceeds the opacity.
  for (int i = 0; i < n; ++i)
  {
    tf.Color[i] = glm::clamp(tf.Color[i], 0.0f, 1.0f);
    tf.Opacity[i] = std::clamp(tf.Opacity[i], 0.0f, 1.0f);
  }
  tf.UnitDistance = property->GetScalarOpacityUnitDistance(index);
  // Gradient opacity, when on, over magnitudes [0, range / 4] in 256 entries, as the
  // fixed-point mapper samples it (GradientField's magnitude codes).
  if (opacity && vtkSliceCastEngineAccess::UsesGradientOpacity(property, index))
  {
    vtkPiecewiseFunction* go = property->GetStoredGradientOpacity(index);
    tf.GradientOpacity.resize(256);
    const double top = 0.25 * (hi - lo);
    if (top > 0.0)
      go->GetTable(0.0, top, 256, tf.GradientOpacity.data());
    else
      std::fill(tf.GradientOpacity.begin(), tf.GradientOpacity.end(),
        static_cast<float>(go->GetValue(0.0)));
    for (float& g : tf.GradientOpacity)
      g = std::clamp(g, 0.0f, 1.0f);
  }
  return tf;
}

bool ToBlendMode(int vtkMode, slicecast::BlendMode& mode)
{
  switch (vtkMode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND: mode = slicecast::BlendMode::Composite; return true;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      mode = slicecast::BlendMode::Maximum;
      return true;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      mode = slicecast::BlendMode::Minimum;
      return true;
    case vtkVolumeMapper::ADDITIVE_BLEND: mode = slicecast::BlendMode::Additive; return true;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      mode = slicecast::BlendMode::Average;
      return true;
    default: return false;
  }
}

// The renderer's lights that are on, as directional lights (the fixed-point mapper treats
// every light so), and the property's material; without a renderer (RenderImage) one white
// headlight, as a renderer with no lights of its own creates.
slicecast::Lighting ToLighting(vtkRenderer* ren, vtkCamera* cam, vtkVolumeProperty* property)
{
  slicecast::Lighting lighting;
  lighting.Shade = property->GetShade(0) != 0;
  if (!lighting.Shade)
  {
    return lighting;
  }
  lighting.Ambient = property->GetAmbient(0);
  lighting.Diffuse = property->GetDiffuse(0);
  lighting.Specular = property->GetSpecular(0);
  lighting.SpecularPower = property->GetSpecularPower(0);
  double position[3], focal[3];
  cam->GetPosition(position);
  cam->GetFocalPoint(focal);
  lighting.ToEye =
    glm::dvec3(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]);
  lighting.TwoSided = ren ? ren->GetTwoSidedLighting() != 0 : true;
  auto color = [](const double* c, double intensity) {
    return glm::dvec3(c[0], c[1], c[2]) * intensity;
  };
  if (!ren)
  {
    slicecast::DirectionalLight head;
    head.Direction = lighting.ToEye;
    lighting.Lights.push_back(head);
    return lighting;
  }
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
      continue;
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    slicecast::DirectionalLight d;
    d.Direction =
      glm::dvec3(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]);
    d.Ambient = color(light->GetAmbientColor(), light->GetIntensity());
    d.Diffuse = color(light->GetDiffuseColor(), light->GetIntensity());
    d.Specular = color(light->GetSpecularColor(), light->GetIntensity());
    lighting.Lights.push_back(d);
  }
  return lighting;
}

// Where the display helper draws the image: the normalized depth of the volume's nearest
// bounding-box corner, clamped to [0.001, 0.999] as vtkFixedPointVolumeRayCastMapper clamps
// it, so that the image is never clipped away by the near plane (a camera inside the
// volume) and sits in front of everything behind the volume.
float ImageDepth(vtkRenderer* ren, vtkVolume* vol)
{
  vtkMatrix4x4* m = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    ren->GetTiledAspectRatio(), -1.0, 1.0);
  const double* b = vol->GetBounds();
  double nearest = 1.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[4] = { b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)],
      1.0 };
    double q[4];
    m->MultiplyPoint(p, q);
    const double depth = q[3] > 0.0 ? 0.5 * (q[2] / q[3] + 1.0) : 0.0;
    nearest = std::min(nearest, depth);
  }
  return static_cast<float>(std::clamp(nearest, 0.001, 0.999));
}

} // namespace

// Caches keyed on MTime: the scene's volume and octree on the data, its transfer function
// on the property; per-frame buffers reused.
struct vtkSliceCastVolumeMapper::Internals
{
  slicecast::VolumeScene Scene;
  slicecast::ObjectOrderRenderer Renderer;
  slicecast::RGBAImage Image;
  std::vector<unsigned char> Bytes;        // the window's texture, of the image's size
  std::vector<unsigned char> DoubledBytes; // the display helper's at ImageSampleDistance 1
  std::vector<float> DepthLimits; // IntermixIntersectingGeometry: NDC depth per image pixel

  vtkMTimeType VolumeTime = 0;
  vtkDataArray* VolumeArray = nullptr;
  int VolumeLeafSize = 0;
  bool VolumeCells = false; // cell scalars: the voxels are the cells, at their centres
  slicecast::ComponentMode VolumeMode = slicecast::ComponentMode::Independent;
  bool VolumeValid = false;
  vtkMTimeType PropertyTime = 0;
  vtkVolumeProperty* PropertyUsed = nullptr;
  vtkMTimeType WarnedPropertyTime = 0;
  int OctreeBuilds = 0;
  int TransferFunctionBuilds = 0;
  bool Aborted = false; // the last RenderFrame was stopped by the render window's abort flag
  std::atomic<bool> AbortRequested{ false }; // AbortRender, until the frame stops
};

vtkSliceCastVolumeMapper::vtkSliceCastVolumeMapper()
  : LeafSize(slicecast::VolumeScene::DefaultLeafSize)
  , TerminationOpacity(slicecast::DefaultTerminationOpacity)
  , Internal(new Internals)
{
}

vtkSliceCastVolumeMapper::~vtkSliceCastVolumeMapper()
{
  if (this->ImageDisplayHelper)
  {
    this->ImageDisplayHelper->Delete();
  }
  if (this->ImageDisplay)
  {
    this->ImageDisplay->Delete();
  }
}

vtkTypeUInt64 vtkSliceCastVolumeMapper::GetLastNodesVisited()
{
  return this->Internal->Renderer.Counters().NodesVisited;
}
vtkTypeUInt64 vtkSliceCastVolumeMapper::GetLastNodesSkippedEmpty()
{
  return this->Internal->Renderer.Counters().NodesSkippedEmpty;
}
vtkTypeUInt64 vtkSliceCastVolumeMapper::GetLastNodesSkippedOpaque()
{
  return this->Internal->Renderer.Counters().NodesSkippedOpaque;
}
vtkTypeUInt64 vtkSliceCastVolumeMapper::GetLastSampleCount()
{
  return this->Internal->Renderer.Counters().Samples;
}
vtkTypeUInt64 vtkSliceCastVolumeMapper::GetLastPixelsTerminated()
{
  return this->Internal->Renderer.Counters().PixelsTerminated;
}

std::string vtkSliceCastVolumeMapper::GetLastCounterSummary()
{
  return this->Internal->Renderer.Counters().ToString();
}

const slicecast::VolumeScene* vtkSliceCastEngineAccess::PrepareScene(
  vtkSliceCastVolumeMapper* mapper, vtkVolume* volume)
{
  if (!volume || !mapper->UpdateScene(volume))
  {
    return nullptr;
  }
  return &mapper->Internal->Scene;
}

slicecast::Camera vtkSliceCastEngineAccess::ToEngineCamera(
  vtkCamera* cam, int width, int height, double aspect)
{
  return EngineCamera(cam, width, height, aspect);
}

bool vtkSliceCastEngineAccess::UsesGradientOpacity(vtkVolumeProperty* property, int component)
{
  return !property->GetDisableGradientOpacity(component) &&
    !IsConstantOne(property->GetStoredGradientOpacity(component));
}

const slicecast::FrameCounters& vtkSliceCastEngineAccess::LastCounters(
  vtkSliceCastVolumeMapper* mapper)
{
  return mapper->Internal->Renderer.Counters();
}

int vtkSliceCastVolumeMapper::GetOctreeBuildCount()
{
  return this->Internal->OctreeBuilds;
}
int vtkSliceCastVolumeMapper::GetTransferFunctionBuildCount()
{
  return this->Internal->TransferFunctionBuilds;
}

void vtkSliceCastVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->ImageDisplayHelper)
  {
    this->ImageDisplayHelper->ReleaseGraphicsResources(window);
  }
  if (this->ImageDisplay)
  {
    this->ImageDisplay->ReleaseGraphicsResources(window);
  }
}

bool vtkSliceCastVolumeMapper::UpdateScene(vtkVolume* vol)
{
  Internals& in = *this->Internal;

  // 1. The input: bring the pipeline up to date, then check what we can render.
  if (this->GetNumberOfInputConnections(0) < 1 || !this->GetInputAlgorithm())
  {
    vtkErrorMacro("No input: connect a vtkImageData with point or cell scalars.");
    return false;
  }
  this->GetInputAlgorithm()->UpdateWholeExtent();
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input)
  {
    vtkErrorMacro("The input is not a vtkImageData.");
    return false;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("The input has no scalars to render.");
    return false;
  }
  // Components: independent (1 to 4), or dependent: colour and opacity (2) or RGBA (4
  // unsigned char), as the property's IndependentComponents says.
  vtkVolumeProperty* property = vol->GetProperty();
  const int components = scalars->GetNumberOfComponents();
  slicecast::ComponentMode mode = slicecast::ComponentMode::Independent;
  if (components < 1 || components > 4)
  {
    vtkErrorMacro(
      "Scalars of 1 to 4 components are supported; the input has " << components << " components.");
    return false;
  }
  if (components > 1 && !property->GetIndependentComponents())
  {
    if (components == 2)
      mode = slicecast::ComponentMode::ColorAndOpacity;
    else if (components == 4 && scalars->GetDataType() == VTK_UNSIGNED_CHAR)
      mode = slicecast::ComponentMode::RGBA;
    else
    {
      vtkErrorMacro("Dependent components must be two (colour and opacity) or four unsigned char "
                    "(RGBA); the input has "
        << components << " of type " << scalars->GetDataTypeAsString() << ".");
      return false;
    }
  }
  slicecast::BlendMode blend;
  if (!ToBlendMode(this->BlendMode, blend))
  {
    vtkErrorMacro("Blend mode "
      << this->BlendMode
      << " is not supported: composite, maximum, minimum, additive and average intensity are.");
    return false;
  }
  if (blend == slicecast::BlendMode::Average &&
    (std::isnan(this->AverageIPScalarRange[0]) || std::isnan(this->AverageIPScalarRange[1])))
  {
    vtkErrorMacro("The average blend mode needs an AverageIPScalarRange of numbers; it is ("
      << this->AverageIPScalarRange[0] << ", " << this->AverageIPScalarRange[1] << ").");
    return false;
  }
  if (components > 1 &&
    (blend == slicecast::BlendMode::Additive || blend == slicecast::BlendMode::Average))
  {
    vtkErrorMacro(
      "The additive and average blend modes are not supported for scalars of several components.");
    return false;
  }
  slicecast::ScalarType type;
  if (!ToScalarType(scalars->GetDataType(), type))
  {
    vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString() << ".");
    return false;
  }
  // The engine's voxels: the points, or for cell scalars the cells, one voxel at each cell's
  // centre (an axis of one point has one cell of no thickness, as vtkImageData counts them).
  int dims[3];
  input->GetDimensions(dims);
  int voxels[3];
  for (int a = 0; a < 3; ++a)
    voxels[a] = cellFlag ? std::max(dims[a] - 1, 1) : dims[a];
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    vtkErrorMacro("The input's extent is empty.");
    return false;
  }
  const vtkIdType needed = vtkIdType(voxels[0]) * voxels[1] * voxels[2];
  if (scalars->GetNumberOfTuples() < needed)
  {
    vtkErrorMacro("The input's scalar array is too short: "
      << scalars->GetNumberOfTuples() << " tuples for " << voxels[0] << " x " << voxels[1] << " x "
      << voxels[2] << (cellFlag ? " cells." : " points."));
    return false;
  }
  double spacing[3];
  input->GetSpacing(spacing);
  if (!std::isfinite(spacing[0]) || !std::isfinite(spacing[1]) || !std::isfinite(spacing[2]) ||
    spacing[0] == 0.0 || spacing[1] == 0.0 || spacing[2] == 0.0)
  {
    vtkErrorMacro("The input's spacing (" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
                                          << ") is invalid: each must be finite and non-zero.");
    return false;
  }
  const double* origin = input->GetOrigin();
  const double* direction = input->GetDirectionMatrix()->GetData();
  bool finite = std::isfinite(origin[0]) && std::isfinite(origin[1]) && std::isfinite(origin[2]);
  for (int i = 0; i < 9; ++i)
    finite = finite && std::isfinite(direction[i]);
  if (!finite || !(std::abs(input->GetDirectionMatrix()->Determinant()) > 1e-12))
  {
    vtkErrorMacro("The input's origin or direction matrix is invalid: the origin must be finite "
                  "and the direction matrix invertible.");
    return false;
  }
  if (cellFlag && (dims[0] < 3 || dims[1] < 3 || dims[2] < 3))
  {
    vtkErrorMacro("Cell scalars need at least 2 cells (3 points) along each axis; the input has "
      << voxels[0] << " x " << voxels[1] << " x " << voxels[2] << " cells.");
    return false;
  }

  // 2. Caches: the octree on the data, the transfer function on the property.
  const vtkMTimeType dataTime = std::max(input->GetMTime(), scalars->GetMTime());
  if (!in.VolumeValid || dataTime != in.VolumeTime || scalars != in.VolumeArray ||
    this->LeafSize != in.VolumeLeafSize || (cellFlag != 0) != in.VolumeCells ||
    mode != in.VolumeMode)
  {
    // The array's memory, borrowed (point and cell scalars alike: nothing is copied). Voxel
    // (0, 0, 0) sits at the extent's first point, or at the centre of its first cell.
    slicecast::Volume volume;
    volume.Scalars = scalars->GetVoidPointer(0);
    volume.Type = type;
    volume.Dimensions = { voxels[0], voxels[1], voxels[2] };
    volume.Components = components;
    const int* extent = input->GetExtent();
    const double half = cellFlag ? 0.5 : 0.0;
    glm::dmat4 firstVoxel(1.0);
    firstVoxel[3] = glm::dvec4(extent[0] + half, extent[2] + half, extent[4] + half, 1.0);
    volume.IndexToData = ToGlm(input->GetIndexToPhysicalMatrix()) * firstVoxel;
    std::string why;
    in.VolumeValid = in.Scene.SetVolume(volume, this->LeafSize, &why, mode);
    in.VolumeMode = mode;
    ++in.OctreeBuilds;
    in.VolumeTime = dataTime;
    in.VolumeArray = scalars;
    in.VolumeLeafSize = this->LeafSize;
    in.VolumeCells = cellFlag != 0;
    in.PropertyUsed = nullptr; // the table size follows the data range
    if (!in.VolumeValid)
    {
      vtkErrorMacro("Cannot render this volume: " << why << ".");
    }
    else
    {
      if (in.Scene.NaNVoxels() > 0)
      {
        vtkWarningMacro("The input has "
          << in.Scene.NaNVoxels() << " NaN scalars; samples that touch them are transparent.");
      }
      if (in.Scene.InfiniteVoxels() > 0)
      {
        vtkWarningMacro("The input has "
          << in.Scene.InfiniteVoxels()
          << " infinite scalars; the transfer functions' tables span the finite range "
             "and infinities take their ends.");
      }
    }
  }
  if (!in.VolumeValid)
  {
    return false;
  }
  // Warnings about the settings, once per change of the property, the mapper or a clipping
  // plane.
  vtkMTimeType settingsTime = std::max(property->GetMTime(), this->GetMTime());
  if (this->ClippingPlanes)
  {
    vtkCollectionSimpleIterator it;
    this->ClippingPlanes->InitTraversal(it);
    while (vtkPlane* plane = this->ClippingPlanes->GetNextPlane(it))
      settingsTime = std::max(settingsTime, plane->GetMTime());
  }
  if (settingsTime != in.WarnedPropertyTime)
  {
    in.WarnedPropertyTime = settingsTime;
    if (this->ClippingPlanes)
    {
      vtkCollectionSimpleIterator it;
      this->ClippingPlanes->InitTraversal(it);
      int index = 0;
      while (vtkPlane* plane = this->ClippingPlanes->GetNextPlane(it))
      {
        if (!UsablePlane(plane))
        {
          double n[3], o[3];
          plane->GetNormal(n);
          plane->GetOrigin(o);
          vtkWarningMacro("Clipping plane " << index << " (normal " << n[0] << ", " << n[1] << ", "
                                            << n[2] << ", origin " << o[0] << ", " << o[1] << ", "
                                            << o[2]
                                            << ") is ignored: its normal must be finite "
                                               "and non-zero, its origin finite.");
        }
        ++index;
      }
    }
    if (this->ClippingPlanes &&
      this->ClippingPlanes->GetNumberOfItems() > slicecast::MaximumClipPlanes)
    {
      vtkWarningMacro("Only the first " << slicecast::MaximumClipPlanes << " of the "
                                        << this->ClippingPlanes->GetNumberOfItems()
                                        << " clipping planes are used.");
    }
  }

  if (property != in.PropertyUsed || property->GetMTime() != in.PropertyTime)
  {
    std::string why;
    // One function per component (independent); opacity over the second component and colour
    // over the first (colour and opacity); opacity over the fourth (RGBA).
    std::vector<slicecast::TransferFunction> functions;
    std::vector<float> weights;
    const slicecast::VolumeScene& scene = in.Scene;
    if (mode == slicecast::ComponentMode::Independent)
      for (int k = 0; k < components; ++k)
      {
        functions.push_back(SampleTransferFunction(property, k, scene.ChannelMappingInData(k)));
        weights.push_back(static_cast<float>(property->GetComponentWeight(k)));
      }
    else
    {
      functions.push_back(
        SampleTransferFunction(property, 0, scene.ChannelMappingInData(0), false, true));
      if (mode == slicecast::ComponentMode::ColorAndOpacity)
        functions.push_back(
          SampleTransferFunction(property, 0, scene.ChannelMappingInData(1), true, false));
    }
    if (components == 1)
      weights.clear(); // as the fixed-point mapper, which weighs one component by 1
    if (!in.Scene.SetTransferFunctions(functions, weights, &why))
    {
      vtkErrorMacro("Cannot use this volume property: " << why << ".");
      return false;
    }
    in.PropertyUsed = property;
    in.PropertyTime = property->GetMTime();
    ++in.TransferFunctionBuilds;
  }
  in.Scene.SetDataToWorld(ToGlm(vol->GetMatrix()));
  return true;
}

bool vtkSliceCastVolumeMapper::RenderFrame(vtkRenderer* ren, vtkVolume* vol, vtkCamera* cam,
  int width, int height, double aspect, double sampleDistance, bool interactive,
  vtkRenderWindow* abortWindow)
{
  Internals& in = *this->Internal;
  in.Aborted = false;
  in.AbortRequested = false;
  if (!this->UpdateScene(vol))
  {
    return false;
  }
  if (abortWindow && abortWindow->CheckAbortStatus())
  {
    in.Aborted = true;
    return false;
  }
  vtkVolumeProperty* property = vol->GetProperty();

  // 3. The view: VTK's camera and image size in the engine's terms.
  const slicecast::Camera camera = EngineCamera(cam, width, height, aspect);

  // 4. Render into the engine's premultiplied RGBA image.
  slicecast::RenderSettings settings;
  settings.Interpolate = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? slicecast::Interpolation::Nearest
    : slicecast::Interpolation::Linear;
  settings.Nearest = this->FixedPointNearest ? slicecast::NearestVoxel::LowerCorner
                                             : slicecast::NearestVoxel::Closest;
  settings.EarlyTermination = this->EarlyRayTermination != 0;
  settings.TerminationOpacity = static_cast<float>(this->TerminationOpacity);
  settings.Threads = this->NumberOfThreads;
  settings.SampleDistance = sampleDistance;
  // MidSlices and the samples halfway between slices that lie about SampleDistance apart are
  // for still frames; an interactive frame asks for speed.
  settings.MidSlices = this->MidSlices && !interactive;
  settings.HalfwaySamples = !interactive;
  settings.PreIntegrate = this->PreIntegration != 0;
  settings.Light = ToLighting(ren, cam, property);
  for (int k = 1; k < 4; ++k) // independent components' own materials
    settings.ChannelMaterials[k - 1] = glm::dvec4(property->GetAmbient(k), property->GetDiffuse(k),
      property->GetSpecular(k), property->GetSpecularPower(k));
  ToBlendMode(this->BlendMode, settings.Blend); // UpdateScene has checked it
  settings.AverageLo = std::min(this->AverageIPScalarRange[0], this->AverageIPScalarRange[1]);
  settings.AverageHi = std::max(this->AverageIPScalarRange[0], this->AverageIPScalarRange[1]);
  if (in.DepthLimits.size() == std::size_t(width) * height)
    settings.DepthLimits = in.DepthLimits.data();
  // Cropping regions: VTK gives the planes in data coordinates along the index axes (origin
  // plus index times spacing, without the direction matrix, as the fixed-point mapper takes
  // them); the engine's index space starts at the extent's first point, or for cell scalars
  // at the centre of its first cell, half a spacing further.
  settings.Crop.On = this->Cropping != 0;
  if (settings.Crop.On)
  {
    double origin[3], spacing[3];
    vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
    input->GetOrigin(origin);
    input->GetSpacing(spacing);
    const int* extent = input->GetExtent();
    const double half = in.VolumeCells ? 0.5 : 0.0;
    for (int a = 0; a < 3; ++a)
    {
      double p0 =
        (this->CroppingRegionPlanes[2 * a] - origin[a]) / spacing[a] - extent[2 * a] - half;
      double p1 =
        (this->CroppingRegionPlanes[2 * a + 1] - origin[a]) / spacing[a] - extent[2 * a] - half;
      if (p0 > p1)
        std::swap(p0, p1);
      settings.Crop.Planes[2 * a] = p0;
      settings.Crop.Planes[2 * a + 1] = p1;
    }
    settings.Crop.Flags = this->CroppingRegionFlags;
  }
  // Clipping planes, world space: each keeps the side its normal points to.
  if (this->ClippingPlanes)
  {
    vtkCollectionSimpleIterator it;
    this->ClippingPlanes->InitTraversal(it);
    while (vtkPlane* plane = this->ClippingPlanes->GetNextPlane(it))
    {
      if (!UsablePlane(plane))
        continue; // UpdateScene has warned
      double n[3], o[3];
      plane->GetNormal(n);
      plane->GetOrigin(o);
      settings.ClipPlanes.push_back(
        glm::dvec4(n[0], n[1], n[2], -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2])));
    }
  }
  // 5. Render, between the start and end events, with progress events from the engine's
  // reports (on this thread only), each of which asks the window whether to abort.
  struct
  {
    vtkSliceCastVolumeMapper* Mapper;
    vtkRenderWindow* Window;
    double Last;
  } progress{ this, abortWindow, 0.0 };
  settings.Progress = [&progress, &in](double fraction) {
    if (fraction > progress.Last)
    {
      progress.Last = fraction;
      progress.Mapper->InvokeEvent(vtkCommand::VolumeMapperRenderProgressEvent, &fraction);
    }
    return !in.AbortRequested && !(progress.Window && progress.Window->CheckAbortStatus());
  };
  this->InvokeEvent(vtkCommand::VolumeMapperRenderStartEvent, nullptr);
  const bool rendered = in.Renderer.Render(in.Scene, camera, settings, in.Image);
  this->InvokeEvent(vtkCommand::VolumeMapperRenderEndEvent, nullptr);
  if (!rendered)
  {
    in.Aborted = in.Renderer.Aborted();
    if (!in.Aborted)
    {
      vtkErrorMacro("The camera cannot see the volume (degenerate view).");
    }
    return false;
  }
  this->LastSamplesPerSlice = in.Renderer.SamplesPerSlice();
  this->LastSliceStride = in.Renderer.SlicesPerSample();
  slicecast::ApplyColorWindowLevel(in.Image, static_cast<float>(this->FinalColorWindow),
    static_cast<float>(this->FinalColorLevel));
  return true;
}

void vtkSliceCastVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  try
  {
    this->RenderToWindow(ren, vol);
  }
  catch (const std::bad_alloc&)
  {
    this->ReportOutOfMemory();
  }
}

void vtkSliceCastVolumeMapper::ReportOutOfMemory()
{
  Internals& in = *this->Internal;
  // Whatever was being built is dropped, and rebuilt by the next frame that has the memory.
  in.Scene.ReleaseGradients();
  in.VolumeValid = false; // the octree may be half built: rebuilt by the next frame
  in.PropertyUsed = nullptr;
  in.Image = slicecast::RGBAImage{};
  in.Bytes = std::vector<unsigned char>{};
  in.DoubledBytes = std::vector<unsigned char>{};
  in.DepthLimits = std::vector<float>{};
  vtkErrorMacro("Out of memory: the frame is not drawn. SliceCast needs, besides the volume, "
                "about 1/10 byte per voxel for its octree, 3 bytes per voxel for the gradients "
                "of shading or gradient opacity (per component), and about 42 bytes per image "
                "pixel.");
}

// Without VTK::RenderingSliceCastOpenGL2: through vtkRayCastImageDisplayHelper, as the
// fixed-point mapper draws.
bool vtkSliceCastVolumeMapper::DrawThroughHelper(
  vtkRenderer* ren, vtkVolume* vol, int w, int h, bool texelOnPixel)
{
  if (!this->ImageDisplayHelper)
  {
    this->ImageDisplayHelper = vtkRayCastImageDisplayHelper::New();
    if (this->ImageDisplayHelper)
    {
      this->ImageDisplayHelper->PreMultipliedColorsOn();
    }
  }
  if (!this->ImageDisplayHelper)
  {
    vtkErrorMacro("No image display is available: initialise VTK::RenderingSliceCastOpenGL2 "
                  "(vtk_module_autoinit in CMake; the slicecast Python package does) or, as for "
                  "vtkFixedPointVolumeRayCastMapper, VTK::RenderingVolumeOpenGL2 "
                  "(vtk_module_autoinit, or import vtkmodules.vtkRenderingVolumeOpenGL2 in "
                  "Python).");
    return false;
  }
  // The helper draws a linearly filtered texture whose coordinates run from its first texel's
  // centre to its last over the viewport: screen pixel x samples it (x + 1/2)(N - 1)/N texels
  // from the first centre, between texels. At the viewport's own size (ImageSampleDistance
  // 1) the image goes as a texture of twice its size, each pixel a 2 x 2 block: screen pixel
  // x then samples between texels 2x and 2x + 1 (the offset above is 2x + 1 - (x + 1/2)/w,
  // within [2x, 2x + 1]), which both hold pixel x, so the window shows the engine's image
  // texel on pixel (SliceCast.NoGLMatchesWindow). Stretched over a larger viewport, it is
  // drawn as it is.
  int origin[2] = { 0, 0 };
  if (texelOnPixel)
  {
    // Straight from the float image: the byte image is not kept beside the texture.
    this->Internal->Bytes = std::vector<unsigned char>{};
    std::vector<unsigned char>& doubled = this->Internal->DoubledBytes;
    doubled.resize(std::size_t(w) * h * 16);
    this->Internal->Image.ToBytes(doubled.data(), 2);
    int size[2] = { 2 * w, 2 * h };
    this->ImageDisplayHelper->RenderTexture(
      vol, ren, size, size, size, origin, ImageDepth(ren, vol), doubled.data());
  }
  else
  {
    int size[2] = { w, h };
    this->Internal->Image.ToBytes(this->Internal->Bytes);
    this->ImageDisplayHelper->RenderTexture(
      vol, ren, size, size, size, origin, ImageDepth(ren, vol), this->Internal->Bytes.data());
  }
  return true;
}

void vtkSliceCastVolumeMapper::RenderToWindow(vtkRenderer* ren, vtkVolume* vol)
{
  this->Timer->StartTimer();
  const double lastTime = this->TimeToDraw;
  const double lastDistance = this->LastImageSampleDistance;
  this->TimeToDraw = 0.0;
  int width = 0, height = 0;
  ren->GetTiledSize(&width, &height);
  const double distance = this->NextImageSampleDistance(vol, lastTime);
  const bool interactive = this->IsInteractive(vol);
  const double sampleDistance = this->NextSampleDistance(vol, interactive);
  const int w = std::max(1, static_cast<int>(width / distance));
  const int h = std::max(1, static_cast<int>(height / distance));
  if (width < 1 || height < 1)
  {
    return; // a zero-sized viewport: nothing to draw into
  }
  // Opaque geometry drawn before the volume: the depth buffer over the viewport, taken at
  // the image's pixel centres, stops the rays.
  std::vector<float>& limits = this->Internal->DepthLimits;
  limits.clear();
  if (this->IntermixIntersectingGeometry && ren->GetNumberOfPropsRendered() > 0)
  {
    int vw = 0, vh = 0, vx = 0, vy = 0;
    ren->GetTiledSizeAndOrigin(&vw, &vh, &vx, &vy);
    if (float* z = ren->GetRenderWindow()->GetZbufferData(vx, vy, vx + vw - 1, vy + vh - 1))
    {
      limits.resize(std::size_t(w) * h);
      for (int t = 0; t < h; ++t)
        for (int s = 0; s < w; ++s)
        {
          const int sx = std::min(vw - 1, static_cast<int>((s + 0.5) * vw / w));
          const int sy = std::min(vh - 1, static_cast<int>((t + 0.5) * vh / h));
          limits[std::size_t(t) * w + s] = 2.0f * z[std::size_t(sy) * vw + sx] - 1.0f;
        }
      delete[] z;
    }
  }
  // The display's implementation comes from an object factory (VTK::RenderingSliceCastOpenGL2;
  // else the display helper's, VTK::RenderingVolumeOpenGL2), which the program may initialise
  // after creating the mapper. Made before the frame, so that an observer of the frame's end
  // event (GetImageDisplay) sees what will draw it.
  if (!this->ImageDisplay)
  {
    this->ImageDisplay = vtkSliceCastImageDisplay::New();
  }
  const bool rendered = this->RenderFrame(ren, vol, ren->GetActiveCamera(), w, h,
    ren->GetTiledAspectRatio(), sampleDistance, interactive, ren->GetRenderWindow());
  limits.clear();
  if (!rendered)
  {
    if (this->Internal->Aborted)
    {
      // As if the frame had not been asked for: the next one starts from the same state.
      this->LastImageSampleDistance = lastDistance;
      this->TimeToDraw = lastTime;
    }
    return;
  }
  if (this->ImageDisplay)
  {
    // Texel on pixel at the viewport's size, stretched over it otherwise: a texture of the
    // image's own size either way.
    this->Internal->DoubledBytes = std::vector<unsigned char>{};
    this->Internal->Image.ToBytes(this->Internal->Bytes);
    if (!this->ImageDisplay->Draw(ren, w, h, this->Internal->Bytes.data(), ImageDepth(ren, vol)))
    {
      return;
    }
  }
  else if (!this->DrawThroughHelper(ren, vol, w, h, w == width && h == height))
  {
    return;
  }
  this->Timer->StopTimer();
  this->TimeToDraw = std::max(this->Timer->GetElapsedTime(), 0.0001);
}

float vtkSliceCastVolumeMapper::ComputeRequiredImageSampleDistance(
  float desiredTime, vtkRenderer* ren)
{
  return this->ComputeRequiredImageSampleDistance(desiredTime, ren, nullptr);
}

float vtkSliceCastVolumeMapper::ComputeRequiredImageSampleDistance(
  float desiredTime, vtkRenderer*, vtkVolume*)
{
  const double lo = std::min(this->MinimumImageSampleDistance, this->MaximumImageSampleDistance);
  const double hi = std::max(this->MinimumImageSampleDistance, this->MaximumImageSampleDistance);
  if (!(this->TimeToDraw > 0.0) || !(desiredTime > 0.0f))
  {
    return 1.0f;
  }
  const double wanted = this->LastImageSampleDistance * std::sqrt(this->TimeToDraw / desiredTime);
  return static_cast<float>(std::clamp(wanted, lo, hi));
}

float vtkSliceCastVolumeMapper::GetEstimatedRenderTime(vtkRenderer*, vtkVolume*)
{
  return static_cast<float>(this->TimeToDraw);
}

float vtkSliceCastVolumeMapper::GetEstimatedRenderTime(vtkRenderer* ren)
{
  return this->GetEstimatedRenderTime(ren, nullptr);
}

void vtkSliceCastVolumeMapper::AbortRender()
{
  this->Internal->AbortRequested = true;
}

double vtkSliceCastVolumeMapper::NextSampleDistance(vtkVolume* vol, bool interactive)
{
  (void)vol;
  if (this->LockSampleDistanceToInputSpacing)
  {
    // As the fixed-point mapper: from the input's spacing and size, twice it interactively.
    if (vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput()))
    {
      double spacing[3];
      int extent[6];
      input->GetSpacing(spacing);
      input->GetExtent(extent);
      const double locked = this->SpacingAdjustedSampleDistance(spacing, extent);
      return interactive ? 2.0 * locked : locked;
    }
  }
  return interactive ? this->InteractiveSampleDistance : this->SampleDistance;
}

bool vtkSliceCastVolumeMapper::IsInteractive(vtkVolume* vol)
{
  const double allocated = vol->GetAllocatedRenderTime();
  return this->AutoAdjustSampleDistances && allocated > 0.0 && allocated < 1.0;
}

double vtkSliceCastVolumeMapper::NextImageSampleDistance(vtkVolume* vol, double lastTime)
{
  double distance = this->ImageSampleDistance;
  const double allocated = vol->GetAllocatedRenderTime();
  if (this->IsInteractive(vol))
  {
    const double lo = std::min(this->MinimumImageSampleDistance, this->MaximumImageSampleDistance);
    const double hi = std::max(this->MinimumImageSampleDistance, this->MaximumImageSampleDistance);
    const double last = std::clamp(this->LastImageSampleDistance, lo, hi);
    // The last frame's time scales with the pixels, 1 / distance^2.
    const double wanted = lastTime > 0.0 ? last * std::sqrt(lastTime / allocated) : last;
    distance = std::clamp(std::clamp(wanted, last / 1.5, last * 1.5), lo, hi);
  }
  this->LastImageSampleDistance = distance;
  return distance;
}

bool vtkSliceCastVolumeMapper::RenderImage(
  vtkVolume* vol, vtkCamera* camera, int width, int height, vtkImageData* output)
{
  if (!vol || !camera || !output || width < 1 || height < 1)
  {
    vtkErrorMacro(
      "RenderImage needs a volume, a camera, an output image and a size of at least 1x1.");
    return false;
  }
  if (std::size_t(width) * std::size_t(height) > std::size_t(MaximumImagePixels))
  {
    vtkErrorMacro("RenderImage of " << width << " x " << height << " is too large: at most "
                                    << MaximumImagePixels << " pixels.");
    return false;
  }
  this->Timer->StartTimer();
  try
  {
    if (!this->RenderFrame(nullptr, vol, camera, width, height, static_cast<double>(width) / height,
          this->NextSampleDistance(vol, false), false, nullptr))
    {
      return false;
    }
    output->SetDimensions(width, height, 1);
    output->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  }
  catch (const std::bad_alloc&)
  {
    this->ReportOutOfMemory();
    return false;
  }
  auto* out = static_cast<unsigned char*>(output->GetScalarPointer());
  if (!out)
  {
    // vtkDataArray reports a failed allocation itself and leaves the array empty.
    this->ReportOutOfMemory();
    return false;
  }
  this->Internal->Image.ToBytes(out, 1);
  this->Timer->StopTimer();
  this->TimeToDraw = std::max(this->Timer->GetElapsedTime(), 0.0001);
  return true;
}

void vtkSliceCastVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LeafSize: " << this->LeafSize << "\n";
  os << indent << "EarlyRayTermination: " << (this->EarlyRayTermination ? "On" : "Off") << "\n";
  os << indent << "TerminationOpacity: " << this->TerminationOpacity << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "FixedPointNearest: " << (this->FixedPointNearest ? "On" : "Off") << "\n";
  os << indent << "MidSlices: " << (this->MidSlices ? "On" : "Off") << "\n";
  os << indent << "PreIntegration: " << (this->PreIntegration ? "On" : "Off") << "\n";
  os << indent
     << "IntermixIntersectingGeometry: " << (this->IntermixIntersectingGeometry ? "On" : "Off")
     << "\n";
  os << indent << "AutoAdjustSampleDistances: " << (this->AutoAdjustSampleDistances ? "On" : "Off")
     << "\n";
  os << indent << "MinimumImageSampleDistance: " << this->MinimumImageSampleDistance << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "LastImageSampleDistance: " << this->LastImageSampleDistance << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "InteractiveSampleDistance: " << this->InteractiveSampleDistance << "\n";
  os << indent << "LockSampleDistanceToInputSpacing: "
     << (this->LockSampleDistanceToInputSpacing ? "On" : "Off") << "\n";
  os << indent << "LastSamplesPerSlice: " << this->LastSamplesPerSlice << "\n";
  os << indent << "LastSliceStride: " << this->LastSliceStride << "\n";
  os << indent << "FinalColorWindow: " << this->FinalColorWindow << "\n";
  os << indent << "FinalColorLevel: " << this->FinalColorLevel << "\n";
  os << indent
     << "ImageDisplay: " << (this->ImageDisplay ? this->ImageDisplay->GetClassName() : "(none)")
     << "\n";
  os << indent << "ImageDisplayHelper: " << this->ImageDisplayHelper << "\n";
  os << indent << "LastFrame: " << this->Internal->Renderer.Counters().ToString() << "\n";
}
