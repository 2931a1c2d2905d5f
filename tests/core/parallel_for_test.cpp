// parallel_for and ordered_pipeline (src/core/parallel_for.hpp): every index once, exceptions
// reach the caller (also through the pools built on it), several threads really run, nesting
// works, order and slots hold in the pipeline, and many short loops do not grow the thread pool.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/parallel_for.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/memory_forest_source.hpp"
#include "raster/band_loop.hpp"
#include "raster/band_render.hpp"
#include "raster/pixel_render.hpp"

namespace catoptric {
namespace {

TEST(ParallelFor, RunsEveryIndexExactlyOnce) {
  for (int threads : {0, 1, 2, 7})
    for (size_t n : {size_t(0), size_t(1), size_t(2), size_t(1000)}) {
      std::vector<std::atomic<int>> hits(n);
      parallel_for(n, threads, [&](size_t i) { hits[i].fetch_add(1); });
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << "n " << n << " index " << i;
    }
}

TEST(ParallelFor, LargestFirstRunsEveryIndexOnceInDecreasingCost) {
  for (int threads : {1, 2, 7})
    for (size_t n : {size_t(0), size_t(1), size_t(2), size_t(9), size_t(1000)}) {
      std::vector<std::atomic<int>> hits(n);
      std::vector<std::pair<std::thread::id, size_t>> started;  // (thread, index), as bodies start
      std::mutex m;
      // Costs out of index order: index i costs (i * 7) mod n, so the largest is not the last.
      const auto cost = [n](size_t i) { return double((i * 7) % std::max<size_t>(n, 1)); };
      parallel_for_largest_first(n, threads, cost, [&](size_t i) {
        {
          std::lock_guard<std::mutex> lock(m);
          started.emplace_back(std::this_thread::get_id(), i);
        }
        hits[i].fetch_add(1);
      });
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << "n " << n << " index " << i;
      if (threads == 1 || n < 2) continue;
      // Each thread takes the indices in decreasing cost (ties by index), and the p-th body to
      // start is among the p + threads most costly: when it was taken, every more costly one
      // had been taken, and all but threads - 1 of those had started.
      std::vector<size_t> by_cost(n), rank(n);
      for (size_t i = 0; i < n; ++i) by_cost[i] = i;
      std::stable_sort(by_cost.begin(), by_cost.end(), [&](size_t a, size_t b) { return cost(a) > cost(b); });
      for (size_t r = 0; r < n; ++r) rank[by_cost[r]] = r;
      for (size_t p = 0; p < started.size(); ++p)
        EXPECT_LT(rank[started[p].second], p + size_t(threads)) << "n " << n << ", " << threads << " threads, start " << p;
      for (size_t a = 0; a < started.size(); ++a)
        for (size_t b = a + 1; b < started.size() && b < a + 64; ++b)
          if (started[a].first == started[b].first) {
            EXPECT_LT(rank[started[a].second], rank[started[b].second]) << "n " << n << ", " << threads << " threads";
          }
    }
}

TEST(ParallelFor, LargestFirstPassesAnExceptionOn) {
  EXPECT_THROW(parallel_for_largest_first(
                   100, 2, [](size_t i) { return double(i); },
                   [](size_t i) {
                     if (i == 50) throw InputError("index 50 is bad");
                   }),
               InputError);
}

TEST(ParallelFor, AWorkerExceptionReachesTheCallerWithItsTypeAndMessage) {
  for (int threads : {1, 2, 4}) {
    std::atomic<int> ran{0};
    try {
      parallel_for(500, threads, [&](size_t i) {
        ran.fetch_add(1);
        if (i == 137) throw InputError("index 137 is bad");
      });
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "index 137 is bad");
    }
    EXPECT_GE(ran.load(), 1);
  }
}

TEST(ParallelFor, TwoThreadsRunAtOnce) {
  // Index 0 and 1 each wait for the other to start: only two concurrent threads get both
  // through. The wait is bounded so that a serial implementation fails instead of hanging.
  std::atomic<int> started{0};
  std::atomic<bool> both{true};
  parallel_for(2, 2, [&](size_t) {
    started.fetch_add(1);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (started.load() < 2)
      if (std::chrono::steady_clock::now() > until) {
        both = false;
        return;
      } else {
        std::this_thread::yield();
      }
  });
  EXPECT_TRUE(both.load());
}

TEST(ParallelFor, NestedCallsRunEveryPair) {
  std::vector<std::atomic<int>> hits(40 * 30);
  parallel_for(40, 2, [&](size_t i) {
    parallel_for(30, 2, [&](size_t j) { hits[i * 30 + j].fetch_add(1); });
  });
  for (auto& h : hits) EXPECT_EQ(h.load(), 1);
}

TEST(ParallelFor, AnExceptionInTheBandRasterisersSinkReachesTheCaller) {
  const forest::Forest f = fixtures::fixture_many(50);
  forest::MemoryForestSource src(f);
  raster::RasterJob job;
  job.width = 300, job.height = 2000;  // many bands, so the sink runs beside the rasterisers
  job.map = {2000 / 1.5, 150, 1000};
  job.background = f.background;
  job.threads = 2;
  int calls = 0;
  EXPECT_THROW(raster::render_bands(src, job,
                                    [&](int, int, const double*) {
                                      if (++calls == 3) throw std::runtime_error("disk full");
                                    }),
               std::runtime_error);
  EXPECT_EQ(calls, 3);  // nothing is written after the failure
}

TEST(ParallelFor, AnExceptionInABandRendererReachesTheCaller) {
  struct Discard : RowSink {
    void rows(int, int, const double*) override {}
  } sink;
  const BandRender render = [](int first_row, int rows, double* rgb) {
    if (first_row == 64) throw InputError("band at row 64");
    for (int k = 0; k < rows * 10 * 3; ++k) rgb[k] = 0;
  };
  EXPECT_THROW(render_in_bands(10, 200, 8, 2, false, "test", render, sink), InputError);
}

TEST(ParallelFor, AnExceptionInAColourFunctionReachesTheCaller) {
  const PixelGrid grid(40, 40, 1.0, 1.0);
  SampleOptions opt;
  opt.width = opt.height = 40;
  opt.threads = 2;
  Image img(40, 40);
  EXPECT_THROW(sample_image(
                   grid, opt,
                   [](double x, double y) -> Rgb {
                     if (x > 0.5 && y > 0.5) throw InputError("bad sample");
                     return Rgb(0.0);
                   },
                   img),
               InputError);
}

}  // namespace
}  // namespace catoptric

