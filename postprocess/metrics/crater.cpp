#include "postprocess/metrics/crater.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/errors.hpp"
#include "core/json.hpp"
#include "solve/materials/registry.hpp"

namespace crater {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Target {
  const BodySpec* body = nullptr;
  int index = -1;            // in scene.bodies (its level set)
  const Front* outline = nullptr;
  std::vector<const Front*> cracks;
};

Target find_target(const RunState& s) {
  Target t;
  for (std::size_t b = 0; b < s.scene.bodies.size(); ++b)
    if (s.scene.bodies[b].name == "target") t.body = &s.scene.bodies[b], t.index = int(b);
  if (!t.body) throw InputError(s.scene.path + ": --metrics spall needs a body 'target'");
  if (t.body->shape != "box") throw InputError(s.scene.path + ": --metrics spall: the target is not a box");
  // The outline: the target's largest front that is not a crack (fragments may add others).
  for (const auto& f : s.fronts) {
    if (f.body != t.body->name || f.size() == 0) continue;
    if (f.crack) {
      t.cracks.push_back(&f);
    } else if (!t.outline || f.size() > t.outline->size()) {
      t.outline = &f;
    }
  }
  if (!t.outline) throw InputError(s.scene.path + ": --metrics spall: the target has no front");
  return t;
}

// The outline's markers in order from its upper end on the axis out to its largest radius
// (struck face), and from its lower end likewise (rear face): each walk stops at the first
// marker within `tol` of the largest radius (the plate's side, or the grid's open side it
// runs along). An outline that does not end on the axis (a closed loop) is started at its
// markers nearest the axis, the struck face being the way round that stays higher.
void split_faces(const Front& f, double tol, std::vector<std::size_t>& struck, std::vector<std::size_t>& rear) {
  const std::size_t n = f.size();
  const double xmax = *std::max_element(f.x.begin(), f.x.end());
  auto walk = [&](std::size_t from, int dir, bool wrap) {
    std::vector<std::size_t> out;
    for (std::size_t k = from, m = 0; m < n; ++m) {
      out.push_back(k);
      if (f.x[k] >= xmax - tol) break;
      if (!wrap && ((dir > 0 && k + 1 == n) || (dir < 0 && k == 0))) break;
      k = dir > 0 ? (k + 1) % n : (k + n - 1) % n;
    }
    return out;
  };
  if (f.ends_on_axis && !f.closed) {
    std::vector<std::size_t> a = walk(0, +1, false), b = walk(n - 1, -1, false);
    const bool first_is_top = f.y.front() > f.y.back();
    struck = first_is_top ? a : b;
    rear = first_is_top ? b : a;
    return;
  }
  std::size_t top = 0, bottom = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (f.x[k] < f.x[top] - 1e-12 || (std::fabs(f.x[k] - f.x[top]) <= 1e-12 && f.y[k] > f.y[top])) top = k;
    if (f.x[k] < f.x[bottom] - 1e-12 || (std::fabs(f.x[k] - f.x[bottom]) <= 1e-12 && f.y[k] < f.y[bottom])) bottom = k;
  }
  const std::vector<std::size_t> up = walk(top, +1, true), down = walk(top, -1, true);
  auto mean_y = [&](const std::vector<std::size_t>& v) {
    double sum = 0;
    for (auto k : v) sum += f.y[k];
    return v.empty() ? 0.0 : sum / double(v.size());
  };
  const bool up_is_struck = mean_y(up) >= mean_y(down);
  struck = up_is_struck ? up : down;
  rear = walk(bottom, up_is_struck ? -1 : +1, true);
}

// Height of the outline part `idx` where it crosses the axis (its first marker if that
// lies within `tol` of the axis).
double axis_height(const Front& f, const std::vector<std::size_t>& idx, double tol) {
  if (idx.empty() || f.x[idx.front()] > tol) return kNaN;
  return f.y[idx.front()];
}

// How far a face's axis end may lie off the axis for its height to stand for the axis's:
// the face is flat at the axis (dz/dr = 0 by symmetry), so the height at r differs by about
// r^2 / (2 R) for a floor of curvature radius R (the spall scene's ends lie 3-6 cells off,
// 0.18-0.56 mm, on a floor of R ~ 5 mm: under 0.03 mm).
constexpr double kAxisEndCells = 10.0;

