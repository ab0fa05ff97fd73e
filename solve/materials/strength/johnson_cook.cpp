// Johnson-Cook's radial return of a block of points, vectorised over the points.
//
// The same return as radial_return + plastic_increment (the static yield, the start, the
// bracketed Halley iteration to a step of 1e-6 d), written as loops over the block with
// selects instead of branches and core/vector_math.hpp's exp and log instead of glibc's,
// so that each loop is built 8, 4 or 2 points wide (row_clones.hpp). The plastic points are
// gathered first and iterate in lockstep: a point that has converged keeps its value while
// the others finish (the block takes its slowest point's count: the point-by-point iteration
// takes 3-4 on bench-solids' states). Points with k = (1 - beta D)(1 - T*^m) <= 0 (melted, or
// fully damaged with beta = 1), where the yield stress does not depend on d, go to the
// point-by-point return. Measured (bench-solids, 1 thread, AMD EPYC Zen 5, the build before and this one in
// one run): JC+T 623 -> 360 ns per cell update (the Euler gas 82-84); the return's share of
// the state's time 37 % (glibc's pow, exp, log and the iteration) -> 17 %.
#include <algorithm>
#include <cmath>

#include "core/row_clones.hpp"
#include "core/vector_math.hpp"
#include "solve/materials/radial_return.hpp"
#include "solve/materials/strength/johnson_cook.hpp"

