#pragma once
// The viscous mode of flow_station and of section forced --viscous. NOT validated: with the
// vortex-force load (vortexLoad; the same form reproduces the open-water mapped solver's impulse
// without its creation jump, test_open_water_vortex_force) the eddy damping in a forced roll of
// Ikeda's rectangle A converges (120-160 panels, 120 steps per period) to 0.57-0.59 N m s/m against
// the data's 0.77 (-24% to -26%; 0.33 at 40 panels and 60 steps), and the rounded bilges C, D shed
// too much (solver/section/README.md). The wall relation (wallLoad, kept as a diagnostic) read
// 0.59 of the impulse's damping of a plate at KC 4 in open water; in the station the two loads
// agree within the seed scatter, so the shortfall is in the flow, not the load. The created row one core
// off the wall has an outer effect (a doublet sheet 2 h gamma, a line source where the layer ends) that
// the real Stokes layer has not: it halves the NTNU section's roll radiation at 40 panels
// (test_viscous_wave_radiation; solver/section/README.md, "The blob layer's outer effect"). The opt-in
// wall layer of sheets (setWallLayer, wall_sheets.hpp) has none: B44 1.00 of the potential there, and
// the NTNU 3061 beam-wave amplitudes within 8 % (README, "The wall layer of sheets").
// Tests (test_station_vortices, test_forced_viscous): the field in the section flow's boundary data;
// creation that takes the rms slip of a rolling circle from 0.14 to 0.047 m/s; the wall potential's
// circuit; bit-for-bit repeats; viscous damping above the potential one.
//
// The vortex blobs of one station plane with a free surface (the viscous mode of flow_station):
// an ExternalField for the section flow (external_field.hpp) plus the random-vortex step.
//
// Field of Gaussian blobs (core delta, vorticity Gamma exp(-r^2/delta^2) / (pi delta^2)):
//   velocity  the regularised Biot-Savart sum (solver/fast);
//   psi       -Gamma (ln r + E1(r^2 / delta^2) / 2) / (2 pi), the stream function of that velocity, so
//             that the body's and walls' no-flux data match the velocity the blobs really induce;
//   phi       Gamma arg((z - z_j) / (z - c)) / (2 pi): each blob is paired with a counter-vortex at
//             c inside the body (setCentre), and the cut is the segment between them (a point-vortex
//             form: the blobs are kept 3 cores below the surface);
//   phi_t     -sum Gamma u_j / (2 pi i (z - z_j)) with the blobs' last convection velocity u_j.
// Step (after the surface step, on the flow at t + dt; the blob/surface splitting is first order):
//   1. creation on every body panel (with sheets: wall_sheets.hpp's creation instead, and the sheets
//      move and release their blobs after step 4, drawing from the same generator after the blobs): slip u_s = d phi_p / ds + w_ext . t - V_body . t at the midpoint
//      (t from the starboard waterline toward port, the fluid on its right); one blob per panel at
//      one core off the wall along the normal into the fluid, Gamma = u_s ds / erf(1) (the smeared
//      row with its wall response, as in mapped_rvm.hpp);
//   2. convection, Heun, with w_p (the Cauchy integral inside, re-solved at the predicted positions)
//      + w_ext, minus the body's rigid velocity near the body (body-frame positions, bodyFrameWeight);
//   3. random walk N(0, 2 nu dt) per coordinate, the station's own generator;
//   4. reflection: a move that crosses a body segment (thin bilge keels included) or ends inside the
//      body is mirrored about that segment; walls and bottom mirror; the free surface is shear-free:
//      no vorticity is created within 3 cores of z = 0, and blobs that come closer than that are
//      removed, their circulation recorded (the linear surface cannot resolve a vortex at a core's
//      distance); a blob above -core is first mirrored about z = -core;
//   5. population: blobs that enter a beach are removed (budget); every `every` steps same-sign blobs
//      merged in cells of 0.0625 core within 6 cores of the body (the wall layer, where the blobs
//      accumulate) and of 1 core doubling with the distance beyond (population.hpp; setMerging,
//      setMergeNearCell, setMergeLevels; the study in bench/README.md "Population control").
// Loads: vortexLoad() below (the vortex force with the mode potentials, the station's load) and, as
// a diagnostic, wallLoad() (the wall relation over a step, plus the skin friction mu omega_wall
// along t, omega_wall from the blobs' kernels at the panel midpoints with same-sign mirror images,
// wallVorticity).
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "solver/common/checkpoint.hpp"
#include "solver/section/external_field.hpp"
#include "solver/section/section_flow.hpp"
#include "solver/section/vortex/population.hpp"
#include "solver/section/vortex/random_walk.hpp"
#include "solver/section/vortex/wall_sheets.hpp"

