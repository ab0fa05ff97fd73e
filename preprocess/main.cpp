// crater-pre SCENE.toml [--set KEY=VALUE ...] [-o DIR] [--check] [--force] [-q]
// Builds the scene's bodies with gmsh, meshes their outlines into marker fronts, projects
// their level sets and writes the initial checkpoint DIR/0000.h5.
// Exit codes: 0 done, 1 failure, 2 bad input.
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "core/program.hpp"
#include "core/errors.hpp"
#include "core/levelset.hpp"
#include "core/scene.hpp"
#include "preprocess/initial_state.hpp"
#include "preprocess/range_warnings.hpp"
#include "preprocess/resources.hpp"

using namespace crater;
namespace fs = std::filesystem;

static void usage(FILE* out) {
  std::fprintf(out,
               "usage: crater-pre SCENE.toml [--set KEY=VALUE ...] [-o DIR] [--check] [--force] [-q]\n"
               "  --set KEY=VALUE  override a scene key (repeatable): KEY a dotted path\n"
               "            (grid.cells, body.NAME.velocity, materials.NAME.use, grid.upper[0]),\n"
               "            VALUE a TOML value ('[80, 208]', '\"40 us\"', '[0, \"-250 m/s\"]')\n"
               "  -o DIR    output folder (default: runs/<scene name>)\n"
               "  --check   validate the scene (and build its geometry), write nothing\n"
               "  Both print the memory the run needs and its cell updates to the end time; a scene\n"
               "  whose grid arrays exceed the memory available is refused (exit 2) before they exist.\n"
               "  --force   replace checkpoints already in DIR\n"
               "  -q        quiet\n");
}

int main(int argc, char** argv) {
  std::string scene_path, out_dir;
  std::vector<SceneOverride> overrides;
  bool check = false, force = false, quiet = false;
  return run_program("crater-pre", [&]() -> int {
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k];
      if (a == "-h" || a == "--help") { usage(stdout); return kExitOk; }
      else if (a == "--check") check = true;
      else if (a == "--force") force = true;
      else if (a == "-q") quiet = true;
      else if (a == "--set") overrides.push_back(next_override(argc, argv, k));
      else if (a == "-o") {
        if (k + 1 >= argc) throw InputError("-o needs a folder");
        out_dir = argv[++k];
      } else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "' (see --help)");
      else if (scene_path.empty()) scene_path = a;
      else throw InputError("more than one scene given ('" + a + "')");
    }
    if (scene_path.empty()) throw InputError("no scene given (usage: crater-pre SCENE.toml [options], see --help)");

    // 1. Validate the scene.
    Scene scene = parse_scene_file(scene_path, overrides);
    if (!quiet)
      for (const auto& o : effective_overrides(overrides)) std::printf("crater-pre: --set %s\n", o.text().c_str());
    // Values beyond the models' range: said even with -q, and the run goes on.
    for (const auto& w : range_warnings(scene)) std::fprintf(stderr, "crater-pre: warning: %s\n", w.c_str());
    // 2. The memory its grid arrays will take, from the mode's model on small grids: a
    // scene that does not fit in the memory available now is refused before any of them
    // is allocated.
    const MemoryEstimate memory = estimate_memory(scene);
    const double available = available_memory();
    if (available >= 0 && memory.total > available)
      throw InputError(scene_path + ": grid " + std::to_string(scene.grid.cells[0]) + " x " + std::to_string(scene.grid.cells[1]) +
                       ": the run needs " + format_bytes(memory.total) + " of memory for its grid arrays, this machine has " +
                       format_bytes(available) + " available (MemAvailable in /proc/meminfo); coarsen the grid");
    // 3. Build its geometry, fronts, level sets and fields (validates the geometry too).
    RunState s = build_initial_state(scene);
    std::size_t markers = 0;
    for (const auto& f : s.fronts) markers += f.size();
    auto resources = [&]() { return describe_resources(memory, marker_memory(s.fronts), available, project_run(s)); };
    if (check) {
      if (!quiet) {
        std::printf("crater-pre: %s: scene '%s' is valid (%zu bodies, %zu markers)\n", scene_path.c_str(), scene.name.c_str(), scene.bodies.size(), markers);
        std::printf("%s", resources().c_str());
      }
      return kExitOk;
    }
    // 4. Write checkpoint 0, refusing to mix with another run's checkpoints.
    if (out_dir.empty()) out_dir = "runs/" + scene.name;
    fs::create_directories(out_dir);
    static const std::regex ckpt("[0-9]{4,}\\.h5");
    for (const auto& e : fs::directory_iterator(out_dir)) {
      std::string n = e.path().filename().string();
      if (!std::regex_match(n, ckpt)) continue;
      if (!force) throw InputError("" + out_dir + " already holds checkpoints (" + n + "); use --force to replace them");
      fs::remove(e.path());
    }
    std::string path = checkpoint_name(out_dir, 0);
    save_run_state(path, s);
    if (!quiet) {
      const Grid& g = scene.grid;
      std::printf("crater-pre %s: scene '%s', %s grid %d x %d, h = %.4g m\n", CRATER_VERSION, scene.name.c_str(), to_string(g.geometry), g.cells[0], g.cells[1], g.h(0));
      for (const auto& f : s.fronts)
        std::printf("  body %-12s %6zu markers, %s, area %.6e m^2, length %.6e m\n", f.body.c_str(), f.size(),
                    f.closed ? "closed" : (f.ends_on_axis ? "open, ends on axis" : "open"), polygon_area(f), front_length(f));
      std::printf("  wrote %s\n", path.c_str());
      // After the checkpoint: the projection builds the mode's stepper on the state.
      std::printf("%s", resources().c_str());
    }
    return kExitOk;
  });
}
