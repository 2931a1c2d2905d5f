// Where the level-set tracer's walks start (a change of sign, a point near the curve, a sample
// the loops disagree with) and the fallback from the smooth walk to the lattice walk
// (grid_walk.hpp). The smooth walk itself is level_set_tracer.cpp.
#include <algorithm>
#include <cmath>
#include <functional>

#include "contour/grid_walk.hpp"
#include "contour/level_set_tracer.hpp"

namespace catoptric {

bool LevelSetTracer::walk_from(Vec2 p0, const Vec2* anchor) {
  const size_t before = problems_.size();
  if (!opt_.lattice_only && walk_smooth(p0)) return true;
  if (opt_.lattice_cells == 0) return false;
  if (!walk_lattice(p0, anchor)) return false;
  problems_.resize(before);  // the lattice walk closed the loop the smooth walk could not
  return true;
}

bool LevelSetTracer::walk_lattice(Vec2 p0, const Vec2* anchor, bool anchored_only) {
  const std::function<double(Vec2)> f = [this](Vec2 p) { return eval(p); };
  std::string why;
  std::vector<Vec2> loop;
  const double h0 = lattice_spacing();
  for (double h = h0; h >= h0 / 16; h /= 4) {
    const GridWalkOptions go{h, w_.lo, opt_.point_tol, opt_.lattice_cells};
    // Alone on the lattice, every loop is on one lattice (so they agree with each other) where
    // it can be; a walk after the smooth one failed starts from its sample.
    const auto anchored = [&] { return anchor && grid_walk_from_anchor(f, *anchor, p0, go, loop, why); };
    const auto shared = [&] { return !anchored_only && grid_walk(f, p0, go, loop, why); };
    const bool found = opt_.lattice_only ? shared() || anchored() : anchored() || shared();
    if (!found) continue;
    ++lattice_loops_;
    // A start on a loop closed from elsewhere gives that loop again (not so on a lattice
    // through a sample: its loop is the piece of the region the other lattice bridged).
    if (loop.size() < 3 || (!anchored_only && near_traced(loop[0], 2 * opt_.chord_tol + opt_.point_tol)))
      return true;
    Box2 bb{loop[0], loop[0]};
    for (const Vec2& v : loop) bb.lo = glm::min(bb.lo, v), bb.hi = glm::max(bb.hi, v);
    add_loop(std::move(loop), bb);
    return true;
  }
  const std::string lattice = "; on the lattice: " + why;
  if (opt_.lattice_only || problems_.empty()) problems_.push_back("the lattice walk could not go on" + lattice);
  else problems_.back() += lattice;
  return false;
}

bool LevelSetTracer::trace_from(Vec2 start, double reach) {
  if (near_traced(start, 2 * opt_.chord_tol + opt_.point_tol)) return true;
  Vec2 g;
  eval(start, g);
  if (!(length(g) > 0) || !(std::isfinite(g.x) && std::isfinite(g.y))) return false;
  Vec2 p0;
  if (!solve_on_line(start, normalize(g), reach, p0) || !inside_window(p0)) return false;
  if (near_traced(p0, 2 * opt_.chord_tol + opt_.point_tol)) return true;
  return walk_from(p0);
}

bool LevelSetTracer::trace_between(Vec2 inside, Vec2 outside) {
  // The loops already put both samples on their sides: the pair shows no outline they lack (it
  // knows only its two signs), so the bisection and the walk are not needed.
  if (!loops_.empty() && winding(inside) > 0 && winding(outside) <= 0) return true;
  const double fi = eval(inside), fo = eval(outside);
  if (!(fi < 0 && fo >= 0)) return true;  // no change of sign of this function here
  Vec2 p0;
  if (!bisect_segment(inside, fi, outside, fo, p0)) return false;
  if (near_traced(p0, 2 * opt_.chord_tol + opt_.point_tol)) return true;
  return walk_from(p0, &inside);
}

bool LevelSetTracer::reconcile(Vec2 p, bool inside) {
  return (winding(p) > 0) == inside || reconcile(p);
}

bool LevelSetTracer::reconcile(Vec2 p) {
  const double fp = eval(p);
  const bool in = fp < 0;
  if ((winding(p) > 0) == in) return true;
  // Within the chord tolerance of a traced outline either side is right.
  // (On the lattice alone: within two spacings, where the lattice's loops cut corners.)
  if (near_traced(p, opt_.lattice_only ? 4 * lattice_spacing() : 2 * opt_.chord_tol + opt_.point_tol)) return true;
  // March right from p to the first change of sign.
  const double len = w_.hi.x - p.x;
  const double step_min = std::max(opt_.chord_tol, 1e-9 * scale_);
  double s = 0, fs = fp;
  while (s < len) {
    Vec2 g;
    const double fv = eval(p + Vec2(s, 0), g);
    const double gl = length(g);
    const double jump = std::clamp(std::isfinite(gl) && gl > 0 ? 0.5 * std::fabs(fv) / gl : step_min,
                                   step_min, std::max(step_min, 0.05 * len));
    const double s2 = std::min(len, s + jump);
    const double f2 = eval(p + Vec2(s2, 0));
    if ((f2 < 0) != in) {
      Vec2 q;
      bisect_segment(p + Vec2(s, 0), fv, p + Vec2(s2, 0), f2, q);
      // The sample proves a boundary the loops lack (a hole or a component beside a traced
      // outline, perhaps closer to it than the chord tolerance): trace it unless it is one.
      if (!near_traced(q, 8 * opt_.point_tol) && !walk_from(q, &p)) return false;
      if ((winding(p) > 0) == in) return true;
      // On the lattice, a piece narrower than the spacing (a gap between two parts of the
      // region, a thin part) is bridged or skipped by the loops: its own loop, on a lattice
      // through the sample.
      return opt_.lattice_only && walk_lattice(q, &p, true) && (winding(p) > 0) == in;
    }
    s = s2, fs = f2;
  }
  if (!in) return opt_.lattice_only && walk_lattice(p + Vec2(opt_.chord_tol, 0), &p, true) && winding(p) == 0;
  // Inside up to W's right edge: the outline runs along W from there to its next zero on W.
  std::vector<Vec2> pts;
  Vec2 entry;
  const Vec2 edge{w_.hi.x, p.y};
  if (follow_window(edge, pts, entry)) {
    if (!walk_from(entry, &p)) return false;
  } else {
    // f < 0 all round W: the whole window is inside.
    add_loop({w_.lo, {w_.hi.x, w_.lo.y}, w_.hi, {w_.lo.x, w_.hi.y}}, w_);
  }
  (void)fs;
  return (winding(p) > 0) == in;
}

}  // namespace catoptric
