// The model registries and the assembly of a material's Physics.
#include "solve/materials/registry.hpp"

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "core/errors.hpp"
#include "core/suggest.hpp"
#include "solve/materials/damage/cumulative.hpp"
#include "solve/materials/damage/jh2_damage.hpp"
#include "solve/materials/eos/ideal_gas.hpp"
#include "solve/materials/eos/mie_gruneisen.hpp"
#include "solve/materials/eos/polynomial.hpp"
#include "solve/materials/params.hpp"
#include "solve/materials/strength/jh2.hpp"
#include "solve/materials/strength/johnson_cook.hpp"
#include "solve/materials/strength/linear_hardening.hpp"
#include "solve/materials/strength/perfectly_plastic.hpp"

namespace crater::materials {
namespace {

// Material-level properties a model may read (the scene parser checks the same names).
struct Props {
  Params& p;
  double density() { return p.get("density", dim::density); }
  double shear_modulus() { return p.get("shear_modulus", dim::pressure); }
};

using EosFactory = std::function<std::shared_ptr<const Physics>(const MaterialModels&, Params&)>;
// eos: the material's EOS table (JH-2 derives its P_HEL from it), null where absent.
using StrengthFactory = std::function<std::shared_ptr<const Strength>(Params& strength, Params& material,
                                                                      const toml::table* eos)>;

template <class Eos>
std::shared_ptr<const Physics> build(const Eos& e, const MaterialModels& m) {
  std::string name = m.name + "/" + Eos::kName + "/" + m.strength;
  if (m.damage_model || m.void_model) name += "/" + m.damage;
  return std::make_shared<Solid<Eos>>(e, m.layout, m.constants, m.yield, name, m.damage_model,
                                      m.void_model);
}

void positive(Params& p, const std::string& key, double v) {
  if (!(v > 0.0)) p.fail(key, "must be positive (got " + std::to_string(v) + ")");
}

// [eos] tensile_limit (Pa, positive), 0 where the key is absent (eos_state.hpp's tensile_floor).
double tensile_limit(Params& p) {
  if (!p.has("tensile_limit")) return 0.0;
  const double T = p.get("tensile_limit", dim::pressure);
  positive(p, "tensile_limit", T);
  return T;
}

const std::map<std::string, EosFactory>& eos_registry() {
  static const std::map<std::string, EosFactory> r = {
      {MieGruneisen::kName,
       [](const MaterialModels& m, Params& p) {
         p.keys({"model", "c0", "s", "gamma0", "tensile_limit", "expansion"});
         MieGruneisen e;
         e.rho0 = m.density;
         e.c0 = p.get("c0", dim::velocity);
         e.s = p.get("s", dim::none);
         e.gamma0 = p.get("gamma0", dim::none);
         positive(p, "c0", e.c0);
         positive(p, "gamma0", e.gamma0);
         const std::string expansion = p.text_or("expansion", MieGruneisen::kDefaultExpansion);
         if (expansion != "bounded" && expansion != "paper")
           p.fail("expansion", "must be \"bounded\" (Gamma rho -> 0 as rho -> 0, the default) or \"paper\" "
                               "(Gamma rho = Gamma0 rho0 at any density), got \"" + expansion + "\"");
         e.bounded_expansion = expansion == "bounded";
         e.tensile_limit = tensile_limit(p);
         if (e.tensile_limit > 0.0) {
           const double most = e.rho0 * e.c0 * e.c0 / e.gamma0;
           if (!(e.tensile_limit < most))
             p.fail("tensile_limit", "must be below rho0 c0^2 / gamma0 = " + std::to_string(most) +
                                         " Pa, where the cutoff's sound speed stays real");
         }
         if (e.s < 1.0) p.fail("s", "the Hugoniot slope must be >= 1");
         p.finish();
         return build(e, m);
       }},
      {Polynomial::kName,
       [](const MaterialModels& m, Params& p) {
         p.keys({"model", "K1", "K2", "K3", "tensile_limit"});
         Polynomial e;
         e.rho0 = m.density;
         e.K1 = p.get("K1", dim::pressure);
         e.K2 = p.get_or("K2", dim::pressure, 0.0);
         e.K3 = p.get_or("K3", dim::pressure, 0.0);
         positive(p, "K1", e.K1);
         e.tensile_limit = tensile_limit(p);
         p.finish();
         return build(e, m);
       }},
      {IdealGas::kName,
       [](const MaterialModels& m, Params& p) {
         p.keys({"model", "gamma"});
         IdealGas e;
         e.gamma = p.get("gamma", dim::none);
         if (!(e.gamma > 1.0)) p.fail("gamma", "must exceed 1");
         if (m.yield) p.fail("model", "an ideal gas carries no strength: use strength 'none'");
         p.finish();
         return build(e, m);
       }},
  };
  return r;
}

std::shared_ptr<const Strength> johnson_cook(Params& s, Params& mat, JohnsonCook::Rate form) {
  s.keys({"model", "A", "B", "n", "c", "m", "reference_rate", "reference_temperature",
          "damage_coupling", "taylor_quinney"});
  JohnsonCookParams j;
  j.A = s.get("A", dim::pressure);
  j.B = s.get("B", dim::pressure);
  j.n = s.get("n", dim::none);
  j.c = s.get("c", dim::none);
  j.m = s.get("m", dim::none);
  j.rate0 = s.get("reference_rate", dim::rate);
  j.T0 = s.get_or("reference_temperature", dim::temperature, 293.0);
  j.beta = s.get_or("damage_coupling", dim::none, 0.0);
  positive(s, "A", j.A);
  positive(s, "reference_rate", j.rate0);
  if (j.B < 0) s.fail("B", "must not be negative");
  if (j.beta != 0.0 && j.beta != 1.0) s.fail("damage_coupling", "beta must be 0 or 1");
  // Thermal softening needs the melt temperature; without it the model is isothermal.
  if (mat.has("melt_temperature")) {
    j.Tm = mat.get("melt_temperature", dim::temperature);
    if (!(j.Tm > j.T0)) mat.fail("melt_temperature", "must exceed reference_temperature");
  }
  return std::make_shared<JohnsonCook>(j, form);
}

// JH-2 (strength/jh2.hpp). P_HEL is derived from the HEL along the material's own uniaxial
// elastic path (its EOS at zero internal energy, its shear modulus): a tabulated p_hel
// is refused rather than silently overridden.
std::shared_ptr<const Strength> jh2(Params& s, Params& mat, const toml::table* eos) {
  s.keys({"model", "A", "N", "B", "M", "C", "T", "D1", "D2", "hel", "reference_rate", "damage", "intact_max",
          "fractured_max", "taylor_quinney"});
  Jh2Params j;
  j.A = s.get("A", dim::none);
  j.N = s.get("N", dim::none);
  j.B = s.get("B", dim::none);
  j.M = s.get("M", dim::none);
  j.C = s.get("C", dim::none);
  j.T = s.get("T", dim::pressure);
  j.hel = s.get("hel", dim::pressure);
  j.rate0 = s.get_or("reference_rate", dim::rate, 1.0);
  j.intact_max = s.get_or("intact_max", dim::none, j.intact_max);
  j.fractured_max = s.get_or("fractured_max", dim::none, j.fractured_max);
  for (const auto& [k, v] : {std::pair<const char*, double>{"A", j.A}, {"N", j.N}, {"hel", j.hel},
                              {"reference_rate", j.rate0}, {"intact_max", j.intact_max},
                              {"fractured_max", j.fractured_max}})
    positive(s, k, v);
  for (const auto& [k, v] : {std::pair<const char*, double>{"B", j.B}, {"M", j.M}, {"C", j.C}, {"T", j.T}})
    if (v < 0.0) s.fail(k, "must not be negative (got " + std::to_string(v) + ")");
  const double G = mat.get("shear_modulus", dim::pressure), rho0 = mat.get("density", dim::density);
  if (!eos) s.fail("model", "'jh2' derives P_HEL from the material's EOS: the material needs one");
  toml::table copy = *eos;
  Params e(&copy, s.where().substr(0, s.where().rfind('.')) + ".eos");
  const std::string model = e.text_or("model", "");
  if (model == Polynomial::kName) {
    const double K1 = e.get("K1", dim::pressure), K2 = e.get("K2", dim::pressure), K3 = e.get("K3", dim::pressure);
    j.p_hel = Jh2::derive_p_hel(j.hel, G, [&](double mu) { return mu * (K1 + mu * (K2 + mu * K3)); });
  } else if (model == MieGruneisen::kName) {
    MieGruneisen m;
    m.rho0 = rho0;
    m.c0 = e.get("c0", dim::velocity);
    m.s = e.get("s", dim::none);
    m.gamma0 = e.get("gamma0", dim::none);
    j.p_hel = Jh2::derive_p_hel(j.hel, G, [&](double mu) { return m.eval(rho0 * (1.0 + mu), 0.0).p; });
  } else {
    s.fail("model", "'jh2' derives P_HEL from a polynomial or mie_gruneisen EOS (got '" + model + "')");
  }
  if (!(j.p_hel > 0.0 && j.p_hel < j.hel))
    s.fail("hel", "no uniaxial elastic state of the EOS reaches it (the HEL must exceed 0 and stay in the "
                  "EOS's range)");
  return std::make_shared<Jh2>(j);
}

const std::map<std::string, StrengthFactory>& strength_registry() {
  static const std::map<std::string, StrengthFactory> r = {
      {"none",
       [](Params& s, Params&, const toml::table*) {
         s.keys({"model"});
         return std::shared_ptr<const Strength>();
       }},
      {PerfectlyPlastic::kName,
       [](Params& s, Params&, const toml::table*) {
         s.keys({"model", "yield_stress", "taylor_quinney"});
         const double Y = s.get("yield_stress", dim::pressure);
         positive(s, "yield_stress", Y);
         return std::make_shared<PerfectlyPlastic>(Y);
       }},
      {LinearHardening::kName,
       [](Params& s, Params& mat, const toml::table*) {
         s.keys({"model", "yield_stress", "tangent_modulus", "plastic_modulus", "taylor_quinney"});
         const double Y = s.get("yield_stress", dim::pressure);
         positive(s, "yield_stress", Y);
         double h;
         if (s.has("plastic_modulus")) {
           h = s.get("plastic_modulus", dim::pressure);
           if (s.has("tangent_modulus"))
             s.fail("tangent_modulus", "give tangent_modulus or plastic_modulus, not both");
         } else {
           const double Et = s.get("tangent_modulus", dim::pressure);
           const double E = mat.get("youngs_modulus", dim::pressure);
           if (!(Et >= 0.0 && Et < E))
             s.fail("tangent_modulus", "must lie in [0, youngs_modulus)");
           h = LinearHardening::plastic_modulus(E, Et);
         }
         return std::make_shared<LinearHardening>(Y, h);
       }},
      {Jh2::kName, jh2},
      {JohnsonCook::kLogName,
       [](Params& s, Params& mat, const toml::table*) { return johnson_cook(s, mat, JohnsonCook::Rate::log); }},
      {JohnsonCook::kPowerName,
       [](Params& s, Params& mat, const toml::table*) { return johnson_cook(s, mat, JohnsonCook::Rate::power); }},
  };
  return r;
}

// Void growth (damage/void_growth.hpp). Off unless enabled = true: the library's al1100
// names it, and scenes that do not ask for it keep the dense solid they always ran.
// A, B, n are the matrix's Johnson-Cook hardening (paper eq. A10), read from the strength.
std::shared_ptr<const VoidGrowth> void_growth(Params& d, Params& st, const std::string& strength) {
  d.keys({"model", "enabled", "viscosity", "phi", "critical_porosity", "initial_porosity",
          "hardening_modulus"});
  const bool enabled = d.flag_or("enabled", false);
  VoidGrowthParams v;
  v.eta = d.get("viscosity", dim::viscosity);
  v.phi = d.get_or("phi", dim::none, 0.0);
  v.critical = d.get("critical_porosity", dim::none);
  v.xi0 = d.get_or("initial_porosity", dim::none, VoidGrowthParams{}.xi0);
  v.h = d.get_or("hardening_modulus", dim::pressure, 0.0);
  positive(d, "viscosity", v.eta);
  if (!(v.critical > 0.0 && v.critical < 1.0))
    d.fail("critical_porosity", "must lie in (0, 1) (got " + std::to_string(v.critical) + ")");
  if (!(v.xi0 > 0.0 && v.xi0 < v.critical))
    d.fail("initial_porosity", "must lie in (0, critical_porosity) (got " + std::to_string(v.xi0) + ")");
  if (v.h < 0.0) d.fail("hardening_modulus", "must not be negative");
  if (!enabled) return nullptr;
  if (strength != JohnsonCook::kLogName && strength != JohnsonCook::kPowerName)
    d.fail("model", "'void_growth' reads the matrix's Johnson-Cook A, B, n: the strength model "
                    "must be johnson_cook or johnson_cook_power (got '" + strength + "')");
  v.A = st.get("A", dim::pressure);
  v.B = st.get("B", dim::pressure);
  v.n = st.get("n", dim::none);
  return std::make_shared<VoidGrowth>(v);
}

// A damage factory reads its table; material holds melt_temperature, strength the
// Johnson-Cook reference rate and temperature that a damage calibration shares.
using DamageFactory = std::function<std::shared_ptr<const Damage>(Params& damage, Params& material,
                                                                  Params& strength)>;

const std::map<std::string, DamageFactory>& damage_registry() {
  static const std::map<std::string, DamageFactory> r = {
      {CumulativeDamage::kName,
       [](Params& d, Params& mat, Params& st) {
         d.keys({"model", "D1", "D2", "D3", "D4", "D5", "critical_damage", "reference_rate",
                 "reference_temperature"});
         CumulativeDamageParams c;
         c.D1 = d.get("D1", dim::none);
         c.D2 = d.get("D2", dim::none);
         c.D3 = d.get("D3", dim::none);
         c.D4 = d.get("D4", dim::none);
         c.D5 = d.get_or("D5", dim::none, 0.0);
         c.critical = d.get("critical_damage", dim::none);
         if (!(c.critical > 0.0 && c.critical <= 1.0))
           d.fail("critical_damage", "D_C must lie in (0, 1]");
         if (!(c.D1 >= 0.0 && c.D2 >= 0.0 && c.D1 + c.D2 > 0.0))
           d.fail("D1", "D1 and D2 must not be negative, and not both zero");
         // Borvik calibrates p_f and the Johnson-Cook rate term with one reference rate.
         if (d.has("reference_rate")) c.rate0 = d.get("reference_rate", dim::rate);
         else if (st.has("reference_rate")) c.rate0 = st.get("reference_rate", dim::rate);
         else d.fail("reference_rate", "missing (and no strength.reference_rate to share)");
         positive(d, "reference_rate", c.rate0);
         c.T0 = d.has("reference_temperature")
                    ? d.get("reference_temperature", dim::temperature)
                    : st.get_or("reference_temperature", dim::temperature, 293.0);
         if (c.D5 != 0.0) {
           c.Tm = mat.get("melt_temperature", dim::temperature);
           if (!(c.Tm > c.T0)) mat.fail("melt_temperature", "must exceed reference_temperature");
         }
         return std::make_shared<CumulativeDamage>(c);
       }},
  };
  return r;
}

// Names a scene may use that are models of later issues: a clear message, not a typo hint
// (none at present: jh2 was the last).
const std::map<std::string, std::string>& planned() {
  static const std::map<std::string, std::string> r = {};
  return r;
}

template <class Map>
std::vector<std::string> keys(const Map& m) {
  std::vector<std::string> v;
  for (const auto& [k, f] : m) v.push_back(k);
  return v;
}

const toml::table* sub(const toml::table& t, const std::string& key, const std::string& where) {
  const toml::node* n = t.get(key);
  if (!n) return nullptr;
  if (!n->is_table()) throw InputError(where + "." + key + ": expected a table");
  return n->as_table();
}

}  // namespace

std::vector<std::string> eos_model_names() { return keys(eos_registry()); }
std::vector<std::string> strength_model_names() { return keys(strength_registry()); }
std::vector<std::string> damage_model_names() {
  std::vector<std::string> v = keys(damage_registry());
  v.push_back(VoidGrowth::kName);
  return v;
}

MaterialModels parse_material_models(const std::string& name, const std::string& text,
                                     const PhysicsRequest& req) {
  const std::string where = "materials." + name;
  toml::table t;
  try {
    t = toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    throw InputError(where + ": " + std::string(e.description()));
  }
  MaterialModels m;
  m.name = name;
  Params mat(&t, where);
  for (const char* k : {"description", "use", "eos", "strength", "damage", "poisson_ratio",
                        "specific_heat", "melt_temperature", "youngs_modulus",
                        "shear_modulus"})
    mat.allow(k);
  m.density = mat.get("density", dim::density);
  positive(mat, "density", m.density);

  // Strength first: it decides the layout the EOS factory builds.
  Params st(sub(t, "strength", where), where + ".strength");
  m.strength = st.text_or("model", "none");
  const auto& sreg = strength_registry();
  auto sf = sreg.find(m.strength);
  if (sf == sreg.end()) {
    if (planned().count(m.strength))
      st.fail("model", "'" + m.strength + "' (" + planned().at(m.strength) +
                           ") is not implemented yet");
    st.fail("model", "unknown strength model '" + m.strength + "'" +
                         did_you_mean(m.strength, strength_model_names()));
  }
  m.yield = sf->second(st, mat, sub(t, "eos", where));
  st.allow("taylor_quinney");
  m.constants.heat_fraction = st.get_or("taylor_quinney", dim::none, 0.9);
  // JH-2's damage D (D1, D2 of its table) is an option of the strength: damage = true.
  if (const auto* j = dynamic_cast<const Jh2*>(m.yield.get()); j && st.flag_or("damage", false)) {
    Jh2DamageParams d;
    d.D1 = st.get("D1", dim::none);
    d.D2 = st.get("D2", dim::none);
    positive(st, "D1", d.D1);
    if (d.D2 < 0.0) st.fail("D2", "must not be negative (got " + std::to_string(d.D2) + ")");
    d.T = j->params().T, d.p_hel = j->params().p_hel;
    m.damage = Jh2Damage::kName;
    m.damage_model = std::make_shared<Jh2Damage>(d);
  }
  st.finish();
  // Damage next: it may add T (p_f's thermal term) and adds D to the layout.
  if (const toml::table* dt = sub(t, "damage", where)) {
    Params dp(dt, where + ".damage");
    if (m.damage_model)
      dp.fail("model", "the jh2 strength carries its own damage (strength.damage = true): no [damage] table beside it");
    m.damage = dp.text_or("model", "");
    const auto& dreg = damage_registry();
    auto df = dreg.find(m.damage);
    if (df != dreg.end()) {
      if (!m.yield)
        dp.fail("model", "'" + m.damage + "' accumulates plastic strain: the material needs a strength model");
      m.damage_model = df->second(dp, mat, st);
      dp.finish();
    } else if (m.damage == VoidGrowth::kName) {
      m.void_model = void_growth(dp, st, m.strength);
      if (m.void_model && !m.yield)
        dp.fail("model", "'void_growth' grows voids in a plastic matrix: the material needs a strength model");
      dp.finish();
    } else {
      dp.fail("model", "unknown damage model '" + m.damage + "'" +
                           did_you_mean(m.damage, damage_model_names()));
    }
  }
  m.constants.derivatives = req.derivatives;
  m.layout.stress = bool(m.yield);
  if (m.yield) {
    m.constants.G = mat.get("shear_modulus", dim::pressure);
    positive(mat, "shear_modulus", m.constants.G);
    m.layout.plastic_strain = req.plastic_strain || m.yield->uses_plastic_strain();
    m.layout.temperature = req.temperature || m.yield->uses_temperature() ||
                           (m.damage_model && m.damage_model->uses_temperature());
    m.layout.damage = bool(m.damage_model);
    m.layout.porosity = bool(m.void_model);
  }
  if (m.layout.temperature) {
    m.constants.specific_heat = mat.get("specific_heat", dim::specific_heat);
    positive(mat, "specific_heat", m.constants.specific_heat);
  }
  m.layout.finish();
  // The EOS table is read by make_physics; check its model name here.
  const toml::table* et = sub(t, "eos", where);
  if (!et) throw InputError(where + ".eos: missing (every mechanical material needs an EOS)");
  Params ep(et, where + ".eos");
  m.eos = ep.text_or("model", "");
  if (m.eos.empty()) ep.fail("model", "missing");
  if (!eos_registry().count(m.eos))
    ep.fail("model", "unknown EOS model '" + m.eos + "'" + did_you_mean(m.eos, eos_model_names()));
  std::ostringstream os;
  os << *et;
  m.eos_text = os.str();
  mat.finish();
  return m;
}

std::shared_ptr<const Physics> make_physics(const MaterialModels& m) {
  const std::string where = "materials." + m.name + ".eos";
  toml::table t = toml::parse(m.eos_text, where);
  Params p(&t, where);
  p.allow("model");
  return eos_registry().at(m.eos)(m, p);
}

std::string eos_options(const MaterialModels& m) {
  toml::table t = toml::parse(m.eos_text, "materials." + m.name + ".eos");
  std::string out;
  if (m.eos == MieGruneisen::kName) {
    const auto* e = t.get_as<std::string>("expansion");
    out = std::string("expansion ") + (e ? e->get() : MieGruneisen::kDefaultExpansion);
  }
  if (const toml::node* n = t.get("tensile_limit")) {
    char b[64];
    if (n->is_string()) std::snprintf(b, sizeof b, "tensile limit %s", n->as_string()->get().c_str());
    else std::snprintf(b, sizeof b, "tensile limit %g Pa", n->value<double>().value_or(0.0));
    out += (out.empty() ? "" : ", ") + std::string(b);
  }
  return out;
}

std::shared_ptr<const Physics> make_material_physics(const MaterialSpec& spec,
                                                     const PhysicsRequest& req) {
  return make_physics(parse_material_models(spec.name, spec.text, req));
}

std::string library_material_text(const std::string& entry) {
  const std::string path = data_dir() + "/materials.toml";
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot read the material library");
  std::stringstream ss;
  ss << f.rdbuf();
  toml::table lib = toml::parse(ss.str(), path);
  const toml::table* e = lib.get_as<toml::table>(entry);
  if (!e) {
    std::vector<std::string> names;
    for (const auto& [k, v] : lib) names.emplace_back(k.str());
    throw InputError(path + ": no material '" + entry + "'" + did_you_mean(entry, names));
  }
  std::ostringstream os;
  os << *e;
  return os.str();
}

}  // namespace crater::materials
