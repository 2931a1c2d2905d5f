// What a small reflection's mirror reflects, traced instead of searched: the region methods
// (mpa, mzm, spa) do not search a reflection under a few output pixels for reflections of its
// own (TreeOptions::sample_below_area); they follow its mirror rays with the ray tracer instead,
// with the levels of reflection left below it.
#pragma once

#include <vector>

#include "methods/rt/raytrace.hpp"
#include "region/chain_shading.hpp"
#include "scene/camera.hpp"

namespace catoptric {

// Reflections under this many output pixels are sampled, not searched, by every region method
// (ctm through its limb estimates, CtmOptions::sample_below_px; mpa, mzm, spa here).
inline constexpr double kSampleBelowPixels = 4;
// Reflections the cell search sees in at most this many output pixels are measured there (the
// limb estimates' samples), not traced, by the CTM (CtmOptions::measure_below_px; 0: every
// reflection seen is traced), mpa and spa.
inline constexpr size_t kMeasureBelowPixels = 4;
// The same for a forest drawn straight to a raster at its build's size (render --method ctm, a
// raster driver): there a reflection seen in a few pixels shows as those pixels' means and
// nothing more, so it is measured up to 16 (docs/ctm.md, "Reflections seen in a few pixels").
inline constexpr size_t kRasterMeasureBelowPixels = 16;

// A small reflection's pixel whose 4 x 4 mirror rays differ by more than this in a channel is
// sampled again at 16 x 16, as mzm refines its pixels (kMzmRefineRange): at 4 x 4 alone a
// zoomed view of the kaleidoscope's deep bands, which rt --spp 4 misses too (97.7%), was under
// the bar in mpa and spa (98.98% and 99.00% of pixels within 4/255; docs/stability.md).
inline constexpr double kPixelMeanRefineSpread = 3.0 / 255;

class MirrorSampler {
 public:
  MirrorSampler(const Scene& scene, int max_depth);

  // At image point p, for the node with `string` (S0 first) at `level` with mirror weight
  // `weight`: weight K(S0) times the ray tracer's colour along S0's mirror ray, which does not
  // hit S0 again. False where the node's chain misses at p. `path`, if given, is set to the
  // spheres the mirror ray goes on to hit, nearest first.
  bool at(const std::vector<int>& string, int level, double weight, Vec2 p, Rgb& out,
          std::vector<int>* path = nullptr) const;
  // `at`, and the node's chain shaded at p (chain_colour, at the sampler's depth), the chain
  // followed once for both.
  bool at_with_chain(const std::vector<int>& string, int level, double weight, Vec2 p, Rgb& out,
                     ChainColour& chain, std::vector<int>* path = nullptr) const;
  // The mean of `at` over 4 x 4 points of pixel (i, j) of `grid` (those where the chain
  // exists), or over 16 x 16 where the 4 x 4 differ by more than kPixelMeanRefineSpread in a
  // channel; `fallback` where it exists at none.
  Rgb pixel_mean(const std::vector<int>& string, int level, double weight, const PixelGrid& grid, int i,
                 int j, const Rgb& fallback) const;

 private:
  // Weight K(S0) times the ray tracer's colour along S0's mirror ray, with the levels left.
  Rgb reflected(const std::vector<int>& string, int level, double weight, const Ray& mirror,
                std::vector<int>* path) const;

  const Scene& scene_;
  Camera cam_;
  int max_depth_;
  std::vector<RayTracer> beyond_;  // [k]: the ray tracer with k levels of reflection left
};

}  // namespace catoptric
