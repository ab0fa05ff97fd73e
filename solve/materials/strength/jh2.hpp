#pragma once
// Johnson-Holmquist JH-2 strength of brittle solids (Johnson & Holmquist 1994; the glass of
// the paper's spall case, table 3). Normalised by the stress and pressure at the Hugoniot
// elastic limit, sigma* = sigma / sigma_HEL, P* = P / P_HEL, T* = T / P_HEL:
//   intact     sigma_i* = A (P* + T*)^N (1 + C ln rate*),   0 where P* + T* <= 0
//   fractured  sigma_f* = B (P*)^M (1 + C ln rate*),        0 where P* <= 0
//   sigma* = sigma_i* - D (sigma_i* - sigma_f*),
// with the damage D = sum d eps_p / eps_f, eps_f = D1 (P* + T*)^D2 (jh2_damage.hpp, an
// option). sigma_HEL = 3/2 (HEL - P_HEL) (the HEL in uniaxial strain is P_HEL plus two
// thirds of the equivalent stress there).
//
// Choices (documented):
//   * P_HEL is derived, not tabulated: the material's HEL (measured) and its own uniaxial
//     elastic path, HEL = p_eos(mu) + (4/3) G ln(1 + mu) (the hypoelastic deviator of this
//     code in uniaxial strain), solved for mu, P_HEL = p_eos(mu). For the soda-lime glass
//     (HEL 5.95 GPa, G 30.4 GPa, the cubic EOS of the paper) P_HEL = 2.90 GPa, against the
//     2.92 GPa tabulated with a different EOS (Holmquist et al. 1995): the model's own EOS
//     then reaches the intact surface where the glass's HEL was measured. (The tabulated
//     2.92 GPa is reproduced by Holmquist's K2 = -138 GPa with the deviator (4/3) G mu/(1 + mu):
//     2.920 GPa; the paper's K2 = -130 GPa gives 2.948 GPa with that strain measure, 2.845
//     with (4/3) G mu, 2.896 with this code's (4/3) G ln(1 + mu).)
//   * rate* below 1 is taken as 1 (as the log form of Johnson-Cook): the rate term never
//     softens below the quasi-static surfaces.
//   * The surfaces' caps (sigma_i,max*, sigma_f,max*) are optional keys, none by default
//     (the paper gives none).
//   * Bulking (the pressure increment from the lost elastic energy, beta) is not modelled:
//     beta = 0, JH-2's own default for glass in the paper's use.
//   * The hydrostatic tensile limit -T (1 - D) is not enforced by the strength: where
//     P* + T* <= 0 the intact strength is 0 (the deviator returns to 0), the pressure
//     stays the EOS's. The EOS's own `tensile_limit` (polynomial.hpp, mie_gruneisen.hpp)
//     floors it at -T (rho/rho0)^2, T the material's; the damage's (1 - D) is not applied.
#include <algorithm>
#include <cmath>
#include <limits>

#include "solve/materials/strength/strength.hpp"

namespace crater::materials {

struct Jh2Params {
  double A = 0.93, N = 0.77, B = 0.088, M = 0.35, C = 0.003;
  double T = 0.15e9;      // maximum hydrostatic tension (Pa)
  double hel = 5.95e9;    // Hugoniot elastic limit (Pa)
  double p_hel = 2.9e9;   // pressure at the HEL (Pa), derived (see above)
  double rate0 = 1.0;     // reference strain rate (1/s)
  double intact_max = std::numeric_limits<double>::infinity();    // sigma_i,max*
  double fractured_max = std::numeric_limits<double>::infinity();  // sigma_f,max*
  double sigma_hel() const { return 1.5 * (hel - p_hel); }
};

class Jh2 final : public Strength {
 public:
  static constexpr const char* kName = "jh2";
  explicit Jh2(const Jh2Params& p) : p_(p) {}
  const Jh2Params& params() const { return p_; }
  std::string name() const override { return kName; }
  bool uses_rate() const override { return true; }
  bool uses_pressure() const override { return true; }

  double rate_term(double rate) const {
    const double r = rate / p_.rate0;
    return r > 1.0 ? 1.0 + p_.C * std::log(r) : 1.0;
  }
  // Normalised surfaces at the pressure p (compression positive).
  double intact(double p, double rate) const {
    const double x = (p + p_.T) / p_.p_hel;
    return x > 0.0 ? std::min(p_.A * std::pow(x, p_.N) * rate_term(rate), p_.intact_max) : 0.0;
  }
  double fractured(double p, double rate) const {
    const double x = p / p_.p_hel;
    return x > 0.0 ? std::min(p_.B * std::pow(x, p_.M) * rate_term(rate), p_.fractured_max) : 0.0;
  }
  double yield(const YieldState& s) const override {
    const double si = intact(s.p, s.rate), sf = fractured(s.p, s.rate);
    return (si - s.D * (si - sf)) * p_.sigma_hel();
  }

  // The return of a block, vectorised where the surfaces have no cap (jh2.cpp).
  void return_block(const ReturnBlock& b, double G, double dt) const override;

  // P_HEL from the HEL along the uniaxial elastic path of a material with shear modulus G
  // and pressure p_eos(mu): the root of p_eos(mu) + (4/3) G ln(1 + mu) = HEL (bisection:
  // both terms rise with mu on the EOS's calibrated range).
  template <class Pressure>
  static double derive_p_hel(double hel, double G, Pressure&& p_eos) {
    double lo = 0.0, hi = 1.0;
    auto f = [&](double mu) { return p_eos(mu) + 4.0 / 3.0 * G * std::log1p(mu) - hel; };
    if (!(f(hi) > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) < 0.0 ? lo : hi) = mid;
    }
    return p_eos(0.5 * (lo + hi));
  }

 private:
  Jh2Params p_;
};

}  // namespace crater::materials
