#include "ctm/trapezoid_decompose.hpp"

#include <algorithm>
#include <map>

#include "ctm/forest_values.hpp"

namespace catoptric {
namespace {

struct Chain {
  std::vector<Vec2> pts;  // strictly increasing x
  double xa() const { return pts.front().x; }
  double xb() const { return pts.back().x; }
  // Height at x inside [xa, xb] (linear interpolation on the segment holding x).
  double y_at(double x) const { return polyline_y_at(pts, x); }
  // The piece over [x0, x1], with interpolated ends.
  std::vector<Vec2> piece(double x0, double x1) const {
    std::vector<Vec2> out{{x0, y_at(x0)}};
    for (const Vec2& p : pts)
      if (p.x > x0 && p.x < x1) out.push_back(p);
    out.push_back({x1, y_at(x1)});
    return out;
  }
};

// Splits a loop into maximal runs of edges going strictly right or strictly left; vertical
// edges separate runs. Leftward runs are reversed, so every chain runs left to right.
void split_monotone(const Polygon& loop, std::vector<Chain>& chains) {
  const size_t n = loop.size();
  if (n < 3) return;
  auto dir = [&](size_t i) {
    const double dx = loop[(i + 1) % n].x - loop[i].x;
    return dx > 0 ? 1 : dx < 0 ? -1 : 0;
  };
  // Start at an edge whose direction differs from its predecessor's, so no run wraps around.
  size_t start = n;
  for (size_t i = 0; i < n; ++i)
    if (dir(i) != dir((i + n - 1) % n)) {
      start = i;
      break;
    }
  if (start == n) return;  // all edges vertical or all one way: not a region
  size_t i = start;
  for (size_t done = 0; done < n;) {
    const int d = dir(i);
    std::vector<Vec2> run{loop[i]};
    while (done < n && dir(i) == d) {
      run.push_back(loop[(i + 1) % n]);
      i = (i + 1) % n;
      ++done;
    }
    if (d == 0) continue;
    if (d < 0) std::reverse(run.begin(), run.end());
    chains.push_back({std::move(run)});
  }
}

}  // namespace

bool trapezoid_decompose(const std::vector<Polygon>& loops, std::vector<PolyTrapezoid>& out) {
  std::vector<Chain> chains;
  for (const Polygon& l : loops) split_monotone(l, chains);
  std::vector<double> xs;
  for (const Chain& c : chains) {
    xs.push_back(c.xa());
    xs.push_back(c.xb());
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  // Chains sorted by start, for an active list.
  std::vector<int> by_start(chains.size());
  for (size_t i = 0; i < by_start.size(); ++i) by_start[i] = int(i);
  std::sort(by_start.begin(), by_start.end(), [&](int a, int b) { return chains[a].xa() < chains[b].xa(); });
  std::map<std::pair<int, int>, double> open, next_open;  // (bottom, top) -> x0
  bool ok = true;
  size_t enter = 0;
  std::vector<int> active;
  auto close = [&](const std::pair<int, int>& key, double x0, double x1) {
    const Chain& b = chains[key.first];
    const Chain& t = chains[key.second];
    out.push_back({x0, x1, b.piece(x0, x1), t.piece(x0, x1)});
  };
  for (size_t k = 0; k + 1 < xs.size(); ++k) {
    const double x0 = xs[k], x1 = xs[k + 1], xm = 0.5 * (x0 + x1);
    while (enter < by_start.size() && chains[by_start[enter]].xa() <= x0) active.push_back(by_start[enter++]);
    active.erase(std::remove_if(active.begin(), active.end(), [&](int c) { return chains[c].xb() <= x0; }),
                 active.end());
    std::vector<std::pair<double, int>> order;
    for (int c : active)
      if (chains[c].xa() <= x0 && chains[c].xb() >= x1) order.push_back({chains[c].y_at(xm), c});
    std::sort(order.begin(), order.end());
    if (order.size() % 2) ok = false;
    next_open.clear();
    for (size_t i = 0; i + 1 < order.size(); i += 2) {
      const std::pair<int, int> key{order[i].second, order[i + 1].second};
      auto it = open.find(key);
      next_open[key] = it != open.end() ? it->second : x0;
      if (it != open.end()) open.erase(it);
    }
    for (const auto& [key, start] : open) close(key, start, x0);
    open.swap(next_open);
  }
  if (!xs.empty())
    for (const auto& [key, start] : open) close(key, start, xs.back());
  return ok;
}

double trapezoids_area(const std::vector<PolyTrapezoid>& traps) {
  auto under = [](const std::vector<Vec2>& c) {
    double a = 0;
    for (size_t i = 0; i + 1 < c.size(); ++i) a += (c[i + 1].x - c[i].x) * (c[i].y + c[i + 1].y) / 2;
    return a;
  };
  double a = 0;
  for (const PolyTrapezoid& t : traps) a += under(t.top) - under(t.bottom);
  return a;
}

}  // namespace catoptric
