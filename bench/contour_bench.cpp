// Contour tracing: time per contour and Bezier segments per contour against eps for levels
// 1-3 (BM_ContourTrace), and the stability report docs/stability.md (BM_StabilityReport).
//
//   ./build-contour/catoptric_bench --benchmark_filter=ContourTrace --benchmark_format=csv
//   ./build-contour/catoptric_bench --benchmark_filter=StabilityReport   (rewrites
//   docs/stability.md)
//
// Achieved error is measured against the independent forced-chain oracle of the tests
// (tests/contour/contour_oracle.hpp): every cubic sampled at 65 parameters, each sample's
// distance to the true outline found by bisection along the cubic's normal.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "../tests/contour/contour_oracle.hpp"
#include "contour/contour_trace.hpp"
#include "reflect/level1.hpp"
#include "reflect/spline.hpp"
#include "scene/scene_load.hpp"

namespace catoptric {
namespace {

Scene sample_scene(const std::string& name) {
  return load_scene_file(std::string(CATOPTRIC_SOURCE_DIR) + "/samples/" + name).scene;
}

struct Accuracy {
  double points = 0, beziers = 0;  // largest offsets, fractions of the image height
  int unresolved = 0;
};

double oracle_offset(const test::Tracer& oracle, const std::vector<int>& str, Vec2 p, Vec2 n,
                     double H, double max_reach) {
  // Linear steps of 1e-3 of the reach first, so slivers along a rim are not jumped over.
  return test::nearest_crossing(oracle, str, p, n, H, max_reach, 1e-3 * max_reach / 40);
}

Accuracy measure(const Scene& scene, const std::vector<int>& str,
                 const std::vector<ContourComponent>& comps, double eps_abs) {
  const test::Tracer oracle = test::oracle_for(scene);
  const double H = 2 * oracle.basis().h;
  Accuracy a;
  for (const ContourComponent& comp : comps) {
    const auto& pts = comp.points;
    for (size_t i = 0; i < pts.size(); ++i) {
      const Vec2 d = pts[(i + 1) % pts.size()] - pts[(i + pts.size() - 1) % pts.size()];
      if (!(length(d) > 0)) continue;
      const double off =
          oracle_offset(oracle, str, pts[i], normalize(Vec2(d.y, -d.x)), H, 1e-3 * H);
      if (std::isnan(off))
        ++a.unresolved;
      else
        a.points = std::max(a.points, std::abs(off) / H);
    }
    for (const Cubic& c : comp.beziers)
      for (int i = 0; i <= 64; ++i) {
        const Vec2 d = c.derivative(i / 64.0);
        if (!(length(d) > 0)) continue;
        const double off = oracle_offset(oracle, str, c.eval(i / 64.0), normalize(Vec2(d.y, -d.x)),
                                         H, 40 * eps_abs);
        if (std::isnan(off))
          ++a.unresolved;
        else
          a.beziers = std::max(a.beziers, std::abs(off) / H);
      }
  }
  return a;
}

std::vector<ContourComponent> components(const ContourResult& r) {
  std::vector<ContourComponent> v;
  for (const TracedContour& c : r.contours) v.push_back(c.component);
  return v;
}

const char* kLevelStrings[] = {"A", "BA", "ABA", "BABA"};

void BM_ContourTrace(benchmark::State& state) {
  const int level = int(state.range(0));
  const double eps_rel = std::pow(10.0, -double(state.range(1)));
  const Scene scene = sample_scene("two-spheres.json");
  const std::vector<int> str = parse_reflection_string(scene, kLevelStrings[level]);
  const ReflectionField field(scene, str);
  ContourOptions opt;
  opt.eps = eps_rel * 2 * field.camera().half_height();
  opt.min_feature = 1e-3 * 2 * field.camera().half_height();  // finding at a fixed resolution
  ContourResult r;
  for (auto _ : state) {
    r = trace_contours(field, opt);
    benchmark::DoNotOptimize(r.contours.data());
  }
  size_t segments = 0, points = 0;
  for (const TracedContour& c : r.contours) {
    segments += c.component.beziers.size();
    points += c.component.points.size();
  }
  const Accuracy acc = measure(scene, str, components(r), opt.eps);
  state.counters["eps"] = eps_rel;
  state.counters["segments"] = double(segments);
  state.counters["points"] = double(points);
  state.counters["components"] = double(r.contours.size());
  state.counters["achieved_error"] = acc.beziers;
  state.counters["point_error"] = acc.points;
  state.SetLabel(std::string("trace ") + kLevelStrings[level]);
}
BENCHMARK(BM_ContourTrace)->ArgsProduct({{1, 2, 3}, {3, 4, 5, 6}})->Unit(benchmark::kMillisecond);

// The level-1 methods of src/reflect/ on the same string, for the chart's other lines.
void level1_bench(benchmark::State& state, bool spline) {
  const double eps_rel = std::pow(10.0, -double(state.range(0)));
  const Scene scene = sample_scene("two-spheres.json");
  const std::vector<int> str = parse_reflection_string(scene, "BA");
  const double eps = eps_rel * 2 * Camera(scene).half_height();
  std::vector<ContourComponent> comps;
  for (auto _ : state) {
    comps = spline ? level1_contour_spline(scene, str[0], str[1], eps)
                   : level1_contour_numerical(scene, str[0], str[1], eps);
    benchmark::DoNotOptimize(comps.data());
  }
  size_t segments = 0, points = 0;
  for (const ContourComponent& c : comps) {
    segments += c.beziers.size();
    points += c.points.size();
  }
  const Accuracy acc = measure(scene, str, comps, eps);
  state.counters["eps"] = eps_rel;
  state.counters["segments"] = double(segments);
  state.counters["points"] = double(points);
  state.counters["components"] = double(comps.size());
  state.counters["achieved_error"] = acc.beziers;
  state.counters["point_error"] = acc.points;
  state.SetLabel(spline ? "spline BA" : "numerical BA");
}
void BM_ContourNumerical(benchmark::State& state) {
  level1_bench(state, false);
}
void BM_ContourSpline(benchmark::State& state) {
  level1_bench(state, true);
}
BENCHMARK(BM_ContourNumerical)->DenseRange(3, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContourSpline)->DenseRange(3, 6)->Unit(benchmark::kMillisecond);

// ---- Stability report -------------------------------------------------------------------

Sphere ball(const char* name, Vec3 c, double r) {
  Sphere s;
  s.name = name;
  s.center = c;
  s.radius = r;
  s.color = {0.5, 0.5, 0.5};
  s.reflectance = 0.5;
  return s;
}

Scene base_scene() {
  Scene s;
  s.width = 640;
  s.height = 480;
  s.max_depth = 8;
  return s;
}

struct StabilityCase {
  std::string name, what, string;
  Scene scene;
};

std::vector<StabilityCase> stability_cases() {
  std::vector<StabilityCase> v;
  const Scene two = sample_scene("two-spheres.json");
  {
    Scene s = base_scene();
    s.spheres = {ball("A", {-1.0000005, 0, 0}, 1), ball("B", {1.0000005, 0, 0}, 1)};
    v.push_back({"near-touching", "gap 1e-6 between unit spheres", "BA", s});
  }
  {
    Scene s = base_scene();
    s.spheres = {ball("A", {0, 0, 0}, 1), ball("B", {0.3, 0, -4}, 1.5)};
    v.push_back({"grazing rim", "B behind A: crescent along A's rim with cusp tips", "BA", s});
  }
  {
    Scene s = base_scene();
    s.spheres = {ball("A", {0, 0, 0}, 1), ball("B", {0, 0, -4}, 1.5)};
    v.push_back({"S on line EO, behind", "B's centre on the eye-axis of A: full annulus at the rim",
                 "BA", s});
  }
  {
    Scene s = base_scene();
    s.spheres = {ball("A", {0, 0, 0}, 1), ball("B", {0, 0, 4}, 0.5)};
    v.push_back({"S on line EO, in front", "B between eye and A: concentric disc", "BA", s});
  }
  {
    Scene s = base_scene();
    s.spheres = {ball("A", {0, 0, 0}, 1), ball("B", {6, 3, -2}, 0.01)};
    v.push_back({"sub-pixel", "tiny far B: reflection below one pixel", "BA", s});
  }
  {
    StabilityCase c{"scale 1e-6", "two-spheres sample scaled by 1e-6", "BA",
                    scaled_scene(two, 1e-6)};
    v.push_back(c);
    v.push_back({"scale 1e6", "two-spheres sample scaled by 1e6", "BA", scaled_scene(two, 1e6)});
  }
  {
    Scene s = two;
    s.camera.eye = {0, 0, 1e4};
    s.camera.fov_deg = 40.0 * 10 / 1e4;
    v.push_back({"far eye", "eye at 1e4, fov 0.04 deg (near orthographic)", "BA", s});
  }
  {
    Scene s = sample_scene("orthographic.json");
    v.push_back({"orthographic", "orthographic sample", s.spheres[1].name + s.spheres[0].name, s});
  }
  {
    Scene s = base_scene();
    s.camera.eye = {0, 0, 1.001};
    s.camera.look_at = {0, 0, 0};
    s.camera.fov_deg = 120;
    s.spheres = {ball("A", {0, 0, 0}, 1), ball("B", {0.8, 0, 1.6}, 0.3)};
    v.push_back({"eye near sphere", "eye 1e-3 above A's surface, fov 120", "BA", s});
  }
  for (int level : {4, 6, 8}) {
    Scene s = base_scene();
    s.spheres = {ball("A", {-1.05, 0, 0}, 1), ball("B", {1.05, 0, 0}, 1)};
    // Alternating strictly, ending with A (seen directly).
    std::string str;
    for (int i = 0; i <= level; ++i) str += ((level - i) % 2 == 0) ? "A" : "B";
    v.push_back({"level " + std::to_string(level), "close pair, gap 0.1", str, s});
  }
  return v;
}

constexpr const char* kHandWrittenMarker = "<!-- written by hand from here on; kept when the table above is generated -->";

void BM_StabilityReport(benchmark::State& state) {
  std::ostringstream md;
  md << "# Stability of the contour algorithms\n\n"
     << "Generated by `build/catoptric_bench --benchmark_filter=StabilityReport` "
        "(bench/contour_bench.cpp); do not edit by hand.\n\n"
     << "Each configuration is traced at eps = 1e-4 of the image height (quadtree leaf "
        "min_feature = eps). Errors are measured against the independent forced-chain oracle "
        "(tests/contour/contour_oracle.hpp): point error = largest offset of a traced point "
        "from the true outline along the local normal; Bezier error = the same for 65 samples "
        "of every cubic; both as fractions of the image height. `grid` = connected groups of "
        "inside samples on a 300 x 300 grid over the search window (the oracle's count of "
        "components it can see at that resolution).\n\n"
     << "Verdicts: **accurate** = points within 1e-9 and cubics within eps, every grid group "
        "inside a traced component, no diagnostic; **degraded** = traced but a measured error "
        "above those bounds (given); **failed** = an oracle component without a traced one, "
        "with the tracer's diagnostic.\n\n"
     << "| configuration | what | string | algorithm | verdict | comps / grid | points | point err "
        "| Bezier err | ms | diagnostic / fallback |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (auto _ : state) {
    for (const StabilityCase& c : stability_cases()) {
      const std::vector<int> str = parse_reflection_string(c.scene, c.string);
      const ReflectionField field(c.scene, str);
      const Camera cam(c.scene);
      const double H = 2 * cam.half_height();
      const Box2 w = field.window();
      const auto groups = test::inside_groups(test::oracle_for(c.scene), str, w.lo, w.hi, 300);
      auto report = [&](const std::string& algorithm, const std::vector<ContourComponent>& comps,
                        const std::vector<std::string>& diagnostics, double ms,
                        const std::string& fallback) {
        const double eps = 1e-4 * H;
        const Accuracy acc = measure(c.scene, str, comps, eps);
        int missing = 0;
        for (const auto& g : groups) {
          bool found = false;
          for (size_t k = 0; k < g.size() && !found; k += std::max<size_t>(1, g.size() / 50)) {
            int parity = 0;
            for (const ContourComponent& tc : comps) parity ^= test::in_polygon(tc.points, g[k]);
            found = parity;
          }
          // Thin slivers along an outline: a sample between a chord of the polygon and the
          // arc (within the chord's sagitta, <= length * max_turn / 8) counts.
          for (size_t k = 0; k < g.size() && !found; ++k)
            for (const ContourComponent& tc : comps) {
              const auto& P = tc.points;
              for (size_t i = 0; i < P.size() && !found; ++i) {
                const Vec2 a = P[i], ab = P[(i + 1) % P.size()] - a;
                const double l2 = dot(ab, ab);
                const double u = l2 > 0 ? std::clamp(dot(g[k] - a, ab) / l2, 0.0, 1.0) : 0.0;
                found = length(a + u * ab - g[k]) <= 0.1 / 8 * std::sqrt(l2);
              }
            }
          missing += !found;
        }
        size_t points = 0;
        for (const ContourComponent& tc : comps) points += tc.points.size();
        std::string verdict;
        if (missing > 0 || (!groups.empty() && comps.empty()))
          verdict = "failed";
        else if (acc.points > 1e-9 || acc.beziers > 1.02e-4 || acc.unresolved > 0 ||
                 !diagnostics.empty())
          verdict = "degraded";
        else
          verdict = "accurate";
        std::string diag = diagnostics.empty() ? "" : diagnostics[0];
        if (diagnostics.size() > 1)
          diag += " (+" + std::to_string(diagnostics.size() - 1) + " more)";
        if (acc.unresolved)
          diag += (diag.empty() ? "" : "; ") + std::to_string(acc.unresolved) +
                  " samples the oracle could not bracket (sliver below 1e-7 of the reach)";
        if (missing)
          diag += (diag.empty() ? "" : "; ") + std::to_string(missing) + " grid groups untraced";
        if (comps.empty() && !groups.empty())
          diag += (diag.empty() ? "" : "; ") + std::string("no output");
        if (verdict != "accurate") diag += "; fallback: " + fallback;
        for (char& ch : diag)
          if (ch == '|') ch = '/';
        char row[1200];
        std::snprintf(row, sizeof row,
                      "| %s | %s | %s | %s | %s | %zu / %zu | %zu | %.1e | %.1e | %.1f | %s |\n",
                      c.name.c_str(), c.what.c_str(), c.string.c_str(), algorithm.c_str(),
                      verdict.c_str(), comps.size(), groups.size(), points, acc.points, acc.beziers,
                      ms, diag.c_str());
        md << row;
      };
      using clock = std::chrono::steady_clock;
      auto since = [](clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(clock::now() - t0).count();
      };
      {
        ContourOptions opt;
        opt.eps = 1e-4 * H;
        const auto t0 = clock::now();
        const ContourResult r = trace_contours(field, opt);
        report("trace", components(r), r.diagnostics, since(t0),
               "none inside the tracer (its diagnostic names the component)");
      }
      if (str.size() == 2) {
        auto t0 = clock::now();
        const auto num = level1_contour_numerical(c.scene, str[0], str[1], 1e-4 * H);
        report("numerical", num, {}, since(t0), "trace");
        t0 = clock::now();
        const auto spl = level1_contour_spline(c.scene, str[0], str[1], 1e-4 * H);
        report("spline", spl, {}, since(t0),
               "numerical (catoptric contour --algorithm spline exits 2 and names it)");
      }
    }
  }
  md << "\n`numerical` (rotating planes, thesis 4.3.2) and `spline` (reflected control points, "
        "thesis 4.3.3) are the level-1 methods of src/reflect/ (their own engineer's code, "
        "measured "
        "here by the same oracle); they do not apply to levels above 1.\n";
  const char* env = std::getenv("CATOPTRIC_STABILITY_MD");
  const std::string path = env ? env : std::string(CATOPTRIC_SOURCE_DIR) + "/docs/stability.md";
  // The sections after the marker are written by hand (the region methods' stability family);
  // they are kept.
  std::string tail;
  {
    std::ifstream old(path);
    const std::string text((std::istreambuf_iterator<char>(old)), std::istreambuf_iterator<char>());
    const size_t at = text.find(kHandWrittenMarker);
    if (at != std::string::npos) tail = text.substr(at);
  }
  std::ofstream(path) << md.str() << (tail.empty() ? "" : "\n") << tail;
}
BENCHMARK(BM_StabilityReport)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace catoptric
