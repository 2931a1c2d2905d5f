// The forest fuzzer's structure-aware mutator (fuzz/cpf_mutator.hpp) against the project's own
// writer and reader: its container code must write back exactly what the writer wrote, and its
// mutations must get past every checksum, so the reader fails (when it does) in a decoder and
// not at a CRC.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "core/error.hpp"
#include "cpf_mutator.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"

namespace catoptric {
namespace {

// A stand-in for libFuzzer's LLVMFuzzerMutate: flips, sets or inserts a few random bytes.
size_t scramble(uint8_t* data, size_t size, size_t max_size) {
  static std::minstd_rand rng(7);
  if (size < max_size && rng() % 3 == 0) data[size++] = uint8_t(rng());
  for (int k = 0; size > 0 && k < 1 + int(rng() % 3); ++k) data[rng() % size] ^= uint8_t(1u << (rng() % 8));
  return size;
}

std::vector<std::string> seed_files() {
  return {forest::encode_forest(fixtures::fixture_discs()), forest::encode_forest(fixtures::fixture_phong()),
          forest::encode_forest(fixtures::fixture_many(70))};  // 70 patches: two SUBP blocks
}

TEST(CpfMutator, ContainerRoundTripsTheWritersFiles) {
  for (const std::string& file : seed_files()) {
    fuzz::CpfFile parsed;
    ASSERT_TRUE(fuzz::parse_cpf(file, parsed));
    EXPECT_EQ(parsed.sections.size(), 7u);
    EXPECT_EQ(fuzz::write_cpf(parsed), file);
    for (const fuzz::CpfSection& s : parsed.sections) {
      std::vector<std::string> parts;
      if (s.tag != "SUBP") continue;
      ASSERT_TRUE(fuzz::split_blocks(s.stored, parts));
      EXPECT_EQ(fuzz::join_blocks(parts), s.stored);
    }
  }
  fuzz::CpfFile none;
  EXPECT_FALSE(fuzz::parse_cpf("not a forest file", none));
}

TEST(CpfMutator, MutationsGetPastTheChecksums) {
  int mutated = 0, refused = 0, crc = 0;
  for (const std::string& file : seed_files()) {
    for (uint32_t seed = 0; seed < 400; ++seed) {
      const std::string m = fuzz::mutate_cpf(file, file.size() + 4096, seed, scramble);
      if (m.empty()) continue;
      ++mutated;
      try {
        (void)forest::decode_forest(m, "m.cpf");
      } catch (const InputError& e) {
        ++refused;
        if (std::string(e.what()).find("CRC mismatch") != std::string::npos) ++crc;
      }
    }
  }
  EXPECT_GT(mutated, 1000);  // most seeds give a mutation
  EXPECT_GT(refused, 0);     // and they do break things
  EXPECT_EQ(crc, 0);         // but never a checksum
}

TEST(CpfMutator, CrossoverSplicesSectionsOfTwoForests) {
  const std::vector<std::string> files = seed_files();
  int crossed = 0, changed = 0;
  for (uint32_t seed = 0; seed < 100; ++seed) {
    const std::string c = fuzz::cross_cpf(files[0], files[2], 1 << 20, seed);
    if (c.empty()) continue;
    ++crossed;
    changed += c != files[0];
    try {
      (void)forest::decode_forest(c, "c.cpf");
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find("CRC mismatch"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(crossed, 50);
  EXPECT_GT(changed, 50);
}

}  // namespace
}  // namespace catoptric
