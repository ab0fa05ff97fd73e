// crater-impact-exact SCENE [--set KEY=VALUE ...] [--flyer BODY] [--target BODY]
// The exact impedance match of a planar impact scene (solve/multimaterial/impact_exact.hpp):
// the flyer body's speed along the second axis (|v|) onto the target at rest, both
// Mie-Gruneisen, perfectly plastic. Prints JSON (SI units). Exit 2 on bad input.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/program.hpp"
#include "core/errors.hpp"
#include "core/scene.hpp"
#include "solve/materials/piston_case.hpp"
#include "solve/multimaterial/impact_exact.hpp"

using namespace crater;

int main(int argc, char** argv) {
  return run_program("crater-impact-exact", [&]() -> int {
    std::string scene_path, flyer = "flyer", target = "target";
    std::vector<SceneOverride> overrides;  // the scene overrides of crater-pre --set
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k];
      if (a == "--flyer" && k + 1 < argc) flyer = argv[++k];
      else if (a == "--target" && k + 1 < argc) target = argv[++k];
      else if (a == "--set") overrides.push_back(next_override(argc, argv, k));
      else if (a == "-h" || a == "--help") {
        std::printf("usage: crater-impact-exact SCENE [--set KEY=VALUE ...] [--flyer BODY] [--target BODY]\n");
        return kExitOk;
      } else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "'");
      else scene_path = a;
    }
    if (scene_path.empty()) throw InputError("no scene given (see --help)");
    const Scene s = parse_scene_file(scene_path, overrides);
    const BodySpec *bf = nullptr, *bt = nullptr;
    for (const auto& b : s.bodies) {
      if (b.name == flyer) bf = &b;
      if (b.name == target) bt = &b;
    }
    if (!bf || !bt) throw InputError(scene_path + ": needs bodies '" + flyer + "' and '" + target + "'");
    auto model = [&](const BodySpec& b) {
      return materials::parse_material_models(b.material, s.material(b.material)->text);
    };
    const double V = std::hypot(bf->velocity[0] - bt->velocity[0], bf->velocity[1] - bt->velocity[1]);
    auto exact_model = [&](const BodySpec& b) { return materials::ep_material(model(b), "materials." + b.material); };
    const auto r = multimaterial::impact_match(exact_model(*bf), exact_model(*bt), V);
    Json j = r.json();
    j["flyer_speed"] = V;
    std::printf("%s\n", j.dump().c_str());
    return kExitOk;
  });
}
