#pragma once
// The slender-ship driver (seed 000 sections 2.1-2.3): station planes fixed in the water, one 2-D
// station flow per active plane, coupled to the rigid body by the 4-DOF equation of motion eq. (4)-(5)
// (equation_of_motion.hpp holds the symbol table).
//
// Frames. The calm pose is the hull's floating position in calm water (draft, trim; upright). The
// translating frame has the earth axes and its origin at the body centre O^ in the calm pose; the
// body DOF (sway, heave, roll, pitch) are displacements of O^ and rotations about it from the calm
// pose. A plane at translating x holds the hull cut at x in the calm pose (bilge keels added) with
// reference point O_i = (y, z) of O^; the station applies the displacement stationMotion(q, x)
// itself (slender-ship approximation: pitch only through the heave it gives each plane).
//
// Planes. At zero speed they are the strip centres of geometry::layStations over the waterline
// length (uniform or cosine). With speed U they are TrackPlanes (planes.hpp): uniform, fixed in the
// water, born ahead of the bow, retired behind the stern; a plane's section is the calm-pose cut at
// its present x and is re-given (setSection) every step while the hull passes.
//
// Time step (explicit, second order, one station-load evaluation per step):
//   a_n       from eq. (4) with the station loads at t_n            (known from the last step)
//   q_{n+1} = q_n + dt v_n + dt^2/2 a_n                            (Verlet position)
//   v*      = v_n + dt a_n                                          (predicted velocity)
//   stations advance t_n -> t_{n+1} along the Hermite StepMotion (q_n, v_n) -> (q_{n+1}, v*)
//   a_{n+1}   from eq. (4) with the loads at t_{n+1} for (q_{n+1}, v*)
//   v_{n+1} = v_n + dt/2 (a_n + a_{n+1})                            (trapezoidal velocity)
// The fluid follows the predicted path, which differs from the corrected one by O(dt^2) in
// velocity only, so the fluid-body coupling stays second order. The added-mass part of the loads is
// in the matrix of eq. (4) (not lagged), so light bodies do not make the explicit coupling unstable.
// A held DOF keeps its initial displacement: its acceleration is zero and eq. (4) is solved for the
// free ones; its load is still reported (the force needed to hold it). A prescribed DOF (captive
// tests: the PMM of seed 001) follows its given history, and eq. (4) is solved for the free ones with
// its acceleration known; its load is the force that makes it follow.
//
// What a plane sees. The lever of a plane changes as the hull passes (dL/dt = -U), so the station
// displacement of eq. (3), heave y_b - L gamma_b, has the rate v_heave - L v_pitch + U gamma_b: a
// trimmed hull passing a fixed plane raises or lowers its section. A prescribed yaw psi(t) (+bow to
// port; not a DOF of eq. (4)) moves the plane's section sideways by L psi, at the rate L r - U psi
// and with the acceleration L r_dot - 2 U r; its added-mass reaction is part of the loads, and the
// yaw moment N = sum L Y dL is reported (yawMoment()).
//
// Stations are independent within a step and are stepped in parallel (OpenMP over stations); each
// owns its state and its random generator, so results do not depend on the number of threads.
//
// Faults: a station's exception is caught inside the parallel loop and rethrown after it, with the
// plane named; non-finite loads, accelerations or body states and a blob count above max_blobs are
// NumericalFaults (common/error.hpp) naming the plane (or the body), the step and the time. After a
// fault the driver's state is partly advanced: keep a save() of the last good step to go back to.
//
// Checkpoints: save() writes the whole state (time, step, body state, accelerations, loads, the
// planes with their sections and the state of every station model this process owns); restore()
// onto a driver built from the same model, spec and factory continues bit for bit.
#include <array>
#include <exception>
#include <functional>
#include <memory>
#include <vector>

