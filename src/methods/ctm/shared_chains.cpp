#include "methods/ctm/shared_chains.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/bezier_fit.hpp"
#include "core/polyline_nearest.hpp"
#include "core/parallel_for.hpp"
#include "methods/ctm/forest_values.hpp"

namespace catoptric {
namespace {

forest::Bezier to_bezier(const Cubic& c) {
  return {{to_point(c.p[0]), to_point(c.p[1]), to_point(c.p[2]), to_point(c.p[3])}};
}

// Signed curvature of the circle through a, b, c (positive turning left); 0 if degenerate.
double circle_curvature(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 u = b - a, v = c - b;
  const double den = length(u) * length(v) * length(c - a);
  return den > 0 ? 2 * (u.x * v.y - u.y * v.x) / den : 0.0;
}

}  // namespace

SharedChains::SharedChains(const Grid& grid, double fit_tol, double chord_sagitta, bool keep_area)
    : grid_(grid), fit_tol_(fit_tol), chord_sagitta_(chord_sagitta), keep_area_(keep_area) {}

// Vertices are keyed by their exact fixed-point coordinates (loops() returns grid points),
// mixed so that the low bits the table takes depend on every bit of both (splitmix64's finish).
static uint64_t position_key(const Grid& g, const Vec2& p) {
  const uint64_t x = uint64_t(g.to_fixed(p.x)), y = uint64_t(g.to_fixed(p.y));
  uint64_t k = x * 0x9E3779B97F4A7C15ull ^ (y + 0x632BE59BD9B4E019ull + (x << 6) + (x >> 2));
  k = (k ^ (k >> 30)) * 0xBF58476D1CE4E5B9ull;
  k = (k ^ (k >> 27)) * 0x94D049BB133111EBull;
  return k ^ (k >> 31);
}

// An open-addressing table of vertex ids (linear probing, at most half full): a forest's loops
// register each vertex three or four times, and a node-based map spent most of the conversion's
// serial time on them (kaleidoscope: 115 000 lookups, 20 ms).
// Growing the table and the vertex arrays as vertices come costs copies and fresh pages (dear
// on some machines: docs/cli.md); a forest's registrations bound its vertices.
void SharedChains::reserve(size_t registrations) {
  size_t size = 1024;
  while (size < 2 * registrations) size *= 2;
  if (size > slots_.size()) rehash(size);
  pos_.reserve(registrations / 2), hash_.reserve(registrations / 2), nbr_.reserve(registrations / 2);
}

void SharedChains::rehash(size_t size) {
  std::vector<int> grown(size, -1);
  const size_t mask = size - 1;
  for (size_t id = 0; id < pos_.size(); ++id) {
    size_t k = hash_[id] & mask;
    while (grown[k] >= 0) k = (k + 1) & mask;
    grown[k] = int(id);
  }
  slots_ = std::move(grown);
}

int SharedChains::vertex(const Vec2& p, uint64_t h) {
  if (2 * (pos_.size() + 1) > slots_.size()) rehash(std::max<size_t>(1024, 2 * slots_.size()));
  const size_t mask = slots_.size() - 1;
  for (size_t k = h & mask;; k = (k + 1) & mask) {
    const int id = slots_[k];
    if (id < 0) {
      slots_[k] = int(pos_.size());
      pos_.push_back(p);
      hash_.push_back(h);
      nbr_.emplace_back();
      return slots_[k];
    }
    if (pos_[size_t(id)] == p) return id;
  }
}

std::vector<std::vector<int>> SharedChains::add_loops(const std::vector<Polygon>& loops) {
  std::vector<std::vector<int>> out;
  out.reserve(loops.size());
  for (const Polygon& loop : loops) {
    const size_t n = loop.size();
    std::vector<int> ids(n);
    for (size_t i = 0; i < n; ++i) ids[i] = vertex(loop[i], position_key(grid_, loop[i]));
    for (size_t i = 0; i < n; ++i) {
      const int a = ids[i], b = ids[(i + 1) % n];
      if (a == b) continue;
      auto link = [&](int u, int w) {
        if (std::find(nbr_[u].begin(), nbr_[u].end(), w) == nbr_[u].end()) nbr_[u].push_back(w);
      };
      link(a, b), link(b, a);
    }
    out.push_back(std::move(ids));
  }
  return out;
}

bool SharedChains::is_break(int v) const {
  if (nbr_[v].size() != 2) return true;
  const Vec2 p = pos_[v], a = pos_[nbr_[v][0]], b = pos_[nbr_[v][1]];
  if ((a.x - p.x) * (b.x - p.x) >= 0) return true;  // x-extremum or a vertical edge
  const Vec2 u = p - a, w = b - p;
  return dot(u, w) < std::cos(M_PI / 6) * length(u) * length(w);  // a corner
}

void SharedChains::build(int threads) {
  std::vector<std::vector<int>> chains;  // each chain's vertices, in id order
  std::vector<char> brk(pos_.size());
  for (size_t v = 0; v < pos_.size(); ++v) brk[v] = is_break(int(v));
  for (size_t s = 0; s < pos_.size(); ++s) {
    if (!brk[s]) continue;
    for (int first : nbr_[s]) {
      if (edge_chain_.count(edge_key(int(s), first))) continue;
      std::vector<int> verts{int(s), first};
      while (!brk[verts.back()]) {
        const std::vector<int>& nb = nbr_[verts.back()];
        verts.push_back(nb[0] == verts[verts.size() - 2] ? nb[1] : nb[0]);
      }
      const uint32_t id = uint32_t(chains.size());
      const uint32_t edges = uint32_t(verts.size() - 1);
      // Only a chain's end edges are ever looked up: every walk along chains (here and in
      // loop_refs) steps from one break vertex to the next.
      edge_chain_[edge_key(verts[0], verts[1])] = {id, false, edges};
      edge_chain_[edge_key(verts[edges], verts[edges - 1])] = {id, true, edges};
      chains.push_back(std::move(verts));
    }
  }
  // The fits are independent: on the worker threads, each into its own slot.
  fitted_.assign(chains.size(), {});
  parallel_for(chains.size(), threads, [&](size_t k) { fitted_[k] = fit_chain(chains[k]); });
}

// Per chord of the open polyline `pts`, how far the curve through its vertices runs to the left
// of its midpoint (negative: to the right): the sagitta h^2 kappa / 8 of a chord h long on a
// circle of curvature kappa, kappa the mean of the circles through each end and its neighbours
// (a chord at an end of the chain has only its inner end's), and 0 where they disagree (by more
// than a factor 2, or in sign: the chain turns at a vertex there, not along a circle). Each at
// most chord_sagitta_, the tracer's own bound.
std::vector<double> SharedChains::chord_bows(const std::vector<Vec2>& pts) const {
  if (!(chord_sagitta_ > 0) || pts.size() < 3) return {};
  const size_t n = pts.size();
  std::vector<double> k(n, 0.0);  // curvature at each inner vertex
  for (size_t i = 1; i + 1 < n; ++i) k[i] = circle_curvature(pts[i - 1], pts[i], pts[i + 1]);
  std::vector<double> bow(n - 1, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const bool has0 = i > 0, has1 = i + 2 < n;
    double kappa;
    if (has0 && has1) {
      const double a = k[i], b = k[i + 1];
      if (a * b <= 0 || std::max(std::fabs(a), std::fabs(b)) > 2 * std::min(std::fabs(a), std::fabs(b))) continue;
      kappa = 0.5 * (a + b);
    } else {
      kappa = has0 ? k[i] : k[i + 1];
    }
    // A curve turning left (its centre on the left) runs right of its chords.
    const double h2 = dot(pts[i + 1] - pts[i], pts[i + 1] - pts[i]);
    bow[i] = -std::clamp(kappa * h2 / 8, -chord_sagitta_, chord_sagitta_);
  }
  return bow;
}

namespace {

// x-monotone: the inner control points' x clamped between the cubic's ends, in order.
void clamp_x_monotone(Cubic& c) {
  const double lo = std::min(c.p[0].x, c.p[3].x), hi = std::max(c.p[0].x, c.p[3].x);
  c.p[1].x = std::clamp(c.p[1].x, lo, hi);
  c.p[2].x = std::clamp(c.p[2].x, lo, hi);
  const bool up = c.p[3].x >= c.p[0].x;
  if (up ? c.p[1].x > c.p[2].x : c.p[1].x < c.p[2].x)
    c.p[1].x = c.p[2].x = 0.5 * (c.p[1].x + c.p[2].x);
}

// The area between cubic `c` and the curve `project` maps onto, signed (the curve left of the
// cubic counts positive): the sum over 32 pieces of each piece's length times the distance at
// its midpoint, measured along the cubic's normal.
double area_off_curve(const Cubic& c, const ProjectToCurve& project) {
  constexpr int kPieces = 32;
  double area = 0;
  for (int i = 0; i < kPieces; ++i) {
    const double t0 = double(i) / kPieces, t1 = double(i + 1) / kPieces;
    const Vec2 a = c.eval(t0), b = c.eval(t1), m = c.eval(0.5 * (t0 + t1)), q = project(m);
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) return 0;
    const Vec2 d = b - a;
    area += d.x * (q.y - m.y) - d.y * (q.x - m.x);  // |d| times the signed distance
  }
  return area;
}

// A cubic within the fit tolerance of a convex arc but flatter than it (the least-squares arms
// are short of the arc's) lies inside it all along: on a scene of small balls the regions came
// out 0.6% short of their area, 0.013 px inside their outlines on average, which the exact
// coverage of an outline pixel shows as up to 3/255 too dark against a dark background. So
// both arms are scaled by the one factor (secant steps, within [0.75, 1.33]) that leaves no
// signed area between the cubic and the curve, and the x-monotone clamp applied again.
void keep_area(Cubic& c, const ProjectToCurve& project, double most_error) {
  const Cubic original = c;
  auto scaled = [&](double s) {
    Cubic k = original;
    k.p[1] = k.p[0] + s * (original.p[1] - original.p[0]);
    k.p[2] = k.p[3] + s * (original.p[2] - original.p[3]);
    clamp_x_monotone(k);
    return k;
  };
  const double unscaled = area_off_curve(original, project);
  double s0 = 1, a0 = unscaled;
  double s1 = 1.05, a1 = area_off_curve(scaled(s1), project);
  for (int step = 0; step < 3 && a1 != a0 && std::fabs(a1) > 0; ++step) {
    const double s2 = std::clamp(s1 - a1 * (s1 - s0) / (a1 - a0), 0.75, 1.33);
    s0 = s1, a0 = a1;
    s1 = s2, a1 = area_off_curve(scaled(s1), project);
  }
  // Kept only where that is the closer cubic and stays within the chain's bound: a long cubic
  // over a flat arc could meet the area by bulging, and a chain beyond the bound is refitted as
  // its chords (phong-pair's lean forest 64.8 -> 84.8 KB when every scaled cubic was kept).
  const Cubic k = scaled(s1);
  if (std::fabs(a1) < std::fabs(unscaled) && chain_error({k}, project) <= most_error) c = k;
}

}  // namespace

