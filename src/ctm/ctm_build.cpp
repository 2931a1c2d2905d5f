#include "ctm/ctm_build.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ctm/reflection_region.hpp"
#include "geometry/ray.hpp"
#include "render/shading.hpp"
#include "scene/camera.hpp"
#include "util/progress.hpp"

namespace catoptric {

std::vector<int> base_sphere_order(const Scene& scene) {
  const Camera cam(scene);
  std::vector<double> key(scene.spheres.size());
  for (size_t i = 0; i < key.size(); ++i) {
    const Sphere& s = scene.spheres[i];
    const Vec3 v = s.center - cam.eye();
    key[i] = cam.projection() == Projection::kPerspective ? dot(v, v) - s.radius * s.radius
                                                          : dot(v, cam.forward());
  }
  std::vector<int> order(key.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

namespace {

// The mirror ray leaving S0 of `string` for the eye ray through p, with the chain forced
// through Sn .. S0 and every other sphere ignored. False where the chain misses.
bool forced_mirror_ray(const Scene& scene, const Camera& cam, const std::vector<int>& string, Vec2 p,
                       Ray& out) {
  Ray ray = cam.eye_ray(p.x, p.y);
  for (auto it = string.rbegin(); it != string.rend(); ++it) {
    const Sphere& s = scene.spheres[*it];
    const double t = ray_sphere_front(ray, s.center, s.radius);
    if (t == kNoHit) return false;
    const Vec3 hit = ray.origin + t * ray.dir;
    const Vec3 n = (hit - s.center) / s.radius;
    ray = {hit, normalize(reflect_dir(ray.dir, n))};
  }
  out = ray;
  return true;
}

double max_channel(const Rgb& c) { return std::max(c.x, std::max(c.y, c.z)); }

class Builder {
 public:
  Builder(const Scene& scene, const CtmOptions& opt)
      : scene_(scene), cam_(scene), grid_(cam_.half_height()) {
    pixel_ = 2 * cam_.half_height() / scene.height;
    tol_ = opt.tol > 0 ? opt.tol : 0.25 * pixel_;
    out_pixel_ = 4 * tol_;
    depth_ = opt.max_depth >= 0 ? opt.max_depth : scene.max_depth;
    opt_ = opt;
    // subtree_max_[L]: the largest colour any chain of L more levels can add, per channel.
    subtree_max_.assign(depth_ + 1, Rgb(0.0));
    for (int L = 0; L <= depth_; ++L)
      for (const Sphere& s : scene.spheres) {
        const Rgb more = L > 0 ? s.reflectance * glm::max(subtree_max_[L - 1], scene.background) : Rgb(0.0);
        subtree_max_[L] = glm::max(subtree_max_[L], max_surface_term(scene, s) + more);
      }
  }

  CtmResult run() {
    const auto t0 = std::chrono::steady_clock::now();
    result_.tol = tol_;
    result_.max_depth = depth_;
    result_.grid = grid_;
    result_.levels.resize(depth_ + 1);
    const double m = pixel_;  // a pixel of margin so edge pixels are fully covered
    image_ = Region::rectangle(grid_, -cam_.half_width() - m, -cam_.half_height() - m,
                               cam_.half_width() + m, cam_.half_height() + m);
    build_base();
    Progress progress("ctm", 1.0, opt_.progress);
    for (size_t i = 0; i < result_.nodes.size(); ++i) {
      if (result_.nodes[i].level < depth_) build_children(int(i));
      progress.update(double(i + 1) / double(result_.nodes.size()));
    }
    progress.finish();
    build_cells();
    result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::move(result_);
  }

 private:
  CtmNode make_node(std::vector<int> string, int parent, Region visible) {
    CtmNode n;
    n.string = std::move(string);
    n.parent = parent;
    n.level = int(n.string.size()) - 1;
    const Sphere& s0 = scene_.spheres[n.string[0]];
    n.weight = parent < 0 ? 1.0 : result_.nodes[parent].weight * scene_.spheres[result_.nodes[parent].string[0]].reflectance;
    n.own = n.weight * s0.color;
    n.chain_sum = n.own + (parent < 0 ? Rgb(0.0) : result_.nodes[parent].chain_sum);
    if (n.level < depth_ && s0.reflectance > 0) n.escape = n.weight * s0.reflectance * scene_.background;
    n.visible = std::move(visible);
    return n;
  }

  void build_base() {
    Region covered(grid_);
    const size_t n = scene_.spheres.size();
    result_.levels[0].possible = n;
    for (int s : base_sphere_order(scene_)) {
      const BBox2 win{-cam_.half_width() - pixel_, -cam_.half_height() - pixel_, cam_.half_width() + pixel_,
                      cam_.half_height() + pixel_};
      RegionStats rs;
      const Region r = reflection_region(scene_, cam_, {s}, win, grid_, tol_, &rs).intersect(image_);
      collect(rs);
      ++result_.levels[0].candidates;
      const Region visible = r.subtract(covered);
      covered = covered.unite(r);
      if (visible.empty()) {
        ++result_.levels[0].empty;
        continue;
      }
      ++result_.levels[0].built;
      result_.nodes.push_back(make_node({s}, -1, visible));
    }
  }

  void build_children(int parent_index) {
    const CtmNode parent = snapshot(parent_index);
    const Sphere& mirror = scene_.spheres[parent.string[0]];
    if (mirror.reflectance == 0) return;
    const int level = parent.level + 1;
    CtmLevelStats& st = result_.levels[level];
    st.possible += scene_.spheres.size() - 1;
    const double w = parent.weight * mirror.reflectance;
    const int remaining = depth_ - level;
    const BBox2 pb = parent.visible.bbox();
    const BBox2 win{pb.x0 - 2 * tol_, pb.y0 - 2 * tol_, pb.x1 + 2 * tol_, pb.y1 + 2 * tol_};
    struct Candidate {
      int sphere;
      Region region;
      Region hidden;
    };
    std::vector<Candidate> cands;
    for (int x = 0; x < int(scene_.spheres.size()); ++x) {
      if (x == parent.string[0]) continue;
      const Sphere& s = scene_.spheres[x];
      const Rgb bound = w * glm::max(max_surface_term(scene_, s) +
                                         (remaining > 0 ? s.reflectance * glm::max(subtree_max_[remaining - 1], scene_.background) : Rgb(0.0)),
                                     scene_.background);
      if (max_channel(bound) < opt_.min_contribution) {
        ++st.pruned_contribution;
        continue;
      }
      std::vector<int> str;
      str.push_back(x);
      str.insert(str.end(), parent.string.begin(), parent.string.end());
      RegionStats rs;
      Region r = reflection_region(scene_, cam_, str, win, grid_, tol_, &rs);
      collect(rs);
      ++st.candidates;
      r = r.intersect(parent.visible);
      if (r.empty()) {
        ++st.empty;
        continue;
      }
      cands.push_back({x, std::move(r), Region(grid_)});
    }
    // Exact front-to-back decision on each connected piece of each pairwise overlap.
    for (size_t a = 0; a < cands.size(); ++a)
      for (size_t b = a + 1; b < cands.size(); ++b) {
        if (!cands[a].region.bbox().overlaps(cands[b].region.bbox())) continue;
        const Region overlap = cands[a].region.intersect(cands[b].region);
        for (const Region& piece : overlap.components()) {
          Ray ray;
          const Vec2 p = piece.interior_point();
          if (!forced_mirror_ray(scene_, cam_, parent.string, p, ray)) continue;
          const Sphere& sa = scene_.spheres[cands[a].sphere];
          const Sphere& sb = scene_.spheres[cands[b].sphere];
          const double ta = ray_sphere_front(ray, sa.center, sa.radius);
          const double tb = ray_sphere_front(ray, sb.center, sb.radius);
          if (ta == kNoHit && tb == kNoHit) continue;
          Candidate& back = ta <= tb ? cands[b] : cands[a];
          back.hidden = back.hidden.unite(piece);
        }
      }
    for (Candidate& c : cands) {
      Region visible = c.region.subtract(c.hidden);
      if (visible.empty()) {
        ++st.empty;
        continue;
      }
      if (visible.area() < opt_.min_area_px * out_pixel_ * out_pixel_) {
        ++st.pruned_area;
        continue;
      }
      std::vector<int> str;
      str.push_back(c.sphere);
      str.insert(str.end(), parent.string.begin(), parent.string.end());
      ++st.built;
      result_.nodes.push_back(make_node(std::move(str), parent_index, std::move(visible)));
      result_.nodes[parent_index].children.push_back(int(result_.nodes.size()) - 1);
    }
  }

  // A copy of the fields build_children needs: result_.nodes grows while it runs.
  CtmNode snapshot(int i) const {
    CtmNode n;
    const CtmNode& src = result_.nodes[i];
    n.string = src.string;
    n.level = src.level;
    n.weight = src.weight;
    n.visible = src.visible;
    return n;
  }

  void build_cells() {
    const size_t n = result_.nodes.size();
    result_.cells.resize(n, Region(grid_));
    result_.cell_colour.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const CtmNode& node = result_.nodes[i];
      Region cell = node.visible;
      for (int c : node.children) cell = cell.subtract(result_.nodes[c].visible);
      result_.cells[i] = std::move(cell);
      result_.cell_colour[i] = node.chain_sum + node.escape;
    }
  }

  void collect(const RegionStats& rs) {
    for (const std::string& d : rs.diagnostics) result_.diagnostics.push_back(d);
  }

  const Scene& scene_;
  Camera cam_;
  Grid grid_;
  CtmOptions opt_;
  double pixel_ = 0, tol_ = 0, out_pixel_ = 0;
  int depth_ = 0;
  std::vector<Rgb> subtree_max_;
  Region image_;
  CtmResult result_;
};

}  // namespace

CtmResult ctm_build(const Scene& scene, const CtmOptions& options) { return Builder(scene, options).run(); }

}  // namespace catoptric
