// Random scenes for the oracle's cross-checks, generated in the test tree (not by
// src/scene/random_scene, so a bias of the engine's generator cannot hide a bug): 2..12
// disjoint spheres, depths 1..4, flat or phong, and a camera on a random direction whose `up`
// is rolled and not perpendicular to the view (a tilted camera), perspective or orthographic;
// image sizes of at most 128 pixels, so the oracle traces them quickly.
#pragma once

#include <cstdint>

#include "oracle/oracle_trace.hpp"

namespace catoptric::oracle {

// What a picture shows, at the pixel centres of a w x h raster: the share of eye rays that meet
// a sphere, and of those whose mirror ray then meets another (a reflection is seen).
struct Content {
  double spheres = 0, reflections = 0;
};
Content content(const Tracer& tracer, int w, int h);

// A scene whose picture at its own image size shows spheres on at least 15% of the pixels
// and reflections on at least 1% (scenes that miss are drawn again from the same generator).
OScene random_scene(uint64_t seed, bool orthographic);

}  // namespace catoptric::oracle
