// Bad input gives a clear VTK error or a correct image, never a crash: no input, an empty
// extent, a volume one voxel thick, cell scalars (drawn) and cell scalars too thin, NaN
// scalars, infinite scalars in every blend mode, three dependent and five components, the
// isosurface blend mode, a 1x1 viewport, a zero-sized viewport and a camera inside the volume.
//
// Usage: TestSliceCastBadInput COLIN27
#include "ImageComparison.h"
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace
{

int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
}

// Collects the mapper's errors and warnings instead of printing them.
struct Messages
{
  std::vector<std::string> Errors, Warnings;
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  bool ErrorHas(const std::string& text) const
  {
    for (const std::string& e : this->Errors)
      if (e.find(text) != std::string::npos)
        return true;
    return false;
  }
  bool WarningHas(const std::string& text) const
  {
    for (const std::string& w : this->Warnings)
      if (w.find(text) != std::string::npos)
        return true;
    return false;
  }
};

void Collect(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* m = static_cast<Messages*>(clientData);
  const std::string text = callData ? static_cast<const char*>(callData) : "";
  (event == vtkCommand::ErrorEvent ? m->Errors : m->Warnings).push_back(text);
}

vtkSmartPointer<vtkImageData> Sphere(int n, int type, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(type, components);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  const double c = 0.5 * (n - 1);
  for (int k = 0, id = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++id)
      {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        for (int comp = 0; comp < components; ++comp)
          s->SetComponent(id, comp, r < 0.35 * n ? 200.0 - 2.0 * r : 0.0);
      }
  return image;
}

