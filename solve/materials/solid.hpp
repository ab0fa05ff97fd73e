#pragma once
// The paper's elastic-plastic solid (DESIGN.md section 3) as a CE/SE Physics: Euler
// fluxes with the full stress sigma = -p I + s, the hypoelastic deviator with Jaumann
// rotation terms, advected scalars (eps_p, T, xi, D), and, after each half step, radial
// return onto the yield surface (correct()). With Layout::stress false it is a fluid
// (Euler equations of the same EOS): "a gas state carries no stress".
//
// Components and fluxes, x first (= r in r-z), y second (= z); s_zz (plane strain) or
// s_thetatheta (r-z) = -(s_xx + s_yy):
//   F = (rho u, rho u^2 + p - sxx, rho u v - sxy, u(E + p - sxx) - v sxy, u s.., u q)
//   G = (rho v, rho u v - sxy, rho v^2 + p - syy, v(E + p - syy) - u sxy, v s.., v q)
// Sources (velocity gradients from the stored derivatives, du/dx = [(rho u)_x - u rho_x]/rho,
// CESE.md section 6), d = u_x + v_y, Phi = (u_x + v_y + [u/r])/3, Omega = (u_y - v_x)/2:
//   s_xx: sxx d + 2 Omega sxy + 2G(u_x - Phi)     s_yy: syy d - 2 Omega sxy + 2G(v_y - Phi)
//   s_xy: sxy d + Omega (syy - sxx) + G(u_y + v_x)   scalars q: q d
// ("X d" undoes the conservative advection of a non-conserved quantity: with the flux u q,
// dq/dt + div(u q) = q d is dq/dt + u.grad q = 0, a material scalar), plus in r-z the
// geometric terms -(1/r)(rho u, rho u^2 - sigma_rr + sigma_tt, rho u v - sigma_rz,
// u(E - sigma_rr) - v sigma_rz) and the hoop strain rate u/r in Phi; on the axis (r = 0)
// their limits d/dr from the stored derivatives.
//
// Elastic flux form (our choice, measured in runs/ep-piston): with G constant the elastic
// terms are divergences, 2G(u_x - Phi) = d/dx(4G u/3) - d/dy(2G v/3) (+ the hoop part
// -2G u/(3r) left as a source), G(u_y + v_x) = d/dy(G u) + d/dx(G v). Put into F and G,
// they enter the CE/SE space-time flux balance and its Jacobian like the acoustic terms,
// and the elastic wave runs at c_L at any Courant number. As sources (the paper's form) the
// precursor ran 1.4 % slow at CFL 0.8 and 0.5 % at 0.4 whatever the resolution: an O(1)
// time-discretisation error of the explicit source integration. A G that varies in space
// (damage, temperature) would need the G_x u terms back as sources.
//
// The plastic source parts of the scalars (eps_p' of S_eps_p, the heating of S_T and
// (D_C/p_f) eps_p' of S_D, DESIGN.md section 3) are not in source(): they exist only where
// the radial return finds plastic flow, so correct() adds them after each half step with
// the return's increment d eps_p (an operator split, first order in time like the return).
//
// Porosity (Layout::porosity, the void growth model of damage/void_growth.hpp): the matrix
// carries the stress, sigma = (1 - xi) sigma_s (paper eqs. A1-A3). The stored deviator is the
// matrix's (its hypoelastic law and radial return are the dense solid's, the yield stress
// being the matrix's), and the pressure is the matrix EOS at the matrix state: the voids
// carry no mass, so rho_s = rho / (1 - xi) and eps_s = eps / (1 - xi) (same specific energy),
// p = (1 - xi) p_eos(rho_s, eps_s). The paper states only A3 (sigma_s = alpha sigma, mean
// stress) and "the MG EOS" for the target; applying the one factor to the whole tensor and
// evaluating the EOS at the matrix density is our reading (the P-alpha form of its ref. [10]).
// The fluxes and the geometric sources use the porous stress; the Jacobian products carry
// its xi derivative. The void growth itself is, like the plastic terms, added in correct().
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solve/materials/damage/damage.hpp"
#include "solve/materials/damage/void_growth.hpp"
#include "solve/materials/eos/eos_state.hpp"
#include "solve/materials/layout.hpp"
#include "solve/materials/radial_return.hpp"
#include "solve/materials/solid_rows.hpp"
#include "solve/physics/physics.hpp"