// The failed vertices of the target's material inside the body (r, z), from its porosity
// and damage fields and the critical values of its models.
std::vector<std::array<double, 2>> failed_vertices(const RunState& s, const Target& t) {
  std::vector<std::array<double, 2>> out;
  const MaterialSpec* spec = s.scene.material(t.body->material);
  if (!spec) return out;
  const auto models = materials::parse_material_models(t.body->material, spec->text);
  const std::string base = "materials/" + t.body->material + "/";
  const FieldEntry* xi = models.void_model ? s.registry.find(base + "xi") : nullptr;
  const FieldEntry* D = models.damage_model ? s.registry.find(base + "D") : nullptr;
  if ((!xi || !xi->data) && (!D || !D->data)) return out;
  const Grid& g = s.grid();
  if (t.index < 0 || std::size_t(t.index) >= s.levelsets.size()) return out;
  const std::vector<double>& phi = s.levelsets[std::size_t(t.index)];
  for (int j = 0; j <= g.cells[1]; ++j)
    for (int i = 0; i <= g.cells[0]; ++i) {
      // Inside the body: the mean level set of the four cells around the vertex.
      const double p = 0.25 * (phi[g.cell(i - 1, j - 1)] + phi[g.cell(i, j - 1)] + phi[g.cell(i - 1, j)] +
                               phi[g.cell(i, j)]);
      if (!(p < 0.0)) continue;
      const std::size_t q = g.node(i, j);
      const bool fx = xi && xi->data && (*xi->data)[q] >= models.void_model->critical();
      const bool fd = D && D->data && (*D->data)[q] >= models.damage_model->critical();
      if (fx || fd) out.push_back({g.xn(i), g.yn(j)});
    }
  return out;
}

// The target's outline, its cracks and its failed vertices, and the other bodies' fronts
// (mm): part,index,r_mm,z_mm.
void write_geometry_csv(const std::string& path, const RunState& s, const Target& t,
                        const std::vector<std::array<double, 2>>& failed) {
  std::string text = "part,index,r_mm,z_mm\n";
  char buf[96];
  auto put = [&](const std::string& part, std::size_t k, double r, double z) {
    std::snprintf(buf, sizeof buf, ",%zu,%.6f,%.6f\n", k, r * 1e3, z * 1e3);
    text += part + buf;
  };
  for (std::size_t k = 0; k < t.outline->size(); ++k) put("outline", k, t.outline->x[k], t.outline->y[k]);
  for (std::size_t c = 0; c < t.cracks.size(); ++c)
    for (std::size_t k = 0; k < t.cracks[c]->size(); ++k)
      put("crack" + std::to_string(c), k, t.cracks[c]->x[k], t.cracks[c]->y[k]);
  for (std::size_t k = 0; k < failed.size(); ++k) put("failed", k, failed[k][0], failed[k][1]);
  for (const auto& f : s.fronts)  // the projectile's remains, for the picture
    if (f.body != t.body->name)
      for (std::size_t k = 0; k < f.size(); ++k) put("other:" + f.body, k, f.x[k], f.y[k]);
  write_text_atomic(path, text);
}


// Perforation: a target with no material anywhere on the axis (the level set's axis column
// of cells, inside where negative): a plate dished far below its rear face but still closed
// on the axis is not perforated.
bool perforated_on_axis(const RunState& s, const Target& t) {
  if (t.index < 0 || std::size_t(t.index) >= s.levelsets.size()) return false;
  const std::vector<double>& phi = s.levelsets[std::size_t(t.index)];
  const Grid& g = s.grid();
  for (int j = 0; j < g.cells[1]; ++j)
    if (phi[g.cell(0, j)] < 0.0) return false;
  return true;
}

// The hole's radius at height z: the smallest radius where the outline crosses z (nan where
// it does not).
double hole_radius_at(const Front& f, double z) {
  double r = kNaN;
  const std::size_t n = f.size();
  for (std::size_t k = 0; k < f.link_count(); ++k) {
    const std::size_t l = (k + 1) % n;
    const double y0 = f.y[k], y1 = f.y[l];
    if ((y0 - z) * (y1 - z) > 0.0 || y0 == y1) continue;
    const double x = f.x[k] + (z - y0) / (y1 - y0) * (f.x[l] - f.x[k]);
    if (!(x >= r)) r = x;
  }
  return r;
}

}  // namespace

