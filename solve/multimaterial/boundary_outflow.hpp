#pragma once
// Stage "boundary outflow": what each material carries out of the grid through its open
// sides (outflow; walls, the axis and periodic sides pass nothing), so that a budget
// closes: content(t) + outflow(t) = content(0) up to the scheme's error, which is then
// the residual a report quotes. Per step and material, the normal flux of the physics
// (Physics::point_terms: F on the x sides, G on the y sides; mass, both momenta, total
// energy, and the kinetic energy advected, k u_n) at the boundary vertices, weighted like
// the budgets (the smoothed Heaviside of the material's level set and the r-weighted face
// of the vertex's solution element), by the trapezoid rule over the march: the mean of
// the fluxes before and after it, times dt. Cumulative since t = 0; the budget log keeps
// the totals, so a restart continues them bit for bit.
#include <array>
#include <vector>

#include "core/grid.hpp"
#include "solve/cese/options.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

// mass, momentum_x, momentum_y, energy, kinetic (per radian in r-z, like the budgets).
using Outflow = std::array<double, 5>;

class BoundaryOutflow {
 public:
  BoundaryOutflow(const Grid& grid, const cese::Boundaries& bc, std::size_t materials);
  void before_march(const std::vector<Material>& mats);
  void after_march(const std::vector<Material>& mats, double dt);
  // Cumulative per material since t = 0.
  const std::vector<Outflow>& totals() const { return totals_; }
  void restore(std::vector<Outflow> totals) { totals_ = std::move(totals); }
  bool any_open_side() const { return open_[0] || open_[1] || open_[2] || open_[3]; }

 private:
  Outflow rate(const Material& m) const;  // outward flux now, summed over the open sides

  Grid grid_;
  std::array<bool, 4> open_{};
  std::vector<Outflow> start_, totals_;
};

}  // namespace crater::multimaterial
