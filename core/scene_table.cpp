#include "core/scene_table.hpp"

#include <cmath>
#include <stdexcept>
#include <toml++/toml.h>

#include "core/errors.hpp"
#include "core/suggest.hpp"

namespace crater {

SceneTable::SceneTable(const toml::table* table, std::string file, std::string section, bool with_lines)
    : table_(table), file_(std::move(file)), section_(std::move(section)),
      asked_(std::make_shared<std::set<std::string>>()), with_lines_(with_lines) {}

bool SceneTable::has(const std::string& key) const {
  return table_ && table_->contains(key);
}

void SceneTable::allow(const std::string& key) { mark(key); }
void SceneTable::mark(const std::string& key) { asked_->insert(key); }

const toml::node* SceneTable::node(const std::string& key) const {
  return table_ ? table_->get(key) : nullptr;
}

void SceneTable::fail_at(const toml::node* n, const std::string& key,
                         const std::string& reason) const {
  std::string name = section_.empty() ? key : (key.empty() ? section_ : section_ + "." + key);
  // A value from a command-line override ("--set KEY" is its source) is named by it.
  if (n && n->source().path && n->source().path->rfind("--set ", 0) == 0) {
    const std::string& origin = *n->source().path;
    throw InputError(origin == "--set " + name ? origin + ": " + reason : origin + ": " + name + ": " + reason);
  }
  std::string where = file_;
  // A missing key has no line of its own: give its table's line, except for the root.
  const toml::source_region* src = n ? &n->source() : (table_ && !section_.empty() ? &table_->source() : nullptr);
  if (with_lines_ && src && src->begin.line > 0) where += ":" + std::to_string(src->begin.line);
  throw InputError(where + ": " + name + ": " + reason);
}

void SceneTable::missing(const std::string& key, const std::string& reason) const {
  // A required key that is absent is often a misspelled one that is present.
  std::vector<std::string> present;
  for (const auto& k : keys())
    if (!asked_->count(k)) present.push_back(k);
  std::string near = closest_match(key, present);
  if (!near.empty()) fail_at(node(near), near, "unknown key (did you mean '" + key + "'?)");
  fail_at(nullptr, key, reason);
}

void SceneTable::fail(const std::string& key, const std::string& reason) const {
  fail_at(node(key), key, reason);
}

static std::string type_name(const toml::node* n) {
  if (n->is_string()) return "a string";
  if (n->is_integer()) return "an integer";
  if (n->is_floating_point()) return "a number";
  if (n->is_boolean()) return "a boolean";
  if (n->is_array()) return "an array";
  if (n->is_table()) return "a table";
  return "a date/time";
}

double SceneTable::quantity_of(const toml::node* n, const std::string& key,
                               const Dimension& d) const {
  double v = 0.0;
  if (n->is_integer()) {
    v = double(n->as_integer()->get());
  } else if (n->is_floating_point()) {
    v = n->as_floating_point()->get();
  } else if (n->is_string()) {
    try {
      v = parse_quantity(n->as_string()->get(), d);
    } catch (const std::exception& e) {
      fail_at(n, key, e.what());
    }
  } else {
    fail_at(n, key, "expected a quantity in " + d.si_name() + " (a number or a string such as \"3.2 mm\"), got " + type_name(n));
  }
  if (!std::isfinite(v)) fail_at(n, key, "value is not finite");
  return v;
}

double SceneTable::quantity(const std::string& key, const Dimension& d) {
  mark(key);
  const toml::node* n = node(key);
  if (!n) missing(key, "missing required key (a quantity in " + d.si_name() + ")");
  return quantity_of(n, key, d);
}

double SceneTable::quantity_or(const std::string& key, const Dimension& d, double fallback) {
  mark(key);
  return has(key) ? quantity(key, d) : fallback;
}

double SceneTable::positive(const std::string& key, const Dimension& d) {
  double v = quantity(key, d);
  if (!(v > 0.0)) fail(key, "must be positive, got " + std::to_string(v));
  return v;
}

double SceneTable::positive_or(const std::string& key, const Dimension& d, double fallback) {
  mark(key);
  return has(key) ? positive(key, d) : fallback;
}

std::string SceneTable::string(const std::string& key) {
  mark(key);
  const toml::node* n = node(key);
  if (!n) missing(key, "missing required key (a string)");
  if (!n->is_string()) fail_at(n, key, "expected a string, got " + type_name(n));
  return n->as_string()->get();
}

std::string SceneTable::string_or(const std::string& key, const std::string& fallback) {
  mark(key);
  return has(key) ? string(key) : fallback;
}

std::string SceneTable::choice(const std::string& key, const std::vector<std::string>& options) {
  std::string v = string(key);
  for (const auto& o : options)
    if (o == v) return v;
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "" : ", ") + o;
  fail(key, "unknown value '" + v + "'" + did_you_mean(v, options) + "; one of: " + list);
}

