// Stations: cutting analytic hulls and comparing the contours with closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/mesh_check.hpp"
#include "solver/geometry/shapes.hpp"
#include "solver/geometry/slicing.hpp"

using namespace ssfsrvm::geometry;

TEST(Stations, LayoutsCoverTheLength) {
  for (Spacing sp : {Spacing::Uniform, Spacing::Cosine}) {
    const StationLayout s = layStations(20, -1.0, 3.0, sp);
    ASSERT_EQ(s.x.size(), 20u);
    double total = 0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      total += s.width[i];
      if (i > 0) {
        EXPECT_GT(s.x[i], s.x[i - 1]);
      }
    }
    EXPECT_NEAR(total, 4.0, 1e-12);
  }
  const StationLayout c = layStations(20, 0.0, 1.0, Spacing::Cosine);
  EXPECT_LT(c.width.front(), 0.5 * c.width[10]);  // narrower strips at the ends
  EXPECT_NEAR(c.width.front(), c.width.back(), 1e-12);
}

TEST(Stations, HalfImmersedCylinderSectionsAreSemicircles) {
  const double r = 0.5;
  const TriMesh cyl = cylinderHull(2.0, r, r, 720, 4);
  FloatingPosition pos{r, 0, 0, 1.0};
  const auto stations = sliceStations(cyl, pos, layStations(7, 0.0, 2.0, Spacing::Uniform));
  // The mesh is a 720-gon: its half area is (n/2) r^2 sin(2 pi / n) / 2, 1.3e-5 below pi r^2 / 2.
  const double polygon = 0.5 * 360 * r * r * std::sin(2 * M_PI / 720);
  for (const auto& st : stations) {
    ASSERT_EQ(st.loops.size(), 1u);
    const Contour& c = st.loops[0];
    EXPECT_TRUE(c.closed);
    EXPECT_GT(c.signedArea(), 0);  // counter-clockwise seen from ahead
    EXPECT_NEAR(c.signedArea(), 2 * polygon, 1e-12);
    EXPECT_NEAR(st.areaBelowSurface(), polygon, 1e-12);
    EXPECT_NEAR(polygon, M_PI * r * r / 2, 2e-5 * M_PI * r * r / 2);
  }
}

TEST(Stations, WigleySectionAreasAndVolume) {
  // Wigley hull: A(x) = (2/3) B T (1 - xi^2), V = (4/9) L B T (closed form, see test_hydrostatics).
  const double L = 4.0, B = 0.4, T = 0.25;
  const TriMesh w = wigleyHull(L, B, T, 0.4, 401, 121);
  FloatingPosition pos{T, 0, 0, 0.5 * L};
  const int n = 200;
  const auto stations = sliceStations(w, pos, layStations(n, 0.0, L, Spacing::Uniform));
  double volume = 0;
  for (const auto& st : stations) {
    const double xi = 2 * (st.x - 0.5 * L) / L;
    const double exact = 2.0 / 3.0 * B * T * (1 - xi * xi);
    EXPECT_NEAR(st.areaBelowSurface(), exact, 1e-3 * (2.0 / 3.0 * B * T)) << "x = " << st.x;
    volume += st.areaBelowSurface() * st.width;
  }
  EXPECT_NEAR(volume, 4.0 / 9.0 * L * B * T, 1e-3 * 4.0 / 9.0 * L * B * T);
}

TEST(Stations, HeeledBoxKeepsItsImmersedArea) {
  // Wall-sided box heeled about the waterline centre: the wedges in and out are equal, so the
  // immersed section area stays B T while neither deck edge nor bilge emerges.
  const double B = 1.0, T = 0.3;
  const TriMesh box = boxHull(2.0, B, 0.6, 4, 12);
  for (double heel_deg : {5.0, 15.0, 25.0}) {
    FloatingPosition pos{T, heel_deg * M_PI / 180, 0, 1.0};
    const auto st = sliceStations(box, pos, layStations(3, 0.0, 2.0, Spacing::Uniform));
    for (const auto& s : st) EXPECT_NEAR(s.areaBelowSurface(), B * T, 1e-12) << heel_deg;
  }
}

