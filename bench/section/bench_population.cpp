// Where the blobs of a viscous station accumulate, and what the population control does with them:
// the forced roll of Ikeda's rectangle A (tests/solver/section/vortex/viscous_roll.hpp, the loop of
// flow_station's advance) with the merging of population.hpp, fixed cells (levels 0, the earlier
// control) or cells that double with the distance from the body. Every quarter period: blobs by
// distance from the body (in cores), their median |Gamma| there, the blobs merged away; at the end
// the damping (B_E of the vortex-force load), the budget, and the CPU time of the run.
//
//   bench_population [panels 80] [steps_per_period 120] [cycles 3] [seed 1] [levels 6] [merge_every 5]
//                    [merge_from_cores 6] [merge_cell_cores 1] [near_cell_cores] [amp_rad 0.23] [smooth_every 10]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fmt/format.h>

#include <Eigen/Core>

#include "solver/section/vortex/viscous_roll.hpp"

int main(int argc, char** argv) {
  using namespace ssfsrvm::section;
  Eigen::setNbThreads(1);
  const int panels = argc > 1 ? std::atoi(argv[1]) : 80;
  const int per = argc > 2 ? std::atoi(argv[2]) : 120;
  const int cycles = argc > 3 ? std::atoi(argv[3]) : 3;
  const unsigned long seed = argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 1;
  const int levels = argc > 5 ? std::atoi(argv[5]) : vortex::StationVortices::kDefaultMergeLevels;
  const int every = argc > 6 ? std::atoi(argv[6]) : 5;
  const double from = argc > 7 ? std::atof(argv[7]) : 6;
  const double cell = argc > 8 ? std::atof(argv[8]) : 1;
  const double near = argc > 9 ? std::atof(argv[9]) : vortex::StationVortices::kDefaultMergeNearCell;
  const double amp = argc > 10 ? std::atof(argv[10]) : 0.23;
  const int smooth = argc > 11 ? std::atoi(argv[11]) : 10;
  if (panels < 8 || per < 8 || cycles < 1 || levels < 0 || from <= 0 || cell <= 0 || near < 0) {
    fmt::print(stderr, "bench_population: bad arguments (panels >= 8, steps >= 8, cycles >= 1, levels >= 0, from > 0, cell > 0)\n");
    return 2;
  }
  const double edges[] = {0, 1.5, 3, 6, 12, 24, 48, 1e300};
  constexpr int kBands = 7;
  fmt::print("panels {} steps/period {} cycles {} seed {} merge: levels {} every {} from {} cores, cell {} cores, near cell {} cores; smoothing every {} steps\n",
             panels, per, cycles, seed, levels, every, from, cell, near, smooth);
  fmt::print("{:>6} {:>7} | blobs by distance from the body in cores: [0,1.5) [1.5,3) [3,6) [6,12) [12,24) [24,48) [48,-) | median |G| "
             "[0,1.5) [3,6) [12,24) | merged away (total)\n",
             "step", "blobs");
  const std::clock_t c0 = std::clock();
  const auto r = test::viscousRoll(
      panels, per, cycles, seed, amp, 3, smooth, 1, 0,
      [&](vortex::StationVortices& v) {
        v.setMerging(from, cell, every);
        v.setMergeLevels(levels);
        v.setMergeNearCell(near);
      },
      [&](int n, const vortex::StationVortices& v, const Contour& body) {
        if ((n + 1) % std::max(per / 4, 1) != 0) return;
        int count[kBands] = {};
        std::vector<double> ag[kBands];
        for (std::size_t j = 0; j < v.positions().size(); ++j) {
          const double d = vortex::StationVortices::distanceToContour(body, v.positions()[j]) / v.core();
          int b = 0;
          while (d >= edges[b + 1]) ++b;
          ++count[b], ag[b].push_back(std::abs(v.circulations()[j]));
        }
        auto median = [](std::vector<double> a) {
          if (a.empty()) return 0.0;
          std::nth_element(a.begin(), a.begin() + static_cast<long>(a.size() / 2), a.end());
          return a[a.size() / 2];
        };
        fmt::print("{:>6} {:>7} | {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} | {:.2e} {:.2e} {:.2e} | {} ({})\n", n + 1,
                   v.positions().size(), count[0], count[1], count[2], count[3], count[4], count[5], count[6], median(ag[0]),
                   median(ag[2]), median(ag[4]), v.lastMergedAway(), v.mergedAway());
        std::fflush(stdout);
      });
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  fmt::print("B_E (vortex-force load) {:.4f} N m s/m (B44 {:.4f}, potential {:.4f}); wall relation B_E {:.4f}; blobs {}; "
             "circulation total {:.3e}, budget residual {:.2e}, created |G| {:.4g}; CPU {:.1f} s (viscous + potential runs)\n",
             r.b44_vortex - r.b44_potential_end, r.b44_vortex, r.b44_potential_end, r.b44_wall - r.b44_potential, r.blobs,
             r.budget.total, r.budget.residual(), r.budget.created_abs, cpu);
}
