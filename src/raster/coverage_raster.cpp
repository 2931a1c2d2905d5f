#include "raster/coverage_raster.hpp"

#include <algorithm>
#include <cmath>

#include "forest/estimate_blend.hpp"
#include "forest/mesh_tree.hpp"
#include "forest/shading_field.hpp"
#include "raster/flatten.hpp"

namespace catoptric::raster {

using forest::Point;

CoverageAccumulator::CoverageAccumulator(int width, int rows)
    : width_(width),
      rows_(rows),
      acc_(size_t(width + 2) * rows, 0.0),
      lo_(rows, width + 2),
      hi_(rows, -1),
      row_lo_(rows),
      row_hi_(-1) {}

void CoverageAccumulator::touch(int row, int c0, int c1) {
  lo_[row] = std::min(lo_[row], c0);
  hi_[row] = std::max(hi_[row], c1);
  row_lo_ = std::min(row_lo_, row), row_hi_ = std::max(row_hi_, row);
}

// Distributes a line piece inside one row (x from xa at its top to xb at its bottom, both in
// [0, width], signed height d) over the cells it crosses: each cell gets the area of its part
// right of the line minus what the next cell's prefix sum inherits (font-rs's scheme).
void CoverageAccumulator::row_cells(int row, double xa, double xb, double d) {
  double* a = &acc_[size_t(row) * (width_ + 2)];
  const double x0 = std::min(xa, xb), x1 = std::max(xa, xb);
  const int x0i = int(std::floor(x0)), x1i = int(std::ceil(x1));
  if (x1i <= x0i + 1) {
    const double xmf = 0.5 * (xa + xb) - x0i;
    a[x0i] += d - d * xmf;
    a[x0i + 1] += d * xmf;
    touch(row, x0i, x0i + 1);
    return;
  }
  const double s = 1 / (x1 - x0), x0f = x0 - x0i, x1f = x1 - x1i + 1;
  const double a0 = 0.5 * s * (1 - x0f) * (1 - x0f), am = 0.5 * s * x1f * x1f;
  a[x0i] += d * a0;
  if (x1i == x0i + 2) {
    a[x0i + 1] += d * (1 - a0 - am);
  } else {
    const double a1 = s * (1.5 - x0f);
    a[x0i + 1] += d * (a1 - a0);
    for (int xi = x0i + 2; xi < x1i - 1; ++xi) a[xi] += d * s;
    const double a2 = a1 + (x1i - x0i - 3) * s;
    a[x1i - 1] += d * (1 - a2 - am);
  }
  a[x1i] += d * am;
  touch(row, x0i, x1i);
}

namespace {

// The clipped piece, x already inside [0, width]: walks the rows it crosses.
template <class RowCells>
void rows_of(Point a, Point b, int rows, RowCells&& cells) {
  double dir = 1;
  if (a.y > b.y) std::swap(a, b), dir = -1;
  const double ys = std::max(a.y, 0.0), ye = std::min(b.y, double(rows));
  if (!(ys < ye)) return;
  const double dxdy = (b.x - a.x) / (b.y - a.y);
  const double x_lo = std::min(a.x, b.x), x_hi = std::max(a.x, b.x);
  auto x_at = [&](double y) {  // clamped: a near-horizontal line may overflow dxdy
    if (y == b.y) return b.x;
    if (y == a.y) return a.x;
    const double x = a.x + (y - a.y) * dxdy;
    return x < x_lo ? x_lo : x > x_hi ? x_hi : x != x ? x_lo : x;
  };
  double x = x_at(ys);
  for (int r = int(std::floor(ys)); r < rows && r < ye; ++r) {
    const double yb = std::min(ye, double(r + 1)), ya = std::max(ys, double(r));
    const double xn = x_at(yb);
    cells(r, x, xn, (yb - ya) * dir);
    x = xn;
  }
}

}  // namespace

void CoverageAccumulator::line(Point a, Point b) {
  if (!(a.y != b.y) || !std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) ||
      !std::isfinite(b.y))
    return;
  if ((a.y <= 0 && b.y <= 0) || (a.y >= rows_ && b.y >= rows_)) return;
  const double w = width_;
  // Split where the line crosses x = 0 and x = width; outside pieces run along the sides.
  double ts[4] = {0, 0, 0, 1};
  int n = 1;
  if (a.x != b.x)
    for (double xc : {0.0, w}) {
      const double t = (xc - a.x) / (b.x - a.x);
      if (t > 0 && t < 1) ts[n++] = t;
    }
  if (n == 3 && ts[2] < ts[1]) std::swap(ts[1], ts[2]);  // at most two crossings, in order
  ts[n] = 1;
  auto cells = [&](int r, double xa, double xb, double d) { row_cells(r, xa, xb, d); };
  for (int k = 0; k < n; ++k) {
    auto at = [&](double t) -> Point {
      if (t == 0) return a;
      if (t == 1) return b;
      return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    };
    Point p = at(ts[k]), q = at(ts[k + 1]);
    const double mid = 0.5 * (p.x + q.x);
    const double side = mid < 0 ? 0 : mid > w ? w : -1;
    if (side >= 0) p.x = q.x = side;
    p.x = std::clamp(p.x, 0.0, w), q.x = std::clamp(q.x, 0.0, w);
    rows_of(p, q, rows_, cells);
  }
}

