// JH-2's radial return and damage increments over a block of points, vectorised.
//
// Without the surfaces' caps (the default) the yield stress is the static one times the rate
// term, sigma_y(d) = y_s R(d), R = 1 + C ln(d / (dt rate0)) above d1 = dt rate0 and 1 below:
// the return is the closed form (sigma_trial - y_s) / 3G where that is at most d1, else the
// root of g(d) = sigma_trial - 3G d - y_s R(d), convex and decreasing, by Newton's iteration
// from the closed form (g < 0 there; the first step lands left of the root and the rest rise
// to it monotonically) to a step of 1e-12 d, in lockstep over the block (3-5 steps). With
// a cap the points go to the point-by-point return (radial_return's bracketed iteration).
#include <cmath>

#include "core/vector_math.hpp"
#include "solve/materials/damage/jh2_damage.hpp"
#include "solve/materials/radial_return.hpp"
#include "core/row_clones.hpp"
#include "solve/materials/strength/jh2.hpp"

namespace crater::materials {

namespace {

constexpr int kBlock = 64;

// (Free functions: GCC's target clones cannot be virtual.)
CRATER_ROW_CLONES void jh2_returns(const Jh2Params& q, const ReturnBlock& b, double G, double dt) {
  const double A = q.A, N = q.N, Bf = q.B, M = q.M, C = q.C, Tt = q.T, phel = q.p_hel;
  const double shel = q.sigma_hel(), g3 = 3.0 * G, d1 = dt * q.rate0;
  const bool rated = dt > 0.0 && C != 0.0;
  for (int k0 = 0; k0 < b.n; k0 += kBlock) {
    const int nb = b.n - k0 < kBlock ? b.n - k0 : kBlock;
    const double *st = b.sigma_trial + k0, *p = b.p + k0, *D = b.D + k0;
    int* plastic = b.plastic + k0;
    double *dep = b.dep + k0, *scale = b.scale + k0, *yield = b.yield + k0;
    double x[kBlock];
    int done[kBlock], active = 0;
#pragma omp simd reduction(+ : active)
    for (int k = 0; k < nb; ++k) {
      const double xi = (p[k] + Tt) / phel, xf = p[k] / phel;
      const double si = xi > 0.0 ? A * vmath::pow_pos(xi, N) : 0.0;
      const double sf = xf > 0.0 ? Bf * vmath::pow_pos(xf, M) : 0.0;
      const double ys = (si - D[k] * (si - sf)) * shel;
      const int pl = st[k] > ys;
      const double d0 = (st[k] - ys) / g3;
      // Above d1 the rate term acts: Newton from d0 (below, x[k] = d0 is the root).
      const int newton = pl & rated & (d0 > d1);
      plastic[k] = pl, yield[k] = ys;
      x[k] = pl ? d0 : 0.0;
      done[k] = !newton;
      active += newton;
    }
    if (active) {
      for (int it = 0; it < 60; ++it) {
        int left = 0;
#pragma omp simd reduction(+ : left)
        for (int k = 0; k < nb; ++k) {
          const double d = x[k], ys = yield[k];
          const double g = st[k] - g3 * d - ys * (1.0 + C * vmath::log(d / d1));
          const double g1 = -g3 - ys * C / d;
          double next = d - g / g1;
          next = next > d1 ? next : d1;  // the root is above d1 (g(d1) > 0)
          const int conv = std::fabs(next - d) <= 1e-12 * d;
          x[k] = done[k] ? d : next;
          done[k] = done[k] | conv;
          left += 1 - done[k];
        }
        if (left == 0) break;
      }
    }
#pragma omp simd
    for (int k = 0; k < nb; ++k) {
      const double cap = st[k] / g3;
      const double d = x[k] > cap ? cap : x[k];
      const double sn = st[k] - g3 * d;
      dep[k] = plastic[k] ? d : 0.0;
      scale[k] = plastic[k] ? sn / st[k] : 1.0;
      yield[k] = plastic[k] ? sn : yield[k];
    }
  }
}

CRATER_ROW_CLONES void jh2_increments(const Jh2DamageParams& q, const DamageBlock& b) {
  const double D1 = q.D1, D2 = q.D2, Tt = q.T, phel = q.p_hel;
  const double *p = b.p, *dep = b.dep;
  double* out = b.increment;
#pragma omp simd
  for (int k = 0; k < b.n; ++k) {
    const double x = (p[k] + Tt) / phel;
    const double ef = x > 0.0 ? D1 * vmath::pow_pos(x, D2) : 0.0;
    out[k] = dep[k] > 0.0 ? (ef > 0.0 ? dep[k] / ef : 1.0) : 0.0;
  }
}

}  // namespace

void Jh2::return_block(const ReturnBlock& b, double G, double dt) const {
  if (std::isfinite(p_.intact_max) || std::isfinite(p_.fractured_max)) {
    Strength::return_block(b, G, dt);
    return;
  }
  jh2_returns(p_, b, G, dt);
}

void Jh2Damage::increment_block(const DamageBlock& b) const { jh2_increments(p_, b); }

}  // namespace crater::materials
