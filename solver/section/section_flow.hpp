#pragma once
// Time-domain flow of one station plane: free surface, beaches, pressure patch, a body in prescribed
// or free motion, loads by the decomposition of seed 000 eq. (3).
//
// Linear model (implemented): the boundary value problem is solved on the mean geometry (calm
// surface z = 0, body at rest), so the Cauchy matrix is factorised once for the whole run and
// A_jk is constant; the hydrodynamic pressure -rho phi_t (and, with FlowSpec::body_quadratic,
// -rho |u|^2 / 2) is integrated over the mean wetted body, while the hydrostatic pressure -rho g z is integrated over the body in its displaced position
// (hydrostaticLoads), which is where the restoring comes from. Time stepping: classical RK4 on the
// surface (eta, phi) and, for a free body, its displacement and velocity.
#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "solver/section/body_motion.hpp"
#include "solver/section/external_field.hpp"
#include "solver/section/free_surface.hpp"
#include "solver/section/loads.hpp"

namespace ssfsrvm::section {

struct FlowSpec {
  DomainSpec domain;
  double rho = 1000.0, g = 9.81;
  Beach beach;
  std::optional<PressurePatch> patch;
  SurfaceModel model = SurfaceModel::Linear;
  int smooth_every = 0;  // steps between 5-point smoothings of the surface (0: never)
  cplx ref = 0;          // reference point of the body motion and of the moments (mean position)
  // The body pressure's quadratic term -rho |u|^2 / 2 (on the mean body, u from the boundary solution)
  // in evaluate().rest: the squat of a ship at speed (solver/section/README.md, "Squat"). Off: the
  // linear Bernoulli pressure -rho phi_t alone. The flow station turns it on when inviscid.
  bool body_quadratic = false;
  // Form the solver's known-value map at construction (CauchySolver::formKnownMap: a solve is one
  // product, ~2x faster; forming it costs ~250 solves). For a flow that keeps its section (a station
  // at zero speed); at construction, so that a flow rebuilt at a restore gives the same bits.
  bool known_map = false;
  // Forward speed with a fixed block (domain.fs_fixed_from): a changed section's solves preconditioned
  // by the factorisation of an earlier section of the same plane (CauchySolver's reference path, its
  // rule there), given to the constructor by the owner (SectionFlow::reference()). Off: every
  // section factorised (the block path).
  bool reference_solve = false;
  int reference_iterations = CauchySolver::kRefactorIterations;  // the probe's limit before a refactorisation
};

// The factorised solver of a section and that section, kept from one flow to the next of a plane.
struct FlowReference {
  Contour body;
  std::shared_ptr<const CauchySolver> solver;
};

class SectionFlow {
public:
  // body: the section at rest (nullptr: an empty tank). Throws InputError for a bad section or depth.
  SectionFlow(const Contour* body, const FlowSpec& spec, std::shared_ptr<const ExternalField> field = nullptr);
  // With FlowSpec::reference_solve: the previous flow's reference() (nullptr: none), used if it fits.
  SectionFlow(const Contour* body, const FlowSpec& spec, std::shared_ptr<const ExternalField> field,
              std::shared_ptr<const FlowReference> reference);
  // What the plane's next flow is to be given: this flow's reference, or this flow itself when it was
  // factorised (nullptr: reference_solve off, no body or no fixed block).
  std::shared_ptr<const FlowReference> reference() const { return reference_; }
  // For a checkpoint: the section of the reference when it is not this flow's own (nullptr: own or
  // none). A restore rebuilds it with restoreReference and passes it to the constructor: the same bits.
  const Contour* referenceSection() const {
    return reference_ && reference_->solver != solver_ ? &reference_->body : nullptr;
  }
  static std::shared_ptr<const FlowReference> restoreReference(const Contour& section, const FlowSpec& spec);