#include "solver/geometry/bilge_keel.hpp"
#include "solver/geometry/mesh.hpp"
#include "solver/geometry/pose.hpp"
#include "solver/section/station_model.hpp"
#include "solver/ship/equation_of_motion.hpp"
#include "solver/ship/planes.hpp"
#include "solver/ship/shallow_outer.hpp"
#include "solver/ship/station_share.hpp"

namespace ssfsrvm::ship {

// Makes the flow of a new plane; the driver calls setSection on it before its first loads().
// Called serially; `plane_id` is stable (use it to derive the station's seed).
using StationFactory = std::function<std::unique_ptr<section::StationModel>(long plane_id)>;

struct ShipModel {
  geometry::TriMesh hull;                      // hull frame
  std::vector<geometry::BilgeKeel> keels;      // laid on the hull (layBilgeKeel)
  geometry::FloatingPosition calm;             // calm pose (heel must be 0)
  geometry::Vec3 centre = geometry::Vec3::Zero();  // O^ in the hull frame
  geometry::Vec3 gravity_centre = geometry::Vec3::Zero();  // G in the hull frame
  double mass = 0;           // kg
  double roll_inertia = 0;   // kg m^2 about O^ (x axis)
  double pitch_inertia = 0;  // kg m^2 about O^ (y axis)
};

// A DOF's given history at time t: displacement, velocity, acceleration (m or rad, per s, per s^2).
struct DofState {
  double x = 0, v = 0, a = 0;
};
using DofHistory = std::function<DofState(double t)>;

struct DriverSpec {
  double speed = 0;  // m/s, forward
  // Zero speed: strips over the waterline length.
  int stations = 21;
  geometry::Spacing spacing = geometry::Spacing::Uniform;
  // Forward speed: plane margins ahead of the bow and behind the stern (m); spacing = length / stations.
  double margin_ahead = 0, margin_behind = 0;
  double dt = 0;        // s
  double gravity = 9.81;
  std::array<bool, 4> free{true, true, true, true};  // sway, heave, roll, pitch
  // Prescribed DOFs (empty: none); a prescribed DOF must not also be free (InputError).
  std::array<DofHistory, 4> prescribed;
  // Prescribed yaw of the planes, psi (rad, +bow to port), r, r_dot (empty: none).
  DofHistory yaw;
  // For station models that handle one body piercing the surface with one wetted part: drop loops
  // that lie wholly under water (a bulb, a skeg cut off from the hull) and keep only the largest
  // wetted part of a loop that has several; the planes where it happened are listed.
  bool piercing_only = false;
  Eigen::Vector4d initial_position = Eigen::Vector4d::Zero();  // from the calm pose
  Eigen::Vector4d initial_velocity = Eigen::Vector4d::Zero();
  // Null: this process steps every plane. Otherwise only the planes it owns have a model here
  // (ActiveStation::model is null for the others) and their loads come through exchange().
  std::shared_ptr<StationShare> share;
  // Vortex blobs allowed in one station (0: no ceiling); more is a NumericalFault (a runaway creation).
  std::size_t max_blobs = 0;
  // With speed and a depth > 0: the shallow-water outer flow the planes miss (shallow_outer.hpp), a
  // sectional heave force from the calm-pose sections added to every plane's loads. 0: none.
  double outer_flow_depth = 0;  // m
  double rho = 1000;            // kg/m^3, for that force
  // Whether the planes hold their own far field (flow stations' long waves, subtracted from the outer
  // flow: the composite's common part); quasi-static stations have none and get the outer flow whole.
  bool outer_flow_planes_radiate = true;
};

struct ActiveStation {
  long id = 0;
  double x = 0;      // m, translating frame (lever L_i)
  double width = 0;  // m, Delta L
  std::vector<geometry::Contour> section;  // calm-pose cut (plane coordinates)
  std::unique_ptr<section::StationModel> model;  // null where another process owns the plane
  section::SectionLoads loads;  // at the present time
};

class ShipDriver {
public:
  // Throws InputError for a bad spec (dt, stations, calm heel).
  ShipDriver(ShipModel model, DriverSpec spec, StationFactory factory);

