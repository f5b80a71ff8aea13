// The plate's Keulegan-Carpenter trend (solver/section/vortex/oscillating_plate): Cd over a list of
// KC at one beta, and the least-squares log-log slope (Cd ~ KC^(-1/3) expected). Usage:
//   bench_oscillating_plate BETA PANELS SEEDS CYCLES ANALYSIS MIN_STEPS STEPS_PER_KC KC...
// (steps per period max(MIN_STEPS, STEPS_PER_KC x KC); numbers in the report / solver/section/README.md).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "solver/section/vortex/oscillating_plate.hpp"

int main(int argc, char** argv) {
  using namespace ssfsrvm::section::vortex;
  if (argc < 9) {
    std::fprintf(stderr, "usage: %s BETA PANELS SEEDS CYCLES ANALYSIS MIN_STEPS STEPS_PER_KC KC...\n", argv[0]);
    return 2;
  }
  std::vector<double> lk, lc;
  for (int a = 8; a < argc; ++a) {
    PlateSpec p;
    p.beta = std::atof(argv[1]);
    p.panels = std::atoi(argv[2]);
    p.seeds = std::atoi(argv[3]);
    p.cycles = std::atoi(argv[4]);
    p.analysis = std::atoi(argv[5]);
    p.kc = std::atof(argv[a]);
    p.steps_per_period = std::max(std::atoi(argv[6]), static_cast<int>(std::lround(std::atof(argv[7]) * p.kc)));
    const PlateResult r = runOscillatingPlate(p);
    std::printf("KC %g: Cd %.4f +- %.4f (seed std), Ca %.4f; full impulse Cd %.4f Ca %.4f; seeds:", p.kc, r.cd_mean, r.cd_std, r.ca_mean,
                r.cd_full_impulse, r.ca_full_impulse);
    for (double c : r.cd) std::printf(" %.4f", c);
    std::printf("; %d steps/period, %zu blobs, %.1f s\n", p.steps_per_period, r.blobs_end, r.seconds);
    std::fflush(stdout);
    lk.push_back(std::log(p.kc)), lc.push_back(std::log(r.cd_mean));
  }
  const double n = static_cast<double>(lk.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < lk.size(); ++i) sx += lk[i], sy += lc[i], sxx += lk[i] * lk[i], sxy += lk[i] * lc[i];
  std::printf("log-log slope %.4f (KC^(-1/3): -0.3333)\n", (n * sxy - sx * sy) / (n * sxx - sx * sx));
  return 0;
}
