#include "methods/shared/mirror_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "region/reflection_children.hpp"

namespace catoptric {

MirrorSampler::MirrorSampler(const Scene& scene, int max_depth)
    : scene_(scene), cam_(scene), max_depth_(max_depth) {
  for (int k = 0; k < max_depth; ++k) beyond_.emplace_back(scene, k);
}

bool MirrorSampler::at(const std::vector<int>& string, int level, double weight, Vec2 p, Rgb& out,
                       std::vector<int>* path) const {
  Ray m;
  if (level >= max_depth_ || !forced_mirror_ray(scene_, cam_, string, p, m)) return false;
  out = reflected(string, level, weight, m, path);
  return true;
}

bool MirrorSampler::at_with_chain(const std::vector<int>& string, int level, double weight, Vec2 p,
                                  Rgb& out, ChainColour& chain, std::vector<int>* path) const {
  Ray m;
  if (level >= max_depth_ || !chain_colour(scene_, cam_, string, max_depth_, p.x, p.y, chain, &m))
    return false;
  out = reflected(string, level, weight, m, path);
  return true;
}

Rgb MirrorSampler::reflected(const std::vector<int>& string, int level, double weight,
                             const Ray& mirror, std::vector<int>* path) const {
  const double k = weight * scene_.spheres[string[0]].reflectance;
  return k * beyond_[size_t(max_depth_ - level - 1)].trace(mirror, nullptr, path, string[0]);
}

Rgb MirrorSampler::pixel_mean(const std::vector<int>& string, int level, double weight, const PixelGrid& grid,
                              int i, int j, const Rgb& fallback) const {
  auto mean = [&](int m, Rgb* spread) {
    Rgb sum(0.0), c, lo(INFINITY), hi(-INFINITY);
    int n = 0;
    for (int b = 0; b < m; ++b)
      for (int a = 0; a < m; ++a)
        if (at(string, level, weight,
               {grid.x_at(i + (a + 0.5) / m - 0.5), grid.y_at(j + (b + 0.5) / m - 0.5)}, c))
          sum += c, ++n, lo = glm::min(lo, c), hi = glm::max(hi, c);
    if (spread) *spread = n > 0 ? hi - lo : Rgb(0.0);
    return n > 0 ? sum / double(n) : fallback;
  };
  Rgb spread;
  const Rgb coarse = mean(4, &spread);
  if (std::max({spread.x, spread.y, spread.z}) <= kPixelMeanRefineSpread) return coarse;
  return mean(16, nullptr);
}

}  // namespace catoptric
