#pragma once
// A level's named figures in the order they were computed, readable back (for the
// convergence table and the comparison with a reference) and written into summary.json.
#include <limits>
#include <string>
#include <vector>

#include "core/json.hpp"

namespace crater {

class MetricList {
 public:
  void add(const std::string& key, double v) { items_.push_back({key, v, Json(v)}); }
  void add_count(const std::string& key, long long n) { items_.push_back({key, double(n), Json(n)}); }
  void add_flag(const std::string& key, bool b) { items_.push_back({key, b ? 1.0 : 0.0, Json(b)}); }
  // A word (its value reads back as NaN: no figure to converge or compare).
  void add_word(const std::string& key, const std::string& w) { items_.push_back({key, kNaN, Json(w)}); }
  bool has(const std::string& key) const;
  double get(const std::string& key) const;  // NaN if absent
  // Writes every figure into the object j, in order.
  void into(Json& j) const;

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  struct Item {
    std::string key;
    double value;
    Json json;
  };
  std::vector<Item> items_;
};

}  // namespace crater
