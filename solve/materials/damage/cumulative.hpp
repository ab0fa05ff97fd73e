#pragma once
// Børvik's cumulative damage (Borvik et al. 2001; paper eqs. 20-21, DESIGN.md section 3):
//   dD/dt = (D_C / p_f) deps_p/dt,
//   p_f = [D1 + D2 exp(D3 sigma*)] [1 + rate*]^D4 [1 + D5 T*],
//   sigma* = sigma_m / sigma_eq, rate* = deps_p/dt / rate0, T* = (T - T0)/(Tm - T0).
// D reaches D_C when the plastic strain accumulated at a fixed state equals p_f.
// Choices (documented): the paper's eq. 21 writes the raw rate in [1 + eps_p']^D4; we
// normalise it by the reference rate of Borvik's calibration (DESIGN.md: rate*), the same
// rate0 as the Johnson-Cook power form. T* < 0 counts as 0 (no cold embrittlement beyond
// the calibration). A p_f <= 0 (possible only with D5 < 0 near melt) fails the point at once.
#include <algorithm>
#include <cmath>

#include "solve/materials/damage/damage.hpp"

namespace crater::materials {

struct CumulativeDamageParams {
  double D1 = 0, D2 = 0, D3 = 0, D4 = 0, D5 = 0;
  double critical = 1.0;  // D_C
  double rate0 = 1.0;     // reference strain rate (1/s)
  double T0 = 293.0;      // reference (room) temperature (K)
  double Tm = 1e300;      // melt temperature (K); only read where D5 != 0
};

class CumulativeDamage final : public Damage {
 public:
  static constexpr const char* kName = "cumulative";
  explicit CumulativeDamage(const CumulativeDamageParams& p) : p_(p) {}
  std::string name() const override { return kName; }
  const CumulativeDamageParams& params() const { return p_; }

  double fracture_strain(const DamageState& s) const {
    const double tri = p_.D1 + p_.D2 * std::exp(p_.D3 * s.triaxiality);
    const double rate = std::pow(1.0 + std::max(0.0, s.rate) / p_.rate0, p_.D4);
    double temp = 1.0;
    if (p_.D5 != 0.0) temp += p_.D5 * std::max(0.0, (s.T - p_.T0) / (p_.Tm - p_.T0));
    return tri * rate * temp;
  }
  double increment(const DamageState& s, double dep) const override {
    if (!(dep > 0.0)) return 0.0;
    const double pf = fracture_strain(s);
    if (!(pf > 0.0)) return p_.critical;
    return p_.critical * dep / pf;
  }
  double critical() const override { return p_.critical; }
  void increment_block(const DamageBlock& b) const override;  // cumulative.cpp
  bool uses_temperature() const override { return p_.D5 != 0.0; }

 private:
  CumulativeDamageParams p_;
};

}  // namespace crater::materials
