// MPI_COMM_WORLD for the lifetime of an object (include/ascendo/mpi/world.hpp).
#include "ascendo/mpi/world.hpp"

#include <mpi.h>

#include <stdexcept>
#include <string>

#include "ascendo/mpi/sample_executor.hpp"

namespace ascendo::mpi {

World::World(int& argc, char**& argv) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  int provided = MPI_THREAD_SINGLE;
  if (initialised) {
    MPI_Query_thread(&provided);
  } else {
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
      throw std::runtime_error("MPI could not be initialised");
    }
    finalize_ = true;
  }
  if (provided < MPI_THREAD_FUNNELED) {
    if (finalize_) MPI_Finalize();
    throw std::runtime_error("MPI gives thread level " + std::to_string(provided) +
                             ", below MPI_THREAD_FUNNELED (" + std::to_string(MPI_THREAD_FUNNELED) +
                             "): threads within a rank need it");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

World::~World() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (finalize_ && !finalised) MPI_Finalize();
}

bool World::all(bool ok) const {
  int mine = ok ? 1 : 0, every = 0;
  MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  return every != 0;
}

void World::run_samples(std::size_t n_samples, std::size_t record_length, unsigned threads, const EvalFn& eval,
                        const ConsumeFn& consume, const RoundOptions& options) const {
  ascendo::mpi::run_samples(MPI_COMM_WORLD, n_samples, record_length, threads, eval, consume, options);
}

}  // namespace ascendo::mpi