namespace ssfsrvm::section::vortex {

// The area centroid of the contour's part below z = 0: a point inside a convex wetted part, where
// the blobs' counter-vortex goes (StationVortices::setCentre). InputError when nothing is wetted.
std::complex<double> wettedCentroid(const Contour& body);

struct StationVortexBudget {
  double created = 0, removed = 0, total = 0, created_abs = 0;
  double residual() const { return total - (created - removed); }
};

// The wall layer: the created blob row one core off the wall (the default), or Chorin's vortex sheets
// (wall_sheets.hpp) that the outer flow does not see.
enum class WallLayer { Blobs, Sheets };
// "blobs" / "sheets"; InputError naming `where` for anything else.
WallLayer parseWallLayer(const std::string& name, const std::string& where);

class StationVortices final : public ExternalField {
public:
  // The population control's defaults (population.hpp; the study in bench/README.md "Population
  // control"): same-sign blobs nearer than `from` (6 cores) merged in cells of 0.0625 core, beyond it
  // cells of `cell` (1 core) doubling with the distance up to 6 times.
  static constexpr int kDefaultMergeLevels = 6;
  static constexpr double kDefaultMergeNearCell = 0.0625;
  // The strongest blob a merge may make, as a blob Reynolds number |Gamma| / nu (Chorin's bound on
  // an element's strength: the random walk's noise grows with it). Without it the cells concentrate
  // a thin section's wake into a few blobs of a core each (|Gamma| / nu ~ 5000 at the default hull's
  // stem) and the noise they walk with feeds the creation until the plane blows up; 300 from the
  // study in bench/README.md "Population control" (the stem plane bounded, Ikeda A within its scatter).
  static constexpr double kDefaultMergeMaxReynolds = vortex::kDefaultMergeMaxReynolds;
  // For programs that compare controls on whole runs (bench_roll_cycle): the levels and wall-layer
  // cell given to stations constructed afterwards. Not for use while stations are being built.
  static void setPopulationDefaults(int levels, double near_cell_cores);
  StationVortices(double nu, double core, double rho, std::uint64_t seed);

  bool active() const override { return !z_.empty(); }
  // A point inside the wetted body: each blob is paired with a counter-vortex there (the field has
  // no net circulation) and phi's cut is the segment between them, not a line to the bottom. With a
  // cut down to the bottom the free-surface data would force the irrotational part to cancel the
  // circulation of every new blob row (measured: creation left the slip unchanged).
  void setCentre(cplx c) { c_ = c, has_centre_ = true, touch(); }
  void velocity(const std::vector<cplx>& z, std::vector<cplx>& w) const override;
  void potential(const std::vector<cplx>& z, std::vector<cplx>& f) const override;
  void potentialRate(const std::vector<cplx>& z, std::vector<cplx>& f_t) const override;

