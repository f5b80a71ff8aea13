#pragma once
// A ship run as a case: every parameter a run needs, declared once (case file, --set, GUI panel),
// and the run itself as a Simulation<RunSnapshot> that the worker-thread Runner steps, so the
// command line and the GUI run the same code.
//
// Case-file sections: [hull] [condition] [fluid] [bilge_keel] [stations] [motion] [pmm] [waves] [initial]
// [numerics] [output] [data]; `ssfsrvm case-template` / ParamTable::toToml list every key.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/cases/hull_input.hpp"
#include "solver/geometry/bilge_keel.hpp"
#include "solver/section/vortex/population.hpp"
#include "solver/cases/params.hpp"
#include "solver/cases/run_snapshot.hpp"
#include "solver/cases/runner.hpp"
#include "solver/ship/station_share.hpp"

namespace ssfsrvm {
class CheckpointReader;
}  // namespace ssfsrvm

namespace ssfsrvm::cases {

struct BilgeKeelInput {  // one pair of keels (both sides), the [bilge_keel] table
  std::optional<double> x_start, x_end;  // m, hull frame; both unset: no keel from the case file
  double span = 0, thickness = 0;        // m
  std::optional<double> girth;           // fraction of the half girth (0 keel .. 1 waterline); unset: bilge turn
};

// Regular beam waves from a pressure patch on the starboard (-y) free surface of every plane (the
// [waves] table; zero speed, flow stations). The patch amplitude is calibrated once per case by a run of
// the empty plane, the wave measured at the hull position (y = 0) over the analysis window.
struct WavesInput {
  double height = 0;   // m, incident wave height H at the hull position without the hull; 0: no waves
  double period = 0;   // s
  // Plane tank, in wavelengths of the incident wave (the depth is fluid.depth, else deep).
  double patch_distance = 2.0, patch_half_width = 0.25, beach_gap = 1.0, beach_length = 2.0;
  int points_per_wavelength = 20;
  int ramp_cycles = 5;          // the patch's cos^2 ramp
  bool calibrate = true;        // false: patch_amplitude as given
  double patch_amplitude = 0;   // Pa, with calibrate = false
  // Analysis window (s): 0: from the wave front's arrival (patch distance / group velocity) plus the
  // ramp and settle_cycles periods, to the end of the run.
  double window_start = 0, window_end = 0;
  int settle_cycles = 5;
};

struct ShipCase {
  std::string name = "ship run";
  std::string data_dir;  // base of relative hull paths; empty: $SSFSRVM_DATA_DIR, else ../shared/data
  HullSource hull;
  ConditionInput condition;
  std::optional<double> kxx, kyy;  // m, roll and pitch radii of gyration about G (default 0.40 B, 0.25 L)
  BilgeKeelInput bilge_keel;
  WavesInput waves;
  StationInput stations;
  double margin_ahead = 0.05, margin_behind = 0.25;  // of the length: plane birth / retirement (speed > 0)
  // Motion
  double speed = 0;  // m/s
  bool free_sway = true, free_heave = true, free_roll = true, free_pitch = true;
  // Captive PMM test (seed 001 eq. (1)): "sway" prescribes y = y_max cos(omega t), "yaw" the same path
  // with the heading along it; sway then is not free (the other DOFs as motion.* says: the seed's
  // tests hold roll and leave heave and pitch free).
  std::string pmm_motion = "none";  // none | sway | yaw
  double pmm_y_max = 0, pmm_period = 0;  // m, s
  double pmm_skip_periods = 1;           // periods left out of the analysis (the start-up)
  double pmm_lpp = 0;                    // m, the non-dimensional forms' length; 0: the waterline length
  double pmm_draft = 0;                  // m, their draft; 0: the hull's
  // Fluid (rho is condition.rho, key fluid.rho)
  double depth = 0;  // m, water depth; 0: deep
  double nu = 1.0e-6, g = 9.81;
  // Initial condition, from the calm equilibrium
  double heel_deg = 5.0, heave = 0, pitch_deg = 0, roll_rate_deg = 0;
  bool equilibrate = true;  // release from the strip model's own calm equilibrium (heave, pitch)
  // Numerics
  std::string station_model = "quasi-static";  // quasi-static | flow
  double dt = 0.005, t_end = 10.0;  // s
  double core = 0;                  // m, blob core radius (0: the station's default)
  int seed = 1;
  bool viscous = false;    // flow stations: random vortex method
  bool quadratic_pressure = false;  // inviscid flow stations: -rho |u|^2 / 2 on the body (squat; the DTC cases)
  bool shallow_water_outer = true;  // with speed and a depth: Tuck's outer flow (ship/shallow_outer.hpp)
  bool deformation_rate = true;    // flow stations: the deforming section's d V_n / dt in phi_t
  int merge_every = 5, merge_levels = 6;  // viscous stations: population control (flow_station.hpp)
  double merge_from = 6, merge_cell = 1, merge_near_cell = 0.0625;  // in cores
  double merge_max_re = section::vortex::kDefaultMergeMaxReynolds;  // the strongest merged blob, |Gamma| / nu
  std::string wall_layer = "blobs";  // viscous stations: blobs | sheets (flow_station.hpp)
  bool boundary_reuse = false;       // flow stations: known-value map (zero speed) or fixed block (speed)
  bool added_mass = true;  // quasi-static stations: infinite-frequency added mass of the calm section
  int body_panels = 120;
  int threads = 0;         // 0: OpenMP's default
  double checkpoint_every = 5.0;  // s of simulated time between checkpoints (0: only at the stop and the end)
  int max_blobs = 200000;         // vortex blobs allowed per station (0: no ceiling)
  // Output
  int trace_every = 1;     // write a trace line every N steps
  std::vector<double> vorticity_stations;  // chi/L from the bow of the planes to write vorticity at
  std::vector<double> vorticity_times;     // s, when (the first step at or after each)
  int vorticity_cells = 200;               // grid cells across 2 beams
  // Pictures of the same fields beside the VTK files, drawn by whoever sets RunPlacement::vorticity_sink
  // (`ssfsrvm run`: PNG through render/); the solver itself draws nothing.
  bool vorticity_png = true;
  double vorticity_range = 0;  // 1/s, symmetric colour range +-V of the pictures; 0: per picture from its largest |omega|

