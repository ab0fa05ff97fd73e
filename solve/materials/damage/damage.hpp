#pragma once
// A damage model, D(t) accumulated from the plastic flow, behind one interface: the solid
// asks for the increment of D over a plastic strain increment, and the registry asks
// what state the model reads (so that T is carried only where the model needs it).
// D lives in [0, critical()]: a point whose D reaches critical() has failed. Failure is
// only flagged (D == critical() in the state, see Solid::failed); the crack growth that
// consumes the flag (DESIGN.md section 4.4) is a later issue.
#include <string>

namespace crater::materials {

// What a fracture strain may depend on at a plastic point.
struct DamageState {
  double triaxiality = 0.0;  // sigma* = sigma_m / sigma_eq, sigma_m = -p (tension positive)
  double rate = 0.0;         // equivalent plastic strain rate (1/s)
  double T = 293.0;          // temperature (K)
  double p = 0.0;            // pressure (compression positive)
};

// The damage increments of n points at once (Damage::increment_block): each point's state
// and plastic strain increment as arrays (dep = 0 where a point stayed elastic).
struct DamageBlock {
  int n = 0;
  const double *triaxiality = nullptr, *rate = nullptr, *T = nullptr, *p = nullptr, *dep = nullptr;
  double* increment = nullptr;
};

class Damage {
 public:
  virtual ~Damage() = default;
  virtual std::string name() const = 0;
  // Damage added by the plastic strain increment dep at the state s.
  virtual double increment(const DamageState& s, double dep) const = 0;
  virtual double critical() const = 0;
  virtual bool uses_temperature() const { return false; }
  // increment() of a block of points; the default calls it point by point, a model may
  // override it with one that the compiler vectorises (cumulative.cpp).
  virtual void increment_block(const DamageBlock& b) const;
};

}  // namespace crater::materials
