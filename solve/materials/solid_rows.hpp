#pragma once
// The elastic-plastic solid's per-point physics (Solid<Eos>, solid.hpp) over a row, a
// block of kBlock points at a time: the Local quantities (rho, 1/rho, u, v, p, its
// derivatives, c^2, the acting stress, the porous a and p_xi) as arrays over the block,
// then the fluxes, the six Jacobian products and the sources as one loop over the block's
// points per component, with the layout's branches (stress, porosity, elastic flux,
// sources, r-z) taken once per block, outside the point loops. The compiler vectorises
// these loops; the per-point path (Solid::local, flux, jac, source) gathered each point's
// components and could not be.
//
// Every quantity is the per-point path's expression, operation for operation (the same
// operands in the same order, zeros where the per-point path adds zero stress), so a row
// gives bit for bit the per-point results (unit.SolidRows checks it on every layout) as
// long as the compiler contracts neither or both into FMAs.
//
// On the axis (x == 0 in r-z) the geometric sources take their limits, a different
// formula: the blocked loops compute the off-axis form there (1/x = inf, discarded) and
// Solid recomputes those points with the per-point path.
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "core/vector_math.hpp"
#include "solve/materials/eos/eos_state.hpp"
#include "solve/materials/layout.hpp"
#include "core/row_clones.hpp"
#include "solve/physics/physics.hpp"

// The row functions are built for AVX-512, AVX2 and the baseline x86-64 (SSE2) and one is
// chosen at load time for the machine (GCC's target_clones): 8, 4 or 2 points per
// instruction, and the same results on each (only +, -, *, /, sqrt and selects, correctly
// rounded at any width; the build does not contract into FMAs, -ffp-contract=off in
// CMakeLists.txt). Measured (bench-solids, 1 thread, AMD EPYC Zen 5, min of 2 in one run;
// the Euler gas 108 ns): elastic-plastic 547 ns per cell update point by point, 336 blocked
// with SSE2 only, 315 with the AVX2 clone, 274 with AVX-512; JH-2 621, 468, 432, 424. The
// helpers below are inlined into each clone (always_inline), so that they are built for its
// target too.

namespace crater::materials {

template <class Eos>
class SolidRows {
 public:
  // Points per block: its arrays (about 35 kB) stay in L1. bench-solids elastic-plastic:
  // 316, 296, 285 ns per cell update with 16, 32, 64.
  static constexpr int kBlock = 64;

  SolidRows(const Eos& eos, const Layout& L, double G, bool elastic_flux)
      : eos_(eos), L_(L), G_(G), elastic_flux_(L.stress && elastic_flux) {}

  // Physics::point_terms; src: whether the source is formed, radial: with the r-z terms.
  CRATER_ROW_CLONES void point_terms(const PointRow& r, const PointTerms& o, bool src, bool radial) const {
    const int N = L_.n;
    for (int k0 = 0; k0 < r.n; k0 += kBlock) {
      Rows U, Ux, Uy;
      OutRows Ut, F, G, AUy, BUx, AUt, BUt;
      for (int c = 0; c < N; ++c) {
        U[c] = r.U[c] + k0, Ux[c] = r.Ux[c] + k0, Uy[c] = r.Uy[c] + k0;
        Ut[c] = o.Ut[c] + k0, F[c] = o.F[c] + k0, G[c] = o.G[c] + k0;
        AUy[c] = o.AUy[c] + k0, BUx[c] = o.BUx[c] + k0;
        AUt[c] = o.AUt[c] + k0, BUt[c] = o.BUt[c] + k0;
      }
      Local l;
      local(std::min(kBlock, r.n - k0), U, l);
      flux(l, U, F, G);
      // A Ux, B Ux, A Uy, B Uy (a pair per differential shares its du, dv, dp, ds..).
      Scratch a, b;
      jac_pair(l, U, Ux, a.rows, BUx);
      jac_pair(l, U, Uy, AUy, b.rows);
      if (src) {
        Scratch t;
        source(l, U, Ux, Uy, r.x + k0, radial, t.rows);
        for (int c = 0; c < N; ++c) {
          const double *tc = t.rows[c], *ac = a.rows[c], *bc = b.rows[c];
          double* out = Ut[c];
#pragma omp simd
          for (int k = 0; k < l.n; ++k) out[k] = tc[k] - ac[k] - bc[k];
        }
      } else {
        for (int c = 0; c < N; ++c) {
          const double *ac = a.rows[c], *bc = b.rows[c];
          double* out = Ut[c];
#pragma omp simd
          for (int k = 0; k < l.n; ++k) out[k] = 0.0 - ac[k] - bc[k];
        }
      }
      Rows Utc;
      for (int c = 0; c < N; ++c) Utc[c] = Ut[c];
      jac_pair(l, U, Utc, AUt, BUt);
    }
  }

