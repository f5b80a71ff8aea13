// The viscous station's wall layer of sheets on a deforming section (forward speed: the hull's cut
// in a plane changes every step): solver/section/README.md, "Vortex-force load", the deforming wall.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <fmt/format.h>

#include "deforming_roll.hpp"

using namespace ssfsrvm::section;

namespace {

test::DeformingRollSpec growingUpright() {
  test::DeformingRollSpec c;
  c.amplitude = 0;  // held upright
  c.growth = 0.08;  // beam and draft (1 + 0.08 (t - 2.53 s)): a bow entering the plane
  c.cycles = 1, c.analysed = 1;
  c.t_mid = c.period;
  return c;
}

}  // namespace

// A symmetric section growing while held upright (KVLCC2's midship box at 1:68, 0.8 -> 1.0 of its size
// over 2.53 s, 80 panels, sheets, nu 1e-6, seed 1): the flow is mirror-symmetric but for the random
// walk, so the mean roll moment of the viscous part over the run is the walk's noise. Before the
// sheets were moved to the nearest point of the new wall they kept their arclength from the starboard
// waterline, and the growing girth slid the whole layer toward starboard: a mean roll moment (and the
// 1.75 degree heel of the KVLCC2 run at 15.5 kn). Measured: -0.00531 N m/m kept at the arclength
// (setDeformingWall(false, true)), +0.00047 moved to the nearest point (2 cycles; 1 cycle below),
// against the mean heave force -0.22 N/m times the half beam 0.43 m (0.095 N m/m). Asserted: under
// a quarter of the arclength layer's moment, and that one above 0.002 N m/m (the fault is seen).
TEST(StationVorticesSpeed, SheetsOnAGrowingSymmetricSectionDoNotRollIt) {
  Eigen::setNbThreads(1);
  const auto c = growingUpright();
  StationSpec s = test::deformingRollStation(c);
  s.viscous = true, s.wall_layer = "sheets";
  double moment[2];
  for (int remap = 0; remap < 2; ++remap) {
    const auto r = test::deformingRoll(c, s, [&](vortex::StationVortices& v) { v.setDeformingWall(remap == 1, true); });
    moment[remap] = r.mean_viscous(2);
    fmt::print("growing upright box, sheets {}: mean viscous load ({:+.4f} N/m, {:+.4f} N/m, {:+.5f} N m/m)\n",
               remap ? "at the nearest point" : "at their arclength", r.mean_viscous(0), r.mean_viscous(1), r.mean_viscous(2));
  }
  EXPECT_GT(std::abs(moment[0]), 0.002);
  EXPECT_LT(std::abs(moment[1]), 0.25 * std::abs(moment[0]));
}
