#include "picture_check.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "test_support.hpp"

namespace catoptric::test {

oracle::BarCheck picture_against_oracle(const std::string& picture, const std::string& scene_path) {
  const Picture p = decode_with_netpbm(picture);
  if (p.channels != 3 || p.v.empty()) {
    ADD_FAILURE() << picture << ": not decoded as an RGB picture by netpbm";
    return {1, 0, 1};
  }
  const oracle::Tracer tracer(oracle::load_scene_json(scene_path));
  const oracle::BarCheck c = oracle::bar_check(p.v, oracle::render(tracer, p.width, p.height, 8));
  std::printf("[ oracle ] %s (%dx%d): mean %.3f/255, %.2f%% within 4/255, max %.1f/255\n",
              picture.c_str(), p.width, p.height, c.mean * 255, c.within_4 * 100, c.max * 255);
  return c;
}

}  // namespace catoptric::test
