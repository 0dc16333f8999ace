// slicecast-view: looks at a volume in an interactive window, with SliceCast or with VTK's
// fixed-point mapper. Dragging renders at the interactive update rate: AutoAdjustSampleDistances
// lowers the image resolution frame by frame (by at most a factor of 1.5 a frame) to meet the
// frame time, and SliceCast's InteractiveSampleDistance samples every second slice; when the
// mouse is released, the still frame is back at full quality. The frame rate, the mapper, the
// image sample distance and the preset are shown on screen.
//
// Keys: 1 to 4 choose a transfer-function preset (mri-skin, ct-skin, ct-bone, ct-boneskin),
// m switches the mapper (SliceCast / fixed point), s turns shading on and off, r resets the
// camera, q quits.
//
// Two test modes:
// - --frames N opens no interactor: it renders N interactive frames offscreen, turning the
//   camera a little each time, then one still frame, prints the image sample distance and
//   slice stride of each, and checks that the still frame is at full quality.
// - --script opens the window and drives it through its interactor: a left-button drag,
//   then the keys 2, m, s, 1 and m, each event sent with InvokeEvent as a window system would
//   send it. It checks that every event rendered a frame, that the drag's frames were coarser
//   and the still frames at full resolution, that each key did what it says, and that the
//   frame rate is on screen.
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#ifdef SLICECAST_VIEW_TEXT
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{

const char* Usage()
{
  return "usage: slicecast-view INPUT [options]\n"
         "  --size WxH        window size (default 512x512)\n"
         "  --preset NAME     mri-skin | ct-skin | ct-bone | ct-boneskin (default: by data range)\n"
         "  --rate FPS        interactive update rate, frames a second (default 15)\n"
         "  --max-distance D  largest image sample distance while interacting (default 4)\n"
         "  --threads N       rendering threads (default: one per hardware thread)\n"
         "  --frames N        no interactor: N interactive frames offscreen, then a still one,\n"
         "                    printing the image sample distance of each\n"
         "  --script          a scripted drag and key presses through the interactor, checked\n"
         "Drag with the left button to rotate, the right to zoom, the middle to pan.\n"
         "Keys: 1-4 presets (mri-skin, ct-skin, ct-bone, ct-boneskin), m mapper (SliceCast /\n"
         "fixed point), s shading, r reset the camera, q quit.";
}

struct Options
{
  std::string Input;
  int Width = 512, Height = 512;
  slicecast::Preset TransferFunction = slicecast::Preset::MRISkin;
  bool PresetGiven = false;
  double Rate = 15.0;
  double MaxDistance = 4.0;
  int Threads = 0;
  int Frames = 0;
  bool Script = false;
};

bool Parse(int argc, char* argv[], Options& o, std::string& error)
{
  auto fail = [&](const std::string& why) {
    error = why;
    return false;
  };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    const std::string v = hasValue ? argv[i + 1] : "";
    char* end = nullptr;
    if (arg == "--size" && hasValue)
    {
      char x = 0;
      if (std::sscanf(v.c_str(), "%d%c%d", &o.Width, &x, &o.Height) != 3 || x != 'x' ||
        o.Width < 1 || o.Height < 1)
        return fail("bad size '" + v + "' (WxH)");
      ++i;
    }
    else if (arg == "--preset" && hasValue)
    {
      if (!slicecast::ParsePreset(v, o.TransferFunction))
        return fail("unknown preset '" + v + "'");
      o.PresetGiven = true;
      ++i;
    }
    else if ((arg == "--rate" || arg == "--max-distance") && hasValue)
    {
      const double d = std::strtod(v.c_str(), &end);
      if (!end || *end || !(d > 0.0))
        return fail("bad number '" + v + "' for " + arg);
      (arg == "--rate" ? o.Rate : o.MaxDistance) = d;
      ++i;
    }
    else if ((arg == "--threads" || arg == "--frames") && hasValue)
    {
      const long n = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || n < 1 || n > 100000)
        return fail("bad count '" + v + "' for " + arg);
      (arg == "--threads" ? o.Threads : o.Frames) = static_cast<int>(n);
      ++i;
    }
    else if (arg == "--script")
      o.Script = true;
    else if (!arg.empty() && arg[0] == '-')
      return fail("unknown option or missing value: " + arg);
    else if (o.Input.empty())
      o.Input = arg;
    else
      return fail("more than one input: " + arg);
  }
  if (o.Input.empty())
    return fail("no input given");
  if (o.Script && o.Frames > 0)
    return fail("--script and --frames exclude each other");
  return true;
}

