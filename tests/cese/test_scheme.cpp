// The scheme against exact facts: uniform states, wave direction and speed, order on a
// smooth wave, Sod's tube. Thresholds are the measured values (see the pipelines'
// summaries) with a small margin, at the coarse levels.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "helpers.hpp"
#include "solve/exact/riemann.hpp"

namespace crater {
namespace {

using cese::Boundary;

void expect_uniform(const Grid& g, const cese::Boundaries& b, double u, double v) {
  cese::Solver s(g, make_ideal_gas(1.4), cese::Options{}, b);
  s.set_initial([&](double, double, double* w) { w[0] = 1.3, w[1] = u, w[2] = v, w[3] = 2.0; });
  s.run_until(0.2, 0.8);
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i) {
      double w[4];
      s.primitive_at_node(i, j, w);
      ASSERT_NEAR(w[0], 1.3, 1e-13);
      ASSERT_NEAR(w[1], u, 1e-13);
      ASSERT_NEAR(w[2], v, 1e-13);
      ASSERT_NEAR(w[3], 2.0, 1e-12);
    }
}

TEST(Scheme, UniformFlowPeriodicOutflowInflow) {
  expect_uniform(test::square(12), test::all_sides(Boundary::periodic), 0.7, -0.4);
  expect_uniform(test::square(12), test::all_sides(Boundary::outflow), 0.7, -0.4);
  auto b = test::all_sides(Boundary::outflow);
  b[0].kind = Boundary::inflow;
  b[0].inflow_primitive = {1.3, 0.7, -0.4, 2.0};
  expect_uniform(test::square(12), b, 0.7, -0.4);
}

TEST(Scheme, RestStateWallsAndAxis) {
  expect_uniform(test::square(10), test::all_sides(Boundary::slip_wall), 0.0, 0.0);
  auto b = test::all_sides(Boundary::slip_wall);
  b[0].kind = Boundary::axis;
  expect_uniform(test::square(10, 1.0, Geometry::axisymmetric), b, 0.0, 0.0);
  // Flow along the axis keeps its uniform state too (geometric sources vanish).
  b[2].kind = b[3].kind = Boundary::periodic;
  expect_uniform(test::square(10, 1.0, Geometry::axisymmetric), b, 0.0, 0.6);
}

// A right-running acoustic pulse: its pressure centroid must move by +c t along the
// chosen direction; the amplitude left behind must be small.
struct PulseResult {
  double speed, back;
};
PulseResult run_pulse(int axis, double sgn, int n) {
  const double c = std::sqrt(1.4), eps = 1e-3, width = 0.05, t = 0.3;
  Grid g;
  g.cells = axis == 0 ? std::array<int, 2>{n, 2} : std::array<int, 2>{2, n};
  g.upper = axis == 0 ? std::array<double, 2>{1.0, 2.0 / n} : std::array<double, 2>{2.0 / n, 1.0};
  cese::Solver s(g, make_ideal_gas(1.4), cese::Options{}, test::all_sides(Boundary::periodic));
  const double x0 = sgn > 0 ? 0.3 : 0.7;
  s.set_initial([&](double x, double y, double* w) {
    const double q = axis == 0 ? x : y;
    const double d = eps * std::exp(-0.5 * (q - x0) * (q - x0) / (width * width));
    w[0] = 1 + d, w[1] = axis == 0 ? sgn * c * d : 0, w[2] = axis == 1 ? sgn * c * d : 0;
    w[3] = 1 + c * c * d;
  });
  s.run_until(t, 0.8);
  double m0 = 0, m1 = 0, back = 0;
  for (int k = 0; k < n; ++k) {
    double w[4];
    s.primitive_at_node(axis == 0 ? k : 0, axis == 0 ? 0 : k, w);
    const double q = axis == 0 ? g.xn(k) : g.yn(k), dp = w[3] - 1;
    if ((sgn > 0) == (q < x0)) back = std::max(back, std::fabs(dp));
    else m0 += dp, m1 += dp * q;
  }
  return {(m1 / m0 - x0) * sgn / t, back / (c * c * eps)};
}

TEST(Scheme, PulseTravelsTheRightWayAtTheSoundSpeed) {
  const double c = std::sqrt(1.4);
  for (int axis = 0; axis < 2; ++axis)
    for (double sgn : {1.0, -1.0}) {
      const auto r = run_pulse(axis, sgn, 100);
      // Measured at 100 cells: 2.8e-4 relative speed error, 9.1e-5 of the amplitude
      // left behind. A wave running backwards would fail both by orders of magnitude.
      EXPECT_NEAR(r.speed, c, 1e-3 * c) << "axis " << axis << " sign " << sgn;
      EXPECT_LT(r.back, 3e-4) << "axis " << axis << " sign " << sgn;
    }
}

// The outflow boundary lets a pulse leave: what is left in the domain after the pulse
// has crossed the right boundary is the reflection.
double outflow_reflection(int n) {
  const double c = std::sqrt(1.4), eps = 1e-3, width = 0.05, x0 = 0.7;
  auto b = test::all_sides(Boundary::outflow);
  b[2].kind = b[3].kind = Boundary::periodic;
  cese::Solver s(test::strip(n), make_ideal_gas(1.4), cese::Options{}, b);
  s.set_initial([&](double x, double, double* w) {
    const double d = eps * std::exp(-0.5 * (x - x0) * (x - x0) / (width * width));
    w[0] = 1 + d, w[1] = c * d, w[2] = 0, w[3] = 1 + c * c * d;
  });
  s.run_until(0.5 / c, 0.8);  // the pulse centre is 0.2 m beyond x = 1
  double left = 0;
  for (int i = 0; i <= n; ++i) {
    double w[4];
    s.primitive_at_node(i, 0, w);
    left = std::max(left, std::fabs(w[3] - 1));
  }
  return left / (c * c * eps);
}

TEST(Scheme, OutflowBoundaryBarelyReflects) {
  // Measured: 3.0e-4 of the pulse amplitude remains at 100 and at 200 cells (the
  // zero-gradient copy reflects this much whatever h); a reflecting side would leave ~1.
  EXPECT_LT(outflow_reflection(100), 4e-4);
  EXPECT_LT(outflow_reflection(200), 4e-4);
}

double smooth_wave_l1(int n, double alpha) {
  cese::Options o;
  o.alpha = alpha;
  cese::Solver s(test::square(n), make_ideal_gas(1.4), o, test::all_sides(Boundary::periodic));
  const double pi = std::acos(-1.0);
  auto rho = [&](double x, double y) { return 1 + 0.2 * std::sin(2 * pi * (x + y)); };
  s.set_initial([&](double x, double y, double* w) { w[0] = rho(x, y), w[1] = 1, w[2] = 0.5, w[3] = 1; });
  s.run_until(1.0, 0.8);
  double l1 = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double w[4];
      s.primitive_at_node(i, j, w);
      l1 += std::fabs(w[0] - rho(s.grid().xn(i) - 1.0, s.grid().yn(j) - 0.5));
    }
  return l1 / (double(n) * n);
}

