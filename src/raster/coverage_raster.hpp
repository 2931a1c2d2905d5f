// Exact area coverage of Bezier-bounded regions, one band of rows at a time.
//
// Curves are mapped to device pixels, flattened at kFlattenTolerancePx (1/256 px), and each line
// adds its signed area to the cells it crosses (the font-rs / stb_truetype v2 accumulation).
// A prefix sum along each row then gives the exact area of the polygon inside each pixel when the
// winding number is 0 or ±1 everywhere, which holds for the forest's patches (simple loops,
// holes reversed). Where windings of one sign pile up the coverage is min(1, |mean winding|),
// the nonzero rule's area up to that clamp. Because neighbouring patches share their boundary
// cubics, their polylines coincide and coverages add to exactly 1 across a shared edge: a planar
// subdivision drawn patch by patch has no seams.
//
// Accuracy: coverage per pixel is exact for the polygon; the polygon is within 1/256 px of the
// curves, so the coverage of a pixel differs from the curved region's by at most
// (boundary length inside the pixel) * 1/256 px² (about 0.0055 for a boundary crossing the pixel
// diagonally), and in practice much less: the chord error has a mean of 2/3 of the maximum.
//
// Colour: pixel = background * (1 - sum cov) + sum cov_i * colour_i, summed over patches.
// Phong fields with their exact field (use_exact_field): the boundary's coverage, and each pixel
// the field's mean over its part of the patch (raster/sample_rows.hpp, pixel_mean).
// Phong fields without it (Coons meshes only): each Coons patch is converted to its bicubic
// Bezier form and split by de Casteljau until a piece is within kMeshFlatPx (1/256 px) of the
// bilinear patch of its corners (or is at most kMeshLeafPx = 0.5 px wide); the piece is drawn
// as that straight-sided quad, and each pixel it covers gets the Coons patch's bilinear colour
// at the centroid of the pixel's part of the quad (its parameters found by inverting the
// piece's bilinear map). So the colour is the midpoint rule over pieces of at most half a pixel
// (the pixel's area mean to second order, exactly for a field linear on the image plane), on
// top of the forest's colour_tolerance; the pieces' coverage-weighted colours are spread over
// the coverage of the patch's boundary. Pieces of different depths meet at T-junctions whose
// gaps are at most 1/256 px wide (< 1/255 of a level of contrast per pixel).
#pragma once

#include <vector>

#include "forest/forest.hpp"
#include "raster/sample_rows.hpp"

namespace catoptric::raster {

inline constexpr double kFlattenTolerancePx = 1.0 / 256;
inline constexpr double kMeshLeafPx = 0.5;
inline constexpr double kMeshFlatPx = 1.0 / 256;

// Image plane to device pixels: px = ox + scale * x, py = oy - y_stretch * scale * y (rows grow
// downwards). y_stretch is 1 (a uniform scale) except where a pixel device of nearly the
// picture's aspect is filled exactly, as the spec's pixel grid fills it (page_geometry.hpp).
struct DeviceMap {
  double scale = 1, ox = 0, oy = 0;
  double y_stretch = 1;
  double scale_y() const { return scale * y_stretch; }
  forest::Point apply(forest::Point p) const { return {ox + scale * p.x, oy - scale_y() * p.y}; }
  // The inverse: a device point back on the image plane.
  forest::Point to_plane(forest::Point d) const { return {(d.x - ox) / scale, (oy - d.y) / scale_y()}; }
};

// Signed-area accumulation over `rows` x `width` cells. Coordinates are band-local pixels.
class CoverageAccumulator {
 public:
  CoverageAccumulator(int width, int rows);
  int width() const { return width_; }
  int rows() const { return rows_; }
  // Adds the line from a to b (clipped to the band; pieces left or right of it become
  // vertical lines on the band's side, as the nonzero rule wants).
  void line(forest::Point a, forest::Point b);
  // Adds a closed polyline.
  void polygon(const std::vector<forest::Point>& pts);
  // Visits every cell touched since the last sweep with its coverage in (0, 1], then clears.
  template <class Visit>
  void sweep(Visit&& visit);