  // Physics::sources. Without the r-z terms the source needs no EOS (u, v, 1/rho and the
  // stored deviator only): the pressure is not evaluated.
  CRATER_ROW_CLONES void sources(const PointRow& r, double* const* S, bool radial) const {
    const int N = L_.n;
    for (int k0 = 0; k0 < r.n; k0 += kBlock) {
      Rows U, Ux, Uy;
      OutRows Sb;
      for (int c = 0; c < N; ++c)
        U[c] = r.U[c] + k0, Ux[c] = r.Ux[c] + k0, Uy[c] = r.Uy[c] + k0, Sb[c] = S[c] + k0;
      Local l;
      const int n = std::min(kBlock, r.n - k0);
      if (radial) local(n, U, l);
      else kinematics(n, U, l);
      source(l, U, Ux, Uy, r.x + k0, radial, Sb);
    }
  }

  // Physics::r_weighted_sources: H = F + x S with the r-z source.
  CRATER_ROW_CLONES void r_weighted_sources(const PointRow& r, double* const* H) const {
    const int N = L_.n;
    for (int k0 = 0; k0 < r.n; k0 += kBlock) {
      Rows U, Ux, Uy;
      OutRows Hb;
      for (int c = 0; c < N; ++c)
        U[c] = r.U[c] + k0, Ux[c] = r.Ux[c] + k0, Uy[c] = r.Uy[c] + k0, Hb[c] = H[c] + k0;
      Local l;
      local(std::min(kBlock, r.n - k0), U, l);
      Scratch F, G;
      flux(l, U, F.rows, G.rows);
      source(l, U, Ux, Uy, r.x + k0, true, Hb);
      const double* x = r.x + k0;
      for (int c = 0; c < N; ++c) {
        const double* f = F.rows[c];
        double* h = Hb[c];
#pragma omp simd
        for (int k = 0; k < l.n; ++k) h[k] = f[k] + x[k] * h[k];
      }
    }
  }

  // Physics::signal_speeds (Solid::wave_speed per point).
  CRATER_ROW_CLONES void signal_speeds(const PointRow& r, double* sx, double* sy, double* sp) const {
    const int N = L_.n;
    const double g43 = 4.0 * G_;
    for (int k0 = 0; k0 < r.n; k0 += kBlock) {
      Rows U;
      for (int c = 0; c < N; ++c) U[c] = r.U[c] + k0;
      Local l;
      local(std::min(kBlock, r.n - k0), U, l);
      double cs[kBlock];
      if (L_.stress) {
#pragma omp simd
        for (int k = 0; k < l.n; ++k) {
          const double c2 = l.c2[k] + g43 / (3.0 * l.rho[k]);
          cs[k] = std::sqrt(c2 > 0.0 ? c2 : 0.0);
        }
      } else {
#pragma omp simd
        for (int k = 0; k < l.n; ++k) {
          const double c2 = l.c2[k] + 0.0;
          cs[k] = std::sqrt(c2 > 0.0 ? c2 : 0.0);
        }
      }
      if (sx) {
#pragma omp simd
        for (int k = 0; k < l.n; ++k) sx[k0 + k] = std::fabs(l.u[k]) + cs[k];
      }
      if (sy) {
#pragma omp simd
        for (int k = 0; k < l.n; ++k) sy[k0 + k] = std::fabs(l.v[k]) + cs[k];
      }
      if (sp) {
#pragma omp simd
        for (int k = 0; k < l.n; ++k)
          sp[k0 + k] = std::sqrt(l.u[k] * l.u[k] + l.v[k] * l.v[k]) + cs[k];
      }
    }
  }

