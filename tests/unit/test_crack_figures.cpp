#include <gtest/gtest.h>

#include <cmath>

#include "postprocess/metrics/cracks.hpp"

using namespace crater;

namespace {

// A counter-clockwise rectangle [x0, x1] x [y0, y1] as a crack front.
Front rectangle(double x0, double x1, double y0, double y1) {
  Front f;
  f.name = "plate.crack0042";
  f.body = "plate";
  f.crack = true;
  f.x = {x0, x1, x1, x0};
  f.y = {y0, y0, y1, y1};
  return f;
}

Grid grid_rz() {
  Grid g;
  g.geometry = Geometry::axisymmetric;
  g.cells = {10, 10};
  g.lower = {0.0, 0.0};
  g.upper = {1.0, 1.0};
  return g;
}

}  // namespace

TEST(CrackFigures, NumberFromTheName) {
  EXPECT_EQ(crack_number("plate.crack0042"), 42);
  EXPECT_EQ(crack_number("a.b.crack0000"), 0);
  EXPECT_EQ(crack_number("plate"), -1);
  EXPECT_EQ(crack_number("plate.crack"), -1);
  EXPECT_EQ(crack_number("plate.crack12x"), -1);
}

TEST(CrackFigures, InsideTheGridHalfThePerimeter) {
  Front f = rectangle(0.2, 0.8, 0.5, 0.52);
  const CrackFigures c = crack_figures(f, grid_rz());
  EXPECT_EQ(c.id, 42);
  EXPECT_EQ(c.markers, 4u);
  EXPECT_NEAR(c.length_m, 0.6 + 0.02, 1e-14);  // (2 x 0.6 + 2 x 0.02) / 2
  EXPECT_NEAR(c.area_m2, 0.6 * 0.02, 1e-14);
  EXPECT_NEAR(c.opening_m, 0.012 / 0.62, 1e-14);
  EXPECT_TRUE(std::isnan(c.nucleation_time_s));  // no attribute
}

// Markers beyond the axis trace the mirror image: the loop is clipped at r = 0 and its
// edge along the axis is no crack face.
TEST(CrackFigures, ClippedAtTheAxis) {
  Front f = rectangle(-0.05, 0.5, 0.5, 0.52);
  f.attributes.push_back({"nucleation_time", {3e-6, 2e-6, NAN, 4e-6}});
  const CrackFigures c = crack_figures(f, grid_rz());
  EXPECT_NEAR(c.length_m, 0.5 + 0.01, 1e-14);  // (0.5 + 0.02 + 0.5) / 2
  EXPECT_NEAR(c.area_m2, 0.5 * 0.02, 1e-14);
  EXPECT_DOUBLE_EQ(c.nucleation_time_s, 2e-6);  // the earliest finite one
}

// A crack that leaves through a side: what lies beyond it and the edge along it are out.
TEST(CrackFigures, ClippedAtEverySide) {
  Front f = rectangle(0.3, 1.2, 0.9, 1.1);
  const CrackFigures c = crack_figures(f, grid_rz());
  // Inside: [0.3, 1] x [0.9, 1]: faces 0.7 (bottom) and 0.1 (left); the top and right on sides.
  EXPECT_NEAR(c.length_m, 0.5 * (0.7 + 0.1), 1e-14);
  EXPECT_NEAR(c.area_m2, 0.07, 1e-14);
}