  // Parameters as read: key, value, origin (filled by recordParameters; reported in summary.json).
  struct Setting {
    std::string key, value, origin;
  };
  std::vector<Setting> parameters;
};

void declareShipCase(ParamTable& table, ShipCase& c);
// Copies the table's values and their origins into c.parameters.
void recordParameters(const ParamTable& table, ShipCase& c);

// The path of the hull mesh: absolute, relative to the working directory when it exists there,
// else relative to the data directory.
std::filesystem::path resolveHullPath(const ShipCase& c);

// The keel pair of the [bilge_keel] table, its girth measured at design_draft; nothing when the
// table gives no keel; InputError when only one end is given.
std::optional<geometry::BilgeKeelSpec> bilgeKeelSpec(const BilgeKeelInput& keel, double design_draft);

// The run: out_dir empty writes nothing; otherwise out_dir/traces.csv (flushed every line) and
// out_dir/summary.json (at the end, or when the run is destroyed before it: status "stopped").
// Throws InputError for a case that cannot run.
// One vorticity field as the run writes it to VTK image data, handed to RunPlacement::vorticity_sink at
// the same moment (after the file is written): a renderer-neutral hook, so that a program can draw it
// (PNG) while the solver stays free of any graphics.
struct VorticitySnapshot {
  long plane = 0;                      // the plane's id
  double x = 0;                        // m, the plane's x in the translating frame (from G at rest)
  double chi_over_length = 0;          // the plane's position from the bow, of the length
  double t = 0;                        // s
  long step = 0;
  const section::VorticityGrid& grid;  // exactly the values in the VTK file (y port, z up, 1/s)
  const section::StationView& view;    // body outlines, free surface and blobs at this moment
  double beam = 0, draft = 0;          // m, the hull's waterline beam and draft (the grid's window)
  std::filesystem::path vtk_file;      // the file just written
};
// What a sink made of one snapshot.
struct VorticityPicture {
  std::string file;   // written in the output directory beside the VTK file (name only); empty: none
  double range = 0;   // 1/s, its symmetric colour range +-range
  std::string note;   // with no file: why (reported once in summary.json)
};
using VorticitySink = std::function<VorticityPicture(const VorticitySnapshot&)>;

// Where a run executes when its stations are spread over processes (MPI, ship/station_share.hpp):
// every process runs the same case; only the one with `writes_traces` writes traces.csv and
// summary.json, and each writes the vorticity files of the planes it owns.
struct RunPlacement {
  std::shared_ptr<ship::StationShare> share;  // null: this process steps every plane
  bool writes_traces = true;
  // With a share: a stop asked in this process (a signal), agreed by all after each step
  // (StationShare::agreeStop), so every process stops after the same step.
  std::shared_ptr<std::atomic<bool>> stop;
  // Wraps every station model this process makes (null: none): fault injection in tests, instrumentation.
  std::function<std::unique_ptr<section::StationModel>(long plane_id, std::unique_ptr<section::StationModel>)> station_hook;
  // Called on the stepping thread for every vorticity field written (null: none). An exception from it
  // is reported once in summary.json ("vorticity_pictures_note") and the sink is not called again: the
  // VTK files and the run go on.
  VorticitySink vorticity_sink;
};
// Checkpoints (out_dir/checkpoint.bin, common/checkpoint.hpp): written every numerics.checkpoint_every
// seconds of simulated time, at the end, when the run is stopped (destroyed before its end) and,
// after a failure, with the state of the last good step. A single-process run only (placement.share
// null): a run spread over processes writes none yet. Written atomically (temporary file, rename).
std::unique_ptr<Simulation<RunSnapshot>> makeShipRun(const ShipCase& c, const std::filesystem::path& out_dir,
                                                     RunPlacement placement = {});

// A checkpoint as read back: the run's parameters (values and origins) and, behind them, its state.
struct RunCheckpoint {
  std::filesystem::path file;
  long step = 0;
  double t = 0;  // s
  std::vector<ShipCase::Setting> parameters;
  std::shared_ptr<CheckpointReader> state;  // positioned after the parameters
};
// InputError naming the file for an absent, truncated, corrupt or other-version checkpoint.
RunCheckpoint readRunCheckpoint(const std::filesystem::path& file);
// Sets the table to the checkpoint's values (with their original origins); --set may follow.
void loadCheckpointParameters(const RunCheckpoint& ck, ParamTable& table);
// InputError for a key whose value differs from the checkpoint's but cannot change on resume (all but
// the end time, checkpoint interval, threads, blob ceiling, vorticity output, data.dir and the name).
void checkResumeChanges(const RunCheckpoint& ck, const ParamTable& table);
// The run continued from the checkpoint: out_dir/traces.csv is rewritten up to the checkpoint's step
// (the lines of a killed run after it go) and appended to; the traces come out bit for bit as those of
// the run that was not interrupted. `c` is the case of loadCheckpointParameters (and --set).
std::unique_ptr<Simulation<RunSnapshot>> resumeShipRun(const ShipCase& c, const RunCheckpoint& ck,
                                                       const std::filesystem::path& out_dir, RunPlacement placement = {});

}  // namespace ssfsrvm::cases
