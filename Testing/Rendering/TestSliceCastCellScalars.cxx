// Cell scalars rendered directly. The Colin27 head's voxels become the cell scalars of an image
// one point larger along each axis, its origin half a spacing lower, so that each cell's
// centre sits where its voxel was (the same array, not a copy). vtkSliceCastVolumeMapper
// renders those cells; the reference is the head itself, as point scalars, rendered by
// vtkGPUVolumeRayCastMapper (independent: 33 dB) and by vtkSliceCastVolumeMapper (the same
// samples at the same places: 50 dB), with nearest interpolation (FixedPointNearest off, the
// closest voxel, as the GPU mapper takes it) and linear, from a perspective and a parallel view.
// Then with cropping planes through the head (the planes are in data coordinates, so the cell
// image must crop where the point image does), shaded (against SliceCast's points only), and
// with an oblique direction matrix and anisotropic spacing. Each image must be lit.
//
// Usage: TestSliceCastCellScalars COLIN27
#include "ImageComparison.h"
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCellData.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cstdio>
#include <string>
#include <vector>

namespace
{

// Cells holding `points`' scalars: one more point along each axis, the origin half a spacing
// lower along the index axes (through the direction matrix), the same extent start.
vtkSmartPointer<vtkImageData> AsCells(vtkImageData* points)
{
  auto cells = vtkSmartPointer<vtkImageData>::New();
  int extent[6];
  points->GetExtent(extent);
  cells->SetExtent(extent[0], extent[1] + 1, extent[2], extent[3] + 1, extent[4], extent[5] + 1);
  cells->SetSpacing(points->GetSpacing());
  cells->SetDirectionMatrix(points->GetDirectionMatrix());
  double half[3], shift[3], origin[3];
  const double* spacing = points->GetSpacing();
  for (int a = 0; a < 3; ++a)
    half[a] = 0.5 * spacing[a];
  points->GetDirectionMatrix()->MultiplyPoint(half, shift);
  points->GetOrigin(origin);
  cells->SetOrigin(origin[0] - shift[0], origin[1] - shift[1], origin[2] - shift[2]);
  cells->GetCellData()->SetScalars(points->GetPointData()->GetScalars());
  return cells;
}

struct Scene
{
  vtkRenderWindow* Window;
  vtkRenderer* Renderer;
  vtkVolume* Volume;
  vtkVolumeMapper* Gpu;            // the point data
  vtkSliceCastVolumeMapper* Point; // the point data
  vtkSliceCastVolumeMapper* Cell;  // the cell data
};

// Renders the cells with SliceCast and the points with both mappers; prints the PSNRs and
// returns whether the cell image is lit and reaches 33 dB against the GPU mapper's image (and
// at most 1 dB less than SliceCast's point image does), and 50 dB against SliceCast's points.
bool CellsMatchPoints(const Scene& s, const std::string& what)
{
  const slicecast::testing::MapperComparison m =
    slicecast::testing::CompareMappers(s.Window, s.Renderer, s.Volume, s.Gpu, s.Cell);
  s.Volume->SetMapper(s.Point);
  s.Window->Render();
  const std::vector<unsigned char> point = slicecast::ReadPixels(s.Window);
  const double same = slicecast::testing::PSNR(point, m.Candidate, m.Width, m.Height);
  const double pointGpu = slicecast::testing::PSNR(m.Reference, point, m.Width, m.Height);
  const bool ok = m.WholePSNR >= 33.0 && m.WholePSNR >= pointGpu - 1.0 && same >= 50.0 &&
    m.LitChannels > long(m.Width) * m.Height / 20;
  std::printf(
    "%s: cells against the GPU mapper's points %.2f dB (floor 33, and within 1 dB of SliceCast's "
    "points against the GPU's, %.2f), against SliceCast's points %.2f dB (floor 50); %ld lit: %s\n",
    what.c_str(), m.WholePSNR, pointGpu, same, m.LitChannels, ok ? "ok" : "FAIL");
  return ok;
}

} // namespace

