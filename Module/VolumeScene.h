// The data a frame reads and that outlives it: the volume, its octree, the transfer
// functions and their tables, the gradients.
#pragma once

#include "MinMaxOctree.h"
#include "Shading.h"
#include "TransferFunction.h"
#include "Volume.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace slicecast
{

/// The data a frame reads and that outlives it: the volume (borrowed), the map from its
/// scalars to table entries, the min-max octree (rebuilt when the data change) and the
/// transfer function with its emptiness table (rebuilt when the transfer function changes,
/// leaving the octree as it is).
///
/// Several components: the scene reads them as channels, each a view of one component
/// (Volume::OfComponent) with its own scalar mapping. Channel 0 is the one whose opacity
/// decides what is visible, and GetVolume, Mapping, Octree, Transfer and Emptiness are its:
/// the first component (Independent), the second (ColorAndOpacity) or the fourth (RGBA). With
/// independent components every channel has its octree, transfer function and weight, and
/// a node is empty when it is empty in every channel; the other modes' colour channels have
/// a mapping (ColorAndOpacity: its transfer function gives the colour) and nothing else.
/// Shading, gradient opacity, MidSlices and the blend modes other than composite read
/// channel 0 only (the mapper refuses or warns where that is not what the user asked).
class VolumeScene
{
public:
  /// Chosen by measurement (README, "Leaf size"): with leaves of 8 voxels the per-segment
  /// and per-scanline work is spread over more samples, which outweighs the coarser skipping.
  static constexpr int DefaultLeafSize = 8;

  /// Returns false with a reason when the volume cannot be rendered. `volume.Component` is
  /// ignored: the mode says which components the scene reads.
  bool SetVolume(const Volume& volume, int leafSize, std::string* why = nullptr,
    ComponentMode mode = ComponentMode::Independent);
  /// The transfer function must be sampled at Mapping()'s entries (Mapping().TableSize).
  bool SetTransferFunction(const TransferFunction& tf, std::string* why = nullptr);
  /// One transfer function per channel, each sampled at its channel's mapping (RGBA: one),
  /// with its component weight (Independent).
  bool SetTransferFunctions(const std::vector<TransferFunction>& tfs,
    const std::vector<float>& weights, std::string* why = nullptr);

  ComponentMode Components() const { return this->Mode; }
  /// Channel 0, and the others: 1 .. ChannelCount() - 1.
  int ChannelCount() const { return 1 + static_cast<int>(this->Extra.size()); }
  const Volume& ChannelVolume(int k) const { return k == 0 ? this->Data : this->Extra[k - 1].View; }
  const ScalarMapping& ChannelMapping(int k) const
  {
    return k == 0 ? this->Map : this->Extra[k - 1].Map;
  }
  /// What the scene's values of channel k lie below the data's: 0, or for wide types far
  /// from zero the component's smallest value (RelativeToSmallest). A sample's value plus it
  /// is the data's value; the channel's mapping spans the values less it.
  double ChannelOffset(int k) const { return k == 0 ? this->Offset : this->Extra[k - 1].Offset; }
  /// Channel k's mapping in the data's units (the transfer function is sampled over it).
  ScalarMapping ChannelMappingInData(int k) const
  {
    ScalarMapping m = this->ChannelMapping(k);
    m.Minimum += this->ChannelOffset(k);
    m.Maximum += this->ChannelOffset(k);
    return m;
  }
  /// Channel k's transfer function and weight (independent components).
  const TransferFunction& ChannelTransfer(int k) const
  {
    return k == 0 ? this->Function : this->Extra[k - 1].Function;
  }
  float ChannelWeight(int k) const { return this->Weights.empty() ? 1.0f : this->Weights[k]; }
  /// Whether every channel that gives opacity is transparent over node (level, i, j, k).
  bool IsTransparent(int level, int i, int j, int k) const;

  /// The prop's matrix, which may change every frame without touching the octree.
  void SetDataToWorld(const glm::dmat4& m)
  {
    this->Data.DataToWorld = m;
    for (Channel& c : this->Extra)
      c.View.DataToWorld = m;
  }

  bool IsReady() const;
  const Volume& GetVolume() const { return this->Data; }
  const ScalarMapping& Mapping() const { return this->Map; }
  /// NaN voxels of the volume; their samples are transparent.
  std::size_t NaNVoxels() const { return this->NonFinite.NaN; }
  /// Infinite voxels of the volume: the tables span the finite range, and +Inf and -Inf take
  /// their ends (the scene renders a copy of the scalars with each component's infinities
  /// replaced by its finite extremes: WithoutInfinities).
  std::size_t InfiniteVoxels() const { return this->NonFinite.Infinite; }
  const MinMaxOctree& Octree() const { return this->Tree; }
  /// The octree whose leaves also cover one voxel around their boxes, and so the samples
  /// halfway to neighbouring slices, for RenderSettings::MidSlices. Built on first use (a
  /// second pass over the volume, which scenes that never use MidSlices do not pay), under a
  /// lock, and kept until the volume changes.
  const MinMaxOctree& DilatedOctree() const;
  /// The gradients of the volume, for shading and gradient opacity: built on first use (with
  /// `threads` threads), under a lock, and kept until the volume changes.
  const GradientField& Gradients(int threads = 1) const;
  /// Frees the gradients (after an allocation failed, say); the next use builds them again.
  void ReleaseGradients();
  /// Channel k's gradients (channel 0's are Gradients()), likewise built on first use.
  const GradientField& ChannelGradients(int k, int threads = 1) const;
  const TransferFunction& Transfer() const { return this->Function; }
  const OpacityRangeTable& Emptiness() const { return this->Empty; }
  const SolidNodes& Solid() const { return this->Solids; }
  /// Channel 0's ranges of each leaf's slices (LeafSliceRanges), built by the walks that use
  /// them, leaf by leaf, and kept until the volume changes.
  LeafSliceRanges& SliceEmptiness() const { return this->SliceRanges; }
  /// Channel 0's rectangles of the cells that may be visible in each leaf's slices and pairs of
  /// slices (LeafVisibleCells), built by the walks that narrow segments, leaf by leaf, and kept
  /// until the volume changes or a transfer function makes other entries transparent.
  LeafVisibleCells& VisibleCells() const { return this->CellRects; }

private:
  Volume Data;
  std::vector<unsigned char> FiniteCopy;   // the scalars without infinities, when they had some
  std::vector<unsigned char> RelativeCopy; // float, less Offset (RelativeToSmallest), or empty
  double Offset = 0.0;
  ScalarMapping Map;
  NonFiniteCount NonFinite;
  MinMaxOctree Tree;
  int LeafSize = DefaultLeafSize;
  mutable std::mutex WideLock;
  mutable bool WideBuilt = false;
  mutable MinMaxOctree WideTree;
  mutable LeafSliceRanges SliceRanges;
  mutable LeafVisibleCells CellRects;
  mutable std::mutex GradientLock;
  mutable GradientField Field;
  mutable std::array<GradientField, 3> ChannelFields; // channels 1 .. 3
  TransferFunction Function;
  OpacityRangeTable Empty;
  SolidNodes Solids;
  struct Channel
  {
    Volume View;
    double Offset = 0.0;
    ScalarMapping Map;
    MinMaxOctree Tree;
    TransferFunction Function;
    OpacityRangeTable Empty;
  };
  ComponentMode Mode = ComponentMode::Independent;
  std::vector<Channel> Extra; // channels 1 ..
  std::vector<float> Weights; // per channel (Independent); empty: all 1
};

} // namespace slicecast
