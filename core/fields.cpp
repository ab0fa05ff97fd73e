#include "core/fields.hpp"

#include "core/errors.hpp"

namespace crater {

void FieldRegistry::add(const std::string& path, Location loc, std::vector<double>& data,
                        const Grid& g) {
  if (find(path)) throw RunError("field registry: '" + path + "' registered twice");
  data.resize(loc == Location::cell ? g.cell_count() : g.node_count(), 0.0);
  entries_.push_back({path, loc, &data});
}

void FieldRegistry::add_series(const std::string& path, const std::vector<std::string>& columns,
                               std::vector<double>& rows) {
  for (const auto& e : series_)
    if (e.path == path) throw RunError("field registry: series '" + path + "' registered twice");
  if (columns.empty()) throw RunError("field registry: series '" + path + "' has no columns");
  series_.push_back({path, &columns, &rows});
}

const FieldEntry* FieldRegistry::find(const std::string& path) const {
  for (const auto& e : entries_)
    if (e.path == path) return &e;
  return nullptr;
}

}  // namespace crater
