#include "methods/spa/spa.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "core/parallel_for.hpp"
#include "core/progress.hpp"
#include "methods/spa/spa_edges.hpp"
#include "raster/pixel_render.hpp"
#include "methods/shared/limb_estimates.hpp"
#include "region/pixel_field_mean.hpp"
#include "region/region_locator.hpp"
#include "region/chain_shading.hpp"
#include "region/prune_budget.hpp"
#include "methods/shared/mirror_sampler.hpp"
#include "region/reflection_children.hpp"
#include "region/traced_region.hpp"
#include "methods/shared/region_method.hpp"

namespace catoptric {
namespace {

// Rows per band: the sink gets this many rows at a time. Small enough that the first rows leave
// long before the page is computed; large enough that per-band bookkeeping (visiting the active
// list, one coverage sweep per node) stays a small part of the work.
constexpr int kBandRows = 8;
constexpr double kMinContribution = 0.5 / 255;  // as the CTM: half a grey level

struct Node {
  std::vector<int> string;  // S0 first
  int level = 0;
  double weight = 1;       // product of the mirrors' reflectances (S1 .. Sn)
  Rgb escape{0.0};         // weight * K(S0) * background where S0's mirror ray escapes
  Rgb parent_escape{0.0};  // the parent's escape (the background for a base sphere)
  Rgb colour{0.0};         // flat: own + escape - parent_escape, the additive term
  Rgb last{0.0};           // phong: the last colour computed, for pixels the chain misses
  Region visible;          // held from creation until activation
  RowEdges edges;          // from activation until retirement
  std::unique_ptr<RegionLocator> part;  // phong: the region's polygon, for partly covered pixels
  int top_row = 0, bottom_row = 0;
  size_t vertices = 0;  // as counted in the pending total
  bool sampled = false;  // under 4 pixels: not searched; its mirror's rays traced (mirror_sampler.hpp)
  bool estimate = false;  // a limb estimate: adds `colour` (its measured change) over its region
};
using NodePtr = std::unique_ptr<Node>;

class Sweep {
 public:
  Sweep(const Scene& scene, const RenderRequest& req, RowSink& sink, SpaStats& stats)
      : scene_(scene),
        cam_(scene),
        grid_(cam_.half_height()),
        pix_(req.width, req.height, cam_.half_width(), cam_.half_height()),
        sink_(sink),
        st_(stats),
        depth_(req.max_depth >= 0 ? req.max_depth : scene.max_depth),
        bounds_(scene, depth_),
        min_area_(pix_.pixel_extent().x * pix_.pixel_extent().y),
        budget_(pix_.pixel_extent(), pix_.corner()),
        phong_(scene.shading == Shading::kPhong),
        progress_(req.progress),
        threads_(resolve_threads(req.threads)),
        acc_(req.width, kBandRows) {
    tol_ = req.tol > 0 ? req.tol : default_region_tol(scene, pix_);
    st_ = SpaStats{};
    st_.band_rows = kBandRows;
    st_.tol = tol_;
  }

