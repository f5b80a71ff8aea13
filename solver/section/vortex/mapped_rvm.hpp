#pragma once
// Random vortex method around a body in an unbounded fluid whose exterior is the conformal image
// of a circle's exterior (|zeta| >= R): the circular cylinder (z = zeta) and the flat plate
// (Joukowski, z = zeta + R^2 / zeta, a plate on the real axis from -2R to 2R, chord 4R).
// The irrotational part comes from the circle theorem in the zeta plane (Milne-Thomson): every
// blob has an image of opposite circulation at R^2 / conj(zeta); no vortex at the centre, so the
// body's bound circulation is minus the blobs' total (Kelvin). This is the case of the impulsive
// cylinder and of a plate (a bilge keel alone) in oscillation: no free surface.
//
// One step (method.md section 5), in the body's frame (the body is at rest there, the fluid at
// infinity moves with -V(t), V the body's velocity in the earth frame; the body does not rotate):
//   1. creation: N new blobs, one per panel (equal in theta on |zeta| = R), born one zeta-panel
//      (R dtheta, = the core for the circle) off the wall (a blob AT the wall would be cancelled by
//      its own image and create nothing effective), Gamma_k = u_s ds / erf(h / delta) (see the
//      code: the smeared sheet's wall velocity), twice (the second on the slip left), so that the
//      slip at the panel midpoints vanishes. u_s ds = Re(w_zeta t_zeta) R dtheta is finite in zeta at a
//      plate tip, where the edge sheds. The sum is corrected uniformly so that the total of all
//      blobs is zero to round-off (Kelvin; the correction is reported in the budget);
//   2. convection of every blob, Heun (second order), with the velocity of the others, the images,
//      the free stream and, for the mapped plate, the Routh self-term -Gamma z'' / (4 pi i z'^2);
//   3. diffusion: Gaussian steps of variance 2 nu dt in each physical coordinate;
//   4. a blob that lands inside the body is reflected: in the zeta plane the inversion
//      zeta -> R^2 / conj(zeta), which is the mirror image about the plate for the Joukowski map
//      and r -> R^2 / r (= 2R - r to second order) for the circle;
//   5. population control: same-sign blobs in one cell (side = merge_cell x core) farther than
//      merge_from R from the circle are merged at their circulation-weighted centroid (keeps the
//      total circulation and the impulse exactly); blobs beyond remove_beyond R are removed (their
//      circulation is recorded and the next creation restores Kelvin).
// Blobs carry the Gaussian core of solver/fast (delta: vorticity exp(-r^2/delta^2)/(pi delta^2)); in
// the zeta plane a blob's core is delta / |z'|, at most R / 2.
// Force on the body (earth frame, fluid at rest at infinity): minus the rate of the fluid's impulse,
// read off the dipole moment of the flow at infinity (z ~ zeta there): F = -rho dI/dt - m_a dV/dt,
// I = sum Gamma (Im d, -Re d), d = zeta_j - R^2 / conj(zeta_j) (each blob with its image; Lamb
// art. 152, Sarpkaya 1975 for the plate), m_a the potential added mass (the free-stream dipole).
// It contains pressure and skin friction together. impulse() returns (I_x, I_y) as a complex number.
//
// A second, independent load: the vortex force with the mode potentials (Howe 1995, Chang 1992), the
// form that also holds with a free surface (station_vortices.hpp). X_k is the potential of the body
// moving with unit velocity e_k in fluid at rest (dX_k/dn = n_k on the body, X_k -> 0 far away).
// Projecting the momentum equation (body frame, u_r = u - V the relative velocity, u' = u_r + V the
// earth-frame disturbance, -oint p n_k ds = int grad p . grad X_k dA by Green, n out of the body):
//   -rho int du'/dt . grad X_k = -m_kj dV_j/dt           (u' . n = V . n on the resting wall),
//   -rho int grad(|u_r|^2/2) . grad X_k = 0               (u_r = 0 on a no-slip wall, constant far away),
//   -rho int (omega x u_r) . grad X_k dA                  (the vortex force: sum over the blobs),
//   -mu oint (omega x n) . (grad X_k - e_k) ds            (the viscous term with the skin friction).
// vortexForce() is the last two at the state right after the creation of a step (slip ~ 0: the
// |u_r|^2 term vanishes only there), with the blobs' convection velocities of that state:
// F = vortexForce() - m_a dV/dt. In 2-D, (omega x u) . grad X = Re(i omega conj(w) w_X) with w,
// w_X the complex velocities (u - i v); X_k in the circle plane:
// f_X = w_inf zeta + conj(w_inf) R^2 / zeta - w_inf z(zeta), w_inf = -conj(e_k).
//
// Opt-in wall layer of vortex sheets (wall_sheets = true; circle only): Chorin's layer of
// wall_sheets.hpp on the closed chain of the circle's N panels instead of the created blob row.
// Step 1 then creates sheets at the wall (y = 0) for each panel's slip left by the outer flow and the
// sheets already there (with a uniform correction so that blobs + sheets total zero: Kelvin), the
// largest sheet strength the largest slip met so far / sheet_split; the sheets move with their
// Prandtl velocities (the outer flow does not see them) and walk N(0, 2 nu dt) normal to the wall
// after the blobs' walk, and leave as blobs (Gamma = xi l, at (R + y) e^{i theta}) above delta_L =
// sheet_thickness (0: 4 sqrt(2 nu dt), the station's rule). Loads: a sheet at angle theta and height
// y counts in the impulse as a blob there (with its image: d = (R + y - R^2 / (R + y)) e^{i theta},
// about 2 y Gamma: created at the wall it adds none, so there is no creation jump), in the vortex force
// with its Prandtl velocity u t + v n, and in the viscous term by its wall vorticity (diffused one more
// step with its mirror image, WallSheets::wallVorticity). budget().blobs_total counts the sheets.
// With sheets the vortex force is the load: the impulse rate exceeds it by rho sum Gamma e_z x u (the
// Lamb sum, vortexLamb()), which vanishes only if every element moves with the velocity the others
// induce; the sheets move with their Prandtl velocities, which the outer flow's vorticity does not
// feel, and their own Lamb sum is about the outer slip's oint U^2 / 2 n ds (measured: 0.26-0.28 of
// the Cd at 64 panels; solver/section/README.md, "Sheet wall layer in open water").
#include <Eigen/Dense>
#include <complex>
#include <cstdint>
#include <vector>

