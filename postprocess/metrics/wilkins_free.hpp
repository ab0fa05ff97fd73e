#pragma once
// Free-face Wilkins flyer plate (crater-post --metrics wilkins-free): a flyer body "flyer"
// strikes a target body "target" of the same material at rest, 1D strain along z in an
// r-z strip, void around both. Against the exact two-wave solution of the symmetric
// impact (a piston at half the impact speed; solve/exact/ep_piston.hpp), per level (times
// from the impact, lab frame, |v| along -z):
//   * the elastic and plastic fronts in the target (where |v| crosses the mean of the
//     plateaus either side) at the checkpoints nearest t1 = 0.6 us and t2 = 1.2 us, their
//     speeds, and at t2 the plateaus (mean over the middle half between the fronts);
//   * the release from the flyer's free face: its head located in space in every
//     checkpoint (|v| 1 % below the plateau behind the shock) and fitted as Lagrangian
//     depth = c (t - t_a), against the head's arrival from the exact states' wave speeds
//     (reference release_head); the velocity histories at the interface and at a
//     Lagrangian station 3 mm below it;
//   * the target's rear free-surface velocity (d/dt of its tracked position): HEL step,
//     peak, pull-back, release; the contact gap under compression.
// Files: free_surface_<nx>x<ny>.csv per level; profile.csv (t2), free_surface.csv and
// xt.csv (sigma_zz at every checkpoint) of the finest level.
#include <string>

#include "core/json.hpp"
#include "postprocess/metrics/metric_list.hpp"
#include "postprocess/run_folder.hpp"

namespace crater {

MetricList wilkins_free_metrics(const RunFolder& run, const std::string& out_dir);

}  // namespace crater
