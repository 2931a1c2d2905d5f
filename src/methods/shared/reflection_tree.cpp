#include "methods/shared/reflection_tree.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>

#include "core/parallel_for.hpp"
#include "core/progress.hpp"
#include "methods/shared/limb_estimates.hpp"
#include "region/prune_budget.hpp"
#include "region/reflection_children.hpp"
#include "region/traced_region.hpp"

namespace catoptric {

size_t ReflectionTree::node_count() const {
  size_t n = 0;
  for (const Subtree& s : bases) n += s.nodes.size();
  return n;
}

namespace {

class TreeBuilder {
 public:
  TreeBuilder(const Scene& scene, const TreeOptions& opt)
      : scene_(scene),
        cam_(scene),
        grid_(cam_.half_height()),
        opt_(opt),
        bounds_(scene, opt.max_depth),
        mirrors_(scene, opt.max_depth) {}

  ReflectionTree run() {
    ReflectionTree tree;
    tree.grid = grid_;
    const size_t n = scene_.spheres.size();
    tree.bases.resize(n);
    // The image plus a pixel of margin, so that edge pixels get their full coverage.
    const double m = 4 * opt_.tol;
    const Box2 win{{-cam_.half_width() - m, -cam_.half_height() - m}, {cam_.half_width() + m, cam_.half_height() + m}};
    image_ = Region::rectangle(grid_, win.lo.x, win.lo.y, win.hi.x, win.hi.y);
    base_ = base_regions(scene_, cam_, win, grid_, opt_.tol, kDefaultLatticeCells, opt_.threads);
    if (opt_.exact_siblings) resolve_base_overlaps();
    // Whole base subtrees per worker: no shared state while tracing, and the tree is the same
    // for any thread count. The largest base regions first (their subtrees are the longest).
    Progress progress(opt_.label, double(n), opt_.progress);
    std::atomic<size_t> done{0};
    const auto work = [&](size_t i) { return base_[i].bbox().area(); };
    parallel_for_largest_first(n, opt_.threads, work, [&](size_t i) {
      tree.bases[i] = build_base(int(i));
      progress.update(double(done.fetch_add(1) + 1));
    });
    progress.finish();
    return tree;
  }

 private:
  // Exact siblings: each base sphere's region becomes the part no other base sphere hides (the
  // eye's overlap pieces, resolved as a node's children are), so the bases are disjoint too.
  void resolve_base_overlaps() {
    std::vector<ChildRegion> bases;
    for (size_t s = 0; s < base_.size(); ++s) bases.push_back({int(s), base_[s].intersect(image_), 0.0});
    subtract_hidden_by_siblings(scene_, cam_, {}, bases, opt_.threads);
    for (ChildRegion& b : bases) base_[size_t(b.sphere)] = std::move(b.region);
  }

  Subtree build_base(int s) const {
    Subtree st;
    st.sphere = s;
    Region r = base_[s].intersect(image_);
    if (r.empty()) return st;
    st.nodes.push_back(make_node({s}, nullptr, std::move(r)));
    PruneBudget budget(opt_.pixel, {-cam_.half_width(), -cam_.half_height()});
    expand(st, 0, budget);
    return st;
  }

  TreeNode make_node(std::vector<int> string, const TreeNode* parent, Region paint) const {
    TreeNode n;
    n.string = std::move(string);
    n.level = int(n.string.size()) - 1;
    const Sphere& s0 = scene_.spheres[n.string[0]];
    n.weight = parent ? parent->weight * scene_.spheres[parent->string[0]].reflectance : 1.0;
    n.own = n.weight * s0.color;
    if (n.level < opt_.max_depth && s0.reflectance > 0)
      n.escape = n.weight * s0.reflectance * scene_.background;
    n.paint = std::move(paint);
    return n;
  }

