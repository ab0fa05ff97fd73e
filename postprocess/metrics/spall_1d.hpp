#pragma once
// Plate-impact spall (crater-post --metrics spall-1d): a flyer body "flyer" strikes a
// target body "target" of the same material at rest, 1D strain along z in an r-z strip,
// void around both; the target's voids grow where the releases from the two free faces
// meet (void growth, solve/materials/damage/void_growth.hpp). Per level (times from the
// impact; depths from the target's rear face):
//   * the porosity xi along the axis in every checkpoint: its peak, the first checkpoint
//     where it reaches the critical porosity (the first failure) and where: the spall plane,
//     where xi peaks in the last checkpoint before (to a fraction of a cell, the vertex of
//     a parabola through log xi), and the middle of the nodes at xi_c at the failure; depths
//     are Lagrangian (mass) depths from the rear face, int rho/rho0 dz (the current
//     distance beside); where the growth starts (xi first above 10 xi0);
//   * the rear free-surface velocity (d/dt of the rear front): peak, the first minimum
//     after it (the pull-back minimum: the velocity has fallen by 5 % of the peak, and
//     falls no further), the pull-back dU = peak - minimum, whether the velocity rises
//     again after it by 2 % of the peak (the spall signal), and the acoustic spall strength
//     sigma_sp = rho0 c0 dU / 2 (c0 the bulk sound speed of the target's EOS);
//   * the largest tension in the target, sigma_zz and the mean stress -p (the porous
//     material's acting stress), where and when.
// A target without void growth (the damage-free run) gets the same figures without xi.
// Reference (summary "reference"): the thicknesses and speed, the exact two-wave states of
// the symmetric impact, the acoustic spall plane (depth = flyer thickness) and the plane
// where the heads of the two releases cross, from the exact wave speeds.
// Files: free_surface_<nx>x<ny>.csv and porosity_<nx>x<ny>.csv per level.
#include <string>

#include "core/json.hpp"
#include "core/scene.hpp"
#include "postprocess/metrics/metric_list.hpp"
#include "postprocess/run_folder.hpp"

namespace crater {

MetricList spall_1d_metrics(const RunFolder& run, const std::string& out_dir);
Json spall_1d_reference(const Scene& scene);

}  // namespace crater
