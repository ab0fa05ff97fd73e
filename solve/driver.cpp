#include "solve/driver.hpp"
#include "solve/step_collapse.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "core/errors.hpp"
#include "core/json.hpp"
#include "core/run_state.hpp"
#include "solve/modes.hpp"
#include "solve/stepper.hpp"

namespace crater {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_signal(int sig) { g_stop_signal = sig; }

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// One line per crater-solve segment in <dir>/solve_log.jsonl (steps, wall time,
// throughput), for crater-post's cost figures. Wall times are kept out of the
// checkpoints, which a restart reproduces bit for bit.
void append_run_log(const std::string& dir, const std::string& from, long long cycle0,
                    const RunState& s, long long steps, double wall, const std::string& reason,
                    const std::vector<std::pair<std::string, double>>& groups) {
  const Grid& g = s.grid();
  Json j = Json::object();
  j["from"] = from;
  j["cycles"] = std::vector<long long>{cycle0, s.header.cycle};
  j["time"] = s.header.time;
  j["steps"] = steps;
  j["wall_s"] = wall;
  j["cells"] = std::vector<int>{g.cells[0], g.cells[1]};
  j["cell_updates_per_s"] = wall > 0 ? double(steps) * g.cells[0] * g.cells[1] / wall : 0.0;
  j["threads"] = omp_get_max_threads();
  j["stop"] = reason;
  for (const auto& [name, sec] : groups) j[name] = sec;
  std::FILE* f = std::fopen((dir + "/solve_log.jsonl").c_str(), "a");
  if (!f) return;  // the log is a convenience; the checkpoints are the product
  std::fputs(j.dump(0).c_str(), f);
  std::fclose(f);
}

}  // namespace

