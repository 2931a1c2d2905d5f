#include "forest/forest.hpp"

#include <algorithm>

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

Point lerp(const Point& a, const Point& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

double x_at(const Bezier& c, double t) {
  const double s = 1 - t;
  return s * s * s * c.p[0].x + 3 * s * s * t * c.p[1].x + 3 * s * t * t * c.p[2].x + t * t * t * c.p[3].x;
}

}  // namespace

double segment_t_at_x(const Bezier& c, double x) {
  double lo = 0, hi = 1;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (x_at(c, mid) < x ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void snap_chains(std::vector<std::vector<Bezier>>& chains, double q) {
  for (auto& chain : chains)
    for (size_t k = 0; k < chain.size(); ++k) {
      for (Point& pt : chain[k].p) pt = snap_to_grid(pt, q);
      if (k > 0) chain[k].p[0] = chain[k - 1].p[3];
    }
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
