#include "preprocess/range_warnings.hpp"

#include <cmath>
#include <cstdio>

#include <toml++/toml.h>

#include "core/units.hpp"
#include "solve/materials/params.hpp"

namespace crater {

namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// A material's figures the checks need (0: not given or not used by its models).
struct MaterialRange {
  double melt = 0, strength_reference = 0;
  double speed = 0;          // the EOS's calibrated particle velocity bound
  std::string speed_source;  // where that bound comes from
};

double value_or_zero(const toml::table* t, const std::string& key, const Dimension& d, const std::string& where) {
  materials::Params p(t, where);
  return p.has(key) ? p.get(key, d) : 0.0;
}

MaterialRange range_of(const MaterialSpec& m) {
  MaterialRange r;
  toml::table t;
  try {
    t = toml::parse(m.text);
  } catch (const toml::parse_error&) {
    return r;  // the scene parser has read this text already; nothing to add
  }
  const std::string where = "materials." + m.name;
  r.melt = value_or_zero(&t, "melt_temperature", dim::temperature, where);
  const toml::table* strength = t["strength"].as_table();
  const std::string smodel = strength ? (*strength)["model"].value_or(std::string()) : "";
  if (smodel.rfind("johnson_cook", 0) == 0)
    r.strength_reference = strength->contains("reference_temperature")
                               ? value_or_zero(strength, "reference_temperature", dim::temperature, where + ".strength")
                               : 293.0;  // the model's default (solve/materials/registry.cpp)
  const toml::table* eos = t["eos"].as_table();
  const std::string emodel = eos ? (*eos)["model"].value_or(std::string()) : "";
  if (emodel == "mie_gruneisen") {
    r.speed = value_or_zero(eos, "c0", dim::velocity, where + ".eos");
    r.speed_source = "c0 of the Mie-Gruneisen Us-up fit, " + where + ".eos.c0";
  } else if (emodel == "polynomial" && m.density > 0) {
    r.speed = std::sqrt(value_or_zero(eos, "K1", dim::pressure, where + ".eos") / m.density);
    r.speed_source = "sqrt(K1/rho0) of the polynomial EOS, " + where + ".eos.K1";
  }
  return r;
}

}  // namespace

std::vector<std::string> range_warnings(const Scene& scene) {
  std::vector<std::string> out;
  if (scene.solver.mode != "hydro" && scene.solver.mode != "multimaterial") return out;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const BodySpec& body = scene.bodies[b];
    const MaterialSpec* m = nullptr;
    for (const auto& spec : scene.materials)
      if (spec.name == body.material) m = &spec;
    if (!m) continue;
    const MaterialRange r = range_of(*m);
    const std::string who = scene.path + ": body '" + body.name + "' (material " + m->name + "): ";
    const double T = body.temperature;
    if (r.melt > 0 && T > r.melt)
      out.push_back(who + "temperature " + number(T) + " K above the melt temperature " + number(r.melt) +
                    " K (materials." + m->name + ".melt_temperature): the solid models have no melt");
    if (r.strength_reference > 0 && T < r.strength_reference)
      out.push_back(who + "temperature " + number(T) + " K below the Johnson-Cook reference temperature " +
                    number(r.strength_reference) + " K (materials." + m->name +
                    ".strength.reference_temperature): its thermal softening is fitted from there up");
    const double speed = std::hypot(body.velocity[0], body.velocity[1]);
    if (r.speed > 0 && speed > r.speed)
      out.push_back(who + "speed " + number(speed) + " m/s (at most the particle velocity an impact drives) beyond the " +
                    "EOS's calibration, particle velocities up to " + number(r.speed) + " m/s (" + r.speed_source + ")");
  }
  return out;
}

}  // namespace crater
