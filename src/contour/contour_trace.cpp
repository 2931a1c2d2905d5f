#include "contour/contour_trace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/bezier_fit.hpp"
#include "core/polyline_nearest.hpp"
#include "contour/component_search.hpp"

namespace catoptric {

namespace {

constexpr int kMaxStages = 20;
constexpr double kTipGap = 1e-4;  // largest gap closed between two cusp tips, relative

using Start = OutlineStart;

Vec2 rot_ccw(const Vec2& v) {
  return {-v.y, v.x};
}

class Tracer {
 public:
  Tracer(const ReflectionField& f, const ContourOptions& o) : field_(f), opt_(o) {
    scale_ = f.scale();
    min_feature_ = opt_.min_feature > 0 ? opt_.min_feature : opt_.eps;
    tol_ = opt_.newton_tol > 0 ? opt_.newton_tol : 1e-12 * scale_;
  }

  ContourResult run() {
    StartSearch search = find_outline_starts(field_, min_feature_);
    starts_ = std::move(search.starts);
    result_.quadtree_cells = search.cells;
    result_.start_points = starts_.size();
    // Largest start points first: they come from smooth stretches, good places to start and close.
    std::stable_sort(starts_.begin(), starts_.end(),
                     [](const Start& a, const Start& b) { return a.size > b.size; });
    for (const Start& s : starts_) {
      if (covered(s.p)) continue;
      trace_from(s);
    }
    drop_contradicted_loops();
    return std::move(result_);
  }

 private:
  static bool near_polyline(const std::vector<Vec2>& pts, Vec2 p, double abs_tol) {
    for (size_t i = 0; i + 1 < pts.size(); ++i)
      if (segment_distance(p, pts[i], pts[i + 1]) <= 0.05 * length(pts[i + 1] - pts[i]) + abs_tol) return true;
    return false;
  }

  bool covered(Vec2 p) const {
    for (const auto& f : failed_)
      if (near_polyline(f, p, 1e-7 * scale_)) return true;
    for (const auto& bb : boxes_) {
      if (p.x < bb.first.lo.x || p.x > bb.first.hi.x || p.y < bb.first.lo.y || p.y > bb.first.hi.y)
        continue;
      const auto& pts = result_.contours[bb.second].component.points;
      for (size_t i = 0; i < pts.size(); ++i) {
        const Vec2 a = pts[i], b = pts[(i + 1) % pts.size()];
        if (segment_distance(p, a, b) <= 0.05 * length(b - a) + 1e-9 * scale_) return true;
      }
    }
    return false;
  }

  // Stage value and gradient at p; where p sits a hair outside an earlier stage `from`
  // (a corner), nudges it inwards across that stage first.
  bool stage_at(int k, Vec2 p, double& v, Vec2& g) const {
    if (field_.stage(k, p, v, g)) return true;
    for (double d = 1e-13; d < 1e-6; d *= 10) {
      double vals[kMaxStages];
      Vec2 gr[kMaxStages];
      const int n = field_.stages(p, vals, gr);
      if (n > k) break;
      const int f = n - 1;  // the stage that fails
      const Vec2 q = p - (d * scale_) * normalize(gr[f]);
      if (field_.stage(k, q, v, g)) return true;
      p = q;
    }
    return false;
  }

  // Corrector: the outline crossing on the line through y along unit n (n points inwards),
  // bracketed within |s| <= reach and bisected on membership to 1e-15 of the scale. `stage`
  // receives the stage that fails just outside the crossing, `out` that outside point.
  bool cross(Vec2 y, Vec2 n, double reach, Vec2& q, Vec2& out, int& stage) const {
    const bool in0 = field_.inside(y);
    double lo = 0, hi = 0;  // lo: outside parameter, hi: inside parameter
    // Geometric search from far below the predictor's error, so a sliver narrower than the
    // step is still met when the prediction lands just beside it.
    double s = std::min(reach / 64, 1e-14 * scale_);
    bool found = false;
    for (; s <= reach * 1.0001; s *= 2) {
      const double t = in0 ? -s : s;
      if (field_.inside(y + t * n) != in0) {
        (in0 ? lo : hi) = t;
        (in0 ? hi : lo) = t / 2 == 0 ? 0 : t / 2;
        found = true;
        break;
      }
    }
    if (!found) return false;
    // Keep the bracket honest: lo outside, hi inside.
    if (field_.inside(y + lo * n) || !field_.inside(y + hi * n)) {
      lo = in0 ? -s : 0;
      hi = in0 ? 0 : s;
      if (field_.inside(y + lo * n) || !field_.inside(y + hi * n)) return false;
    }
    for (int it = 0; it < 200 && std::abs(hi - lo) > 1e-15 * scale_; ++it) {
      const double mid = 0.5 * (lo + hi);
      (field_.inside(y + mid * n) ? hi : lo) = mid;
    }
    q = y + hi * n;
    out = y + lo * n;
    stage = field_.first_failing(out);
    return stage >= 0;
  }