MetricList crater_metrics(const RunState& s, const std::string& geometry_csv) {
  const Target t = find_target(s);
  const std::vector<std::array<double, 2>> failed = failed_vertices(s, t);
  if (!geometry_csv.empty()) write_geometry_csv(geometry_csv, s, t, failed);
  const Front& f = *t.outline;
  const double z_top = t.body->upper[1], z_rear = t.body->lower[1];
  const double h = s.grid().hmin();
  std::vector<std::size_t> struck, rear;
  split_faces(f, 0.5 * h, struck, rear);
  MetricList m;
  // Crater: depth, floor on the axis, radius where the struck face climbs back to z_top.
  double lowest = std::numeric_limits<double>::infinity();
  for (auto k : struck) lowest = std::min(lowest, f.y[k]);
  double radius = kNaN;
  bool below = false;
  std::size_t crossing = struck.size();
  for (std::size_t q = 0; q < struck.size(); ++q) {
    const std::size_t k = struck[q];
    if (f.y[k] < z_top) below = true;
    if (below && f.y[k] >= z_top && q > 0) {
      const std::size_t a = struck[q - 1];
      const double w = (z_top - f.y[a]) / (f.y[k] - f.y[a]);
      radius = f.x[a] + w * (f.x[k] - f.x[a]);
      crossing = q;
      break;
    }
  }
  double lip = kNaN, lip_r = kNaN;
  for (std::size_t q = crossing; q < struck.size(); ++q) {
    const std::size_t k = struck[q];
    if (!(f.y[k] <= lip)) lip = f.y[k], lip_r = f.x[k];
  }
  // A perforated plate has no crater floor: the struck face runs down the hole's wall and
  // over whatever the plate extrudes beyond its rear face, so the depth, the floor and the
  // rear bulge are not defined; the hole's radius is (narrowest across the plate's original
  // thickness, and at its two faces).
  const bool perforated = perforated_on_axis(s, t);
  double hole = kNaN;
  if (perforated) {
    constexpr int kLevels = 64;
    for (int k = 0; k <= kLevels; ++k) {
      const double r = hole_radius_at(f, z_rear + (z_top - z_rear) * k / kLevels);
      if (!(r >= hole)) hole = r;
    }
    lowest = kNaN;
  }
  // (the axis end of a cratered outline lies a few cells off the axis: the glass lens on the
  // axis above the floor; its height stands for the axis's, and how far off it lies is
  // reported)
  const double floor_axis = perforated ? kNaN : axis_height(f, struck, kAxisEndCells * h);
  m.add_flag("perforated", perforated);
  m.add("hole_radius_mm", 1e3 * hole);
  m.add("hole_radius_struck_face_mm", perforated ? 1e3 * hole_radius_at(f, z_top - 0.5 * h) : kNaN);
  m.add("hole_radius_rear_face_mm", perforated ? 1e3 * hole_radius_at(f, z_rear + 0.5 * h) : kNaN);
  m.add("struck_face_z_mm", 1e3 * z_top);
  m.add("rear_face_z_mm", 1e3 * z_rear);
  m.add("crater_depth_mm", 1e3 * (z_top - lowest));
  m.add("crater_floor_axis_mm", 1e3 * (z_top - floor_axis));
  m.add("crater_floor_axis_end_r_mm", struck.empty() || perforated ? kNaN : 1e3 * f.x[struck.front()]);
  m.add("crater_radius_mm", 1e3 * radius);
  m.add("crater_diameter_mm", 2e3 * radius);
  m.add("lip_height_mm", 1e3 * (lip - z_top));
  m.add("lip_radius_mm", 1e3 * lip_r);
  double rear_low = std::numeric_limits<double>::infinity();
  for (auto k : rear) rear_low = std::min(rear_low, f.y[k]);
  const double rear_axis = axis_height(f, rear, 1.5 * h);
  m.add("rear_bulge_mm", perforated ? kNaN : 1e3 * (z_rear - rear_low));
  m.add("rear_face_axis_mm", 1e3 * rear_axis);
  // Spall: the cracks' markers, else the failed vertices, below the struck face; above it
  // they are the lip's (its sheet fails in tension: the spall scene at 0.2 mm has 41 failed
  // vertices 2-4 mm above the face and none below, which a spall radius would have taken).
  std::vector<std::array<double, 2>> pts;
  long long lip_points = 0;
  auto keep = [&](double r, double z) {
    if (z < z_top) pts.push_back({std::max(r, 0.0), z});
    else ++lip_points;
  };
  for (const Front* c : t.cracks)
    for (std::size_t k = 0; k < c->size(); ++k) keep(c->x[k], c->y[k]);
  const bool from_cracks = !pts.empty() || lip_points > 0;
  if (!from_cracks)
    for (const auto& p : failed) keep(p[0], p[1]);
  double sr = kNaN, lo = kNaN, hi = kNaN;
  for (const auto& p : pts) {
    if (!(p[0] <= sr)) sr = p[0];
    if (p[0] <= 1.5 * h) {  // on the axis: the column of points within 1.5 cells of it
      if (!(p[1] >= lo)) lo = p[1];
      if (!(p[1] <= hi)) hi = p[1];
    }
  }
  m.add_flag("spall_found", !pts.empty());
  m.add_flag("spall_from_cracks", from_cracks);
  m.add("spall_radius_mm", 1e3 * sr);
  m.add("spall_layer_mm", 1e3 * (lo - rear_axis));
  m.add("ligament_mm", 1e3 * (floor_axis - hi));
  m.add("spall_opening_mm", 1e3 * (hi - lo));
  m.add_count("spall_points", (long long)pts.size());
  m.add_count("lip_failed_points", lip_points);
  m.add("end_time_s", s.header.time);
  return m;
}

}  // namespace crater
