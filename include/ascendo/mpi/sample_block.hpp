#pragma once
/// \file
/// The parts of the ordered sample executor (sample_executor.hpp) that do not need
/// <mpi.h>: the callback types, the failure raised on the other ranks, the round size,
/// and the evaluation of one block of samples on the threads of one process.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace ascendo::mpi {

/// Fills the record (record_length doubles) of one sample.
using EvalFn = std::function<void(std::size_t, double*)>;
/// Receives the record of one sample (rank 0 only, in index order).
using ConsumeFn = std::function<void(std::size_t, const double*)>;

/// Raised on the ranks where a failure did not happen: what() carries the original
/// message, the sample and the rank it came from.
class RemoteError : public std::runtime_error {
 public:
  RemoteError(const std::string& what, std::size_t sample, int rank)
      : std::runtime_error(what), sample_(sample), rank_(rank) {}
  /// The sample whose eval (or consume) failed.
  std::size_t sample() const noexcept { return sample_; }
  /// The rank where it failed.
  int rank() const noexcept { return rank_; }

 private:
  std::size_t sample_;
  int rank_;
};

/// How the samples are cut into rounds.
struct RoundOptions {
  /// Samples each rank evaluates per round; 0: chosen by samples_per_rank below. The
  /// same on every rank (it decides which rank owns which sample).
  std::size_t samples_per_rank = 0;
};

/// The samples per rank and round run_samples uses: options.samples_per_rank when set;
/// otherwise the fewest rounds in which no rank evaluates more than
/// cap = min(4096, 4 Mi / (ranks * record_length)) samples per round (rank 0 then
/// gathers at most 4 Mi doubles, 32 MiB), with the samples spread evenly over those
/// rounds. At least 1. It does not depend on the threads, which may differ between ranks.
std::size_t samples_per_rank(std::size_t n_samples, std::size_t record_length, int ranks,
                             const RoundOptions& options = {});

/// The records of samples [first, first + count) of `eval`, record k at
/// block + k * record_length, on `threads` (>= 1) threads of the calling process (dynamic
/// assignment; the calling thread is one of them). When eval throws, no thread starts
/// another sample; once all have stopped, the exception of the lowest-index sample that
/// threw is rethrown (every sample below it has been evaluated). `failed`, when not null,
/// is set to that index, or to first + count when none threw.
void evaluate_block(std::size_t first, std::size_t count, std::size_t record_length, unsigned threads,
                    const EvalFn& eval, double* block, std::size_t* failed = nullptr);

}  // namespace ascendo::mpi