  // Unit tangent (inside on the left) of stage k's outline, read at the outside point `out`
  // where stage k is defined, nudged if needed.
  bool tangent_at(int k, Vec2 out, Vec2& t) const {
    double v;
    Vec2 g;
    if (!stage_at(k, out, v, g)) return false;
    const double l = length(g);
    if (!(l > 0) || !std::isfinite(l)) return false;
    t = rot_ccw(g / l);
    return true;
  }

  // One walk along the outline from p (on stage a0), with the inside on the left (dir = +1)
  // or on the right (dir = -1). Returns true when it came back over its start (closed).
  // Stops where the region ends ahead closer than h_tip: the tip of a cusp-shaped sliver.
  struct Walk {
    std::vector<Vec2> pts;
    std::vector<int> stages;
    std::vector<size_t> corners;
    bool closed = false;
  };
  Walk walk(Vec2 p, int a0, Vec2 t_left, double h, double dir) const {
    Walk w;
    const Vec2 start = p;
    int a = a0;
    Vec2 t = dir * t_left;
    w.pts.push_back(p);
    w.stages.push_back(a);
    const double h_tip = 1e-11 * scale_, h_max = 0.05 * scale_, h_turn = 1e-7 * scale_;
    double travelled = 0, kappa = 0;
    while (w.pts.size() < opt_.max_points) {
      Vec2 q, o, nt;
      int st;
      // Second-order predictor: the arc bends by the curvature of the last step.
      const Vec2 y = p + h * t + (0.5 * h * h * kappa) * (dir * rot_ccw(t));
      const bool ok = cross(y, dir * rot_ccw(t), 2 * h, q, o, st) && tangent_at(st, o, nt);
      nt = dir * nt;
      const double chord = ok ? length(q - p) : 0;
      const double turn = ok ? std::acos(std::clamp(dot(t, nt), -1.0, 1.0)) : 0;
      const bool corner = ok && st != a;
      // Below h_turn the turn limit is waived: near a grazing rim the outline's tangent turns
      // without bound (square-root singularity) and halving would creep towards it forever.
      // A corner turns the tangent by design; there the chord direction is judged instead.
      const bool check_turn = h > h_turn;
      const bool bad = !ok || chord > 3 * h || dot(q - p, t) <= 0 ||
                       (check_turn && !corner && turn > opt_.max_turn) ||
                       (check_turn && corner &&
                        std::acos(std::clamp(dot(t, normalize(q - p)), -1.0, 1.0)) > opt_.max_turn);
      if (bad) {
        if (h > h_tip) {
          h *= 0.5;
          continue;
        }
        return w;  // a tip (or a place the corrector cannot resolve)
      }
      if (closes(start, a0, st, p, q, travelled)) {
        w.closed = true;
        return w;
      }
      // Signed curvature of the accepted step (towards the inside positive).
      if (!corner && chord > 0) {
        const double cr = t.x * nt.y - t.y * nt.x;
        kappa = dir * std::asin(std::clamp(cr, -1.0, 1.0)) / chord;
      } else {
        kappa = 0;
      }
      travelled += chord;
      w.pts.push_back(q);
      w.stages.push_back(st);
      if (corner) {
        w.corners.push_back(w.pts.size() - 1);
        h = std::max(h * 0.25, 1e-9 * scale_);  // resolve the new piece from close by
      } else {
        const double grow = turn > 1e-12 ? 0.7 * opt_.max_turn / turn : 2.0;
        h = std::clamp(h * std::clamp(grow, 0.5, 2.0), h_tip, h_max);
      }
      a = st;
      p = q;
      t = nt;
    }
    return w;
  }

