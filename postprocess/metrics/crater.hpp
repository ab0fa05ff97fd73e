#pragma once
// Crater and spall dimensions of a struck plate (crater-post --metrics spall), in mm, from
// the last checkpoint of a level: the target is the body named "target", a box whose
// original top face z_top (struck side) and rear face z_rear the scene gives.
//   struck_face_z_mm, rear_face_z_mm   z_top and z_rear as built
//   crater_depth_mm          z_top - the lowest point of the struck face's outline
//   crater_floor_axis_mm     z_top - the struck face on the axis (its axis end, when within
//                            10 cells of the axis: crater_floor_axis_end_r_mm says how far)
//   crater_radius_mm         where the struck face, walked out from the axis, first
//                            climbs back to z_top (interpolated); crater_diameter_mm twice it
//   lip_height_mm, lip_radius_mm   the struck face's highest point beyond the crater
//   rear_bulge_mm            z_rear - the lowest point of the rear face's outline
// and the spall, from the target's cracks where it has any, else from its failed material
// (porosity or damage at its critical value, vertices inside the body), below the struck
// face (above it they are the lip's: lip_failed_points counts them):
//   spall_radius_mm          largest radius of the cracks (failed vertices)
//   spall_layer_mm           on the axis: the lowest crack (failed) point above the rear face
//                            minus the rear face, the thickness of the spalled layer
//   ligament_mm              on the axis: the crater floor minus the highest crack (failed) point
//   spall_opening_mm         on the axis: the crack's height (the failed zone's thickness)
//   spall_found              1 where there is a crack or failed material, else 0
// The struck face is the target outline's part from its upper end on the axis to its point
// of largest radius (the rear face: from the lower end). A perforated plate (no target
// material anywhere on the axis: a plate dished below its rear face but closed on the axis
// is not) has no crater floor: crater_depth_mm, crater_floor_axis_mm, rear_bulge_mm, the
// ligament and the spalled layer are nan, and
//   perforated               1 for a perforated plate, else 0
//   hole_radius_mm           the hole's narrowest radius over the plate's original thickness
//                            (the outline's smallest radius at 65 heights from z_rear to z_top)
//   hole_radius_struck_face_mm, hole_radius_rear_face_mm   the same half a cell inside each face
// (a 3 mm plate under the spall scene's sphere: tests/multimaterial/spall_perforated.sh).
#include <string>

#include "core/run_state.hpp"
#include "postprocess/metrics/metric_list.hpp"

namespace crater {

// geometry_csv (unless empty): the target's outline, its cracks and its failed vertices at
// the last checkpoint, and the other bodies' fronts (mm): part,index,r_mm,z_mm with part
// "outline", "crack<k>", "failed" or "other:<body>".
MetricList crater_metrics(const RunState& final, const std::string& geometry_csv);

}  // namespace crater
