#include "reflect/level1.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/bezier_fit.hpp"
#include "core/ray.hpp"
#include "core/roots.hpp"

namespace catoptric {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;

// Distance from x to the half-line from `origin` along the unit `dir`.
double half_line_distance(const Vec3& x, const Vec3& origin, const Vec3& dir) {
  const Vec3 v = x - origin;
  const double t = dot(v, dir);
  return t > 0 ? length(v - t * dir) : length(v);
}
}  // namespace

// S cut by the plane through the axis and half-plane direction w(phi): in that plane's frame
// (x along the axis towards the eye, y along w(phi)), scaled so that O is the unit circle.
struct Level1Reflection::Section {
  Vec2 cp;    // centre of S's section circle
  double rp;  // its radius (0 when the plane touches S)
  bool cuts;  // the plane meets S
};

Level1Reflection::Level1Reflection(const Scene& scene, int reflected, int mirror) : camera_(scene) {
  init(scene.spheres.at(reflected), scene.spheres.at(mirror));
}

Level1Reflection::Level1Reflection(const Camera& camera, const Sphere& reflected,
                                   const Sphere& mirror)
    : camera_(camera) {
  init(reflected, mirror);
}

void Level1Reflection::init(const Sphere& reflected, const Sphere& mirror) {
  eye_ = Viewpoint::of(camera_);
  c_ = mirror.center;
  r_ = mirror.radius;
  s_center_ = reflected.center;
  rho_ = reflected.radius;
  a_eye_ = -eye_.ray_direction_to(c_);
  inv_eye_ = r_ * eye_.inverse_distance(c_);
  theta_rim_ = std::atan2(std::sqrt((1 - inv_eye_) * (1 + inv_eye_)), inv_eye_);
  Vec3 w = camera_.right() - dot(camera_.right(), a_eye_) * a_eye_;
  if (length(w) < 1e-6) w = camera_.up() - dot(camera_.up(), a_eye_) * a_eye_;
  w1_ = normalize(w);
  w2_ = cross(a_eye_, w1_);
  const Vec3 rel = s_center_ - c_;
  s_c_ = dot(rel, a_eye_);
  const Vec3 perp = rel - s_c_ * a_eye_;
  delta_ = length(perp);
  phi_c_ = delta_ > 0 ? std::atan2(dot(perp, w2_), dot(perp, w1_)) : 0.0;
}

Vec2 Level1Reflection::axis_image() const {
  // The point of O facing the eye lies on the axis: its image is the axis's image.
  return camera_.project(c_ + r_ * a_eye_);
}

Vec3 Level1Reflection::mirror_point_at(double phi, double theta) const {
  const Vec3 w = std::cos(phi) * w1_ + std::sin(phi) * w2_;
  return c_ + r_ * (std::cos(theta) * a_eye_ + std::sin(theta) * w);
}

double Level1Reflection::phi_of_image(Vec2 p) const {
  const Ray ray = camera_.eye_ray(p.x, p.y);
  // A point of the eye ray relative to O's centre, minus its axis component.
  Vec3 x = eye_.at_infinity ? ray.origin - c_ : ray.dir;
  x -= dot(x, a_eye_) * a_eye_;
  return std::atan2(dot(x, w2_), dot(x, w1_));
}

double Level1Reflection::phi_of_psi(double psi) const {
  return phi_c_ - std::asin(std::clamp(rho_ / delta_ * std::sin(psi), -1.0, 1.0));
}

// The plane at signed distance rho sin(psi) from S's centre: exact section radius.
Level1Reflection::Section Level1Reflection::section_at_psi(double psi) const {
  const double q = std::clamp(rho_ / delta_ * std::sin(psi), -1.0, 1.0);
  const double cos_d = std::sqrt((1 - q) * (1 + q));  // cos(phi_c - phi) > 0
  const double rp = std::fabs(psi) >= kPi / 2 ? 0.0 : rho_ * std::cos(psi) / r_;
  return {Vec2(s_c_, delta_ * cos_d) / r_, rp, true};
}