namespace crater::materials {

// What to do with the stress derivatives of a point that the radial return scales by k
// (CESE.md section 6): keep them, scale them by k, or take the derivative of the returned
// field k(s) s, i.e. k (ds - s (s:ds)/(s:s)), which removes the component along s.
enum class ReturnDerivatives { keep, scale, project };

struct SolidConstants {
  double G = 0.0;               // shear modulus (Pa)
  double specific_heat = 0.0;   // J/(kg K), for the plastic heating of T
  double heat_fraction = 0.9;   // Taylor-Quinney: share of plastic work turned into heat
  double reference_T = 293.0;   // temperature used where the state carries none
  ReturnDerivatives derivatives = ReturnDerivatives::scale;
  // Elastic terms as fluxes (default) or as the paper's sources; see the class comment.
  bool elastic_flux = true;
};

template <class Eos>
class Solid final : public Physics {
 public:
  // damage (optional) accumulates D where the layout carries it (Layout::damage); voids
  // (optional) grow xi where the layout carries it (Layout::porosity).
  Solid(const Eos& eos, Layout layout, const SolidConstants& k,
        std::shared_ptr<const Strength> strength, std::string name,
        std::shared_ptr<const Damage> damage = nullptr,
        std::shared_ptr<const VoidGrowth> voids = nullptr)
      : eos_(eos), L_(layout.finish()), k_(k), strength_(std::move(strength)),
        damage_(std::move(damage)), voids_(std::move(voids)), name_(std::move(name)) {
    if (!L_.stress) strength_.reset();
    if (!strength_ || L_.D < 0) damage_.reset();
    if (!strength_ || L_.xi < 0) voids_.reset();
  }
  const Eos& eos() const { return eos_; }
  const Layout& layout() const { return L_; }
  const SolidConstants& constants() const { return k_; }
  const Strength* strength() const { return strength_.get(); }
  const Damage* damage() const { return damage_.get(); }
  const VoidGrowth* voids() const { return voids_.get(); }
  // The failure flag: D has reached the critical damage (D is capped there, the paper's
  // range 0 <= D <= D_C), or xi the critical porosity (capped there likewise). Nothing else
  // happens to a failed point yet (crack growth is a later stage); its yield stress keeps
  // the (1 - beta D_C) factor.
  bool failed(const double* U) const {
    return (damage_ && U[L_.D] >= damage_->critical()) ||
           (voids_ && U[L_.xi] >= voids_->critical());
  }
  void set_return_derivatives(ReturnDerivatives m) { k_.derivatives = m; }