namespace crater::materials {

namespace {

constexpr int kBlock = 64;

enum class RateTerm { none, log, power };

// The start and Halley's iteration for np gathered points, in lockstep (bracketed_halley,
// radial_return.hpp, lane by lane; a lane that has converged keeps its x). The rate form is
// a template argument and every condition a select on 0/1 integers, so that the loops hold
// no branch (with one, GCC builds them scalar).
template <RateTerm form>
CRATER_ROW_INLINE void lockstep(const JohnsonCookParams& p_, int np, const double* s, const double* e0,
                                const double* kk, const double* ys, const double* a, double g3,
                                double* x) {
  const double A = p_.A, B = p_.B, n = p_.n, c = p_.c;
  double lo[kBlock], hi[kBlock];
  int done[kBlock];
  // The start (johnson_cook.hpp's plastic_increment says why): the least of the increments
  // at which one term alone takes the whole rise.
  const double inv_n = 1.0 / n, inv_c = c != 0.0 ? 1.0 / c : 0.0;
  const int hard = B > 0.0;
#pragma omp simd
  for (int j = 0; j < np; ++j) {
    const double rise = s[j] - ys[j];
    double x0 = rise / g3;
    const double be = e0[j] > 0.0 ? ys[j] / kk[j] - A : 0.0;
    const double xh = vmath::pow_pos((be + rise / kk[j]) / (hard ? B : 1.0), inv_n) - e0[j];
    x0 = hard & (xh > 0.0) & (xh < x0) ? xh : x0;
    if constexpr (form != RateTerm::none) {
      const double xr = form == RateTerm::log ? vmath::exp(rise / (c * ys[j])) / a[j]
                                              : (vmath::pow_pos(1.0 + rise / ys[j], inv_c) - 1.0) / a[j];
      x0 = (xr > 0.0) & (xr < x0) ? xr : x0;
    }
    x[j] = x0, lo[j] = 0.0, hi[j] = s[j] / g3, done[j] = 0;
  }
  constexpr double rtol = 1e-6;
  for (int it = 0; it < 100; ++it) {
    int active = 0;
#pragma omp simd reduction(+ : active)
    for (int j = 0; j < np; ++j) {
      const double xj = x[j], e = e0[j] + xj;
      const int pos = e > 0.0;
      const double be = pos ? B * vmath::exp(n * vmath::log(e)) : 0.0;
      const double H = A + be;
      const double dH = pos ? n * be / e : 0.0;
      const double ddH = pos ? (n - 1.0) * dH / e : 0.0;
      double R = 1.0, dR = 0.0, ddR = 0.0;
      if constexpr (form == RateTerm::log) {
        const double r = a[j] * xj;
        const int up = r > 1.0;
        R = up ? 1.0 + c * vmath::log(r) : 1.0;
        dR = up ? c / xj : 0.0;
        ddR = up ? -dR / xj : 0.0;
      } else if constexpr (form == RateTerm::power) {
        const double q = 1.0 + a[j] * xj;
        R = vmath::exp(c * vmath::log(q));
        dR = c * a[j] * R / q;
        ddR = (c - 1.0) * a[j] * dR / q;
      }
      const double k = kk[j];
      const double f1 = -g3 - k * (dH * R + H * dR);
      const double f2 = -k * (ddH * R + 2.0 * dH * dR + H * ddR);
      const double f = s[j] - g3 * xj - k * H * R;
      const int above = f > 0.0;
      const double l = above ? xj : lo[j], h = above ? hi[j] : xj;
      const double den = 2.0 * f1 * f1 - f * f2;
      const double next = den > f1 * f1 ? xj - 2.0 * f * f1 / den : xj - f / f1;
      const int conv = std::fabs(next - xj) <= rtol * xj;
      const double landed = next < l ? l : next > h ? h : next;
      const double inside = (next > l) & (next < h) ? next : 0.5 * (l + h);
      const int keep = done[j] | (f == 0.0);
      x[j] = keep ? xj : conv ? landed : inside;
      lo[j] = keep ? lo[j] : l;
      hi[j] = keep ? hi[j] : h;
      done[j] = keep | conv;
      active += 1 - done[j];
    }
    if (active == 0) break;
  }
}

// The static yield stress and k = (1 - beta D)(1 - T*^m) of nb points, the plastic flag and
// the elastic results; hot: some point has T > T0 (else T* <= 0 and the thermal factor is
// 1), strained: some has eps_p > 0 (else the hardening is A): the same values either way.
template <bool hot, bool strained>
CRATER_ROW_INLINE void static_yield(const JohnsonCookParams& p_, int nb, const double* st, const double* ep,
                                    const double* T, const double* D, double* kf, int* plastic, double* dep,
                                    double* scale, double* yield) {
  const double A = p_.A, B = p_.B, n = p_.n, m = p_.m, beta = p_.beta;
  const double T0 = p_.T0, dT = p_.Tm - p_.T0;
#pragma omp simd
  for (int k = 0; k < nb; ++k) {
    double th = 1.0, hard = A;
    if constexpr (hot) {
      const double ts = (T[k] - T0) / dT;
      th = ts <= 0.0 ? 1.0 : ts >= 1.0 ? 0.0 : 1.0 - vmath::pow_pos(ts, m);
    }
    if constexpr (strained) hard = A + B * (ep[k] > 0.0 ? vmath::pow_pos(ep[k], n) : 0.0);
    const double dmg = 1.0 - beta * D[k];
    kf[k] = dmg * th;
    const double ys = dmg * hard * th;
    plastic[k] = st[k] > ys;
    dep[k] = 0.0, scale[k] = 1.0, yield[k] = ys;
  }
}

// The block's returns except at the points with k <= 0, whose plastic flag is set to -1.
// (A free function: GCC's target clones cannot be virtual.)
CRATER_ROW_CLONES void return_points(const JohnsonCookParams& p_, bool log_form, const ReturnBlock& b,
                                     double G, double dt) {
  const double T0 = p_.T0, g3 = 3.0 * G;
  const bool rated = dt > 0.0 && p_.c != 0.0;
  for (int k0 = 0; k0 < b.n; k0 += kBlock) {
    const int nb = std::min(kBlock, b.n - k0);
    const double *st = b.sigma_trial + k0, *ep = b.eps_p + k0, *T = b.T + k0, *D = b.D + k0;
    int* plastic = b.plastic + k0;
    double *dep = b.dep + k0, *scale = b.scale + k0, *yield = b.yield + k0;
    // The static yield stress (rate 0: the rate term is 1 in both forms) and k, with the
    // powers only where the block has a point that needs them (a block at room temperature
    // or without plastic strain, most of a plate, has factors 1 and A exactly).
    double kf[kBlock];
    int hot = 0, strained = 0;
#pragma omp simd reduction(| : hot, strained)
    for (int k = 0; k < nb; ++k) hot |= T[k] > T0, strained |= ep[k] > 0.0;
    if (hot && strained) static_yield<true, true>(p_, nb, st, ep, T, D, kf, plastic, dep, scale, yield);
    else if (hot) static_yield<true, false>(p_, nb, st, ep, T, D, kf, plastic, dep, scale, yield);
    else if (strained) static_yield<false, true>(p_, nb, st, ep, T, D, kf, plastic, dep, scale, yield);
    else static_yield<false, false>(p_, nb, st, ep, T, D, kf, plastic, dep, scale, yield);
    // The plastic points with k > 0, gathered.
    int idx[kBlock], np = 0, rest[kBlock], nr = 0;
    for (int k = 0; k < nb; ++k) {
      if (!plastic[k]) continue;
      if (kf[k] > 0.0) idx[np++] = k;
      else rest[nr++] = k;
    }
    double s[kBlock], e0[kBlock], kk[kBlock], ys[kBlock], a[kBlock];
    for (int j = 0; j < np; ++j) {
      const int k = idx[j];
      s[j] = st[k], e0[j] = ep[k], kk[j] = kf[k], ys[j] = yield[k];
      a[j] = rated ? (log_form ? 1.0 : std::max(0.0, 1.0 - D[k])) / (dt * p_.rate0) : 0.0;
    }
    double x[kBlock];
    if (!rated) lockstep<RateTerm::none>(p_, np, s, e0, kk, ys, a, g3, x);
    else if (log_form) lockstep<RateTerm::log>(p_, np, s, e0, kk, ys, a, g3, x);
    else lockstep<RateTerm::power>(p_, np, s, e0, kk, ys, a, g3, x);
    for (int j = 0; j < np; ++j) {
      const int k = idx[j];
      const double cap = s[j] / g3;
      const double d = x[j] > cap ? cap : x[j];
      const double sn = s[j] - g3 * d;
      dep[k] = d, scale[k] = sn / s[j], yield[k] = sn;
    }
    for (int j = 0; j < nr; ++j) plastic[rest[j]] = -1;
  }
}

}  // namespace

void JohnsonCook::return_block(const ReturnBlock& b, double G, double dt) const {
  return_points(p_, form_ == Rate::log, b, G, dt);
  // k <= 0: the point-by-point return (its bracketed iteration).
  for (int k = 0; k < b.n; ++k)
    if (b.plastic[k] == -1) return_point(*this, b, k, G, dt);
}

}  // namespace crater::materials
