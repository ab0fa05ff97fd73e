// Børvik's cumulative damage: p_f against hand-computed values, D growth in a constant-rate
// uniaxial plastic flow through the solid's return, the (1 - beta D) drop of the yield
// stress, the failure flag, the advection sign of D, and the registry's layout and checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/errors.hpp"
#include "helpers.hpp"
#include "solve/materials/damage/cumulative.hpp"
#include "solve/materials/radial_return.hpp"
#include "solve/materials/strength/johnson_cook.hpp"

using namespace crater;
using namespace crater::materials;

namespace {

// Weldox 460E (paper table 5; D_C, rate0 Borvik et al. 2001).
CumulativeDamageParams weldox_damage() {
  CumulativeDamageParams p;
  p.D1 = 0.0705, p.D2 = 1.732, p.D3 = -0.54, p.D4 = -0.015, p.D5 = 0.0;
  p.critical = 0.3, p.rate0 = 5e-4, p.T0 = 293.0, p.Tm = 1800.0;
  return p;
}

}  // namespace

TEST(Damage, FractureStrainHandValues) {
  const CumulativeDamage d(weldox_damage());
  // sigma* = 1/3 (uniaxial tension), rate 1000/s: [0.0705 + 1.732 e^-0.18](1 + 2e6)^-0.015
  // = 1.517188006 * 0.8044189 = 1.220461117.
  EXPECT_NEAR(d.fracture_strain({1.0 / 3.0, 1000.0, 293.0}), 1.220461117, 1e-9);
  // Quasi-static, same triaxiality: the rate factor is 1: 1.517188006.
  EXPECT_NEAR(d.fracture_strain({1.0 / 3.0, 0.0, 293.0}), 1.517188006, 1e-9);
  // Pure shear (sigma* = 0), static: D1 + D2 = 1.8025.
  EXPECT_NEAR(d.fracture_strain({0.0, 0.0, 293.0}), 1.8025, 1e-12);
  // Compression sigma* = -1 is more ductile: [0.0705 + 1.732 e^0.54] 0.8044189 = 2.447557013.
  EXPECT_NEAR(d.fracture_strain({-1.0, 1000.0, 293.0}), 2.447557013, 1e-9);
  // Temperature (D5 = 0.5, T = 800 K): times 1 + 0.5 (507/1507) -> 1.42576098. T does not
  // matter with the paper's D5 = 0, so T is then not carried for damage.
  CumulativeDamageParams p = weldox_damage();
  p.D5 = 0.5;
  const CumulativeDamage hot(p);
  EXPECT_NEAR(hot.fracture_strain({1.0 / 3.0, 1000.0, 800.0}), 1.42576098, 1e-8);
  EXPECT_NEAR(hot.fracture_strain({1.0 / 3.0, 1000.0, 200.0}), 1.220461117, 1e-9);  // T* < 0 -> 0
  EXPECT_TRUE(hot.uses_temperature());
  EXPECT_FALSE(d.uses_temperature());
  // The increment is D_C dep / p_f; none without plastic flow.
  EXPECT_NEAR(d.increment({1.0 / 3.0, 1000.0, 293.0}, 1e-3), 0.3e-3 / 1.220461117, 1e-13);
  EXPECT_EQ(d.increment({1.0 / 3.0, 1000.0, 293.0}, 0.0), 0.0);
}

