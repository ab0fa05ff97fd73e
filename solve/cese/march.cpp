// One CE/SE half step (CESE.md section 3): new points from the four old points at the
// corners of their conservation elements. Rows of old points are turned into per-point
// coefficients once (U_t from the PDE, the flux-balance pieces, the time-shifted U'), and
// each coefficient row serves the two rows of new points above and below it. Every new
// point is computed from its four corners by the same arithmetic whatever the thread
// partition, so results are bitwise independent of the thread count.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solve/cese/solver.hpp"
#include "solve/cese/row_kernels.hpp"
#include "solve/cese/weighting.hpp"

namespace crater::cese {
namespace {

// Coefficient rows, component-major: field f, component c, column k.
// kP0m .. kP1p: the r-weighted form's per-corner pieces (see the r-weighted update below).
enum Field { kUt, kUp, kQ0, kA1, kA2, kA3, kS0, kS1, kS2, kS3, kP0m, kP0p, kP1m, kP1p, kFields };

// The buffers are kept per thread from one half step to the next (march_scratch) and only
// grow: every entry a new point reads is written by make_row first (checked by filling
// them with NaN: the reference runs stay bit for bit).
void reserve(std::vector<double>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

struct RowBuf {
  int ncol = 0, nc = 0;
  std::vector<double> data;
  void init(int nc_, int ncol_) {
    nc = nc_;
    ncol = ncol_;
    reserve(data, std::size_t(kFields) * nc * ncol);
  }
  double* at(int f, int c) { return data.data() + (std::size_t(f) * nc + c) * ncol; }
};

// Per-thread scratch for the physics outputs and the quarter-point states.
struct Scratch {
  std::vector<double> data, xs;
  int ncol = 0, nc = 0;
  void init(int nc_, int ncol_) {
    nc = nc_;
    ncol = ncol_;
    reserve(data, std::size_t(16) * nc * ncol);
    reserve(xs, std::size_t(ncol));
  }
  double* at(int f, int c) { return data.data() + (std::size_t(f) * nc + c) * ncol; }
};

// One thread's march buffers: the two coefficient rows, the physics scratch, and the new
// row's work arrays (Courant numbers, r-weighted contents and weights).
struct MarchScratch {
  RowBuf rows[2];
  Scratch sc;
  std::vector<double> nux, nuy, tmp, mb, w0, w1;
};

MarchScratch& march_scratch() {
  static thread_local MarchScratch s;
  return s;
}

}  // namespace

// Boundary vertices on a mirror-type x side (the axis, a wall) keep, in the r-weighted
// form, only the half of their CE inside the domain: the image half is the mirror and
// carries no extra information, and the wall face carries no mass or energy. Where r = 0
// this is the on-axis point, whose CE [0, dx/2] has zero weight on its axis face.
bool Solver::clipped_side(int side) const {
  if (!grid_.on_domain_side(side)) return false;  // a neighbour block's side: interior
  const Boundary k = bc_[side].kind;
  if (side == 0 && grid_.lower[0] == 0.0) return true;
  return is_wall_like(k);
}

// r-weighted content of a solution point: (1/(dx dy)) int r U = w0 U + w1 U_x over its
// SE's footprint [x - dx/2, x + dx/2] (clipped at a mirror-type x side for vertices),
// i.e. w0 = (1/dx) int r, w1 = (1/dx) int r (x' - x).
void Solver::content_weights(bool node, int i, double& w0, double& w1, bool& clipped) const {
  const double dx = grid_.h(0), xp = node ? grid_.xn(i) : grid_.xc(i);
  double a = xp - dx / 2, b = xp + dx / 2;
  clipped = false;
  if (node && i == 0 && clipped_side(0)) a = xp, clipped = true;
  if (node && i == grid_.cells[0] && clipped_side(1)) b = xp, clipped = true;
  if (!clipped) {
    w0 = xp, w1 = dx * dx / 12;
    return;
  }
  w0 = 0.5 * (b * b - a * a) / dx;
  w1 = ((b * b * b - a * a * a) / 3 - xp * 0.5 * (b * b - a * a)) / dx;
}

void Solver::march_rows(const Level& src, Level& dst, bool to_cells, double dt,
                        const std::vector<char>* only, const Windows* cols,
                        const std::vector<char>* reduced,
                        const std::vector<char>* lxf, std::vector<std::vector<int>>& bad,
                        bool reuse_rows) {
  const int off = to_cells ? 0 : 1;  // corners of new (i, j): old (i + a - off, j + b - off)
  const int n0 = grid_.cells[0], n1 = grid_.cells[1];
  const int ncol = n0 + 1 + off;   // old columns -off .. n0
  const int nnew = n0 + off;       // new columns 0 .. n0 - 1 + off
  const int nrows = n1 + off;      // new rows
  const double dx = grid_.h(0), dy = grid_.h(1);
  const int nc = nc_;
  const SourceSetting setting{grid_.axisymmetric() && options_.geometric_sources};
  // r-weighted r-z form: every CE integral carries the weight r, and the quarter-point
  // "source" is the r-weighted right side rS + F (the hoop term), which is needed even
  // where the physics' own source vanishes.
  const bool rw = r_weighted_;
  const bool explicit_src =
      rw || (physics_->has_source(setting) && !options_.implicit_source);
  const bool implicit_src = !rw && physics_->has_source(setting) && options_.implicit_source;
  const bool ctau = options_.derivative == Derivative::c_tau;
  const double alpha = options_.alpha, sigma0 = options_.sigma0;
  auto src_index = [&](int i, int j) { return to_cells ? grid_.node(i, j) : grid_.cell(i, j); };
  auto dst_index = [&](int i, int j) { return to_cells ? grid_.cell(i, j) : grid_.node(i, j); };
  auto src_x = [&](int i) { return to_cells ? grid_.xn(i) : grid_.xc(i); };
  auto src_y = [&](int j) { return to_cells ? grid_.yn(j) : grid_.yc(j); };
  auto dst_x = [&](int i) { return to_cells ? grid_.xc(i) : grid_.xn(i); };
  auto dst_y = [&](int j) { return to_cells ? grid_.yc(j) : grid_.yn(j); };

  // Columns [a, b) of new row j to compute (cols: the caller's windows; none: all), and
  // the window of buffer columns of old row js: the corners of the new rows above and
  // below it that are computed.
  auto new_window = [&](int j) -> std::array<int, 2> {
    if (!cols) return {0, nnew};
    return (*cols)[std::size_t(j)];
  };
  auto old_window = [&](int js) -> std::array<int, 2> {
    if (!cols) return {0, ncol};
    int a = ncol, b = 0;
    for (int r = std::max(js + off - 1, 0); r <= std::min(js + off, nrows - 1); ++r) {
      const auto w = (*cols)[std::size_t(r)];
      if (w[0] < w[1]) a = std::min(a, w[0]), b = std::max(b, w[1] + 1);
    }
    return {a, std::max(a, b)};
  };

  // Old row js -> coefficients, over its window of buffer columns [k0, k1) (old columns
  // k0 - off .. k1 - 1 - off): every array below is offset by k0, the buffers keep their
  // columns.
  auto make_row = [&](int js, RowBuf& rbuf, Scratch& sc) {
    const int k0 = old_window(js)[0], n = old_window(js)[1] - k0;
    if (n <= 0) return;
    auto at = [&](int f, int c) { return rbuf.at(f, c) + k0; };
    auto sat = [&](int f, int c) { return sc.at(f, c) + k0; };
    double* xs = sc.xs.data() + k0;
    const std::size_t p0 = src_index(k0 - off, js);
    const double* U[kMaxComponents];
    const double* Ux[kMaxComponents];
    const double* Uy[kMaxComponents];
    double* o[7][kMaxComponents];
    for (int c = 0; c < nc; ++c) {
      U[c] = &src.U[c][p0];
      Ux[c] = &src.Ux[c][p0];
      Uy[c] = &src.Uy[c][p0];
      o[0][c] = at(kUt, c);
      for (int f = 1; f < 7; ++f) o[f][c] = sat(f - 1, c);
    }
    for (int k = 0; k < n; ++k) xs[k] = src_x(k0 + k - off);
    const double y = src_y(js);
    PointRow row{n, U, Ux, Uy, xs, y};
    PointTerms t{o[0], o[1], o[2], o[3], o[4], o[5], o[6]};
    physics_->point_terms(row, t, setting);
    const double cx = dt / (4 * dx), cy = dt / (4 * dy), q = dt / 4;
    const double c3x = dt * dy / (16 * dx), c3y = dt * dx / (16 * dy);
    const kernels::CoefficientConstants kc{0.5 * dt, dx / 16, dy / 16, cx, cy, q, c3x, c3y};
    for (int c = 0; c < nc; ++c)
      kernels::coefficients(n, U[c], Ux[c], Uy[c], o[0][c], o[1][c], o[2][c], o[3][c], o[4][c], o[5][c], o[6][c],
                            at(kUp, c), at(kQ0, c), at(kA1, c), at(kA2, c), at(kA3, c), kc);
    if (reduced) {
      // Reduced SEs (positivity fallback): constant in space and time, U_t = 0.
      const char* flag = reduced->data() + p0;
      for (int k = 0; k < n; ++k) {
        if (!flag[k]) continue;
        for (int c = 0; c < nc; ++c) {
          at(kUt, c)[k] = 0.0;
          at(kUp, c)[k] = U[c][k];
          at(kA1, c)[k] = cx * o[1][c][k];
          at(kA2, c)[k] = cy * o[2][c][k];
          at(kA3, c)[k] = 0.0;
        }
      }
    }
    if (rw) {
      // The contribution of this old point Q to the r-weighted content (1/(dx dy)) int r U
      // of a new point P, for Q on side sx = -1 (left) / +1 (right) of P, split as
      // P0(sx) + sy P1(sx) for Q below (sy = -1) or above (sy = +1) P. Exact r-weighted
      // integrals of Q's linear expansions over its quarter of P's bottom face (centre
      // x_c = x_Q - sx dx/4: int r (x - x_c) over dx/2 gives the dx^2/48 terms), over its
      // lateral face x = x_Q (weight x_Q) and its lateral face y = y_Q (weight r over
      // [x_P, x_Q]).
      const double e1 = dt / (4 * dx), e2 = dt / (4 * dy), k48 = dx * dx / 48;
      const char* flag = reduced ? reduced->data() + p0 : nullptr;
      for (int c = 0; c < nc; ++c) {
        const double *u = U[c], *ux = Ux[c], *uy = Uy[c];
        const double *F = o[1][c], *G = o[2][c], *AUy = o[3][c], *BUx = o[4][c];
        const double *AUt = o[5][c], *BUt = o[6][c];
        double* P0[2] = {at(kP0m, c), at(kP0p, c)};
        double* P1[2] = {at(kP1m, c), at(kP1p, c)};
        if (!flag) {
          kernels::content_parts(n, xs, u, ux, uy, F, G, AUy, BUx, AUt, BUt, P0[0], P0[1], P1[0], P1[1],
                                 kernels::ContentConstants{dx, dy, q, e1, e2, k48});
          continue;
        }
        for (int k = 0; k < n; ++k) {
          const bool red = flag && flag[k];  // reduced SE: constant, U_t = 0
          const double xq = xs[k];
          const double fy = red ? 0.0 : AUy[k], gx = red ? 0.0 : BUx[k];
          const double ft = red ? 0.0 : AUt[k], gt = red ? 0.0 : BUt[k];
          for (int h = 0; h < 2; ++h) {
            const double sx = h ? 1.0 : -1.0, xc = xq - sx * dx / 4;
            P0[h][k] = 0.25 * (xc * (u[k] - sx * (dx / 4) * ux[k]) + k48 * ux[k]) -
                       e1 * sx * xq * (F[k] + q * ft);
            P1[h][k] = -0.25 * xc * (dy / 4) * uy[k] + e1 * sx * xq * (dy / 4) * fy -
                       e2 * (xc * (G[k] - sx * (dx / 4) * gx + q * gt) + k48 * gx);
          }
        }
      }
    }
    if (!explicit_src) return;
    // Sources at the four quarter points this old point serves: the old SE expanded to
    // the centre of the quarter of each new CE that touches it, mid half step.
    for (int s = 0; s < 4; ++s) {
      const double sx = (s & 1) ? 1.0 : -1.0, sy = (s & 2) ? 1.0 : -1.0;
      const double* Us[kMaxComponents];
      double* S[kMaxComponents];
      for (int c = 0; c < nc; ++c) {
        double* w = sat(6, c);
        const double *u = U[c], *ux = Ux[c], *uy = Uy[c], *ut = at(kUt, c);
        kernels::expand(n, u, ux, uy, ut, sx * (dx / 4), sy * (dy / 4), q, w);
        Us[c] = w;
        S[c] = at(kS0 + s, c);
      }
      double* xq = sat(7, 0);  // spare scratch row
      for (int k = 0; k < n; ++k) xq[k] = xs[k] - sx * dx / 4;
      PointRow qrow{n, Us, Ux, Uy, xq, y - sy * dy / 4};
      if (rw) {
        // r-weighted right side at the quarter point: r S + F (for Euler (0, p, 0, 0);
        // mass and energy get none, to round-off).
        physics_->r_weighted_sources(qrow, S);
      } else {
        physics_->sources(qrow, S, setting);
      }
    }
  };

  // Threads take contiguous blocks of new rows of about equal work (the points computed,
  // plus a row's fixed cost), so that a body in a part of the grid keeps both busy.
  std::vector<long> work(std::size_t(nrows) + 1, 0);
  for (int j = 0; j < nrows; ++j) {
    const auto w = new_window(j);
    const bool on = (!only || (*only)[std::size_t(j)]) && w[0] < w[1];
    work[std::size_t(j) + 1] = work[std::size_t(j)] + (on ? w[1] - w[0] + 8 : 0);
  }
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), tid = omp_get_thread_num();
    auto block_start = [&](int t) {
      if (t >= nt) return nrows;
      const long target = (work.back() * t) / nt;
      return int(std::lower_bound(work.begin(), work.end(), target) - work.begin());
    };
    const int j0 = tid == 0 ? 0 : block_start(tid), j1 = block_start(tid + 1);
    MarchScratch& ms = march_scratch();
    RowBuf* rows = ms.rows;
    Scratch& sc = ms.sc;
    if (j0 < j1) {
      rows[0].init(nc, ncol);
      rows[1].init(nc, ncol);
      sc.init(nc, ncol);
      make_row(j0 - off, rows[0], sc);
    }
    std::vector<double>&nux = ms.nux, &nuy = ms.nuy, &tmp = ms.tmp;
    if (ctau) reserve(nux, nnew), reserve(nuy, nnew), reserve(tmp, nnew);
    // r-weighted form: content m = (1/(dx dy)) int r U of each new point, and the top-face
    // weights: m = w0 U_P + w1 (U_x)_P, i.e. (1/dx) int r and (1/dx) int r (x - x_P) over
    // the new point's part of [x_P - dx/2, x_P + dx/2].
    std::vector<double>&mb = ms.mb, &w0 = ms.w0, &w1 = ms.w1;
    if (rw) reserve(mb, std::size_t(nc) * nnew), reserve(w0, nnew), reserve(w1, nnew);
    // Boundary vertices on a mirror-type x side (the axis, a wall) keep only the half of
    // their CE inside the domain: the image half is the mirror and carries no extra
    // information, and the wall face carries no mass or energy. Where r = 0 this is the
    // on-axis point, whose CE [0, dx/2] has zero weight on its axis face.
    const bool clip_lo = rw && !to_cells && clipped_side(0);
    const bool clip_hi = rw && !to_cells && clipped_side(1);
    if (rw) {
      bool clipped;
      for (int i = 0; i < nnew; ++i) content_weights(!to_cells, i, w0[i], w1[i], clipped);
    }
    int lo = 0;  // which buffer holds the lower old row
    int held = j0 - off;  // the old row that rows[lo] holds
    for (int j = j0; j < j1; ++j) {
      RowBuf& B = rows[lo];
      RowBuf& T = rows[1 - lo];
      if (only) {
        // Selected rows only: the positivity fallback recomputes every one afresh; the
        // active rows (set_active_rows) reuse the upper old row of the row below.
        if (!(*only)[j]) continue;
        if (!reuse_rows || held != j - off) make_row(j - off, B, sc);
      }
      make_row(j + 1 - off, T, sc);
      const auto win = new_window(j);
      const int ia = win[0], ib = win[1];
      if (ia >= ib) {
        if (!only || reuse_rows) lo = 1 - lo, held = j + 1 - off;
        continue;
      }
      const std::size_t pd = dst_index(0, j);
      const std::size_t ps = src_index(-off, j - off), pt = src_index(-off, j + 1 - off);
      for (int c = 0; c < nc && rw; ++c) {
        // r-weighted flux balance: corners bottom-left (sx, sy) = (-1, -1), bottom-right
        // (+1, -1), top-left (-1, +1), top-right (+1, +1); each adds P0(sx) + sy P1(sx) and
        // its quarter-point share of int (rS + F) dV.
        const double *p0mb = B.at(kP0m, c), *p0pb = B.at(kP0p, c);
        const double *p1mb = B.at(kP1m, c), *p1pb = B.at(kP1p, c);
        const double *p0mt = T.at(kP0m, c), *p0pt = T.at(kP0p, c);
        const double *p1mt = T.at(kP1m, c), *p1pt = T.at(kP1p, c);
        const double *s00 = B.at(kS0, c), *s10 = B.at(kS1, c);
        const double *s01 = T.at(kS2, c), *s11 = T.at(kS3, c);
        const double w = dt / 8;
        double* m = &mb[std::size_t(c) * nnew];
        kernels::content_balance(ib - ia, p0mb + ia, p1mb + ia, p0mt + ia, p1mt + ia, p0pb + ia, p1pb + ia,
                                 p0pt + ia, p1pt + ia, s00 + ia, s01 + ia, s10 + ia, s11 + ia, w,
                                 clip_lo && ia == 0, clip_hi && ib == nnew, m + ia);
        // Provisional U_P with the corners' mean slope for the top-face moment; corrected
        // below once the new slope is known, so that (U_P, U_x) hold exactly m.
        double* u = &dst.U[c][pd];
        const bool odd = physics_->parity(c, 0) < 0;
        for (int i = ia; i < ib; ++i) {
          const double gx = 0.25 * (src.Ux[c][ps + i] + src.Ux[c][ps + i + 1] +
                                    src.Ux[c][pt + i] + src.Ux[c][pt + i + 1]);
          const bool clipped = (clip_lo && i == 0) || (clip_hi && i == nnew - 1);
          u[i] = (clipped && odd) ? 0.0 : (m[i] - w1[i] * gx) / w0[i];
        }
      }
      for (int c = 0; c < nc && !rw; ++c) {
        const double *q0b = B.at(kQ0, c), *q0t = T.at(kQ0, c);
        const double *a1b = B.at(kA1, c), *a1t = T.at(kA1, c);
        const double *a2b = B.at(kA2, c), *a2t = T.at(kA2, c);
        const double *a3b = B.at(kA3, c), *a3t = T.at(kA3, c);
        double* u = &dst.U[c][pd];
        kernels::flux_balance(ib - ia, q0b + ia, q0t + ia, a1b + ia, a1t + ia, a2b + ia, a2t + ia, a3b + ia,
                              a3t + ia, u + ia);
        if (explicit_src) {
          const double *s00 = B.at(kS0, c), *s10 = B.at(kS1, c);
          const double *s01 = T.at(kS2, c), *s11 = T.at(kS3, c);
          const double w = dt / 8;
          const char* skip = lxf ? lxf->data() + pd : nullptr;
          if (!skip) {
            kernels::add_sources(ib - ia, s00 + ia, s10 + ia, s01 + ia, s11 + ia, w, u + ia);
          } else {
            for (int i = ia; i < ib; ++i)
              if (!skip[i]) u[i] += w * ((s00[i] + s10[i + 1]) + (s01[i] + s11[i + 1]));
          }
        }
      }
      if (explicit_src && lxf && !rw) {
        // Fallback points: the source from the new flux-balance state itself, constant over
        // the CE. For the Euler geometric source this scales U by 1 + eps (eps = -u dt/2r)
        // and adds eps p to E, which keeps p > 0 (the quarter-point sources of corners with
        // different velocities need not).
        for (int i = ia; i < ib; ++i) {
          if (!(*lxf)[pd + i]) continue;
          double Uv[kMaxComponents], Z[kMaxComponents], S[kMaxComponents];
          const double* pu[kMaxComponents];
          const double* pz[kMaxComponents];
          double* ps_[kMaxComponents];
          for (int c = 0; c < nc; ++c) {
            Uv[c] = dst.U[c][pd + i];
            Z[c] = 0.0;
            pu[c] = Uv + c;
            pz[c] = Z + c;
            ps_[c] = S + c;
          }
          const double xp = dst_x(i);
          PointRow r1{1, pu, pz, pz, &xp, dst_y(j)};
          physics_->sources(r1, ps_, setting);
          for (int c = 0; c < nc; ++c) dst.U[c][pd + i] = Uv[c] + 0.5 * dt * S[c];
        }
      }
      if (implicit_src) {
        // U - (dt/2) S(U) = U_flux per point by Newton with a difference Jacobian; the
        // source sees the corners' mean derivatives.
        for (int i = ia; i < ib; ++i) {
          double Uf[kMaxComponents], Uk[kMaxComponents], Dx[kMaxComponents],
              Dy[kMaxComponents], S0[kMaxComponents], S1[kMaxComponents];
          double J[kMaxComponents][kMaxComponents + 1];
          for (int c = 0; c < nc; ++c) {
            Uf[c] = Uk[c] = dst.U[c][pd + i];
            Dx[c] = 0.25 * (src.Ux[c][ps + i] + src.Ux[c][ps + i + 1] + src.Ux[c][pt + i] +
                            src.Ux[c][pt + i + 1]);
            Dy[c] = 0.25 * (src.Uy[c][ps + i] + src.Uy[c][ps + i + 1] + src.Uy[c][pt + i] +
                            src.Uy[c][pt + i + 1]);
          }
          const double xp = dst_x(i), yp = dst_y(j);
          auto eval = [&](const double* Uv, double* S) {
            const double* a[kMaxComponents];
            const double* bx[kMaxComponents];
            const double* by[kMaxComponents];
            double* o[kMaxComponents];
            double out[kMaxComponents];
            for (int c = 0; c < nc; ++c) {
              a[c] = Uv + c;
              bx[c] = Dx + c;
              by[c] = Dy + c;
              o[c] = out + c;
            }
            PointRow r1{1, a, bx, by, &xp, yp};
            physics_->sources(r1, o, setting);
            for (int c = 0; c < nc; ++c) S[c] = out[c];
          };
          for (int it = 0; it < 20; ++it) {
            eval(Uk, S0);
            double res = 0, scale = 0;
            for (int c = 0; c < nc; ++c) {
              J[c][nc] = -(Uk[c] - 0.5 * dt * S0[c] - Uf[c]);
              res = std::max(res, std::fabs(J[c][nc]));
              scale = std::max(scale, std::fabs(Uf[c]));
            }
            if (res <= 1e-14 * (scale + 1e-300)) break;
            for (int e = 0; e < nc; ++e) {
              const double h = 1e-7 * (std::fabs(Uk[e]) + 1e-7 * scale + 1e-300);
              const double keep = Uk[e];
              Uk[e] = keep + h;
              eval(Uk, S1);
              Uk[e] = keep;
              for (int c = 0; c < nc; ++c)
                J[c][e] = (c == e ? 1.0 : 0.0) - 0.5 * dt * (S1[c] - S0[c]) / h;
            }
            // Gaussian elimination with partial pivoting on [J | r].
            for (int e = 0; e < nc; ++e) {
              int piv = e;
              for (int r = e + 1; r < nc; ++r)
                if (std::fabs(J[r][e]) > std::fabs(J[piv][e])) piv = r;
              if (piv != e)
                for (int k = 0; k <= nc; ++k) std::swap(J[e][k], J[piv][k]);
              for (int r = e + 1; r < nc; ++r) {
                const double m = J[r][e] / J[e][e];
                for (int k = e; k <= nc; ++k) J[r][k] -= m * J[e][k];
              }
            }
            for (int e = nc - 1; e >= 0; --e) {
              double v = J[e][nc];
              for (int k = e + 1; k < nc; ++k) v -= J[e][k] * J[k][nc];
              J[e][nc] = v / J[e][e];
              Uk[e] += J[e][nc];
            }
          }
          for (int c = 0; c < nc; ++c) dst.U[c][pd + i] = Uk[c];
        }
      }
      if (ctau) {
        // Local Courant numbers of the new points for tau and the W-3 cap.
        const double* U[kMaxComponents];
        for (int c = 0; c < nc; ++c) U[c] = &dst.U[c][pd + ia];
        for (int i = ia; i < ib; ++i) tmp[i] = dst_x(i);
        PointRow row{ib - ia, U, U, U, tmp.data() + ia, dst_y(j)};
        physics_->signal_speeds(row, nux.data() + ia, nuy.data() + ia, nullptr);
        for (int i = ia; i < ib; ++i) {
          nux[i] = std::min(1.0, nux[i] * dt / dx);
          nuy[i] = std::min(1.0, nuy[i] * dt / dy);
        }
      }
      // Derivatives from the new U and the old points moved to the new time level.
      for (int c = 0; c < nc; ++c) {
        const double *upb = B.at(kUp, c), *upt = T.at(kUp, c);
        const double* u = &dst.U[c][pd];
        double* ux = &dst.Ux[c][pd];
        double* uy = &dst.Uy[c][pd];
        if (!ctau && options_.side_taylor) {
          // Mid-side values from the two corners each expanded to the mid-side point
          // (x_P -+ dx/2, y_P) or (x_P, y_P -+ dy/2) with their own cross derivative,
          // rather than the plain corner average.
          const double ix = 2.0 / dx, iy = 2.0 / dy, hx = dx / 2, hy = dy / 2;
          const double *gxb = &src.Ux[c][ps], *gxt = &src.Ux[c][pt];
          const double *gyb = &src.Uy[c][ps], *gyt = &src.Uy[c][pt];
          for (int i = ia; i < ib; ++i) {
            const double sxm = 0.5 * ((upb[i] + hy * gyb[i]) + (upt[i] - hy * gyt[i]));
            const double sxp = 0.5 * ((upb[i + 1] + hy * gyb[i + 1]) + (upt[i + 1] - hy * gyt[i + 1]));
            const double sym = 0.5 * ((upb[i] + hx * gxb[i]) + (upb[i + 1] - hx * gxb[i + 1]));
            const double syp = 0.5 * ((upt[i] + hx * gxt[i]) + (upt[i + 1] - hx * gxt[i + 1]));
            ux[i] = w_alpha((u[i] - sxm) * ix, (sxp - u[i]) * ix, alpha);
            uy[i] = w_alpha((u[i] - sym) * iy, (syp - u[i]) * iy, alpha);
          }
        } else if (!ctau && (alpha == 1.0 || alpha == 0.0)) {
          // The common weightings written branch-free so that the loop vectorises:
          // alpha = 1: (|d+| d- + |d-| d+) / (|d-| + |d+|), 0 where both vanish.
          const double ix = 2.0 / dx, iy = 2.0 / dy;
          if (alpha == 1.0) kernels::derivatives_alpha1(ib - ia, u + ia, upb + ia, upt + ia, ix, iy, ux + ia, uy + ia);
          else kernels::derivatives_central(ib - ia, u + ia, upb + ia, upt + ia, ix, iy, ux + ia, uy + ia);
        } else if (!ctau) {
          const double ix = 2.0 / dx, iy = 2.0 / dy;
          if (alpha == 2.0) {
            // The solid scenes' choice: w_alpha_2 vectorises, w_alpha's pow does not (as a
            // scalar loop this was the hottest part of march_rows in bench-solids' JC state).
            kernels::derivatives_alpha2(ib - ia, u + ia, upb + ia, upt + ia, ix, iy, ux + ia, uy + ia);
          } else {
            for (int i = ia; i < ib; ++i) {
              const OneSided d = one_sided(u[i], upb[i], upb[i + 1], upt[i], upt[i + 1], ix, iy);
              ux[i] = w_alpha(d.xm, d.xp, alpha);
              uy[i] = w_alpha(d.ym, d.yp, alpha);
            }
          }
        } else {
          const double *dxb = &src.Ux[c][ps], *dxt = &src.Ux[c][pt];
          const double *dyb = &src.Uy[c][ps], *dyt = &src.Uy[c][pt];
          for (int i = ia; i < ib; ++i) {
            // c-tau: evaluate at x_P -+ (1 + tau) dx/4, moving the mid-side values in
            // by (1 - tau) dx/4 along the corners' mean slope.
            const double tx = nux[i], ty = nuy[i];
            const double sxm = 0.5 * (upb[i] + upt[i]), sxp = 0.5 * (upb[i + 1] + upt[i + 1]);
            const double gxm = 0.5 * (dxb[i] + dxt[i]), gxp = 0.5 * (dxb[i + 1] + dxt[i + 1]);
            const double lx = (1.0 + tx) * dx / 4, mx = (1.0 - tx) * dx / 4;
            const double xm = (u[i] - (sxm + mx * gxm)) / lx;
            const double xp = ((sxp - mx * gxp) - u[i]) / lx;
            const double sym = 0.5 * (upb[i] + upb[i + 1]), syp = 0.5 * (upt[i] + upt[i + 1]);
            const double gym = 0.5 * (dyb[i] + dyb[i + 1]), gyp = 0.5 * (dyt[i] + dyt[i + 1]);
            const double ly = (1.0 + ty) * dy / 4, my = (1.0 - ty) * dy / 4;
            const double ym = (u[i] - (sym + my * gym)) / ly;
            const double yp = ((syp - my * gyp) - u[i]) / ly;
            ux[i] = w3(xm, xp, alpha, sigma0, tx);
            uy[i] = w3(ym, yp, alpha, sigma0, ty);
          }
        }
      }
      if (rw) {
        // Final U_P from the content and the new slope: exactly conservative in r-z.
        for (int c = 0; c < nc; ++c) {
          const bool odd = physics_->parity(c, 0) < 0;
          const double* m = &mb[std::size_t(c) * nnew];
          double* u = &dst.U[c][pd];
          const double* ux = &dst.Ux[c][pd];
          for (int i = ia; i < ib; ++i) {
            const bool clipped = (clip_lo && i == 0) || (clip_hi && i == nnew - 1);
            u[i] = (clipped && odd) ? 0.0 : (m[i] - w1[i] * ux[i]) / w0[i];
          }
        }
      }
      {  // Physics constraint on the new row (radial return of solids), before the checks.
        double *Un[kMaxComponents], *Dx[kMaxComponents], *Dy[kMaxComponents];
        for (int c = 0; c < nc; ++c)
          Un[c] = &dst.U[c][pd + ia], Dx[c] = &dst.Ux[c][pd + ia], Dy[c] = &dst.Uy[c][pd + ia];
        physics_->correct(ib - ia, Un, Dx, Dy, 0.5 * dt);
      }
      if (options_.check_states || options_.positivity_fallback) {
        for (int start = ia; start < ib;) {
          const double* U[kMaxComponents];
          for (int c = 0; c < nc; ++c) U[c] = &dst.U[c][pd + start];
          const int k = physics_->first_inadmissible(ib - start, U);
          if (k < 0) break;
          bad[j].push_back(start + k);
          start += k + 1;
        }
      }
      if (!only || reuse_rows) lo = 1 - lo, held = j + 1 - off;
    }
  }
}

