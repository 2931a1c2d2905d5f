#include "methods/ctm/limb_estimates.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/ray.hpp"
#include "scene/shading.hpp"

namespace catoptric {
namespace {

// The eye ray through p followed as the ray tracer follows it: the colour, and whether its path
// runs through `string` (Sn first from the eye) and then not into one of `children`.
bool sample_in_cell(const Scene& scene, const Camera& cam, const SphereBvh& bvh, int max_depth,
                    const std::vector<int>& string, const std::vector<int>& children, Vec2 p, Rgb& colour) {
  Ray ray = cam.eye_ray(p.x, p.y);
  colour = Rgb(0.0);
  double weight = 1.0;
  int from = -1;
  const int level = int(string.size()) - 1;
  for (int k = 0;; ++k) {
    const Hit hit = bvh.nearest(ray, from);
    if (k <= level && hit.sphere != string[size_t(level - k)]) return false;  // not this node
    if (k == level + 1 && hit.sphere >= 0 &&
        std::find(children.begin(), children.end(), hit.sphere) != children.end())
      return false;  // a built child's region
    if (hit.sphere < 0) {
      colour += weight * scene.background;
      return true;
    }
    const Sphere& s = scene.spheres[size_t(hit.sphere)];
    const Vec3 q = ray.origin + hit.t * ray.dir;
    const Vec3 n = (q - s.center) / s.radius;
    const Vec3 m = normalize(reflect_dir(ray.dir, n));
    colour += weight * surface_term(scene, s, n, m);
    if (k >= max_depth || s.reflectance == 0.0) return k >= level;
    weight *= s.reflectance;
    ray = {q, m};
    from = hit.sphere;
  }
}

}  // namespace

std::vector<LimbEstimate> limb_estimates(const Scene& scene, const Camera& cam, const SphereBvh& bvh,
                                         int max_depth, const std::vector<int>& string,
                                         const std::vector<int>& children, const Region& cell,
                                         const std::vector<Box2>& leaves, const CellColour& cell_colour,
                                         const LimbEstimateOptions& opt) {
  std::vector<LimbEstimate> out;
  if (cell.empty()) return out;
  const BBox2 cb = cell.bbox();
  const int n = std::max(1, opt.samples);
  // The cell cut to tiles of kTile x kTile leaves first, so that each leaf is cut from a small
  // piece instead of the whole cell.
  constexpr int kTile = 8;
  std::map<std::pair<int64_t, int64_t>, Region> tiles;
  auto tile_of = [&](const Box2& leaf) -> const Region& {
    const double side = kTile * std::max(leaf.hi.x - leaf.lo.x, leaf.hi.y - leaf.lo.y);
    const int64_t tx = int64_t(std::floor((leaf.lo.x - cb.x0) / side)), ty = int64_t(std::floor((leaf.lo.y - cb.y0) / side));
    auto [it, fresh] = tiles.try_emplace({tx, ty}, cell.grid());
    if (fresh) {
      // A leaf's margin around the tile: leaves are not aligned with it.
      const double x0 = cb.x0 + tx * side, y0 = cb.y0 + ty * side, m = side / kTile;
      it->second = Region::rectangle(cell.grid(), x0 - m, y0 - m, x0 + side + m, y0 + side + m).intersect(cell);
    }
    return it->second;
  };
  for (const Box2& leaf : leaves) {
    if (leaf.hi.x < cb.x0 || leaf.lo.x > cb.x1 || leaf.hi.y < cb.y0 || leaf.lo.y > cb.y1) continue;
    Rgb sum(0.0), shown(0.0);
    int count = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec2 p{leaf.lo.x + (i + 0.5) / n * (leaf.hi.x - leaf.lo.x),
                     leaf.lo.y + (j + 0.5) / n * (leaf.hi.y - leaf.lo.y)};
        Rgb c, s;
        if (!sample_in_cell(scene, cam, bvh, max_depth, string, children, p, c)) continue;
        if (!cell_colour(p, s)) continue;
        sum += c, shown += s, ++count;
      }
    if (count == 0) continue;
    const Rgb total = sum / double(count), change = (sum - shown) / double(count);
    // What the estimate changes in the leaf's pixel: the change over the leaf's share in the cell.
    const double share = double(count) / (n * n);
    if (share * std::max({std::abs(change.x), std::abs(change.y), std::abs(change.z)}) < opt.min_change) continue;
    Region piece = Region::rectangle(cell.grid(), leaf.lo.x, leaf.lo.y, leaf.hi.x, leaf.hi.y).intersect(tile_of(leaf));
    if (piece.empty()) continue;
    out.push_back({std::move(piece), total, change});
  }
  return out;
}

}  // namespace catoptric
