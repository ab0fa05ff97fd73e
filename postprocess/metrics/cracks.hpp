#pragma once
// The cracks of a checkpoint (core/front.hpp: closed counter-clockwise marker loops flagged
// crack, named <body>.crack<NNNN>, whose inside is void cut out of their body) and their
// figures: length (half the loop's perimeter: a thin crack's two faces), area (shoelace),
// mean opening (area / length), nucleation time (the earliest of its markers'
// nucleation_time attribute) and self-crossings (a loop folded over itself: its faces
// passed through each other or its loops tangled; its area is then not the void's).
// The figures are of the part of the loop inside the grid: a crack's markers may lie
// beyond a mirror side (the axis, a wall), where they trace its mirror image, so the loop
// is clipped to the grid's box and the clipped loop's edges along a side (where the crack
// meets it, no face of the crack) are left out of the length.
#include <string>
#include <vector>

#include "core/front.hpp"
#include "core/grid.hpp"
#include "core/json.hpp"
#include "core/run_state.hpp"

namespace crater {

struct CrackFigures {
  std::size_t front = 0;  // index in RunState::fronts
  std::string name, body;
  int id = -1;            // NNNN of <body>.crack<NNNN>; -1 for a name without it
  std::size_t markers = 0;
  double length_m = 0, area_m2 = 0, opening_m = 0;
  double nucleation_time_s = 0;  // NaN where the markers carry no nucleation_time
  long self_crossings = 0;       // core/levelset.hpp: 0 unless the loop is folded over itself
};

// The number after the last ".crack" of a front's name; -1 if none follows it.
int crack_number(const std::string& name);
CrackFigures crack_figures(const Front& f, const Grid& g);
// Every crack front of s, in checkpoint order.
std::vector<CrackFigures> cracks_of(const RunState& s);
// metrics.cracks: time_s, count, total_length_mm, self_crossings (the sum), list [{name,
// body, id, markers, length_mm, opening_mm, area_mm2, nucleation_time_us, self_crossings}].
Json cracks_json(const RunState& s);

}  // namespace crater
