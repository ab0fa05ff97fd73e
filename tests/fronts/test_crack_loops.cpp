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

// Area where inside(x, y) holds in the square [-half, half]^2, from a 1000^2 lattice of
// cell centres (cells of ~5e-3): 1.6e-4 off the area of the 5-loop chain (length 13).
template <class Inside>
double sampled_area(Inside inside, double half) {
  const int n = 1000;
  const double w = 2 * half / n;
  long count = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) count += inside(-half + (i + 0.5) * w, -half + (j + 0.5) * w);
  return count * w * w;
}
const double kSampling = 1e-3;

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

TEST(CrackLoops, ChainAcrossTheAxisMergesLikeAnyOther) {
  // The first loop sits on the axis (markers at x < 0: the crack's mirror image there);
  // the same chain shifted off the axis must merge into the same outline, shifted.
  const double h = 1e-3, r = 0.55 * h, shift = 7 * h;
  std::vector<Front> on_axis, off_axis;
  for (int k = 0; k < 3; ++k) {
    on_axis.push_back(crack_loop("c" + std::to_string(k), "plate", k * h, 0.02, r, h / 8));
    off_axis.push_back(crack_loop("c" + std::to_string(k), "plate", shift + k * h, 0.02, r, h / 8));
  }
  EXPECT_EQ(merge_all(on_axis, 0.25 * h), 2);
  EXPECT_EQ(merge_all(off_axis, 0.25 * h), 2);
  ASSERT_EQ(on_axis.size(), 1u);
  ASSERT_EQ(off_axis.size(), 1u);
  const Front &u = on_axis[0], &v = off_axis[0];
  ASSERT_EQ(u.size(), v.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    EXPECT_NEAR(u.x[k] + shift, v.x[k], 1e-15) << k;
    EXPECT_NEAR(u.y[k], v.y[k], 1e-15) << k;
  }
  EXPECT_LT(*std::min_element(u.x.begin(), u.x.end()), -0.5 * h);
  EXPECT_NEAR(polygon_area(u) / polygon_area(v), 1.0, 1e-9);
  EXPECT_TRUE(point_inside(u, -0.4 * h, 0.02));
  EXPECT_EQ(self_intersections(u), 0);
}

TEST(CrackLoops, KeptMarkersKeepTheirAttributes) {
  const double r = 1.0;
  Front a = crack_loop("a", "p", 0, 0, r, 0.1, {{"nucleation_time", 1.0}, {"label", 7}});
  Front b = crack_loop("b", "p", 1.2 * r, 0, r, 0.1, {{"label", 8}, {"nucleation_time", 2.0}});
  Front out;
  ASSERT_EQ(merge_loops(a, b, 0.1, out), LoopMerge::joined);
  ASSERT_EQ(out.attributes.size(), 2u);
  EXPECT_EQ(out.attributes[0].first, "nucleation_time");  // a's order
  EXPECT_EQ(out.attributes[1].first, "label");
  std::size_t from_a = 0, a_inside_b = 0;
  for (std::size_t k = 0; k < a.size(); ++k) a_inside_b += point_inside(b, a.x[k], a.y[k]);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const bool of_a = std::fabs(std::hypot(out.x[k], out.y[k]) - r) < 1e-12;
    from_a += of_a;
    EXPECT_EQ(out.attributes[0].second[k], of_a ? 1.0 : 2.0) << k;
    EXPECT_EQ(out.attributes[1].second[k], of_a ? 7.0 : 8.0) << k;
  }
  EXPECT_EQ(from_a, a.size() - a_inside_b);
  EXPECT_GT(a_inside_b, 0u);
  // Through merge_all, nucleation time k on the loop of vertex k.
  std::vector<Front> row;
  for (int k = 0; k < 4; ++k)
    row.push_back(crack_loop("c" + std::to_string(k), "p", k, 0, 0.55, 0.1, {{"nucleation_time", double(k)}}));
  ASSERT_EQ(merge_all(row, 0.2), 3);
  const Front& u = row[0];
  for (std::size_t m = 0; m < u.size(); ++m) {
    const double t = u.attributes[0].second[m];
    EXPECT_NEAR(std::hypot(u.x[m] - t, u.y[m]), 0.55, 1e-12) << m;  // on the circle of vertex t
  }
}

