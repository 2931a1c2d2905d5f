#include "common/field_tiles.hpp"

#include "forest/shading_field.hpp"
#include "raster/coverage_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace catoptric::drivers {

namespace {

using forest::Colour;
using Field = std::function<Colour(double, double)>;

constexpr int kFitGrid = 7;            // samples per side the stops are fitted to
constexpr int kTestGrid = 10;          // test points per side (between the fit samples)
constexpr double kDenseTestSize = 24;  // tiles up to this size are tested at every unit cell

struct Sample {
  double x, y;
  double c[3];
  double weight = 1;  // how much its error counts
};

std::vector<Sample> samples(const Field& field, double x0, double y0, double x1, double y1, int n,
                            double inset) {
  std::vector<Sample> out;
  // One sample a side is the centre (a tile of one device unit: n - 1 = 0 made it 0 / 0, and the
  // NaN reached an integer conversion; forest_fuzz, regress-one-unit-tile-*.cpf).
  auto at = [&](int k) { return n > 1 ? inset + (1 - 2 * inset) * k / (n - 1) : 0.5; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = x0 + (x1 - x0) * at(i);
      const double y = y0 + (y1 - y0) * at(j);
      const Colour c = field(x, y);
      out.push_back({x, y, {c.r, c.g, c.b}, 1});
    }
  return out;
}

// The image direction along which the colour changes most: the colours' principal axis (power
// iteration on their covariance), then the least-squares gradient of the colours projected on it.
forest::Point main_direction(const std::vector<Sample>& s) {
  double mean[3] = {0, 0, 0}, mx = 0, my = 0;
  for (const Sample& p : s)
    for (int k = 0; k < 3; ++k) mean[k] += p.c[k] / double(s.size());
  for (const Sample& p : s) mx += p.x / double(s.size()), my += p.y / double(s.size());
  double cov[3][3] = {};
  for (const Sample& p : s)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) cov[a][b] += (p.c[a] - mean[a]) * (p.c[b] - mean[b]);
  double v[3] = {0.577, 0.577, 0.577};
  for (int it = 0; it < 30; ++it) {
    double w[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) w[a] += cov[a][b] * v[b];
    const double n = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!(n > 1e-300)) break;
    for (int a = 0; a < 3; ++a) v[a] = w[a] / n;
  }
  double sxx = 0, sxy = 0, syy = 0, sxq = 0, syq = 0;
  for (const Sample& p : s) {
    const double q =
        (p.c[0] - mean[0]) * v[0] + (p.c[1] - mean[1]) * v[1] + (p.c[2] - mean[2]) * v[2];
    const double dx = p.x - mx, dy = p.y - my;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy, sxq += dx * q, syq += dy * q;
  }
  const double det = sxx * syy - sxy * sxy;
  double gx = det != 0 ? (syy * sxq - sxy * syq) / det : 1,
         gy = det != 0 ? (sxx * syq - sxy * sxq) / det : 0;
  const double n = std::hypot(gx, gy);
  if (!(n > 1e-300)) return {1, 0};
  return {gx / n, gy / n};
}

double offset_of(const GradientTile& t, double x, double y) {
  const double dx = t.to.x - t.from.x, dy = t.to.y - t.from.y, l2 = dx * dx + dy * dy;
  if (!(l2 > 0)) return 0;
  return std::clamp(((x - t.from.x) * dx + (y - t.from.y) * dy) / l2, 0.0, 1.0);
}

