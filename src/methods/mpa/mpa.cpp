#include "methods/mpa/mpa.hpp"

#include <algorithm>
#include <memory>
#include <numeric>

#include "region/chain_shading.hpp"
#include "region/reflection_children.hpp"
#include "raster/band_loop.hpp"
#include "methods/shared/region_method.hpp"
#include "methods/shared/limb_estimates.hpp"
#include "methods/shared/mirror_sampler.hpp"
#include "region/pixel_field_mean.hpp"
#include "region/region_coverage.hpp"
#include "region/region_locator.hpp"
#include "core/error.hpp"

namespace catoptric {

std::vector<std::vector<int>> painter_lookup_table(const Scene& scene) {
  const int n = int(scene.spheres.size());
  std::vector<std::vector<int>> table(n);
  for (int s = 0; s < n; ++s) {
    std::vector<double> d(n);
    for (int o = 0; o < n; ++o) d[o] = length(scene.spheres[o].center - scene.spheres[s].center);
    for (int o = 0; o < n; ++o)
      if (o != s) table[s].push_back(o);
    std::stable_sort(table[s].begin(), table[s].end(), [&](int a, int b) { return d[a] < d[b]; });
  }
  return table;
}

namespace {

class Painter {
 public:
  Painter(const Scene& scene, const RenderRequest& req)
      : scene_(scene),
        cam_(scene),
        setup_(method_setup(scene, req)),
        req_(req),
        thesis_order_(req.variant(kMpaOrder) == "thesis"),
        // The thesis's n x n table (O(n^2) memory: 129 MB for a 5 684-atom protein) only where
        // its order is asked for; the exact order paints disjoint children in any order.
        table_(thesis_order_ ? painter_lookup_table(scene) : std::vector<std::vector<int>>{}) {
    // A reflection under 4 output pixels is not searched for reflections of its own: what its
    // mirror reflects is traced along 4 x 4 mirror rays per pixel instead (beyond_).
    TreeOptions to = tree_options(setup_, req, !thesis_order_, "mpa: reflections");
    to.sample_below_area = kSampleBelowPixels * setup_.pixel_area();
    to.estimate_samples = kEstimateSamples;
    to.measure_below_px = kMeasureBelowPixels;
    tree_ = build_reflection_tree(scene, to);
    back_to_front_ = base_sphere_order(scene);
    std::reverse(back_to_front_.begin(), back_to_front_.end());
  }

  void render(RowSink& sink) const {
    render_in_bands(
        setup_.pixels.width, setup_.pixels.height, 64, req_.threads, req_.progress, "mpa",
        [this](int y0, int rows, double* rgb) { band(y0, rows, rgb); }, sink);
  }

 private:
  // One band of rows: background, then each base sphere back to front. A base sphere and its
  // reflections are painted into a buffer of their own (zero at the start). The thesis order
  // lays it over the band with the base's coverage as alpha: frame = frame * (1 - cov) + buffer
  // (for point samples the thesis's clear-then-add on the frame itself; with coverage it keeps
  // the base's clear from scaling its own reflections at the rim pixels they share with it). In
  // the exact order the bases are disjoint (TreeOptions::exact_siblings), so the buffer is added
  // with the base's share of the background taken off: alpha would darken every pixel where two
  // outlines meet.
  void band(int y0, int rows, double* rgb) const {
    const int W = setup_.pixels.width;
    for (size_t p = 0; p < size_t(W) * rows; ++p)
      for (int c = 0; c < 3; ++c) rgb[3 * p + c] = scene_.background[c];
    const PixelBox band_box{0, y0, W, y0 + rows};
    for (int s : back_to_front_) {
      const Subtree& st = tree_.bases[s];
      if (st.nodes.empty()) continue;
      const PixelBox box = intersect(region_pixel_box(st.nodes[0].paint, setup_.pixels), band_box);
      if (box.empty()) continue;
      std::vector<double> local(box.size() * 3, 0.0);
      std::vector<float> cov;
      paint(st, 0, box, box, local, Rgb(0.0), &cov);
      for (int j = box.y0; j < box.y1; ++j)
        for (int i = box.x0; i < box.x1; ++i) {
          const size_t l = size_t(j - box.y0) * box.width() + (i - box.x0);
          double* px = &rgb[(size_t(j - y0) * W + i) * 3];
          if (thesis_order_)
            for (int c = 0; c < 3; ++c) px[c] = px[c] * (1.0 - cov[l]) + local[3 * l + c];
          else  // disjoint bases: each takes its share of the background
            for (int c = 0; c < 3; ++c) px[c] += local[3 * l + c] - cov[l] * scene_.background[c];
        }
    }
  }

