// The materials' normal wave curves (InterfacePhysics::wave) and the nonlinear interface
// Riemann problem of the ghost fluid (solve/multimaterial/interface_riemann.hpp), against
// independent evaluations: the linear Us-up Hugoniot of the Mie-Gruneisen EOS, a fine
// Runge-Kutta integration of its release isentrope, and the acoustic problem in the
// small-amplitude limit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solve/materials/interface.hpp"
#include "solve/materials/registry.hpp"
#include "solve/multimaterial/interface_riemann.hpp"

using namespace crater;
using namespace crater::materials;
using crater::multimaterial::SideState;

namespace {

// Al 1100's EOS (paper table 2) without strength: a Mie-Gruneisen fluid.
const char* kFluid =
    "density = 2770.0\n[eos]\nmodel = \"mie_gruneisen\"\nc0 = 5386.0\ns = 1.34\ngamma0 = 1.97\n";

struct Side {
  std::shared_ptr<const Physics> physics;
  std::unique_ptr<const InterfacePhysics> iface;
  std::vector<double> w;
  explicit Side(const MaterialModels& m) : physics(make_physics(m)), iface(make_interface_physics(m, physics)) {
    w.assign(std::size_t(iface->primitives()), 0.0);
  }
};

// Release isentrope of the MG fluid from (rho, e) to p = 0 by RK4 in rho with 20000 steps:
// de/drho = p / rho^2, du = int c / rho drho (c^2 = dp/drho at constant entropy).
double release_du_reference(const MieGruneisenEos& eos, double rho, double e) {
  auto p_of = [&](double r, double ee) { return eos.eval(r, r * ee).p; };
  auto c_of = [&](double r, double ee) {
    const auto st = eos.eval(r, r * ee);
    return std::sqrt(st.p_rho + st.p_eps * (r * ee + st.p) / r);
  };
  // Find rho_end (p = 0) by stepping: integrate e(rho) and u(rho) downwards until p < 0.
  const int n = 20000;
  double r = rho, ee = e, du = 0.0;
  const double h = -0.5 * rho / n;
  for (int k = 0; k < n; ++k) {
    const double p0 = p_of(r, ee);
    auto f = [&](double rr, double e1) { return p_of(rr, e1) / (rr * rr); };
    auto g = [&](double rr, double e1) { return c_of(rr, e1) / rr; };
    const double k1 = f(r, ee), g1 = g(r, ee);
    const double k2 = f(r + h / 2, ee + h / 2 * k1), g2 = g(r + h / 2, ee + h / 2 * k1);
    const double k3 = f(r + h / 2, ee + h / 2 * k2), g3 = g(r + h / 2, ee + h / 2 * k2);
    const double k4 = f(r + h, ee + h * k3), g4 = g(r + h, ee + h * k3);
    const double e_next = ee + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double du_step = -h / 6 * (g1 + 2 * g2 + 2 * g3 + g4);
    const double p1 = p_of(r + h, e_next);
    if (p1 <= 0.0) {  // last partial step, linear in p
      const double frac = p0 / (p0 - p1);
      return du + frac * du_step;
    }
    r += h, ee = e_next, du += du_step;
    (void)p0;
  }
  return NAN;
}

}  // namespace

// A symmetric 6 km/s impact of the MG fluid: u* = 0 by symmetry and the contact pressure is
// the Hugoniot's rho0 Us up with Us = c0 + s up, up = 3 km/s (the acoustic line, Z = rho c,
// gives rho0 c0 up, 45 GPa against 76 GPa).
TEST(InterfaceWaves, SymmetricImpactOnTheHugoniot) {
  const MaterialModels m = parse_material_models("fluid", kFluid);
  Side a(m), b(m);
  a.iface->body_state(0.0, 0.0, 293.0, a.w.data());
  b.iface->body_state(0.0, 0.0, 293.0, b.w.data());
  a.w[1] = 3000.0;   // A moves along n = (1, 0) into B
  b.w[1] = -3000.0;  // B moves against it
  const SideState sa{a.iface.get(), a.w.data(), a.iface->face(a.w.data(), 1, 0), 1, 0};
  const SideState sb{b.iface.get(), b.w.data(), b.iface->face(b.w.data(), -1, 0), -1, 0};
  multimaterial::InterfaceState st;
  WaveEnd end;
  ASSERT_TRUE(multimaterial::contact_nonlinear(sa, sb, 0.0, true, st, end));
  const double up = 3000.0, P = 2770.0 * (5386.0 + 1.34 * up) * up;
  EXPECT_TRUE(st.contact);
  EXPECT_NEAR(st.u, 0.0, 1e-6 * up);
  EXPECT_NEAR(-st.sigma / P, 1.0, 1e-8);
  // Behind the shock: rho0 Us = rho (Us - up).
  const double Us = 5386.0 + 1.34 * up;
  EXPECT_NEAR(end.rho / (2770.0 * Us / (Us - up)), 1.0, 1e-8);
  // The acoustic problem from the same states.
  const auto ac = multimaterial::contact(sa.face, a.iface->face(b.w.data(), 1, 0), 0.0, true);
  EXPECT_NEAR(-ac.sigma / (2770.0 * 5386.0 * up), 1.0, 1e-9);
}

