#include "neurohex/experiment/parallel.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace neurohex::experiment {

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f,
                  const std::atomic<bool>* stop) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex m;
  std::exception_ptr error;
  const auto stopped = [&] { return failed.load() || (stop && stop->load()); };
  auto worker = [&] {
    for (std::size_t i = next++; i < n && !stopped(); i = next++) {
      try {
        f(i);
      } catch (...) {
        const std::lock_guard lock(m);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const std::size_t used = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads)));
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < used; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace neurohex::experiment
