// The fixed-size 7-element N_Vector that CVODE Adams integrates on, against
// SUNDIALS' own serial vector (with its fused kernels, as the integrator used it):
// every operation CVODE can call must give the same bits, for the coefficient
// values that select the serial vector's special cases (±1, a == b, a == -b, 0)
// and for outputs that alias an input.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "sim/ode_integrator.hpp"

namespace {

constexpr int kN = 7;
constexpr int kVectors = 14;  // CVODE combines at most q_max + 1 = 13 vectors

// Coefficients that exercise every branch of the serial kernels.
const std::vector<double> kCoefficients = {1.0, -1.0, 0.0, 0.37, -0.37, 2.5, -1e-3};

class Context {
 public:
  Context() { EXPECT_EQ(SUNContext_Create(nullptr, &ctx_), 0); }
  ~Context() { SUNContext_Free(&ctx_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  SUNContext get() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

// kVectors vectors of one implementation, owned.
class Pool {
 public:
  Pool(SUNContext ctx, bool fixed) {
    for (int k = 0; k < kVectors; ++k) {
      N_Vector v = fixed ? ascendo::detail::new_fixed_vector7(ctx) : N_VNew_Serial(kN, ctx);
      if (!fixed) N_VEnableFusedOps_Serial(v, SUNTRUE);
      v_[k] = v;
    }
  }
  ~Pool() {
    for (N_Vector v : v_) N_VDestroy(v);
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  N_Vector operator[](int k) const { return v_[k]; }
  N_Vector* data() { return v_.data(); }

 private:
  std::array<N_Vector, kVectors> v_{};
};

class FixedVector7 : public ::testing::Test {
 protected:
  FixedVector7() : fixed_(ctx_.get(), true), serial_(ctx_.get(), false) {}

  // Same random contents in both pools: magnitudes from 1e-3 to 1e7 and both
  // signs, as in a state (positions in m, velocities, mass), with a zero in one
  // vector for the tests of zero handling.
  void fill(unsigned seed) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> mant(-1.0, 1.0);
    std::uniform_int_distribution<int> expo(-3, 7);
    for (int k = 0; k < kVectors; ++k) {
      for (int i = 0; i < kN; ++i) {
        const double x = mant(gen) * std::pow(10.0, expo(gen));
        N_VGetArrayPointer(fixed_[k])[i] = x;
        N_VGetArrayPointer(serial_[k])[i] = x;
      }
    }
    N_VGetArrayPointer(fixed_[3])[2] = N_VGetArrayPointer(serial_[3])[2] = 0.0;
  }

  // Every vector of the two pools holds the same bits.
  void expect_same(const std::string& what) {
    for (int k = 0; k < kVectors; ++k) {
      ASSERT_EQ(std::memcmp(N_VGetArrayPointer(fixed_[k]), N_VGetArrayPointer(serial_[k]), sizeof(double) * kN), 0)
          << what << ": vector " << k << " differs";
    }
  }
  static void expect_same_bits(double a, double b, const std::string& what) {
    std::uint64_t ua, ub;
    std::memcpy(&ua, &a, sizeof a);
    std::memcpy(&ub, &b, sizeof b);
    EXPECT_EQ(ua, ub) << what << ": " << a << " vs " << b;
  }

  Context ctx_;
  Pool fixed_, serial_;
};

// This test is built where CMake compiles the fixed-size vector in; the library must
// then have selected it (SUNDIALS 6.4, the version check in ode_integrator.cpp).
TEST(FixedVector7Build, TheLibraryIntegratesOnIt) {
  EXPECT_TRUE(ascendo::detail::fixed_vector7_compiled());
}

TEST_F(FixedVector7, ReportsItsLengthAndClonesOwnData) {
  EXPECT_EQ(N_VGetLength(fixed_[0]), kN);
  EXPECT_EQ(N_VGetVectorID(fixed_[0]), SUNDIALS_NVEC_CUSTOM);
  fill(1);
  N_Vector c = N_VClone(fixed_[0]);
  ASSERT_NE(c, nullptr);
  EXPECT_NE(N_VGetArrayPointer(c), N_VGetArrayPointer(fixed_[0]));
  N_VScale(1.0, fixed_[0], c);
  EXPECT_EQ(std::memcmp(N_VGetArrayPointer(c), N_VGetArrayPointer(fixed_[0]), sizeof(double) * kN), 0);
  N_VDestroy(c);
  N_Vector e = N_VCloneEmpty(fixed_[0]);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(N_VGetArrayPointer(e), nullptr);
  double buf[kN] = {1, 2, 3, 4, 5, 6, 7};
  N_VSetArrayPointer(buf, e);
  EXPECT_EQ(N_VMaxNorm(e), 7.0);
  N_VDestroy(e);
}

TEST_F(FixedVector7, LinearSumMatchesSerialForEveryCoefficientCaseAndAliasing) {
  unsigned seed = 10;
  for (double a : kCoefficients) {
    for (double b : kCoefficients) {
      for (int alias = 0; alias < 3; ++alias) {  // z distinct, z == x, z == y
        fill(++seed);
        const int z = alias == 0 ? 2 : alias == 1 ? 0 : 1;
        N_VLinearSum(a, fixed_[0], b, fixed_[1], fixed_[z]);
        N_VLinearSum(a, serial_[0], b, serial_[1], serial_[z]);
        expect_same("N_VLinearSum a=" + std::to_string(a) + " b=" + std::to_string(b) + " alias " +
                    std::to_string(alias));
      }
    }
  }
}

TEST_F(FixedVector7, ElementwiseOperationsMatchSerial) {
  fill(2);
  for (double c : kCoefficients) {
    N_VScale(c, fixed_[0], fixed_[1]);
    N_VScale(c, serial_[0], serial_[1]);
    N_VScale(c, fixed_[2], fixed_[2]);
    N_VScale(c, serial_[2], serial_[2]);
    N_VAddConst(fixed_[4], c, fixed_[5]);
    N_VAddConst(serial_[4], c, serial_[5]);
    N_VConst(c, fixed_[6]);
    N_VConst(c, serial_[6]);
    N_VCompare(std::fabs(c) * 1e3, fixed_[7], fixed_[8]);
    N_VCompare(std::fabs(c) * 1e3, serial_[7], serial_[8]);
    expect_same("scale/addconst/const/compare c=" + std::to_string(c));
  }
  N_VProd(fixed_[9], fixed_[10], fixed_[11]);
  N_VProd(serial_[9], serial_[10], serial_[11]);
  N_VDiv(fixed_[9], fixed_[10], fixed_[12]);
  N_VDiv(serial_[9], serial_[10], serial_[12]);
  N_VAbs(fixed_[9], fixed_[13]);
  N_VAbs(serial_[9], serial_[13]);
  N_VInv(fixed_[10], fixed_[10]);
  N_VInv(serial_[10], serial_[10]);
  expect_same("prod/div/abs/inv");
  // Inversion test: vector 3 holds a zero, whose slot is left untouched.
  EXPECT_EQ(N_VInvTest(fixed_[3], fixed_[4]), N_VInvTest(serial_[3], serial_[4]));
  EXPECT_EQ(N_VInvTest(fixed_[5], fixed_[6]), N_VInvTest(serial_[5], serial_[6]));
  expect_same("invtest");
}

TEST_F(FixedVector7, ReductionsMatchSerialBitForBit) {
  for (unsigned seed = 20; seed < 30; ++seed) {
    fill(seed);
    // A mask with some entries off, and constraints of every kind.
    for (int i = 0; i < kN; ++i) {
      N_VGetArrayPointer(fixed_[5])[i] = N_VGetArrayPointer(serial_[5])[i] = (i % 3 == 0) ? 0.0 : 1.0;
      const double con[kN] = {0.0, 1.0, -1.0, 2.0, -2.0, 1.0, 2.0};
      N_VGetArrayPointer(fixed_[6])[i] = N_VGetArrayPointer(serial_[6])[i] = con[i];
    }
    expect_same_bits(N_VWrmsNorm(fixed_[0], fixed_[1]), N_VWrmsNorm(serial_[0], serial_[1]), "wrms");
    expect_same_bits(N_VWrmsNormMask(fixed_[0], fixed_[1], fixed_[5]),
                     N_VWrmsNormMask(serial_[0], serial_[1], serial_[5]), "wrms mask");
    expect_same_bits(N_VWL2Norm(fixed_[0], fixed_[1]), N_VWL2Norm(serial_[0], serial_[1]), "wl2");
    expect_same_bits(N_VDotProd(fixed_[0], fixed_[1]), N_VDotProd(serial_[0], serial_[1]), "dot");
    expect_same_bits(N_VMaxNorm(fixed_[2]), N_VMaxNorm(serial_[2]), "max norm");
    expect_same_bits(N_VMin(fixed_[2]), N_VMin(serial_[2]), "min");
    expect_same_bits(N_VL1Norm(fixed_[2]), N_VL1Norm(serial_[2]), "l1");
    expect_same_bits(N_VMinQuotient(fixed_[0], fixed_[3]), N_VMinQuotient(serial_[0], serial_[3]), "min quotient");
    EXPECT_EQ(N_VConstrMask(fixed_[6], fixed_[0], fixed_[7]), N_VConstrMask(serial_[6], serial_[0], serial_[7]));
    double nf[3], ns[3];
    N_VWrmsNormVectorArray(3, fixed_.data(), fixed_.data() + 3, nf);
    N_VWrmsNormVectorArray(3, serial_.data(), serial_.data() + 3, ns);
    N_VDotProdMulti(3, fixed_[0], fixed_.data() + 1, nf);
    N_VDotProdMulti(3, serial_[0], serial_.data() + 1, ns);
    for (int k = 0; k < 3; ++k) expect_same_bits(nf[k], ns[k], "dot multi " + std::to_string(k));
    N_VWrmsNormMaskVectorArray(3, fixed_.data(), fixed_.data() + 8, fixed_[5], nf);
    N_VWrmsNormMaskVectorArray(3, serial_.data(), serial_.data() + 8, serial_[5], ns);
    for (int k = 0; k < 3; ++k) expect_same_bits(nf[k], ns[k], "wrms mask array " + std::to_string(k));
    expect_same("reductions");
  }
}

TEST_F(FixedVector7, LinearCombinationMatchesSerialForEveryLengthAndAliasing) {
  unsigned seed = 100;
  for (int nvec = 1; nvec <= 13; ++nvec) {
    for (double c0 : kCoefficients) {
      for (int alias = 0; alias < 3; ++alias) {  // z distinct, z == X[0], z == X[last]
        fill(++seed);
        std::vector<double> c(nvec);
        for (int i = 0; i < nvec; ++i) c[i] = i == 0 ? c0 : kCoefficients[(i * 5) % kCoefficients.size()] * (1 + i);
        if (nvec == 2) c[1] = -c0;  // the a == -b case of the linear sum
        const int z = alias == 0 ? 13 : alias == 1 ? 0 : nvec - 1;
        ASSERT_EQ(N_VLinearCombination(nvec, c.data(), fixed_.data(), fixed_[z]), 0);
        ASSERT_EQ(N_VLinearCombination(nvec, c.data(), serial_.data(), serial_[z]), 0);
        expect_same("N_VLinearCombination nvec " + std::to_string(nvec) + " c0=" + std::to_string(c0) + " alias " +
                    std::to_string(alias));
      }
    }
  }
}

TEST_F(FixedVector7, FusedAndArrayOperationsMatchSerial) {
  unsigned seed = 200;
  for (double a0 : kCoefficients) {
    for (int n = 1; n <= 4; ++n) {
      fill(++seed);
      std::vector<double> a(n);
      for (int i = 0; i < n; ++i) a[i] = i == 0 ? a0 : 0.5 - i;
      // Z = a x + Y, in place (Y == Z) and to other vectors.
      ASSERT_EQ(N_VScaleAddMulti(n, a.data(), fixed_[0], fixed_.data() + 1, fixed_.data() + 1), 0);
      ASSERT_EQ(N_VScaleAddMulti(n, a.data(), serial_[0], serial_.data() + 1, serial_.data() + 1), 0);
      ASSERT_EQ(N_VScaleAddMulti(n, a.data(), fixed_[0], fixed_.data() + 5, fixed_.data() + 9), 0);
      ASSERT_EQ(N_VScaleAddMulti(n, a.data(), serial_[0], serial_.data() + 5, serial_.data() + 9), 0);
      expect_same("N_VScaleAddMulti n " + std::to_string(n) + " a0=" + std::to_string(a0));
      ASSERT_EQ(N_VScaleVectorArray(n, a.data(), fixed_.data() + 1, fixed_.data() + 1), 0);
      ASSERT_EQ(N_VScaleVectorArray(n, a.data(), serial_.data() + 1, serial_.data() + 1), 0);
      ASSERT_EQ(N_VConstVectorArray(n, a0, fixed_.data() + 9), 0);
      ASSERT_EQ(N_VConstVectorArray(n, a0, serial_.data() + 9), 0);
      expect_same("scale/const vector array n " + std::to_string(n));
      for (double b : kCoefficients) {
        ASSERT_EQ(N_VLinearSumVectorArray(n, a0, fixed_.data(), b, fixed_.data() + 4, fixed_.data() + 4), 0);
        ASSERT_EQ(N_VLinearSumVectorArray(n, a0, serial_.data(), b, serial_.data() + 4, serial_.data() + 4), 0);
        ASSERT_EQ(N_VLinearSumVectorArray(n, a0, fixed_.data(), b, fixed_.data() + 4, fixed_.data() + 9), 0);
        ASSERT_EQ(N_VLinearSumVectorArray(n, a0, serial_.data(), b, serial_.data() + 4, serial_.data() + 9), 0);
        expect_same("N_VLinearSumVectorArray n " + std::to_string(n) + " b=" + std::to_string(b));
      }
      // Two-dimensional forms: nsum sums over nvec = 2 vectors each.
      for (int nsum = 1; nsum <= 4; ++nsum) {
        std::vector<double> c(nsum);
        for (int i = 0; i < nsum; ++i) c[i] = i == 0 ? a0 : 0.25 * (i + 1);
        N_Vector* Xf[4] = {fixed_.data() + 0, fixed_.data() + 2, fixed_.data() + 4, fixed_.data() + 6};
        N_Vector* Xs[4] = {serial_.data() + 0, serial_.data() + 2, serial_.data() + 4, serial_.data() + 6};
        ASSERT_EQ(N_VLinearCombinationVectorArray(2, nsum, c.data(), Xf, fixed_.data() + 10), 0);
        ASSERT_EQ(N_VLinearCombinationVectorArray(2, nsum, c.data(), Xs, serial_.data() + 10), 0);
        N_Vector* Yf[4] = {fixed_.data() + 2, fixed_.data() + 4, fixed_.data() + 6, fixed_.data() + 8};
        N_Vector* Ys[4] = {serial_.data() + 2, serial_.data() + 4, serial_.data() + 6, serial_.data() + 8};
        ASSERT_EQ(N_VScaleAddMultiVectorArray(2, nsum, c.data(), fixed_.data(), Yf, Yf), 0);
        ASSERT_EQ(N_VScaleAddMultiVectorArray(2, nsum, c.data(), serial_.data(), Ys, Ys), 0);
        expect_same("vector-array combinations nsum " + std::to_string(nsum) + " a0=" + std::to_string(a0));
      }
    }
  }
}

}  // namespace
