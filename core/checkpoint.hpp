#pragma once
// The HDF5 checkpoint (DESIGN.md section 1): versioned, self-describing, written by the
// field registry. Root attributes: format, schema_version, cycle, time, dt, output
// counters, the scene text and the producing version. /grid holds the geometry as
// attributes, /fields/<path> every registered array, /series/<path> every registered time
// series (rows x columns, growable along the rows, its column names in the attribute
// "columns", comma-separated), /fronts/<name> the marker fronts.
// Datasets are chunked with the Fletcher32 filter (object headers carry checksums too);
// the file is written under a temporary name in the same folder, flushed, fsynced and
// renamed, so a crash never leaves a half-written checkpoint under the real name.
#include <string>
#include <vector>

#include "core/fields.hpp"
#include "core/front.hpp"
#include "core/grid.hpp"

namespace crater {

inline constexpr const char* kCheckpointFormat = "crater-checkpoint";
// 2: the budget log became the time series /series/multimaterial/budget (1 kept it in
// node-sized arrays /fields/multimaterial/budget_log_<k>).
inline constexpr int kCheckpointSchema = 2;

struct CheckpointHeader {
  long long cycle = 0;
  double time = 0.0;
  double dt = 0.0;               // the last step taken (0 before the first)
  long long output_index = 0;    // index of this checkpoint in the run (0000.h5 = 0)
  double next_output_time = 0.0; // when the time-based schedule fires next
  std::string scene_text;        // the scene, verbatim
  std::string scene_path;        // where the scene was read from (for messages)
  std::string producer;          // "crater-pre 0.1.0", ...
};

// Writes atomically. Throws RunError if the file cannot be written.
void write_checkpoint(const std::string& path, const CheckpointHeader& header, const Grid& grid,
                      const FieldRegistry& fields, const std::vector<Front>& fronts);

// Reads the header and grid only (to rebuild the scene and the registry).
CheckpointHeader read_checkpoint_header(const std::string& path, Grid* grid = nullptr);

// Reads every field of the registry (refusing a missing or mis-sized one) and all fronts.
// Throws InputError naming the file, the dataset and the reason.
void read_checkpoint_data(const std::string& path, const FieldRegistry& fields,
                          std::vector<Front>& fronts);

// One time series of a checkpoint (/series/<series>): its column names and its rows
// (row-major), without reading the grid fields. Throws InputError naming the file and the
// dataset.
void read_checkpoint_series(const std::string& path, const std::string& series, std::vector<std::string>& columns,
                            std::vector<double>& rows);

// The names (paths) of every field dataset in a checkpoint.
std::vector<std::string> checkpoint_field_paths(const std::string& path);

}  // namespace crater
