#include "Renderer.h"

#include <algorithm>
#include <sstream>

namespace slicecast
{

bool VolumeScene::SetVolume(const Volume& volume, int leafSize, std::string* why)
{
  {
    const std::lock_guard<std::mutex> lock(this->WideLock);
    this->WideBuilt = false;
    this->WideTree = MinMaxOctree{};
  }
  {
    const std::lock_guard<std::mutex> lock(this->GradientLock);
    this->Field = GradientField{};
  }
  auto fail = [&](const char* reason) {
    if (why)
    {
      *why = reason;
    }
    this->Data = Volume{};
    return false;
  };
  if (!volume.Scalars)
  {
    return fail("the volume has no scalars");
  }
  if (!volume.IsRenderable())
  {
    return fail("the volume needs at least 2 voxels along each axis");
  }
  if (leafSize != 2 && leafSize != 4 && leafSize != 8)
  {
    return fail("the octree leaf size must be 2, 4 or 8");
  }
  this->Data = volume;
  const std::array<double, 2> range = ScalarRange(volume);
  this->Map = ScalarMapping::ForRange(volume.Type, range[0], range[1]);
  this->NaNs = CountNaN(volume);
  this->Tree.Build(volume, this->Map, leafSize);
  this->LeafSize = leafSize;
  this->Function = TransferFunction{};
  return true;
}

const MinMaxOctree& VolumeScene::DilatedOctree() const
{
  const std::lock_guard<std::mutex> lock(this->WideLock);
  if (!this->WideBuilt)
  {
    this->WideTree.Build(this->Data, this->Map, this->LeafSize, 1);
    this->WideBuilt = true;
  }
  return this->WideTree;
}

const GradientField& VolumeScene::Gradients(int threads) const
{
  const std::lock_guard<std::mutex> lock(this->GradientLock);
  if (!this->Field.IsBuilt() && this->Data.IsRenderable())
  {
    this->Field.Build(this->Data, threads);
  }
  return this->Field;
}

SampleLight PrepareLight(const VolumeScene& scene, const RenderSettings& settings, ShadingTable& shades)
{
  SampleLight light;
  const bool gradientOpacity = !scene.Transfer().GradientOpacity.empty();
  if (settings.Blend != BlendMode::Composite || (!settings.Light.Shade && !gradientOpacity))
  {
    return light;
  }
  const GradientField& field = scene.Gradients(settings.Threads);
  light.Normals = field.Normals.data();
  light.Magnitudes = field.Magnitudes.data();
  if (gradientOpacity)
  {
    light.GradientOpacity = scene.Transfer().GradientOpacity.data();
  }
  if (settings.Light.Shade)
  {
    shades.Build(settings.Light, scene.GetVolume().DataToWorld);
    light.Shades = &shades;
  }
  return light;
}

bool VolumeScene::SetTransferFunction(const TransferFunction& tf, std::string* why)
{
  if (tf.Size() != this->Map.TableSize || tf.Color.size() != tf.Opacity.size())
  {
    if (why)
    {
      *why = "the transfer function is not sampled at the scalar mapping's entries";
    }
    return false;
  }
  if (!(tf.UnitDistance > 0.0))
  {
    if (why)
    {
      *why = "the scalar opacity unit distance must be positive";
    }
    return false;
  }
  if (!tf.GradientOpacity.empty() && tf.GradientOpacity.size() != 256)
  {
    if (why)
    {
      *why = "the gradient opacity table must have 256 entries";
    }
    return false;
  }
  this->Function = tf;
  for (float& g : this->Function.GradientOpacity)
  {
    g = std::clamp(g, 0.0f, 1.0f); // at most 1, so that the octree's emptiness test holds
  }
  this->Empty.Build(tf);
  this->Solids.Build(this->Tree, this->Empty);
  return true;
}

bool VolumeScene::IsReady() const
{
  return this->Data.IsRenderable() && this->Function.Size() == this->Map.TableSize &&
    this->Function.Size() > 0;
}

std::string FrameCounters::ToString() const
{
  std::ostringstream os;
  os << "nodes_visited=" << this->NodesVisited << " skipped_empty=" << this->NodesSkippedEmpty
     << " skipped_opaque=" << this->NodesSkippedOpaque << " skipped_intensity=" << this->NodesSkippedIntensity << " culled=" << this->NodesCulled << " clipped=" << this->NodesClipped
     << " range_queries=" << this->RangeQueries << " leaves=" << this->LeavesRendered
     << " slice_segments=" << this->SliceSegments << " scanlines=" << this->Scanlines
     << " scanlines_opaque=" << this->ScanlinesOpaque << " samples=" << this->Samples
     << " samples_transparent=" << this->SamplesTransparent
     << " pixels_terminated=" << this->PixelsTerminated << " pixels_at_geometry=" << this->PixelsAtGeometry;
  return os.str();
}

FrameCounters& FrameCounters::operator+=(const FrameCounters& o)
{
  this->NodesVisited += o.NodesVisited;
  this->NodesSkippedEmpty += o.NodesSkippedEmpty;
  this->NodesSkippedOpaque += o.NodesSkippedOpaque;
  this->NodesSkippedIntensity += o.NodesSkippedIntensity;
  this->NodesCulled += o.NodesCulled;
  this->NodesClipped += o.NodesClipped;
  this->RangeQueries += o.RangeQueries;
  this->LeavesRendered += o.LeavesRendered;
  this->SliceSegments += o.SliceSegments;
  this->Scanlines += o.Scanlines;
  this->ScanlinesOpaque += o.ScanlinesOpaque;
  this->Samples += o.Samples;
  this->SamplesTransparent += o.SamplesTransparent;
  this->PixelsTerminated += o.PixelsTerminated;
  this->PixelsAtGeometry += o.PixelsAtGeometry;
  return *this;
}

} // namespace slicecast
