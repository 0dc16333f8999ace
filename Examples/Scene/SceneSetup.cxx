#include "SceneSetup.h"

#include "vtkSliceCastVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkFixedPointRayCastImage.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace slicecast
{

bool ParsePreset(const std::string& name, Preset& preset)
{
  for (Preset p : { Preset::MRISkin, Preset::CTSkin, Preset::CTBone, Preset::CTBoneSkin,
         Preset::PhantomBone, Preset::PhantomSkin, Preset::MRISteep, Preset::CTBoneSteep,
         Preset::Plates, Preset::PlatesGradient })
  {
    if (name == PresetName(p))
    {
      preset = p;
      return true;
    }
  }
  return false;
}

const char* PresetName(Preset preset)
{
  switch (preset)
  {
    case Preset::MRISkin: return "mri-skin";
    case Preset::CTSkin: return "ct-skin";
    case Preset::CTBone: return "ct-bone";
    case Preset::CTBoneSkin: return "ct-boneskin";
    case Preset::PhantomBone: return "phantom-bone";
    case Preset::PhantomSkin: return "phantom-skin";
    case Preset::MRISteep: return "mri-steep";
    case Preset::CTBoneSteep: return "ct-bone-steep";
    case Preset::Plates: return "plates";
    case Preset::PlatesGradient: return "plates-gradient";
  }
  return "mri-skin";
}

Preset DefaultPreset(vtkImageData* image)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (scalars && scalars->GetRange(0)[0] < -500.0)
  {
    return Preset::CTSkin;
  }
  return Preset::MRISkin;
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty(Preset preset, bool linear)
{
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  switch (preset)
  {
    case Preset::MRISkin: // T1 MRI: scalp and skin above about 40
      opacity->AddPoint(0, 0.0);
      opacity->AddPoint(35, 0.0);
      opacity->AddPoint(60, 0.12);
      opacity->AddPoint(110, 0.35);
      opacity->AddPoint(255, 0.6);
      color->AddRGBPoint(0, 0.0, 0.0, 0.0);
      color->AddRGBPoint(40, 0.55, 0.3, 0.2);
      color->AddRGBPoint(80, 0.9, 0.65, 0.5);
      color->AddRGBPoint(140, 1.0, 0.9, 0.8);
      color->AddRGBPoint(255, 1.0, 1.0, 1.0);
      break;
    case Preset::CTSkin: // Hounsfield units: skin over air, bone faintly
      opacity->AddPoint(-1024, 0.0);
      opacity->AddPoint(-600, 0.0);
      opacity->AddPoint(-400, 0.08);
      opacity->AddPoint(0, 0.15);
      opacity->AddPoint(500, 0.3);
      opacity->AddPoint(1500, 0.6);
      opacity->AddPoint(3071, 0.6);
      color->AddRGBPoint(-1024, 0.0, 0.0, 0.0);
      color->AddRGBPoint(-500, 0.6, 0.35, 0.25);
      color->AddRGBPoint(0, 0.95, 0.7, 0.55);
      color->AddRGBPoint(500, 1.0, 0.95, 0.85);
      color->AddRGBPoint(3071, 1.0, 1.0, 1.0);
      break;
    case Preset::CTBone: // Hounsfield units: bone only
      opacity->AddPoint(-1024, 0.0);
      opacity->AddPoint(150, 0.0);
      opacity->AddPoint(700, 0.25);
      opacity->AddPoint(1500, 0.6);
      opacity->AddPoint(3071, 0.6);
      color->AddRGBPoint(-1024, 0.0, 0.0, 0.0);
      color->AddRGBPoint(150, 0.7, 0.55, 0.4);
      color->AddRGBPoint(400, 0.95, 0.9, 0.8);
      color->AddRGBPoint(3071, 1.0, 1.0, 1.0);
      break;
    case Preset::CTBoneSkin: // Hounsfield units: faint skin, opaque bone
      opacity->AddPoint(-1024, 0.0);
      opacity->AddPoint(-600, 0.0);
      opacity->AddPoint(-400, 0.04);
      opacity->AddPoint(100, 0.04);
      opacity->AddPoint(250, 0.0);
      opacity->AddPoint(300, 0.0);
      opacity->AddPoint(700, 0.8);
      opacity->AddPoint(3071, 0.95);
      color->AddRGBPoint(-1024, 0.0, 0.0, 0.0);
      color->AddRGBPoint(-500, 0.7, 0.45, 0.35);
      color->AddRGBPoint(100, 0.9, 0.65, 0.5);
      color->AddRGBPoint(300, 0.9, 0.85, 0.75);
      color->AddRGBPoint(3071, 1.0, 1.0, 1.0);
      break;
    case Preset::PhantomBone:
      opacity->AddPoint(0, 0.0);
      opacity->AddPoint(1300, 0.0);
      opacity->AddPoint(1700, 0.5);
      opacity->AddPoint(2400, 0.9);
      color->AddRGBPoint(0, 0.0, 0.0, 0.0);
      color->AddRGBPoint(1300, 0.8, 0.7, 0.55);
      color->AddRGBPoint(2400, 1.0, 1.0, 0.95);
      break;
    case Preset::PhantomSkin:
      opacity->AddPoint(0, 0.0);
      opacity->AddPoint(500, 0.0);
      opacity->AddPoint(900, 0.1);
      opacity->AddPoint(1100, 0.2);
      opacity->AddPoint(2400, 0.4);
      color->AddRGBPoint(0, 0.0, 0.0, 0.0);
      color->AddRGBPoint(600, 0.6, 0.35, 0.25);
      color->AddRGBPoint(1000, 0.95, 0.7, 0.55);
      color->AddRGBPoint(2400, 1.0, 1.0, 0.95);
      break;
    case Preset::MRISteep: // 255 levels: 0 to 0.8 over 5 (2 %), at the scalp
      opacity->AddPoint(0, 0.0);
      opacity->AddPoint(60, 0.0);
      opacity->AddPoint(65, 0.8);
      opacity->AddPoint(255, 0.8);
      color->AddRGBPoint(0, 0.0, 0.0, 0.0);
      color->AddRGBPoint(60, 0.85, 0.6, 0.45);
      color->AddRGBPoint(255, 1.0, 0.95, 0.9);
      break;
    case Preset::CTBoneSteep: // the CT head's 4000 HU: 0 to 0.9 over 80 (2 %)
      opacity->AddPoint(-1024, 0.0);
      opacity->AddPoint(400, 0.0);
      opacity->AddPoint(480, 0.9);
      opacity->AddPoint(3071, 0.9);
      color->AddRGBPoint(-1024, 0.0, 0.0, 0.0);
      color->AddRGBPoint(400, 0.9, 0.8, 0.65);
      color->AddRGBPoint(3071, 1.0, 1.0, 1.0);
      break;
    case Preset::Plates:
    case Preset::PlatesGradient:
      opacity->AddPoint(0, 0.0);
      opacity->AddPoint(20, 0.0);
      opacity->AddPoint(200, 0.5);
      opacity->AddPoint(255, 0.5);
      color->AddRGBPoint(0, 0.0, 0.0, 0.0);
      color->AddRGBPoint(100, 0.9, 0.5, 0.2);
      color->AddRGBPoint(200, 1.0, 0.9, 0.6);
      color->AddRGBPoint(255, 1.0, 0.9, 0.6);
      break;
  }
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationType(linear ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
  property->ShadeOff();
  if (preset == Preset::PlatesGradient)
  {
    // The edges of the plates: gradient opacity from nothing at flat values to full at a
    // magnitude of a quarter of the range over a voxel.
    auto gradient = vtkSmartPointer<vtkPiecewiseFunction>::New();
    gradient->AddPoint(0, 0.0);
    gradient->AddPoint(10, 0.0);
    gradient->AddPoint(60, 1.0);
    gradient->AddPoint(255, 1.0);
    property->SetGradientOpacity(gradient);
    property->ShadeOn();
  }
  return property;
}

bool ParseMapper(const std::string& name, MapperKind& kind)
{
  if (name == "slicecast")
    kind = MapperKind::SliceCast;
  else if (name == "fixedpoint")
    kind = MapperKind::FixedPoint;
  else
    return false;
  return true;
}

const char* MapperName(MapperKind kind)
{
  return kind == MapperKind::SliceCast ? "slicecast" : "fixedpoint";
}

vtkSmartPointer<vtkVolumeMapper> MakeMapper(MapperKind kind)
{
  if (kind == MapperKind::SliceCast)
  {
    return vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  }
  auto fixed = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  fixed->SetSampleDistance(1.0);
  fixed->AutoAdjustSampleDistancesOff();
  fixed->SetImageSampleDistance(1.0);
  return fixed;
}

void SetupCamera(vtkRenderer* renderer, vtkVolume* volume, double azimuth, double elevation,
  bool parallel, double zoom)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  double bounds[6];
  volume->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] + 1.0, centre[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetParallelProjection(parallel);
  renderer->ResetCamera(bounds);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(zoom);
  renderer->ResetCameraClippingRange(bounds);
}

vtkSmartPointer<vtkImageData> MakePlates()
{
  constexpr int n = 128;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(1.0, 1.0, 1.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* v = static_cast<unsigned char*>(image->GetScalarPointer());
  // A structure of one voxel's thickness at signed distance d from its middle: 200 over
  // |d| <= 0.5, falling linearly to 0 at |d| = 1.5 (an ideal one-voxel slab, sampled with
  // the voxels' own footprint).
  auto slab = [](double d) {
    d = std::abs(d);
    return d <= 0.5 ? 1.0 : (d < 1.5 ? 1.5 - d : 0.0);
  };
  const double c = (n - 1) / 2.0, inv3 = 1.0 / std::sqrt(3.0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double x = i - c, y = j - c, z = k - c;
        double w = 0.0;
        w = std::max(w, slab(z - 20.0));                                // perpendicular to z
        w = std::max(w, slab((x + y + z) * inv3 + 25.0));               // oblique
        w = std::max(w, slab(x - 40.0));                                // perpendicular to x
        w = std::max(w, slab(std::sqrt(x * x + y * y + z * z) - 30.0)); // a shell
        const bool inside = std::abs(x) < 55 && std::abs(y) < 55 && std::abs(z) < 55;
        v[(std::size_t(k) * n + j) * n + i] =
          inside ? static_cast<unsigned char>(200.0 * w + 0.5) : 0;
      }
  return image;
}

vtkSmartPointer<vtkImageData> MakePhantom(int shrink)
{
  shrink = std::max(shrink, 1);
  const int nx = 587 / shrink, ny = 341 / shrink, nz = 1878 / shrink;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(shrink, shrink, shrink);
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  auto* v = static_cast<unsigned short*>(image->GetScalarPointer());
  // Millimetres from the body's axis; z from the feet (0) to the head (1878).
  const double cx = 293.0, cy = 170.0;
  std::uint32_t noise = 12345u;
  for (int k = 0; k < nz; ++k)
  {
    const double z = k * shrink;
    // Body cross-section: head, trunk, two legs.
    const bool head = z > 1600.0, legs = z < 900.0;
    const double hx = head ? 85.0 : (legs ? 70.0 : 250.0),
                 hy = head ? 105.0 : (legs ? 75.0 : 150.0);
    for (int j = 0; j < ny; ++j)
    {
      const double y = j * shrink - cy;
      for (int i = 0; i < nx; ++i)
      {
        const double x = i * shrink - cx;
        noise = noise * 1664525u + 1013904223u;
        const double jitter = double(noise >> 24) / 255.0 * 40.0 - 20.0;
        double r;
        if (legs)
        {
          const double lx = std::abs(x) - 110.0; // two legs 110 mm off the axis
          r = std::sqrt((lx / hx) * (lx / hx) + (y / hy) * (y / hy));
        }
        else
        {
          r = std::sqrt((x / hx) * (x / hx) + (y / hy) * (y / hy));
        }
        double value = 0.0;
        if (r < 1.0)
        {
          value = r > 0.96 ? 950.0 : (r > 0.85 ? 900.0 : 1050.0); // skin, fat, tissue
          // Bones: skull shell, spine, ribs, leg bones.
          const double spine = std::sqrt(x * x + (y - 90.0) * (y - 90.0));
          const bool skull = head && r > 0.75 && r < 0.88;
          const bool column = !legs && !head && spine < 22.0;
          const bool rib = !legs && !head && z > 1150.0 && z < 1500.0 &&
            std::fmod(z, 40.0) < 12.0 && r > 0.7 && r < 0.8;
          const double lx = std::abs(x) - 110.0;
          const bool femur = legs && std::sqrt(lx * lx + y * y) < 18.0;
          if (skull || column || rib || femur)
            value = 1500.0 + 800.0 * (1.0 - r);
          value += jitter;
        }
        v[(std::size_t(k) * ny + j) * nx + i] =
          static_cast<unsigned short>(std::clamp(value, 0.0, 65535.0));
      }
    }
  }
  return image;
}

vtkSmartPointer<vtkRenderWindow> MakeWindow(
  vtkVolume* volume, int width, int height, bool offscreen)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0.0, 0.0, 0.0);
  if (volume)
    renderer->AddVolume(volume);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(offscreen ? 1 : 0);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  return window;
}