  // One step of the blobs on `flow` (built with this field) for the surface potential `phi` at the
  // end of the step and the body velocity `vel` there; `body` is the section at rest (reflection).
  void step(const SectionFlow& flow, const Eigen::VectorXd& phi, const Vec3d& vel, const Contour* body, double dt);
  // The total load on the body over the last interval between two creations (step() sets it):
  // the wall pressure p = -rho (W_before(t + dt) - W_after(t)) / dt + the skin friction, with
  // W(s) = Phi_surface(starboard waterline) + int_wl^s u_wall . t ds the potential of the wall
  // velocity (inside the blob layer), integrated along the wall from the waterline: the NS wall
  // relation dp/ds = -rho a . t - mu d omega / dn over a step, the flux being the created
  // circulation (method.md section 5). Zero before the second creation.
  const Vec3d& wallLoad() const { return wall_load_; }
  bool hasWallLoad() const { return has_wall_load_; }
  // The vortex-force load (Howe 1995, Chang 1992; derivation in solver/section/README.md): the
  // momentum equation projected on grad X_k, X_k the mode potentials of the section flow (X_k = 0 on
  // the calm surface, dX_k/dn = n_k on the body). The total hydrodynamic load at the end of step() is
  //   F_k = flow.surfaceRest(t, eta, phi)_k + vortexLoad()_k - A_kj a_j,
  //   vortexLoad_k = -rho sum_j Gamma_j (e_z x u_j) . grad X_k(z_j)              (vortex force)
  //                  + rho int_body |u_slip|^2 / 2 n_k ds                          (zero at no-slip)
  //                  - mu oint (omega x n) . (grad X_k - V_k) ds                   (viscous, friction incl.)
  //                  + the sheets' earth-frame wall term (vortexLoadEarthWall; opt-in)
  // u_j the blobs' convection velocity (relative to the body near it, as they move), V_k the rigid
  // velocity of unit mode k; evaluated on the state right after the creation (slip about zero).
  const Vec3d& vortexLoad() const { return vortex_load_; }
  bool hasVortexLoad() const { return has_vortex_load_; }
  // Its parts: the vortex force alone, the viscous wall term, the slip term.
  const Vec3d& vortexLoadForce() const { return vortex_parts_[0]; }
  const Vec3d& vortexLoadViscous() const { return vortex_parts_[1]; }
  const Vec3d& vortexLoadSlip() const { return vortex_parts_[2]; }
  // Diagnostic: the part of the vortex force from the frame velocity in u_j (-rho sum Gamma_j (e_z x -V_frame) . grad X_k).
  const Vec3d& vortexLoadFrame() const { return vortex_parts_[3]; }
  // The earth-frame wall term of the sheet layer (in vortexLoad unless off; zero with blobs): with U_p = d phi_p / ds
  // - V_b . t the slip of the station's potential phi_p (earth-fixed domain, surface and X_k) and V_t the wall's
  // rigid velocity along t,
  //   rho int (U_p V_t + |V_b|^2 / 2) n_k ds,
  // which turns the layer's body-frame suction of that slip, rho int U_p^2 / 2 n_k ds (the sheets' vortex force with
  // velocities relative to the wall), into the earth-frame one, rho int |V_b + U_p t|^2 / 2 n_k ds, consistent with the
  // station's linear rate of phi_p at fixed points; the elements' own velocities stay body-frame (their positions
  // are). Without it a semicircle heaving and rolling in phase in calm water has a mean sway force of 1.3-1.7 times
  // rho Omega R V R / 2 where the exact one is zero; with it -0.6 to -0.9 times (not explained; test_station_vortices_earth); derivation in solver/section/README.md, "The vortex-force
  // load in the earth frame". Off by default (opt-in): on the NTNU section in beam waves it removes the 3041 drift
  // (sway -3.6 % against +30.3 %) but raises heave by 3-6 points (3031 past 15 %) and roll by 2-6 (README).
  const Vec3d& vortexLoadEarthWall() const { return vortex_parts_[4]; }
  // Diagnostic (not in the load): the same term with U_p replaced by the whole outer slip less the part the blobs'
  // counter-vortices induce (the elements' own slip converted too, their bound circulation not).
  const Vec3d& vortexLoadEarthWallLayer() const { return vortex_parts_[5]; }
  void setEarthFrameWall(bool on) { earth_wall_ = on; }
  bool earthFrameWall() const { return earth_wall_; }
  // W at the body nodes (indexed as Domain::body) and the port-waterline mismatch
  // W(port) - Phi_surface(port waterline), the circulation defect of the path.
  // f_out: the boundary solution it was built on (flow.solveBoundary(phi, vel)).
  std::vector<double> wallPotential(const SectionFlow& flow, const Eigen::VectorXd& phi, const Vec3d& vel,
                                    double* mismatch = nullptr, std::vector<cplx>* f_out = nullptr) const;
  double lastMismatch() const { return mismatch_; }
  // Diagnostic: the part of the next wall load that is the removal (surface band, beaches) of this step.
  // Opt-in (setRemovalDiagnostic(true); zero otherwise): it costs two more wall potentials per step.
  const Vec3d& removalLoad() const { return removal_load_; }
  void setRemovalDiagnostic(bool on) { removal_diagnostic_ = on; }

