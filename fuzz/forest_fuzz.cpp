// libFuzzer target: arbitrary bytes through the .cpf reader, both the whole-file path and the
// lazy y-index path drivers use. Anything but InputError (a crash, a sanitizer report, another
// exception, a huge allocation) is a bug. Accepted forests are also rasterised. Built with
// -DCATOPTRIC_FUZZ=ON and clang; scripts/fuzz.sh runs it, docs/fuzzing.md explains it.
//
// Mutations are structure-aware (cpf_mutator.hpp): most edit one section's payload where its
// decoder reads it and rewrite the lengths and CRCs, so they reach the decoders; one in
// kPlainOneIn is libFuzzer's own byte mutation of the whole file, which keeps the CRC and
// container checks fuzzed.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include <unistd.h>

#include "cpf_mutator.hpp"

#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "forest/memory_forest_source.hpp"
#ifdef CATOPTRIC_FUZZ_DRAW
#include "forest/file/forest_codec.hpp"
#include "io/output_file.hpp"
#include "registry/driver_registry.hpp"
#endif
#include "raster/coverage_raster.hpp"
#include "core/error.hpp"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace {
constexpr unsigned kPlainOneIn = 8;

size_t put(const std::string& bytes, uint8_t* out, size_t max_size) {
  const size_t n = std::min(bytes.size(), max_size);
  std::memcpy(out, bytes.data(), n);
  return n;
}
}  // namespace

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, unsigned seed) {
  if (seed % kPlainOneIn != 0) {
    const std::string out = catoptric::fuzz::mutate_cpf(std::string(reinterpret_cast<char*>(data), size), max_size,
                                                        seed / kPlainOneIn, LLVMFuzzerMutate);
    if (!out.empty()) return put(out, data, max_size);
  }
  return LLVMFuzzerMutate(data, size, max_size);
}

extern "C" size_t LLVMFuzzerCustomCrossOver(const uint8_t* a, size_t na, const uint8_t* b, size_t nb, uint8_t* out,
                                            size_t max_size, unsigned seed) {
  const std::string sa(reinterpret_cast<const char*>(a), na), sb(reinterpret_cast<const char*>(b), nb);
  const std::string crossed = catoptric::fuzz::cross_cpf(sa, sb, max_size, seed);
  if (!crossed.empty()) return put(crossed, out, max_size);
  // Not two containers: a's head and b's tail, cut at random places.
  std::minstd_rand rng(seed);
  const size_t cut_a = na ? rng() % (na + 1) : 0, cut_b = nb ? rng() % (nb + 1) : 0;
  return put(sa.substr(0, cut_a) + sb.substr(cut_b), out, max_size);
}