void CoverageAccumulator::polygon(const std::vector<Point>& pts) {
  for (size_t k = 0; k + 1 < pts.size(); ++k) line(pts[k], pts[k + 1]);
}

BandRaster::BandRaster(int width, int max_rows)
    : width_(width),
      acc_(width, max_rows),
      rgb_(size_t(width) * max_rows * 3),
      cov_(size_t(width) * max_rows) {}

void BandRaster::begin(int first_row, int rows) {
  first_row_ = first_row;
  rows_ = std::min(rows, acc_.rows());
  if (!clean_) {
    std::fill(rgb_.begin(), rgb_.end(), 0.0);
    std::fill(cov_.begin(), cov_.end(), 0.0);
  }
  clean_ = false;
}

namespace {

forest::Bezier mapped(const forest::Bezier& b, const DeviceMap& map, double row0) {
  forest::Bezier out;
  for (int k = 0; k < 4; ++k) {
    out.p[k] = map.apply(b.p[k]);
    out.p[k].y -= row0;
  }
  return out;
}

bool outside_rows(const forest::Bezier& b, int rows) {
  const double lo = std::min({b.p[0].y, b.p[1].y, b.p[2].y, b.p[3].y});
  const double hi = std::max({b.p[0].y, b.p[1].y, b.p[2].y, b.p[3].y});
  return hi <= 0 || lo >= rows;
}

}  // namespace

// Lines of all loops go into one accumulation, so holes cancel (nonzero rule).
void BandRaster::add_loops(const std::vector<forest::Loop>& loops, const DeviceMap& map, SampleRows* inside) {
  for (const forest::Loop& loop : loops) {
    if (loop.segments.empty()) continue;
    for (const forest::Bezier& seg : loop.segments) {
      const forest::Bezier b = mapped(seg, map, first_row_);
      if (outside_rows(b, rows_)) continue;  // contributes nothing to these rows
      pts_.clear();
      pts_.push_back(b.p[0]);
      flatten_cubic(b, kFlattenTolerancePx, pts_);
      acc_.polygon(pts_);
      if (inside) inside->add_polyline(pts_);
    }
    // Close a loop whose ends differ by rounding.
    const Point a = loop.segments.back().p[3], b = loop.segments.front().p[0];
    if (a.x != b.x || a.y != b.y) {
      Point pa = map.apply(a), pb = map.apply(b);
      pa.y -= first_row_, pb.y -= first_row_;
      acc_.line(pa, pb);
      if (inside) inside->add_line(pa, pb);
    }
  }
}

forest::Colour BandRaster::field_mean(uint32_t node, const DeviceMap& map, int row, int col) {
  inside_.pieces(row, col, pieces_);
  return pixel_mean(pieces_, row, col, [&](double x, double y) {  // band-local device point
    const forest::Point q = map.to_plane({x, y + first_row_});
    return forest::shading_field(*exact_, node, q.x, q.y);
  });
}

