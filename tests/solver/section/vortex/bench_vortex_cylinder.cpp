// Convergence study of the impulsive cylinder (solver/section/vortex/cylinder): Cd(T) for given
// Re, panels, dt, seeds. Usage: bench_vortex_cylinder RE T_END SEEDS PANELS DT [WINDOW [blobs|sheets [FIRST_SEED [SHEET_WALKS]]]]
// (numbers in solver/section/README.md).
#include <cstdio>
#include <cstdlib>

#include "solver/section/vortex/cylinder.hpp"
#include "solver/section/vortex/station_vortices.hpp"

int main(int argc, char** argv) {
  using namespace ssfsrvm::section::vortex;
  if (argc < 6) {
    std::fprintf(stderr, "usage: %s RE T_END SEEDS PANELS DT [WINDOW [blobs|sheets [FIRST_SEED [SHEET_WALKS]]]]\n", argv[0]);
    return 2;
  }
  CylinderSpec c;
  c.re = std::atof(argv[1]);
  c.t_end = std::atof(argv[2]);
  c.seeds = std::atoi(argv[3]);
  c.panels = std::atoi(argv[4]);
  c.dt = std::atof(argv[5]);
  if (argc > 6) c.window = std::atof(argv[6]);
  if (argc > 7) c.wall_sheets = parseWallLayer(argv[7], "wall layer (argument 7)") == WallLayer::Sheets;
  if (argc > 8) c.first_seed = std::strtoull(argv[8], nullptr, 10);
  if (argc > 9) c.sheet_walks = std::atof(argv[9]);
  const CylinderResult r = runImpulsiveCylinder(c);
  std::printf("# T cd_impulse std cd_vortex_force std lamb_x\n");
  for (std::size_t i = 0; i < r.T.size(); ++i)
    std::printf("%.2f %.4f %.4f %.4f %.4f %.4f\n", r.T[i], r.cd_mean[i], r.cd_std[i], r.cd_vortex_mean[i], r.cd_vortex_std[i],
                r.cd_lamb_mean[i]);
  std::printf("panels %d dt %g core %g blobs %zu sheets %zu delta_L %g residual %g seconds %.1f\n", r.panels, r.dt, r.core, r.blobs_end,
              r.sheets_end, r.sheet_thickness, r.budget_residual, r.seconds);
  return 0;
}