std::vector<unsigned char> ReadPixels(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  auto data = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, data);
  const unsigned char* p = data->GetPointer(0);
  return std::vector<unsigned char>(p, p + std::size_t(size[0]) * size[1] * 3);
}

bool FixedPointRayRegion(
  vtkFixedPointVolumeRayCastMapper* mapper, int width, int height, std::array<int, 4>& region)
{
  vtkFixedPointRayCastImage* image = mapper ? mapper->GetRayCastImage() : nullptr;
  if (!image || !image->GetImage())
    return false;
  const int* viewport = image->GetImageViewportSize();
  const int* memory = image->GetImageMemorySize();
  const int* used = image->GetImageInUseSize();
  if (viewport[0] != width || viewport[1] != height || used[0] > memory[0] || used[1] > memory[1])
    return false;
  const int* origin = image->GetImageOrigin();
  region = { origin[0], origin[1], used[0], used[1] };
  return true;
}

std::vector<unsigned char> FixedPointRayImage(
  vtkFixedPointVolumeRayCastMapper* mapper, int width, int height, std::array<int, 4>* region)
{
  std::array<int, 4> rays;
  if (!FixedPointRayRegion(mapper, width, height, rays))
    return {};
  if (region)
    *region = rays;
  vtkFixedPointRayCastImage* image = mapper->GetRayCastImage();
  const int memoryWidth = image->GetImageMemorySize()[0];
  std::vector<unsigned char> rgb(std::size_t(width) * height * 3, 0);
  const unsigned short* texels = image->GetImage();
  for (int j = 0; j < rays[3]; ++j)
    for (int i = 0; i < rays[2]; ++i)
    {
      const int x = rays[0] + i, y = rays[1] + j;
      if (x < 0 || y < 0 || x >= width || y >= height)
        continue;
      const unsigned short* texel = texels + (std::size_t(j) * memoryWidth + i) * 4;
      for (int c = 0; c < 3; ++c)
        rgb[(std::size_t(y) * width + x) * 3 + c] =
          static_cast<unsigned char>(std::lround(std::min(1.0, 2.0 * texel[c] / 65535.0) * 255.0));
    }
  return rgb;
}

} // namespace slicecast
