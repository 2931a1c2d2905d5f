#include "methods/ctm/ctm_build.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include "core/parallel_for.hpp"
#include "methods/shared/limb_estimates.hpp"
#include "methods/shared/region_method.hpp"
#include "region/prune_budget.hpp"
#include "region/reflection_children.hpp"
#include "region/traced_region.hpp"
#include "core/ray.hpp"
#include "raster/pixel_render.hpp"
#include "scene/shading.hpp"
#include "scene/camera.hpp"
#include "core/progress.hpp"

namespace catoptric {

namespace {

constexpr double kSliverWidth = 1.0 / 8;  // in tol

class Builder {
 public:
  Builder(const Scene& scene, const CtmOptions& opt)
      : scene_(scene), cam_(scene), grid_(cam_.half_height()),
        bounds_(scene, opt.max_depth >= 0 ? opt.max_depth : scene.max_depth),
        mirrors_(scene, opt.max_depth >= 0 ? opt.max_depth : scene.max_depth) {
    pixel_ = 2 * cam_.half_height() / scene.height;
    tol_ = opt.tol > 0 ? opt.tol : quarter_pixel_tol(cam_.half_height(), scene.height);
    out_pixel_ = opt.pixel.x > 0 && opt.pixel.y > 0 ? opt.pixel : Vec2(4 * tol_);
    pixel_area_ = out_pixel_.x * out_pixel_.y;
    corner_ = {-cam_.half_width(), -cam_.half_height()};
    depth_ = opt.max_depth >= 0 ? opt.max_depth : scene.max_depth;
    opt_ = opt;
    budget_ = PruneBudget(out_pixel_, corner_, opt.prune_budget);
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
    // In passes over the node lists: the base's children, then per level its estimates and the
    // next level's children. Each pass counts as one unit, shared out among its nodes as they
    // finish, so a build of one level (a protein at depth 1) moves too.
    Progress progress("ctm", double(depth_ + 1), opt_.progress);
    std::vector<ChildBatch> batches;
    if (depth_ > 0) batches = compute_level(0, result_.nodes.size(), Pass{&progress, 0});
    for (size_t begin = 0, level = 0; begin < result_.nodes.size() && int(level) < depth_; ++level) {
      const size_t end = result_.nodes.size();
      batches = build_level(begin, end, std::move(batches), int(level) + 1 < depth_,
                            Pass{&progress, double(level + 1)});
      begin = end;
      progress.update(double(level + 2));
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

  // A base sphere's visible region is its outline minus the outlines of the spheres in front of
  // it (visible_bases: each cut by its few neighbours, on the worker threads).
  void build_base() {
    const size_t n = scene_.spheres.size();
    result_.levels[0].possible = n;
    const Box2 win{{-cam_.half_width() - pixel_, -cam_.half_height() - pixel_},
                   {cam_.half_width() + pixel_, cam_.half_height() + pixel_}};
    const std::vector<Region> regions = base_regions(scene_, cam_, win, grid_, tol_, opt_.lattice_cells, opt_.threads);
    for (VisibleBase& base : visible_bases(scene_, regions, image_, opt_.threads)) {
      ++result_.levels[0].candidates;
      if (base.visible.empty()) {
        ++result_.levels[0].empty;
        continue;
      }
      ++result_.levels[0].built;
      result_.nodes.push_back(make_node({base.sphere}, -1, std::move(base.visible)));
    }
  }

  // Children of one node, computed without touching result_ (so nodes of one level can be
  // processed on several threads), then appended in node order (so the forest is the same for
  // any thread count).
  struct ChildBatch {
    struct Child {
      int sphere;
      Region visible, without_slivers;
      double area, area_without_slivers, bound;
    };
    std::vector<Child> children;
    CtmLevelStats stats;
    std::vector<Box2> open_leaves;  // the search's unresolved leaves (for limb estimates)
    double trace_seconds = 0;
  };

  ChildBatch compute_children(const CtmNode& parent) const {
    ChildBatch batch;
    if (parent.estimate) return batch;
    // Smaller than the output can show in detail: the region sampled per output pixel instead.
    if (opt_.sample_below_px > 0 && opt_.estimate_samples > 0 &&
        scene_.spheres[parent.string[0]].reflectance > 0 &&
        parent.visible.area() < opt_.sample_below_px * pixel_area_) {
      // The output pixels its box meets, on the image's pixel grid.
      const BBox2 b = parent.visible.bbox();
      const Vec2 p = out_pixel_;
      const long i0 = long(std::floor((b.x0 - corner_.x) / p.x)), i1 = long(std::ceil((b.x1 - corner_.x) / p.x));
      const long j0 = long(std::floor((b.y0 - corner_.y) / p.y)), j1 = long(std::ceil((b.y1 - corner_.y) / p.y));
      for (long j = j0; j < j1; ++j)
        for (long i = i0; i < i1; ++i) {
          const Vec2 lo{corner_.x + double(i) * p.x, corner_.y + double(j) * p.y};
          batch.open_leaves.push_back({lo, lo + p});
        }
      batch.stats.sampled = 1;
      return batch;
    }
    ChildRegionStats cs;
    std::vector<ChildRegion> cands =
        child_regions(scene_, cam_, parent.string, parent.visible, parent.weight, depth_ - parent.level - 1,
                      bounds_, opt_.min_contribution, tol_, out_pixel_, &cs, opt_.lattice_cells, &spheres_,
                      opt_.estimate_samples > 0 ? opt_.measure_below_px : 0);
    CtmLevelStats& st = batch.stats;
    st.possible = cs.possible;
    st.candidates = cs.candidates;
    st.culled = cs.culled;
    st.cells = cs.cells;
    st.unresolved = cs.unresolved;
    st.measured = cs.measured;
    st.empty = cs.empty;
    st.pruned_contribution = cs.pruned_contribution;
    batch.trace_seconds = cs.trace_seconds;
    st.lattice = cs.lattice;
    batch.open_leaves = std::move(cs.unresolved_leaves);
    subtract_hidden_by_siblings(scene_, cam_, parent.string, cands);
    for (size_t i = 0; i < cands.size(); ++i) {
      Region& visible = cands[i].region;
      if (visible.empty()) {
        ++st.empty;
        continue;
      }
      // Slivers thinner than tol / 8 (where two approximations of one curve cross) would cost
      // chains and patches and show nothing; whether they go is the budget's (append_children).
      Region thin = visible.without_slivers(kSliverWidth * tol_);
      const double area = visible.area(), thin_area = thin.area();
      batch.children.push_back({cands[i].sphere, std::move(visible), std::move(thin), area, thin_area, cands[i].bound});
    }
    return batch;
  }

  void append_children(int parent_index, ChildBatch& batch) {
    const int level = result_.nodes[parent_index].level + 1;
    CtmLevelStats& st = result_.levels[level];
    st.possible += batch.stats.possible;
    st.candidates += batch.stats.candidates;
    st.culled += batch.stats.culled;
    st.cells += batch.stats.cells;
    st.unresolved += batch.stats.unresolved;
    st.measured += batch.stats.measured;
    st.empty += batch.stats.empty;
    st.pruned_contribution += batch.stats.pruned_contribution;
    st.lattice += batch.stats.lattice;
    st.sampled += batch.stats.sampled;
    result_.trace_seconds += batch.trace_seconds;
    // In node order, so that what the budget lets go does not depend on the thread count.
    for (auto& [sphere, full, thin, full_area, thin_area, bound] : batch.children) {
      // Dropping the slivers moves their area to the parent's cell: charged to the budget.
      const bool drop_slivers = thin_area == full_area || budget_.try_leave_out(full.bbox(), full_area - thin_area, bound);
      Region region = drop_slivers ? std::move(thin) : std::move(full);
      const double area = drop_slivers ? thin_area : full_area;
      if (region.empty()) {
        ++st.empty;
        continue;
      }
      if (area < opt_.min_area_px * pixel_area_ && budget_.try_leave_out(region.bbox(), area, bound)) {
        ++st.pruned_area;
        continue;
      }
      ++st.built;
      std::vector<int> str{sphere};
      const std::vector<int>& ps = result_.nodes[parent_index].string;
      str.insert(str.end(), ps.begin(), ps.end());
      result_.nodes.push_back(make_node(std::move(str), parent_index, std::move(region)));
      result_.nodes[parent_index].children.push_back(int(result_.nodes.size()) - 1);
    }
  }

  // A guess at what computing node i's children costs, in output pixels of its region's box
  // (the search's cells follow its area and outline), for handing the largest out first: the
  // level's slowest node then starts at once instead of last.
  double child_work(size_t i) const {
    if (result_.nodes[i].estimate) return 0;  // it has no children
    return result_.nodes[i].visible.bbox().area() / pixel_area_;
  }
  // What sampling one open leaf costs, in the same units.
  static constexpr double kLeafWork = 1;

  // A pass's place on the progress line: it reports the share of its `items` done after `at`.
  struct Pass {
    Progress* progress = nullptr;
    double at = 0;
    mutable std::atomic<size_t> done{0};
    void finished_one(size_t items) const {
      if (progress) progress->update(at + double(done.fetch_add(1) + 1) / double(std::max<size_t>(items, 1)));
    }
  };

  // The children of nodes [begin, end), on the worker threads.
  std::vector<ChildBatch> compute_level(size_t begin, size_t end, const Pass& pass) const {
    std::vector<ChildBatch> batches(end - begin);
    parallel_for_largest_first(
        end - begin, opt_.threads, [&](size_t i) { return child_work(begin + i); },
        [&](size_t i) {
          batches[i] = compute_children(result_.nodes[begin + i]);
          pass.finished_one(end - begin);
        });
    return batches;
  }

  // Appends the children of nodes [begin, end) (one level, `batches` from compute_level), then
  // samples those nodes' open leaves (limb estimates) and, on the same worker threads, computes
  // the children of the level just appended when `deeper` (the batches returned, one per node
  // appended, in order; an estimate has none). Nothing either reads is changed before both are
  // appended in this order, so the forest is the one of appending each phase in turn, for any
  // thread count; one loop instead of two saves a wait for the slowest node per level.
  std::vector<ChildBatch> build_level(size_t begin, size_t end, std::vector<ChildBatch> batches, bool deeper,
                                      const Pass& pass) {
    for (size_t i = begin; i < end; ++i) append_children(int(i), batches[i - begin]);
    const size_t next_end = result_.nodes.size();
    const bool estimates_on = opt_.estimate_samples > 0;
    const size_t n_est = estimates_on ? end - begin : 0, n_next = deeper ? next_end - end : 0;
    std::vector<std::vector<LimbEstimate>> estimates(n_est);
    std::vector<ChildBatch> next(n_next);
    const auto work = [&](size_t k) {
      return k < n_est ? double(batches[k].open_leaves.size()) * kLeafWork : child_work(end + (k - n_est));
    };
    parallel_for_largest_first(n_est + n_next, opt_.threads, work, [&](size_t k) {
      if (k < n_est) {
        if (!batches[k].open_leaves.empty()) estimates[k] = estimate_limb(int(begin + k), batches[k].open_leaves);
      } else {
        next[k - n_est] = compute_children(result_.nodes[end + (k - n_est)]);
      }
      pass.finished_one(n_est + n_next);
    });
    for (size_t i = 0; i < n_est; ++i)
      for (LimbEstimate& e : estimates[i]) append_estimate(int(begin + i), std::move(e));
    next.resize(result_.nodes.size() - end);  // the estimates just appended: no children
    return next;
  }

  // The parent's cell as the children left it, sampled over its open leaves.
  std::vector<LimbEstimate> estimate_limb(int index, const std::vector<Box2>& leaves) const {
    const CtmNode& node = result_.nodes[size_t(index)];
    std::vector<int> spheres;
    std::vector<const Region*> children;
    for (int c : node.children) {
      children.push_back(&result_.nodes[size_t(c)].visible);
      spheres.push_back(result_.nodes[size_t(c)].string[0]);
    }
    const Region cell = node.visible.subtract_all(children);
    const bool phong = scene_.shading == Shading::kPhong;
    // Own: what the whole chain adds itself; shown: that plus the escape term.
    const CellShading shade =
        phong ? CellShading::from_chain()
              : CellShading::flat({node.chain_sum, node.chain_sum + node.escape});
    LimbEstimateOptions eo;
    eo.samples = opt_.estimate_samples;
    eo.settled_change = opt_.estimate_settled_change;
    eo.beside_refined = opt_.estimate_beside_refined;
    eo.min_spacing = 2 * tol_;
    return limb_estimates(mirrors_, {node.string, node.level, node.weight, spheres}, cell, leaves, shade, eo);
  }

  void append_estimate(int parent_index, LimbEstimate&& e) {
    // Left out, like a reflection too small to build, while the pixel budget has room for what
    // it changes (measured here, not bounded): so with the budget off (--prune-budget 255) the
    // forest holds no estimates.
    if (budget_.try_leave_out(e.region.bbox(), e.region.area(), e.largest_change())) return;
    const CtmNode& parent = result_.nodes[size_t(parent_index)];
    CtmNode n;
    n.string = parent.string;
    n.string.insert(n.string.begin(), parent.string[0]);
    n.parent = parent_index;
    n.level = parent.level + 1;
    n.weight = parent.weight;
    n.chain_sum = parent.chain_sum;
    n.estimate = true;
    n.estimate_total = e.total;
    n.estimate_change = e.change;
    n.visible = std::move(e.region);
    ++result_.levels[size_t(n.level)].estimated;
    result_.nodes.push_back(std::move(n));
    result_.nodes[size_t(parent_index)].children.push_back(int(result_.nodes.size()) - 1);
  }

  void build_cells() {
    const size_t n = result_.nodes.size();
    result_.cells.resize(n, Region(grid_));
    result_.cell_colour.resize(n);
    parallel_for(n, opt_.threads, [&](size_t i) {
      const CtmNode& node = result_.nodes[i];
      std::vector<const Region*> children;
      for (int c : node.children) children.push_back(&result_.nodes[size_t(c)].visible);
      result_.cells[i] = node.visible.subtract_all(children);
      result_.cell_colour[i] = node.estimate ? node.estimate_total : node.chain_sum + node.escape;
    });
  }

  const Scene& scene_;
  Camera cam_;
  Grid grid_;
  CtmOptions opt_;
  double pixel_ = 0, tol_ = 0, pixel_area_ = 0;
  Vec2 out_pixel_{0, 0}, corner_{0, 0};  // the output pixel and its grid's corner
  int depth_ = 0;
  ContributionBounds bounds_;
  SphereBvh spheres_{scene_.spheres};  // for the search's crowded leaves
  MirrorSampler mirrors_;  // samples the open leaves (limb estimates)
  PruneBudget budget_{Vec2(1.0), Vec2(0.0)};
  Region image_;
  CtmResult result_;
};

}  // namespace

void fit_to_output(CtmOptions& opt, const Scene& scene, int width, int height) {
  const Camera cam(scene);
  const PixelGrid pixels(width, height, cam.half_width(), cam.half_height());
  if (opt.tol <= 0) opt.tol = default_region_tol(scene, pixels);
  opt.pixel = glm::max(pixels.pixel_extent(), Vec2(4 * opt.tol));
}

CtmResult ctm_build(const Scene& scene, const CtmOptions& options) { return Builder(scene, options).run(); }

}  // namespace catoptric
