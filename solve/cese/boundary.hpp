#pragma once
// The physical boundary rules (options.hpp: mirror, axis, slip_wall, outflow, inflow) that
// give the ghost centres of a side of the domain their values from the interior. A
// periodic side is no physical boundary but a neighbour: halo.hpp copies it.
#include <memory>
#include <vector>

#include "core/grid.hpp"
#include "solve/cese/level.hpp"
#include "solve/cese/options.hpp"
#include "solve/physics/physics.hpp"

namespace crater::cese {

class BoundaryFill {
 public:
  // Checks the inflow states (InputError) and converts them to conserved variables.
  BoundaryFill(const Grid& grid, std::shared_ptr<const Physics> physics, const Boundaries& sides);

  // Ghost centre of layer k (1..ghost) of side (0 x-lower, 1 x-upper, 2 y-lower,
  // 3 y-upper) at position pos along the side (a padded index: the y sides also run over
  // the x ghost columns, which sets the corners), by the side's rule. Point by point, so
  // that the caller keeps the order of the serial fill (with one cell across, a ghost
  // layer's source is another ghost). Not for periodic sides.
  void fill(Level& centres, int side, int k, int pos) const;
  // The positivity fallback's reduced flag of the same ghost: the flag of the centre it
  // copies; an inflow ghost is a fixed state, never reduced.
  void fill_reduced(std::vector<char>& reduced, int side, int k, int pos) const;
  // Ghost vertex of layer k (1..ghost) of a node velocity field (u along x, v along y) at
  // position pos along the side: at a mirror-type side the image of vertex k in from the
  // side (the side's vertices lie on the mirror) with the normal component reversed; at
  // outflow and inflow sides a copy of the side's vertex.
  void fill_velocity(std::vector<double>& u, std::vector<double>& v, int side, int k, int pos) const;

 private:
  // Padded index along the side's normal of ghost layer k, and of the centre it copies.
  int ghost_index(int side, int k) const;
  int source_index(int side, int k) const;
  std::size_t at(int side, int normal, int pos) const;

  Grid grid_;
  std::shared_ptr<const Physics> physics_;
  Boundaries sides_;
  int nc_;
  std::vector<std::vector<double>> inflow_U_;  // conserved inflow state per side
};

}  // namespace crater::cese
