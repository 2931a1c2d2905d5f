// Gzip-compressed structure files (src/import/gzip_input.hpp): compressed by gzip(1), a
// third-party writer, they read as the same atoms as the plain files; damaged ones are refused
// with the file's name and the reason.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "import/gzip_input.hpp"
#include "import/structure_read.hpp"
#include "import_test_support.hpp"

namespace catoptric::import {
namespace {

// `text` compressed by gzip(1).
std::string gzip_of(const std::string& text, const std::string& dir, const std::string& name) {
  const std::string plain = dir + "/" + name;
  test::write_file(plain, text);
  const test::RunResult r = test::run_shell("gzip -nkf '" + plain + "'");
  EXPECT_EQ(r.exit_code, 0) << "gzip: " << r.err;
  return test::read_file(plain + ".gz");
}

using test::expect_same_atoms;

std::string input_error(const std::string& bytes, const std::string& source,
                        size_t most = kMostGunzippedBytes) {
  try {
    gunzip(bytes, source, most);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GzipInput, CompressedSamplesReadAsThePlainFiles) {
  const std::string dir = test::temp_dir();
  for (const char* name : {"3al1.cif", "3al1.pdb"}) {
    const std::string path = test::source_path(std::string("samples/") + name);
    StructureFormat format;
    ASSERT_TRUE(format_from_path(path + ".gz", format)) << name;
    gzip_of(test::read_file(path), dir, name);
    expect_same_atoms(read_structure_file(path, format),
                      read_structure_file(dir + "/" + name + ".gz", format));
  }
}

// gzip files may be several members one after the other (cat a.gz b.gz): all are read, in order.
TEST(GzipInput, ConcatenatedMembersAreReadInOrder) {
  const std::string dir = test::temp_dir();
  const std::string text = test::read_file(test::source_path("samples/3al1.pdb"));
  const size_t half = text.find('\n', text.size() / 2) + 1;
  const std::string both =
      gzip_of(text.substr(0, half), dir, "a.pdb") + gzip_of(text.substr(half), dir, "b.pdb");
  EXPECT_EQ(gunzip(both, "both.pdb.gz"), text);
}

TEST(GzipInput, DamagedFilesAreRefusedWithTheNameAndTheReason) {
  const std::string dir = test::temp_dir();
  const std::string text = test::read_file(test::source_path("samples/3al1.cif"));
  const std::string gz = gzip_of(text, dir, "e.cif");
  ASSERT_EQ(gunzip(gz, "e.cif.gz"), text);
  // Cut anywhere after the header: the data ends inside the member.
  for (size_t cut : {size_t(12), gz.size() / 3, gz.size() - 9, gz.size() - 1}) {
    const std::string why = input_error(gz.substr(0, cut), "cut.cif.gz");
    EXPECT_EQ(why.rfind("cut.cif.gz: not a readable gzip file: ", 0), 0u) << cut << ": " << why;
  }
  // A changed byte of the compressed data or of the checksum: zlib's CRC-32 of the output, or
  // the deflate stream's own structure, refuses it.
  for (size_t at : {gz.size() / 4, gz.size() / 2, gz.size() - 8, gz.size() - 3}) {
    std::string bad = gz;
    bad[at] = char(bad[at] ^ 0x10);
    const std::string why = input_error(bad, "flip.cif.gz");
    EXPECT_EQ(why.rfind("flip.cif.gz: not a readable gzip file: ", 0), 0u) << at << ": " << why;
  }
  EXPECT_NE(input_error(gz + "trailing", "t.cif.gz").find("bytes after the last member"),
            std::string::npos);
  EXPECT_NE(input_error("plain text", "p.gz").find("no gzip header"), std::string::npos);
}

// A file that decompresses to more than the bound (a "zip bomb": 64 MiB of zeros compress to
// 64 KiB) is refused before the reader holds it all.
TEST(GzipInput, DecompressedSizeIsBounded) {
  const std::string dir = test::temp_dir();
  const std::string zeros(size_t(64) << 20, '0');
  const std::string gz = gzip_of(zeros, dir, "zeros.pdb");
  EXPECT_LT(gz.size(), size_t(1) << 20);
  EXPECT_NE(input_error(gz, "zeros.pdb.gz", size_t(1) << 20)
                .find("decompresses to more than 1048576 bytes"),
            std::string::npos);
  EXPECT_EQ(gunzip(gz, "zeros.pdb.gz").size(), zeros.size());
}

// As a user gives it: `render` takes a compressed structure file as it takes a plain one.
TEST(GzipInput, RenderTakesACompressedStructureFile) {
  const std::string dir = test::temp_dir();
  gzip_of(test::read_file(test::source_path("samples/3al1.cif")), dir, "3al1.cif");
  const test::RunResult r = test::run_cli(
      "render '" + dir + "/3al1.cif.gz' --depth 0 --size 80x51 -q -o '" + dir + "/a.png'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::file_exists(dir + "/a.png"));
}

}  // namespace
}  // namespace catoptric::import
