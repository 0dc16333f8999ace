#include "VolumeScene.h"

#include <algorithm>

namespace slicecast
{

bool VolumeScene::SetVolume(
  const Volume& volume, int leafSize, std::string* why, ComponentMode mode)
{
  this->Extra.clear();
  this->Weights.clear();
  this->Mode = mode;
  {
    const std::lock_guard<std::mutex> lock(this->WideLock);
    this->WideBuilt = false;
    this->WideTree = MinMaxOctree{};
  }
  {
    const std::lock_guard<std::mutex> lock(this->GradientLock);
    this->Field = GradientField{};
    this->ChannelFields = {};
  }
  auto fail = [&](const char* reason) {
    if (why)
    {
      *why = reason;
    }
    this->Data = Volume{};
    this->FiniteCopy.clear();
    this->RelativeCopy.clear();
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
  if (volume.Components < 1 || volume.Components > 4)
  {
    return fail("the volume must have 1 to 4 components");
  }
  if (mode == ComponentMode::ColorAndOpacity && volume.Components != 2)
  {
    return fail("colour and opacity from two components needs a volume of two components");
  }
  if (mode == ComponentMode::RGBA && (volume.Components != 4 || volume.Type != ScalarType::UInt8))
  {
    return fail("RGBA needs a volume of four unsigned 8-bit components");
  }
  // Channel 0 (the component whose opacity decides), then the others.
  const int first =
    mode == ComponentMode::ColorAndOpacity ? 1 : (mode == ComponentMode::RGBA ? 3 : 0);
  // Infinities counted in the caller's volume, then replaced in a private copy.
  const Volume finite = WithoutInfinities(volume, this->FiniteCopy);
  // Wide types far from zero: a float copy relative to each component's smallest value.
  std::array<double, 4> offsets;
  const Volume source = RelativeToSmallest(finite, this->RelativeCopy, offsets);
  this->Data = source.OfComponent(first);
  this->Offset = offsets[first];
  const std::array<double, 2> range = ScalarRange(this->Data);
  this->Map = ScalarMapping::ForRange(volume.Type, range[0], range[1]);
  this->NonFinite = CountNonFinite(volume.OfComponent(first));
  this->Tree.Build(this->Data, this->Map, leafSize);
  this->SliceRanges.Reset(this->Tree.LevelDimensions(0), leafSize, this->Map.TableSize);
  this->CellRects.Reset(this->Tree.LevelDimensions(0), leafSize);
  for (int k = 1; k < volume.Components; ++k)
  {
    Channel c;
    // Independent: components 1, 2, 3; ColorAndOpacity: component 0; RGBA: components 0, 1, 2.
    c.View = source.OfComponent(mode == ComponentMode::Independent ? k : k - 1);
    c.Offset = offsets[c.View.Component];
    const std::array<double, 2> r = ScalarRange(c.View);
    c.Map = ScalarMapping::ForRange(volume.Type, r[0], r[1]);
    const NonFiniteCount other = CountNonFinite(volume.OfComponent(c.View.Component));
    this->NonFinite.NaN += other.NaN;
    this->NonFinite.Infinite += other.Infinite;
    if (mode == ComponentMode::Independent)
      c.Tree.Build(c.View, c.Map, leafSize);
    this->Extra.push_back(std::move(c));
  }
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

const GradientField& VolumeScene::ChannelGradients(int k, int threads) const
{
  if (k == 0)
    return this->Gradients(threads);
  const std::lock_guard<std::mutex> lock(this->GradientLock);
  GradientField& field = this->ChannelFields[k - 1];
  if (!field.IsBuilt() && this->Extra[k - 1].View.IsRenderable())
  {
    try
    {
      field.Build(this->Extra[k - 1].View, threads);
    }
    catch (...)
    {
      field = GradientField{};
      throw;
    }
  }
  return field;
}

const GradientField& VolumeScene::Gradients(int threads) const
{
  const std::lock_guard<std::mutex> lock(this->GradientLock);
  if (!this->Field.IsBuilt() && this->Data.IsRenderable())
  {
    try
    {
      this->Field.Build(this->Data, threads);
    }
    catch (...)
    {
      this->Field = GradientField{}; // not half built: the next frame tries again
      throw;
    }
  }
  return this->Field;
}

void VolumeScene::ReleaseGradients()
{
  const std::lock_guard<std::mutex> lock(this->GradientLock);
  this->Field = GradientField{};
  this->ChannelFields = {};
}

bool VolumeScene::SetTransferFunctions(
  const std::vector<TransferFunction>& tfs, const std::vector<float>& weights, std::string* why)
{
  auto fail = [&](const char* reason) {
    if (why)
      *why = reason;
    return false;
  };
  const int needed = this->Mode == ComponentMode::RGBA ? 1 : this->ChannelCount();
  if (static_cast<int>(tfs.size()) != needed)
    return fail("one transfer function per component is needed (RGBA: one)");
  if (!weights.empty() && static_cast<int>(weights.size()) != this->ChannelCount())
    return fail("one weight per component is needed");
  for (int k = 1; k < needed; ++k)
  {
    Channel& c = this->Extra[k - 1];
    if (tfs[k].Size() != c.Map.TableSize || tfs[k].Color.size() != tfs[k].Opacity.size())
      return fail("a transfer function is not sampled at its component's scalar mapping");
    if (!(tfs[k].UnitDistance > 0.0))
      return fail("the scalar opacity unit distance must be positive");
  }
  if (!this->SetTransferFunction(tfs[0], why))
    return false;
  for (int k = 1; k < needed; ++k)
  {
    Channel& c = this->Extra[k - 1];
    c.Function = tfs[k];
    c.Empty.Build(c.Function);
  }
  this->Weights.clear();
  for (float w : weights)
    this->Weights.push_back(std::clamp(w, 0.0f, 1.0f));
  return true;
}

bool VolumeScene::IsTransparent(int level, int i, int j, int k) const
{
  const EntryRange r = this->Tree.Node(level, i, j, k);
  if (!(this->Empty.IsTransparent(r.Lo, r.Hi) || this->ChannelWeight(0) == 0.0f))
    return false;
  if (this->Mode != ComponentMode::Independent)
    return true;
  for (int c = 1; c < this->ChannelCount(); ++c)
  {
    const EntryRange q = this->Extra[c - 1].Tree.Node(level, i, j, k);
    if (!(this->Extra[c - 1].Empty.IsTransparent(q.Lo, q.Hi) || this->ChannelWeight(c) == 0.0f))
      return false;
  }
  return true;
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
  OpacityRangeTable empty;
  empty.Build(tf);
  if (!(empty == this->Empty))
    this->CellRects.Reset(this->Tree.LevelDimensions(0), this->LeafSize);
  this->Empty = std::move(empty);
  this->Solids.Build(this->Tree, this->Empty);
  return true;
}

bool VolumeScene::IsReady() const
{
  if (!(this->Data.IsRenderable() && this->Function.Size() == this->Map.TableSize &&
        this->Function.Size() > 0))
    return false;
  if (this->Mode == ComponentMode::RGBA)
    return true;
  for (const Channel& c : this->Extra)
    if (c.Function.Size() != c.Map.TableSize || c.Function.Size() == 0)
      return false;
  return true;
}

} // namespace slicecast
