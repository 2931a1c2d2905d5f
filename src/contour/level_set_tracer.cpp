#include "contour/level_set_tracer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>

#include "core/polyline_nearest.hpp"

namespace catoptric {

namespace {
// Newton steps the corrector takes without a change of sign before it searches the line.
constexpr int kUnbracketedNewton = 8;

Vec2 rot_ccw(Vec2 v) { return {-v.y, v.x}; }

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// The vertices of a walk in a grid hash, with the direction the walk had there: does a step
// pass over one of them, going the same way, at least a few vertices back?
class VertexHash {
 public:
  explicit VertexHash(double cell) : cell_(cell) {}
  void add(Vec2 p, Vec2 t, size_t index) { cells_[key(cell_of(p.x), cell_of(p.y))].push_back({p, t, index}); }
  long passes_over(Vec2 a, Vec2 b, double rel, double abs, size_t now) const {
    const double reach = std::max(rel, abs);
    const long x0 = cell_of(std::min(a.x, b.x) - reach), x1 = cell_of(std::max(a.x, b.x) + reach);
    const long y0 = cell_of(std::min(a.y, b.y) - reach), y1 = cell_of(std::max(a.y, b.y) + reach);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > 64) return -1;  // a long step: not worth the search
    long best = -1;
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y) {
        const auto it = cells_.find(key(x, y));
        if (it == cells_.end()) continue;
        for (const Entry& e : it->second)
          if (e.index + 8 < now && dot(b - a, e.t) > 0 && segment_distance(e.p, a, b) <= reach &&
              (best < 0 || long(e.index) < best))
            best = long(e.index);
      }
    return best;
  }

 private:
  struct Entry {
    Vec2 p, t;
    size_t index;
  };
  long cell_of(double v) const { return long(std::floor(v / cell_)); }
  static uint64_t key(long x, long y) { return (uint64_t(uint32_t(x)) << 32) | uint32_t(y); }
  double cell_;
  std::unordered_map<uint64_t, std::vector<Entry>> cells_;
};

}  // namespace

LevelSetTracer::LevelSetTracer(LevelSetFunction f, Box2 window, LevelSetOptions options, LevelSetSign sign)
    : f_(std::move(f)), sign_(std::move(sign)), w_(window), opt_(options) {
  scale_ = std::max(w_.half().x, w_.half().y);
}

double LevelSetTracer::eval(Vec2 p, Vec2& g) const { return f_(p, g); }

double LevelSetTracer::eval(Vec2 p) const {
  if (sign_) return sign_(p);
  Vec2 g;
  return eval(p, g);
}

bool LevelSetTracer::inside_window(Vec2 p) const {
  return p.x >= w_.lo.x && p.x <= w_.hi.x && p.y >= w_.lo.y && p.y <= w_.hi.y;
}