std::vector<unsigned char> Pixels(vtkImageData* rgba)
{
  const auto* p = static_cast<const unsigned char*>(rgba->GetScalarPointer());
  const int* d = rgba->GetDimensions();
  return std::vector<unsigned char>(p, p + std::size_t(d[0]) * d[1] * 4);
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s COLIN27\n", argv[0]);
    return 2;
  }
  Messages messages;
  auto collect = vtkSmartPointer<vtkCallbackCommand>::New();
  collect->SetCallback(Collect);
  collect->SetClientData(&messages);
  auto mapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  mapper->AddObserver(vtkCommand::ErrorEvent, collect);
  mapper->AddObserver(vtkCommand::WarningEvent, collect);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(slicecast::MakeProperty(slicecast::Preset::MRISkin, true));
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(volume, 64, 64, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  auto output = vtkSmartPointer<vtkImageData>::New();
  auto renderImage = [&](int w, int h) {
    messages.Clear();
    return mapper->RenderImage(volume, renderer->GetActiveCamera(), w, h, output);
  };

  // No input. In a window VTK's renderer does not hand the mapper a volume with no input (nor
  // does it any mapper): nothing is drawn, nothing said.
  Check(!renderImage(32, 32) && messages.ErrorHas("No input"), "no input: error 'No input'");
  messages.Clear();
  window->Render();
  {
    long drawn = 0;
    for (unsigned char c : slicecast::ReadPixels(window))
      drawn += c > 0;
    Check(drawn == 0 && messages.Errors.empty(), "no input in a window: nothing drawn, no crash");
  }

  // An empty extent.
  auto empty = vtkSmartPointer<vtkImageData>::New();
  empty->SetExtent(0, -1, 0, -1, 0, -1);
  empty->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  mapper->SetInputData(empty);
  Check(!renderImage(32, 32) && (messages.ErrorHas("empty") || messages.ErrorHas("no scalars")),
    "empty extent: error");
  window->Render();

  // One voxel thick.
  auto thin = vtkSmartPointer<vtkImageData>::New();
  thin->SetDimensions(20, 20, 1);
  thin->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  thin->GetPointData()->GetScalars()->Fill(100);
  mapper->SetInputData(thin);
  Check(!renderImage(32, 32) && messages.ErrorHas("at least 2 voxels"), "one voxel thick: error");
  window->Render();

  // Cell scalars are drawn (TestSliceCastCellScalars checks the image); one cell thick, or a
  // single layer of points (cells of no thickness), they are too thin: an error.
  auto cells = vtkSmartPointer<vtkImageData>::New();
  cells->SetDimensions(17, 17, 17);
  cells->GetCellData()->SetScalars(Sphere(16, VTK_UNSIGNED_CHAR, 1)->GetPointData()->GetScalars());
  mapper->SetInputData(cells);
  slicecast::SetupCamera(renderer, volume, 30.0, 20.0, false);
  {
    const bool rendered = renderImage(32, 32);
    long lit = 0;
    for (unsigned char c : Pixels(output))
      lit += c > 0;
    Check(rendered && messages.Errors.empty() && lit > 0,
      "cell scalars: drawn, no error (" + std::to_string(lit) + " lit)");
  }
  for (int thickness : { 2, 1 })
  {
    auto flat = vtkSmartPointer<vtkImageData>::New();
    flat->SetDimensions(9, 9, thickness);
    auto flatScalars = vtkSmartPointer<vtkUnsignedCharArray>::New();
    flatScalars->SetNumberOfTuples(8 * 8);
    flatScalars->Fill(100);
    flat->GetCellData()->SetScalars(flatScalars);
    mapper->SetInputData(flat);
    Check(!renderImage(32, 32) && messages.ErrorHas("at least 2 cells"),
      "cell scalars " + std::to_string(thickness) + " point(s) thick: error");
    window->Render();
  }

  // Components: three independent ones are drawn; three dependent ones, and five, are not.
  mapper->SetInputData(Sphere(16, VTK_UNSIGNED_CHAR, 3));
  {
    const bool drawn = renderImage(32, 32);
    long lit = 0;
    for (unsigned char c : Pixels(output))
      lit += c > 0;
    Check(drawn && messages.Errors.empty() && lit > 0, "3 independent components: drawn, no error");
  }
  volume->GetProperty()->IndependentComponentsOff();
  Check(!renderImage(32, 32) && messages.ErrorHas("Dependent components"),
    "3 dependent components: error");
  volume->GetProperty()->IndependentComponentsOn();
  mapper->SetInputData(Sphere(16, VTK_UNSIGNED_CHAR, 5));
  Check(!renderImage(32, 32) && messages.ErrorHas("1 to 4 components"), "5 components: error");
  mapper->SetInputData(Sphere(16, VTK_UNSIGNED_CHAR, 1));
  mapper->SetBlendModeToIsoSurface();
  Check(!renderImage(32, 32) && messages.ErrorHas("not supported"), "isosurface blend: error");
  mapper->SetBlendModeToComposite();

  // What is ignored gives one warning, and the volume is still drawn.
  mapper->SetInputData(Sphere(24, VTK_UNSIGNED_CHAR, 1));
  slicecast::SetupCamera(renderer, volume, 30.0, 20.0, false);
  auto unsupported = [&](const char* what, const char* text, auto on, auto off) {
    on();
    const bool rendered = renderImage(32, 32);
    const bool warned = messages.WarningHas(text);
    long lit = 0;
    for (unsigned char c : Pixels(output))
      lit += c > 0;
    Check(rendered && warned && messages.Errors.empty() && lit > 0,
      std::string(what) + ": warning, still drawn (rendered " + std::to_string(rendered) +
        ", warned " + std::to_string(warned) + ", " + std::to_string(messages.Errors.size()) +
        " errors, " + std::to_string(lit) + " lit)");
    off();
  };
  // Seven clipping planes, one more than the engine takes (each keeps the whole volume).
  unsupported(
    "seven clipping planes", "first 6",
    [&] {
      for (int i = 0; i < 7; ++i)
      {
        auto plane = vtkSmartPointer<vtkPlane>::New();
        plane->SetOrigin(-1000.0, -1000.0, -1000.0);
        plane->SetNormal(1.0, 1.0, 1.0);
        mapper->AddClippingPlane(plane);
      }
    },
    [&] { mapper->RemoveAllClippingPlanes(); });

  // A clipping plane with a zero or NaN normal, or a NaN origin: a warning, and the plane
  // ignored (the image without it). A NaN normal used to blank the image silently.
  {
    const bool plainOk = renderImage(32, 32);
    const std::vector<unsigned char> plain = Pixels(output);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double planes[3][6] = { { 0, 0, 0, 12, 12, 12 }, { nan, 1, 0, 12, 12, 12 },
      { 1, 0, 0, nan, 12, 12 } };
    const char* names[3] = { "zero normal", "NaN normal", "NaN origin" };
    for (int i = 0; i < 3; ++i)
    {
      auto plane = vtkSmartPointer<vtkPlane>::New();
      plane->SetNormal(planes[i][0], planes[i][1], planes[i][2]);
      plane->SetOrigin(planes[i][3], planes[i][4], planes[i][5]);
      mapper->AddClippingPlane(plane);
      const bool clippedOk = renderImage(32, 32);
      Check(plainOk && clippedOk && messages.WarningHas("is ignored") && messages.Errors.empty() &&
          Pixels(output) == plain,
        std::string("clipping plane with a ") + names[i] + ": warning, the image without it");
      mapper->RemoveAllClippingPlanes();
    }
  }

  // The average blend mode with a NaN AverageIPScalarRange: an error (it blanked silently).
  mapper->SetBlendModeToAverageIntensity();
  mapper->SetAverageIPScalarRange(std::numeric_limits<double>::quiet_NaN(), 100.0);
  Check(!renderImage(32, 32) && messages.ErrorHas("AverageIPScalarRange"),
    "average with a NaN AverageIPScalarRange: error");
  mapper->SetAverageIPScalarRange(-1e30, 1e30);
  Check(renderImage(32, 32) && messages.Errors.empty(), "average with a range of numbers: drawn");
  mapper->SetBlendModeToComposite();

  // Colour transfer functions above 1 (and below 0) are clamped as VTK clamps them: no
  // premultiplied colour exceeds its opacity (401 pixels did).
  {
    vtkSmartPointer<vtkVolumeProperty> bright =
      slicecast::MakeProperty(slicecast::Preset::MRISkin, true);
    bright->GetRGBTransferFunction()->RemoveAllPoints();
    bright->GetRGBTransferFunction()->AddRGBPoint(0.0, -0.5, 0.2, 1.8);
    bright->GetRGBTransferFunction()->AddRGBPoint(200.0, 2.5, 1.5, -1.0);
    vtkSmartPointer<vtkVolumeProperty> kept = volume->GetProperty();
    volume->SetProperty(bright);
    const bool ok = renderImage(32, 32);
    const std::vector<unsigned char> p = Pixels(output);
    long above = 0, lit = 0;
    for (std::size_t i = 0; i < p.size(); i += 4)
    {
      lit += p[i + 3] > 0;
      for (int c = 0; c < 3; ++c)
        above += p[i + c] > p[i + 3];
    }
    Check(ok && lit > 100 && above == 0,
      "colours outside [0, 1]: no colour above its opacity (" + std::to_string(above) + " of " +
        std::to_string(lit) + " pixels)");
    volume->SetProperty(kept);
  }

  // Bad geometry: an array shorter than the extent, and a spacing of 0 or NaN.
  {
    auto shortArray = vtkSmartPointer<vtkImageData>::New();
    shortArray->SetDimensions(20, 20, 20);
    auto values = vtkSmartPointer<vtkUnsignedCharArray>::New();
    values->SetNumberOfTuples(100);
    values->Fill(100);
    shortArray->GetPointData()->SetScalars(values);
    mapper->SetInputData(shortArray);
    Check(!renderImage(32, 32) && messages.ErrorHas("too short"), "array too short: error");
    for (double bad : { 0.0, std::numeric_limits<double>::quiet_NaN() })
    {
      vtkSmartPointer<vtkImageData> flat = Sphere(16, VTK_UNSIGNED_CHAR, 1);
      flat->SetSpacing(1.0, bad, 1.0);
      mapper->SetInputData(flat);
      Check(!renderImage(32, 32) && messages.ErrorHas("spacing"),
        "spacing " + std::to_string(bad) + ": error 'spacing ... is invalid'");
      window->Render();
    }
    mapper->SetInputData(Sphere(24, VTK_UNSIGNED_CHAR, 1));
  }

  // NaN scalars in an empty corner: a warning, and the same image as zeros there.
  vtkSmartPointer<vtkImageData> clean = Sphere(40, VTK_FLOAT, 1);
  vtkSmartPointer<vtkImageData> withNaN = Sphere(40, VTK_FLOAT, 1);
  auto* f = vtkFloatArray::SafeDownCast(withNaN->GetPointData()->GetScalars());
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i)
        f->SetValue((k * 40 + j) * 40 + i, std::numeric_limits<float>::quiet_NaN());
  mapper->SetInputData(clean);
  slicecast::SetupCamera(renderer, volume, 30.0, 20.0, false);
  const bool cleanOk = renderImage(64, 64);
  const std::vector<unsigned char> cleanPixels = Pixels(output);
  mapper->SetInputData(withNaN);
  const bool nanOk = renderImage(64, 64);
  Check(cleanOk && nanOk && messages.WarningHas("NaN") && messages.Errors.empty(),
    "NaN scalars: warning, no error");
  Check(cleanPixels == Pixels(output), "NaN scalars: the image of the same volume without them");
  long lit = 0;
  for (unsigned char c : cleanPixels)
    lit += c > 0;
  Check(lit > 1000, "NaN scalars: the sphere is visible");

  // Infinite scalars: the tables span the finite range and infinities take their ends, with
  // a warning. A +Inf voxel crashed maximum intensity (Inf times the zero scale of an
  // infinite range: a NaN used as a table index) and blanked the other modes. A block of
  // +Inf in one corner and of -Inf in another render as the sphere's maximum and minimum there, in
  // every blend mode.
  auto corners = [&](float high, float low) {
    vtkSmartPointer<vtkImageData> image = Sphere(40, VTK_FLOAT, 1);
    auto* g = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
        {
          g->SetValue((k * 40 + j) * 40 + i, high);
          g->SetValue(((39 - k) * 40 + j) * 40 + i, low);
        }
    return image;
  };
  const float infinity = std::numeric_limits<float>::infinity();
  // The sphere's own extremes, which the infinities take.
  double extremes[2];
  Sphere(40, VTK_FLOAT, 1)->GetPointData()->GetScalars()->GetRange(extremes);
  vtkSmartPointer<vtkImageData> finiteCorners =
    corners(static_cast<float>(extremes[1]), static_cast<float>(extremes[0]));
  vtkSmartPointer<vtkImageData> infiniteCorners = corners(infinity, -infinity);
  const std::pair<int, const char*> blends[] = { { vtkVolumeMapper::COMPOSITE_BLEND, "composite" },
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, "maximum" },
    { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, "minimum" },
    { vtkVolumeMapper::ADDITIVE_BLEND, "additive" },
    { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, "average" } };
  slicecast::SetupCamera(renderer, volume, 30.0, 20.0, false);
  for (int interpolation : { VTK_LINEAR_INTERPOLATION, VTK_NEAREST_INTERPOLATION })
    for (const auto& blend : blends)
    {
      volume->GetProperty()->SetInterpolationType(interpolation);
      mapper->SetBlendMode(blend.first);
      mapper->SetInputData(finiteCorners);
      const bool finiteOk = renderImage(64, 64);
      const std::vector<unsigned char> finitePixels = Pixels(output);
      mapper->SetInputData(infiniteCorners);
      const bool infOk = renderImage(64, 64);
      long shown = 0;
      for (std::size_t p = 3; p < finitePixels.size(); p += 4)
        shown += finitePixels[p] > 0;
      const std::string name = std::string("infinite scalars, ") + blend.second +
        (interpolation == VTK_LINEAR_INTERPOLATION ? ", linear" : ", nearest");
      Check(finiteOk && infOk && messages.WarningHas("infinite") && messages.Errors.empty(),
        name + ": warning, no error");
      // The minimum of the sphere is its empty background everywhere: nothing to show.
      Check(Pixels(output) == finitePixels &&
          (blend.first == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND || shown > 500),
        name + ": the image of the finite extremes in their place (" + std::to_string(shown) +
          " pixels shown)");
    }
  volume->GetProperty()->SetInterpolationTypeToLinear();
  mapper->SetBlendModeToComposite();

  // A 1x1 image: its one ray is the centre ray of an odd-sized image of the same view.
  vtkSmartPointer<vtkImageData> sphere = Sphere(40, VTK_UNSIGNED_CHAR, 1);
  mapper->SetInputData(sphere);
  Check(renderImage(65, 65), "65x65 image");
  const std::vector<unsigned char> big = Pixels(output);
  Check(renderImage(1, 1) && messages.Errors.empty(), "1x1 image: no error");
  const std::vector<unsigned char> one = Pixels(output);
  bool same = true;
  for (int c = 0; c < 4; ++c)
    same = same && std::abs(int(one[c]) - int(big[(32 * 65 + 32) * 4 + c])) <= 1;
  Check(same && one[3] > 0, "1x1 image: the centre pixel of the 65x65 image");
  window->SetSize(1, 1);
  messages.Clear();
  window->Render();
  Check(messages.Errors.empty(), "1x1 window: no error");
  window->SetSize(64, 64);

  // A zero-sized viewport: nothing drawn, nothing said.
  renderer->SetViewport(0.25, 0.25, 0.25, 0.25);
  messages.Clear();
  window->Render();
  Check(messages.Errors.empty(), "zero-sized viewport: no error, no crash");
  renderer->SetViewport(0.0, 0.0, 1.0, 1.0);
  Check(!renderImage(0, 10) && messages.ErrorHas("1x1"), "RenderImage of 0x10: error");

  // The camera inside the Colin27 head, looking at the face from within: our image and the
  // fixed-point mapper's, both clipped at the near plane.
  std::string error;
  vtkSmartPointer<vtkImageData> head = slicecast::ReadVolume(argv[1], error);
  Check(head != nullptr, "read " + std::string(argv[1]) + " " + error);
  if (head)
  {
    window->SetSize(128, 128);
    mapper->SetInputData(head);
    volume->SetProperty(slicecast::MakeProperty(slicecast::Preset::MRISkin, true));
    double b[6];
    head->GetBounds(b);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetParallelProjection(0);
    camera->SetFocalPoint(0.5 * (b[0] + b[1]), b[3], 0.5 * (b[4] + b[5]));
    camera->SetPosition(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(60.0);
    camera->SetClippingRange(1.0, 400.0);
    messages.Clear();
    window->Render();
    const std::vector<unsigned char> ours = slicecast::ReadPixels(window);
    Check(messages.Errors.empty(), "camera inside: no error");
    vtkSmartPointer<vtkVolumeMapper> fixed =
      slicecast::MakeMapper(slicecast::MapperKind::FixedPoint);
    fixed->SetInputData(head);
    volume->SetMapper(fixed);
    window->Render();
    const std::vector<unsigned char> theirs = slicecast::ReadPixels(window);
    const double psnr = slicecast::testing::PSNR(ours, theirs, 128, 128);
    if (std::getenv("SLICECAST_SAVE"))
    {
      slicecast::testing::WritePNG(
        std::string(std::getenv("SLICECAST_SAVE")) + "/inside_slicecast.png", ours, 128, 128);
      slicecast::testing::WritePNG(
        std::string(std::getenv("SLICECAST_SAVE")) + "/inside_fixedpoint.png", theirs, 128, 128);
    }
    long seen = 0;
    for (unsigned char c : theirs)
      seen += c > 8;
    std::printf(
      "camera inside: PSNR %.2f dB against the fixed-point mapper, %ld lit channels\n", psnr, seen);
    Check(psnr >= 30.0 && seen > 128 * 128 / 10,
      "camera inside: matches the fixed-point mapper (PSNR >= 30)");
  }
  std::printf("%d failure%s\n", failures, failures == 1 ? "" : "s");
  return failures == 0 ? 0 : 1;
}
