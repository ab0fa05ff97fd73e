#include "postprocess/metrics/wilkins_reference.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "postprocess/metrics/axial_column.hpp"
#include "postprocess/metrics/impact_1d.hpp"

namespace crater {

namespace {

// c_L = sqrt(c_b^2 + 4G/(3 rho)), c_b^2 = dp/drho|_e + (p/rho^2) dp/de|_rho, from the
// material's EOS by central differences.
double longitudinal_speed(const exact::EpMaterial& m, const exact::EpState& s) {
  const double hr = 1e-6 * m.rho0, he = 1e-3 * std::max(1.0, std::fabs(s.e));
  const double dpdrho = (m.pressure(s.rho + hr, s.e) - m.pressure(s.rho - hr, s.e)) / (2 * hr);
  const double dpde = (m.pressure(s.rho, s.e + he) - m.pressure(s.rho, s.e - he)) / (2 * he);
  const double cb2 = dpdrho + s.p / (s.rho * s.rho) * dpde;
  return std::sqrt(cb2 + 4 * m.G / (3 * s.rho));
}

}  // namespace

const BodySpec& wilkins_body(const Scene& scene, const std::string& name) {
  for (const auto& b : scene.bodies)
    if (b.name == name) return b;
  throw InputError(scene.path + ": --metrics wilkins-free needs a body '" + name + "'");
}

WilkinsExact wilkins_exact(const Scene& scene) {
  const BodySpec &f = wilkins_body(scene, "flyer"), &t = wilkins_body(scene, "target");
  const exact::EpMaterial mt = exact_material(scene, t.material), mf = exact_material(scene, f.material);
  if (mt.rho0 != mf.rho0 || mt.G != mf.G || mt.Y != mf.Y)
    throw InputError(scene.path + ": --metrics wilkins-free: the flyer's and the target's materials differ (a symmetric impact)");
  if (f.shape != "box") throw InputError(scene.path + ": --metrics wilkins-free: the flyer is not a box");
  const double V = std::hypot(f.velocity[0] - t.velocity[0], f.velocity[1] - t.velocity[1]);
  return {mt, exact::EpPiston(mt, 0.5 * V), f.upper[1] - f.lower[1]};
}

// The head of the release from the flyer's free face, in Lagrangian coordinates of the
// flyer (thickness L): the precursor (Lagrangian speed D_e) reaches the free face at L/D_e;
// its reflection runs back through the precursor state at c1 (c_L of that state times
// rho1/rho0) and meets the plastic shock (Lagrangian W_p) at t_m; from there the head runs
// through the shocked state at c2 to the interface and on into the target (same material,
// same state). Heads of weak discontinuities travel at the characteristic speed of the
// state ahead of them, so this is exact for the head, up to the elastic-release
// assumption (the shocked state unloads elastically first).
ReleaseHead release_head(const WilkinsExact& ex) {
  const auto &mid = ex.piston.middle(), &beh = ex.piston.behind();
  const double rho0 = ex.mat.rho0;
  ReleaseHead r;
  r.De = ex.piston.precursor_speed();
  r.Wp = mid.rho * (ex.piston.plastic_speed() - mid.u) / rho0;
  r.c1 = longitudinal_speed(ex.mat, mid) * mid.rho / rho0;
  r.c2 = longitudinal_speed(ex.mat, beh) * beh.rho / rho0;
  const double L = ex.flyer_thickness;
  r.t1 = L / r.De;
  r.tm = (L + r.c1 * r.t1) / (r.Wp + r.c1);
  r.ta = r.tm + r.Wp * r.tm / r.c2;
  r.station = r.ta + kWilkinsStationDepth / r.c2;
  return r;
}

Json wilkins_free_reference(const Scene& scene) {
  const WilkinsExact ex = wilkins_exact(scene);
  const ReleaseHead r = release_head(ex);
  const auto& P = ex.piston;
  Json two = Json::object();
  two["solution"] = "exact two-wave jump conditions (solve/exact/ep_piston.cpp), lab frame: a piston at half the impact speed";
  two["material"] = wilkins_body(scene, "target").material;
  two["rho0"] = ex.mat.rho0;
  two["shear_modulus"] = ex.mat.G;
  two["yield_stress"] = ex.mat.Y;
  two["yield_density"] = P.yield_density();
  two["waves"] = P.waves();
  two["precursor_speed_m_per_s"] = P.precursor_speed();
  two["plastic_speed_m_per_s"] = P.plastic_speed();
  two["ahead"] = exact::to_json(P.ahead());
  two["middle"] = exact::to_json(P.middle());
  two["behind"] = exact::to_json(P.behind());
  Json rel = Json::object();
  rel["flyer_thickness_m"] = ex.flyer_thickness;
  rel["precursor_at_free_face_s"] = r.t1;
  rel["release_meets_plastic_shock_s"] = r.tm;
  rel["release_at_interface_s"] = r.ta;
  rel["release_at_station_s"] = r.station;
  rel["station_depth_lagrangian_m"] = kWilkinsStationDepth;
  Json speeds = Json::object();
  speeds["precursor"] = r.De;
  speeds["plastic_shock"] = r.Wp;
  speeds["release_in_precursor_state"] = r.c1;
  speeds["release_in_shocked_state"] = r.c2;
  rel["lagrangian_speeds_m_per_s"] = speeds;
  rel["method"] =
      "The precursor (Lagrangian speed D_e) reaches the flyer's free face at L/D_e; its reflection runs back through "
      "the precursor state at c1 (c_L of that state times rho1/rho0, c_L from the material's EOS) and meets the plastic "
      "shock (Lagrangian W_p) at t_m; from there the head runs through the shocked state at c2 to the interface and on "
      "into the target. Exact for the head, up to the elastic-release assumption.";
  Json fa = Json::object();
  fa["hel_step"] = 2 * P.middle().u;
  fa["peak"] = 2 * P.behind().u;
  Json j = Json::object();
  j["exact_two_wave"] = two;
  j["impedance_match"] = impact_match_json(scene);
  j["release_head"] = rel;
  j["free_surface_acoustic"] = fa;
  return j;
}

}  // namespace crater
