#include "contour/contour_trace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "contour/bezier_fit.hpp"

namespace catoptric {

namespace {

constexpr double kSafety = 2.0;
constexpr int kMaxStages = 20;
constexpr double kOnOutline = 1e-10;  // relative to the field scale

struct Sample {
  Vec2 p;
  int fail;  // first failing stage, -1 inside
  int count;
  double v[kMaxStages];
  Vec2 g[kMaxStages];
};

struct Seed {
  Vec2 p;       // on the outline (to bisection precision)
  Vec2 outside; // a nearby point outside, which names the active stage
  double size;  // leaf size it came from
};

Vec2 rot_ccw(const Vec2& v) { return {-v.y, v.x}; }

class Tracer {
 public:
  Tracer(const ReflectionField& f, const ContourOptions& o) : field_(f), opt_(o) {
    scale_ = f.scale();
    min_feature_ = opt_.min_feature > 0 ? opt_.min_feature : opt_.eps;
    tol_ = opt_.newton_tol > 0 ? opt_.newton_tol : 1e-12 * scale_;
  }

  ContourResult run() {
    const Box2& w = field_.window();
    const Vec2 c = w.center(), h = w.half();
    // Square cells covering the window.
    const double side = 2 * std::max(h.x, h.y);
    const int nx = std::max(1, int(std::ceil(2 * h.x / side * 8))),
              ny = std::max(1, int(std::ceil(2 * h.y / side * 8)));
    const double cell = std::max(2 * h.x / nx, 2 * h.y / ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        refine(Vec2(c.x - h.x + (i + 0.5) * 2 * h.x / nx, c.y - h.y + (j + 0.5) * 2 * h.y / ny),
               0.5 * cell);
    result_.seeds = seeds_.size();
    // Largest seeds first: they come from smooth stretches, good places to start and close.
    std::stable_sort(seeds_.begin(), seeds_.end(),
                     [](const Seed& a, const Seed& b) { return a.size > b.size; });
    for (const Seed& s : seeds_) {
      if (covered(s.p)) continue;
      trace_from(s);
    }
    return std::move(result_);
  }

 private:
  Sample sample(Vec2 p) const {
    Sample s;
    s.p = p;
    s.count = field_.stages(p, s.v, s.g);
    s.fail = -1;
    for (int k = 0; k < s.count; ++k)
      if (s.v[k] >= 0) {
        s.fail = k;
        break;
      }
    return s;
  }

  // True when some sample certifies that stage k keeps the sign `positive` over the cell.
  bool certified(const Sample* smp, int n, int k, bool positive, double half) const {
    double lip = 0;
    for (int i = 0; i < n; ++i)
      if (k < smp[i].count) lip = std::max(lip, length(smp[i].g[k]));
    if (!std::isfinite(lip)) return false;
    lip *= kSafety;
    for (int i = 0; i < n; ++i) {
      if (k >= smp[i].count) continue;
      const double v = positive ? smp[i].v[k] : -smp[i].v[k];
      // Farthest cell point from the sample: the diagonal from a corner, half of it from the centre.
      const double reach = (i == 0 ? 1.0 : 2.0) * half * std::sqrt(2.0);
      if (v > kSafety * lip * reach) return true;
    }
    return false;
  }

  void refine(Vec2 c, double half) {
    ++result_.quadtree_cells;
    Sample s[5] = {sample(c), sample(c + Vec2(-half, -half)), sample(c + Vec2(half, -half)),
                   sample(c + Vec2(half, half)), sample(c + Vec2(-half, half))};
    bool any_in = false, any_out = false;
    std::set<int> fails;
    for (const Sample& x : s) {
      (x.fail < 0 ? any_in : any_out) = true;
      if (x.fail >= 0) fails.insert(x.fail);
    }
    const int stages = field_.stage_count();
    if (!any_in) {
      // Outside everywhere if one failing stage stays positive over the cell.
      for (int k : fails)
        if (certified(s, 5, k, true, half)) return;
    } else if (!any_out) {
      bool all = true;
      for (int k = 0; k < stages && all; ++k) all = certified(s, 5, k, false, half);
      if (all) return;
    } else if (fails.size() == 1) {
      // One arc of stage f crossing the cell: the other stages certified negative, f's
      // gradient nearly constant.
      const int f = *fails.begin();
      bool simple = true;
      for (int k = 0; k < stages && simple; ++k)
        if (k != f) {
          Sample in[5];
          int m = 0;
          for (const Sample& x : s)
            if (k < x.count) in[m++] = x;
          simple = m > 0 && certified(in, m, k, false, half);
        }
      const Vec2 g0 = s[0].g[f];
      for (int i = 1; i < 5 && simple; ++i)
        simple = length(s[i].g[f] - g0) < 0.25 * length(g0);
      if (simple && half < 0.02 * scale_) {
        add_seed(s, half);
        return;
      }
    }
    if (2 * half <= min_feature_) {
      if (any_in && any_out) add_seed(s, half);
      return;
    }
    const double q = 0.5 * half;
    refine(c + Vec2(-q, -q), q);
    refine(c + Vec2(q, -q), q);
    refine(c + Vec2(q, q), q);
    refine(c + Vec2(-q, q), q);
  }

  void add_seed(const Sample* s, double half) {
    int in = -1, out = -1;
    for (int i = 0; i < 5; ++i) (s[i].fail < 0 ? in : out) = i;
    Vec2 a = s[in].p, b = s[out].p;
    for (int it = 0; it < 200 && length(b - a) > 1e-14 * scale_; ++it) {
      const Vec2 m = 0.5 * (a + b);
      (field_.inside(m) ? a : b) = m;
    }
    seeds_.push_back({a, b, half});
  }

  static bool near_polyline(const std::vector<Vec2>& pts, Vec2 p, double abs_tol) {
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 a = pts[i], ab = pts[i + 1] - a;
      const double l2 = dot(ab, ab);
      const double u = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
      if (length(a + u * ab - p) <= 0.05 * std::sqrt(l2) + abs_tol) return true;
    }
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
        const Vec2 ab = b - a;
        const double l2 = dot(ab, ab);
        const double u = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
        if (length(a + u * ab - p) <= 0.05 * std::sqrt(l2) + 1e-9 * scale_) return true;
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

  // First stage other than `a` that is >= 0 at q (q on stage a's zero set), or -1.
  // Where q lands a hair outside stage a (v_a >= 0 by round-off) the later stages are not
  // defined; they are then read a hair inside, at q - 1e-12 scale along a's normal.
  int violated(int a, Vec2 q) const {
    double vals[kMaxStages];
    Vec2 gr[kMaxStages];
    int n = field_.stages(q, vals, gr);
    if (n == a + 1 && a + 1 < field_.stage_count() && vals[a] >= 0) {
      const double l = length(gr[a]);
      if (l > 0 && std::isfinite(l)) {
        const Vec2 in = q - (1e-12 * scale_ / l) * gr[a];
        double v2[kMaxStages];
        Vec2 g2[kMaxStages];
        const int n2 = field_.stages(in, v2, g2);
        if (n2 > a + 1) {
          for (int k = 0; k < n2; ++k) {
            vals[k] = v2[k];
            gr[k] = g2[k];
          }
          n = n2;
        }
      }
    }
    // A stage counts as violated only beyond kOnOutline of its zero set: where two outlines
    // run closer than that (the tip of a cusp-shaped sliver) the trace does not ping-pong.
    for (int k = 0; k < n; ++k)
      if (k != a && vals[k] > kOnOutline * scale_ * length(gr[k])) return k;
    if (n <= a) return n - 1;
    return -1;
  }

  bool tangent(int a, Vec2 p, Vec2& t) const {
    double v;
    Vec2 g;
    if (!stage_at(a, p, v, g)) return false;
    const double l = length(g);
    if (!(l > 0) || !std::isfinite(l)) return false;
    t = rot_ccw(g / l);
    return true;
  }

  // Projection onto stage a's zero set, accepted only if it stays on the region's outline.
  bool step_point(int a, Vec2 p, Vec2& q, int& viol) const {
    q = p;
    viol = -1;
    if (!field_.project_to_stage(a, q, tol_)) {
      double vals[kMaxStages];
      Vec2 gr[kMaxStages];
      const int n = field_.stages(p, vals, gr);
      if (n <= a) viol = n - 1;  // an earlier stage fails here: the outline turns a corner
      return false;
    }
    viol = violated(a, q);
    return viol < 0;
  }

  void trace_from(const Seed& seed) {
    double v0;
    const int a0 = field_.first_failing(seed.outside, &v0);
    if (a0 < 0) return;
    Vec2 start = seed.p;
    int viol;
    Vec2 q;
    if (!step_point(a0, start, q, viol)) {
      result_.diagnostics.push_back("seed (" + std::to_string(seed.p.x) + ", " +
                                    std::to_string(seed.p.y) + "): Newton did not settle");
      return;
    }
    start = q;
    TracedContour out;
    auto& pts = out.component.points;
    pts.push_back(start);
    out.stages.push_back(a0);
    int a = a0;
    Vec2 p = start, t;
    if (!tangent(a, p, t)) return;
    double h = std::min(0.5 * seed.size, 0.01 * scale_);
    const double h_min = 1e-10 * scale_, h_max = 0.05 * scale_;
    double travelled = 0;
    int tiny_corners = 0;
    bool closed = false;
    while (pts.size() < opt_.max_points) {
      Vec2 np, nt;
      const bool ok = step_point(a, p + h * t, np, viol) && tangent(a, np, nt);
      double turn = ok ? std::acos(std::clamp(dot(t, nt), -1.0, 1.0)) : 0;
      const double chord = ok ? length(np - p) : 0;
      if (ok && (turn > opt_.max_turn || chord > 2 * h || dot(np - p, t) <= 0)) {
        if (h > h_min) {
          h *= 0.5;
          continue;
        }
      }
      if (!ok) {
        if (viol >= 0 && viol != a) {
          // Leaving through stage `viol`: find the corner by bisection on the step length.
          double lo = 0, hi = h;
          Vec2 best = p;
          for (int it = 0; it < 60 && hi - lo > 1e-15 * scale_; ++it) {
            const double mid = 0.5 * (lo + hi);
            Vec2 m;
            int vm;
            if (step_point(a, p + mid * t, m, vm)) {
              lo = mid;
              best = m;
            } else {
              hi = mid;
              if (vm >= 0) viol = vm;
            }
          }
          if (closes(start, a0, a, p, best, travelled)) {
            closed = true;
            break;
          }
          if (length(best - p) > 0) {
            travelled += length(best - p);
            pts.push_back(best);
            out.stages.push_back(viol);
          } else {
            out.stages.back() = viol;
          }
          out.corners.push_back(pts.size() - 1);
          out.component.touches_parent_boundary = true;
          tiny_corners = length(best - p) < 1e-9 * scale_ ? tiny_corners + 1 : 0;
          if (tiny_corners > 8 || out.corners.size() > 64) break;
          a = viol;
          p = best;
          if (!tangent(a, p, t)) break;
          h = std::max(h, 1e-6 * scale_);
          continue;
        }
        if (h > h_min) {
          h *= 0.5;
          continue;
        }
        break;  // cannot continue
      }
      if (closes(start, a0, a, p, np, travelled)) {
        closed = true;
        break;
      }
      travelled += chord;
      pts.push_back(np);
      out.stages.push_back(a);
      p = np;
      t = nt;
      const double grow = turn > 1e-12 ? 0.7 * opt_.max_turn / turn : 2.0;
      h = std::clamp(h * std::clamp(grow, 0.5, 2.0), h_min, h_max);
    }
    if (!closed) {
      result_.diagnostics.push_back("component from (" + std::to_string(seed.p.x) + ", " +
                                    std::to_string(seed.p.y) + ") did not close after " +
                                    std::to_string(pts.size()) + " points (" +
                                    std::to_string(out.corners.size()) +
                                    " corners: outlines closer than the tracer resolves); dropped");
      // Seeds along the failed path are not retried: each would fail the same way.
      failed_.push_back(std::move(pts));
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
          pts, true, opt_.eps, [&f, used, tol](Vec2 x) { return project_to_outline(f, used, x, tol); },
          out.corners);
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
  std::vector<Seed> seeds_;
  std::vector<std::vector<Vec2>> failed_;  // paths of traces that did not close
  std::vector<std::pair<Box2, size_t>> boxes_;
  ContourResult result_;
};

}  // namespace

ContourResult trace_contours(const ReflectionField& field, const ContourOptions& options) {
  return Tracer(field, options).run();
}

Vec2 project_to_outline(const ReflectionField& field, const std::vector<int>& stages, Vec2 p,
                        double tol) {
  Vec2 best = p;
  double best_d = INFINITY;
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
