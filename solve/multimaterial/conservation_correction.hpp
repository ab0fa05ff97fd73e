#pragma once
// Stage "conservation correction" ([interfaces] correction = "budget"): a conservative
// correction of the ghost-fluid step. The ghost fluid is not conservative: what a material's
// march pushes into its ghost band and what its moving front then sweeps in do not match
// (at 6 km/s, Al on Al, 0.2 mm: the march gains 123 J/rad and the front motion loses 150 over
// 2 us, -16 % of the energy). Each material's content may change over a step only by what
// the interface tractions did on it (InterfaceCoupling::interface_power, from the Riemann
// states) and what left through the open sides; the step's defect in mass and energy is put
// back into the material's vertices within two cells inside its front: the mass by scaling
// the whole state there (velocity and specific energies kept), the energy as a uniform
// change of specific internal energy, limited so that no vertex loses more than half its
// internal energy or becomes inadmissible. What the limit holds back is carried to the next
// step and reported (held_back), so the budget residual stays the error quoted.
// Momentum is left alone: walls take impulse, and the wall columns of the budget are
// needed to know the expected momentum.
#include <vector>

#include "core/grid.hpp"
#include "solve/multimaterial/budgets.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

class ConservationCorrection {
 public:
  explicit ConservationCorrection(const Grid& g) : grid_(g) {}
  // At the start of the step (before the coupling): each material's content.
  void start(const std::vector<Material>& mats);
  // After the fronts moved and their level sets were formed: the expected content from the
  // start content, the interface power over dt and the step's outflow per material
  // (mass, energy), and the correction applied.
  void apply(std::vector<Material>& mats, const std::vector<double>& power, double dt,
             const std::vector<double>& outflow_mass, const std::vector<double>& outflow_energy);
  // Mass and energy not yet put back (the limit), summed over materials.
  double held_mass() const;
  double held_energy() const;

 private:
  Grid grid_;
  std::vector<MaterialBudget> start_;
  std::vector<double> held_mass_, held_energy_;
};

}  // namespace crater::multimaterial