// Stops at equal offsets, their colours fitted to the samples by least squares on the hat
// functions of the offsets (what a renderer interpolates).
bool fit_stops(GradientTile& t, const std::vector<Sample>& s, int count) {
  std::vector<double> ata(size_t(count * count), 0.0), atb(size_t(count * 3), 0.0);
  for (const Sample& p : s) {
    const double u = offset_of(t, p.x, p.y) * (count - 1);
    const int k = std::min(int(u), count - 2);
    const double w1 = u - k, w0 = 1 - w1;
    const int idx[2] = {k, k + 1};
    const double w[2] = {w0, w1};
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) ata[size_t(idx[a] * count + idx[b])] += w[a] * w[b];
      for (int c = 0; c < 3; ++c) atb[size_t(idx[a] * 3 + c)] += w[a] * p.c[c];
    }
  }
  for (int k = 0; k < count; ++k) ata[size_t(k * count + k)] += 1e-9;  // stops no sample reaches
  // Gaussian elimination (the matrix is tridiagonal, small and positive definite).
  for (int i = 0; i < count; ++i) {
    const double piv = ata[size_t(i * count + i)];
    if (!(std::abs(piv) > 1e-300)) return false;
    for (int r = i + 1; r < count; ++r) {
      const double f = ata[size_t(r * count + i)] / piv;
      if (f == 0) continue;
      for (int c = i; c < count; ++c) ata[size_t(r * count + c)] -= f * ata[size_t(i * count + c)];
      for (int c = 0; c < 3; ++c) atb[size_t(r * 3 + c)] -= f * atb[size_t(i * 3 + c)];
    }
  }
  std::vector<double> x(size_t(count * 3));
  for (int i = count; i-- > 0;)
    for (int c = 0; c < 3; ++c) {
      double v = atb[size_t(i * 3 + c)];
      for (int k = i + 1; k < count; ++k) v -= ata[size_t(i * count + k)] * x[size_t(k * 3 + c)];
      x[size_t(i * 3 + c)] = v / ata[size_t(i * count + i)];
    }
  t.stops.clear();
  for (int k = 0; k < count; ++k)
    t.stops.push_back(
        {double(k) / (count - 1), {x[size_t(k * 3)], x[size_t(k * 3 + 1)], x[size_t(k * 3 + 2)]}});
  return true;
}

double worst_error(const GradientTile& t, const std::vector<Sample>& test) {
  double worst = 0;
  for (const Sample& p : test) {
    const Colour c = tile_colour(t, p.x, p.y);
    // A boundary cell's error shows in proportion to its coverage, and counts half.
    const double w = p.weight < 1 ? 0.5 * p.weight : 1;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, w * std::abs(channel(c, k) - p.c[k]));
  }
  return worst;
}

