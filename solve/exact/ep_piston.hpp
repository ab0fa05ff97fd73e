#pragma once
// Exact solution of the elastic-plastic piston (Udaykumar et al., JCP 186 (2003); the
// data README): a 1D solid at rest, hypoelastic-perfectly plastic with any EOS
// p(rho, e), driven by a piston at speed up. In uniaxial strain the hypoelastic law
// integrates exactly, s_xx = -(4/3) G ln(rho/rho0), until |s_xx| = 2Y/3 (von Mises), i.e.
// at rho_y = rho0 exp(Y / 2G). Both waves are shocks satisfying the jump conditions in the
// normal stress P = p - s_xx (compression positive):
//   m = rho_a (D - u_a),  u_b - u_a = sqrt((P_b - P_a)(V_a - V_b)),
//   e_b - e_a = (P_a + P_b)(V_a - V_b)/2.
// up below the yield velocity: one elastic wave. Above it: an elastic precursor to the
// yield state and a plastic shock to s_xx = -2Y/3; when the plastic shock would outrun
// the precursor (overdriven) a single plastic shock from rest.
#include <functional>

#include "core/json.hpp"

namespace crater::exact {

struct EpMaterial {
  double rho0 = 2790.0, G = 28.6e9, Y = 0.26e9;
  std::function<double(double rho, double e)> pressure;  // EOS, e specific internal energy
  double rho_max = 1e300;  // where the EOS ceases to be valid (Hugoniot pole)
};

// Lab frame: material ahead at rest, the piston face starts at x = 0 and moves at up.
struct EpState {
  double rho = 0, u = 0, p = 0, e = 0, sxx = 0;
  double sigma_xx() const { return -p + sxx; }  // total axial stress, tension positive
};

// The state as the verification reports write it: rho, u, p, sxx, sigma_xx, e.
Json to_json(const EpState& s);

class EpPiston {
 public:
  EpPiston(const EpMaterial& m, double piston_speed);
  int waves() const { return waves_; }           // 1 or 2
  bool plastic() const { return plastic_; }      // the material behind has yielded
  double precursor_speed() const { return d1_; }  // elastic (or single) wave, lab frame
  double plastic_speed() const { return d2_; }    // plastic shock (== d1 for one wave)
  const EpState& ahead() const { return s0_; }
  const EpState& middle() const { return s1_; }   // between the waves (yield state)
  const EpState& behind() const { return s2_; }   // next to the piston
  double yield_density() const { return rho_y_; }
  // State at x/t (lab frame, x from the piston's initial position; x/t >= up).
  EpState sample(double xi) const;

 private:
  // Shock from a to density rho_b with deviator sb; returns b and sets D.
  EpState jump(const EpState& a, double rho_b, double sb, double& D) const;
  EpState jump_to_speed(const EpState& a, double lo, double hi, double up, bool plastic,
                        double& D) const;
  double deviator(double rho) const;
  EpMaterial m_;
  double up_, rho_y_ = 0, d1_ = 0, d2_ = 0;
  int waves_ = 1;
  bool plastic_ = false;
  EpState s0_, s1_, s2_;
};

}  // namespace crater::exact
