#pragma once
// What every equation of state of a solid or fluid returns, in terms of density rho and
// internal energy per unit volume eps = rho e: the pressure and the two partial
// derivatives the CE/SE Jacobian products need (p_rho at fixed eps, p_eps at fixed rho).
// The same record as the Euler fluid's EOS (solve/physics/eos.hpp), whose ideal gas and
// Mie-Gruneisen the materials' ones build on.
#include "solve/physics/eos.hpp"

namespace crater::materials {

using EosValue = crater::EosState;

// The hydrodynamic tensile cutoff of an EOS's [eos] tensile_limit = T (mie_gruneisen.hpp
// says why this form): p held at -T (rho/rho0)^2 where the EOS gives more tension, the
// derivatives left as they are; T = 0: none. x = rho / rho0. A select: loops vectorise.
inline double tensile_floor(double p, double x, double T) {
  const double p_min = -T * x * x;
  return T > 0.0 && p < p_min ? p_min : p;
}

}  // namespace crater::materials