template <class ColourAt>
void BandRaster::deposit(ColourAt&& colour_at) {
  std::vector<double>& cov = into_field_ ? field_cov_ : cov_;
  std::vector<double>& rgb = into_field_ ? field_rgb_ : rgb_;
  acc_.sweep([&](int r, int c, double k) {
    const size_t i = size_t(r) * width_ + c;
    const forest::Colour col = colour_at(r, c);
    if (into_field_ && cov[i] == 0) field_touched_.push_back(i);
    cov[i] += k;
    rgb[3 * i] += k * col.r, rgb[3 * i + 1] += k * col.g, rgb[3 * i + 2] += k * col.b;
  });
}

void BandRaster::add_region(const std::vector<forest::Loop>& loops, const DeviceMap& map,
                            forest::Colour colour) {
  add_loops(loops, map);
  deposit([&](int, int) { return colour; });
}

namespace {

// The trapezoid as a closed loop: bottom, right side, top reversed, left side.
forest::Loop trapezoid_loop(const forest::Trapezoid& t) {
  forest::Loop l;
  auto line = [](Point a, Point b) {
    return forest::Bezier{{a,
                           {a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3},
                           {a.x + 2 * (b.x - a.x) / 3, a.y + 2 * (b.y - a.y) / 3},
                           b}};
  };
  if (t.bottom.empty() || t.top.empty()) return l;
  l.segments = t.bottom;
  l.segments.push_back(line(t.bottom.back().p[3], t.top.back().p[3]));
  for (auto it = t.top.rbegin(); it != t.top.rend(); ++it)
    l.segments.push_back({{it->p[3], it->p[2], it->p[1], it->p[0]}});
  l.segments.push_back(line(t.top.front().p[0], t.bottom.front().p[0]));
  return l;
}

using Net = Point[4][4];  // [u index][v index]

// The bicubic Bezier patch equal to the Coons patch (PDF reference, shading type 6 -> 7).
void coons_to_tensor(const forest::CoonsPatch& cp, Net& P) {
  for (int k = 0; k < 4; ++k) {
    P[k][0] = cp.edges[0].p[k];
    P[3][k] = cp.edges[1].p[k];
    P[3 - k][3] = cp.edges[2].p[k];
    P[0][3 - k] = cp.edges[3].p[k];
  }
  auto comb = [](std::initializer_list<std::pair<double, Point>> terms) {
    Point r{0, 0};
    for (auto& [w, p] : terms) r.x += w * p.x / 9, r.y += w * p.y / 9;
    return r;
  };
  P[1][1] = comb({{-4, P[0][0]},
                  {6, P[0][1]},
                  {6, P[1][0]},
                  {-2, P[0][3]},
                  {-2, P[3][0]},
                  {3, P[3][1]},
                  {3, P[1][3]},
                  {-1, P[3][3]}});
  P[1][2] = comb({{-4, P[0][3]},
                  {6, P[0][2]},
                  {6, P[1][3]},
                  {-2, P[0][0]},
                  {-2, P[3][3]},
                  {3, P[3][2]},
                  {3, P[1][0]},
                  {-1, P[3][0]}});
  P[2][1] = comb({{-4, P[3][0]},
                  {6, P[3][1]},
                  {6, P[2][0]},
                  {-2, P[3][3]},
                  {-2, P[0][0]},
                  {3, P[0][1]},
                  {3, P[2][3]},
                  {-1, P[0][3]}});
  P[2][2] = comb({{-4, P[3][3]},
                  {6, P[3][2]},
                  {6, P[2][3]},
                  {-2, P[3][0]},
                  {-2, P[0][3]},
                  {3, P[0][2]},
                  {3, P[2][0]},
                  {-1, P[0][0]}});
}

// Largest distance (max norm) of the net's points from the bilinear patch of its corners at
// the same parameters: the surface lies within it of that bilinear patch, whose edges are the
// straight sides a piece is drawn with.
double bilinear_deviation(const Net& P) {
  double worst = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double s = i / 3.0, t = j / 3.0;
      const double w00 = (1 - s) * (1 - t), w10 = s * (1 - t), w11 = s * t, w01 = (1 - s) * t;
      const double qx = w00 * P[0][0].x + w10 * P[3][0].x + w11 * P[3][3].x + w01 * P[0][3].x;
      const double qy = w00 * P[0][0].y + w10 * P[3][0].y + w11 * P[3][3].y + w01 * P[0][3].y;
      worst = std::max({worst, std::abs(P[i][j].x - qx), std::abs(P[i][j].y - qy)});
    }
  return worst;
}

