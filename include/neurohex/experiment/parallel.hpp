#pragma once
/// @file parallel.hpp
/// The one helper for independent work on several threads (each task builds its own MuJoCo
/// World, so tasks share nothing but their output slots).
///
/// @code
///   std::vector<double> out(n);
///   experiment::parallel_for(n, threads, [&](std::size_t i) { out[i] = run(i); });
/// @endcode
#include <atomic>
#include <cstddef>
#include <functional>

namespace neurohex::experiment {

/// Calls f(0 … n−1) on min(n, threads) threads, indices handed out in order. Once a task throws
/// or `*stop` becomes true, no new index is started; the tasks running finish. The first
/// exception is rethrown after every thread has joined.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f,
                  const std::atomic<bool>* stop = nullptr);

}  // namespace neurohex::experiment
