// The roll damping of one flow station whose section deforms as a passing hull's does
// (deforming_roll.hpp), inviscid and viscous: the forward-speed load's potential limit.
//   bench_deforming_roll VARIANT GROWTH [NU] [CYCLES] [PANELS] [AMPLITUDE] [SEED]
// VARIANT: inviscid | quadratic (inviscid with -rho |u|^2 / 2) | sheets | sheets-before | sheets-remap |
// sheets-vdef | blobs, the sheets' variants with a trailing -thick: a layer 1 m thick; GROWTH 1/s (beam and
// draft (1 + GROWTH (t - t_end)) times the midship's: > 0 a bow entering, < 0 a stern leaving).
#include <Eigen/Core>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "deforming_roll.hpp"

using namespace ssfsrvm::section;

int main(int argc, char** argv) {
  Eigen::setNbThreads(1);
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_deforming_roll inviscid|quadratic|sheets|blobs GROWTH [NU] [CYCLES] [PANELS] [AMPLITUDE] [SEED]\n");
    return 2;
  }
  const std::string variant = argv[1];
  test::DeformingRollSpec c;
  c.growth = std::atof(argv[2]);
  const double nu = argc > 3 ? std::atof(argv[3]) : 1e-6;
  c.cycles = argc > 4 ? std::atoi(argv[4]) : 2;
  c.panels = argc > 5 ? std::atoi(argv[5]) : 80;
  c.amplitude = argc > 6 ? std::atof(argv[6]) : 0.1;
  c.t_mid = c.cycles * c.period;
  StationSpec s = test::deformingRollStation(c);
  s.seed = argc > 7 ? std::strtoull(argv[7], nullptr, 10) : 1;
  s.nu = nu;
  if (variant == "quadratic") s.quadratic_pressure = true;
  // sheets-before: the deforming-wall terms off (sheets kept at their arclength, no V_def in their
  // force); sheets-remap / sheets-vdef: one of them on.
  bool remap = true, vdef = true, thick = false;
  std::string layer = variant;
  // A trailing "-thick": a layer 1 m thick (no release but at corners: all the wall vorticity in sheets).
  if (layer.size() > 6 && layer.substr(layer.size() - 6) == "-thick") thick = true, layer = layer.substr(0, layer.size() - 6);
  const std::string base = layer;
  if (base == "sheets-before") remap = vdef = false, layer = "sheets";
  if (base == "sheets-remap") vdef = false, layer = "sheets";
  if (base == "sheets-vdef") remap = false, layer = "sheets";
  if (layer == "sheets" || layer == "blobs") s.viscous = true, s.wall_layer = layer;
  const auto r = test::deformingRoll(c, s, [&](vortex::StationVortices& v) {
    if (thick) v.setWallLayer(vortex::WallLayer::Sheets, 1.0, M_PI / 3, vortex::StationVortices::kDefaultSheetSplit);
    v.setDeformingWall(remap, vdef);
  });
  std::printf("%s growth %+.4f 1/s nu %.3g cycles %d panels %d amp %.3f: B44 %.5f N m s/m, viscous part %.5f "
              "(vortex force %.5f, viscous term %.5f, slip %.5f; frame diagnostic %.5f); potential speed terms %.5f (quadratic %.5f)\n",
              variant.c_str(), c.growth, nu, c.cycles, c.panels, c.amplitude, r.b44, r.b44_viscous, r.b44_parts[0], r.b44_parts[1],
              r.b44_parts[2], r.b44_parts[3], r.b44_speed_terms, r.b44_speed_quadratic);
  std::printf("  mean viscous part (%.4f, %.4f, %.5f), mean body-frame quadratic (%.4f, %.4f, %.5f)\n", r.mean_viscous(0),
              r.mean_viscous(1), r.mean_viscous(2), r.mean_speed_quadratic(0), r.mean_speed_quadratic(1), r.mean_speed_quadratic(2));
  return 0;
}
