#include "solver/cases/ship_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fmt/os.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "solver/analysis/decay.hpp"
#include "solver/analysis/harmonic.hpp"
#include "solver/analysis/ikeda.hpp"
#include "solver/analysis/pmm.hpp"
#include "solver/cases/hull_report.hpp"
#include "solver/common/checkpoint.hpp"
#include "solver/common/error.hpp"
#include "solver/geometry/default_hull.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "solver/section/flow_station.hpp"
#include "solver/section/free_surface.hpp"
#include "solver/ship/quasi_static_station.hpp"
#include "solver/ship/ship_run.hpp"
#include "solver/waves/section_waves.hpp"

namespace ssfsrvm::cases {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

void declareShipCase(ParamTable& t, ShipCase& c) {
  t.add("case.name", &c.name, "Name of the run (reports)");
  t.add("data.dir", &c.data_dir,
        "Directory that relative hull paths are resolved against when they do not exist relative to the working "
        "directory; empty: $SSFSRVM_DATA_DIR, else ../shared/data");
  declareHullSource(t, c.hull);
  declareCondition(t, c.condition);
  t.add("condition.kxx", &c.kxx, "Roll radius of gyration about G; default 0.40 times the waterline beam", "m")
      .range(0.0, std::nullopt);
  t.add("condition.kyy", &c.kyy, "Pitch radius of gyration about G; default 0.25 times the waterline length", "m")
      .range(0.0, std::nullopt);
  t.add("bilge_keel.x_start", &c.bilge_keel.x_start, "Aft end of a pair of bilge keels (hull frame); unset: none", "m");
  t.add("bilge_keel.x_end", &c.bilge_keel.x_end, "Forward end of the bilge keels (hull frame)", "m");
  t.add("bilge_keel.span", &c.bilge_keel.span, "Height of the keel plate normal to the hull; 0: no keel (a sweep's bare hull)", "m").range(0.0, std::nullopt);
  t.add("bilge_keel.thickness", &c.bilge_keel.thickness, "Plate thickness", "m").range(0.0, std::nullopt);
  t.add("bilge_keel.girth", &c.bilge_keel.girth,
        "Root position as a fraction of the half girth (0 keel centreline .. 1 waterline); unset: the turn of the bilge")
      .range(0.0, 1.0);
  t.add("waves.height", &c.waves.height,
        "Regular beam waves: incident height H at the hull position without the hull (a pressure patch on the "
        "starboard free surface of every plane; zero speed, flow stations); 0: calm water",
        "m")
      .range(0.0, 100.0);
  t.add("waves.period", &c.waves.period, "Wave period", "s").range(0.0, 1e3);
  t.add("waves.patch_distance", &c.waves.patch_distance, "Hull centre to the patch centre, starboard side (wavelengths)")
      .range(0.1, 100.0);
  t.add("waves.patch_half_width", &c.waves.patch_half_width, "Patch half width (wavelengths)").range(0.01, 10.0);
  t.add("waves.beach_gap", &c.waves.beach_gap, "Free surface between the patch (or the hull) and each beach (wavelengths)")
      .range(0.0, 100.0);
  t.add("waves.beach_length", &c.waves.beach_length, "Length of each beach (wavelengths)").range(0.1, 100.0);
  t.add("waves.points_per_wavelength", &c.waves.points_per_wavelength, "Free-surface points per wavelength away from the hull")
      .range(8, 1000);
  t.add("waves.ramp_cycles", &c.waves.ramp_cycles, "Periods over which the patch is ramped up").range(1, 1000);
  t.add("waves.calibrate", &c.waves.calibrate,
        "Calibrate the patch by a run of the empty plane to the requested height at the hull position; false: "
        "waves.patch_amplitude as given");
  t.add("waves.patch_amplitude", &c.waves.patch_amplitude, "Patch pressure amplitude with waves.calibrate = false", "Pa")
      .range(0.0, 1e7);
  t.add("waves.window_start", &c.waves.window_start,
        "Start of the response analysis window; 0: the front's arrival + the ramp + waves.settle_cycles periods", "s")
      .range(0.0, 1e6);
  t.add("waves.window_end", &c.waves.window_end, "End of the analysis window; 0: the end of the run", "s").range(0.0, 1e6);
  t.add("waves.settle_cycles", &c.waves.settle_cycles, "Periods after the ramp before the default window starts")
      .range(0, 1000);
  declareStations(t, c.stations);
  t.add("stations.margin_ahead", &c.margin_ahead, "With speed: planes are born this far ahead of the bow (of the length)")
      .range(0.0, 2.0);
  t.add("stations.margin_behind", &c.margin_behind,
        "With speed: planes are retired this far behind the stern (of the length), keeping their wake until then")
      .range(0.0, 10.0);
  t.add("motion.speed", &c.speed, "Forward speed U (the hull passes through earth-fixed planes)", "m/s").range(0.0, 100.0);
  t.add("motion.sway", &c.free_sway, "Sway free (false: held at its initial value)");
  t.add("motion.heave", &c.free_heave, "Heave free");
  t.add("motion.roll", &c.free_roll, "Roll free");
  t.add("motion.pitch", &c.free_pitch, "Pitch free");
  t.add("pmm.motion", &c.pmm_motion,
        "Captive PMM test (seed 001 eq. (1)): sway prescribes y = y_max cos(omega t), yaw the same path with the "
        "heading along it; none: a free run")
      .oneOf({"none", "sway", "yaw"});
  t.add("pmm.y_max", &c.pmm_y_max, "PMM sway amplitude", "m").range(0.0, 100.0);
  t.add("pmm.period", &c.pmm_period, "PMM period", "s").range(0.0, 1e4);
  t.add("pmm.skip_periods", &c.pmm_skip_periods, "PMM periods left out of the analysis (the start-up)").range(0.0, 1e3);
  t.add("pmm.lpp", &c.pmm_lpp,
        "Length between perpendiculars of the non-dimensional derivatives, sinkage and trim (seed 001 section 4.1); "
        "0: the hull's waterline length", "m").range(0.0, 1e4);
  t.add("pmm.draft", &c.pmm_draft,
        "Draft T of the non-dimensional derivatives (seed 001's tables: forces over 0.5 rho u^2 Lpp T, analysis/pmm.hpp); "
        "0: the hull's draft at its condition", "m").range(0.0, 1e3);
  t.add("fluid.depth", &c.depth, "Water depth; 0: deep water", "m").range(0.0, 1e4);
  t.add("fluid.nu", &c.nu, "Kinematic viscosity", "m^2/s").range(0.0, 1.0);
  t.add("fluid.g", &c.g, "Gravity", "m/s^2").range(0.1, 100.0);
  t.add("initial.heel", &c.heel_deg, "Release heel, positive starboard down", "deg").range(-60.0, 60.0);
  t.add("initial.heave", &c.heave, "Release heave above the calm equilibrium", "m");
  t.add("initial.pitch", &c.pitch_deg, "Release pitch, positive bow down", "deg").range(-30.0, 30.0);
  t.add("initial.roll_rate", &c.roll_rate_deg, "Release roll rate", "deg/s");
  t.add("initial.equilibrate", &c.equilibrate,
        "Start from the strip model's own calm equilibrium in heave and pitch (removes the strip-quadrature transient)");
  t.add("numerics.station_model", &c.station_model,
        "Flow in each station: quasi-static (hydrostatics + infinite-frequency added mass, no damping) or flow "
        "(free-surface potential flow station; viscous adds the random vortex method)")
      .oneOf({"quasi-static", "flow"});
  t.add("numerics.dt", &c.dt, "Time step", "s").range(1e-6, 10.0);
  t.add("numerics.t_end", &c.t_end, "End time", "s").range(0.0, 1e6);
  t.add("numerics.core", &c.core, "Vortex blob core radius; 0: the station's default", "m").range(0.0, 10.0);
  t.add("numerics.seed", &c.seed, "Seed of the random walk (station i uses seed + plane id)").range(0, 2147483647);
  t.add("numerics.viscous", &c.viscous, "Viscous flow (random vortex method); false: inviscid potential flow");
  t.add("numerics.quadratic_pressure", &c.quadratic_pressure,
        "Inviscid flow stations: the body pressure's quadratic term -rho |u|^2 / 2 (squat at speed); false: linear "
        "Bernoulli -rho phi_t, the linear theory's (the default: at knife-edge bilge keels the term's mean tip suction is not "
        "resolved by the panels; solver/section/README.md, Squat)");
  t.add("numerics.shallow_water_outer", &c.shallow_water_outer,
        "With a speed and fluid.depth: the 3-D outer flow of shallow water that the planes miss (Tuck 1966; the squat), "
        "a sectional heave force from the calm-pose sections in place of each plane's own long-wave far field "
        "(solver/ship/shallow_outer.hpp)");
  t.add("numerics.deformation_rate", &c.deformation_rate,
        "Flow stations: the deforming section's normal acceleration d V_n / dt in phi_t's body condition (forward speed)");
  t.add("numerics.merge_every", &c.merge_every, "Viscous stations: same-sign blobs merged every this many steps (0: never)")
      .range(0, 100000);
  t.add("numerics.merge_near_cell", &c.merge_near_cell,
        "Viscous stations: merge cell within numerics.merge_from of the body, in cores (0: no merging there)")
      .range(0.0, 10.0);
  t.add("numerics.merge_from", &c.merge_from, "Viscous stations: the wall layer's depth for merging, in cores").range(0.0, 1000.0);
  t.add("numerics.merge_cell", &c.merge_cell, "Viscous stations: merge cell beyond the wall layer, in cores").range(0.0, 100.0);
  t.add("numerics.merge_max_re", &c.merge_max_re,
        "Viscous stations: no merge makes a blob stronger than this |Gamma| / nu (the random walk's noise grows with a "
        "blob's strength; bench/README.md, Population control)")
      .range(1.0, 1e9);
  t.add("numerics.merge_levels", &c.merge_levels,
        "Viscous stations: times the outer merge cell doubles with the distance from the body").range(0, 30);
  t.add("numerics.wall_layer", &c.wall_layer,
        "Viscous stations: the wall layer of created vorticity: blobs (a row one core off the wall each step; its outer "
        "effect cancels about half of a rolling section's radiation damping) or sheets (Chorin's vortex sheets, "
        "4 sqrt(2 nu dt) thick, unseen by the outer flow; blobs where they leave it). solver/section/README.md, "
        "\"The wall layer of sheets\"")
      .oneOf({"blobs", "sheets"});
  t.add("numerics.boundary_reuse", &c.boundary_reuse,
        "Flow stations: at zero speed each boundary solve as one product with the known-value map; at forward speed "
        "walls, bottom and far surface on fixed nodes, their block factorised once for all planes (bench/README.md, "
        "the fixed block), and a changed section's band solved by GMRES preconditioned with an earlier section of the "
        "plane (the reference path). Off: a dense LU per section, the layout every validation figure was measured with");
  t.add("numerics.added_mass", &c.added_mass, "Quasi-static stations: include the infinite-frequency added mass");
  t.add("numerics.body_panels", &c.body_panels, "Panels on the wetted body of each station").range(8, 4000);
  t.add("numerics.threads", &c.threads, "Threads over stations; 0: OpenMP's default").range(0, 1024);
  t.add("numerics.checkpoint_every", &c.checkpoint_every,
        "Simulated time between checkpoints (DIR/checkpoint.bin, for ssfsrvm run --resume DIR); 0: only when "
        "stopped, failed or finished",
        "s")
      .range(0.0, 1e6);
  t.add("numerics.max_blobs", &c.max_blobs,
        "Vortex blobs allowed in one station; more stops the run as a numerical fault (a runaway creation); 0: no "
        "ceiling")
      .range(0, 2000000000);
  t.add("output.trace_every", &c.trace_every, "Write a trace line every N steps").range(1, 1000000);
  t.add("output.vorticity_stations", &c.vorticity_stations,
        "Planes to write the vorticity of, as chi/L from the bow (the nearest active plane), e.g. [0.504]")
      .range(-1.0, 2.0);
  t.add("output.vorticity_times", &c.vorticity_times,
        "Times to write the vorticity at (VTK image data vorticity_<plane>_<step>.vti, ParaView)", "s")
      .range(0.0, 1e6);
  t.add("output.vorticity_cells", &c.vorticity_cells, "Grid cells across two beams of the vorticity image")
      .range(10, 4000);
  t.add("output.vorticity_png", &c.vorticity_png,
        "Also a picture of each vorticity field, vorticity_<plane>_<step>.png beside the .vti (ssfsrvm run draws it "
        "off screen with the workbench's section view; false or --no-png: VTK only)");
  t.add("output.vorticity_range", &c.vorticity_range,
        "Colour range +-V of the vorticity pictures; 0: each picture's largest |omega| rounded up to 1, 2 or 5 "
        "times a power of ten",
        "1/s")
      .range(0.0, 1e9);
}

void recordParameters(const ParamTable& table, ShipCase& c) {
  c.parameters.clear();
  for (const auto& p : table.params()) c.parameters.push_back({p.key, p.valueText(), p.origin});
}

std::filesystem::path resolveHullPath(const ShipCase& c) {
  const std::filesystem::path p(c.hull.hull);
  if (p.is_absolute() || std::filesystem::exists(p)) return p;
  std::filesystem::path base = c.data_dir;
  if (base.empty()) {
    const char* env = std::getenv("SSFSRVM_DATA_DIR");
    base = env && *env ? std::filesystem::path(env) : std::filesystem::path("../shared/data");
  }
  return base / p;
}

namespace {

struct Resolved {
  geometry::LoadedHull loaded;
  std::vector<geometry::BilgeKeelSpec> keels;
  HullCondition condition;
  std::string hull_path;
};

Resolved resolve(const ShipCase& c) {
  Resolved r;
  double design_draft = 0;
  if (c.hull.hull.empty()) {
    geometry::DefaultHull def = geometry::makeDefaultHull();
    design_draft = def.design_draft;
    r.loaded = geometry::importMesh(std::move(def.mesh), {});
    r.loaded.mesh.name = "default frigate-like hull";
    if (!c.hull.no_bilge_keels) r.keels = def.keels;
    r.condition.draft = def.design_draft;
    r.condition.kg = def.kg;
    r.hull_path = "(embedded default hull)";
  } else {
    geometry::ImportOptions io;
    io.scale = geometry::unitScale(c.hull.unit) * c.hull.scale;
    io.forward = c.hull.forward;
    io.up = c.hull.up;
    if (!c.hull.offset.empty() && c.hull.offset.size() != 3)
      throw InputError("hull.offset", fmt::format("needs three values x,y,z, got {}", c.hull.offset.size()));
    if (c.hull.offset.size() == 3) io.offset = geometry::Vec3(c.hull.offset[0], c.hull.offset[1], c.hull.offset[2]);
    io.mirror = c.hull.mirror == "yes" ? geometry::Mirror::Always
                : c.hull.mirror == "no" ? geometry::Mirror::Never
                                        : geometry::Mirror::Auto;
    const auto path = resolveHullPath(c);
    if (!std::filesystem::exists(path))
      throw InputError("hull.file", fmt::format("'{}' not found (looked for {}; set data.dir or SSFSRVM_DATA_DIR)",
                                                c.hull.hull, path.string()));
    r.loaded = geometry::loadHull(path, io);
    r.hull_path = path.string();
    // Units: a mesh in mm read as metres is a 3 km ship, one in m read as mm a 3 mm model. No ship
    // (458 m the longest built) or towing-tank model (0.1 m and up) is outside these bounds.
    const geometry::Box3 b = r.loaded.mesh.bounds();
    const double length = (b.hi - b.lo).maxCoeff();
    constexpr double kShortest = 0.1, kLongest = 600.0;
    if (!(length >= kShortest && length <= kLongest))
      throw InputError("hull.unit",
                       fmt::format("'{}' is {:.4g} m long with hull.unit = {} and hull.scale = {}: no ship or ship model "
                                   "is ({} to {} m); is the unit right?",
                                   c.hull.hull, length, c.hull.unit, c.hull.scale, kShortest, kLongest));
  }
  const ConditionInput& ci = c.condition;
  if (ci.draft && ci.mass) throw InputError("condition.draft/condition.mass", "give the draft or the mass, not both");
  if (ci.draft) r.condition.draft = ci.draft;
  if (ci.mass) r.condition.mass = ci.mass, r.condition.draft.reset();
  if (ci.kg) r.condition.kg = ci.kg;
  r.condition.lcg = ci.lcg;
  r.condition.tcg = ci.tcg;
  if (ci.heel_deg != 0)
    throw InputError("condition.heel", "a run starts from the upright calm pose; give the release heel as initial.heel");
  r.condition.trim = ci.trim_deg * kDeg;
  r.condition.x_ref = ci.x_ref;
  r.condition.rho = ci.rho;
  if (!r.condition.kg) throw InputError("condition.kg", "a run needs the height of the centre of gravity");
  if (r.condition.draft) design_draft = *r.condition.draft;
  // A span of 0 is no keel, so a sweep over bilge_keel.span can start from the bare hull (BK0).
  if ((c.bilge_keel.x_start || c.bilge_keel.x_end) && c.bilge_keel.span == 0) (void)bilgeKeelSpec(c.bilge_keel, 0.0);
  if ((c.bilge_keel.x_start || c.bilge_keel.x_end) && c.bilge_keel.span != 0) {
    if (design_draft <= 0 && r.condition.mass) {
      // The girth is measured to the waterline: take the upright draft for the mass.
      const geometry::HydrostaticModel model(r.loaded.mesh);
      geometry::FloatingPosition up;
      const geometry::Box3 b = r.loaded.mesh.bounds();
      up.x_ref = ci.x_ref.value_or(0.5 * (b.lo.x() + b.hi.x()));
      up.draft = b.lo.z() + 0.5 * (b.hi.z() - b.lo.z());
      design_draft = geometry::draftForVolume(model, *r.condition.mass / ci.rho, up);
    }
    r.keels.push_back(*bilgeKeelSpec(c.bilge_keel, design_draft));
  }
  return r;
}

}  // namespace

std::optional<geometry::BilgeKeelSpec> bilgeKeelSpec(const BilgeKeelInput& keel, double design_draft) {
  if (!keel.x_start && !keel.x_end) return std::nullopt;
  if (!keel.x_start || !keel.x_end) throw InputError("bilge_keel", "give both bilge_keel.x_start and bilge_keel.x_end");
  geometry::BilgeKeelSpec k;
  k.x_start = *keel.x_start;
  k.x_end = *keel.x_end;
  k.span = keel.span;
  k.thickness = keel.thickness;
  k.girth_fraction = keel.girth;
  k.design_draft = design_draft;
  return k;
}

namespace {

std::string duration(double s) {
  if (!(s >= 0) || !std::isfinite(s)) return "?";
  const long n = std::lround(s);
  return n >= 3600 ? fmt::format("{}h{:02}m", n / 3600, (n / 60) % 60) : fmt::format("{}m{:02}s", n / 60, n % 60);
}

constexpr const char* kCheckpointName = "checkpoint.bin";

// FNV-1a over the hull's vertex and triangle bytes: a resumed run refuses a mesh file that changed.
std::uint64_t meshHash(const geometry::TriMesh& m) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  };
  for (const auto& v : m.vertices) add(v.data(), 3 * sizeof(double));
  for (const auto& t : m.triangles) add(t.data(), sizeof(t[0]) * t.size());
  return h;
}

