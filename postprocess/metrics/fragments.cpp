#include "postprocess/metrics/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/levelset.hpp"
#include "solve/multimaterial/budgets.hpp"
#include "solve/multimaterial/level_sets.hpp"
#include "solve/multimaterial/multimaterial_model.hpp"
#include "solve/scheme_setup.hpp"

namespace crater {

namespace {

// Along one axis, for every cell k the halves nearest its lower and upper vertex: their
// weight (r dr in r-z along the first axis, the length otherwise) and their centroid.
struct Halves {
  std::vector<double> w_lo, w_hi, c_lo, c_hi;
};

Halves halves(const Grid& g, int axis) {
  const bool radial = axis == 0 && g.axisymmetric();
  const double h = g.h(axis);
  Halves out;
  auto add = [&](double a, double b, std::vector<double>& w, std::vector<double>& c) {
    if (radial) {
      w.push_back(0.5 * (b * b - a * a));
      c.push_back((2.0 / 3.0) * (b * b * b - a * a * a) / (b * b - a * a));  // int r^2 dr / int r dr
    } else {
      w.push_back(b - a);
      c.push_back(0.5 * (a + b));
    }
  };
  for (int k = 0; k < g.cells[axis]; ++k) {
    const double a = g.lower[axis] + k * h, m = a + 0.5 * h, b = a + h;
    add(a, m, out.w_lo, out.c_lo);
    add(m, b, out.w_hi, out.c_hi);
  }
  return out;
}

// The 4-connected pieces of the interior cells where inside[i + nx j]: a label per cell
// (-1 outside), the labels 0..count-1.
int label_pieces(const std::vector<char>& inside, int nx, int ny, std::vector<int>& label) {
  label.assign(inside.size(), -1);
  int count = 0;
  std::vector<int> stack;
  for (int start = 0; start < nx * ny; ++start) {
    if (!inside[std::size_t(start)] || label[std::size_t(start)] >= 0) continue;
    label[std::size_t(start)] = count;
    stack.push_back(start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int i = c % nx, j = c / nx;
      const int next[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[0] >= nx || n[1] < 0 || n[1] >= ny) continue;  // nothing across the axis or a side
        const int d = n[0] + nx * n[1];
        if (inside[std::size_t(d)] && label[std::size_t(d)] < 0) label[std::size_t(d)] = count, stack.push_back(d);
      }
    }
    ++count;
  }
  return count;
}

}  // namespace

std::vector<Fragment> fragments_of(const RunState& s) {
  std::vector<Fragment> out;
  auto model = multimaterial::multi_model(s);
  if (!model) return out;
  const Grid& g = s.grid();
  const int nx = g.cells[0], ny = g.cells[1];
  const double factor = g.axisymmetric() ? 2.0 * M_PI : 1.0;
  const Halves hx = halves(g, 0), hy = halves(g, 1);
  for (std::size_t b = 0; b < s.scene.bodies.size() && b < s.levelsets.size(); ++b) {
    const multimaterial::Material* mat = nullptr;
    for (const auto& m : model->materials())
      if (std::find(m.bodies.begin(), m.bodies.end(), int(b)) != m.bodies.end()) mat = &m;
    if (!mat) continue;
    const auto& U = mat->solver->vertices().U;
    const std::vector<double>& phi = s.levelsets[b];
    std::vector<char> inside(std::size_t(nx) * ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) inside[std::size_t(i + nx * j)] = phi[g.cell(i, j)] < 0.0;
    std::vector<int> label;
    const int count = label_pieces(inside, nx, ny, label);
    std::vector<Fragment> pieces(static_cast<std::size_t>(count));
    for (auto& p : pieces) p.body = s.scene.bodies[b].name, p.lower = 1e300, p.upper = -1e300;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int l = label[std::size_t(i + nx * j)];
        if (l < 0) continue;
        Fragment& f = pieces[std::size_t(l)];
        ++f.cells;
        f.lower = std::min(f.lower, g.yn(j));
        f.upper = std::max(f.upper, g.yn(j + 1));
        for (int a = 0; a < 2; ++a)
          for (int c = 0; c < 2; ++c) {
            const double w = factor * (a ? hx.w_hi : hx.w_lo)[std::size_t(i)] * (c ? hy.w_hi : hy.w_lo)[std::size_t(j)];
            const double x = (a ? hx.c_hi : hx.c_lo)[std::size_t(i)], y = (c ? hy.c_hi : hy.c_lo)[std::size_t(j)];
            const std::size_t p = g.node(i + a, j + c);
            const double rho = U[0][p], mu = U[1][p], mv = U[2][p];
            f.volume_m3 += w;
            f.mass_kg += w * rho;
            f.momentum[0] += w * mu;
            f.momentum[1] += w * mv;
            if (rho > 0) f.kinetic_j += w * 0.5 * (mu * mu + mv * mv) / rho;
            f.centre[0] += w * rho * x;
            f.centre[1] += w * rho * y;
          }
      }
    for (auto& f : pieces) {
      for (int a = 0; a < 2; ++a) {
        f.centre[a] = f.mass_kg != 0 ? f.centre[a] / f.mass_kg : NAN;
        f.velocity[a] = f.mass_kg != 0 ? f.momentum[a] / f.mass_kg : NAN;
      }
      out.push_back(f);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Fragment& a, const Fragment& b) {
    return a.body != b.body ? a.body < b.body : a.mass_kg > b.mass_kg;
  });
  return out;
}

