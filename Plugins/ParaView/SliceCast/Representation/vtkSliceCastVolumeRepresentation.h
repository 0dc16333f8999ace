/**
 * @class   vtkSliceCastVolumeRepresentation
 * @brief   ParaView's volume representation of image data, drawn by vtkSliceCastVolumeMapper
 *
 * The "SliceCast Volume" representation of the SliceCast plugin. It is ParaView's own
 * vtkImageVolumeRepresentation (the "Volume" representation of image data) with its mapper
 * replaced: all that representation does stays, SliceCast only draws. So ParaView sets the
 * volume property (colour and opacity transfer functions, gradient opacity, shading and its
 * coefficients, interpolation, ScalarOpacityUnitDistance), the blend mode, cropping and the
 * selected point or cell array as it sets them for its own mappers. Two things differ, both
 * for parallel rendering: the cropping planes are placed over the whole extent, where ParaView
 * 5.11 takes each rank's piece, and the mapper's clipping planes are the representation's own,
 * the faces that a piece shares with its neighbours (ParaView sets none on volume mappers).
 *
 * In parallel (pvbatch or pvserver under mpiexec) each rank holds and renders only its piece
 * of the image; vtkImageVolumeRepresentation asks the view for ordered compositing, with each
 * rank's bounds as its region, and IceT composites the pieces in visibility order. The mapper
 * needs nothing for that but to draw its piece over a transparent background, as it draws
 * into any window.
 *
 * SliceCast's own settings are forwarded to the mapper: NumberOfThreads (threads of each
 * rank: with several ranks on one machine, give each rank its share of the cores),
 * SampleDistance, EarlyRayTermination and PreIntegration, as vtkSliceCastVolumeMapper
 * documents them.
 *
 * Not supported here: ParaView's RequestedRenderMode, 2D transfer functions, the blend modes
 * Isosurface and Slice (the mapper's VTK error; ParaView 5.11 offers no other besides
 * Composite), multi-block or partitioned inputs (vtkImageVolumeRepresentation warns), and the
 * settings of the GPU mappers (global illumination, volumetric scattering); the mapper's own
 * limits are in vtkSliceCastVolumeMapper.h.
 *
 * Each frame the mapper draws is logged at verbosity TRACE: the rank, the extent and number of
 * points of its piece, the image sample distance and the cropping planes ("SliceCast: rank 1
 * of 3 drew extent [...]"); `pvbatch -l FILE,TRACE` writes them, each rank to FILE.RANK.
 */
#ifndef vtkSliceCastVolumeRepresentation_h
#define vtkSliceCastVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "vtkRemotingSliceCastModule.h" // For export macro

class vtkPlaneCollection;
class vtkSliceCastVolumeMapper;

class VTKREMOTINGSLICECAST_EXPORT vtkSliceCastVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkSliceCastVolumeRepresentation* New();
  vtkTypeMacro(vtkSliceCastVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Forwarded to vtkSliceCastVolumeMapper: threads per rank (0: one per hardware thread),
   * SampleDistance in the data's units, early ray termination, pre-integration.
   */
  void SetNumberOfThreads(int threads);
  int GetNumberOfThreads();
  void SetSampleDistance(double distance);
  double GetSampleDistance();
  void SetEarlyRayTermination(int on);
  int GetEarlyRayTermination();
  void SetPreIntegration(int on);
  int GetPreIntegration();
  ///@}

  /**
   * The mapper (for programs that drive the representation themselves, and tests).
   */
  vtkSliceCastVolumeMapper* GetSliceCastMapper() { return this->SliceCastMapper; }

protected:
  vtkSliceCastVolumeRepresentation();
  ~vtkSliceCastVolumeRepresentation() override;

  /**
   * The superclass's, then the whole's bounds and extent over the ranks (GatherWholeOverRanks).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * The superclass's, then the cropping planes placed over the whole extent of all ranks, and
   * the clipping planes of the faces this rank's piece shares with its neighbours
   * (ClipSharedFaces).
   */
  void UpdateMapperParameters() override;

private:
  vtkSliceCastVolumeRepresentation(const vtkSliceCastVolumeRepresentation&) = delete;
  void operator=(const vtkSliceCastVolumeRepresentation&) = delete;

  // ParaView 5.11's vtkImageVolumeRepresentation places the cropping planes at CroppingOrigin +
  // bounds * CroppingScale with the bounds of this rank's piece, not the whole: each rank
  // would crop at planes of its own (its fixed-point mapper crashes so). The whole's bounds
  // and extent are the union of the pieces', gathered from every rank into WholeBounds and
  // WholeExtent (this rank's alone in one process). RequestData runs on every rank of the
  // data server together, as the pipeline's update of a representation does.
  void GatherWholeOverRanks();

  // Neighbouring pieces share a plane of points: the last of one piece is the first of the
  // next. Drawn by both, the samples on it would be composited twice (once by each rank), a
  // seam that a dense structure on that plane makes plain (a cropped face on it, for one).
  // So each piece's faces above the whole's lower bound, along each axis, are clipped (a
  // thousandth of a voxel inside): the samples on a shared plane are drawn by the piece below
  // it alone, and together the ranks take each sample of the one-rank image once. The
  // planes are the mapper's ClippingPlanes (ParaView sets none on volume mappers).
  void ClipSharedFaces();

  // Logs the frame the mapper has drawn (an observer of its VolumeMapperRenderEndEvent).
  void LogFrame();

  vtkSliceCastVolumeMapper* SliceCastMapper;
  vtkPlaneCollection* SharedFaces;
  double WholeBounds[6] = { 0, -1, 0, -1, 0, -1 };
  int PiecesExtent[6] = { 0, -1, 0, -1, 0, -1 };
};

#endif
