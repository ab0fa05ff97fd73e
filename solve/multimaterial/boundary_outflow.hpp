#pragma once
// Stage "boundary outflow": what each material carries out of the grid through its open
// sides (outflow) and what it hands to the walls (a wall, a symmetry plane; the r = 0
// axis has no face and periodic sides pass nothing), so that a budget
// closes: content(t) + outflow(t) + wall(t) = content(0) up to the scheme's error, which
// is then the residual a report quotes. Through an open side the material leaves; on a
// wall the normal velocity vanishes, so its mass and energy terms measure how far the
// discrete state is from that, and its momentum term is the impulse of the traction the
// wall takes (the reaction on the material is minus it). The walls are fixed (the scheme
// has no moving wall), so they do no work; a moving one would show in the energy term.
// Per step and material, the normal flux of the physics (Physics::point_terms: F on the
// x sides, G on the y sides; mass, both momenta, total energy, and the kinetic energy
// advected, k u_n) at the boundary vertices, weighted like the budgets (the smoothed
// Heaviside of the material's level set and the r-weighted face of the vertex's solution
// element), by the trapezoid rule over the march: the mean of the fluxes before and after
// it, times dt. Cumulative since t = 0; the budget log keeps the totals, so a restart
// continues them bit for bit.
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
  // Cumulative per material since t = 0: through the open sides, and into the walls.
  const std::vector<Outflow>& totals() const { return totals_; }
  const std::vector<Outflow>& wall_totals() const { return wall_totals_; }
  void restore(std::vector<Outflow> totals, std::vector<Outflow> wall_totals) {
    totals_ = std::move(totals);
    wall_totals_ = std::move(wall_totals);
  }
  bool any_open_side() const { return any(open_); }
  const std::array<bool, 4>& open_sides() const { return open_; }
  bool any_wall_side() const { return any(wall_); }

 private:
  static bool any(const std::array<bool, 4>& s) { return s[0] || s[1] || s[2] || s[3]; }
  // Outward flux now, summed over the given sides.
  Outflow rate(const Material& m, const std::array<bool, 4>& sides) const;

  Grid grid_;
  std::array<bool, 4> open_{}, wall_{};
  std::vector<Outflow> start_, wall_start_, totals_, wall_totals_;
};

}  // namespace crater::multimaterial