// Release of the shocked state to zero traction: the free-surface velocity jump against a
// fine integration of the isentrope (16 midpoint steps in p in the code).
TEST(InterfaceWaves, ReleaseIsentropeFromTheShockedState) {
  const MaterialModels m = parse_material_models("fluid", kFluid);
  Side a(m);
  const double up = 3000.0, Us = 5386.0 + 1.34 * up, rho = 2770.0 * Us / (Us - up);
  const double P = 2770.0 * Us * up, e = 0.5 * up * up;  // Hugoniot energy from rest
  a.w[0] = rho, a.w[1] = 0.0, a.w[2] = 0.0, a.w[3] = P;
  MieGruneisenEos eos;
  eos.rho0 = 2770.0, eos.c0 = 5386.0, eos.s = 1.34, eos.gamma0 = 1.97;
  ASSERT_NEAR(eos.eval(rho, rho * e).p / P, 1.0, 1e-12);
  const double ref = release_du_reference(eos, rho, e);
  const WaveEnd r = a.iface->wave(a.w.data(), 1, 0, 0.0);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.p, 0.0, 1e-6 * P);
  // Measured: 1.64e-3 at 16 steps, 4.3e-4 at 32 (second order).
  EXPECT_NEAR(r.du / ref, 1.0, 2e-3) << "code " << r.du << " reference " << ref;
  // The release moves the face outward by about up (the free-surface doubling rule).
  EXPECT_GT(r.du, 0.9 * up);
  EXPECT_LT(r.du, 1.2 * up);
}

// With strength, a 1 m/s impact stays elastic: the nonlinear problem is the acoustic one
// with Z = rho c_L (to rounding), and a 6 km/s impact is close to the fluid's (the yield
// stress is 0.2 % of the contact stress).
TEST(InterfaceWaves, ElasticLimitAndStrongShockWithStrength) {
  const MaterialModels m = parse_material_models("al", library_material_text("al1100"));
  for (double v : {1.0, 6000.0}) {
    Side a(m), b(m);
    a.iface->body_state(0.5 * v, 0.0, 293.0, a.w.data());
    b.iface->body_state(-0.5 * v, 0.0, 293.0, b.w.data());
    const SideState sa{a.iface.get(), a.w.data(), a.iface->face(a.w.data(), 1, 0), 1, 0};
    const SideState sb{b.iface.get(), b.w.data(), b.iface->face(b.w.data(), -1, 0), -1, 0};
    multimaterial::InterfaceState st;
    WaveEnd end;
    ASSERT_TRUE(multimaterial::contact_nonlinear(sa, sb, 0.0, true, st, end));
    const auto ac = multimaterial::contact(sa.face, a.iface->face(b.w.data(), 1, 0), 0.0, true);
    EXPECT_NEAR(st.u, 0.0, 1e-6 * v);
    if (v < 10.0) {
      EXPECT_NEAR(st.sigma / ac.sigma, 1.0, 1e-9);
    } else {
      const double up = 0.5 * v, P = 2770.0 * (5386.0 + 1.34 * up) * up;
      EXPECT_NEAR(-st.sigma / P, 1.0, 0.01);
    }
  }
}

// The curve rises with sigma and is continuous across the elastic limit.
TEST(InterfaceWaves, CurveIsMonotoneAndContinuous) {
  const MaterialModels m = parse_material_models("al", library_material_text("al1100"));
  Side a(m);
  a.iface->body_state(0.0, 0.0, 293.0, a.w.data());
  double last = -1e30;
  for (double s = -80e9; s <= 0.5e9; s += 0.01e9) {
    const WaveEnd r = a.iface->wave(a.w.data(), 1, 0, s);
    ASSERT_TRUE(r.ok) << s;
    EXPECT_GT(r.du, last) << s;
    if (last > -1e29) {
      EXPECT_LT(r.du - last, 0.05 * 1e9 / (2770.0 * 5000.0)) << s;
    }
    last = r.du;
  }
}

// [eos] tensile_limit: the pressure is held at -T (rho/rho0)^2 where the EOS gives more
// tension, with the intact EOS's derivatives (the sound speed stays real); above it nothing
// changes.
TEST(InterfaceWaves, TensileLimitHoldsThePressure) {
  const std::string base = library_material_text("al1100");
  const MaterialModels intact = parse_material_models("al", base);
  auto with_limit = [&](const std::string& v) {
    std::string t = base;
    const auto k = t.find("[eos]\n");
    EXPECT_NE(k, std::string::npos);
    return t.insert(k + 6, "tensile_limit = " + v + "\n");
  };
  const MaterialModels cut = parse_material_models("al", with_limit("2.0e9"));
  Side a(intact), b(cut);
  // A hot expanded state (a 12 km/s impact's released projectile): rho 1300, e 6 MJ/kg.
  std::vector<double> U(std::size_t(a.physics->components()), 0.0), w(U.size(), 0.0);
  auto pressure = [&](const Side& s) {
    s.physics->to_primitive(U.data(), w.data());
    return w[3];
  };
  U[0] = 1300.0, U[3] = 1300.0 * 6.0e6;
  const double* pu[kMaxComponents];
  for (std::size_t c = 0; c < U.size(); ++c) pu[c] = &U[c];
  EXPECT_EQ(a.physics->first_inadmissible(1, pu), 0);  // c^2 < 0: p_eos ~ -10 GPa
  EXPECT_LT(pressure(a), -9e9);
  EXPECT_EQ(b.physics->first_inadmissible(1, pu), -1);
  EXPECT_DOUBLE_EQ(pressure(b), -2.0e9 * (1300.0 / 2770.0) * (1300.0 / 2770.0));
  // Expanded to 610 kg/m^3 (the axis of a 6 km/s projectile at 0.1 mm): still admissible.
  U[0] = 610.0, U[3] = 610.0 * 6.0e6;
  EXPECT_EQ(b.physics->first_inadmissible(1, pu), -1);
  // A mild state is the same bit for bit.
  U[0] = 2700.0, U[3] = 2700.0 * 1.0e5;
  EXPECT_EQ(pressure(a), pressure(b));
  EXPECT_THROW(make_physics(parse_material_models("al", with_limit("-1.0"))), std::exception);
  EXPECT_THROW(make_physics(parse_material_models("al", with_limit("50e9"))), std::exception);
}
