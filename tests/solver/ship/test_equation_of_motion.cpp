// The 4-DOF equation of motion (seed 000 eq. (1)-(5)) against a direct strip sum and Newton's law.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "solver/ship/equation_of_motion.hpp"

using namespace ssfsrvm::ship;

namespace {
std::vector<StationLoads> randomStations(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<StationLoads> st(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix3d a;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) a(r, c) = u(rng);
    st[i].added_mass = a * a.transpose() + Eigen::Matrix3d::Identity();  // symmetric positive definite
    st[i].rest = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 100;
    st[i].lever = 2.0 * u(rng);
    st[i].width = 0.1 + 0.05 * (u(rng) + 1);
  }
  return st;
}
}  // namespace

TEST(EquationOfMotion, StripSumsEqualTheSectionalForcesOfEq3) {
  // Eq. (3): F_i = (A_4 - A a_i) dL with a_i = (x'', y'' - L gamma'', theta''); the generalised
  // forces are (sum F1, sum F2, sum F3, -sum L F2) (a vertical force at L has moment -L F about +y).
  std::mt19937 rng(7);
  const auto stations = randomStations(rng, 9);
  const Eigen::Vector4d acc(0.3, -0.7, 1.1, 0.4);
  Eigen::Vector4d q = Eigen::Vector4d::Zero();
  for (const auto& s : stations) {
    const Eigen::Vector3d ai = stationMotion(acc, s.lever);
    const Eigen::Vector3d f = (s.rest - s.added_mass * ai) * s.width;
    q += Eigen::Vector4d(f(0), f(1), f(2), -s.lever * f(1));
  }
  RigidBody massless;
  const EquationOfMotion e = assemble(massless, MotionState{}, stations);
  EXPECT_LT((q - (e.hydrodynamic_rest - e.hydrodynamic_mass * acc)).norm(), 1e-12 * q.norm());
  // The hydrodynamic mass matrix is symmetric when every A_jk,i is.
  EXPECT_LT((e.hydrodynamic_mass - e.hydrodynamic_mass.transpose()).norm(), 1e-12);
}

TEST(EquationOfMotion, RigidBodyRowsAreNewtonsLawForG) {
  // G at r = (x_g, y_g, z_g) from O^. Rolling about x: a_G = a_O + alpha x r + omega x (omega x r);
  // pitching adds the heave of G, -x_g gamma''. Rows 1-2 of eq. (1): m a_G = F.
  RigidBody body;
  body.mass = 3.0;
  body.roll_inertia = 0.5;
  body.pitch_inertia = 2.0;
  body.g = Eigen::Vector3d(0.2, 0.05, -0.1);
  body.gravity = 0.0;
  MotionState state;
  state.velocity = Eigen::Vector4d(0.1, -0.2, 0.8, 0.3);
  const Eigen::Vector4d acc(0.5, -0.3, 1.2, -0.6);
  const EquationOfMotion e = assemble(body, state, {});
  const Eigen::Vector4d force = e.matrix * acc - e.rhs;  // what the fluid must supply
  const double th2 = state.velocity(Roll) * state.velocity(Roll), ga2 = state.velocity(Pitch) * state.velocity(Pitch);
  const Eigen::Vector3d r = body.g;
  const double ay = acc(Sway) - acc(Roll) * r.z() - th2 * r.y();
  const double az = acc(Heave) + acc(Roll) * r.y() - acc(Pitch) * r.x() - (th2 + ga2) * r.z();
  EXPECT_NEAR(force(Sway), body.mass * ay, 1e-12);
  EXPECT_NEAR(force(Heave), body.mass * az, 1e-12);
  // Row 3: moment about x through O^ = I theta'' + (r x m a_O)_x, once the pitch coupling and the
  // pitch-rate term of eq. (1) are taken out.
  EXPECT_NEAR(force(Roll) + body.mass * body.g.x() * body.g.y() * acc(Pitch) +
                  body.mass * body.g.y() * body.g.z() * ga2,
              body.roll_inertia * acc(Roll) + body.mass * (r.y() * acc(Heave) - r.z() * acc(Sway)), 1e-12);
}

TEST(EquationOfMotion, FreeBodyFallsAndWeightForwardTrimsByTheHead) {
  RigidBody body;
  body.mass = 10.0;
  body.roll_inertia = 1.0;
  body.pitch_inertia = 5.0;
  const Eigen::Vector4d free_fall = solveAccelerations(body, MotionState{}, {});
  EXPECT_NEAR(free_fall(Heave), -9.81, 1e-12);
  EXPECT_NEAR(free_fall(Sway), 0, 1e-12);
  EXPECT_NEAR(free_fall(Roll), 0, 1e-12);
  EXPECT_NEAR(free_fall(Pitch), 0, 1e-12);

  // A box barge L = 2, B = 0.5 at draft T supported by its sectional buoyancy rho g B T per metre,
  // with G a little forward of O^ (the centre of buoyancy): the bow must start to go down (pitch > 0).
  const double rho = 1000, g = 9.81, L = 2.0, B = 0.5, T = 0.1;
  body.mass = rho * L * B * T;
  body.g = Eigen::Vector3d(0.02, 0, 0.05);
  std::vector<StationLoads> st;
  const int n = 20;
  for (int i = 0; i < n; ++i) {
    StationLoads s;
    s.width = L / n;
    s.lever = -L / 2 + (i + 0.5) * s.width;
    s.rest = Eigen::Vector3d(0, rho * g * B * T, 0);
    s.added_mass.diagonal() << 0.1, 0.2, 0.01;
    st.push_back(s);
  }
  const Eigen::Vector4d a = solveAccelerations(body, MotionState{}, st);
  EXPECT_GT(a(Pitch), 0);
  EXPECT_NEAR(a(Roll), 0, 1e-12);
  // With G over the centre of buoyancy the barge is in equilibrium.
  body.g.x() = 0;
  EXPECT_LT(solveAccelerations(body, MotionState{}, st).norm(), 1e-12);
}
