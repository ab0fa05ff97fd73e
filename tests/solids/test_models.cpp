// EOS and strength functions against hand-computed values, and the registry's checking.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "solve/materials/eos/ideal_gas.hpp"
#include "solve/materials/eos/mie_gruneisen.hpp"
#include "solve/materials/eos/polynomial.hpp"
#include "solve/materials/registry.hpp"
#include "solve/materials/strength/johnson_cook.hpp"
#include "solve/materials/strength/linear_hardening.hpp"

using namespace crater;
using namespace crater::materials;

TEST(Eos, MieGruneisenHandValues) {
  MieGruneisen e{2790.0, 5330.0, 1.34, 2.0};
  e.bounded_expansion = false;  // the paper's Gamma rho = Gamma0 rho0 (the bounded form below)
  // mu = 0.1: 2790 * 5330^2 * 0.1 * (1 + 0 * 0.1) / (1 - 0.34 * 0.1)^2 = 8.493845724e9,
  // plus Gamma0 rho0 e = 2 * 2790 * 1000 = 5.58e6.
  const double rho = 1.1 * 2790.0;
  EXPECT_NEAR(e.eval(rho, rho * 1000.0).p, 8.499425724e9, 1e-9 * 8.5e9);
  // Tension, mu = -0.05: rho0 C0^2 mu + Gamma0 rho0 e = -3.95746155e9.
  EXPECT_NEAR(e.eval(0.95 * 2790.0, 0.95 * 2790.0 * 1000.0).p, -3.95746155e9, 1.0);
  // eps_from_p inverts eval; p_rho, p_eps are the partial derivatives.
  const double eps = e.eps_from_p(rho, 3e9);
  EXPECT_NEAR(e.eval(rho, eps).p, 3e9, 1e-3);
  const double h = 1e-3;
  const EosValue v = e.eval(rho, eps);
  EXPECT_NEAR(v.p_rho, (e.eval(rho + h, eps).p - e.eval(rho - h, eps).p) / (2 * h), 1e-6 * v.p_rho);
  EXPECT_NEAR(v.p_eps, (e.eval(rho, eps + 1e3).p - e.eval(rho, eps - 1e3).p) / 2e3, 1e-9);
}

// [eos] expansion = "bounded" (the default): below rho0 the thermal term is
// Gamma0 (2 - x) eps (x = rho/rho0) instead of the paper's Gamma0 rho0 eps / rho; the two
// meet with their first derivatives at rho0, and the bounded one's pressure and sound speed
// stay finite as a hot state thins out, where the paper's keeps the thermal term Gamma0 rho0 e
// and its sound speed grows as 1/rho.
TEST(Eos, MieGruneisenBoundedExpansion) {
  MieGruneisen b{2790.0, 5330.0, 1.34, 2.0}, paper = b;
  paper.bounded_expansion = false;
  ASSERT_TRUE(b.bounded_expansion);
  const double rho0 = 2790.0, e = 1.0e6;
  auto sound2 = [](const EosValue& v, double rho, double eps) { return v.p_rho + v.p_eps * (v.p + eps) / rho; };
  // Compressed: the same bit for bit.
  const EosValue c1 = b.eval(1.1 * rho0, 1.1 * rho0 * e), c2 = paper.eval(1.1 * rho0, 1.1 * rho0 * e);
  EXPECT_EQ(c1.p, c2.p);
  EXPECT_EQ(c1.p_rho, c2.p_rho);
  EXPECT_EQ(c1.p_eps, c2.p_eps);
  // Just below rho0: p, p_rho and p_eps meet the paper's (the difference is (1 - x)^2 small).
  const double x = 1.0 - 1e-6, rho = x * rho0;
  const EosValue v = b.eval(rho, rho * e), w = paper.eval(rho, rho * e);
  EXPECT_NEAR(v.p, w.p, 1e-9 * std::fabs(w.p));
  EXPECT_NEAR(v.p_rho, w.p_rho, 1e-6 * std::fabs(w.p_rho));
  EXPECT_NEAR(v.p_eps, w.p_eps, 1e-6 * w.p_eps);
  // mu = -0.05 by hand: rho0 C0^2 mu + Gamma0 (2 - 0.95) eps = -3.963151e9 + 2 * 1.05 * 2650.5 * 1e6.
  const double r95 = 0.95 * rho0;
  EXPECT_NEAR(b.eval(r95, r95 * e).p, -2790.0 * 5330.0 * 5330.0 * 0.05 + 2.0 * 1.05 * r95 * e, 1e-3);
  // Its derivatives by central differences, and eps_from_p inverts it.
  const EosValue d = b.eval(r95, r95 * e);
  const double hr = 1e-3, he = 1e3;
  EXPECT_NEAR(d.p_rho, (b.eval(r95 + hr, r95 * e).p - b.eval(r95 - hr, r95 * e).p) / (2 * hr), 1e-6 * std::fabs(d.p_rho));
  EXPECT_NEAR(d.p_eps, (b.eval(r95, r95 * e + he).p - b.eval(r95, r95 * e - he).p) / (2 * he), 1e-9);
  EXPECT_NEAR(b.eval(r95, b.eps_from_p(r95, -1.0e9)).p, -1.0e9, 1e-3);
  // Thinning out at 15 MJ/kg under a 2 GPa cutoff (an under-resolved jet): the paper's form
  // keeps a pressure of GPa (its thermal term Gamma0 rho0 e = 84 GPa against the cold term's
  // -79) whatever the density, and its sound speed grows as 1/rho; the bounded form's pressure
  // vanishes with the density and its c^2 tends to C0^2 + 2 Gamma0 e.
  b.tensile_limit = paper.tensile_limit = 2.0e9;
  const double hot = 1.5e7;
  for (double r : {26.0, 2.6, 0.26}) {
    const EosValue vb = b.eval(r, r * hot), vp = paper.eval(r, r * hot);
    EXPECT_LT(std::fabs(vb.p), 2.0 * 2.0 * r * hot + 1.0) << r;  // |p| <= 2 Gamma0 rho e (cutoff ~ 0 here)
    EXPECT_GT(vp.p, 1e9) << r;
    EXPECT_NEAR(std::sqrt(sound2(vb, r, r * hot)), std::sqrt(5330.0 * 5330.0 + 2.0 * 2.0 * hot), 0.02 * 5330.0) << r;
    EXPECT_GT(sound2(vp, r, r * hot), 1e10) << r;  // > 100 km/s
  }
}