  // The pressure (Solid::local's p, the porous one where the layout has xi) of n points.
  CRATER_ROW_CLONES void pressures(int n, const double* const* Urow, double* p) const {
    for (int k0 = 0; k0 < n; k0 += kBlock) {
      Local l;
      local_from(n, Urow, k0, l);
      for (int k = 0; k < l.n; ++k) p[k0 + k] = l.p[k];
    }
  }

  // Where the void growth may act (Solid::grow_voids): 1 at the points whose mean stress at
  // max(xi, xi0) exceeds the growth threshold's part without the hardening, k (1 - xi) A
  // ln(1/xi) (void_growth.cpp's rate: below it nothing grows), less a margin of 1e-12 of
  // it, and xi is below the critical porosity; 0 where no growth is certain. The margin
  // covers vector_math's log against glibc's (1 ulp): the points near the threshold are
  // decided by the growth law itself. Only for a growth law without the hardening modulus h.
  CRATER_ROW_CLONES void growth_candidates(int n, const double* const* Urow, double A, double xi0,
                                           double critical, int* cand) const {
    const double kk = 4.0 * std::sqrt(3.0) / 9.0;
    const double *U0 = Urow[0], *U1 = Urow[1], *U2 = Urow[2], *U3 = Urow[3], *X = Urow[L_.xi];
#pragma omp simd
    for (int k = 0; k < n; ++k) {
      const double rho = U0[k], ir = 1.0 / rho;
      const double u = U1[k] * ir, v = U2[k] * ir;
      const double eps = U3[k] - 0.5 * (U1[k] * u + U2[k] * v);
      const double x0 = X[k] > xi0 ? X[k] : xi0, a = 1.0 - x0;
      const EosValue e = eos_.eval(rho / a, eps / a);
      const double sigma = -(a * e.p);
      const double lower = kk * (1.0 - x0) * A * -vmath::log(x0);
      cand[k] = (x0 < critical) & (sigma > lower - 1e-12 * std::fabs(lower));
    }
  }

  // Physics::first_inadmissible (Solid::admissible per point).
  CRATER_ROW_CLONES int first_inadmissible(int n, const double* const* Urow) const {
    const int N = L_.n;
    for (int k0 = 0; k0 < n; k0 += kBlock) {
      Rows U;
      for (int c = 0; c < N; ++c) U[c] = Urow[c] + k0;
      Local l;
      local(std::min(kBlock, n - k0), U, l);
      // ok[k]: every component finite (|x| <= DBL_MAX is false for inf and NaN), rho > 0,
      // p finite, then the EOS's own range.
      int ok[kBlock];
      for (int k = 0; k < l.n; ++k) ok[k] = 1;
      for (int c = 0; c < N; ++c) {
        const double* u = U[c];
#pragma omp simd
        for (int k = 0; k < l.n; ++k) ok[k] &= std::fabs(u[k]) <= DBL_MAX;
      }
#pragma omp simd
      for (int k = 0; k < l.n; ++k) ok[k] &= (l.rho[k] > 0.0) & (std::fabs(l.p[k]) <= DBL_MAX);
      if (L_.xi >= 0) {
        const double* xi = U[L_.xi];
#pragma omp simd
        for (int k = 0; k < l.n; ++k)
          ok[k] &= (xi[k] >= 0.0) & (xi[k] < 1.0) &
                   eos_.admissible(l.rho[k] / l.a[k],
                                   EosValue{l.p[k] / l.a[k], l.p_rho[k], l.p_eps[k]}, l.c2[k]);
      } else {
#pragma omp simd
        for (int k = 0; k < l.n; ++k)
          ok[k] &= eos_.admissible(l.rho[k], EosValue{l.p[k], l.p_rho[k], l.p_eps[k]}, l.c2[k]);
      }
      for (int k = 0; k < l.n; ++k)
        if (!ok[k]) return k0 + k;
    }
    return -1;
  }

