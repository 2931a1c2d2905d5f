#include "hpgl/stroke_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <utility>

namespace catoptric::drivers {

namespace {

using forest::Point;

double dist(Point a, Point b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// One endpoint of a stroke: which stroke, and whether it is the stroke's end (drawn reversed).
struct End {
  Point p;
  uint32_t stroke;
  bool flip;
};

// The better of two endpoints at distances da and db: the nearer, then the earlier stroke, then
// its start. This is the order the brute-force scan's strict comparisons give.
bool better(double da, const End& a, double db, const End& b) {
  if (da != db) return da < db;
  if (a.stroke != b.stroke) return a.stroke < b.stroke;
  return !a.flip && b.flip;
}

// The endpoints of the strokes not yet drawn, bucketed in square cells of about two endpoints
// each. Drawn strokes are dropped from a cell when it is next scanned.
class EndGrid {
 public:
  // The endpoints of strokes[begin, end) not yet done.
  void build(const std::vector<Stroke>& strokes, size_t begin, size_t end,
             const std::vector<char>& done) {
    double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
    size_t ends = 0;
    for (size_t j = begin; j < end; ++j) {
      if (done[j]) continue;
      for (const Point& p : {strokes[j].points.front(), strokes[j].points.back()}) {
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
        y1 = std::max(y1, p.y);
      }
      ends += 2;
    }
    live_ = ends / 2;
    cells_.clear();
    if (ends == 0) return;
    const double w = std::max(x1 - x0, 1e-9), h = std::max(y1 - y0, 1e-9);
    // About two endpoints a cell, and at most 2^22 cells.
    const double cells = std::min<double>(double(ends) / 2, double(1 << 22));
    side_ = std::max(std::sqrt(w * h / cells), std::max(w, h) / double(1 << 11));
    x0_ = x0, y0_ = y0;
    nx_ = std::max(1, int(std::floor(w / side_)) + 1);
    ny_ = std::max(1, int(std::floor(h / side_)) + 1);
    cells_.assign(size_t(nx_) * size_t(ny_), {});
    for (size_t j = begin; j < end; ++j) {
      if (done[j]) continue;
      add({strokes[j].points.front(), uint32_t(j), false});
      add({strokes[j].points.back(), uint32_t(j), true});
    }
  }

  size_t live() const { return live_; }
  void used_one() { --live_; }

  // The best endpoint left, by `better`, from `at`. Cells are scanned in square rings about the
  // cell of `at` until no cell beyond the rings can hold a nearer endpoint.
  End nearest(Point at, const std::vector<char>& done) {
    const auto [ci, cj] = cell_of(at);
    End best{{0, 0}, std::numeric_limits<uint32_t>::max(), true};
    double best_d = HUGE_VAL;
    for (int k = 0;; ++k) {
      const int i0 = ci - k, i1 = ci + k, j0 = cj - k, j1 = cj + k;
      for (int j = std::max(j0, 0); j <= std::min(j1, ny_ - 1); ++j)
        for (int i = std::max(i0, 0); i <= std::min(i1, nx_ - 1); ++i) {
          if (i != i0 && i != i1 && j != j0 && j != j1) continue;  // inside: scanned already
          scan(cells_[size_t(j) * size_t(nx_) + size_t(i)], at, done, best, best_d);
        }
      // The nearest a point beyond the rings can be: the distance to the nearest side of the
      // rings' square that has cells beyond it. A point exactly that far may come first by its
      // index, so go on until the best is nearer than that (with room for rounding).
      double beyond = HUGE_VAL;
      if (i0 > 0) beyond = std::min(beyond, at.x - (x0_ + double(i0) * side_));
      if (i1 < nx_ - 1) beyond = std::min(beyond, x0_ + double(i1 + 1) * side_ - at.x);
      if (j0 > 0) beyond = std::min(beyond, at.y - (y0_ + double(j0) * side_));
      if (j1 < ny_ - 1) beyond = std::min(beyond, y0_ + double(j1 + 1) * side_ - at.y);
      if (beyond == HUGE_VAL || best_d < beyond * (1 - 1e-12)) return best;
    }
  }

 private:
  // The cell holding p, or the nearest one where p lies beyond the grid.
  std::pair<int, int> cell_of(Point p) const {
    return {std::clamp(int(std::floor((p.x - x0_) / side_)), 0, nx_ - 1),
            std::clamp(int(std::floor((p.y - y0_) / side_)), 0, ny_ - 1)};
  }
  void add(const End& e) {
    const auto [i, j] = cell_of(e.p);
    cells_[size_t(j) * size_t(nx_) + size_t(i)].push_back(e);
  }
  static void scan(std::vector<End>& cell, Point at, const std::vector<char>& done, End& best,
                   double& best_d) {
    for (size_t m = 0; m < cell.size();) {
      if (done[cell[m].stroke]) {  // drawn: dropped (the order within a cell does not matter)
        cell[m] = cell.back();
        cell.pop_back();
        continue;
      }
      const double d = dist(at, cell[m].p);
      if (better(d, cell[m], best_d, best)) best = cell[m], best_d = d;
      ++m;
    }
  }

  std::vector<std::vector<End>> cells_;
  double x0_ = 0, y0_ = 0, side_ = 1;
  int nx_ = 1, ny_ = 1;
  size_t live_ = 0;
};

void sort_by_pen(std::vector<Stroke>& strokes) {
  std::stable_sort(strokes.begin(), strokes.end(),
                   [](const Stroke& a, const Stroke& b) { return a.pen < b.pen; });
}

// The next stroke to draw from a point, and whether to draw it reversed.
using Pick = std::function<std::pair<size_t, bool>(Point at, const std::vector<char>& done)>;

// Strokes grouped by pen, and within each group [begin, end) drawn in the order `group(begin,
// end)`'s pick gives from where the pen is.
void order_by_pen(std::vector<Stroke>& strokes, Point home,
                  const std::function<Pick(size_t, size_t)>& group) {
  sort_by_pen(strokes);
  std::vector<Stroke> ordered;
  ordered.reserve(strokes.size());
  std::vector<char> done(strokes.size(), 0);
  Point at = home;
  for (size_t begin = 0; begin < strokes.size();) {
    size_t end = begin;
    while (end < strokes.size() && strokes[end].pen == strokes[begin].pen) ++end;
    const Pick pick = group(begin, end);
    for (size_t count = begin; count < end; ++count) {
      const auto [j, flip] = pick(at, done);
      done[j] = 1;
      if (flip) strokes[j].reverse();
      at = strokes[j].points.back();
      ordered.push_back(std::move(strokes[j]));
    }
    begin = end;
  }
  strokes = std::move(ordered);
}

}  // namespace

void order_strokes(std::vector<Stroke>& strokes, Point home) {
  order_by_pen(strokes, home, [&](size_t begin, size_t end) -> Pick {
    auto grid = std::make_shared<EndGrid>();
    auto built_with = std::make_shared<size_t>(0);
    return [&strokes, begin, end, grid, built_with](Point at, const std::vector<char>& done) {
      // Built at the group's first stroke, and again coarser when three quarters of its strokes
      // are drawn, so that the rings do not cross ever more empty cells as they are used up.
      if (*built_with == 0 || grid->live() * 4 < *built_with)
        grid->build(strokes, begin, end, done), *built_with = grid->live();
      const End e = grid->nearest(at, done);
      grid->used_one();
      return std::make_pair(size_t(e.stroke), e.flip);
    };
  });
}

void order_strokes_brute_force(std::vector<Stroke>& strokes, Point home) {
  order_by_pen(strokes, home, [&](size_t begin, size_t end) -> Pick {
    return [&strokes, begin, end](Point at, const std::vector<char>& done) {
      size_t best = end;
      bool flip = false;
      double best_d = std::numeric_limits<double>::infinity();
      for (size_t j = begin; j < end; ++j) {
        if (done[j]) continue;
        const double d0 = dist(at, strokes[j].points.front()),
                     d1 = dist(at, strokes[j].points.back());
        if (d0 < best_d) best_d = d0, best = j, flip = false;
        if (d1 < best_d) best_d = d1, best = j, flip = true;
        if (best_d == 0) break;
      }
      return std::make_pair(best, flip);
    };
  });
}

}  // namespace catoptric::drivers
