// A phong node's exact field (forest/shading_field.hpp) in tiles for drivers without function
// shadings: the shape's box is cut into squares (a quadtree on the device's whole-unit grid)
// until one linear gradient per tile (svg), its direction the field's main direction of change
// there and its stops least-squares samples of the field along it, or one flat colour per tile
// (pdf-haru: max_stops 1), is within the tolerance of the field at the tile's test points:
// every unit cell's centre in small tiles, weighted by the shape's coverage of the cell.
// Drivers draw the tiles grown to overlap their neighbours, so a tile's edge lies on colours
// that agree within the tolerance (docs/drivers.md). The same flat quadtree finds the pdf
// driver's fast cells (below).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "core/parallel_for.hpp"

#include "common/paint_plan.hpp"
#include "common/vector_page.hpp"
#include "forest/forest.hpp"

namespace catoptric::drivers {

struct GradientStop {
  double offset = 0;  // 0..1 along the gradient vector
  forest::Colour colour;
};

struct GradientTile {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // device units: a square on the whole-unit grid
  forest::Point from, to;                 // the gradient vector, device units
  std::vector<GradientStop> stops;        // 2 or more, offsets increasing from 0 to 1
};

struct TileOptions {
  double tolerance = 2.0 / 255;  // per channel, before the stops' 8-bit rounding
  double min_size = 2;           // device units: a tile this small is kept as it is
  double max_size = 256;         // device units
  int max_stops = 8;             // 1: flat tiles
};

// Where the shape is, per device unit: the coverage of unit cell (x, y) of [x0, x0 + w) x
// [y0, y0 + h). Tiles are needed only where it is above 0, and must be accurate only in cells
// wholly inside (in a cell the boundary crosses, the field itself changes by more than the
// tolerance near a limb, and the cell is a mix with what lies outside anyway).
struct TileMask {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<double> coverage;  // h rows of w
  double at(double x, double y) const;
  bool touches(double x0, double y0, double x1, double y1) const;  // any coverage in the box
};

// `field(x, y)`: the colour at device point (x, y). The tiles cover the mask's box on the
// whole-unit grid, in squares, leaving out those the shape does not touch.
std::vector<GradientTile> gradient_tiles(const std::function<forest::Colour(double, double)>& field,
                                         const TileMask& mask, const TileOptions& options = {});

// The tiles of a painter's shape's field, in a y-down copy of the page's device space (for a
// y-up page, y' = page_h - y), with the shape's coverage mask from the exact rasteriser.
std::vector<GradientTile> shape_field_tiles(const forest::Forest& forest, const VectorPage& page,
                                            const PaintShape& shape, const TileOptions& options = {});

// Fast cells: the unit cells of the mask's whole-unit grid that the shape covers wholly and
// across which the field changes by more than `range` (per channel, the extremes of a 7 x 7 grid
// over the cell, its edges included: exact for a field linear on the cell), each as a flat tile
// of the cell's mean (the trapezoid rule on that grid: the area mean to second order). A viewer
// that point-samples a smooth representation of the field at the pixel's corner (poppler, a
// function shading) misses the cell's mean by half the cell's range, for a field linear on it:
// by more than range / 2 in a fast cell, by at most that elsewhere. Found through the
// flat quadtree at tolerance range / 2, which splits down to one unit where a cell's range is
// over `range` (for a field linear on the cell; the quadtree's own test points decide).
std::vector<GradientTile> fast_cells(const std::function<forest::Colour(double, double)>& field,
                                     const TileMask& mask, double range);

// One tile over the whole of a small shape's box (no tolerance: the best of up to `max_stops`
// stops), or none for a shape that encloses nothing.
std::optional<GradientTile> shape_field_tile(const forest::Forest& forest, const VectorPage& page,
                                            const PaintShape& shape, int max_stops = 2);

// The box of a shape's control points in the tiles' frame (device units, y down, as
// shape_field_tiles); x0 > x1 for a shape without points.
struct TileFrameBox {
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
};
TileFrameBox tile_frame_box(const VectorPage& page, const PaintShape& shape);

// The mean of the tiles' colour over `shape` as a viewer shows it at the page's size: at the
// centre of each device unit, from the last tile that holds it (tiles are painted in order),
// weighted by the shape's coverage of the unit (the exact rasteriser's); nullopt where no tile
// meets the shape.
std::optional<forest::Colour> tiles_mean_over_shape(const std::vector<GradientTile>& tiles,
                                                    const VectorPage& page,
                                                    const PaintShape& shape);

// A blended limb estimate (PaintShape::blend) painted opaque, for drivers without blend modes
// or that lay it out as a shape of its own (EstimatePaint::kOpaque): its mirror's field over its
// piece, as one two-stop gradient (no `options`) or as shape_field_tiles with `options`, each
// colour blended (apply_estimate_blend), then shifted so that its mean over the piece
// (tiles_mean_over_shape) is the estimate's measured mean, `shape.colour`: drawn at the build's
// size each piece is one pixel of that mean, as the raster drivers paint it, where the fit and
// the field's bending within the piece (a highlight) had moved it off, and the target clamped
// to [0, 1]. A piece at most a device unit across (within 0.02) gets, as flat tiles, one tile
// of that mean with no fit. Of the tiles, those that show less than 0.02 of a unit of the
// piece are left out (a piece a hundredth off the grid): a driver fills a piece left with one
// tile whole (pdf-haru's fill_opaque), and elsewhere that sliver is not painted.
std::vector<GradientTile> opaque_estimate_tiles(const forest::Forest& forest,
                                                const VectorPage& page, const PaintShape& shape,
                                                const TileOptions* options = nullptr);

// A painter's shape's fast cells, in shape_field_tiles' frame and with its mask.
std::vector<GradientTile> shape_fast_cells(const forest::Forest& forest, const VectorPage& page,
                                           const PaintShape& shape, double range);

// The colour a tile's gradient gives at device point (x, y) (pad beyond the ends).
forest::Colour tile_colour(const GradientTile& tile, double x, double y);

// `make(shape)` for a painter's plan's shapes, made on the worker threads a batch of shapes at a
// time as `at(i)` asks for them in increasing i: memory stays bounded, and what a driver writes
// from them in order does not depend on the thread count.
template <class T>
class ShapeBatches {
 public:
  static constexpr size_t kBatch = 2048;
  ShapeBatches(const std::vector<PaintShape>& shapes, int threads, std::function<T(const PaintShape&)> make)
      : shapes_(shapes), threads_(threads), make_(std::move(make)) {}
  const T& at(size_t i) {
    if (i < first_ || i >= first_ + batch_.size()) {
      first_ = i - i % kBatch;
      batch_.assign(std::min(kBatch, shapes_.size() - first_), T{});
      parallel_for(batch_.size(), threads_, [&](size_t k) { batch_[k] = make_(shapes_[first_ + k]); });
    }
    return batch_[i - first_];
  }

 private:
  const std::vector<PaintShape>& shapes_;
  int threads_;
  std::function<T(const PaintShape&)> make_;
  size_t first_ = 0;
  std::vector<T> batch_;
};

}  // namespace catoptric::drivers
