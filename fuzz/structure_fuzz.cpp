// libFuzzer target: arbitrary bytes through the structure readers (src/import/structure_read.hpp)
// and the bond finder. The first byte picks the format (PDB, mmCIF, XYZ, SDF) by its value
// modulo 4; where its top bit is set, the rest is first decompressed as a gzip file
// (src/import/gzip_input.hpp, at most 16 MiB). Anything thrown but InputError is a bug. Built
// with -DCATOPTRIC_FUZZ=ON and clang; not in scripts/fuzz-smoke.sh (gemmi's parsers take too
// long to compile under the sanitizers for its time budget):
//   cmake --build build-fuzz --target structure_fuzz && build-fuzz/structure_fuzz
//   -max_total_time=60
#include <cstddef>
#include <cstdint>
#include <string>

#include "import/bonds.hpp"
#include "import/gzip_input.hpp"
#include "import/structure_read.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace catoptric::import;
  if (size == 0) return 0;
  const StructureFormat formats[] = {StructureFormat::kPdb, StructureFormat::kMmcif,
                                     StructureFormat::kXyz, StructureFormat::kSdf};
  const StructureFormat format = formats[data[0] % 4];
  try {
    std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    if (data[0] & 0x80) text = gunzip(text, "fuzz.in.gz", size_t(16) << 20);
    const Structure s = read_structure_text(text, "fuzz.in", format);
    if (s.atoms.size() < 5000) (void)molecule_bonds(s, 0.45);
  } catch (const catoptric::InputError&) {
  }
  return 0;
}
