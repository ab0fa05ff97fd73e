// Restart from the exposed arrays (bit for bit), conservation in a closed box, and the
// RunError raised at a non-physical state.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>
#include <string>

#include "core/errors.hpp"
#include "helpers.hpp"

namespace crater {
namespace {

using cese::Boundary;

// An off-centre blast in an r-z box with the axis: geometric sources, on-axis limits,
// mirror and wall ghosts are all on the restart path.
cese::Solver blast_rz(int n) {
  auto b = test::all_sides(Boundary::slip_wall);
  b[0].kind = Boundary::axis;
  b[3].kind = Boundary::outflow;
  cese::Solver s(test::square(n, 1.0, Geometry::axisymmetric), make_ideal_gas(1.4),
                 cese::Options{}, b);
  s.set_initial([](double x, double y, double* w) {
    const bool in = x * x + (y - 0.4) * (y - 0.4) < 0.04;
    w[0] = in ? 1.0 : 0.125, w[1] = 0.0, w[2] = in ? 0.3 : 0.0, w[3] = in ? 1.0 : 0.1;
  });
  return s;
}

void steps(cese::Solver& s, int n) {
  for (int k = 0; k < n; ++k) s.advance(s.stable_dt(0.8));
}

TEST(State, RestartFromArraysIsBitwise) {
  omp_set_num_threads(2);
  const int n = 24, N = 15;
  cese::Solver full = blast_rz(n);
  steps(full, 2 * N);
  cese::Solver first = blast_rz(n);
  steps(first, N);
  // A fresh solver that only receives the exposed arrays and scalars.
  cese::Solver fresh(test::square(n, 1.0, Geometry::axisymmetric), make_ideal_gas(1.4),
                     cese::Options{}, [] {
                       auto b = test::all_sides(Boundary::slip_wall);
                       b[0].kind = Boundary::axis;
                       b[3].kind = Boundary::outflow;
                       return b;
                     }());
  auto from = first.arrays();
  auto to = fresh.arrays();
  ASSERT_EQ(from.size(), to.size());
  for (std::size_t k = 0; k < from.size(); ++k) {
    ASSERT_EQ(from[k].name, to[k].name);
    *to[k].data = *from[k].data;
  }
  fresh.set_time(first.time());
  fresh.set_cycle(first.cycle());
  omp_set_num_threads(1);  // the thread count must not matter either
  steps(fresh, N);
  omp_set_num_threads(2);
  auto a = full.arrays(), b = fresh.arrays();
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].data->size(), b[k].data->size());
    EXPECT_EQ(0, std::memcmp(a[k].data->data(), b[k].data->data(),
                             a[k].data->size() * sizeof(double)))
        << a[k].name;
  }
  const double ta = full.time(), tb = fresh.time();
  EXPECT_EQ(std::memcmp(&ta, &tb, sizeof(double)), 0);
  EXPECT_EQ(full.cycle(), fresh.cycle());
  omp_set_num_threads(1);
}

// set_active_rows, as the multimaterial mode uses it: the rows left out are reset to a
// fixed state after every step (there: the dormant state, by the ghost fill), and the
// marched rows must come out bit for bit as when every row is marched and reset alike.
// Rows are left out in the middle (the march resumes after a gap) and at the top. All
// rows given: the same arrays as with no rows given (the reuse of the row below).
TEST(State, ActiveRowsMarchTheSameValues) {
  const int n = 24, N = 5;
  std::vector<char> all(std::size_t(n + 1), 1), part = all;
  for (int j = 0; j <= n; ++j) part[std::size_t(j)] = (j >= 5 && j < 8) || j >= n - 4 ? 0 : 1;
  omp_set_num_threads(1);  // one chunk of rows: the march resumes after the gap
  const Grid g = test::square(n, 1.0, Geometry::axisymmetric);
  auto off = [&](int j) { return j > n || !part[std::size_t(j)]; };  // ghost rows above follow the top
  auto run = [&](const std::vector<char>* rows, bool reset) {
    cese::Solver s = blast_rz(n);
    std::vector<std::vector<double>> init;
    for (const auto& a : s.arrays()) init.push_back(*a.data);
    if (rows) s.set_active_rows(*rows);
    for (int k = 0; k < N; ++k) {
      s.advance(s.stable_dt(0.8));
      if (!reset) continue;
      auto arr = s.arrays();
      for (std::size_t q = 0; q < arr.size(); ++q)
        for (int j = 0; j <= n + g.ghost; ++j)
          for (int i = -g.ghost; i <= n + g.ghost && off(j); ++i) (*arr[q].data)[g.node(i, j)] = init[q][g.node(i, j)];
    }
    std::vector<std::vector<double>> out;
    for (const auto& a : s.arrays()) out.push_back(*a.data);
    return out;
  };
  auto same = [](const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
    for (std::size_t q = 0; q < a.size(); ++q)
      if (std::memcmp(a[q].data(), b[q].data(), a[q].size() * sizeof(double)) != 0) return false;
    return true;
  };
  EXPECT_TRUE(same(run(nullptr, false), run(&all, false))) << "every row given";
  EXPECT_TRUE(same(run(nullptr, true), run(&part, true))) << "rows 5-7 and 20-24 left out";
}

