// crater-pre --set: overrides of scene keys (core/scene_overrides.hpp) through the scene
// parser's own checks, and the overridden scene text that checkpoints store.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/scene.hpp"

using namespace crater;

namespace {

const char* kScene = R"(# a comment the overridden text does not keep
[scene]
name = "t"
geometry = "planar"
end_time = "2 ms"
[grid]
upper = ["10 mm", "20 mm"]
cell_size = "0.5 mm"
[materials.tr]
use = "tracer"
[materials.steel]
use = "weldox460e"
[[body]]
name = "a"
shape = "disk"
center = ["5 mm", "5 mm"]
radius = "2 mm"
material = "tr"
velocity = ["0 m/s", "1 km/s"]
[[body]]
shape = "box"
lower = ["1 mm", "12 mm"]
upper = ["3 mm", "14 mm"]
material = "steel"
[kinematics]
field = "translation"
velocity = [0.0, 1.0]
)";

std::vector<SceneOverride> sets(const std::vector<std::string>& args) {
  std::vector<SceneOverride> out;
  for (const auto& a : args) out.push_back(parse_override(a));
  return out;
}

Scene with(const std::vector<std::string>& args) { return parse_scene_text(kScene, "scene.toml", sets(args)); }

std::string error_of(const std::vector<std::string>& args) {
  try {
    with(args);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(SceneOverrides, NoOverridesKeepTheTextVerbatim) {
  Scene s = with({});
  EXPECT_EQ(s.text, kScene);
}

TEST(SceneOverrides, ReplaceKeysOfSectionsBodiesByNameAndArrayElements) {
  Scene s = with({"scene.end_time=\"40 us\"", "body.a.velocity=[0, \"-250 m/s\"]",
                  "body.a.center[1]=\"6 mm\"", "body.body1.upper[0]=\"4 mm\""});
  EXPECT_DOUBLE_EQ(s.end_time, 40e-6);
  EXPECT_DOUBLE_EQ(s.bodies[0].velocity[0], 0.0);
  EXPECT_DOUBLE_EQ(s.bodies[0].velocity[1], -250.0);
  EXPECT_DOUBLE_EQ(s.bodies[0].center[0], 5e-3);
  EXPECT_DOUBLE_EQ(s.bodies[0].center[1], 6e-3);
  EXPECT_DOUBLE_EQ(s.bodies[1].upper[0], 4e-3);  // an unnamed body by its default name
  EXPECT_DOUBLE_EQ(s.bodies[1].upper[1], 14e-3);
}

TEST(SceneOverrides, CellsAndCellSizeReplaceEachOther) {
  Scene a = with({"grid.cells=[40, 80]"});  // the file gives cell_size
  EXPECT_EQ(a.grid.cells[0], 40);
  EXPECT_EQ(a.grid.cells[1], 80);
  Scene b = with({"grid.cells=[40, 80]", "grid.cell_size=\"1 mm\""});
  EXPECT_EQ(b.grid.cells[0], 10);
  EXPECT_EQ(b.grid.cells[1], 20);
}

TEST(SceneOverrides, AddKeysAndSectionsTheFileLacks) {
  Scene s = with({"fronts.spacing=0.5", "grid.ghost=3", "materials.steel.density=\"7.8 g/cm^3\""});
  EXPECT_DOUBLE_EQ(s.fronts.spacing, 0.5);
  EXPECT_EQ(s.grid.ghost, 3);
  EXPECT_DOUBLE_EQ(s.material("steel")->density, 7800.0);
}

TEST(SceneOverrides, MaterialUseSwitchesTheLibraryEntry) {
  Scene s = with({"materials.steel.use=\"tracer\""});
  EXPECT_EQ(s.material("steel")->use, "tracer");
  EXPECT_EQ(s.material("steel")->text, s.material("tr")->text);
  Scene bare = with({"materials.steel.use=tracer"});  // a bare word is a string
  EXPECT_EQ(bare.material("steel")->text, s.material("steel")->text);
  EXPECT_EQ(with({"scene.name=run-2_b"}).name, "run-2_b");
  EXPECT_EQ(error_of({"scene.name=true"}), "--set scene.name: expected a string, got a boolean");  // TOML's
}

TEST(SceneOverrides, TheLaterOfTheSameKeyWins) {
  Scene s = with({"solver.cfl=0.3", "solver.cfl=0.4"});
  EXPECT_DOUBLE_EQ(s.solver.cfl, 0.4);
  auto e = effective_overrides(sets({"solver.cfl=0.3", "grid.ghost=3", "solver.cfl=0.4"}));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].text(), "grid.ghost=3");
  EXPECT_EQ(e[1].text(), "solver.cfl=0.4");
}

