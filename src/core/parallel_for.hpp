// The one way the engine runs work on several threads: body(0) .. body(n - 1), each index once,
// on up to `threads` threads (0: all hardware threads), indices handed out one at a time as
// threads come free. Built on oneTBB (Debian's libtbb-dev): its work-stealing pool is created
// once and reused, nested calls share it instead of multiplying threads, and an exception
// thrown by a body cancels the indices not yet started and is rethrown here, in the caller.
// Results do not depend on the thread count as long as each body writes only its own slot.
#pragma once

#include <cstddef>
#include <functional>

namespace catoptric {

void parallel_for(size_t n, int threads, const std::function<void(size_t)>& body);

// The same, with the indices handed out by decreasing `cost(i)` (a guess at body(i)'s work;
// ties in index order): the slowest bodies start first instead of possibly last, so a loop
// with a few large bodies does not end waiting for one. Each body still writes only its own
// slot, so results are those of parallel_for.
void parallel_for_largest_first(size_t n, int threads, const std::function<double(size_t)>& cost,
                                const std::function<void(size_t)>& body);

// A pipeline over items 0 .. n - 1 with at most `in_flight` items under way at once:
// fetch(i, slot) runs one item at a time in index order, work(i, slot) on up to `threads`
// threads at once, deliver(i, slot) one item at a time in index order. `slot`, in
// [0, in_flight), names the buffers item i owns from its fetch until its delivery ends (items
// leave in order, so the items under way are consecutive and i % in_flight is free). A
// streaming raster reads its source, rasterises bands and writes rows this way, its memory
// bounded by in_flight bands. An exception from any stage stops the pipeline and is rethrown.
void ordered_pipeline(size_t n, int threads, size_t in_flight,
                      const std::function<void(size_t, size_t)>& fetch,
                      const std::function<void(size_t, size_t)>& work,
                      const std::function<void(size_t, size_t)>& deliver);

// `requested` threads, or all hardware threads for 0 (at least 1).
int resolve_threads(int requested);

}  // namespace catoptric
