#include "solve/exact/ep_piston.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crater::exact {

double EpPiston::deviator(double rho) const {
  return std::max(-(4.0 / 3.0) * m_.G * std::log(rho / m_.rho0), -2.0 * m_.Y / 3.0);
}

EpState EpPiston::jump(const EpState& a, double rho_b, double sb, double& D) const {
  const double Va = 1.0 / a.rho, Vb = 1.0 / rho_b, dV = Va - Vb;
  const double Pa = a.p - a.sxx;
  // Energy jump: g(e) = e - e_a - (P_a + p(rho_b, e) - s_b) dV / 2 = 0, by secant-Newton
  // (one step for an EOS linear in e, such as Mie-Gruneisen).
  auto g = [&](double e) { return e - a.e - 0.5 * (Pa + m_.pressure(rho_b, e) - sb) * dV; };
  double e = a.e + 0.5 * (Pa + m_.pressure(rho_b, a.e) - sb) * dV;
  for (int it = 0; it < 60; ++it) {
    const double h = 1e-6 * (std::fabs(e) + 1.0);
    const double ge = g(e), dg = (g(e + h) - ge) / h;
    const double step = ge / dg;
    e -= step;
    if (std::fabs(step) <= 1e-14 * (std::fabs(e) + 1e-3)) break;
  }
  EpState b;
  b.rho = rho_b;
  b.e = e;
  b.sxx = sb;
  b.p = m_.pressure(rho_b, e);
  const double dP = (b.p - sb) - Pa;
  if (!(dP > 0.0 && dV > 0.0)) throw std::runtime_error("ep_piston: not a compressive shock");
  b.u = a.u + std::sqrt(dP * dV);
  D = a.u + std::sqrt(dP / dV) / a.rho;
  return b;
}

EpState EpPiston::jump_to_speed(const EpState& a, double lo, double hi, double up,
                                bool plastic, double& D) const {
  // Bisection on the density behind: u_b grows with rho_b along the Hugoniot.
  auto sb = [&](double r) { return plastic ? -2.0 * m_.Y / 3.0 : deviator(r); };
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    double d;
    if (jump(a, mid, sb(mid), d).u < up) lo = mid;
    else hi = mid;
    if (hi - lo <= 1e-15 * hi) break;
  }
  return jump(a, 0.5 * (lo + hi), sb(0.5 * (lo + hi)), D);
}

EpPiston::EpPiston(const EpMaterial& m, double up) : m_(m), up_(up) {
  if (!(up > 0.0)) throw std::invalid_argument("ep_piston: the piston speed must be positive");
  s0_.rho = m.rho0;
  s0_.p = m.pressure(m.rho0, 0.0);
  rho_y_ = m.rho0 * std::exp(m.Y / (2.0 * m.G));
  double dy;
  const EpState yield = jump(s0_, rho_y_, -2.0 * m.Y / 3.0, dy);
  const double top = std::min(m.rho_max, 20.0 * m.rho0) * (1.0 - 1e-9);
  if (up <= yield.u) {
    s1_ = s2_ = jump_to_speed(s0_, m.rho0 * (1.0 + 1e-15), rho_y_, up, false, d1_);
    d2_ = d1_;
    return;
  }
  plastic_ = true;
  double d2;
  const EpState two = jump_to_speed(yield, rho_y_ * (1.0 + 1e-15), top, up, true, d2);
  if (d2 < dy) {
    waves_ = 2;
    s1_ = yield, s2_ = two, d1_ = dy, d2_ = d2;
    return;
  }
  // Overdriven: one plastic shock from rest.
  s1_ = s2_ = jump_to_speed(s0_, rho_y_, top, up, true, d1_);
  d2_ = d1_;
}

EpState EpPiston::sample(double xi) const {
  if (xi > d1_) return s0_;
  if (xi > d2_) return s1_;
  return s2_;
}

Json to_json(const EpState& s) {
  Json j = Json::object();
  j["rho"] = s.rho;
  j["u"] = s.u;
  j["p"] = s.p;
  j["sxx"] = s.sxx;
  j["sigma_xx"] = s.sigma_xx();
  j["e"] = s.e;
  return j;
}

}  // namespace crater::exact
