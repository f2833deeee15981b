// Ordered block-parallel evaluation of samples (include/ascendo/sim/sample_executor.hpp).
#include "ascendo/sim/sample_executor.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace ascendo {

void run_samples_threaded(std::size_t n_samples, std::size_t record_length, unsigned threads,
                          const std::function<void(std::size_t, double*)>& eval,
                          const std::function<void(std::size_t, const double*)>& consume) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // Samples per thread and block: large enough that starting the threads of a block
  // costs nothing next to a flight (milliseconds each), small enough for the memory.
  constexpr std::size_t kPerThread = 256;
  const std::size_t block = std::min<std::size_t>(n_samples, kPerThread * threads);
  std::vector<double> records(block * record_length);
  for (std::size_t base = 0; base < n_samples; base += block) {
    const std::size_t count = std::min(block, n_samples - base);
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> errors(count);
    auto work = [&] {
      for (std::size_t j = next.fetch_add(1); j < count; j = next.fetch_add(1)) {
        try {
          eval(base + j, records.data() + j * record_length);
        } catch (...) {
          errors[j] = std::current_exception();
        }
      }
    };
    const unsigned workers = static_cast<unsigned>(std::min<std::size_t>(threads, count));
    if (workers <= 1) {
      work();
    } else {
      std::vector<std::thread> pool;
      pool.reserve(workers - 1);
      for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
      work();
      for (std::thread& t : pool) t.join();
    }
    for (std::size_t j = 0; j < count; ++j) {
      if (errors[j]) std::rethrow_exception(errors[j]);
      consume(base + j, records.data() + j * record_length);
    }
  }
}

}  // namespace ascendo