std::vector<BodyBudget> body_budgets(const RunState& s) {
  std::vector<BodyBudget> out;
  auto model = multimaterial::multi_model(s);
  if (!model) return out;
  const Grid& g = s.grid();
  // The bodies' vertex level sets of the fronts, as the step projects them (no material's
  // own level set changes: the list of materials passed is empty).
  multimaterial::LevelSets sets(s.scene, g, multimaterial::SideRules::of(scheme_boundaries(s.scene)));
  std::vector<multimaterial::Material> none;
  sets.project(s.fronts, none);
  const double factor = g.axisymmetric() ? 2.0 * M_PI : 1.0;
  for (std::size_t b = 0; b < s.scene.bodies.size(); ++b)
    for (const auto& m : model->materials())
      if (std::find(m.bodies.begin(), m.bodies.end(), int(b)) != m.bodies.end()) {
        const auto budget = multimaterial::budget_of(g, m, sets.body(int(b)), kHeavisideWidthCells * g.hmin());
        out.push_back({s.scene.bodies[b].name, factor * budget.mass, factor * budget.volume});
      }
  return out;
}

Json fragments_json(const RunState& s) {
  const auto pieces = fragments_of(s);
  const auto budgets = body_budgets(s);
  const bool rz = s.grid().axisymmetric();
  Json j = Json::object(), per_body = Json::object(), list = Json::array();
  std::map<std::string, std::size_t> counts;
  std::map<std::string, double> mass, volume;
  for (const auto& f : pieces) {
    ++counts[f.body], mass[f.body] += f.mass_kg, volume[f.body] += f.volume_m3;
    Json one = Json::object();
    one["body"] = f.body;
    one["cells"] = f.cells;
    one["mass_kg"] = f.mass_kg;
    one["volume_m3"] = f.volume_m3;
    one[rz ? "r_mm" : "x_mm"] = 1e3 * f.centre[0];
    one[rz ? "z_mm" : "y_mm"] = 1e3 * f.centre[1];
    one["u_m_s"] = f.velocity[0];
    one["v_m_s"] = f.velocity[1];
    one["kinetic_energy_J"] = f.kinetic_j;
    one[rz ? "z_min_mm" : "y_min_mm"] = 1e3 * f.lower;
    one[rz ? "z_max_mm" : "y_max_mm"] = 1e3 * f.upper;
    list.push(one);
  }
  for (const auto& body : s.scene.bodies) {
    Json b = Json::object();
    b["count"] = counts[body.name];
    b["mass_kg"] = mass[body.name];
    b["volume_m3"] = volume[body.name];
    for (const auto& bb : budgets)
      if (bb.body == body.name) b["budget_mass_kg"] = bb.mass_kg, b["budget_volume_m3"] = bb.volume_m3;
    per_body[body.name] = b;
  }
  j["time_s"] = s.header.time;
  j["count"] = pieces.size();
  j["per_body"] = per_body;
  j["list"] = list;
  return j;
}

}  // namespace crater
