// Traces the boundary of { p in W : f(p) < 0 } for a continuous, piecewise smooth f and a box
// window W, as closed polygons with the region on their left (outer loops counter-clockwise,
// holes clockwise), every vertex on the true boundary and every chord within `chord_tol` of it.
//
// A walk is a predictor-corrector: a step of length h along the tangent (bent by the last
// step's curvature), then a safeguarded Newton solve of f = 0 along the normal line (Newton
// steps with the gradient from forward differentiation, inside a bracket that falls back to
// bisection where f is not smooth: the grazing kinks of an extended chain). A step is accepted
// when the curve's distance from the chord's midpoint is within chord_tol and the tangent turns
// by less than max_turn; h is halved or grown accordingly. Where the walk reaches W's boundary it
// follows W counter-clockwise to the next zero of f on it and walks on from there. A loop
// closes when a step passes over its start.
//
// Starting points come from the caller (the certified cell search, region/child_search.hpp);
// a start lying on a loop already traced is skipped.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "contour/reflection_field.hpp"
#include "core/loop_strips.hpp"
#include "core/vec.hpp"

namespace catoptric {

// f at p, with its gradient.
using LevelSetFunction = std::function<double(Vec2 p, Vec2& gradient)>;
// A value with f's sign at p (negative exactly where f is), for the questions that ask only
// that: cheaper where f's gradient costs as much again as its value.
using LevelSetSign = std::function<double(Vec2 p)>;

// The lattice's cell budget per loop by default (LevelSetOptions::lattice_cells).
inline constexpr size_t kDefaultLatticeCells = size_t(1) << 22;

struct LevelSetOptions {
  double chord_tol = 1e-4;   // largest distance of the curve from a chord
  double point_tol = 1e-9;   // largest distance of a vertex from the curve (along the normal)
  double max_turn = 0.5;     // radians the tangent may turn per step
  size_t max_points = 50000;
  // Where the walk cannot go on (a corner or cusp it cannot resolve, no gradient, no closing),
  // the loop is followed instead by signs on a lattice of spacing chord_tol (grid_walk.hpp),
  // then chord_tol / 4 and / 16 where the region is thinner than that; a loop may pass through
  // at most this many cells. 0: no fallback, and the walk's failure is a problem.
  size_t lattice_cells = kDefaultLatticeCells;
  // Every loop on the lattice, none by the smooth walk: the second try of a region whose smooth
  // loops disagree with its samples (region/traced_region.hpp).
  bool lattice_only = false;
  double lattice_spacing = 0;  // the lattice's first spacing; 0: chord_tol
};

class LevelSetTracer {
 public:
  // `sign`, if given, answers every question about f's sign alone (see LevelSetSign).
  LevelSetTracer(LevelSetFunction f, Box2 window, LevelSetOptions options, LevelSetSign sign = {});

  // Traces the loop through the curve near `start` (within `reach` along the gradient) unless a
  // traced loop already passes there. False (with a reason in problems()) when the walk could
  // not close.
  bool trace_from(Vec2 start, double reach);
  // Traces from a sign change: f(inside) < 0 <= f(outside).
  bool trace_between(Vec2 inside, Vec2 outside);
  // A traced loop passes within `d` of p.
  bool near_traced(Vec2 p, double d) const;
  // Winding number of the traced loops at p (1 inside an outer loop, 0 outside or in a hole).
  int winding(Vec2 p) const;
  // Makes the loops agree with f at p: when f(p) < 0 but p is not inside the traced loops (or
  // the reverse), finds the boundary between p and the nearest change of sign along a
  // horizontal line and traces it; the whole window becomes a loop when no boundary meets that
  // line inside W. False if it could not.
  bool reconcile(Vec2 p);
  // The same for a sample whose side is known (f(p) < 0 exactly when `inside`, by the same
  // exact evaluation): where the loops agree with it, f is not evaluated again.
  bool reconcile(Vec2 p, bool inside);

  const std::vector<std::vector<Vec2>>& loops() const { return loops_; }
  // Problems left: places where no walk, smooth or on the lattice, could follow the outline.
  const std::vector<std::string>& problems() const { return problems_; }
  // Loops that the lattice walk followed where the smooth walk could not.
  size_t lattice_loops() const { return lattice_loops_; }

 private:
  struct Walk;
  double eval(Vec2 p, Vec2& g) const;
  double eval(Vec2 p) const;
  bool solve_on_line(Vec2 y, Vec2 n, double reach, Vec2& out, Vec2* grad = nullptr) const;
  bool bisect_segment(Vec2 a, double fa, Vec2 b, double fb, Vec2& out) const;
  // `anchor`: the sample the start was found from, if any (the lattice walk starts from it).
  bool walk_from(Vec2 p, const Vec2* anchor = nullptr);
  bool walk_smooth(Vec2 p);
  bool walk_lattice(Vec2 p, const Vec2* anchor, bool anchored_only = false);
  double lattice_spacing() const { return opt_.lattice_spacing > 0 ? opt_.lattice_spacing : opt_.chord_tol; }
  bool leave_window(Walk& w, Vec2 q, bool& retry);
  bool judge_step(const Walk& w, Vec2 q, Vec2 gq, Vec2& tq, double& turn, double& err) const;
  void accept(Walk& w, Vec2 q, Vec2 tq);
  bool corner_step(Vec2 p, Vec2 t, Vec2 prev, double r0, Vec2& q, Vec2& tq) const;
  bool cross_sliver(Vec2 p, Vec2 t, Vec2& q, Vec2& tq) const;
  bool cross_back(std::vector<Vec2>& pts, Vec2& p, Vec2& t, Vec2& q, Vec2& tq) const;
  bool wrong_branch(Vec2 p, Vec2 t, Vec2 q, Vec2 g) const;
  bool directed_cross(Vec2 y, Vec2 n_left, double reach, Vec2& out) const;
  bool follow_window(Vec2 exit, std::vector<Vec2>& pts, Vec2& entry) const;
  bool window_point(Vec2 from, Vec2 to, Vec2& hit) const;
  bool inside_window(Vec2 p) const;

  LevelSetFunction f_;
  LevelSetSign sign_;
  Box2 w_;
  LevelSetOptions opt_;
  double scale_;
  // A closed loop found, with its box (and its edges in strips, for winding and near_traced).
  void add_loop(std::vector<Vec2> loop, const Box2& box);
  std::vector<std::vector<Vec2>> loops_;
  std::vector<Box2> boxes_;
  std::vector<LoopStrips> strips_;
  std::vector<std::string> problems_;
  size_t lattice_loops_ = 0;
};

}  // namespace catoptric
