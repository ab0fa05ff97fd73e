#pragma once
// ParaView files: .vti (grid fields, interior cells and nodes), _fronts.vtu (marker fronts
// as line cells with per-marker attributes; an unstructured grid, so that meshio reads it
// too), _cracks.vtp (crack loops as closed polylines with their figures per crack), .pvd
// (time index). r on x, z on y.
// VTK XML with inline base64 binary data; every file is written atomically, so a .pvd is
// valid after every write.
#include <string>
#include <vector>

#include "core/run_state.hpp"
#include "postprocess/metrics/cracks.hpp"
#include "postprocess/named_values.hpp"

namespace crater {

// What the post-processor adds to a .vti beyond the checkpoint's own fields.
struct VtiExtras {
  std::vector<NamedValues> point;  // node fields (primitive and derived variables)
  std::vector<NamedValues> field;  // whole-file values (FieldData), one tuple each
};
// The checkpoint's grid fields go in as stored (level sets, the kinematic velocity), except
// the CE/SE unknowns of the materials (materials/<m>/<U>, <U>_x, <U>_y: conserved
// variables and their derivatives, ghost and dormant states included), which only
// raw_unknowns writes: the physical fields in extras are what a reader wants.
void write_vti(const std::string& path, const RunState& s, const VtiExtras& extras, bool raw_unknowns);
// The marker fronts as line cells (.vtu), one per link, with the front index per cell and
// per marker and the per-marker attributes every front carries.
void write_fronts_vtu(const std::string& path, const RunState& s);

// The cracks (postprocess/metrics/cracks.hpp) as closed polylines (.vtp), the markers as
// stored (those beyond a mirror side included), one cell per crack with its figures:
// crack_id, nucleation_time (s, NaN: unknown), length (m), opening (m), area (m^2),
// markers. No cracks: an empty file with the same arrays.
void write_cracks_vtp(const std::string& path, const RunState& s, const std::vector<CrackFigures>& cracks);

struct PvdEntry {
  double time;
  int part;
  std::string file;  // relative to the .pvd
};
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

std::string base64(const unsigned char* data, std::size_t n);

}  // namespace crater
