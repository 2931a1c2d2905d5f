#include "region/traced_region.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "contour/level_set_tracer.hpp"
#include "core/error.hpp"
#include "core/parallel_for.hpp"

namespace catoptric {

namespace {

struct Pass {
  std::vector<std::vector<Vec2>> loops;
  std::vector<std::string> problems;
  size_t lattice_loops = 0;
};

// One tracing of the evidence: a walk from every change of sign, then every sample reconciled.
Pass trace_pass(const LevelSetFunction& f, const LevelSetSign& sign, const CandidateEvidence& e,
                const Box2& outer, const LevelSetOptions& opt) {
  LevelSetTracer tracer(f, outer, opt, sign);
  for (const auto& [in, outside] : e.crossings) tracer.trace_between(in, outside);
  size_t unreconciled = 0;
  // The search classified every sample with the exact chain (child_search.hpp), as f does.
  for (const Vec2& p : e.inside)
    if (!tracer.reconcile(p, true)) ++unreconciled;
  for (const Vec2& p : e.outside)
    if (!tracer.reconcile(p, false)) ++unreconciled;
  Pass out{tracer.loops(), tracer.problems(), tracer.lattice_loops()};
  if (unreconciled > 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%zu samples disagree with the traced outline", unreconciled);
    out.problems.push_back(buf);
  }
  return out;
}

}  // namespace

TracedRegion trace_region(const ExtendedChain& chain, const CandidateEvidence& e, const Box2& window,
                          const Grid& grid, double tol, size_t lattice_cells) {
  TracedRegion out;
  out.region = Region(grid);
  if (e.inside.empty() && e.crossings.empty()) return out;
  LevelSetOptions opt;
  // The forest fits its cubics to the curve the chords cut short (methods/ctm/shared_chains.hpp),
  // and its model of that curve is off by a share of the chords' sagitta: finer chords than the
  // lattice's spacing, which stays tol / 4 (kTracedChordTols above).
  opt.chord_tol = kTracedChordTols * tol;
  opt.lattice_spacing = tol / 4;
  opt.point_tol = 1e-4 * tol;
  opt.lattice_cells = lattice_cells;
  const int sphere = e.sphere;
  // The window is part of the level set (its signed distance in the max), so the outline runs
  // along it like any other piece; the tracer's own window, a little larger, is never met.
  const Vec2 c = window.center(), h = window.half();
  // The window's signed distance per axis (outside where positive).
  const auto past_window = [c, h](Vec2 p) { return Vec2(std::fabs(p.x - c.x) - h.x, std::fabs(p.y - c.y) - h.y); };
  const LevelSetFunction f = [&chain, sphere, c, past_window](Vec2 p, Vec2& g) {
    double v = chain.outline(p, sphere, g);
    const Vec2 w = past_window(p);
    if (w.x > v && w.x >= w.y) v = w.x, g = {p.x > c.x ? 1.0 : -1.0, 0.0};
    else if (w.y > v) v = w.y, g = {0.0, p.y > c.y ? 1.0 : -1.0};
    return v;
  };
  // f's sign alone: the largest of terms is negative exactly where each is.
  const LevelSetSign sign = [&chain, sphere, past_window](Vec2 p) {
    const Vec2 w = past_window(p);
    return std::max({chain.outline_sign(p, sphere), w.x, w.y});
  };
  const Box2 outer{c - 1.1 * h - Vec2(tol), c + 1.1 * h + Vec2(tol)};
  Pass pass = trace_pass(f, sign, e, outer, opt);
  // Loops that disagree with the samples, or a walk that found no way on: the whole region
  // again on one lattice (contour/grid_walk.hpp), whose loops agree with each other by
  // construction; where they still disagree (a part narrower than the spacing), on a lattice
  // four times finer.
  if (!pass.problems.empty() && lattice_cells > 0) {
    opt.lattice_only = true;
    std::string why;
    for (double h = tol / 4; h >= tol / 64; h /= 4) {
      opt.lattice_spacing = h;
      Pass again = trace_pass(f, sign, e, outer, opt);
      if (again.problems.empty()) {
        pass = std::move(again);
        out.retraced_on_lattice = true;
        break;
      }
      why = again.problems.front();
    }
    if (!out.retraced_on_lattice) pass.problems.push_back("and on the lattice alone: " + why);
  }
  out.problems = std::move(pass.problems);
  out.lattice_loops = pass.lattice_loops;
  // Where the outline runs along the parent's outline it is pushed `tol` outwards: the caller
  // clips the region with the parent's polygon, which then alone decides the outline there (two
  // approximations of one curve would leave slivers between them).
  for (auto& loop : pass.loops)
    for (Vec2& v : loop) {
      Vec2 g;
      int active = -1;
      chain.outline(v, sphere, g, &active);
      if (active >= 0 && length(g) > 0) v += tol * normalize(g);
    }
  out.region = Region::from_oriented_loops(grid, pass.loops);
  return out;
}

void require_certified(const TracedRegion& region, const std::string& string) {
  if (region.problems.empty()) return;
  std::string why = region.problems.front();
  if (region.problems.size() > 1) why += " (and " + std::to_string(region.problems.size() - 1) + " more)";
  throw UncertifiedError("cannot certify the region of " + string + ": " + why);
}

std::vector<Region> base_regions(const Scene& scene, const Camera& camera, const Box2& window,
                                 const Grid& grid, double tol, size_t lattice_cells, int threads) {
  const ChainBounds bounds(scene, camera, {});
  const ExtendedChain chain(scene, camera, {});
  std::vector<int> all(scene.spheres.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  // On the output pixels, as a node's search (reflection_children.hpp; cut from the window
  // itself, its leaves came out half a pixel across). The tracer keeps the window, so evidence
  // inside the aligned box but outside the window is dropped: there f >= 0 by the window's term.
  const AlignedBox aligned =
      aligned_search_box(window, {-camera.half_width(), -camera.half_height()}, Vec2(4 * tol));
  ChildSearch search = search_children(bounds, chain, aligned.box, all, Vec2(4 * tol), nullptr, kCrowdedCandidates,
                                       nullptr, aligned.root);
  const auto in_window = [&window](Vec2 p) {
    return p.x >= window.lo.x && p.x <= window.hi.x && p.y >= window.lo.y && p.y <= window.hi.y;
  };
  for (CandidateEvidence& e : search.candidates) {
    std::erase_if(e.inside, [&](Vec2 p) { return !in_window(p); });
    std::erase_if(e.crossings, [&](const std::pair<Vec2, Vec2>& c) { return !in_window(c.first); });
  }
  std::erase_if(search.candidates, [](const CandidateEvidence& e) { return e.inside.empty() && e.crossings.empty(); });
  std::vector<Region> out(scene.spheres.size(), Region(grid));
  // Each outline on its own (worker threads); the first that cannot be certified, in sphere
  // order, is the error.
  std::vector<std::exception_ptr> errors(search.candidates.size());
  parallel_for(search.candidates.size(), threads, [&](size_t i) {
    const CandidateEvidence& e = search.candidates[i];
    try {
      TracedRegion tr = trace_region(chain, e, window, grid, tol, lattice_cells);
      require_certified(tr, scene.spheres[size_t(e.sphere)].name);
      out[size_t(e.sphere)] = std::move(tr.region);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  });
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace catoptric
