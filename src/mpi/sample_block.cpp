// One block of samples on the threads of one process (include/ascendo/mpi/sample_block.hpp).
#include "ascendo/mpi/sample_block.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace ascendo::mpi {

std::size_t samples_per_rank(std::size_t n_samples, std::size_t record_length, int ranks,
                             const RoundOptions& options) {
  if (ranks < 1) throw std::invalid_argument("ascendo::mpi::samples_per_rank: ranks must be at least 1");
  if (options.samples_per_rank > 0) return options.samples_per_rank;
  constexpr std::size_t kRoundDoubles = std::size_t{4} << 20;
  constexpr std::size_t kMaxPerRank = 4096;
  const std::size_t r = static_cast<std::size_t>(ranks);
  const std::size_t cap = std::max<std::size_t>(
      1, std::min(kMaxPerRank, kRoundDoubles / (r * std::max<std::size_t>(record_length, 1))));
  // The fewest rounds of at most `cap` samples per rank, then the samples spread evenly
  // over them, so that the last round is not a short one on the first ranks only.
  const std::size_t rounds = std::max<std::size_t>(1, (n_samples + r * cap - 1) / (r * cap));
  return std::max<std::size_t>(1, (n_samples + r * rounds - 1) / (r * rounds));
}

void evaluate_block(std::size_t first, std::size_t count, std::size_t record_length, unsigned threads,
                    const EvalFn& eval, double* block, std::size_t* failed) {
  if (threads == 0) throw std::invalid_argument("ascendo::mpi::evaluate_block: threads must be at least 1");
  if (!eval) throw std::invalid_argument("ascendo::mpi::evaluate_block: no eval function");
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex error_mutex;
  std::size_t first_failure = count;  // block-relative
  std::exception_ptr error;
  // Indices are handed out in increasing order, and a thread finishes the sample it
  // holds before it looks at `stop`: when sample k fails, every sample below k has
  // been (or is being) evaluated, so the lowest failure recorded is the lowest there is.
  const auto work = [&] {
    while (!stop.load(std::memory_order_acquire)) {
      const std::size_t k = next.fetch_add(1, std::memory_order_relaxed);
      if (k >= count) return;
      try {
        eval(first + k, block + k * record_length);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (k < first_failure) {
          first_failure = k;
          error = std::current_exception();
        }
        stop.store(true, std::memory_order_release);
      }
    }
  };
  const std::size_t n_threads = std::min<std::size_t>(threads, std::max<std::size_t>(count, 1));
  std::vector<std::thread> pool;
  pool.reserve(n_threads - 1);
  for (std::size_t t = 1; t < n_threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones running (and this one) do the work
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  if (failed) *failed = first + first_failure;
  if (error) std::rethrow_exception(error);
}

}  // namespace ascendo::mpi
