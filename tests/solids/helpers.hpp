#pragma once
// Builders shared by the solid tests: library materials as Physics, one-point rows.
#include <memory>
#include <string>
#include <vector>

#include "solve/materials/eos/mie_gruneisen.hpp"
#include "solve/materials/registry.hpp"
#include "solve/materials/strength/strength.hpp"

namespace crater::test {

// Points for a block return (Strength::return_block): their trial stresses and states in,
// the results out.
struct ReturnPoints {
  std::vector<double> sigma, ep, T, D, p;
  std::vector<int> plastic;
  std::vector<double> dep, scale, yield;
  void add(double s, double eps_p, double temperature, double damage, double pressure) {
    sigma.push_back(s), ep.push_back(eps_p), T.push_back(temperature), D.push_back(damage), p.push_back(pressure);
  }
  int size() const { return int(sigma.size()); }
  void run(const materials::Strength& m, double G, double dt) {
    const std::size_t n = sigma.size();
    plastic.assign(n, 0), dep.assign(n, 0.0), scale.assign(n, 0.0), yield.assign(n, 0.0);
    materials::ReturnBlock b;
    b.n = int(n), b.sigma_trial = sigma.data(), b.eps_p = ep.data(), b.T = T.data(), b.D = D.data();
    b.p = p.data(), b.plastic = plastic.data(), b.dep = dep.data(), b.scale = scale.data(), b.yield = yield.data();
    m.return_block(b, G, dt);
  }
};

inline std::shared_ptr<const materials::Solid<materials::MieGruneisen>> library_solid(
    const std::string& entry, const materials::PhysicsRequest& req = {}) {
  auto m = materials::parse_material_models(entry, materials::library_material_text(entry), req);
  auto p = std::dynamic_pointer_cast<const materials::Solid<materials::MieGruneisen>>(
      materials::make_physics(m));
  return p;
}

// One point as a row of the Physics interface.
struct OnePoint {
  double U[kMaxComponents] = {}, Ux[kMaxComponents] = {}, Uy[kMaxComponents] = {};
  double S[kMaxComponents] = {};
  const double *pu[kMaxComponents], *px[kMaxComponents], *py[kMaxComponents];
  double *ps[kMaxComponents], *mu[kMaxComponents], *mx[kMaxComponents], *my[kMaxComponents];
  double x = 0.0;
  OnePoint() {
    for (int c = 0; c < kMaxComponents; ++c) {
      pu[c] = mu[c] = U + c;
      px[c] = mx[c] = Ux + c;
      py[c] = my[c] = Uy + c;
      ps[c] = S + c;
    }
  }
  PointRow row() const { return PointRow{1, pu, px, py, &x, 0.0}; }
};

}  // namespace crater::test
