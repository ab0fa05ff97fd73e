// Børvik's cumulative damage over a block of points, vectorised: increment() of
// cumulative.hpp with core/vector_math.hpp's exp and pow (1 ulp, 4e-15 relative for the
// fracture strain's powers) and selects, so that the loop is built 8, 4 or 2 points wide.
#include "solve/materials/damage/cumulative.hpp"

#include "core/vector_math.hpp"
#include "core/row_clones.hpp"

namespace crater::materials {

namespace {

// (A free function: GCC's target clones cannot be virtual.)
CRATER_ROW_CLONES void increments(const CumulativeDamageParams& q, const DamageBlock& b) {
  const double D1 = q.D1, D2 = q.D2, D3 = q.D3, D4 = q.D4, D5 = q.D5, Dc = q.critical;
  const double rate0 = q.rate0, T0 = q.T0, dT = q.Tm - q.T0;
  const double *tx = b.triaxiality, *rate = b.rate, *T = b.T, *dep = b.dep;
  double* out = b.increment;
#pragma omp simd
  for (int k = 0; k < b.n; ++k) {
    const double tri = D1 + D2 * vmath::exp(D3 * tx[k]);
    const double r = rate[k] > 0.0 ? rate[k] : 0.0;
    const double rt = vmath::pow_pos(1.0 + r / rate0, D4);
    const double ts = (T[k] - T0) / dT;
    const double temp = D5 != 0.0 ? 1.0 + D5 * (ts > 0.0 ? ts : 0.0) : 1.0;
    const double pf = tri * rt * temp;
    out[k] = dep[k] > 0.0 ? (pf > 0.0 ? Dc * dep[k] / pf : Dc) : 0.0;
  }
}

}  // namespace

void CumulativeDamage::increment_block(const DamageBlock& b) const { increments(p_, b); }

}  // namespace crater::materials
