#include "contour/component_search.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace catoptric {

namespace {

constexpr double kSafety = 2.0;
constexpr int kMaxStages = 20;

struct Sample {
  Vec2 p;
  int fail;  // first failing stage, -1 inside
  int count;
  double v[kMaxStages];
  Vec2 g[kMaxStages];
};

class StartFinder {
 public:
  StartFinder(const ReflectionField& f, double min_feature)
      : field_(f), scale_(f.scale()), min_feature_(min_feature) {}

  StartSearch run() {
    const Box2& w = field_.window();
    const Vec2 c = w.center(), h = w.half();
    // Square cells covering the window, 8 across its longer side.
    const double side = 2 * std::max(h.x, h.y);
    const int nx = std::max(1, int(std::ceil(2 * h.x / side * 8))),
              ny = std::max(1, int(std::ceil(2 * h.y / side * 8)));
    const double cell = std::max(2 * h.x / nx, 2 * h.y / ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        refine(Vec2(c.x - h.x + (i + 0.5) * 2 * h.x / nx, c.y - h.y + (j + 0.5) * 2 * h.y / ny),
               0.5 * cell);
    return {std::move(starts_), cells_};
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
      // Farthest cell point from the sample: the diagonal from a corner, half of it from the
      // centre.
      const double reach = (i == 0 ? 1.0 : 2.0) * half * std::sqrt(2.0);
      if (v > kSafety * lip * reach) return true;
    }
    return false;
  }

  void refine(Vec2 c, double half) {
    ++cells_;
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
      for (int i = 1; i < 5 && simple; ++i) simple = length(s[i].g[f] - g0) < 0.25 * length(g0);
      if (simple && half < 0.02 * scale_) {
        add_start(s, half);
        return;
      }
    }
    if (2 * half <= min_feature_) {
      if (any_in && any_out)
        add_start(s, half);
      else if (!any_in)
        probe_minimum(s, c, half);
      return;
    }
    const double q = 0.5 * half;
    refine(c + Vec2(-q, -q), q);
    refine(c + Vec2(q, -q), q);
    refine(c + Vec2(q, q), q);
    refine(c + Vec2(-q, q), q);
  }

  // An uncertified leaf with every sample outside may still hold a sliver narrower than the
  // leaf (a shallow valley of its failing stage). Newton steps towards the failing stage's
  // zero from the sample nearest to it (|v| / |grad|), kept within the leaf's neighbourhood,
  // find a point inside if the valley dips below zero there.
  void probe_minimum(const Sample* s, Vec2 c, double half) {
    int best = -1;
    double best_d = INFINITY;
    for (int i = 0; i < 5; ++i) {
      const int f = s[i].fail;
      const double l = length(s[i].g[f]);
      if (!(l > 0)) continue;
      const double d = s[i].v[f] / l;
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    if (best < 0 || best_d > 4 * half) return;
    Vec2 p = s[best].p;
    for (int it = 0; it < 12; ++it) {
      double vals[kMaxStages];
      Vec2 gr[kMaxStages];
      const int n = field_.stages(p, vals, gr);
      int f = -1;
      for (int k = 0; k < n; ++k)
        if (vals[k] >= 0) {
          f = k;
          break;
        }
      if (f < 0) {
        add_start_between(p, s[best].p, half);
        return;
      }
      const double g2 = dot(gr[f], gr[f]);
      if (!(g2 > 0) || !std::isfinite(g2)) return;
      Vec2 step = -(vals[f] / g2) * gr[f];
      const double l = length(step);
      if (l > half) step *= half / l;
      // Overshoot a little so that a point exactly on the zero set lands inside.
      p += 1.05 * step;
      if (std::max(std::abs(p.x - c.x), std::abs(p.y - c.y)) > 3 * half) return;
    }
  }

  void add_start_between(Vec2 a, Vec2 b, double half) {
    for (int it = 0; it < 200 && length(b - a) > 1e-14 * scale_; ++it) {
      const Vec2 m = 0.5 * (a + b);
      (field_.inside(m) ? a : b) = m;
    }
    starts_.push_back({a, b, half});
  }

  void add_start(const Sample* s, double half) {
    int in = -1, out = -1;
    for (int i = 0; i < 5; ++i) (s[i].fail < 0 ? in : out) = i;
    Vec2 a = s[in].p, b = s[out].p;
    for (int it = 0; it < 200 && length(b - a) > 1e-14 * scale_; ++it) {
      const Vec2 m = 0.5 * (a + b);
      (field_.inside(m) ? a : b) = m;
    }
    starts_.push_back({a, b, half});
  }

  const ReflectionField& field_;
  double scale_, min_feature_;
  std::vector<OutlineStart> starts_;
  size_t cells_ = 0;
};

}  // namespace

StartSearch find_outline_starts(const ReflectionField& field, double min_feature) {
  return StartFinder(field, min_feature).run();
}

}  // namespace catoptric
