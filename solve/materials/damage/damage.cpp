#include "solve/materials/damage/damage.hpp"

namespace crater::materials {

void Damage::increment_block(const DamageBlock& b) const {
  for (int k = 0; k < b.n; ++k) {
    DamageState s;
    s.triaxiality = b.triaxiality[k], s.rate = b.rate[k], s.T = b.T[k], s.p = b.p[k];
    b.increment[k] = increment(s, b.dep[k]);
  }
}

}  // namespace crater::materials
