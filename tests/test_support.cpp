#include <cmath>
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

namespace catoptric::test {

namespace {

// The directories temp_dir() made during the running test. They go when it passes (each test
// left its directory behind before: thousands of them in /tmp after a few runs of the suite)
// and stay, named on stderr, when it fails, for looking at.
class TempDirs : public ::testing::EmptyTestEventListener {
 public:
  static TempDirs& instance() {
    static TempDirs* dirs = [] {
      auto* d = new TempDirs;  // owned by gtest's listener list once appended
      ::testing::UnitTest::GetInstance()->listeners().Append(d);
      return d;
    }();
    return *dirs;
  }
  void add(const std::string& dir) {
    std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(dir);
  }
  void OnTestEnd(const ::testing::TestInfo& info) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool keep = info.result()->Failed() || std::getenv("CATOPTRIC_KEEP_TEST_DIRS");
    for (const std::string& d : dirs_) {
      if (keep) {
        std::fprintf(stderr, "kept %s\n", d.c_str());
        continue;
      }
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
    dirs_.clear();
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> dirs_;
};

// Registered before any test runs, so that the listener sees the first test's end too.
[[maybe_unused]] const bool temp_dirs_registered = (TempDirs::instance(), true);

}  // namespace

std::string source_path(const std::string& relative) {
  return std::string(CATOPTRIC_SOURCE_DIR) + "/" + relative;
}

std::string temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string base = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                     "/catoptric-test-" + (info ? std::string(info->test_suite_name()) + "." + info->name() : "x") +
                     "-XXXXXX";
  if (!mkdtemp(base.data())) ADD_FAILURE() << "mkdtemp failed";
  else TempDirs::instance().add(base);
  return base;
}

uint64_t seed_from_env(const char* var, uint64_t suite) {
  const char* e = std::getenv(var);
  return e ? std::strtoull(e, nullptr, 10) : suite;
}

bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

RunResult run_shell(const std::string& command) {
  static std::atomic<int> counter{0};
  const std::string dir = temp_dir();
  const std::string o = dir + "/stdout" + std::to_string(counter++), e = o + ".err";
  const int status = std::system((command + " >" + o + " 2>" + e).c_str());
  RunResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(o), read_file(e)};
  std::remove(o.c_str());
  std::remove(e.c_str());
  ::rmdir(dir.c_str());
  return r;
}

Picture parse_pnm(const std::string& data) {
  Picture p;
  std::istringstream in(data);
  std::string magic;
  in >> magic >> p.width >> p.height >> p.maxval;
  in.get();
  p.channels = magic == "P6" ? 3 : magic == "P5" ? 1 : 0;
  const size_t n = size_t(p.width) * p.height * p.channels, bytes = p.maxval > 255 ? 2 : 1;
  if (!in || p.channels == 0 || p.maxval == 0 || data.size() < size_t(in.tellg()) + n * bytes)
    return Picture{};
  const size_t at = size_t(in.tellg());
  p.v.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    unsigned q = uint8_t(data[at + k * bytes]);
    if (bytes == 2) q = q << 8 | uint8_t(data[at + k * bytes + 1]);
    p.v.push_back(double(q) / p.maxval);
  }
  return p;
}

Picture decode_with_netpbm(const std::string& path) {
  const bool png = path.size() > 4 && path.substr(path.size() - 4) == ".png";
  const RunResult r = run_shell((png ? "pngtopnm '" : "pamtopnm '") + path + "'");
  return r.exit_code == 0 ? parse_pnm(r.out) : Picture{};
}

RunResult run_cli(const std::string& args) { return run_shell(std::string(CATOPTRIC_BINARY) + " " + args); }

Polygon disc(Vec2 c, double r, int n, bool clockwise) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::acos(-1.0) * (clockwise ? -i : i) / n;
    p.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

}  // namespace catoptric::test