  // p and s.. are the stress acting on the element ((1 - xi) times the matrix's where the
  // layout carries porosity); p_xi = dp/dxi at fixed rho, eps (porous only, else 0).
  struct Local {
    double rho, ir, u, v, p, p_rho, p_eps, c2, sxx, syy, sxy;
    double p_xi = 0.0, a = 1.0;  // a = 1 - xi
  };
  Local local(const double* U) const {
    Local l;
    l.rho = U[0];
    l.ir = 1.0 / U[0];
    l.u = U[1] * l.ir;
    l.v = U[2] * l.ir;
    const double eps = U[3] - 0.5 * (U[1] * l.u + U[2] * l.v);
    if (L_.xi >= 0) return local_porous(U, eps, l);
    const EosValue e = eos_.eval(l.rho, eps);
    l.p = e.p;
    l.p_rho = e.p_rho;
    l.p_eps = e.p_eps;
    l.c2 = e.p_rho + e.p_eps * (eps + e.p) * l.ir;  // bulk sound speed squared
    if (L_.stress) {
      l.sxx = U[L_.sxx], l.syy = U[L_.syy], l.sxy = U[L_.sxy];
    } else {
      l.sxx = l.syy = l.sxy = 0.0;
    }
    return l;
  }
  // p = a p_eos(rho / a, eps / a), a = 1 - xi: dp/drho and dp/deps are the matrix EOS's,
  // dp/dxi = -p_s + (p_rho rho + p_eps eps) / a; the sound speed is the matrix's
  // (c_s^2 = p_rho + p_eps (eps_s + p_s) / rho_s, the same expression in porous terms).
  // The acting pressure p = a p_eos(rho / a, eps / a) and its xi derivative at fixed rho, eps.
  struct PorousPressure {
    EosValue e;  // the matrix EOS at the matrix state
    double p, p_xi;
  };
  PorousPressure porous_pressure(double rho, double eps, double a) const {
    const EosValue e = eos_.eval(rho / a, eps / a);
    return {e, a * e.p, -e.p + (e.p_rho * rho + e.p_eps * eps) / a};
  }
  Local local_porous(const double* U, double eps, Local& l) const {
    const double a = 1.0 - U[L_.xi];
    const PorousPressure pp = porous_pressure(l.rho, eps, a);
    l.a = a;
    l.p = pp.p;
    l.p_rho = pp.e.p_rho;
    l.p_eps = pp.e.p_eps;
    l.p_xi = pp.p_xi;
    l.c2 = pp.e.p_rho + pp.e.p_eps * (eps + l.p) * l.ir;
    l.sxx = a * U[L_.sxx], l.syy = a * U[L_.syy], l.sxy = a * U[L_.sxy];
    return l;
  }
  // Differentials of the acting pressure and deviator along d (a conserved-variable
  // differential), porous terms included.
  double pressure_diff(const Local& l, const double* d, double deps) const {
    const double dp = l.p_rho * d[0] + l.p_eps * deps;
    return L_.xi >= 0 ? dp + l.p_xi * d[L_.xi] : dp;
  }
  void stress_diff(const Local& l, const double* U, const double* d, double& dsxx,
                   double& dsyy, double& dsxy) const {
    if (!L_.stress) {
      dsxx = dsyy = dsxy = 0.0;
    } else if (L_.xi < 0) {
      dsxx = d[L_.sxx], dsyy = d[L_.syy], dsxy = d[L_.sxy];
    } else {
      const double dxi = d[L_.xi];
      dsxx = l.a * d[L_.sxx] - U[L_.sxx] * dxi;
      dsyy = l.a * d[L_.syy] - U[L_.syy] * dxi;
      dsxy = l.a * d[L_.sxy] - U[L_.sxy] * dxi;
    }
  }
  double pressure(const double* U) const { return local(U).p; }

