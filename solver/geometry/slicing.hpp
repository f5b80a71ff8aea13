#pragma once
// Cutting a hull into stations: planes x_e = const of the earth frame, fixed in space, that the
// hull pierces at any floating position. A station contour lives in (y, z) of its plane.
#include <vector>

#include "solver/geometry/mesh.hpp"
#include "solver/geometry/pose.hpp"

namespace ssfsrvm::geometry {

struct Contour {
  std::vector<Vec2> points;  // (y, z), m
  bool closed = true;        // false: the mesh is open there (a deck left open), a chain between two open ends

  double signedArea() const;  // shoelace area; closed by a straight lid when open. > 0: counter-clockwise
  double length() const;
};

// Ordered contours of the cut of `mesh` (already in the frame of the plane) with the plane x = x_cut.
// Closed loops are counter-clockwise as seen from ahead (+y right, +z up); open chains run from the
// starboard end to the port end. Several loops (bulb, skeg, twin hulls) are all returned; a plane
// that misses the hull returns none.
std::vector<Contour> sliceMesh(const TriMesh& mesh, double x_cut);

// Many cuts of one mesh: triangles are binned by their x extent once, so that each cut visits only
// the triangles that can cross its plane (a plane costs O(its crossings), not O(all triangles)).
class MeshSlicer {
public:
  explicit MeshSlicer(const TriMesh& mesh);
  std::vector<Contour> at(double x_cut) const;

private:
  const TriMesh& mesh_;
  double x0_ = 0, bin_ = 1;
  std::vector<std::vector<std::uint32_t>> bins_;
};

// Area of the part of a contour below z = z_surface (m^2); an open chain is closed by a straight lid.
double areaBelow(const Contour& loop, double z_surface);

// The wetted part of a closed contour: the open chain(s) below z_surface, each running from its
// starboard waterline point to its port one (or ending where the contour is cut off otherwise).
std::vector<Contour> wettedChains(const Contour& loop, double z_surface);

enum class Spacing { Uniform, Cosine };

struct StationLayout {
  std::vector<double> x;      // m, station positions (earth frame), aft to forward
  std::vector<double> width;  // m, the strip each station represents (Delta L in seed 000, eq. 3)
};

// N strips between x_aft and x_fwd; a station sits at the centre of each strip. Cosine spacing
// makes the strips narrower toward both ends, where sections change fastest.
StationLayout layStations(int count, double x_aft, double x_fwd, Spacing spacing);

struct Station {
  double x = 0;      // m, plane position (earth frame)
  double width = 0;  // m, strip width
  std::vector<Contour> loops;  // hull (and bilge keels, once added) in (y_e, z_e)
  double areaBelowSurface() const;  // m^2, immersed section area
};

// Cuts the hull at the given floating position into the stations of a layout.
std::vector<Station> sliceStations(const TriMesh& hull, const FloatingPosition& pos, const StationLayout& layout);

}  // namespace ssfsrvm::geometry