// The run's echo of the EOS's effective options (eos_options): the expansion form with its
// default, the tensile limit as written.
TEST(Eos, OptionsEchoed) {
  const std::string al = library_material_text("al1100");
  EXPECT_EQ(eos_options(parse_material_models("al", al)), "expansion bounded");
  std::string t = al;
  t.insert(t.find("[eos]\n") + 6, "expansion = \"paper\"\ntensile_limit = \"2 GPa\"\n");
  EXPECT_EQ(eos_options(parse_material_models("al", t)), "expansion paper, tensile limit 2 GPa");
  EXPECT_EQ(eos_options(parse_material_models("glass", library_material_text("soda_lime_glass"))), "");
}

TEST(Eos, PolynomialAndIdealGasHandValues) {
  Polynomial g{2530.0, 45.4e9, -130.0e9, 290.0e9};
  // mu = 0.1: 45.4e9 * 0.1 - 130e9 * 0.01 + 290e9 * 0.001 = 3.53e9; mu = -0.1: K1 mu.
  EXPECT_NEAR(g.eval(1.1 * 2530.0, 0.0).p, 3.53e9, 1.0);
  EXPECT_NEAR(g.eval(0.9 * 2530.0, 0.0).p, -4.54e9, 1.0);
  // With a tensile limit (JH-2's T, 0.15 GPa for the glass) the tension stops at -T x^2,
  // the derivative stays K1 / rho0 (the sound speed real); compression is unchanged.
  Polynomial t = g;
  t.tensile_limit = 0.15e9;
  EXPECT_DOUBLE_EQ(t.eval(0.9 * 2530.0, 0.0).p, -0.15e9 * 0.81);
  EXPECT_DOUBLE_EQ(t.eval(0.9 * 2530.0, 0.0).p_rho, 45.4e9 / 2530.0);
  EXPECT_DOUBLE_EQ(t.eval(0.999 * 2530.0, 0.0).p, g.eval(0.999 * 2530.0, 0.0).p);  // -45 MPa: above -T
  EXPECT_DOUBLE_EQ(t.eval(1.1 * 2530.0, 0.0).p, g.eval(1.1 * 2530.0, 0.0).p);
  IdealGas a{1.4};
  EXPECT_DOUBLE_EQ(a.eval(1.0, 2.5).p, 1.0);
}

TEST(Strength, JohnsonCookFormsHandValues) {
  // OFHC copper, log form (Johnson & Cook 1983): eps_p = 0.1, rate 100/s, T = 500 K:
  // (90e6 + 292e6 0.1^0.31)(1 + 0.025 ln 100)(1 - (207/1063)^1.09) = 216.170990 MPa.
  JohnsonCookParams cu{90e6, 292e6, 0.31, 0.025, 1.09, 1.0, 293.0, 1356.0, 0.0};
  JohnsonCook log(cu, JohnsonCook::Rate::log);
  EXPECT_NEAR(log.yield({0.1, 100.0, 500.0, 0.0}), 216.17099020e6, 1.0);
  // Below the reference rate the log form stays on the static curve.
  EXPECT_DOUBLE_EQ(log.yield({0.1, 1e-3, 293.0, 0.0}), log.yield({0.1, 0.0, 293.0, 0.0}));
  // Weldox 460E, power form (Borvik): eps_p = 0.2, rate 1000/s, rate0 = 5e-4/s:
  // (490e6 + 807e6 0.2^0.73)(1 + 2e6)^0.0114 = 872.207457 MPa; the log form would give
  // 861.5 MPa with the same numbers, so the forms are told apart.
  JohnsonCookParams w{490e6, 807e6, 0.73, 0.0114, 0.94, 5e-4, 293.0, 1800.0, 1.0};
  JohnsonCook pw(w, JohnsonCook::Rate::power);
  EXPECT_NEAR(pw.yield({0.2, 1000.0, 293.0, 0.0}), 872.2074566e6, 1.0);
  // Damage coupling beta = 1: (1 - D) factor, and the damaged rate (1 - D) rate.
  const double d = 0.2;
  EXPECT_NEAR(pw.yield({0.2, 1000.0, 293.0, d}),
              (1 - d) * (490e6 + 807e6 * std::pow(0.2, 0.73)) * std::pow(1 + 0.8 * 2e6, 0.0114),
              1.0);
  // Melt: no strength.
  EXPECT_EQ(pw.yield({0.2, 1000.0, 1800.0, 0.0}), 0.0);
}