// Centroid of the part of a quad (any simple quadrilateral) inside pixel [col, col+1] x
// [row, row+1]: Sutherland-Hodgman against the pixel's four sides, then the polygon centroid.
// A part of no area (the quad only touches the pixel) gives the pixel centre clamped to the
// quad's box.
Point centroid_in_pixel(const Point quad[4], int col, int row) {
  Point a[12], b[12];
  int n = 4;
  std::copy(quad, quad + 4, a);
  const double lim[4] = {double(col), double(col + 1), double(row), double(row + 1)};
  for (int side = 0; side < 4 && n > 0; ++side) {
    const bool is_x = side < 2, keep_above = side % 2 == 0;
    auto inside = [&](Point p) {
      const double v = is_x ? p.x : p.y;
      return keep_above ? v >= lim[side] : v <= lim[side];
    };
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Point p = a[i], q = a[(i + 1) % n];
      const bool pin = inside(p), qin = inside(q);
      if (pin) b[m++] = p;
      if (pin != qin) {
        const double pv = is_x ? p.x : p.y, qv = is_x ? q.x : q.y;
        const double t = (lim[side] - pv) / (qv - pv);
        b[m++] = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
      }
    }
    n = m;
    std::copy(b, b + m, a);
  }
  double area = 0, cx = 0, cy = 0;
  for (int i = 0; i < n; ++i) {
    const Point p = a[i], q = a[(i + 1) % n];
    const double w = p.x * q.y - q.x * p.y;
    area += w, cx += (p.x + q.x) * w, cy += (p.y + q.y) * w;
  }
  if (std::abs(area) > 1e-12) return {cx / (3 * area), cy / (3 * area)};
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (int i = 0; i < 4; ++i)
    x0 = std::min(x0, quad[i].x), x1 = std::max(x1, quad[i].x), y0 = std::min(y0, quad[i].y),
    y1 = std::max(y1, quad[i].y);
  return {std::clamp(col + 0.5, x0, x1), std::clamp(row + 0.5, y0, y1)};
}

void split4(const Point in[4], Point lo[4], Point hi[4]) {
  auto mid = [](Point a, Point b) { return Point{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}; };
  const Point a = mid(in[0], in[1]), b = mid(in[1], in[2]), c = mid(in[2], in[3]);
  const Point d = mid(a, b), e = mid(b, c), f = mid(d, e);
  lo[0] = in[0], lo[1] = a, lo[2] = d, lo[3] = f;
  hi[0] = f, hi[1] = e, hi[2] = c, hi[3] = in[3];
}

}  // namespace

