// Earth-fixed station planes: births at the bow, retirements behind the stern, sections of a
// prismatic hull that do not change as it passes, and the pose convention of the hydrostatics.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/common/error.hpp"
#include "solver/geometry/shapes.hpp"
#include "solver/geometry/slicing.hpp"
#include "solver/ship/planes.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::ship;
using geometry::Vec3;

TEST(TrackPlanes, AtZeroSpeedThePlanesSitAlongTheHull) {
  TrackPlanes planes({0.1, 0.0, 0.0}, -1.0, 1.0, 0.0);
  EXPECT_EQ(planes.active().size(), 21u);  // -1.0, -0.9, ..., 1.0
  const auto c = planes.advance(100.0);
  EXPECT_TRUE(c.born.empty());
  EXPECT_TRUE(c.retired.empty());
  EXPECT_NEAR(planes.active().front().x, -1.0, 1e-12);
}

TEST(TrackPlanes, PlanesAreBornAheadAndRetiredBehindAndTheirNumberStaysBounded) {
  const double u = 2.0, spacing = 0.1;
  TrackPlanes planes({spacing, 0.3, 0.5}, -1.0, 1.0, u);
  const std::size_t window = planes.active().size();
  long born = 0, retired = 0;
  for (int n = 1; n <= 1000; ++n) {
    const auto c = planes.advance(0.01 * n);  // 20 m run, ten hull lengths
    born += static_cast<long>(c.born.size());
    retired += static_cast<long>(c.retired.size());
    ASSERT_LE(planes.active().size(), window + 1);
    for (long id : c.born) EXPECT_GE(static_cast<double>(id) * spacing - u * 0.01 * n, 1.3 - spacing - 1e-9);  // at the bow end
    for (const auto& p : planes.active()) {
      EXPECT_GE(p.x, -1.5 - 1e-9);
      EXPECT_LE(p.x, 1.3 + 1e-9);
    }
  }
  EXPECT_NEAR(static_cast<double>(born), 20.0 / spacing, 1.0);
  EXPECT_NEAR(static_cast<double>(retired), 20.0 / spacing, 1.0);
  // A plane keeps its identity while the hull passes: the same id at a position moved by -U dt.
  const long id = planes.active()[3].id;
  const double x = planes.active()[3].x;
  planes.advance(10.0 + 0.01);
  bool found = false;
  for (const auto& p : planes.active())
    if (p.id == id) {
      found = true;
      EXPECT_NEAR(p.x, x - u * 0.01, 1e-9);
    }
  EXPECT_TRUE(found);
}

TEST(TrackPlanes, APrismaticHullShowsTheSameSectionInEveryPlane) {
  // Forward speed with all planes identical (issue 6's check for the coupling) starts here: a box
  // sees the same section wherever the plane cuts it.
  const geometry::TriMesh box = geometry::boxHull(4.0, 0.5, 0.4, 8, 8);
  BodyPose pose;
  pose.centre = Vec3(2.0, 0, 0.2);
  pose.draft = 0.2;
  TrackPlanes planes({0.25, 0.0, 0.0}, -2.0, 2.0, 1.5);
  for (double t : {0.0, 0.37, 1.1}) {
    planes.advance(t);
    planes.cut(box, pose);
    for (const auto& p : planes.active()) {
      if (std::abs(p.x) > 1.99) continue;  // planes at the very ends
      ASSERT_EQ(p.loops.size(), 1u) << p.x;
      EXPECT_NEAR(geometry::areaBelow(p.loops[0], 0.0), 0.5 * 0.2, 1e-12);
    }
  }
}

TEST(TrackPlanes, PoseMatchesTheFloatingPositionOfTheHydrostatics) {
  const geometry::TriMesh box = geometry::boxHull(4.0, 0.5, 0.4, 8, 8);
  BodyPose pose;
  pose.centre = Vec3(2.0, 0, 0.2);  // on the waterline at mid-length
  pose.draft = 0.2;
  pose.motion = Eigen::Vector4d(0.0, 0.0, 0.15, 0.02);
  geometry::FloatingPosition fp{0.2, 0.15, 0.02, 2.0};
  for (const auto& v : box.vertices) {
    const Vec3 a = pose.toTranslating(v), b = fp.toEarth(v);
    EXPECT_NEAR(a.x(), b.x() - 2.0, 1e-12);  // the translating frame's x is measured from O^
    EXPECT_NEAR(a.y(), b.y(), 1e-12);
    EXPECT_NEAR(a.z(), b.z(), 1e-12);
  }
  EXPECT_THROW(TrackPlanes({0.0, 0, 0}, -1, 1, 0), InputError);
}
