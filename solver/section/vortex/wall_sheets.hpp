#pragma once
// The wall layer of vortex sheets (Chorin 1978, J. Comput. Phys. 27; Chorin 1980, SIAM J. Sci. Stat.
// Comput. 1): the viscous station's opt-in alternative to the created blob row (StationVortices::
// setWallLayer). In a numerical layer of thickness delta_L along the body the vorticity is carried by
// sheets: segments parallel to the wall (the length of the panel they were made on), at arclength s
// along the wall chain and height y >= 0 above it, of strength xi (the jump of the tangential velocity
// across the sheet; circulation xi * length, the blobs' sign: a positive xi lowers the velocity along
// the chain's tangent t below the sheet, as a positive blob Gamma = u_s ds does).
//
// Prandtl's approximation: the outer, irrotational flow and the blobs do not see the sheets. The wall
// slip U(s) that the outer flow (phi_p + blobs) leaves is cancelled inside the layer, so the sheets
// have no outer effect (a blob row one core off the wall has one: solver/section/README.md, "The blob
// layer's outer effect"); what remains is the displacement of the layer itself, of the order of y.
// One step (StationVortices::step):
//   creation: on every creation panel (below the shear-free band) sheets at y = 0 of total strength the
//     panel's mean slip left by the outer flow and the sheets already there (so that after creation
//     the panel mean of the tangential velocity at the wall is exactly zero), as the fewest equal
//     sheets of |xi| <= xi_max;
//   velocity: u_i = U(s_i) - sum_{y_j > y_i} xi_j c_ij - xi_i / 2 (c_ij the part of sheet i's
//     length that sheet j covers; U linear in s between the panel midpoints), and by continuity
//     v_i = -(Q(s_i + l_i/2, y_i) - Q(s_i - l_i/2, y_i)) / l_i with Q(s, y) = int_0^y u dy
//     (Chorin 1978 eq. (8)); both on the state right after creation;
//   move: s += u dt, y += v dt + N(0, 2 nu dt), reflected at y < 0 (first order, Chorin's scheme);
//   release: a sheet above delta_L becomes a blob (Gamma = xi l) at its wall point + y n; one that
//     crosses a convex corner (the wall turning by more than corner_angle between two panels:
//     keel tips, sharp bilges) becomes a blob at the corner + y n of the panel it leaves, so that
//     separation comes out there; one that reaches a non-creation panel (the surface band) or an end of
//     the chain is removed into the budget, as blobs entering the band are.
// Blobs that come within delta_L of the wall stay blobs (not turned back into sheets): their cores
// (one panel length) span the layer and the reflection keeps them in the fluid; circulation is kept
// either way.
// A closed chain (WallChain::circle: the whole wall of a body in open water, MappedRvm) is periodic in
// s: sheets move round it, the sums see across s = 0, and it has no ends, no corners and no band.
#include <complex>
#include <cstdint>
#include <vector>

#include "solver/common/checkpoint.hpp"
#include "solver/section/domain.hpp"
#include "solver/section/vortex/random_walk.hpp"

namespace ssfsrvm::section::vortex {

// The wetted body chain as the sheets see it (starboard waterline to port, the fluid on the right).
struct WallChain {
  using cplx = std::complex<double>;
  std::vector<cplx> node;       // the body nodes
  std::vector<double> arc;      // arclength at each node from the first
  std::vector<cplx> tangent;    // per panel, unit
  std::vector<bool> creates;    // per panel: carries sheets (below the shear-free band)
  std::vector<bool> corner;     // per node: a convex corner that sheets leave at (interior nodes only)
  bool closed = false;          // periodic in s with period arc.back() (node.back() is node.front())
  // band_depth: panels whose midpoint is above -band_depth carry no sheets; corner_angle (rad): the
  // wall's left turn between two panels above which their node is a corner (>= pi: no corners).
  static WallChain of(const Domain& d, double band_depth, double corner_angle);
  // The closed chain of the circle |z| = radius, counter-clockwise from z = radius (the fluid outside),
  // `panels` panels of the arc length radius * 2 pi / panels, all creating, no corners.
  static WallChain circle(double radius, int panels);
  // An open chain's nodes and flags for a checkpoint (arclength and tangents are rebuilt from the nodes
  // as of() makes them: the same bits).
  void save(CheckpointWriter& w) const;
  static WallChain restore(CheckpointReader& r);
  double wrap(double s) const;  // s into [0, arc.back()) on a closed chain; s itself on an open one
  std::size_t panels() const { return tangent.size(); }
  cplx normal(std::size_t k) const { return cplx(0, -1) * tangent[k]; }  // into the fluid
  double length(std::size_t k) const { return arc[k + 1] - arc[k]; }
  std::size_t panelAt(double s) const;  // the panel holding s (clamped to the chain)
  cplx point(double s, double y) const;  // wall point at s + y along its panel's normal
};

struct SheetRelease {
  std::complex<double> position;
  double circulation;
  std::complex<double> velocity;  // relative to the wall, u t + v n (u + i v)
  double arc = 0, height = 0;     // where it left: arclength (wrapped on a closed chain) and height
};

class WallSheets {
public:
  using cplx = std::complex<double>;
  WallSheets() = default;
  WallSheets(double nu, double thickness) : nu_(nu), thickness_(thickness) {}
  double thickness() const { return thickness_; }

  // Per panel: the mean over the panel of the sheets' velocity defect at the wall (sum xi * overlap / length).
  std::vector<double> wallDefect(const WallChain& w) const;
  // Creation on the outer slip U (per panel midpoint), each panel's strength split into the fewest
  // equal sheets of |xi| <= xi_max (Chorin's largest sheet strength: the layer's resolution of the
  // velocity profile): returns the circulation created.
  double create(const WallChain& w, const std::vector<double>& outer_slip, double xi_max);
  // The Prandtl velocities u (along t) and v (along n) of every sheet for the outer slip U.
  void velocities(const WallChain& w, const std::vector<double>& outer_slip, std::vector<double>& u,
                  std::vector<double>& v) const;
  // Moves the sheets with velocities u, v and the walk; released sheets go to `out` (blobs), the
  // removed circulation is returned.
  double move(const WallChain& w, const std::vector<double>& u, const std::vector<double>& v, double dt, RandomWalk& walk,
              std::vector<SheetRelease>& out);
  // The wall vorticity per panel (the blobs' sign): the sheets diffused for one more step, with their
  // mirror images (the even extension): omega = sum xi c 2 exp(-y^2 / h^2) / (sqrt(pi) h), h = sqrt(4 nu dt).
  std::vector<double> wallVorticity(const WallChain& w, double dt) const;

  std::size_t size() const { return s_.size(); }
  double circulation() const;
  const std::vector<double>& arcs() const { return s_; }
  const std::vector<double>& heights() const { return y_; }
  const std::vector<double>& strengths() const { return xi_; }
  const std::vector<double>& lengths() const { return len_; }
  // For tests: replaces the sheets. InputError for lists of different lengths or negative heights.
  void set(std::vector<double> s, std::vector<double> y, std::vector<double> xi, std::vector<double> len);

  void save(CheckpointWriter& w) const;
  void restore(CheckpointReader& r);

private:
  void velocitiesClosed(const WallChain& w, const std::vector<double>& outer_slip, std::vector<double>& u, std::vector<double>& v) const;
  double nu_ = 0, thickness_ = 0;
  std::vector<double> s_, y_, xi_, len_;  // arclength of the centre, height, strength, length
};

}  // namespace ssfsrvm::section::vortex