void BandRaster::add_mesh(const forest::CoonsPatch& cp, const DeviceMap& map, uint32_t node) {
  Net root;
  forest::CoonsPatch dev = cp;
  for (auto& e : dev.edges) e = mapped(e, map, first_row_);
  coons_to_tensor(dev, root);
  const forest::Colour* c = cp.corners;
  auto colour_at = [&](double u, double v) {
    const double w0 = (1 - u) * (1 - v), w1 = u * (1 - v), w2 = u * v, w3 = (1 - u) * v;
    return forest::Colour{w0 * c[0].r + w1 * c[1].r + w2 * c[2].r + w3 * c[3].r,
                          w0 * c[0].g + w1 * c[1].g + w2 * c[2].g + w3 * c[3].g,
                          w0 * c[0].b + w1 * c[1].b + w2 * c[2].b + w3 * c[3].b};
  };
  struct Item {
    Net P;
    double u0, u1, v0, v1;
    int depth;
  };
  std::vector<Item> stack;
  stack.push_back({});
  std::copy(&root[0][0], &root[0][0] + 16, &stack.back().P[0][0]);
  stack.back().u0 = 0, stack.back().u1 = 1, stack.back().v0 = 0, stack.back().v1 = 1;
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const Point p = it.P[i][j];
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
        y1 = std::max(y1, p.y);
      }
    if (!(y1 > 0 && y0 < rows_ && x1 > 0 && x0 < width_)) continue;  // culled (also NaN)
    if ((x1 - x0 <= kMeshLeafPx && y1 - y0 <= kMeshLeafPx) || it.depth >= 30 ||
        bilinear_deviation(it.P) <= kMeshFlatPx) {
      const Point q00 = it.P[0][0], q10 = it.P[3][0], q11 = it.P[3][3], q01 = it.P[0][3];
      acc_.line(q00, q10);
      acc_.line(q10, q11);
      acc_.line(q11, q01);
      acc_.line(q01, q00);
      // Each pixel gets the field at the centroid of its part of the piece (the midpoint rule
      // over pieces of at most half a pixel: the pixel's area mean to second order, where the
      // pixel centre alone misses highlights and limbs). For the mesh's colour the centroid's
      // parameters come from inverting the piece's bilinear map (Newton, clamped to the piece).
      const Point e{q10.x - q00.x, q10.y - q00.y}, f{q01.x - q00.x, q01.y - q00.y};
      const Point g{q00.x - q10.x + q11.x - q01.x, q00.y - q10.y + q11.y - q01.y};
      const Point quad[4] = {q00, q10, q11, q01};
      deposit([&](int r, int col) {
        const Point m = centroid_in_pixel(quad, col, r);
        if (exact_) {  // the field at that point, back on the image plane (rows from first_row_)
          const forest::Point q = map.to_plane({m.x, m.y + first_row_});
          return forest::shading_field(*exact_, node, q.x, q.y);
        }
        const double px = m.x - q00.x, py = m.y - q00.y;
        double s = 0.5, t = 0.5;
        for (int k = 0; k < 4; ++k) {
          const double fx = e.x * s + f.x * t + g.x * s * t - px,
                       fy = e.y * s + f.y * t + g.y * s * t - py;
          const double a = e.x + g.x * t, b = f.x + g.x * s, c2 = e.y + g.y * t, d = f.y + g.y * s;
          const double det = a * d - b * c2;
          if (!(std::abs(det) > 1e-300)) break;
          s = std::clamp(s - (d * fx - b * fy) / det, 0.0, 1.0);
          t = std::clamp(t - (a * fy - c2 * fx) / det, 0.0, 1.0);
        }
        return colour_at(it.u0 + s * (it.u1 - it.u0), it.v0 + t * (it.v1 - it.v0));
      });
      continue;
    }
    // Split both directions: four children.
    Item a = it, b = it;
    for (int j = 0; j < 4; ++j) {
      Point col[4] = {it.P[0][j], it.P[1][j], it.P[2][j], it.P[3][j]}, lo[4], hi[4];
      split4(col, lo, hi);
      for (int i = 0; i < 4; ++i) a.P[i][j] = lo[i], b.P[i][j] = hi[i];
    }
    const double um = 0.5 * (it.u0 + it.u1), vm = 0.5 * (it.v0 + it.v1);
    a.u1 = um, b.u0 = um;
    for (Item* h : {&a, &b}) {
      Item lo = *h, hi = *h;
      for (int i = 0; i < 4; ++i) split4(h->P[i], lo.P[i], hi.P[i]);
      lo.v1 = vm, hi.v0 = vm;
      lo.depth = hi.depth = it.depth + 1;
      stack.push_back(lo);
      stack.push_back(hi);
    }
  }
}

void BandRaster::add_outline(const forest::Patch& patch, const DeviceMap& map, SampleRows* inside) {
  if (!patch.boundary.empty()) return add_loops(patch.boundary, map, inside);
  std::vector<forest::Loop> loops;
  for (const forest::Trapezoid& t : patch.trapezoids) loops.push_back(trapezoid_loop(t));
  add_loops(loops, map, inside);
}

void BandRaster::add_blended_estimate(const forest::Patch& patch, const DeviceMap& map) {
  const uint32_t mirror = exact_->cell_owner(patch.node);
  const forest::EstimateBlend blend =
      forest::estimate_blend(patch.colour.constant, exact_->nodes[patch.node].own);
  inside_.begin(rows_);
  add_outline(patch, map, &inside_);
  inside_.finish();
  // The field beneath clamped as a viewer's colours are, then the estimate's fills.
  deposit([&](int r, int c) {
    const forest::Colour f = field_mean(mirror, map, r, c);
    return forest::apply_estimate_blend(
        blend, {std::clamp(f.r, 0.0, 1.0), std::clamp(f.g, 0.0, 1.0), std::clamp(f.b, 0.0, 1.0)});
  });
}