namespace catoptric {
namespace {

// Threads of this process, from /proc/self/status.
int process_threads() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "Threads:") {
      int n = 0;
      status >> n;
      return n;
    }
    status.ignore(1 << 20, '\n');
  }
  return -1;
}

// ordered_pipeline: fetch and deliver see the items in index order, one at a time; an item's
// slot is i % in_flight and no two items under way share one; every item passes every stage.
TEST(ParallelFor, OrderedPipelineKeepsOrderAndSlots) {
  for (int threads : {1, 2, 7})
    for (size_t in_flight : {size_t(1), size_t(2), size_t(5)})
      for (size_t n : {size_t(0), size_t(1), size_t(3), size_t(400)}) {
        std::vector<size_t> fetched, delivered;
        std::vector<std::atomic<int>> worked(n), slot_owner(in_flight);
        for (auto& o : slot_owner) o = -1;
        std::atomic<int> in_fetch{0}, in_deliver{0}, clashes{0};
        ordered_pipeline(
            n, threads, in_flight,
            [&](size_t i, size_t k) {
              if (in_fetch++ != 0) ++clashes;
              int free_slot = -1;
              if (k != i % in_flight || !slot_owner[k].compare_exchange_strong(free_slot, int(i)))
                ++clashes;
              fetched.push_back(i);
              --in_fetch;
            },
            [&](size_t i, size_t k) {
              if (slot_owner[k].load() != int(i)) ++clashes;
              worked[i]++;
              if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
            },
            [&](size_t i, size_t k) {
              if (in_deliver++ != 0) ++clashes;
              if (worked[i].load() != 1) ++clashes;
              delivered.push_back(i);
              slot_owner[k] = -1;
              --in_deliver;
            });
        EXPECT_EQ(clashes.load(), 0) << threads << " threads, " << in_flight << " in flight, n " << n;
        ASSERT_EQ(fetched.size(), n);
        ASSERT_EQ(delivered.size(), n);
        EXPECT_TRUE(std::is_sorted(fetched.begin(), fetched.end()) &&
                    std::adjacent_find(fetched.begin(), fetched.end()) == fetched.end());
        EXPECT_TRUE(delivered == fetched);
      }
}

