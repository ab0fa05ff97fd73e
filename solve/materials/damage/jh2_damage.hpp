#pragma once
// JH-2 damage (Johnson & Holmquist 1994): D = sum d eps_p / eps_f with the plastic strain to
// fracture at constant pressure eps_f = D1 (P* + T*)^D2 (P* = P / P_HEL, T* = T / P_HEL, the
// strength's normalisation, strength/jh2.hpp). Where P* + T* <= 0 (tension beyond the
// hydrostatic limit) eps_f is 0: any plastic strain fractures the point at once. D runs
// from 0 (intact) to 1 (fractured: the strength is the fractured surface); D = 1 is the
// solid's failure flag. An option of the jh2 strength (damage = true); off by default.
#include <cmath>
#include <string>

#include "solve/materials/damage/damage.hpp"

namespace crater::materials {

struct Jh2DamageParams {
  double D1 = 0.053, D2 = 0.85;
  double T = 0.15e9, p_hel = 2.9e9;  // the strength's
};

class Jh2Damage final : public Damage {
 public:
  static constexpr const char* kName = "jh2";
  explicit Jh2Damage(const Jh2DamageParams& p) : p_(p) {}
  std::string name() const override { return kName; }
  double fracture_strain(double p) const {
    const double x = (p + p_.T) / p_.p_hel;
    return x > 0.0 ? p_.D1 * std::pow(x, p_.D2) : 0.0;
  }
  double increment(const DamageState& s, double dep) const override {
    if (!(dep > 0.0)) return 0.0;
    const double ef = fracture_strain(s.p);
    return ef > 0.0 ? dep / ef : 1.0;
  }
  double critical() const override { return 1.0; }
  void increment_block(const DamageBlock& b) const override;  // strength/jh2.cpp

 private:
  Jh2DamageParams p_;
};

}  // namespace crater::materials
