#pragma once
// The complex boundary integral: Cauchy's formula for the complex potential f = phi + i psi on the
// closed boundary of the fluid (domain.hpp),
//   i alpha(z0) f(z0) = PV oint f(z) / (z - z0) dz,
// alpha the interior angle at z0. f is interpolated linearly between nodes (linear elements) and
// the element integrals are done in closed form, so any f = a + b z is reproduced exactly. The
// diagonal term i alpha - (singular parts) follows from that rigid-mode identity (f = 1), which
// spares computing angles at corners. Collocation at the nodes; at a node where phi is unknown the
// imaginary part of the equation is kept, where psi is unknown the real part (Vinje & Brevig 1981).
// The walls and bottom carry psi = C, one more unknown (the flux split between the two free
// surfaces); its equation is Cauchy's theorem oint f dz = 0 (imaginary part), a global condition.
//
// The matrix depends on the geometry only: it is factorised once (Eigen LU) and reused for every
// right-hand side — the flow, the acceleration potential and the three mode problems of one step.
// A solver that keeps being used (a station at zero speed: ~20 solves a step for thousands of steps)
// may form the unknowns' map from the known values, -A^-1 B (formKnownMap): a solve is then one
// matrix-vector product instead of a product and two triangular solves, the same solution to
// round-off but not to the bit, so the owner decides (a checkpointed run must form it at the same
// point of the run, e.g. right after construction).
#include <Eigen/Dense>
#include <atomic>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "solver/common/error.hpp"
#include "solver/fast/treecode.hpp"
#include "solver/section/domain.hpp"

namespace ssfsrvm::section {

class CauchySolver {
public:
  explicit CauchySolver(const Domain& domain);

  // Forward speed (DomainSpec::fs_fixed_from): the section changes every step but walls, bottom and
  // far surface (Domain::fixed) keep their nodes. Their equations against their unknowns, A_FF, are
  // then the same matrix for every section; a FixedBlock holds it factorised, with what else of those
  // rows depends on the fixed nodes alone. A solver given a block that matches its domain's fixed
  // nodes assembles only the rows of the moving band B (body and near surface) and the fixed rows'
  // coefficients of B, and eliminates F:
  //   [A_FF A_FB; A_BF A_BB] [x_F; x_B] = [r_F; r_B],  X = A_FF^-1 A_FB,  S = A_BB - A_BF X,
  //   x_B = S^-1 (r_B - A_BF A_FF^-1 r_F),  x_F = A_FF^-1 r_F - X x_B,
  // the same solution as the dense LU to round-off (the fixed rows' diagonal is taken from the fixed
  // geometry alone, through the rigid mode with the band's elements summed to log(u_L / u_R): equal
  // in exact arithmetic). A block is a function of the fixed nodes only, so a run gives the same bits
  // whichever section or thread built it. fixedBlock: nullptr when the domain has no fixed nodes.
  struct FixedBlock;
  static std::shared_ptr<const FixedBlock> fixedBlock(const Domain& domain);
  static bool fits(const FixedBlock& block, const Domain& domain);  // its fixed nodes are the domain's, to the bit
  // Uses the block when it matches the domain's fixed nodes (bit for bit), else the dense path.
  CauchySolver(const Domain& domain, std::shared_ptr<const FixedBlock> block);
  bool usesFixedBlock() const { return block_ != nullptr; }

  // A changed section preconditioned by a reference (forward speed, FlowSpec::reference_solve): the
  // factorised block-path solver of an earlier section of the same plane. Consecutive sections differ
  // little, so S_ref^-1 is a near-exact preconditioner for this section's S, which is applied, never
  // formed (A_BB v - A_BF A_FF^-1 A_FB v: O(n^2) a product against 2 n_F^2 n_B + 2 n_B^2 n_F + 2/3 n_B^3
  // to form and factorise it). Each solve is GMRES on S x_B = g to a true relative residual of
  // kReferenceTol, then x_F = A_FF^-1 (r_F - A_FB x_B). The rule, a function of the two geometries only
  // (so that a rebuilt reference gives the same bits): the reference is used when it is a factorised
  // block-path solver of the same block and band layout (unknowns, node kinds), and a fixed probe
  // right-hand side converges within kRefactorIterations with a first residual reduction below 1/2;
  // otherwise this section is factorised as CauchySolver(domain, block) is (the same bits), and
  // becomes the reference for the sections after it. rcond on the reference path: the reference's
  // estimate through ||A^-1|| <= ||A_ref^-1|| / (1 - rho), rho the probe's first residual reduction.
  // A solve that does not reach the tolerance goes through this section's own factorisation (made
  // when first needed; each solve's result a function of its data alone).
  CauchySolver(const Domain& domain, std::shared_ptr<const FixedBlock> block, std::shared_ptr<const CauchySolver> reference,
               int refactor_iterations = kRefactorIterations);
  bool usesReference() const { return ref_ != nullptr; }
  // A factorised block-path solver about to serve as a reference: forms S^-1 (2 n_B^3 once), so
  // that each preconditioning is one product instead of two triangular solves; kept in single
  // precision (half the bytes each iteration reads; its rounding, ~1e-7, is far below the sections'
  // difference it preconditions, and every solve's residual is the double one). The solvers
  // preconditioned by it then take other bits than by the LU: a run (and its restore) must prepare
  // every reference alike (SectionFlow does).
  void prepareAsReference();
  static constexpr double kReferenceTol = 1e-13;
  static constexpr int kRefactorIterations = 8;
  // Iterations of the probe (0 when no reference was tried or it did not fit).
  int probeIterations() const { return probe_iterations_; }
  // Statistics of this solver: solve() calls, preconditioned iterations over them, and the solves
  // that fell back to the own factorisation.
  long solveCount() const { return solves_; }
  long iterationCount() const { return iterations_; }
  long fallbackCount() const { return fallbacks_; }
  // The unknowns eliminated through the block (0 on the dense path).
  int fixedUnknowns() const;