  void flux(const Local& l, const double* U, double* F, double* G) const {
    F[0] = U[1];
    F[1] = U[1] * l.u + l.p - l.sxx;
    F[2] = U[1] * l.v - l.sxy;
    F[3] = l.u * (U[3] + l.p - l.sxx) - l.v * l.sxy;
    G[0] = U[2];
    G[1] = U[2] * l.u - l.sxy;
    G[2] = U[2] * l.v + l.p - l.syy;
    G[3] = l.v * (U[3] + l.p - l.syy) - l.u * l.sxy;
    for (int c = 4; c < L_.n; ++c) {
      F[c] = l.u * U[c];
      G[c] = l.v * U[c];
    }
    if (L_.stress && k_.elastic_flux) {
      const double g = k_.G;
      F[L_.sxx] -= (4.0 / 3.0) * g * l.u, G[L_.sxx] += (2.0 / 3.0) * g * l.v;
      F[L_.syy] += (2.0 / 3.0) * g * l.u, G[L_.syy] -= (4.0 / 3.0) * g * l.v;
      F[L_.sxy] -= g * l.v, G[L_.sxy] -= g * l.u;
    }
  }
  // out = (dF/dU) d (axis 0) or (dG/dU) d (axis 1), from the differentials of u, v, p.
  void jac(const Local& l, const double* U, int axis, const double* d, double* out) const {
    const double du = (d[1] - l.u * d[0]) * l.ir, dv = (d[2] - l.v * d[0]) * l.ir;
    const double deps = d[3] - l.u * d[1] - l.v * d[2] + 0.5 * (l.u * l.u + l.v * l.v) * d[0];
    const double dp = pressure_diff(l, d, deps);
    double dsxx, dsyy, dsxy;
    stress_diff(l, U, d, dsxx, dsyy, dsxy);
    if (axis == 0) {
      out[0] = d[1];
      out[1] = l.u * d[1] + U[1] * du + dp - dsxx;
      out[2] = l.v * d[1] + U[1] * dv - dsxy;
      out[3] = du * (U[3] + l.p - l.sxx) + l.u * (d[3] + dp - dsxx) - dv * l.sxy - l.v * dsxy;
      for (int c = 4; c < L_.n; ++c) out[c] = du * U[c] + l.u * d[c];
      if (L_.stress && k_.elastic_flux) {
        out[L_.sxx] -= (4.0 / 3.0) * k_.G * du;
        out[L_.syy] += (2.0 / 3.0) * k_.G * du;
        out[L_.sxy] -= k_.G * dv;
      }
    } else {
      out[0] = d[2];
      out[1] = l.u * d[2] + U[2] * du - dsxy;
      out[2] = l.v * d[2] + U[2] * dv + dp - dsyy;
      out[3] = dv * (U[3] + l.p - l.syy) + l.v * (d[3] + dp - dsyy) - du * l.sxy - l.u * dsxy;
      for (int c = 4; c < L_.n; ++c) out[c] = dv * U[c] + l.v * d[c];
      if (L_.stress && k_.elastic_flux) {
        out[L_.sxx] += (2.0 / 3.0) * k_.G * dv;
        out[L_.syy] -= (4.0 / 3.0) * k_.G * dv;
        out[L_.sxy] -= k_.G * du;
      }
    }
  }
  void source(const Local& l, const double* U, const double* Ux, const double* Uy, double x,
              bool radial, double* S) const {
    const double ux = (Ux[1] - l.u * Ux[0]) * l.ir, vx = (Ux[2] - l.v * Ux[0]) * l.ir;
    const double uy = (Uy[1] - l.u * Uy[0]) * l.ir, vy = (Uy[2] - l.v * Uy[0]) * l.ir;
    const double d = ux + vy;
    double hoop = 0.0;  // u/r
    const double stt = -(l.sxx + l.syy);
    if (!radial) {
      S[0] = S[1] = S[2] = S[3] = 0.0;
    } else if (x != 0.0) {
      const double ir = 1.0 / x;
      hoop = l.u * ir;
      S[0] = -U[1] * ir;
      S[1] = -(U[1] * l.u + stt - l.sxx) * ir;
      S[2] = -(U[1] * l.v - l.sxy) * ir;
      S[3] = -(l.u * (U[3] + l.p - l.sxx) - l.v * l.sxy) * ir;
    } else {
      // On the axis (1/r) H -> dH/dr by the product rule on the stored derivatives.
      hoop = ux;
      const double deps = Ux[3] - l.u * Ux[1] - l.v * Ux[2] +
                          0.5 * (l.u * l.u + l.v * l.v) * Ux[0];
      const double dp = pressure_diff(l, Ux, deps);
      double dsxx, dsyy, dsxy;
      stress_diff(l, U, Ux, dsxx, dsyy, dsxy);
      S[0] = -Ux[1];
      S[1] = -(Ux[1] * l.u + U[1] * ux) + 2.0 * dsxx + dsyy;  // d(s_tt - s_rr) = -2 dsrr - dszz
      S[2] = -(Ux[1] * l.v + U[1] * vx - dsxy);
      S[3] = -(ux * (U[3] + l.p - l.sxx) + l.u * (Ux[3] + dp - dsxx) - vx * l.sxy - l.v * dsxy);
    }
    if (L_.stress) {
      // The stored (matrix) deviator's law: U's values, not the acting l.s.. of a porous solid.
      const double om = 0.5 * (uy - vx), g2 = 2.0 * k_.G;
      const double mxx = U[L_.sxx], myy = U[L_.syy], mxy = U[L_.sxy];
      S[L_.sxx] = mxx * d + 2.0 * om * mxy;
      S[L_.syy] = myy * d - 2.0 * om * mxy;
      S[L_.sxy] = mxy * d + om * (myy - mxx);
      if (k_.elastic_flux) {
        S[L_.sxx] -= (g2 / 3.0) * hoop;
        S[L_.syy] -= (g2 / 3.0) * hoop;
      } else {
        const double phi = (d + hoop) / 3.0;
        S[L_.sxx] += g2 * (ux - phi);
        S[L_.syy] += g2 * (vy - phi);
        S[L_.sxy] += k_.G * (uy + vx);
      }
    }
    for (int c = L_.first_scalar; c < L_.n; ++c) S[c] = U[c] * d;
  }
  // Longitudinal wave speed c_L^2 = c_b^2 + 4G/(3 rho) with strength, c_b without (for a
  // porous solid an upper bound: its acting shear modulus is (1 - xi) G).
  double wave_speed(const Local& l) const {
    const double c2 = l.c2 + (L_.stress ? 4.0 * k_.G / (3.0 * l.rho) : 0.0);
    return std::sqrt(c2 > 0.0 ? c2 : 0.0);
  }
  bool admissible(const Local& l, const double* U) const {
    for (int c = 0; c < L_.n; ++c)
      if (!std::isfinite(U[c])) return false;
    if (!(l.rho > 0.0) || !std::isfinite(l.p)) return false;
    if (L_.xi >= 0) {
      if (!(U[L_.xi] >= 0.0 && U[L_.xi] < 1.0)) return false;
      return eos_.admissible(l.rho / l.a, EosValue{l.p / l.a, l.p_rho, l.p_eps}, l.c2);
    }
    return eos_.admissible(l.rho, EosValue{l.p, l.p_rho, l.p_eps}, l.c2);
  }