Level1Reflection::Section Level1Reflection::section_at_phi(double phi) const {
  const double dist = std::fabs(delta_ * std::sin(phi_c_ - phi));
  const Vec2 cp = Vec2(s_c_, delta_ * std::cos(phi_c_ - phi)) / r_;
  if (dist >= rho_) return {cp, 0.0, false};
  return {cp, std::sqrt((rho_ - dist) * (rho_ + dist)) / r_, true};
}

HalfPlaneInterval Level1Reflection::solve(const Section& s) const {
  HalfPlaneInterval out;
  if (!s.cuts) return out;
  const double inv = inv_eye_;
  // Clearance of the mirror half-line from mirror point angle th to the section circle.
  const auto f = [&](double th) {
    const Vec2 m(std::cos(th), std::sin(th));
    const Vec2 d = normalize(inv * m - Vec2(1, 0));  // eye ray direction, scaled by inv
    const Vec2 r = d - 2 * dot(d, m) * m;
    const Vec2 v = s.cp - m;
    const double t = dot(v, r);
    const double dist = t > 0 ? std::fabs(r.x * v.y - r.y * v.x) : length(v);
    return dist - s.rp;
  };
  const double tr = theta_rim_;
  const double f0 = f(0.0), fr = f(tr);
  if (f0 < 0) {
    out = {false, 0.0, fr < 0 ? tr : roots::bracketed(f, 0.0, tr, f0, fr), true, fr < 0};
    return out;
  }
  if (fr < 0) {
    out = {false, roots::bracketed(f, 0.0, tr, f0, fr), tr, false, true};
    return out;
  }
  // Neither the axis ray nor the rim ray: the interval surrounds the ray through the
  // section's centre, if that centre can be reached at all (else the section is in shadow).
  if (s.cp.y <= 0) return out;
  const double q = length(s.cp);
  double t[4];
  if (planar_mirror_angles(inv, 1 / q, std::atan2(s.cp.y, s.cp.x), t) == 0) return out;
  const double tc = std::min(t[0], tr);
  const double fc = s.rp > 0 ? f(tc) : 0.0;
  if (!(fc < 0)) return {false, tc, tc, false, false};  // the section is a point (or rounds to one)
  out = {false, roots::bracketed(f, 0.0, tc, f0, fc), roots::bracketed(f, tc, tr, fc, fr), false,
         false};
  return out;
}

HalfPlaneInterval Level1Reflection::interval_at_phi(double phi) const {
  return solve(section_at_phi(phi));
}
HalfPlaneInterval Level1Reflection::interval_at_psi(double psi) const {
  return solve(section_at_psi(psi));
}

double Level1Reflection::rim_clearance(double phi) const {
  const Vec3 m = mirror_point_at(phi, theta_rim_);
  return half_line_distance(s_center_, m, eye_.ray_direction_to(m)) - rho_;
}

double Level1Reflection::region_function(Vec2 p) const {
  const Ray ray = camera_.eye_ray(p.x, p.y);
  const double outline = half_line_distance(c_, ray.origin, ray.dir) - r_;
  if (outline >= 0) return outline;
  const double t = ray_sphere_front(ray, c_, r_);
  if (t == kNoHit) return r_;  // the ray starts inside O (orthographic near plane)
  const Vec3 m = ray.origin + t * ray.dir;
  const Vec3 rd = normalize(reflect_dir(ray.dir, (m - c_) / r_));
  return std::max(outline, half_line_distance(s_center_, m, rd) - rho_);
}

bool Level1Reflection::project_along(Vec2 p, Vec2 dir, double reach, Vec2& out) const {
  const auto f = [&](double s) { return region_function(p + s * dir); };
  const double f0 = f(0.0);
  if (f0 == 0) {
    out = p;
    return true;
  }
  // Steps from rounding level growing 4 times: the first sign change is the nearest crossing
  // unless two crossings lie within a factor 4 of distance from p (a coarse first step would
  // jump over thin slivers and settle on a farther crossing).
  double prev = 0;
  for (double h = reach * 1e-12; prev < reach; prev = h, h = std::min(4 * h, reach)) {
    for (double sgn : {1.0, -1.0}) {
      const double fs = f(sgn * h);
      if ((fs < 0) != (f0 < 0) || fs == 0) {
        out = p + roots::bracketed(f, sgn * prev, sgn * h, prev > 0 ? f(sgn * prev) : f0, fs) * dir;
        return true;
      }
    }
  }
  return false;
}