namespace {

using catoptric::forest::Patch;

[[noreturn]] void fail(const char* why) {
  std::fprintf(stderr, "forest_fuzz: %s\n", why);
  std::abort();
}

// Draws the forest on a 64 x 48 raster in three bands: the whole picture, or (every other
// input) a window 16 times smaller around its first patch, where curves and meshes span many
// pixels. Of each colour mesh only the first kMeshPiecesPerPatch Coons patches are drawn: a
// phong forest holds thousands, drawing them all took most of each run, and every patch's own
// mesh is still drawn in part.
constexpr size_t kMeshPiecesPerPatch = 8;

void rasterise(const catoptric::forest::Forest& f, bool zoom) {
  using namespace catoptric;
  raster::DeviceMap map{24 / f.camera.half_height, 32, 24};
  if (zoom && !f.subdivision.empty()) {
    const Patch& p = f.subdivision.front();
    map.scale *= 16;
    map.ox = 32 - map.scale * 0.5 * (p.x_min + p.x_max), map.oy = 24 + map.scale * 0.5 * (p.y_min + p.y_max);
  }
  raster::BandRaster band(64, 16);
  std::vector<double> rgb;
  Patch part;
  for (int row0 : {0, 16, 32}) {
    band.begin(row0, 16);
    for (const auto* view : {&f.subdivision, &f.additive})
      for (const Patch& p : *view) {
        if (p.colour.mesh.size() <= kMeshPiecesPerPatch) {
          band.add_patch(p, map);
          continue;
        }
        part.colour.mesh.assign(p.colour.mesh.begin(), p.colour.mesh.begin() + kMeshPiecesPerPatch);
        band.add_patch(part, map);
      }
    band.resolve(f.background, rgb);
  }
}

// What identifies a patch a band query returns.
using PatchKey = std::tuple<uint32_t, double, double, double, double, size_t>;
PatchKey key(const Patch& p) { return {p.node, p.x_min, p.x_max, p.y_min, p.y_max, p.colour.mesh.size()}; }

// The lazy reader drivers stream bands from. When the whole-file reader accepted the bytes
// (`whole` set), the lazy one must too, every band must hold every patch the in-memory source
// gives for it (it may give more: its index rounds boxes outwards to the grid), and its whole
// forest must have as many patches.
void stream_bands(const std::string& bytes, const catoptric::forest::Forest* whole) {
  using namespace catoptric;
  forest::FileForestSource src(forest::memory_bytes(bytes), "fuzz.cpf");
  std::optional<forest::MemoryForestSource> mem;
  if (whole) mem.emplace(*whole);
  std::vector<Patch> band, expected;
  const double h = src.header().camera.half_height;
  for (int k = 0; k < 8; ++k) {
    const double y_lo = h - (k + 1) * h / 4, y_hi = h - k * h / 4;
    band.clear();
    src.subdivision_band(y_lo, y_hi, band);
    if (!mem) continue;
    expected.clear();
    mem->subdivision_band(y_lo, y_hi, expected);
    std::multiset<PatchKey> got;
    for (const Patch& p : band) got.insert(key(p));
    for (const Patch& p : expected) {
      const auto it = got.find(key(p));
      if (it == got.end()) fail("a band read through the y-index lacks a patch of the in-memory forest");
      got.erase(it);
    }
  }
  // What `catoptric info` reads; and bands moving down the page parse each patch at most once.
  const forest::ForestFileReader& r = src.reader();
  if (r.sections().size() < 7 || !(r.quantum() >= 1e-150) || r.file_size() != bytes.size() ||
      r.y_index().size() != r.subdivision_count() || src.patches_parsed() > r.subdivision_count())
    fail("the lazy reader's sections, grid step, size, index or parse count are wrong");
  const forest::Forest& all = src.forest();
  if (whole && (all.subdivision.size() != whole->subdivision.size() || all.additive.size() != whole->additive.size()))
    fail("the file source's whole forest differs from decode_forest's");
}

#ifdef CATOPTRIC_FUZZ_DRAW
// `catoptric draw`: the lazy source through one output driver, to a small device (plotters
// refuse a pixel size: their default page), into a file that is never committed (so removed). The driver and its options follow from the input's
// CRC, so each input always takes the same path.
void draw(const std::string& bytes) {
  using namespace catoptric;
  static const struct TempDir {
    std::string path;
    TempDir() {
      char name[] = "/tmp/forest_fuzz.XXXXXX";
      if (!mkdtemp(name)) fail("cannot make a temporary directory");
      path = name;
    }
    ~TempDir() {
      unlink((path + "/in.cpf").c_str());
      rmdir(path.c_str());
    }
  } dir;
  const uint32_t h = forest::codec::crc_of(bytes.data(), bytes.size());
  const auto& table = drivers::driver_registry();
  const drivers::DriverInfo& driver = table[h % table.size()];
  drivers::DriverOptions o;
  o.threads = 1;
  if (!(driver.capabilities & drivers::kPens)) o.width_px = 64, o.height_px = 48;  // plotters: A4
  o.fit = (h >> 8) % 4 != 0;
  o.outlines = (h >> 10) & 1, o.hpgl2 = (h >> 11) & 1, o.hatch = (h >> 12) & 1;
  o.bit_depth = (h >> 13) & 1 ? 16 : 8;
  o.pnm_kind = std::array<const char*, 4>{"", "pbm", "pgm", "ppm"}[(h >> 14) % 4];
  o.margin_mm = (h >> 16) % 3;
  // As `catoptric draw` reads it: from a file.
  const std::string input = dir.path + "/in.cpf";
  {
    OutputFile in(input);
    in.write(bytes.data(), bytes.size());
    in.commit();
  }
  forest::FileForestSource source(input);
  OutputFile out(dir.path + "/out." + std::string(driver.extensions).substr(0, std::string(driver.extensions).find(' ')));
  driver.draw(source, o, out);
}
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace catoptric;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::optional<forest::Forest> whole;
  try {
    whole = forest::decode_forest(bytes, "fuzz.cpf");
  } catch (const InputError&) {
  }
  // `catoptric info`'s check, which drops the patches as it goes, must agree with the full read.
  bool verified = false;
  try {
    forest::ForestFileReader r(forest::memory_bytes(bytes), "fuzz.cpf");
    r.verify_all(1 + int(size % 2));
    verified = true;
  } catch (const InputError&) {
  }
  if (verified != bool(whole)) fail(whole ? "verify_all refuses a file decode_forest accepts" : "verify_all accepts a file decode_forest refuses");
  // Whatever the reader accepts must rasterise without undefined behaviour.
  if (whole) rasterise(*whole, size % 2 == 1);
  try {
    stream_bands(bytes, whole ? &*whole : nullptr);
  } catch (const InputError&) {
    if (whole) fail("the file source refuses a file decode_forest accepts");
  }
#ifdef CATOPTRIC_FUZZ_DRAW
  try {
    draw(bytes);
  } catch (const InputError&) {
  }
#endif
  return 0;
}
