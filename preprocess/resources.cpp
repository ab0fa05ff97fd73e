#include "preprocess/resources.hpp"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "solve/cese/solver.hpp"
#include "solve/modes.hpp"
#include "solve/stepper.hpp"

namespace crater {

namespace {

// Bytes the heap has handed out and not taken back (glibc: the main arena and the
// mmapped blocks, where large arrays go).
double heap_in_use() {
  const struct mallinfo2 mi = mallinfo2();
  return double(mi.uordblks) + double(mi.hblkhd);
}

double level_doubles(const cese::Level& L) {
  double n = 0;
  for (const auto* family : {&L.U, &L.Ux, &L.Uy})
    for (const auto& a : *family) n += double(a.size());
  return n;
}

std::size_t level_arrays(const cese::Level& L) { return L.U.size() + L.Ux.size() + L.Uy.size(); }

// What the mode's model holds per point over one grid: arrays counted by their
// definitions (per node and per cell of that grid) and the heap its construction took.
struct Counted {
  std::string what;
  double per_node = 0, per_cell = 0;  // doubles per padded point
};

struct Sample {
  std::vector<Counted> counted;
  double counted_bytes = 0;
  double heap_bytes = 0;
  std::size_t cells = 0;  // padded cell count
};

Sample sample_model(const Scene& scene, int n) {
  Scene small = scene;
  small.grid.cells = {n, n};
  Sample out;
  const double heap0 = heap_in_use();
  {
    RunState t;
    t.scene = small;
    register_fields(t);
    mode_of(small).attach(t);
    out.heap_bytes = heap_in_use() - heap0;
    const Grid& g = t.grid();
    out.cells = g.cell_count();
    const double nodes = double(g.node_count()), cells = double(g.cell_count());
    std::set<const std::vector<double>*> in_solvers;
    for (const auto& ms : mode_solvers(t)) {
      const cese::Level& V = ms.solver->vertices();
      const cese::Level& C = ms.solver->centres();
      for (const auto* L : {&V, &C})
        for (const auto* family : {&L->U, &L->Ux, &L->Uy})
          for (const auto& a : *family) in_solvers.insert(&a);
      out.counted.push_back({"material " + ms.material + ": CE/SE vertex level (" + std::to_string(level_arrays(V)) +
                                 " arrays, the checkpoint's fields) and centre level (" +
                                 std::to_string(level_arrays(C)) + " arrays)",
                             level_doubles(V) / nodes, level_doubles(C) / cells});
    }
    Counted levelsets{"level sets of the bodies (cells)"}, others{"other fields"};
    for (const auto& e : t.registry.entries()) {
      if (in_solvers.count(e.data)) continue;
      Counted& c = e.path.rfind("levelset/", 0) == 0 ? levelsets : others;
      (e.location == Location::cell ? c.per_cell : c.per_node) += double(e.data->size()) / (e.location == Location::cell ? cells : nodes);
      if (&c == &others) c.what += (c.what == "other fields" ? ": " : ", ") + e.path;
    }
    for (auto* c : {&levelsets, &others})
      if (c->per_cell + c->per_node > 0) out.counted.push_back(*c);
    for (const auto& c : out.counted) out.counted_bytes += sizeof(double) * (c.per_node * nodes + c.per_cell * cells);
  }
  return out;
}

}  // namespace

MemoryEstimate estimate_memory(const Scene& scene) {
  // The first model built pays for what is made once per process (material tables and
  // the like); the two samples after it differ only in their grid.
  sample_model(scene, 8);
  const Sample a = sample_model(scene, 32), b = sample_model(scene, 64);
  const Grid& g = scene.grid;
  const double nodes = double(g.node_count()), cells = double(g.cell_count());
  MemoryEstimate m;
  m.cells = (long long)g.cells[0] * g.cells[1];
  for (const auto& c : b.counted)
    m.items.push_back({c.what, sizeof(double) * (c.per_node * nodes + c.per_cell * cells)});
  // The rest of the model's construction, per padded cell: its growth between the samples.
  const double rest_per_cell = ((b.heap_bytes - b.counted_bytes) - (a.heap_bytes - a.counted_bytes)) /
                               double(b.cells - a.cells);
  if (rest_per_cell > 0) m.items.push_back({"the model's other arrays (measured on its construction)", rest_per_cell * cells});
  for (const auto& i : m.items) m.total += i.bytes;
  return m;
}

MemoryItem marker_memory(const std::vector<Front>& fronts) {
  double bytes = 0;
  std::size_t markers = 0;
  for (const auto& f : fronts) {
    markers += f.size();
    bytes += sizeof(double) * (double(f.x.capacity()) + double(f.y.capacity()));
    for (const auto& a : f.attributes) bytes += sizeof(double) * double(a.second.capacity());
  }
  return {"markers (" + std::to_string(markers) + ")", bytes};
}

double available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  double value = 0;
  while (in >> key >> value) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return value * 1024.0;  // kB
  }
  return -1;
}

