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
#include <algorithm>
#include <cmath>

#include "core/roots.hpp"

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

// The shear part of a contact at normal traction sigma: sticking (acoustic shear waves),
// capped by the Coulomb limit mu |sigma|; mu = 0: frictionless slip, A keeping its own
// tangential motion relieved of its shear traction.
inline void contact_shear(const FaceState& a, const FaceState& b, double mu, InterfaceState& s) {
  if (mu > 0.0 && a.Zs > 0.0 && b.Zs > 0.0) {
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
    s.tau = 0.0;
    s.ut = a.Zs > 0 ? a.ut - a.tau / a.Zs : a.ut;
  }
}

// A against B with Coulomb friction mu (0: frictionless slip).
inline InterfaceState contact(const FaceState& a, const FaceState& b, double mu, bool separation) {
  InterfaceState s;
  s.u = (b.sigma - a.sigma + a.Z * a.u + b.Z * b.u) / (a.Z + b.Z);
  s.sigma = a.sigma + a.Z * (s.u - a.u);
  if (separation && s.sigma > 0.0) return free_surface(a);
  s.contact = true;
  contact_shear(a, b, mu, s);
  return s;
}

// ---- The nonlinear problem ([interfaces] riemann = "nonlinear") ----
// Each side's normal wave curve (InterfacePhysics::wave: elastic precursor, then the shock
// Hugoniot or the release isentrope) instead of the acoustic lines: A (normal n out of A)
// reaches u* = u_A + du_A(sigma), B (normal -n out of B) u* = u_B - du_B(sigma). Both curves
// rise with sigma, so h(sigma) = u_A + du_A - u_B + du_B has one root; it is bracketed from
// the acoustic solution and found by regula falsi. The shear part stays acoustic (the
// tangential waves carry no volume change). `a_end` is A's state behind its wave, the
// ghost's bulk state.
struct SideState {
  const InterfacePhysics* phys;
  const double* w;  // primitive state probed inside the side
  FaceState face;   // along the side's own outward normal
  double nx, ny;    // the side's outward normal
};

inline double wave_du(const SideState& s, double sigma, WaveEnd* end = nullptr) {
  const WaveEnd e = s.phys->wave(s.w, s.nx, s.ny, sigma);
  if (end) *end = e;
  return e.du;
}

// Free surface: sigma* = 0; false where A's release curve gives out before zero traction
// (the caller then keeps the acoustic state).
inline bool free_surface_nonlinear(const SideState& a, InterfaceState& s, WaveEnd& a_end) {
  s = free_surface(a.face);
  const double du = wave_du(a, 0.0, &a_end);
  if (!a_end.ok || !std::isfinite(du)) return false;
  s.u = a.face.u + du;
  return true;
}

// Contact of A and B; false where the curves could not be bracketed (an EOS that gives out
// in tension on both sides): the caller keeps the acoustic state.
inline bool contact_nonlinear(const SideState& a, const SideState& b, double mu, bool separation,
                              InterfaceState& s, WaveEnd& a_end) {
  const FaceState& fa = a.face;
  const FaceState& fb = b.face;  // along -n: its u is -u_B, its tractions the same
  const FaceState fbn{-fb.u, -fb.ut, fb.sigma, fb.tau, fb.Z, fb.Zs};  // B along n
  s = contact(fa, fbn, mu, false);
  const double ub = -fb.u;
  auto h = [&](double sig) { return fa.u + wave_du(a, sig) - ub + wave_du(b, sig); };
  const double s0 = s.sigma;
  double d = 0.25 * std::max({std::fabs(s0 - fa.sigma), std::fabs(s0 - fb.sigma), 1e5});
  double lo = s0, hi = s0, h0 = h(s0);
  if (!std::isfinite(h0)) return false;
  double hlo = h0, hhi = h0;
  for (int k = 0; k < 60 && hlo > 0.0; ++k) hi = lo, hhi = hlo, lo -= d, d *= 2, hlo = h(lo);
  for (int k = 0; k < 60 && hhi < 0.0; ++k) lo = hi, hlo = hhi, hi += d, d *= 2, hhi = h(hi);
  if (!(hlo <= 0.0 && hhi >= 0.0)) return false;
  const double sig = hlo == 0.0 ? lo : hhi == 0.0 ? hi
      : illinois_root(h, lo, hi, hlo, hhi, 1e-10 * std::max(std::fabs(lo), std::fabs(hi)),
                      1e-10 * (std::fabs(fa.u) + std::fabs(ub) + 1.0), 100);
  const double du = wave_du(a, sig, &a_end);
  if (!a_end.ok) return false;
  if (separation && sig > 0.0) return free_surface_nonlinear(a, s, a_end);
  s.sigma = sig;
  s.u = fa.u + du;
  s.contact = true;
  contact_shear(fa, fbn, mu, s);
  return true;
}

}  // namespace crater::multimaterial
