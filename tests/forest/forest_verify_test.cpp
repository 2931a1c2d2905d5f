// `catoptric info` verifies a forest file as gzip -t does: every single-bit flip of a small file,
// flat and phong, is refused by the full read (with the section and the byte offset named), and
// with the same message by the check info runs (verify_all, which drops the patches as it goes),
// and by the command itself, which exits 2 and prints nothing else.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "core/error.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

// What `catoptric info` says of a file: verify_all's error ("" if it passes), after the
// constructor's own checks.
std::string verify_error(const std::string& data) {
  try {
    forest::ForestFileReader r(forest::memory_bytes(data), "bad.cpf");
    r.verify_all();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void every_bit_is_refused(const forest::Forest& f, const char* what) {
  const std::string good = forest::encode_forest(f);
  ASSERT_NO_THROW(forest::decode_forest(good, "good.cpf"));
  size_t refused = 0, named = 0;
  std::string first_accepted;
  for (size_t bit = 0; bit < good.size() * 8; ++bit) {
    std::string bad = good;
    bad[bit / 8] = char(bad[bit / 8] ^ (1 << (bit % 8)));
    std::string read_error;
    try {
      forest::decode_forest(bad, "bad.cpf");
      if (first_accepted.empty())
        first_accepted = "byte " + std::to_string(bit / 8) + " bit " + std::to_string(bit % 8);
    } catch (const InputError& e) {
      ++refused;
      read_error = e.what();
      if (read_error.find("bad.cpf") != std::string::npos &&
          read_error.find("byte") != std::string::npos)
        ++named;
    }
    EXPECT_EQ(verify_error(bad), read_error) << what << ": byte " << bit / 8 << " bit " << bit % 8;
  }
  EXPECT_EQ(refused, good.size() * 8)
      << what << ": a flip is accepted, first at " << first_accepted;
  EXPECT_EQ(named, refused) << what << ": every refusal names the file and a byte offset";
}

TEST(ForestVerify, EverySingleBitFlipIsRefused) {
  every_bit_is_refused(fixtures::fixture_discs(), "flat discs");
  every_bit_is_refused(fixtures::fixture_phong(), "phong mesh");
}

// A forest of more additive patches than verify_all decodes at a time: random flips anywhere
// get the same error from it as from the full read, and the good file passes both.
TEST(ForestVerify, VerifyingInBatchesGivesTheFullReadsErrors) {
  const forest::Forest f =
      fixtures::fixture_many(int(forest::ForestFileReader::kVerifyBatch) + 900);
  const std::string good = forest::encode_forest(f);
  ASSERT_EQ(verify_error(good), "");
  std::mt19937_64 rng(3);
  for (int k = 0; k < 120; ++k) {
    std::string bad = good;
    const size_t bit = size_t(rng() % (good.size() * 8));
    bad[bit / 8] = char(bad[bit / 8] ^ (1 << (bit % 8)));
    std::string read_error;
    try {
      forest::decode_forest(bad, "bad.cpf");
    } catch (const InputError& e) {
      read_error = e.what();
    }
    EXPECT_FALSE(read_error.empty()) << "byte " << bit / 8;
    EXPECT_EQ(verify_error(bad), read_error) << "byte " << bit / 8 << " bit " << bit % 8;
  }
}

// A record that its section's CRC cannot catch (written so by the encoder), in the last batch
// and in the first: the check meets it as the full read does.
TEST(ForestVerify, VerifyingInBatchesMeetsABadRecordInAnyBatch) {
  for (const bool last : {true, false}) {
    forest::Forest f = fixtures::fixture_many(int(forest::ForestFileReader::kVerifyBatch) + 900);
    (last ? f.additive.back() : f.additive.front()).node = uint32_t(f.nodes.size() + 7);
    std::string data;
    try {
      data = forest::encode_forest(f);
    } catch (const std::exception& e) {
      FAIL() << "the encoder refuses the bad node itself (the test needs another bad record): "
             << e.what();
    }
    std::string read_error;
    try {
      forest::decode_forest(data, "bad.cpf");
    } catch (const InputError& e) {
      read_error = e.what();
    }
    ASSERT_FALSE(read_error.empty()) << (last ? "last" : "first");
    EXPECT_EQ(verify_error(data), read_error) << (last ? "last" : "first");
  }
}

TEST(ForestVerify, InfoExitsTwoOnAFlippedBitAndQuickSkipsTheCheck) {
  const std::string dir = test::temp_dir(), good = dir + "/good.cpf", bad = dir + "/bad.cpf";
  forest::write_forest_file(fixtures::fixture_discs(), good);
  std::string data = forest::encode_forest(fixtures::fixture_discs());
  // A bit inside the subdivision patches' first block, behind its CRC: a full read meets it, a
  // read of the header and the section table does not.
  size_t at = 0;
  const forest::ForestFileReader reader(forest::memory_bytes(data), "x");
  for (const forest::SectionInfo& s : reader.sections())
    if (std::string(s.tag) == "SUBP") at = s.offset + s.length / 2;
  ASSERT_GT(at, 0u);
  data[at] = char(data[at] ^ 4);
  test::write_file(bad, data);
  const test::RunResult ok = test::run_cli("info " + good);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  const test::RunResult r = test::run_cli("info " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.cpf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("byte"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << "nothing printed for a file that fails the check";
  const test::RunResult q = test::run_cli("info --quick " + bad);
  EXPECT_EQ(q.exit_code, 0) << "--quick reads only the header and the section table: " << q.err;
}

}  // namespace
}  // namespace catoptric