class ShipRun : public Simulation<RunSnapshot> {
public:
  ShipRun(const ShipCase& c, const std::filesystem::path& out, RunPlacement placement, const RunCheckpoint* resume = nullptr)
      : case_(c), out_(out), placement_(std::move(placement)) {
    start_ = std::chrono::steady_clock::now();
    if (case_.parameters.empty()) {  // called without a table: list the values with their declared defaults
      ShipCase copy = c;
      ParamTable t;
      declareShipCase(t, copy);
      recordParameters(t, case_);
      for (auto& p : case_.parameters) p.origin = "api";
    }
    Resolved r = resolve(case_);
    hull_path_ = r.hull_path;
    for (const auto& w : r.loaded.report.warnings) warnings_.push_back(w);

    HullReportOptions ho;
    ho.condition = r.condition;
    ho.stations = 0;
    report_ = makeHullReport(r.loaded.mesh, r.loaded.report, r.keels, ho);
    const auto& h = report_.hydrostatics;
    const double lcg = r.condition.lcg.value_or(h.centre_of_buoyancy.x());
    const geometry::Vec3 g_hull(lcg, r.condition.tcg, *r.condition.kg);
    mass_ = r.condition.mass.value_or(ci().rho * h.volume);
    gm_ = h.gm(*r.condition.kg);
    const double kxx = case_.kxx.value_or(0.40 * h.waterline_beam);
    const double kyy = case_.kyy.value_or(0.25 * h.waterline_length);

    ship::ShipModel m;
    m.hull = r.loaded.mesh;
    hull_hash_ = meshHash(m.hull);
    m.keels = report_.keels;
    m.calm = report_.position;
    // O^ = G: the roll and pitch axes pass through the centre of gravity (the paper's O^ -> G vector
    // is then zero in the calm pose, and the roll moment about O^ is the righting moment).
    m.centre = g_hull;
    m.gravity_centre = g_hull;
    m.mass = mass_;
    m.roll_inertia = mass_ * kxx * kxx;
    m.pitch_inertia = mass_ * kyy * kyy;
    kxx_ = kxx, kyy_ = kyy;
    keel_specs_ = r.keels;
    kg_ = *r.condition.kg;

    ship::DriverSpec ds;
    ds.speed = case_.speed;
    ds.stations = case_.stations.count;
    ds.spacing = case_.stations.spacing == "cosine" ? geometry::Spacing::Cosine : geometry::Spacing::Uniform;
    ds.margin_ahead = case_.margin_ahead * h.waterline_length;
    ds.margin_behind = case_.margin_behind * h.waterline_length;
    ds.dt = case_.dt;
    ds.gravity = case_.g;
    ds.free = {case_.free_sway, case_.free_heave, case_.free_roll, case_.free_pitch};
    ds.share = placement_.share;
    ds.max_blobs = static_cast<std::size_t>(std::max(case_.max_blobs, 0));
    if (case_.shallow_water_outer && case_.depth > 0) ds.outer_flow_depth = case_.depth, ds.rho = ci().rho;
    ds.outer_flow_planes_radiate = case_.station_model == "flow";  // a quasi-static plane has no free surface
    ds.piercing_only = case_.station_model == "flow";  // the section flow has one body piercing the surface
    setPmm(ds, case_.pmm_lpp > 0 ? case_.pmm_lpp : h.waterline_length, case_.pmm_draft > 0 ? case_.pmm_draft : -h.lowest_z_earth);
    if (waves()) {
      const auto& w = case_.waves;
      if (!(w.period > 0)) throw InputError("waves.period", "regular waves need a period > 0");
      if (case_.station_model != "flow")
        throw InputError("waves.height", "waves need numerics.station_model = \"flow\" (a quasi-static station has no free surface)");
      if (case_.speed != 0) throw InputError("waves.height", "waves at forward speed are not implemented (motion.speed must be 0)");
      if (pmm_) throw InputError("waves.height", "waves and a PMM test do not go together");
      if (!w.calibrate && !(w.patch_amplitude > 0))
        throw InputError("waves.patch_amplitude", "give the patch pressure (> 0) when waves.calibrate = false");
      if (w.patch_half_width >= w.patch_distance)
        throw InputError("waves.patch_half_width", "the patch must not reach the hull position (half width < distance)");
      if (w.window_end != 0 && !(w.window_end > w.window_start))
        throw InputError("waves.window_end", "must follow waves.window_start");
    }
    if (case_.equilibrate) {
      const Eigen::Vector2d eq = ship::stripEquilibrium(m, ds, ci().rho);
      equilibrium_ = eq;
    }
    ds.initial_position = Eigen::Vector4d(0, case_.heave + equilibrium_(0), pmm_ ? 0.0 : case_.heel_deg * kDeg,
                                          case_.pitch_deg * kDeg + equilibrium_(1));
    ds.initial_velocity = Eigen::Vector4d(0, 0, case_.roll_rate_deg * kDeg, 0);
#ifdef _OPENMP
    if (case_.threads > 0) omp_set_num_threads(case_.threads);
#endif
    ship::StationFactory make = factory();
    if (placement_.station_hook)
      make = [make, hook = placement_.station_hook](long id) { return hook(id, make(id)); };
    driver_ = std::make_unique<ship::ShipDriver>(std::move(m), ds, std::move(make));
    steps_total_ = static_cast<long>(std::ceil(case_.t_end / case_.dt - 1e-9));
    checkpoint_steps_ = case_.checkpoint_every > 0 ? std::max(1L, std::lround(case_.checkpoint_every / case_.dt)) : 0;

    if (resume) restoreFrom(*resume);
    if (!out_.empty()) std::filesystem::create_directories(out_);
    if (!out_.empty() && placement_.writes_traces) {
      // A resumed run rewrites the lines up to its checkpoint (the same bytes the first run wrote;
      // a killed run's lines after the checkpoint go) and appends from there.
      csv_.open(out_ / "traces.csv");
      if (!csv_) throw InputError((out_ / "traces.csv").string(), "cannot write");
      csv_ << "t,sway,heave,roll,pitch,sway_rate,heave_rate,roll_rate,pitch_rate,F_sway,F_heave,M_roll,M_pitch,roll_deg,"
              "N_yaw\n";
      for (std::size_t i = 0; i < trace_.size(); ++i) writeLine(trace_[i]);
      csv_.flush();
    }
    checkpoints_ = !out_.empty() && placement_.writes_traces && !placement_.share;
    if (!resume) record();
    keepGoodState();
  }

