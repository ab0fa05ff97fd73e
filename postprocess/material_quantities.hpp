#pragma once
// The physical quantities ParaView shows of one material, formed from its physics'
// primitive state (Physics::primitive_names, to_primitive), found by name rather than by
// component index: rho -> density_kg_m3, (u, v) -> velocity_m_s (3 components, the third
// zero), p -> pressure_Pa, the deviator (sxx, syy, sxy) -> its four components with the
// out-of-plane one -(sxx + syy), stress_Pa (the Cauchy tensor s - p I, 9 components) and
// von_mises_Pa, eps_p -> plastic_strain, T -> temperature_K, xi -> porosity, D -> damage.
// A primitive variable not named here keeps its own name, so a new model's state shows.
#include <functional>
#include <string>
#include <vector>

namespace crater {

struct MaterialQuantity {
  std::string name;  // without the material prefix, e.g. "pressure_Pa"
  int components = 1;
  std::function<void(const double* w, double* out)> value;  // from the primitive state w
};

// Axis labels: r, z and the hoop direction in r-z; x, y and the out-of-plane z in planar.
std::vector<MaterialQuantity> material_quantities(const std::vector<std::string>& primitive_names,
                                                  bool axisymmetric);

}  // namespace crater
