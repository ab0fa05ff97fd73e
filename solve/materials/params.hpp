#pragma once
// Reading a model's parameters from its TOML table with every key checked: a value is a
// number (SI) or a string with a unit ("0.26 GPa"); a missing required key, a wrong type
// or dimension, and an unknown key (with a did-you-mean among the model's keys) are
// InputErrors that name the key, e.g. "materials.al.strength.yeild_stress".
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/units.hpp"

namespace crater::materials {

class Params {
 public:
  // where: "materials.NAME.strength"; t may be null (an absent table).
  Params(const toml::table* t, std::string where) : t_(t), where_(std::move(where)) {}
  const std::string& where() const { return where_; }
  bool has(const std::string& key) const { return t_ && t_->contains(key); }
  double get(const std::string& key, const Dimension& d);
  double get_or(const std::string& key, const Dimension& d, double fallback);
  std::string text_or(const std::string& key, const std::string& fallback);
  bool flag_or(const std::string& key, bool fallback);
  // Marks a key as known without reading it (e.g. "description").
  void allow(const std::string& key) { known_.insert(key); }
  // Declares the model's keys and checks the table against them first, so that a
  // misspelled required key is reported as unknown, with its suggestion, not as missing.
  void keys(std::initializer_list<const char*> ks) {
    for (const char* k : ks) known_.insert(k);
    finish();
  }
  // Throws for the first key of the table that was neither read nor allowed.
  void finish() const;
  [[noreturn]] void fail(const std::string& key, const std::string& why) const;

 private:
  const toml::table* t_;
  std::string where_;
  std::set<std::string> known_;
};

}  // namespace crater::materials
