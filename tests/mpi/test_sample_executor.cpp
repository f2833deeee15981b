// The ordered sample executor in one process (include/ascendo/mpi/sample_executor.hpp,
// sample_block.hpp, world.hpp): on MPI_COMM_WORLD of one rank, records reach consume in
// index order and equal a plain loop's for any threads and round size; failures stop the
// run at the first failing sample; arguments are checked. Several ranks:
// tests/mpi/run_mpi_stream.cmake.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ascendo/mpi/sample_executor.hpp"
#include "ascendo/mpi/world.hpp"

namespace {

using ascendo::mpi::RoundOptions;

const ascendo::mpi::World& world() {
  static int argc = 0;
  static char** argv = nullptr;
  static const ascendo::mpi::World w(argc, argv);
  return w;
}

// A record that is a function of the index alone, different in every field.
void record_of(std::size_t i, double* r, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) r[k] = std::sin(1.0 + 0.37 * static_cast<double>(i) + 1.9 * static_cast<double>(k));
}

std::vector<double> loop(std::size_t n, std::size_t len) {
  std::vector<double> out(n * len);
  for (std::size_t i = 0; i < n; ++i) record_of(i, out.data() + i * len, len);
  return out;
}

TEST(MpiWorld, OneProcessIsRankZeroOfOne) {
  EXPECT_EQ(world().rank(), 0);
  EXPECT_EQ(world().size(), 1);
  int provided = 0;
  MPI_Query_thread(&provided);
  EXPECT_GE(provided, MPI_THREAD_FUNNELED);
  EXPECT_TRUE(world().all(true));
  EXPECT_FALSE(world().all(false));
}

TEST(MpiSampleExecutor, ConsumesEveryRecordInOrderAsALoop) {
  world();
  const std::size_t n = 103, len = 7;
  const std::vector<double> expected = loop(n, len);
  for (unsigned threads : {1u, 2u, 5u}) {
    for (std::size_t block : {0u, 1u, 10u, 103u, 500u}) {
      std::vector<double> got;
      std::vector<std::size_t> order;
      std::atomic<int> concurrent{0}, most{0};
      RoundOptions o;
      o.samples_per_rank = block;
      ascendo::mpi::run_samples(
          MPI_COMM_WORLD, n, len, threads,
          [&](std::size_t i, double* r) {
            const int c = ++concurrent;
            int m = most.load();
            while (c > m && !most.compare_exchange_weak(m, c)) {
            }
            record_of(i, r, len);
            --concurrent;
          },
          [&](std::size_t i, const double* r) {
            order.push_back(i);
            got.insert(got.end(), r, r + len);
          },
          o);
      ASSERT_EQ(order.size(), n);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(order[i], i);
      EXPECT_EQ(got, expected) << threads << " threads, block " << block;  // bit for bit
      EXPECT_LE(most.load(), static_cast<int>(threads));
    }
  }
}

