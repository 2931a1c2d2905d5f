// The HP-GL driver: hp2xx reads every command (it exits 0 even on garbage, so its report is
// checked), its raster inks every visible boundary and nothing else, each edge is drawn once
// (pen-down length equals the arrangement's circumferences, computed by hand), pens follow the
// reflection levels, and stroke ordering does not lengthen pen-up travel. The file is parsed
// back by an independent reader written here (HP-GL/1 PU/PD, HP-GL/2 PE and BZ).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <array>
#include <map>
#include <set>
#include <regex>

#include "drivers_vector/vector_test_support.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "hpgl/driver_hpgl.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Segment {
  int pen;
  double x0, y0, x1, y1;
  double length() const { return std::hypot(x1 - x0, y1 - y0); }
};

struct Plot {
  std::vector<Segment> segments;  // pen-down strokes, plotter units
  std::vector<std::string> commands;
  std::vector<double> ip, sc;
  double pen_up_travel = 0;
};

// Decodes one PE number (7-bit, base 32) starting at s[i]; advances i.
long pe_number(const std::string& s, size_t& i) {
  long v = 0, mult = 1;
  for (; i < s.size(); ++i) {
    const int c = static_cast<unsigned char>(s[i]);
    if (c >= 63 && c <= 94) {
      v += (c - 63) * mult, mult *= 32;
    } else if (c >= 95 && c <= 126) {
      v += (c - 95) * mult;
      ++i;
      return (v & 1) ? -(v >> 1) : (v >> 1);
    } else {
      ADD_FAILURE() << "bad PE character " << c;
      return 0;
    }
  }
  ADD_FAILURE() << "unterminated PE number";
  return 0;
}

Plot parse_hpgl(const std::string& text) {
  Plot plot;
  int pen = 0;
  bool down = false;
  double x = 0, y = 0;
  auto move = [&](double nx, double ny, bool pen_down) {
    if (pen_down && pen > 0)
      plot.segments.push_back({pen, x, y, nx, ny});
    else
      plot.pen_up_travel += std::hypot(nx - x, ny - y);
    x = nx, y = ny;
  };
  size_t at = 0;
  while (at < text.size()) {
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
    if (at >= text.size()) break;
    const size_t end = text.find(';', at);
    EXPECT_NE(end, std::string::npos) << "unterminated command at " << at;
    if (end == std::string::npos) break;
    const std::string cmd = text.substr(at, 2), args = text.substr(at + 2, end - at - 2);
    at = end + 1;
    plot.commands.push_back(cmd);
    if (cmd == "PE") {
      bool up_next = false, abs_next = false;
      for (size_t i = 0; i < args.size();) {
        const char c = args[i];
        if (c == '7') {
          ++i;
          continue;
        }
        if (c == '<') {
          up_next = true, ++i;
          continue;
        }
        if (c == '=') {
          abs_next = true, ++i;
          continue;
        }
        const long dx = pe_number(args, i), dy = pe_number(args, i);
        move(abs_next ? dx : x + dx, abs_next ? dy : y + dy, !up_next);
        up_next = abs_next = false;
      }
      down = true;
      continue;
    }
    std::vector<double> v;
    {
      std::string a = args;
      for (char& ch : a)
        if (ch == ',') ch = ' ';
      std::istringstream in(a);
      for (double d; in >> d;) v.push_back(d);
    }
    if (cmd == "IN") {
      pen = 0, down = false;
    } else if (cmd == "IP") {
      plot.ip = v;
    } else if (cmd == "SC") {
      plot.sc = v;
    } else if (cmd == "SP") {
      pen = v.empty() ? 0 : int(v[0]);
    } else if (cmd == "PU" || cmd == "PD") {
      down = cmd == "PD";
      for (size_t i = 0; i + 1 < v.size(); i += 2) move(v[i], v[i + 1], down);
    } else if (cmd == "BZ") {
      EXPECT_EQ(v.size() % 6, 0u);
      for (size_t i = 0; i + 5 < v.size(); i += 6) {
        const double px[4] = {x, v[i], v[i + 2], v[i + 4]},
                     py[4] = {y, v[i + 1], v[i + 3], v[i + 5]};
        for (int k = 1; k <= 64; ++k) {
          const double t = k / 64.0, s = 1 - t;
          const double b[4] = {s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t};
          move(b[0] * px[0] + b[1] * px[1] + b[2] * px[2] + b[3] * px[3],
               b[0] * py[0] + b[1] * py[1] + b[2] * py[2] + b[3] * py[3], true);
        }
      }
    } else {
      ADD_FAILURE() << "unexpected command " << cmd;
    }
  }
  return plot;
}