  const FlowSpec& spec() const { return spec_; }
  const Domain& domain() const { return solver_->domain(); }
  const CauchySolver& solver() const { return *solver_; }
  bool hasBody() const { return body_.has_value(); }
  // A_jk of the mean position about ref (the mode problems of loads.hpp).
  const Mat3d& addedMass() const { return a_; }
  // The mode potentials X_k (k = 0 sway, 1 heave, 2 roll about ref; seed 000 eq. (3)): dX_k/dn = n_k
  // on the body (n out of the body), X_k = 0 on the calm surface, no flux through walls and bottom;
  // f_k = X_k + i Psi_k at every domain node (empty without a body). The vortex-force load of the
  // viscous stations (station_vortices.hpp) projects the momentum equation on grad X_k.
  const std::vector<cplx>& modePotential(int k) const { return mode_[k]; }
  // dX_k/dz = (grad X_k)_y - i (grad X_k)_z at points inside the fluid, [k][point]; tol as in
  // CauchySolver::velocityAt (0: direct element sums, > 0: the treecode with that tolerance).
  std::array<std::vector<cplx>, 3> modeVelocity(const std::vector<cplx>& z, double tol = 0) const;
  // The surface part of the hydrodynamic rest force (no body acceleration, no external field):
  // rho oint chi N ds with chi harmonic, chi = dPhi/dt of the linear dynamic condition on the surface
  // (-g eta - beach - patch / rho), no flux through walls and bottom, and through the body only the
  // deforming contour's normal acceleration (setBodyStreamFunctionRate). By Green's reciprocity with
  // X_k it is -oint p_surface dX_k/dn over the calm surface - rho oint_body X_k dV_n/dt: the pressure
  // terms of the vortex-force load. Without an external field and the quadratic term it equals
  // evaluate().rest.
  Vec3d surfaceRest(double t, const Eigen::VectorXd& eta, const Eigen::VectorXd& phi) const;

  // Free-surface nodes (intersections and wall corners included), the order of the state vectors.
  const std::vector<int>& surfaceNodes() const { return surf_; }
  std::size_t surfaceSize() const { return surf_.size(); }
  // Index into the state vectors of the surface node closest to y (on the chain that holds y).
  std::size_t surfaceIndexNear(double y) const;
  double surfaceY(std::size_t i) const { return domain().z[surf_[i]].real(); }

  struct Evaluation {
    Eigen::VectorXd deta, dphi;  // surface rates
    Vec3d rest = Vec3d::Zero();  // A_4 hydrodynamic part: rho oint phi_t0 N ds (no body acceleration)
                                 // + quadratic when FlowSpec::body_quadratic
    Vec3d quadratic = Vec3d::Zero();  // rho oint |u|^2 / 2 N ds (zero unless FlowSpec::body_quadratic)
  };
  // Rates of the surface and the hydrodynamic rest force at time t for the surface state and the
  // body velocity (of ref: sway, heave, roll rate).
  Evaluation evaluate(double t, const Eigen::VectorXd& eta, const Eigen::VectorXd& phi, const Vec3d& body_velocity) const;

  // The complex potential f_p = phi_p + i psi_p at every domain node for the surface state and the
  // body velocity (the external field subtracted from the boundary data as in evaluate()).
  std::vector<cplx> solveBoundary(const Eigen::VectorXd& phi, const Vec3d& body_velocity) const;

  // Hydrostatic loads about the displaced reference point, the body displaced by x.
  Vec3d hydrostatic(const Eigen::Vector3d& x) const;

  void smooth(Eigen::VectorXd& eta, Eigen::VectorXd& phi) const;

