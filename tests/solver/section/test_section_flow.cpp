// SectionFlow's two forms of the rest force (solver/section/section_flow.hpp).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <vector>

#include "solver/section/section_flow.hpp"
#include "solver/section/shapes2d.hpp"
#include "support/circle_tank.hpp"

using namespace ssfsrvm::section;

// A deforming section (forward speed) has a normal acceleration d V_n / dt on its body, set as the
// body stream function's rate. surfaceRest, the pressure term of the viscous stations' vortex-force
// load, must carry it as evaluate().rest does: before, it imposed no flux on the body and dropped
// the hull's growth-rate pressure (U^2 S'') from every viscous plane at speed.
TEST(SectionFlow, SurfaceRestCarriesTheDeformingContoursNormalAcceleration) {
  const Contour body = circleSection(0.14, 0, 1024);
  SectionFlow flow(&body, ssfsrvm::test::circleTank());
  const auto m = static_cast<Eigen::Index>(flow.surfaceSize());
  std::srand(11);
  const Eigen::VectorXd eta = 0.01 * Eigen::VectorXd::Random(m), phi = 0.01 * Eigen::VectorXd::Random(m);
  const Vec3d vel(0.1, -0.05, 0.3);
  const Vec3d calm_rate = flow.surfaceRest(0.3, eta, phi);

  // A uniform outward normal acceleration a_n on the wetted half: psi_t = a_n s from the middle of
  // the body (zero net flux at the ends' mean, as the flow station lays it).
  const Domain& d = flow.domain();
  std::vector<double> psi_t(d.size(), 0.0);
  const double a_n = 0.2;
  double s = 0;
  for (std::size_t k = 0; k < d.body.size(); ++k) {
    if (k > 0) s += std::abs(d.z[d.body[k]] - d.z[d.body[k - 1]]);
    psi_t[d.body[k]] = a_n * s;
  }
  const double mid = 0.5 * (psi_t[d.body.front()] + psi_t[d.body.back()]);
  for (int b : d.body) psi_t[b] -= mid;
  flow.setBodyStreamFunctionRate(psi_t);

  const Vec3d a = flow.surfaceRest(0.3, eta, phi), b = flow.evaluate(0.3, eta, phi, vel).rest;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a(k), b(k), 1e-9 * b.norm()) << k;
  // The growth term is not small against the surface's own: it moves the heave load by a fair part.
  EXPECT_GT(std::abs(a(1) - calm_rate(1)), 0.1 * std::abs(calm_rate(1)));
}