std::string hpgl_of(const forest::Forest& f, const std::string& dir, const std::string& name,
                    drivers::DriverOptions o = {}) {
  const std::string path = dir + "/" + name + ".hpgl";
  run_driver("hpgl", f, o, path);
  return path;
}

// The discs fixture on A4 landscape (11880 x 8400 units): the 4:3 picture fits the height,
// so 8400 / (2 * 0.75) = 5600 units per image-plane unit, centred at (5940, 4200).
constexpr double kScale = 5600, kOx = 5940, kOy = 4200;

struct Hp2xx {
  int exit_code;
  std::string err;
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  Image image;
};

Hp2xx run_hp2xx(const std::string& path, int dpi) {
  // All pens black (-c), so the raster is grey; true size at dpi.
  const RunResult r = run_shell("hp2xx -t -m png -c 11111111 -d " + std::to_string(dpi) + " -f '" +
                                path + ".png' '" + path + "'");
  Hp2xx h{r.exit_code, r.err, 0, 0, 0, 0, {}};
  std::smatch m;
  const std::regex range(
      "Coordinate range: \\(([-0-9.]+), ([-0-9.]+)\\) \\.\\.\\. \\(([-0-9.]+), ([-0-9.]+)\\)");
  if (std::regex_search(r.err, m, range))
    h.x_min = std::stod(m[1]), h.y_min = std::stod(m[2]), h.x_max = std::stod(m[3]),
    h.y_max = std::stod(m[4]);
  else
    ADD_FAILURE() << "no coordinate range in hp2xx's report:\n" << r.err;
  h.image = read_image(path + ".png");
  return h;
}

void expect_hp2xx_accepts(const Hp2xx& h) {
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.err.find("HPGL command(s) ignored: 0"), std::string::npos) << h.err;
  EXPECT_NE(h.err.find("Unexpected event(s):  0"), std::string::npos) << h.err;
  // Inside the A4 landscape page.
  EXPECT_GE(h.x_min, 0);
  EXPECT_GE(h.y_min, 0);
  EXPECT_LE(h.x_max, 11880);
  EXPECT_LE(h.y_max, 8400);
}

// hp2xx crops to the coordinate range; measured: plotter (x, y) lands on pixel column
// (x - x_min) * s + 1, row (y_max - y) * s + 2, s = dpi / 1016, with pens 3 px wide at 254 dpi.
void expect_lines_cover_boundaries(const forest::Forest& f, const Hp2xx& h, int dpi) {
  const Image& img = h.image;
  ASSERT_GT(img.width, 0);
  const double s = dpi / 1016.0;
  // Boundary samples in plotter units, computed by hand from the fixture's geometry.
  // Samples every ~2 plotter units (0.2 px at 100 dpi); 1 px of the 2 x 2 raster is h units.
  const auto dev = boundary_samples(f, 2, 2, 2.0 / (kScale * f.camera.half_height));
  std::vector<std::pair<double, double>> px;
  for (const forest::Point& p : dev) {
    // boundary_samples maps to a 2 x 2 raster: px = 1 + x / h, py = 1 - y / h.
    const double x = (p.x - 1) * f.camera.half_height, y = (1 - p.y) * f.camera.half_height;
    px.push_back({(kOx + kScale * x - h.x_min) * s + 1, (h.y_max - (kOy + kScale * y)) * s + 2});
  }
  auto inked = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < img.width && y < img.height && img.value(x, y, 0) < 0.5;
  };
  size_t missed = 0;
  for (const auto& [x, y] : px) {
    bool found = false;
    for (int dy = -2; dy <= 2 && !found; ++dy)
      for (int dx = -2; dx <= 2 && !found; ++dx)
        found = inked(int(std::lround(x)) + dx, int(std::lround(y)) + dy);
    missed += !found;
  }
  EXPECT_EQ(missed, 0u) << "boundary samples without ink nearby, of " << px.size();
  // Every inked pixel is within 2 px of a boundary sample (a grid of the samples).
  std::vector<char> near(size_t(img.width) * img.height, 0);
  for (const auto& [x, y] : px)
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int cx = int(std::lround(x)) + dx, cy = int(std::lround(y)) + dy;
        if (cx >= 0 && cy >= 0 && cx < img.width && cy < img.height)
          near[size_t(cy) * img.width + cx] = 1;
      }
  size_t stray = 0, ink = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (inked(x, y)) ++ink, stray += !near[size_t(y) * img.width + x];
  EXPECT_GT(ink, 0u);
  EXPECT_EQ(stray, 0u) << "inked pixels away from every boundary, of " << ink;
}

