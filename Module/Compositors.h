// What the samples of a run of a scanline's pixels do to their pixels: the five compositors
// of the object-order traversal (Traversal.cpp, which alone includes this file).
#pragma once

#include "Frame.h"
#include "RenderSettings.h"
#include "ScanlineSampler.h"
#include "SliceResampler.h"
#include "Traversal.h"
#include "VolumeScene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <climits>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace slicecast
{

/// The samples of one run of a scanline's open pixels, as the kernels write them: table
/// entries (-1 for NaN), interpolated scalars, perspective-corrected opacities, and the other
/// channels' entries and scalars. Room for the kernel's last group of eight.
struct RunSamples
{
  static constexpr int Chunk = 64; // pixels resampled per call of the kernel
  int Entries[Chunk + 8];
  float Alphas[Chunk + 8]; // perspective: the corrected opacities of the entries
  float Values[Chunk + 8]; // blend modes, components: the interpolated scalars
  int ChannelEntries[3][Chunk + 8];
  float ChannelValues[3][Chunk + 8];
  // Between slices: the entries of the run's j-th samples between slices (BetweenEntries[j -
  // 1]), when every ray of the run takes the same number.
  int BetweenEntries[RenderSettings::MaximumSamplesPerSlice - 1][Chunk + 8];
  float BetweenAlphas[RenderSettings::MaximumSamplesPerSlice - 1][Chunk + 8]; // perspective
  // Pre-integrated (Compositors::PrepareSegments): per pixel, whether its ray meets the slice
  // before, the entry its first segment starts from, and the segments' mean log-transparencies.
  std::uint8_t Meets[Chunk + 8];
  int Fronts[Chunk + 8];
  float MeanLogs[Chunk + 8];
};

/// The five ways a run's samples reach their pixels, one per sample path of the traversal:
/// Composite (one component, lit or not), Channels (several components), Between (samples
/// between slices),
/// Project (maximum, minimum, additive, average) and ProjectChannels (several components'
/// maximum and minimum). Each takes pixels [first, first + n) of a row, whose samples are in
/// Samples, classifies them with the frame's tables and composites or tallies them; pixels
/// that can change no more are closed in the band (early termination, leaping).
template <class T, Interpolation I, bool Perspective>
class Compositors
{
public:
  Compositors(const VolumeScene& scene, const RenderSettings& settings, const Frame& frame,
    RayState& rays, Band& band, const SliceResampler<T, I>& resampler, const EntryLookup& lookup,
    bool leaping)
    : Scene(scene)
    , Settings(settings)
    , F(frame)
    , Rays(rays)
    , B(band)
    , Resampler(resampler)
    , Lookup(lookup)
    , Data(scene.GetVolume().First<T>())
    , SliceStride(scene.GetVolume().Stride(frame.View.Axis()))
    , CorrectOpacity(ChooseCorrectRun(settings.Instructions))
    , CorrectMeans(ChooseCorrectMeansRun(settings.Instructions))
    , Projection(frame.Projection)
    , Leaping(leaping)
  {
  }

  RunSamples Samples;

  // Classifies and composites pixels [first, first + n) of a row from their table entries;
  // Lit: with shading or gradient opacity, from the gradients of the slice at sliceOffset.
  // Segments: pre-integrated with one sample per spacing, each the segment from Fronts' entry,
  // its opacity in Alphas already (Between's PrepareSegments).
  template <bool Lit, bool Segments = false>
  void Composite(int first, int n, glm::vec4* pixels, const float* units, int bandRow,
    const RowPoints& points, std::ptrdiff_t sliceOffset)
  {
    FrameCounters& count = this->B.Count;
    const ClassificationTable& table = this->F.Table;
    const SegmentIntegrals& integrals = this->F.Integrals;
    const bool terminate = this->Settings.EarlyTermination;
    const float threshold = this->Settings.TerminationOpacity;
    count.Samples += n;
    if (Perspective && !Segments)
      this->CorrectOpacity(table.LogTransparency.data(), this->Samples.Entries, units + first, n,
        this->Samples.Alphas);
    for (int i = 0; i < n; ++i)
    {
      const int e = this->Samples.Entries[i];
      if (e < 0)
        continue; // NaN
      const int s = first + i;
      const float alpha = Perspective || Segments ? this->Samples.Alphas[i] : table.Corrected[e].a;
      if (!(alpha > 0.0f))
      {
        ++count.SamplesTransparent;
        continue;
      }
      glm::vec4 sample = Segments
        ? SegmentPremultiplied(table, integrals, this->Samples.Fronts[i], e, alpha)
        : Perspective ? Premultiplied(table, e, alpha)
                      : table.Corrected[e];
      if constexpr (Lit)
      {
        sample = this->LightOf(points, s, sliceOffset).Apply(sample);
        if (!(sample.a > 0.0f))
        {
          ++count.SamplesTransparent;
          continue;
        }
      }
      this->Accumulate(pixels, s, sample, bandRow, terminate, threshold);
    }
  }

  // Several components: mixes the channels' entries and values of pixels [first, first + n)
  // (MixChannels), lights (dependent components), composites.
  void Channels(int first, int n, glm::vec4* pixels, const float* units, int bandRow,
    const RowPoints& points, std::ptrdiff_t sliceOffset)
  {
    FrameCounters& count = this->B.Count;
    const bool terminate = this->Settings.EarlyTermination;
    const float threshold = this->Settings.TerminationOpacity;
    const int channels = this->Scene.ChannelCount();
    count.Samples += std::uint64_t(n) * channels;
    for (int i = 0; i < n; ++i)
    {
      const int s = first + i;
      int entries[4] = { 0, 0, 0, 0 };
      float values[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
      this->GatherChannels(i, entries, values);
      // Independent components lit: each channel's light at the sample; dependent ones: the
      // opacity channel's, on the mixed sample.
      LightFactors lights[4];
      if (this->F.ChannelsLit)
      {
        float u, v;
        points.At<Perspective>(s, u, v);
        for (int k = 0; k < channels; ++k)
          lights[k] = this->F.ChannelLight[k].At(this->Resampler, sliceOffset, u, v);
      }
      glm::vec4 sample = MixChannels<Perspective>(this->F.Mix, entries, values,
        Perspective ? units[s] : 0.0f, this->F.ChannelsLit ? lights : nullptr);
      if (this->F.Mix.Mode != ComponentMode::Independent && this->F.Light.IsOn() && sample.a > 0.0f)
        sample = this->LightOf(points, s, sliceOffset).Apply(sample);
      if (!(sample.a > 0.0f))
      {
        ++count.SamplesTransparent;
        continue;
      }
      this->Accumulate(pixels, s, sample, bandRow, terminate, threshold);
    }
  }

  // Samples between slices (Frame::SamplesPerSlice N): before each pixel's slice sample, its
  // ray's N - 1 samples back to slice c - dir, nearest that slice first, each trilinear at its
  // own point (BetweenPoint, SampleBetween, LightBetween) on the slices c - dir and c. They
  // are taken where the ray meets slice c - dir too: known from its last slice sample, unless
  // that slice's block was skipped as empty; then found here. A run whose rays all take the
  // same N (every run of a parallel view; perspective rays' N follows their spacing) is
  // resampled with `run`, the kernel safe on both slices; other runs one ray at a time.
  // Lit: with shading or gradient opacity. Two: N is 2 (MidSlices, and the most common
  // SampleDistance), whose loop the compiler then unrolls.
  // Not inlined into the traversal's scanline loop, which its four instances would make too
  // large for the compiler to inline the small helpers there (callgrind: 2 % more
  // instructions a frame); a call per run of up to 64 pixels costs nothing.
  // Segments: pre-integrated (Frame::PreIntegrated), each sample classified as the segment
  // from the ray's sample before it (ClassifySegment); the first of a slice spacing's from the
  // ray's sample on slice c - dir, kept in RayState::PrevEntry or taken again where that slice
  // was not sampled for the ray (its node skipped).
  template <bool Lit, bool Two, bool Segments = false>
  [[gnu::noinline]] void Between(int c, int dir, int t, int first, int n, glm::vec4* pixels,
    const float* units, int bandRow, const RowPoints& points,
    SampleBetweenRunFunction<T, I, Perspective> run)
  {
    const SampleLight& light = this->F.Light;
    const ViewSetup& view = this->F.View;
    // N: the frame's (parallel), or each ray's own (perspective: Frame::PixelSamples).
    const int frameSamples = Two ? 2 : this->F.SamplesPerSlice;
    const float* frameWeights = this->F.Weights;
    FrameCounters& count = this->B.Count;
    const ClassificationTable& table = this->F.Table;
    const bool terminate = this->Settings.EarlyTermination;
    const float threshold = this->Settings.TerminationOpacity;
    const std::size_t row = std::size_t(t) * view.Width();
    int* prevSlice = &this->Rays.PrevSlice[row];
    int* prevEntry = Segments ? &this->Rays.PrevEntry[row] : nullptr;
    const SegmentIntegrals& integrals = this->F.Integrals;
    const std::uint8_t* pixelSamples = Perspective ? &this->F.PixelSamples[row] : nullptr;
    const bool previousExists = c - dir >= 0 && c - dir < view.SliceCount();
    const int previous = previousExists ? c - dir : c;
    const std::ptrdiff_t earlierOffset = previous * this->SliceStride,
                         laterOffset = c * this->SliceStride;
    const T* earlier = this->Data + earlierOffset;
    const T* later = this->Data + laterOffset;
    const RowPoints earlierPoints(view.Slice(previous), t, Perspective);
    // The run's N when all its rays share it (0 otherwise), and their samples between slices.
    int shared = frameSamples;
    if (Perspective && !Two)
      for (int i = 0; i < n && shared; ++i)
        shared = pixelSamples[first + i] == pixelSamples[first] ? pixelSamples[first] : 0;
    // The run's rays [lo, hi) whose samples between slices are resampled a run at a time.
    int lo = 0, hi = n;
    // Two, perspective: each ray's N is 1 or 2 (the frame's N is its most oblique ray's), by
    // its spacing, which changes smoothly along the row: the rays of N = 2 lie at the run's
    // ends, or in one stretch. Only the span from the first of them to the last is resampled
    // (none: a run of N = 1, with no samples between slices). Segments resample the whole run,
    // whose every entry PrepareSegments reads.
    if (Perspective && Two)
    {
      while (lo < n && pixelSamples[first + lo] < 2)
        ++lo;
      while (hi > lo && pixelSamples[first + hi - 1] < 2)
        --hi;
      shared = hi > lo ? 2 : 1;
      if (Segments)
        lo = 0, hi = n;
    }
    const float* sharedWeights =
      shared && shared != frameSamples ? BetweenWeights(shared) : frameWeights;
    for (int j = 1; previousExists && j < shared; ++j)
    {
      // Entry i of the run's j-th samples is ray first + i's, for i in [lo, hi).
      int* entries = this->Samples.BetweenEntries[j - 1];
      run(this->Resampler, this->Lookup, earlier, later, dir, earlierPoints, points,
        Two ? 0.5f : sharedWeights[j], first + lo, hi - lo, entries + lo);
      if (Perspective && !Segments)
        this->CorrectOpacity(table.LogTransparency.data(), entries + lo, units + first + lo,
          hi - lo, this->Samples.BetweenAlphas[j - 1] + lo);
    }
    // Perspective: the opacities of the slice samples and of the shared samples between
    // slices, corrected for their rays' spacings a run at a time (CorrectOpacity), as
    // Composite corrects them; the same bits as Classify's, one sample at a time.
    if (Perspective && !Segments)
      this->CorrectOpacity(table.LogTransparency.data(), this->Samples.Entries, units + first, n,
        this->Samples.Alphas);
    auto classified = [&](int e, const float* alphas, int i) {
      return Perspective ? Premultiplied(table, e, alphas[i]) : table.Corrected[e];
    };
    // Which pixels of the row meet slice c - dir at all (WholeSliceInterval): that slice's
    // scanner kept while the calls stay on slice c (its rows come one after another), each
    // row's interval found once, when needed.
    auto meetsEarlier = [&](int s) {
      if (this->Settings.Crop.On)
        return MemberOfSlice<Perspective>(view, this->Resampler.LastOfU(),
          this->Resampler.LastOfV(), this->F.Planes, this->Settings.Crop, c - dir, t, s);
      EarlierSlice& known = this->Earlier;
      if (known.Slice != c - dir)
      {
        known.Slice = c - dir;
        known.Row = -1;
        if (previousExists)
          known.Scanner.emplace(WholeSliceScanner<Perspective>(
            view, this->Resampler.LastOfU(), this->Resampler.LastOfV(), this->F.Planes, c - dir));
        else
          known.Scanner.reset();
      }
      if (known.Row != t)
      {
        known.Row = t;
        known.S0 = known.S1 = 0;
        if (known.Scanner)
          known.Scanner->Interval(t, known.S0, known.S1);
      }
      return s >= known.S0 && s < known.S1;
    };
    if constexpr (Segments)
    {
      this->PrepareSegments(c, dir, previousExists, first, n, shared, earlier, earlierPoints,
        prevSlice, prevEntry, units, meetsEarlier);
      // One sample per spacing: only the slice samples, each from the slice before (the
      // general loop below gives the same bits, in twice the instructions).
      if (shared == 1)
      {
        this->template Composite<Lit, true>(first, n, pixels, units, bandRow, points, laterOffset);
        return;
      }
    }
    // Counted here, where the counts can stay in registers, and added to the band's at the end.
    std::uint64_t taken = n, transparent = 0, terminated = 0;
    for (int i = 0; i < n; ++i)
    {
      const int s = first + i;
      const int perSlice = Perspective ? pixelSamples[s] : frameSamples;
      // (A run whose rays share their N has its weights already: a call a pixel was 6 % of
      // a perspective frame's instructions at SampleDistance 1.)
      const float* weights = shared                       ? sharedWeights
        : Perspective && !Two && perSlice != frameSamples ? BetweenWeights(perSlice)
                                                          : frameWeights;
      bool hasPrevious;
      // Segments: the entry the ray's next segment starts from (-1: none, a sample alone).
      int front = -1;
      if constexpr (Segments)
      {
        hasPrevious = perSlice > 1 && this->Samples.Meets[i];
        front = this->Samples.Fronts[i];
      }
      else
      {
        hasPrevious =
          perSlice > 1 && (prevSlice[s] == c - dir || (previousExists && meetsEarlier(s)));
        prevSlice[s] = c;
      }
      const float du = Perspective ? units[s] : table.Units;
      glm::vec4& p = pixels[s];
      bool opaque = false;
      for (int j = 1; hasPrevious && j < (Two ? 2 : perSlice) && !opaque; ++j)
      {
        ++taken;
        const float w = Two ? 0.5f : weights[j];
        float u, v;
        int e;
        if (shared)
          e = this->Samples.BetweenEntries[j - 1][i];
        else
        {
          BetweenPoint<Perspective>(earlierPoints, points, s, w, u, v);
          e = this->Lookup.template operator()<T>(
            SampleBetween(this->Resampler, earlier, later, dir, u, v, w));
        }
        const int from = front;
        front = e;
        if (e < 0)
          continue; // NaN
        glm::vec4 sample;
        if constexpr (Segments)
          sample = shared
            ? SegmentPremultiplied(table, integrals, from, e, this->Samples.BetweenAlphas[j - 1][i])
            : ClassifySegment<Perspective>(table, integrals, from, e, du);
        else
          sample = shared ? classified(e, this->Samples.BetweenAlphas[j - 1], i)
                          : Classify<Perspective>(table, e, du);
        if constexpr (Lit)
          opaque = AccumulateLitClassified(
            sample,
            [&] {
              if (shared)
                BetweenPoint<Perspective>(earlierPoints, points, s, w, u, v);
              return LightBetween(light, this->Resampler, earlierOffset, laterOffset, dir, u, v, w);
            },
            p, terminate, threshold, transparent);
        else
          opaque = AccumulateClassified(sample, nullptr, p, terminate, threshold, transparent);
      }
      const int e = this->Samples.Entries[i];
      if (!opaque && e >= 0)
      {
        glm::vec4 sample;
        if constexpr (Segments)
          sample = shared
            ? SegmentPremultiplied(table, integrals, front, e, this->Samples.Alphas[i])
            : ClassifySegment<Perspective>(table, integrals, front, e, du);
        else
          sample = classified(e, this->Samples.Alphas, i);
        if constexpr (Lit)
          opaque = AccumulateLitClassified(
            sample,
            [&] {
              float u, v;
              points.At<Perspective>(s, u, v);
              return light.At(this->Resampler, laterOffset, u, v);
            },
            p, terminate, threshold, transparent);
        else
          opaque = AccumulateClassified(sample, nullptr, p, terminate, threshold, transparent);
      }
      if (opaque)
      {
        ++terminated;
        this->B.Close(s, bandRow);
      }
    }
    count.Samples += taken;
    count.SamplesTransparent += transparent;
    count.PixelsTerminated += terminated;
  }

  // The other blend modes: pixels [first, first + n) of row t take their samples' values.
  void Project(int first, int n, int t, const float* units, int bandRow)
  {
    FrameCounters& count = this->B.Count;
    count.Samples += n;
    RayTally* tallies = &this->Rays.Tallies[std::size_t(t) * this->F.View.Width()];
    const IntensityProjection& projection = this->Projection;
    switch (projection.Blend())
    {
      case BlendMode::Maximum:
      case BlendMode::Minimum:
        for (int i = 0; i < n; ++i)
        {
          const int e = this->Samples.Entries[i];
          if (e >= 0 && projection.Extreme(tallies[first + i], this->Samples.Values[i]))
            this->ReachExtreme(first + i, bandRow, e);
        }
        break;
      case BlendMode::Additive:
      {
        const ClassificationTable& table = this->F.Table;
        if (Perspective)
          this->CorrectOpacity(table.LogTransparency.data(), this->Samples.Entries, units + first,
            n, this->Samples.Alphas);
        for (int i = 0; i < n; ++i)
        {
          const int e = this->Samples.Entries[i];
          if (e < 0)
            continue;
          const float alpha = Perspective ? this->Samples.Alphas[i] : table.Corrected[e].a;
          if (!(alpha > 0.0f))
          {
            ++count.SamplesTransparent;
            continue;
          }
          if (projection.Add(tallies[first + i], this->Samples.Values[i], alpha) &&
            this->Settings.EarlyTermination)
          {
            ++count.PixelsTerminated;
            this->B.Close(first + i, bandRow);
          }
        }
        break;
      }
      case BlendMode::Average:
        for (int i = 0; i < n; ++i)
          if (this->Samples.Entries[i] >= 0)
            projection.Average(
              tallies[first + i], this->Samples.Values[i], this->Samples.Entries[i]);
        break;
      case BlendMode::Composite: break;
    }
  }

  // Maximum and minimum of several components (ChannelExtremes); dependent ones leap and
  // close by channel 0's extreme, as one component does.
  void ProjectChannels(int first, int n, int t, int bandRow)
  {
    FrameCounters& count = this->B.Count;
    const int channels = this->Scene.ChannelCount();
    count.Samples += std::uint64_t(n) * channels;
    RayTally* tallies = &this->Rays.Tallies[std::size_t(t) * this->F.View.Width() * channels];
    for (int i = 0; i < n; ++i)
    {
      const int s = first + i;
      int entries[4] = { 0, 0, 0, 0 };
      float values[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
      this->GatherChannels(i, entries, values);
      RayTally* mine = tallies + std::size_t(s) * channels;
      const int before = mine[0].Taken;
      const float extreme = mine[0].Value;
      this->F.Extremes->Take(mine, entries, values);
      const int e = entries[0];
      const bool beyond = e >= 0 && (before == 0 || mine[0].Value != extreme);
      if (this->Leaping && beyond)
        this->ReachExtreme(s, bandRow, e);
    }
  }

private:
  // Segments, before a run's samples are composited: per pixel, whether its ray meets slice c -
  // dir (Meets) and the entry of its sample there (Fronts: kept from that slice's sample, or
  // taken again; -1 where it does not meet it or the sample is NaN), the rays' states moved on
  // to slice c; then the opacities of the slice samples (Alphas) and, when the run's rays share
  // their N, of the samples between slices (BetweenAlphas), each from the sample before it,
  // corrected a run at a time.
  template <class MeetsEarlier>
  void PrepareSegments(int c, int dir, bool previousExists, int first, int n, int shared,
    const T* earlier, const RowPoints& earlierPoints, int* prevSlice, int* prevEntry,
    const float* units, MeetsEarlier& meetsEarlier)
  {
    RunSamples& r = this->Samples;
    const ClassificationTable& table = this->F.Table;
    const SegmentIntegrals& integrals = this->F.Integrals;
    // With one sample per spacing, each slice sample's segment starts on the slice before.
    const bool single = shared == 1;
    float* means = r.MeanLogs;
    for (int i = 0; i < n; ++i)
    {
      const int s = first + i;
      const bool adjoining = prevSlice[s] == c - dir;
      const bool meets = adjoining || (previousExists && meetsEarlier(s));
      const int front = adjoining ? prevEntry[s]
        : meets                   ? this->EarlierEntry(earlier, earlierPoints, s)
                                  : -1;
      r.Meets[i] = meets;
      r.Fronts[i] = front;
      prevSlice[s] = c;
      prevEntry[s] = r.Entries[i];
      if (single)
        means[i] = SegmentMeanLog(table, integrals, front, r.Entries[i]);
    }
    const float* perPixel = Perspective ? units + first : nullptr;
    const float common = table.Units;
    if (!single && shared)
    {
      // The samples between slices: the j-th from the (j - 1)-th, the first from the slice
      // before.
      for (int j = 1; j < shared && previousExists; ++j)
      {
        const int* back = r.BetweenEntries[j - 1];
        const int* front = j == 1 ? r.Fronts : r.BetweenEntries[j - 2];
        for (int i = 0; i < n; ++i)
          means[i] = SegmentMeanLog(table, integrals, front[i], back[i]);
        this->CorrectMeans(means, perPixel, common, n, r.BetweenAlphas[j - 1]);
      }
      // The slice samples, from the last sample between slices where the ray took them.
      const int* last = r.BetweenEntries[shared - 2];
      for (int i = 0; i < n; ++i)
        means[i] = SegmentMeanLog(
          table, integrals, previousExists && r.Meets[i] ? last[i] : r.Fronts[i], r.Entries[i]);
    }
    // Rays whose N differ are classified one sample at a time.
    if (shared)
      this->CorrectMeans(means, perPixel, common, n, r.Alphas);
  }

  // The table entry of pixel s's sample on slice `earlier`, whose row is `points`, as the
  // kernels take it there (SampleRun), for a ray whose sample there was not taken.
  int EarlierEntry(const T* earlier, const RowPoints& points, int s) const
  {
    int entry;
    SampleRun<T, I, Perspective>(
      this->Resampler, this->Lookup, earlier, points, s, 1, &entry, nullptr);
    return entry;
  }

  // The light of pixel s's sample on the slice whose voxel (0, 0) is at sliceOffset.
  LightFactors LightOf(const RowPoints& points, int s, std::ptrdiff_t sliceOffset) const
  {
    float u, v;
    points.At<Perspective>(s, u, v);
    return this->F.Light.At(this->Resampler, sliceOffset, u, v);
  }

  // Composites a visible sample into pixel s and closes the pixel once it is opaque (the
  // settings' termination and threshold, which the callers read once: stores to the image
  // could otherwise alias them).
  void Accumulate(
    glm::vec4* pixels, int s, const glm::vec4& sample, int bandRow, bool terminate, float threshold)
  {
    glm::vec4& p = pixels[s];
    CompositeFrontToBack(p, sample);
    if (terminate && p.a >= threshold)
    {
      ++this->B.Count.PixelsTerminated;
      this->B.Close(s, bandRow);
    }
  }

  // Pixel s's ray has a new extreme, of table entry e: the tiles learn it, and a ray whose
  // extreme has reached a transparent end of the table (every entry from it up, for the
  // maximum; down, for the minimum) stays transparent whatever it meets next: it is done.
  void ReachExtreme(int s, int bandRow, int e)
  {
    this->B.Extremes.Reach(s, bandRow, e);
    const OpacityRangeTable& empty = this->Scene.Emptiness();
    const bool maximum = this->Projection.Blend() == BlendMode::Maximum;
    if (this->Settings.EarlyTermination &&
      (maximum ? empty.IsTransparent(e, this->Scene.Mapping().TableSize - 1)
               : empty.IsTransparent(0, e)))
    {
      ++this->B.Count.PixelsTerminated;
      this->B.Close(s, bandRow);
    }
  }

  // Pixel i of the run's channel entries and values, channel 0 first.
  void GatherChannels(int i, int* entries, float* values) const
  {
    entries[0] = this->Samples.Entries[i];
    values[0] = this->Samples.Values[i];
    for (int k = 1; k < this->Scene.ChannelCount(); ++k)
    {
      entries[k] = this->Samples.ChannelEntries[k - 1][i];
      values[k] = this->Samples.ChannelValues[k - 1][i];
    }
  }

  const VolumeScene& Scene;
  const RenderSettings& Settings;
  const Frame& F;
  RayState& Rays;
  Band& B;
  const SliceResampler<T, I> Resampler;
  const EntryLookup Lookup;
  const T* Data;
  const std::ptrdiff_t SliceStride;
  const CorrectRunFunction CorrectOpacity;
  const CorrectMeansRunFunction CorrectMeans;
  // Between: the whole of slice Slice's scanner (none outside the volume), and the pixels
  // [S0, S1) of its row Row (WholeSliceInterval), the last found.
  struct EarlierSlice
  {
    int Slice = INT_MIN, Row = -1, S0 = 0, S1 = 0;
    std::optional<SegmentScanner<Perspective>> Scanner;
  } Earlier;
  const IntensityProjection Projection;
  // Maximum and minimum: space leaping and closing by channel 0's entries (not for several
  // independent components, each of which has its own extreme).
  const bool Leaping;
};

} // namespace slicecast
