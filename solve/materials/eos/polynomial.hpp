#pragma once
// Polynomial EOS (the glass of the spall case, paper table 3; JH-2's EOS without its bulking
// term): p = K1 mu + K2 mu^2 + K3 mu^3 for mu > 0, K1 mu in tension, mu = rho/rho0 - 1.
// It has no thermal part: p does not depend on the internal energy (p_eps = 0), so
// eps_from_p cannot invert it; the internal energy of a state given by p is taken as 0.
// Tensile limit ([eos] tensile_limit = T, optional, Mie-Gruneisen's form): p >= -T (rho/rho0)^2,
// the derivative kept. For a JH-2 material it is the model's hydrostatic tensile strength
// (strength/jh2.hpp: the strength itself does not floor the pressure); without it the cubic's
// tension K1 mu has no bound (-4.5 GPa at 10 % expansion of the glass).
#include "solve/materials/eos/eos_state.hpp"

namespace crater::materials {

struct Polynomial {
  static constexpr const char* kName = "polynomial";
  double rho0 = 2530.0, K1 = 45.4e9, K2 = -130.0e9, K3 = 290.0e9;
  double tensile_limit = 0.0;  // T (Pa): p >= -T (rho/rho0)^2 as Mie-Gruneisen's; 0: none

  EosValue eval(double rho, double /*eps*/) const {
    // Both branches and a select (no branch), so that a loop over points vectorises.
    const double mu = rho / rho0 - 1.0;
    const bool tension = mu <= 0.0;
    const double p = mu * (K1 + mu * (K2 + mu * K3));
    const double p_rho = (K1 + mu * (2.0 * K2 + 3.0 * mu * K3)) / rho0;
    const double pt = tensile_floor(K1 * mu, rho / rho0, tensile_limit);
    return {tension ? pt : p, tension ? K1 / rho0 : p_rho, 0.0};
  }
  double eps_from_p(double /*rho*/, double /*p*/) const { return 0.0; }
  bool admissible(double, const EosValue&, double c2) const { return c2 > 0.0; }
};

}  // namespace crater::materials