 private:
  void row_cells(int row, double xa, double xb, double d);
  void touch(int row, int c0, int c1);
  int width_, rows_;
  std::vector<double> acc_;   // rows x (width + 2)
  std::vector<int> lo_, hi_;  // touched columns per row, lo > hi when untouched
  int row_lo_, row_hi_;       // touched rows
};

// The colour of one band of rows: add patches, then resolve.
class BandRaster {
 public:
  BandRaster(int width, int max_rows);
  // Starts rows [first_row, first_row + rows) of the device (clears everything).
  void begin(int first_row, int rows);
  // Adds a patch's coverage times its colour (flat or Coons mesh).
  void add_patch(const forest::Patch& patch, const DeviceMap& map);
  // Phong forests with their exact field (forest.shading, a subdivision view): a patch with a
  // boundary gets the field's mean over each pixel's part of it, and its colour mesh is not
  // used. Null (the default) or a forest without a shading model: the mesh's colours.
  void use_exact_field(const forest::Forest* forest) { exact_ = forest && forest->shading ? forest : nullptr; }
  // With the exact field: a limb estimate (docs/ctm.md) is painted over its mirror's field,
  // blended as the vector drivers blend it (forest/estimate_blend.hpp), instead of in its one
  // measured colour. At the build's size a pixel shows the same mean either way, to the
  // estimate's sampling; drawn larger, the mirror's shading goes on through the piece where a
  // flat estimate shows a square (docs/drivers.md, "Limb estimates in vector files", the
  // raster drivers' paragraph).
  void blend_estimates(bool on) { blend_estimates_ = on; }
  // Adds only coverage of the patch's boundary, times `colour` (tests, outlines of fields).
  void add_region(const std::vector<forest::Loop>& loops, const DeviceMap& map,
                  forest::Colour colour);
  // Linear RGB, rows * width * 3: background * (1 - sum cov) + sum cov * colour.
  void resolve(forest::Colour background, std::vector<double>& rgb) const;
  // resolve(), then clears what it read, so that the next begin() need not (a streaming
  // raster touches each band's buffers once per band this way, not twice).
  void take(forest::Colour background, std::vector<double>& rgb);
  // Summed coverage of the band, rows * width (tests: 1 inside a tiling, no seams).
  const std::vector<double>& coverage() const { return cov_; }
  int first_row() const { return first_row_; }
  int rows() const { return rows_; }
  int width() const { return width_; }

 private:
  // `inside`, when given, also gets the flattened loops (the sample points they hold).
  void add_loops(const std::vector<forest::Loop>& loops, const DeviceMap& map, SampleRows* inside = nullptr);
  // The patch's boundary, or its trapezoids' outlines where it has none, as add_loops.
  void add_outline(const forest::Patch& patch, const DeviceMap& map, SampleRows* inside = nullptr);
  // The exact field's mean over the part of pixel (row, col) inside the patch whose loops
  // `inside_` holds.
  forest::Colour field_mean(uint32_t node, const DeviceMap& map, int row, int col);
  void add_mesh(const forest::CoonsPatch& cp, const DeviceMap& map, uint32_t node);
  // A limb estimate's patch blended over its mirror's exact field (blend_estimates).
  void add_blended_estimate(const forest::Patch& patch, const DeviceMap& map);
  template <class ColourAt>
  void deposit(ColourAt&& colour_at);
  int width_, first_row_ = 0, rows_ = 0;
  CoverageAccumulator acc_;
  std::vector<double> rgb_, cov_;
  // A mesh patch's pieces are deposited here first (into_field_), then spread over the
  // coverage of the patch's boundary; field_touched_ lists the entries to clear.
  std::vector<double> field_rgb_, field_cov_;
  std::vector<forest::CoonsPatch> mesh_scratch_;  // a compact patch's mesh (forest/mesh_tree.hpp)
  std::vector<size_t> field_touched_;
  bool into_field_ = false;
  bool clean_ = true;  // rgb_ and cov_ all zero (as made, or after take())
  std::vector<forest::Point> pts_;
  const forest::Forest* exact_ = nullptr;
  bool blend_estimates_ = true;
  SampleRows inside_;
  std::vector<SampleRows::Piece> pieces_;
};

template <class Visit>
void CoverageAccumulator::sweep(Visit&& visit) {
  const int stride = width_ + 2;
  for (int r = row_lo_; r <= row_hi_; ++r) {
    if (lo_[r] > hi_[r]) continue;
    double* a = &acc_[size_t(r) * stride];
    double sum = 0;
    const int last = hi_[r] < width_ ? hi_[r] : width_ - 1;
    for (int c = lo_[r]; c <= last; ++c) {
      sum += a[c];
      a[c] = 0;
      const double cov = sum < 0 ? -sum : sum;
      if (cov > 1e-12) visit(r, c, cov > 1 ? 1.0 : cov);
    }
    for (int c = last + 1; c <= hi_[r]; ++c) a[c] = 0;
    lo_[r] = stride, hi_[r] = -1;
  }
  row_lo_ = rows_, row_hi_ = -1;
}

// Device rows covered by image-plane y range [y_lo, y_hi] widened by a pixel, for band queries.
void band_y_range(const DeviceMap& map, int first_row, int rows, double& y_lo, double& y_hi);

}  // namespace catoptric::raster
