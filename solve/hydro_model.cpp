#include "solve/hydro_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/levelset.hpp"
#include "solve/materials/registry.hpp"
#include "solve/scheme_setup.hpp"

namespace crater {

namespace {

// The one material of a hydro scene.
std::string hydro_material(const Scene& s) {
  std::string m;
  auto take = [&](const std::string& name, const std::string& who) {
    if (m.empty()) m = name;
    else if (name != m)
      throw InputError(s.path + ": " + who + ": material '" + name + "' differs from '" + m +
                       "'; a hydro scene carries one material (several need the multi-material interface coupling)");
  };
  for (const auto& b : s.bodies) take(b.material, "body '" + b.name + "'");
  if (s.ambient) take(s.ambient->material, "ambient");
  return m;
}

}  // namespace

HydroModel::HydroModel(const Scene& scene) {
  material_ = hydro_material(scene);
  // The material registry (solve/materials) builds a fluid or an elastic-plastic solid
  // from the material's models; the scene's name is prefixed to its messages.
  std::shared_ptr<const Physics> physics;
  try {
    physics = materials::make_material_physics(*scene.material(material_));
  } catch (const InputError& e) {
    throw InputError(scene.path + ": " + e.what());
  }
  solver_ = std::make_unique<cese::Solver>(scene.grid, physics, scheme_options(scene.scheme),
                                           scheme_boundaries(scene));
}

std::shared_ptr<HydroModel> HydroModel::attach(RunState& s) {
  auto m = std::make_shared<HydroModel>(s.scene);
  const Grid& g = s.grid();
  for (const auto& a : m->solver_->arrays()) {
    std::string name = a.name;
    if (name.rfind("node/", 0) == 0) name = name.substr(5);
    // The solver sized its arrays; the registry checks them against the grid.
    s.registry.add("materials/" + m->material_ + "/" + name,
                   a.location == cese::Location::node ? Location::node : Location::cell, *a.data, g);
  }
  s.model = m;
  return m;
}

void HydroModel::set_initial(const RunState& s) {
  const Scene& sc = s.scene;
  const Grid& g = sc.grid;
  // Signed distance of each body at the vertices: the cell centres of a grid shifted by
  // half a cell are the vertices of this one.
  Grid shifted = g;
  shifted.cells = {g.cells[0] + 1, g.cells[1] + 1};
  for (int a = 0; a < 2; ++a) {
    shifted.lower[a] = g.lower[a] - 0.5 * g.h(a);
    shifted.upper[a] = g.upper[a] + 0.5 * g.h(a);
  }
  std::vector<std::vector<double>> phi(sc.bodies.size());
  for (std::size_t b = 0; b < sc.bodies.size(); ++b)
    for (const auto& f : s.fronts)
      if (f.body == sc.bodies[b].name) signed_distance(f, shifted, phi[b]);
  // Primitive state per interior vertex, decided here (serially, so a bad scene throws
  // before the solver runs): the most-inside body, or the ambient state. A vertex on a
  // body's edge (|phi| at round-off) belongs to the body.
  // Each primitive by name: rho, u, v, p from the body (or ambient), T its temperature,
  // the deviator and the plastic strain zero (a body starts unstressed).
  const MaterialSpec& mat = *sc.material(material_);
  const auto names = solver_->physics().primitive_names();
  const std::size_t nw = names.size();
  auto state = [&](double rho, double u, double v, double p, double T, double* w) {
    for (std::size_t k = 0; k < nw; ++k) {
      const std::string& n = names[k];
      w[k] = n == "rho" ? rho : n == "u" ? u : n == "v" ? v : n == "p" ? p : n == "T" ? T : 0.0;
    }
  };
  const double on_edge = 1e-9 * g.hmin();
  const int nx = g.cells[0] + 1, ny = g.cells[1] + 1;
  std::vector<double> w(std::size_t(nx) * ny * nw);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      std::size_t c = shifted.cell(i, j);
      int best = -1;
      double best_phi = on_edge;
      for (std::size_t b = 0; b < phi.size(); ++b)
        if (!phi[b].empty() && phi[b][c] <= best_phi) { best = int(b); best_phi = phi[b][c]; }
      double* v = &w[(std::size_t(j) * nx + i) * nw];
      if (best < 0) {
        if (!sc.ambient)
          throw InputError(sc.path + ": ambient: the point (" + std::to_string(g.xn(i)) + ", " +
                           std::to_string(g.yn(j)) + ") m lies in no body; give an [ambient] state");
        const FlowState& a = *sc.ambient;
        state(a.density, a.velocity[0], a.velocity[1], a.pressure, 293.0, v);
        continue;
      }
      const BodySpec& b = sc.bodies[std::size_t(best)];
      const double rho = b.density > 0 ? b.density : mat.density;
      if (!(rho > 0)) throw InputError(sc.path + ": body '" + b.name + "': density: not given and the material has none");
      state(rho, b.velocity[0], b.velocity[1], b.pressure >= 0 ? b.pressure : 0.0, b.temperature, v);
    }
  // Ghost vertices take the state of the nearest interior vertex (the boundary conditions
  // overwrite them before they are used).
  solver_->set_initial([&](double x, double y, double* out) {
    int i = std::clamp(int(std::lround((x - g.lower[0]) / g.h(0))), 0, nx - 1);
    int j = std::clamp(int(std::lround((y - g.lower[1]) / g.h(1))), 0, ny - 1);
    const double* v = &w[(std::size_t(j) * nx + i) * nw];
    for (std::size_t k = 0; k < nw; ++k) out[k] = v[k];
  });
}

std::shared_ptr<HydroModel> hydro_model(const RunState& s) { return std::dynamic_pointer_cast<HydroModel>(s.model); }

}  // namespace crater