// ---------------------------------------------------------------------------------------
// Assembling the loops.

namespace {

enum class PieceKind { kTangency, kRim };

struct Piece {
  PieceKind kind;
  double t0, t1;
  std::function<Vec2(double)> eval;
  // Known exact end points (where a tangency branch meets O's outline the per-plane solve is
  // 0/0 up to rounding; the contact point is the rim point of that plane).
  bool fixed_ends = false;
  Vec2 p0{0.0}, p1{0.0};
};

double signed_area(const std::vector<Vec2>& pts) {
  double a = 0;
  for (size_t i = 0, n = pts.size(); i < n; ++i) {
    const Vec2& p = pts[i];
    const Vec2& q = pts[(i + 1) % n];
    a += p.x * q.y - p.y * q.x;
  }
  return 0.5 * a;
}

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return length(p - (a + t * ab));
}

struct Level1Assembler {
  const Level1Reflection& g;
  double tol, max_len;
  Level1Result& result;

  // Adaptive sampling of [t0, t1): pushes the start of every final sub-interval.
  void subdivide(const Piece& pc, double ta, const Vec2& pa, double tb, const Vec2& pb, int depth,
                 std::vector<Vec2>& out) {
    const double tm = 0.5 * (ta + tb);
    const Vec2 pm = pc.eval(tm);
    const bool finite = std::isfinite(pm.x) && std::isfinite(pm.y);
    if (finite && depth < 26 && (segment_distance(pm, pa, pb) > tol || length(pb - pa) > max_len)) {
      subdivide(pc, ta, pa, tm, pm, depth + 1, out);
      subdivide(pc, tm, pm, tb, pb, depth + 1, out);
      return;
    }
    out.push_back(pa);
  }

  void sample(const Piece& pc, std::vector<Vec2>& out) {
    const int n0 = std::max(4, int(std::ceil(16 * std::fabs(pc.t1 - pc.t0) / kPi)));
    double ta = pc.t0;
    Vec2 pa = pc.fixed_ends ? pc.p0 : pc.eval(ta);
    for (int i = 1; i <= n0; ++i) {
      const double tb = pc.t0 + (pc.t1 - pc.t0) * i / n0;
      const Vec2 pb = i == n0 && pc.fixed_ends ? pc.p1 : pc.eval(tb);
      subdivide(pc, ta, pa, tb, pb, 0, out);
      ta = tb;
      pa = pb;
    }
  }

  // A closed loop from pieces joined end to start; corners where the kind changes.
  Level1Loop loop(const std::vector<Piece>& pieces, bool hole) {
    Level1Loop lp;
    lp.hole = hole;
    std::vector<Vec2>& pts = lp.component.points;
    for (size_t k = 0; k < pieces.size(); ++k) {
      const size_t start = pts.size();
      sample(pieces[k], pts);
      const PieceKind prev = pieces[(k + pieces.size() - 1) % pieces.size()].kind;
      if (pieces.size() > 1 && prev != pieces[k].kind && pts.size() > start)
        lp.corners.push_back(start);
      if (pieces[k].kind == PieceKind::kRim) lp.component.touches_parent_boundary = true;
    }
    // Drop non-finite points (reported) and exact duplicates at the joins.
    std::vector<Vec2> clean;
    std::vector<size_t> remap(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      remap[i] = clean.size();
      if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y)) {
        result.diagnostics.push_back("a contour point could not be solved (dropped)");
        continue;
      }
      if (!clean.empty() && clean.back() == pts[i]) {
        remap[i] = clean.size() - 1;  // the kept copy
        continue;
      }
      clean.push_back(pts[i]);
    }
    while (clean.size() > 1 && clean.back() == clean.front()) clean.pop_back();
    for (size_t& c : lp.corners) c = std::min(remap[c], clean.empty() ? 0 : clean.size() - 1);
    pts = clean;
    const double area = signed_area(pts);
    if ((area < 0) != hole) {  // outer loops counter-clockwise, holes clockwise
      std::reverse(pts.begin(), pts.end());
      for (size_t& c : lp.corners) c = pts.size() - 1 - c;
    }
    std::sort(lp.corners.begin(), lp.corners.end());
    return lp;
  }
};