TEST(Stations, TrimmedBoxDepthGrowsTowardTheBow) {
  // Bow-down trim theta about (x_ref, 0, T): immersed depth at earth x is T / cos(theta) + (x - x_ref) tan(theta).
  const double B = 1.0, T = 0.3, th = 2.0 * M_PI / 180;
  const TriMesh box = boxHull(4.0, B, 0.8, 8, 8);
  FloatingPosition pos{T, 0, th, 2.0};
  for (double x : {0.5, 1.5, 2.0, 3.2}) {
    const auto loops = sliceMesh(toEarth(box, pos), x);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_NEAR(areaBelow(loops[0], 0.0), B * (T / std::cos(th) + (x - 2.0) * std::tan(th)), 1e-12) << x;
  }
}

TEST(Stations, SeveralLoopsAndVanishingSections) {
  // Twin boxes (a catamaran) and a plane beyond the hull.
  TriMesh cat = boxHull(2.0, 0.3, 0.4, 4, 4);
  TriMesh other = cat;
  for (auto& v : cat.vertices) v.y() += 0.5;
  for (auto& v : other.vertices) v.y() -= 0.5;
  append(cat, other);
  const auto loops = sliceMesh(cat, 1.0);
  ASSERT_EQ(loops.size(), 2u);
  for (const auto& l : loops) {
    EXPECT_TRUE(l.closed);
    EXPECT_NEAR(l.signedArea(), 0.3 * 0.4, 1e-12);
  }
  EXPECT_TRUE(sliceMesh(cat, 2.5).empty());
  EXPECT_TRUE(sliceMesh(cat, -0.1).empty());
  // A plane through a row of vertices counts them ahead of it and still gives one clean loop.
  EXPECT_EQ(sliceMesh(boxHull(2.0, 0.3, 0.4, 4, 4), 0.5).size(), 1u);
}

TEST(Stations, OpenDeckGivesAChainFromStarboardToPort) {
  TriMesh box = boxHull(2.0, 1.0, 0.6, 4, 6);
  std::erase_if(box.triangles, [&](const Triangle& t) {
    return box.vertices[t[0]].z() == 0.6 && box.vertices[t[1]].z() == 0.6 && box.vertices[t[2]].z() == 0.6;
  });
  ASSERT_GT(checkMesh(box).boundary_edges, 0u);
  const auto loops = sliceMesh(toEarth(box, FloatingPosition{0.3, 0, 0, 1.0}), 1.0);
  ASSERT_EQ(loops.size(), 1u);
  const Contour& c = loops[0];
  EXPECT_FALSE(c.closed);
  EXPECT_LT(c.points.front().x(), 0);  // starboard first
  EXPECT_GT(c.points.back().x(), 0);
  EXPECT_NEAR(areaBelow(c, 0.0), 0.3, 1e-12);
  const auto wet = wettedChains(c, 0.0);
  ASSERT_EQ(wet.size(), 1u);
  EXPECT_NEAR(wet[0].length(), 0.3 + 1.0 + 0.3, 1e-12);
}

TEST(Stations, BinnedSlicerGivesTheSameContoursAsTheFullScan) {
  const TriMesh w = wigleyHull(4.0, 0.4, 0.25, 0.4, 81, 31);
  const MeshSlicer slicer(w);
  for (double x : {-0.5, 0.0, 0.013, 1.0, 2.0, 3.999, 4.0, 4.5}) {
    const auto a = sliceMesh(w, x), b = slicer.at(x);
    ASSERT_EQ(a.size(), b.size()) << x;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].points.size(), b[i].points.size()) << x;
      for (std::size_t k = 0; k < a[i].points.size(); ++k) EXPECT_EQ(a[i].points[k], b[i].points[k]) << x;
    }
  }
}
