// Renders a raster by calling a colour function at sample points, band by band and on many
// threads, with a result that does not depend on the thread count. Shared by every method that
// samples the image plane (rt, and the per-pixel stages of the others).
#pragma once

#include <functional>
#include <vector>

#include "core/parallel_for.hpp"  // resolve_threads, for the methods that include this
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

// Receives finished rows top to bottom. `rgb` holds rows * width * 3 linear doubles.
class RowSink {
 public:
  virtual ~RowSink() = default;
  virtual void rows(int first_row, int count, const double* rgb) = 0;
  // A sink may split rows() in two, so that a producer making rows on several threads
  // (raster::render_bands) runs the encoding there too: encode() turns rows into the bytes
  // rows() would write and may run on any thread, several at once (it must not change the
  // sink); write_encoded() then gets those bytes, one call at a time in row order.
  virtual bool splits() const { return false; }
  virtual void encode(int /*first_row*/, int /*count*/, const double* /*rgb*/,
                      std::vector<unsigned char>& /*bytes*/) const {}
  virtual void write_encoded(int /*first_row*/, int /*count*/,
                             const std::vector<unsigned char>& /*bytes*/) {}
};

// An in-memory image of linear RGB doubles, row 0 at the top.
struct Image : RowSink {
  int width = 0, height = 0;
  std::vector<double> rgb;
  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(size_t(w) * h * 3, 0.0) {}
  double* at(int i, int j) { return &rgb[(size_t(j) * width + i) * 3]; }
  const double* at(int i, int j) const { return &rgb[(size_t(j) * width + i) * 3]; }
  void rows(int first_row, int count, const double* src) override;
};

struct SampleOptions {
  int width = 512, height = 512;
  int spp = 1;      // N: N x N stratified samples per pixel (1: the pixel centre)
  int threads = 0;  // 0: all hardware threads
  bool progress = false;
  const char* label = "render";
};

// The colour at image-plane point (x, y). Must be thread-safe.
using ColourAt = std::function<Rgb(double x, double y)>;

// Box filter over an N x N grid of sub-pixel centres: a midpoint-rule approximation of the
// pixel's area mean. With N = 1 this is point sampling at the spec's pixel centre.
void sample_image(const PixelGrid& grid, const SampleOptions& opt, const ColourAt& colour,
                  RowSink& sink);

}  // namespace catoptric
