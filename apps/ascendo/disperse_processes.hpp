#pragma once
// Support of `ascendo disperse`: output files that appear only when complete, and the
// processes of a run (one, or the MPI world when started by an MPI launcher).
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <system_error>

#include "ascendo/core/error.hpp"
#include "ascendo/sim/sample_executor.hpp"
#if ASCENDO_WITH_MPI
#include <cstdlib>

#include "ascendo/mpi/world.hpp"
#endif

namespace ascendo::cli {

namespace fs = std::filesystem;

// A file written under a temporary name beside its final one and renamed at the
// end: an interrupted or failed run leaves no half-written file under that name.
class PendingFile {
 public:
  explicit PendingFile(const fs::path& final_path) : final_(final_path), temp_(final_path) {
    temp_ += ".partial";
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw InputError(final_.string(), "", "cannot write the file");
  }
  ~PendingFile() {
    if (!done_) {
      out_.close();
      std::error_code ec;
      fs::remove(temp_, ec);
    }
  }
  std::ofstream& stream() { return out_; }
  void commit() {
    out_.close();
    if (!out_) throw InputError(final_.string(), "", "writing the file failed");
    std::error_code ec;
    fs::rename(temp_, final_, ec);
    if (ec) throw InputError(final_.string(), "", "cannot move the file into place: " + ec.message());
    done_ = true;
  }

 private:
  fs::path final_, temp_;
  std::ofstream out_;
  bool done_ = false;
};

#if ASCENDO_WITH_MPI
// Started by an MPI launcher (mpirun/mpiexec of OpenMPI, MPICH's PMI, Slurm's PMIx):
// only then does `disperse` start MPI, so a plain run pays no MPI start-up.
inline bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}
#endif

// The processes of the run: one without MPI, the MPI world under a launcher. Rank 0
// writes and prints; the other ranks only fly their samples.
struct Processes {
#if ASCENDO_WITH_MPI
  std::unique_ptr<mpi::World> world;
  Processes() {
    if (launched_by_mpi()) {
      int argc = 0;
      char** argv = nullptr;
      world = std::make_unique<mpi::World>(argc, argv);
    }
  }
  bool root() const { return !world || world->rank() == 0; }
  // A check made on rank 0 alone (the output directory) holds on every rank, so all
  // stop together instead of the others waiting for rank 0's samples.
  bool all(bool ok) const { return world ? world->all(ok) : ok; }
  SampleExecutor executor(unsigned threads) const {
    if (!world) return {};
    const mpi::World* w = world.get();
    return [w, threads](std::size_t n, std::size_t len, const std::function<void(std::size_t, double*)>& eval,
                        const std::function<void(std::size_t, const double*)>& consume) {
      w->run_samples(n, len, threads, eval, consume);
    };
  }
#else
  bool root() const { return true; }
  bool all(bool ok) const { return ok; }
  SampleExecutor executor(unsigned) const { return {}; }
#endif
};

}  // namespace ascendo::cli
