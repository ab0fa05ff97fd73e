#pragma once
// Mie-Gruneisen EOS on a linear Us-up Hugoniot (DESIGN.md section 3, paper eq. 20-21):
// the Euler fluid's (solve/physics/eos.hpp) under the name materials find it by, with
//   p = f(mu) + Gamma0 rho0 e,  mu = rho/rho0 - 1,
//   f = rho0 C0^2 mu [1 + (1 - Gamma0/2) mu] / [1 - (s - 1) mu]^2   (mu >= 0),
//   f = rho0 C0^2 mu                                               (mu < 0).
// Tension (p < 0) is a legitimate solid state; admissible while the bulk sound speed is
// real and the state lies before the Hugoniot's pole.
//
// Tensile limit ([eos] tensile_limit = T, optional): the pressure is held at
// p_min = -T (rho/rho0)^2 where the EOS gives more tension, p = max(p_eos, p_min): the
// hydrodynamic tensile cutoff of hydrocodes (the material fails in tension and opens
// without carrying more; no memory: compressed again it carries pressure as before), with
// the load-bearing section of the opening material falling as (rho/rho0)^2. The derivatives
// stay those of the intact EOS; in expansion c^2 = c0^2 + Gamma0 rho0 p / rho^2, which the
// cutoff holds at c0^2 - Gamma0 T / rho0 > 0 at any density (T < rho0 c0^2 / Gamma0, 41 GPa
// for Al 1100, checked at input). Without a cutoff, hot material released from a 10-12 km/s
// impact (rho ~ 1300 kg/m^3 at 6 MJ/kg, p_eos ~ -10 GPa) has an imaginary sound speed; a
// constant cutoff of 2 GPa still lost it at 0.1 mm, where the projectile's axis expanded to
// 610 kg/m^3. Without the key the EOS is unchanged.
//
// Expansion ([eos] expansion = "bounded", the default, or "paper"): the paper's
// Gamma = Gamma0 rho0 / rho (Gamma rho constant) grows without bound as the material
// expands, so a hot, thin state keeps the solid's thermal pressure Gamma0 rho0 e at any
// density: a vertex of an under-resolved jet at 26 kg/m^3 and 15 MJ/kg (the 6 km/s al1100
// sphere on al1100 at 0.067 mm, 0.9 us) has a thermal term of 82 GPa against the cold
// term's -80, 2.4 GPa of pressure and, from c^2 = C0^2 + Gamma0 rho0 p / rho^2, a sound
// speed of 140 km/s; the step fell from 2.6e-9 s to 3.4e-12 s. "bounded" takes, below rho0 (x = rho/rho0 < 1),
//   Gamma rho = Gamma0 rho0 x (2 - x),   p = rho0 C0^2 mu + Gamma0 (2 - x) eps,
// which meets the paper's form with its first derivative at x = 1 (p, p_rho and p_eps are
// continuous there), differs from it by (1 - x)^2 of the thermal term (0.04 % at the 2 %
// expansion of a spalling plate), keeps Gamma between Gamma0 and 2 Gamma0 and lets the
// thermal pressure vanish with the density, as a gas's does. Its sound speed,
// c^2 = C0^2 - Gamma0 eps / rho0 + Gamma0 (2 - x)(p + eps) / rho, tends to C0^2 + 2 Gamma0 e
// as rho -> 0 under the cutoff; the cutoff's bound below holds for it as well.
#include "solve/materials/eos/eos_state.hpp"

namespace crater::materials {

struct MieGruneisen : crater::MieGruneisenEos {
  static constexpr const char* kName = "mie_gruneisen";
  double tensile_limit = 0.0;  // T (Pa); 0: no cutoff
  // [eos] expansion = "bounded" (true, kDefaultExpansion) or "paper".
  static constexpr const char* kDefaultExpansion = "bounded";
  bool bounded_expansion = true;
  EosValue eval(double rho, double eps) const {
    // One path of selects for both forms (the paper's is the compressed branch's formula at
    // any density): a branch on bounded_expansion inside the solid's loops over points kept
    // them from vectorising (bench-solids' elastic-plastic state 152 -> 173 ns per update).
    double f, df;
    cold(rho, f, df);
    const double x = rho / rho0, g = gamma0 * rho0;
    const bool expanded = bounded_expansion & (x < 1.0);
    const double ge = gamma0 * (2.0 - x);
    EosValue v;
    v.p = expanded ? f + ge * eps : f + g * eps / rho;
    v.p_rho = expanded ? df - gamma0 * eps / rho0 : df - g * eps / (rho * rho);
    v.p_eps = expanded ? ge : g / rho;
    v.p = tensile_floor(v.p, x, tensile_limit);
    return v;
  }
  double eps_from_p(double rho, double p) const {
    if (!bounded_expansion || rho >= rho0) return crater::MieGruneisenEos::eps_from_p(rho, p);
    double f, df;
    cold(rho, f, df);
    return (p - f) / (gamma0 * (2.0 - rho / rho0));
  }
  // Beyond the pole (1 - (s - 1) mu -> 0) the EOS is meaningless.
  bool admissible(double rho, const EosValue&, double c2) const {
    return (c2 > 0.0) & ((s <= 1.0) | (rho / rho0 - 1.0 < 1.0 / (s - 1.0)));  // & |: vectorises
  }
};

}  // namespace crater::materials