  // ---- Physics ----
  std::string name() const override { return name_; }
  int components() const override { return L_.n; }
  std::vector<std::string> component_names() const override { return L_.conserved_names(); }
  std::vector<std::string> primitive_names() const override { return L_.primitive_names(); }
  void to_conserved(const double* w, double* U) const override {
    U[0] = w[0];
    U[1] = w[0] * w[1];
    U[2] = w[0] * w[2];
    if (L_.xi >= 0) {  // p = a p_eos(rho / a, eps / a)
      const double a = 1.0 - w[L_.xi];
      U[3] = a * eos_.eps_from_p(w[0] / a, w[3] / a) + 0.5 * w[0] * (w[1] * w[1] + w[2] * w[2]);
    } else {
      U[3] = eos_.eps_from_p(w[0], w[3]) + 0.5 * w[0] * (w[1] * w[1] + w[2] * w[2]);
    }
    for (int c = 4; c < L_.n; ++c) U[c] = w[c];
  }
  void to_primitive(const double* U, double* w) const override {
    const Local l = local(U);
    w[0] = l.rho, w[1] = l.u, w[2] = l.v, w[3] = l.p;
    for (int c = 4; c < L_.n; ++c) w[c] = U[c];
  }
  int parity(int c, int axis) const override {
    if (c == 1 + axis || c == L_.sxy) return -1;  // normal momentum, shear stress
    return 1;
  }
  bool has_source(const SourceSetting& s) const override {
    return s.radial || L_.n > 4;
  }
  // The row functions run a block of points at a time (solid_rows.hpp, the same
  // expressions as local/flux/jac/source, bit for bit); a point on the axis of an r-z run
  // takes the per-point path (its sources are the on-axis limits).
  void point_terms(const PointRow& r, const PointTerms& o,
                   const SourceSetting& s) const override {
    rows().point_terms(r, o, has_source(s), s.radial);
    if (s.radial)
      for (int k = 0; k < r.n; ++k)
        if (r.x[k] == 0.0) point_terms_at(r, o, s, k);
  }
  void sources(const PointRow& r, double* const* S, const SourceSetting& s) const override {
    rows().sources(r, S, s.radial);
    if (s.radial)
      for (int k = 0; k < r.n; ++k)
        if (r.x[k] == 0.0) sources_at(r, S, s, k);
  }
  // H = F + x S (the Physics default's, without its full point_terms).
  void r_weighted_sources(const PointRow& r, double* const* H) const override {
    rows().r_weighted_sources(r, H);
    for (int k = 0; k < r.n; ++k)
      if (r.x[k] == 0.0) r_weighted_sources_at(r, H, k);
  }
  void signal_speeds(const PointRow& r, double* sx, double* sy, double* sp) const override {
    rows().signal_speeds(r, sx, sy, sp);
  }
  int first_inadmissible(int n, const double* const* Urow) const override {
    return rows().first_inadmissible(n, Urow);
  }