  // Drops points within 1e-9 of the scale of the previous kept one (the creep of a walk into
  // a tip), keeping corners, so the fitter never sees zero-length spans.
  void dedupe(TracedContour& c) const {
    auto& P = c.component.points;
    std::vector<bool> corner(P.size(), false);
    for (size_t k : c.corners) corner[k] = true;
    std::vector<Vec2> pts;
    std::vector<int> st;
    std::vector<size_t> cs;
    for (size_t i = 0; i < P.size(); ++i) {
      if (!pts.empty() && length(P[i] - pts.back()) < 1e-9 * scale_) {
        if (corner[i] && (cs.empty() || cs.back() != pts.size() - 1)) cs.push_back(pts.size() - 1);
        st.back() = c.stages[i];
        continue;
      }
      if (corner[i]) cs.push_back(pts.size());
      pts.push_back(P[i]);
      st.push_back(c.stages[i]);
    }
    while (pts.size() > 1 && length(pts.back() - pts.front()) < 1e-9 * scale_) {
      if (!cs.empty() && cs.back() == pts.size() - 1) {
        cs.pop_back();
        if (cs.empty() || cs.front() != 0) cs.insert(cs.begin(), 0);
      }
      pts.pop_back();
      st.pop_back();
    }
    P = std::move(pts);
    c.stages = std::move(st);
    c.corners = std::move(cs);
  }

  // A stretch of outline from one tip to another, inside on the left.
  struct Piece {
    std::vector<Vec2> pts;
    std::vector<int> stages;
    std::vector<size_t> corners;
    bool ok = false;
  };

  // Joins a forward walk (already done) with a backward walk from the same start.
  Piece piece_from(Vec2 p, int a0, Vec2 t_left, double h0, Walk fwd) const {
    Piece pc;
    Walk bwd = walk(p, a0, t_left, h0, -1.0);
    if (bwd.closed || bwd.pts.size() >= opt_.max_points || fwd.pts.size() >= opt_.max_points)
      return pc;
    for (size_t i = bwd.pts.size(); i-- > 1;) {
      pc.pts.push_back(bwd.pts[i]);
      // Reversed, the stage of the piece leaving a point is the one that arrived at it.
      pc.stages.push_back(bwd.stages[i - 1 < i ? i : i]);
    }
    for (size_t c : bwd.corners) pc.corners.push_back(bwd.pts.size() - 1 - c);
    const size_t offset = pc.pts.size();
    for (size_t i = 0; i < fwd.pts.size(); ++i) {
      pc.pts.push_back(fwd.pts[i]);
      pc.stages.push_back(fwd.stages[i]);
    }
    for (size_t c : fwd.corners) pc.corners.push_back(offset + c);
    pc.ok = pc.pts.size() >= 2;
    return pc;
  }

  // From the middle of `first`, go inwards across the region to the opposite outline and
  // trace that as a piece.
  bool opposite_piece(const Piece& first, Piece& second, double h0) const {
    const size_t n = first.pts.size();
    const size_t m = n / 2;
    const Vec2 dir = first.pts[std::min(m + 1, n - 1)] - first.pts[m > 0 ? m - 1 : 0];
    if (!(length(dir) > 0)) return false;
    const Vec2 in = rot_ccw(normalize(dir));
    // March inwards while inside, then bisect the exit.
    const Vec2 base = first.pts[m];
    double s = 1e-13 * scale_, last_in = -1;
    for (; s < scale_; s *= 1.5) {
      if (field_.inside(base + s * in))
        last_in = s;
      else if (last_in > 0)
        break;
    }
    if (last_in < 0 || s >= scale_) return false;
    double lo = last_in, hi = s;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * scale_; ++it) {
      const double mid = 0.5 * (lo + hi);
      (field_.inside(base + mid * in) ? lo : hi) = mid;
    }
    const Vec2 q = base + lo * in, o = base + hi * in;
    const int st = field_.first_failing(o);
    Vec2 t;
    if (st < 0 || !tangent_at(st, o, t)) return false;
    const double h = std::min(h0, 0.25 * lo + 1e-10 * scale_);
    Walk fwd = walk(q, st, t, h, +1.0);
    if (fwd.closed) return false;  // a separate closed outline, not the sliver's other side
    second = piece_from(q, st, t, h, std::move(fwd));
    return second.ok;
  }

