#pragma once
// The materials' budgets of a multimaterial run as whole-body figures: mass, axial
// momentum, total and kinetic energy of every material (and their total) at the end of a
// run, at its start and their relative changes (summary.json), and their history
// (budget.csv). In r-z the solver logs integrals per radian (r dr dz); these are times 2 pi.
#include <string>

#include "core/json.hpp"
#include "postprocess/metrics/budget_series.hpp"

namespace crater {

// The factor from a logged integral to the whole body: 2 pi in r-z, 1 in planar runs
// (figures per metre of depth).
double whole_body_factor(const BudgetSeries& b);

// metrics.materials: per material {mass_kg, momentum_z_kg_m_s, energy_j, kinetic_j,
// initial {...}, change_rel {...}}.
Json materials_budget_json(const BudgetSeries& b);
// Each with residual_rel: (content + outflow + wall - initial) / |initial| of the mass (and, for
// the total, the energy): the conservation error a report quotes.
// The same for the sum over the materials.
Json materials_total_json(const BudgetSeries& b);
// metrics.boundary_outflow: per material and "total" the same figures for what has left
// through the open sides since t = 0.
Json boundary_outflow_json(const BudgetSeries& b);
// metrics.boundary_walls: the same for what the walls took (the momentum: the impulse of
// the traction on them; the energy: minus their work, zero for fixed walls).
Json boundary_walls_json(const BudgetSeries& b);
// What the figures integrate over (the geometry and the factor).
std::string materials_budget_geometry(const BudgetSeries& b);

// budget.csv: time_s, cycle, then per material and the total the five quantities as
// whole-body figures, then the same with outflow_ (what has left through open sides) and
// wall_ (what the walls took), then error_<figure> per row (conservation.hpp, the total).
void write_budget_csv(const std::string& path, const BudgetSeries& b);

}  // namespace crater