  // The per-point path at point k of a row (the reference the row functions are checked
  // against, and the on-axis points').
  void point_terms_at(const PointRow& r, const PointTerms& o, const SourceSetting& s,
                      int k) const {
    const int N = L_.n;
    const bool src = has_source(s);
    // Zeroed: the compiler cannot see the components L_.n that jac reads are set.
    double U[kMaxComponents] = {}, Ux[kMaxComponents] = {}, Uy[kMaxComponents] = {};
    double a[kMaxComponents], b[kMaxComponents], Ut[kMaxComponents] = {};
    double F[kMaxComponents], G[kMaxComponents], t[kMaxComponents] = {};
    for (int c = 0; c < N; ++c) U[c] = r.U[c][k], Ux[c] = r.Ux[c][k], Uy[c] = r.Uy[c][k];
    const Local l = local(U);
    flux(l, U, F, G);
    jac(l, U, 0, Ux, a);
    jac(l, U, 1, Uy, b);
    if (src) source(l, U, Ux, Uy, r.x[k], s.radial, t);
    for (int c = 0; c < N; ++c) {
      Ut[c] = (src ? t[c] : 0.0) - a[c] - b[c];
      o.Ut[c][k] = Ut[c];
      o.F[c][k] = F[c];
      o.G[c][k] = G[c];
    }
    jac(l, U, 0, Uy, a);
    jac(l, U, 1, Ux, b);
    for (int c = 0; c < N; ++c) o.AUy[c][k] = a[c], o.BUx[c][k] = b[c];
    jac(l, U, 0, Ut, a);
    jac(l, U, 1, Ut, b);
    for (int c = 0; c < N; ++c) o.AUt[c][k] = a[c], o.BUt[c][k] = b[c];
  }
  void sources_at(const PointRow& r, double* const* S, const SourceSetting& s, int k) const {
    double U[kMaxComponents] = {}, Ux[kMaxComponents] = {}, Uy[kMaxComponents] = {};
    double t[kMaxComponents];
    for (int c = 0; c < L_.n; ++c) U[c] = r.U[c][k], Ux[c] = r.Ux[c][k], Uy[c] = r.Uy[c][k];
    source(local(U), U, Ux, Uy, r.x[k], s.radial, t);
    for (int c = 0; c < L_.n; ++c) S[c][k] = t[c];
  }
  void r_weighted_sources_at(const PointRow& r, double* const* H, int k) const {
    double U[kMaxComponents] = {}, Ux[kMaxComponents] = {}, Uy[kMaxComponents] = {};
    double t[kMaxComponents];
    double F[kMaxComponents], G[kMaxComponents];
    for (int c = 0; c < L_.n; ++c) U[c] = r.U[c][k], Ux[c] = r.Ux[c][k], Uy[c] = r.Uy[c][k];
    const Local l = local(U);
    flux(l, U, F, G);
    source(l, U, Ux, Uy, r.x[k], true, t);
    for (int c = 0; c < L_.n; ++c) H[c][k] = F[c] + r.x[k] * t[c];
  }
  void signal_speeds_at(const PointRow& r, double* sx, double* sy, double* sp, int k) const {
    double U[kMaxComponents] = {};
    for (int c = 0; c < L_.n; ++c) U[c] = r.U[c][k];
    const Local l = local(U);
    const double c = wave_speed(l);
    sx[k] = std::fabs(l.u) + c;
    sy[k] = std::fabs(l.v) + c;
    sp[k] = std::sqrt(l.u * l.u + l.v * l.v) + c;
  }
  bool admissible_at(const double* const* Urow, int k) const {
    double U[kMaxComponents] = {};
    for (int c = 0; c < L_.n; ++c) U[c] = Urow[c][k];
    return admissible(local(U), U);
  }
  std::string violation(const double* U) const override {
    const auto names = L_.conserved_names();
    char buf[320];
    for (int c = 0; c < L_.n; ++c)
      if (!std::isfinite(U[c])) {
        std::snprintf(buf, sizeof buf, "%s is not finite", names[c].c_str());
        return buf;
      }
    const Local l = local(U);
    if (L_.xi >= 0 && !(U[L_.xi] >= 0.0 && U[L_.xi] < 1.0))
      std::snprintf(buf, sizeof buf, "porosity xi = %.6g outside [0, 1)", U[L_.xi]);
    else if (!(l.rho > 0.0)) std::snprintf(buf, sizeof buf, "density = %.6g kg/m^3", l.rho);
    else if (!std::isfinite(l.p)) std::snprintf(buf, sizeof buf, "pressure is not finite");
    else if (!(l.c2 > 0.0) && l.p < 0.0)
      std::snprintf(buf, sizeof buf,
                    "bulk sound speed squared = %.6g m^2/s^2 at p = %.4g Pa, rho = %.6g kg/m^3: tension beyond "
                    "the EOS's range (a tensile limit, [eos] tensile_limit, or a damage model lets it fail)",
                    l.c2, l.p, l.rho);
    else if (!(l.c2 > 0.0))
      std::snprintf(buf, sizeof buf, "bulk sound speed squared = %.6g m^2/s^2", l.c2);
    else
      std::snprintf(buf, sizeof buf, "outside the %s EOS range: rho = %.6g kg/m^3, p = %.6g Pa",
                    Eos::kName, l.rho, l.p);
    return buf;
  }

