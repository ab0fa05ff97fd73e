#pragma once
// Metrics and derived fields of a hydro checkpoint: conserved totals, extreme states, the
// primitive fields at the nodes (for ParaView) and a profile along the first axis.
#include <string>
#include <vector>

#include "core/json.hpp"
#include "core/run_state.hpp"
#include "postprocess/named_values.hpp"

namespace crater {

// rho, u, v, p (the physics' primitive names) at every interior node.
std::vector<NamedValues> hydro_primitives(const RunState& s);

// mass, energy, momentum totals and extreme states; with the first checkpoint for the
// relative changes.
Json hydro_metrics(const RunState& s, const RunState& first);

// The primitive state along the row of nodes at mid-height: "x,rho,u,v,p" (m, SI).
void write_profile_csv(const std::string& path, const RunState& s);

}  // namespace crater
