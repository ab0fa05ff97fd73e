#pragma once
// A case's reference (crater-post --reference FILE.toml): what a run is compared with,
// e.g. measured figures of an experiment. Every top-level key of the file is copied into
// summary.json; every number in its [reference.experiment] table that names a level figure
// adds <figure>_error_pct = 100 (level - reference) / reference to each level (nan: a
// figure not known, written as null).
#include <string>
#include <utility>
#include <vector>

#include "core/json.hpp"

namespace crater {

struct CaseReference {
  std::vector<std::pair<std::string, Json>> top_level;     // summary keys, file order
  std::vector<std::pair<std::string, double>> experiment;  // the numbers of reference.experiment
};

CaseReference read_case_reference(const std::string& path);

}  // namespace crater