// What a checkpoint stores must give the same scene when parsed again without overrides
// (crater-solve, crater-post and restarts read it).
TEST(SceneOverrides, TheOverriddenTextParsesToTheSameScene) {
  const std::vector<std::string> args = {"grid.cells=[40, 80]", "body.a.velocity=[0.1, \"-250.3 m/s\"]",
                                         "body.a.radius=0.0021234567890123", "materials.steel.use=\"tracer\"",
                                         "solver.cfl=0.45"};
  Scene s = with(args);
  EXPECT_NE(s.text.find("--set body.a.velocity=[0.1, \"-250.3 m/s\"]"), std::string::npos);
  Scene r = parse_scene_text(s.text, "scene.toml");
  EXPECT_EQ(r.text, s.text);
  EXPECT_EQ(r.grid.cells, s.grid.cells);
  EXPECT_EQ(r.grid.lower, s.grid.lower);
  EXPECT_EQ(r.grid.upper, s.grid.upper);
  EXPECT_TRUE(same_bits(r.solver.cfl, s.solver.cfl));
  EXPECT_TRUE(same_bits(r.end_time, s.end_time));
  ASSERT_EQ(r.bodies.size(), s.bodies.size());
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    EXPECT_EQ(r.bodies[k].name, s.bodies[k].name);
    EXPECT_TRUE(same_bits(r.bodies[k].radius, s.bodies[k].radius));
    for (int a = 0; a < 2; ++a) {
      EXPECT_TRUE(same_bits(r.bodies[k].velocity[a], s.bodies[k].velocity[a]));
      EXPECT_TRUE(same_bits(r.bodies[k].center[a], s.bodies[k].center[a]));
      EXPECT_TRUE(same_bits(r.bodies[k].lower[a], s.bodies[k].lower[a]));
      EXPECT_TRUE(same_bits(r.bodies[k].upper[a], s.bodies[k].upper[a]));
    }
  }
  ASSERT_EQ(r.materials.size(), s.materials.size());
  for (std::size_t k = 0; k < s.materials.size(); ++k) EXPECT_EQ(r.materials[k].text, s.materials[k].text);
}

TEST(SceneOverrides, BadKeysAndValuesNameTheOverride) {
  EXPECT_EQ(error_of({"grid.uper=[1, 2]"}), "--set grid.uper: unknown key (did you mean 'upper'?)");
  EXPECT_EQ(error_of({"grdi.cells=[40, 80]"}), "--set grdi.cells: grdi: unknown key (did you mean 'grid'?)");
  EXPECT_EQ(error_of({"grid.cells=[40.5, 80]"}), "--set grid.cells: expected a pair of integers [nx, ny]");
  EXPECT_EQ(error_of({"solver.cfl=2"}), "--set solver.cfl: CFL number above 1 is unstable for every scheme here");
  EXPECT_EQ(error_of({"body.a.velocity=[0, true]"}),
            "--set body.a.velocity: body[0].velocity[1]: expected a quantity in m/s (a number or a string such as "
            "\"3.2 mm\"), got a boolean");
  EXPECT_EQ(error_of({"body.b.velocity=[0, 1]"}),
            "--set body.b.velocity: unknown body 'b' (did you mean 'a'?); the scene's bodies: a, body1");
  EXPECT_EQ(error_of({"body.a=1"}), "--set body.a: a body's key is addressed as body.NAME.KEY");
  EXPECT_EQ(error_of({"scene.name.x=1"}), "--set scene.name.x: scene.name is not a table");
  EXPECT_EQ(error_of({"body.a.center[2]=0"}), "--set body.a.center[2]: index 2 is past the end of center (2 elements)");
  EXPECT_EQ(error_of({"materials.steel.use=\"weldox\""}).rfind("--set materials.steel.use: unknown library material 'weldox'", 0), 0u)
      << error_of({"materials.steel.use=\"weldox\""});
  EXPECT_EQ(error_of({"scene.end_time=40 us"}).rfind("--set scene.end_time: VALUE '40 us' is not a TOML value (", 0), 0u);
  EXPECT_NE(error_of({"scene.end_time=40 us"}).find("a string needs double quotes"), std::string::npos);
  EXPECT_EQ(error_of({"scene.end_time=1\nx = 2"}), "--set scene.end_time: VALUE '1\nx = 2' must be a single TOML value");
  EXPECT_EQ(error_of({"grid..cells=1"}).rfind("--set grid..cells: malformed key", 0), 0u);
  EXPECT_EQ(error_of({"grid.upper[99999999999999999999]=1"}),
            "--set grid.upper[99999999999999999999]: index 99999999999999999999 is out of range");
  EXPECT_EQ(error_of({"grid.upper[x]=1"}), "--set grid.upper[x]: malformed index (expected KEY[i], i >= 0)");
  EXPECT_EQ(error_of({"grid[0].upper=1"}), "--set grid[0].upper: an index [i] is allowed on the last key only");
}

TEST(SceneOverrides, MalformedArguments) {
  auto error = [](const std::string& a) {
    try {
      parse_override(a);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("grid.cells"), "--set grid.cells: expected KEY=VALUE (e.g. --set grid.cells=[80,208])");
  EXPECT_EQ(error("=[1, 2]"), "--set =[1, 2]: expected KEY=VALUE, the KEY is empty");
  EXPECT_EQ(error("grid.cells="), "--set grid.cells=: expected KEY=VALUE, the VALUE is empty");
  EXPECT_EQ(error("a.b=c=d").size(), 0u);  // the first '=' splits; the value is checked when applied
}
