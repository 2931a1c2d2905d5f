#include "methods/mzm/mzm.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "methods/shared/mirror_sampler.hpp"
#include "region/chain_shading.hpp"
#include "region/reflection_children.hpp"
#include "raster/band_loop.hpp"
#include "methods/shared/region_method.hpp"
#include "region/region_samples.hpp"
#include "core/error.hpp"

namespace catoptric {
namespace {

// A reflection rendered into its own buffer: colours at the samples of `box` (sample grid
// units), valid on `spans` (the samples inside its region).
struct Layer {
  PixelBox box;
  SampleSpans spans;
  std::vector<Rgb> colour;
  size_t at(int r, int c) const { return size_t(r - box.y0) * box.width() + (c - box.x0); }
};

// Distance along `ray` to the sphere's front surface; where the ray just misses (a sample inside
// the region polygon but outside the true outline, within tol) the distance to the ray's
// closest approach, which is where the hit distance tends at the tangent.
double depth_along(const Ray& ray, const Sphere& s) {
  const double t = ray_sphere_front(ray, s.center, s.radius);
  return t != kNoHit ? t : std::max(0.0, dot(s.center - ray.origin, ray.dir));
}

// The node shapes of one sample grid, taken once (the refinement's grid).
struct NodeShape {
  std::vector<Polygon> loops;
  PixelBox box;
};

// A node's open leaves (TreeNode::open_leaves), found by position: they are the cells of one
// grid of leaf-sized rectangles.
class OpenLeaves {
 public:
  explicit OpenLeaves(const std::vector<Box2>& leaves) {
    if (leaves.empty()) return;
    x0_ = leaves[0].lo.x, y0_ = leaves[0].lo.y;
    w_ = leaves[0].hi.x - leaves[0].lo.x, h_ = leaves[0].hi.y - leaves[0].lo.y;
    for (const Box2& l : leaves) keys_.push_back(key(l.center()));
    std::sort(keys_.begin(), keys_.end());
  }
  bool contains(Vec2 p) const {
    return !keys_.empty() && std::binary_search(keys_.begin(), keys_.end(), key(p));
  }

 private:
  std::pair<int64_t, int64_t> key(Vec2 p) const {
    return {int64_t(std::floor((p.y - y0_) / h_)), int64_t(std::floor((p.x - x0_) / w_))};
  }
  double x0_ = 0, y0_ = 0, w_ = 1, h_ = 1;
  std::vector<std::pair<int64_t, int64_t>> keys_;
};

// One sample grid to render on: the band's (N x N a pixel) or the refinement's (4N x 4N), with
// the node shapes taken for it (null: from the regions, per call).
struct SampleGrid {
  const PixelGrid& grid;
  const std::vector<std::vector<NodeShape>>* shapes = nullptr;
};

class ZBufferRenderer {
 public:
  ZBufferRenderer(const Scene& scene, const RenderRequest& req)
      : scene_(scene),
        cam_(scene),
        setup_(method_setup(scene, req)),
        req_(req),
        n_(std::max(1, req.spp)),
        thesis_z_(req.variant(kMzmZ) == "thesis"),
        adaptive_(req.variant(kMzmAa) == "adaptive"),
        samples_(req.width * n_, req.height * n_, cam_.half_width(), cam_.half_height()),
        fine_(req.width * n_ * kMzmRefineFactor, req.height * n_ * kMzmRefineFactor, cam_.half_width(),
              cam_.half_height()) {
    // The z-buffer's picture is its sample grid: a region boundary off by a quarter pixel moves
    // it past a whole row of samples when there are 4 x 4 of them. By default the regions are
    // therefore traced to a quarter of the sample spacing, not of the pixel.
    if (req.tol <= 0) setup_.tol /= n_;
    // No sibling clipping: the z-test decides who hides whom. A reflection under 4 output
    // pixels is not searched for reflections of its own: what its mirror reflects is traced
    // along each sample's mirror ray instead (beyond_, with the levels left).
    TreeOptions to = tree_options(setup_, req, false, "mzm: reflections");
    to.sample_below_area = kSampleBelowPixels * setup_.pixel_area();
    to.search_leaf = Vec2(4 * setup_.tol);  // its samples' spacing, at the default tolerance
    to.keep_open_leaves = true;
    tree_ = build_reflection_tree(scene, to);
    open_.resize(tree_.bases.size());
    for (size_t b = 0; b < tree_.bases.size(); ++b)
      for (const TreeNode& node : tree_.bases[b].nodes) open_[b].emplace_back(node.open_leaves);
    // The refinement renders one pixel at a time: each node's loops and box on the fine grid
    // are taken once here, not per pixel.
    if (adaptive_) {
      fine_shapes_.resize(tree_.bases.size());
      for (size_t b = 0; b < tree_.bases.size(); ++b)
        for (const TreeNode& node : tree_.bases[b].nodes)
          fine_shapes_[b].push_back({node.paint.loops(), region_pixel_box(node.paint, fine_)});
    }
  }

