// Front tracker: options, reseeding invariants, determinism, open fronts, fields.
#include <cmath>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/levelset.hpp"
#include "solve/interfaces/front_tracker.hpp"
#include "solve/interfaces/shapes.hpp"

using namespace crater;

namespace {
Grid unit_grid(int n) {
  Grid g;
  g.cells = {n, n};
  return g;
}
}  // namespace

TEST(Tracker, BadOptionsAndFieldsAreInputErrors) {
  FrontTrackingOptions o;
  o.interpolation = "quintic";
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.insert_above = 0.4;
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.projection = "brute";
  EXPECT_THROW(FrontTracker(unit_grid(10), o), InputError);
  VelocityFieldSpec s;
  s.type = "vortex";
  EXPECT_THROW(make_velocity_field(s), InputError);
  s.type = "deformation";
  EXPECT_THROW(make_velocity_field(s), InputError);  // period missing
}

TEST(Tracker, TranslationAndBackIsExactUpToRoundOff) {
  const Grid g = unit_grid(32);
  FrontTracker ft(g, {});
  VelocityFieldSpec s;
  s.type = "translation";
  s.velocity = {0.3, -0.2};
  s.reverse_at = 1.0;
  auto u = make_velocity_field(s);
  std::vector<Front> fr{circle_front("c", 0.5, 0.5, 0.2, ft.marker_spacing())};
  const Front start = fr[0];
  const int n = 40;
  const double dt = 1.0 / n;
  for (int k = 0; k < 2 * n; ++k) ft.advance(fr, *u, k * dt, dt);
  ASSERT_EQ(fr[0].size(), start.size());
  for (std::size_t k = 0; k < start.size(); ++k) {
    EXPECT_NEAR(fr[0].x[k], start.x[k], 1e-12);
    EXPECT_NEAR(fr[0].y[k], start.y[k], 1e-12);
  }
}

TEST(Tracker, ReseedKeepsSpacingWithinBoundsAndTipsFixed) {
  const Grid g = unit_grid(50);
  FrontTrackingOptions o;
  o.insertion = "spline";
  FrontTracker ft(g, o);
  const double d = ft.marker_spacing();
  Front crack = segment_front("crack", 0.3, 0.5, 0.7, 0.5, d);
  // Stretch the crack unevenly: links grow up to 8 d, some shrink below 0.25 d.
  for (std::size_t k = 0; k < crack.size(); ++k) {
    const double s = (crack.x[k] - 0.3) / 0.4;
    crack.x[k] = 0.3 + 0.4 * s * s * s;
  }
  const double x0 = crack.x.front(), xn = crack.x.back();
  crack.attributes.push_back({"damage", std::vector<double>(crack.size(), 0.5)});
  ft.reseed(crack);
  ft.reseed(crack);
  EXPECT_EQ(crack.x.front(), x0);
  EXPECT_EQ(crack.x.back(), xn);
  EXPECT_EQ(crack.attributes[0].second.size(), crack.size());
  for (std::size_t k = 0; k + 1 < crack.size(); ++k) {
    const double r = std::hypot(crack.x[k + 1] - crack.x[k], crack.y[k + 1] - crack.y[k]);
    EXPECT_LE(r, 3.0 * d * (1 + 1e-12));
    EXPECT_NEAR(crack.y[k], 0.5, 1e-15);  // a straight crack stays straight
    EXPECT_EQ(crack.attributes[0].second[k], 0.5);
  }
}

TEST(Tracker, SplineInsertionStaysOnTheCircle) {
  const Grid g = unit_grid(50);
  for (const char* ins : {"midpoint", "spline"}) {
    FrontTrackingOptions o;
    o.insertion = ins;
    o.insert_above = 1.5;
    FrontTracker ft(g, o);
    Front f = circle_front("c", 0.5, 0.5, 0.02, 2 * ft.marker_spacing());
    ft.reseed(f);
    double err = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
      err = std::max(err, std::fabs(std::hypot(f.x[k] - 0.5, f.y[k] - 0.5) - 0.02));
    const double l = 2 * ft.marker_spacing();  // old link length (about)
    if (std::string(ins) == "midpoint") {
      EXPECT_NEAR(err, l * l / (8 * 0.02), 0.2 * err);
    }
    else EXPECT_LT(err, 0.05 * l * l / (8 * 0.02));
  }
}

TEST(Tracker, DeterministicAndThreadIndependent) {
  const Grid g = unit_grid(50);
  VelocityFieldSpec s;
  s.type = "single_vortex";
  s.reverse_at = 0.5;
  auto u = make_velocity_field(s);
  std::vector<Front> a{circle_front("c", 0.5, 0.75, 0.15, 0.005)}, b = a;
  FrontTrackingOptions o;
  o.insertion = "spline";
  FrontTracker t1(g, o);
  o.threads = 2;
  FrontTracker t2(g, o);
  for (int k = 0; k < 50; ++k) {
    t1.advance(a, *u, k * 0.02, 0.02);
    t2.advance(b, *u, k * 0.02, 0.02);
  }
  ASSERT_EQ(a[0].size(), b[0].size());
  for (std::size_t k = 0; k < a[0].size(); ++k) {
    EXPECT_EQ(a[0].x[k], b[0].x[k]);
    EXPECT_EQ(a[0].y[k], b[0].y[k]);
  }
}

TEST(Tracker, NodeArraysMatchTheFieldOverload) {
  const Grid g = unit_grid(40);
  VelocityFieldSpec s;
  s.type = "single_vortex";
  auto u = make_velocity_field(s);
  FrontTracker ft(g, {});
  std::vector<double> nu(g.node_count()), nv(g.node_count());
  for (int j = -g.ghost; j <= g.cells[1] + g.ghost; ++j)
    for (int i = -g.ghost; i <= g.cells[0] + g.ghost; ++i) {
      const auto w = u->at(g.xn(i), g.yn(j), 0);
      nu[g.node(i, j)] = w[0];
      nv[g.node(i, j)] = w[1];
    }
  std::vector<Front> a{circle_front("c", 0.5, 0.75, 0.15, 0.005)}, b = a;
  for (int k = 0; k < 20; ++k) {
    ft.advance(a, *u, k * 0.01, 0.01);
    ft.advance(b, nu, nv, 0.01);
  }
  ASSERT_EQ(a[0].size(), b[0].size());
  for (std::size_t k = 0; k < a[0].size(); ++k) EXPECT_EQ(a[0].x[k], b[0].x[k]);
  EXPECT_THROW(ft.advance(b, std::vector<double>(3), nv, 0.01), InputError);
}

TEST(Tracker, StableDtBoundedWhereFieldVanishes) {
  const Grid g = unit_grid(64);
  VelocityFieldSpec s;
  s.type = "single_vortex_cosine";
  s.period = 8;
  auto u = make_velocity_field(s);
  FrontTracker ft(g, {});
  EXPECT_NEAR(ft.stable_dt(*u, 4.0), ft.stable_dt(*u, 0.0), 1e-15);
  EXPECT_NEAR(u->max_speed(4.0), 0.0, 1e-12);
  EXPECT_GT(ft.stable_dt(*u, 0.0), 0.5 * g.hmin() / 1.0001);
}
