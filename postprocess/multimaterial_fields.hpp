#pragma once
// ParaView fields of a multimaterial checkpoint. Every interior node belongs to at most one
// material, the one whose level set is most inside there (none: void). Per material
// <m>, the arrays <m>.<quantity>_<unit> hold its physical state where it owns the node and
// NaN elsewhere: density, velocity (a vector), pressure, the stress deviator's components,
// the full stress tensor and the von Mises stress of solids, and the plastic strain,
// temperature, porosity and damage where its model carries them. "material" is the owner's
// index (-1: void); the FieldData material_index.<m> names each index. Each material's raw
// arrays also hold ghost and dormant values outside its region; these fields show only
// what is real. README.md lists the arrays.
#include "core/run_state.hpp"
#include "postprocess/vtk_export.hpp"

namespace crater {

VtiExtras multimaterial_fields(RunState& s);

}  // namespace crater
