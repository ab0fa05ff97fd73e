#include "postprocess/material_quantities.hpp"

#include <cmath>

namespace crater {

std::vector<MaterialQuantity> material_quantities(const std::vector<std::string>& names, bool axisymmetric) {
  std::vector<bool> used(names.size(), false);
  auto take = [&](const char* name) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) {
        used[k] = true;
        return int(k);
      }
    return -1;
  };
  std::vector<MaterialQuantity> q;
  auto scalar = [&](int k, const std::string& label) {
    if (k >= 0) q.push_back({label, 1, [k](const double* w, double* o) { o[0] = w[k]; }});
  };

  scalar(take("rho"), "density_kg_m3");
  const int u = take("u"), v = take("v");
  if (u >= 0 && v >= 0)
    q.push_back({"velocity_m_s", 3, [u, v](const double* w, double* o) { o[0] = w[u], o[1] = w[v], o[2] = 0.0; }});
  else
    scalar(u, "u_m_s"), scalar(v, "v_m_s");
  const int p = take("p");
  scalar(p, "pressure_Pa");

  const int sxx = take("sxx"), syy = take("syy"), sxy = take("sxy");
  if (sxx >= 0 && syy >= 0 && sxy >= 0) {
    const char* axes[4] = {"xx", "yy", "xy", "zz"};  // the last one out of plane
    if (axisymmetric) axes[0] = "rr", axes[1] = "zz", axes[2] = "rz", axes[3] = "hoop";
    scalar(sxx, std::string("deviator_") + axes[0] + "_Pa");
    scalar(syy, std::string("deviator_") + axes[1] + "_Pa");
    scalar(sxy, std::string("deviator_") + axes[2] + "_Pa");
    // The deviator is traceless; its out-of-plane component is not stored.
    q.push_back({std::string("deviator_") + axes[3] + "_Pa", 1,
                 [sxx, syy](const double* w, double* o) { o[0] = -(w[sxx] + w[syy]); }});
    if (p >= 0)
      q.push_back({"stress_Pa", 9, [sxx, syy, sxy, p](const double* w, double* o) {
                     const double szz = -(w[sxx] + w[syy]);
                     o[0] = w[sxx] - w[p], o[1] = w[sxy], o[2] = 0.0;
                     o[3] = w[sxy], o[4] = w[syy] - w[p], o[5] = 0.0;
                     o[6] = 0.0, o[7] = 0.0, o[8] = szz - w[p];
                   }});
    // sigma_eq = sqrt(3/2 s:s); the pressure does not enter it.
    q.push_back({"von_mises_Pa", 1, [sxx, syy, sxy](const double* w, double* o) {
                   const double a = w[sxx], b = w[syy], c = -(a + b), d = w[sxy];
                   o[0] = std::sqrt(1.5 * (a * a + b * b + c * c + 2.0 * d * d));
                 }});
  } else {
    scalar(sxx, "sxx_Pa"), scalar(syy, "syy_Pa"), scalar(sxy, "sxy_Pa");
  }

  scalar(take("eps_p"), "plastic_strain");
  scalar(take("T"), "temperature_K");
  scalar(take("xi"), "porosity");
  scalar(take("D"), "damage");
  for (std::size_t k = 0; k < names.size(); ++k)
    if (!used[k]) scalar(int(k), names[k]);
  return q;
}

}  // namespace crater