  void render(RowSink& sink) const {
    // About 128 sample rows a band: small nested buffers, enough rows to amortise a band.
    const int band = std::max(1, 128 / n_);
    render_in_bands(
        setup_.pixels.width, setup_.pixels.height, band, req_.threads, req_.progress, "mzm",
        [this](int y0, int rows, double* rgb) { band_rows(y0, rows, rgb); }, sink);
  }

  // Largest memory held by one band's nested buffers at any moment (bytes).
  size_t peak_bytes() const { return peak_.load(); }

 private:
  // The frame buffer of the eye over `clip` (samples of `g`): base spheres in scene order (no
  // sorting: the z-test by eye distance does it), background where none wins.
  std::vector<Rgb> eye_frame(const SampleGrid& g, const PixelBox& clip) const {
    std::vector<Rgb> frame(clip.size(), scene_.background);
    std::vector<double> z(clip.size(), kNoHit);
    for (size_t b = 0; b < tree_.bases.size(); ++b) {
      const Subtree& st = tree_.bases[b];
      if (st.nodes.empty()) continue;
      const Layer base = render_node(g, b, 0, clip, clip.size() * (sizeof(Rgb) + sizeof(double)));
      const Sphere& s = scene_.spheres[st.sphere];
      for_samples(base, [&](int r, int c) {
        const double d = depth_along(cam_.eye_ray(g.grid.x_at(c), g.grid.y_at(r)), s);
        const size_t k = size_t(r - clip.y0) * clip.width() + (c - clip.x0);
        if (d < z[k]) z[k] = d, frame[k] = base.colour[base.at(r, c)];
      });
    }
    return frame;
  }

  // One band: the eye's frame buffer, the N x N box filter, and (adaptive) every pixel whose
  // samples differ by more than kMzmRefineRange rendered again on the fine grid.
  void band_rows(int y0, int rows, double* rgb) const {
    const int W = setup_.pixels.width;
    const PixelBox band{0, y0 * n_, W * n_, (y0 + rows) * n_};
    const std::vector<Rgb> frame = eye_frame({samples_}, band);
    const double inv = 1.0 / (double(n_) * n_);
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < W; ++i) {
        Rgb sum(0.0), lo(HUGE_VAL), hi(-HUGE_VAL);
        for (int b = 0; b < n_; ++b)
          for (int a = 0; a < n_; ++a) {
            const Rgb& c = frame[size_t(j * n_ + b) * band.width() + i * n_ + a];
            sum += c, lo = glm::min(lo, c), hi = glm::max(hi, c);
          }
        sum *= inv;
        const Rgb range = hi - lo;
        if (adaptive_ && std::max({range.x, range.y, range.z}) > kMzmRefineRange) sum = refined_pixel(i, y0 + j);
        double* px = &rgb[(size_t(j) * W + i) * 3];
        px[0] = sum.x, px[1] = sum.y, px[2] = sum.z;
      }
  }

  // Pixel (i, j) as the z-buffer renders it at 4N x 4N samples, box filtered.
  Rgb refined_pixel(int i, int j) const {
    const int f = n_ * kMzmRefineFactor;
    const PixelBox clip{i * f, j * f, (i + 1) * f, (j + 1) * f};
    const std::vector<Rgb> frame = eye_frame({fine_, &fine_shapes_}, clip);
    Rgb sum(0.0);
    for (const Rgb& c : frame) sum += c;
    return sum / double(frame.size());
  }

  template <class F>
  static void for_samples(const Layer& l, F&& f) {
    for (int r = 0; r < l.box.height(); ++r)
      for (auto [c0, c1] : l.spans[r])
        for (int c = c0; c < c1; ++c) f(l.box.y0 + r, c);
  }

