// Crack loops: seeding, gaps and marker surgery against closed-form areas.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/levelset.hpp"
#include "solve/interfaces/crack_loops.hpp"

using namespace crater;

namespace {

const double kPi = 3.14159265358979323846;

// Area of the lens where two disks of radius r, centres d apart, overlap.
double lens_area(double r, double d) {
  if (d >= 2 * r) return 0.0;
  return 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
}

// Union of n disks of radius r centred h apart along a line (only neighbours overlap).
double row_union_area(int n, double r, double h) {
  return n * kPi * r * r - (n - 1) * lens_area(r, h);
}

double cross(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// c, collinear with a-b, lies on the segment a-b.
bool within(double ax, double ay, double bx, double by, double cx, double cy) {
  return std::min(ax, bx) <= cx && cx <= std::max(ax, bx) && std::min(ay, by) <= cy &&
         cy <= std::max(ay, by);
}

// Links i and j of f (not neighbours) have a point in common.
bool links_meet(const Front& f, std::size_t i, std::size_t j) {
  const std::size_t n = f.size(), i1 = (i + 1) % n, j1 = (j + 1) % n;
  const double *X = f.x.data(), *Y = f.y.data();
  const double d1 = cross(X[j], Y[j], X[j1], Y[j1], X[i], Y[i]);
  const double d2 = cross(X[j], Y[j], X[j1], Y[j1], X[i1], Y[i1]);
  const double d3 = cross(X[i], Y[i], X[i1], Y[i1], X[j], Y[j]);
  const double d4 = cross(X[i], Y[i], X[i1], Y[i1], X[j1], Y[j1]);
  if ((d1 == 0 && within(X[j], Y[j], X[j1], Y[j1], X[i], Y[i])) ||
      (d2 == 0 && within(X[j], Y[j], X[j1], Y[j1], X[i1], Y[i1])) ||
      (d3 == 0 && within(X[i], Y[i], X[i1], Y[i1], X[j], Y[j])) ||
      (d4 == 0 && within(X[i], Y[i], X[i1], Y[i1], X[j1], Y[j1])))
    return true;  // touching counts
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Number of pairs of non-neighbouring links that meet (0 for a simple polygon).
int self_intersections(const Front& f) {
  int count = 0;
  const std::size_t n = f.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j)
      if (!(i == 0 && j == n - 1)) count += links_meet(f, i, j);
  return count;
}

Front joined_pair(double r, double spacing) {
  Front a = crack_loop("a", "plate", 0, 0, r, spacing), b = crack_loop("b", "plate", 1.2 * r, 0, r, spacing);
  Front out;
  EXPECT_EQ(merge_loops(a, b, 0.1 * r, out), LoopMerge::joined);
  return out;
}

}  // namespace

TEST(CrackLoops, SeedsRegularCounterClockwisePolygon) {
  const Front f = crack_loop("c0", "plate", -0.1, 0.5, 0.2, 0.01, {{"nucleation_time", 3e-6}});
  ASSERT_EQ(f.size(), 126u);  // ceil(2 pi 0.2 / 0.01)
  EXPECT_TRUE(f.crack && f.closed && !f.ends_on_axis);
  EXPECT_EQ(f.name, "c0");
  EXPECT_EQ(f.body, "plate");
  const double n = 126;
  EXPECT_NEAR(polygon_area(f), 0.5 * n * 0.04 * std::sin(2 * kPi / n), 1e-15);
  ASSERT_EQ(f.attributes.size(), 1u);
  EXPECT_EQ(f.attributes[0].second, std::vector<double>(126, 3e-6));
  EXPECT_EQ(crack_loop("c1", "plate", 0, 0, 1e-3, 1.0).size(), 8u);  // at least 8 markers
  EXPECT_THROW(crack_loop("c2", "plate", 0, 0, 0.0, 1.0), RunError);
}

TEST(CrackLoops, GapBetweenLinks) {
  const Front a = crack_loop("a", "p", 0, 0, 1, 0.1), b = crack_loop("b", "p", 2.3, 0, 1, 0.1);
  // Closest links: a's marker at angle 0 (x = 1) and b's link across angle pi, whose
  // midpoint is cos(pi / 63) from b's centre (63 markers).
  EXPECT_NEAR(loop_gap(a, b), 1.3 - std::cos(kPi / 63), 1e-12);
  EXPECT_EQ(loop_gap(a, b), loop_gap(b, a));
  EXPECT_EQ(loop_gap(a, crack_loop("c", "p", 1.5, 0, 1, 0.1)), 0.0);  // crossing
  EXPECT_EQ(loop_gap(a, crack_loop("d", "p", 0.1, 0, 0.3, 0.1)), 0.0);  // inside
  EXPECT_NEAR(loop_gap(a, crack_loop("e", "p", 100, 0, 1, 0.1)), 98.0, 2e-3);
}

TEST(CrackLoops, OverlappingCirclesJoinIntoTheirUnion) {
  const double r = 1.0, exact = 2 * kPi * r * r - lens_area(r, 1.2 * r);
  double err[2];
  for (int level = 0; level < 2; ++level) {
    const double spacing = 0.1 / (1 << level);
    const Front u = joined_pair(r, spacing);
    EXPECT_EQ(u.name, "a");
    EXPECT_TRUE(u.crack && u.closed);
    EXPECT_GT(polygon_area(u), 0.0);  // counter-clockwise
    EXPECT_EQ(self_intersections(u), 0);
    err[level] = polygon_area(u) - exact;
    std::printf("joined: spacing %.3f markers %zu area error %.3e\n", spacing, u.size(), err[level]);
  }
  // Measured: err / (exact (s / r)^2) = -0.110 and -0.107 at s = 0.1 and 0.05 (actual
  // spacings 2 pi / 63 and 2 pi / 126): the chords' loss -L s^2 / (12 r) over the union's
  // length L, less the two notches the links across the crossings fill. Second order.
  for (int level = 0; level < 2; ++level) {
    const double s = 2 * kPi * r / (63 << level);
    EXPECT_LT(err[level], 0.0);  // inscribed
    EXPECT_LT(-err[level], 0.13 * exact * s * s / (r * r));
  }
  EXPECT_NEAR(err[0] / err[1], 4.0, 0.5);
}

TEST(CrackLoops, LoopInsideAnotherIsSwallowed) {
  const Front big = crack_loop("big", "p", 0, 0, 1, 0.1), small = crack_loop("small", "p", 0.2, 0.1, 0.3, 0.1);
  Front out;
  ASSERT_EQ(merge_loops(small, big, 0.1, out), LoopMerge::swallowed);
  EXPECT_EQ(out.name, "small");  // a's name, b's markers
  EXPECT_EQ(out.x, big.x);
  EXPECT_EQ(out.y, big.y);
  ASSERT_EQ(merge_loops(big, small, 0.1, out), LoopMerge::swallowed);
  EXPECT_EQ(out.name, "big");
  EXPECT_EQ(out.x, big.x);
}

TEST(CrackLoops, CloseLoopsAreBridged) {
  const double gap = 0.3, spacing = 0.1;
  const Front a = crack_loop("a", "p", 0, 0, 1, spacing), b = crack_loop("b", "p", 2 + gap, 0.05, 1, spacing);
  Front out;
  ASSERT_EQ(merge_loops(a, b, 0.5, out), LoopMerge::bridged);
  ASSERT_EQ(out.size(), a.size() + b.size());
  EXPECT_EQ(self_intersections(out), 0);
  const double strip = polygon_area(out) - polygon_area(a) - polygon_area(b);
  std::printf("bridged: strip area %.4e (gap %.2f spacing %.2f)\n", strip, gap, spacing);
  EXPECT_GT(strip, 0.0);
  EXPECT_LT(strip, (gap + spacing) * spacing);
}

TEST(CrackLoops, FarLoopsStayApart) {
  const Front a = crack_loop("a", "p", 0, 0, 1, 0.1), b = crack_loop("b", "p", 2.6, 0, 1, 0.1);
  Front out;
  out.name = "untouched";
  EXPECT_EQ(merge_loops(a, b, 0.5, out), LoopMerge::none);
  EXPECT_EQ(out.name, "untouched");
  EXPECT_TRUE(out.x.empty());
}

TEST(CrackLoops, RowOfFailedVerticesMergesIntoOneLoop) {
  // Loops of radius 0.55 h around 6 failed vertices h apart: each overlaps its neighbours.
  const double h = 1e-3, r = 0.55 * h;
  for (int level = 0; level < 2; ++level) {
    const double spacing = h / (4 << level);
    std::vector<Front> cracks;
    for (int k = 0; k < 6; ++k)
      cracks.push_back(crack_loop("crack" + std::to_string(k), "plate", 0.01 + k * h, 0.02, r, spacing));
    const std::size_t n = cracks[0].size();
    EXPECT_EQ(merge_all(cracks, 0.25 * h), 5);
    ASSERT_EQ(cracks.size(), 1u);
    const Front& u = cracks[0];
    EXPECT_EQ(u.name, "crack0");
    EXPECT_EQ(self_intersections(u), 0);
    // The union of polygons inscribed in the disks lies between the unions of the disks of
    // radius r cos(pi / n) and r; the links across the 10 crossings fill a little more.
    const double lo = row_union_area(6, r * std::cos(kPi / n), h), hi = row_union_area(6, r, h);
    const double area = polygon_area(u);
    std::printf("row: %zu markers a loop, merged %zu, area / union %.5f (bounds %.5f 1)\n", n,
                u.size(), area / hi, lo / hi);
    EXPECT_GT(area, lo);
    EXPECT_LT(area, hi);
    for (int k = 0; k < 6; ++k) EXPECT_TRUE(point_inside(u, 0.01 + k * h, 0.02)) << k;
  }
}