  // render(SPHERE, REFLNLIST, k) for node i of the subtree, within pixels `clip`, into `local`
  // (the pixels of `lbox`).
  // `parent_escape` is subtracted from the node's escape term: a point then shows the escape
  // of its deepest reflection only (the sums telescope, as in the CTM's additive forest).
  void paint(const Subtree& st, int i, const PixelBox& clip, const PixelBox& lbox,
             std::vector<double>& local, const Rgb& parent_escape,
             std::vector<float>* cov_out) const {
    const TreeNode& node = st.nodes[i];
    const PixelBox box = intersect(region_pixel_box(node.paint, setup_.pixels), clip);
    std::vector<float> cov;
    region_coverage(node.paint, setup_.pixels, box, cov);
    auto at = [&](int j, int i2) { return size_t(j - lbox.y0) * lbox.width() + (i2 - lbox.x0); };
    // [1] Clear. In the exact order siblings are disjoint and the parent has cleared its whole
    // area, so nothing is under this reflection yet and multiplying by (1 - cov) would only
    // darken neighbours sharing an edge pixel: skipped. The thesis order needs it to remove the
    // siblings painted earlier where this one is in front. The base's clear is its overlay.
    if (thesis_order_ && node.level > 0)
      for (int j = box.y0; j < box.y1; ++j)
        for (int x = box.x0; x < box.x1; ++x) {
          const float a = cov[size_t(j - box.y0) * box.width() + (x - box.x0)];
          if (a > 0)
            for (int c = 0; c < 3; ++c) local[3 * at(j, x) + c] *= 1.0 - a;
        }
    // [2]-[4] The next level, back to front by the look-up table (farthest from the mirror's
    // centre first); in the exact order the children are disjoint and any order gives the same.
    if (node.level < setup_.max_depth && !node.children.empty() && !box.empty()) {
      if (thesis_order_) {
        const std::vector<int>& order = table_[node.string[0]];
        for (auto it = order.rbegin(); it != order.rend(); ++it)
          for (int c : node.children)
            if (st.nodes[c].string[0] == *it && !st.nodes[c].estimate) paint(st, c, box, lbox, local, node.escape, nullptr);
      } else {
        for (int c : node.children)
          if (!st.nodes[c].estimate) paint(st, c, box, lbox, local, node.escape, nullptr);
      }
      // Limb estimates: pieces of this node's cell, disjoint from its children.
      for (int c : node.children)
        if (st.nodes[c].estimate) paint(st, c, box, lbox, local, node.escape, nullptr);
    }
    // [5] Add this reflection's own colour (and its escape term below max_depth; for a sampled
    // node, what its mirror reflects, traced).
    const Rgb extra = node.escape - parent_escape;
    std::unique_ptr<RegionLocator> part;  // phong: made at the first partly covered pixel
    for (int j = box.y0; j < box.y1; ++j)
      for (int x = box.x0; x < box.x1; ++x) {
        const float a = cov[size_t(j - box.y0) * box.width() + (x - box.x0)];
        if (a <= 0) continue;
        const Rgb col = node.estimate ? node.estimate_change
                                      : own_at(node, x, j, a >= 1, part) +
                                            (node.sampled ? reflected(node, x, j) - parent_escape : extra);
        for (int c = 0; c < 3; ++c) local[3 * at(j, x) + c] += a * col[c];
      }
    if (cov_out) {  // the base: its coverage over the whole local box, for the overlay
      cov_out->assign(lbox.size(), 0.0f);
      for (int j = box.y0; j < box.y1; ++j)
        for (int x = box.x0; x < box.x1; ++x)
          (*cov_out)[at(j, x)] = cov[size_t(j - box.y0) * box.width() + (x - box.x0)];
    }
  }

  // What a sampled node's mirror reflects at pixel (i, j) (the escape term where its chain
  // misses the whole pixel).
  Rgb reflected(const TreeNode& node, int i, int j) const {
    return mirrors_.pixel_mean(node.string, node.level, node.weight, setup_.pixels, i, j, node.escape);
  }

  // The node's own term at pixel (i, j): flat is constant; phong is the forced chain's shading
  // (chain_colour) averaged over the pixel's part in the node (region/pixel_field_mean.hpp).
  // Where the chain misses at every point tried, its colour at an interior point of the node.
  Rgb own_at(const TreeNode& node, int i, int j, bool covered_whole, std::unique_ptr<RegionLocator>& part) const {
    if (scene_.shading == Shading::kFlat) return node.own;
    const PixelGrid& g = setup_.pixels;
    if (!covered_whole && !part) part = std::make_unique<RegionLocator>(node.paint, g.pixel_size());
    const FieldAt field = [&](Vec2 p, Rgb& c) {
      ChainColour cc;
      if (!chain_colour(scene_, cam_, node.string, setup_.max_depth, p.x, p.y, cc)) return false;
      c = cc.own;
      return true;
    };
    Rgb mean;
    if (pixel_field_mean(field, g, i, j, covered_whole, part.get(), mean)) return mean;
    ChainColour cc;
    const Vec2 p = node.paint.interior_point();
    if (chain_colour(scene_, cam_, node.string, setup_.max_depth, p.x, p.y, cc)) return cc.own;
    return node.own;
  }

  const Scene& scene_;
  Camera cam_;
  MethodSetup setup_;
  RenderRequest req_;
  bool thesis_order_;
  std::vector<std::vector<int>> table_;
  ReflectionTree tree_;
  MirrorSampler mirrors_{scene_, setup_.max_depth};
  std::vector<int> back_to_front_;
};

}  // namespace

void render_mpa(const Scene& scene, const RenderRequest& request, RowSink& sink) {
  Painter(scene, request).render(sink);
}

}  // namespace catoptric