// The vectorised block (cumulative.cpp) against increment() point by point: triaxialities
// -3 .. 3, rates 0 .. 1e7 /s, temperatures below T0 to near melt, elastic points (dep 0), and
// a p_f <= 0 (D5 < 0 near melt) that fails a point at once.
TEST(Damage, CumulativeBlockIsThePointByPointIncrement) {
  CumulativeDamageParams q = weldox_damage();
  for (double D5 : {0.0, 0.5, -1.5}) {
    q.D5 = D5;
    const CumulativeDamage d(q);
    std::vector<double> tx, rate, T, p, dep;
    for (double t : {-3.0, -1.0, 0.0, 1.0 / 3.0, 1.0, 3.0})
      for (double r : {0.0, 1e-3, 1.0, 1e3, 1e7})
        for (double temp : {200.0, 293.0, 900.0, 1790.0})
          for (double e : {0.0, 1e-9, 1e-3, 0.1}) {
            tx.push_back(t), rate.push_back(r), T.push_back(temp), p.push_back(0.0), dep.push_back(e);
          }
    const int n = int(tx.size());
    std::vector<double> inc(n);
    DamageBlock b;
    b.n = n, b.triaxiality = tx.data(), b.rate = rate.data(), b.T = T.data(), b.p = p.data();
    b.dep = dep.data(), b.increment = inc.data();
    d.increment_block(b);
    double worst = 0.0;
    for (int k = 0; k < n; ++k) {
      const double ref = d.increment({tx[k], rate[k], T[k]}, dep[k]);
      EXPECT_NEAR(inc[k], ref, 1e-14 * std::fabs(ref)) << "D5 " << D5 << " point " << k;
      if (ref != 0.0) worst = std::max(worst, std::fabs(inc[k] - ref) / std::fabs(ref));
    }
    std::printf("D5 %g: %d points, largest relative difference %.3g\n", D5, n, worst);
  }
}

// Uniaxial stress (s = sigma (2/3, -1/3, -1/3), p = -sigma/3, so sigma* = 1/3) driven at a
// constant plastic rate through Solid::correct: each half step the trial stress is set to
// sigma_y(eps_p + Delta, Delta/dt, T, D) + 3 G Delta, so that the return takes exactly
// d eps_p = Delta. Then D = D_C eps_p / p_f(1/3, Delta/dt) until D reaches D_C, where it
// stays and the point is flagged failed.
TEST(Damage, ConstantRateUniaxialFlowGrowsDAsEpsOverPf) {
  const auto solid = test::library_solid("weldox460e");
  ASSERT_TRUE(solid);
  const Layout& L = solid->layout();
  ASSERT_GE(L.D, 0);
  ASSERT_GE(L.T, 0);
  ASSERT_TRUE(solid->damage());
  const Strength& jc = *solid->strength();
  const double G = solid->constants().G, rho = 7850.0;
  const double dt = 1e-7, delta = 1e-4;  // 1000/s
  const double pf = 1.220461117, Dc = 0.3;
  test::OnePoint pt;
  double w[kMaxComponents] = {};
  w[0] = rho, w[L.T] = 293.0;
  double eps_p = 0.0, T = 293.0, D = 0.0;
  bool failed_seen = false;
  int steps = 0;
  for (; steps < 20000 && !failed_seen; ++steps) {
    YieldState next{eps_p + delta, delta / dt, T, D};
    const double sy = jc.yield(next);
    const double trial = sy + 3.0 * G * delta;
    w[3] = -sy / 3.0;  // p after the return: sigma_m = sigma_y / 3
    w[L.sxx] = 2.0 * trial / 3.0, w[L.syy] = -trial / 3.0, w[L.sxy] = 0.0;
    w[L.ep] = eps_p, w[L.T] = T, w[L.D] = D;
    solid->to_conserved(w, pt.U);
    solid->correct(1, pt.mu, pt.mx, pt.my, dt);
    ASSERT_NEAR(pt.U[L.ep] - eps_p, delta, 1e-10 * delta) << steps;
    eps_p = pt.U[L.ep], T = pt.U[L.T], D = pt.U[L.D];
    if (D < Dc) {
      ASSERT_NEAR(D, Dc * eps_p / pf, 1e-9 * D) << "step " << steps;
      ASSERT_FALSE(solid->failed(pt.U));
    } else {
      failed_seen = solid->failed(pt.U);
    }
  }
  // Failure where the accumulated strain reaches p_f, and D capped at D_C.
  ASSERT_TRUE(failed_seen);
  EXPECT_NEAR(eps_p, pf, 1.01 * delta);
  EXPECT_EQ(D, Dc);
  EXPECT_GT(T, 293.0);  // plastic heating ran alongside
}