RunProjection project_run(RunState& s) {
  const Scene& sc = s.scene;
  const Mode& mode = mode_of(sc);
  RunProjection p;
  p.cfl = sc.solver.cfl;
  p.h = s.grid().hmin();
  p.dt = make_stepper(s)->stable_dt(s.header.time);
  if (sc.solver.dt_max > 0) p.dt = std::min(p.dt, sc.solver.dt_max);
  if (!(p.dt > 0) || !std::isfinite(p.dt)) return p;
  p.signal_speed = p.cfl * p.h / p.dt;
  p.steps = std::ceil((sc.end_time - s.header.time) / p.dt);
  if (sc.solver.max_steps > 0) p.steps = std::min(p.steps, double(sc.solver.max_steps));
  p.solvers = int(mode_solvers(s).size());
  p.cell_updates = double(s.grid().cells[0]) * s.grid().cells[1] * p.steps * std::max(1, p.solvers);
  p.cells_per_s = mode.cells_per_s;
  p.figure_source = mode.cells_per_s_source;
  if (p.cells_per_s > 0) p.wall_s = p.cell_updates / p.cells_per_s;
  return p;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024 && u < 4) bytes /= 1024, ++u;
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

std::string describe_resources(const MemoryEstimate& m, const MemoryItem& markers, double available,
                               const RunProjection& p) {
  std::ostringstream o;
  char line[512];
  const double cells = double(std::max(1LL, m.cells));
  o << "  memory (bytes per interior cell, total):\n";
  std::vector<MemoryItem> items = m.items;
  items.push_back(markers);
  for (const auto& item : items) {
    std::snprintf(line, sizeof line, "    %8.1f B  %10s  %s\n", item.bytes / cells, format_bytes(item.bytes).c_str(), item.what.c_str());
    o << line;
  }
  const double total = m.total + markers.bytes;
  std::snprintf(line, sizeof line, "    %8.1f B  %10s  in all; %s available (MemAvailable)\n", total / cells,
                format_bytes(total).c_str(), available >= 0 ? format_bytes(available).c_str() : "unknown");
  o << line;
  if (!(p.dt > 0)) {
    o << "  cell updates: no finite stable step in the initial state (nothing moves)\n";
    return o.str();
  }
  std::snprintf(line, sizeof line,
                "  cell updates: largest signal speed %.4g m/s, h = %.4g m, cfl %.3g: dt = %.4g s, %.0f steps to the end time,\n"
                "    %.4g cell updates (%lld cells x steps%s)\n",
                p.signal_speed, p.h, p.cfl, p.dt, p.steps, p.cell_updates, m.cells,
                p.solvers > 0 ? (" x " + std::to_string(p.solvers) + (p.solvers == 1 ? " solver" : " solvers")).c_str() : "");
  o << line;
  if (p.wall_s > 0) {
    std::snprintf(line, sizeof line, "    wall time about %.3g s on 1 thread at %.3g cells/s (measured: %s)\n", p.wall_s,
                  p.cells_per_s, p.figure_source.c_str());
    o << line;
  }
  return o.str();
}

}  // namespace crater
