#pragma once
// The yield stress of a strength model, sigma_y(eps_p, rate, T, D, p), behind one interface:
// the radial return (radial_return.hpp) asks for it, and the solid's state layout asks
// which state variables it depends on, so that a scene carries only the fields it needs.
#include <string>

namespace crater::materials {

// The state a yield stress may depend on. rate is the equivalent plastic strain rate (1/s).
struct YieldState {
  double eps_p = 0.0;
  double rate = 0.0;
  double T = 293.0;
  double D = 0.0;
  double p = 0.0;  // pressure (compression positive), for the pressure-dependent models
};

// The radial return of n points at once (Strength::return_block): each point's equivalent
// trial stress and the state its yield stress reads, as arrays; the results per point.
struct ReturnBlock {
  int n = 0;
  const double* sigma_trial = nullptr;  // sigma_eq of the trial deviator, > 0
  const double *eps_p = nullptr, *T = nullptr, *D = nullptr, *p = nullptr;
  int* plastic = nullptr;  // 1 where the point returns, 0 where it stays elastic
  double* dep = nullptr;   // plastic strain increment (0 where elastic)
  double* scale = nullptr;  // k of s = k s_trial (1 where elastic)
  double* yield = nullptr;  // the yield stress at the returned state (elastic: the static one)
};

class Strength {
 public:
  virtual ~Strength() = default;
  virtual std::string name() const = 0;
  virtual double yield(const YieldState& s) const = 0;
  virtual bool uses_plastic_strain() const { return false; }
  virtual bool uses_temperature() const { return false; }
  virtual bool uses_rate() const { return false; }
  // Whether the yield stress reads the pressure (JH-2): the solid then gives it.
  virtual bool uses_pressure() const { return false; }
  // For models linear in the plastic-strain increment (perfectly plastic, linear
  // hardening): sigma_y(eps_p + d) = y0 + h d. Lets the return solve in closed form.
  virtual bool linear(const YieldState& /*s*/, double& /*y0*/, double& /*h*/) const {
    return false;
  }
  // For models smooth in the plastic-strain increment d (Johnson-Cook): the increment of
  // the radial return, the root of sigma_trial - 3 G d = sigma_y(eps_p + d, d / dt, T, D, p)
  // for a sigma_trial above the static y_static = yield(s), solved by the model itself (the
  // factors that do not depend on d evaluated once, Halley on its analytic slope and curvature). false
  // leaves it to the bracketed iteration of radial_return.
  virtual bool plastic_increment(double /*sigma_trial*/, double /*G*/, const YieldState& /*s*/,
                                 double /*dt*/, double /*y_static*/, double& /*d*/,
                                 int& /*iterations*/) const {
    return false;
  }
  // The radial return (radial_return.hpp) of a block of points with the rate d / dt. The
  // default returns them one by one (radial_return); a model may override it with one that
  // the compiler vectorises over the points (Johnson-Cook), the same returns to the
  // iteration's tolerance.
  virtual void return_block(const ReturnBlock& b, double G, double dt) const;
};

}  // namespace crater::materials
