#pragma once
// One station plane's flow as the ship driver steps it (seed 000 section 2.3, eq. (3)).
//
// The driver owns the body motion; a station owns its fluid state (free surface, blobs). Each
// step, explicitly (method notes section 4):
//   1. loads(t, k)         A_jk and A_4j of the present state, the section at displacement k.x with
//                          velocity k.v (k.a is not used: the loads are linear in it through A_jk);
//   2. the driver solves eq. (4) for the accelerations and integrates the body;
//   3. advance(t, dt, m)   the fluid from t to t + dt while the body follows m.
// The section is given at rest (the hull cut in its calm-water pose, plane coordinates y port,
// z up, z = 0 calm surface); the station applies the displacement itself (stationMotion of
// ship/equation_of_motion.hpp gives sway, heave - L pitch, roll). With forward speed the section
// changes every step: setSection() is called before loads() whenever it has.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "solver/section/body_motion.hpp"
#include "solver/section/loads.hpp"

namespace ssfsrvm {
class CheckpointWriter;
class CheckpointReader;
}  // namespace ssfsrvm

namespace ssfsrvm::section {

// eq. (3): F_j = (A_4j - sum_k A_jk acc_k), per unit length, about the section's reference point.
struct SectionLoads {
  Mat3d added_mass = Mat3d::Zero();  // A_jk, kg/m (kg m/m, kg m^2/m for the roll terms)
  Vec3d rest = Vec3d::Zero();        // A_4j: hydrostatic + hydrodynamic rest + viscous, N/m and N m/m
  Vec3d viscous = Vec3d::Zero();     // the part of `rest` from vorticity and skin friction (reported only)
};

// The body over one step: displacement and velocity at both ends; in between a cubic Hermite in time.
struct StepMotion {
  Kinematics start, end;
  double dt = 0;
  Kinematics at(double s) const;  // s in [0, 1]
};

enum class BlobKernel { Gaussian, Algebraic };

// What a renderer or an exporter sees of one station (plain data, plane coordinates, m).
struct StationView {
  long id = 0;        // the plane's id (ship/planes.hpp)
  double x = 0;       // its x in the translating frame, m
  double t = 0;       // time of the state, s
  std::vector<std::vector<std::array<double, 2>>> body;  // outlines in their present position
  std::vector<std::array<double, 2>> surface;            // free surface (y, eta), increasing y
  std::vector<std::array<double, 3>> blobs;              // y, z, circulation (m^2/s)
  double core = 0;                                       // blob core radius, m
  BlobKernel kernel = BlobKernel::Gaussian;
  double circulation_total = 0;                          // sum of the blobs' circulation, m^2/s
};

class StationModel {
public:
  virtual ~StationModel() = default;
  // The section at rest (one or more closed loops; empty: the hull is not in this plane now)
  // and the reference point about which motions and moments are taken.
  virtual void setSection(const std::vector<Contour>& loops, cplx ref) = 0;
  virtual SectionLoads loads(double t, const Kinematics& k) = 0;
  virtual void advance(double t, double dt, const StepMotion& m) = 0;
  virtual StationView view() const = 0;
  // Vortex blobs held now (the driver's runaway check, numerics.max_blobs); the default counts view().
  virtual std::size_t blobCount() const { return view().blobs.size(); }

  // Checkpoints (common/checkpoint.hpp): the station's whole state, generators included, so that a
  // model made by the same factory and restored continues bit for bit as the saved one would have.
  // restore() is called on a fresh model from the factory (before or instead of setSection). The
  // defaults throw std::logic_error "this station model cannot be checkpointed".
  virtual void save(CheckpointWriter& w) const;
  virtual void restore(CheckpointReader& r);
};

// Items shared by the stations' checkpoints.
void saveContours(CheckpointWriter& w, const std::vector<Contour>& loops);
std::vector<Contour> restoreContours(CheckpointReader& r);
void saveLoads(CheckpointWriter& w, const SectionLoads& l);
SectionLoads restoreLoads(CheckpointReader& r);

// Vorticity on a regular grid from the blobs with their own kernel:
//   Gaussian   zeta(r) = exp(-r^2 / s^2) / (pi s^2)
//   Algebraic  zeta(r) = s^2 / (pi (r^2 + s^2)^2)
// Cell centres y0 + (i + 1/2) dy, z0 + (j + 1/2) dz; omega[j * ny + i], 1/s.
struct VorticityGrid {
  double y0 = 0, z0 = 0, dy = 0, dz = 0;
  int ny = 0, nz = 0;
  std::vector<float> omega;
  float at(int i, int j) const { return omega[static_cast<std::size_t>(j) * static_cast<std::size_t>(ny) + static_cast<std::size_t>(i)]; }
};
VorticityGrid vorticityOnGrid(const StationView& v, double y0, double y1, double z0, double z1, int ny, int nz);

}  // namespace ssfsrvm::section
