// crater-post: checkpoints -> ParaView files, metrics, plots.
//   crater-post RUN_DIR [RUN_DIR ...] [-o OUT] [--case NAME] [--metrics NAME] [--reference FILE]
//               [--no-vtk] [--raw] [--no-plot] [-q]
//     one RUN_DIR per resolution; summary.json gets one level each, the finest level
//     gets the ParaView files (OUT/paraview/NAME.pvd), history.csv and the plots;
//     multimaterial runs: cracks.csv and crack_summary.csv (postprocess/crack_files.hpp);
//     --raw adds the CE/SE unknowns as stored to the .vti files.
//     Multimaterial runs: the materials' budgets per level and OUT/budget.csv, and the
//     figures of a metrics family (--metrics, postprocess/metrics/case_metrics.hpp).
//   crater-post --verify FILE.h5 [...]   reads every dataset (checksums), exit 0 or 2.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/program.hpp"
#include "core/errors.hpp"
#include "core/json.hpp"
#include "core/run_state.hpp"
#include "postprocess/crack_files.hpp"
#include "postprocess/metrics/case_metrics.hpp"
#include "postprocess/run_folder.hpp"
#include "postprocess/vtk_export.hpp"
#include "postprocess/mode_metrics.hpp"
#include "solve/modes.hpp"
#include "solve/multimaterial/multimaterial_model.hpp"

using namespace crater;
namespace fs = std::filesystem;

namespace {

struct Options {
  std::vector<std::string> inputs;
  std::string out;
  std::string case_name;
  MetricsRequest metrics;
  bool vtk = true, plot = true, quiet = false, verify = false, raw = false;
};

void usage(FILE* out) {
  std::fprintf(out,
               "usage: crater-post RUN_DIR [RUN_DIR ...] [-o OUT] [--case NAME] [--metrics NAME] [--reference FILE]\n"
               "                   [--no-vtk] [--raw] [--no-plot] [-q]\n"
               "       crater-post --verify CHECKPOINT [...]\n"
               "  --metrics NAME    figures of a multimaterial case:");
  for (const auto& f : metrics_families()) std::fprintf(out, " %s", f.c_str());
  std::fprintf(out, "\n  --reference FILE  a TOML file of what the case is compared with (measured figures)\n"
                    "  --raw             the CE/SE unknowns as stored, beside the physical fields, in the .vti files\n");
}

// The metric families of the run's mode (solve/modes.hpp, postprocess/mode_metrics.hpp).
std::vector<std::unique_ptr<ModeMetrics>> families_of(const Mode& mode, const Options& o) {
  std::vector<std::unique_ptr<ModeMetrics>> out;
  for (const auto& f : mode.post) out.push_back(make_mode_metrics(f, o.metrics, o.out));
  return out;
}

// ParaView files, history.csv and plots of one run folder.
void export_finest(const RunFolder& run, const Options& o, const std::string& name,
                   const std::vector<std::unique_ptr<ModeMetrics>>& families) {
  const std::string pv = o.out + "/paraview";
  fs::create_directories(pv);
  std::vector<PvdEntry> pvd;
  // history.csv: one row per checkpoint (per body for the fronts), from the first family
  // that writes one.
  const ModeMetrics* history = nullptr;
  for (const auto& f : families)
    if (!history && !f->history_header().empty()) history = f.get();
  std::ostringstream hist;
  hist.precision(12);
  if (history) hist << history->history_header();
  std::unique_ptr<RunState> first;
  CrackSeries cracks(o.vtk ? pv : "", name);
  bool crack_tables = false;  // multimaterial runs (the mode whose solver grows cracks)
  for (const auto& path : run.checkpoints) {
    auto now = std::make_unique<RunState>(load_run_state(path, attach_mode));
    if (!first) first = std::move(now);  // the first checkpoint, read once, kept for the history
    RunState& s = now ? *now : *first;
    std::string stem = fs::path(path).stem().string();
    if (o.vtk) {
      VtiExtras extras;
      for (const auto& f : families)
        if (f->vtk_fields(s, extras)) break;
      write_vti(pv + "/" + name + "_" + stem + ".vti", s, extras, o.raw);
      write_fronts_vtu(pv + "/" + name + "_" + stem + "_fronts.vtu", s);
      pvd.push_back({s.header.time, 0, name + "_" + stem + ".vti"});
      pvd.push_back({s.header.time, 1, name + "_" + stem + "_fronts.vtu"});
    }
    cracks.add(s, stem, pvd);
    crack_tables = crack_tables || multimaterial::multi_model(s) != nullptr;
    if (o.vtk) write_pvd(pv + "/" + name + ".pvd", pvd);  // valid after every write
    if (history) history->history_rows(s, *first, hist);
  }
  write_text_atomic(o.out + "/history.csv", hist.str());
  if (crack_tables) cracks.write_tables(o.out);
  if (o.plot && o.vtk) {
    // The plot reads the fronts crater-post just wrote (through meshio), the grid's box
    // and each file's time from here.
    const Grid& g = first->grid();
    char box[160];
    std::snprintf(box, sizeof box, " --box %.17g %.17g %.17g %.17g", g.lower[0], g.upper[0], g.lower[1], g.upper[1]);
    std::string cmd = "/usr/bin/python3 " + std::string(CRATER_SOURCE_DIR) + "/postprocess/plots/fronts.py -o '" +
                      o.out + "/fronts.png' --title '" + name + "'" + box;
    for (const auto& e : pvd)
      if (e.part == 1) {
        char t[40];
        std::snprintf(t, sizeof t, "%.9g", e.time);
        cmd += std::string(" --frame ") + t + " '" + pv + "/" + e.file + "'";
      }
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "crater-post: warning: the fronts plot failed\n");
  }
}

