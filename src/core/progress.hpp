// A progress line on stderr for long jobs: at most one update a second, nothing for jobs that
// end within the first second, and nothing at all when quiet.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace catoptric {

class Progress {
 public:
  Progress(std::string label, double total, bool enabled);
  ~Progress();
  // Thread-safe. `done` is in the same unit as total.
  void update(double done);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  double total_;
  bool enabled_;
  bool printed_ = false;
  bool finished_ = false;
  Clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace catoptric