  // An extra stream function on the body nodes (indexed by domain node, empty: none), added to the
  // rigid one in the body condition: the normal velocity of a contour that deforms (forward speed).
  void setBodyStreamFunction(std::vector<double> psi) { body_psi_ = std::move(psi), memo_.clear(); }
  const std::vector<double>& bodyStreamFunction() const { return body_psi_; }
  // Its rate d psi / dt on the body nodes (empty: none): the deforming contour's normal acceleration,
  // the body condition of phi_t (d phi_t / dn = d V_n / dt), so that evaluate()'s rest has the
  // pressure of a section whose growth rate changes (a hull passing at speed: U^2 S'').
  void setBodyStreamFunctionRate(std::vector<double> psi_t) { body_psi_rate_ = std::move(psi_t), memo_.clear(); }
  const std::vector<double>& bodyStreamFunctionRate() const { return body_psi_rate_; }
  // The external field the flow was built with (nullptr: none).
  const ExternalField* field() const { return field_.get(); }

private:
  Evaluation evaluateFresh(double t, const Eigen::VectorXd& eta, const Eigen::VectorXd& phi, const Vec3d& body_velocity) const;
  void boundaryData(const Eigen::VectorXd& phi, const Vec3d& body_velocity, std::vector<double>& phi_known,
                    std::vector<double>& psi_known) const;
  std::vector<double> body_psi_, body_psi_rate_;
  FlowSpec spec_;
  std::optional<Contour> body_;
  std::shared_ptr<const ExternalField> field_;
  std::shared_ptr<CauchySolver> solver_;
  std::shared_ptr<const FlowReference> reference_;
  Mat3d a_ = Mat3d::Zero();
  std::array<std::vector<cplx>, 3> mode_;
  std::vector<int> surf_;
  std::vector<int> slot_;  // node -> surface index or -1
  std::vector<std::vector<std::size_t>> chains_;  // surface indices of each chain, increasing y
  std::vector<double> nu_;  // beach damping per surface index
  // The last evaluate()'s arguments and result, kept without an external field (evaluate is then a
  // function of them, the body stream functions and the flow): a station's loads() and the first
  // stage of its advance()'s RK4 step evaluate the same state, one of a step's five evaluations
  // (two solves). The same result to the bit; a copy of the flow starts without it.
  struct EvaluationMemo {
    std::mutex mutex;
    bool valid = false;
    double t = 0;
    Eigen::VectorXd eta, phi;
    Vec3d vel = Vec3d::Zero();
    Evaluation ev;
    EvaluationMemo() = default;
    EvaluationMemo(const EvaluationMemo&) {}
    EvaluationMemo& operator=(const EvaluationMemo&) {
      clear();
      return *this;
    }
    void clear() {
      const std::lock_guard<std::mutex> lock(mutex);
      valid = false;
    }
  };
  mutable EvaluationMemo memo_;
};

// Records of a run: time, body kinematics, hydrodynamic load (-rho phi_t over the mean body:
// radiation and the rest), hydrostatic load and wave elevations at the probes.
struct Record {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> x, v, hydrodynamic, hydrostatic;
  std::vector<std::vector<double>> probe;  // [probe][sample]
  std::vector<double> probe_y;             // m, the surface nodes used as probes
};

// One classical RK4 step of the surface state (eta, phi) from t to t + dt, the body velocity given
// as a function of the step fraction s in [0, 1] (stations follow the step's Hermite path).
void stepSurfaceRk4(const SectionFlow& flow, double t, double dt, Eigen::VectorXd& eta, Eigen::VectorXd& phi,
                    const std::function<Vec3d(double s)>& body_velocity);

// Prescribed body motion from t = 0 (calm water) to t_end with step dt.
Record runPrescribed(const SectionFlow& flow, const MotionHistory& motion, double t_end, double dt,
                     const std::vector<double>& probes);

// Free motion of a floating body released from `initial` (displacement and velocity) in calm water.
// Explicit: at each stage (M + A) acc = A_4 + weight + rig loads, A_4 = hydrodynamic rest + hydrostatic.
Record runFree(const SectionFlow& flow, const FreeBody& body, const Kinematics& initial, double t_end, double dt,
               const std::vector<double>& probes);

}  // namespace ssfsrvm::section