void fit(const Field& field, const TileMask& mask, double x0, double y0, double size,
         const TileOptions& o, std::vector<GradientTile>& out) {
  const double x1 = x0 + size, y1 = y0 + size;
  if (!mask.touches(x0, y0, x1, y1)) return;
  const std::vector<Sample> fitted = samples(field, x0, y0, x1, y1, kFitGrid, 0);
  // Test points weighted by the shape's coverage of their cell: in a boundary cell the error
  // shows mixed with what lies outside, in proportion.
  // Every unit cell's centre in small tiles; in large ones a grid and the cells the boundary
  // crosses (where a limb's field bends most).
  std::vector<Sample> test;
  if (size <= kDenseTestSize) {
    test = samples(field, x0, y0, x1, y1, int(size), 0.5 / size);
  } else {
    test = samples(field, x0, y0, x1, y1, kTestGrid, 0.5 / kTestGrid);
    // Only the cells of the mask's box can be partly covered (a large tile over a small shape
    // is mostly outside it). Tiles lie on the whole-unit grid, as the mask does.
    const double ys = std::max(y0, double(mask.y0)), ye = std::min(y1, double(mask.y0 + mask.h));
    const double xs = std::max(x0, double(mask.x0)), xe = std::min(x1, double(mask.x0 + mask.w));
    for (double y = ys + 0.5; y < ye; y += 1)
      for (double x = xs + 0.5; x < xe; x += 1) {
        const double c = mask.at(x, y);
        if (c <= 0 || c >= 1) continue;
        const Colour f = field(x, y);
        test.push_back({x, y, {f.r, f.g, f.b}, 1});
      }
  }
  for (Sample& p : test) p.weight = mask.at(p.x, p.y);
  GradientTile t{x0, y0, x1, y1, {}, {}, {}};
  const forest::Point u = main_direction(fitted);
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2,
               half = (std::abs(u.x) + std::abs(u.y)) * size / 2;
  t.from = {cx - half * u.x, cy - half * u.y}, t.to = {cx + half * u.x, cy + half * u.y};
  GradientTile best = t;
  double best_error = HUGE_VAL;
  if (o.max_stops < 2) {  // flat: the midrange of the colours the tile must show
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (const std::vector<Sample>* v : {&fitted, static_cast<const std::vector<Sample>*>(&test)})
      for (const Sample& p : *v)
        if (p.weight > 0)
          for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p.c[k]), hi[k] = std::max(hi[k], p.c[k]);
    const Colour c = lo[0] <= hi[0] ? Colour{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2}
                                    : field(cx, cy);
    best.stops = {{0, c}, {1, c}};
    best_error = worst_error(best, test);
  }
  for (int n = 2; n <= o.max_stops; ++n) {
    if (!fit_stops(t, fitted, n)) break;
    const double e = worst_error(t, test);
    if (e < best_error) best = t, best_error = e;
    if (e <= o.tolerance) break;
  }
  if (best_error <= o.tolerance || size <= o.min_size) {
    out.push_back(best);
    return;
  }
  const double half_size =
      std::round(size / 2) > 0 && std::round(size / 2) < size ? std::round(size / 2) : size / 2;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      // A square of an odd size splits into the four squares of the larger half, overlapping.
      const double sx = i == 0 ? x0 : x1 - half_size, sy = j == 0 ? y0 : y1 - half_size;
      fit(field, mask, sx, sy, half_size, o, out);
    }
}

}  // namespace

Colour tile_colour(const GradientTile& t, double x, double y) {
  const double u = offset_of(t, x, y);
  for (size_t k = 0; k + 1 < t.stops.size(); ++k) {
    const GradientStop &a = t.stops[k], &b = t.stops[k + 1];
    if (u > b.offset && k + 2 < t.stops.size()) continue;
    const double w =
        b.offset > a.offset ? std::clamp((u - a.offset) / (b.offset - a.offset), 0.0, 1.0) : 0;
    return {a.colour.r + w * (b.colour.r - a.colour.r), a.colour.g + w * (b.colour.g - a.colour.g),
            a.colour.b + w * (b.colour.b - a.colour.b)};
  }
  return t.stops.empty() ? Colour{} : t.stops.front().colour;
}

double TileMask::at(double x, double y) const {
  const int i = int(std::floor(x)) - x0, j = int(std::floor(y)) - y0;
  if (i < 0 || j < 0 || i >= w || j >= h) return 0;
  return coverage[size_t(j) * size_t(w) + size_t(i)];
}

bool TileMask::touches(double bx0, double by0, double bx1, double by1) const {
  const int i0 = std::max(0, int(std::floor(bx0)) - x0), i1 = std::min(w, int(std::ceil(bx1)) - x0);
  const int j0 = std::max(0, int(std::floor(by0)) - y0), j1 = std::min(h, int(std::ceil(by1)) - y0);
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i)
      if (coverage[size_t(j) * size_t(w) + size_t(i)] > 0) return true;
  return false;
}

namespace {

// A painter's shape's field in the tiles' frame (y down) and its coverage of each device unit.
struct ShapeField {
  TileMask mask;
  Field field;
  bool empty = true;
};

// The page in the tiles' frame: y down.
VectorPage tile_frame(const VectorPage& page) {
  VectorPage down = page;
  if (!page.y_down) down.y_down = true, down.origin_y = page.page_h - page.origin_y;
  return down;
}

}  // namespace

