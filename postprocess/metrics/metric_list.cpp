#include "postprocess/metrics/metric_list.hpp"

#include <limits>

namespace crater {

bool MetricList::has(const std::string& key) const {
  for (const auto& it : items_)
    if (it.key == key) return true;
  return false;
}

double MetricList::get(const std::string& key) const {
  for (const auto& it : items_)
    if (it.key == key) return it.value;
  return std::numeric_limits<double>::quiet_NaN();
}

void MetricList::into(Json& j) const {
  for (const auto& it : items_) j[it.key] = it.json;
}

}  // namespace crater
