#pragma once
// The fragments of a multimaterial checkpoint: the connected pieces of every body's
// region, the interior cells where the body's cell level set (the checkpoint's
// "levelset" field: its surfaces less its cracks) is negative, 4-connected (in r-z the
// cells on the axis connect to nothing across it). Each piece's mass, momentum and
// kinetic energy come from its material's CE/SE state at the vertices, weighted as the
// budgets weigh them (solve/multimaterial/budgets.hpp: the r-weighted moments of the
// vertices' solution elements, times 2 pi in r-z): a cell takes from each corner vertex
// the quarter of that vertex's solution element inside it, so that the cells of a region
// together weigh each vertex by its moment. The pieces differ from the budget's figures
// by the measure only: the budget weighs the vertices by a smoothed Heaviside of the
// vertex level set, the fragments count the cells whose centre is inside.
#include <string>
#include <vector>

#include "core/json.hpp"
#include "core/run_state.hpp"

namespace crater {

struct Fragment {
  std::string body;
  long long cells = 0;
  // Whole-body figures in r-z (2 pi included), per metre of depth in planar runs.
  double volume_m3 = 0, mass_kg = 0, momentum[2] = {0, 0}, kinetic_j = 0;
  double centre[2] = {0, 0};    // centre of mass (m): in r-z the mass-weighted mean radius
  double velocity[2] = {0, 0};  // momentum / mass (m/s): in r-z the mean radial velocity
  double lower = 0, upper = 0;  // extent along the second axis (z or y, m): the cells' faces
};

// The fragments of every body of a multimaterial checkpoint, sorted by body name, then
// by descending mass. Empty where the state has no multimaterial model.
std::vector<Fragment> fragments_of(const RunState& s);
// A body's mass and volume as the budget weighs them (the smoothed Heaviside of its vertex
// level set; its material's budget where the material has one body): what the fragments'
// sums differ from by the measure.
struct BodyBudget {
  std::string body;
  double mass_kg = 0, volume_m3 = 0;
};
std::vector<BodyBudget> body_budgets(const RunState& s);
// metrics.fragments: time_s, count, per_body {<body>: {count, mass_kg, volume_m3,
// budget_mass_kg, budget_volume_m3}},
// list [{body, cells, mass_kg, volume_m3, r_mm|x_mm, z_mm|y_mm, u_m_s, v_m_s,
// kinetic_energy_J, z_min_mm, z_max_mm (y_ in planar)}].
Json fragments_json(const RunState& s);

}  // namespace crater
