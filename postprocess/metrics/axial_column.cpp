#include "postprocess/metrics/axial_column.hpp"

#include <algorithm>
#include <limits>

#include "core/errors.hpp"
#include "solve/materials/piston_case.hpp"
#include "solve/materials/registry.hpp"

namespace crater {

namespace {

const std::vector<double>& field(const RunState& s, const std::string& path) {
  const FieldEntry* e = s.registry.find(path);
  if (!e) throw InputError(s.scene.path + ": the checkpoint has no field " + path);
  return *e->data;
}

// numpy's pairwise summation (blocks of 8 partial sums up to 128 entries, halves beyond).
double pairwise_sum(const double* a, std::size_t n) {
  if (n < 8) {
    double r = 0.0;
    for (std::size_t i = 0; i < n; ++i) r += a[i];
    return r;
  }
  if (n <= 128) {
    double r[8];
    for (int k = 0; k < 8; ++k) r[k] = a[k];
    std::size_t i = 8;
    for (; i < n - n % 8; i += 8)
      for (int k = 0; k < 8; ++k) r[k] += a[i + std::size_t(k)];
    double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) res += a[i];
    return res;
  }
  std::size_t n2 = n / 2;
  n2 -= n2 % 8;
  return pairwise_sum(a, n2) + pairwise_sum(a + n2, n - n2);
}

}  // namespace

exact::EpMaterial exact_material(const Scene& scene, const std::string& material) {
  const MaterialSpec* spec = scene.material(material);
  if (!spec) throw InputError(scene.path + ": no material '" + material + "'");
  return materials::ep_material(materials::parse_material_models(material, spec->text), "materials." + material);
}

AxialColumn axial_column(const RunState& s, const std::string& material, const exact::EpMaterial& eos) {
  const Grid& g = s.grid();
  const std::string base = "materials/" + material + "/";
  const auto &rho = field(s, base + "rho"), &rv = field(s, base + "rho_v"), &E = field(s, base + "E"),
             &syy = field(s, base + "syy");
  AxialColumn c;
  const double dz = g.h(1);
  for (int j = 0; j <= g.cells[1]; ++j) {
    const std::size_t p = g.node(0, j);
    const double r = rho[p], v = rv[p] / r, e = (E[p] - 0.5 * r * v * v) / r;
    const double pr = eos.pressure(r, e);
    c.z.push_back(g.lower[1] + dz * j);
    c.rho.push_back(r);
    c.v.push_back(v);
    c.p.push_back(pr);
    c.szz.push_back(syy[p]);
    c.sigma.push_back(-pr + syy[p]);
  }
  return c;
}

void body_extent_z(const RunState& s, const std::string& body, double& zmin, double& zmax) {
  zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (const auto& f : s.fronts)
    if (f.body == body)
      for (double y : f.y) zmin = std::min(zmin, y), zmax = std::max(zmax, y);
  if (zmin > zmax) throw InputError(s.scene.path + ": body '" + body + "' has no front");
}

double masked_mean(const std::vector<double>& a, const std::vector<char>& keep) {
  std::vector<double> sel;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (keep[k]) sel.push_back(a[k]);
  if (sel.empty()) return std::numeric_limits<double>::quiet_NaN();
  return (0.0 + pairwise_sum(sel.data(), sel.size())) / double(sel.size());
}

}  // namespace crater
