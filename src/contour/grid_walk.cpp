#include "contour/grid_walk.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_map>

namespace catoptric {

namespace {

// The lattice with f's sign at each node it has looked at. Corners of cell (i, j) in
// counter-clockwise order: (i, j), (i+1, j), (i+1, j+1), (i, j+1); edge k runs from corner k
// to corner k+1.
class Lattice {
 public:
  Lattice(const std::function<double(Vec2)>& f, const GridWalkOptions& o) : f_(f), o_(o) {}

  Vec2 node(long i, long j) const { return o_.origin + o_.spacing * Vec2(double(i), double(j)); }
  double value(long i, long j) {
    const uint64_t k = (uint64_t(uint32_t(int32_t(i))) << 32) | uint32_t(int32_t(j));
    const auto it = values_.find(k);
    if (it != values_.end()) return it->second;
    return values_[k] = f_(node(i, j));
  }
  bool inside(long i, long j) { return value(i, j) < 0; }
  void corners(long i, long j, bool in[4]) {
    in[0] = inside(i, j), in[1] = inside(i + 1, j), in[2] = inside(i + 1, j + 1), in[3] = inside(i, j + 1);
  }
  static void corner(long i, long j, int k, long& ci, long& cj) {
    ci = i + (k == 1 || k == 2), cj = j + (k >= 2);
  }
  // The zero of f on edge k of cell (i, j), by bisection between its corners.
  Vec2 zero_on_edge(long i, long j, int k) {
    long ai, aj, bi, bj;
    corner(i, j, k, ai, aj);
    corner(i, j, (k + 1) % 4, bi, bj);
    Vec2 a = node(ai, aj), b = node(bi, bj);
    bool a_in = inside(ai, aj);
    for (int it = 0; it < 80 && length(b - a) > o_.point_tol; ++it) {
      const Vec2 m = 0.5 * (a + b);
      if ((f_(m) < 0) == a_in) a = m;
      else b = m;
    }
    return 0.5 * (a + b);
  }
  double centre(long i, long j) { return f_(o_.origin + o_.spacing * Vec2(i + 0.5, j + 0.5)); }

 private:
  const std::function<double(Vec2)>& f_;
  const GridWalkOptions& o_;
  std::unordered_map<uint64_t, double> values_;
};

// Follows the loop that enters cell (ci, cj) through its edge `entry` (inside to outside in
// counter-clockwise order).
bool follow(Lattice& lat, long ci, long cj, int entry, const GridWalkOptions& o, std::vector<Vec2>& loop,
            std::string& why) {
  loop.clear();
  const long i0 = ci, j0 = cj;
  const int e0 = entry;
  for (size_t steps = 0; steps < o.max_cells; ++steps) {
    bool in[4];
    lat.corners(ci, cj, in);
    // The exit: the edge from outside to inside; in a saddle cell (two of them) the value at
    // the cell's centre says whether the inside corners connect through it.
    int exit = -1, count = 0;
    for (int k = 0; k < 4; ++k)
      if (!in[k] && in[(k + 1) % 4]) exit = k, ++count;
    if (count == 2) exit = lat.centre(ci, cj) < 0 ? (entry + 1) % 4 : (entry + 3) % 4;
    if (exit < 0) {
      why = "the lattice walk lost the boundary";
      return false;
    }
    loop.push_back(lat.zero_on_edge(ci, cj, exit));
    static constexpr long kDi[4] = {0, 1, 0, -1}, kDj[4] = {-1, 0, 1, 0};
    ci += kDi[exit], cj += kDj[exit];
    entry = (exit + 2) % 4;
    if (ci == i0 && cj == j0 && entry == e0) return true;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "the lattice walk did not close within %zu cells", o.max_cells);
  why = buf;
  return false;
}

}  // namespace

bool grid_walk(const std::function<double(Vec2)>& f, Vec2 start, const GridWalkOptions& o,
               std::vector<Vec2>& loop, std::string& why) {
  loop.clear();
  Lattice lat(f, o);
  const long si = long(std::floor((start.x - o.origin.x) / o.spacing));
  const long sj = long(std::floor((start.y - o.origin.y) / o.spacing));
  // The start: an edge into a cell from inside to outside, in counter-clockwise order (the
  // boundary enters the cell there with the region on its left), in the cell of `start` or the
  // nearest of its neighbours that has one.
  long ci = 0, cj = 0;
  int entry = -1;
  for (int ring = 0; ring <= 1 && entry < 0; ++ring)
    for (long dj = -ring; dj <= ring && entry < 0; ++dj)
      for (long di = -ring; di <= ring && entry < 0; ++di) {
        if (std::max(std::labs(di), std::labs(dj)) != ring) continue;
        bool in[4];
        lat.corners(si + di, sj + dj, in);
        for (int k = 0; k < 4 && entry < 0; ++k)
          if (in[k] && !in[(k + 1) % 4]) ci = si + di, cj = sj + dj, entry = k;
      }
  if (entry < 0) {
    why = "no lattice cell by the start point has nodes on both sides (thinner than the spacing)";
    return false;
  }
  return follow(lat, ci, cj, entry, o, loop, why);
}

bool grid_walk_from_anchor(const std::function<double(Vec2)>& f, Vec2 anchor, Vec2 start,
                           const GridWalkOptions& options, std::vector<Vec2>& loop, std::string& why) {
  GridWalkOptions o = options;
  o.origin = anchor;
  Lattice lat(f, o);
  const Vec2 d = start - anchor;
  const bool anchor_in = lat.inside(0, 0);
  const long steps = std::max(16L, long(std::ceil(8 * length(d) / o.spacing)));
  // The lattice axis nearest the direction of the start first, then the other three.
  const int first = std::fabs(d.x) >= std::fabs(d.y) ? (d.x >= 0 ? 0 : 2) : (d.y >= 0 ? 1 : 3);
  for (int turn = 0; turn < 4; ++turn) {
    static constexpr long kSi[4] = {1, 0, -1, 0}, kSj[4] = {0, 1, 0, -1};
    const long si = kSi[(first + turn) % 4], sj = kSj[(first + turn) % 4];
    for (long n = 1; n <= steps && size_t(n) <= o.max_cells; ++n) {
      if (lat.inside(n * si, n * sj) == anchor_in) continue;
      // The edge between nodes a (inside) and b (outside): the cell that has it as an edge
      // from inside to outside in counter-clockwise order.
      long ai = (n - 1) * si, aj = (n - 1) * sj, bi = n * si, bj = n * sj;
      if (!anchor_in) std::swap(ai, bi), std::swap(aj, bj);
      long ci, cj;
      int entry;
      if (bi == ai + 1) ci = ai, cj = aj, entry = 0;
      else if (bi == ai - 1) ci = ai - 1, cj = aj - 1, entry = 2;
      else if (bj == aj + 1) ci = ai - 1, cj = aj, entry = 1;
      else ci = ai, cj = aj - 1, entry = 3;
      return follow(lat, ci, cj, entry, o, loop, why);
    }
  }
  why = "no change of sign on the four lattice lines from the sample";
  return false;
}

}  // namespace catoptric
