#pragma once
// Plugging (crater-post --metrics plugging): a projectile body "projectile" (a cylinder of
// radius a, the only body of its material) strikes a plate body "target" (a box of
// thickness T), r-z. Per level:
//   * the projectile's velocity along its initial direction at every step: the momentum /
//     mass of its material's budget (the centre-of-mass velocity of what is in the grid);
//   * the plate's pieces in every checkpoint (metrics/fragments.hpp). The plug is the
//     heaviest piece other than the plate's main part (its heaviest piece) whose centre of
//     mass lies within the projectile's radius (the mass-weighted mean radius of a disc of
//     radius a is 2a/3) and that holds at least a tenth of the nominal plug, rho pi a^2 T;
//     the other pieces are debris. The plate is perforated once a plug has separated: the
//     first checkpoint with one bounds the separation time from above (to the output
//     interval);
//   * the projectile's end velocity: its velocity at the end of the measured time, which is
//     the run's end or the step before the projectile first loses 1e-4 of its mass through
//     an open side (what is left in the grid is then no longer the whole projectile), with
//     its drift over the 20 us before;
//   * the residual velocity of a perforation: the velocity at the end of the 20 us window
//     after the plug's separation (its first checkpoint) over which the velocity varies
//     least (residual_range_m_s: its largest less its smallest value), the plateau of the
//     free projectile before what is left of the plug and the band's shards reach the open
//     side; settled when that range is at most 1 % of the impact speed. Without a plug the
//     residual velocity is 0 and the outcome says what the projectile did: "arrested" (its
//     end velocity within 1 % of the impact speed of zero), "rebound" (moving back), or
//     "penetrating" (still moving in: the run was too short to tell), settled or not by the
//     end drift;
//   * the plug's mass and velocity in the last checkpoint of the measured time that holds
//     it whole (its lowest cell at least two cells above the grid's lower side).
// Files: projectile_<nx>x<ny>.csv (t, velocity, mass of the projectile in the grid, every
// step up to the measured end, thinned to at most 4000 rows); fronts_<nx>x<ny>.csv (every
// front's markers, time_us,front,body,crack,index,r_mm,z_mm, at six checkpoints spread
// evenly over the measured time and at the plug's separation: what the pipeline draws).
#include <string>

#include "postprocess/metrics/budget_series.hpp"
#include "postprocess/metrics/metric_list.hpp"
#include "postprocess/run_folder.hpp"

namespace crater {

MetricList plugging_metrics(const RunFolder& run, const BudgetSeries& b, const std::string& out_dir);

}  // namespace crater
