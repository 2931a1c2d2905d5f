#include "io/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "core/error.hpp"

namespace catoptric {

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path == "-") {
    fp_ = stdout;
    is_stdout_ = true;
    return;
  }
  std::string templ = path + ".tmp-XXXXXX";
  const int fd = mkstemp(templ.data());
  if (fd < 0) throw InputError(path + ": cannot create output file: " + std::strerror(errno));
  temp_ = templ;
  fp_ = fdopen(fd, "wb");
  if (!fp_) {
    ::close(fd);
    std::remove(temp_.c_str());
    throw std::runtime_error(path + ": fdopen failed");
  }
}

OutputFile::~OutputFile() {
  if (is_stdout_ || committed_) return;
  if (fp_) std::fclose(fp_);
  std::remove(temp_.c_str());
}

void OutputFile::write(const void* data, size_t bytes) {
  if (bytes && std::fwrite(data, 1, bytes, fp_) != bytes)
    throw InputError(path_ + ": write failed: " + std::strerror(errno));
}

void OutputFile::commit() {
  if (committed_) return;
  if (is_stdout_) {
    if (std::fflush(fp_) != 0) throw InputError("<stdout>: write failed: " + std::string(std::strerror(errno)));
    committed_ = true;
    return;
  }
  // mkstemp makes the file 0600; give it the usual permissions (0666 less the umask).
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fileno(fp_), 0666 & ~mask);
  const bool ok = std::fflush(fp_) == 0 && fsync(fileno(fp_)) == 0;
  const int err = errno;
  std::fclose(fp_);
  fp_ = nullptr;
  if (!ok) throw InputError(path_ + ": write failed: " + std::strerror(err));
  if (std::rename(temp_.c_str(), path_.c_str()) != 0)
    throw InputError(path_ + ": cannot rename temporary file into place: " + std::strerror(errno));
  committed_ = true;
}

std::string file_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace catoptric
