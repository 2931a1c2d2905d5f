#include "region/reflection_children.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "contour/chain_bounds.hpp"
#include "core/box_pairs.hpp"
#include "core/parallel_for.hpp"
#include "contour/extended_chain.hpp"
#include "region/child_search.hpp"
#include "region/reflection_region.hpp"
#include "region/traced_region.hpp"
#include "scene/camera.hpp"
#include "scene/shading.hpp"

namespace catoptric {
namespace {
double max_channel(const Rgb& c) { return std::max(c.x, std::max(c.y, c.z)); }

// The node's children worth tracing: every other sphere whose subtree can add at least
// `min_contribution` (the rest are counted as pruned); none when the mirror reflects nothing.
// `w` is set to the children's mirror weight.
std::vector<int> worth_tracing(const Scene& scene, const std::vector<int>& parent_string,
                               const Region& parent_region, double weight, int remaining,
                               const ContributionBounds& bounds, double min_contribution,
                               ChildRegionStats& st, double& w) {
  std::vector<int> candidates;
  const Sphere& mirror = scene.spheres[parent_string[0]];
  if (mirror.reflectance == 0 || parent_region.empty()) return candidates;
  st.possible += scene.spheres.size() - 1;
  w = weight * mirror.reflectance;
  for (int x = 0; x < int(scene.spheres.size()); ++x) {
    if (x == parent_string[0]) continue;
    if (max_channel(bounds.child_bound(x, w, remaining)) < min_contribution)
      ++st.pruned_contribution;
    else
      candidates.push_back(x);
  }
  return candidates;
}
}  // namespace

ContributionBounds::ContributionBounds(const Scene& scene, int max_depth) : scene_(scene) {
  subtree_max_.assign(std::max(0, max_depth) + 1, Rgb(0.0));
  for (int L = 0; L < int(subtree_max_.size()); ++L)
    for (const Sphere& s : scene.spheres) {
      const Rgb more = L > 0 ? s.reflectance * glm::max(subtree_max_[L - 1], scene.background) : Rgb(0.0);
      subtree_max_[L] = glm::max(subtree_max_[L], max_surface_term(scene, s) + more);
    }
}

Rgb ContributionBounds::child_bound(int sphere, double weight, int remaining) const {
  const Sphere& s = scene_.spheres[sphere];
  const int L = std::min<int>(remaining, int(subtree_max_.size()));
  const Rgb more = L > 0 ? s.reflectance * glm::max(subtree_max_[L - 1], scene_.background) : Rgb(0.0);
  return weight * glm::max(max_surface_term(scene_, s) + more, scene_.background);
}

bool forced_mirror_ray(const Scene& scene, const Camera& cam, const std::vector<int>& string, Vec2 p,
                       Ray& out) {
  Ray ray = cam.eye_ray(p.x, p.y);
  for (auto it = string.rbegin(); it != string.rend(); ++it) {
    const Sphere& s = scene.spheres[*it];
    const double t = ray_sphere_front(ray, s.center, s.radius);
    if (t == kNoHit) return false;
    const Vec3 hit = ray.origin + t * ray.dir;
    ray = {hit, mirror_bounce(ray.dir, hit, s.center, s.radius).dir};
  }
  out = ray;
  return true;
}

std::vector<int> child_string(int child, const std::vector<int>& parent_string) {
  std::vector<int> s;
  s.reserve(parent_string.size() + 1);
  s.push_back(child);
  s.insert(s.end(), parent_string.begin(), parent_string.end());
  return s;
}

std::vector<ChildRegion> child_regions(const Scene& scene, const Camera& cam,
                                       const std::vector<int>& parent_string,
                                       const Region& parent_region, double weight, int remaining,
                                       const ContributionBounds& bounds, double min_contribution,
                                       double tol, Vec2 leaf, ChildRegionStats* stats,
                                       size_t lattice_cells, const SphereBvh* spheres,
                                       size_t measured_leaves) {
  std::vector<ChildRegion> out;
  ChildRegionStats local;
  ChildRegionStats& st = stats ? *stats : local;
  double w = 0;
  const std::vector<int> candidates =
      worth_tracing(scene, parent_string, parent_region, weight, remaining, bounds, min_contribution, st, w);
  if (candidates.empty()) return out;
  const auto t0 = std::chrono::steady_clock::now();
  const BBox2 pb = parent_region.bbox();
  // The search's leaves are the rectangles of the output pixel grid (from the image's corner),
  // so that a leaf sampled for its colour (a limb estimate) is a pixel's own mean at the build's
  // size; the tracer's window is the search's box.
  // A pixel much larger than the tolerance (a picture drawn far smaller than its scene) is
  // searched in halves, quarters, ...: leaves of at most kMostLeafTols tol, so that the tracer
  // gets its evidence as densely as the tolerance it traces to (at 32 tol it could not always
  // reconcile its loops with the samples). They still tile the pixel exactly.
  while (std::max(leaf.x, leaf.y) > kMostLeafTols * tol) leaf *= 0.5;
  const Box2 around{{pb.x0 - 2 * tol, pb.y0 - 2 * tol}, {pb.x1 + 2 * tol, pb.y1 + 2 * tol}};
  const AlignedBox aligned = aligned_search_box(around, {-cam.half_width(), -cam.half_height()}, leaf);
  const Box2& window = aligned.box;
  const ChainBounds chain_bounds(scene, cam, parent_string);
  const ExtendedChain chain(scene, cam, parent_string);
  // The mask over the parent's own box: the aligned one is up to twice as wide, and a cell
  // beyond the mask's box is judged by the mask's edge cells, which is conservative.
  const RegionMask mask(parent_region, around, std::min(leaf.x, leaf.y));
  const ChildSearch search = search_children(chain_bounds, chain, window, candidates, leaf, &mask,
                                             kCrowdedCandidates, spheres, aligned.root);
  st.culled += candidates.size() - search.candidates.size();
  st.cells += search.cells;
  std::vector<Box2> measured;  // the leaves of candidates left to be measured, or traced empty
  for (const CandidateEvidence& e : search.candidates) {
    st.unresolved += e.unresolved;
    if (e.inside.empty() && e.crossings.empty()) continue;
    if (measured_leaves > 0 && !e.seen_beyond_leaves && e.seen_leaves.size() <= measured_leaves) {
      ++st.measured;
      measured.insert(measured.end(), e.seen_leaves.begin(), e.seen_leaves.end());
      continue;
    }
    ++st.candidates;
    TracedRegion tr = trace_region(chain, e, window, parent_region.grid(), tol, lattice_cells);
    require_certified(tr, format_reflection_string(scene, child_string(e.sphere, parent_string)));
    if (tr.lattice_loops > 0 || tr.retraced_on_lattice) ++st.lattice;
    Region r = tr.region.intersect(parent_region);
    if (r.empty()) {
      // Seen, but its region is thinner than the tracer's tolerance (a sliver along the
      // mirror's limb, where the samples that showed it lie just outside the chain's domain):
      // where the search saw it is sampled, as for a measured candidate.
      ++st.empty;
      measured.insert(measured.end(), e.seen_leaves.begin(), e.seen_leaves.end());
      continue;
    }
    out.push_back({e.sphere, std::move(r), max_channel(bounds.child_bound(e.sphere, w, remaining))});
  }
  // An open leaf is handed on only if a candidate unresolved there was not traced to a region:
  // the samples there that reach a built child are not counted (its traced region holds them),
  // and the search certified every other candidate absent, so where all of a leaf's unresolved
  // candidates were built its samples could only show the node's own colour.
  std::vector<bool> built(scene.spheres.size(), false);
  for (const ChildRegion& c : out) built[size_t(c.sphere)] = true;
  std::set<std::array<double, 4>> handed;
  const auto key = [](const Box2& b) { return std::array<double, 4>{b.lo.x, b.lo.y, b.hi.x, b.hi.y}; };
  std::vector<size_t> dropped;
  // A leaf that kept only the number of its unresolved spheres (more than kListedOpen) is
  // always handed on. Almost always some of them were not built; where all were, sampling it
  // costs time, not accuracy, since its samples in built children are not counted and every
  // other candidate there is certified absent.
  for (size_t i = 0; i < search.open_leaves.size(); ++i) {
    bool needed = search.open_unlisted[i] > 0;
    for (size_t j = search.open_begin[i]; j < search.open_begin[i + 1] && !needed; ++j)
      needed = !built[size_t(search.open_spheres[j])];
    if (!needed) {
      dropped.push_back(i);
      continue;
    }
    st.unresolved_leaves.push_back(search.open_leaves[i]);
    if (!measured.empty()) handed.insert(key(search.open_leaves[i]));
  }
  for (const Box2& b : measured)
    if (handed.insert(key(b)).second) st.unresolved_leaves.push_back(b);
  for (size_t i : dropped)
    if (measured.empty() || !handed.count(key(search.open_leaves[i]))) st.built_leaves.push_back(search.open_leaves[i]);
  st.trace_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<ChildRegion> child_regions_exhaustive(const Scene& scene, const Camera& cam,
                                       const std::vector<int>& parent_string,
                                       const Region& parent_region, double weight, int remaining,
                                       const ContributionBounds& bounds, double min_contribution,
                                       double tol, ChildRegionStats* stats) {
  std::vector<ChildRegion> out;
  ChildRegionStats local;
  ChildRegionStats& st = stats ? *stats : local;
  double w = 0;
  const std::vector<int> candidates =
      worth_tracing(scene, parent_string, parent_region, weight, remaining, bounds, min_contribution, st, w);
  const BBox2 pb = parent_region.bbox();
  const BBox2 win{pb.x0 - 2 * tol, pb.y0 - 2 * tol, pb.x1 + 2 * tol, pb.y1 + 2 * tol};
  for (int x : candidates) {
    RegionStats rs;
    const auto t0 = std::chrono::steady_clock::now();
    Region r = reflection_region(scene, cam, child_string(x, parent_string), win, parent_region.grid(),
                                 tol, &rs);
    st.trace_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++st.candidates;
    r = r.intersect(parent_region);
    if (r.empty()) {
      ++st.empty;
      continue;
    }
    out.push_back({x, std::move(r), max_channel(bounds.child_bound(x, w, remaining))});
  }
  return out;
}

namespace {
// The pairs (a < b) of regions whose boxes meet (closed, as BBox2::overlaps), in (a, b) order.
std::vector<std::pair<size_t, size_t>> meeting_regions(const std::vector<BBox2>& box) {
  std::vector<NumberedBox<2>> boxes;
  for (size_t k = 0; k < box.size(); ++k)
    if (!box[k].empty()) boxes.push_back({{box[k].x0, box[k].y0}, {box[k].x1, box[k].y1}, k});
  return meeting_boxes(boxes);
}
}  // namespace

std::vector<Region> hidden_by_siblings(const Scene& scene, const Camera& cam,
                                       const std::vector<int>& parent_string,
                                       const std::vector<ChildRegion>& children, int threads) {
  std::vector<Region> hidden;
  std::vector<BBox2> box;
  for (const ChildRegion& c : children) hidden.emplace_back(c.region.grid()), box.push_back(c.region.bbox());
  const std::vector<std::pair<size_t, size_t>> pairs = meeting_regions(box);
  // Each pair's overlap pieces and which of the two each hides, on the worker threads; then the
  // pieces united in pair order, so the regions are the same for any thread count.
  struct Hidden {
    size_t back;
    Region piece;
  };
  std::vector<std::vector<Hidden>> found(pairs.size());
  parallel_for(pairs.size(), threads, [&](size_t k) {
    const auto [a, b] = pairs[k];
    const Region overlap = children[a].region.intersect(children[b].region);
    for (Region& piece : overlap.components()) {
      Ray ray;
      if (!forced_mirror_ray(scene, cam, parent_string, piece.interior_point(), ray)) continue;
      const Sphere& sa = scene.spheres[children[a].sphere];
      const Sphere& sb = scene.spheres[children[b].sphere];
      const double ta = ray_sphere_front(ray, sa.center, sa.radius);
      const double tb = ray_sphere_front(ray, sb.center, sb.radius);
      if (ta == kNoHit && tb == kNoHit) continue;
      found[k].push_back({ta <= tb ? b : a, std::move(piece)});
    }
  });
  for (const std::vector<Hidden>& f : found)
    for (const Hidden& h : f) hidden[h.back] = hidden[h.back].unite(h.piece);
  return hidden;
}

void subtract_hidden_by_siblings(const Scene& scene, const Camera& cam,
                                 const std::vector<int>& parent_string,
                                 std::vector<ChildRegion>& children, int threads) {
  const std::vector<Region> hidden = hidden_by_siblings(scene, cam, parent_string, children, threads);
  for (size_t i = 0; i < children.size(); ++i)
    children[i].region = children[i].region.subtract(hidden[i]);
}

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

std::vector<VisibleBase> visible_bases(const Scene& scene, const std::vector<Region>& outlines, const Region& image,
                                       int threads) {
  const std::vector<int> order = base_sphere_order(scene);
  std::vector<Region> outline(order.size(), Region(image.grid()));
  std::vector<BBox2> box(order.size());
  parallel_for(order.size(), threads, [&](size_t k) {
    outline[k] = outlines[size_t(order[k])].intersect(image);
    box[k] = outline[k].bbox();
  });
  // Each sphere's front list in front-to-back order, as a scan of every earlier sphere makes it
  // (the pairs come in (j, k) order).
  std::vector<std::vector<size_t>> front_of(order.size());
  for (const auto& [j, k] : meeting_regions(box)) front_of[k].push_back(j);
  std::vector<VisibleBase> out(order.size());
  parallel_for(order.size(), threads, [&](size_t k) {
    out[k].sphere = order[k];
    if (outline[k].empty()) {
      out[k].visible = Region(image.grid());
      return;
    }
    std::vector<const Region*> front;
    for (size_t j : front_of[k]) front.push_back(&outline[j]);
    out[k].visible = outline[k].subtract_all(front);
  });
  return out;
}

}  // namespace catoptric