  // Population control: every `every` steps, same-sign blobs farther than `from` cores from the
  // body are merged in cells of `cell` cores (population.hpp); every <= 0 switches it off.
  void setMerging(double from, double cell, int every) { merge_from_ = from, merge_cell_ = cell, merge_every_ = every; }
  // Cells that double with the distance from the body, up to `levels` doublings (population.hpp
  // mergeCellSide: side cell * 2^L for distances from * 2^L .. from * 2^(L+1) cores); 0: fixed cells.
  void setMergeLevels(int levels) { merge_levels_ = std::max(levels, 0); }
  int mergeLevels() const { return merge_levels_; }
  // Cells of `cores` for the blobs nearer than `from` (the wall layer); 0: the wall layer not merged.
  void setMergeNearCell(double cores) { merge_near_cell_ = std::max(cores, 0.0); }
  double mergeNearCell() const { return merge_near_cell_; }
  // No merge makes a blob with |Gamma| / nu above `reynolds` (a cell's blobs go into groups within it;
  // population.hpp); infinity: unbounded (the control before 2026-12-15).
  void setMergeMaxReynolds(double reynolds);
  double mergeMaxReynolds() const { return merge_max_re_; }
  // Blobs the merging has removed since construction (or restore), and at the last merge.
  std::size_t mergedAway() const { return merged_away_; }
  std::size_t lastMergedAway() const { return last_merged_; }
  // Distance of p from the body's contour (the section at rest that step() is given).
  static double distanceToContour(const Contour& body, cplx p);
  // The same distance (to the bit) through the segments' height bins of the body last given to step().
  double distanceToBody(const Contour& body, cplx p) const;
  // The shear-free surface band, in cores below z = 0: no creation above it, blobs entering it are removed.
  void setSurfaceBand(double cores) { surface_band_ = cores; }
  // Distance of the created row from the wall, in cores (default 1; Gamma = u_s ds / erf(offset)). The
  // row's outer effect grows with it (solver/section/README.md, "The blob layer's outer effect").
  void setCreationOffset(double cores) { creation_offset_ = cores; }
  double creationOffset() const { return creation_offset_; }
  // The sheet layer's defaults (the study in solver/section/README.md, "The wall layer of sheets"):
  // thickness in random-walk lengths sqrt(2 nu dt), the corner angle, sheets per creation at the
  // largest slip.
  static constexpr double kDefaultSheetThicknessWalks = 4;
  static constexpr double kDefaultSheetCornerDeg = 60;
  static constexpr int kDefaultSheetSplit = 8;
  // The wall layer. Sheets: a layer `thickness` m thick (wall_sheets.hpp), sheets released as blobs at
  // convex corners where the wall turns by more than `corner_angle` rad, created with strengths up to
  // the largest slip met so far / `split`. Set before the first step. With sheets the creation offset
  // and passes are not used; wallLoad() stays the blobs' (a diagnostic: the sheets are not in it).
  void setWallLayer(WallLayer layer, double thickness = 0, double corner_angle = 1.0, int split = 8);
  WallLayer wallLayer() const { return layer_; }
  // A deforming section (forward speed) with sheets: each sheet goes to the nearest point of the new
  // wall, and the wall's deformation velocity is in the sheets' velocity of the vortex force (both on;
  // off: the layer as before, for the comparison in tests/solver/section/vortex/test_station_vortices_speed.cpp).
  void setDeformingWall(bool remap, bool deformation_velocity) { remap_sheets_ = remap, deformation_velocity_ = deformation_velocity; }
  const WallSheets& sheets() const { return sheets_; }
  // The sheets' points (wall point + y n on the section at rest) and circulations, for drawing.
  std::vector<cplx> sheetPositions() const;
  // The blob count plus the sheet count.
  std::size_t elements() const { return z_.size() + sheets_.size(); }
  // Creation passes per step: the first places the row, each further one adds the slip left to it.
  void setCreationPasses(int passes) { creation_passes_ = std::max(passes, 1); }
  // The rms slip at the creation panels' midpoints before the first creation pass and before the last (0 when one).
  double slipBefore() const { return slip_rms_[0]; }
  double slipBeforeLastPass() const { return slip_rms_[1]; }