// f = 0 on the line y + s n, |s| <= reach: Newton steps, kept inside a bracket once one is
// known (bisection when Newton leaves it); without a Newton step in reach, a geometric search
// for a change of sign on either side, then the bracket.
bool LevelSetTracer::solve_on_line(Vec2 y, Vec2 n, double reach, Vec2& out, Vec2* grad) const {
  Vec2 g;
  double s = 0, fs = eval(y, g);
  const double f0 = fs;
  if (fs == 0) {
    out = y;
    if (grad) *grad = g;
    return true;
  }
  double a = 0, fa = 0, b = 0, fb = 0;
  bool bracket = false;
  auto take = [&](double t, double ft) {
    if (!bracket) {
      if ((ft < 0) != (fs < 0)) {
        bracket = true;
        a = std::min(s, t), b = std::max(s, t);
        fa = t < s ? ft : fs, fb = t < s ? fs : ft;
      }
    } else if ((ft < 0) == (fa < 0)) {
      a = t, fa = ft;
    } else {
      b = t, fb = ft;
    }
  };
  for (int it = 0; it < 60; ++it) {
    const double d = dot(g, n);
    double next = (d != 0 && std::isfinite(d)) ? s - fs / d : NAN;
    // The Newton correction from here is within point_tol: the curve is that close along n
    // (to first order), so the point is taken without evaluating f once more at the corrected
    // one. (It was taken after that evaluation until 2026-12-23: 12% fewer gradients on the
    // molecule, the forests -1.8% to +0.06%.)
    if (std::fabs(next - s) <= opt_.point_tol) {  // (with a bracket, s is always one of its ends)
      out = y + s * n;
      if (grad) *grad = g;
      return finite(out);
    }
    if (bracket) {
      if (!(next > a && next < b)) next = 0.5 * (a + b);
    } else if (!(std::fabs(next) <= reach) || it >= kUnbracketedNewton) {
      // Left the line's reach, or wandering without a change of sign: on the molecule a solve
      // that had found no bracket in 8 Newton steps never converged in the 52 more it was
      // allowed until 2026-12-24 (forests byte-identical; 23% fewer gradients).
      break;
    }
    Vec2 gn;
    const double fn = eval(y + next * n, gn);
    take(next, fn);
    const double step = std::fabs(next - s);
    s = next, fs = fn, g = gn;
    if (fn == 0 || step <= opt_.point_tol || (bracket && b - a <= opt_.point_tol)) {
      out = y + s * n;
      if (grad) *grad = g;
      return finite(out);
    }
  }
  if (!bracket) {
    // Geometric search outwards from the start on both sides (f0: f at the start, whose sign
    // is all it needs).
    for (double t = std::max(opt_.point_tol, 1e-3 * reach); t <= reach * 1.0001 && !bracket; t *= 2)
      for (double sign : {1.0, -1.0}) {
        const double ft = eval(y + sign * t * n);
        if ((ft < 0) != (f0 < 0)) {
          bracket = true;
          a = sign > 0 ? 0 : -t, b = sign > 0 ? t : 0;
          fa = sign > 0 ? f0 : ft, fb = sign > 0 ? ft : f0;
          break;
        }
      }
    if (!bracket) return false;
  }
  for (int it = 0; it < 200 && b - a > opt_.point_tol; ++it) {
    const double m = 0.5 * (a + b), fm = eval(y + m * n);
    if ((fm < 0) == (fa < 0))
      a = m, fa = fm;
    else
      b = m, fb = fm;
  }
  out = y + 0.5 * (a + b) * n;
  if (grad) eval(out, *grad);
  return finite(out);
}

bool LevelSetTracer::bisect_segment(Vec2 a, double fa, Vec2 b, double fb, Vec2& out) const {
  const double len = length(b - a);
  if (!(len > 0)) return false;
  double lo = 0, hi = 1;
  for (int it = 0; it < 200 && (hi - lo) * len > opt_.point_tol; ++it) {
    const double m = 0.5 * (lo + hi), fm = eval(a + m * (b - a));
    if ((fm < 0) == (fa < 0))
      lo = m, fa = fm;
    else
      hi = m, fb = fm;
  }
  out = a + 0.5 * (lo + hi) * (b - a);
  return true;
}

void LevelSetTracer::add_loop(std::vector<Vec2> loop, const Box2& box) {
  // About eight vertices a strip: a query then looks at a handful of edges of a long loop.
  const size_t strips = std::clamp<size_t>(loop.size() / 8, 1, 1024);
  const double height = box.hi.y - box.lo.y;
  std::vector<std::vector<Vec2>> one{std::move(loop)};
  strips_.emplace_back(one, height > 0 ? height / double(strips) : 1.0, strips + 1);
  boxes_.push_back(box);
  loops_.push_back(std::move(one.front()));
}

bool LevelSetTracer::near_traced(Vec2 p, double d) const {
  for (size_t k = 0; k < loops_.size(); ++k) {
    const Box2& bb = boxes_[k];
    if (p.x < bb.lo.x - d || p.x > bb.hi.x + d || p.y < bb.lo.y - d || p.y > bb.hi.y + d) continue;
    // An edge within d of p has a point in rows [p.y - d, p.y + d].
    if (strips_[k].any_edge(p.y - d, p.y + d, [&](const LoopStrips::Edge& e) { return segment_distance(p, e.a, e.b) <= d; }))
      return true;
  }
  return false;
}

int LevelSetTracer::winding(Vec2 p) const {
  int w = 0;
  for (size_t k = 0; k < loops_.size(); ++k) {
    const Box2& bb = boxes_[k];
    if (p.x < bb.lo.x || p.x > bb.hi.x || p.y < bb.lo.y || p.y > bb.hi.y) continue;
    w += strips_[k].winding(p);
  }
  return w;
}

