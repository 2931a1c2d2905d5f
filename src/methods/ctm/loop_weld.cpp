#include "methods/ctm/loop_weld.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "core/parallel_for.hpp"

namespace catoptric {
namespace {

struct Key {
  int64_t x, y;
  bool operator==(const Key& o) const { return x == o.x && y == o.y; }
};
struct KeyHash {
  size_t operator()(const Key& k) const {
    uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull ^ (uint64_t(k.y) + 0x632BE59BD9B4E019ull);
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
    return size_t(h ^ (h >> 31));
  }
};

bool less_xy(const Vec2& a, const Vec2& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// The distinct points of all loops, and buckets of `side` over them.
struct PointIndex {
  double side;
  std::vector<Vec2> points;
  std::unordered_map<Key, std::vector<uint32_t>, KeyHash> buckets;
  Key key(const Vec2& p) const {
    return {int64_t(std::floor(p.x / side)), int64_t(std::floor(p.y / side))};
  }
  PointIndex(const std::vector<Polygon*>& loops, double s) : side(s) {
    for (const Polygon* l : loops) points.insert(points.end(), l->begin(), l->end());
    std::sort(points.begin(), points.end(), less_xy);
    points.erase(std::unique(points.begin(), points.end()), points.end());
    for (uint32_t i = 0; i < points.size(); ++i) buckets[key(points[i])].push_back(i);
  }
  template <class F>
  void near_box(double x0, double y0, double x1, double y1, const F& visit) const {
    const Key a = key({x0, y0}), b = key({x1, y1});
    for (int64_t j = a.y; j <= b.y; ++j)
      for (int64_t i = a.x; i <= b.x; ++i) {
        auto it = buckets.find({i, j});
        if (it != buckets.end())
          for (uint32_t k : it->second) visit(k);
      }
  }
};

// Drops the exact spikes a weld or an insertion can leave (u v u becomes u: a loop that runs
// out to v and back along the same edge), and repeated points; the shared chains walk a loop
// along the graph's edges and cannot follow it back at a vertex of two edges. False, and `l`
// unchanged, where nothing of the loop would be left (a sliver thinner than eps, collapsed).
bool remove_spikes(Polygon& l) {
  Polygon out;
  out.reserve(l.size());
  for (const Vec2& p : l) {
    if (!out.empty() && out.back() == p) continue;
    if (out.size() >= 2 && out[out.size() - 2] == p) {
      out.pop_back();
      continue;
    }
    out.push_back(p);
  }
  // The same across the loop's start.
  for (bool changed = true; changed && out.size() >= 3;) {
    changed = false;
    if (out.back() == out.front())
      out.pop_back(), changed = true;
    else if (out[out.size() - 2] == out.front())
      out.pop_back(), changed = true;
    else if (out.back() == out[1])
      out.erase(out.begin()), changed = true;
  }
  if (out.size() < 3) return false;
  l = std::move(out);
  return true;
}

}  // namespace

WeldStats weld_loops(const std::vector<Polygon*>& loops, double eps, double bucket, int threads) {
  WeldStats st;
  if (!(eps > 0)) return st;
  // One index for both steps: its buckets (about an edge long) hold the few points a weld's
  // box of 2 eps meets in one look-up.
  const PointIndex idx(loops, std::max(bucket, 4 * eps));
  // 1. Weld: points within eps of each other become the cluster's least.
  std::vector<uint32_t> rep(idx.points.size());
  std::iota(rep.begin(), rep.end(), 0u);
  auto find = [&](uint32_t x) {
    while (rep[x] != x) x = rep[x] = rep[rep[x]];
    return x;
  };
  for (uint32_t i = 0; i < idx.points.size(); ++i) {
    const Vec2 p = idx.points[i];
    idx.near_box(p.x - eps, p.y - eps, p.x + eps, p.y + eps, [&](uint32_t j) {
      const Vec2 q = idx.points[j];
      if (j <= i || std::abs(q.x - p.x) > eps || std::abs(q.y - p.y) > eps) return;
      const uint32_t a = find(i), b = find(j);
      if (a != b) rep[std::max(a, b)] = std::min(a, b);  // sorted: the least point wins
    });
  }
  // A cluster chained wider than eps keeps its far points where they are, so that nothing
  // moves by more than eps (in each coordinate).
  std::vector<uint32_t> root(rep.size());
  for (uint32_t i = 0; i < rep.size(); ++i) root[i] = find(i);
  for (uint32_t i = 0; i < rep.size(); ++i) {
    const Vec2 p = idx.points[i], q = idx.points[root[i]];
    rep[i] = std::abs(p.x - q.x) <= eps && std::abs(p.y - q.y) <= eps ? root[i] : i;
    st.welded += rep[i] != i;
  }
  if (st.welded > 0)
    parallel_for(loops.size(), threads, [&](size_t k) {
      Polygon& l = *loops[k];
      Polygon out;
      out.reserve(l.size());
      for (const Vec2& p : l) {
        const auto at = std::lower_bound(idx.points.begin(), idx.points.end(), p, less_xy);
        const Vec2 q = idx.points[rep[size_t(at - idx.points.begin())]];
        if (out.empty() || out.back() != q) out.push_back(q);
      }
      if (remove_spikes(out)) l = std::move(out);
    });
  // 2. T-junctions: a point within eps of another loop's edge, strictly inside it, goes into it
  // (the welded points: each cluster's least).
  std::vector<size_t> inserted(loops.size(), 0);
  parallel_for(loops.size(), threads, [&](size_t k) {
    Polygon& l = *loops[k];
    const size_t n = l.size();
    Polygon out;
    std::vector<std::pair<double, Vec2>> on;
    for (size_t e = 0; e < n; ++e) {
      const Vec2 a = l[e], b = l[(e + 1) % n];
      out.push_back(a);
      const Vec2 d = b - a;
      const double len2 = dot(d, d);
      if (!(len2 > 0)) continue;
      on.clear();
      idx.near_box(std::min(a.x, b.x) - eps, std::min(a.y, b.y) - eps, std::max(a.x, b.x) + eps,
                   std::max(a.y, b.y) + eps, [&](uint32_t j) {
                     const Vec2 p = idx.points[j];
                     if (rep[j] != j || p == a || p == b) return;
                     const double t = dot(p - a, d) / len2;
                     if (!(t > 0 && t < 1)) return;
                     const Vec2 foot = a + t * d, off = p - foot;
                     if (dot(off, off) > eps * eps) return;
                     const Vec2 pa = p - a, pb = p - b;
                     if (dot(pa, pa) <= eps * eps || dot(pb, pb) <= eps * eps) return;
                     on.push_back({t, p});
                   });
      std::sort(on.begin(), on.end(), [](const auto& u, const auto& v) {
        return u.first < v.first || (u.first == v.first && less_xy(u.second, v.second));
      });
      for (const auto& [t, p] : on) out.push_back(p);
      inserted[k] += on.size();
    }
    if (out.size() != n && remove_spikes(out)) l = std::move(out);
  });
  for (size_t c : inserted) st.inserted += c;
  return st;
}

}  // namespace catoptric