double circumferences_units() {
  double sum = 0;
  for (const fixtures::Circle& c : fixtures::fixture_discs_circles()) sum += 2 * kPi * c.r;
  return sum * kScale;
}

TEST(VectorHpgl, Hpgl1AcceptedByHp2xxAndCoversBoundaries) {
  const std::string dir = temp_dir();
  const forest::Forest f = fixtures::fixture_discs();
  const std::string path = hpgl_of(f, dir, "discs");
  const std::string text = read_file(path);
  EXPECT_EQ(text.rfind("IN;\nIP0,0,11880,8400;\nSC0,11880,0,8400;\n", 0), 0u) << text.substr(0, 60);
  const Hp2xx h = run_hp2xx(path, 100);
  expect_hp2xx_accepts(h);
  expect_lines_cover_boundaries(f, h, 100);
}

TEST(VectorHpgl, EachEdgeDrawnOnce) {
  const std::string dir = temp_dir();
  const Plot plot = parse_hpgl(read_file(hpgl_of(fixtures::fixture_discs(), dir, "discs")));
  double length = 0;
  for (const Segment& s : plot.segments) length += s.length();
  // Every visible edge lies on one of the four circles and every point of each circle is a
  // boundary: drawing each edge once gives exactly the circumferences (polylines are a hair
  // shorter than the arcs). The lens and the hole border two patches each: drawn twice they
  // would add about 40%.
  const double expected = circumferences_units();
  EXPECT_NEAR(length, expected, 0.002 * expected);
  std::printf("  pen-down length %.1f units, circumferences %.1f\n", length, expected);
}

// Limb estimates (docs/ctm.md) are pieces of their mirror's cell, not edges of the picture: the
// plot of five-balls with them draws what the plot without them draws (its pen-down length
// within 1%), not a row of small boxes along every limb: 105 estimates about a pixel across (23
// plotter units) would add several per cent if their edges were drawn. What is left is the
// cells' chains, cut where the estimates meet them and fitted piece by piece: 0.47% longer with
// the chains fitted to their polygons' chords, 0.52% with the chords bowed out to their curves
// (methods/ctm/shared_chains.hpp). (Small reflections are searched in
// both: sampled instead, their own reflections would not be drawn, and the plot is shorter.
// The estimates take room in the pixel budget, so a small reflection the budget lets go
// without them may be built with them: their outlines are counted out.)
TEST(VectorHpgl, LimbEstimatesAreNoEdges) {
  const Scene s = load_scene_file(source_path("samples/five-balls.json")).scene;
  CtmOptions with, without;
  with.sample_below_px = without.sample_below_px = 0;
  // Every reflection traced in both (measured ones would be estimates only in `with`).
  with.measure_below_px = without.measure_below_px = 0;
  without.estimate_samples = 0;
  const CtmResult ra = ctm_build(s, with), rb = ctm_build(s, without);
  const forest::Forest a = ctm_to_forest(s, ra), b = ctm_to_forest(s, rb);
  // The perimeter (in plotter units) of the reflections built only with estimates.
  std::set<std::vector<int>> built_without;
  for (const CtmNode& n : rb.nodes) built_without.insert(n.string);
  double extra = 0;
  for (const CtmNode& n : ra.nodes)
    if (!n.estimate && !built_without.count(n.string))
      for (const Polygon& loop : n.visible.loops())
        for (size_t k = 0; k < loop.size(); ++k) extra += glm::length(loop[(k + 1) % loop.size()] - loop[k]);
  // A4 landscape, the picture fitted (as the discs fixture above).
  extra *= std::min(11880 / (2 * a.camera.half_width), 8400 / (2 * a.camera.half_height));
  size_t estimates = 0;
  for (uint32_t n = 0; n < a.nodes.size(); ++n) estimates += a.is_estimate(n);
  ASSERT_GT(estimates, 10u);
  const std::string dir = temp_dir();
  auto length = [&](const forest::Forest& f, const char* name) {
    double sum = 0;
    for (const Segment& seg : parse_hpgl(read_file(hpgl_of(f, dir, name))).segments) sum += seg.length();
    return sum;
  };
  const double la = length(a, "with"), lb = length(b, "without");
  EXPECT_NEAR(la / (lb + extra), 1.0, 0.01) << estimates << " estimates";
  std::printf("  pen-down length %.0f units with %zu estimates, %.0f without (and %.0f of reflections built only with them)\n", la, estimates, lb, extra);
}