  ~ShipRun() override {
    try {
      if (!summary_written_) {
        if (!finished()) writeCheckpoint();  // stopped (SIGTERM, Ctrl-C, the GUI's Stop): resumable
        writeSummary(finished() ? "finished" : "stopped");
      }
    } catch (...) {  // a destructor must not throw; the trace is already on disk
    }
  }

  void step() override {
#ifdef _OPENMP
    // The thread count is per calling thread in OpenMP: set it on the thread that steps (the runner's worker).
    if (case_.threads > 0) omp_set_num_threads(case_.threads);
#endif
    try {
      driver_->step();
    } catch (const std::exception& e) {
      // The driver is part way into the failed step: the checkpoint keeps the last good one.
      error_ = e.what();
      if (const auto* f = dynamic_cast<const NumericalFault*>(&e))
        fault_ = {{"what", f->problem()}, {"plane", f->plane()},          {"step", f->step()},
                  {"t_s", f->time()},     {"suggestion", f->suggestion()}};
      writeCheckpoint();
      writeSummary("failed");
      throw;
    }
    if (driver_->steps() % case_.trace_every == 0 || finished()) record();
    writeVorticity();
    keepGoodState();
    if (placement_.share && placement_.stop && placement_.share->agreeStop(placement_.stop->load())) {
      stopped_ = true;  // every process stops after this step
      writeCheckpoint();
      writeSummary("stopped");
      return;
    }
    if (finished()) {
      writeCheckpoint();  // a finished run can be continued with --resume --set numerics.t_end=...
      writeSummary("finished");
    } else if (checkpoint_steps_ > 0 && driver_->steps() % checkpoint_steps_ == 0) {
      writeCheckpoint();
    }
  }

