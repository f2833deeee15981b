// The ordered sample executor (include/ascendo/mpi/sample_executor.hpp) on the ranks of
// mpirun, against a plain loop: every sample is a short Runge-Kutta flight of a
// projectile with quadratic drag whose launch speed and angle are a hash of the sample's
// index. Rank 0 writes each consumed record (hexadecimal floating point, exact) to OUT and
// prints the count, the FNV-1a of the records' bytes and how many samples each rank
// evaluated. Exit status 0; 1 when rank 0 sees a sample out of order; 3 when the run
// failed (the message on stderr, rank 0 having consumed the samples before the failure);
// 2 on every rank when rank 0 cannot write OUT.
//
//   mpi_sample_stream --mode mpi|loop --samples N --record R [--threads T] [--block B]
//                     --out FILE [--fail-eval K] [--fail-consume K]
#include <mpi.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "ascendo/core/fnv1a.hpp"
#include "ascendo/mpi/sample_executor.hpp"
#include "ascendo/mpi/world.hpp"

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a counter-based stream, x -> the k-th output.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
double unit(std::uint64_t i, std::uint64_t k) {  // in [0, 1)
  return static_cast<double>(splitmix64(i * 1000003ull + k) >> 11) * 0x1.0p-53;
}

// A projectile with drag acceleration k |v| v, g = 9.80665 m/s^2, from the ground to the
// ground with classical RK4 at 0.01 s, the landing interpolated linearly.
// Record: index, launch speed, angle (deg), range (m), time of flight (s), peak height (m),
// then hashed values.
void flight(std::size_t i, double* rec, std::size_t length) {
  const double speed = 50.0 + 150.0 * unit(i, 0);
  const double angle = (20.0 + 50.0 * unit(i, 1)) * M_PI / 180.0;
  const double k = 1e-4 * (1.0 + unit(i, 2));
  const auto f = [k](const double s[4], double d[4]) {
    const double v = std::hypot(s[2], s[3]);
    d[0] = s[2];
    d[1] = s[3];
    d[2] = -k * v * s[2];
    d[3] = -k * v * s[3] - 9.80665;
  };
  double s[4] = {0.0, 0.0, speed * std::cos(angle), speed * std::sin(angle)};
  double t = 0.0, peak = 0.0, h = 0.01;
  for (;;) {
    double k1[4], k2[4], k3[4], k4[4], y[4], next[4];
    f(s, k1);
    for (int j = 0; j < 4; ++j) y[j] = s[j] + 0.5 * h * k1[j];
    f(y, k2);
    for (int j = 0; j < 4; ++j) y[j] = s[j] + 0.5 * h * k2[j];
    f(y, k3);
    for (int j = 0; j < 4; ++j) y[j] = s[j] + h * k3[j];
    f(y, k4);
    for (int j = 0; j < 4; ++j) next[j] = s[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    if (next[1] < 0.0) {
      const double a = s[1] / (s[1] - next[1]);
      s[0] += a * (next[0] - s[0]);
      t += a * h;
      break;
    }
    std::memcpy(s, next, sizeof s);
    t += h;
    if (s[1] > peak) peak = s[1];
  }
  const double fields[] = {static_cast<double>(i), speed, angle * 180.0 / M_PI, s[0], t, peak};
  for (std::size_t j = 0; j < length; ++j) rec[j] = j < 6 ? fields[j] : unit(i, 100 + j);
}

struct Args {
  std::string mode, out;
  std::size_t samples = 0, record = 0, block = 0;
  unsigned threads = 1;
  long long fail_eval = -1, fail_consume = -1;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string key = argv[k], value = argv[k + 1];
    if (key == "--mode") a.mode = value;
    else if (key == "--out") a.out = value;
    else if (key == "--samples") a.samples = std::stoull(value);
    else if (key == "--record") a.record = std::stoull(value);
    else if (key == "--block") a.block = std::stoull(value);
    else if (key == "--threads") a.threads = static_cast<unsigned>(std::stoul(value));
    else if (key == "--fail-eval") a.fail_eval = std::stoll(value);
    else if (key == "--fail-consume") a.fail_consume = std::stoll(value);
    else throw std::invalid_argument("unknown option " + key);
  }
  if ((a.mode != "mpi" && a.mode != "loop") || a.out.empty() || a.record == 0) {
    throw std::invalid_argument("usage: --mode mpi|loop --samples N --record R --out FILE [...]");
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  ascendo::mpi::World world(argc, argv);
  Args a;
  try {
    a = parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mpi_sample_stream: %s\n", e.what());
    return 2;
  }
  std::FILE* out = world.rank() == 0 ? std::fopen(a.out.c_str(), "w") : nullptr;
  if (!world.all(world.rank() != 0 || out)) {  // every rank stops, none waits for rank 0
    std::fprintf(stderr, "rank %d: %s\n", world.rank(),
                 world.rank() == 0 ? ("cannot write " + a.out).c_str() : "rank 0 cannot write its output");
    return 2;
  }
  std::uint64_t hash = ascendo::kFnv1a64OffsetBasis;
  std::size_t consumed = 0;
  bool in_order = true;
  unsigned long long evaluated = 0;  // by this rank (eval runs on its threads)

  const auto eval = [&](std::size_t i, double* rec) {
    if (static_cast<long long>(i) == a.fail_eval) throw std::runtime_error("eval refuses sample " + std::to_string(i));
    flight(i, rec, a.record);
    __atomic_add_fetch(&evaluated, 1ull, __ATOMIC_RELAXED);
  };
  const auto consume = [&](std::size_t i, const double* rec) {
    if (static_cast<long long>(i) == a.fail_consume) {
      throw std::runtime_error("consume refuses sample " + std::to_string(i));
    }
    if (i != consumed) in_order = false;
    ++consumed;
    hash = ascendo::fnv1a64(std::string_view(reinterpret_cast<const char*>(rec), a.record * sizeof(double)), hash);
    std::fprintf(out, "%zu", i);
    for (std::size_t j = 0; j < a.record; ++j) std::fprintf(out, " %a", rec[j]);
    std::fputc('\n', out);
  };

  int status = 0;
  try {
    if (a.mode == "loop") {
      if (world.rank() == 0) {
        std::vector<double> rec(a.record);
        for (std::size_t i = 0; i < a.samples; ++i) {
          eval(i, rec.data());
          consume(i, rec.data());
        }
      }
    } else {
      ascendo::mpi::RoundOptions options;
      options.samples_per_rank = a.block;
      world.run_samples(a.samples, a.record, a.threads, eval, consume, options);
    }
  } catch (const ascendo::mpi::RemoteError& e) {
    std::fprintf(stderr, "rank %d: remote failure (sample %zu, rank %d): %s\n", world.rank(), e.sample(), e.rank(),
                 e.what());
    status = 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rank %d: failure: %s\n", world.rank(), e.what());
    status = 3;
  }
  std::vector<unsigned long long> counts(static_cast<std::size_t>(world.size()));
  MPI_Gather(&evaluated, 1, MPI_UNSIGNED_LONG_LONG, counts.data(), 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  if (world.rank() == 0) {
    std::fclose(out);
    std::printf("consumed %zu samples %s, %s\nevaluated per rank:", consumed, in_order ? "in order" : "OUT OF ORDER",
                ascendo::fnv1a64_text(hash).c_str());
    for (unsigned long long c : counts) std::printf(" %llu", c);
    std::printf("\n");
    if (!in_order) status = 1;
  }
  return status;
}
