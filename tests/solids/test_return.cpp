// Radial return lands on the yield surface; the Jaumann terms rotate a stressed block
// objectively.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "solve/materials/radial_return.hpp"
#include "solve/materials/strength/johnson_cook.hpp"
#include "solve/materials/strength/linear_hardening.hpp"
#include "solve/materials/strength/perfectly_plastic.hpp"
#include "tests/solids/helpers.hpp"

using namespace crater;
using namespace crater::materials;

namespace {

void expect_on_surface(const Strength& m, double sigma_trial, double G, YieldState st,
                       double dt) {
  const ReturnResult r = radial_return(sigma_trial, G, m, st, dt);
  ASSERT_TRUE(r.plastic) << m.name();
  YieldState after = st;
  after.eps_p += r.dep;
  after.rate = r.dep / dt;
  EXPECT_NEAR(r.scale * sigma_trial, m.yield(after), 1e-9 * m.yield(after)) << m.name();
  EXPECT_NEAR(r.dep, (sigma_trial - r.scale * sigma_trial) / (3 * G), 1e-12) << m.name();
  EXPECT_GT(r.scale, 0.0);
  EXPECT_LT(r.scale, 1.0);
}

}  // namespace

TEST(RadialReturn, LandsOnTheYieldSurfaceOfEveryModel) {
  const double G = 28.6e9, dt = 1e-8;
  PerfectlyPlastic pp(0.26e9);
  LinearHardening lh(1.9e9, LinearHardening::plastic_modulus(204e9, 15e9));
  JohnsonCook jl({90e6, 292e6, 0.31, 0.025, 1.09, 1.0, 293, 1356, 0}, JohnsonCook::Rate::log);
  JohnsonCook jp({490e6, 807e6, 0.73, 0.0114, 0.94, 5e-4, 293, 1800, 1}, JohnsonCook::Rate::power);
  expect_on_surface(pp, 0.4e9, G, {}, dt);
  expect_on_surface(lh, 2.5e9, G, {0.01, 0, 293, 0}, dt);
  expect_on_surface(jl, 0.5e9, G, {0.05, 0, 400, 0}, dt);
  expect_on_surface(jl, 0.5e9, G, {0.0, 0, 293, 0}, dt);  // n < 1: infinite slope at 0
  expect_on_surface(jp, 1.5e9, G, {0.1, 0, 350, 0.1}, dt);
  // Inside the surface nothing happens.
  EXPECT_FALSE(radial_return(0.2e9, G, pp, {}, dt).plastic);
}