  bool finished() const override { return stopped_ || driver_->steps() >= steps_total_; }
  void checkpoint() override { writeCheckpoint(); }

  RunSnapshot snapshot() const override {
    RunSnapshot s;
    s.case_name = case_.name;
    s.t = driver_->time();
    s.t_end = case_.t_end;
    s.step = driver_->steps();
    s.steps = steps_total_;
    const double wall = wallTime();
    s.steps_per_second = wall > 0 ? static_cast<double>(s.step - first_step_) / wall : 0;  // this process's steps
    s.eta_seconds = s.steps_per_second > 0 ? static_cast<double>(s.steps - s.step) / s.steps_per_second : -1;
    s.status = fmt::format("{}: t = {:.2f} / {:.2f} s, step {}/{}, {:.1f} steps/s, roll {:+.2f} deg, ETA {}", case_.name,
                           s.t, s.t_end, s.step, s.steps, s.steps_per_second,
                           driver_->state().position(ship::Roll) / kDeg, duration(s.eta_seconds));
    s.trace = trace_.share();
    s.stations = driver_->views();
    s.hull_length = report_.hydrostatics.waterline_length;
    s.hull_beam = report_.hydrostatics.waterline_beam;
    s.draft = report_.position.draft;
    return s;
  }

private:
  const ConditionInput& ci() const { return case_.condition; }
  double wallTime() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  ship::StationFactory factory() {
    if (case_.station_model == "flow") {
      // The tank of every plane from the expected roll period without added inertia,
      // T0 = 2 pi kxx / sqrt(g GM), and its deep-water wavelength: walls 5 wavelengths out,
      // beaches of 2 wavelengths absorb the radiated waves (method notes 3; the section tests' choice).
      // A PMM test's tank follows its period instead, with the wavelength of the water's depth.
      const double beam = report_.hydrostatics.waterline_beam;
      const double t0 = pmm_ ? case_.pmm_period : gm_ > 0 ? 2 * std::numbers::pi * kxx_ / std::sqrt(case_.g * gm_) : 2.0;
      const double lam = pmm_ && case_.depth > 0
                             ? 2 * std::numbers::pi / section::waveNumber(2 * std::numbers::pi / t0, case_.depth, case_.g)
                             : case_.g * t0 * t0 / (2 * std::numbers::pi);
      section::StationSpec st;
      st.flow.rho = ci().rho;
      st.flow.g = case_.g;
      st.flow.domain.depth = case_.depth > 0 ? case_.depth : std::max(lam / 2, 3 * beam);
      st.flow.domain.half_length = 0.5 * beam + 5 * lam;
      st.flow.domain.body_panels = case_.body_panels;
      st.flow.domain.fs_dx = lam / 20;
      st.flow.domain.fs_dx_near = std::min(lam / 60, beam / 20);
      st.flow.domain.fs_growth = 1.15;
      st.flow.domain.closure_dx_max = lam / 8;
      if (case_.boundary_reuse) {
        // The fixed block's band reaches two near spacings beyond the widest waterline.
        if (case_.speed > 0) st.flow.domain.fs_fixed_from = 0.5 * beam + 2 * st.flow.domain.fs_dx_near;
        st.flow.known_map = !(case_.speed > 0);
        // At speed a changed section's band is also solved by GMRES preconditioned with an earlier section
        // of the plane (cauchy_solver.hpp, the reference path; bench/README.md: 1.0-1.06x at 80 panels, 1.2x at 400).
        st.flow.reference_solve = case_.speed > 0;
      }
      st.flow.beach = {2 * lam, 2 * std::numbers::pi / t0};
      st.viscous = case_.viscous;
      st.nu = case_.nu;
      st.core = case_.core;
      st.wall_layer = case_.wall_layer;
      st.dt = case_.dt;
      st.quadratic_pressure = case_.quadratic_pressure;
      st.deformation_rate = case_.deformation_rate;
      st.merge_every = case_.merge_every, st.merge_levels = case_.merge_levels;
      st.merge_from = case_.merge_from, st.merge_cell = case_.merge_cell, st.merge_near_cell = case_.merge_near_cell;
      st.merge_max_re = case_.merge_max_re;
      tank_ = {{pmm_ ? "pmm_period_s" : "roll_period_estimate_s", t0},      {"wavelength_m", lam},
               {"depth_m", st.flow.domain.depth},    {"half_length_m", st.flow.domain.half_length},
               {"fs_dx_m", st.flow.domain.fs_dx},    {"fs_dx_near_m", st.flow.domain.fs_dx_near},
               {"beach_length_m", st.flow.beach.length}, {"beach_strength_1_s", st.flow.beach.strength}};
      if (st.flow.domain.fs_fixed_from > 0) tank_["fs_fixed_from_m"] = st.flow.domain.fs_fixed_from;
      if (waves()) setWaveTank(st.flow, beam);
      const std::uint64_t seed = static_cast<std::uint64_t>(case_.seed);
      return [st, seed](long id) {
        section::StationSpec s = st;
        s.seed = seed + static_cast<std::uint64_t>(id);  // each plane its own generator
        return section::makeFlowStation(s);
      };
    }
    ship::QuasiStaticSpec q;
    q.rho = ci().rho;
    q.g = case_.g;
    q.added_mass = case_.added_mass;
    q.depth = case_.depth;
    q.body_panels = case_.body_panels;
    return [q](long id) { return std::make_unique<ship::QuasiStaticStation>(id, q); };
  }

