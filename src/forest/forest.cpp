#include "forest/forest.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric::forest {

std::string Forest::node_name(uint32_t node) const {
  const Node& n = nodes.at(node);
  bool single = true;
  for (uint32_t s : n.string) single = single && sphere_names.at(s).size() == 1;
  std::string out;
  for (size_t k = 0; k < n.string.size(); ++k) {
    if (!single && k > 0) out += '.';
    out += sphere_names.at(n.string[k]);
  }
  return out;
}

}  // namespace catoptric::forest

namespace catoptric::forest {
namespace {

double x_at(const Bezier& c, double t) {
  const double s = 1 - t;
  return s * s * s * c.p[0].x + 3 * s * s * t * c.p[1].x + 3 * s * t * t * c.p[2].x + t * t * t * c.p[3].x;
}

}  // namespace

// Once a midpoint rounds to lo or hi (they are adjacent doubles), every later halving either
// leaves [lo, hi] as it is or collapses it onto that midpoint, so the full run returns that
// midpoint: the search collapses onto it at once.
void narrow_t_at_x(const Bezier& c, double x, TAtXSearch& s, int halvings) {
  for (const int end = std::min(s.halvings + halvings, TAtXSearch::kHalvings); s.halvings < end; ++s.halvings) {
    const double mid = 0.5 * (s.lo + s.hi);
    if (mid == s.lo || mid == s.hi) {
      s.lo = s.hi = mid;
      s.halvings = TAtXSearch::kHalvings;
      return;
    }
    (x_at(c, mid) < x ? s.lo : s.hi) = mid;
  }
}

double segment_t_at_x(const Bezier& c, double x) {
  TAtXSearch s;
  narrow_t_at_x(c, x, s, TAtXSearch::kHalvings);
  return s.t();
}

namespace {
// Nearest integer to d / 3 (never a tie).
int64_t third(int64_t d) { return d >= 0 ? (d + 1) / 3 : -((-d + 1) / 3); }
int64_t grid_of(double v, double q) { return int64_t(std::llround(v / q)); }

bool on_chord_thirds(const Bezier& c) {
  const double dx = c.p[3].x - c.p[0].x, dy = c.p[3].y - c.p[0].y;
  const double slack = 1e-9 * (std::abs(dx) + std::abs(dy)) + 1e-300;
  return std::abs(c.p[1].x - (c.p[0].x + dx / 3)) <= slack && std::abs(c.p[1].y - (c.p[0].y + dy / 3)) <= slack &&
         std::abs(c.p[2].x - (c.p[3].x - dx / 3)) <= slack && std::abs(c.p[2].y - (c.p[3].y - dy / 3)) <= slack;
}
}  // namespace

Bezier straight_on_grid(const Point& a, const Point& b, double q) {
  const int64_t ax = grid_of(a.x, q), ay = grid_of(a.y, q), bx = grid_of(b.x, q), by = grid_of(b.y, q);
  const int64_t tx = third(bx - ax), ty = third(by - ay);
  auto pt = [q](int64_t x, int64_t y) { return Point{double(x) * q, double(y) * q}; };
  return {{pt(ax, ay), pt(ax + tx, ay + ty), pt(bx - tx, by - ty), pt(bx, by)}};
}

bool is_straight_on_grid(const Bezier& c, double q) {
  const Bezier s = straight_on_grid(c.p[0], c.p[3], q);
  for (int k = 0; k < 4; ++k)
    if (s.p[k].x != c.p[k].x || s.p[k].y != c.p[k].y) return false;
  return true;
}

void snap_chains(std::vector<std::vector<Bezier>>& chains, double q) {
  for (auto& chain : chains)
    for (size_t k = 0; k < chain.size(); ++k) {
      const bool straight = on_chord_thirds(chain[k]);
      for (Point& pt : chain[k].p) pt = snap_to_grid(pt, q);
      if (k > 0) chain[k].p[0] = chain[k - 1].p[3];
      if (straight) chain[k] = straight_on_grid(chain[k].p[0], chain[k].p[3], q);
    }
}

std::vector<ChainRef> chain_storage_order(size_t chain_count,
                                          const std::vector<const std::vector<ChainRef>*>& loops) {
  std::vector<ChainRef> order;
  order.reserve(chain_count);
  std::vector<bool> placed(chain_count, false);
  for (const std::vector<ChainRef>* loop : loops)
    for (const ChainRef& r : *loop)
      if (r.chain < chain_count && !placed[r.chain]) {
        placed[r.chain] = true;
        order.push_back(r);
      }
  for (uint32_t c = 0; c < chain_count; ++c)
    if (!placed[c]) order.push_back({c, false});
  return order;
}

void fit_box_to_geometry(Patch& p) {
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  auto take = [&](const Bezier& b) {
    for (const Point& q : b.p) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  };
  for (const Loop& l : p.boundary)
    for (const Bezier& b : l.segments) take(b);
  for (const CoonsPatch& c : p.colour.mesh)
    for (const Bezier& b : c.edges) take(b);
  if (x0 > x1) x0 = x1 = y0 = y1 = 0;  // no geometry
  p.x_min = x0, p.x_max = x1, p.y_min = y0, p.y_max = y1;
}

Colour mean_colour(const ColourField& field) {
  if (field.is_constant() || field.exact_only) return field.constant;
  if (field.compact()) return field.compact_mean;
  Colour sum;
  for (const CoonsPatch& p : field.mesh)
    for (const Colour& c : p.corners) sum.r += c.r, sum.g += c.g, sum.b += c.b;
  const double n = 4.0 * double(field.mesh.size());
  return {sum.r / n, sum.g / n, sum.b / n};
}

void make_compact(ColourField& field) {
  if (field.tree.empty() || field.mesh.empty()) return;
  field.compact_mean = mean_colour(field);
  std::vector<CoonsPatch>().swap(field.mesh);
}

Colour round_to_f32(const Colour& c) { return {double(float(c.r)), double(float(c.g)), double(float(c.b))}; }

void FlatContributions::add(const Patch& p) {
  if (p.node >= colours.size() || seen[p.node]) return;
  seen[p.node] = true;
  if (p.colour.mesh.empty() && p.colour.tree.empty()) colours[p.node] = round_to_f32(p.colour.constant);
}

std::vector<std::optional<Colour>> flat_contributions(const std::vector<Patch>& additive, size_t node_count) {
  FlatContributions flat(node_count);
  for (const Patch& p : additive) flat.add(p);
  return std::move(flat.colours);
}

std::optional<Colour> derived_cell_colour(const std::vector<Node>& nodes, const Colour& background,
                                          const std::vector<std::optional<Colour>>& contributions,
                                          uint32_t node) {
  std::vector<uint32_t> path;
  for (int64_t m = node; m >= 0; m = nodes.at(size_t(m)).parent) {
    if (path.size() > nodes.size()) return std::nullopt;  // a cycle: not a tree
    path.push_back(uint32_t(m));
  }
  Colour c = background;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const std::optional<Colour>& k = contributions.at(*it);
    if (!k) return std::nullopt;
    c.r += k->r, c.g += k->g, c.b += k->b;
  }
  return c;
}