int run_solver(const SolveOptions& o) {
  namespace fs = std::filesystem;
  // 1. Read the checkpoint and the scene embedded in it.
  RunState s = load_run_state(o.checkpoint, attach_mode);
  const Scene& scene = s.scene;
  const Grid& g = scene.grid;
  const std::string out_dir = o.out_dir.empty()
      ? (fs::path(o.checkpoint).has_parent_path() ? fs::path(o.checkpoint).parent_path().string() : ".")
      : o.out_dir;
  if (o.threads > 0) omp_set_num_threads(o.threads);
  {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec || !fs::is_directory(out_dir))
      throw InputError("-o " + out_dir + ": not a folder crater-solve can write to" + (ec ? " (" + ec.message() + ")" : ""));
  }

  // 2. Stop conditions.
  double t_end = scene.end_time;
  if (o.until >= 0) t_end = std::min(t_end, o.until);
  const long long cycle_start = s.header.cycle;
  const long long cycle_end = o.steps >= 0 ? cycle_start + o.steps : -1;
  const double t_start = s.header.time;

  if (!o.quiet) {
    std::printf("crater-solve %s: %s from %s (cycle %lld, t = %.6g s)\n", CRATER_VERSION,
                scene.name.c_str(), o.checkpoint.c_str(), s.header.cycle, s.header.time);
    std::printf("  mode %s, %s grid %d x %d, h = %.4g m, cfl %.3g, until t = %.6g s%s, output every %lld steps / %.4g s, threads %d\n",
                scene.solver.mode.c_str(), to_string(g.geometry), g.cells[0], g.cells[1], g.h(0),
                scene.solver.cfl, t_end,
                cycle_end >= 0 ? (" or cycle " + std::to_string(cycle_end)).c_str() : "",
                scene.output.every_steps, scene.output.every_time, omp_get_max_threads());
  }
  std::unique_ptr<Stepper> stepper = make_stepper(s);
  if (!o.quiet) {
    std::printf("%s", stepper->describe().c_str());
    std::fflush(stdout);
  }
  stepper->set_output_folder(out_dir);
  g_stop_signal = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  const double eps_t = 1e-12 * std::max(1.0, std::fabs(t_end));
  auto write_output = [&](const char* why) {
    stepper->fill_fields(s, s.header.time);
    s.header.output_index += 1;
    s.header.producer = std::string("crater-solve ") + CRATER_VERSION;
    std::string path = checkpoint_name(out_dir, s.header.output_index);
    save_run_state(path, s);
    if (!o.quiet) {
      std::printf("  wrote %s (%s, cycle %lld, t = %.6g s)\n", path.c_str(), why, s.header.cycle, s.header.time);
      std::fflush(stdout);
    }
  };

  // 3. The time loop.
  // A stable step far below the largest so far stops the run (step_collapse.hpp): a state
  // whose signal speed ran away (a trial EOS took the 0.067 mm aluminium sphere's step to
  // 1e-94 s, a run that would never end).
  StepCollapse collapse;
  const auto t0 = Clock::now();
  double last_print = 0;
  long long steps_done = 0;
  std::string reason;
  bool wrote_last = false;
  while (true) {
    if (s.header.time >= t_end - eps_t) { reason = o.until >= 0 && o.until < scene.end_time ? "until" : "end_time"; break; }
    if (cycle_end >= 0 && s.header.cycle >= cycle_end) { reason = "steps"; break; }
    if (scene.solver.max_steps > 0 && s.header.cycle >= scene.solver.max_steps) { reason = "max_steps"; break; }
    if (g_stop_signal) { reason = g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM"; break; }

    // 3a. Step size: stability, the scene's cap, and landing on the stop, the next output
    // time and any instant the prescribed field switches.
    double t = s.header.time;
    double dt = stepper->stable_dt(t);
    if (collapse.collapsed(dt)) {
      char msg[256];
      std::snprintf(msg, sizeof msg, "cycle %lld, t = %.9g s: the stable time step collapsed to %.3e s, below %g of "
                    "this run's largest (%.3e s): ", s.header.cycle, t, dt, StepCollapse::kFraction, collapse.largest());
      throw RunError(msg + stepper->fastest_signal());
    }
    if (scene.solver.dt_max > 0) dt = std::min(dt, scene.solver.dt_max);
    double land = std::min(t_end, stepper->next_event_after(t + eps_t));
    if (scene.output.every_time > 0) land = std::min(land, s.header.next_output_time);
    if (t + dt >= land - eps_t) dt = land - t;
    else if (t + 2 * dt > land) dt = 0.5 * (land - t);  // avoid a sliver step
    if (!(dt > 0) || !std::isfinite(dt))
      throw RunError("cycle " + std::to_string(s.header.cycle) + ": non-positive time step " + std::to_string(dt) + " s at t = " + std::to_string(t));

    // 3b. Advance.
    stepper->advance(s, t, dt);
    s.header.time = (land - (t + dt) <= eps_t && land - (t + dt) >= -eps_t) ? land : t + dt;
    s.header.dt = dt;
    s.header.cycle += 1;
    ++steps_done;
    wrote_last = false;

    // 3c. Outputs on the scene's schedule.
    bool due = scene.output.every_steps > 0 && s.header.cycle % scene.output.every_steps == 0;
    if (scene.output.every_time > 0 && s.header.time >= s.header.next_output_time - eps_t) {
      due = true;
      while (s.header.next_output_time <= s.header.time + eps_t) s.header.next_output_time += scene.output.every_time;
    }
    if (due) {
      write_output("schedule");
      wrote_last = true;
    }

    // 3d. Progress line: cycle, time, dt, wall, ETA, throughput and the front norm.
    double wall = seconds_since(t0);
    if (!o.quiet && wall - last_print >= o.progress_seconds) {
      last_print = wall;
      // The share of this segment done: in time since the segment's start (a restart
      // begins part way), or in steps where --steps ends it sooner.
      double frac = t_end > t_start ? (s.header.time - t_start) / (t_end - t_start) : 0;
      if (cycle_end >= 0) frac = std::max(frac, double(s.header.cycle - cycle_start) / double(cycle_end - cycle_start));
      double eta = frac > 0 ? wall * (1 - frac) / frac : 0;
      std::printf("cycle %8lld  t %.6e  dt %.3e  wall %7.1f s  ETA %7.1f s  %.3e cells/s  %s\n",
                  s.header.cycle, s.header.time, dt, wall, eta,
                  double(steps_done) * g.cells[0] * g.cells[1] / std::max(wall, 1e-9), stepper->norm(s).c_str());
      std::fflush(stdout);
    }
  }
  // 4. The final checkpoint (unless the schedule just wrote it).
  if (!wrote_last && steps_done > 0) write_output(reason.c_str());
  double wall = seconds_since(t0);
  append_run_log(out_dir, o.checkpoint, cycle_start, s, steps_done, wall, reason, stepper->cost_groups());
  if (!o.quiet)
    std::printf("stop: %s at cycle %lld, t = %.6e s; %lld steps in %.3f s, %.3e cells/s; %s\n",
                reason.c_str(), s.header.cycle, s.header.time, steps_done, wall,
                double(steps_done) * g.cells[0] * g.cells[1] / std::max(wall, 1e-9), stepper->norm(s).c_str());
  if (!o.quiet && steps_done > 0) std::printf("%s", stepper->stage_report().c_str());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return kExitOk;
}

}  // namespace crater