TEST(VectorHpgl, PensFollowReflectionLevels) {
  const std::string dir = temp_dir();
  const forest::Forest f = fixtures::fixture_discs();
  const Plot plot = parse_hpgl(read_file(hpgl_of(f, dir, "discs")));
  const auto circles = fixtures::fixture_discs_circles();
  // D (index 3) is node "AC", level 1: its circle is drawn with pen 2, everything else pen 1.
  const fixtures::Circle& d = circles[3];
  for (const Segment& s : plot.segments) {
    const double mx = ((s.x0 + s.x1) / 2 - kOx) / kScale, my = ((s.y0 + s.y1) / 2 - kOy) / kScale;
    const bool on_d = std::abs(std::hypot(mx - d.cx, my - d.cy) - d.r) < 2.0 / kScale;
    EXPECT_EQ(s.pen, on_d ? 2 : 1) << "segment at (" << mx << ", " << my << ")";
  }
}

TEST(VectorHpgl, OrderingDoesNotLengthenTravel) {
  const forest::Forest f = fixtures::fixture_many(64);
  drivers::HpglPlan plan;
  const std::string text = drivers::hpgl_text(f, {}, &plan);
  EXPECT_LE(plan.travel_after, plan.travel_before);
  // The parser's own measure of the written file agrees with the plan (the return home aside).
  const Plot plot = parse_hpgl(text);
  EXPECT_LE(plot.pen_up_travel, plan.travel_after + 1);
  std::printf("  many(64): %zu strokes, pen-up travel %.0f -> %.0f units\n", plan.strokes,
              plan.travel_before, plan.travel_after);
  drivers::DriverOptions hatch;
  hatch.hatch = true;
  const std::string hatched = drivers::hpgl_text(f, hatch, &plan);
  EXPECT_LT(plan.travel_after, plan.travel_before);
  std::printf("  many(64) hatched: %zu strokes + %zu hatch lines, travel %.0f -> %.0f units\n",
              plan.strokes, plan.hatch_lines, plan.travel_before, plan.travel_after);
}

TEST(VectorHpgl, PeNumbersHandEncoded) {
  auto enc = [](long v) {
    std::string s;
    drivers::append_pe_number(s, v);
    return s;
  };
  EXPECT_EQ(enc(0), "_");      // 0 -> terminal digit 0 = 95
  EXPECT_EQ(enc(1), "a");      // 1 -> 2 -> 97
  EXPECT_EQ(enc(-1), "b");     // -1 -> 3 -> 98
  EXPECT_EQ(enc(15), "}");     // 30 -> 125
  EXPECT_EQ(enc(16), "?`");    // 32 = 0 + 1 * 32: digit 0 (63), terminal 1 (96)
  EXPECT_EQ(enc(-100), "He");  // 201 = 9 + 6 * 32: digit 9 (63 + 9 = 'H'), terminal 6 ('e')
  // 11880 -> 23760 = 16 + 6 * 32 + 23 * 32^2: digits 'O' (63 + 16), 'E' (63 + 6), terminal 'v'.
  EXPECT_EQ(enc(11880), "OEv");
}

TEST(VectorHpgl, Hpgl2AcceptedByHp2xxAndCoversBoundaries) {
  const std::string dir = temp_dir();
  const forest::Forest f = fixtures::fixture_discs();
  drivers::DriverOptions o;
  o.hpgl2 = true;
  const std::string path = hpgl_of(f, dir, "discs2", o);
  const std::string text = read_file(path);
  EXPECT_NE(text.find("BZ"), std::string::npos);
  EXPECT_NE(text.find("PE7<="), std::string::npos);
  EXPECT_EQ(text.find("PE>"), std::string::npos);  // no fractional-bits flag (hp2xx mis-scales it)
  const Hp2xx h = run_hp2xx(path, 100);
  expect_hp2xx_accepts(h);
  expect_lines_cover_boundaries(f, h, 100);
  const Plot plot = parse_hpgl(text);
  double length = 0;
  for (const Segment& s : plot.segments) length += s.length();
  EXPECT_NEAR(length, circumferences_units(), 0.002 * circumferences_units());
}

