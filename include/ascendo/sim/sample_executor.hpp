#pragma once
/// \file
/// Ordered evaluation of independent samples on threads.
///
/// A sample's outcome is a fixed-length record of doubles. `eval(i, record)` fills
/// the record of sample i (it may run on any thread, in any order, and must not
/// touch shared state); `consume(i, record)` receives the records one by one in
/// increasing index order on the calling thread. Whatever reduces the records
/// (statistics, a CSV file) therefore sees the same sequence for any number of
/// threads, and its result is byte-identical. The MPI executor of the optional
/// target ascendo::mpi keeps the same contract across processes.
///
/// Samples are evaluated in blocks of a few hundred per thread; memory is one
/// block of records, independent of n_samples.

#include <cstddef>
#include <functional>

namespace ascendo {

/// Evaluates samples 0 .. n_samples-1 with `threads` worker threads (0: the
/// hardware's count; 1: on the calling thread alone) and consumes them in index
/// order on the calling thread. An exception thrown by `eval` for sample i is
/// rethrown here after samples 0 .. i-1 have been consumed (the block in flight is
/// finished first, no later sample is consumed); one thrown by `consume` stops at once.
void run_samples_threaded(std::size_t n_samples, std::size_t record_length, unsigned threads,
                          const std::function<void(std::size_t, double*)>& eval,
                          const std::function<void(std::size_t, const double*)>& consume);

/// The signature shared by the executors, for code that runs either.
using SampleExecutor = std::function<void(std::size_t, std::size_t, const std::function<void(std::size_t, double*)>&,
                                          const std::function<void(std::size_t, const double*)>&)>;

}  // namespace ascendo