TEST(CrackLoops, DifferentAttributesThrow) {
  const Front a = crack_loop("first", "p", 0, 0, 1, 0.1, {{"nucleation_time", 1.0}});
  const Front b = crack_loop("second", "p", 1.2, 0, 1, 0.1, {{"damage", 1.0}});
  const Front c = crack_loop("third", "p", 1.2, 0, 1, 0.1);
  Front out;
  try {
    merge_loops(a, b, 0.1, out);
    FAIL() << "no error";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'first'"), std::string::npos) << what;
    EXPECT_NE(what.find("'second'"), std::string::npos) << what;
  }
  EXPECT_THROW(merge_loops(a, c, 0.1, out), RunError);
}

TEST(CrackLoops, MergeAllIsDeterministicAndKeepsOrder) {
  // Loops in no spatial order, plus one far away that stays alone in its place.
  const double xs[] = {3, 0, 5, 1, 100, 2, 4};
  std::vector<Front> cracks;
  for (int k = 0; k < 7; ++k)
    cracks.push_back(crack_loop("c" + std::to_string(k), "p", xs[k], 0, 0.55, 0.1, {{"nucleation_time", xs[k]}}));
  std::vector<Front> again = cracks;
  EXPECT_EQ(merge_all(cracks, 0.2), 5);
  EXPECT_EQ(merge_all(again, 0.2), 5);
  ASSERT_EQ(cracks.size(), 2u);
  EXPECT_EQ(cracks[0].name, "c0");
  EXPECT_EQ(cracks[1].name, "c4");
  EXPECT_EQ(cracks[0].x, again[0].x);
  EXPECT_EQ(cracks[0].y, again[0].y);
  EXPECT_EQ(cracks[0].attributes, again[0].attributes);
  EXPECT_EQ(self_intersections(cracks[0]), 0);
  EXPECT_NEAR(polygon_area(cracks[0]) / row_union_area(6, 0.55, 1.0), 1.0, 0.01);
}

TEST(CrackLoops, TwoHundredLoopsAlongALine) {
  // Timing figure (printed): 200 loops of 14 markers, overlapping (h apart) or bridged
  // (1.3 h apart: gap 0.2 h, merge distance 0.25 h).
  const double h = 1.0, r = 0.55 * h;
  for (const double pitch : {1.0, 1.3}) {
    std::vector<Front> cracks;
    for (int k = 0; k < 200; ++k)
      cracks.push_back(crack_loop("c" + std::to_string(k), "p", k * pitch * h, 0, r, h / 4));
    const auto t0 = std::chrono::steady_clock::now();
    const int merges = merge_all(cracks, 0.25 * h);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("merge_all: 200 loops %.1f h apart: %d merges, %zu markers, %.3f s\n", pitch,
                merges, cracks[0].size(), s);
    EXPECT_EQ(merges, 199);
    ASSERT_EQ(cracks.size(), 1u);
    EXPECT_EQ(self_intersections(cracks[0]), 0);
    EXPECT_GT(polygon_area(cracks[0]), 0.0);
  }
}

