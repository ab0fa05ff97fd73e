#include "postprocess/run_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "core/errors.hpp"

namespace crater {

namespace {
// Reads a number after "key": in a one-line JSON record (the solver's own log format).
double json_number(const std::string& line, const std::string& key) {
  auto p = line.find("\"" + key + "\":");
  if (p == std::string::npos) return 0.0;
  return std::atof(line.c_str() + p + key.size() + 3);
}
}  // namespace

RunFolder scan_run_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  RunFolder r;
  r.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": not a run folder");
  static const std::regex ckpt("[0-9]{4,}\\.h5");
  for (const auto& e : fs::directory_iterator(dir))
    if (std::regex_match(e.path().filename().string(), ckpt)) r.checkpoints.push_back(e.path().string());
  std::sort(r.checkpoints.begin(), r.checkpoints.end());
  if (r.checkpoints.empty()) throw InputError(dir + ": holds no checkpoint (NNNN.h5)");
  std::ifstream log(dir + "/solve_log.jsonl");
  for (std::string line; std::getline(log, line);) {
    r.steps += (long long)json_number(line, "steps");
    r.wall_s += json_number(line, "wall_s");
    r.interface_tracking_s += json_number(line, "interface_tracking_s");
    r.crack_s += json_number(line, "crack_s");
  }
  return r;
}

}  // namespace crater