  void trace_from(const Start& start) {
    const int a0 = field_.first_failing(start.outside);
    if (a0 < 0) return;
    TracedContour out;
    auto& pts = out.component.points;
    Vec2 p = start.p, t;
    if (!tangent_at(a0, start.outside, t)) return;
    // Re-seat the start with the corrector so every point has the same precision.
    {
      Vec2 q, o;
      int st;
      if (!cross(p, rot_ccw(t), 1e-9 * scale_ + 4 * length(start.outside - start.p), q, o, st) ||
          st != a0 || !tangent_at(st, o, t)) {
        result_.diagnostics.push_back("start point (" + std::to_string(start.p.x) + ", " +
                                      std::to_string(start.p.y) + "): could not be re-seated");
        return;
      }
      p = q;
    }
    const double h0 = std::min(0.5 * start.size, 0.01 * scale_);
    Walk fwd = walk(p, a0, t, h0, +1.0);
    bool closed = fwd.closed;
    std::string why;
    if (closed) {
      pts = std::move(fwd.pts);
      out.stages = std::move(fwd.stages);
      out.corners = std::move(fwd.corners);
    } else if (fwd.pts.size() < opt_.max_points) {
      // Stopped at a tip. Walk the other way to the other tip: that is one piece of the
      // outline, tip to tip. Then cross the sliver from the middle of that piece to the
      // opposite outline, walk it from tip to tip too, and join the two pieces across the
      // tips (there the sliver is narrower than the corrector resolves, so the joins lie
      // within it).
      Piece first = piece_from(p, a0, t, h0, std::move(fwd));
      Piece second;
      if (first.ok && opposite_piece(first, second, h0)) {
        const double g1 = length(first.pts.back() - second.pts.front());
        const double g2 = length(second.pts.back() - first.pts.front());
        if (g1 < kTipGap * scale_ && g2 < kTipGap * scale_) {
          for (int k = 0; k < 2; ++k) {
            const Piece& pc = k == 0 ? first : second;
            const size_t offset = pts.size();
            out.corners.push_back(offset);  // each tip is a corner
            for (size_t i = 0; i < pc.pts.size(); ++i) {
              pts.push_back(pc.pts[i]);
              out.stages.push_back(pc.stages[i]);
            }
            for (size_t c : pc.corners) out.corners.push_back(offset + c);
          }
          std::sort(out.corners.begin(), out.corners.end());
          out.corners.erase(std::unique(out.corners.begin(), out.corners.end()), out.corners.end());
          closed = true;
        } else {
          char buf[160];
          std::snprintf(buf, sizeof buf, "tip gaps %.3g and %.3g of the scale: ", g1 / scale_,
                        g2 / scale_);
          why = buf;
        }
      } else {
        why = first.ok ? "no opposite outline across the sliver: " : "open piece: ";
      }
      if (!closed) fwd.pts = first.pts;
    }
    if (!out.corners.empty()) out.component.touches_parent_boundary = true;
    if (closed) dedupe(out);
    if (!closed) {
      result_.diagnostics.push_back(
          "component from (" + std::to_string(start.p.x) + ", " + std::to_string(start.p.y) +
          ") did not close (" + std::to_string(fwd.pts.size()) + " points); " + why + "dropped");
      // Start points along the failed path are not retried: each would fail the same way.
      failed_.push_back(fwd.pts);
      return;
    }
    if (pts.size() < 3) return;
    if (opt_.fit_beziers) {
      std::vector<int> used(out.stages.begin(), out.stages.end());
      std::sort(used.begin(), used.end());
      used.erase(std::unique(used.begin(), used.end()), used.end());
      const ReflectionField& f = field_;
      const double tol = tol_;
      out.component.beziers = fit_cubic_chain(
          pts, true, opt_.eps,
          [&f, used, tol](Vec2 x) { return project_to_outline(f, used, x, tol); }, out.corners);
    }
    Box2 bb{pts[0], pts[0]};
    for (const Vec2& x : pts) {
      bb.lo = glm::min(bb.lo, x);
      bb.hi = glm::max(bb.hi, x);
    }
    const Vec2 pad(std::max(bb.half().x, bb.half().y) * 0.05 + 1e-9 * scale_);
    bb.lo -= pad;
    bb.hi += pad;
    boxes_.push_back({bb, result_.contours.size()});
    result_.contours.push_back(std::move(out));
  }