TEST(CrackLoops, CrossingChainsJoinAcrossFourCrossings) {
  // A horizontal and a vertical chain (a plus sign) cross at four points: each loses a
  // run of markers on either side, two arcs each, linked by the nearest-first-marker rule.
  std::vector<Front> h, v;
  for (int k = -2; k <= 2; ++k) {
    h.push_back(crack_loop("h" + std::to_string(k + 2), "p", k, 0, 0.55, 0.1));
    v.push_back(crack_loop("v" + std::to_string(k + 2), "p", 0.1, k + 0.05, 0.55, 0.1));
  }
  ASSERT_EQ(merge_all(h, 0.2), 4);
  ASSERT_EQ(merge_all(v, 0.2), 4);
  Front u;
  ASSERT_EQ(merge_loops(h[0], v[0], 0.2, u), LoopMerge::joined);
  EXPECT_EQ(self_intersections(u), 0);
  for (int k = -2; k <= 2; ++k) {
    EXPECT_TRUE(point_inside(u, k, 0)) << k;
    EXPECT_TRUE(point_inside(u, 0.1, k + 0.05)) << k;
  }
  const double sampled = sampled_area([&](double x, double y) {
    return point_inside(h[0], x, y) || point_inside(v[0], x, y);
  }, 2.6);
  EXPECT_NEAR(sampled_area([&](double x, double y) { return point_inside(h[0], x, y); }, 2.6),
              polygon_area(h[0]), kSampling);  // the sampler itself
  const double fill = polygon_area(u) - sampled;
  std::printf("plus: area - sampled union of the polygons %.2e\n", fill);
  // The union of the polygons plus the notches that the 4 links across the crossings fill:
  // triangles of two sides <= s, < s^2 / 2 each (measured 0.0084 in all).
  const double s = 2 * kPi * 0.55 / 35;
  EXPECT_GT(fill, -kSampling);
  EXPECT_LT(fill, 4 * 0.5 * s * s);
}

namespace {

// 12 loops of radius 0.55 on a circle of radius R (neighbours 0.99 apart), merged.
std::vector<Front> ring_of_loops(double R, double merge_distance, std::vector<Front>& seeds, int& merges) {
  std::vector<Front> ring;
  for (int k = 0; k < 12; ++k) {
    const double t = 2 * kPi * k / 12;
    ring.push_back(crack_loop("c" + std::to_string(k), "p", R * std::cos(t), R * std::sin(t), 0.55, 0.1));
  }
  seeds = ring;
  merges = merge_all(ring, merge_distance);
  return ring;
}

}  // namespace

TEST(CrackLoops, RingKeepsTheFragmentItCutsLoose) {
  // The last loop of the ring overlaps both ends of the chain of the other 11: their union
  // would enclose the disk inside the ring (about 6.5, far above merge_distance^2 = 0.04),
  // a piece of material cut loose. The loops stay apart and the disk stays material.
  const double R = 12 / (2 * kPi);
  std::vector<Front> seeds;
  int merges = 0;
  const std::vector<Front> ring = ring_of_loops(R, 0.2, seeds, merges);
  EXPECT_EQ(merges, 10);
  ASSERT_EQ(ring.size(), 2u);
  for (const Front& f : ring) {
    EXPECT_EQ(self_intersections(f), 0);
    EXPECT_FALSE(point_inside(f, 0, 0));
  }
  // Every seed's centre lies inside one of the two; their union is the seeds' union.
  for (int k = 0; k < 12; ++k) {
    const double t = 2 * kPi * k / 12;
    EXPECT_TRUE(point_inside(ring[0], R * std::cos(t), R * std::sin(t)) ||
                point_inside(ring[1], R * std::cos(t), R * std::sin(t))) << k;
  }
  const double half = R + 0.55;
  const double kept = sampled_area([&](double x, double y) {
    return point_inside(ring[0], x, y) || point_inside(ring[1], x, y);
  }, half);
  const double seeded = sampled_area([&](double x, double y) {
    for (const Front& f : seeds)
      if (point_inside(f, x, y)) return true;
    return false;
  }, half);
  std::printf("ring kept: union of the two %.5f, of the seeds %.5f\n", kept, seeded);
  // The 10 merges' crossings fill notches: < 2 x 10 s^2 / 2 (a sampled union, not the
  // outline: the two loops overlap; measured 0.023).
  const double s = 2 * kPi * 0.55 / 35;
  EXPECT_GT(kept - seeded, -kSampling);
  EXPECT_LT(kept - seeded, 20 * 0.5 * s * s + kSampling);
}

