// Links the installed ascendo::mpi and runs the executor on one rank: the records of
// 100 samples (i, i^2) consumed in order add up to the closed-form sums.
#include <cstdio>

#include "ascendo/mpi/world.hpp"

int main(int argc, char** argv) {
  ascendo::mpi::World world(argc, argv);
  double sum = 0.0, squares = 0.0;
  std::size_t next = 0;
  bool in_order = true;
  world.run_samples(
      100, 2, 2,
      [](std::size_t i, double* r) {
        r[0] = static_cast<double>(i);
        r[1] = static_cast<double>(i * i);
      },
      [&](std::size_t i, const double* r) {
        in_order = in_order && i == next++;
        sum += r[0];
        squares += r[1];
      });
  // 0 + 1 + ... + 99 = 4950; 0^2 + ... + 99^2 = 99 * 100 * 199 / 6 = 328350.
  if (world.size() != 1 || !in_order || sum != 4950.0 || squares != 328350.0) {
    std::printf("consumer failed: %d ranks, in order %d, sums %g %g\n", world.size(), in_order, sum, squares);
    return 1;
  }
  std::printf("consumer ok\n");
  return 0;
}
