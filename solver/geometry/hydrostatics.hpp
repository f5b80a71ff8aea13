#pragma once
// Hydrostatics of a hull mesh at a floating position, by the divergence theorem over the
// wetted part of the surface: the waterplane lid lies on z_e = 0, so it adds nothing to the
// volume integrals, and its area moments follow from the wetted surface alone. The mesh only
// needs to be closed below the waterline (open decks are fine).
#include <vector>

#include "solver/geometry/mesh.hpp"
#include "solver/geometry/pose.hpp"

namespace ssfsrvm::geometry {

struct Hydrostatics {
  FloatingPosition position;
  double volume = 0;             // m^3, displaced volume
  Vec3 centre_of_buoyancy;       // hull frame, m (x = LCB, z = KB above the baseline)
  Vec3 centre_of_buoyancy_earth; // earth frame, m
  double waterplane_area = 0;    // m^2
  Vec3 centre_of_flotation;      // hull frame, m (x = LCF)
  Vec3 centre_of_flotation_earth;
  double waterplane_i_transverse = 0;    // m^4, about the longitudinal axis through the centre of flotation
  double waterplane_i_longitudinal = 0;  // m^4, about the transverse axis through the centre of flotation
  double bm_transverse = 0;      // m
  double bm_longitudinal = 0;    // m
  double kb = 0;                 // m, height of B above the baseline (hull frame)
  double km_transverse = 0;      // m, KB + BM_T
  double km_longitudinal = 0;    // m
  double wetted_area = 0;        // m^2, without the waterplane
  double waterline_length = 0;   // m, extent of the waterline along x_e
  double waterline_beam = 0;     // m, extent along y_e
  double lowest_z_earth = 0;     // m, deepest point of the hull below the surface (negative when immersed)
  std::size_t open_edges_under_water = 0;  // > 0: the mesh is open below the waterline, results are suspect

  double gm(double kg) const { return km_transverse - kg; }
  double gm_longitudinal(double kg) const { return km_longitudinal - kg; }
};

// A hull prepared for repeated hydrostatic evaluations (its open edges are found once).
class HydrostaticModel {
public:
  explicit HydrostaticModel(const TriMesh& mesh);
  const TriMesh& mesh() const { return mesh_; }
  // Throws InputError when the hull does not reach below the waterline at this position.
  Hydrostatics at(const FloatingPosition& pos) const;
  // Displaced volume only (no check), for root finding.
  double volumeAt(const FloatingPosition& pos) const;

private:
  const TriMesh& mesh_;
  std::vector<std::array<std::uint32_t, 2>> open_edges_;
  double flat_ = 0;  // m, faces this close to the waterplane are lids, not wetted surface
};

inline Hydrostatics computeHydrostatics(const TriMesh& mesh, const FloatingPosition& pos) {
  return HydrostaticModel(mesh).at(pos);
}

// Draft at which the displaced volume equals `volume` at the given heel and trim.
double draftForVolume(const HydrostaticModel& model, double volume, FloatingPosition start);

struct MassProperties {
  double mass = 0;       // kg
  Vec3 centre_of_gravity;  // hull frame, m
};

// Equilibrium floating position for a mass and centre of gravity: displaced mass equals the
// mass and B lies on the vertical through G. Heel is solved only when G is off the centre plane.
FloatingPosition equilibrium(const HydrostaticModel& model, const MassProperties& mass, double rho,
                             FloatingPosition start);

struct GzPoint {
  double heel = 0;  // rad
  double gz = 0;    // m, righting lever y_G - y_B in the earth frame (positive: restoring)
  FloatingPosition position;
};

// Righting levers at constant displacement over the given heels, trim held (free_trim = false)
// or solved so that B stays on the vertical through G (free_trim = true).
std::vector<GzPoint> gzCurve(const HydrostaticModel& model, double volume, const Vec3& centre_of_gravity,
                             const std::vector<double>& heels, FloatingPosition upright, bool free_trim);

}  // namespace ssfsrvm::geometry
