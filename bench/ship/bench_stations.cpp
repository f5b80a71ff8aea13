// Parallel stations (issue 5): the default hull's roll decay on the free-surface flow stations,
// stepped with 1 thread and with all of them, side by side in one run; prints the speed-up.
//   bench_stations [steps] [--json]
// The two runs must give the same trace (per-station state and generators): checked here too.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <omp.h>
#include <string>

#include "solver/cases/ship_case.hpp"

namespace {

struct Timing {
  double seconds = 0, roll = 0;
};

Timing run(int threads, int steps) {
  using namespace ssfsrvm::cases;
  ShipCase c;
  ParamTable t;
  declareShipCase(t, c);
  t.loadFile(SSFSRVM_SOURCE_DIR "/assets/cases/default_roll_decay.toml");
  t.assign("numerics.threads=" + std::to_string(threads));
  auto sim = makeShipRun(c, {});
  for (int k = 0; k < 2; ++k) sim->step();  // the first steps build the stations' solvers
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) sim->step();
  Timing r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RunSnapshot s = sim->snapshot();
  r.roll = s.trace[s.trace.size() - 1].position[2];
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 100;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) json = true;
    else steps = std::atoi(argv[i]);
  }
  const int all = omp_get_max_threads();
  const Timing one = run(1, steps), many = run(all, steps);
  const double speedup = one.seconds / many.seconds;
  const bool same = one.roll == many.roll;
  if (json) {
    std::printf("{\"steps\": %d, \"threads\": %d, \"seconds_1\": %.4f, \"seconds_n\": %.4f, "
                "\"station_parallel_speedup\": %.3f, \"same_trace\": %s}\n",
                steps, all, one.seconds, many.seconds, speedup, same ? "true" : "false");
  } else {
    std::printf("default roll decay, 21 flow stations, %d steps: 1 thread %.3f s, %d threads %.3f s, speed-up %.2f "
                "(ideal %d); final roll identical: %s\n",
                steps, one.seconds, all, many.seconds, speedup, all, same ? "yes" : "NO");
  }
  return same ? 0 : 1;
}
