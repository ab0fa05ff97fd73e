// crater-solve CHECKPOINT [--until T] [--steps N] [-o DIR] [-q]
// Advances a checkpoint written by crater-pre (or by an earlier crater-solve) and writes
// later checkpoints on the scene's schedule. Exit codes: 0 done, 1 run failure, 2 bad input.
#include <malloc.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "core/program.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "solve/driver.hpp"

using namespace crater;

static void usage(FILE* out) {
  std::fprintf(out,
               "usage: crater-solve CHECKPOINT [--until T] [--steps N] [-o DIR] [--threads N] [-q]\n"
               "  --until T    stop at time T (e.g. 2e-5 or \"20 us\"); default: the scene's end time\n"
               "  --steps N    stop after N steps\n"
               "  -o DIR       write checkpoints to DIR (default: beside CHECKPOINT)\n"
               "  --threads N  OpenMP threads\n"
               "  -q           quiet: no progress lines\n");
}

int main(int argc, char** argv) {
  // A step allocates and frees grid-sized scratch (level sets, node velocities, ghost
  // flags); glibc would give those pages back to the kernel and fault them in afresh every
  // step (a sixth of a 400 x 1000 plugging step on one thread). Arrays up to 32 MiB come
  // from the heap and freed memory stays there. Values are unaffected.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  SolveOptions o;
  return run_program("crater-solve", [&]() -> int {
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k];
      auto value = [&](const char* name) -> std::string {
        if (k + 1 >= argc) throw InputError(std::string() + name + " needs a value");
        return argv[++k];
      };
      if (a == "-h" || a == "--help") { usage(stdout); return kExitOk; }
      else if (a == "-q" || a == "--quiet") o.quiet = true;
      else if (a == "--until") {
        std::string v = value("--until");
        // A bare number is seconds; anything else must parse as a time with its unit.
        char* end = nullptr;
        o.until = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end) {
          try { o.until = parse_quantity(v, dim::time); } catch (const std::exception& e) {
            throw InputError(std::string("--until: ") + e.what());
          }
        }
        if (o.until < 0) throw InputError("--until: must be >= 0");
      } else if (a == "--steps") {
        std::string v = value("--steps");
        char* end = nullptr;
        o.steps = std::strtoll(v.c_str(), &end, 10);
        if (*end || o.steps < 0) throw InputError("--steps: '" + v + "' is not a non-negative integer");
      } else if (a == "-o") o.out_dir = value("-o");
      else if (a == "--threads") {
        std::string v = value("--threads");
        char* end = nullptr;
        long n = std::strtol(v.c_str(), &end, 10);
        if (end == v.c_str() || *end || n < 1 || n > 1024)
          throw InputError("--threads: '" + v + "' is not a thread count (1..1024)");
        o.threads = int(n);
      }
      else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "' (see --help)");
      else if (o.checkpoint.empty()) o.checkpoint = a;
      else throw InputError("more than one checkpoint given ('" + a + "')");
    }
    if (o.checkpoint.empty()) throw InputError("no checkpoint given (usage: crater-solve CHECKPOINT [options], see --help)");
    return run_solver(o);
  });
}
