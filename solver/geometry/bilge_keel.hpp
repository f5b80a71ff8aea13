#pragma once
// Bilge keels: thin plates along the turn of the bilge, normal to the hull. They are kept as a
// root line on the hull (port side; starboard by symmetry) and enter every station contour they
// cross as a thin plate, so that the section flow can shed vorticity from their edges.
#include <optional>
#include <vector>

#include "solver/geometry/mesh.hpp"
#include "solver/geometry/pose.hpp"
#include "solver/geometry/slicing.hpp"

namespace ssfsrvm::geometry {

struct BilgeKeelSpec {
  double x_start = 0;  // m, hull frame, aft end
  double x_end = 0;    // m, hull frame, forward end
  // Root position as a fraction of the half girth of the upright section at the design draft,
  // 0 at the keel centreline, 1 at the waterline. Unset: the turn of the bilge, where the
  // section's curvature peaks.
  std::optional<double> girth_fraction;
  double span = 0;       // m, height of the plate normal to the hull
  double thickness = 0;  // m
  double design_draft = 0;  // m, waterline that defines the girth
  int samples = 41;      // sections along the keel used to lay the root line
};

struct BilgeKeel {
  BilgeKeelSpec spec;
  std::vector<double> girth_fraction;  // per sample, after smoothing
  std::vector<Vec3> root;              // hull frame, port side
  std::vector<Vec3> direction;         // hull frame unit vectors normal to the hull, in the section plane
};

// Lays the root line on the hull. Throws InputError when the keel lies outside the hull or its
// span or thickness is not positive.
BilgeKeel layBilgeKeel(const TriMesh& hull, const BilgeKeelSpec& spec);

// Thin plates (both sides) as a triangle mesh, for drawing.
TriMesh bilgeKeelMesh(const BilgeKeel& keel);

// Adds the plates of every keel that crosses this station to its hull contour, at the position
// the hull has in the earth frame. A plate is a detour of the contour: root, tip, tip, root.
void addBilgeKeels(Station& station, const std::vector<BilgeKeel>& keels, const FloatingPosition& pos);

// Girth fraction of the turn of the bilge of the port half of a wetted chain (for reports).
double bilgeTurnGirthFraction(const Contour& port_half);

// The port half of the main wetted chain of an upright section: from the keel centreline (y = 0)
// to the port waterline. Empty when the section is not wetted.
Contour portHalfWetted(const std::vector<Contour>& loops, double z_surface);

}  // namespace ssfsrvm::geometry
