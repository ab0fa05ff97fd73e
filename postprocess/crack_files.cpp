#include "postprocess/crack_files.hpp"

#include "postprocess/metrics/fragments.hpp"

#include <cstdio>

#include "core/json.hpp"
#include "postprocess/metrics/cracks.hpp"

namespace crater {

CrackSeries::CrackSeries(std::string pv_dir, std::string name) : pv_dir_(std::move(pv_dir)), name_(std::move(name)) {}

void CrackSeries::add(const RunState& s, const std::string& stem, std::vector<PvdEntry>& pvd) {
  const auto cracks = cracks_of(s);
  char buf[320];
  for (const auto& c : cracks) {
    const Front& f = s.fronts[c.front];
    for (std::size_t k = 0; k < f.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.17g,%s,%s,%zu,%.17g,%.17g\n", s.header.time, c.name.c_str(), c.body.c_str(), k,
                    f.x[k], f.y[k]);
      markers_ << buf;
    }
    std::snprintf(buf, sizeof buf, "%.17g,%s,%s,%zu,%.17g,%.17g,%.17g,%.17g,%ld\n", s.header.time, c.name.c_str(),
                  c.body.c_str(), c.markers, c.length_m, c.opening_m, c.area_m2, c.nucleation_time_s, c.self_crossings);
    summary_ << buf;
  }
  // The pieces of every body (fragments.hpp): a scab, a plug, a fragment as it comes off
  // and flies; a piece's number is its rank by mass within its body at that time.
  std::string last_body;
  int rank = 0;
  for (const auto& f : fragments_of(s)) {
    rank = f.body == last_body ? rank + 1 : 0;
    last_body = f.body;
    std::snprintf(buf, sizeof buf, "%.17g,%s,%d,%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.header.time,
                  f.body.c_str(), rank, f.cells, f.mass_kg, f.centre[0], f.centre[1], f.velocity[0], f.velocity[1],
                  f.kinetic_j, f.lower, f.upper);
    fragments_ << buf;
  }
  if (pv_dir_.empty()) return;
  auto file = [&](const std::string& st) { return name_ + "_" + st + "_cracks.vtp"; };
  if (!any_ && cracks.empty()) {
    earlier_.push_back({s.header.time, stem});
    return;
  }
  if (!any_) {
    any_ = true;
    for (const auto& [t, st] : earlier_) {
      RunState none;  // no fronts: an empty file
      none.header.time = t;
      write_cracks_vtp(pv_dir_ + "/" + file(st), none, {});
      pvd.push_back({t, 2, file(st)});
    }
  }
  write_cracks_vtp(pv_dir_ + "/" + file(stem), s, cracks);
  pvd.push_back({s.header.time, 2, file(stem)});
}

void CrackSeries::write_tables(const std::string& out) const {
  write_text_atomic(out + "/cracks.csv", "time_s,crack,body,k,x_m,y_m\n" + markers_.str());
  write_text_atomic(out + "/crack_summary.csv",
                    "time_s,crack,body,markers,length_m,opening_m,area_m2,nucleation_time_s,self_crossings\n" + summary_.str());
  write_text_atomic(out + "/fragments.csv",
                    "time_s,body,piece,cells,mass_kg,centre_x_m,centre_y_m,u_m_s,v_m_s,kinetic_energy_J,lower_m,upper_m\n" +
                        fragments_.str());
}

}  // namespace crater
