// The prototype blob field of a free-surface station (solver/section/vortex/station_vortices): the
// parts that work. Not used by flow_station yet (its loads are wrong, see the header).
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "solver/section/vortex/station_vortices.hpp"

using namespace ssfsrvm::section;

namespace {
double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}
}  // namespace

// A half-immersed circle (R 0.14 m, 60 panels) rolling at 1 rad/s in calm water: the slip is
// omega R = 0.14 m/s everywhere. One creation step (blobs one core = 0.01 m off the wall, none within
// 3 cores of the surface) must take the rms slip under half of that (measured 0.047). Four more
// creations keep the slip and the total circulation bounded (within 10% of the first step's).
// Also checked: a cut down to the bottom instead of the counter-vortex left the slip unchanged.
TEST(StationVortices, CreationCancelsMostOfTheSlipOfARollingCircle) {
  const Contour body = circleSection(0.14, 0, 1024);
  FlowSpec f;
  f.domain.depth = 0.78;
  f.domain.half_length = 6.4;
  f.domain.body_panels = 60;
  f.domain.fs_dx = 0.078;
  f.domain.fs_dx_near = 0.01;
  f.domain.fs_growth = 1.15;
  f.domain.closure_dx_max = 0.2;
  f.beach = {2.3, 6.28};
  auto vort = std::make_shared<vortex::StationVortices>(1e-6, 0.01, 1000, 1);
  vort->setCentre({0, -0.07});
  const SectionFlow flow(&body, f, vort);
  const Eigen::VectorXd phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize()));
  const Vec3d vel(0, 0, 1.0);
  const double before = rms(vort->slip(flow, flow.solveBoundary(phi, vel), vel));
  vort->step(flow, phi, vel, &body, 1e-5);
  const double after = rms(vort->slip(flow, flow.solveBoundary(phi, vel), vel));
  const double circ1 = vort->budget().total;
  for (int i = 0; i < 4; ++i) vort->step(flow, phi, vel, &body, 1e-5);
  const double later = rms(vort->slip(flow, flow.solveBoundary(phi, vel), vel));
  fmt::print("rolling circle: rms slip {:.4f} -> {:.4f} -> {:.4f} m/s, circulation {:.4g} -> {:.4g} m^2/s\n", before, after,
             later, circ1, vort->budget().total);
  EXPECT_NEAR(before, 0.14, 0.005);
  EXPECT_LT(after, 0.5 * before);
  EXPECT_LT(later, 0.5 * before);
  EXPECT_NEAR(vort->budget().total, circ1, 0.1 * std::abs(circ1));
  EXPECT_LT(std::abs(vort->budget().residual()), 1e-12);
}