  // Radial return of each new point onto the yield surface, the plastic strain increment
  // and the plastic heating chi sigma_y d eps_p / (rho C) of T (half step of length dt).
  void correct(int n, double* const* U, double* const* Ux, double* const* Uy,
               double dt) const override {
    if (!strength_) return;
    // A block at a time, each stage a loop over the block's points: the trial stresses and
    // the yield state as arrays (the state's rows of U themselves where the layout has
    // them), the pressure where the model or the damage reads it (it does not depend on s,
    // so the return leaves it), the returns in one call that a model may vectorise
    // (Strength::return_block), the damage increments likewise, then the updates, where an
    // elastic point's scale 1 and increment 0 leave its values as they are, bit for bit.
    constexpr int kB = 64;
    double se[kB], zero[kB], room[kB], p[kB], dep[kB], scale[kB], yld[kB];
    int plastic[kB];
    for (int k = 0; k < kB; ++k) zero[k] = 0.0, room[k] = k_.reference_T, p[k] = 0.0;
    const bool strength_pressure = strength_->uses_pressure();
    for (int k0 = 0; k0 < n; k0 += kB) {
      const int nb = n - k0 < kB ? n - k0 : kB;
      double* sxx = U[L_.sxx] + k0;
      double* syy = U[L_.syy] + k0;
      double* sxy = U[L_.sxy] + k0;
      for (int k = 0; k < nb; ++k) se[k] = equivalent_stress(sxx[k], syy[k], sxy[k]);
      const double* Ub[kMaxComponents];
      for (int c = 0; c < L_.n; ++c) Ub[c] = U[c] + k0;
      if (strength_pressure) rows().pressures(nb, Ub, p);
      ReturnBlock b;
      b.n = nb;
      b.sigma_trial = se;
      b.eps_p = L_.ep >= 0 ? U[L_.ep] + k0 : zero;
      b.T = L_.T >= 0 ? U[L_.T] + k0 : room;
      b.D = L_.D >= 0 ? U[L_.D] + k0 : zero;
      b.p = p;
      b.plastic = plastic, b.dep = dep, b.scale = scale, b.yield = yld;
      strength_->return_block(b, k_.G, dt);
      int any = 0;
      for (int k = 0; k < nb; ++k) {
        // A trial stress of 0 or NaN is elastic (the return's !(se > 0)).
        plastic[k] &= se[k] > 0.0;
        if (!plastic[k]) dep[k] = 0.0, scale[k] = 1.0;
        any |= plastic[k];
      }
      if (!any) continue;
      if (k_.derivatives != ReturnDerivatives::keep) {
        for (double* const* D : {Ux, Uy}) {
          double *dxx = D[L_.sxx] + k0, *dyy = D[L_.syy] + k0, *dxy = D[L_.sxy] + k0;
          const bool project = k_.derivatives == ReturnDerivatives::project;
          for (int k = 0; k < nb; ++k) {
            if (!plastic[k]) continue;
            double a = dxx[k], c = dyy[k], e = dxy[k];
            if (project) {
              const double szz = -(sxx[k] + syy[k]), dzz = -(a + c);
              const double ss = sxx[k] * sxx[k] + syy[k] * syy[k] + szz * szz + 2 * sxy[k] * sxy[k];
              const double sd = sxx[k] * a + syy[k] * c + szz * dzz + 2 * sxy[k] * e;
              const double w = sd / ss;
              a -= w * sxx[k], c -= w * syy[k], e -= w * sxy[k];
            }
            const double f = scale[k];
            dxx[k] = f * a, dyy[k] = f * c, dxy[k] = f * e;
          }
        }
      }
      for (int k = 0; k < nb; ++k) {
        const double f = scale[k];
        sxx[k] *= f, syy[k] *= f, sxy[k] *= f;
      }
      if (damage_) {
        // sigma* from the returned state: sigma_m = -p, sigma_eq = the returned yield
        // stress; the rate is the return's d eps_p / dt. (p is the trial state's: the
        // return changes s only, and p does not depend on s.)
        if (!strength_pressure) rows().pressures(nb, Ub, p);
        double tx[kB], rate[kB], inc[kB];
        for (int k = 0; k < nb; ++k) {
          tx[k] = yld[k] > 0.0 ? -p[k] / yld[k] : 0.0;
          rate[k] = dt > 0.0 ? dep[k] / dt : 0.0;
        }
        DamageBlock db;
        db.n = nb, db.triaxiality = tx, db.rate = rate, db.T = b.T, db.p = p, db.dep = dep;
        db.increment = inc;
        damage_->increment_block(db);
        double* D = U[L_.D] + k0;
        const double Dc = damage_->critical();
        for (int k = 0; k < nb; ++k) {
          if (!plastic[k]) continue;
          const double Dn = D[k] + inc[k];
          D[k] = Dn < Dc ? Dn : Dc;
        }
      }
      if (L_.T >= 0 && k_.specific_heat > 0.0) {
        // Before eps_p: b.T may be U's T row, b.eps_p its eps_p row (read by the damage).
        double* T = U[L_.T] + k0;
        const double* rho = U[0] + k0;
        const double chi = k_.heat_fraction, cv = k_.specific_heat;
        for (int k = 0; k < nb; ++k)
          if (plastic[k]) T[k] += chi * yld[k] * dep[k] / (rho[k] * cv);
      }
      if (L_.ep >= 0) {
        double* ep = U[L_.ep] + k0;
        for (int k = 0; k < nb; ++k) ep[k] += dep[k];
      }
    }
    if (voids_) grow_voids(n, U, dt);
  }

