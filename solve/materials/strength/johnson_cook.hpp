#pragma once
// Johnson-Cook strength, in its two rate forms, which are different models with different
// calibrations and must never be mixed up (DESIGN.md section 3):
//   log   (Johnson & Cook 1983; copper, rate0 = 1/s):   1 + c ln(rate*)
//   power (Borvik et al. 2001, paper eq. 19; Weldox 460E with rate0 = 5e-4/s): (1 + rate*)^c
//   sigma_y = [1 - beta D] [A + B eps_p^n] [rate term] [1 - T*^m],
//   T* = (T - T0)/(Tm - T0).
// Choices (documented, not in the papers): in the log form rate* < 1 is taken as 1, so the
// rate term never softens below the static curve (a ln of a vanishing rate diverges);
// T* < 0 gives no thermal hardening (factor 1) and T* >= 1 (melt) gives sigma_y = 0.
// In the power form the rate is Borvik's damaged rate r' = (1 - D) eps_p'. The hardening
// variable is eps_p itself, not Borvik's damage-accumulated r = int (1 - D) d eps_p: the
// two differ by int D d eps_p <= D_C eps_p, only where damage has grown (a documented
// simplification; carrying r would be one more scalar). D comes from the damage model
// (damage/cumulative.hpp) where the material has one, else D = 0.
#include <algorithm>
#include <cmath>

#include "solve/materials/radial_return.hpp"
#include "solve/materials/strength/strength.hpp"

namespace crater::materials {

struct JohnsonCookParams {
  double A = 0, B = 0, n = 1, c = 0, m = 1;
  double rate0 = 1.0;   // reference strain rate (1/s)
  double T0 = 293.0;    // reference (room) temperature (K)
  double Tm = 1e300;    // melt temperature (K)
  double beta = 0.0;    // damage coupling (0 or 1)
};

class JohnsonCook final : public Strength {
 public:
  enum class Rate { log, power };
  static constexpr const char* kLogName = "johnson_cook";
  static constexpr const char* kPowerName = "johnson_cook_power";
  JohnsonCook(const JohnsonCookParams& p, Rate form) : p_(p), form_(form) {}
  std::string name() const override { return form_ == Rate::log ? kLogName : kPowerName; }
  Rate form() const { return form_; }