  // Boundary data: phi where it is known (free surface, intersections, wall corners) and psi where it
  // is known (body, intersections); on walls and wall corners psi = C + psi_known (the known part
  // is the external field's, zero without one). Other entries are ignored. Returns f at every node.
  std::vector<cplx> solve(const std::vector<double>& phi_known, const std::vector<double>& psi_known) const;
  // Several problems: out[s] for (*phi_known[s], *psi_known[s]). On the dense and block paths one
  // solve after the other (each to the bit what solve gives); on the reference path iterated side by
  // side (the matrices read once for all of them; not the single solve's bits).
  std::vector<std::vector<cplx>> solve(const std::vector<const std::vector<double>*>& phi_known,
                                       const std::vector<const std::vector<double>*>& psi_known) const;

  // f and w = df/dz = u - i v at points inside the fluid, from the boundary values of a solution.
  cplx potentialAt(const std::vector<cplx>& f, cplx z0) const;
  cplx velocityAt(const std::vector<cplx>& f, cplx z0) const;
  // w at many points: tol = 0 the element sums above point by point; tol > 0 a treecode over the
  // elements (fast/treecode.hpp) with that relative tolerance, w = (1 / 2 pi i) sum_e k_e
  // log((z_b - z0) / (z_a - z0)), k_e = df/dz on the element (the integral by parts; the end terms
  // cancel round the closed boundary), near elements exactly, far cells by their moments.
  std::vector<cplx> velocityAt(const std::vector<cplx>& f, const std::vector<cplx>& z0, double tol) const;
  // The same for several solutions at the same points (e.g. the three mode potentials): the tree
  // over the points, the traversals and the near elements' logs and args (most of the cost) are
  // shared; out[s] is what velocityAt(*fs[s], z0, tol) gives, to the last bit.
  std::vector<std::vector<cplx>> velocityAt(const std::vector<const std::vector<cplx>*>& fs, const std::vector<cplx>& z0,
                                            double tol) const;

  const Domain& domain() const { return d_; }
  int unknowns() const { return m_; }
  // Reciprocal condition number (L1 estimate) of the factorised matrix. The constructor throws
  // NumericalFault (common/error.hpp) when it is below kMinRcond: the solution would be round-off.
  double reciprocalCondition() const { return rcond_; }
  static constexpr double kMinRcond = 1e-12;
  // Forms -A^-1 B; every later solve uses it. Measured at 327 unknowns (bench_cauchy_velocity,
  // 2026-12-14): a solve 0.056 ms through the LU, 0.026 ms through the map; forming it 7.1 ms (~130
  // LU solves), which the faster solves repay after ~240 solves (~12 steps of a viscous station).
  void formKnownMap();
  bool hasKnownMap() const { return map_.size() > 0; }

private:
  void index();                 // col_phi_, col_psi_, col_c_, eq_node_, eq_part_, m_
  void finish();                // known_, elements_, rcond_ and its check
  void assembleDense();
  bool assembleWithBlock(std::shared_ptr<const FixedBlock> block);  // false: the block does not match
  std::vector<cplx> nodeValues(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<double>& phi_known,
                               const std::vector<double>& psi_known) const;
  void factoriseBand();         // X, LU of S (releases A_FB, A_BB)
  void buildElements();         // elements_
  NumericalFault illConditioned() const;
  bool referenceFits(const CauchySolver& reference) const;
  // S v; fv: A_FF^-1 A_FB v, its intermediate (x_F of a solve needs it for the final x_B).
  Eigen::MatrixXd schurProduct(const Eigen::MatrixXd& v, Eigen::MatrixXd* fv = nullptr) const;
  Eigen::MatrixXd precondition(const Eigen::MatrixXd& v) const;
  // GMRES on S x = g preconditioned by the reference; false when it does not reach the tolerance.
  // first: the first iteration's residual reduction.
  // limit > 0: give up (false) once that many iterations have not reached the tolerance (the probe).
  // fx: A_FF^-1 A_FB x of the solution returned (from its residual's product).
  bool schurIterate(const Eigen::MatrixXd& g, Eigen::MatrixXd& x, long& iterations, double* first, long limit = 0,
                    Eigen::MatrixXd* fx = nullptr) const;
  const CauchySolver& ownFactorisation() const;
  Eigen::MatrixXd applyInverse(const Eigen::MatrixXd& r) const;      // A^-1 r, either path
  Eigen::MatrixXd applyInverseTransposed(const Eigen::MatrixXd& r) const;