// Where the segment from (inside W) to `to` first meets W's boundary.
bool LevelSetTracer::window_point(Vec2 from, Vec2 to, Vec2& hit) const {
  double t = 1;
  const Vec2 d = to - from;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis ? w_.lo.y : w_.lo.x, hi = axis ? w_.hi.y : w_.hi.x;
    const double p = axis ? from.y : from.x, v = axis ? d.y : d.x;
    if (v > 0 && p + v > hi) t = std::min(t, (hi - p) / v);
    if (v < 0 && p + v < lo) t = std::min(t, (lo - p) / v);
  }
  hit = from + std::clamp(t, 0.0, 1.0) * d;
  hit = glm::clamp(hit, w_.lo, w_.hi);
  return true;
}

// From `exit` (on W's boundary, f = 0 there) counter-clockwise along W while f < 0, to the next
// zero of f on W: `entry`. Corners passed on the way are appended to pts.
bool LevelSetTracer::follow_window(Vec2 exit, std::vector<Vec2>& pts, Vec2& entry) const {
  const Vec2 corners[4] = {{w_.hi.x, w_.lo.y}, w_.hi, {w_.lo.x, w_.hi.y}, w_.lo};
  // The side exit lies on: 0 bottom (towards corner 0), 1 right, 2 top, 3 left.
  const double e = 1e-12 * scale_;
  int side;
  if (std::fabs(exit.y - w_.lo.y) <= e && exit.x < w_.hi.x - e) side = 0;
  else if (std::fabs(exit.x - w_.hi.x) <= e && exit.y < w_.hi.y - e) side = 1;
  else if (std::fabs(exit.y - w_.hi.y) <= e && exit.x > w_.lo.x + e) side = 2;
  else side = 3;
  Vec2 p = exit;
  const double step_min = std::max(4 * opt_.chord_tol, 1e-6 * scale_);
  // The entry is where f turns from negative to non-negative; at a grazing exit the first
  // stretch may be non-negative, and is passed over.
  bool was_inside = false;
  Vec2 last_in(0);
  double f_last_in = -1;
  for (int turns = 0; turns < 5; ++turns) {
    const Vec2 end = corners[side];
    const Vec2 dir = end - p;
    const double len = length(dir);
    const Vec2 u = len > 0 ? dir / len : Vec2(0);
    double s = 0, jump = step_min;
    while (s < len) {
      const double s2 = std::min(len, s + jump);
      Vec2 g;
      const double f2 = eval(p + s2 * u, g);
      if (f2 < 0) {
        was_inside = true, last_in = p + s2 * u, f_last_in = f2;
      } else if (was_inside) {
        bisect_segment(last_in, f_last_in, p + s2 * u, f2, entry);
        return true;
      }
      // Skip ahead by a safe fraction of |f| / |grad f| (at least step_min).
      const double gl = length(g);
      jump = std::clamp(std::isfinite(gl) && gl > 0 ? 0.5 * std::fabs(f2) / gl : step_min, step_min,
                        std::max(step_min, 0.02 * len + step_min));
      s = s2;
    }
    pts.push_back(end);
    p = end;
    side = (side + 1) % 4;
  }
  return false;
}

// A corrected point on the other side of the region's boundary from where the walk goes: its
// tangent turned by more than a right angle, or behind the walk.
bool LevelSetTracer::wrong_branch(Vec2 p, Vec2 t, Vec2 q, Vec2 g) const {
  if (!(length(g) > 0) || !finite(g)) return true;
  return dot(rot_ccw(normalize(g)), t) < 0 || dot(q - p, t) <= 0;
}

// The boundary crossing nearest to y on the line y + s n_left (n_left pointing into the
// region): searched towards the region's side from an outside y, away from it from an inside
// y, by doubling steps, then bisected.
bool LevelSetTracer::directed_cross(Vec2 y, Vec2 n_left, double reach, Vec2& out) const {
  const double fy = eval(y);
  const Vec2 dir = fy < 0 ? -n_left : n_left;
  double prev = 0, fprev = fy;
  for (double s = std::max(opt_.point_tol, 1e-4 * reach); s <= reach * 1.0001; prev = s, s *= 2) {
    const double fs = eval(y + s * dir);
    if ((fs < 0) != (fy < 0)) return bisect_segment(y + prev * dir, fprev, y + s * dir, fs, out);
    fprev = fs;
  }
  return false;
}

