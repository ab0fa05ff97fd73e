#include "solve/multimaterial/material.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "solve/materials/interface.hpp"
#include "solve/scheme_setup.hpp"

namespace crater::multimaterial {

std::vector<Material> build_materials(const Scene& scene, const Grid& grid) {
  std::vector<Material> mats;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const std::string& name = scene.bodies[b].material;
    auto it = std::find_if(mats.begin(), mats.end(), [&](const Material& m) { return m.name == name; });
    if (it == mats.end()) {
      Material m;
      m.name = name;
      const MaterialSpec* spec = scene.material(name);
      try {
        m.models = materials::parse_material_models(name, spec->text);
      } catch (const InputError& e) {
        throw InputError(scene.path + ": " + e.what());
      }
      if (!(m.models.density > 0))
        throw InputError(scene.path + ": materials." + name + ": density: a multimaterial scene needs the reference density");
      try {  // the EOS's own keys are checked here (its tensile_limit, expansion)
        m.physics = materials::make_physics(m.models);
      } catch (const InputError& e) {
        throw InputError(scene.path + ": " + e.what());
      }
      m.iface = materials::make_interface_physics(m.models, m.physics);
      mats.push_back(std::move(m));
      it = mats.end() - 1;
    }
    it->bodies.push_back(int(b));
  }
  // [scheme] axisymmetric_form picks the r-z form; the solid's automatic choice is the
  // geometric-source form (the r-weighted one raised the Taylor energy gain: 16.8 % against
  // 9.8 % at 20x52).
  const cese::Options o = scheme_options(scene.scheme);
  const cese::Boundaries bc = scheme_boundaries(scene);
  for (auto& m : mats) {
    m.solver = std::make_unique<cese::Solver>(grid, m.physics, o, bc);
    m.primitive_names = m.physics->primitive_names();
    m.dormant.assign(m.primitive_names.size(), 0.0);
    m.iface->body_state(0.0, 0.0, m.models.constants.reference_T, m.dormant.data());
    m.phi.assign(grid.node_count(), 1e30);
  }
  return mats;
}

SideRules SideRules::of(const cese::Boundaries& bc) {
  SideRules r;
  for (int k = 0; k < 4; ++k) {
    const cese::Boundary b = bc[std::size_t(k)].kind;
    r.wall[std::size_t(k)] = cese::is_rigid_wall(b);
    r.clamped[std::size_t(k)] = b == cese::Boundary::clamped_wall;
    r.mirror[std::size_t(k)] = cese::is_wall_like(b);
    r.open[std::size_t(k)] = b == cese::Boundary::outflow;
  }
  return r;
}

}  // namespace crater::multimaterial