TEST(CrackLoops, RingWithinTheSliverLimitDropsTheHole) {
  // The same ring merged with merge_distance 3 (sliver limit 9, above the enclosed disk):
  // the last merge closes the ring and the disk becomes void with it.
  const double R = 12 / (2 * kPi), r = 0.55;
  std::vector<Front> seeds;
  int merges = 0;
  const std::vector<Front> ring = ring_of_loops(R, 3.0, seeds, merges);
  ASSERT_EQ(merges, 11);
  ASSERT_EQ(ring.size(), 1u);
  const Front& u = ring[0];
  EXPECT_EQ(self_intersections(u), 0);
  EXPECT_TRUE(point_inside(u, 0, 0));
  // The loops' union with the disk of radius R: the polygons and the hole they enclose.
  const double sampled = sampled_area([&](double x, double y) {
    if (std::hypot(x, y) < R) return true;
    for (int k = 0; k < 12; ++k)
      if (point_inside(seeds[k], x, y)) return true;
    return false;
  }, R + r);
  const double fill = polygon_area(u) - sampled;
  std::printf("ring: area %.5f, area - sampled union of polygons and hole %.2e\n", polygon_area(u), fill);
  // 12 outer crossings (the 12 inner ones went with the hole): < 12 s^2 / 2 (measured 0.0147).
  const double s = 2 * kPi * r / 35;
  EXPECT_GT(fill, -kSampling);
  EXPECT_LT(fill, 12 * 0.5 * s * s);
}

TEST(CrackLoops, ShallowOverlapThroughOneLink) {
  // A fine loop pokes 0.05 through the middle of a link of a coarse one (8 markers): no
  // marker of the coarse loop lies inside the fine one, so that link breaks the coarse
  // loop's outline and the union detours along the fine loop there.
  const Front a = crack_loop("a", "p", 0, 0, 1, 10.0);
  ASSERT_EQ(a.size(), 8u);
  const double t = kPi / 8, d = std::cos(t) + 0.15, rb = 0.2, sb = 0.02;
  const Front b = crack_loop("b", "p", d * std::cos(t), d * std::sin(t), rb, sb);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_FALSE(point_inside(b, a.x[k], a.y[k]));
  Front u;
  ASSERT_EQ(merge_loops(a, b, 0.1, u), LoopMerge::joined);
  EXPECT_EQ(self_intersections(u), 0);
  const double sampled = sampled_area([&](double x, double y) {
    return point_inside(a, x, y) || point_inside(b, x, y);
  }, 1.2);
  const double fill = polygon_area(u) - sampled;
  std::printf("shallow: area %.5f, area - sampled union of the polygons %.2e\n", polygon_area(u), fill);
  // Two filled notches, triangles of base <= a's link and height <= b's spacing (measured
  // 8.9e-4 in all).
  const double link = 2 * std::sin(kPi / 8);
  EXPECT_GT(fill, -kSampling);
  EXPECT_LT(fill, 2 * 0.5 * link * sb);
}

TEST(CrackLoops, SelfCrossingsCountAFoldedLoop) {
  // A simple loop: none. A thin crack (a 4 x 0.2 rectangle) whose upper face is pushed
  // 0.3 through the lower one over its middle: the face crosses the other twice. A figure
  // eight: once. Each against the brute-force count of every pair of links.
  const Front circle = crack_loop("c", "p", 0, 0, 1, 0.05);
  EXPECT_EQ(self_crossings(circle), 0);
  Front folded;
  folded.name = "f", folded.body = "p", folded.closed = true, folded.crack = true;
  for (int k = 0; k <= 40; ++k) folded.x.push_back(-2 + 0.1 * k), folded.y.push_back(-0.1);
  for (int k = 40; k >= 0; --k) {
    const double x = -2 + 0.1 * k;
    folded.x.push_back(x), folded.y.push_back(std::fabs(x) < 1 ? -0.2 : 0.1);
  }
  EXPECT_EQ(self_crossings(folded), 2);
  EXPECT_EQ(self_crossings(folded), self_intersections(folded));
  Front eight = folded;
  eight.x = {1, 1, -1, -1}, eight.y = {1, -1, 1, -1};
  EXPECT_EQ(self_crossings(eight), 1);
  EXPECT_EQ(self_crossings(eight), self_intersections(eight));
}
