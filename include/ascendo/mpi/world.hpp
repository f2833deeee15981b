#pragma once
/// \file
/// The MPI processes of a run (MPI_COMM_WORLD) behind a header without <mpi.h>, for
/// front ends that are built with and without MPI: initialisation and finalisation,
/// rank and size, and the ordered sample executor of sample_executor.hpp on them.

#include <cstddef>

#include "ascendo/mpi/sample_block.hpp"

namespace ascendo::mpi {

/// MPI for the lifetime of the object: the constructor initialises it (thread level
/// MPI_THREAD_FUNNELED: only the thread that made the World calls MPI) unless it is
/// initialised already, the destructor finalises it if the constructor initialised it.
/// A program started without mpirun is one rank of one. Move-free, copy-free: one per
/// program.
class World {
 public:
  /// Throws std::runtime_error if MPI cannot be initialised, or was initialised with a
  /// thread level below MPI_THREAD_FUNNELED.
  World(int& argc, char**& argv);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// This process's rank in MPI_COMM_WORLD, 0 .. size() - 1.
  int rank() const { return rank_; }
  /// The number of processes.
  int size() const { return size_; }

  /// Whether `ok` holds on every rank (every rank calls it): for a check that only some
  /// ranks make (rank 0 opening the output files), so that all ranks stop together
  /// instead of the others waiting in run_samples.
  bool all(bool ok) const;

  /// ascendo::mpi::run_samples on MPI_COMM_WORLD (every rank calls it).
  void run_samples(std::size_t n_samples, std::size_t record_length, unsigned threads, const EvalFn& eval,
                   const ConsumeFn& consume, const RoundOptions& options = {}) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool finalize_ = false;
};

}  // namespace ascendo::mpi
