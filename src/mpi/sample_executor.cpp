// Samples over the ranks of an MPI communicator, consumed on rank 0 in index order
// (include/ascendo/mpi/sample_executor.hpp).
#include "ascendo/mpi/sample_executor.hpp"

#include <algorithm>
#include <climits>
#include <exception>
#include <string>
#include <vector>

namespace ascendo::mpi {
namespace {

using u64 = unsigned long long;

// What ended a round, as rank 0 broadcasts it to every rank.
enum Status : u64 { kDone = 0, kEvalFailed = 1, kConsumeFailed = 2 };

std::string message_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

// The same text on every rank: `root`'s, up to its first 64 KiB.
std::string broadcast_text(MPI_Comm comm, int root, int rank, const std::string& text) {
  constexpr std::size_t kMaxText = 65536;
  int length = rank == root ? static_cast<int>(std::min(text.size(), kMaxText)) : 0;
  MPI_Bcast(&length, 1, MPI_INT, root, comm);
  std::string out = rank == root ? text.substr(0, static_cast<std::size_t>(length))
                                 : std::string(static_cast<std::size_t>(length), '\0');
  if (length > 0) MPI_Bcast(out.data(), length, MPI_CHAR, root, comm);
  return out;
}

// Every rank's arguments that must agree, checked in one reduction: the maximum of
// each value and of its complement (whose complement is the minimum).
void check_agreement(MPI_Comm comm, int rank, std::size_t n_samples, std::size_t record_length,
                     std::size_t per_rank_option, bool valid_here) {
  const u64 v[] = {n_samples, record_length, per_rank_option, valid_here ? 0ull : 1ull};
  constexpr int kN = 4;
  u64 send[2 * kN], recv[2 * kN];
  for (int k = 0; k < kN; ++k) {
    send[k] = v[k];
    send[kN + k] = ~v[k];
  }
  MPI_Allreduce(send, recv, 2 * kN, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm);
  if (recv[3] != 0) {
    throw std::invalid_argument(
        "ascendo::mpi::run_samples: every rank needs an eval function and threads >= 1, rank 0 a consume "
        "function (rank " + std::to_string(rank) + (valid_here ? " has them)" : " has not)"));
  }
  static const char* const names[] = {"n_samples", "record_length", "samples_per_rank"};
  for (int k = 0; k < 3; ++k) {
    if (recv[k] != ~recv[kN + k]) {
      throw std::invalid_argument(std::string("ascendo::mpi::run_samples: ") + names[k] +
                                  " differs between ranks (from " + std::to_string(~recv[kN + k]) + " to " +
                                  std::to_string(recv[k]) + ")");
    }
  }
}

}  // namespace

void run_samples(MPI_Comm comm, std::size_t n_samples, std::size_t record_length, unsigned threads,
                 const EvalFn& eval, const ConsumeFn& consume, const RoundOptions& options) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  check_agreement(comm, rank, n_samples, record_length, options.samples_per_rank,
                  eval && threads >= 1 && (rank != 0 || consume));
  if (n_samples == 0) return;

  const std::size_t block = samples_per_rank(n_samples, record_length, ranks, options);
  const std::size_t block_doubles = block * record_length;
  const std::size_t round_samples = block * static_cast<std::size_t>(ranks);
  if (record_length > 0 && (block_doubles / record_length != block || block_doubles > INT_MAX / static_cast<std::size_t>(ranks))) {
    // The same on every rank: all inputs agree.
    throw std::invalid_argument("ascendo::mpi::run_samples: a round of " + std::to_string(round_samples) +
                                " records of " + std::to_string(record_length) +
                                " doubles is more than one MPI gather carries; set a smaller samples_per_rank");
  }
  // Rank 0 evaluates its block in place, at the start of the gathered round.
  std::vector<double> gathered(rank == 0 ? round_samples * record_length : 0);
  std::vector<double> own(rank == 0 ? 0 : block_doubles);
  std::vector<int> counts(rank == 0 ? ranks : 0), displacements(rank == 0 ? ranks : 0);
  std::vector<u64> failures(rank == 0 ? ranks : 0);

  for (std::size_t start = 0; start < n_samples; start += round_samples) {
    const auto samples_of = [&](int r) {
      const std::size_t first = start + static_cast<std::size_t>(r) * block;
      return first >= n_samples ? std::size_t{0} : std::min(block, n_samples - first);
    };
    const std::size_t first = start + static_cast<std::size_t>(rank) * block;
    const std::size_t mine = samples_of(rank);
    double* records = rank == 0 ? gathered.data() : own.data();

    std::exception_ptr error;
    std::size_t failed = first + mine;
    if (mine > 0) {
      try {
        evaluate_block(first, mine, record_length, threads, eval, records, &failed);
      } catch (...) {
        error = std::current_exception();
      }
    }
    const u64 failed_here = error ? failed : n_samples;
    MPI_Gather(&failed_here, 1, MPI_UNSIGNED_LONG_LONG, failures.data(), 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
    if (rank == 0) {
      for (int r = 0; r < ranks; ++r) {
        counts[r] = static_cast<int>(samples_of(r) * record_length);
        displacements[r] = static_cast<int>(static_cast<std::size_t>(r) * block_doubles);
      }
      MPI_Gatherv(MPI_IN_PLACE, 0, MPI_DOUBLE, gathered.data(), counts.data(), displacements.data(), MPI_DOUBLE, 0,
                  comm);
    } else {
      MPI_Gatherv(records, static_cast<int>(mine * record_length), MPI_DOUBLE, nullptr, nullptr, nullptr, MPI_DOUBLE,
                  0, comm);
    }

    // Rank 0: consume in index order up to the first failure; then tell every rank how
    // the round ended.
    u64 status[3] = {kDone, 0, 0};  // what, sample, rank
    if (rank == 0) {
      const std::size_t round_end = std::min(n_samples, start + round_samples);
      std::size_t stop = round_end;
      for (int r = 0; r < ranks; ++r) {
        if (failures[r] < stop) {
          stop = failures[r];
          status[0] = kEvalFailed;
          status[1] = failures[r];
          status[2] = static_cast<u64>(r);
        }
      }
      for (std::size_t i = start; i < stop; ++i) {
        try {
          consume(i, gathered.data() + (i - start) * record_length);
        } catch (...) {
          error = std::current_exception();
          status[0] = kConsumeFailed;
          status[1] = i;
          status[2] = 0;
          break;
        }
      }
    }
    MPI_Bcast(status, 3, MPI_UNSIGNED_LONG_LONG, 0, comm);
    if (status[0] == kDone) continue;

    const int owner = static_cast<int>(status[2]);
    const std::string what = broadcast_text(comm, owner, rank, rank == owner ? message_of(error) : std::string());
    if (rank == owner) std::rethrow_exception(error);
    throw RemoteError(std::string(status[0] == kEvalFailed ? "sample " : "consuming sample ") +
                          std::to_string(status[1]) + " on rank " + std::to_string(owner) + ": " + what,
                      static_cast<std::size_t>(status[1]), owner);
  }
}

}  // namespace ascendo::mpi