#include "solver/section/vortex/random_walk.hpp"
#include "solver/section/vortex/wall_sheets.hpp"

namespace ssfsrvm::section::vortex {

using cplx = std::complex<double>;

enum class MappedShape { Circle, Plate };

struct MappedRvmSpec {
  MappedShape shape = MappedShape::Circle;
  double radius = 1.0;     // m, R of the circle plane (Circle: the cylinder; Plate: chord 4R)
  int panels = 256;        // creation panels, even (plate tips at panel ends)
  double nu = 1e-6;        // m^2/s
  double dt = 0;           // s, required
  double core = 0;         // m, 0: the panel length 2 pi R / N (circle) or 2 pi R / N as well (plate)
  bool diffuse = true;     // false: inviscid convection of the created blobs (tests)
  std::uint64_t seed = 1;
  double merge_from = 1.0;      // merge only beyond |zeta| > R (1 + merge_from)
  double merge_cell = 1.0;      // merge cell side in cores
  int merge_every = 5;          // steps
  double remove_beyond = 60.0;  // |z| > remove_beyond R
  bool wall_sheets = false;     // the wall layer: false the blob row, true vortex sheets (circle only; above)
  double sheet_thickness = 0;   // m, delta_L; 0: 4 sqrt(2 nu dt)
  int sheet_split = 8;          // sheets per panel at the largest slip met so far (as the station's)
};

// Circulation bookkeeping (m^2/s), signed sums: blobs_total = created - removed (the created
// include the Kelvin corrections); residual() is round-off. After a step, blobs_total equals
// -removed_last (zero when nothing was removed in that step).
struct CirculationBudget {
  double created = 0;     // sum of the created circulations (corrections included)
  double correction = 0;  // sum of the Kelvin corrections (|.| summed)
  double removed = 0;     // sum of the removed circulations
  double removed_last = 0;  // removed by the last population control (Kelvin is restored at the next creation)
  double blobs_total = 0; // sum over the present blobs
  double created_abs = 0; // sum of |Gamma| created
  double residual() const { return blobs_total - (created - removed); }
};

class MappedRvm {
public:
  explicit MappedRvm(const MappedRvmSpec& spec);
  // One step from t to t + dt, the body's earth-frame velocity going from v0 to v1 (linear in between).
  void step(cplx v0, cplx v1);
  double time() const { return t_; }
  cplx impulse() const;
  std::size_t size() const { return zeta_.size(); }  // blobs (sheets: sheetCount())
  std::size_t sheetCount() const { return sheets_.size(); }
  double sheetCirculation() const { return sheets_.circulation(); }
  double sheetThickness() const { return sheets_.thickness(); }
  std::vector<cplx> sheetPositions() const;  // physical, body frame: (R + y) e^{i theta}
  std::vector<cplx> positions() const;            // physical, body frame
  const std::vector<double>& circulations() const { return gamma_; }
  const CirculationBudget& budget() const { return budget_; }
  // The vortex force (x + i y, N/m per unit density rho = 1, without -m_a dV/dt) at the state after
  // the last step's creation, at time time() - dt; and its viscous wall part alone.
  cplx vortexForce() const { return vortex_force_; }
  cplx vortexForceViscous() const { return vortex_force_viscous_; }
  // Diagnostics: sum Gamma_j (e_z x u_j) at the same state (zero in the continuum with no-slip, as
  // int omega x u dA = oint (u u.n - |u|^2/2 n) ds; the impulse rate differs from the vortex force
  // by rho times it); the impulse the last creation added (the new blobs one panel off the wall
  // with their images: zero for vorticity created at the wall itself).
  cplx vortexLamb() const { return vortex_lamb_; }
  cplx creationImpulse() const { return creation_impulse_; }
  double core() const { return core_; }
  double bodyArea() const;
  // Potential added mass per unit length (kg/m): normal = true for motion normal to the plate.
  double addedMass(double rho, bool normal) const;
  const MappedRvmSpec& spec() const { return s_; }

