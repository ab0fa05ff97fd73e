#pragma once
// The conservation error of a multimaterial run, from its budget log: what the materials
// held at the start against what they hold now plus what left through the open sides and
// what the walls took, start = now + outflow + wall + error, in per cent of a scale:
//   mass_pct, energy_pct: of the initial mass and |total energy|;
//   momentum_z_pct (the second axis; planar runs add momentum_x_pct, the first): of the
//     largest |momentum| the materials hold during the run (a run may start at rest, and
//     an impact hands its momentum to the walls; planar: of the momentum vector). The r
//     momentum of an r-z run has the hoop source and is no conserved figure.
// The energy and momentum only for the total: the materials exchange both at contacts.
#include <vector>

#include "core/json.hpp"
#include "postprocess/metrics/budget_series.hpp"

namespace crater {

struct ConservationFigure {
  const char* key;  // mass_pct, ...
  BudgetSeries::Quantity q;
};

// The figures that apply to the run's geometry.
const std::vector<ConservationFigure>& conservation_figures(const BudgetSeries& b);
// The error of material m (b.total(): the sum) at a row, in per cent (nan: no scale).
double conservation_error_pct(const BudgetSeries& b, std::size_t row, std::size_t m, const ConservationFigure& f);
// metrics.conservation: the figures at the end of the run, the largest |error| over it
// (<key>_max_abs), and per material the mass error (materials.<name>.mass_pct).
Json conservation_json(const BudgetSeries& b);

}  // namespace crater