// Break points for fit_cubic_chain: the corners, plus extra nodes wherever the stretch
// between two consecutive ones is nearly closed (its chord under half its length), as when
// the two cusps of a small contact with O's outline nearly coincide. The fitter bounds a
// cubic's arms by its chord and measures only cubic-to-curve distances, so such a stretch
// would come back as one tiny cubic beside the cusps. An extra node at a smooth point gets
// one-sided tangents from both sides that agree to the projection's precision (G1 there).
std::vector<size_t> fit_nodes(const std::vector<Vec2>& pts, const std::vector<size_t>& corners) {
  const size_t n = pts.size();
  if (corners.empty() || n < 8) return corners;
  std::vector<size_t> nodes = corners;
  for (int pass = 0; pass < 8; ++pass) {
    std::vector<size_t> next;
    for (size_t k = 0; k < nodes.size(); ++k) {
      const size_t i = nodes[k], j = nodes[(k + 1) % nodes.size()];
      next.push_back(i);
      const size_t span = (j + n - i) % n == 0 ? n : (j + n - i) % n;
      double path = 0;
      for (size_t m = 0; m < span; ++m) path += length(pts[(i + m + 1) % n] - pts[(i + m) % n]);
      if (span >= 4 && length(pts[j] - pts[i]) < 0.5 * path) next.push_back((i + span / 2) % n);
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    if (next.size() == nodes.size()) break;
    nodes = next;
  }
  return nodes;
}

}  // namespace

const char* level1_case_name(Level1Case c) {
  switch (c) {
    case Level1Case::kClear:
      return "clear of O's outline";
    case Level1Case::kReachesOutline:
      return "reaches O's outline";
    case Level1Case::kContainsAxis:
      return "contains the axis image";
    case Level1Case::kInShadow:
      return "in O's shadow (on the axis)";
    case Level1Case::kCrescent:
      return "crescent along O's outline";
    case Level1Case::kAnnulus:
      return "annulus along O's outline";
    case Level1Case::kUnreachable:
      return "in O's shadow";
  }
  return "?";
}

namespace {

// level1_numerical by its cases: the branches of the outline as functions of a parameter, the
// case analysis of where S lies (off the axis line: case A; on it: case B), the loops they give.
class Level1Numerical {
 public:
  Level1Numerical(const Level1Reflection& g, const Level1Options& opt, Level1Result& res)
      : g_(g),
        res_(res),
        tr_(g.theta_rim()),
        as_{g, opt.point_tol > 0 ? opt.point_tol : opt.eps,
            0.05 * length(g.image_at(0.0, g.theta_rim()) - g.axis_image()), res} {}

  std::vector<Level1Loop> loops() {
    if (!g_.axis_meets_sphere())
      off_axis();
    else
      on_axis();
    return std::move(loops_);
  }

 private:
  // Points of the branches: the near (lo) and far (hi) tangency and O's outline (the rim).
  Vec2 lo_at_phi(double phi) const {
    ++res_.half_plane_solves;
    const HalfPlaneInterval iv = g_.interval_at_phi(phi);
    return iv.empty ? kNan2 : g_.image_at(phi, iv.lo);
  }
  Vec2 hi_at_phi(double phi) const {
    ++res_.half_plane_solves;
    const HalfPlaneInterval iv = g_.interval_at_phi(phi);
    return iv.empty ? kNan2 : g_.image_at(phi, iv.hi);
  }
  Vec2 rim_at_phi(double phi) const { return g_.image_at(phi, tr_); }
  // Case A's loop parameter tau: lo branch for tau in [0, pi] (psi = tau - pi/2), hi branch for
  // tau in [pi, 2 pi] (psi = 3 pi/2 - tau).
  Vec2 tangency_at_tau(double tau) const {
    double tm = std::fmod(tau, kTwoPi);
    if (tm < 0) tm += kTwoPi;
    const bool lo_branch = tm <= kPi;
    const double psi = lo_branch ? tm - kPi / 2 : 1.5 * kPi - tm;
    ++res_.half_plane_solves;
    const HalfPlaneInterval iv = g_.interval_at_psi(psi);
    if (iv.empty) return kNan2;
    return g_.image_at(g_.phi_of_psi(psi), lo_branch ? iv.lo : iv.hi);
  }
  std::function<Vec2(double)> branch(Vec2 (Level1Numerical::*f)(double) const) const {
    return [this, f](double t) { return (this->*f)(t); };
  }