  // The loops are filled even-odd (Region::from_loops). A start point next to a sliver's tip
  // that covered() did not see can trace an outline a second time, and the pair then cancels:
  // inside it the loops say "outside" where the region's own membership says "inside". So a
  // loop is dropped, the latest first, where membership contradicts the loops at every point
  // checked inside it (points of a 16 x 16 grid over its box and half way across it along
  // inward normals, away from every loop's chords), until none is.
  void drop_contradicted_loops() {
    for (size_t round = 0; round < result_.contours.size(); ++round) {
      size_t drop = result_.contours.size();
      for (size_t i = result_.contours.size(); i-- > 0 && drop == result_.contours.size();)
        if (contradicted(i)) drop = i;
      if (drop == result_.contours.size()) return;
      result_.contours.erase(result_.contours.begin() + long(drop));
      ++result_.dropped_loops;
    }
  }

  static bool encloses(const std::vector<Vec2>& loop, Vec2 p) {
    bool in = false;
    for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const Vec2 a = loop[i], b = loop[j];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
    return in;
  }

  // Within the band where a chord of any loop may stray from the curve it spans (its sagitta
  // at the walk's largest turn, with margin), where the loops do not decide membership.
  bool near_a_loop(Vec2 p) const {
    for (const TracedContour& c : result_.contours) {
      const auto& P = c.component.points;
      for (size_t i = 0; i < P.size(); ++i) {
        const Vec2 a = P[i], b = P[(i + 1) % P.size()];
        if (segment_distance(p, a, b) <= opt_.max_turn / 4 * length(b - a) + 1e-9 * scale_) return true;
      }
    }
    return false;
  }

  bool contradicted(size_t i) const {
    const auto& P = result_.contours[i].component.points;
    if (P.size() < 3) return false;
    Vec2 lo = P[0], hi = P[0];
    for (const Vec2& v : P) lo = glm::min(lo, v), hi = glm::max(hi, v);
    std::vector<Vec2> probes;
    for (int j = 0; j < 16; ++j)
      for (int k = 0; k < 16; ++k) probes.push_back(lo + Vec2((k + 0.5) / 16, (j + 0.5) / 16) * (hi - lo));
    // Thin loops: half way from a vertex to the loop's far side along the normal, both ways
    // (whichever side is inside).
    const size_t step = std::max<size_t>(1, P.size() / 16);
    for (size_t v = 0; v < P.size(); v += step) {
      const Vec2 d = P[(v + 1) % P.size()] - P[(v + P.size() - 1) % P.size()];
      if (!(length(d) > 0)) continue;
      for (double side : {1.0, -1.0}) {
        const Vec2 n = side * normalize(Vec2(-d.y, d.x));
        double exit = INFINITY;
        for (size_t k = 0; k < P.size(); ++k) {
          if (k == v || (k + 1) % P.size() == v) continue;
          const Vec2 a = P[k], e = P[(k + 1) % P.size()] - a, w = a - P[v];
          const double den = n.x * e.y - n.y * e.x;
          if (den == 0) continue;
          const double t = (w.x * e.y - w.y * e.x) / den, u = (w.x * n.y - w.y * n.x) / den;
          if (t > 0 && u >= 0 && u <= 1) exit = std::min(exit, t);
        }
        if (exit < INFINITY) probes.push_back(P[v] + 0.5 * exit * n);
      }
    }
    bool checked = false;
    for (const Vec2& p : probes) {
      if (!encloses(P, p) || near_a_loop(p)) continue;
      bool loops_say = false;
      for (const TracedContour& c : result_.contours) loops_say ^= encloses(c.component.points, p);
      checked = true;
      if (loops_say == field_.inside(p)) return false;
    }
    return checked;
  }

