#pragma once
// A small ordered JSON value for reports (summary.json, budgets). Keys keep their
// insertion order so that reports read top-down as they were built.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace crater {

class Json {
 public:
  enum class Kind { null, boolean, number, integer, string, array, object };

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : kind_(Kind::boolean), b_(b) {}
  Json(double d) : kind_(Kind::number), d_(d) {}
  Json(int i) : kind_(Kind::integer), i_(i) {}
  Json(long i) : kind_(Kind::integer), i_(i) {}
  Json(long long i) : kind_(Kind::integer), i_(i) {}
  Json(unsigned long i) : kind_(Kind::integer), i_(static_cast<long long>(i)) {}
  Json(unsigned long long i) : kind_(Kind::integer), i_(static_cast<long long>(i)) {}
  Json(const char* s) : kind_(Kind::string), s_(s) {}
  Json(std::string s) : kind_(Kind::string), s_(std::move(s)) {}
  template <class T>
  Json(const std::vector<T>& v) : kind_(Kind::array) {
    for (const auto& x : v) a_.emplace_back(x);
  }

  static Json array() { Json j; j.kind_ = Kind::array; return j; }
  static Json object() { Json j; j.kind_ = Kind::object; return j; }

  // Object access: inserts the key (in order) if it is new.
  Json& operator[](const std::string& key);
  // Object lookup without inserting: the value, or nullptr where the key is absent.
  const Json* find(const std::string& key) const;
  // Array append.
  Json& push(Json v);

  Kind kind() const { return kind_; }
  // The value of a number (integer or floating); NaN for anything else.
  double number() const;
  std::string dump(int indent = 2) const;

 private:
  void dump_to(std::string& out, int indent, int depth) const;
  Kind kind_ = Kind::null;
  bool b_ = false;
  double d_ = 0.0;
  long long i_ = 0;
  std::string s_;
  std::vector<Json> a_;
  std::vector<std::pair<std::string, Json>> o_;
};

// Writes text to path atomically (temporary name in the same folder, then rename).
void write_text_atomic(const std::string& path, const std::string& text);

// The cost part of a level record (DESIGN.md section 5): cells, h, steps, wall_s and
// cell_updates_per_s, for a run of `steps` steps over nx x ny cells in `wall` seconds.
Json level_cost(int nx, int ny, double h, long steps, double wall);

}  // namespace crater
