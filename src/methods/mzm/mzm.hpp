// `render --method mzm`: the thesis's modified z-buffer (chapter 6).
//
// Every mirror gets a frame-buffer and z-buffer pair the size of its region's bounding box.
// The reflections of the next level are rendered into the mirror's pair with a z-test (each
// one first rendered, recursively, with its own pair), then the pair is merged into the parent:
// colour = own term + (reflection that won the z-test, or the escape term where none did).
// Base spheres are the reflections of the eye, z-tested by their distance along the eye ray.
// Two depths for the reflections (--z, kMzmZ):
//   "ray":    the distance along the sample's own mirror ray to the reflected sphere (exact);
//   "thesis": the distance of the reflected sphere's centre from the mirror's centre, constant
//             per reflection (section 6.2). Not exact: a far big sphere can hide a nearer
//             small one.
// A z-buffer is point sampled: RenderRequest::spp = N renders every buffer at N x N samples per
// output pixel, box filtered at the end. Anti-aliasing (--aa, kMzmAa): "adaptive" (default)
// renders a pixel whose N x N samples differ by more than kMzmRefineRange again at 4N x 4N, the
// same z-buffer over that pixel only; "none" keeps the N x N samples. Memory: the pairs on the
// current recursion path only, each clipped to the band of rows being rendered (docs/mzm.md
// gives the peak).
#pragma once

#include "methods/method.hpp"

namespace catoptric {

inline const MethodOption kMzmZ = {
    "z",
    {"ray", "thesis"},
    "mzm: depth for the z-test: ray (along the mirror ray) or thesis (from the mirror's "
    "centre, ch. 6)"};

inline const MethodOption kMzmAa = {
    "aa",
    {"adaptive", "none"},
    "mzm: anti-aliasing: adaptive (a pixel whose samples differ by more than 3/255 is sampled "
    "again 4 times finer each way) or none (N x N point samples)"};

// A pixel whose samples' colours span more than this (largest channel, 0..1) is refined.
inline constexpr double kMzmRefineRange = 3.0 / 255;
inline constexpr int kMzmRefineFactor = 4;  // per axis

void render_mzm(const Scene& scene, const RenderRequest& request, RowSink& sink);

}  // namespace catoptric
