#include "common/device_path.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric::drivers {

using forest::Point;

namespace {

// Distance of p from the line through a and d, and p's parameter along a -> d.
struct ChordPosition {
  double off, t;
};
ChordPosition chord_position(Point a, Point d, Point p) {
  const double dx = d.x - a.x, dy = d.y - a.y, len2 = dx * dx + dy * dy;
  if (len2 == 0) return {std::hypot(p.x - a.x, p.y - a.y), 0};
  const double len = std::sqrt(len2);
  return {std::abs((p.x - a.x) * dy - (p.y - a.y) * dx) / len,
          ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2};
}

// Inner points of a run of lines from a to d, in order, all within tol of segment a -> d and
// projecting onto it in order (so the polyline folds back nowhere).
bool one_line(Point a, const std::vector<Point>& inner, Point d, double tol) {
  double last_t = 0;
  for (const Point& p : inner) {
    const ChordPosition c = chord_position(a, d, p);
    if (c.off > tol || c.t < last_t - 1e-12 || c.t > 1 + 1e-12) return false;
    last_t = c.t;
  }
  return true;
}

}  // namespace

bool is_straight(const Point (&q)[4], double tol) {
  for (int k = 1; k <= 2; ++k) {
    const ChordPosition c = chord_position(q[0], q[3], q[k]);
    if (c.off > tol || c.t < -1e-9 || c.t > 1 + 1e-9) return false;
  }
  return true;
}

double path_tolerance(const forest::Forest& f, const VectorPage& page, double floor) {
  const double t = f.tolerance / 8 * std::min(page.scale, page.scale_y);
  return t > floor ? t : floor;  // also for a NaN tolerance
}

DeviceLoop device_loop(const VectorPage& page, const forest::Bezier* b, size_t n, double tol) {
  DeviceLoop loop;
  if (n == 0) return loop;
  std::vector<DeviceSegment> cubics(n);
  std::vector<Point> starts(n);
  for (size_t i = 0; i < n; ++i) {
    const Point q[4] = {page.map(b[i].p[0]), page.map(b[i].p[1]), page.map(b[i].p[2]),
                        page.map(b[i].p[3])};
    starts[i] = q[0];
    cubics[i] = {is_straight(q, tol / 2), q[1], q[2], q[3]};
  }
  // Start after a cubic, or at the sharpest corner of an all-line loop.
  size_t first = 0;
  bool found = false;
  for (size_t i = 0; i < n && !found; ++i)
    if (!cubics[(i + n - 1) % n].line) first = i, found = true;
  if (!found) {
    double sharpest = -1;
    for (size_t i = 0; i < n; ++i) {
      const Point a = starts[(i + n - 1) % n], v = starts[i], d = cubics[i].end;
      const double turn = chord_position(a, d, v).off;
      if (turn > sharpest) sharpest = turn, first = i;
    }
  }
  loop.start = starts[first];
  // A run of lines: from run_start through `inner` to run_end. Runs are capped so that a
  // hostile forest's long straight loop costs linear time.
  constexpr size_t kMaxInner = 64;
  bool in_run = false;
  Point run_start{}, run_end{};
  std::vector<Point> inner;
  auto flush = [&] {
    if (in_run) loop.segments.push_back({true, {}, {}, run_end});
    in_run = false;
    inner.clear();
  };
  for (size_t k = 0; k < n; ++k) {
    const size_t i = (first + k) % n;
    const DeviceSegment& s = cubics[i];
    if (!s.line) {
      flush();
      loop.segments.push_back(s);
      continue;
    }
    if (in_run && inner.size() < kMaxInner) {
      inner.push_back(run_end);
      if (one_line(run_start, inner, s.end, tol / 16)) {
        run_end = s.end;
        continue;
      }
      inner.pop_back();
    }
    flush();
    in_run = true;
    run_start = starts[i];
    run_end = s.end;
  }
  flush();
  return loop;
}

}  // namespace catoptric::drivers
