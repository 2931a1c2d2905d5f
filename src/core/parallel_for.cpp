#include "core/parallel_for.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <thread>

namespace catoptric {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : int(hw);
}

void parallel_for(size_t n, int threads, const std::function<void(size_t)>& body) {
  const int t = resolve_threads(threads);
  if (n == 0) return;
  if (t == 1 || n == 1) {  // no pool for serial runs: the same thread, in index order
    for (size_t i = 0; i < n; ++i) body(i);
    return;
  }
  // TBB's workers get 4 MiB stacks by default; the hand-written pools this replaced ran on
  // std::thread's 8 MiB, and the region code recurses, so keep that. And TBB caps its workers
  // at the core count less one (warning on stderr past it), while --threads N means N threads
  // even beyond the cores (as the pools gave); workers are still made only when asked for.
  static const tbb::global_control stack(tbb::global_control::thread_stack_size, 8u << 20);
  static const tbb::global_control workers(tbb::global_control::max_allowed_parallelism, 1025);
  tbb::task_arena arena(int(std::min<size_t>(size_t(t), n)));
  arena.execute([&] {
    // Grain 1 with the simple partitioner: every index is its own task, taken as threads free
    // up, so uneven bodies (a deep subtree, a busy band) balance.
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, n, 1),
        [&](const tbb::blocked_range<size_t>& r) {
          for (size_t i = r.begin(); i != r.end(); ++i) body(i);
        },
        tbb::simple_partitioner());
  });
}

}  // namespace catoptric
