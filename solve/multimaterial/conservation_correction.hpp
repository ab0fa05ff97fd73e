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
// With correction = "budget_momentum", axial momentum likewise: the expected change is the interface tractions' axial force
// (InterfaceCoupling::interface_force_y, the same states and weights as the power) less
// what left through the open sides and what the walls took; the defect is put back as a
// uniform axial velocity change of the band (after the mass, before the energy, which then
// sees the kinetic energy it brought), at most kMaxVelocityStep of the band's signal speed
// scale per step. Without it the 6 km/s glass sphere on aluminium (make spall, 0.2 mm)
// ended with +78 % of the initial momentum (with it: 1e-12 % all along, the crater 5.43 mm
// deep at 0.333 mm instead of 5.04). It is an option: in the energy probe's sliding contact it
// gives the rod back the axial momentum the ghost fluid's numerical drag hands to the tube,
// and the kinetic energy that comes with it must leave the rod's internal energy, which the
// floor (kKeepInternal) holds back: 1.5 % of the energy along the way at 20 x 52 against 0.3 %
// without. On the Taylor rod (case A, 40 x 104, 80 us) it closes the axial momentum (-2.49 %
// to 7e-13 %) and the rod ends longer, 17.714 mm against 17.508 mm with "budget" (the
// experiment: 16.2 mm): without it the rod hands the wall 2.5 % more impulse than it had
// (rod + wall -2.025 against -1.976 kg m/s at 80 us, the excess growing from 8 us on as the
// rod deforms), a spurious push that shortened it. The radial momentum is not conserved in r-z (the
// hoop stress) and is left alone.
// Where the defect goes ([interfaces] correction_band): "all" spreads it over every vertex
// the budget counts within two cells inside the front, ghosts and the body's faces on open
// sides included: the spall scene (a plate filling the grid's radius to its open side) then
// drew 169 J (21 % of the impact's 793 J) in through the open sides and let 1.97 g of plate
// out at 0.2 mm, 380 J and 4.5 g at 0.05 mm, the budget closing only because it counted both.
// "inside" (default) takes only the region's own vertices (the next fill overwrites what a
// ghost were given) and none within two cells of an open side unless it has no others (a
// body leaving through one): 4-6 J and 0.37-0.87 g through
// the sides at 0.5-0.1 mm, the energy within 0.07 % along the way at 0.05 mm. Putting the
// defect first where the step changed the material (each vertex's share by its change, at
// most 0.5 % of its state a step) closed the energy along the way ten times better at 0.333-
// 0.1 mm but pushed the 0.05 mm level's thin lip sheet into inadmissible states (a million
// positivity fallbacks, +28 % of the energy from nowhere at 12.5 us): not kept.
#include <array>
#include <vector>

#include "core/grid.hpp"
#include "solve/multimaterial/budgets.hpp"
#include "solve/multimaterial/material.hpp"

namespace crater::multimaterial {

class ConservationCorrection {
 public:
  // momentum: correct the axial momentum too ([interfaces] correction = "budget_momentum").
  // inside ([interfaces] correction_band = "inside"): only the region's own vertices, none
  // within two cells of an open side (open_sides, in the order x_low, x_high, y_low,
  // y_high); otherwise every vertex within the band.
  ConservationCorrection(const Grid& g, bool momentum, bool inside = false, std::array<bool, 4> open_sides = {})
      : grid_(g), momentum_(momentum), inside_(inside), open_(open_sides) {}
  // At the start of the step (before the coupling): each material's content.
  void start(const std::vector<Material>& mats);
  // After the fronts moved and their level sets were formed: the expected content from the
  // start content, the interface power over dt and the step's outflow per material
  // (mass, energy), and the correction applied.
  // What a step's content may change by, per material: the interface power and axial
  // force, and what left (mass, energy) or left and went into the walls (axial momentum).
  struct StepFlows {
    std::vector<double> power, force_y, mass_out, energy_out, momentum_y_out;
  };
  void apply(std::vector<Material>& mats, const StepFlows& f, double dt);
  // Mass and energy not yet put back (the limit), summed over materials.
  double held_mass() const;
  double held_energy() const;

 private:
  Grid grid_;
  bool momentum_ = false;
  bool inside_ = false;
  std::array<bool, 4> open_{};
  std::vector<MaterialBudget> start_;
  std::vector<double> held_mass_, held_energy_, held_momentum_y_;
};

}  // namespace crater::multimaterial
