// Convergence study of the in-line oscillating cylinder (solver/section/vortex/oscillating_cylinder)
// against Dutsch et al. (1998) fig. 10. Usage:
//   bench_oscillating_cylinder DATA_FILE RE KC PANELS STEPS_PER_PERIOD CYCLES ANALYSIS SEEDS [FIRST_SEED] [BINS] [WINDOW] [blobs|sheets] [SHEET_WALKS]
// prints the phase-binned Cd (t/T, vortex force and its seed std, slope of I* and its seed std, full
// impulse), the Morison fits and the vortex force's errors
// against the data relative to its amplitude (numbers in the report / solver/section/README.md).
#include <cstdio>
#include <cstdlib>

#include "dutsch_compare.hpp"
#include "solver/section/vortex/station_vortices.hpp"

int main(int argc, char** argv) {
  using namespace ssfsrvm::section::vortex;
  if (argc < 9) {
    std::fprintf(stderr, "usage: %s DATA_FILE RE KC PANELS STEPS_PER_PERIOD CYCLES ANALYSIS SEEDS [FIRST_SEED] [BINS] [WINDOW] [blobs|sheets] [SHEET_WALKS]\n", argv[0]);
    return 2;
  }
  OscillatingCylinderSpec s;
  s.re = std::atof(argv[2]);
  s.kc = std::atof(argv[3]);
  s.panels = std::atoi(argv[4]);
  s.steps_per_period = std::atoi(argv[5]);
  s.cycles = std::atoi(argv[6]);
  s.analysis = std::atoi(argv[7]);
  s.seeds = std::atoi(argv[8]);
  if (argc > 9) s.first_seed = std::strtoull(argv[9], nullptr, 10);
  if (argc > 10) s.bins = std::atoi(argv[10]);
  if (argc > 11) s.window = std::atof(argv[11]);
  if (argc > 13) s.sheet_walks = std::atof(argv[13]);
  if (argc > 12) s.wall_sheets = parseWallLayer(argv[12], "wall layer (argument 12)") == WallLayer::Sheets;
  const OscillatingCylinderResult r = runOscillatingCylinder(s);
  for (std::size_t j = 0; j < r.phase.size(); ++j)
    std::printf("%.4f %.4f %.4f %.4f %.4f %.4f\n", r.phase[j], r.cd[j], r.cd_std[j], r.cd_impulse[j], r.cd_impulse_std[j], r.cd_full_impulse[j]);
  const auto data = test::readDutschFig10(argv[1]);
  const auto c = test::compareWithDutsch(r, data);
  std::printf("slope of I*: Morison Cd %.4f Cm %.4f; the vortex force's viscous wall term Cd %.4f Cm %.4f\n", r.impulse_cd, r.impulse_cm,
              r.viscous_cd, r.viscous_cm);
  std::printf("vortex force: Morison Cd %.4f Cm %.4f | data amplitude %.4f sim amplitude %.4f | max error %.4f (%.1f%% of amplitude) at t/T %.3f, "
              "rms %.4f (%.1f%%) | core %.4g dt %.4g blobs %zu sheets %zu residual %.2g seconds %.1f\n",
              r.morison_cd, r.morison_cm, c.amplitude, c.sim_amplitude, c.max_error, 100 * c.max_error / c.amplitude, c.max_error_at,
              c.rms_error, 100 * c.rms_error / c.amplitude, r.core, r.dt, r.blobs_end, r.sheets_end, r.budget_residual, r.seconds);
  return 0;
}