int post(const Options& o0) {
  Options o = o0;
  std::vector<RunFolder> runs;
  for (const auto& d : o.inputs) runs.push_back(scan_run_folder(d));
  // Levels ordered coarse to fine.
  std::vector<std::pair<long long, RunState>> finals;
  for (const auto& r : runs) {
    RunState s = load_run_state(r.checkpoints.back(), attach_mode);
    long long cells = (long long)s.grid().cells[0] * s.grid().cells[1];
    finals.emplace_back(cells, std::move(s));
  }
  std::vector<std::size_t> order(runs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return finals[a].first < finals[b].first; });
  const RunState& finest = finals[order.back()].second;
  const std::string name = o.case_name.empty() ? finest.scene.name : o.case_name;
  if (o.out.empty()) o.out = "runs/" + name;
  const Mode& mode = mode_of(finest.scene);
  for (const auto& [k, s] : finals)
    if (s.scene.solver.mode != finest.scene.solver.mode)
      throw InputError(s.scene.path + ": a level of mode " + s.scene.solver.mode + " among levels of mode " + mode.name);
  // Checked before the output folder is made: bad input leaves nothing behind.
  const std::string run_mode = runs[order.back()].dir + " (mode " + finest.scene.solver.mode + ")";
  if (!mode.case_metrics && !o.metrics.family.empty())
    throw InputError("--metrics " + o.metrics.family + ": needs a multimaterial run, not " + run_mode);
  if (!mode.case_metrics && !o.metrics.reference.empty())
    throw InputError("--reference " + o.metrics.reference + ": needs a multimaterial run, not " + run_mode);
  fs::create_directories(o.out);
  auto families = families_of(mode, o);

  Json summary = Json::object();
  summary["case"] = name;
  Json levels = Json::array();
  for (std::size_t k : order) {
    const RunState& s = finals[k].second;
    const Grid& g = s.grid();
    Json lv = Json::object();
    lv["cells"] = std::vector<int>{g.cells[0], g.cells[1]};
    lv["h"] = g.h(0);
    lv["steps"] = runs[k].steps;
    lv["wall_s"] = runs[k].wall_s;
    // The paper's cost measure (its 6951 s of interface tracking for the spall case) and the
    // crack growth's, as shares of the solver's wall time.
    lv["interface_tracking_s"] = runs[k].interface_tracking_s;
    lv["interface_tracking_share_pct"] = runs[k].wall_s > 0 ? 100.0 * runs[k].interface_tracking_s / runs[k].wall_s : 0.0;
    lv["crack_s"] = runs[k].crack_s;
    lv["crack_share_pct"] = runs[k].wall_s > 0 ? 100.0 * runs[k].crack_s / runs[k].wall_s : 0.0;
    lv["cell_updates_per_s"] = runs[k].wall_s > 0 ? double(runs[k].steps) * finals[k].first / runs[k].wall_s : 0.0;
    lv["time"] = s.header.time;
    lv["checkpoint"] = runs[k].checkpoints.back();
    RunState first = load_run_state(runs[k].checkpoints.front(), attach_mode);
    Json metrics = Json::object();
    std::string line;
    for (auto& f : families) {
      f->level(metrics, runs[k], s, first);
      line += f->level_line(s, first);
    }
    for (auto& f : families) line += f->level_metrics_line(metrics);
    lv["metrics"] = metrics;
    levels.push(lv);
    if (!o.quiet)
      std::printf("crater-post: %s %d x %d, t = %.6g s%s\n", name.c_str(), g.cells[0], g.cells[1], s.header.time,
                  line.c_str());
  }
  summary["levels"] = levels;
  Json ref = Json::object();
  ref["exact"] = "initial shape mapped by the exact flow map (translation, rotation; reversed fields at their return time)";
  ref["l1_error"] = "area of the symmetric difference between front and exact shape, divided by the exact length (Wu et al. 2014 eq. 32)";
  summary["reference"] = ref;
  for (const auto& f : families) f->finish(summary, finest);
  write_text_atomic(o.out + "/summary.json", summary.dump());
  export_finest(runs[order.back()], o, name, families);
  if (!o.quiet) std::printf("crater-post: wrote %s/summary.json, %s/paraview/%s.pvd, %s/history.csv\n", o.out.c_str(), o.out.c_str(), name.c_str(), o.out.c_str());
  return kExitOk;
}

int verify(const Options& o) {
  for (const auto& path : o.inputs) {
    RunState s = load_run_state(path, attach_mode);  // reads every dataset; Fletcher32 checks each
    if (!o.quiet) std::printf("crater-post: %s: verified (cycle %lld, t = %.6g s, %zu fields, %zu fronts)\n", path.c_str(), s.header.cycle, s.header.time, s.registry.entries().size(), s.fronts.size());
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  return run_program("crater-post", [&]() -> int {
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k];
      auto value = [&](const char* n) -> std::string {
        if (k + 1 >= argc) throw InputError(std::string() + n + " needs a value");
        return argv[++k];
      };
      if (a == "-h" || a == "--help") { usage(stdout); return kExitOk; }
      else if (a == "--verify") o.verify = true;
      else if (a == "-o") o.out = value("-o");
      else if (a == "--case") o.case_name = value("--case");
      else if (a == "--metrics") o.metrics.family = value("--metrics");
      else if (a == "--reference") o.metrics.reference = value("--reference");
      else if (a == "--no-vtk") o.vtk = false;
      else if (a == "--raw") o.raw = true;
      else if (a == "--no-plot") o.plot = false;
      else if (a == "-q") o.quiet = true;
      else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "' (see --help)");
      else o.inputs.push_back(a);
    }
    if (o.inputs.empty()) throw InputError("no run folder or checkpoint given (see --help)");
    return o.verify ? verify(o) : post(o);
  });
}
