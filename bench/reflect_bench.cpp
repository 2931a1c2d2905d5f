// Reflection primitives (src/reflect): time per mirror_point, per level-1 contour and the
// number of Bezier segments per contour against eps, for the numerical (rotating-plane) and
// spline methods. Run: build/catoptric_bench --benchmark_filter=Reflect
// (docs/reflect-primitives.md has the numbers).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "reflect/level1.hpp"
#include "reflect/mirror_point.hpp"
#include "reflect/spline.hpp"

namespace catoptric {
namespace {

struct PointProblem {
  Vec3 c;
  double r;
  Vec3 eye, target;
};

// Random eye and target points 1.05 to 20 radii from a unit sphere; the few targets in the
// shadow cost the same (the quartic is solved, its roots rejected).
std::vector<PointProblem> point_problems() {
  std::mt19937_64 g(5);
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> d(1.05, 20);
  std::vector<PointProblem> v;
  for (int i = 0; i < 1024; ++i) {
    const Vec3 a = normalize(Vec3(n(g), n(g), n(g))), b = normalize(Vec3(n(g), n(g), n(g)));
    v.push_back({{0, 0, 0}, 1.0, d(g) * a, d(g) * b});
  }
  return v;
}

void ReflectMirrorPoint(benchmark::State& state) {
  const auto probs = point_problems();
  size_t i = 0, found = 0;
  for (auto _ : state) {
    const PointProblem& p = probs[i++ & 1023];
    const MirrorSolutions s = mirror_point(p.c, p.r, p.eye, p.target);
    found += s.count;
    benchmark::DoNotOptimize(s);
  }
  state.counters["solved_fraction"] = double(found) / double(state.iterations());
}
BENCHMARK(ReflectMirrorPoint);

void ReflectMirrorPointOrthographic(benchmark::State& state) {
  const auto probs = point_problems();
  size_t i = 0;
  for (auto _ : state) {
    const PointProblem& p = probs[i++ & 1023];
    benchmark::DoNotOptimize(mirror_point_orthographic(p.c, p.r, normalize(p.eye), p.target));
  }
}
BENCHMARK(ReflectMirrorPointOrthographic);

void ReflectMirrorChain(benchmark::State& state) {
  // E -> A -> B (-> C) -> P, Newton from the greedy start.
  const Viewpoint eye = Viewpoint::at({0, 0, 10});
  std::vector<MirrorSphere> sp = {{{0, 0, 0}, 1.0}, {{2.5, 0.3, 1.0}, 0.8}, {{0.5, 2.6, 0.2}, 0.7}};
  sp.resize(size_t(state.range(0)));
  const Vec3 target(-3.0, -1.0, 2.0);
  int ok = 0;
  for (auto _ : state) {
    const ChainSolution s = mirror_chain(eye, sp, target);
    ok += s.ok;
    benchmark::DoNotOptimize(s);
  }
  state.counters["ok_fraction"] = double(ok) / double(state.iterations());
}
BENCHMARK(ReflectMirrorChain)->Arg(2)->Arg(3);

Sphere sphere(Vec3 c, double r) {
  Sphere s;
  s.center = c;
  s.radius = r;
  return s;
}

// O at the origin seen from (0, 0, 10), 640 x 480, 40 degrees; S clear of O's outline
// (arg 0) or a crescent along it (arg 1).
Scene level1_scene(int which) {
  Scene s;
  s.camera.eye = {0, 0, 10};
  s.width = 640;
  s.height = 480;
  s.spheres = {sphere({0, 0, 0}, 1.0),
               which == 0 ? sphere({2.2, 0.6, 1.0}, 0.7) : sphere({0.6, 0.2, -4}, 1.5)};
  return s;
}

// range(0): scene (0 clear, 1 crescent); range(1): eps as 10^-k of the image height.
void ReflectLevel1Numerical(benchmark::State& state) {
  const Scene scene = level1_scene(int(state.range(0)));
  const Level1Reflection g(scene, 1, 0);
  Level1Options opt;
  opt.eps = std::pow(10.0, -double(state.range(1))) * 2 * g.camera().half_height();
  size_t cubics = 0, points = 0, solves = 0;
  for (auto _ : state) {
    const Level1Result r = level1_numerical(g, opt);
    cubics = points = 0;
    for (const Level1Loop& lp : r.loops) {
      cubics += lp.component.beziers.size();
      points += lp.component.points.size();
    }
    solves = r.half_plane_solves;
    benchmark::DoNotOptimize(r);
  }
  state.counters["cubics"] = double(cubics);
  state.counters["points"] = double(points);
  state.counters["plane_solves"] = double(solves);
}
BENCHMARK(ReflectLevel1Numerical)->ArgsProduct({{0, 1}, {3, 4, 5}})->Unit(benchmark::kMillisecond);

// The points alone (no Bezier fit): the rotating-plane solves and sampling.
void ReflectLevel1NumericalPointsOnly(benchmark::State& state) {
  const Scene scene = level1_scene(int(state.range(0)));
  const Level1Reflection g(scene, 1, 0);
  Level1Options opt;
  opt.eps = std::pow(10.0, -double(state.range(1))) * 2 * g.camera().half_height();
  opt.fit_beziers = false;
  for (auto _ : state) benchmark::DoNotOptimize(level1_numerical(g, opt));
}
BENCHMARK(ReflectLevel1NumericalPointsOnly)
    ->ArgsProduct({{0, 1}, {3, 4, 5}})
    ->Unit(benchmark::kMillisecond);

// range(0): 0 the thesis's reflected control points, 1 reflected tangents; range(1): eps.
void ReflectLevel1Spline(benchmark::State& state) {
  const Scene scene = level1_scene(0);
  const Level1Reflection g(scene, 1, 0);
  SplineOptions opt;
  opt.reflect_tangents = state.range(0) == 1;
  opt.eps = std::pow(10.0, -double(state.range(1))) * 2 * g.camera().half_height();
  size_t cubics = 0, calls = 0;
  for (auto _ : state) {
    const SplineResult r = level1_spline(g, opt);
    cubics = r.component.beziers.size();
    calls = r.mirror_point_calls;
    benchmark::DoNotOptimize(r);
  }
  state.counters["cubics"] = double(cubics);
  state.counters["mirror_points"] = double(calls);
}
BENCHMARK(ReflectLevel1Spline)->ArgsProduct({{0, 1}, {3, 4, 5}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace catoptric