int main(int argc, char* argv[])
{
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
  {
    return 1;
  }
  vtkSmartPointer<vtkImageData> cells = AsCells(head.Data);
  auto cellMapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  cellMapper->SetInputData(cells);
  auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  gpu->SetInputData(head.Data);
  gpu->AutoAdjustSampleDistancesOff();
  gpu->SetSampleDistance(0.5);
  for (vtkSliceCastVolumeMapper* m : { head.Mapper.GetPointer(), cellMapper.GetPointer() })
    m->FixedPointNearestOff();
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 301, 300, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  const Scene scene{ window, renderer, head.Volume, gpu, head.Mapper, cellMapper };
  vtkVolumeProperty* property = head.Volume->GetProperty();
  // The camera frames the point data's bounds (the cells' are half a cell larger).
  auto setupCamera = [&](double azimuth, double elevation, bool parallel) {
    head.Volume->SetMapper(gpu);
    slicecast::SetupCamera(renderer, head.Volume, azimuth, elevation, parallel);
  };

  int failures = 0;
  struct View
  {
    double Azimuth, Elevation;
    bool Parallel;
  };
  const View views[] = { { 30.0, 15.0, false }, { 125.0, -20.0, true } };
  for (bool linear : { false, true })
  {
    property->SetInterpolationType(linear ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
    for (const View& v : views)
    {
      setupCamera(v.Azimuth, v.Elevation, v.Parallel);
      const std::string what = std::string(linear ? "linear" : "nearest") + ", " +
        (v.Parallel ? "parallel" : "perspective");
      failures += CellsMatchPoints(scene, what) ? 0 : 1;
    }
  }

  // Cropping (a cross), planes at a third and two thirds of the head in data coordinates.
  property->SetInterpolationTypeToNearest();
  setupCamera(35.0, 25.0, false);
  double bounds[6], planes[6];
  head.Data->GetBounds(bounds);
  vtkVolumeMapper* const mappers[] = { gpu, head.Mapper, cellMapper };
  for (int a = 0; a < 3; ++a)
  {
    planes[2 * a] = bounds[2 * a] + 0.37 * (bounds[2 * a + 1] - bounds[2 * a]);
    planes[2 * a + 1] = bounds[2 * a] + 0.71 * (bounds[2 * a + 1] - bounds[2 * a]);
  }
  for (vtkVolumeMapper* m : mappers)
  {
    m->CroppingOn();
    m->SetCroppingRegionPlanes(planes);
    m->SetCroppingRegionFlagsToCross();
  }
  failures += CellsMatchPoints(scene, "nearest, cropped (cross), perspective") ? 0 : 1;
  for (vtkVolumeMapper* m : mappers)
    m->CroppingOff();

  // Shading: the cells' gradients are the points' (SliceCast against itself; its shading is
  // compared with the fixed-point mapper's in TestSliceCastShading). It must show: the shaded
  // image differs from the unshaded one.
  auto render = [&](vtkVolumeMapper* mapper) {
    head.Volume->SetMapper(mapper);
    window->Render();
    return slicecast::ReadPixels(window);
  };
  property->ShadeOn();
  const std::vector<unsigned char> shadedPoints = render(head.Mapper);
  const std::vector<unsigned char> shadedCells = render(cellMapper);
  property->ShadeOff();
  const std::vector<unsigned char> unshadedCells = render(cellMapper);
  {
    const double same = slicecast::testing::PSNR(shadedPoints, shadedCells, 301, 300);
    const double apart = slicecast::testing::PSNR(unshadedCells, shadedCells, 301, 300);
    const bool ok = same >= 50.0 && apart < 40.0;
    std::printf(
      "nearest, shaded, perspective: cells against SliceCast's points %.2f dB (floor 50); "
      "against the unshaded cells %.2f dB (below 40): %s\n",
      same, apart, ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  }

  // An oblique direction matrix and anisotropic spacing, on the points and the cells alike.
  auto rotation = vtkSmartPointer<vtkTransform>::New();
  rotation->RotateWXYZ(35.0, 0.3, 1.0, 0.2);
  auto direction = vtkSmartPointer<vtkMatrix3x3>::New();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      direction->SetElement(i, j, rotation->GetMatrix()->GetElement(i, j));
  const double* spacing = head.Data->GetSpacing();
  head.Data->SetSpacing(1.2 * spacing[0], 0.9 * spacing[1], 1.1 * spacing[2]);
  head.Data->SetDirectionMatrix(direction);
  head.Data->Modified();
  cellMapper->SetInputData(AsCells(head.Data));
  setupCamera(30.0, 15.0, false);
  const bool oblique =
    CellsMatchPoints(scene, "nearest, oblique direction, spacing 1.2 x 0.9 x 1.1, perspective");
  failures += oblique ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