  // Physical complex velocity w = u - i v at physical points outside the body (body frame), for
  // the free stream w_inf = -conj(V).
  std::vector<cplx> velocityAt(const std::vector<cplx>& z, cplx w_inf) const;

private:
  cplx map(cplx zeta) const;
  cplx dmap(cplx zeta) const;
  cplx d2map(cplx zeta) const;
  cplx inverse(cplx z, cplx near) const;
  cplx outside(cplx z) const;  // the root with |zeta| >= R  // the root nearest `near`, reflected into |zeta| >= R
  // w at the blobs (physical) and the zeta-plane w at `wall` points.
  void velocities(cplx w_inf, const std::vector<cplx>& zeta, std::vector<cplx>& w_blobs,
                  const std::vector<cplx>& wall, std::vector<cplx>& w_wall, bool at_blobs = true) const;
  void createBlobRow(cplx v0);
  void createSheets(cplx v0);
  void merge();
  // The vortex force of the present blobs with velocities w (physical, body frame).
  void recordVortexForce(const std::vector<cplx>& w, cplx w_inf);
  double zetaCore(cplx zeta) const;
  cplx sheetZeta(std::size_t j) const;  // the circle-plane position of sheet j
  cplx onCircle(double arc, double height) const;

  std::vector<cplx> mid_, birth_;                     // wall collocation points, creation points (zeta)
  MappedRvmSpec s_;
  double core_ = 0, R_ = 1;
  std::vector<cplx> zeta_;
  std::vector<double> gamma_;
  CirculationBudget budget_;
  RandomWalk walk_;
  double t_ = 0;
  long steps_ = 0;
  cplx vortex_force_ = 0, vortex_force_viscous_ = 0, vortex_lamb_ = 0, creation_impulse_ = 0;
  WallChain chain_;                                // the circle's panels (sheets only)
  WallSheets sheets_;
  double sheet_cap_ = 0;                           // largest sheet strength
  std::vector<double> sheet_u_, sheet_v_, sheet_omega_;  // after the last creation
};

}  // namespace ssfsrvm::section::vortex