 private:
  using Rows = const double* [kMaxComponents];
  using OutRows = double* [kMaxComponents];
  // Component-major scratch for one block: rows[c] points at its c-th row of kBlock.
  struct Scratch {
    double data[kMaxComponents][kBlock];
    double* rows[kMaxComponents];
    Scratch() {
      for (int c = 0; c < kMaxComponents; ++c) rows[c] = data[c];
    }
  };
  // Solid::Local over a block of n points. sxx, syy, sxy point at the acting stress: U's
  // rows (dense), a U (porous, in own) or zeros (no stress).
  struct Local {
    int n = 0;
    const double* rho = nullptr;
    double ir[kBlock], u[kBlock], v[kBlock], p[kBlock], p_rho[kBlock], p_eps[kBlock],
        c2[kBlock], p_xi[kBlock], a[kBlock];
    const double *sxx = nullptr, *syy = nullptr, *sxy = nullptr;
    double own[3][kBlock], zero[kBlock];
  };

  // rho, 1/rho, u, v (all the source needs without the r-z terms).
  CRATER_ROW_INLINE void kinematics(int n, const Rows& U, Local& l) const {
    l.n = n;
    l.rho = U[0];
    const double *U0 = U[0], *U1 = U[1], *U2 = U[2];
#pragma omp simd
    for (int k = 0; k < n; ++k) {
      const double ir = 1.0 / U0[k];
      l.ir[k] = ir;
      l.u[k] = U1[k] * ir;
      l.v[k] = U2[k] * ir;
    }
  }

  // local() of the block of a row's n points that starts at point k0 (l keeps the row's
  // pointers, not the Rows array).
  CRATER_ROW_INLINE void local_from(int n, const double* const* Urow, int k0, Local& l) const {
    Rows U;
    for (int c = 0; c < L_.n; ++c) U[c] = Urow[c] + k0;
    local(std::min(kBlock, n - k0), U, l);
  }