// On circles of growing radius round p: where the boundary leaves p with the region on its left.
// Going clockwise round the circle from just beyond the way back, the walk crosses into the
// region's wedge at the boundary it came along and leaves it at the way on. The way back (the
// previous vertex's side) is never taken.
bool LevelSetTracer::corner_step(Vec2 p, Vec2 t, Vec2 prev, double r0, Vec2& q, Vec2& tq) const {
  constexpr int kSamples = 96;
  const double pi = std::acos(-1.0);
  const double back = std::atan2(-t.y, -t.x);
  for (double r = 2 * r0; r <= opt_.chord_tol; r *= 4) {
    auto at = [&](double a) { return p + r * Vec2(std::cos(a), std::sin(a)); };
    const double a0 = back + pi / kSamples;
    double a_prev = a0, f_prev = eval(at(a0));
    bool entered = false;
    for (int k = 1; k <= kSamples; ++k) {
      const double a = a0 - 2 * pi * k / kSamples;
      const double fa = eval(at(a));
      entered = entered || fa < 0;
      if (entered && f_prev < 0 && fa >= 0) {
        double lo = a_prev, hi = a;  // lo inside, hi outside
        for (int it = 0; it < 60 && std::fabs(hi - lo) * r > opt_.point_tol; ++it) {
          const double m = 0.5 * (lo + hi);
          (eval(at(m)) < 0 ? lo : hi) = m;
        }
        const Vec2 c = at(0.5 * (lo + hi));
        Vec2 g;
        eval(c, g);
        if (!(length(g) > 0) || !finite(g)) break;
        if (length(c - prev) < 0.5 * r && length(prev - p) > 0) break;  // the way back
        q = c;
        tq = rot_ccw(normalize(g));
        return true;
      }
      a_prev = a, f_prev = fa;
    }
  }
  return false;
}

// From p across the region (along its inward normal) to the boundary's other side, at most
// chord_tol away: the region is a sliver there, and its tip beyond p is cut.
bool LevelSetTracer::cross_sliver(Vec2 p, Vec2 t, Vec2& q, Vec2& tq) const {
  const Vec2 in = rot_ccw(t);
  double last_in = 0, f_in = 0;
  for (double s = 4 * opt_.point_tol; s <= opt_.chord_tol; s *= 1.5) {
    const double fs = eval(p + s * in);
    if (fs < 0) {
      last_in = s, f_in = fs;
      continue;
    }
    if (last_in == 0) continue;  // not yet inside: thinner than the first steps here
    bisect_segment(p + last_in * in, f_in, p + s * in, fs, q);
    Vec2 g;
    eval(q, g);
    if (!(length(g) > 0) || !finite(g)) return false;
    tq = rot_ccw(normalize(g));
    return dot(tq, t) < 0;  // the other side runs back
  }
  return false;
}

// At a cusp tip the region is thinner than the corrector resolves: cross it from p, or from a
// vertex further back along the walk (at geometrically growing distances, where the sliver is
// wider), truncating the walk there. The tip beyond is cut: it is narrower than chord_tol.
bool LevelSetTracer::cross_back(std::vector<Vec2>& pts, Vec2& p, Vec2& t, Vec2& q, Vec2& tq) const {
  if (cross_sliver(p, t, q, tq)) return true;
  double tried = 0;
  for (size_t k = pts.size() - 1; k-- > 1;) {
    const double d = length(pts[k] - p);
    if (d > 16 * opt_.chord_tol) break;
    if (d < 2 * tried || !(d > 0)) continue;
    tried = d;
    const Vec2 tk = normalize(pts[k + 1] - pts[k]);
    if (cross_sliver(pts[k], tk, q, tq)) {
      pts.resize(k + 1);
      p = pts[k], t = tk;
      return true;
    }
  }
  return false;
}

// The state of one walk along the outline.
struct LevelSetTracer::Walk {
  std::vector<Vec2> pts;
  Vec2 p0, t0, p, t;
  double h = 0, kappa = 0, travelled = 0;
  double h_min = 0, h_stall = 0, h_max = 0;
  VertexHash visited;
  bool closed = false;
  explicit Walk(double cell) : visited(cell) {}
};