  // The void growth of eq. 13 over a half step dt at each point, at fixed rho and eps (mass
  // and energy stay; the growth lowers the matrix's tension through p = a p_eos(rho/a, eps/a)).
  // The mean stress sigma = -p is re-evaluated as xi grows, with |d sigma/d xi| = |p_xi|:
  // the relaxation is stiff (its time falls to ~1e-9 s), which VoidGrowth::advance resolves.
  // sigma(xi) is local_porous's p and p_xi (porous_pressure) with rho and eps formed once
  // (the same values: local() per evaluation was 22 % of bench-solids' VG-in-tension state).
  void grow_voids(int n, double* const* U, double dt) const {
    if (!(dt > 0.0)) return;
    // Most points grow nothing (compression, or tension below the threshold): a vectorised
    // screen finds those where the growth law may act, and only they go through it (the
    // same values: the others would leave it at its first rate, 0). bench-solids' VG state
    // in compression: see README (Speed).
    constexpr int kB = 64;
    int cand[kB];
    const VoidGrowthParams& vp = voids_->params();
    for (int k0 = 0; k0 < n; k0 += kB) {
      const int nb = n - k0 < kB ? n - k0 : kB;
      if (vp.h == 0.0) {
        const double* Ub[kMaxComponents];
        for (int c = 0; c < L_.n; ++c) Ub[c] = U[c] + k0;
        rows().growth_candidates(nb, Ub, vp.A, vp.xi0, vp.critical, cand);
      } else {
        for (int k = 0; k < nb; ++k) cand[k] = 1;
      }
      for (int j = 0; j < nb; ++j)
        if (cand[j]) grow_point(k0 + j, U, dt);
    }
  }

  // One point's growth over dt (VoidGrowth::advance).
  void grow_point(int k, double* const* U, double dt) const {
    const double rho = U[0][k], ir = 1.0 / rho;
    const double u = U[1][k] * ir, v = U[2][k] * ir;
    const double eps = U[3][k] - 0.5 * (U[1][k] * u + U[2][k] * v);
    auto sigma = [&](double x) {
      const PorousPressure pp = porous_pressure(rho, eps, 1.0 - x);
      return std::pair<double, double>(-pp.p, std::fabs(pp.p_xi));
    };
    U[L_.xi][k] = voids_->advance(U[L_.xi][k], dt, sigma);  // xi itself where nothing grows
  }

 private:
  SolidRows<Eos> rows() const { return SolidRows<Eos>(eos_, L_, k_.G, k_.elastic_flux); }

  Eos eos_;
  Layout L_;
  SolidConstants k_;
  std::shared_ptr<const Strength> strength_;
  std::shared_ptr<const Damage> damage_;
  std::shared_ptr<const VoidGrowth> voids_;
  std::string name_;
};

}  // namespace crater::materials