TileFrameBox tile_frame_box(const VectorPage& page, const PaintShape& shape) {
  const VectorPage down = tile_frame(page);
  TileFrameBox box;
  for (const auto& loop : shape.loops)
    for (const forest::Bezier& b : loop)
      for (const forest::Point& p : b.p) {
        const forest::Point d = down.map(p);
        box.x0 = std::min(box.x0, d.x), box.x1 = std::max(box.x1, d.x);
        box.y0 = std::min(box.y0, d.y), box.y1 = std::max(box.y1, d.y);
      }
  return box;
}

namespace {

ShapeField shape_field(const forest::Forest& f, const VectorPage& page, const PaintShape& shape) {
  const VectorPage down = tile_frame(page);
  const auto [x0, y0, x1, y1] = tile_frame_box(page, shape);
  ShapeField out;
  if (!(x1 > x0) || !(y1 > y0)) return out;
  out.empty = false;
  // The shape's coverage of each device unit over its box (the exact rasteriser).
  TileMask& mask = out.mask;
  mask.x0 = int(std::floor(x0)) - 1, mask.y0 = int(std::floor(y0)) - 1;
  mask.w = int(std::ceil(x1)) + 1 - mask.x0, mask.h = int(std::ceil(y1)) + 1 - mask.y0;
  raster::BandRaster band(mask.w, mask.h);
  band.begin(0, mask.h);
  std::vector<forest::Loop> loops;
  for (const auto& l : shape.loops) loops.push_back({l, {}});
  band.add_region(loops, {down.scale, down.origin_x - mask.x0, down.origin_y - mask.y0, down.scale_y / down.scale}, {1, 1, 1});
  mask.coverage = band.coverage();
  // The field at a device point, clamped to what an 8-bit file can show.
  out.field = [&f, node = shape.node, down](double x, double y) {
    const Colour c =
        forest::shading_field(f, node, (x - down.origin_x) / down.scale, (down.origin_y - y) / down.scale_y);
    auto clamp01 = [](double v) { return v > 0 ? (v < 1 ? v : 1) : 0; };
    return Colour{clamp01(c.r), clamp01(c.g), clamp01(c.b)};
  };
  return out;
}

}  // namespace

std::vector<GradientTile> shape_field_tiles(const forest::Forest& f, const VectorPage& page, const PaintShape& shape,
                                            const TileOptions& o) {
  const ShapeField sf = shape_field(f, page, shape);
  if (sf.empty) return {};
  return gradient_tiles(sf.field, sf.mask, o);
}

std::optional<GradientTile> shape_field_tile(const forest::Forest& f, const VectorPage& page,
                                            const PaintShape& shape, int max_stops) {
  const ShapeField sf = shape_field(f, page, shape);
  if (sf.empty) return std::nullopt;
  // The mask's box is the shape's, grown by one unit each way: the square over it.
  const TileMask& m = sf.mask;
  const double size = std::max(m.w - 2, m.h - 2);
  TileOptions o;
  o.max_stops = max_stops, o.min_size = size, o.max_size = size;
  std::vector<GradientTile> out;
  fit(sf.field, m, m.x0 + 1, m.y0 + 1, size, o, out);
  if (out.empty()) return std::nullopt;
  return out.front();
}

namespace {

// The device units the shape covers, each with its centre, its coverage (the exact
// rasteriser's) and the tile a viewer shows there: the last one that holds its centre, since
// tiles are painted in order.
struct CoveredUnit {
  double x, y, weight;
  size_t tile;
};
std::vector<CoveredUnit> covered_units(const std::vector<GradientTile>& tiles,
                                       const VectorPage& page, const PaintShape& shape) {
  std::vector<CoveredUnit> out;
  forest::Forest none;  // the mask needs no field
  const ShapeField sf = shape_field(none, page, shape);
  if (sf.empty) return out;
  const TileMask& m = sf.mask;
  for (int j = 0; j < m.h; ++j)
    for (int i = 0; i < m.w; ++i) {
      const double c = m.coverage[size_t(j) * m.w + i];
      if (c <= 0) continue;
      const double x = m.x0 + i + 0.5, y = m.y0 + j + 0.5;
      for (size_t k = tiles.size(); k-- > 0;)
        if (x >= tiles[k].x0 && x <= tiles[k].x1 && y >= tiles[k].y0 && y <= tiles[k].y1) {
          out.push_back({x, y, c, k});
          break;
        }
    }
  return out;
}

}  // namespace

