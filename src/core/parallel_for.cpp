#include "core/parallel_for.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace catoptric {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  // Read once: glibc reads /sys/devices/system/cpu/online on every call, and every loop asks.
  static const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : int(hw);
}

namespace {

// TBB caps its workers at the core count less one unless told otherwise, and --threads N means
// N threads even beyond the cores (as the pools this replaced gave). The cap is raised to the
// widest loop asked for so far, never to more: with no cap, TBB's pool grows by a thread now
// and then when one loop's arena is made while the last one's workers are still leaving it
// (a streaming raster calls a loop per group of bands: 8 threads for 12 000 rows, 10 for
// 48 000), and each new thread brings its own stack and malloc arena. Lowering the cap does
// the opposite, so it only ever rises.
void allow_parallelism(int width) {
  static std::mutex mutex;
  static std::unique_ptr<tbb::global_control> cap;
  static int allowed = 0;
  const int wanted = std::max(width, resolve_threads(0));
  std::lock_guard<std::mutex> lock(mutex);
  if (wanted <= allowed) return;
  cap = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                              size_t(wanted));
  allowed = wanted;
}

// TBB's workers get 4 MiB stacks by default; the hand-written pools this replaced ran on
// std::thread's 8 MiB, and the region code recurses, so keep that.
void keep_worker_stacks() {
  static const tbb::global_control stack(tbb::global_control::thread_stack_size, 8u << 20);
}

}  // namespace

void parallel_for(size_t n, int threads, const std::function<void(size_t)>& body) {
  const int t = resolve_threads(threads);
  if (n == 0) return;
  if (t == 1 || n == 1) {  // no pool for serial runs: the same thread, in index order
    for (size_t i = 0; i < n; ++i) body(i);
    return;
  }
  keep_worker_stacks();
  const int width = int(std::min<size_t>(size_t(t), n));
  allow_parallelism(width);
  tbb::task_arena arena(width);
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

void parallel_for_largest_first(size_t n, int threads, const std::function<double(size_t)>& cost,
                                const std::function<void(size_t)>& body) {
  if (resolve_threads(threads) == 1 || n < 2) {
    parallel_for(n, threads, body);
    return;
  }
  std::vector<double> w(n);
  for (size_t i = 0; i < n; ++i) w[i] = cost(i);
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return w[a] > w[b]; });
  // One puller per thread, each taking the next index in that order as it comes free (TBB's
  // range splitting would start the second thread half way down the list instead). After an
  // exception the others stop taking indices, and parallel_for rethrows it.
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  parallel_for(std::min<size_t>(size_t(resolve_threads(threads)), n), threads, [&](size_t) {
    for (size_t k; !failed.load(std::memory_order_relaxed) && (k = next.fetch_add(1)) < n;) {
      try {
        body(order[k]);
      } catch (...) {
        failed = true;
        throw;
      }
    }
  });
}

void ordered_pipeline(size_t n, int threads, size_t in_flight,
                      const std::function<void(size_t, size_t)>& fetch,
                      const std::function<void(size_t, size_t)>& work,
                      const std::function<void(size_t, size_t)>& deliver) {
  if (n == 0) return;
  in_flight = std::max<size_t>(in_flight, 1);
  const int t = resolve_threads(threads);
  if (t == 1 || n == 1 || in_flight == 1) {  // serial: each item through all three stages
    for (size_t i = 0; i < n; ++i) {
      const size_t slot = i % in_flight;
      fetch(i, slot), work(i, slot), deliver(i, slot);
    }
    return;
  }
  keep_worker_stacks();
  allow_parallelism(t);
  tbb::task_arena arena(t);
  arena.execute([&] {
    size_t next = 0;
    tbb::parallel_pipeline(
        in_flight,
        tbb::make_filter<void, size_t>(tbb::filter_mode::serial_in_order,
                                       [&](tbb::flow_control& fc) -> size_t {
                                         if (next == n) {
                                           fc.stop();
                                           return 0;
                                         }
                                         const size_t i = next++;
                                         fetch(i, i % in_flight);
                                         return i;
                                       }) &
            tbb::make_filter<size_t, size_t>(tbb::filter_mode::parallel,
                                             [&](size_t i) {
                                               work(i, i % in_flight);
                                               return i;
                                             }) &
            tbb::make_filter<size_t, void>(tbb::filter_mode::serial_in_order,
                                           [&](size_t i) { deliver(i, i % in_flight); }));
  });
}

}  // namespace catoptric
