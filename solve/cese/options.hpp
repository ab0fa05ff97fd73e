#pragma once
// Choices of the CE/SE scheme and the boundary kinds (CESE.md sections 2, 3, 5).
#include <array>
#include <string>
#include <vector>

namespace crater::cese {

// How the new spatial derivatives are formed from the one-sided differences.
//   a_alpha: a-alpha weighting (alpha = 0 is the plain average: least dissipation).
//   c_tau:   Courant-number-insensitive c-tau differences with the W-3 weighting.
enum class Derivative { a_alpha, c_tau };

// How an r-z grid writes the axisymmetric equations (CESE.md section 5).
//   geometric_sources: the Cartesian fluxes plus the 1/r sources, marched on U with
//     Cartesian CE volumes (the paper's choice). Does not conserve the r-weighted mass and
//     energy at shocks: the error is first order and grows the Sedov energy by 8-22 %.
//   r_weighted: the same U, but every space-time flux integral of a CE is weighted by r
//     exactly over its faces and volume (d(rU)/dt + d(rF)/dr + d(rG)/dz = rS + F, whose
//     right side is only the hoop term, p for Euler): mass and energy are conserved to
//     round-off in r-z. Needs the explicit source integration.
//   automatic: r_weighted where the physics asks for it (Physics::prefers_r_weighted)
//     and the sources are explicit, else geometric_sources.
enum class AxisymmetricForm { automatic, geometric_sources, r_weighted };

inline const char* to_string(AxisymmetricForm f) {
  switch (f) {
    case AxisymmetricForm::automatic: return "automatic";
    case AxisymmetricForm::geometric_sources: return "geometric_sources";
    case AxisymmetricForm::r_weighted: return "r_weighted";
  }
  return "?";
}

struct Options {
  Derivative derivative = Derivative::a_alpha;
  double alpha = 1.0;   // weighting exponent; 0, 1, 2 have fast paths
  double sigma0 = 1.0;
  // a-alpha mid-side values: corners expanded to the mid-side point with their own cross
  // derivatives (true), or the plain average of the two corners (false; CESE.md sec. 3).
  bool side_taylor = false;  // W-3 cap for c-tau (sigma = min(1/(2|delta|), sigma0/nu))
  // Include the 1/r terms in r-z grids. Off reduces an r-z run to its planar form (used by
  // the verification of Sod's tube along r).
  bool geometric_sources = true;
  // Form of the r-z equations when geometric_sources is on (see AxisymmetricForm).
  AxisymmetricForm axisymmetric_form = AxisymmetricForm::automatic;
  // Source integration: explicit second order (CESE.md section 5), or point-implicit
  // U_P - (dt/2) S(U_P) = U_P^flux solved by Newton per point, for stiff sources.
  bool implicit_source = false;
  // Where a new state is not admissible, reduce the SEs around it to constants and
  // recompute: conservative, first order locally (see march.cpp).
  bool positivity_fallback = true;
  // Check every new state with the physics and throw RunError at the first bad one.
  bool check_states = true;
};

// Boundary kinds, one per side. mirror: symmetry plane (ghost = reflection, odd components
// change sign); axis: the r = 0 axis of an r-z grid (a mirror, and the physics uses its
// on-axis source limits); slip_wall: a mirror as well for inviscid physics; clamped_wall:
// a rigid wall that holds the material in both directions (a clamped plate's edge): the
// ghost is the state rotated by 180 degrees about the wall's face, so both momenta flip
// and the shear stress does not (the wall carries it); outflow: non-reflecting
// zero-gradient copy of state and derivatives; inflow: a fixed state with zero
// derivatives; periodic: wraps to the opposite side.
enum class Boundary { mirror, axis, slip_wall, clamped_wall, outflow, inflow, periodic };

// A wall of the domain (a symmetry plane, a slip or a clamped wall): its face has area,
// the budgets count what it takes.
inline bool is_rigid_wall(Boundary b) {
  return b == Boundary::mirror || b == Boundary::slip_wall || b == Boundary::clamped_wall;
}
// A side whose ghosts are an image of the domain (reflected or rotated): a wall or the
// axis; no material crosses it.
inline bool is_wall_like(Boundary b) { return is_rigid_wall(b) || b == Boundary::axis; }

inline const char* to_string(Boundary b) {
  switch (b) {
    case Boundary::mirror: return "mirror";
    case Boundary::axis: return "axis";
    case Boundary::slip_wall: return "slip_wall";
    case Boundary::clamped_wall: return "clamped_wall";
    case Boundary::outflow: return "outflow";
    case Boundary::inflow: return "inflow";
    case Boundary::periodic: return "periodic";
  }
  return "?";
}

struct BoundarySide {
  Boundary kind = Boundary::outflow;
  std::vector<double> inflow_primitive;  // for inflow: the primitive state
};

// Sides in the order x-lower, x-upper, y-lower, y-upper.
using Boundaries = std::array<BoundarySide, 4>;

}  // namespace crater::cese