const slicecast::Preset KeyPresets[] = { slicecast::Preset::MRISkin, slicecast::Preset::CTSkin,
  slicecast::Preset::CTBone, slicecast::Preset::CTBoneSkin };

// The scene and what the keys change: the preset, the mapper, shading. Both mappers keep
// their level-of-detail settings (AutoAdjustSampleDistances on, the same largest distance).
class Viewer
{
public:
  Viewer(vtkImageData* image, const Options& o)
    : CurrentPreset(o.PresetGiven ? o.TransferFunction : slicecast::DefaultPreset(image))
  {
    this->Ours->SetInputData(image);
    this->Ours->SetNumberOfThreads(o.Threads);
    this->Ours->SetMaximumImageSampleDistance(o.MaxDistance);
    this->Theirs->SetInputData(image);
    this->Theirs->SetMaximumImageSampleDistance(o.MaxDistance);
    if (o.Threads > 0)
      this->Theirs->SetNumberOfThreads(o.Threads);
    this->Volume->SetMapper(this->Ours);
    this->ApplyPreset(this->CurrentPreset);
    this->Window = slicecast::MakeWindow(this->Volume, o.Width, o.Height, o.Frames > 0);
    this->Window->SetWindowName("slicecast-view");
    this->Renderer = this->Window->GetRenderers()->GetFirstRenderer();
    slicecast::SetupCamera(this->Renderer, this->Volume, 30.0, 15.0, false);
#ifdef SLICECAST_VIEW_TEXT
    this->Text->GetTextProperty()->SetFontSize(14);
    this->Text->GetTextProperty()->SetColor(1.0, 1.0, 0.6);
    this->Text->SetDisplayPosition(8, 8);
    this->Renderer->AddActor2D(this->Text);
#endif
    // After each frame: its time, for the next frame's line on screen.
    this->EndObserver->SetClientData(this);
    this->EndObserver->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<Viewer*>(self)->FrameEnded();
    });
    this->Renderer->AddObserver(vtkCommand::EndEvent, this->EndObserver);
  }

  vtkRenderWindow* GetWindow()
  {
    return this->Window;
  }
  vtkRenderer* GetRenderer()
  {
    return this->Renderer;
  }
  vtkSliceCastVolumeMapper* GetOurs()
  {
    return this->Ours;
  }
  bool UsesOurs() const
  {
    return this->Volume->GetMapper() == this->Ours.GetPointer();
  }
  bool Shaded() const
  {
    return this->Volume->GetProperty()->GetShade() != 0;
  }
  slicecast::Preset GetPreset() const
  {
    return this->CurrentPreset;
  }
  int FramesRendered() const
  {
    return this->Frames;
  }
  const std::string& StatusLine() const
  {
    return this->Status;
  }
  /// The image sample distance of the last frame, whichever mapper drew it.
  double LastImageSampleDistance() const
  {
    return this->UsesOurs() ? this->Ours->GetLastImageSampleDistance()
                            : this->Theirs->GetImageSampleDistance();
  }
  double StillImageSampleDistance() const
  {
    return this->Ours->GetImageSampleDistance();
  }
#ifdef SLICECAST_VIEW_TEXT
  void SetTextVisible(bool visible)
  {
    this->Text->SetVisibility(visible ? 1 : 0);
  }
#endif

  /// A key of the viewer's (true), then the frame that shows it; false for others.
  bool Key(char key)
  {
    if (key >= '1' && key <= '4')
      this->ApplyPreset(KeyPresets[key - '1']);
    else if (key == 'm' || key == 'M')
      this->Volume->SetMapper(this->UsesOurs() ? static_cast<vtkVolumeMapper*>(this->Theirs)
                                               : static_cast<vtkVolumeMapper*>(this->Ours));
    else if (key == 's' || key == 'S')
      this->Volume->GetProperty()->SetShade(this->Shaded() ? 0 : 1);
    else
      return false;
    this->Window->Render();
    return true;
  }

