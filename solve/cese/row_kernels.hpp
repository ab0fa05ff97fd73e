#pragma once
// The CE/SE march's loops over a row (march.cpp), as free functions built with the target
// clones of core/row_clones.hpp: AVX-512, AVX2 or the baseline x86-64 chosen at load time.
// march.cpp itself is built for the baseline (2 points per instruction), and GCC cannot
// clone march_rows (its OpenMP region is outlined before cloning). Each kernel computes the
// expressions march.cpp computed, operation for operation, so the results are the same bit
// for bit on every clone (no FMA contraction; only +, -, *, / and selects).
//
// Pointers are to the first point of the row's range; n points; a "b"/"t" pair is the old
// row below / above, read at i and i + 1 (the new point's corners).
namespace crater::cese::kernels {

// make_row's coefficients of an old point: U + dt/2 U_t, U/4 and the three flux sums.
struct CoefficientConstants {
  double half_dt, dx16, dy16, cx, cy, q, c3x, c3y;
};
void coefficients(int n, const double* u, const double* ux, const double* uy, const double* ut, const double* F,
                  const double* G, const double* AUy, const double* BUx, const double* AUt, const double* BUt,
                  double* up, double* q0, double* a1, double* a2, double* a3, const CoefficientConstants& k);

// An old point's state expanded to a quarter point: u - ax ux - ay uy + q ut.
void expand(int n, const double* u, const double* ux, const double* uy, const double* ut, double ax, double ay,
            double q, double* w);

// The planar flux balance of a new point from its four corners.
void flux_balance(int n, const double* q0b, const double* q0t, const double* a1b, const double* a1t,
                  const double* a2b, const double* a2t, const double* a3b, const double* a3t, double* u);

// The quarter-point sources' share: u += w ((s00 + s10[+1]) + (s01 + s11[+1])).
void add_sources(int n, const double* s00, const double* s10, const double* s01, const double* s11, double w,
                 double* u);

// The a-alpha derivatives (weighting.hpp) at alpha = 2, 1 and 0 (the central one).
void derivatives_alpha2(int n, const double* u, const double* upb, const double* upt, double ix, double iy,
                        double* ux, double* uy);
void derivatives_alpha1(int n, const double* u, const double* upb, const double* upt, double ix, double iy,
                        double* ux, double* uy);
void derivatives_central(int n, const double* u, const double* upb, const double* upt, double ix, double iy,
                         double* ux, double* uy);

// The r-weighted form's contributions P0(sx), P1(sx) of an old point for both sides (sx =
// -1: m, +1: p), at points without a reduced SE.
struct ContentConstants {
  double dx, dy, q, e1, e2, k48;
};
void content_parts(int n, const double* xs, const double* u, const double* ux, const double* uy, const double* F,
                   const double* G, const double* AUy, const double* BUx, const double* AUt, const double* BUt,
                   double* P0m, double* P0p, double* P1m, double* P1p, const ContentConstants& k);

// The r-weighted content of a new point, left + right (march.cpp's m); a clipped side point
// keeps its inner side only: the right one at the first point where first_right_only, the
// left one at the last where last_left_only (the first's rule wins on a one-point row).
void content_balance(int n, const double* p0mb, const double* p1mb, const double* p0mt, const double* p1mt,
                     const double* p0pb, const double* p1pb, const double* p0pt, const double* p1pt,
                     const double* s00, const double* s01, const double* s10, const double* s11, double w,
                     bool first_right_only, bool last_left_only, double* m);

}  // namespace crater::cese::kernels
