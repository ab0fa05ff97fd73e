#pragma once
// Radial return onto the von Mises yield surface (Wilkins 1964; Simo & Hughes ch. 3):
// an elastic trial deviator s_tr with sigma_tr = sqrt(3/2 s_tr:s_tr) > sigma_y is scaled
// back along itself, s = k s_tr, with the plastic strain increment d solving
//   sigma_tr - 3 G d = sigma_y(eps_p + d, d / dt, T, D),   k = (sigma_tr - 3 G d) / sigma_tr.
// Closed form for models linear in d; the model's own solution where it has one
// (Strength::plastic_increment: Johnson-Cook, a bracketed Halley iteration); otherwise a
// bracketed Illinois iteration, which converges for any yield stress that does not
// decrease with d (hardening, rate).
#include <cmath>

#include "solve/materials/strength/strength.hpp"

namespace crater::materials {

struct ReturnResult {
  bool plastic = false;
  double dep = 0.0;    // plastic strain increment
  double scale = 1.0;  // k
  double yield = 0.0;  // sigma_y at the returned state (= k sigma_tr when plastic)
  int iterations = 0;
};

ReturnResult radial_return(double sigma_trial, double G, const Strength& model,
                           const YieldState& state, double dt);
// The same return by the bracketed Illinois iteration whatever the model (the reference
// that the models' own solutions are tested against).
ReturnResult radial_return_bracketed(double sigma_trial, double G, const Strength& model,
                                     const YieldState& state, double dt);

// radial_return of point k of a block (Strength::return_block), its results into the block.
void return_point(const Strength& model, const ReturnBlock& b, int k, double G, double dt);

// The root of a decreasing f in [lo, hi] (f(lo) > 0 > f(hi)) by Halley's iteration from
// x, fd(x, f1, f2) returning f(x) with its first and second derivatives: each value narrows
// the bracket, and a step that would leave it bisects instead (so it converges whatever the
// curvature). Stops after a step of at most rtol x (taken: the cubic convergence leaves
// ~rtol^3), at f(x) = 0 or after max_iterations.
template <class FD>
double bracketed_halley(FD&& fd, double lo, double hi, double x, double rtol, int max_iterations,
                        int* iterations) {
  int it = 0;
  while (it < max_iterations) {
    ++it;
    double f1, f2;
    const double f = fd(x, f1, f2);
    if (f == 0.0) break;
    (f > 0.0 ? lo : hi) = x;
    // Halley's step is Newton's divided by 1 - f f2 / (2 f1^2): Newton's where that is below
    // 1/2 (far from the root, where the curvature term could turn the step around).
    const double den = 2.0 * f1 * f1 - f * f2;
    const double next = den > f1 * f1 ? x - 2.0 * f * f1 / den : x - f / f1;
    if (std::fabs(next - x) <= rtol * x) {
      // Converged; at the last bits a step may land on an end of the bracket (the noise of f).
      x = next < lo ? lo : next > hi ? hi : next;
      break;
    }
    x = next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  if (iterations) *iterations = it;
  return x;
}

// sigma_eq = sqrt(3/2 s:s) of the deviator (sxx, syy, sxy) with the out-of-plane
// component -(sxx + syy).
inline double equivalent_stress(double sxx, double syy, double sxy) {
  const double szz = -(sxx + syy);
  const double ss = sxx * sxx + syy * syy + szz * szz + 2.0 * sxy * sxy;
  return __builtin_sqrt(1.5 * ss);
}

}  // namespace crater::materials