// set_active_columns: the vertices outside each row's window are reset to a fixed state
// after every step, and the windowed march must match a full march reset alike, bit for
// bit, on one thread and on two (the threads' row blocks follow the windows' work).
// Windows touch the axis (the clipped on-axis CE), the outer side and neither; some rows
// are left out altogether.
TEST(State, ActiveColumnsMarchTheSameValues) {
  const int n = 24, N = 5;
  std::vector<char> rows(std::size_t(n + 1), 1);
  std::vector<std::array<int, 2>> cols(std::size_t(n + 1));
  for (int j = 0; j <= n; ++j) {
    rows[std::size_t(j)] = j >= 10 && j < 12 ? 0 : 1;
    cols[std::size_t(j)] = j < 8 ? std::array<int, 2>{0, 9} : j < 16 ? std::array<int, 2>{5, 18}
                                                                     : std::array<int, 2>{12, n};
  }
  const Grid g = test::square(n, 1.0, Geometry::axisymmetric);
  auto inside = [&](int i, int j) {
    const int jj = std::min(std::max(j, 0), n), ii = std::min(std::max(i, 0), n);
    return rows[std::size_t(jj)] && ii >= cols[std::size_t(jj)][0] && ii <= cols[std::size_t(jj)][1];
  };
  auto run = [&](bool windows, int threads) {
    omp_set_num_threads(threads);
    cese::Solver s = blast_rz(n);
    std::vector<std::vector<double>> init;
    for (const auto& a : s.arrays()) init.push_back(*a.data);
    if (windows) s.set_active_rows(rows), s.set_active_columns(cols);
    for (int k = 0; k < N; ++k) {
      s.advance(s.stable_dt(0.8));
      auto arr = s.arrays();
      for (std::size_t q = 0; q < arr.size(); ++q)
        for (int j = -g.ghost; j <= n + g.ghost; ++j)
          for (int i = -g.ghost; i <= n + g.ghost; ++i)
            if (!inside(i, j)) (*arr[q].data)[g.node(i, j)] = init[q][g.node(i, j)];
    }
    std::vector<std::vector<double>> out;
    for (const auto& a : s.arrays()) out.push_back(*a.data);
    omp_set_num_threads(1);
    return out;
  };
  auto same = [](const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
    for (std::size_t q = 0; q < a.size(); ++q)
      if (std::memcmp(a[q].data(), b[q].data(), a[q].size() * sizeof(double)) != 0) return false;
    return true;
  };
  const auto full = run(false, 1);
  EXPECT_TRUE(same(full, run(true, 1))) << "windows, 1 thread";
  EXPECT_TRUE(same(full, run(true, 2))) << "windows, 2 threads";
  // The windows matter: without the reset outside them the runs differ.
  cese::Solver a = blast_rz(n), b = blast_rz(n);
  b.set_active_rows(rows), b.set_active_columns(cols);
  for (int k = 0; k < N; ++k) a.advance(0.002), b.advance(0.002);
  EXPECT_FALSE(same({*a.arrays()[0].data}, {*b.arrays()[0].data}));
}

