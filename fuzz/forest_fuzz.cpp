// libFuzzer target: arbitrary bytes through the .cpf reader, both the whole-file path and the
// lazy y-index path drivers use. Anything but InputError (a crash, a sanitizer report, another
// exception, a huge allocation) is a bug. Accepted forests are also rasterised. Built with
// -DCATOPTRIC_FUZZ=ON and clang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "raster/coverage_raster.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace catoptric;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    // Whatever the reader accepts must rasterise without undefined behaviour.
    const forest::Forest f = forest::decode_forest(bytes, "fuzz.cpf");
    const raster::DeviceMap map{24 / f.camera.half_height, 32, 24};
    raster::BandRaster band(64, 16);
    std::vector<double> rgb;
    for (int row0 : {0, 16, 32}) {
      band.begin(row0, 16);
      for (const forest::Patch& p : f.subdivision) band.add_patch(p, map);
      for (const forest::Patch& p : f.additive) band.add_patch(p, map);
      band.resolve(f.background, rgb);
    }
  } catch (const InputError&) {
  }
  try {
    forest::FileForestSource src(forest::memory_bytes(bytes), "fuzz.cpf");
    std::vector<forest::Patch> band;
    const double h = src.header().camera.half_height;
    for (int k = 0; k < 8; ++k) src.subdivision_band(h - (k + 1) * h / 4, h - k * h / 4, band);
  } catch (const InputError&) {
  }
  return 0;
}