// The step left the window: the curve's crossing of W's boundary near where the chord leaves
// it, then W counter-clockwise to the next zero on it, where the walk goes on. False when the
// walk failed (a problem is noted) or closed (w.closed).
bool LevelSetTracer::leave_window(Walk& w, Vec2 q, bool& retry) {
  retry = false;
  Vec2 e;
  window_point(w.p, q, e);
  const bool vertical = std::fabs(e.x - w_.lo.x) < 1e-12 * scale_ || std::fabs(e.x - w_.hi.x) < 1e-12 * scale_;
  Vec2 x_out;
  if (w.h > 4 * w.h_min && (!solve_on_line(e, vertical ? Vec2(0, 1) : Vec2(1, 0), 2 * w.h, x_out) ||
                            length(x_out - e) > 2 * w.h)) {
    w.h *= 0.5;
    retry = true;
    return true;
  }
  if (w.h <= 4 * w.h_min) x_out = e;
  x_out = glm::clamp(x_out, w_.lo, w_.hi);
  // A start just inside the window can lie on this last stretch to the window.
  if (w.travelled > 0 && segment_distance(w.p0, w.p, x_out) <= std::max(0.25 * length(x_out - w.p), 2 * opt_.point_tol)) {
    w.closed = true;
    return false;
  }
  w.pts.push_back(x_out);
  Vec2 entry, g;
  if (!follow_window(x_out, w.pts, entry)) {
    problems_.push_back("lost along the window");
    return false;
  }
  if (length(entry - w.p0) <= 1e-9 * scale_ + opt_.chord_tol * 1e-3) {
    w.closed = true;
    return false;
  }
  w.pts.push_back(entry);
  eval(entry, g);
  if (!(length(g) > 0) || !finite(g)) {
    problems_.push_back("no gradient where the outline leaves the window");
    return false;
  }
  w.p = entry, w.t = rot_ccw(normalize(g)), w.kappa = 0;
  w.h = std::min(w.h_max, std::max(w.h_min, 16 * opt_.chord_tol));
  w.travelled += opt_.chord_tol;
  return true;
}

// Is the corrected point q (gradient gq) a good next vertex: within the chord tolerance of the
// curve and the turn limit? Fills the new tangent, the turn and the chord's error.
bool LevelSetTracer::judge_step(const Walk& w, Vec2 q, Vec2 gq, Vec2& tq, double& turn, double& err) const {
  const double chord = length(q - w.p);
  if (!(chord > 0.2 * w.h && chord < 3 * w.h && dot(q - w.p, w.t) > 0 && length(gq) > 0 && finite(gq))) return false;
  tq = rot_ccw(normalize(gq));
  turn = std::acos(std::clamp(dot(w.t, tq), -1.0, 1.0));
  err = INFINITY;
  if (turn > opt_.max_turn) return false;  // whatever the chord's error: spare its values
  Vec2 gm;
  const Vec2 mid = 0.5 * (w.p + q);
  const double fm = eval(mid, gm);
  const double gml = length(gm);
  err = gml > 0 && std::isfinite(gml) ? std::fabs(fm) / gml : INFINITY;
  // Near a kink the gradient misleads: judge by where f changes sign on the chord's normal,
  // within chord_tol / 4 of the midpoint (the step may grow) or within chord_tol (it may be
  // taken): four values at most, where locating the curve there would take a dozen or more.
  if (err > opt_.chord_tol) {
    const Vec2 n = rot_ccw(normalize(q - w.p));
    auto crosses_within = [&](double d) {
      return (eval(mid + d * n) < 0) != (fm < 0) || (eval(mid - d * n) < 0) != (fm < 0);
    };
    // (Within chord_tol / 4 counts as under it, so that the step may grow as it would have.)
    if (crosses_within(0.25 * opt_.chord_tol)) err = 0.2 * opt_.chord_tol;
    else if (crosses_within(opt_.chord_tol)) err = opt_.chord_tol;
  }
  return err <= opt_.chord_tol && turn <= opt_.max_turn;
}

