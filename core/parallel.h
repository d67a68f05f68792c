#pragma once
// parallel_for over [0, n) on oneTBB's persistent worker threads (libtbb-dev): no thread is started
// per call, the work is balanced by stealing, and an exception thrown by the body cancels the
// remaining iterations and is rethrown in the caller (the first one thrown wins).
#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace vitrail {

/// Calls fn(begin, end) for disjoint ranges that together cover [0, n), spread over up to `threads`
/// threads (0 = all of TBB's, which is the machine's hardware threads): for bodies that set up
/// per-range state once (scratch buffers, ray packets) and reuse it for every index of the range.
/// An exception thrown by fn propagates to the caller; the ranges not yet started are not run.
template <class F>
void parallel_for_ranges(std::size_t n, F&& fn, unsigned threads = 0) {
  if (n == 0) return;
  if (threads == 1 || n == 1) {
    fn(std::size_t{0}, n);
    return;
  }
  const auto body = [&](const tbb::blocked_range<std::size_t>& r) { fn(r.begin(), r.end()); };
  if (threads == 0) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), body);
  } else {
    tbb::task_arena arena(static_cast<int>(threads));
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), body); });
  }
}

/// Calls fn(i) for every i in [0, n), spread over up to `threads` threads (0 = all of TBB's). fn must
/// be safe to call concurrently for different i. An exception thrown by fn propagates to the caller;
/// the iterations not yet started are not run.
template <class F>
void parallel_for(std::size_t n, F&& fn, unsigned threads = 0) {
  parallel_for_ranges(
      n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i != end; ++i) fn(i);
      },
      threads);
}

}  // namespace vitrail