// With beta = 1 the yield stress falls by (1 - D): the same trial stress is elastic for
// an undamaged point and plastic for a damaged one; with beta = 0 D does not matter.
TEST(Damage, YieldStressDropsWithBetaOne) {
  const auto solid = test::library_solid("weldox460e");
  const Layout& L = solid->layout();
  const Strength& jc = *solid->strength();
  // (490 + 807 * 0.2^0.73) MPa = 739.2444127 MPa static at eps_p = 0.2; D = 0.2 -> 591.3955302.
  EXPECT_NEAR(jc.yield({0.2, 0.0, 293.0, 0.0}), 739.2444127e6, 1.0);
  EXPECT_NEAR(jc.yield({0.2, 0.0, 293.0, 0.2}), 591.3955302e6, 1.0);
  auto trial_at = [&](double D, const Solid<MieGruneisen>& s) {
    test::OnePoint pt;
    double w[kMaxComponents] = {};
    w[0] = 7850.0, w[3] = 0.0;
    const double trial = 700e6;  // between the damaged and the undamaged yield stress
    w[L.sxx] = 2.0 * trial / 3.0, w[L.syy] = -trial / 3.0;
    w[L.ep] = 0.2, w[L.T] = 293.0, w[L.D] = D;
    s.to_conserved(w, pt.U);
    s.correct(1, pt.mu, pt.mx, pt.my, 1e-7);
    return equivalent_stress(pt.U[L.sxx], pt.U[L.syy], pt.U[L.sxy]);
  };
  EXPECT_NEAR(trial_at(0.0, *solid), 700e6, 1e-3);  // elastic: untouched
  const double returned = trial_at(0.2, *solid);
  // Returned onto the damaged surface (static 591.4 MPa times a rate factor >= 1).
  EXPECT_LT(returned, 700e6 * 0.99);
  EXPECT_GT(returned, 591.3955302e6);
  std::string text = library_material_text("weldox460e");
  const auto pos = text.find("damage_coupling = 1");
  ASSERT_NE(pos, std::string::npos) << text;
  text.replace(pos, std::string("damage_coupling = 1").size(), "damage_coupling = 0");
  const auto s0 = std::dynamic_pointer_cast<const Solid<MieGruneisen>>(
      make_physics(parse_material_models("w0", text)));
  ASSERT_TRUE(s0);
  EXPECT_NEAR(trial_at(0.2, *s0), 700e6, 1e-3);  // beta = 0: D carried, no drop
  ASSERT_TRUE(s0->damage());
}

// D is a material scalar like eps_p and T: S_D = D d undoes the conservative flux u D
// (dD/dt + u.grad D = 0 away from plastic flow).
TEST(Damage, AdvectionSourceIsDTimesDivergence) {
  const auto solid = test::library_solid("weldox460e");
  const Layout& L = solid->layout();
  test::OnePoint pt;
  double w[kMaxComponents] = {};
  w[0] = 7850.0, w[1] = 10.0, w[3] = 1e8, w[L.T] = 300.0, w[L.ep] = 0.1, w[L.D] = 0.05;
  solid->to_conserved(w, pt.U);
  // rho_x = 0, (rho u)_x = rho * 1e3 -> u_x = 1e3/s; (rho v)_y = rho * 500 -> v_y = 500/s.
  pt.Ux[1] = 7850.0 * 1e3;
  pt.Uy[2] = 7850.0 * 500.0;
  solid->sources(pt.row(), pt.ps, SourceSetting{false});
  EXPECT_NEAR(pt.S[L.D], 0.05 * 1500.0, 1e-9);
  EXPECT_NEAR(pt.S[L.ep], 0.1 * 1500.0, 1e-9);
  double F[kMaxComponents], G[kMaxComponents];
  solid->flux(solid->local(pt.U), pt.U, F, G);
  EXPECT_NEAR(F[L.D], 10.0 * 0.05, 1e-12);
}

