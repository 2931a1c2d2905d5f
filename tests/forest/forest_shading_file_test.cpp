// Version 4 of the .cpf file: the optional SHAD section (docs/forest-format.md) read back by
// hand with zlib and through the reader, version 3 files still read, hostile SHAD sections
// refused with a message naming the section.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"

namespace catoptric::forest {
namespace {

uint32_t get_u32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}
uint64_t get_u64(const std::string& s, size_t at) {
  uint64_t v;
  std::memcpy(&v, s.data() + at, 8);
  return v;
}
double get_f64(const std::string& s, size_t at) {
  double v;
  std::memcpy(&v, s.data() + at, 8);
  return v;
}
void put_u32(std::string& s, size_t at, uint32_t v) {
  std::memcpy(s.data() + at, &v, 4);
}
uint32_t crc(const std::string& s, size_t at, size_t n) {
  return uint32_t(crc32(0, reinterpret_cast<const Bytef*>(s.data() + at), uInt(n)));
}

// The SHAD table entry: (offset, length), or (0, 0).
std::pair<uint64_t, uint64_t> shad(const std::string& f) {
  for (uint32_t k = 0; k < get_u32(f, 12); ++k)
    if (f.substr(16 + 24 * k, 4) == "SHAD")
      return {get_u64(f, 16 + 24 * k + 8), get_u64(f, 16 + 24 * k + 16)};
  return {0, 0};
}

// Recomputes the SHAD section's CRC and the table's, as a hostile writer would.
void fix_crcs(std::string& f) {
  const uint32_t n = get_u32(f, 12);
  for (uint32_t k = 0; k < n; ++k)
    if (f.substr(16 + 24 * k, 4) == "SHAD")
      put_u32(f, 16 + 24 * k + 4, crc(f, shad(f).first, shad(f).second));
  put_u32(f, 16 + 24 * n, crc(f, 0, 16 + 24 * n));
}

Forest with_shading() {
  Forest f = fixtures::fixture_discs();
  SceneShading sh;
  sh.ambient = 0.1;
  sh.lights.push_back({{0.267261241912, 0.534522483825, 0.801783725737}, {0.9, 0.9, 0.85}});
  for (size_t k = 0; k < f.sphere_names.size(); ++k) {
    ShadingSphere s;
    s.centre[0] = double(k), s.centre[1] = -1, s.centre[2] = -5;
    s.radius = 0.5 + 0.1 * double(k);
    s.colour = {0.8, 0.25, 0.2};
    s.reflectance = 0.5, s.diffuse = 0.8, s.specular = 0.6, s.shininess = 40;
    sh.spheres.push_back(s);
  }
  f.shading = sh;
  return f;
}

void expect_refused(const std::string& bytes, const std::string& must_contain) {
  try {
    (void)decode_forest(bytes, "bad.cpf");
    ADD_FAILURE() << "accepted a bad file";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.cpf: section SHAD"), std::string::npos) << msg;
    EXPECT_NE(msg.find(must_contain), std::string::npos) << msg;
  }
}

TEST(ForestShadingFile, ShadSectionFollowsTheSpecAndRoundTrips) {
  const Forest f = with_shading();
  const std::string file = encode_forest(f);
  EXPECT_EQ(get_u32(file, 8), 4u);
  const auto [at, len] = shad(file);
  ASSERT_GT(at, 0u) << "no SHAD section";
  // By hand: u32 model 1, f64 ambient, u32 lights, the light, then each sphere (88 bytes).
  const size_t spheres = f.sphere_names.size();
  ASSERT_EQ(len, 16 + 48 + 88 * spheres);
  EXPECT_EQ(get_u32(file, at), 1u);
  EXPECT_EQ(get_f64(file, at + 4), 0.1);
  EXPECT_EQ(get_u32(file, at + 12), 1u);
  EXPECT_EQ(get_f64(file, at + 16 + 8), 0.534522483825);
  EXPECT_EQ(get_f64(file, at + 16 + 48 + 88 + 24), 0.6);  // second sphere's radius
  EXPECT_EQ(get_f64(file, at + 16 + 48 + 88 * (spheres - 1) + 80),
            40.0);  // last sphere's shininess
  const Forest g = decode_forest(file, "mem.cpf");
  ASSERT_TRUE(g.shading.has_value());
  ASSERT_EQ(g.shading->spheres.size(), spheres);
  EXPECT_EQ(g.shading->ambient, 0.1);
  EXPECT_EQ(g.shading->lights[0].colour.b, 0.85);
  for (size_t k = 0; k < spheres; ++k) {
    EXPECT_EQ(g.shading->spheres[k].radius, f.shading->spheres[k].radius);
    EXPECT_EQ(g.shading->spheres[k].centre[0], f.shading->spheres[k].centre[0]);
    EXPECT_EQ(g.shading->spheres[k].reflectance, 0.5);
  }
  // A flat forest has none.
  EXPECT_EQ(shad(encode_forest(fixtures::fixture_discs())).first, 0u);
  EXPECT_FALSE(
      decode_forest(encode_forest(fixtures::fixture_discs()), "flat.cpf").shading.has_value());
}

TEST(ForestShadingFile, VersionThreeFilesAreReadAndIgnoreShad) {
  std::string file = encode_forest(with_shading());
  put_u32(file, 8, 3);
  fix_crcs(file);
  const Forest g = decode_forest(file, "v3.cpf");  // an unknown tag in version 3: ignored
  EXPECT_FALSE(g.shading.has_value());
  EXPECT_EQ(g.subdivision.size(), fixtures::fixture_discs().subdivision.size());
  put_u32(file, 8, 5);
  fix_crcs(file);
  try {
    (void)decode_forest(file, "v5.cpf");
    ADD_FAILURE() << "read a version 5 file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("versions 3 to 4"), std::string::npos) << e.what();
  }
}

TEST(ForestShadingFile, HostileShadSectionsAreRefused) {
  const std::string good = encode_forest(with_shading());
  const auto [at, len] = shad(good);
  {
    std::string f = good;
    put_u32(f, at, 2);
    fix_crcs(f);
    expect_refused(f, "unknown shading model");
  }
  {
    std::string f = good;
    put_u32(f, at + 12, 2);  // two lights claimed, one stored
    fix_crcs(f);
    expect_refused(f, "does not match");
  }
  {
    std::string f = good;
    const double r = -1;
    std::memcpy(f.data() + at + 16 + 48 + 24, &r, 8);
    fix_crcs(f);
    expect_refused(f, "radius must be positive");
  }
  {
    std::string f = good;
    const double nan = std::nan("");
    std::memcpy(f.data() + at + 4, &nan, 8);
    fix_crcs(f);
    expect_refused(f, "");
  }
  {
    std::string f = good;
    f[at + len - 1] ^= 1;  // CRC no longer matches
    expect_refused(f, "CRC mismatch");
  }
}

}  // namespace
}  // namespace catoptric::forest