  void run() {
    const auto t0 = std::chrono::steady_clock::now();
    Progress progress("spa", pix_.height, progress_);
    build_base();
    band_.resize(size_t(kBandRows) * pix_.width * 3);
    for (int r0 = 0; r0 < pix_.height; r0 += kBandRows) {
      const int rows = std::min(kBandRows, pix_.height - r0);
      band_first_ = r0;
      std::vector<NodePtr> starting;
      while (!buckets_.empty() && buckets_.begin()->first < r0 + rows) {
        for (NodePtr& n : buckets_.begin()->second) {
          pending_vertices_ -= n->vertices;
          starting.push_back(std::move(n));
        }
        buckets_.erase(buckets_.begin());
      }
      activate(std::move(starting), r0 + rows);
      note_peaks();
      render_band(r0, rows);
      retire(r0 + rows);
      progress.update(r0 + rows);
    }
    progress.finish();
    st_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  // Base spheres front to back; each one's visible region is its outline minus those in front.
  void build_base() {
    const double m = pix_.pixel_size();  // a pixel of margin so edge pixels are fully covered
    const Box2 win{{-cam_.half_width() - m, -cam_.half_height() - m}, {cam_.half_width() + m, cam_.half_height() + m}};
    const Region image = Region::rectangle(grid_, win.lo.x, win.lo.y, win.hi.x, win.hi.y);
    const std::vector<Region> regions = base_regions(scene_, cam_, win, grid_, tol_, kDefaultLatticeCells, threads_);
    for (VisibleBase& base : visible_bases(scene_, regions, image, threads_)) {
      if (base.visible.empty()) continue;
      NodePtr n = make_node({base.sphere}, nullptr, std::move(base.visible));
      if (!on_raster(*n)) continue;
      ++st_.nodes_created;
      to_bucket(std::move(n));
    }
  }

  NodePtr make_node(std::vector<int> string, const Node* parent, Region visible) {
    auto n = std::make_unique<Node>();
    n->string = std::move(string);
    n->level = int(n->string.size()) - 1;
    const Sphere& s0 = scene_.spheres[n->string[0]];
    n->weight = parent ? parent->weight * scene_.spheres[parent->string[0]].reflectance : 1.0;
    if (n->level < depth_ && s0.reflectance > 0)
      n->escape = n->weight * s0.reflectance * scene_.background;
    n->parent_escape = parent ? parent->escape : scene_.background;
    // The additive tree: summed over the nodes covering a point, the escape terms telescope to
    // the deepest node's, so a pixel shows background + chain + the deepest escape (as rt).
    n->colour = n->weight * s0.color + n->escape - n->parent_escape;
    n->last = n->colour;
    const BBox2 b = visible.bbox();
    n->top_row = int(std::floor(pix_.row_of(b.y1)));
    n->bottom_row = int(std::floor(pix_.row_of(b.y0)));
    n->vertices = visible.vertex_count();
    n->visible = std::move(visible);
    return n;
  }

  // A new node waits in the bucket of its top row. False for a node off the raster (its
  // children would be too).
  bool on_raster(const Node& n) const { return n.top_row < pix_.height && n.bottom_row >= 0; }
  void to_bucket(NodePtr n) {
    pending_vertices_ += n->vertices;
    buckets_[n->top_row].push_back(std::move(n));
  }

  // The visible regions of a node's children, traced only now that it is active: clipped to
  // its visible region, minus the overlap pieces where a sibling in front hides them (exact per
  // piece). Reads only the node and the scene, so the nodes of one wave run on worker threads.
  struct Child {
    int sphere;
    Region visible;
    double area, bound;
  };
  struct Children {
    std::vector<Child> visible;
    ChildRegionStats cs;
    size_t hidden = 0;
  };
  Children trace_children(const Node& n) const {
    Children out;
    std::vector<ChildRegion> cands =
        child_regions(scene_, cam_, n.string, n.visible, n.weight, depth_ - n.level - 1, bounds_,
                      kMinContribution, tol_, pix_.pixel_extent(), &out.cs, kDefaultLatticeCells, &spheres_,
                      kMeasureBelowPixels);
    subtract_hidden_by_siblings(scene_, cam_, n.string, cands);
    for (size_t i = 0; i < cands.size(); ++i) {
      Region& visible = cands[i].region;
      if (visible.empty()) {
        ++out.hidden;
        continue;
      }
      const double area = visible.area();
      out.visible.push_back({cands[i].sphere, std::move(visible), area, cands[i].bound});
    }
    return out;
  }

  // Activates the nodes starting in the band that ends before `band_end`. Their children are
  // traced (one wave of nodes at a time, in parallel); a child that starts in this band too
  // joins the next wave, recursively down to the maximum depth (thesis 7.3). Results are taken
  // in node order, so the picture does not depend on the thread count.
  void activate(std::vector<NodePtr> wave, int band_end) {
    while (!wave.empty()) {
      std::vector<Children> children(wave.size());
      // The largest regions first: their searches are the longest.
      const auto work = [&](size_t i) { return wave[i]->estimate ? 0.0 : wave[i]->visible.bbox().area(); };
      parallel_for_largest_first(wave.size(), threads_, work, [&](size_t i) {
        Node& n = *wave[i];
        if (n.level >= depth_ || n.estimate) return;
        // Under 4 pixels: what its mirror reflects is traced per pixel instead of searched.
        n.sampled = scene_.spheres[n.string[0]].reflectance > 0 && n.visible.area() < kSampleBelowPixels * min_area_;
        if (!n.sampled) children[i] = trace_children(n);
      });
      std::vector<NodePtr> next;
      std::vector<std::vector<const Node*>> built(wave.size());  // each node's children, for its cell
      for (size_t i = 0; i < wave.size(); ++i) {
        Node& n = *wave[i];
        Children& ch = children[i];
        ++st_.nodes_activated;
        st_.last_activation_row = band_first_;
        st_.candidates_traced += ch.cs.candidates;
        st_.pruned_contribution += ch.cs.pruned_contribution;
        st_.hidden += ch.cs.empty + ch.hidden;

        st_.trace_seconds += ch.cs.trace_seconds;
        for (auto& [sphere, region, area, bound] : ch.visible) {
          // Under a pixel: its parent's escape colour stands in, while the pixel budget lasts
          // (in wave order, so the picture does not depend on the thread count).
          if (area < min_area_ && budget_.try_leave_out(region.bbox(), area, bound)) {
            ++st_.pruned_area;
            continue;
          }
          NodePtr c = make_node(child_string(sphere, n.string), &n, std::move(region));
          if (!on_raster(*c)) continue;
          ++st_.nodes_created;
          built[i].push_back(c.get());
          queue(std::move(c), band_end, next);
        }
      }
      // The open leaves of each node's search, sampled in its cell (methods/shared/limb_estimates.hpp),
      // on the workers; every one is kept (a picture, not a file: see the reflection tree's).
      std::vector<std::vector<LimbEstimate>> estimates(wave.size());
      const auto leaves = [&](size_t i) { return double(children[i].cs.unresolved_leaves.size()); };
      parallel_for_largest_first(wave.size(), threads_, leaves, [&](size_t i) {
        if (!children[i].cs.unresolved_leaves.empty())
          estimates[i] = estimate_limb(*wave[i], built[i], children[i].cs.unresolved_leaves);
      });
      for (size_t i = 0; i < wave.size(); ++i) {
        Node& n = *wave[i];
        for (LimbEstimate& e : estimates[i]) {
          NodePtr c = make_node(n.string, &n, std::move(e.region));
          c->level = n.level + 1;
          c->estimate = true;
          c->colour = c->last = e.change;
          if (!on_raster(*c)) continue;
          ++st_.estimates;
          queue(std::move(c), band_end, next);
        }
        if (phong_) {  // a first colour for pixels where the chain misses before it ever hits
          ChainColour cc;
          const Vec2 p = n.visible.interior_point();
          if (chain_colour(scene_, cam_, n.string, depth_, p.x, p.y, cc))
            n.last = cc.own + cc.escape - n.parent_escape;
        }
        n.edges = RowEdges(n.visible, pix_);
        if (phong_) n.part = std::make_unique<RegionLocator>(n.visible, pix_.pixel_size());
        n.visible = Region();  // the polygon is now only its edge table
        active_.push_back(std::move(wave[i]));
      }
      wave = std::move(next);
    }
  }

  // A new node joins this band's next wave, or waits in the bucket of its top row.
  void queue(NodePtr c, int band_end, std::vector<NodePtr>& next) {
    if (c->top_row < band_end)
      next.push_back(std::move(c));
    else
      to_bucket(std::move(c));
  }

  // The node's cell (its visible region minus its built children's) sampled over `leaves`.
  std::vector<LimbEstimate> estimate_limb(const Node& n, const std::vector<const Node*>& built,
                                          const std::vector<Box2>& leaves) const {
    std::vector<int> spheres;
    std::vector<const Region*> regions;
    for (const Node* c : built) spheres.push_back(c->string[0]), regions.push_back(&c->visible);
    const Region cell = n.visible.subtract_all(regions);
    return limb_estimates(mirrors_, {n.string, n.level, n.weight, spheres}, cell, leaves,
                          CellShading::from_chain());
  }

  // Background plus, from each active node, coverage times its additive colour. Each pixel of
  // the band is written to the sink once.
  void render_band(int r0, int rows) {
    const Rgb bg = scene_.background;
    const int w = pix_.width;
    for (size_t k = 0; k < size_t(rows) * w; ++k)
      band_[3 * k] = bg.x, band_[3 * k + 1] = bg.y, band_[3 * k + 2] = bg.z;
    for (NodePtr& n : active_) {
      n->edges.add_band(acc_, r0);
      acc_.sweep([&](int r, int c, double cov) {
        if (r >= rows) return;  // the last band may be short
        const Rgb col = n->sampled                 ? sampled_colour(*n, r0 + r, c, cov)
                        : phong_ && !n->estimate ? shade(*n, r0 + r, c, cov)
                                                 : n->colour;
        double* p = &band_[(size_t(r) * w + c) * 3];
        p[0] += cov * col.x, p[1] += cov * col.y, p[2] += cov * col.z;
      });
    }
    sink_.rows(r0, rows, band_.data());
    if (st_.rows_emitted == 0) st_.activated_before_first_row = st_.nodes_activated;
    st_.rows_emitted += rows;
  }

  // Phong: the chain's own colour averaged over the pixel's part in the node, covered `cov`
  // (region/pixel_field_mean.hpp). Where the forced chain misses at every point tried, the
  // node's last colour stands in: such a pixel is only partly covered, and the neighbouring
  // colour is within the field's variation.
  Rgb shade(Node& n, int row, int col, double cov) {
    const FieldAt field = [&](Vec2 p, Rgb& c) {
      ChainColour cc;
      if (!chain_colour(scene_, cam_, n.string, depth_, p.x, p.y, cc)) return false;
      c = cc.own + cc.escape - n.parent_escape;
      return true;
    };
    Rgb mean;
    if (pixel_field_mean(field, pix_, col, row, cov >= 1, n.part.get(), mean)) n.last = mean;
    return n.last;
  }

  // A sampled node at the pixel: its own term (flat, or phong over the pixel) plus what its
  // mirror reflects there, traced, in place of its escape term.
  Rgb sampled_colour(Node& n, int row, int col, double cov) {
    const Rgb shown = phong_ ? shade(n, row, col, cov) : n.colour;  // own + escape - parent's escape
    return shown - n.escape + mirrors_.pixel_mean(n.string, n.level, n.weight, pix_, col, row, n.escape);
  }

  // Nodes whose region ends above `band_end` are finished: their edge tables are freed.
  void retire(int band_end) {
    const size_t before = active_.size();
    std::erase_if(active_, [&](const NodePtr& n) { return n->bottom_row < band_end; });
    st_.nodes_retired += before - active_.size();
  }

  void note_peaks() {
    size_t vertices = 0;
    for (const NodePtr& n : active_) vertices += n->edges.vertex_count();
    size_t pending = 0;
    for (const auto& [row, nodes] : buckets_) pending += nodes.size();
    st_.active_nodes = active_.size();
    st_.resident_nodes = active_.size() + pending;
    st_.resident_vertices = vertices + pending_vertices_;
    st_.peak_active_nodes = std::max(st_.peak_active_nodes, st_.active_nodes);
    st_.peak_resident_nodes = std::max(st_.peak_resident_nodes, st_.resident_nodes);
    st_.peak_active_vertices = std::max(st_.peak_active_vertices, vertices);
    st_.peak_resident_vertices = std::max(st_.peak_resident_vertices, st_.resident_vertices);
  }

  const Scene& scene_;
  Camera cam_;
  Grid grid_;
  PixelGrid pix_;
  RowSink& sink_;
  SpaStats& st_;
  int depth_;
  ContributionBounds bounds_;
  SphereBvh spheres_{scene_.spheres};  // for the search's crowded leaves
  MirrorSampler mirrors_{scene_, depth_};
  double min_area_;
  PruneBudget budget_;
  bool phong_;
  bool progress_;
  int threads_;
  double tol_ = 0;
  int band_first_ = 0;
  std::map<int, std::vector<NodePtr>> buckets_;  // the Y-buckets: top row -> nodes starting there
  std::vector<NodePtr> active_;
  size_t pending_vertices_ = 0;
  raster::CoverageAccumulator acc_;
  std::vector<double> band_;
};

}  // namespace

void render_spa_stats(const Scene& scene, const RenderRequest& request, RowSink& sink,
                      SpaStats& stats) {
  Sweep(scene, request, sink, stats).run();
}

void render_spa(const Scene& scene, const RenderRequest& request, RowSink& sink) {
  SpaStats stats;
  render_spa_stats(scene, request, sink, stats);
}

}  // namespace catoptric
