#include "postprocess/mode_metrics.hpp"

#include <cstdio>
#include <limits>

#include "core/errors.hpp"
#include "postprocess/hydro_metrics.hpp"
#include "postprocess/kinematic_metrics.hpp"
#include "postprocess/multimaterial_fields.hpp"

namespace crater {

namespace {

Json body_json(const BodyMetrics& m) {
  Json j = Json::object();
  j["markers"] = m.markers;
  j["front_length"] = m.front_length;
  j["area_polygon"] = m.area_polygon;
  j["area_levelset"] = m.area_levelset;
  j["area_exact"] = m.area_exact;
  j["area_loss_pct"] = m.area_loss_pct;
  j["area_loss_levelset_pct"] = m.area_loss_levelset_pct;
  if (m.exact_shape_known) {
    j["l1_error"] = m.l1_error;
    j["exact_length"] = m.exact_length;
  }
  return j;
}

class FrontsMetrics final : public ModeMetrics {
 public:
  std::string history_header() const override {
    return "time,cycle,body,markers,front_length,area_polygon,area_levelset,area_loss_pct,l1_error\n";
  }
  void history_rows(const RunState& s, const RunState&, std::ostream& hist) const override {
    for (const auto& m : kinematic_metrics(s))
      hist << s.header.time << "," << s.header.cycle << "," << m.body << "," << m.markers << "," << m.front_length
           << "," << m.area_polygon << "," << m.area_levelset << "," << m.area_loss_pct << ","
           << (m.exact_shape_known ? std::to_string(m.l1_error) : std::string("")) << "\n";
  }
  // The area change against the run's own first checkpoint: what the tracking lost,
  // apart from the polygon's initial approximation of the exact shape.
  void level(Json& metrics, const RunFolder&, const RunState& last, const RunState& first) override {
    auto m0 = kinematic_metrics(first);
    auto ms = kinematic_metrics(last);
    for (std::size_t b = 0; b < ms.size(); ++b) {
      Json mj = body_json(ms[b]);
      if (m0[b].area_polygon != 0)
        mj["area_change_pct"] = (ms[b].area_polygon - m0[b].area_polygon) / m0[b].area_polygon * 100.0;
      metrics[ms[b].body] = mj;
    }
  }
  std::string level_line(const RunState& last, const RunState&) const override {
    // A multimaterial body's area changes with the flow (compression, what leaves the grid):
    // its figures stay in summary.json, and the line gives the budgets' residuals instead
    // (MaterialsMetrics).
    if (last.scene.solver.mode == "multimaterial") return "";
    std::string out = ":";
    char buf[256];
    for (const auto& m : kinematic_metrics(last)) {
      std::snprintf(buf, sizeof buf, " %s area loss %.4g %% (level set %.4g %%)", m.body.c_str(), m.area_loss_pct,
                    m.area_loss_levelset_pct);
      out += buf;
      if (m.exact_shape_known) {
        std::snprintf(buf, sizeof buf, ", L1 %.4g", m.l1_error);
        out += buf;
      }
    }
    return out;
  }
};

class HydroMetrics final : public ModeMetrics {
 public:
  explicit HydroMetrics(std::string out) : out_(std::move(out)) {}
  bool vtk_fields(RunState& s, VtiExtras& out) const override {
    out = VtiExtras{hydro_primitives(s), {}};
    return true;
  }
  std::string history_header() const override { return "time,cycle,total_mass,total_energy,min_rho,min_p,max_p\n"; }
  void history_rows(const RunState& s, const RunState& first, std::ostream& hist) const override {
    Json m = hydro_metrics(s, first);
    hist << s.header.time << "," << s.header.cycle << "," << m["total_rho"].number() << "," << m["total_E"].number()
         << "," << m["min_rho"].number() << "," << m["min_p"].number() << "," << m["max_p"].number() << "\n";
  }
  void level(Json& metrics, const RunFolder&, const RunState& last, const RunState& first) override {
    metrics = hydro_metrics(last, first);
  }
  std::string level_line(const RunState& last, const RunState& first) const override {
    Json hm = hydro_metrics(last, first);
    char buf[160];
    std::snprintf(buf, sizeof buf, ": mass change %.3e, energy change %.3e (relative)", hm["mass_change_rel"].number(),
                  hm["energy_change_rel"].number());
    return buf;
  }
  void finish(Json&, const RunState& finest) const override { write_profile_csv(out_ + "/profile.csv", finest); }

 private:
  std::string out_;
};

class MaterialsMetrics final : public ModeMetrics {
 public:
  MaterialsMetrics(const MetricsRequest& request, const std::string& out) : metrics_(request, out) {}
  bool vtk_fields(RunState& s, VtiExtras& out) const override {
    out = multimaterial_fields(s);
    return true;
  }
  void level(Json& metrics, const RunFolder& run, const RunState& last, const RunState&) override {
    metrics_.add_level(metrics, run, last);
  }
  void finish(Json& summary, const RunState&) const override { metrics_.finish(summary); }
  // The budgets' residuals (start = now + outflow + walls + error) and what left the grid.
  std::string level_metrics_line(const Json& metrics) const override {
    const Json* c = metrics.find("conservation");
    if (!c) return "";
    auto num = [](const Json* j, const char* k) {
      const Json* v = j ? j->find(k) : nullptr;
      return v ? v->number() : std::numeric_limits<double>::quiet_NaN();
    };
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "; budget error (what left counted): mass %.2g %%, energy %.2g %% (largest %.2g %%), axial momentum %.2g %%",
                  num(c, "mass_pct"), num(c, "energy_pct"), num(c, "energy_pct_max_abs"), num(c, "momentum_z_pct"));
    std::string out = buf;
    const Json* bo = metrics.find("boundary_outflow");
    const Json* total = bo ? bo->find("total") : nullptr;
    const double m_out = num(total, "mass_kg");
    if (m_out > 0.0) {
      std::snprintf(buf, sizeof buf, "; out of the grid %.4g g, %.4g J", 1e3 * m_out, num(total, "energy_j"));
      out += buf;
    }
    return out;
  }

 private:
  CaseMetrics metrics_;
};

}  // namespace

bool has_mode_metrics(const std::string& family) {
  return family == "fronts" || family == "hydro" || family == "materials";
}

std::unique_ptr<ModeMetrics> make_mode_metrics(const std::string& family, const MetricsRequest& request,
                                               const std::string& out) {
  if (family == "fronts") return std::make_unique<FrontsMetrics>();
  if (family == "hydro") return std::make_unique<HydroMetrics>(out);
  if (family == "materials") return std::make_unique<MaterialsMetrics>(request, out);
  throw RunError("crater-post: no metric family '" + family + "' (solve/modes.cpp names it)");
}

}  // namespace crater
