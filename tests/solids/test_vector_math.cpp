// core/vector_math.hpp against glibc: the ulp bounds its header states, the values outside
// the ranges, and that a loop of it is the same as the point-by-point calls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "core/vector_math.hpp"

using namespace crater;

namespace {

// Distance in units in the last place between two finite doubles of the same sign.
double ulps(double a, double b) {
  if (a == b) return 0.0;
  const double u = std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
  return std::fabs(a - b) / u;
}

}  // namespace

TEST(VectorMath, ExpIsWithinTwoUlpOfGlibc) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> wide(-708.0, 709.0), narrow(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    const double x = (i & 1) ? wide(g) : narrow(g) * std::pow(10.0, -(i % 17));
    worst = std::max(worst, ulps(vmath::exp(x), std::exp(x)));
  }
  // Measured: 1 ulp (glibc's exp is correctly rounded in all but rare cases).
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(vmath::exp(0.0), 1.0);
  EXPECT_EQ(vmath::exp(-800.0), 0.0);
  EXPECT_TRUE(std::isinf(vmath::exp(800.0)));
  EXPECT_TRUE(std::isnan(vmath::exp(std::nan(""))));
}

TEST(VectorMath, LogIsWithinTwoUlpOfGlibc) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> expo(-1020.0, 1020.0), near1(-1e-3, 1e-3);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    const double x = (i & 1) ? std::exp2(expo(g)) : 1.0 + near1(g) * std::pow(10.0, -(i % 13));
    worst = std::max(worst, ulps(vmath::log(x), std::log(x)));
  }
  EXPECT_LE(worst, 2.0);
  // Subnormals, the ends and what is outside.
  for (double x : {4.9e-324, 1e-310, 2.2e-308})
    EXPECT_LE(ulps(vmath::log(x), std::log(x)), 2.0) << x;
  EXPECT_EQ(vmath::log(1.0), 0.0);
  EXPECT_TRUE(std::isinf(vmath::log(0.0)) && vmath::log(0.0) < 0.0);
  EXPECT_TRUE(std::isnan(vmath::log(-1.0)));
  EXPECT_TRUE(std::isinf(vmath::log(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(vmath::log(std::nan(""))));
}

TEST(VectorMath, PowOfTheModelsExponentsIsWithin1e14) {
  // The strength and damage models' powers: eps_p^n (n 0.31 .. 0.73, eps_p 1e-12 .. 5),
  // (1 + rate*)^c (rate* to 1e9), T*^m.
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> lx(-27.0, 21.0), y(0.005, 1.2);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    const double x = std::exp(lx(g)), p = y(g);
    const double a = vmath::pow_pos(x, p), b = std::pow(x, p);
    worst = std::max(worst, std::fabs(a - b) / b);
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(VectorMath, ALoopGivesThePointByPointValues) {
  // The simd loop (vectorised in the solids' row clones) against scalar calls.
  constexpr int n = 1037;
  std::vector<double> x(n), e(n), l(n);
  for (int k = 0; k < n; ++k) x[k] = 1e-3 * (k + 1) * (k % 2 ? 1.0 : 37.0);
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    e[k] = vmath::exp(x[k]);
    l[k] = vmath::log(x[k]);
  }
  for (int k = 0; k < n; ++k) {
    volatile double xk = x[k];
    EXPECT_EQ(e[k], vmath::exp(xk));
    EXPECT_EQ(l[k], vmath::log(xk));
  }
}