  // Case A: S misses the axis line. Planes by psi.
  void off_axis() {
    const double pc = g_.phi_of_reflected_center();
    const double delta = g_.axis_distance(), rho = g_.reflected_radius();
    const double alpha = std::asin(std::min(1.0, rho / delta));  // planes cut S within pc +- alpha
    const bool covered_lo = !g_.interval_at_psi(-kPi / 2).empty;
    const bool covered_hi = !g_.interval_at_psi(kPi / 2).empty;
    const auto tangency = branch(&Level1Numerical::tangency_at_tau);
    if (!(g_.rim_clearance(pc) < 0)) {
      // No rim ray meets S: either every section is reachable or none is.
      res_.configuration = covered_lo || covered_hi ? Level1Case::kClear : Level1Case::kUnreachable;
      if (covered_lo != covered_hi)
        res_.diagnostics.push_back("end planes disagree about reachability (grazing end point)");
      if (covered_lo || covered_hi)
        loops_.push_back(as_.loop({{PieceKind::kTangency, 0.0, kTwoPi, tangency}}, false));
      return;
    }
    res_.configuration = Level1Case::kReachesOutline;
    const auto rim = [&](double phi) { return g_.rim_clearance(phi); };
    const double pa = roots::bracketed(rim, pc - alpha, pc);
    const double pb = roots::bracketed(rim, pc, pc + alpha);
    const auto psi_of = [&](double phi) {
      return std::asin(std::clamp(delta / rho * std::sin(pc - phi), -1.0, 1.0));
    };
    const double psi1 = std::min(psi_of(pa), psi_of(pb)), psi2 = std::max(psi_of(pa), psi_of(pb));
    const double tau0 = covered_lo ? -kPi / 2 - psi1 : psi1 + kPi / 2;
    const double tau1 = covered_hi ? 1.5 * kPi - psi2 : psi2 + kPi / 2;
    const auto rim_psi = [this](double psi) { return g_.image_at(g_.phi_of_psi(psi), tr_); };
    std::vector<Piece> pieces;
    pieces.push_back(
        {PieceKind::kTangency, tau0, tau1, tangency, true, rim_psi(psi1), rim_psi(psi2)});
    pieces.push_back({PieceKind::kRim, psi2, psi1, rim_psi});
    loops_.push_back(as_.loop(pieces, false));
  }

  // Case B: S meets the axis line; every plane cuts it; planes by phi.
  void on_axis() {
    // The reflected axis ray: from the point facing the eye, back along the axis.
    const Vec3 facing = g_.mirror_center() + g_.mirror_radius() * g_.axis_to_eye();
    const bool axis_hit =
        half_line_distance(g_.reflected_center(), facing, g_.axis_to_eye()) < g_.reflected_radius();
    const double p0 = g_.phi_of_reflected_center();
    const auto lo = branch(&Level1Numerical::lo_at_phi), hi = branch(&Level1Numerical::hi_at_phi);
    const auto rim_branch = branch(&Level1Numerical::rim_at_phi);
    if (axis_hit) {
      res_.configuration = Level1Case::kContainsAxis;
      loops_.push_back(as_.loop({{PieceKind::kTangency, p0, p0 + kTwoPi, hi}}, false));
      return;
    }
    const double rc0 = g_.rim_clearance(p0), rcpi = g_.rim_clearance(p0 + kPi);
    if (!(rc0 < 0)) {
      res_.configuration = Level1Case::kInShadow;
    } else if (rcpi < 0 || g_.axis_distance() == 0) {
      res_.configuration = Level1Case::kAnnulus;
      loops_.push_back(as_.loop({{PieceKind::kRim, p0, p0 + kTwoPi, rim_branch}}, false));
      loops_.push_back(as_.loop({{PieceKind::kTangency, p0, p0 + kTwoPi, lo}}, true));
    } else {
      res_.configuration = Level1Case::kCrescent;
      const auto rim = [&](double phi) { return g_.rim_clearance(phi); };
      const double pa = roots::bracketed(rim, p0 - kPi, p0);
      const double pb = roots::bracketed(rim, p0, p0 + kPi);
      std::vector<Piece> pieces;
      pieces.push_back({PieceKind::kTangency, pa, pb, lo, true, rim_at_phi(pa), rim_at_phi(pb)});
      pieces.push_back({PieceKind::kRim, pb, pa, rim_branch});
      loops_.push_back(as_.loop(pieces, false));
    }
  }

