// Reference pictures (rt with N x N samples) rendered once per ctest run instead of once per
// test process: ctest runs every test in its own process, so an in-memory cache alone renders
// the same 16 x 16 reference again in each test that needs it.
//
// Each reference is a file under the build tree (CATOPTRIC_TEST_CACHE_DIR, emptied by the ctest
// fixture `reference_cache_reset` at the start of a run), named by a hash of everything the
// picture depends on: the scene's full JSON, the raster size, the samples, the depth, and the
// test binary itself (its size and modification time), so a rebuilt engine never reads a
// picture of the old one. Files are written to a temporary name and renamed, so tests running
// in parallel (ctest -j2) never read a partial file; two that render the same reference at the
// same time both write it, and either copy is the same picture.
#pragma once

#include <string>

#include "methods/method.hpp"

namespace catoptric::test {

// rt's picture of `scene` for `request` (width, height, spp, max_depth; threads as given).
const Image& rt_reference(const Scene& scene, const RenderRequest& request);

// The cache key: a 64-bit FNV-1a hash of `text`, as 16 hex digits (stable across runs).
std::string stable_hash(const std::string& text);

}  // namespace catoptric::test