// Takes q as the next vertex, unless the step closes the walk: over its start, or over an
// earlier vertex of a closed curve the walk fell into (past a corner or across a sliver),
// which then becomes the loop.
void LevelSetTracer::accept(Walk& w, Vec2 q, Vec2 tq) {
  const double chord = length(q - w.p);
  if (w.travelled > 2 * w.h && dot(q - w.p, w.t0) > 0 &&
      segment_distance(w.p0, w.p, q) <= std::max(0.25 * chord, 2 * opt_.point_tol)) {
    w.closed = true;
    return;
  }
  if (const long k = w.visited.passes_over(w.p, q, 0.25 * chord, 2 * opt_.point_tol, w.pts.size()); k > 0) {
    w.pts.erase(w.pts.begin(), w.pts.begin() + k);
    w.closed = true;
    return;
  }
  const double cr = w.t.x * tq.y - w.t.y * tq.x;
  w.kappa = chord > 0 ? std::asin(std::clamp(cr, -1.0, 1.0)) / chord : 0;
  w.travelled += chord;
  w.visited.add(q, tq, w.pts.size());
  w.pts.push_back(q);
  w.p = q, w.t = tq;
}

bool LevelSetTracer::walk_smooth(Vec2 p0) {
  Vec2 g;
  eval(p0, g);
  if (!(length(g) > 0) || !finite(g)) {
    problems_.push_back("no gradient at the start point");
    return false;
  }
  Walk w(std::max(4 * opt_.chord_tol, 1e-9 * scale_));
  w.pts = {p0};
  w.p0 = w.p = p0;
  w.t0 = w.t = rot_ccw(normalize(g));
  w.h_min = std::max(1e-9 * scale_, opt_.point_tol * 4);
  // Below this step a failing step is a corner or the tip of a sliver, not a curve to follow
  // more closely: a tip is cut where the sliver is still wide enough to cross.
  w.h_stall = std::max(w.h_min, opt_.chord_tol / 16);
  w.h_max = 0.1 * scale_;
  w.h = std::min(w.h_max, std::max(w.h_min, 16 * opt_.chord_tol));
  while (w.pts.size() < opt_.max_points && !w.closed) {
    const Vec2 y = w.p + w.h * w.t + (0.5 * w.h * w.h * w.kappa) * rot_ccw(w.t);
    Vec2 q, gq;
    bool ok = solve_on_line(y, rot_ccw(w.t), 2 * w.h, q, &gq);
    // Newton may settle on the far side of a sliver narrower than its first step: then the
    // nearest crossing on the side the region lies is taken instead. (Where the corrector
    // found no crossing at all, neither by Newton nor by its search on both sides, the same
    // search on one side found one in 5 of 32 670 steps, counted on the molecule, kaleidoscope
    // and five-balls on 2026-12-23, at 14 values of f a try: the step is halved instead.)
    if (ok && wrong_branch(w.p, w.t, q, gq)) {
      ok = directed_cross(y, rot_ccw(w.t), 2 * w.h, q);
      if (ok) eval(q, gq);
    }
    if (ok && !inside_window(q)) {
      bool retry;
      if (!leave_window(w, q, retry)) break;
      continue;
    }
    Vec2 tq(0);
    double turn = 0, err = 0;
    const bool good = ok && judge_step(w, q, gq, tq, turn, err);
    if (!good) {
      if (w.h > w.h_stall) {
        w.h *= 0.5;
        continue;
      }
      // At the smallest step: a corner of the zero set (where the child's own outline meets
      // the parent's), found on small circles round p; or the tip of a sliver narrower than
      // the corrector resolves, cut where it is that thin by crossing to its other side.
      if (!corner_step(w.p, w.t, w.pts.size() > 1 ? w.pts[w.pts.size() - 2] : w.p, w.h, q, tq) &&
          !cross_back(w.pts, w.p, w.t, q, tq)) {
        problems_.push_back("the walk cannot go on (a corner or cusp it could not resolve)");
        return false;
      }
    }
    accept(w, q, tq);
    if (good && err < 0.25 * opt_.chord_tol && turn < 0.5 * opt_.max_turn) w.h = std::min(w.h_max, w.h * 1.6);
  }
  if (!w.closed) {
    if (w.pts.size() >= opt_.max_points) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "the walk did not close within %zu points", opt_.max_points);
      problems_.push_back(buf);
    }
    return false;
  }
  Box2 bb{w.pts[0], w.pts[0]};
  for (const Vec2& v : w.pts) bb.lo = glm::min(bb.lo, v), bb.hi = glm::max(bb.hi, v);
  add_loop(std::move(w.pts), bb);
  return true;
}

}  // namespace catoptric
