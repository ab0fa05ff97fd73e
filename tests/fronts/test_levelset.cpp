// Level set projection and front geometry against closed forms.
#include <cmath>

#include <gtest/gtest.h>

#include "core/levelset.hpp"
#include "solve/interfaces/shapes.hpp"

using namespace crater;

namespace {
Grid unit_grid(int n) {
  Grid g;
  g.cells = {n, n};
  return g;
}
const double kPi = 3.14159265358979323846;
}  // namespace

TEST(Levelset, CircleSignedDistanceIsExactInBand) {
  const Grid g = unit_grid(64);
  const Front f = circle_front("c", 0.5, 0.5, 0.2, 0.25 * g.hmin());
  std::vector<double> phi;
  signed_distance(f, g, phi, 4.0);
  double err = 0;
  int inside = 0;
  for (int j = -g.ghost; j < g.cells[1] + g.ghost; ++j)
    for (int i = -g.ghost; i < g.cells[0] + g.ghost; ++i) {
      const double r = std::hypot(g.xc(i) - 0.5, g.yc(j) - 0.5) - 0.2;
      const double p = phi[g.cell(i, j)];
      EXPECT_EQ(p < 0, r < 0) << i << "," << j;  // sign right everywhere
      if (std::fabs(r) < 3.9 * g.hmin()) err = std::max(err, std::fabs(p - r));
      if (std::fabs(r) > 4.1 * g.hmin()) {
        EXPECT_NEAR(std::fabs(p), 4.0 * g.hmin(), 1e-12);
      }
      inside += p < 0;
    }
  // Chord sagitta of an inscribed polygon with spacing h/4: s^2 / (8 r).
  const double s = 0.25 * g.hmin();
  EXPECT_LT(err, 1.01 * s * s / (8 * 0.2));
  EXPECT_GT(inside, 0);
}

TEST(Levelset, AreasAndLength) {
  const Grid g = unit_grid(100);
  const Front f = circle_front("c", 0.5, 0.75, 0.15, 1e-3);
  const double exact = kPi * 0.15 * 0.15;
  EXPECT_NEAR(polygon_area(f) / exact, 1.0, 1e-4);
  EXPECT_NEAR(front_length(f) / (2 * kPi * 0.15), 1.0, 1e-4);
  std::vector<double> phi;
  signed_distance(f, g, phi);
  // Smoothed Heaviside of half width 1.5 h: bias O(eps^2 / r^2) on a circle.
  EXPECT_NEAR(levelset_area(phi, g) / exact, 1.0, 2e-3);
  EXPECT_TRUE(point_inside(f, 0.5, 0.75));
  EXPECT_FALSE(point_inside(f, 0.5, 0.5));
}

TEST(Levelset, NearestMarkerFormAgreesNearCircle) {
  const Grid g = unit_grid(50);
  const Front f = circle_front("c", 0.5, 0.5, 0.25, 0.25 * g.hmin());
  std::vector<double> a, b;
  signed_distance(f, g, a);
  nearest_marker_levelset(f, g, b);
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 50; ++i) {
      const std::size_t c = g.cell(i, j);
      if (std::fabs(a[c]) < 2 * g.hmin()) {
        EXPECT_NEAR(a[c], b[c], 1e-4);
      }
    }
}

TEST(Levelset, AxisFrontIsClosedByItsMirror) {
  Grid g = unit_grid(40);
  g.geometry = Geometry::axisymmetric;
  // Right half of a circle about (0, 0.5), from bottom to top (counter-clockwise).
  Front f;
  f.closed = false;
  f.ends_on_axis = true;
  const int n = 200;
  for (int k = 0; k < n; ++k) {
    const double a = -kPi / 2 + kPi * (k + 0.5) / n;
    f.x.push_back(0.3 * std::cos(a));
    f.y.push_back(0.5 + 0.3 * std::sin(a));
  }
  EXPECT_NEAR(polygon_area(f), 0.5 * kPi * 0.09, 2e-4);
  EXPECT_TRUE(point_inside(f, 0.01, 0.5));
  EXPECT_FALSE(point_inside(f, 0.35, 0.5));
  std::vector<double> phi;
  signed_distance(f, g, phi);
  EXPECT_LT(phi[g.cell(0, 20)], 0);
  EXPECT_LT(phi[g.cell(-1, 20)], 0);  // ghost cell across the axis: mirror image
  EXPECT_NEAR(phi[g.cell(-1, 20)], phi[g.cell(0, 20)], 1e-12);
}

TEST(Levelset, OpenCrackHasNoInside) {
  const Grid g = unit_grid(20);
  const Front f = segment_front("crack", 0.2, 0.5, 0.8, 0.5, 0.01);
  EXPECT_EQ(polygon_area(f), 0.0);
  EXPECT_NEAR(front_length(f), 0.6, 1e-12);
  std::vector<double> phi;
  signed_distance(f, g, phi);
  for (double p : phi) EXPECT_GE(p, 0.0);
  EXPECT_NEAR(phi[g.cell(10, 10)], 0.025, 1e-12);
}

TEST(Levelset, NearWindowIsTheWholeGridsValuesAndHoldsTheFront) {
  // A small loop in a large grid, and one that crosses the grid's edge: inside the window
  // signed_distance_near gives signed_distance's values bit for bit; outside it those are
  // all +band (beyond the band, outside the loop), so nothing is lost by skipping them.
  const Grid g = unit_grid(128);
  const double band = 4.0 * g.hmin();
  for (const Front& f : {circle_front("c", 0.3, 0.6, 0.05, 0.25 * g.hmin()),
                         circle_front("e", 0.98, 0.5, 0.1, 0.25 * g.hmin())}) {
    std::vector<double> full, near(g.cell_count(), -7.0);  // a reused array: old values everywhere
    signed_distance(f, g, full, 4.0);
    const CellWindow w = signed_distance_near(f, g, near, 4.0);
    ASSERT_LE(w.i0, w.i1);
    ASSERT_LE(w.j0, w.j1);
    EXPECT_LT((w.i1 - w.i0 + 1) * (w.j1 - w.j0 + 1), g.cell_nx() * g.cell_ny() / 4) << f.name;
    long inside = 0, outside = 0;
    for (int j = -g.ghost; j < g.cells[1] + g.ghost; ++j)
      for (int i = -g.ghost; i < g.cells[0] + g.ghost; ++i) {
        const std::size_t c = g.cell(i, j);
        if (i >= w.i0 && i <= w.i1 && j >= w.j0 && j <= w.j1) {
          EXPECT_EQ(near[c], full[c]) << f.name << " " << i << " " << j;
          ++inside;
        } else {
          EXPECT_EQ(full[c], band) << f.name << " " << i << " " << j;
          ++outside;
        }
      }
    EXPECT_GT(inside, 0);
    EXPECT_GT(outside, 0);
  }
}