std::optional<Colour> tiles_mean_over_shape(const std::vector<GradientTile>& tiles,
                                            const VectorPage& page, const PaintShape& shape) {
  double sum[3] = {0, 0, 0}, weight = 0;
  for (const CoveredUnit& u : covered_units(tiles, page, shape)) {
    const Colour v = tile_colour(tiles[u.tile], u.x, u.y);
    sum[0] += u.weight * v.r, sum[1] += u.weight * v.g, sum[2] += u.weight * v.b,
        weight += u.weight;
  }
  if (!(weight > 0)) return std::nullopt;
  return Colour{sum[0] / weight, sum[1] / weight, sum[2] / weight};
}

constexpr double kSliverUnits = 0.02;

std::vector<GradientTile> opaque_estimate_tiles(const forest::Forest& f, const VectorPage& page,
                                                const PaintShape& shape,
                                                const TileOptions* options) {
  if (options) {
    // Flat tiles of a piece at most a device unit across (drawn at the build's size): one,
    // and its mean is the measured one, so the field need not be fitted at all.
    const auto [x0, y0, x1, y1] = tile_frame_box(page, shape);
    if (!(x1 >= x0)) return {};
    if (x1 - x0 <= 1 + kSliverUnits && y1 - y0 <= 1 + kSliverUnits) {
      const Colour c{std::clamp(shape.colour.r, 0.0, 1.0), std::clamp(shape.colour.g, 0.0, 1.0),
                     std::clamp(shape.colour.b, 0.0, 1.0)};
      GradientTile t{std::floor(x0), std::floor(y0), std::ceil(x1), std::ceil(y1), {}, {}, {}};
      t.from = {t.x0, t.y0}, t.to = {t.x1, t.y0};
      t.stops = {{0, c}, {1, c}};
      return {t};
    }
  }
  PaintShape under = shape;
  under.node = f.cell_owner(shape.node);
  std::vector<GradientTile> tiles;
  if (options) {
    tiles = shape_field_tiles(f, page, under, *options);
  } else if (std::optional<GradientTile> t = shape_field_tile(f, page, under)) {
    tiles.push_back(std::move(*t));
  }
  std::vector<CoveredUnit> units = covered_units(tiles, page, shape);
  if (options) {
    // Tiles that show only a sliver of the piece (its edges lie within a hundredth of a unit
    // of the grid where the page is drawn at the build's size) are left out: a piece left with
    // one tile is filled whole in its colour, and elsewhere the sliver is not painted.
    std::vector<double> shown(tiles.size(), 0.0);
    for (const CoveredUnit& u : units) shown[u.tile] += u.weight;
    const double most = shown.empty() ? 0 : *std::max_element(shown.begin(), shown.end());
    std::vector<size_t> index(tiles.size(), SIZE_MAX);  // old tile -> kept tile
    size_t kept = 0;
    for (size_t k = 0; k < tiles.size(); ++k)
      if (shown[k] >= kSliverUnits || shown[k] == most) {
        if (kept != k) tiles[kept] = std::move(tiles[k]);
        index[k] = kept++;
      }
    tiles.resize(kept);
    std::erase_if(units, [&](const CoveredUnit& u) { return index[u.tile] == SIZE_MAX; });
    for (CoveredUnit& u : units) u.tile = index[u.tile];
  }
  for (GradientTile& t : tiles)
    for (GradientStop& stop : t.stops)
      stop.colour = forest::apply_estimate_blend(shape.blend_fills, stop.colour);
  // Each channel's stops shifted by the one amount that gives the piece that mean, found by
  // bisection: the mean grows with the shift, and a stop that meets 0 or 1 stays there (all at
  // 0 for a shift of -1, at 1 for +1). The target is clamped as a file's colour is: a
  // highlight's estimate may measure over 1.
  double weight = 0;
  for (const CoveredUnit& u : units) weight += u.weight;
  if (!(weight > 0)) return tiles;
  const std::vector<GradientTile> fitted = tiles;
  for (int k = 0; k < 3; ++k) {
    // Channel k of every stop of `tiles`: the fitted one shifted by `by`, within [0, 1].
    auto shift = [&](double by) {
      for (size_t t = 0; t < tiles.size(); ++t)
        for (size_t n = 0; n < tiles[t].stops.size(); ++n) {
          Colour& c = tiles[t].stops[n].colour;
          (k == 0   ? c.r
           : k == 1 ? c.g
                    : c.b) = std::clamp(channel(fitted[t].stops[n].colour, k) + by, 0.0, 1.0);
        }
    };
    auto mean_at = [&](double by) {
      shift(by);
      double sum = 0;
      for (const CoveredUnit& u : units)
        sum += u.weight * channel(tile_colour(tiles[u.tile], u.x, u.y), k);
      return sum / weight;
    };
    const double target = std::clamp(channel(shape.colour, k), 0.0, 1.0);
    double lo = -1, hi = 1;
    for (int it = 0; it < 48 && hi - lo > 1e-12; ++it)
      (mean_at((lo + hi) / 2) < target ? lo : hi) = (lo + hi) / 2;
    shift((lo + hi) / 2);
  }
  return tiles;
}