uint32_t file_grid_bits(double half_height, double tolerance) {
  if (!(tolerance > 0)) return 48;
  const double k = std::ceil(std::log2(2 * half_height * 4 / tolerance));
  return uint32_t(std::clamp(k, 8.0, 48.0));
}

double file_grid_step(double half_height, double tolerance) {
  return 2 * half_height / std::ldexp(1.0, int(file_grid_bits(half_height, tolerance)));
}

void split_bezier(const Bezier& c, double t, Bezier& left, Bezier& right) {
  const Point a = lerp(c.p[0], c.p[1], t), b = lerp(c.p[1], c.p[2], t), d = lerp(c.p[2], c.p[3], t);
  const Point e = lerp(a, b, t), f = lerp(b, d, t), g = lerp(e, f, t);
  left = {{c.p[0], a, e, g}};
  right = {{g, f, d, c.p[3]}};
}

std::vector<Bezier> oriented_chain(const std::vector<std::vector<Bezier>>& chains, ChainRef ref) {
  std::vector<Bezier> out = chains.at(ref.chain);
  if (ref.reversed) {
    std::reverse(out.begin(), out.end());
    for (Bezier& b : out) std::swap(b.p[0], b.p[3]), std::swap(b.p[1], b.p[2]);
  }
  return out;
}

std::vector<Bezier> assemble_loop(const std::vector<std::vector<Bezier>>& chains,
                                  const std::vector<ChainRef>& refs) {
  std::vector<Bezier> out;
  for (const ChainRef& r : refs) {
    const std::vector<Bezier> c = oriented_chain(chains, r);
    out.insert(out.end(), c.begin(), c.end());
  }
  return out;
}

std::vector<Bezier> restrict_to_slab(const std::vector<std::vector<Bezier>>& chains,
                                     const std::vector<ChainRef>& refs, double x0, double x1) {
  std::vector<Bezier> out;
  for (const ChainRef& r : refs)
    for (Bezier b : oriented_chain(chains, r)) {
      const double a = b.p[0].x, e = b.p[3].x;
      if (e <= x0 || a >= x1) continue;
      Bezier left, right;
      if (a < x0) {
        split_bezier(b, segment_t_at_x(b, x0), left, right);
        b = right;
        b.p[0].x = x0;
      }
      if (b.p[3].x > x1) {
        split_bezier(b, segment_t_at_x(b, x1), left, right);
        b = left;
        b.p[3].x = x1;
      }
      out.push_back(b);
    }
  return out;
}

}  // namespace catoptric::forest