  double rate_factor(double rate, double D) const {
    if (form_ == Rate::log) {
      const double r = rate / p_.rate0;
      return r > 1.0 ? 1.0 + p_.c * std::log(r) : 1.0;
    }
    const double r = std::max(0.0, (1.0 - D) * rate / p_.rate0);
    return r > 0.0 ? std::pow(1.0 + r, p_.c) : 1.0;  // pow(1, c) = 1: the static yield's
  }
  double thermal_factor(double T) const {
    const double ts = (T - p_.T0) / (p_.Tm - p_.T0);
    if (ts <= 0.0) return 1.0;
    if (ts >= 1.0) return 0.0;
    return 1.0 - std::pow(ts, p_.m);
  }
  double yield(const YieldState& s) const override {
    const double hard = p_.A + p_.B * (s.eps_p > 0.0 ? std::pow(s.eps_p, p_.n) : 0.0);
    return (1.0 - p_.beta * s.D) * hard * rate_factor(s.rate, s.D) * thermal_factor(s.T);
  }
  // The return's f(d) = sigma_trial - 3 G d - k H(d) R(d) with k = (1 - beta D)(1 - T*^m)
  // fixed over the return, H = A + B (eps_p + d)^n, R the rate term at d / dt, and its two
  // derivatives from H' = n (H - A) / e, H'' = (n - 1) H' / e (e = eps_p + d) and, power form
  // R = (1 + a d)^c (a = (1 - D) / (dt rate0)), R' = c a R / (1 + a d), R'' = (c - 1) a R' / (1 + a d),
  // log form R = 1 + c ln(a d) above a d = 1 (a = 1 / (dt rate0)), R' = c / d, R'' = -R' / d:
  // two powers (or a power and a log) per iteration, as exp of log (10 ns against pow's 15
  // here; bench-solids' JC+T+D 2-5 % faster). Halley's iteration (bracketed_halley) from the
  // start below takes 3-4 iterations on the plastic points of bench-solids' JC+T and JC+T+D
  // states; Newton took 5-6 from it, 6-9 from (sigma_trial - y_static) / 3G, the bracketed
  // Illinois iteration 6-30 (about 3 pow each).
  bool plastic_increment(double sigma_trial, double G, const YieldState& s, double dt,
                         double y_static, double& d, int& iterations) const override {
    const double k = (1.0 - p_.beta * s.D) * thermal_factor(s.T);
    if (!(k > 0.0)) return false;
    const double g3 = 3.0 * G;
    const bool rated = dt > 0.0 && p_.c != 0.0;
    const double a = rated ? (form_ == Rate::log ? 1.0 : std::max(0.0, 1.0 - s.D)) / (dt * p_.rate0) : 0.0;
    auto fd = [&](double x, double& f1, double& f2) {
      const double e = s.eps_p + x;
      double H = p_.A, dH = 0.0, ddH = 0.0;
      if (e > 0.0) {
        const double be = p_.B * std::exp(p_.n * std::log(e));
        H += be;
        dH = p_.n * be / e;
        ddH = (p_.n - 1.0) * dH / e;
      }
      double R = 1.0, dR = 0.0, ddR = 0.0;
      if (rated) {
        if (form_ == Rate::log) {
          const double r = a * x;
          if (r > 1.0) R = 1.0 + p_.c * std::log(r), dR = p_.c / x, ddR = -dR / x;
        } else {
          const double q = 1.0 + a * x;
          R = std::exp(p_.c * std::log(q));
          dR = p_.c * a * R / q;
          ddR = (p_.c - 1.0) * a * dR / q;
        }
      }
      f1 = -g3 - k * (dH * R + H * dR);
      f2 = -k * (ddH * R + 2.0 * dH * dR + H * ddR);
      return sigma_trial - g3 * x - k * H * R;
    };
    // The start: the rise sigma_trial - y_static = 3 G d + [y(d) - y_static] where y(d) -
    // y_static >= k B ((eps_p + d)^n - eps_p^n) + y_static (R(d) - 1), all terms rising with
    // d: the increment at which one term alone takes the whole rise bounds the root from
    // above (f <= 0 there). The least of the three: mostly the rate term's (it rises as
    // ln d), the hardening's near eps_p = 0 (infinite slope there; from (sigma_trial - y_static)
    // / 3G a trial stress 1e-9 above the static yield took 33-64 iterations).
    const double rise = sigma_trial - y_static;
    double x0 = rise / g3;
    if (p_.B > 0.0) {
      const double be = s.eps_p > 0.0 ? y_static / k - p_.A : 0.0;  // B eps_p^n
      const double xh = std::pow((be + rise / k) / p_.B, 1.0 / p_.n) - s.eps_p;
      if (xh > 0.0 && xh < x0) x0 = xh;
    }
    if (rated) {
      const double xr = form_ == Rate::log ? std::exp(rise / (p_.c * y_static)) / a
                                           : (std::pow(1.0 + rise / y_static, 1.0 / p_.c) - 1.0) / a;
      if (xr > 0.0 && xr < x0) x0 = xr;
    }
    d = bracketed_halley(fd, 0.0, sigma_trial / g3, x0, 1e-6, 100, &iterations);
    return true;
  }
  // The return over a block of points, vectorised (johnson_cook.cpp).
  void return_block(const ReturnBlock& b, double G, double dt) const override;
  bool uses_plastic_strain() const override { return true; }
  bool uses_temperature() const override { return p_.Tm < 1e299; }
  bool uses_rate() const override { return p_.c != 0.0; }

 private:
  JohnsonCookParams p_;
  Rate form_;
};

}  // namespace crater::materials
