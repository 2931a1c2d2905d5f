#include "hpgl/plot_strokes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "raster/flatten.hpp"

namespace catoptric::drivers {

namespace {

using forest::Bezier;
using forest::Point;

double dist(Point a, Point b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

double dist_to_segment(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return dist(p, {a.x + t * dx, a.y + t * dy});
}

// Drawn segments in a uniform grid, for "is this point already inked?". A segment is entered
// in every cell that holds a point within `pad` of it (found by walking it in steps of at most
// one cell), not in every cell of its box: a long diagonal would fill the square of its length.
// Only the part of a segment on the page (widened by `pad`) is entered, so a hostile forest's
// segment far off the page costs nothing; points off the page are then never "already inked",
// and the plotter clips what is drawn there.
class SegmentIndex {
 public:
  SegmentIndex(double cell, const VectorPage& page) : cell_(cell), page_(page) {}

  void add(Point a, Point b, double pad) {
    const size_t id = segs_.size();
    segs_.push_back({a, b});
    double t0 = 0, t1 = 1;
    if (!clip(a, b, pad, t0, t1)) return;
    const Point d{b.x - a.x, b.y - a.y};
    const double len = std::hypot(d.x, d.y) * (t1 - t0);
    const int steps = std::max(1, int(std::ceil(len / cell_)));
    const double reach = pad + 0.5 * len / steps;  // every point within pad of the piece is
                                                   // within this of a sample
    for (int k = 0; k <= steps; ++k) {
      const double t = t0 + (t1 - t0) * k / steps;
      const Point p{a.x + t * d.x, a.y + t * d.y};
      for (long y = key(p.y - reach); y <= key(p.y + reach); ++y)
        for (long x = key(p.x - reach); x <= key(p.x + reach); ++x) {
          std::vector<size_t>& ids = cells_[pack(x, y)];
          if (ids.empty() || ids.back() != id) ids.push_back(id);
        }
    }
  }

  bool near(Point p, double eps) const {
    const auto it = cells_.find(pack(key(p.x), key(p.y)));
    if (it == cells_.end()) return false;
    for (size_t id : it->second)
      if (dist_to_segment(p, segs_[id].first, segs_[id].second) <= eps) return true;
    return false;
  }

 private:
  // The parameters [t0, t1] of a -> b inside the page widened by pad (Liang-Barsky); false if
  // none.
  bool clip(Point a, Point b, double pad, double& t0, double& t1) const {
    const double lo[2] = {-pad, -pad}, hi[2] = {page_.page_w + pad, page_.page_h + pad};
    const double p0[2] = {a.x, a.y}, dp[2] = {b.x - a.x, b.y - a.y};
    for (int i = 0; i < 2; ++i) {
      if (dp[i] == 0) {
        if (p0[i] < lo[i] || p0[i] > hi[i]) return false;
        continue;
      }
      double u0 = (lo[i] - p0[i]) / dp[i], u1 = (hi[i] - p0[i]) / dp[i];
      if (u0 > u1) std::swap(u0, u1);
      t0 = std::max(t0, u0), t1 = std::min(t1, u1);
      if (t0 > t1) return false;
    }
    return true;
  }
  long key(double v) const { return long(std::floor(v / cell_)); }
  static uint64_t pack(long x, long y) { return (uint64_t(uint32_t(x)) << 32) | uint32_t(y); }
  double cell_;
  const VectorPage& page_;
  std::vector<std::pair<Point, Point>> segs_;
  std::unordered_map<uint64_t, std::vector<size_t>> cells_;
};

// Collects the strokes of one loop: runs of consecutive undrawn pieces.
class LoopWalker {
 public:
  LoopWalker(const StrokeOptions& o, const SegmentIndex& index, std::vector<Stroke>& out, int pen,
             std::vector<std::pair<Point, Point>>& drawn)
      : o_(o), index_(index), out_(out), pen_(pen), drawn_(drawn) {}

  void cubic(const Bezier& b) {
    std::vector<Point> pts = {b.p[0]};
    raster::flatten_cubic(b, o_.flatness, pts);
    const int n = int(pts.size()) - 1;
    auto covered = [&](Point a, Point c) {
      const Point m{(a.x + c.x) / 2, (a.y + c.y) / 2};
      return index_.near(a, o_.merge_distance) && index_.near(m, o_.merge_distance) &&
             index_.near(c, o_.merge_distance);
    };
    if (o_.keep_curves) {
      bool all = true;
      for (int i = 0; i < n && all; ++i) all = covered(pts[i], pts[i + 1]);
      if (all) return end_run();
      for (int i = 0; i < n; ++i) drawn_.push_back({pts[i], pts[i + 1]});
      extend(pts, &b);
      return;
    }
    for (int i = 0; i < n; ++i) {
      if (covered(pts[i], pts[i + 1])) {
        end_run();
        continue;
      }
      drawn_.push_back({pts[i], pts[i + 1]});
      extend({pts[i], pts[i + 1]}, nullptr);
    }
  }

  void end_run() { open_ = false; }

 private:
  void extend(const std::vector<Point>& pts, const Bezier* curve) {
    if (!open_) {
      out_.push_back({pen_, {pts.front()}, {}});
      open_ = true;
    }
    Stroke& s = out_.back();
    s.points.insert(s.points.end(), pts.begin() + 1, pts.end());
    if (curve) s.curves.push_back(*curve);
  }
  const StrokeOptions& o_;
  const SegmentIndex& index_;
  std::vector<Stroke>& out_;
  int pen_;
  std::vector<std::pair<Point, Point>>& drawn_;  // this patch's pieces, indexed after it
  bool open_ = false;
};

}  // namespace

void Stroke::reverse() {
  std::reverse(points.begin(), points.end());
  std::reverse(curves.begin(), curves.end());
  for (Bezier& b : curves) std::swap(b.p[0], b.p[3]), std::swap(b.p[1], b.p[2]);
}

std::vector<Stroke> boundary_strokes(const forest::Forest& f, const VectorPage& page,
                                     const StrokeOptions& o) {
  // A limb estimate is a piece of its mirror's cell (forest-format.md): it takes its mirror's
  // pen, and the chains between the two (or between two estimates of one mirror) are no edge
  // of the picture.
  std::vector<std::vector<uint32_t>> users(f.chains.size());
  for (const forest::Patch& p : f.subdivision)
    for (const forest::Loop& loop : p.boundary)
      for (const forest::ChainRef& r : loop.chains)
        if (r.chain < users.size()) users[r.chain].push_back(f.cell_owner(p.node));
  auto inside_one_cell = [&](uint32_t chain) {
    return chain < users.size() && users[chain].size() == 2 && users[chain][0] == users[chain][1];
  };
  std::vector<size_t> order(f.subdivision.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto level = [&](size_t i) { return f.nodes.at(f.cell_owner(f.subdivision[i].node)).level; };
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return level(a) > level(b); });
  SegmentIndex index(std::max(16.0, 8 * o.merge_distance), page);
  std::vector<Stroke> out;
  for (size_t i : order) {
    const int pen = 1 + int(level(i) % uint32_t(std::max(o.pens, 1)));
    // A patch's own pieces join the index only after the patch: its consecutive short pieces
    // must not hide each other (a patch never borders itself).
    std::vector<std::pair<Point, Point>> drawn;
    for (const forest::Loop& loop : f.subdivision[i].boundary) {
      LoopWalker walker(o, index, out, pen, drawn);
      const size_t first = out.size();
      // Segments run chain by chain when the loop says which (each whole chain, in order).
      size_t chain_index = 0, left_in_chain = 0;
      bool skip = false;
      for (const Bezier& b : loop.segments) {
        while (left_in_chain == 0 && chain_index < loop.chains.size()) {
          const forest::ChainRef& r = loop.chains[chain_index++];
          left_in_chain = r.chain < f.chains.size() ? f.chains[r.chain].size() : 0;
          skip = inside_one_cell(r.chain);
        }
        if (left_in_chain > 0) --left_in_chain;
        if (skip) {
          walker.end_run();
          continue;
        }
        Bezier d;
        for (int k = 0; k < 4; ++k) d.p[k] = page.map(b.p[k]);
        walker.cubic(d);
      }
      // A loop drawn in several runs: join the last run to the first where they meet.
      if (out.size() - first >= 2) {
        Stroke& head = out[first];
        Stroke& tail = out.back();
        if (dist(tail.points.back(), head.points.front()) == 0 && head.pen == tail.pen) {
          tail.points.insert(tail.points.end(), head.points.begin() + 1, head.points.end());
          tail.curves.insert(tail.curves.end(), head.curves.begin(), head.curves.end());
          out.erase(out.begin() + long(first));
        }
      }
    }
    for (const auto& [a, b] : drawn) index.add(a, b, o.merge_distance);
  }
  return out;
}

double pen_up_travel(const std::vector<Stroke>& strokes, Point home) {
  double travel = 0;
  Point at = home;
  for (const Stroke& s : strokes) {
    travel += dist(at, s.points.front());
    at = s.points.back();
  }
  return travel + dist(at, home);
}

}  // namespace catoptric::drivers
