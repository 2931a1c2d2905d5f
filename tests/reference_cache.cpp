#include "reference_cache.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "methods/rt/rt_method.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::test {

namespace {

constexpr char kMagic[8] = {'C', 'P', 'T', 'R', 'E', 'F', '1', '\n'};

// The running test binary's size and modification time: part of every key.
std::string binary_stamp() {
  struct stat st {};
  if (::stat("/proc/self/exe", &st) != 0) return "unknown";
  return std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

bool read_image(const std::string& path, int width, int height, Image& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char magic[8];
  int32_t wh[2];
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(wh), sizeof wh);
  if (!in || std::memcmp(magic, kMagic, 8) != 0 || wh[0] != width || wh[1] != height) return false;
  Image img(width, height);
  in.read(reinterpret_cast<char*>(img.rgb.data()),
          std::streamsize(img.rgb.size() * sizeof(double)));
  if (!in || in.peek() != EOF) return false;
  out = std::move(img);
  return true;
}

void write_image(const std::string& path, const Image& img) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    const int32_t wh[2] = {img.width, img.height};
    out.write(kMagic, 8);
    out.write(reinterpret_cast<const char*>(wh), sizeof wh);
    out.write(reinterpret_cast<const char*>(img.rgb.data()),
              std::streamsize(img.rgb.size() * sizeof(double)));
    if (!out) {
      std::remove(tmp.c_str());
      return;  // a full disk only costs a render next time
    }
  }
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace

std::string stable_hash(const std::string& text) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const Image& rt_reference(const Scene& scene, const RenderRequest& request) {
  static std::mutex mutex;
  static std::map<std::string, Image> in_memory;
  const std::string key =
      stable_hash(binary_stamp() + "\n" + scene_to_json(scene) + "\n" +
                  std::to_string(request.width) + "x" + std::to_string(request.height) + " spp " +
                  std::to_string(request.spp) + " depth " + std::to_string(request.max_depth));
  std::lock_guard<std::mutex> lock(mutex);
  auto it = in_memory.find(key);
  if (it != in_memory.end()) return it->second;
  const std::string path = std::string(CATOPTRIC_TEST_CACHE_DIR) + "/rt-" + key + ".ref";
  Image img;
  if (!read_image(path, request.width, request.height, img)) {
    img = Image(request.width, request.height);
    render_raytrace(scene, request, img);
    write_image(path, img);
  }
  return in_memory.emplace(key, std::move(img)).first->second;
}

}  // namespace catoptric::test
