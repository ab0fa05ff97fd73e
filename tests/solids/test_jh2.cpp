// JH-2 for the soda-lime glass (strength/jh2.hpp, damage/jh2_damage.hpp): the surfaces and
// the damage at hand values, the derived P_HEL, the registry's options and refusals, and
// the return of a glass point onto its intact surface at its own pressure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <string>

#include "core/errors.hpp"
#include "solve/materials/damage/jh2_damage.hpp"
#include "solve/materials/eos/mie_gruneisen.hpp"
#include "solve/materials/eos/polynomial.hpp"
#include "solve/materials/radial_return.hpp"
#include "solve/materials/registry.hpp"
#include "solve/materials/solid.hpp"
#include "solve/materials/strength/jh2.hpp"
#include "tests/solids/helpers.hpp"

using namespace crater;
using namespace crater::materials;

namespace {

// The paper's table 3 with the tabulated P_HEL = 2.92 GPa (lit), so that the hand values
// below do not depend on the derivation: sigma_HEL = 1.5 (5.95 - 2.92) GPa = 4.545 GPa.
Jh2Params table3() {
  Jh2Params p;
  p.A = 0.93, p.N = 0.77, p.B = 0.088, p.M = 0.35, p.C = 0.003, p.T = 0.15e9;
  p.hel = 5.95e9, p.p_hel = 2.92e9, p.rate0 = 1.0;
  return p;
}

std::string glass_text(const std::string& strength_extra = "", const std::string& tail = "") {
  std::string t = library_material_text("soda_lime_glass");
  const auto at = t.find("[strength]");
  const auto d = t.find("damage = false");  // the library's choice, replaced by a scene's
  if (strength_extra.rfind("damage", 0) == 0 && d != std::string::npos) t.replace(d, 14, strength_extra.substr(0, strength_extra.size() - 1));
  else if (!strength_extra.empty()) t.insert(t.find('\n', at) + 1, strength_extra);
  return t + "\n" + tail;
}

std::string error_of(const std::string& text) {
  try {
    parse_material_models("g", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Hand values (independent arithmetic, P* = P / 2.92 GPa, T* = 0.15 / 2.92):
//   P = 2.92 GPa: intact 0.93 (1 + T*)^0.77 sigma_HEL = 4.393074715 GPa, fractured
//   0.088 sigma_HEL = 0.39996 GPa; at 1000/s the intact one times 1 + 0.003 ln 1000:
//   4.484113571 GPa. P = 1 GPa: intact 2.062573234 GPa, fractured 0.274873303 GPa.
TEST(Jh2, SurfacesAtHandValues) {
  const Jh2 j(table3());
  EXPECT_DOUBLE_EQ(j.params().sigma_hel(), 4.545e9);
  EXPECT_NEAR(j.yield({0.0, 1.0, 293.0, 0.0, 2.92e9}), 4.393074715e9, 1.0);
  EXPECT_NEAR(j.yield({0.0, 1.0, 293.0, 1.0, 2.92e9}), 0.39996e9, 1.0);
  EXPECT_NEAR(j.yield({0.0, 1000.0, 293.0, 0.0, 2.92e9}), 4.484113571e9, 1.0);
  EXPECT_NEAR(j.yield({0.0, 1.0, 293.0, 0.0, 1e9}), 2.062573234e9, 1.0);
  EXPECT_NEAR(j.yield({0.0, 1.0, 293.0, 1.0, 1e9}), 0.274873303e9, 1.0);
  // Half damaged: halfway between the surfaces.
  EXPECT_NEAR(j.yield({0.0, 1.0, 293.0, 0.5, 1e9}), 0.5 * (2.062573234e9 + 0.274873303e9), 1.0);
  // Below the reference rate the rate term is 1 (not a softening).
  EXPECT_EQ(j.yield({0.0, 0.01, 293.0, 0.0, 1e9}), j.yield({0.0, 1.0, 293.0, 0.0, 1e9}));
  EXPECT_EQ(j.yield({0.0, 0.0, 293.0, 0.0, 1e9}), j.yield({0.0, 1.0, 293.0, 0.0, 1e9}));
  // Tension: the intact surface ends at P = -T, the fractured one at P = 0.
  EXPECT_GT(j.yield({0.0, 1.0, 293.0, 0.0, -0.1e9}), 0.0);
  EXPECT_EQ(j.yield({0.0, 1.0, 293.0, 0.0, -0.15e9}), 0.0);
  EXPECT_EQ(j.yield({0.0, 1.0, 293.0, 0.0, -0.3e9}), 0.0);
  EXPECT_EQ(j.yield({0.0, 1.0, 293.0, 1.0, -0.01e9}), 0.0);
  // The caps, where given.
  Jh2Params capped = table3();
  capped.fractured_max = 0.05;
  EXPECT_NEAR(Jh2(capped).yield({0.0, 1.0, 293.0, 1.0, 2.92e9}), 0.05 * 4.545e9, 1.0);
}

// eps_f = D1 (P* + T*)^D2: 0.055305467 at P = 2.92 GPa, 0.024004552 at 1 GPa; beyond the
// hydrostatic tension any plastic strain fractures the point.
TEST(Jh2, DamageAtHandValues) {
  Jh2DamageParams d;
  d.D1 = 0.053, d.D2 = 0.85, d.T = 0.15e9, d.p_hel = 2.92e9;
  const Jh2Damage D(d);
  EXPECT_NEAR(D.fracture_strain(2.92e9), 0.055305467, 1e-9);
  DamageState s;
  s.p = 1e9;
  EXPECT_NEAR(D.increment(s, 1e-3), 1e-3 / 0.024004552, 1e-7);
  EXPECT_EQ(D.increment(s, 0.0), 0.0);
  s.p = -0.2e9;
  EXPECT_EQ(D.increment(s, 1e-9), 1.0);
  EXPECT_EQ(D.critical(), 1.0);
}

// The vectorised block return and damage (jh2.cpp) against the point-by-point ones: pressures
// from tension beyond -T to 20 GPa, D 0 .. 1, rates through and below rate0 (dt 0 .. 1e-6),
// trial stresses below and up to 10 times above the yield; and the capped surfaces, which
// the block hands to the point-by-point return.
TEST(Jh2, BlockReturnAndDamageAreThePointByPointOnes) {
  const double G = 30.4e9;
  Jh2Params capped = table3();
  capped.intact_max = 0.9;
  double worst = 0.0;
  int plastic = 0;
  for (const Jh2Params& q : {table3(), capped}) {
    const Jh2 m(q);
    for (double dt : {0.0, 1e-10, 1e-8, 1e-6}) {
      test::ReturnPoints pts;
      for (double pr : {-0.3e9, -0.1e9, 0.0, 0.5e9, 2.92e9, 20e9})
        for (double d : {0.0, 0.4, 1.0})
          for (double over : {-0.5, 1e-9, 1e-4, 1e-2, 1.0, 10.0}) {
            const double y = m.yield(YieldState{0.0, 0.0, 293.0, d, pr});
            pts.add(y > 0.0 ? y * (1.0 + over) : 1e8 * (1.0 + over), 0.0, 293.0, d, pr);
          }
      pts.run(m, G, dt);
      const int n = pts.size();
      for (int k = 0; k < n; ++k) {
        const ReturnResult r = radial_return(pts.sigma[k], G, m, YieldState{0.0, 0.0, 293.0, pts.D[k], pts.p[k]}, dt);
        ASSERT_EQ(pts.plastic[k], int(r.plastic)) << "point " << k << " dt " << dt;
        const double unit = pts.sigma[k] / (3.0 * G);
        EXPECT_NEAR(pts.dep[k], r.dep, 1e-12 * unit) << "point " << k << " dt " << dt;
        EXPECT_NEAR(pts.scale[k], r.scale, 1e-11) << "point " << k << " dt " << dt;
        worst = std::max(worst, std::fabs(pts.dep[k] - r.dep) / unit);
        plastic += r.plastic;
      }
      // The damage increments of the same points with the returns' dep.
      Jh2DamageParams dq;
      dq.T = q.T, dq.p_hel = q.p_hel;
      const Jh2Damage dmg(dq);
      std::vector<double> inc(n), zero(n, 0.0);
      DamageBlock db;
      db.n = n, db.triaxiality = zero.data(), db.rate = zero.data(), db.T = pts.T.data(), db.p = pts.p.data();
      db.dep = pts.dep.data(), db.increment = inc.data();
      dmg.increment_block(db);
      for (int k = 0; k < n; ++k) {
        DamageState s;
        s.p = pts.p[k];
        const double ref = dmg.increment(s, pts.dep[k]);
        EXPECT_NEAR(inc[k], ref, 1e-14 * std::fabs(ref)) << "point " << k;
      }
    }
  }
  std::printf("%d plastic returns: largest difference %.3g of sigma_trial / 3G\n", plastic, worst);
}

// P_HEL from the HEL: the root of p_eos(mu) + (4/3) G ln(1 + mu) = HEL for the cubic EOS
// (K 45.4, -130, 290 GPa) and G = 30.4 GPa, against Newton's iteration here.
TEST(Jh2, PHelIsDerivedFromTheEos) {
  const auto m = parse_material_models("g", library_material_text("soda_lime_glass"));
  const auto* j = dynamic_cast<const Jh2*>(m.yield.get());
  ASSERT_TRUE(j);
  const double K1 = 45.4e9, K2 = -130e9, K3 = 290e9, G = 30.4e9, hel = 5.95e9;
  double mu = 0.05;
  for (int i = 0; i < 50; ++i) {
    const double f = mu * (K1 + mu * (K2 + mu * K3)) + 4.0 / 3.0 * G * std::log1p(mu) - hel;
    const double df = K1 + 2 * K2 * mu + 3 * K3 * mu * mu + 4.0 / 3.0 * G / (1 + mu);
    mu -= f / df;
  }
  const double p_hel = mu * (K1 + mu * (K2 + mu * K3));
  std::printf("soda-lime glass: mu_HEL = %.6f, P_HEL = %.6g Pa (tabulated, lit: 2.92e9), sigma_HEL = %.6g Pa\n", mu,
              j->params().p_hel, j->params().sigma_hel());
  EXPECT_NEAR(j->params().p_hel, p_hel, 1e-6 * p_hel);
  EXPECT_GT(p_hel, 2.85e9);
  EXPECT_LT(p_hel, 2.95e9);
  EXPECT_DOUBLE_EQ(j->params().sigma_hel(), 1.5 * (hel - j->params().p_hel));
}

// Damage off by default (no D carried), on with strength.damage = true; a [damage] table
// beside it, a tabulated p_hel, bulking and bad values are refused naming the key.
TEST(Jh2, RegistryOptionsAndRefusals) {
  const auto off = parse_material_models("g", glass_text());
  EXPECT_EQ(off.strength, "jh2");
  EXPECT_FALSE(off.damage_model);
  EXPECT_FALSE(off.layout.damage);
  EXPECT_EQ(off.layout.D, -1);
  EXPECT_EQ(off.layout.xi, -1);
  EXPECT_EQ(off.layout.ep, -1);  // no hardening: no plastic strain carried
  const auto on = parse_material_models("g", glass_text("damage = true\n"));
  ASSERT_TRUE(on.damage_model);
  EXPECT_EQ(on.damage_model->name(), "jh2");
  EXPECT_TRUE(on.layout.damage);
  EXPECT_EQ(on.layout.n, off.layout.n + 1);
  EXPECT_NE(error_of(glass_text("damage = true\n", "[damage]\nmodel = 'cumulative'\n")).find("materials.g.damage.model"),
            std::string::npos);
  EXPECT_NE(error_of(glass_text("p_hel = 2.92e9\n")).find("materials.g.strength.p_hel: unknown key"), std::string::npos);
  EXPECT_NE(error_of(glass_text("bulking = 1.0\n")).find("materials.g.strength.bulking: unknown key"), std::string::npos);
  EXPECT_NE(error_of(glass_text("damage = 1\n")).find("materials.g.strength.damage"), std::string::npos);
  std::string t = glass_text();
  t.replace(t.find("A = 0.93"), 8, "A = -0.9");
  EXPECT_NE(error_of(t).find("materials.g.strength.A: must be positive"), std::string::npos);
  // A Hugoniot-based (Mie-Gruneisen) EOS instead of the cubic: P_HEL from it (illustrative
  // c0, s, gamma0: the root of p_MG(mu, e = 0) + (4/3) G ln(1 + mu) = HEL, checked here).
  t = glass_text();
  const auto e0 = t.find("[eos]"), e1 = t.find("[strength]");
  t.replace(e0, e1 - e0, "[eos]\nmodel = 'mie_gruneisen'\nc0 = 4000.0\ns = 1.5\ngamma0 = 1.0\n\n");
  const auto mg = parse_material_models("g", t);
  const double ph = dynamic_cast<const Jh2*>(mg.yield.get())->params().p_hel;
  MieGruneisen m;
  m.rho0 = 2530.0, m.c0 = 4000.0, m.s = 1.5, m.gamma0 = 1.0;
  double lo = 0.0, hi = 0.5;
  for (int i = 0; i < 200; ++i) {
    const double mu = 0.5 * (lo + hi);
    (m.eval(2530.0 * (1 + mu), 0.0).p + 4.0 / 3.0 * 30.4e9 * std::log1p(mu) < 5.95e9 ? lo : hi) = mu;
  }
  EXPECT_NEAR(ph, m.eval(2530.0 * (1 + lo), 0.0).p, 1e-6 * ph);
  EXPECT_TRUE(dynamic_cast<const Solid<MieGruneisen>*>(make_physics(mg).get()));
  t = glass_text();
  t.replace(t.find("hel = 5950000000.0"), 18, "hel = 500e9");
  EXPECT_NE(error_of(t).find("materials.g.strength.hel"), std::string::npos);
}

// A glass point compressed to mu = 0.05 (p from the cubic EOS) with a deviator far above
// its strength: Solid::correct returns it onto the intact surface at its own pressure and
// the rate of the return; with damage on, D grows by d eps_p / eps_f.
TEST(Jh2, ReturnOntoTheSurfaceAtThePointsPressure) {
  for (bool damage : {false, true}) {
    const auto m = parse_material_models("g", glass_text(damage ? "damage = true\n" : ""));
    auto phys = make_physics(m);
    const auto* solid = dynamic_cast<const Solid<Polynomial>*>(phys.get());
    ASSERT_TRUE(solid);
    const auto* j = dynamic_cast<const Jh2*>(m.yield.get());
    double U[kMaxComponents] = {}, Ux[kMaxComponents] = {}, Uy[kMaxComponents] = {};
    const double mu = 0.05, a = 10e9 / 3.0;  // s_xx = s_yy = -a, s_zz = 2a: sigma_eq = 3a
    U[0] = 2530.0 * (1 + mu);
    U[m.layout.sxx] = -a, U[m.layout.syy] = -a;
    const double p = solid->pressure(U);
    EXPECT_NEAR(p, mu * (45.4e9 + mu * (-130e9 + mu * 290e9)), 1.0);
    double* rows[kMaxComponents];
    double* rx[kMaxComponents];
    double* ry[kMaxComponents];
    for (int c = 0; c < m.layout.n; ++c) rows[c] = U + c, rx[c] = Ux + c, ry[c] = Uy + c;
    const double dt = 1e-8;
    solid->correct(1, rows, rx, ry, dt);
    const double sxx = U[m.layout.sxx], syy = U[m.layout.syy], szz = -(sxx + syy);
    const double se = std::sqrt(1.5 * (sxx * sxx + syy * syy + szz * szz));
    const double dep = (10e9 - se) / (3 * 30.4e9);
    const double expect = j->yield({0.0, dep / dt, 293.0, 0.0, p});
    EXPECT_NEAR(se, expect, 1e-6 * expect) << "damage " << damage;
    EXPECT_GT(se, j->yield({0.0, 1.0, 293.0, 0.0, p}));  // the rate term at dep / dt
    if (damage) {
      Jh2DamageParams d;
      d.D1 = 0.053, d.D2 = 0.85, d.T = 0.15e9, d.p_hel = j->params().p_hel;
      EXPECT_NEAR(U[m.layout.D], std::min(1.0, dep / Jh2Damage(d).fracture_strain(p)), 1e-9);
    }
  }
}