private:
  void ApplyPreset(slicecast::Preset preset)
  {
    const bool shade = this->Volume->GetProperty() && this->Shaded();
    vtkSmartPointer<vtkVolumeProperty> property = slicecast::MakeProperty(preset, true);
    property->SetShade(shade ? 1 : 0);
    this->Volume->SetProperty(property);
    this->CurrentPreset = preset;
  }

  void FrameEnded()
  {
    ++this->Frames;
    const double seconds = this->Renderer->GetLastRenderTimeInSeconds();
    char line[256];
    std::snprintf(line, sizeof line,
      "%s  %.1f fps (%.0f ms)  image sample distance %.2f  %s  shading %s",
      this->UsesOurs() ? "SliceCast" : "fixed point", seconds > 0.0 ? 1.0 / seconds : 0.0,
      seconds * 1000.0, this->LastImageSampleDistance(), slicecast::PresetName(this->CurrentPreset),
      this->Shaded() ? "on" : "off");
    this->Status = line;
#ifdef SLICECAST_VIEW_TEXT
    this->Text->SetInput(line); // shown from the next frame on
#else
    this->Window->SetWindowName(("slicecast-view: " + this->Status).c_str());
#endif
  }

  slicecast::Preset CurrentPreset;
  vtkNew<vtkSliceCastVolumeMapper> Ours;
  vtkNew<vtkFixedPointVolumeRayCastMapper> Theirs;
  vtkNew<vtkVolume> Volume;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
#ifdef SLICECAST_VIEW_TEXT
  vtkNew<vtkTextActor> Text;
#endif
  vtkNew<vtkCallbackCommand> EndObserver;
  int Frames = 0;
  std::string Status;
};

// The trackball camera, with the viewer's keys first (they would otherwise toggle stereo,
// surface representation and the like).
class ViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera);
  Viewer* Target = nullptr;
  void OnChar() override
  {
    if (!this->Target || !this->Target->Key(this->Interactor->GetKeyCode()))
      this->Superclass::OnChar();
  }
};
vtkStandardNewMacro(ViewerStyle);

// The --frames mode: N interactive frames (the camera turning 3 degrees a frame), then a
// still one.
int RunFrames(Viewer& viewer, const Options& o, double stillRate)
{
  vtkRenderWindow* window = viewer.GetWindow();
  vtkSliceCastVolumeMapper* mapper = viewer.GetOurs();
  double first = 0.0, last = 0.0;
  bool smooth = true;
  window->SetDesiredUpdateRate(o.Rate);
  for (int f = 0; f < o.Frames; ++f)
  {
    viewer.GetRenderer()->GetActiveCamera()->Azimuth(3.0);
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double distance = mapper->GetLastImageSampleDistance();
    std::printf("interactive frame %d: image sample distance %.2f, slice stride %d, %.1f ms\n", f,
      distance, mapper->GetLastSliceStride(), ms);
    smooth = smooth && (f == 0 || (distance <= last * 1.5 + 1e-9 && distance >= last / 1.5 - 1e-9));
    first = f == 0 ? distance : first;
    last = distance;
  }
  window->SetDesiredUpdateRate(stillRate);
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const double still = mapper->GetLastImageSampleDistance();
  const int stride = mapper->GetLastSliceStride();
  std::printf(
    "still frame: image sample distance %.2f, slice stride %d, %.1f ms\n", still, stride, ms);
  const bool full = still == mapper->GetImageSampleDistance() && stride == 1;
  std::printf("interactive frames from %.2f to %.2f, %s; still frame at full quality: %s\n", first,
    last, smooth ? "smoothly" : "in jumps", full ? "yes" : "no");
  return smooth && full ? 0 : 1;
}

