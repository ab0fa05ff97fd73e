#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "core/scene.hpp"

using namespace crater;

namespace {

const char* kScene = R"(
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
density = "7.8 g/cm^3"
[[body]]
name = "a"
shape = "disk"
center = ["5 mm", "5 mm"]
radius = "2 mm"
material = "tr"
velocity = ["0 m/s", "1 km/s"]
[kinematics]
field = "translation"
velocity = [0.0, 1.0]
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    parse_scene_text(text, "scene.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scene, ParsesUnitsGridBodiesAndLibraryMaterials) {
  Scene s = parse_scene_text(kScene, "scene.toml");
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.end_time, 2e-3);
  EXPECT_EQ(s.grid.cells[0], 20);
  EXPECT_EQ(s.grid.cells[1], 40);
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(s.bodies[0].radius, 2e-3);
  EXPECT_DOUBLE_EQ(s.bodies[0].velocity[1], 1000.0);
  const MaterialSpec* m = s.material("steel");
  ASSERT_NE(m, nullptr);
  EXPECT_DOUBLE_EQ(m->density, 7800.0);  // the scene overrides the library's 7850
  EXPECT_NE(m->text.find("johnson_cook_power"), std::string::npos);  // library sub-tables kept
}

TEST(Scene, MisspelledKeyIsAnErrorWithLineAndSuggestion) {
  std::string e = error_of(replace(kScene, "radius = \"2 mm\"", "raduis = \"2 mm\""));
  EXPECT_NE(e.find("scene.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'radius'"), std::string::npos) << e;
}

TEST(Scene, WrongUnitNegativeSizeAndUnknownMaterialAreErrors) {
  EXPECT_NE(error_of(replace(kScene, "radius = \"2 mm\"", "radius = \"2 m/s\"")).find("expected m"), std::string::npos);
  EXPECT_NE(error_of(replace(kScene, "radius = \"2 mm\"", "radius = \"-2 mm\"")).find("must be positive"), std::string::npos);
  EXPECT_NE(error_of(replace(kScene, "material = \"tr\"", "material = \"tx\"")).find("unknown material 'tx'"), std::string::npos);
  EXPECT_NE(error_of(replace(kScene, "use = \"weldox460e\"", "use = \"weldox460\"")).find("did you mean 'weldox460e'"), std::string::npos);
  EXPECT_NE(error_of(replace(kScene, "radius = \"2 mm\"", "radius = \"6 mm\"")).find("outside the grid"), std::string::npos);
}

TEST(Scene, AxisymmetricGridNeedsTheAxisAtRZero) {
  std::string rz = replace(kScene, "geometry = \"planar\"", "geometry = \"axisymmetric\"");
  Scene s = parse_scene_text(rz, "scene.toml");
  EXPECT_EQ(s.boundary[0], "axis");
  EXPECT_NE(error_of(rz + "[boundary]\nx_low = \"wall\"\n").find("x_low"), std::string::npos);
}

// [[body]] cracks: a multimaterial body's choice whether its failed material grows cracks
// (default true); other modes do not know the key.
TEST(Scene, BodyCracksIsAMultimaterialKey) {
  const std::string mm = replace(replace(replace(kScene, "[kinematics]\nfield = \"translation\"\nvelocity = [0.0, 1.0]\n",
                                                 "[solver]\nmode = \"multimaterial\"\n"),
                                         "material = \"tr\"", "material = \"steel\""),
                                 "velocity = [\"0 m/s\", \"1 km/s\"]", "velocity = [\"0 m/s\", \"1 km/s\"]\ncracks = false");
  Scene s = parse_scene_text(mm, "scene.toml");
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_FALSE(s.bodies[0].cracks);
  EXPECT_TRUE(parse_scene_text(replace(mm, "cracks = false\n", ""), "scene.toml").bodies[0].cracks);
  EXPECT_NE(error_of(replace(kScene, "velocity = [\"0 m/s\", \"1 km/s\"]", "velocity = [\"0 m/s\", \"1 km/s\"]\ncracks = false"))
                .find("cracks"),
            std::string::npos);
}