// Johnson-Cook's own return (Halley on the analytic derivatives, JohnsonCook::plastic_increment)
// against the bracketed Illinois iteration, over both rate forms, plastic strains from 0
// (infinite hardening slope) up, temperatures to near melt, damage, time steps from 0 to
// 1e-6 s and trial stresses from 1e-9 to 10 times the static yield above it. The Illinois
// result is good to its tolerance 1e-13 of sigma_trial / 3G; measured: the two differ by
// 9.7e-15 of it at most, the Halley result lies on the surface to 2.0e-15 relative, in 5
// iterations at most.
TEST(RadialReturn, JohnsonCookOwnReturnMatchesTheBracketedIteration) {
  const double G = 28.6e9;
  const JohnsonCook models[] = {
      {{150e6, 170e6, 0.34, 0.015, 1.03, 1.0, 293, 923, 0}, JohnsonCook::Rate::power},      // al1100
      {{490e6, 807e6, 0.73, 0.0114, 0.94, 5e-4, 293, 1800, 1}, JohnsonCook::Rate::power},   // weldox460e
      {{90e6, 292e6, 0.31, 0.025, 1.09, 1.0, 293, 1356, 0}, JohnsonCook::Rate::log},        // copper
      {{90e6, 292e6, 1.0, 0.0, 1.09, 1.0, 293, 1356, 0}, JohnsonCook::Rate::log}};          // n = 1, no rate
  double worst = 0.0, off_surface = 0.0;
  int most = 0, cases = 0;
  for (const auto& m : models)
    for (double ep : {0.0, 1e-4, 1e-2, 0.3})
      for (double T : {293.0, 400.0, 850.0})
        for (double D : {0.0, 0.2})
          for (double dt : {0.0, 1e-10, 1e-8, 1e-6})
            for (double over : {1e-9, 1e-6, 1e-3, 0.1, 1.0, 10.0}) {
              const YieldState st{ep, 0.0, T, D, 0.0};
              const double sigma = m.yield(st) * (1.0 + over);
              const ReturnResult a = radial_return(sigma, G, m, st, dt);
              const ReturnResult b = radial_return_bracketed(sigma, G, m, st, dt);
              ASSERT_TRUE(a.plastic && b.plastic);
              const double scale = sigma / (3.0 * G);
              EXPECT_NEAR(a.dep, b.dep, 1e-13 * scale) << m.name() << " eps_p " << ep << " T " << T
                                                        << " D " << D << " dt " << dt << " over " << over;
              worst = std::max(worst, std::fabs(a.dep - b.dep) / scale);
              YieldState after = st;
              after.eps_p += a.dep;
              after.rate = dt > 0.0 ? a.dep / dt : 0.0;
              off_surface = std::max(off_surface, std::fabs(a.yield - m.yield(after)) / a.yield);
              most = std::max(most, a.iterations);
              ++cases;
            }
  EXPECT_LT(off_surface, 1e-14);
  EXPECT_LE(most, 6);
  std::printf("%d returns: largest difference %.3g of sigma_trial / 3G, off the surface %.3g, at most %d iterations\n",
              cases, worst, off_surface, most);
}

// The vectorised block return (johnson_cook.cpp) against the point-by-point one, with
// elastic points, melted points (k = 0: the point-by-point fallback) and trial stresses from
// 1e-9 to 10 above the yield in one block of 1728 points per model and time step.
TEST(RadialReturn, JohnsonCookBlockReturnIsThePointByPointOne) {
  const double G = 28.6e9;
  const JohnsonCook models[] = {
      {{150e6, 170e6, 0.34, 0.015, 1.03, 1.0, 293, 923, 0}, JohnsonCook::Rate::power},
      {{490e6, 807e6, 0.73, 0.0114, 0.94, 5e-4, 293, 1800, 1}, JohnsonCook::Rate::power},
      {{90e6, 292e6, 0.31, 0.025, 1.09, 1.0, 293, 1356, 0}, JohnsonCook::Rate::log},
      {{90e6, 292e6, 1.0, 0.0, 1.09, 1.0, 293, 1356, 0}, JohnsonCook::Rate::log}};
  double worst = 0.0, worst_scale = 0.0;
  int fallbacks = 0, plastic = 0;
  for (const auto& m : models)
    for (double dt : {0.0, 1e-10, 1e-8, 1e-6}) {
      test::ReturnPoints pts;
      for (double e : {0.0, 1e-4, 1e-2, 0.3})
        for (double t : {293.0, 850.0, 2000.0})  // 2000 K: above both melt temperatures
          for (double d : {0.0, 0.2, 1.0})
            for (double over : {-0.5, 1e-9, 1e-6, 1e-3, 0.1, 1.0, 10.0, -1e-12}) {
              const double y = m.yield(YieldState{e, 0.0, t, d, 0.0});
              pts.add(y > 0.0 ? y * (1.0 + over) : 1e8 * (2.0 + over), e, t, d, 0.0);
            }
      pts.run(m, G, dt);
      for (int k = 0; k < pts.size(); ++k) {
        const double sigma = pts.sigma[k], T = pts.T[k];
        const ReturnResult r = radial_return(sigma, G, m, YieldState{pts.ep[k], 0.0, T, pts.D[k], 0.0}, dt);
        ASSERT_EQ(pts.plastic[k], int(r.plastic)) << m.name() << " point " << k;
        const double unit = sigma / (3.0 * G);
        EXPECT_NEAR(pts.dep[k], r.dep, 1e-13 * unit) << m.name() << " point " << k << " dt " << dt;
        EXPECT_NEAR(pts.scale[k], r.scale, 1e-12) << m.name() << " point " << k << " dt " << dt;
        EXPECT_NEAR(pts.yield[k], r.yield, 1e-12 * sigma) << m.name() << " point " << k;
        worst = std::max(worst, std::fabs(pts.dep[k] - r.dep) / unit);
        worst_scale = std::max(worst_scale, std::fabs(pts.scale[k] - r.scale));
        plastic += r.plastic;
        fallbacks += r.plastic && m.thermal_factor(T) == 0.0;
      }
    }
  EXPECT_GT(fallbacks, 0);  // the melted points went through the fallback
  std::printf("%d plastic returns (%d melted): largest difference %.3g of sigma_trial / 3G, "
              "%.3g in the scale\n", plastic, fallbacks, worst, worst_scale);
}

