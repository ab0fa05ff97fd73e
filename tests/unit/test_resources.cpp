#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdio>
#include <string>

#include "core/scene.hpp"
#include "preprocess/initial_state.hpp"
#include "preprocess/resources.hpp"
#include "solve/cese/solver.hpp"
#include "solve/modes.hpp"

using namespace crater;

namespace {

const std::string kScenes = std::string(CRATER_TEST_DATA) + "/../bad_input/";

Scene scene_with_cells(const std::string& file, int nx, int ny) {
  Scene s = parse_scene_file(kScenes + file);
  // Scale the grid, keeping its cells square.
  const double h = s.grid.h(0);
  s.grid.cells = {nx, ny};
  s.grid.upper = {s.grid.lower[0] + nx * h, s.grid.lower[1] + ny * h};
  return s;
}

double level_bytes(const cese::Level& L) {
  double n = 0;
  for (const auto* f : {&L.U, &L.Ux, &L.Uy})
    for (const auto& a : *f) n += double(a.size());
  return sizeof(double) * n;
}

const MemoryItem* item_starting(const MemoryEstimate& m, const std::string& prefix) {
  for (const auto& i : m.items)
    if (i.what.rfind(prefix, 0) == 0) return &i;
  return nullptr;
}

double heap_in_use() {
  const struct mallinfo2 mi = mallinfo2();
  return double(mi.uordblks) + double(mi.hblkhd);
}

// The estimate, made from the mode's model on small grids, against the arrays of the
// scene's real state: every material's solver levels and the level sets, byte for byte.
void expect_matches_real_state(const std::string& file) {
  const Scene scene = scene_with_cells(file, 40, 96);
  const MemoryEstimate m = estimate_memory(scene);
  EXPECT_EQ(m.cells, 40LL * 96);
  RunState s = build_initial_state(scene);
  const auto solvers = mode_solvers(s);
  ASSERT_FALSE(solvers.empty()) << file;
  for (const auto& ms : solvers) {
    const MemoryItem* item = item_starting(m, "material " + ms.material + ":");
    ASSERT_TRUE(item) << file << ": no item for material " << ms.material;
    EXPECT_EQ(item->bytes, level_bytes(ms.solver->vertices()) + level_bytes(ms.solver->centres())) << item->what;
  }
  double levelsets = 0;
  for (const auto& v : s.levelsets) levelsets += sizeof(double) * double(v.size());
  const MemoryItem* ls = item_starting(m, "level sets");
  ASSERT_TRUE(ls) << file;
  EXPECT_EQ(ls->bytes, levelsets);
  EXPECT_GT(marker_memory(s.fronts).bytes, 0);
}

}  // namespace

TEST(Resources, EstimateMatchesTheMultimaterialState) { expect_matches_real_state("good_multimaterial.toml"); }
TEST(Resources, EstimateMatchesTheHydroState) { expect_matches_real_state("good_hydro.toml"); }

// The whole estimate against the heap the mode's model takes when built over the scene's
// own grid (what crater-solve's load builds): the same figure up to what is made once
// per model (tables, names), which is not scaled.
TEST(Resources, EstimateMatchesTheHeapOfTheModel) {
  for (const std::string file : {"good_multimaterial.toml", "good_hydro.toml"}) {
    const Scene scene = scene_with_cells(file, 200, 480);
    const MemoryEstimate m = estimate_memory(scene);
    const double heap0 = heap_in_use();
    RunState t;
    t.scene = scene;
    register_fields(t);
    attach_mode(t);
    const double heap = heap_in_use() - heap0;
    std::printf("%s: estimate %.0f B, heap of the model %.0f B, ratio %.6f\n", file.c_str(), m.total, heap, m.total / heap);
    EXPECT_NEAR(m.total / heap, 1.0, 1e-3) << file << ": estimate " << m.total << " B, heap " << heap << " B";
  }
}

// A scene far beyond this machine's memory: its estimate is made on the small grids
// only (fast, nothing of its size), and exceeds what is available.
TEST(Resources, HugeSceneIsEstimatedWithoutItsArrays) {
  Scene scene = scene_with_cells("good_multimaterial.toml", 20000, 52000);
  const double heap0 = heap_in_use();
  const MemoryEstimate m = estimate_memory(scene);
  EXPECT_LT(heap_in_use() - heap0, 1e6);
  EXPECT_GT(m.total, 1e11);
  const double avail = available_memory();
  ASSERT_GT(avail, 0) << "MemAvailable not read from /proc/meminfo";
  EXPECT_GT(m.total, avail);
}