// A half step, and where a new state is not admissible, the positivity fallback: each
// corner SE of a bad point is reduced to a constant (derivatives and U_t zero, so the
// lateral fluxes are F(U_Q), G(U_Q)), and every new point whose
// CE touches a reduced SE is recomputed. All CEs that share a reduced SE see the same
// reduced expansion, so the update stays exactly conservative. A new point whose four
// corners are all reduced is a staggered Lax-Friedrichs step: with nu <= 1 the corner
// Riemann waves stay inside its CE, so it is a CE average of admissible states and thus
// admissible; a bad point then takes its source from its own flux-balance state. Rounds
// spread the reduction until no bad point is left: each round reduces new SEs or flags
// new points, so it ends (Noh's cold inflow needs about 20 rounds at its start).
void Solver::half_step(Level& src, Level& dst, bool to_cells, double dt) {
  const int off = to_cells ? 0 : 1;
  const int n0 = grid_.cells[0], n1 = grid_.cells[1], nrows = n1 + off;
  std::vector<std::vector<int>> bad(nrows);
  std::vector<char> active;
  if (!active_rows_.empty()) {
    // New vertex rows j: as given; new centre rows j (between vertex rows j and j + 1):
    // where either is active.
    active.assign(nrows, 0);
    const int nv = int(active_rows_.size());
    auto on = [&](int r) { return r >= 0 && r < nv && active_rows_[r]; };
    for (int j = 0; j < nrows; ++j) active[j] = to_cells ? (on(j) || on(j + 1)) : on(j);
  }
  // New windows from the vertex windows (set_active_columns): a vertex row's own; a centre
  // row's, the centres that the vertices of the rows above and below it read (vertex i
  // reads centres i - 1 and i).
  Windows windows;
  // (Windows assume a ghost column mirrors or copies its neighbour; a periodic x axis
  // wraps instead, so there every column is marched.)
  if (!active_columns_.empty() && bc_[0].kind != Boundary::periodic) {
    windows.assign(std::size_t(nrows), {0, 0});
    const int nv = int(active_columns_.size());
    for (int j = 0; j < nrows; ++j) {
      int a = n0 + 1, b = 0;
      for (int r = j; r <= (to_cells ? j + 1 : j); ++r) {
        const bool row_on = active_rows_.empty() ||
                            (r < int(active_rows_.size()) && active_rows_[std::size_t(r)]);
        if (r >= nv || !row_on) continue;
        const auto w = active_columns_[std::size_t(r)];  // vertex columns [first, last]
        if (w[0] > w[1]) continue;
        const int first = std::max(to_cells ? w[0] - 1 : w[0], 0);
        const int end = std::min(w[1] + 1, to_cells ? n0 : n0 + 1);
        a = std::min(a, first), b = std::max(b, end);
      }
      if (a < b) windows[std::size_t(j)] = {a, b};
    }
  }
  const Windows* cols = windows.empty() ? nullptr : &windows;
  march_rows(src, dst, to_cells, dt, active.empty() ? nullptr : &active, cols, nullptr, nullptr, bad, true);
  auto first_bad = [&]() -> std::pair<int, int> {
    for (int j = 0; j < nrows; ++j)
      if (!bad[j].empty()) return {bad[j][0], j};
    return {-1, -1};
  };
  if (!options_.positivity_fallback) {
    const auto b = first_bad();
    if (options_.check_states && b.first >= 0) throw_bad_state(to_cells, b.first, b.second, dst);
    return;
  }
  if (first_bad().first < 0) return;  // (before the flag arrays: most half steps end here)
  auto src_index = [&](int i, int j) { return to_cells ? grid_.node(i, j) : grid_.cell(i, j); };
  std::vector<char> reduced(to_cells ? grid_.node_count() : grid_.cell_count(), 0);
  std::vector<char> lxf(to_cells ? grid_.cell_count() : grid_.node_count(), 0);
  for (int round = 0; round < 100; ++round) {
    if (first_bad().first < 0) return;
    std::vector<char> rows(nrows, 0);
    for (int j = 0; j < nrows; ++j)
      for (int i : bad[j]) {
        lxf[to_cells ? grid_.cell(i, j) : grid_.node(i, j)] = 1;
        for (int b = 0; b < 2; ++b)
          for (int a = 0; a < 2; ++a) {
            const int si = i + a - off, sj = j + b - off;
            const std::size_t p = src_index(si, sj);
            if (r_weighted_ && !reduced[p]) {
              // In r-z the SE's r-weighted content w0 U + w1 U_x depends on its slope:
              // move the slope's share into U so that reducing the SE keeps it.
              double w0, w1;
              bool clipped;
              content_weights(to_cells, si, w0, w1, clipped);
              // That is the SE's value at its r-centroid, which need not be admissible
              // where the SE is steep: then the content change is accepted (the reduced
              // constant must stay admissible for the fallback to work).
              double Ua[kMaxComponents];
              const double* pa[kMaxComponents];
              for (int c = 0; c < nc_; ++c) {
                Ua[c] = src.U[c][p];
                if (!(clipped && physics_->parity(c, 0) < 0)) Ua[c] += w1 / w0 * src.Ux[c][p];
                pa[c] = Ua + c;
              }
              if (physics_->first_inadmissible(1, pa) < 0)
                for (int c = 0; c < nc_; ++c) src.U[c][p] = Ua[c];
              else
                ++unconserved_reductions_;
            }
            for (int c = 0; c < nc_; ++c) src.Ux[c][p] = src.Uy[c][p] = 0.0;
            if (!reduced[p]) ++fallbacks_;
            reduced[p] = 1;
            // New rows whose CEs use old row sj: sj + off - 1 and sj + off.
            for (int r = sj + off - 1; r <= sj + off; ++r)
              if (r >= 0 && r < nrows) rows[r] = 1;
          }
      }
    if (!to_cells) {
      // Old centres: their ghosts copy the reduced interior (and may wrap periodically).
      halo_->exchange(src);
      halo_->exchange(reduced);
      // Only rows the step marches: an inactive row's old centres were never formed, and
      // marching it read them (a NaN at vertex (0, 0) of a 12 km/s impact).
      rows[0] = active.empty() || active[0];
      rows[nrows - 1] = active.empty() || active[nrows - 1];
    }
    (void)n0;
    for (auto& b : bad) b.clear();
    march_rows(src, dst, to_cells, dt, &rows, cols, &reduced, &lxf, bad);
  }
  const auto b = first_bad();
  if (b.first >= 0) throw_bad_state(to_cells, b.first, b.second, dst);
}

}  // namespace crater::cese