std::vector<GradientTile> shape_fast_cells(const forest::Forest& f, const VectorPage& page, const PaintShape& shape,
                                           double range) {
  const ShapeField sf = shape_field(f, page, shape);
  if (sf.empty) return {};
  return fast_cells(sf.field, sf.mask, range);
}

std::vector<GradientTile> fast_cells(const Field& field, const TileMask& mask, double range) {
  TileOptions o;
  o.max_stops = 1, o.tolerance = range / 2, o.min_size = 1;
  std::vector<GradientTile> out;
  constexpr int kGrid = 7;  // per side, the cell's edges included
  for (GradientTile& t : gradient_tiles(field, mask, o)) {
    if (t.x1 - t.x0 > 1 || mask.at(t.x0 + 0.5, t.y0 + 0.5) < 1 - 1e-9) continue;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, sum[3] = {0, 0, 0};
    for (int j = 0; j < kGrid; ++j)
      for (int i = 0; i < kGrid; ++i) {
        const Colour c = field(t.x0 + double(i) / (kGrid - 1), t.y0 + double(j) / (kGrid - 1));
        const double w = (i == 0 || i == kGrid - 1 ? 0.5 : 1) * (j == 0 || j == kGrid - 1 ? 0.5 : 1);
        for (int k = 0; k < 3; ++k) {
          const double v = channel(c, k);
          lo[k] = std::min(lo[k], v), hi[k] = std::max(hi[k], v), sum[k] += w * v;
        }
      }
    if (!(hi[0] - lo[0] > range || hi[1] - lo[1] > range || hi[2] - lo[2] > range)) continue;
    const double n = (kGrid - 1) * (kGrid - 1);
    const Colour mean{sum[0] / n, sum[1] / n, sum[2] / n};
    t.from = {t.x0, t.y0}, t.to = {t.x1, t.y0};
    t.stops = {{0, mean}, {1, mean}};
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<GradientTile> gradient_tiles(const Field& field, const TileMask& mask,
                                         const TileOptions& o) {
  std::vector<GradientTile> out;
  for (double y = mask.y0; y < mask.y0 + mask.h; y += o.max_size)
    for (double x = mask.x0; x < mask.x0 + mask.w; x += o.max_size)
      fit(field, mask, x, y, o.max_size, o, out);
  return out;
}

}  // namespace catoptric::drivers