TEST(Strength, LinearHardeningHandValue) {
  // Arne: E_p = 204e9 * 15e9 / 189e9 = 16.19047619e9; sigma_y(0.01) = 2061.904762 MPa.
  LinearHardening a(1900e6, LinearHardening::plastic_modulus(204e9, 15e9));
  EXPECT_NEAR(a.yield({0.01, 0, 293, 0}), 2061.904762e6, 1.0);
}

TEST(Registry, LibraryMaterialsBuildWithTheirForms) {
  for (const char* m : {"al1100", "arne", "weldox460e", "ofhc_copper", "verification_al",
                        "wilkins_al"}) {
    const auto models = parse_material_models(m, library_material_text(m));
    ASSERT_TRUE(models.yield) << m;
    EXPECT_TRUE(make_physics(models)) << m;
  }
  EXPECT_EQ(parse_material_models("w", library_material_text("weldox460e")).yield->name(),
            "johnson_cook_power");
  EXPECT_EQ(parse_material_models("c", library_material_text("ofhc_copper")).yield->name(),
            "johnson_cook");
  // Only what the models read: perfectly plastic carries the deviator, no eps_p, no T.
  const auto v = parse_material_models("v", library_material_text("verification_al"));
  EXPECT_EQ(v.layout.n, 7);
  const auto c = parse_material_models("c", library_material_text("ofhc_copper"));
  EXPECT_EQ(c.layout.n, 9);  // + eps_p, T
}

TEST(Registry, GasCarriesNoStress) {
  const auto m = parse_material_models(
      "air", "density = 1.2\n[eos]\nmodel = 'ideal_gas'\ngamma = 1.4\n");
  EXPECT_EQ(make_physics(m)->components(), 4);
}

static std::string error_of(const std::string& text) {
  try {
    parse_material_models("m", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Registry, UnknownNamesAndKeysAreNamedWithSuggestions) {
  const std::string base = "density = 2790\nshear_modulus = 28.6e9\n";
  const std::string eos = "[eos]\nmodel = 'mie_gruneisen'\nc0 = 5330\ns = 1.34\ngamma0 = 2\n";
  std::string e = error_of(base + eos + "[strength]\nmodel = 'perfectly_plastik'\n");
  EXPECT_NE(e.find("materials.m.strength.model"), std::string::npos) << e;
  EXPECT_NE(e.find("perfectly_plastic"), std::string::npos) << e;
  e = error_of(base + eos + "[strength]\nmodel = 'perfectly_plastic'\nyeild_stress = 1e8\n");
  EXPECT_NE(e.find("materials.m.strength.yeild_stress"), std::string::npos) << e;
  EXPECT_NE(e.find("yield_stress"), std::string::npos) << e;
  e = error_of(base + "[eos]\nmodel = 'mie_gruneisen'\nc00 = 5330\ns = 1.34\ngamma0 = 2\n" +
               "[strength]\nmodel = 'perfectly_plastic'\nyield_stress = 1e8\n");
  // The EOS table is read when the Physics is made.
  if (e.empty()) {
    try {
      make_physics(parse_material_models(
          "m", base + "[eos]\nmodel = 'mie_gruneisen'\nc00 = 5330\ns = 1.34\ngamma0 = 2\n"));
    } catch (const InputError& x) {
      e = x.what();
    }
  }
  EXPECT_NE(e.find("materials.m.eos.c0"), std::string::npos) << e;
  e = error_of(base + "[eos]\nmodel = 'mie_gruneisan'\n");
  EXPECT_NE(e.find("mie_gruneisen"), std::string::npos) << e;
  // jh2 (implemented now) names its first missing key.
  e = error_of(base + eos + "[strength]\nmodel = 'jh2'\n");
  EXPECT_NE(e.find("materials.m.strength.A: missing"), std::string::npos) << e;
  // Units are accepted and checked.
  EXPECT_EQ(error_of(base + eos + "[strength]\nmodel = 'perfectly_plastic'\nyield_stress = '0.26 GPa'\n"), "");
  e = error_of(base + eos + "[strength]\nmodel = 'perfectly_plastic'\nyield_stress = '0.26 m/s'\n");
  EXPECT_NE(e.find("yield_stress"), std::string::npos) << e;
}