// The closed-form block returns (linear_return.cpp) are the point-by-point ones, bit for bit
// (the same operations), elastic and plastic points together.
TEST(RadialReturn, LinearBlockReturnsAreThePointByPointOnes) {
  const double G = 80e9;
  const PerfectlyPlastic pp(0.26e9);
  const LinearHardening lh(1.9e9, LinearHardening::plastic_modulus(204e9, 15e9));
  for (const Strength* m : {static_cast<const Strength*>(&pp), static_cast<const Strength*>(&lh)}) {
    test::ReturnPoints pts;
    for (double e : {0.0, 1e-3, 0.2})
      for (double over : {-0.5, 0.0, 1e-9, 1e-3, 1.0, 100.0})
        pts.add(m->yield(YieldState{e, 0.0, 293.0, 0.0, 0.0}) * (1.0 + over), e, 293.0, 0.0, 0.0);
    pts.run(*m, G, 1e-8);
    int plastic = 0;
    for (int k = 0; k < pts.size(); ++k) {
      const ReturnResult r = radial_return(pts.sigma[k], G, *m, YieldState{pts.ep[k], 0.0, 293.0, 0.0, 0.0}, 1e-8);
      EXPECT_EQ(pts.plastic[k], int(r.plastic)) << m->name() << " point " << k;
      EXPECT_EQ(pts.dep[k], r.dep) << m->name() << " point " << k;
      EXPECT_EQ(pts.scale[k], r.scale) << m->name() << " point " << k;
      EXPECT_EQ(pts.yield[k], r.yield) << m->name() << " point " << k;
      plastic += r.plastic;
    }
    EXPECT_EQ(plastic, 12) << m->name();  // 4 of the 6 trial stresses per eps_p are above the yield
  }
}

TEST(RadialReturn, SolidCorrectScalesTheDeviatorOntoTheSurface) {
  PhysicsRequest req;
  req.plastic_strain = true;
  auto solid = test::library_solid("verification_al", req);
  const Layout& L = solid->layout();
  test::OnePoint p;
  p.U[0] = 2790;
  p.U[L.sxx] = -0.3e9, p.U[L.syy] = 0.1e9, p.U[L.sxy] = 0.12e9;
  p.Ux[L.sxx] = 1e12, p.Ux[L.syy] = -3e11;
  const double se = equivalent_stress(-0.3e9, 0.1e9, 0.12e9);
  ASSERT_GT(se, 0.26e9);
  solid->correct(1, p.mu, p.mx, p.my, 1e-9);
  EXPECT_NEAR(equivalent_stress(p.U[L.sxx], p.U[L.syy], p.U[L.sxy]), 0.26e9, 1.0);
  const double k = 0.26e9 / se;
  EXPECT_NEAR(p.U[L.sxx], -0.3e9 * k, 1.0);  // radial: the direction is kept
  EXPECT_NEAR(p.U[L.sxy], 0.12e9 * k, 1.0);
  EXPECT_NEAR(p.U[L.ep], (se - 0.26e9) / (3 * 28.6e9), 1e-15);
  EXPECT_NEAR(p.Ux[L.sxx], 1e12 * k, 1e-3);  // derivatives scaled by the same factor
}