TEST(VectorHpgl, HatchLinesStayInsideTheirPatches) {
  const std::string dir = temp_dir();
  const forest::Forest f = fixtures::fixture_discs();
  drivers::DriverOptions o;
  o.hatch = true;
  const std::string path = hpgl_of(f, dir, "hatched", o);
  const Hp2xx h = run_hp2xx(path, 50);
  expect_hp2xx_accepts(h);
  const Plot plot = parse_hpgl(read_file(path));
  const auto circles = fixtures::fixture_discs_circles();
  size_t inside = 0, hatch = 0;
  for (const Segment& s : plot.segments) {
    if (s.length() < 40) continue;  // boundary pieces are short; hatch lines long
    ++hatch;
    // Both ends and the midpoint inside (or on) some circle.
    auto in_some = [&](double x, double y) {
      x = (x - kOx) / kScale, y = (y - kOy) / kScale;
      for (const auto& c : circles)
        if (std::hypot(x - c.cx, y - c.cy) <= c.r + 2.0 / kScale) return true;
      return false;
    };
    inside +=
        in_some(s.x0, s.y0) && in_some(s.x1, s.y1) && in_some((s.x0 + s.x1) / 2, (s.y0 + s.y1) / 2);
  }
  EXPECT_GT(hatch, 20u);
  EXPECT_EQ(inside, hatch);
}

// forest_fuzz's slow input (fuzz/corpus/forest_fuzz/regress-hatch-off-page.cpf, 2.4 KB): patches
// far off the page made the hatch write 20 000 strokes, most of them wholly off the page, and
// cost seconds. Every hatch line written must now meet the A4 page, and the outlines are the
// same as without hatching.
TEST(VectorHpgl, HatchOfPatchesFarOffThePageWritesOnlyLinesThatMeetIt) {
  const std::string dir = temp_dir();
  const forest::Forest f =
      forest::read_forest_file(source_path("fuzz/corpus/forest_fuzz/regress-hatch-off-page.cpf"));
  drivers::DriverOptions o;
  o.hatch = true;
  const Plot plot = parse_hpgl(read_file(hpgl_of(f, dir, "hatched", o)));
  const Plot bare = parse_hpgl(read_file(hpgl_of(f, dir, "bare")));
  // Does the segment meet [0, 11880] x [0, 8400]? (Liang-Barsky, with a unit of slack.)
  auto meets_page = [](const Segment& s) {
    double t0 = 0, t1 = 1;
    const double p0[2] = {s.x0, s.y0}, d[2] = {s.x1 - s.x0, s.y1 - s.y0}, hi[2] = {11881, 8401};
    for (int i = 0; i < 2; ++i) {
      if (d[i] == 0) {
        if (p0[i] < -1 || p0[i] > hi[i]) return false;
        continue;
      }
      double u0 = (-1 - p0[i]) / d[i], u1 = (hi[i] - p0[i]) / d[i];
      if (u0 > u1) std::swap(u0, u1);
      t0 = std::max(t0, u0), t1 = std::min(t1, u1);
    }
    return t0 <= t1;
  };
  // The hatch segments: those that are not outline segments (in either direction; the
  // driver reorders and reverses strokes to shorten pen-up travel).
  std::set<std::array<double, 4>> outline;
  for (const Segment& b : bare.segments) {
    outline.insert({b.x0, b.y0, b.x1, b.y1});
    outline.insert({b.x1, b.y1, b.x0, b.y0});
  }
  size_t hatch = 0, off = 0;
  for (const Segment& h : plot.segments) {
    if (outline.count({h.x0, h.y0, h.x1, h.y1})) continue;
    ++hatch;
    off += !meets_page(h);
  }
  EXPECT_GT(hatch, 0u);
  EXPECT_EQ(off, 0u) << "of " << hatch << " hatch segments";
}

}  // namespace
}  // namespace catoptric::test
