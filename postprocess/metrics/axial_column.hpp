#pragma once
// A material's axial profile along the first column of vertices (r = 0 in r-z) of one
// checkpoint, for the strip cases (1D strain along z): z, rho, the axial velocity v, the
// pressure from the material's own EOS at e = (E - rho v^2 / 2) / rho, the axial stress
// deviator s_zz and sigma_zz = -p + s_zz. Means over windows use pairwise summation (as
// numpy's), so that the figures match the earlier scripts' to the last bit.
#include <string>
#include <vector>

#include "core/run_state.hpp"
#include "solve/exact/ep_piston.hpp"

namespace crater {

struct AxialColumn {
  std::vector<double> z, rho, v, p, szz, sigma;
};

AxialColumn axial_column(const RunState& s, const std::string& material, const exact::EpMaterial& eos);

// The exact model (EOS, moduli) of a scene's material.
exact::EpMaterial exact_material(const Scene& scene, const std::string& material);

// Lowest and highest marker along the second axis of a body's fronts.
void body_extent_z(const RunState& s, const std::string& body, double& zmin, double& zmax);

// Sum of a[k] where keep[k], pairwise (numpy's order), and the mean of those entries.
double masked_mean(const std::vector<double>& a, const std::vector<char>& keep);

}  // namespace crater