TEST(MpiSampleExecutor, ZeroSamplesAndEmptyRecords) {
  world();
  int calls = 0;
  ascendo::mpi::run_samples(MPI_COMM_WORLD, 0, 4, 2, [&](std::size_t, double*) { ++calls; },
                            [&](std::size_t, const double*) { ++calls; });
  EXPECT_EQ(calls, 0);
  std::vector<std::size_t> seen;
  ascendo::mpi::run_samples(MPI_COMM_WORLD, 5, 0, 2, [](std::size_t, double*) {},
                            [&](std::size_t i, const double*) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(MpiSampleExecutor, EvalFailureStopsAtTheFirstFailingSample) {
  world();
  for (unsigned threads : {1u, 3u}) {
    std::vector<std::size_t> consumed;
    RoundOptions o;
    o.samples_per_rank = 8;
    try {
      ascendo::mpi::run_samples(
          MPI_COMM_WORLD, 40, 2, threads,
          [](std::size_t i, double* r) {
            if (i == 19 || i == 23) throw std::domain_error("bad sample " + std::to_string(i));
            record_of(i, r, 2);
          },
          [&](std::size_t i, const double*) { consumed.push_back(i); }, o);
      FAIL() << "no exception";
    } catch (const std::domain_error& e) {  // the original exception, on the rank where it happened
      EXPECT_STREQ(e.what(), "bad sample 19");
    }
    ASSERT_EQ(consumed.size(), 19u);
    for (std::size_t i = 0; i < 19; ++i) EXPECT_EQ(consumed[i], i);
  }
}

TEST(MpiSampleExecutor, ConsumeFailureStopsTheRun) {
  world();
  std::size_t last = 0;
  EXPECT_THROW(ascendo::mpi::run_samples(
                   MPI_COMM_WORLD, 30, 1, 2, [](std::size_t i, double* r) { record_of(i, r, 1); },
                   [&](std::size_t i, const double*) {
                     if (i == 11) throw std::length_error("full");
                     last = i;
                   },
                   RoundOptions{4}),
               std::length_error);
  EXPECT_EQ(last, 10u);
}

TEST(MpiSampleExecutor, RefusesMissingFunctionsAndZeroThreads) {
  world();
  const auto eval = [](std::size_t i, double* r) { record_of(i, r, 1); };
  const auto consume = [](std::size_t, const double*) {};
  EXPECT_THROW(ascendo::mpi::run_samples(MPI_COMM_WORLD, 3, 1, 0, eval, consume), std::invalid_argument);
  EXPECT_THROW(ascendo::mpi::run_samples(MPI_COMM_WORLD, 3, 1, 1, nullptr, consume), std::invalid_argument);
  EXPECT_THROW(ascendo::mpi::run_samples(MPI_COMM_WORLD, 3, 1, 1, eval, nullptr), std::invalid_argument);
  // A round too large for one gather (int counts).
  EXPECT_THROW(ascendo::mpi::run_samples(MPI_COMM_WORLD, 3, 1u << 20, 1, eval, consume, RoundOptions{1u << 12}),
               std::invalid_argument);
}

TEST(MpiSampleBlock, RoundSizeBoundsMemory) {
  using ascendo::mpi::samples_per_rank;
  EXPECT_EQ(samples_per_rank(8000, 20, 2), 4000u);   // one round of 4096 per rank at most
  EXPECT_EQ(samples_per_rank(10000, 20, 2), 2500u);  // two rounds, evenly
  EXPECT_EQ(samples_per_rank(10001, 20, 2), 2501u);
  EXPECT_EQ(samples_per_rank(37, 9, 3), 13u);
  EXPECT_EQ(samples_per_rank(0, 20, 2), 1u);
  // 4 Mi doubles per round: 8192 doubles per record on 4 ranks -> at most 128 samples per
  // rank; 1954 rounds, ceil(10^6 / (4 x 1954)) = 128.
  EXPECT_EQ(samples_per_rank(1000000, 8192, 4), 128u);
  EXPECT_LE(samples_per_rank(1000000, 8192, 4) * 8192u * 4u, 4u << 20);
  EXPECT_EQ(samples_per_rank(10, 1u << 24, 2), 1u);
  EXPECT_EQ(samples_per_rank(100, 5, 3, RoundOptions{7}), 7u);
  EXPECT_THROW(samples_per_rank(100, 5, 0), std::invalid_argument);
}

TEST(MpiSampleBlock, ThreadsFillTheBlockAndReportTheLowestFailure) {
  const std::size_t len = 3;
  std::vector<double> block(50 * len), expected(50 * len);
  for (std::size_t k = 0; k < 50; ++k) record_of(100 + k, expected.data() + k * len, len);
  ascendo::mpi::evaluate_block(100, 50, len, 4, [&](std::size_t i, double* r) { record_of(i, r, len); }, block.data());
  EXPECT_EQ(block, expected);

  std::vector<std::atomic<int>> done(50);
  std::size_t failed = 0;
  EXPECT_THROW(ascendo::mpi::evaluate_block(
                   100, 50, len, 4,
                   [&](std::size_t i, double*) {
                     if (i == 130 || i == 112) throw std::out_of_range(std::to_string(i));
                     std::this_thread::yield();
                     ++done[i - 100];
                   },
                   block.data(), &failed),
               std::out_of_range);
  EXPECT_EQ(failed, 112u);
  for (std::size_t k = 0; k < 12; ++k) EXPECT_EQ(done[k].load(), 1) << "sample " << 100 + k;
  EXPECT_THROW(ascendo::mpi::evaluate_block(0, 1, 1, 0, [](std::size_t, double*) {}, block.data()),
               std::invalid_argument);
}

}  // namespace
