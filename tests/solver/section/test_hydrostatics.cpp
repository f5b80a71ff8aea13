// Hydrostatic restoring from the pressure integral.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/shapes.hpp"
#include "solver/section/loads.hpp"

using namespace ssfsrvm::section;
namespace geo = ssfsrvm::geometry;

// A heeled rectangle at rest: sway, heave and roll loads from the still-water pressure -rho g z
// integrated over the body panels of the flow domain (loads.hpp), against the hydrostatics module
// (divergence theorem on a box mesh of the same section, geometry/hydrostatics.hpp): buoyancy rho g V / L
// and roll moment rho g (V / L) y_B about the heeling point. Tolerance 0.5% (issue 3).
TEST(SectionHydrostatics, HeeledSectionRollMoment) {
  const double B = 2.0, T = 0.8, D = 1.6, L = 1.0, rho = 1025, g = 9.81;
  const geo::TriMesh box = geo::boxHull(L, B, D, 4, 16);
  const geo::HydrostaticModel model(box);
  for (double heel_deg : {5.0, 10.0, 20.0, 30.0}) {
    const double heel = heel_deg * M_PI / 180;
    geo::FloatingPosition pos;
    pos.draft = T;
    pos.heel = heel;
    pos.x_ref = 0.5 * L;
    const geo::Hydrostatics h = model.at(pos);
    const double fz_ref = rho * g * h.volume / L, mx_ref = fz_ref * h.centre_of_buoyancy_earth.y();
    // The same section in the station plane: keel at z = -T, heeled about the waterline centre (0, 0).
    const Contour upright = rectangleSection(B, T, 0.0, D - T);
    const Contour heeled = moved(upright, Vec2(0, 0), heel, 0, 0);
    DomainSpec ds;
    ds.half_length = 6;
    ds.depth = 4;
    ds.fs_dx = 0.2;
    ds.body_panels = 60;
    const Domain d = buildDomain(&heeled, ds);
    std::vector<double> p(d.size(), 0.0);
    for (int i : d.body) p[i] = -rho * g * d.z[i].imag();
    const Vec3d F = -bodyIntegral(d, p, 0.0);
    const Vec3d Fd = hydrostaticLoads(heeled, 0.0, rho, g);
    fmt::print("heel {:4.1f} deg: Fz {:.6g} (ref {:.6g}), M {:.6g} (ref {:.6g}, {:+.4f}%), Fy {:.3g}; direct M {:.6g}\n", heel_deg, F(1),
               fz_ref, F(2), mx_ref, 100 * (F(2) / mx_ref - 1), F(0), Fd(2));
    EXPECT_NEAR(F(1) / fz_ref, 1.0, 0.005);
    EXPECT_NEAR(F(2) / mx_ref, 1.0, 0.005);
    EXPECT_NEAR(Fd(2) / mx_ref, 1.0, 0.005);
    EXPECT_LT(std::abs(F(0)), 1e-9 * fz_ref);  // no net horizontal force at rest
  }
}

