#pragma once
// The seam for domain decomposition: how a block's ghost centres get their values before
// the V <- C half step (and again in the positivity fallback). A side of the block is
// either on the domain's boundary (Grid::on_domain_side), where BoundaryFill applies the
// physical rule, or faces a neighbour block, whose interior layers it copies; a periodic
// side faces the block at the other end of the domain. The solver calls nothing else to
// fill ghosts, so a decomposed run replaces only this unit (see README.md, "Domain
// decomposition").
#include <memory>
#include <vector>

#include "core/grid.hpp"
#include "solve/cese/boundary.hpp"
#include "solve/cese/level.hpp"
#include "solve/cese/options.hpp"
#include "solve/physics/physics.hpp"

namespace crater::cese {

class HaloExchange {
 public:
  virtual ~HaloExchange() = default;
  // Ghost centres (U, U_x, U_y) of every side: the x sides over the interior rows first,
  // then the y sides over the padded width, whose x ghost columns are then set (corners).
  virtual void exchange(Level& centres) = 0;
  // The positivity fallback's reduced flags of the ghost centres, by the same map.
  virtual void exchange(std::vector<char>& reduced) = 0;
  // Ghost vertices of a node velocity field (u along x, v along y, padded node layout), such
  // as the velocity that moves the marker fronts: the x sides over the interior vertex rows,
  // then the y sides over the padded width.
  virtual void exchange_velocity(std::vector<double>& u, std::vector<double>& v) = 0;
};

// One block that is the whole grid: a periodic side copies the opposite side's interior
// layers (the block is its own neighbour); every other side takes its physical rule.
class SerialHalo final : public HaloExchange {
 public:
  // InputError unless the grid is the whole domain (Grid::whole).
  SerialHalo(const Grid& grid, std::shared_ptr<const Physics> physics, const Boundaries& sides);
  void exchange(Level& centres) override;
  void exchange(std::vector<char>& reduced) override;
  void exchange_velocity(std::vector<double>& u, std::vector<double>& v) override;

 private:
  Grid grid_;
  Boundaries sides_;
  BoundaryFill boundary_;
};

}  // namespace crater::cese
