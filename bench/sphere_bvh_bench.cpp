// Nearest-sphere queries of the mirror rays that leave a protein's atoms (3AL1, 491 atoms at
// depth 1): the query the limb estimates make for each of their samples (the largest share of
// a protein's build, docs/ctm.md), by the bounding-volume hierarchy and by a scan of every
// sphere, in one run:
//   build/catoptric_bench --benchmark_filter=SphereBvh
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/ray.hpp"
#include "import/scene_or_structure.hpp"
#include "scene/camera.hpp"
#include "scene/sphere_bvh.hpp"

namespace catoptric {
namespace {

struct MirrorRays {
  Scene scene;
  std::vector<Ray> rays;
  std::vector<int> from;  // the atom each ray leaves
};

// Eye rays at random image points; where one meets an atom, its mirror ray from that atom.
const MirrorRays& protein_mirror_rays() {
  static const MirrorRays m = [] {
    MirrorRays r;
    r.scene =
        import::load_scene_or_structure(std::string(CATOPTRIC_SOURCE_DIR) + "/samples/3al1.pdb")
            .scene;
    const Camera cam(r.scene);
    const SphereBvh bvh(r.scene.spheres);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(-cam.half_width(), cam.half_width()),
        uy(-cam.half_height(), cam.half_height());
    while (r.rays.size() < 100000) {
      const Ray eye = cam.eye_ray(ux(rng), uy(rng));
      const Hit h = bvh.nearest(eye, -1);
      if (h.sphere < 0) continue;
      const Sphere& s = r.scene.spheres[size_t(h.sphere)];
      const Vec3 p = eye.origin + h.t * eye.dir;
      r.rays.push_back({p, mirror_bounce(eye.dir, p, s.center, s.radius).dir});
      r.from.push_back(h.sphere);
    }
    return r;
  }();
  return m;
}

template <bool kBruteForce>
void BM_SphereBvhProteinMirrorRays(benchmark::State& state) {
  const MirrorRays& m = protein_mirror_rays();
  const SphereBvh bvh(m.scene.spheres);
  long hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (size_t i = 0; i < m.rays.size(); ++i) {
      const Hit h = kBruteForce ? bvh.nearest_brute_force(m.rays[i], m.from[i])
                                : bvh.nearest(m.rays[i], m.from[i]);
      hits += h.sphere >= 0;
    }
    benchmark::DoNotOptimize(hits);
  }
  state.counters["rays/s"] =
      benchmark::Counter(double(m.rays.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["hit share"] = double(hits) / double(m.rays.size());
}

BENCHMARK_TEMPLATE(BM_SphereBvhProteinMirrorRays, false)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_SphereBvhProteinMirrorRays, true)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace catoptric