// The --script mode: events through the interactor, as a window system sends them.
int RunScript(Viewer& viewer, vtkRenderWindowInteractor* interactor)
{
  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    std::printf("%s: %s\n", what.c_str(), ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  };
  int* size = viewer.GetWindow()->GetSize();
  const int x = size[0] / 2, y = size[1] / 2;
  const int before = viewer.FramesRendered();
  const double firstStill = viewer.LastImageSampleDistance();

  // A drag: press, twelve moves, release. Each move rotates the camera and renders at the
  // interactive rate; the release renders the still frame.
  interactor->SetEventInformation(x, y);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  std::vector<double> drag;
  for (int step = 1; step <= 12; ++step)
  {
    interactor->SetEventInformation(x + 5 * step, y + 2 * step);
    interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
    drag.push_back(viewer.LastImageSampleDistance());
  }
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  const double still = viewer.LastImageSampleDistance();
  std::string distances;
  double coarsest = 0.0;
  for (double d : drag)
  {
    distances += " " + std::to_string(d).substr(0, 4);
    coarsest = std::max(coarsest, d);
  }
  std::printf("drag: image sample distances%s; still frame %.2f\n", distances.c_str(), still);
  check(viewer.FramesRendered() - before == 13,
    "drag: 12 interactive frames and a still one rendered (" +
      std::to_string(viewer.FramesRendered() - before) + ")");
  check(coarsest > firstStill, "drag: coarser than the still frame while dragging");
  check(still == viewer.StillImageSampleDistance() && viewer.GetOurs()->GetLastSliceStride() == 1,
    "still frame after the drag: full resolution, every slice");

  // Keys, as the window system sends them: a CharEvent with the key code set.
  auto press = [&](char key) {
    const int frames = viewer.FramesRendered();
    const char sym[2] = { key, 0 };
    interactor->SetKeyEventInformation(0, 0, key, 1, sym);
    interactor->InvokeEvent(vtkCommand::KeyPressEvent);
    interactor->InvokeEvent(vtkCommand::CharEvent);
    interactor->InvokeEvent(vtkCommand::KeyReleaseEvent);
    return viewer.FramesRendered() == frames + 1;
  };
  check(press('2') && viewer.GetPreset() == slicecast::Preset::CTSkin,
    "key 2: preset ct-skin, one frame");
  check(press('m') && !viewer.UsesOurs(), "key m: the fixed-point mapper, one frame");
  check(press('s') && viewer.Shaded(), "key s: shading on, one frame");
  check(press('1') && viewer.GetPreset() == slicecast::Preset::MRISkin && viewer.Shaded(),
    "key 1: preset mri-skin, shading kept, one frame");
  check(press('m') && viewer.UsesOurs(), "key m again: SliceCast, one frame");
  viewer.GetWindow()->Render();
  const std::string& status = viewer.StatusLine();
  std::printf("on screen: %s\n", status.c_str());
  check(status.find("SliceCast") == 0 && status.find(" fps (") != std::string::npos &&
      status.find("mri-skin") != std::string::npos &&
      status.find("shading on") != std::string::npos,
    "frame rate, mapper, preset and shading on screen");
#ifdef SLICECAST_VIEW_TEXT
  // The line is drawn: the strip along the bottom changes when the text is hidden.
  auto strip = [&]() {
    viewer.GetWindow()->Render();
    std::vector<unsigned char> pixels =
      slicecast::ReadPixels(viewer.GetWindow()); // bottom row first
    pixels.resize(std::min(pixels.size(), std::size_t(size[0]) * 24 * 3));
    return pixels;
  };
  const std::vector<unsigned char> shown = strip();
  viewer.SetTextVisible(false);
  const std::vector<unsigned char> hidden = strip();
  viewer.SetTextVisible(true);
  long changed = 0;
  for (std::size_t i = 0; i < shown.size(); ++i)
    changed += shown[i] != hidden[i];
  check(changed > 100,
    "the line is drawn in the window (" + std::to_string(changed) +
      " channels of the bottom strip change without it)");
#endif
  std::printf("scripted interaction: %d frames rendered, %s\n", viewer.FramesRendered(),
    failures == 0 ? "all checks passed" : "FAILED");
  return failures == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char* argv[])
{
  Options o;
  std::string error;
  if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))
  {
    std::printf("%s\nFormats: %s\n", Usage(), slicecast::SupportedVolumeFormats().c_str());
    return 0;
  }
  if (!Parse(argc, argv, o, error))
  {
    std::fprintf(stderr, "slicecast-view: %s\n%s\n", error.c_str(), Usage());
    return 2;
  }
  vtkSmartPointer<vtkImageData> image = slicecast::ReadVolume(o.Input, error);
  if (!image)
  {
    std::fprintf(stderr, "slicecast-view: cannot read %s: %s\n", o.Input.c_str(), error.c_str());
    return 1;
  }

  Viewer viewer(image, o);
  const double stillRate = 0.001;
  if (o.Frames > 0)
    return RunFrames(viewer, o, stillRate);

  // The interactor sets the window's desired update rate to the interactive rate while a
  // button is down and back to the still rate (and renders once more) when it is released.
  auto interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  interactor->SetRenderWindow(viewer.GetWindow());
  vtkNew<ViewerStyle> style;
  style->Target = &viewer;
  interactor->SetInteractorStyle(style);
  interactor->SetDesiredUpdateRate(o.Script ? 10000.0 : o.Rate);
  interactor->SetStillUpdateRate(stillRate);
  viewer.GetWindow()->SetDesiredUpdateRate(stillRate);
  interactor->Initialize();
  viewer.GetWindow()->Render();
  if (o.Script)
    return RunScript(viewer, interactor);
  interactor->Start();
  return 0;
}