  // Solid::local and local_porous.
  CRATER_ROW_INLINE void local(int n, const Rows& U, Local& l) const {
    kinematics(n, U, l);
    const double *U0 = U[0], *U1 = U[1], *U2 = U[2], *U3 = U[3];
    if (L_.xi < 0) {
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double eps = U3[k] - 0.5 * (U1[k] * l.u[k] + U2[k] * l.v[k]);
        const EosValue e = eos_.eval(U0[k], eps);
        l.p[k] = e.p;
        l.p_rho[k] = e.p_rho;
        l.p_eps[k] = e.p_eps;
        l.c2[k] = e.p_rho + e.p_eps * (eps + e.p) * l.ir[k];
      }
    } else {
      const double* X = U[L_.xi];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double eps = U3[k] - 0.5 * (U1[k] * l.u[k] + U2[k] * l.v[k]);
        const double a = 1.0 - X[k], rho = U0[k];
        const EosValue e = eos_.eval(rho / a, eps / a);
        const double p = a * e.p;
        l.a[k] = a;
        l.p[k] = p;
        l.p_rho[k] = e.p_rho;
        l.p_eps[k] = e.p_eps;
        l.p_xi[k] = -e.p + (e.p_rho * rho + e.p_eps * eps) / a;
        l.c2[k] = e.p_rho + e.p_eps * (eps + p) * l.ir[k];
      }
    }
    if (!L_.stress) {
      const double zero = zero_;
#pragma omp simd
      for (int k = 0; k < n; ++k) l.zero[k] = zero;
      l.sxx = l.syy = l.sxy = l.zero;
    } else if (L_.xi < 0) {
      l.sxx = U[L_.sxx], l.syy = U[L_.syy], l.sxy = U[L_.sxy];
    } else {
      const int is[3] = {L_.sxx, L_.syy, L_.sxy};
      for (int q = 0; q < 3; ++q) {
        const double* s = U[is[q]];
        double* o = l.own[q];
#pragma omp simd
        for (int k = 0; k < n; ++k) o[k] = l.a[k] * s[k];
      }
      l.sxx = l.own[0], l.syy = l.own[1], l.sxy = l.own[2];
    }
  }

  // Solid::flux.
  CRATER_ROW_INLINE void flux(const Local& l, const Rows& U, const OutRows& F, const OutRows& G) const {
    const int n = l.n;
    const double *U1 = U[1], *U2 = U[2], *U3 = U[3];
    const double *sxx = l.sxx, *syy = l.syy, *sxy = l.sxy;
    {
      double *F0 = F[0], *F1 = F[1], *F2 = F[2], *F3 = F[3];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        F0[k] = U1[k];
        F1[k] = U1[k] * l.u[k] + l.p[k] - sxx[k];
        F2[k] = U1[k] * l.v[k] - sxy[k];
        F3[k] = l.u[k] * (U3[k] + l.p[k] - sxx[k]) - l.v[k] * sxy[k];
      }
    }
    {
      double *G0 = G[0], *G1 = G[1], *G2 = G[2], *G3 = G[3];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        G0[k] = U2[k];
        G1[k] = U2[k] * l.u[k] - sxy[k];
        G2[k] = U2[k] * l.v[k] + l.p[k] - syy[k];
        G3[k] = l.v[k] * (U3[k] + l.p[k] - syy[k]) - l.u[k] * sxy[k];
      }
    }
    for (int c = 4; c < L_.n; ++c) {
      const double* q = U[c];
      double *Fc = F[c], *Gc = G[c];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        Fc[k] = l.u[k] * q[k];
        Gc[k] = l.v[k] * q[k];
      }
    }
    if (elastic_flux_) {
      const double g43 = (4.0 / 3.0) * G_, g23 = (2.0 / 3.0) * G_, g = G_;
      double *Fx = F[L_.sxx], *Gx = G[L_.sxx], *Fy = F[L_.syy], *Gy = G[L_.syy];
      double *Fs = F[L_.sxy], *Gs = G[L_.sxy];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        Fx[k] -= g43 * l.u[k], Gx[k] += g23 * l.v[k];
        Fy[k] += g23 * l.u[k], Gy[k] -= g43 * l.v[k];
        Fs[k] -= g * l.v[k], Gs[k] -= g * l.u[k];
      }
    }
  }

  // Solid::pressure_diff and stress_diff into dp and the ds.. pointers (into own, d's
  // rows or zeros), with du, dv.
  struct Diff {
    double du[kBlock], dv[kBlock], dp[kBlock], own[3][kBlock];
    const double *dsxx, *dsyy, *dsxy;
  };
  CRATER_ROW_INLINE void diff(const Local& l, const Rows& U, const Rows& d, Diff& q) const {
    const int n = l.n;
    const double *d0 = d[0], *d1 = d[1], *d2 = d[2], *d3 = d[3];
    if (L_.xi < 0) {
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double u = l.u[k], v = l.v[k];
        q.du[k] = (d1[k] - u * d0[k]) * l.ir[k];
        q.dv[k] = (d2[k] - v * d0[k]) * l.ir[k];
        const double deps = d3[k] - u * d1[k] - v * d2[k] + 0.5 * (u * u + v * v) * d0[k];
        q.dp[k] = l.p_rho[k] * d0[k] + l.p_eps[k] * deps;
      }
    } else {
      const double* dxi = d[L_.xi];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double u = l.u[k], v = l.v[k];
        q.du[k] = (d1[k] - u * d0[k]) * l.ir[k];
        q.dv[k] = (d2[k] - v * d0[k]) * l.ir[k];
        const double deps = d3[k] - u * d1[k] - v * d2[k] + 0.5 * (u * u + v * v) * d0[k];
        const double dp = l.p_rho[k] * d0[k] + l.p_eps[k] * deps;
        q.dp[k] = dp + l.p_xi[k] * dxi[k];
      }
    }
    if (!L_.stress) {
      q.dsxx = q.dsyy = q.dsxy = l.zero;
    } else if (L_.xi < 0) {
      q.dsxx = d[L_.sxx], q.dsyy = d[L_.syy], q.dsxy = d[L_.sxy];
    } else {
      const double* dxi = d[L_.xi];
      const int is[3] = {L_.sxx, L_.syy, L_.sxy};
      for (int c = 0; c < 3; ++c) {
        const double *s = U[is[c]], *ds = d[is[c]];
        double* o = q.own[c];
#pragma omp simd
        for (int k = 0; k < n; ++k) o[k] = l.a[k] * ds[k] - s[k] * dxi[k];
      }
      q.dsxx = q.own[0], q.dsyy = q.own[1], q.dsxy = q.own[2];
    }
  }

  // Solid::jac for both axes: A = (dF/dU) d, B = (dG/dU) d.
  CRATER_ROW_INLINE void jac_pair(const Local& l, const Rows& U, const Rows& d, const OutRows& A,
                const OutRows& B) const {
    Diff q;
    diff(l, U, d, q);
    jac(l, U, 0, d, q, A);
    jac(l, U, 1, d, q, B);
  }
  // Solid::jac: out = (dF/dU) d (axis 0) or (dG/dU) d (axis 1), q = diff(d).
  CRATER_ROW_INLINE void jac(const Local& l, const Rows& U, int axis, const Rows& d, const Diff& q,
           const OutRows& out) const {
    const int n = l.n;
    const double *U3 = U[3], *d3 = d[3];
    const double *sxx = l.sxx, *syy = l.syy, *sxy = l.sxy;
    const double *dsxx = q.dsxx, *dsyy = q.dsyy, *dsxy = q.dsxy;
    double *o0 = out[0], *o1 = out[1], *o2 = out[2], *o3 = out[3];
    if (axis == 0) {
      const double *U1 = U[1], *d1 = d[1];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double u = l.u[k], v = l.v[k], du = q.du[k], dv = q.dv[k], dp = q.dp[k];
        o0[k] = d1[k];
        o1[k] = u * d1[k] + U1[k] * du + dp - dsxx[k];
        o2[k] = v * d1[k] + U1[k] * dv - dsxy[k];
        o3[k] = du * (U3[k] + l.p[k] - sxx[k]) + u * (d3[k] + dp - dsxx[k]) - dv * sxy[k] -
                v * dsxy[k];
      }
      for (int c = 4; c < L_.n; ++c) {
        const double *Uc = U[c], *dc = d[c];
        double* oc = out[c];
#pragma omp simd
        for (int k = 0; k < n; ++k) oc[k] = q.du[k] * Uc[k] + l.u[k] * dc[k];
      }
      if (elastic_flux_) {
        const double g43 = (4.0 / 3.0) * G_, g23 = (2.0 / 3.0) * G_, g = G_;
        double *ox = out[L_.sxx], *oy = out[L_.syy], *os = out[L_.sxy];
#pragma omp simd
        for (int k = 0; k < n; ++k) {
          ox[k] -= g43 * q.du[k];
          oy[k] += g23 * q.du[k];
          os[k] -= g * q.dv[k];
        }
      }
    } else {
      const double *U2 = U[2], *d2 = d[2];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double u = l.u[k], v = l.v[k], du = q.du[k], dv = q.dv[k], dp = q.dp[k];
        o0[k] = d2[k];
        o1[k] = u * d2[k] + U2[k] * du - dsxy[k];
        o2[k] = v * d2[k] + U2[k] * dv + dp - dsyy[k];
        o3[k] = dv * (U3[k] + l.p[k] - syy[k]) + v * (d3[k] + dp - dsyy[k]) - du * sxy[k] -
                u * dsxy[k];
      }
      for (int c = 4; c < L_.n; ++c) {
        const double *Uc = U[c], *dc = d[c];
        double* oc = out[c];
#pragma omp simd
        for (int k = 0; k < n; ++k) oc[k] = q.dv[k] * Uc[k] + l.v[k] * dc[k];
      }
      if (elastic_flux_) {
        const double g43 = (4.0 / 3.0) * G_, g23 = (2.0 / 3.0) * G_, g = G_;
        double *ox = out[L_.sxx], *oy = out[L_.syy], *os = out[L_.sxy];
#pragma omp simd
        for (int k = 0; k < n; ++k) {
          ox[k] += g23 * q.dv[k];
          oy[k] -= g43 * q.dv[k];
          os[k] -= g * q.du[k];
        }
      }
    }
  }

  // Solid::source off the axis (x != 0 where radial). Without radial, l needs only
  // kinematics().
  CRATER_ROW_INLINE void source(const Local& l, const Rows& U, const Rows& Ux, const Rows& Uy, const double* x,
              bool radial, const OutRows& S) const {
    const int n = l.n;
    double ux[kBlock], vx[kBlock], uy[kBlock], vy[kBlock], d[kBlock], hoop[kBlock];
    {
      const double *x0 = Ux[0], *x1 = Ux[1], *x2 = Ux[2];
      const double *y0 = Uy[0], *y1 = Uy[1], *y2 = Uy[2];
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double u = l.u[k], v = l.v[k], ir = l.ir[k];
        ux[k] = (x1[k] - u * x0[k]) * ir, vx[k] = (x2[k] - v * x0[k]) * ir;
        uy[k] = (y1[k] - u * y0[k]) * ir, vy[k] = (y2[k] - v * y0[k]) * ir;
        d[k] = ux[k] + vy[k];
      }
    }
    double *S0 = S[0], *S1 = S[1], *S2 = S[2], *S3 = S[3];
    if (!radial) {
      const double zero = zero_;
#pragma omp simd
      for (int k = 0; k < n; ++k) S0[k] = S1[k] = S2[k] = S3[k] = hoop[k] = zero;
    } else {
      const double *U1 = U[1], *U3 = U[3];
      const double *sxx = l.sxx, *syy = l.syy, *sxy = l.sxy;
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double ir = 1.0 / x[k], u = l.u[k], v = l.v[k];
        const double stt = -(sxx[k] + syy[k]);
        hoop[k] = u * ir;
        S0[k] = -U1[k] * ir;
        S1[k] = -(U1[k] * u + stt - sxx[k]) * ir;
        S2[k] = -(U1[k] * v - sxy[k]) * ir;
        S3[k] = -(u * (U3[k] + l.p[k] - sxx[k]) - v * sxy[k]) * ir;
      }
    }
    if (L_.stress) {
      // The stored (matrix) deviator's law: U's values, not the acting stress.
      const double *mxx = U[L_.sxx], *myy = U[L_.syy], *mxy = U[L_.sxy];
      double *Sx = S[L_.sxx], *Sy = S[L_.syy], *Ss = S[L_.sxy];
      const double g2 = 2.0 * G_;
#pragma omp simd
      for (int k = 0; k < n; ++k) {
        const double om = 0.5 * (uy[k] - vx[k]);
        Sx[k] = mxx[k] * d[k] + 2.0 * om * mxy[k];
        Sy[k] = myy[k] * d[k] - 2.0 * om * mxy[k];
        Ss[k] = mxy[k] * d[k] + om * (myy[k] - mxx[k]);
      }
      if (elastic_flux_ && radial) {  // (without, hoop = +0: S - g 0 = S)
        const double g = g2 / 3.0;
#pragma omp simd
        for (int k = 0; k < n; ++k) {
          Sx[k] -= g * hoop[k];
          Sy[k] -= g * hoop[k];
        }
      } else if (!elastic_flux_) {
#pragma omp simd
        for (int k = 0; k < n; ++k) {
          const double phi = (d[k] + hoop[k]) / 3.0;
          Sx[k] += g2 * (ux[k] - phi);
          Sy[k] += g2 * (vy[k] - phi);
          Ss[k] += G_ * (uy[k] + vx[k]);
        }
      }
    }
    for (int c = L_.first_scalar; c < L_.n; ++c) {
      const double* q = U[c];
      double* s = S[c];
#pragma omp simd
      for (int k = 0; k < n; ++k) s[k] = q[k] * d[k];
    }
  }

  // 0, read at run time: zeroing a block's rows with a constant 0.0 became one memset
  // (rep stos) per row, 40 % of sources()' time in planar elastic-plastic.
  double zero_ = 0.0;
  const Eos& eos_;
  const Layout& L_;
  double G_;
  bool elastic_flux_;  // the elastic terms in the fluxes (only with stress)
};

}  // namespace crater::materials