// A block in rigid rotation, u = -w y, v = w x: D = 0, Omega = -w, so the stress only
// rotates. Integrated by RK4 from the Physics' sources, s must stay R(wt) s0 R^T(wt).
TEST(Objectivity, RigidRotationKeepsTheEquivalentStressAndRotatesTheTensor) {
  auto solid = test::library_solid("verification_al");
  const Layout& L = solid->layout();
  const double w = 1e5, rho = 2790;
  const double s0[3] = {1.2e8, -0.5e8, 0.3e8};
  auto rate = [&](const double* s, double* ds) {
    test::OnePoint p;
    p.U[0] = rho;
    p.U[3] = 0.0;
    p.U[L.sxx] = s[0], p.U[L.syy] = s[1], p.U[L.sxy] = s[2];
    p.Ux[2] = rho * w;   // (rho v)_x
    p.Uy[1] = -rho * w;  // (rho u)_y
    SourceSetting set;
    solid->sources(p.row(), p.ps, set);
    ds[0] = p.S[L.sxx], ds[1] = p.S[L.syy], ds[2] = p.S[L.sxy];
  };
  const double theta = std::acos(-1.0) / 4;  // an eighth of a turn tells the direction
  const int n = 2000;
  const double dt = theta / w / n;
  double s[3] = {s0[0], s0[1], s0[2]};
  for (int k = 0; k < n; ++k) {
    double k1[3], k2[3], k3[3], k4[3], t[3];
    rate(s, k1);
    for (int c = 0; c < 3; ++c) t[c] = s[c] + 0.5 * dt * k1[c];
    rate(t, k2);
    for (int c = 0; c < 3; ++c) t[c] = s[c] + 0.5 * dt * k2[c];
    rate(t, k3);
    for (int c = 0; c < 3; ++c) t[c] = s[c] + dt * k3[c];
    rate(t, k4);
    for (int c = 0; c < 3; ++c) s[c] += dt / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
  }
  const double c = std::cos(theta), sn = std::sin(theta);
  const double xx = c * c * s0[0] + sn * sn * s0[1] - 2 * sn * c * s0[2];
  const double yy = sn * sn * s0[0] + c * c * s0[1] + 2 * sn * c * s0[2];
  const double xy = sn * c * (s0[0] - s0[1]) + (c * c - sn * sn) * s0[2];
  EXPECT_NEAR(s[0], xx, 1e-6 * 1e8);
  EXPECT_NEAR(s[1], yy, 1e-6 * 1e8);
  EXPECT_NEAR(s[2], xy, 1e-6 * 1e8);
  EXPECT_NEAR(equivalent_stress(s[0], s[1], s[2]), equivalent_stress(s0[0], s0[1], s0[2]),
              1e-9 * 1e8);
}

// Johnson-Cook copper through the solid's correct(): the state carries eps_p and T, the
// return lands on sigma_y(eps_p + d, d/dt, T) and T rises by 0.9 sigma_y d / (rho C).
TEST(RadialReturn, PlasticWorkHeatsTheTemperature) {
  auto solid = test::library_solid("ofhc_copper");
  const Layout& L = solid->layout();
  ASSERT_GE(L.T, 0);
  ASSERT_GE(L.ep, 0);
  test::OnePoint p;
  const double rho = 8960, dt = 1e-8, T0 = 400;
  p.U[0] = rho;
  p.U[L.sxx] = -0.4e9, p.U[L.syy] = 0.2e9;
  p.U[L.ep] = 0.05;
  p.U[L.T] = T0;
  solid->correct(1, p.mu, p.mx, p.my, dt);
  const double dep = p.U[L.ep] - 0.05;
  ASSERT_GT(dep, 0.0);
  const double y = solid->strength()->yield({0.05 + dep, dep / dt, T0, 0.0});
  EXPECT_NEAR(equivalent_stress(p.U[L.sxx], p.U[L.syy], p.U[L.sxy]), y, 1e-6 * y);
  EXPECT_NEAR(p.U[L.T] - T0, 0.9 * y * dep / (rho * 383.0), 1e-9);
}