TEST(Scheme, SmoothWaveIsSecondOrder) {
  for (double alpha : {0.0, 1.0}) {
    const double e1 = smooth_wave_l1(32, alpha), e2 = smooth_wave_l1(64, alpha);
    // Measured orders between 32 and 64: 2.41 (alpha 0), 1.84 (alpha 1), rising to 2.0
    // and 2.07 on finer grids (runs/smooth-wave/summary.json).
    EXPECT_GT(std::log2(e1 / e2), alpha == 0.0 ? 2.2 : 1.75) << "alpha " << alpha;
  }
}

double sod_l1(int n) {
  cese::Solver s(test::strip(n), make_ideal_gas(1.4), cese::Options{}, [] {
    auto b = test::all_sides(Boundary::outflow);
    b[2].kind = b[3].kind = Boundary::periodic;
    return b;
  }());
  s.set_initial([](double x, double, double* w) {
    w[0] = x < 0.5 ? 1.0 : 0.125, w[1] = 0, w[2] = 0, w[3] = x < 0.5 ? 1.0 : 0.1;
  });
  s.run_until(0.2, 0.8);
  exact::RiemannSolution ex({1, 0, 1}, {0.125, 0, 0.1}, 1.4);
  double l1 = 0;
  for (int i = 0; i <= n; ++i) {
    double w[4];
    s.primitive_at_node(i, 0, w);
    const double wt = (i == 0 || i == n) ? 0.5 : 1.0;
    l1 += wt / n * std::fabs(w[0] - ex.sample((s.grid().xn(i) - 0.5) / 0.2).rho);
  }
  return l1;
}

TEST(Scheme, SodDensityError) {
  const double e100 = sod_l1(100), e200 = sod_l1(200);
  // Measured: 5.76e-3 at 100 cells, 3.23e-3 at 200 (order 0.84).
  EXPECT_LT(e100, 6.0e-3);
  EXPECT_LT(e200, 3.4e-3);
  EXPECT_GT(std::log2(e100 / e200), 0.75);
}


// fastest_vertex (the message of a collapsed step) finds the vertex of the largest signal
// speed, over the grid or over a masked part of it.
TEST(Scheme, FastestVertexFindsTheLargestSignal) {
  const Grid g = test::square(16);
  cese::Solver s(g, make_ideal_gas(1.4), cese::Options{}, test::all_sides(Boundary::periodic));
  s.set_initial([&](double x, double y, double* w) {
    const bool hot = std::fabs(x - 0.25) < 0.01 && std::fabs(y - 0.75) < 0.01;   // vertex (4, 12)
    const bool warm = std::fabs(x - 0.75) < 0.01 && std::fabs(y - 0.25) < 0.01;  // vertex (12, 4)
    w[0] = 1.0, w[1] = hot ? 50.0 : warm ? 20.0 : 0.0, w[2] = 0.0, w[3] = 1.0;
  });
  int i, j;
  const double v = s.fastest_vertex(nullptr, 0.0, i, j);
  EXPECT_EQ(i, 4);
  EXPECT_EQ(j, 12);
  EXPECT_NEAR(v, 50.0 + std::sqrt(1.4), 1e-9);
  const std::string t = s.vertex_text(i, j);
  EXPECT_NE(t.find("vertex (i=4, j=12) x=0.25 m y=0.75 m (rho = 1, velocity (50, 0) m/s)"), std::string::npos) << t;
  std::vector<double> phi(g.node_count(), 1.0);
  for (int b = 0; b <= 16; ++b)
    for (int a = 0; a <= 16; ++a)
      if (b < 8) phi[g.node(a, b)] = -1.0;  // the lower half only
  s.fastest_vertex(&phi, 0.0, i, j);
  EXPECT_EQ(i, 12);
  EXPECT_EQ(j, 4);
}

}  // namespace
}  // namespace crater