  bool waves() const { return case_.waves.height > 0; }

  // The plane tank in beam waves: sized by the incident wavelength (fluid.depth, else deep water: a bottom
  // half a wavelength and 3 beams down), the patch on the starboard side (-y) at patch_distance, each wall
  // beach_gap + beach_length beyond the farther of the patch and the hull; the patch pressure calibrated by
  // a run of the empty plane (once per case), measured at y = 0 over the analysis window.
  void setWaveTank(section::FlowSpec& flow, double beam) {
    const auto& w = case_.waves;
    const double omega = 2 * std::numbers::pi / w.period;
    const double deep = case_.g * w.period * w.period / (2 * std::numbers::pi);
    const double depth = case_.depth > 0 ? case_.depth : std::max(deep / 2, 3 * beam);
    const double k = section::waveNumber(omega, depth, case_.g), lam = 2 * std::numbers::pi / k;
    const double cg = section::groupVelocity(omega, depth, case_.g);
    auto& d = flow.domain;
    d.depth = depth;
    d.half_length = std::max((w.patch_distance + w.patch_half_width) * lam, 0.5 * beam) + (w.beach_gap + w.beach_length) * lam;
    d.fs_dx = lam / w.points_per_wavelength;
    d.fs_dx_near = std::min(lam / 60, beam / 20);
    d.closure_dx_max = std::max(d.fs_dx, depth / 12);
    flow.beach = {w.beach_length * lam, omega};
    section::PressurePatch p;
    p.omega = omega;
    p.y0 = -w.patch_distance * lam;
    p.half_width = w.patch_half_width * lam;
    p.ramp_time = w.ramp_cycles * w.period;
    const double arrival = w.patch_distance * lam / cg;
    window_[0] = w.window_start > 0 ? w.window_start : arrival + (w.ramp_cycles + w.settle_cycles) * w.period;
    window_[1] = w.window_end > 0 ? w.window_end : case_.t_end;
    if (!(window_[1] - window_[0] >= w.period))
      throw InputError("numerics.t_end", fmt::format("the waves' analysis window {:.4g} .. {:.4g} s is shorter than one period "
                                                     "({:.4g} s): run longer or set waves.window_start",
                                                     window_[0], window_[1], w.period));
    if (w.calibrate && window_[0] < arrival + w.period)
      throw InputError("waves.window_start",
                       fmt::format("the calibration window starts at {:.4g} s, before the wave front is a period past the hull "
                                   "position ({:.4g} s): the wave there is still the front's precursor",
                                   window_[0], arrival + w.period));
    double measured = 0;
    if (w.calibrate) {
      // Linear surface: the wave is proportional to the pressure, one trial run fixes it.
      p.amplitude = ci().rho * case_.g * 0.5 * w.height;
      flow.patch = p;
      const double a = waves::emptyPlaneWave(flow, case_.dt, window_[0], window_[1], 0.0);
      if (!(a > 0)) throw InputError("waves", "the patch made no wave at the hull position (empty-plane run)");
      p.amplitude *= 0.5 * w.height / a;
      measured = 0.5 * w.height;
    } else {
      p.amplitude = w.patch_amplitude;
      flow.patch = p;
      measured = waves::emptyPlaneWave(flow, case_.dt, window_[0], window_[1], 0.0);
    }
    flow.patch = p;
    wave_amplitude_ = measured;
    tank_["wavelength_m"] = lam;
    tank_["depth_m"] = depth;
    tank_["half_length_m"] = d.half_length;
    tank_["fs_dx_m"] = d.fs_dx;
    tank_["fs_dx_near_m"] = d.fs_dx_near;
    tank_["beach_length_m"] = flow.beach.length;
    tank_["beach_strength_1_s"] = flow.beach.strength;
    tank_.erase("roll_period_estimate_s");
    tank_["wave_period_s"] = w.period;
    patch_ = {{"amplitude_pa", p.amplitude},        {"calibrated", w.calibrate},   {"y0_m", p.y0},
              {"half_width_m", p.half_width},       {"ramp_s", p.ramp_time},       {"arrival_s", arrival},
              {"group_velocity_m_s", cg},            {"wave_amplitude_empty_plane_m", measured}};
  }