  // Does the step p -> q pass over the start point (same stage, after some travel)?
  bool closes(Vec2 start, int a0, int a, Vec2 p, Vec2 q, double travelled) const {
    if (a != a0) return false;
    const Vec2 pq = q - p;
    const double l2 = dot(pq, pq);
    if (l2 == 0 || travelled < 2.0 * std::sqrt(l2)) return false;
    const double u = dot(start - p, pq) / l2;
    if (u < -0.05 || u > 1.05) return false;
    return length(p + std::clamp(u, 0.0, 1.0) * pq - start) < 0.25 * std::sqrt(l2) + 1e-12 * scale_;
  }

  const ReflectionField& field_;
  ContourOptions opt_;
  double scale_, min_feature_, tol_;
  std::vector<Start> starts_;
  std::vector<std::vector<Vec2>> failed_;  // paths of traces that did not close
  std::vector<std::pair<Box2, size_t>> boxes_;
  ContourResult result_;
};

}  // namespace

ContourResult trace_contours(const ReflectionField& field, const ContourOptions& options) {
  return Tracer(field, options).run();
}

namespace {
// Nearest membership change from p along +-n (geometric search from 1e-13 of the scale, then
// bisection): a projection that needs no gradient, for where Newton fails (grazing rims).
bool crossing_along(const ReflectionField& field, Vec2 p, Vec2 n, double max_reach, Vec2& q,
                    int& stage) {
  const bool m0 = field.inside(p);
  double prev = 0;
  for (double s = 1e-13 * field.scale(); s <= max_reach; prev = s, s *= 2)
    for (double sign : {1.0, -1.0}) {
      if (field.inside(p + sign * s * n) == m0) continue;
      double lo = prev, hi = s;
      for (int i = 0; i < 200 && hi - lo > 1e-16 * field.scale(); ++i) {
        const double mid = 0.5 * (lo + hi);
        (field.inside(p + sign * mid * n) == m0 ? lo : hi) = mid;
      }
      q = p + sign * (m0 ? lo : hi) * n;  // the inside end
      stage = field.first_failing(p + sign * (m0 ? hi : lo) * n);
      return true;
    }
  return false;
}
}  // namespace

Vec2 project_to_outline(const ReflectionField& field, const std::vector<int>& stages, Vec2 p,
                        double tol) {
  Vec2 best(NAN, NAN);
  double best_d = INFINITY;
  // Gradient-free candidate: along the normal of the stage whose outline looks nearest.
  {
    double vals[kMaxStages];
    Vec2 gr[kMaxStages];
    const int n = field.stages(p, vals, gr);
    int k_best = -1;
    double d_best = INFINITY;
    for (int k = 0; k < n; ++k) {
      const double l = length(gr[k]);
      if (!(l > 0) || !std::isfinite(l)) continue;
      const double d = std::abs(vals[k]) / l;
      if (d < d_best) {
        d_best = d;
        k_best = k;
      }
    }
    Vec2 q;
    int st = -1;
    // Only a crossing of one of the component's own stages counts: across a thin annulus the
    // nearest crossing may be the other outline, which would hide the fitter's error.
    if (k_best >= 0 &&
        crossing_along(field, p, normalize(gr[k_best]), 0.05 * field.scale(), q, st) &&
        std::find(stages.begin(), stages.end(), st) != stages.end()) {
      best = q;
      best_d = length(q - p);
    }
  }
  for (int k : stages) {
    Vec2 q = p;
    if (!field.project_to_stage(k, q, tol)) continue;
    double vals[kMaxStages];
    Vec2 gr[kMaxStages];
    const int n = field.stages(q, vals, gr);
    if (n <= k) continue;
    bool on = true;
    for (int j = 0; j < n && on; ++j)
      if (j != k) on = vals[j] <= 1e-9 * length(gr[j]) * field.scale();
    if (on && length(q - p) < best_d) {
      best_d = length(q - p);
      best = q;
    }
  }
  return best;
}

}  // namespace catoptric
