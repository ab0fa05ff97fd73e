#include "postprocess/metrics/reference_file.hpp"

#include <toml++/toml.h>

#include "core/errors.hpp"

namespace crater {

namespace {

Json to_json(const toml::node& n) {
  if (const auto* t = n.as_table()) {
    Json j = Json::object();
    for (const auto& [k, v] : *t) j[std::string(k.str())] = to_json(v);
    return j;
  }
  if (const auto* a = n.as_array()) {
    Json j = Json::array();
    for (const auto& v : *a) j.push(to_json(v));
    return j;
  }
  if (const auto* s = n.as_string()) return Json(s->get());
  if (const auto* i = n.as_integer()) return Json((long long)i->get());
  if (const auto* d = n.as_floating_point()) return Json(d->get());
  if (const auto* b = n.as_boolean()) return Json(b->get());
  return Json();
}

}  // namespace

CaseReference read_case_reference(const std::string& path) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
  CaseReference r;
  for (const auto& [k, v] : t) r.top_level.push_back({std::string(k.str()), to_json(v)});
  if (const auto* ex = t["reference"]["experiment"].as_table())
    for (const auto& [k, v] : *ex)
      if (v.is_number()) r.experiment.push_back({std::string(k.str()), v.value<double>().value()});
  return r;
}

}  // namespace crater