  // Response amplitudes in waves: first harmonics of the trace over the window (whole periods).
  nlohmann::json wavesSummary() const {
    const auto& w = case_.waves;
    nlohmann::json j;
    try {
      std::vector<double> t, x[3];
      const int dof[3] = {ship::Roll, ship::Heave, ship::Sway};
      for (std::size_t i = 0; i < trace_.size(); ++i) {
        t.push_back(trace_[i].t);
        for (int k = 0; k < 3; ++k) x[k].push_back(trace_[i].position(dof[k]));
      }
      const double omega = 2 * std::numbers::pi / w.period;
      const analysis::Harmonic roll = analysis::firstHarmonic(t, x[0], omega, window_[0], window_[1], "roll");
      const analysis::Harmonic heave = analysis::firstHarmonic(t, x[1], omega, window_[0], window_[1], "heave");
      const analysis::Harmonic sway = analysis::firstHarmonic(t, x[2], omega, window_[0], window_[1], "sway");
      j = {{"roll_amplitude_rad", roll.amplitude()}, {"heave_amplitude_m", heave.amplitude()},
           {"sway_amplitude_m", sway.amplitude()},  {"wave_amplitude_m", wave_amplitude_},
           {"period_s", w.period},                  {"window_s", {roll.t0, roll.t1}},
           {"periods", roll.periods},               {"roll_mean_rad", roll.mean},
           {"roll_phase_rad", roll.phase()},        {"patch", patch_}};
    } catch (const std::exception& e) {
      j = {{"error", e.what()}, {"wave_amplitude_m", wave_amplitude_}, {"period_s", w.period},
           {"window_s", {window_[0], window_[1]}}, {"patch", patch_}};
    }
    return j;
  }

  // The captive PMM motion of seed 001 eq. (1) (analysis/pmm.hpp has the conventions): sway
  // y = y_max cos(omega t); for yaw also psi = -psi_max sin(omega t), psi_max = atan(y_max omega / U).
  void setPmm(ship::DriverSpec& ds, double lpp, double draft) {
    if (case_.pmm_motion == "none") return;
    if (!(case_.pmm_y_max > 0) || !(case_.pmm_period > 0))
      throw InputError("pmm", "a PMM test needs pmm.y_max > 0 and pmm.period > 0");
    if (case_.pmm_motion == "yaw" && !(case_.speed > 0))
      throw InputError("pmm.motion", "pure yaw needs a forward speed (motion.speed > 0)");
    pmm_.emplace();
    pmm_->motion = case_.pmm_motion == "sway" ? analysis::PmmMotion::PureSway : analysis::PmmMotion::PureYaw;
    pmm_->u = case_.speed;
    pmm_->y_max = case_.pmm_y_max;
    pmm_->period = case_.pmm_period;
    pmm_->lpp = lpp;
    pmm_->draft = draft;
    pmm_->rho = ci().rho;
    pmm_->t_start = case_.pmm_skip_periods * case_.pmm_period;
    const double a = case_.pmm_y_max, w = 2 * std::numbers::pi / case_.pmm_period;
    ds.free[ship::Sway] = false;
    ds.prescribed[ship::Sway] = [a, w](double t) {
      return ship::DofState{a * std::cos(w * t), -a * w * std::sin(w * t), -a * w * w * std::cos(w * t)};
    };
    if (pmm_->motion == analysis::PmmMotion::PureYaw) {
      const double psi = std::atan(a * w / case_.speed);
      ds.yaw = [psi, w](double t) {
        return ship::DofState{-psi * std::sin(w * t), -psi * w * std::cos(w * t), psi * w * w * std::sin(w * t)};
      };
    }
  }

  nlohmann::json pmmSummary() const {
    analysis::PmmRecord rec;
    for (std::size_t i = 0; i < trace_.size(); ++i) {
      const TraceSample& s = trace_[i];
      rec.t.push_back(s.t);
      rec.sway_force.push_back(s.load(ship::Sway));
      rec.yaw_moment.push_back(s.yaw_moment);
      // Sinkage and trim from the ship at rest (the strip model's own calm equilibrium).
      rec.heave.push_back(s.position(ship::Heave) - equilibrium_(0));
      rec.pitch.push_back(s.position(ship::Pitch) - equilibrium_(1));
    }
    try {
      return analysis::pmmJson(*pmm_, analysis::analysePmm(*pmm_, rec));
    } catch (const std::exception& e) {
      return {{"error", e.what()}};
    }
  }

  // Roll-decay analysis of the computed trace, as for a measured one.
  nlohmann::json decaySummary() const {
    const auto& h = report_.hydrostatics;
    analysis::DecayRecord rec;
    rec.source = "traces.csv";
    for (std::size_t i = 0; i < trace_.size(); ++i) rec.t.push_back(trace_[i].t), rec.phi.push_back(trace_[i].position(ship::Roll));
    try {
      analysis::ShipParticulars sp;
      sp.volume = h.volume;
      sp.gm = gm_;
      sp.beam = h.waterline_beam;
      sp.rho = ci().rho;
      sp.g = case_.g;
      const analysis::DecayResult d = analysis::analyseDecay(rec, {}, sp);
      nlohmann::json j = analysis::decayJson(d);
      // Ikeda's estimate at the decay's frequency and amplitudes, beside its damping (issue 10).
      try {
        const analysis::IkedaHull ih = analysis::ikedaHullFromMesh(driver_->model().hull, report_.position.draft, kg_,
                                                                   keel_specs_, 41, 0, ci().rho, case_.nu, case_.g);
        j["ikeda"] = analysis::ikedaBesideDecay(ih, d, case_.speed);
      } catch (const std::exception& e) {
        j["ikeda"] = {{"error", e.what()}};
      }
      return j;
    } catch (const std::exception& e) {
      return {{"error", e.what()}};
    }
  }

  void record() {
    TraceSample s;
    s.t = driver_->time();
    s.position = driver_->state().position;
    s.velocity = driver_->state().velocity;
    s.load = driver_->fluidLoads();
    s.yaw_moment = driver_->yawMoment();
    trace_.push(s);
    if (csv_.is_open()) {
      writeLine(s);
      csv_.flush();  // a killed run keeps every line it computed
    }
  }

  // One line, handed to the stream whole (a kill between two lines leaves whole lines).
  void writeLine(const TraceSample& s) {
    std::string line = fmt::format("{:.10g}", s.t);
    for (int k = 0; k < 4; ++k) line += fmt::format(",{:.10g}", s.position(k));
    for (int k = 0; k < 4; ++k) line += fmt::format(",{:.10g}", s.velocity(k));
    for (int k = 0; k < 4; ++k) line += fmt::format(",{:.10g}", s.load(k));
    line += fmt::format(",{:.10g},{:.10g}\n", s.position(ship::Roll) / kDeg, s.yaw_moment);
    csv_ << line;
  }

