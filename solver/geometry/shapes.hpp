#pragma once
// Closed hull meshes generated from their sections: analytic shapes for tests (box, circular
// cylinder, Wigley hull) and the parametric form behind the embedded default hull.
#include <functional>
#include <vector>

#include "solver/geometry/mesh.hpp"

namespace ssfsrvm::geometry {

// A half section at x: points (y >= 0, z) from the keel on the centre plane (y = 0) to the deck
// edge, with z not decreasing along it. Equal point counts at every x.
using HalfSection = std::function<std::vector<Vec2>(double x)>;

// Closed mesh from half sections at the given x positions (aft to forward): the half surface,
// end caps where an end section has breadth, a flat deck at the last point's height, mirrored
// to a whole hull with outward normals.
TriMesh hullFromSections(const std::vector<double>& xs, const HalfSection& section, const std::string& name);

// Box x in [0, L], y in [-B/2, B/2], z in [0, D].
TriMesh boxHull(double length, double beam, double depth, int nx = 20, int nz = 20);

// Circular cylinder with its axis along x at height z_axis, x in [0, L]; `facets` around.
TriMesh cylinderHull(double length, double radius, double z_axis, int facets = 720, int nx = 10);

// Wigley hull y = (B/2)(1 - (2x'/L)^2)(1 - (z'/T)^2) below the waterline (x' from midship, z' up from
// the waterline), wall-sided above it up to the deck at depth D. Baseline z = 0, waterline z = T,
// x in [0, L].
TriMesh wigleyHull(double length, double beam, double draft, double depth, int nx = 201, int nz = 61);

std::vector<double> cosineSpaced(double a, double b, int n);

}  // namespace ssfsrvm::geometry
