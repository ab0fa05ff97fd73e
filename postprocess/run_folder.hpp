#pragma once
// A run folder: its checkpoints in order and its solver log.
#include <string>
#include <vector>

namespace crater {

struct RunFolder {
  std::string dir;
  std::vector<std::string> checkpoints;  // NNNN.h5, ascending
  long long steps = 0;                   // from solve_log.jsonl
  double wall_s = 0;
  double interface_tracking_s = 0, crack_s = 0;  // the solver's stage groups (Stepper::cost_groups)
};

// Lists a folder's checkpoints; throws InputError if it has none.
RunFolder scan_run_folder(const std::string& dir);

}  // namespace crater