TEST(ParallelFor, OrderedPipelinePassesAnExceptionOnAndDeliversNothingAfterIt) {
  for (int stage : {0, 1, 2}) {
    std::vector<size_t> delivered;
    auto maybe_throw = [&](int s, size_t i) {
      if (s == stage && i == 50) throw InputError("item 50");
    };
    EXPECT_THROW(ordered_pipeline(
                     200, 2, 4, [&](size_t i, size_t) { maybe_throw(0, i); },
                     [&](size_t i, size_t) { maybe_throw(1, i); },
                     [&](size_t i, size_t) {
                       maybe_throw(2, i);
                       delivered.push_back(i);
                     }),
                 InputError)
        << "stage " << stage;
    ASSERT_LE(delivered.size(), 50u) << "stage " << stage;
    for (size_t i = 0; i < delivered.size(); ++i) EXPECT_EQ(delivered[i], i);
  }
}

// A sink that splits its encoding gets, through render_bands and render_in_bands, the bytes a
// sink that does not split makes from the same rows.
TEST(ParallelFor, ASplittingSinkGetsTheBytesOfRows) {
  struct Bytes : RowSink {
    bool split = false;
    std::vector<unsigned char> out;
    int next_row = 0, order_errors = 0;
    void rows(int first, int count, const double* rgb) override {
      std::vector<unsigned char> b;
      encode(first, count, rgb, b);
      write_encoded(first, count, b);
    }
    bool splits() const override { return split; }
    void encode(int, int count, const double* rgb, std::vector<unsigned char>& b) const override {
      b.clear();
      for (size_t k = 0; k < size_t(count) * 300 * 3; ++k) b.push_back((unsigned char)(rgb[k] * 255 + 0.5));
    }
    void write_encoded(int first, int count, const std::vector<unsigned char>& b) override {
      if (first != next_row) ++order_errors;
      next_row = first + count;
      out.insert(out.end(), b.begin(), b.end());
    }
  };
  const forest::Forest f = fixtures::fixture_many(50);
  raster::RasterJob job;
  job.width = 300, job.height = 2000;
  job.map = {2000 / 1.5, 150, 1000};
  job.background = f.background;
  const BandRender bands = [](int first_row, int rows, double* rgb) {
    for (int k = 0; k < rows * 300 * 3; ++k) rgb[k] = ((first_row * 300 * 3 + k) % 97) / 96.0;
  };
  for (int threads : {1, 2, 5}) {
    job.threads = threads;
    Bytes plain, split;
    split.split = true;
    forest::MemoryForestSource a(f), b(f);
    raster::render_bands(a, job, plain);
    raster::render_bands(b, job, split);
    EXPECT_EQ(plain.out.size(), size_t(300) * 2000 * 3);
    EXPECT_TRUE(plain.out == split.out) << threads << " threads (render_bands)";
    EXPECT_EQ(plain.order_errors + split.order_errors, 0);
    Bytes plain2, split2;
    split2.split = true;
    render_in_bands(300, 2000, 7, threads, false, "test", bands, plain2);
    render_in_bands(300, 2000, 7, threads, false, "test", bands, split2);
    EXPECT_EQ(plain2.out.size(), size_t(300) * 2000 * 3);
    EXPECT_TRUE(plain2.out == split2.out) << threads << " threads (render_in_bands)";
    EXPECT_EQ(plain2.order_errors + split2.order_errors, 0);
  }
}

// A streaming raster calls a short loop per group of bands, thousands of times. TBB's pool
// must not grow with the number of calls (it did, by a thread now and then, when its worker
// cap was lifted to 1025: each call's arena could come before the last one's worker was back).
TEST(ParallelFor, ManyShortLoopsDoNotGrowThePool) {
  std::atomic<long> sum{0};
  for (int k = 0; k < 50; ++k) parallel_for(2, 2, [&](size_t i) { sum += long(i); });
  const int before = process_threads();
  ASSERT_GT(before, 0);
  for (int k = 0; k < 4000; ++k) parallel_for(2, 2, [&](size_t i) { sum += long(i); });
  EXPECT_EQ(sum.load(), 4050);
  EXPECT_LE(process_threads(), std::max(before, resolve_threads(0) + 1));
}

}  // namespace
}  // namespace catoptric
