// Where a forest reader's bytes come from: a string in memory, or a regular file read by offset.
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"
#include "forest/file/forest_file.hpp"

namespace catoptric::forest {

namespace {

class MemoryBytes : public ByteSource {
 public:
  explicit MemoryBytes(std::string d) : d_(std::move(d)) {}
  uint64_t size() const override { return d_.size(); }
  void read(uint64_t off, size_t n, uint8_t* out) override { std::memcpy(out, d_.data() + off, n); }

 private:
  std::string d_;
};

class FileBytes : public ByteSource {
 public:
  explicit FileBytes(const std::string& path) : path_(path) {
    fp_ = std::fopen(path.c_str(), "rb");
    if (!fp_) throw InputError(path + ": cannot open: " + std::strerror(errno));
    struct stat st;
    if (fstat(fileno(fp_), &st) != 0 || !S_ISREG(st.st_mode)) {
      std::fclose(fp_);
      throw InputError(path + ": not a regular file");
    }
    size_ = uint64_t(st.st_size);
  }
  ~FileBytes() override { std::fclose(fp_); }
  uint64_t size() const override { return size_; }
  void read(uint64_t off, size_t n, uint8_t* out) override {
    if (fseeko(fp_, off_t(off), SEEK_SET) != 0 || std::fread(out, 1, n, fp_) != n)
      throw InputError(path_ + ": read failed at byte " + std::to_string(off));
  }

 private:
  std::string path_;
  std::FILE* fp_ = nullptr;
  uint64_t size_ = 0;
};

}  // namespace

std::unique_ptr<ByteSource> memory_bytes(std::string data) {
  return std::make_unique<MemoryBytes>(std::move(data));
}
std::unique_ptr<ByteSource> file_bytes(const std::string& path) {
  return std::make_unique<FileBytes>(path);
}

}  // namespace catoptric::forest
