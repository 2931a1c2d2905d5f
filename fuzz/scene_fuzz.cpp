// libFuzzer target: arbitrary text through parse_scene (src/scene/scene_load.hpp). Anything but
// InputError is a bug. Built with -DCATOPTRIC_FUZZ=ON and clang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene_load.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)catoptric::parse_scene(std::string(reinterpret_cast<const char*>(data), size),
                                 "fuzz.json");
  } catch (const catoptric::InputError&) {
  }
  return 0;
}
