#include "vtkSliceCastVolumeRepresentation.h"

#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkSliceCastImageDisplay.h"
#include "vtkSliceCastVolumeMapper.h"

#include <algorithm>
#include <cstdio>

vtkStandardNewMacro(vtkSliceCastVolumeRepresentation);

vtkSliceCastVolumeRepresentation::vtkSliceCastVolumeRepresentation()
{
  // The superclass made its own mapper; every use of VolumeMapper, there and here, is now
  // SliceCast's (it keeps the reference).
  this->SliceCastMapper = vtkSliceCastVolumeMapper::New();
  this->VolumeMapper = this->SliceCastMapper;
  this->SharedFaces = vtkPlaneCollection::New();
  this->SliceCastMapper->AddObserver(
    vtkCommand::VolumeMapperRenderEndEvent, this, &vtkSliceCastVolumeRepresentation::LogFrame);
}

vtkSliceCastVolumeRepresentation::~vtkSliceCastVolumeRepresentation()
{
  this->SliceCastMapper->Delete();
  this->SharedFaces->Delete();
}

void vtkSliceCastVolumeRepresentation::SetNumberOfThreads(int threads)
{
  this->SliceCastMapper->SetNumberOfThreads(threads);
}

int vtkSliceCastVolumeRepresentation::GetNumberOfThreads()
{
  return this->SliceCastMapper->GetNumberOfThreads();
}

void vtkSliceCastVolumeRepresentation::SetSampleDistance(double distance)
{
  this->SliceCastMapper->SetSampleDistance(static_cast<float>(distance));
}

double vtkSliceCastVolumeRepresentation::GetSampleDistance()
{
  return this->SliceCastMapper->GetSampleDistance();
}

void vtkSliceCastVolumeRepresentation::SetEarlyRayTermination(int on)
{
  this->SliceCastMapper->SetEarlyRayTermination(on);
}

int vtkSliceCastVolumeRepresentation::GetEarlyRayTermination()
{
  return this->SliceCastMapper->GetEarlyRayTermination();
}

void vtkSliceCastVolumeRepresentation::SetPreIntegration(int on)
{
  this->SliceCastMapper->SetPreIntegration(on);
}

int vtkSliceCastVolumeRepresentation::GetPreIntegration()
{
  return this->SliceCastMapper->GetPreIntegration();
}

int vtkSliceCastVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int result = this->Superclass::RequestData(request, inputVector, outputVector);
  this->GatherWholeOverRanks();
  return result;
}

void vtkSliceCastVolumeRepresentation::GatherWholeOverRanks()
{
  // This rank's piece; a rank without one has an empty extent (first above last), which
  // takes no part.
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  double bounds[6] = { 0, -1, 0, -1, 0, -1 };
  vtkImageData* piece = vtkImageData::SafeDownCast(this->Cache);
  if (piece)
  {
    piece->GetExtent(extent);
    piece->GetBounds(bounds);
  }
  const bool empty =
    !piece || extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5];
  // Lows and negated highs, so that one minimum gathers both.
  int extents[6];
  double limits[6];
  for (int a = 0; a < 3; ++a)
  {
    extents[a] = empty ? VTK_INT_MAX : extent[2 * a];
    extents[3 + a] = empty ? VTK_INT_MAX : -extent[2 * a + 1];
    limits[a] = empty ? VTK_DOUBLE_MAX : bounds[2 * a];
    limits[3 + a] = empty ? VTK_DOUBLE_MAX : -bounds[2 * a + 1];
  }
  int wholeExtents[6];
  double wholeLimits[6];
  std::copy(extents, extents + 6, wholeExtents);
  std::copy(limits, limits + 6, wholeLimits);
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    controller->AllReduce(extents, wholeExtents, 6, vtkCommunicator::MIN_OP);
    controller->AllReduce(limits, wholeLimits, 6, vtkCommunicator::MIN_OP);
  }
  const bool none = wholeExtents[0] == VTK_INT_MAX;
  for (int a = 0; a < 3; ++a)
  {
    this->PiecesExtent[2 * a] = none ? 0 : wholeExtents[a];
    this->PiecesExtent[2 * a + 1] = none ? -1 : -wholeExtents[3 + a];
    this->WholeBounds[2 * a] = none ? 0.0 : wholeLimits[a];
    this->WholeBounds[2 * a + 1] = none ? -1.0 : -wholeLimits[3 + a];
  }
}

void vtkSliceCastVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  this->ClipSharedFaces();
  if (!this->SliceCastMapper->GetCropping() || this->WholeBounds[0] > this->WholeBounds[1])
  {
    return;
  }
  double planes[6];
  for (int i = 0; i < 6; ++i)
  {
    planes[i] = this->CroppingOrigin[i / 2] + this->WholeBounds[i] * this->CroppingScale[i / 2];
  }
  this->SliceCastMapper->SetCroppingRegionPlanes(planes);
}

void vtkSliceCastVolumeRepresentation::ClipSharedFaces()
{
  this->SharedFaces->RemoveAllItems();
  vtkImageData* piece = vtkImageData::SafeDownCast(this->Cache);
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  if (piece)
  {
    piece->GetExtent(extent);
  }
  // From index to world: the image's index-to-physical matrix, then the actor's.
  vtkNew<vtkMatrix4x4> indexToWorld;
  if (piece)
  {
    vtkMatrix4x4::Multiply4x4(
      this->Actor->GetMatrix(), piece->GetIndexToPhysicalMatrix(), indexToWorld);
  }
  vtkNew<vtkMatrix4x4> worldToIndex;
  vtkMatrix4x4::Invert(indexToWorld, worldToIndex);
  for (int a = 0; a < 3; ++a)
  {
    if (extent[2 * a] > extent[2 * a + 1] || extent[2 * a] <= this->PiecesExtent[2 * a])
    {
      continue; // no piece, or its lower face is the whole's
    }
    // Index a as a function of the world point is row a of worldToIndex: the plane where it is
    // the face's index plus a thousandth, keeping the higher side.
    double index[4] = { double(extent[0]), double(extent[2]), double(extent[4]), 1.0 };
    index[a] += 1e-3;
    double origin[4];
    indexToWorld->MultiplyPoint(index, origin);
    vtkNew<vtkPlane> face;
    face->SetOrigin(origin);
    face->SetNormal(worldToIndex->GetElement(a, 0), worldToIndex->GetElement(a, 1),
      worldToIndex->GetElement(a, 2));
    this->SharedFaces->AddItem(face);
  }
  this->SliceCastMapper->SetClippingPlanes(
    this->SharedFaces->GetNumberOfItems() > 0 ? this->SharedFaces : nullptr);
}

void vtkSliceCastVolumeRepresentation::LogFrame()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  int rank = controller ? controller->GetLocalProcessId() : 0;
  int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  // The mapper's input is the piece the view delivered to this rank.
  vtkImageData* piece = vtkImageData::SafeDownCast(this->SliceCastMapper->GetInput());
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  if (piece)
  {
    piece->GetExtent(extent);
  }
  char cropping[160] = "off";
  if (this->SliceCastMapper->GetCropping())
  {
    const double* p = this->SliceCastMapper->GetCroppingRegionPlanes();
    std::snprintf(
      cropping, sizeof(cropping), "planes [%g %g %g %g %g %g]", p[0], p[1], p[2], p[3], p[4], p[5]);
  }
  vtkSliceCastImageDisplay* display = this->SliceCastMapper->GetImageDisplay();
  vtkLogF(TRACE,
    "SliceCast: rank %d of %d drew extent [%d %d %d %d %d %d], %lld points, image sample "
    "distance %g, cropping %s, display %s",
    rank, ranks, extent[0], extent[1], extent[2], extent[3], extent[4], extent[5],
    static_cast<long long>(piece ? piece->GetNumberOfPoints() : 0),
    this->SliceCastMapper->GetLastImageSampleDistance(), cropping,
    display ? display->GetClassName() : "vtkRayCastImageDisplayHelper");
}

void vtkSliceCastVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SliceCastMapper: " << this->SliceCastMapper << "\n";
  this->SliceCastMapper->PrintSelf(os, indent.GetNextIndent());
}
