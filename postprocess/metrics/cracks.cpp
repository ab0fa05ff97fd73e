#include "postprocess/metrics/cracks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/levelset.hpp"

namespace crater {

int crack_number(const std::string& name) {
  const std::string tag = ".crack";
  const auto p = name.rfind(tag);
  if (p == std::string::npos) return -1;
  const std::string digits = name.substr(p + tag.size());
  if (digits.empty() || digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::atoi(digits.c_str());
}

namespace {

// Whether the edge (a, b) runs along a side of the grid's box.
bool along_side(const Grid& g, double xa, double ya, double xb, double yb) {
  const double tol = 1e-9 * g.hmin();
  auto on = [tol](double u, double v, double bound) { return std::fabs(u - bound) <= tol && std::fabs(v - bound) <= tol; };
  return on(xa, xb, g.lower[0]) || on(xa, xb, g.upper[0]) || on(ya, yb, g.lower[1]) || on(ya, yb, g.upper[1]);
}

}  // namespace

CrackFigures crack_figures(const Front& f, const Grid& g) {
  CrackFigures c;
  c.name = f.name;
  c.body = f.body;
  c.id = crack_number(f.name);
  c.markers = f.size();
  c.nucleation_time_s = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [name, values] : f.attributes)
    if (name == "nucleation_time")
      for (double t : values)
        if (std::isfinite(t) && !(t >= c.nucleation_time_s)) c.nucleation_time_s = t;
  std::vector<double> x = f.x, y = f.y;
  clip_to_grid_box(g, x, y);
  const std::size_t n = x.size();
  double perimeter = 0, twice_area = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    twice_area += x[k] * y[l] - x[l] * y[k];
    if (!along_side(g, x[k], y[k], x[l], y[l])) perimeter += std::hypot(x[l] - x[k], y[l] - y[k]);
  }
  c.length_m = 0.5 * perimeter;
  c.area_m2 = 0.5 * twice_area;
  c.opening_m = c.length_m > 0 ? c.area_m2 / c.length_m : 0.0;
  c.self_crossings = crater::self_crossings(f);
  return c;
}

std::vector<CrackFigures> cracks_of(const RunState& s) {
  std::vector<CrackFigures> out;
  for (std::size_t k = 0; k < s.fronts.size(); ++k)
    if (s.fronts[k].crack) {
      out.push_back(crack_figures(s.fronts[k], s.grid()));
      out.back().front = k;
    }
  return out;
}

Json cracks_json(const RunState& s) {
  const auto cracks = cracks_of(s);
  Json j = Json::object(), list = Json::array();
  double total = 0;
  long crossings = 0;
  for (const auto& c : cracks) {
    Json one = Json::object();
    one["name"] = c.name;
    one["body"] = c.body;
    one["id"] = c.id;
    one["markers"] = c.markers;
    one["length_mm"] = 1e3 * c.length_m;
    one["opening_mm"] = 1e3 * c.opening_m;
    one["area_mm2"] = 1e6 * c.area_m2;
    one["nucleation_time_us"] = 1e6 * c.nucleation_time_s;  // null where unknown (NaN)
    one["self_crossings"] = c.self_crossings;
    list.push(one);
    total += c.length_m;
    crossings += c.self_crossings;
  }
  j["time_s"] = s.header.time;
  j["count"] = cracks.size();
  j["total_length_mm"] = 1e3 * total;
  j["self_crossings"] = crossings;
  j["list"] = list;
  return j;
}

}  // namespace crater
