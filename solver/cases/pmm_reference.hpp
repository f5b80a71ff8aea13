#pragma once
// Published PMM results to compare with: seed 001 (DTC, 1:89.11, Lpp 3.984 m, T 0.163 m, pure sway in
// shallow water). Its Table 4 gives the EFD (model test) and CFD (RANS) derivatives of tests C and D
// (h/T 1.2), Table 6 the measured sinkage and trim of test D and the RANS ones of D-G, Table 5 the
// matrix of conditions. Non-dimensional as seed 001's tables (forces over 0.5 rho u^2 Lpp T: analysis/pmm.hpp says
// why not its section 4.1's Lpp^2). Sinkage and trim
// are held in OUR signs (analysis/pmm.hpp: sinkage' = heave / L, + up; trim' = pitch in rad, + bow
// down): Zvm* as printed (negative: the ship sinks, growing as h/T falls), Trim* with its sign
// flipped. The paper's Trim* is negative at every depth; its z axis points down (its section 2, Figure 2),
// so a positive pitch is bow up, and the MASHCON straight run C2 at the same speed (h/T 2) is
// measured trimmed by the bow (z_VF 8.33 mm > z_VA 5.00 mm, SOURCES.md): Trim* < 0 is bow down.
// The MASHCON PMM model tests themselves are not in ../shared/data.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "solver/analysis/pmm.hpp"

namespace ssfsrvm::cases {

struct PmmDerivatives {
  std::optional<double> yv, yvdot, nv, nvdot, sinkage, trim;
};

struct PmmReference {
  std::string test, source;
  double h_over_t = 0, u = 0;  // -, m/s
  std::optional<double> yv, yvdot, nv, nvdot, sinkage, trim;  // measured (EFD); unset: not measured
  PmmDerivatives rans;         // the paper's CFD
  bool measured() const { return yv || yvdot || nv || nvdot || sinkage || trim; }
};
const std::vector<PmmReference>& pmmReferences();
// The measured reference of this h/T and speed (within 0.05 and 0.01 m/s) for pure sway; null: none.
const PmmReference* matchPmmReference(double h_over_t, double u, analysis::PmmMotion motion);

// One condition of seed 001 Table 5 (pure sway).
struct PmmCondition {
  std::string test;
  double h_over_t = 0, u = 0, y_max = 0, period = 0;  // -, m/s, m, s
};
const std::vector<PmmCondition>& seed001Table5();
inline constexpr double kSeed001Draft = 0.163;  // m, T_m of the 1:89.11 model
inline constexpr double kSeed001Lpp = 3.984;    // m

// Calm-water straight runs of the same DTC model (1:89.11) in shallow water: FHR / MASHCON 2019
// open data "ship manoeuvring in waves", runs C1 and C2 (../shared/data/SOURCES.md). The measured
// means are computed from the .dat records (steadyMeans), over the steady window pi-BEM uses.
struct StraightRunReference {
  std::string test;           // "C1", "C2"
  std::string file;           // relative to the shared data directory
  double h_over_t = 0, u = 0; // -, m/s
  double t0 = 0, t1 = 0;      // s, steady window of the measured record
};
const std::vector<StraightRunReference>& mashconStraightRuns();
// The run of this h/T and speed (within 0.05 and 0.01 m/s); null: none.
const StraightRunReference* matchStraightRun(double h_over_t, double u);

// A sinkage and trim record in the experiment's signs (FHR): sinkage at midship, + down (mm);
// trim = (z_aft - z_fore) / Lpp with z + down (mm/m), so a ship trimmed by the bow has a negative trim.
struct SinkageTrimRecord {
  std::string source;
  std::vector<double> t, speed, sinkage_mm, trim_mm_per_m;  // s, m/s, mm, mm/m
};
// A C- or CW-file of the MASHCON set: tab separated, a line of names and one of units; the columns
// time, u, heave (the mean of z_VF and z_VA, + down) and trim are read by name.
SinkageTrimRecord readMashconRecord(const std::filesystem::path& dat);
// A ship run's output directory: traces.csv (heave + up of G, pitch + bow down) in the signs above,
// from the calm pose of the hull's exact hydrostatics (heave 0, pitch 0: the ship at rest, the
// experiment's zero). Not from summary.json's strip_equilibrium: with a speed that depends on where
// the earth-fixed planes happen to sit at t = 0 (DTC C2, 16 planes: -1.14 mm, +1.56 mrad; at rest
// +0.12 mm, -0.36 mrad, the strip quadrature's own error). The sinkage is that of G; midship differs
// by the trim times the distance from G (~0.04 m on the DTC: 0.04 mm per mm/m).
SinkageTrimRecord readShipRunRecord(const std::filesystem::path& run_dir);

// Time means (trapezoidal) over [t0, t1], and over each half of it (how steady the window is).
struct SteadyMeans {
  double t0 = 0, t1 = 0;
  double speed = 0, sinkage_mm = 0, trim_mm_per_m = 0;
  double sinkage_first_half_mm = 0, sinkage_second_half_mm = 0;
  double trim_first_half_mm_per_m = 0, trim_second_half_mm_per_m = 0;
  std::size_t samples = 0;  // samples inside the window
};
// InputError when the record does not cover [t0, t1] or the window is empty.
SteadyMeans steadyMeans(const SinkageTrimRecord& r, double t0, double t1);
// The steady window of a computed straight run of a hull of length L at speed u ending at t_end:
// from 2 L / u (the planes present at the impulsive start leave the hull after (1 + margin) L / u;
// the second passage lets the heave and pitch transient settle) to t_end. InputError when the
// run is shorter than 2.5 L / u (less than half a passage to average over).
std::pair<double, double> straightRunWindow(double length, double u, double t_end);

}  // namespace ssfsrvm::cases
