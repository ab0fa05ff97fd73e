#pragma once
// The local Riemann problem of the modified ghost-fluid method, normal to an interface
// (acoustic, i.e. linearised about each side's state, with the longitudinal impedance
// Z = rho c_L; shear with Z_s = rho c_s). Side A is the material whose ghost band is being
// filled; the unit normal n points from A into B. u: velocity along n; sigma: normal
// traction n.sigma.n (tension positive); tau: shear traction t.sigma.n, t = (-n_y, n_x).
// Characteristics: from A (left), sigma - Z_A u is carried to the interface; from B
// (right), sigma + Z_B u. Their intersection is the contact state; a contact whose
// traction comes out tensile separates (when allowed) into two free surfaces, and a
// free surface (void, or a separated contact) has sigma* = 0.
#include <cmath>

#include "solve/physics/interface_physics.hpp"  // FaceState

namespace crater::multimaterial {

struct InterfaceState {
  double u = 0;       // normal velocity of A's side of the interface
  double ut = 0;      // tangential velocity of A's side
  double sigma = 0;   // normal traction
  double tau = 0;     // shear traction
  bool contact = false;  // true: in contact with B (not separated)
};

// A against void: traction free.
inline InterfaceState free_surface(const FaceState& a) {
  InterfaceState s;
  s.sigma = 0.0;
  s.u = a.u - a.sigma / a.Z;
  s.tau = 0.0;
  s.ut = a.Zs > 0 ? a.ut - a.tau / a.Zs : a.ut;
  return s;
}

// A against B with Coulomb friction mu (0: frictionless slip).
inline InterfaceState contact(const FaceState& a, const FaceState& b, double mu, bool separation) {
  InterfaceState s;
  s.u = (b.sigma - a.sigma + a.Z * a.u + b.Z * b.u) / (a.Z + b.Z);
  s.sigma = a.sigma + a.Z * (s.u - a.u);
  if (separation && s.sigma > 0.0) return free_surface(a);
  s.contact = true;
  if (mu > 0.0 && a.Zs > 0.0 && b.Zs > 0.0) {
    // Sticking shear state, then capped by the Coulomb limit mu |sigma|.
    const double ut = (b.tau - a.tau + a.Zs * a.ut + b.Zs * b.ut) / (a.Zs + b.Zs);
    const double tau = a.tau + a.Zs * (ut - a.ut);
    const double cap = mu * std::fabs(std::fmin(s.sigma, 0.0));
    if (std::fabs(tau) <= cap) {
      s.tau = tau, s.ut = ut;
    } else {
      s.tau = tau > 0 ? cap : -cap;
      s.ut = a.ut + (s.tau - a.tau) / a.Zs;
    }
  } else {
    // Frictionless: zero shear traction; A keeps its own tangential motion relieved of
    // its shear traction.
    s.tau = 0.0;
    s.ut = a.Zs > 0 ? a.ut - a.tau / a.Zs : a.ut;
  }
  return s;
}

}  // namespace crater::multimaterial
