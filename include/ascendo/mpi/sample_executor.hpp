#pragma once
/// \file
/// Samples evaluated on the processes of an MPI communicator, consumed on rank 0 in
/// increasing index order: the ordered sample executor of docs/dispersions-cluster.md.
///
/// A sample's outcome is a record of `record_length` doubles. `eval(i, record)` fills
/// the record of sample i on the rank that owns it, on one of `threads` threads of that
/// rank; `consume(i, record)` sees every record on rank 0, on the calling thread, for
/// i = 0, 1, ..., n_samples - 1 in that order. Whatever the number of ranks and threads,
/// rank 0 consumes the same records in the same order, so anything computed from them
/// (statistics, files) is byte for byte that of a plain loop over the samples, provided
/// that eval is a function of the index alone (a counter-based generator keyed by the
/// seed and the index, no shared state).
///
/// The work goes in rounds: in each, every rank evaluates one contiguous block of
/// `samples_per_rank` samples, the blocks are gathered to rank 0 (rank order is index
/// order) and consumed there before the next round starts. Memory is one block per rank,
/// and rank 0 holds one block of every rank: (ranks x samples_per_rank x record_length)
/// doubles, whatever n_samples is.
///
/// A failure is collective: when eval throws on any rank, or consume on rank 0, every
/// rank throws. The rank where it happened rethrows the exception itself; the others
/// throw ascendo::mpi::RemoteError with its message and the failing sample's index.
/// Rank 0 has consumed exactly the samples before the first failing one.
///
/// Worker threads never call MPI; the calling thread needs MPI_THREAD_FUNNELED (World,
/// world.hpp, asks for it).
///
/// Only ascendo::mpi, and what links it, sees <mpi.h>; world.hpp offers the same
/// executor on MPI_COMM_WORLD without it.

#include <mpi.h>

#include <cstddef>

#include "ascendo/mpi/sample_block.hpp"

namespace ascendo::mpi {

/// Every rank of `comm` calls this with the same n_samples, record_length and options
/// (checked: std::invalid_argument on every rank otherwise). `threads` (>= 1) may differ
/// between ranks. `consume` is called on rank 0 only; on the other ranks it may be empty.
void run_samples(MPI_Comm comm, std::size_t n_samples, std::size_t record_length, unsigned threads,
                 const EvalFn& eval, const ConsumeFn& consume, const RoundOptions& options = {});

}  // namespace ascendo::mpi