  static inline const Vec2 kNan2 = Vec2(std::nan(""), std::nan(""));
  const Level1Reflection& g_;
  Level1Result& res_;
  const double tr_;
  Level1Assembler as_;
  std::vector<Level1Loop> loops_;
};

}  // namespace

Level1Result level1_numerical(const Level1Reflection& g, const Level1Options& opt) {
  Level1Result res;
  for (Level1Loop& lp : Level1Numerical(g, opt, res).loops()) {
    if (lp.component.points.size() < 3) {
      res.diagnostics.push_back("a loop with fewer than 3 points was dropped");
      continue;
    }
    if (opt.fit_beziers) {
      const std::vector<Vec2>& pts = lp.component.points;
      // The fitter holds eps at 33 samples per cubic; between them a cubic may bulge a few
      // per cent further, so it is asked for 0.9 eps (checked by tests with 40 samples and
      // from the curve's side, tests/reflect/level1_test.cpp).
      lp.component.beziers = fit_cubic_chain(
          pts, true, 0.9 * opt.eps, [&](Vec2 p) { return project_to_level1_outline(g, pts, p); },
          fit_nodes(pts, lp.corners));
    }
    res.loops.push_back(std::move(lp));
  }
  return res;
}

std::vector<ContourComponent> level1_contour_numerical(const Scene& scene, int reflected,
                                                       int mirror, double eps) {
  const Level1Reflection g(scene, reflected, mirror);
  Level1Options opt;
  opt.eps = eps;
  Level1Result r = level1_numerical(g, opt);
  std::vector<ContourComponent> out;
  for (Level1Loop& lp : r.loops) out.push_back(std::move(lp.component));
  return out;
}

Vec2 refine_level1_contour_point(const Level1Reflection& g, Vec2 p) {
  const double phi = g.phi_of_image(p);
  const HalfPlaneInterval iv = g.interval_at_phi(phi);
  if (iv.empty) return p;
  Vec2 best = p;
  double bd = INFINITY;
  const auto consider = [&](double theta) {
    const Vec2 q = g.image_at(phi, theta);
    if (length(q - p) < bd) {
      bd = length(q - p);
      best = q;
    }
  };
  if (!iv.lo_axis) consider(iv.lo);
  consider(iv.hi);
  return best;
}

Vec2 project_to_level1_outline(const Level1Reflection& g, const std::vector<Vec2>& pts, Vec2 p) {
  const size_t n = pts.size();
  if (n < 2) return p;
  size_t best = 0;
  double bd = INFINITY;
  for (size_t i = 0; i < n; ++i) {
    const double d = segment_distance(p, pts[i], pts[(i + 1) % n]);
    if (d < bd) {
      bd = d;
      best = i;
    }
  }
  const Vec2 a = pts[best], b = pts[(best + 1) % n];
  const double len = length(b - a);
  const double t = len > 0 ? std::clamp(dot(p - a, b - a) / (len * len), 0.0, 1.0) : 0.0;
  const Vec2 nearest = a + t * (b - a);  // on the polyline
  Vec2 out;
  // The root along the segment's normal, unless it is not near (beyond a cusp, or on another
  // branch): then the polyline point refined onto the contour in its plane. Either way the
  // result is a true contour point, so |result - p| never understates the distance.
  if (len > 0) {
    const Vec2 dir = (b - a) / len;
    if (g.project_along(p, Vec2(-dir.y, dir.x), 4 * (len + bd), out) && length(out - p) <= bd + len)
      return out;
  }
  const Vec2 r = refine_level1_contour_point(g, nearest);
  return r == nearest ? (t < 0.5 ? a : b) : r;
}

}  // namespace catoptric
