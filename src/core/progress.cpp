#include "core/progress.hpp"

#include <cstdio>

namespace catoptric {

Progress::Progress(std::string label, double total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), start_(Clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double done) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  if (now - last_ < std::chrono::seconds(1)) return;
  last_ = now;
  const double secs = std::chrono::duration<double>(now - start_).count();
  const double frac = total_ > 0 ? done / total_ : 0;
  const double eta = frac > 0 ? secs * (1 - frac) / frac : 0;
  std::fprintf(stderr, "\r%s: %5.1f%%  %.1f s elapsed, ~%.0f s left   ", label_.c_str(), 100 * frac,
               secs, eta);
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (enabled_ && printed_) {
    const double secs = std::chrono::duration<double>(Clock::now() - start_).count();
    std::fprintf(stderr, "\r%s: 100.0%%  %.1f s                         \n", label_.c_str(), secs);
  }
}

}  // namespace catoptric
