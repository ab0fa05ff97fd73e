// crater-solids-verify: one verification case of the elastic-plastic solid at one
// resolution, in memory; writes its level record (cells, h, steps, wall_s,
// cell_updates_per_s, metrics, reference) as JSON and the final profile as CSV. The
// pipelines (pipelines/ep-piston.mk, wilkins.mk) call it once per level.
//
//   crater-solids-verify CASE --cells N [--speed V] [--material M] [--cfl C] [--alpha A]
//                        [--ctau] [--derivatives keep|scale|project] [--json F] [--profile F]
// Cases: ep-piston-x, ep-piston-r (r-z grid, geometric sources off), ep-piston-z (r-z,
//        along the axis), wilkins (symmetric Al-on-Al impact at 800 m/s = a 400 m/s piston).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "core/program.hpp"
#include "core/errors.hpp"
#include "core/json.hpp"
#include "solve/materials/piston_case.hpp"

using namespace crater;
using namespace crater::materials;

namespace {

PistonSetup parse(int argc, char** argv, std::string& json, std::string& profile) {
  if (argc < 2) throw InputError("crater-solids-verify: no case given");
  const std::string name = argv[1];
  PistonSetup s;
  if (name == "ep-piston-x") s.axis = PistonAxis::x;
  else if (name == "ep-piston-r") s.axis = PistonAxis::r;
  else if (name == "ep-piston-z") s.axis = PistonAxis::z;
  else if (name == "wilkins") s.material = "wilkins_al", s.speed = 400.0;
  else
    throw InputError("crater-solids-verify: unknown case '" + name +
                     "' (ep-piston-x, ep-piston-r, ep-piston-z, wilkins)");
  for (int k = 2; k < argc; ++k) {
    const std::string o = argv[k];
    auto val = [&]() -> std::string {
      if (k + 1 >= argc) throw InputError("crater-solids-verify: option " + o + " needs a value");
      return argv[++k];
    };
    if (o == "--cells") s.cells = std::atoi(val().c_str());
    else if (o == "--speed") s.speed = std::atof(val().c_str());
    else if (o == "--material") s.material = val();
    else if (o == "--cfl") s.cfl = std::atof(val().c_str());
    else if (o == "--alpha") s.alpha = std::atof(val().c_str());
    else if (o == "--ctau") s.ctau = true;
    else if (o == "--derivatives") s.derivatives = val();
    else if (o == "--json") json = val();
    else if (o == "--profile") profile = val();
    else throw InputError("crater-solids-verify: unknown option " + o);
  }
  if (s.cells < 4) throw InputError("crater-solids-verify: --cells must be at least 4");
  if (!(s.cfl > 0 && s.cfl <= 1)) throw InputError("crater-solids-verify: --cfl must be in (0, 1]");
  if (!(s.speed > 0)) throw InputError("crater-solids-verify: --speed must be positive");
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  return run_program("crater-solids-verify", [&]() -> int {
    std::string json, profile;
    const PistonSetup s = parse(argc, argv, json, profile);
    const PistonResult r = run_piston(s);
    Json level = level_cost(r.cells[0], r.cells[1], r.h, r.steps, r.wall);
    level["cfl"] = s.cfl;
    level["alpha"] = s.alpha;
    level["derivative"] = s.ctau ? "c_tau_w3" : "a_alpha";
    level["return_derivatives"] = s.derivatives;
    level["metrics"] = r.metrics;
    level["reference"] = r.reference;
    const std::string text = level.dump(2) + "\n";
    if (json.empty()) std::cout << text;
    else write_text_atomic(json, text);
    if (!profile.empty()) {
      std::string csv;
      for (std::size_t k = 0; k < r.header.size(); ++k) csv += (k ? "," : "") + r.header[k];
      csv += "\n";
      char buf[64];
      for (const auto& row : r.rows) {
        for (std::size_t k = 0; k < row.size(); ++k) {
          std::snprintf(buf, sizeof buf, "%s%.10g", k ? "," : "", row[k]);
          csv += buf;
        }
        csv += "\n";
      }
      write_text_atomic(profile, csv);
    }
    return kExitOk;
  });
}
