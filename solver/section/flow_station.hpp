#pragma once
// A station plane of the ship driver (station_model.hpp) on the linear section flow
// (section_flow.hpp): the plane keeps its own free surface (eta, phi at the surface nodes) and,
// in the viscous mode, its vortex blobs (solver/section/vortex).
//
// Geometry changes (forward speed: the hull's cut at chi_i - U t differs every step):
// setSection() rebuilds the SectionFlow on the new section (one LU per change) and carries the
// surface state over by linear interpolation in y onto the new surface nodes (across the old body
// gap: linearly between its two waterline values; beyond the ends: the end values). The contour's
// own motion between two setSection() calls enters the body condition: each new wetted body node
// moves normal to itself by its signed distance d to the previous contour (into the fluid
// positive) in the time between the calls, V_n = d / dt, and the body stream function gets
// psi_def(s) = int_0^s V_n ds (s from the starboard waterline: the fluid is on the right of that
// traversal, so d psi / ds is the flux into the fluid), with its constant chosen so
// that the end values are opposite (the net flux of a growing section leaves equally to both
// sides). A section that appears or vanishes has no rate (the step it happens in is a jump). The
// rate of change of that deformation velocity goes into the acceleration potential (phi_t's body
// condition, StationSpec::deformation_rate): d V_n / dt against the previous contour's V_n at the
// nearest point, a backward difference, integrated as psi_def is; at an onset or a stop of the
// deformation (a jump) it is left out.
// Inviscid mode: rest = rho oint (phi_t0 + |u|^2 / 2) N ds + hydrostatics (StationSpec::quadratic_pressure).
// Viscous mode (StationSpec::viscous): the blobs of vortex/station_vortices; rest carries the
// vortex-force load (the surface's pressure term + the blobs' vortex force with the mode potentials
// + the viscous wall term; the blobs' part from the last vortex step), -A a the added-mass part.
// Not validated: see the Ikeda A-D table in solver/section/README.md.
// Loops: one loop piercing the surface is the body; loops entirely above z = 0 are dry and only
// drawn; a submerged loop or a second piercing loop throws InputError (the Cauchy domain has one
// body chain).
#include <cstdint>
#include <memory>
#include <string>

#include "solver/section/section_flow.hpp"
#include "solver/section/station_model.hpp"
#include "solver/section/vortex/population.hpp"

namespace ssfsrvm::section {

struct StationSpec {
  FlowSpec flow;            // domain (half length, depth, panels...), rho, g, beach, patch
  bool viscous = false;     // random vortex method on (solver/section/vortex)
  double nu = 1.0e-6;       // m^2/s
  double core = 0;          // blob core radius, m (0: chosen from panel length and sqrt(2 nu dt), stated)
  std::uint64_t seed = 1;   // the station's own generator seed
  double dt = 0;            // step the station will be advanced with (for core choice), s
  // Relative tolerance of the blobs' field sums (StationVortices::setFieldTolerance; 0: direct).
  // 1e-6: tests/solver/fast/test_potential.cpp measures 1e-10 .. 1e-9 on a station's field at it, and
  // a seeded run still repeats bit for bit (the sums' order is fixed by the tree, not the threads).
  double field_tol = 1e-6;
  // The body pressure's quadratic term -rho |u|^2 / 2 in the inviscid station's rest (FlowSpec::
  // body_quadratic; squat at speed). The viscous station never adds it: its vortex-force load carries
  // the quadratic pressure through the boundary-layer vorticity (solver/section/README.md, "Squat").
  // Off by default (the linear theory): at knife-edge keels its mean tip suction is not resolved.
  bool quadratic_pressure = false;
  // The deforming contour's normal acceleration in phi_t's body condition (SectionFlow::
  // setBodyStreamFunctionRate): the pressure of a section whose growth rate changes.
  bool deformation_rate = true;
  // Population control of the viscous station (vortex/population.hpp, StationVortices::setMerging):
  // every merge_every steps same-sign blobs merge in cells of merge_near_cell cores within merge_from
  // cores of the body and of merge_cell cores beyond, doubling with the distance over merge_levels
  // levels. Defaults from the Ikeda A study in bench/README.md (0 levels and 0 near cell: the old control).
  int merge_every = 5, merge_levels = 6;
  double merge_from = 6, merge_cell = 1, merge_near_cell = 0.0625;
  // No merged blob above this |Gamma| / nu (StationVortices::kDefaultMergeMaxReynolds, the study's).
  double merge_max_re = vortex::kDefaultMergeMaxReynolds;
  // The viscous station's wall layer (StationVortices::setWallLayer): "blobs" (the created row one core
  // off the wall) or "sheets" (Chorin's vortex sheets, vortex/wall_sheets.hpp; thickness
  // StationVortices::kDefaultSheetThicknessWalks sqrt(2 nu dt)). Any other value: InputError.
  std::string wall_layer = "blobs";
};

std::unique_ptr<StationModel> makeFlowStation(const StationSpec& spec);

namespace vortex {
class StationVortices;
}
// The vortices of a viscous flow station (nullptr: inviscid, another model, or no body yet), for
// diagnostics and tests.
vortex::StationVortices* flowStationVortices(StationModel& m);
// Diagnostic (solver/section/README.md, "Vortex-force load"): the forward-speed terms of the potential
// flow of a deforming section that the linear rest leaves out, for the state at the last loads() and the
// body velocity k.v: the body-frame quadratic pressure rho int |u_r|^2 / 2 N ds and the fixed-point
// correction of d(u . n)/dt, rho int X_k V_def dU/ds ds (the first alone in *quadratic). Zero for a
// section at rest or another model.
Vec3d flowStationSpeedTerms(StationModel& m, const Kinematics& k, Vec3d* quadratic = nullptr);

}  // namespace ssfsrvm::section