std::string SceneTable::choice_or(const std::string& key, const std::vector<std::string>& options,
                                  const std::string& fallback) {
  mark(key);
  return has(key) ? choice(key, options) : fallback;
}

long long SceneTable::integer(const std::string& key) {
  mark(key);
  const toml::node* n = node(key);
  if (!n) missing(key, "missing required key (an integer)");
  if (!n->is_integer()) fail_at(n, key, "expected an integer, got " + type_name(n));
  return n->as_integer()->get();
}

long long SceneTable::integer_or(const std::string& key, long long fallback) {
  mark(key);
  return has(key) ? integer(key) : fallback;
}

bool SceneTable::boolean_or(const std::string& key, bool fallback) {
  mark(key);
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail_at(n, key, "expected true or false, got " + type_name(n));
  return n->as_boolean()->get();
}

std::array<double, 2> SceneTable::pair(const std::string& key, const Dimension& d) {
  mark(key);
  const toml::node* n = node(key);
  if (!n) missing(key, "missing required key (a pair [a, b] in " + d.si_name() + ")");
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2)
    fail_at(n, key, "expected a pair [a, b] in " + d.si_name() + ", got " +
                        (a ? "an array of " + std::to_string(a->size()) : type_name(n)));
  return {quantity_of(a->get(0), key + "[0]", d), quantity_of(a->get(1), key + "[1]", d)};
}

std::array<double, 2> SceneTable::pair_or(const std::string& key, const Dimension& d,
                                          std::array<double, 2> fallback) {
  mark(key);
  return has(key) ? pair(key, d) : fallback;
}

std::array<long long, 2> SceneTable::integer_pair(const std::string& key) {
  mark(key);
  const toml::node* n = node(key);
  if (!n) missing(key, "missing required key (a pair of integers [nx, ny])");
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !a->get(0)->is_integer() || !a->get(1)->is_integer())
    fail_at(n, key, "expected a pair of integers [nx, ny]");
  return {a->get(0)->as_integer()->get(), a->get(1)->as_integer()->get()};
}

std::vector<std::array<double, 2>> SceneTable::points(const std::string& key, const Dimension& d) {
  mark(key);
  const toml::node* n = node(key);
  if (!n) missing(key, "missing required key (a list of points [[x, y], ...])");
  const toml::array* a = n->as_array();
  if (!a) fail_at(n, key, "expected a list of points [[x, y], ...], got " + type_name(n));
  std::vector<std::array<double, 2>> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const toml::array* p = a->get(k)->as_array();
    std::string name = key + "[" + std::to_string(k) + "]";
    if (!p || p->size() != 2) fail_at(a->get(k), name, "expected a point [x, y]");
    out.push_back({quantity_of(p->get(0), name, d), quantity_of(p->get(1), name, d)});
  }
  return out;
}

void SceneTable::require_table(const std::string& key, const std::string& why) {
  mark(key);
  if (has(key)) return;
  missing(key, why.empty() ? "missing required section [" + key + "]" : why);
}

bool SceneTable::has_table(const std::string& key) const {
  const toml::node* n = node(key);
  return n && n->is_table();
}

SceneTable SceneTable::table(const std::string& key) {
  mark(key);
  const toml::node* n = node(key);
  std::string sub = section_.empty() ? key : section_ + "." + key;
  if (!n) return SceneTable(nullptr, file_, sub, with_lines_);
  if (!n->is_table()) fail_at(n, key, "expected a table [" + sub + "], got " + type_name(n));
  return SceneTable(n->as_table(), file_, sub, with_lines_);
}

std::vector<SceneTable> SceneTable::tables(const std::string& key) {
  mark(key);
  std::vector<SceneTable> out;
  const toml::node* n = node(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    fail_at(n, key, "expected an array of tables [[" + key + "]], got " + type_name(n));
  for (std::size_t k = 0; k < a->size(); ++k)
    out.emplace_back(a->get(k)->as_table(), file_,
                     (section_.empty() ? key : section_ + "." + key) + "[" + std::to_string(k) + "]", with_lines_);
  return out;
}

std::vector<std::string> SceneTable::keys() const {
  std::vector<std::string> out;
  if (table_)
    for (const auto& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

void SceneTable::finish() const {
  if (!table_) return;
  std::vector<std::string> known(asked_->begin(), asked_->end());
  for (const auto& [k, v] : *table_) {
    std::string key(k.str());
    if (!asked_->count(key))
      fail_at(&v, key, "unknown key" + did_you_mean(key, known));
  }
}

}  // namespace crater
