#include "report/bench_compare.hpp"

#include <cstdio>

#include "methods/method.hpp"
#include "raster/png_read.hpp"

namespace catoptric::bench {

void compare_with_references(std::vector<BenchRun>& runs) {
  std::map<std::string, Image> refs;
  for (const BenchRun& r : runs)
    if (r.section == "ref" && r.result.ok()) {
      try {
        refs[r.image] = read_png(r.image);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bench: reference %s: %s\n", r.image.c_str(), e.what());
      }
    }
  for (BenchRun& r : runs) {
    if (r.reference.empty() || !r.result.ok()) continue;
    auto it = refs.find(r.reference);
    if (it == refs.end()) {
      r.note = "reference failed";
      continue;
    }
    try {
      const Image img = read_png(r.image);
      if (img.width != it->second.width || img.height != it->second.height) {
        r.note = "size " + std::to_string(img.width) + "x" + std::to_string(img.height);
        continue;
      }
      r.diff = compare_images(img, it->second);
      r.has_diff = true;
    } catch (const std::exception& e) {
      r.note = e.what();
    }
  }
}

std::map<std::string, ImageDiff> pov_against_rt(const std::vector<BenchRun>& runs) {
  std::map<std::string, ImageDiff> out;
  for (const BenchRun& p : runs) {
    if (p.section != "accuracy" || p.method != "pov" || p.knob != "none" || !p.result.ok())
      continue;
    for (const BenchRun& r : runs)
      if (r.section == "accuracy" && r.scene == p.scene && r.curve == reference_method().name && r.knob == "spp 1" &&
          r.result.ok()) {
        try {
          out[p.scene] = compare_images(read_png(p.image), read_png(r.image));
        } catch (const std::exception&) {
          // an unreadable picture leaves the scene out of the table
        }
      }
  }
  return out;
}

}  // namespace catoptric::bench
