#include "ctm/ctm_build.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <chrono>
#include <cmath>

#include "ctm/reflection_region.hpp"
#include "geometry/ray.hpp"
#include "render/pixel_render.hpp"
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
    Progress progress("ctm", double(depth_), opt_.progress);
    for (size_t begin = 0, level = 0; begin < result_.nodes.size() && int(level) < depth_; ++level) {
      const size_t end = result_.nodes.size();
      build_level(begin, end);
      begin = end;
      progress.update(double(level + 1));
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

  // Children of one node, computed without touching result_ (so nodes of one level can be
  // processed on several threads), then appended in node order (so the forest is the same for
  // any thread count).
  struct ChildBatch {
    std::vector<std::pair<int, Region>> children;  // sphere, visible region
    CtmLevelStats stats;
    std::vector<std::string> diagnostics;
    double trace_seconds = 0;
  };

  ChildBatch compute_children(const CtmNode& parent) const {
    ChildBatch batch;
    const Sphere& mirror = scene_.spheres[parent.string[0]];
    if (mirror.reflectance == 0) return batch;
    const int level = parent.level + 1;
    CtmLevelStats& st = batch.stats;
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
      const Rgb more = remaining > 0 ? s.reflectance * glm::max(subtree_max_[remaining - 1], scene_.background) : Rgb(0.0);
      const Rgb bound = w * glm::max(max_surface_term(scene_, s) + more, scene_.background);
      if (max_channel(bound) < opt_.min_contribution) {
        ++st.pruned_contribution;
        continue;
      }
      std::vector<int> str;
      str.push_back(x);
      str.insert(str.end(), parent.string.begin(), parent.string.end());
      RegionStats rs;
      const auto t0 = std::chrono::steady_clock::now();
      Region r = reflection_region(scene_, cam_, str, win, grid_, tol_, &rs);
      batch.trace_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const std::string& d : rs.diagnostics) batch.diagnostics.push_back(d);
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
      ++st.built;
      batch.children.push_back({c.sphere, std::move(visible)});
    }
    return batch;
  }

  void append_children(int parent_index, ChildBatch& batch) {
    const int level = result_.nodes[parent_index].level + 1;
    CtmLevelStats& st = result_.levels[level];
    st.possible += batch.stats.possible;
    st.candidates += batch.stats.candidates;
    st.built += batch.stats.built;
    st.empty += batch.stats.empty;
    st.pruned_area += batch.stats.pruned_area;
    st.pruned_contribution += batch.stats.pruned_contribution;
    for (std::string& d : batch.diagnostics) result_.diagnostics.push_back(std::move(d));
    result_.trace_seconds += batch.trace_seconds;
    for (auto& [sphere, region] : batch.children) {
      std::vector<int> str{sphere};
      const std::vector<int>& ps = result_.nodes[parent_index].string;
      str.insert(str.end(), ps.begin(), ps.end());
      result_.nodes.push_back(make_node(std::move(str), parent_index, std::move(region)));
      result_.nodes[parent_index].children.push_back(int(result_.nodes.size()) - 1);
    }
  }

  // Builds the children of nodes [begin, end) (one level) on the worker threads.
  void build_level(size_t begin, size_t end) {
    std::vector<ChildBatch> batches(end - begin);
    std::atomic<size_t> next{begin};
    auto work = [&]() {
      for (size_t i; (i = next.fetch_add(1)) < end;) batches[i - begin] = compute_children(result_.nodes[i]);
    };
    const int threads = std::min<int>(resolve_threads(opt_.threads), int(end - begin));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    for (size_t i = begin; i < end; ++i) append_children(int(i), batches[i - begin]);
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
