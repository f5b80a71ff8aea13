#pragma once
// Planar Motion Mechanism analysis (seed 001): hydrodynamic derivatives from pure sway and pure
// yaw records by first-harmonic analysis over whole periods, and the mean sinkage and trim.
//
// Motions (seed 001 eq. (1)), y positive to port here (conventions.hpp):
//   pure sway   y = y_max cos(omega t),  v = -v_max sin(omega t),  v_dot = -v_dot_max cos(omega t),
//               v_max = y_max omega, v_dot_max = y_max omega^2, heading fixed;
//   pure yaw    the same path with the heading along it: psi = -psi_max sin(omega t),
//               psi_max = atan(y_max omega / u), r = -psi_max omega cos(omega t), r_dot = psi_max omega^2 sin(omega t).
// Linear model of the first harmonics (the mean and the added-mass free part of the forces):
//   Y = Y_v v + Y_vdot v_dot,  N = N_v v + N_vdot v_dot       (sway)
//   Y = Y_r r + Y_rdot r_dot,  N = N_r r + N_rdot r_dot       (yaw)
// Y, N are the hydrodynamic loads on the hull (the model's own inertia removed: for a computed
// record there is none in it).
// Non-dimensional forms: those of seed 001's Tables 4 and 6, the FHR/MASHCON shallow-water form with
// rho, u, Lpp and the draft T: Y' = Y / (0.5 rho u^2 L T), N' = N / (0.5 rho u^2 L^2 T), v' = v / u,
// v_dot' = v_dot L / u^2, r' = r L / u, r_dot' = r_dot L^2 / u^2, so that
//   Y_v' = Y_v / (0.5 rho u L T), Y_vdot' = Y_vdot / (0.5 rho L^2 T), N_v' = N_v / (0.5 rho u L^2 T),
//   N_vdot' = N_vdot / (0.5 rho L^3 T), Y_r' = Y_r / (0.5 rho u L^2 T), Y_rdot' = Y_rdot / (0.5 rho L^3 T),
//   N_r' = N_r / (0.5 rho u L^3 T), N_rdot' = N_rdot / (0.5 rho L^4 T).
// Seed 001's section 4.1 prints F* = F / (0.5 rho u^2 Lpp^2), but its tables cannot be in that form: its
// test D Y_v' -0.7154 would be a lateral force of 311 N on the 1:89 model at 4.1 deg drift (its
// resistance is 5.5 N), 68 times the low-aspect-ratio wing's deep-water -2 pi (T/L)^2 = -0.0105, where
// with L T it is -2.8 times -2 pi T/L = -0.257 (at h/T 1.2 the usual 2-3 times). So the figures are
// compared in the L T form; the section 4.1 form (forces over L^2, moments over L^3) is the same
// figure times T / L and is printed beside it (pmmJson's "section_4_1_form").
// The seed's axes are y to starboard and z down; Y_v, N_v, Y_vdot, N_vdot and the yaw set keep their
// signs under the flip of y and z together (both the load and the motion change sign), so they compare
// directly. Sinkage' = mean heave / L (heave + up, so a squatting ship has a negative value) and
// trim' = mean pitch angle in rad (+ bow down), as conventions.hpp; state signs when comparing.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "solver/analysis/harmonic.hpp"

namespace ssfsrvm::analysis {

enum class PmmMotion { PureSway, PureYaw };

struct PmmTest {
  PmmMotion motion = PmmMotion::PureSway;
  double u = 0;       // m/s, carriage speed
  double y_max = 0;   // m, sway amplitude
  double period = 0;  // s
  double lpp = 0;     // m
  double draft = 0;   // m, T of the non-dimensional forms
  double rho = 1000;  // kg/m^3
  double t_start = 0; // s, start of the analysis window (after transients)
  std::optional<double> t_end;
};

struct PmmRecord {
  std::vector<double> t, sway_force, yaw_moment;  // s, N (+port), N m (+bow to port)
  std::vector<double> heave, pitch;               // m (+up), rad (+bow down); optional (empty)
};

struct PmmResult {
  PmmMotion motion = PmmMotion::PureSway;
  // Non-dimensional derivatives (the L T form above): for sway (Yv, Yvdot, Nv, Nvdot), for yaw (Yr, Yrdot, Nr, Nrdot).
  double y_rate = 0, y_acc = 0, n_rate = 0, n_acc = 0;
  double y_mean = 0, n_mean = 0;  // non-dimensional mean loads
  std::optional<double> sinkage, trim;  // non-dimensional means
  Harmonic y_fit, n_fit;
  double omega = 0, amplitude_rate = 0, amplitude_acc = 0;  // omega, v_max or r_max, v_dot_max or r_dot_max
  double to_section_4_1 = 0;  // T / L: a derivative or mean load in seed 001 section 4.1's L^2 form
};

PmmResult analysePmm(const PmmTest& test, const PmmRecord& record);
nlohmann::json pmmJson(const PmmTest& test, const PmmResult& r);

}  // namespace ssfsrvm::analysis