  void step();
  double time() const { return t_; }
  long steps() const { return steps_; }
  const MotionState& state() const { return state_; }
  const Eigen::Vector4d& acceleration() const { return acc_; }
  // Total fluid loads on the body at the present time (sum of eq. (3) over stations, pitch moment
  // about +y), N and N m, without gravity: W - B acc of eq. (4).
  const Eigen::Vector4d& fluidLoads() const { return load_; }
  // Yaw moment of the fluid loads about O^'s vertical, N m, +bow to port: sum of L times the
  // sectional sway force (added-mass reaction included) over the planes.
  double yawMoment() const { return yaw_moment_; }
  const std::vector<ActiveStation>& stations() const { return stations_; }
  const ShipModel& model() const { return model_; }
  const DriverSpec& spec() const { return spec_; }
  double hullLengthX() const { return hull_hi_ - hull_lo_; }
  // Views of the planes this process owns, fore to aft.
  std::vector<section::StationView> views() const;
  // Plane ids where submerged loops or extra wetted parts were dropped (piercing_only).
  const std::vector<long>& droppedLoops() const { return dropped_; }
  // O^ -> G in the translating frame for the present rotation.
  Eigen::Vector3d centreToG() const;

  void save(CheckpointWriter& w) const;
  // Throws InputError (naming the checkpoint) when the archive is not of this driver's kind of run;
  // the driver is then half restored: discard it.
  void restore(CheckpointReader& r);

private:
  void syncPlanes();   // birth / retirement / sections at the present time
  void evaluate(const Eigen::Vector4d& q, const Eigen::Vector4d& v);  // loads at t_ -> acc_, load_
  // Rethrows the first station error of a parallel loop (station order) with its plane, step, time.
  void rethrowStationError(std::vector<std::exception_ptr>& errors, long step, double time) const;
  std::vector<geometry::Contour> cutAt(double x, long id);
  std::vector<long> dropped_;

  ShipModel model_;
  DriverSpec spec_;
  StationFactory factory_;
  geometry::TriMesh calm_mesh_;  // hull in the calm pose, earth frame
  std::unique_ptr<geometry::MeshSlicer> slicer_;
  geometry::Vec3 centre_earth_;
  double hull_lo_ = 0, hull_hi_ = 0;  // translating x extent of the hull
  std::unique_ptr<TrackPlanes> track_;  // speed > 0 only
  ShallowWaterOuter outer_;             // empty: none (DriverSpec::outer_flow_depth)
  std::vector<ActiveStation> stations_;
  RigidBody body_;
  MotionState state_;
  Eigen::Vector4d acc_ = Eigen::Vector4d::Zero(), load_ = Eigen::Vector4d::Zero();
  double yaw_moment_ = 0;
  // A plane's kinematics at time t for the body state (q, v) (prescribed yaw and the lever's rate included).
  section::Kinematics planeKinematics(const Eigen::Vector4d& q, const Eigen::Vector4d& v, double lever, double t) const;
  void applyPrescribed(double t, Eigen::Vector4d& q, Eigen::Vector4d& v) const;
  double yawMomentNow() const;  // from the stations' loads and acc_ at t_
  double t_ = 0;
  long steps_ = 0;
};

// The calm-water equilibrium of the strip model itself: heave and pitch displacements (from the
// calm pose) at which the sum of the sectional hydrostatic forces of the calm-pose sections balances
// the weight and its pitch moment about O^. The strip sum differs from the mesh hydrostatics by the
// strip quadrature; releasing there removes that start-up transient. Newton on (heave, pitch).
Eigen::Vector2d stripEquilibrium(const ShipModel& model, const DriverSpec& spec, double rho, int iterations = 20);

}  // namespace ssfsrvm::ship