TEST(State, ClosedBoxConservesMassAndEnergy) {
  cese::Solver s(test::square(32), make_ideal_gas(1.4), cese::Options{},
                 test::all_sides(Boundary::slip_wall));
  s.set_initial([](double x, double y, double* w) {
    const bool in = (x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6) < 0.04;
    w[0] = in ? 2.0 : 1.0, w[1] = 0.2, w[2] = -0.1, w[3] = in ? 5.0 : 0.5;
  });
  const double m0 = s.integral(0), e0 = s.integral(3);
  steps(s, 200);  // waves reflect off all four walls
  EXPECT_EQ(s.fallbacks(), 0);
  // Measured: relative drift 2e-16 (mass) and 6e-15 (energy) after 200 steps.
  EXPECT_LT(std::fabs(s.integral(0) - m0) / m0, 5e-14);
  EXPECT_LT(std::fabs(s.integral(3) - e0) / e0, 5e-14);
}

TEST(State, NonPhysicalStateThrowsRunErrorNamingCellFieldStep) {
  cese::Options o;
  o.positivity_fallback = false;  // let the scheme fail
  auto b = test::all_sides(Boundary::outflow);
  b[2].kind = b[3].kind = Boundary::periodic;
  cese::Solver s(test::strip(50), make_ideal_gas(1.4), o, b);
  // Einfeldt-type double rarefaction far beyond what the full-order update survives.
  s.set_initial([](double x, double, double* w) {
    w[0] = 1.0, w[1] = x < 0.5 ? -3.0 : 3.0, w[2] = 0.0, w[3] = 0.4;
  });
  try {
    s.run_until(0.1, 0.9);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("(i="), std::string::npos) << m;
    EXPECT_NE(m.find("j="), std::string::npos) << m;
    EXPECT_NE(m.find(" m y="), std::string::npos) << m;
    EXPECT_TRUE(m.find("density") != std::string::npos ||
                m.find("pressure") != std::string::npos) << m;
    EXPECT_NE(m.find("at step"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(State, FallbackKeepsTheSameCaseAdmissible) {
  auto b = test::all_sides(Boundary::outflow);
  b[2].kind = b[3].kind = Boundary::periodic;
  cese::Solver s(test::strip(50), make_ideal_gas(1.4), cese::Options{}, b);
  s.set_initial([](double x, double, double* w) {
    w[0] = 1.0, w[1] = x < 0.5 ? -3.0 : 3.0, w[2] = 0.0, w[3] = 0.4;
  });
  EXPECT_NO_THROW(s.run_until(0.1, 0.9));
  EXPECT_GT(s.fallbacks(), 0);
}

// The point-implicit source (for stiff sources) on a smooth r-z flow: it is first order in
// time where the explicit source is second order, so the two differ by O(dt) only.
TEST(State, PointImplicitSourceAgreesWithExplicitOnSmoothFlow) {
  auto run = [](bool implicit_src, int n) {
    auto b = test::all_sides(Boundary::slip_wall);
    b[0].kind = Boundary::axis;
    cese::Options o;
    o.implicit_source = implicit_src;
    cese::Solver s(test::square(n, 1.0, Geometry::axisymmetric), make_ideal_gas(1.4), o, b);
    s.set_initial([](double x, double y, double* w) {
      const double r2 = x * x + y * y;
      w[0] = 1 + 0.5 * std::exp(-r2 / 0.02), w[1] = 0, w[2] = 0, w[3] = 1 + 2 * std::exp(-r2 / 0.02);
    });
    s.run_until(0.1, 0.8);
    std::vector<double> rho;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        double w[4];
        s.primitive_at_node(i, j, w);
        rho.push_back(w[0]);
      }
    return rho;
  };
  auto diff = [&](int n) {
    const auto a = run(false, n), b = run(true, n);
    double d = 0;
    for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k]));
    return d;
  };
  const double d16 = diff(16), d32 = diff(32);
  // Measured: 1.15e-2 at 16^2, 5.7e-3 at 32^2: the difference halves with dt.
  EXPECT_LT(d32, 0.6 * d16);
  EXPECT_LT(d32, 0.0065);
}

}  // namespace
}  // namespace crater
