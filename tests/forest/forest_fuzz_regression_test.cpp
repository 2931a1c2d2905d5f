// Inputs that crashed the forest fuzzer (fuzz/forest_fuzz.cpp, docs/fuzzing.md), kept in its
// corpus as fuzz/corpus/forest_fuzz/regress-*.cpf: each must be refused with an InputError that
// names the file, the section and the reason, by the whole-file reader and by the lazy one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

std::string regression_input(const std::string& name) {
  return test::read_file(test::source_path("fuzz/corpus/forest_fuzz/" + name));
}

uint64_t le(const std::string& b, size_t at, int bytes) {
  uint64_t v = 0;
  for (int k = 0; k < bytes; ++k) v |= uint64_t(uint8_t(b[at + k])) << (8 * k);
  return v;
}

// The grid step q = 2h / 2^k of the file's HEAD, read by hand per docs/forest-format.md, so the
// test checks the input still is the case it is named after.
double grid_step(const std::string& file) {
  const uint64_t sections = le(file, 12, 4);
  for (uint64_t k = 0; k < sections; ++k) {
    const size_t entry = 16 + 24 * k;
    if (file.compare(entry, 4, "HEAD") != 0) continue;
    const size_t head = le(file, entry + 8, 8);
    const uint64_t h_bits = le(file, head + 108, 8);
    double h;
    std::memcpy(&h, &h_bits, 8);
    return 2 * h / std::ldexp(1.0, int(le(file, head + 184, 4)));
  }
  ADD_FAILURE() << "no HEAD section";
  return 1;
}

void expect_refused(const std::string& file, const std::string& section, const std::string& reason) {
  for (int lazy = 0; lazy < 2; ++lazy) {
    try {
      if (lazy) {
        forest::FileForestSource src(forest::memory_bytes(file), "regress.cpf");
        (void)src.forest();
      } else {
        (void)forest::decode_forest(file, "regress.cpf");
      }
      ADD_FAILURE() << "accepted (lazy: " << lazy << ")";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("regress.cpf: section " + section + " ", 0), 0u) << msg;
      EXPECT_NE(msg.find(reason), std::string::npos) << msg;
    }
  }
}

// Half height 5e-324 (the smallest subnormal): q was 0, every coordinate 0, and the y-index
// check divided 0 by 0 and cast the NaN to an integer (UBSan: float-cast-overflow).
TEST(ForestFuzzRegression, ZeroGridStepIsRefused) {
  const std::string file = regression_input("regress-zero-grid-step.cpf");
  EXPECT_EQ(grid_step(file), 0.0);
  expect_refused(file, "HEAD", "grid step 2h / 2^k = 0 outside");
}

// Half height 1e300 with 8 grid bits and a chain near y = 2^50 grid steps: the coordinate was
// infinite, and so was the patch box the y-index check cast to an integer.
TEST(ForestFuzzRegression, InfiniteCoordinatesAreRefused) {
  const std::string file = regression_input("regress-infinite-coordinates.cpf");
  EXPECT_TRUE(std::isinf(grid_step(file) * std::ldexp(1.0, 50)));
  expect_refused(file, "HEAD", "grid step 2h / 2^k = 7.8125e+297 outside");
}

// A node whose stored parent + 1 is 2^63: the message computing the parent as a signed number
// overflowed (UBSan: signed-integer-overflow) before the refusal could be thrown. Without the
// sanitizers the overflow happened to wrap to the same text, so this test passes on the old
// code too; fuzz_smoke, which runs every corpus input under UBSan, is what catches a relapse.
TEST(ForestFuzzRegression, HugeNodeParentIsRefused) {
  expect_refused(regression_input("regress-node-parent-overflow.cpf"), "NODE (inflated)",
                 "has parent 9223372036854775807 (a parent must come before its child)");
}

}  // namespace
}  // namespace catoptric