  // Depth first: the children of nodes[i], then theirs.
  void expand(Subtree& st, size_t i, PruneBudget& budget) const {
    if (st.nodes[i].level >= opt_.max_depth || st.nodes[i].estimate) return;
    if (opt_.sample_below_area > 0 && scene_.spheres[st.nodes[i].string[0]].reflectance > 0 &&
        st.nodes[i].paint.area() < opt_.sample_below_area) {
      st.nodes[i].sampled = true;
      return;
    }
    std::vector<ChildRegion> kids;
    ChildRegionStats search;
    {
      const TreeNode& p = st.nodes[i];
      kids = child_regions(scene_, cam_, p.string, p.paint, p.weight, opt_.max_depth - p.level - 1,
                           bounds_, opt_.min_contribution, opt_.tol, opt_.search_leaf.x > 0 ? opt_.search_leaf : opt_.pixel, &search, kDefaultLatticeCells, &spheres_,
                           opt_.estimate_samples > 0 && opt_.exact_siblings ? opt_.measure_below_px : 0);
      if (opt_.exact_siblings) subtract_hidden_by_siblings(scene_, cam_, p.string, kids);
    }
    for (ChildRegion& k : kids) {
      if (k.region.empty()) continue;
      // Under a pixel: the parent's escape colour stands in, while the pixel budget lasts. The
      // budget is the subtree's own: where another base sphere is in front, this one's errors
      // do not show, so per pixel they add up to no more than one budget.
      const double area = k.region.area();
      if (area < opt_.min_area() && budget.try_leave_out(k.region.bbox(), area, k.bound)) continue;
      TreeNode child =
          make_node(child_string(k.sphere, st.nodes[i].string), &st.nodes[i], std::move(k.region));
      st.nodes.push_back(std::move(child));
      st.nodes[i].children.push_back(int(st.nodes.size()) - 1);
    }
    if (opt_.estimate_samples > 0 && opt_.exact_siblings && !search.unresolved_leaves.empty())
      add_estimates(st, i, search.unresolved_leaves);
    if (opt_.keep_open_leaves) st.nodes[i].open_leaves = std::move(search.unresolved_leaves);
    // Copy: expanding a child appends to st.nodes.
    const std::vector<int> children = st.nodes[i].children;
    for (int c : children) expand(st, size_t(c), budget);
  }

  // The node's cell (its painted region minus its children's, which are disjoint), sampled over
  // the open leaves of its search: estimate children where what the leaves hold changes their
  // pixel (limb_estimates). Every one is kept: the CTM leaves an estimate out while the pixel
  // budget has room for its change, to keep its forest file small, but a picture gains nothing
  // by it, and on 3AL1 at 512 x 326 that cost 0.34% of the pixels the bar (99.53% within 4/255
  // with it, 99.87% without; docs/mpa.md).
  void add_estimates(Subtree& st, size_t i, const std::vector<Box2>& leaves) const {
    const TreeNode& node = st.nodes[i];
    std::vector<int> spheres;
    std::vector<const Region*> children;
    for (int c : node.children) {
      children.push_back(&st.nodes[size_t(c)].paint);
      spheres.push_back(st.nodes[size_t(c)].string[0]);
    }
    const Region cell = node.paint.subtract_all(children);
    LimbEstimateOptions eo;
    eo.samples = opt_.estimate_samples;
    std::vector<LimbEstimate> estimates =
        limb_estimates(mirrors_, {node.string, node.level, node.weight, spheres}, cell, leaves,
                       CellShading::from_chain(), eo);
    for (LimbEstimate& e : estimates) {
      TreeNode n;
      n.string = st.nodes[i].string;
      n.level = st.nodes[i].level + 1;
      n.weight = st.nodes[i].weight;
      n.estimate = true;
      n.estimate_change = e.change;
      n.paint = std::move(e.region);
      st.nodes.push_back(std::move(n));
      st.nodes[i].children.push_back(int(st.nodes.size()) - 1);
    }
  }

  const Scene& scene_;
  Camera cam_;
  Grid grid_;
  TreeOptions opt_;
  ContributionBounds bounds_;
  SphereBvh spheres_{scene_.spheres};  // for the search's crowded leaves
  MirrorSampler mirrors_;
  Region image_;
  std::vector<Region> base_;  // R(S) of every sphere, within the image
};

}  // namespace

ReflectionTree build_reflection_tree(const Scene& scene, const TreeOptions& options) {
  return TreeBuilder(scene, options).run();
}

}  // namespace catoptric