void BandRaster::add_patch(const forest::Patch& patch, const DeviceMap& map) {
  if (exact_ && blend_estimates_ && patch.colour.is_constant() && exact_->is_estimate(patch.node)) {
    add_blended_estimate(patch, map);
    return;
  }
  if (!patch.colour.is_constant() && exact_ && !patch.boundary.empty()) {
    // The boundary's coverage, and the exact field's mean over each pixel's part inside.
    inside_.begin(rows_);
    add_loops(patch.boundary, map, &inside_);
    inside_.finish();
    deposit([&](int r, int c) { return field_mean(patch.node, map, r, c); });
    return;
  }
  if (!patch.colour.is_constant() && patch.boundary.empty()) {
    for (const forest::CoonsPatch& cp : forest::patch_mesh(patch, mesh_scratch_)) add_mesh(cp, map, patch.node);
    return;
  }
  if (!patch.colour.is_constant()) {
    // The mesh's pieces give each pixel its colour (their coverage-weighted mean), the
    // boundary its coverage: pieces split to straight-sided quads leave slivers uncovered
    // along curved edges and where a Coons patch folds (up to 6% of a pixel inside 3AL1's
    // cells), and the region's own loops cover it exactly, as for a flat patch.
    if (field_cov_.empty()) {  // only such patches need these (kept zero between patches)
      field_cov_.assign(cov_.size(), 0.0);
      field_rgb_.assign(rgb_.size(), 0.0);
    }
    into_field_ = true;
    for (const forest::CoonsPatch& cp : forest::patch_mesh(patch, mesh_scratch_)) add_mesh(cp, map, patch.node);
    into_field_ = false;
    add_loops(patch.boundary, map);
    deposit([&](int r, int c) {
      const size_t i = size_t(r) * width_ + c;
      const double k = field_cov_[i];
      if (k > 0) return forest::Colour{field_rgb_[3 * i] / k, field_rgb_[3 * i + 1] / k, field_rgb_[3 * i + 2] / k};
      if (!exact_) return forest::mean_colour(patch.colour);  // no piece reaches this pixel
      const forest::Point q = map.to_plane({c + 0.5, r + 0.5 + first_row_});
      return forest::shading_field(*exact_, patch.node, q.x, q.y);
    });
    for (size_t i : field_touched_) field_cov_[i] = 0, field_rgb_[3 * i] = field_rgb_[3 * i + 1] = field_rgb_[3 * i + 2] = 0;
    field_touched_.clear();
    return;
  }
  add_outline(patch, map);
  const forest::Colour col = patch.colour.constant;
  deposit([&](int, int) { return col; });
}

namespace {

// background * (1 - cov) + the colour sums, per pixel.
void resolve_pixels(forest::Colour bg, size_t n, const double* cov, const double* sums,
                    double* out) {
  for (size_t i = 0; i < n; ++i) {
    const double rest = cov[i] < 1 ? 1 - cov[i] : 0;
    out[3 * i] = bg.r * rest + sums[3 * i];
    out[3 * i + 1] = bg.g * rest + sums[3 * i + 1];
    out[3 * i + 2] = bg.b * rest + sums[3 * i + 2];
  }
}

}  // namespace

void BandRaster::resolve(forest::Colour bg, std::vector<double>& rgb) const {
  const size_t n = size_t(width_) * rows_;
  rgb.resize(3 * n);
  resolve_pixels(bg, n, cov_.data(), rgb_.data(), rgb.data());
}

void BandRaster::take(forest::Colour bg, std::vector<double>& rgb) {
  resolve(bg, rgb);
  // Cleared while the band is still in cache. A short last band may have been drawn into
  // below its rows (the accumulator clips to the full band): only a full band is known clean.
  const size_t n = size_t(width_) * rows_;
  std::fill_n(cov_.begin(), n, 0.0);
  std::fill_n(rgb_.begin(), 3 * n, 0.0);
  clean_ = rows_ == acc_.rows();
}

void band_y_range(const DeviceMap& map, int first_row, int rows, double& y_lo, double& y_hi) {
  y_hi = map.to_plane({0, first_row - 1.0}).y;
  y_lo = map.to_plane({0, first_row + rows + 1.0}).y;
}

}  // namespace catoptric::raster
