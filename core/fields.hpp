#pragma once
// The field registry: one list of every grid array a scene carries, with its checkpoint
// path and location. The checkpoint writer and reader both walk it, so a new field is
// added in one place and a missing one is caught on restart.
#include <cstddef>
#include <string>
#include <vector>

#include "core/grid.hpp"

namespace crater {

enum class Location { cell, node };

inline const char* to_string(Location l) { return l == Location::cell ? "cell" : "node"; }

struct FieldEntry {
  std::string path;            // e.g. "levelset/disk", "materials/al/rho"
  Location location;
  std::vector<double>* data;   // owned by the solver state
};

// A time series: rows of named columns (the multimaterial budget log), stored row-major.
// Its length is its own, not the grid's; the checkpoint keeps it as /series/<path>.
struct SeriesEntry {
  std::string path;                    // e.g. "multimaterial/budget"
  const std::vector<std::string>* columns;
  std::vector<double>* rows;           // rows.size() is a multiple of columns->size()
};

class FieldRegistry {
 public:
  // Registers an array and sizes it for the grid (ghosts included).
  void add(const std::string& path, Location loc, std::vector<double>& data, const Grid& g);
  // Registers a time series with its column names.
  void add_series(const std::string& path, const std::vector<std::string>& columns, std::vector<double>& rows);
  const std::vector<FieldEntry>& entries() const { return entries_; }
  const std::vector<SeriesEntry>& series() const { return series_; }
  const FieldEntry* find(const std::string& path) const;

 private:
  std::vector<FieldEntry> entries_;
  std::vector<SeriesEntry> series_;
};

}  // namespace crater
