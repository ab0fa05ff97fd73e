// The closed-form radial return of the models linear in the plastic strain increment
// (perfectly plastic, linear hardening) over a block of points, vectorised:
// sigma_y = y0 + h eps_p, d = (sigma_trial - y_static) / (3 G + h), as radial_return's.
#include "core/row_clones.hpp"
#include "solve/materials/strength/linear_hardening.hpp"
#include "solve/materials/strength/perfectly_plastic.hpp"

namespace crater::materials {

namespace {

// (A free function: GCC's target clones cannot be virtual.)
CRATER_ROW_CLONES void linear_returns(double y0, double h, const ReturnBlock& b, double G) {
  const double g3 = 3.0 * G, den = 3.0 * G + h;
  const double *st = b.sigma_trial, *ep = b.eps_p;
#pragma omp simd
  for (int k = 0; k < b.n; ++k) {
    const double ys = h != 0.0 ? y0 + h * ep[k] : y0;
    const int pl = st[k] > ys;
    double d = (st[k] - ys) / den;
    const double cap = st[k] / g3;
    d = d > cap ? cap : d;
    const double sn = st[k] - g3 * d;
    b.plastic[k] = pl;
    b.dep[k] = pl ? d : 0.0;
    b.scale[k] = pl ? sn / st[k] : 1.0;
    b.yield[k] = pl ? sn : ys;
  }
}

}  // namespace

void PerfectlyPlastic::return_block(const ReturnBlock& b, double G, double) const {
  linear_returns(Y_, 0.0, b, G);
}

void LinearHardening::return_block(const ReturnBlock& b, double G, double) const {
  linear_returns(s0_, h_, b, G);
}

}  // namespace crater::materials
