// The march's row kernels (row_kernels.hpp): march.cpp's loops, moved here unchanged but for
// their constants passed in, so that they are built with the target clones.
#include "solve/cese/row_kernels.hpp"

#include <cmath>

#include "core/row_clones.hpp"
#include "solve/cese/weighting.hpp"

namespace crater::cese::kernels {

CRATER_ROW_CLONES void coefficients(int n, const double* u, const double* ux, const double* uy, const double* ut,
                                    const double* F, const double* G, const double* AUy, const double* BUx,
                                    const double* AUt, const double* BUt, double* up, double* q0, double* a1,
                                    double* a2, double* a3, const CoefficientConstants& k) {
  const double half_dt = k.half_dt, dx16 = k.dx16, dy16 = k.dy16, cx = k.cx, cy = k.cy, q = k.q;
  const double c3x = k.c3x, c3y = k.c3y;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    up[i] = u[i] + half_dt * ut[i];
    q0[i] = 0.25 * u[i];
    a1[i] = dx16 * ux[i] + cx * (F[i] + q * AUt[i]);
    a2[i] = dy16 * uy[i] + cy * (G[i] + q * BUt[i]);
    a3[i] = c3x * AUy[i] + c3y * BUx[i];
  }
}

CRATER_ROW_CLONES void expand(int n, const double* u, const double* ux, const double* uy, const double* ut,
                              double ax, double ay, double q, double* w) {
#pragma omp simd
  for (int i = 0; i < n; ++i) w[i] = u[i] - ax * ux[i] - ay * uy[i] + q * ut[i];
}

CRATER_ROW_CLONES void flux_balance(int n, const double* q0b, const double* q0t, const double* a1b,
                                    const double* a1t, const double* a2b, const double* a2t, const double* a3b,
                                    const double* a3t, double* u) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    u[i] = (q0b[i] + q0b[i + 1] + q0t[i] + q0t[i + 1]) + (a1b[i] + a1t[i] - a1b[i + 1] - a1t[i + 1]) +
           (a2b[i] + a2b[i + 1] - a2t[i] - a2t[i + 1]) + (a3b[i] + a3t[i + 1] - a3b[i + 1] - a3t[i]);
  }
}

CRATER_ROW_CLONES void add_sources(int n, const double* s00, const double* s10, const double* s01,
                                   const double* s11, double w, double* u) {
#pragma omp simd
  for (int i = 0; i < n; ++i) u[i] += w * ((s00[i] + s10[i + 1]) + (s01[i] + s11[i + 1]));
}

CRATER_ROW_CLONES void derivatives_alpha2(int n, const double* u, const double* upb, const double* upt, double ix,
                                          double iy, double* ux, double* uy) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const OneSided d = one_sided(u[i], upb[i], upb[i + 1], upt[i], upt[i + 1], ix, iy);
    ux[i] = w_alpha_2(d.xm, d.xp);
    uy[i] = w_alpha_2(d.ym, d.yp);
  }
}

// The 1e-300 only matters where both differences vanish (then 0 / 1e-300 = 0); for any |d|
// above 1e-284 it is lost in rounding, so the result is exact.
CRATER_ROW_CLONES void derivatives_alpha1(int n, const double* u, const double* upb, const double* upt, double ix,
                                          double iy, double* ux, double* uy) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const OneSided d = one_sided(u[i], upb[i], upb[i + 1], upt[i], upt[i + 1], ix, iy);
    const double axm = std::fabs(d.xm), axp = std::fabs(d.xp);
    const double aym = std::fabs(d.ym), ayp = std::fabs(d.yp);
    ux[i] = (axp * d.xm + axm * d.xp) / (axm + axp + 1e-300);
    uy[i] = (ayp * d.ym + aym * d.yp) / (aym + ayp + 1e-300);
  }
}

CRATER_ROW_CLONES void derivatives_central(int n, const double* u, const double* upb, const double* upt,
                                           double ix, double iy, double* ux, double* uy) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    ux[i] = 0.5 * ((0.5 * (upb[i + 1] + upt[i + 1]) - u[i]) + (u[i] - 0.5 * (upb[i] + upt[i]))) * ix;
    uy[i] = 0.5 * ((0.5 * (upt[i] + upt[i + 1]) - u[i]) + (u[i] - 0.5 * (upb[i] + upb[i + 1]))) * iy;
  }
}

// sx = -1 (m) and +1 (p) written out: sx * dx / 4, sx * (dx / 4) and e1 * sx are exact
// (+-dx/4, +-e1), so the constants below give march.cpp's products bit for bit.
CRATER_ROW_CLONES void content_parts(int n, const double* xs, const double* u, const double* ux, const double* uy,
                                     const double* F, const double* G, const double* AUy, const double* BUx,
                                     const double* AUt, const double* BUt, double* P0m, double* P0p, double* P1m,
                                     double* P1p, const ContentConstants& k) {
  const double dx = k.dx, dy = k.dy, q = k.q, e1 = k.e1, e2 = k.e2, k48 = k.k48;
  const double sm = -1.0, sp = 1.0;
  const double cm = sm * dx / 4, cp = sp * dx / 4;        // xc = xq - cm
  const double am = sm * (dx / 4), ap = sp * (dx / 4);    // the slope's lever
  const double em = e1 * sm, ep = e1 * sp, dy4 = dy / 4;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double xq = xs[i];
    const double fy = AUy[i], gx = BUx[i], ft = AUt[i], gt = BUt[i];
    {
      const double xc = xq - cm;
      P0m[i] = 0.25 * (xc * (u[i] - am * ux[i]) + k48 * ux[i]) - em * xq * (F[i] + q * ft);
      P1m[i] = -0.25 * xc * dy4 * uy[i] + em * xq * dy4 * fy - e2 * (xc * (G[i] - am * gx + q * gt) + k48 * gx);
    }
    {
      const double xc = xq - cp;
      P0p[i] = 0.25 * (xc * (u[i] - ap * ux[i]) + k48 * ux[i]) - ep * xq * (F[i] + q * ft);
      P1p[i] = -0.25 * xc * dy4 * uy[i] + ep * xq * dy4 * fy - e2 * (xc * (G[i] - ap * gx + q * gt) + k48 * gx);
    }
  }
}

CRATER_ROW_CLONES void content_balance(int n, const double* p0mb, const double* p1mb, const double* p0mt,
                                       const double* p1mt, const double* p0pb, const double* p1pb,
                                       const double* p0pt, const double* p1pt, const double* s00,
                                       const double* s01, const double* s10, const double* s11, double w,
                                       bool first_right_only, bool last_left_only, double* m) {
  const int lo = first_right_only, hi = last_left_only;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double left = (p0mb[i] - p1mb[i]) + (p0mt[i] + p1mt[i]) + w * (s00[i] + s01[i]);
    const double right = (p0pb[i + 1] - p1pb[i + 1]) + (p0pt[i + 1] + p1pt[i + 1]) + w * (s10[i + 1] + s11[i + 1]);
    m[i] = (lo & (i == 0)) ? right : (hi & (i == n - 1)) ? left : left + right;
  }
}

}  // namespace crater::cese::kernels
