#include "test_support.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace catoptric::test {

std::string source_path(const std::string& relative) {
  return std::string(CATOPTRIC_SOURCE_DIR) + "/" + relative;
}

std::string temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string base = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                     "/catoptric-test-" + (info ? std::string(info->test_suite_name()) + "." + info->name() : "x") +
                     "-XXXXXX";
  if (!mkdtemp(base.data())) ADD_FAILURE() << "mkdtemp failed";
  return base;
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

RunResult run_cli(const std::string& args) { return run_shell(std::string(CATOPTRIC_BINARY) + " " + args); }


}  // namespace catoptric::test