TEST(Damage, RegistryCarriesDOnlyWhereAMaterialHasIt) {
  const auto w = parse_material_models("w", library_material_text("weldox460e"));
  ASSERT_TRUE(w.damage_model);
  EXPECT_EQ(w.damage_model->name(), "cumulative");
  EXPECT_TRUE(w.layout.damage);
  EXPECT_EQ(w.layout.n, 10);  // rho, rho_u, rho_v, E, s x3, eps_p, T, D
  EXPECT_EQ(w.layout.conserved_names().back(), "D");
  const auto* c = dynamic_cast<const CumulativeDamage*>(w.damage_model.get());
  ASSERT_TRUE(c);
  EXPECT_EQ(c->params().rate0, 5e-4);  // shared with the Johnson-Cook power form
  EXPECT_EQ(c->critical(), 0.3);
  // Void growth (al1100) is named but off by default (enabled = false): no D, no xi.
  const auto a = parse_material_models("a", library_material_text("al1100"));
  EXPECT_EQ(a.damage, "void_growth");
  EXPECT_FALSE(a.damage_model);
  EXPECT_FALSE(a.layout.damage);
  EXPECT_FALSE(parse_material_models("c", library_material_text("ofhc_copper")).layout.damage);
}

static std::string damage_error(const std::string& strength, const std::string& damage) {
  const std::string text = "density = 7850\nshear_modulus = 75e9\nmelt_temperature = 1800\n"
                           "specific_heat = 452\n[eos]\nmodel = 'mie_gruneisen'\nc0 = 4570\ns = 1.92\ngamma0 = 1.16\n" +
                           strength + "[damage]\n" + damage;
  try {
    parse_material_models("m", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Damage, RegistryChecksTheDamageTable) {
  const std::string jc = "[strength]\nmodel = 'johnson_cook_power'\nA = 490e6\nB = 807e6\n"
                         "n = 0.73\nc = 0.0114\nm = 0.94\nreference_rate = 5e-4\n";
  const std::string ok = "model = 'cumulative'\nD1 = 0.0705\nD2 = 1.732\nD3 = -0.54\n"
                         "D4 = -0.015\ncritical_damage = 0.3\n";
  EXPECT_EQ(damage_error(jc, ok), "");
  std::string e = damage_error(jc, "model = 'cumulativ'\n");
  EXPECT_NE(e.find("materials.m.damage.model"), std::string::npos) << e;
  EXPECT_NE(e.find("cumulative"), std::string::npos) << e;
  e = damage_error(jc, ok + "D6 = 1\n");
  EXPECT_NE(e.find("materials.m.damage.D6"), std::string::npos) << e;
  e = damage_error(jc, "model = 'cumulative'\nD1 = 0.0705\nD2 = 1.732\nD3 = -0.54\nD4 = -0.015\n");
  EXPECT_NE(e.find("critical_damage"), std::string::npos) << e;
  e = damage_error(jc, ok + "D5 = 0.5\nreference_temperature = 2000\n");
  EXPECT_NE(e.find("melt_temperature"), std::string::npos) << e;
  e = damage_error("", ok);  // a fluid has no plastic flow to damage it
  EXPECT_NE(e.find("strength"), std::string::npos) << e;
  // No reference rate anywhere: named.
  e = damage_error("[strength]\nmodel = 'perfectly_plastic'\nyield_stress = 1e9\n", ok);
  EXPECT_NE(e.find("reference_rate"), std::string::npos) << e;
  // D5 != 0 makes the solid carry T even with a rate-independent strength.
  const std::string pp = "[strength]\nmodel = 'perfectly_plastic'\nyield_stress = 1e9\n";
  const auto m = parse_material_models(
      "m", "density = 7850\nshear_modulus = 75e9\nmelt_temperature = 1800\nspecific_heat = 452\n"
           "[eos]\nmodel = 'mie_gruneisen'\nc0 = 4570\ns = 1.92\ngamma0 = 1.16\n" + pp +
           "[damage]\n" + ok + "D5 = 0.5\nreference_rate = 1.0\n");
  EXPECT_TRUE(m.layout.temperature);
  EXPECT_TRUE(m.layout.damage);
}
