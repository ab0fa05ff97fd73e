#pragma once
// What a run will need, known before anything of the scene's size is allocated: the
// memory of its grid arrays, and the steps, cell updates and wall time to the end time.
//
// The memory comes from the mode's own model (solve/modes.hpp: attach) built over two
// small grids of the scene and scaled to its grid: each material's CE/SE solver (vertex
// and centre levels, U and its two derivatives per component; the vertex level is the
// checkpoint's materials/<m>/* fields), the bodies' level sets and any other registered
// field are counted from their arrays; what else the model's construction allocates per
// point (its vertex level sets and the like) is the heap growth between the two grids
// beyond those. Arrays a step allocates on the fly (node velocities, row scratch) and the
// program itself are not in it: the README quotes how close the estimate comes to the
// peak resident size of crater-solve.
#include <string>
#include <vector>

#include "core/front.hpp"
#include "core/run_state.hpp"
#include "core/scene.hpp"

namespace crater {

struct MemoryItem {
  std::string what;
  double bytes = 0;  // over the scene's grid, ghosts included
};

struct MemoryEstimate {
  std::vector<MemoryItem> items;
  double total = 0;         // bytes
  long long cells = 0;      // interior cells of the scene's grid
};

// The grid arrays of the scene's mode; allocates only the two small models.
MemoryEstimate estimate_memory(const Scene& scene);

// The built fronts' markers (coordinates and per-marker attributes).
MemoryItem marker_memory(const std::vector<Front>& fronts);

// MemAvailable of /proc/meminfo in bytes; negative where it cannot be read.
double available_memory();

// Steps to the end time from the stable step of the initial state (the mode's stepper
// on s), and the wall time at the mode's measured throughput.
struct RunProjection {
  double dt = 0;            // stable step of the initial state (capped by solver.dt_max)
  double signal_speed = 0;  // cfl h / dt: the largest signal speed the step allows for
  double h = 0, cfl = 0;
  double steps = 0;
  double cell_updates = 0;  // interior cells x steps x solvers (at least one)
  int solvers = 0;          // the mode's CE/SE solvers (none in kinematic scenes)
  double cells_per_s = 0;   // the mode's figure (solve/modes.cpp), 1 thread
  std::string figure_source;
  double wall_s = 0;        // on 1 thread; 0 where the mode has no figure
};
RunProjection project_run(RunState& s);

// "1.23 GiB"
std::string format_bytes(double bytes);

// The lines crater-pre prints: memory per item (bytes per cell and in total) and the
// projection.
std::string describe_resources(const MemoryEstimate& m, const MemoryItem& markers, double available,
                               const RunProjection& p);

}  // namespace crater
