#include "solve/materials/params.hpp"

#include <stdexcept>

#include "core/errors.hpp"
#include "core/suggest.hpp"

namespace crater::materials {

void Params::fail(const std::string& key, const std::string& why) const {
  throw InputError(where_ + "." + key + ": " + why);
}

double Params::get(const std::string& key, const Dimension& d) {
  known_.insert(key);
  const toml::node* n = t_ ? t_->get(key) : nullptr;
  if (!n) fail(key, "missing (expected a value in " + d.si_name() + ")");
  if (n->is_number()) return n->value<double>().value_or(0.0);
  if (n->is_string()) {
    try {
      return parse_quantity(n->as_string()->get(), d);
    } catch (const std::invalid_argument& e) {
      fail(key, e.what());
    }
  }
  fail(key, "expected a number or a quantity string in " + d.si_name());
}

double Params::get_or(const std::string& key, const Dimension& d, double fallback) {
  known_.insert(key);
  return has(key) ? get(key, d) : fallback;
}

std::string Params::text_or(const std::string& key, const std::string& fallback) {
  known_.insert(key);
  const toml::node* n = t_ ? t_->get(key) : nullptr;
  if (!n) return fallback;
  if (!n->is_string()) fail(key, "expected a string");
  return n->as_string()->get();
}

bool Params::flag_or(const std::string& key, bool fallback) {
  known_.insert(key);
  const toml::node* n = t_ ? t_->get(key) : nullptr;
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "expected true or false");
  return n->as_boolean()->get();
}

void Params::finish() const {
  if (!t_) return;
  const std::vector<std::string> known(known_.begin(), known_.end());
  for (const auto& [k, v] : *t_) {
    const std::string key(k.str());
    if (!known_.count(key)) fail(key, "unknown key" + did_you_mean(key, known));
  }
}

}  // namespace crater::materials