  // The whole state (blobs, generator, budget, the wall potential of the last creation), for
  // checkpoints: restored into a station of the same nu, core and centre, it continues bit for bit.
  void save(CheckpointWriter& w) const;
  void restore(CheckpointReader& r);

  // Positions are body-frame positions near the body (step()): 1 within kFrameNear reaches of the
  // body, 0 beyond kFrameFar, linear in between; and where a blob at p is in the water when the
  // body is displaced by x (sway, heave, roll about ref), for drawing it beside the moved body.
  double bodyFrameWeight(cplx p) const;
  cplx earthPosition(cplx p, const Vec3d& x) const;

  // Evaluation of the blobs' field (station_field.cpp): relative L2 tolerance allowed to the fast
  // summation of solver/fast where it is cheaper than the direct sums; 0 means direct sums always.
  void setFieldTolerance(double tol) { field_tol_ = tol, touch(); }
  double fieldTolerance() const { return field_tol_; }

  const std::vector<cplx>& positions() const { return z_; }
  const std::vector<double>& circulations() const { return g_; }
  double core() const { return core_; }
  const StationVortexBudget& budget() const { return budget_; }

  // The wall vorticity at the body panel midpoints (friction and the viscous wall term): the blobs' kernels
  // with each blob's same-sign mirror image across the panel's line (the even extension).
  std::vector<double> wallVorticity(const SectionFlow& flow) const;
  // Replaces the blobs (positions, circulations; the convection velocities zeroed): a known vorticity
  // field for tests. InputError for lists of different lengths.
  void setBlobs(std::vector<cplx> z, std::vector<double> g);

  // Slip (tangential velocity relative to the body) at the body panel midpoints for the boundary
  // solution f (SectionFlow::solveBoundary).
  std::vector<double> slip(const SectionFlow& flow, const std::vector<cplx>& f, const Vec3d& vel) const;

private:
  // The blobs' convection velocity for the boundary solution f; with `modes`, also the mode
  // velocities grad X_k at the blobs (SectionFlow::modeVelocity), from the same treecode pass.
  std::vector<cplx> blobVelocity(const SectionFlow& flow, const std::vector<cplx>& f,
                                 std::array<std::vector<cplx>, 3>* modes = nullptr) const;
  // mu omega_wall along t, omega (wallVorticity) from the kernels.
  Vec3d friction(const SectionFlow& flow, const std::vector<double>& omega) const;
  // om: the wall vorticity of the blobs (wallVorticity).
  void recordVortexLoad(const SectionFlow& flow, const std::vector<cplx>& f, const std::vector<cplx>& u, const Vec3d& vel,
                        const std::array<std::vector<cplx>, 3>& mode_velocity, const std::vector<cplx>& frame,
                        std::vector<double> om);
  // Adds the kernels of blobs first.. to om (reset to zeros when first = 0 or of another size):
  // wallVorticity(flow) is addWallVorticity(flow, 0, om), and a sum over blobs 0..n-1 continued over
  // the blobs n.. is the same sum (in the same order) as over all of them.
  void addWallVorticity(const SectionFlow& flow, std::size_t first, std::vector<double>& om) const;
  void reflect(const SectionFlow& flow, const Contour* body, cplx from, cplx& to) const;
  // Sheets: their move and release into blobs (step 3 of wall_sheets.hpp), their vortex force.
  void moveSheets(const SectionFlow& flow, const Vec3d& vel, const std::vector<double>& u, const std::vector<double>& v, double dt);
  void remapSheets(const WallChain& from, const WallChain& to);  // each sheet to the nearest point of the new wall
  bool remap_sheets_ = true, deformation_velocity_ = true;
  Vec3d sheetForce(const SectionFlow& flow, const std::vector<double>& u, const std::vector<double>& v) const;
  void setBodyBox(const Contour* body);  // body_box_ for reflect's quick rejection

