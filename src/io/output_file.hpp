// Output that appears only on success: data goes to a temporary file beside the target and
// is renamed over it by commit(). Destroying an uncommitted OutputFile removes the temporary,
// so an error never leaves a partial or truncated file behind. "-" writes to stdout.
#pragma once

#include <cstdio>
#include <string>

namespace catoptric {

class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* stream() const { return fp_; }
  void write(const void* data, size_t bytes);
  // Flushes, closes and renames into place. Throws on any I/O error.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, temp_;
  std::FILE* fp_ = nullptr;
  bool is_stdout_ = false;
  bool committed_ = false;
};

// Lower-case extension of a path without the dot ("out.PNG" -> "png"), or "".
std::string file_extension(const std::string& path);

}  // namespace catoptric
