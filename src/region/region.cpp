#include "region/region.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>

namespace catoptric {

using ClipperLib::Clipper;
using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

struct Region::Impl {
  Grid grid{1.0};
  Paths paths;  // Clipper's output orientation: outer positive, holes negative
};

Region::Region() : impl_(std::make_unique<Impl>()) {}
Region::Region(const Grid& grid) : impl_(std::make_unique<Impl>()) { impl_->grid = grid; }
Region::~Region() = default;
Region::Region(const Region& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
Region& Region::operator=(const Region& o) {
  *impl_ = *o.impl_;
  return *this;
}
Region::Region(Region&&) noexcept = default;
Region& Region::operator=(Region&&) noexcept = default;

const Grid& Region::grid() const { return impl_->grid; }

namespace {
Paths execute(ClipperLib::ClipType type, const Paths& a, const Paths& b,
              ClipperLib::PolyFillType fill = ClipperLib::pftNonZero) {
  Clipper c;
  c.AddPaths(a, ClipperLib::ptSubject, true);
  c.AddPaths(b, ClipperLib::ptClip, true);
  Paths out;
  c.Execute(type, out, fill, fill);
  return out;
}

Paths to_paths(const Grid& grid, const std::vector<Polygon>& loops) {
  Paths in;
  for (const Polygon& loop : loops) {
    Path p;
    p.reserve(loop.size());
    for (const Vec2& v : loop) {
      const IntPoint q(grid.to_fixed(v.x), grid.to_fixed(v.y));
      if (p.empty() || !(p.back() == q)) p.push_back(q);
    }
    while (p.size() > 1 && p.front() == p.back()) p.pop_back();
    if (p.size() >= 3) in.push_back(std::move(p));
  }
  return in;
}
}  // namespace

Region Region::from_loops(const Grid& grid, const std::vector<Polygon>& loops) {
  Region r(grid);
  // A union with nothing, even-odd: normalises orientation and resolves self-touching loops.
  r.impl_->paths = execute(ClipperLib::ctUnion, to_paths(grid, loops), {}, ClipperLib::pftEvenOdd);
  return r;
}

Region Region::from_oriented_loops(const Grid& grid, const std::vector<Polygon>& loops) {
  Region r(grid);
  r.impl_->paths = execute(ClipperLib::ctUnion, to_paths(grid, loops), {}, ClipperLib::pftPositive);
  return r;
}

bool Region::contains(Vec2 p) const {
  const IntPoint q(impl_->grid.to_fixed(p.x), impl_->grid.to_fixed(p.y));
  // Clipper's result has outer loops positive and holes negative: the winding number decides.
  int winding = 0;
  for (const Path& path : impl_->paths) {
    const int in = ClipperLib::PointInPolygon(q, path);  // 1 inside, -1 on, 0 outside
    if (in == -1) return true;
    if (in == 1) winding += ClipperLib::Orientation(path) ? 1 : -1;
  }
  return winding > 0;
}

Region Region::rectangle(const Grid& grid, double x0, double y0, double x1, double y1) {
  return from_loops(grid, {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}});
}

namespace {
struct IntBox {
  ClipperLib::cInt x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool meets(const IntBox& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};
IntBox box_of(const Path& p) {
  IntBox b{p[0].X, p[0].Y, p[0].X, p[0].Y};
  for (const IntPoint& q : p)
    b.x0 = std::min(b.x0, q.X), b.y0 = std::min(b.y0, q.Y), b.x1 = std::max(b.x1, q.X), b.y1 = std::max(b.y1, q.Y);
  return b;
}
std::vector<IntBox> boxes_of(const Paths& paths) {
  std::vector<IntBox> boxes;
  for (const Path& p : paths) boxes.push_back(box_of(p));
  return boxes;
}
IntBox box_of(const std::vector<IntBox>& boxes) {
  IntBox b = boxes[0];
  for (const IntBox& q : boxes)
    b.x0 = std::min(b.x0, q.x0), b.y0 = std::min(b.y0, q.y0), b.x1 = std::max(b.x1, q.x1), b.y1 = std::max(b.y1, q.y1);
  return b;
}
// Which of the four open half-planes beyond `box` (left, right, below, above) p lies in.
unsigned beyond(const IntPoint& p, const IntBox& box) {
  return unsigned(p.X < box.x0) | unsigned(p.X > box.x1) << 1 | unsigned(p.Y < box.y0) << 2 |
         unsigned(p.Y > box.y1) << 3;
}
// The loop with every run of consecutive vertices that share a half-plane beyond `box` cut to
// the run's two ends. The run and the chord that replaces it lie in that half-plane (it is
// convex), so together they wind round no point of the box: the loop's winding number, and so
// the region it gives with any other loops, is unchanged at every point of the box, and every
// edge that reaches into the box is kept as it was. A loop left with fewer than 3 vertices winds
// round no point of the box and is dropped (empty result). A parent's long outline clipped
// against a small child's box shrinks to the few edges near that box.
Path reduced_to(const Path& loop, const IntBox& box) {
  const size_t n = loop.size();
  std::vector<unsigned> m(n);
  for (size_t i = 0; i < n; ++i) m[i] = beyond(loop[i], box);
  // Start where no run goes on across the start (a vertex in the box, or one sharing no
  // half-plane with the vertex before it), else anywhere: any cut into runs keeps the winding.
  size_t s = 0;
  for (size_t i = 0; i < n; ++i)
    if (m[i] == 0 || (m[i] & m[(i + n - 1) % n]) == 0) {
      s = i;
      break;
    }
  Path out;
  for (size_t k = 0; k < n;) {
    const size_t i = (s + k) % n;
    out.push_back(loop[i]);
    unsigned common = m[i];
    size_t j = k + 1;
    if (common != 0) {
      while (j < n && (common & m[(s + j) % n]) != 0) common &= m[(s + j) % n], ++j;
      if (j - 1 > k) out.push_back(loop[(s + j - 1) % n]);
    }
    k = j;
  }
  if (out.size() < 3) return {};
  return out;
}

// The loops whose boxes meet `box`, each reduced to it. A loop whose box misses it has winding
// number 0 at every point of `box`, and reduced_to keeps each loop's winding there, so the region
// these give agrees with the whole region at every point of `box`.
Paths meeting(const Paths& paths, const std::vector<IntBox>& boxes, const IntBox& box) {
  Paths out;
  for (size_t i = 0; i < paths.size(); ++i)
    if (boxes[i].meets(box))
      if (Path r = reduced_to(paths[i], box); !r.empty()) out.push_back(std::move(r));
  return out;
}
Paths meeting(const Paths& paths, const IntBox& box) { return meeting(paths, boxes_of(paths), box); }
}  // namespace

// The intersection lies in both regions' boxes, so each operand's loops that miss the other's
// box are left out before the sweep (Clipper's cost grows with all the edges it is given).
Region Region::intersect(const Region& o) const {
  Region r(impl_->grid);
  if (empty() || o.empty()) return r;
  const Paths &a = impl_->paths, &b = o.impl_->paths;
  const std::vector<IntBox> ba = boxes_of(a), bb = boxes_of(b);
  const IntBox box_a = box_of(ba), box_b = box_of(bb);
  if (!box_a.meets(box_b)) return r;
  r.impl_->paths = execute(ClipperLib::ctIntersection, meeting(a, ba, box_b), meeting(b, bb, box_a));
  return r;
}

Region Region::subtract(const Region& o) const {
  if (o.empty() || empty()) return *this;
  // Of the subtracted loops, those that miss this region's box change nothing (as in intersect).
  const Paths clip = meeting(o.impl_->paths, box_of(boxes_of(impl_->paths)));
  if (clip.empty()) return *this;
  Region r(impl_->grid);
  r.impl_->paths = execute(ClipperLib::ctDifference, impl_->paths, clip);
  return r;
}

Region Region::subtract_all(const std::vector<const Region*>& others) const {
  if (empty()) return *this;
  Clipper c;
  c.AddPaths(impl_->paths, ClipperLib::ptSubject, true);
  bool any = false;
  const IntBox box = box_of(boxes_of(impl_->paths));
  for (const Region* o : others)
    if (o && !o->empty()) {
      const Paths clip = meeting(o->impl_->paths, box);
      if (!clip.empty()) c.AddPaths(clip, ClipperLib::ptClip, true), any = true;
    }
  if (!any) return *this;
  Region r(impl_->grid);
  c.Execute(ClipperLib::ctDifference, r.impl_->paths, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return r;
}

Region Region::unite(const Region& o) const {
  if (o.empty()) return *this;
  if (empty()) return o;
  Region r(impl_->grid);
  r.impl_->paths = execute(ClipperLib::ctUnion, impl_->paths, o.impl_->paths);
  return r;
}

Region Region::without_slivers(double min_width) const {
  if (empty()) return *this;
  // Strictly simple loops, so a string of slivers touching at vertices comes apart.
  Paths simple;
  {
    Clipper c;
    c.StrictlySimple(true);
    c.AddPaths(impl_->paths, ClipperLib::ptSubject, true);
    c.Execute(ClipperLib::ctUnion, simple, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  }
  const double unit = impl_->grid.unit;
  Paths kept;
  bool dropped = false;
  for (Path& p : simple) {
    double perimeter = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      const IntPoint& a = p[i];
      const IntPoint& b = p[(i + 1) % p.size()];
      perimeter += std::hypot(double(b.X - a.X), double(b.Y - a.Y));
    }
    // 2 |area| / perimeter: a strip's width, a disc's radius.
    const double width = perimeter > 0 ? 2 * std::fabs(ClipperLib::Area(p)) / perimeter * unit : 0;
    if (width < min_width) {
      dropped = true;
      continue;
    }
    kept.push_back(std::move(p));
  }
  if (!dropped) return *this;
  Region r(impl_->grid);
  // Positive fill: a hole whose outer loop was dropped fills nothing.
  Clipper c;
  c.AddPaths(kept, ClipperLib::ptSubject, true);
  c.Execute(ClipperLib::ctUnion, r.impl_->paths, ClipperLib::pftPositive, ClipperLib::pftPositive);
  return r;
}

bool Region::empty() const { return impl_->paths.empty(); }

double Region::area() const {
  double a = 0;
  for (const Path& p : impl_->paths) a += ClipperLib::Area(p);
  return a * impl_->grid.unit * impl_->grid.unit;
}

size_t Region::vertex_count() const {
  size_t n = 0;
  for (const Path& p : impl_->paths) n += p.size();
  return n;
}

BBox2 Region::bbox() const {
  BBox2 b;
  if (empty()) return b;
  int64_t x0 = INT64_MAX, y0 = INT64_MAX, x1 = INT64_MIN, y1 = INT64_MIN;
  for (const Path& p : impl_->paths)
    for (const IntPoint& q : p) {
      x0 = std::min<int64_t>(x0, q.X);
      x1 = std::max<int64_t>(x1, q.X);
      y0 = std::min<int64_t>(y0, q.Y);
      y1 = std::max<int64_t>(y1, q.Y);
    }
  const Grid& g = impl_->grid;
  return {g.to_plane(x0), g.to_plane(y0), g.to_plane(x1), g.to_plane(y1)};
}

namespace {
// Where p lies against the closed loop: 1 inside, 0 outside, -1 on it or within kOnLoopUnits
// grid units of it. Clipper rounds the points where it cuts edges to the grid, so the loops
// of one result can cross by a unit or so where they run together: an estimate's pixel cut
// from its cell along the cell's slanted outline, then subtracted from the cell, came out as a
// hole a unit outside its outer loop at two vertices. Such vertices say nothing about where the
// hole lies; the others decide. Off the loop, the winding number is exact (the orientation of
// three grid points as a 128-bit integer); Clipper's own PointInPolygon rounds its products to
// doubles, which at the grid's coordinates (2^37 and more) also misplaced vertices that lay on
// the loop.
constexpr double kOnLoopUnits = 1024;  // about 2e-9 of the image's half height (tolerances: 1e-4 and more)
int point_in_loop(const IntPoint& p, const Path& loop) {
  int winding = 0;
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i) {
    const IntPoint& a = loop[i];
    const IntPoint& b = loop[(i + 1) % n];
    const __int128 cross = __int128(b.X - a.X) * (p.Y - a.Y) - __int128(b.Y - a.Y) * (p.X - a.X);
    // Within kOnLoopUnits of the segment ab: of its line, and of its extent.
    const double len = std::hypot(double(b.X - a.X), double(b.Y - a.Y)), slack = kOnLoopUnits;
    if (std::fabs(double(cross)) <= slack * std::max(len, 1.0) &&
        double(std::min(a.X, b.X)) - slack <= double(p.X) && double(p.X) <= double(std::max(a.X, b.X)) + slack &&
        double(std::min(a.Y, b.Y)) - slack <= double(p.Y) && double(p.Y) <= double(std::max(a.Y, b.Y)) + slack)
      return -1;
    if (a.Y <= p.Y) {
      if (b.Y > p.Y && cross > 0) ++winding;  // an upward crossing with p on its left
    } else if (b.Y <= p.Y && cross < 0) {
      --winding;  // a downward crossing with p on its right
    }
  }
  return winding != 0 ? 1 : 0;
}

// Where the hole lies against the outer loop: as its first vertex not on the loop (1 inside,
// 0 outside), or -1 where every vertex is on it.
int hole_side(const Path& hole, const Path& outer) {
  for (const IntPoint& p : hole)
    if (const int in = point_in_loop(p, outer); in != -1) return in;
  return -1;
}
}  // namespace

std::vector<Region> Region::components() const {
  std::vector<Region> out;
  if (empty()) return out;
  ClipperLib::PolyTree tree;
  Clipper c;
  c.AddPaths(impl_->paths, ClipperLib::ptSubject, true);
  c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  // Outer loops at even depths; their hole children become part of the same component and the
  // islands inside those holes are components of their own. Clipper 6's tree can put a hole at
  // the top, as if it were an outer loop, where loops touch at a vertex (the limb estimates'
  // pixel squares meeting at a corner): such a stray hole goes to the smallest outer loop
  // around it. Taken as a component of its own it was painted over its estimate (3AL1: a pixel
  // saturated at 800 x 510).
  // Clipper can also hang a hole under the wrong outer loop: under one that does not even
  // surround it (il2.pdb at 800 x 561: an estimate's pixel, a hole of its atom's cell, went to
  // a small piece of that cell 2 px away; the piece's patch then filled the hole as its own, a
  // pixel 92/255 too bright, and the atom's big patch covered it too). So every hole is checked
  // against the outer loop it is given, and one that lies outside it is a stray too (one on it
  // all along bounds that loop's own inside, and stays).
  std::vector<const ClipperLib::PolyNode*> stack, stray;
  for (const ClipperLib::PolyNode* n : tree.Childs)
    (ClipperLib::Orientation(n->Contour) ? stack : stray).push_back(n);
  while (!stack.empty()) {
    const ClipperLib::PolyNode* outer = stack.back();
    stack.pop_back();
    Region r(impl_->grid);
    r.impl_->paths.push_back(outer->Contour);
    for (const ClipperLib::PolyNode* hole : outer->Childs) {
      if (hole_side(hole->Contour, outer->Contour) != 0)
        r.impl_->paths.push_back(hole->Contour);
      else
        stray.push_back(hole);
      for (const ClipperLib::PolyNode* island : hole->Childs) stack.push_back(island);
    }
    out.push_back(std::move(r));
  }
  for (const ClipperLib::PolyNode* hole : stray) {
    int best = -1;
    double best_area = 0;
    for (size_t k = 0; k < out.size(); ++k) {
      const Path& outer = out[k].impl_->paths.front();
      const double area = std::fabs(ClipperLib::Area(outer));
      if (hole_side(hole->Contour, outer) == 1 && (best < 0 || area < best_area)) best = int(k), best_area = area;
    }
    // (A hole in no outer loop at all would be an error of the union above; it is dropped, as
    // before, rather than painted.)
    if (best >= 0) out[size_t(best)].impl_->paths.push_back(hole->Contour);
  }
  return out;
}

std::vector<Polygon> Region::loops() const {
  std::vector<Polygon> out;
  const Grid& g = impl_->grid;
  for (const Path& p : impl_->paths) {
    Polygon poly;
    poly.reserve(p.size());
    for (const IntPoint& q : p) poly.push_back({g.to_plane(q.X), g.to_plane(q.Y)});
    out.push_back(std::move(poly));
  }
  return out;
}

Vec2 Region::interior_point() const {
  const BBox2 b = bbox();
  const Grid& g = impl_->grid;
  double best_len = -1;
  Vec2 best{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2};
  // Scanlines at odd sixteenths of the height avoid vertices on the grid's round positions.
  for (int k = 1; k < 16; k += 2) {
    const double y = b.y0 + (b.y1 - b.y0) * k / 16.0;
    std::vector<std::pair<double, int>> xs;  // crossing x and winding change
    for (const Path& p : impl_->paths)
      for (size_t i = 0; i < p.size(); ++i) {
        const IntPoint& a = p[i];
        const IntPoint& c = p[(i + 1) % p.size()];
        const double ya = g.to_plane(a.Y), yc = g.to_plane(c.Y);
        if ((ya <= y) == (yc <= y)) continue;
        const double t = (y - ya) / (yc - ya);
        xs.push_back({g.to_plane(a.X) + t * (g.to_plane(c.X) - g.to_plane(a.X)), yc > ya ? 1 : -1});
      }
    std::sort(xs.begin(), xs.end());
    int winding = 0;
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      winding += xs[i].second;
      if (winding != 0 && xs[i + 1].first - xs[i].first > best_len) {
        best_len = xs[i + 1].first - xs[i].first;
        best = {(xs[i].first + xs[i + 1].first) / 2, y};
      }
    }
  }
  return best;
}

}  // namespace catoptric
