#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/scene.hpp"
#include "postprocess/mode_metrics.hpp"
#include "solve/modes.hpp"

using namespace crater;

// The table of modes is the one list: the scene parser admits exactly its names, every
// row has all its stages, and crater-post implements every metric family a row names.
TEST(Modes, TableMatchesTheSceneParserAndCraterPost) {
  std::vector<std::string> names;
  for (const auto& m : modes()) {
    names.push_back(m.name);
    EXPECT_TRUE(m.attach && m.initial && m.stepper) << m.name;
    EXPECT_FALSE(m.post.empty()) << m.name;
    for (const auto& f : m.post) EXPECT_TRUE(has_mode_metrics(f)) << m.name << ": " << f;
  }
  EXPECT_EQ(names, scene_modes());
  Scene s;
  s.path = "x.toml";
  s.solver.mode = "lagrangian";
  try {
    mode_of(s);
    FAIL() << "an unknown mode was found";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'lagrangian' is none of the modes (kinematic, hydro, multimaterial)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(make_mode_metrics("nonesuch", {}, "."), RunError);
}