  double nu_, core_, rho_;
  RandomWalk walk_;
  std::vector<cplx> z_, u_;  // positions, last convection velocity (u + i v)

  std::vector<double> g_;
  cplx c_ = 0;
  bool has_centre_ = false;
  StationVortexBudget budget_;
  std::vector<double> w_after_;  // W just after the last creation
  Vec3d wall_load_ = Vec3d::Zero(), removal_load_ = Vec3d::Zero();
  bool has_wall_load_ = false;
  Vec3d vortex_load_ = Vec3d::Zero();
  Vec3d vortex_parts_[6] = {Vec3d::Zero(), Vec3d::Zero(), Vec3d::Zero(), Vec3d::Zero(), Vec3d::Zero(), Vec3d::Zero()};
  bool earth_wall_ = false, removal_diagnostic_ = false;
  bool has_vortex_load_ = false;
  double mismatch_ = 0;
  double merge_from_ = 6, merge_cell_ = 1, surface_band_ = 3;
  int merge_every_ = 5, merge_levels_ = kDefaultMergeLevels;
  double merge_near_cell_ = kDefaultMergeNearCell, merge_max_re_ = kDefaultMergeMaxReynolds;
  std::size_t merged_away_ = 0, last_merged_ = 0;
  int creation_passes_ = 1;
  double slip_rms_[2] = {0, 0};
  long steps_ = 0;
  cplx ref_ = 0;
  double reach_ = 0;  // largest distance of a wall node from ref (set by step())
  double field_tol_ = 0;
  double creation_offset_ = 1;
  WallLayer layer_ = WallLayer::Blobs;
  WallSheets sheets_;
  WallChain chain_;  // the body chain of the last step (sheets)
  double corner_angle_ = 1.0;
  int sheet_split_ = 8;
  double sheet_cap_ = 0;  // the largest sheet strength, m/s (running)
  // Sheets: the sheets' wall defect per panel after creation (the slip term), their wall vorticity
  // (the viscous term) and their vortex force, for recordVortexLoad.
  std::vector<double> sheet_defect_, sheet_omega_;
  Vec3d sheet_force_ = Vec3d::Zero();
  cplx box_lo_ = 0, box_hi_ = 0;  // the bounding box of the body given to step()
  // The body's segments by height (segment i joins points i - 1 and i): bin b lists, in increasing i,
  // every segment whose y-range (widened by bin_pad_) meets the bin's. A move crosses, and a
  // horizontal ray from a point meets, only segments whose y-range meets its own.
  std::vector<std::vector<std::uint32_t>> segment_bins_;
  double bin_y0_ = 0, bin_h_ = 1, bin_pad_ = 0;
  std::size_t bin_points_ = 0;
  // The candidate segments of the heights y0..y1, in increasing index (the order of the full loops).
  void segmentsAt(double y0, double y1, std::vector<std::uint32_t>& out) const;
  // The field's last values at the same points while the blobs have not changed (station_field.cpp): a
  // step asks for the potential at the nodes and the velocity at the panel midpoints up to four times on
  // one blob set. The kept values are the sums' own, so the bits are those without them. touch() after
  // any change of the blobs, the centre or the tolerance.
  struct FieldMemo {
    std::uint64_t version = 0;
    std::vector<cplx> z, out;
  };
  mutable FieldMemo potential_memo_, velocity_memo_[2];
  mutable std::size_t velocity_memo_next_ = 0;
  std::uint64_t version_ = 1;
  void touch() { ++version_; }
};

}  // namespace ssfsrvm::section::vortex
