#pragma once
// Body sections for the 2-D flow: closed counter-clockwise contours in the station plane (y, z),
// seen from ahead (+y port to the right, +z up), with z = 0 the calm free surface. Each shape is
// the whole closed section (the part above water included), so that it can be heeled or moved and
// cut again at the surface (geometry::wettedChains).
#include <string>

#include "solver/geometry/slicing.hpp"

namespace ssfsrvm::section {

using geometry::Contour;
using geometry::Vec2;

// Circle of radius a centred at (0, z_centre); z_centre = 0 is the half-immersed circle.
Contour circleSection(double radius, double z_centre = 0.0, int points = 2048);

// Rectangle of beam B and draft T (keel at z = -T) with quarter-circle bilges of radius r
// (0 <= r <= min(B/2, T)); the sides rise to z = freeboard, where a flat deck closes it.
Contour rectangleSection(double beam, double draft, double bilge_radius, double freeboard, int points_per_bilge = 64);

// Lewis form (Lewis 1929): y + i z = M (zeta + a1/zeta + a3/zeta^3) on the unit circle, scaled so that the
// half beam is M (1 + a1 + a3) and the draft M (1 - a1 + a3); wall-sided above z = 0 up to the freeboard.
struct LewisCoefficients {
  double a1 = 0, a3 = 0, scale = 0;  // scale = M, m
};
// a1, a3 from the beam, draft and sectional area coefficient sigma = A / (B T) (the usual closed form).
LewisCoefficients lewisFromBeamDraftArea(double beam, double draft, double sigma);
// Scale M from the beam for given a1, a3; the draft follows as M (1 - a1 + a3).
LewisCoefficients lewisFromBeam(double beam, double a1, double a3);
Contour lewisSection(const LewisCoefficients& c, double freeboard, int points = 1024);
// Infinite-frequency heave added mass per unit length of a Lewis form (phi = 0 on the free surface),
// from the conformal map: rho pi M^2 ((1 + a1)^2 + 3 a3^2) / 2.
double lewisHeaveAddedMassInfinite(const LewisCoefficients& c, double rho);

// Checks a body section for the flow solver and throws InputError(where, ...) when it cannot be
// used: fewer than 3 points, non-finite coordinates, a self-intersecting contour, no part above or
// below the surface (the body must pierce it), or several separate wetted parts.
void checkSection(const Contour& loop, const std::string& where);

// The contour moved as a rigid body: rotated by `roll` (rad, positive port up = counter-clockwise
// here) about `centre`, then translated by (dy, dz).
Contour moved(const Contour& loop, const Vec2& centre, double roll, double dy, double dz);

}  // namespace ssfsrvm::section
