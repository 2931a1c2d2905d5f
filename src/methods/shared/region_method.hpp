// What the region methods (ctm's siblings mpa, mzm, spa) take from a render request: the output
// pixel grid, the tolerance and depth, and the options of the shared reflection tree.
#pragma once

#include "methods/method.hpp"
#include "methods/shared/reflection_tree.hpp"

namespace catoptric {

// The default geometric tolerance of every region method, the CTM's included when it renders at
// a size: a quarter of the output pixel or of the scene's own pixel, whichever is finer. A
// picture drawn smaller than the scene still traces the scene's outlines: hundreds of small,
// high-contrast ones (3AL1) put more pixels off than the bar allows when traced coarser. What
// is pruned, searched and estimated is counted in the output's pixel (MethodSetup::pixel,
// CtmOptions::pixel; docs/ctm.md, "The output's pixel and the tolerance").
// A picture drawn larger is traced at its own pixel: the scene's would put its boundaries up to
// 3/16 of a scene pixel off, several output pixels at 8 times the size.
//
// And at most a quarter of the pixel of a picture kToleranceMinRows high: the bar counts the
// share of pixels off, and the smaller the picture the larger its share of edge pixels (a 128 px
// zoom onto a kaleidoscope's reflections has several percent), so a boundary a sixth of a
// pixel off, which a 512 px picture absorbs, puts a small one over the 1% (docs/stability.md).
double default_region_tol(const Scene& scene, const PixelGrid& output);

// The rows below which the default tolerance stops growing (above).
inline constexpr int kToleranceMinRows = 256;
// A quarter pixel of a picture `rows` high over an image plane 2 half_height high, or of one
// kToleranceMinRows high if that is finer: the default tolerance for `rows` (the CTM's build at
// the scene's size uses it directly).
inline double quarter_pixel_tol(double half_height, int rows) {
  return 0.25 * 2 * half_height / (rows > kToleranceMinRows ? rows : kToleranceMinRows);
}

// The settings every region method shares: the output pixel grid, tol (RenderRequest::tol, or
// default_region_tol), max_depth (the request's or the scene's), an output pixel's width and
// height and its area.
struct MethodSetup {
  PixelGrid pixels{1, 1, 1, 1};
  double tol = 0;
  int max_depth = 0;
  Vec2 pixel{0, 0};
  double pixel_area() const { return pixel.x * pixel.y; }
};
MethodSetup method_setup(const Scene& scene, const RenderRequest& request);

// The tree options of a method: the setup's tol, depth and pixel area, the request's threads and
// progress, and whether siblings are clipped by who hides whom.
TreeOptions tree_options(const MethodSetup& setup, const RenderRequest& request,
                         bool exact_siblings, const char* label);

}  // namespace catoptric