  // Node i rendered into a new buffer: its reflections into the mirror's pair (this node's
  // box) with the z-test, then own term + winner (or escape) at its samples. `live` counts the
  // bytes held by the buffers of the ancestors, for the peak-memory figure.
  Layer render_node(const SampleGrid& g, size_t base, int i, const PixelBox& clip, size_t live) const {
    const Subtree& st = tree_.bases[base];
    const TreeNode& node = st.nodes[i];
    const PixelGrid& grid = g.grid;
    Layer out;
    if (g.shapes) {
      const NodeShape& shape = (*g.shapes)[base][size_t(i)];
      out.box = intersect(shape.box, clip);
      region_sample_spans(shape.loops, grid, out.box, out.spans);
    } else {
      out.box = intersect(region_pixel_box(node.paint, grid), clip);
      region_sample_spans(node.paint, grid, out.box, out.spans);
    }
    out.colour.assign(out.box.size(), Rgb(0.0));
    live += out.box.size() * sizeof(Rgb);
    Vec2 fallback{0, 0};
    bool have_fallback = false;
    if (node.sampled) {
      for_samples(out, [&](int r, int c) {
        const double x = grid.x_at(c), y = grid.y_at(r);
        out.colour[out.at(r, c)] =
            own_at(node, x, y, fallback, have_fallback) + traced_below(node, x, y);
      });
      note_peak(live);
      return out;
    }
    std::vector<double> z;  // the mirror's z-buffer, for the next level only
    if (node.level < setup_.max_depth && !node.children.empty() && !out.box.empty()) {
      z.assign(out.box.size(), kNoHit);
      live += out.box.size() * (sizeof(double) + (thesis_z_ ? 0 : sizeof(Ray) + 1));
      std::vector<Ray> rays;  // this node's mirror ray per sample (ray z), shared by children
      std::vector<char> ray_ok;
      if (!thesis_z_) mirror_rays(grid, node, out, rays, ray_ok);
      const Sphere& mirror = scene_.spheres[node.string[0]];
      for (int c : node.children) {
        const Layer child = render_node(g, base, c, out.box, live);
        const Sphere& s = scene_.spheres[st.nodes[c].string[0]];
        const double seed_depth = length(s.center - mirror.center);
        for_samples(child, [&](int r, int col) {
          const size_t k = out.at(r, col);
          const double d = thesis_z_ || !ray_ok[k] ? seed_depth : depth_along(rays[k], s);
          if (d < z[k]) z[k] = d, out.colour[k] = child.colour[child.at(r, col)];
        });
      }
    }
    note_peak(live);
    // Merge: the pair's winners are added to this reflection's own colour. Where none won, in
    // a leaf the child search left open (reflections thinner than its samples, along a
    // mirror's limb), the sample's mirror ray is traced, as in a sampled node; elsewhere the
    // search proved that nothing but the escape lies there.
    const OpenLeaves& open = open_[base][size_t(i)];
    for_samples(out, [&](int r, int c) {
      const size_t k = out.at(r, c);
      const double x = grid.x_at(c), y = grid.y_at(r);
      const Rgb below = !z.empty() && z[k] != kNoHit ? out.colour[k]
                        : open.contains({x, y})      ? traced_below(node, x, y)
                                                     : node.escape;
      out.colour[k] = own_at(node, x, y, fallback, have_fallback) + below;
    });
    return out;
  }

  // What the node's mirror reflects at (x, y), by the ray tracer along the sample's mirror ray
  // with the levels left; the escape term where the chain misses there.
  Rgb traced_below(const TreeNode& node, double x, double y) const {
    Rgb below;
    return mirrors_.at(node.string, node.level, node.weight, {x, y}, below) ? below : node.escape;
  }

  void mirror_rays(const PixelGrid& grid, const TreeNode& node, const Layer& l, std::vector<Ray>& rays,
                   std::vector<char>& ok) const {
    rays.resize(l.box.size());
    ok.assign(l.box.size(), 0);
    for_samples(l, [&](int r, int c) {
      const size_t k = l.at(r, c);
      ok[k] = forced_mirror_ray(scene_, cam_, node.string, {grid.x_at(c), grid.y_at(r)}, rays[k]);
    });
  }

  // Flat: constant. Phong: the forced chain's shading at the sample (chain_colour); where the
  // chain misses (a sample inside the polygon, outside the true region) the shading at a point
  // well inside the region instead.
  Rgb own_at(const TreeNode& node, double x, double y, Vec2& fallback, bool& have) const {
    if (scene_.shading == Shading::kFlat) return node.own;
    ChainColour cc;
    if (chain_colour(scene_, cam_, node.string, setup_.max_depth, x, y, cc)) return cc.own;
    if (!have) fallback = node.paint.interior_point(), have = true;
    if (chain_colour(scene_, cam_, node.string, setup_.max_depth, fallback.x, fallback.y, cc))
      return cc.own;
    return node.own;
  }

  void note_peak(size_t live) const {
    size_t p = peak_.load();
    while (live > p && !peak_.compare_exchange_weak(p, live)) {
    }
  }

  const Scene& scene_;
  Camera cam_;
  MethodSetup setup_;
  RenderRequest req_;
  int n_;
  bool thesis_z_;
  bool adaptive_;
  PixelGrid samples_;  // the output grid refined N times in each direction
  PixelGrid fine_;     // and kMzmRefineFactor times more, for the pixels refined
  std::vector<std::vector<NodeShape>> fine_shapes_;  // per base subtree, per node
  std::vector<std::vector<OpenLeaves>> open_;        // per base subtree, per node
  ReflectionTree tree_;
  MirrorSampler mirrors_{scene_, setup_.max_depth};
  mutable std::atomic<size_t> peak_{0};
};

}  // namespace

void render_mzm(const Scene& scene, const RenderRequest& request, RowSink& sink) {
  ZBufferRenderer r(scene, request);
  r.render(sink);
  if (request.progress)
    std::fprintf(stderr, "mzm: peak nested buffers %.1f MB per band worker\n",
                 double(r.peak_bytes()) / (1 << 20));
}

}  // namespace catoptric