  Domain d_;
  int m_ = 0;
  std::vector<int> eq_node_, eq_part_;  // node (-1: the global condition) and part (0 real, 1 imaginary) of each equation
  std::vector<int> col_phi_, col_psi_;  // unknown index of phi / psi at each node, -1 if known
  int col_c_ = -1;                      // the wall constant, -1 without walls
  Eigen::MatrixXd b_known_;             // their nonzero columns side by side: one product per solve
  std::vector<std::pair<int, bool>> known_;  // node and psi (true) or phi of each column of b_known_
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double rcond_ = 0;
  fast::SourceTree elements_;  // the boundary's elements (midpoint, half length) for velocityAt
  Eigen::MatrixXd map_;  // -A^-1 b_known_ once formKnownMap has run (b_known_ is then released)
  // The block path: F unknowns in the block's order, B unknowns, A_BF, X = A_FF^-1 A_FB, LU of S.
  std::shared_ptr<const FixedBlock> block_;
  // The band's matrices row-major: each assembled row is written in place (no copies, no strided
  // stores) and a product reads them row by row.
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<int> f_idx_, b_idx_;
  RowMatrix a_bf_;  // A_BF once the band is factorised (a_b_ released)
  Eigen::MatrixXd x_fb_;
  // A row-major matrix whose buffer is reused by the solvers of the same thread (cauchy_solver.cpp):
  // a changed section's megabytes are then not faulted in from the system afresh at every step.
  class PooledRows {
  public:
    PooledRows() = default;
    PooledRows(PooledRows&& o) noexcept : buf_(std::move(o.buf_)), rows_(o.rows_), cols_(o.cols_) { o.rows_ = o.cols_ = 0; }
    PooledRows& operator=(PooledRows&& o) noexcept;
    PooledRows(const PooledRows&) = delete;
    PooledRows& operator=(const PooledRows&) = delete;
    ~PooledRows() { release(); }
    void reset(Eigen::Index rows, Eigen::Index cols, bool zero);  // contents undefined unless zero
    void release();
    Eigen::Index rows() const { return rows_; }
    Eigen::Index cols() const { return cols_; }
    bool empty() const { return rows_ * cols_ == 0; }
    double* row(Eigen::Index i) { return buf_.data() + i * cols_; }
    const double* data() const { return buf_.data(); }
    Eigen::Map<const RowMatrix> map() const { return Eigen::Map<const RowMatrix>(buf_.data(), rows_, cols_); }

  private:
    std::vector<double> buf_;
    Eigen::Index rows_ = 0, cols_ = 0;
  };
  PooledRows bk_;  // the block paths' known values' coefficients (b_known_ of the dense path)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_s_;
  double norm1_ = 0;  // ||A||_1 on the block path (rcond)
  // The reference path: the reference, this section's A_FB and A_BB, the own factorisation if needed.
  static constexpr int kGmresDepth = 12, kGmresCycles = 3;
  std::shared_ptr<const CauchySolver> ref_;
  PooledRows a_b_;   // the band's rows [A_BF | A_BB], until factorised
  PooledRows a_fb_;  // the fixed rows' band columns, until factorised
  Eigen::MatrixXf s_inv_;  // S^-1 in single precision once prepareAsReference has run (a preconditioner)
  mutable std::unique_ptr<CauchySolver> own_;
  std::unique_ptr<std::mutex> own_mutex_ = std::make_unique<std::mutex>();
  int probe_iterations_ = 0;
  mutable std::atomic<long> solves_{0}, iterations_{0}, fallbacks_{0};
};

}  // namespace ssfsrvm::section
