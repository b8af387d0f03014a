#pragma once
// Runs body(i) for i in [0, count) on `threads` threads (the caller's included), handing out
// indices one at a time so that slow and fast evaluations balance. Each i runs exactly once; the
// order is unspecified, so results must go to slot i. The first exception thrown by body is
// rethrown on the caller's thread after all threads have stopped.

#include <cstddef>
#include <functional>

namespace wmr {

/// threads = 0 means std::thread::hardware_concurrency().
std::size_t resolveThreadCount(std::size_t threads);

void parallelFor(std::size_t count, std::size_t threads, const std::function<void(std::size_t)>& body);

}  // namespace wmr