std::vector<forest::Bezier> SharedChains::fit_chain(const std::vector<int>& verts) const {
  std::vector<Vec2> pts;
  for (int v : verts) pts.push_back(pos_[v]);
  auto straight = [&]() {
    std::vector<forest::Bezier> out;
    for (size_t i = 0; i + 1 < pts.size(); ++i) out.push_back(straight_cubic(pts[i], pts[i + 1]));
    return out;
  };
  if (pts.size() <= 2 || pts.front().x == pts.back().x) return straight();
  // Within the fit tolerance of its chord, a chain is one straight segment: the file stores
  // that as one point where a cubic takes three.
  {
    const Vec2 a = pts.front(), d = pts.back() - a;
    const double len = length(d);
    double worst = 0;
    for (const Vec2& q : pts) worst = std::max(worst, std::fabs(d.x * (q.y - a.y) - d.y * (q.x - a.x)) / len);
    if (worst <= fit_tol_) return {straight_cubic(a, pts.back())};
  }
  // Fitted to the curve the polygon's chords cut short (each chord bowed out by its sagitta,
  // chord_bows). Where that fails the x-monotone check (the curve's own x-extremum lies
  // between two vertices, beyond the chain's end), with the chain's end chords straight, and
  // failing that, to the chords themselves.
  std::vector<double> bows = chord_bows(pts);
  CubicChain fit;
  for (int attempt = bows.empty() ? 2 : 0; attempt < 3 && fit.empty(); ++attempt) {
    if (attempt == 1) bows.front() = bows.back() = 0;
    const bool bowed = attempt < 2;
    const ProjectToCurve project = [&](Vec2 q) {
      const PolylinePlace at = nearest_place_on_monotone_polyline(pts, q);
      if (!bowed || bows[at.segment] == 0) return at.point;
      const Vec2 d = pts[at.segment + 1] - pts[at.segment];
      const Vec2 left = Vec2(-d.y, d.x) / length(d);
      return at.point + 4 * bows[at.segment] * at.t * (1 - at.t) * left;
    };
    fit = fit_cubic_chain(pts, false, fit_tol_, project, {}, true);
    if (fit.empty()) continue;
    fit.front().p[0] = pts.front();
    fit.back().p[3] = pts.back();
    for (Cubic& c : fit) {
      clamp_x_monotone(c);
      if (keep_area_) keep_area(c, project, 1.5 * fit_tol_);
    }
    if (chain_error(fit, project) > 1.5 * fit_tol_) fit.clear();
  }
  if (fit.empty()) return straight();
  std::vector<forest::Bezier> out;
  for (const Cubic& c : fit) out.push_back(to_bezier(c));
  return out;
}

std::vector<forest::ChainRef> SharedChains::loop_refs(std::vector<int> ids) const {
  // Drop repeated vertices (zero-length edges are not in the graph).
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  while (ids.size() > 1 && ids.front() == ids.back()) ids.pop_back();
  const size_t m = ids.size();
  std::vector<forest::ChainRef> refs;
  size_t start = m;
  for (size_t i = 0; i < m; ++i)
    if (is_break(ids[i])) {
      start = i;
      break;
    }
  if (start == m || m < 2) return refs;
  for (size_t walked = 0; walked < m;) {
    const size_t i = (start + walked) % m;
    auto it = edge_chain_.find(edge_key(ids[i], ids[(i + 1) % m]));
    if (it == edge_chain_.end()) return {};  // not a registered loop
    refs.push_back({it->second.chain, it->second.reversed});
    walked += it->second.edges;
  }
  return refs;
}

}  // namespace catoptric