  // The driver's state after the last completed step, kept in memory (a fault leaves the driver
  // part way into a step). A station model that cannot be checkpointed turns checkpoints off.
  void keepGoodState() {
    if (!checkpoints_) return;
    try {
      CheckpointWriter w;
      driver_->save(w);
      good_ = std::move(w);
      good_step_ = driver_->steps();
      good_t_ = driver_->time();
    } catch (const std::logic_error& e) {
      checkpoints_ = false;
      warnings_.push_back(std::string("checkpoints off: ") + e.what());
      std::cerr << "ssfsrvm: warning: checkpoints off: " << e.what() << "\n";
    }
  }

  // out_/checkpoint.bin: the parameters, the trace so far, then the driver of the last good step. A
  // checkpoint that cannot be written (disk full) is a warning: the run and its trace go on.
  void writeCheckpoint() {
    try {
      writeCheckpointNow();
    } catch (const std::exception& e) {
      if (!checkpoint_warned_) std::cerr << "ssfsrvm: warning: " << e.what() << "\n";
      if (!checkpoint_warned_) warnings_.push_back(e.what());
      checkpoint_warned_ = true;
    }
  }

  void writeCheckpointNow() {
    if (!checkpoints_ || good_.empty()) return;
    const auto t0 = std::chrono::steady_clock::now();
    CheckpointWriter w;
    w.tag("ship-run");
    w.i64(good_step_);
    w.f64(good_t_);
    w.u64(case_.parameters.size());
    for (const auto& p : case_.parameters) w.str(p.key), w.str(p.value), w.str(p.origin);
    w.tag("hull");
    w.u64(hull_hash_);
    w.tag("trace");
    w.u64(trace_.size());
    for (std::size_t i = 0; i < trace_.size(); ++i) {
      const TraceSample& s = trace_[i];
      w.f64(s.t);
      for (int k = 0; k < 4; ++k) w.f64(s.position(k)), w.f64(s.velocity(k)), w.f64(s.load(k));
      w.f64(s.yaw_moment);
    }
    w.u64(vorticity_files_.size());
    for (const auto& f : vorticity_files_) w.str(f);
    w.f64(wallTime() + wall_before_);
    w.append(good_);
    writeCheckpointFile(out_ / kCheckpointName, w);
    checkpoint_ = {{"file", (out_ / kCheckpointName).string()},
                   {"step", good_step_},
                   {"t_s", good_t_},
                   {"bytes", w.bytes().size()},
                   {"write_time_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
  }

  // The inverse of writeCheckpoint after the parameters (read by readRunCheckpoint).
  void restoreFrom(const RunCheckpoint& ck) {
    CheckpointReader& r = *ck.state;
    r.expect("hull");
    if (r.u64() != hull_hash_)
      throw InputError(ck.file.string(), fmt::format("the checkpoint was computed with another hull mesh than {} is now",
                                                     hull_path_));
    r.expect("trace");
    const std::size_t n = r.count(14 * 9);
    for (std::size_t i = 0; i < n; ++i) {
      TraceSample s;
      s.t = r.f64();
      for (int k = 0; k < 4; ++k) s.position(k) = r.f64(), s.velocity(k) = r.f64(), s.load(k) = r.f64();
      s.yaw_moment = r.f64();
      trace_.push(s);
    }
    vorticity_files_.assign(r.count(9), {});
    for (auto& f : vorticity_files_) f = r.str();
    wall_before_ = r.f64();
    driver_->restore(r);
    if (!r.atEnd()) r.fail("data after the end of the state");
    if (driver_->steps() != ck.step) r.fail("a state of another step than its header");
    resumed_ = {{"file", ck.file.string()}, {"step", ck.step}, {"t_s", ck.t}};
    first_step_ = ck.step;
  }

  // VTK XML image data of the blobs' vorticity (section::vorticityOnGrid) in the planes nearest the
  // requested chi/L, at the first step at or after each requested time; a window of two beams by
  // 1.5 drafts below to half a draft above the calm surface, in plane coordinates (y, z).
  void writeVorticity() {
    if (out_.empty() || case_.vorticity_stations.empty()) return;
    const double t = driver_->time(), dt = case_.dt;
    bool due = false;
    for (double tv : case_.vorticity_times) due |= tv <= t + 1e-9 && tv > t - dt + 1e-9;
    if (!due) return;
    const double beam = report_.hydrostatics.waterline_beam, draft = report_.position.draft;
    const auto views = driver_->views();  // the planes this process owns
    // chi/L from the bow: x of the bow in the translating frame is the largest active-plane x with a section.
    double x_bow = -INFINITY, x_stern = INFINITY;
    for (const auto& s : driver_->stations())
      if (!s.section.empty()) x_bow = std::max(x_bow, s.x), x_stern = std::min(x_stern, s.x);
    const double length = x_bow - x_stern;
    for (double f : case_.vorticity_stations) {
      const double x = x_bow - f * length;
      const ship::ActiveStation* nearest = nullptr;  // over all planes: the choice must not depend on the owner
      for (const auto& s : driver_->stations())
        if (!s.section.empty() && (!nearest || std::abs(s.x - x) < std::abs(nearest->x - x))) nearest = &s;
      const section::StationView* best = nullptr;
      for (const auto& v : views)
        if (nearest && v.id == nearest->id) best = &v;
      if (!best) continue;  // another process owns it and writes it
      const int ny = case_.vorticity_cells, nz = std::max(10, static_cast<int>(ny * 2.0 * draft / (2 * beam)));
      const section::VorticityGrid g = section::vorticityOnGrid(*best, -beam, beam, -1.5 * draft, 0.5 * draft, ny, nz);
      const auto file = out_ / fmt::format("vorticity_{}_{:06d}.vti", best->id, driver_->steps());
      std::ofstream o(file);
      o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
      o << fmt::format("<!-- plane {} at x = {:.6g} m from G (chi/L {:.4g} from the bow), t = {:.6g} s; axes y (port), z (up); "
                       "vorticity 1/s -->\n",
                       best->id, best->x, (x_bow - best->x) / length, t);
      o << fmt::format("<ImageData WholeExtent=\"0 {} 0 {} 0 0\" Origin=\"{} {} 0\" Spacing=\"{} {} 1\">\n", g.ny - 1,
                       g.nz - 1, g.y0 + 0.5 * g.dy, g.z0 + 0.5 * g.dz, g.dy, g.dz);
      o << fmt::format("<Piece Extent=\"0 {} 0 {} 0 0\">\n<PointData Scalars=\"vorticity\">\n", g.ny - 1, g.nz - 1);
      o << "<DataArray type=\"Float32\" Name=\"vorticity\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < g.omega.size(); ++i) o << g.omega[i] << ((i + 1) % 10 ? ' ' : '\n');
      o << "\n</DataArray>\n</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
      o.close();
      vorticity_files_.push_back(file.filename().string());
      if (placement_.vorticity_sink && case_.vorticity_png)
        picture({best->id, best->x, (x_bow - best->x) / length, t, driver_->steps(), g, *best, beam, draft, file});
    }
  }

  // The sink's picture of one field; its failure costs the picture only, said once.
  void picture(const VorticitySnapshot& s) {
    VorticityPicture p;
    try {
      p = placement_.vorticity_sink(s);
    } catch (const std::exception& e) {
      placement_.vorticity_sink = nullptr;
      p.note = fmt::format("no vorticity picture after the one of step {}: {}", s.step, e.what());
    }
    if (!p.file.empty()) {
      vorticity_files_.push_back(p.file);
      pictures_.push_back({{"file", p.file}, {"vtk", s.vtk_file.filename().string()}, {"plane", s.plane},
                           {"chi_over_L", s.chi_over_length}, {"t_s", s.t}, {"step", s.step}, {"range_per_s", p.range}});
    } else if (!p.note.empty() && picture_note_.empty()) {
      picture_note_ = p.note;
    }
  }

  void writeSummary(const std::string& status) {
    summary_written_ = true;
    if (out_.empty() || !placement_.writes_traces) return;
    using nlohmann::json;
    const auto& h = report_.hydrostatics;
    json j;
    j["case"] = case_.name;
    j["status"] = status;
    if (!error_.empty()) j["error"] = error_;
    if (!fault_.is_null()) j["fault"] = fault_;
    j["t_s"] = driver_->time();
    j["steps"] = driver_->steps();
    j["wall_time_s"] = wallTime() + wall_before_;
    if (!resumed_.is_null()) j["resumed_from"] = resumed_;
    if (!checkpoint_.is_null()) j["checkpoint"] = checkpoint_;
    j["hull"] = {{"source", hull_path_},
                 {"name", report_.hull_name},
                 {"warnings", warnings_},
                 {"waterline_length_m", h.waterline_length},
                 {"waterline_beam_m", h.waterline_beam},
                 {"draft_m", report_.position.draft},
                 {"trim_deg", report_.position.trim / kDeg},
                 {"volume_m3", h.volume},
                 {"mass_kg", mass_},
                 {"gm_m", gm_},
                 {"kxx_m", kxx_},
                 {"kyy_m", kyy_},
                 {"bilge_keels", report_.keels.size()}};
    j["strip_equilibrium"] = {{"heave_m", equilibrium_(0)}, {"pitch_deg", equilibrium_(1) / kDeg}};
    j["station_model"] = case_.station_model == "quasi-static"
                             ? "quasi-static: hydrostatic pressure on the displaced section plus infinite-frequency added "
                               "mass; no wave radiation, no viscosity, hence no damping"
                             : "flow: linear free-surface potential flow in every plane (radiated waves absorbed in beaches)" +
                                   std::string(case_.viscous ? " with the random vortex method" : ", inviscid");
    if (!tank_.is_null()) j["tank"] = tank_;
    j["stations_active"] = driver_->stations().size();
    j["vorticity_files"] = vorticity_files_;
    // The pictures made by this process since it started (a resumed run's earlier ones: vorticity_files).
    if (!pictures_.empty()) j["vorticity_pictures"] = pictures_;
    if (!picture_note_.empty()) j["vorticity_pictures_note"] = picture_note_;
    if (!driver_->droppedLoops().empty())
      j["submerged_parts_dropped_in_planes"] = driver_->droppedLoops();  // their buoyancy is missing
    json params = json::array();
    for (const auto& p : case_.parameters) params.push_back({{"key", p.key}, {"value", p.value}, {"origin", p.origin}});
    j["parameters"] = params;
    if (pmm_) {
      j["pmm"] = pmmSummary();
    } else if (waves()) {
      j["waves"] = wavesSummary();  // a forced response: no decay analysis
    } else {
      j["decay"] = decaySummary();
    }
    std::ofstream f(out_ / "summary.json");
    f << j.dump(2) << "\n";
  }

  ShipCase case_;
  std::filesystem::path out_;
  RunPlacement placement_;
  bool stopped_ = false;  // agreed stop (placement_.stop)
  std::chrono::steady_clock::time_point start_;
  HullReport report_;
  std::string hull_path_, error_;
  std::vector<std::string> warnings_, vorticity_files_;
  nlohmann::json pictures_ = nlohmann::json::array();
  std::string picture_note_;
  double mass_ = 0, gm_ = 0, kxx_ = 0, kyy_ = 0;
  Eigen::Vector2d equilibrium_ = Eigen::Vector2d::Zero();
  std::optional<analysis::PmmTest> pmm_;
  std::vector<geometry::BilgeKeelSpec> keel_specs_;  // the case's keels as specified (Ikeda beside the decay)
  double kg_ = 0;
  nlohmann::json tank_, fault_, checkpoint_, resumed_, patch_;
  double window_[2] = {0, 0};  // s, the waves' analysis window
  double wave_amplitude_ = 0;  // m, at the hull position in the empty plane
  bool checkpoints_ = false, checkpoint_warned_ = false;
  CheckpointWriter good_;  // the driver after the last completed step
  long good_step_ = 0, checkpoint_steps_ = 0, first_step_ = 0;
  std::uint64_t hull_hash_ = 0;
  double good_t_ = 0, wall_before_ = 0;  // wall time of the runs before a resume
  std::unique_ptr<ship::ShipDriver> driver_;
  long steps_total_ = 0;
  TraceLog trace_;
  std::ofstream csv_;
  bool summary_written_ = false;
};

}  // namespace

std::unique_ptr<Simulation<RunSnapshot>> makeShipRun(const ShipCase& c, const std::filesystem::path& out_dir,
                                                     RunPlacement placement) {
  return std::make_unique<ShipRun>(c, out_dir, std::move(placement));
}

RunCheckpoint readRunCheckpoint(const std::filesystem::path& file) {
  RunCheckpoint ck;
  ck.file = file;
  ck.state = std::make_shared<CheckpointReader>(readCheckpointFile(file));
  CheckpointReader& r = *ck.state;
  r.expect("ship-run");
  ck.step = static_cast<long>(r.i64());
  ck.t = r.f64();
  ck.parameters.resize(r.count(27));
  for (auto& p : ck.parameters) {
    p.key = r.str();
    p.value = r.str();
    p.origin = r.str();
  }
  return ck;
}

void loadCheckpointParameters(const RunCheckpoint& ck, ParamTable& table) {
  for (const auto& p : ck.parameters) {
    try {
      table.setFromText(p.key, p.value, p.origin);
    } catch (const InputError& e) {
      throw InputError(ck.file.string(), fmt::format("its parameter {} = {} does not load here: {}", p.key, p.value, e.what()));
    }
  }
}

void checkResumeChanges(const RunCheckpoint& ck, const ParamTable& table) {
  static const std::vector<std::string> may_change = {
      "numerics.t_end",         "numerics.checkpoint_every", "numerics.threads",        "numerics.max_blobs",
      "output.vorticity_times", "output.vorticity_stations", "output.vorticity_cells", "output.vorticity_png",
      "output.vorticity_range",  "data.dir",
      "case.name"};
  for (const auto& p : ck.parameters) {
    const Param* now = table.find(p.key);
    if (!now || now->valueText() == p.value) continue;
    if (std::find(may_change.begin(), may_change.end(), p.key) == may_change.end())
      throw InputError(now->origin, fmt::format("{} cannot change on --resume: the saved state was computed with {} = {}",
                                                p.key, p.key, p.value));
  }
}

std::unique_ptr<Simulation<RunSnapshot>> resumeShipRun(const ShipCase& c, const RunCheckpoint& ck,
                                                       const std::filesystem::path& out_dir, RunPlacement placement) {
  if (placement.share) throw InputError("--resume", "a run spread over processes cannot be resumed yet");
  return std::make_unique<ShipRun>(c, out_dir, std::move(placement), &ck);
}

}  // namespace ssfsrvm::cases
