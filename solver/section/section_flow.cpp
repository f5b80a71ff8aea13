#include "solver/section/section_flow.hpp"

#include <fmt/format.h>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "solver/common/error.hpp"

namespace ssfsrvm::section {

namespace {

// The fixed blocks built so far, shared by every flow of the process: the planes of a ship share
// one tank, so at forward speed one block serves all planes and steps. A block is a function of the
// fixed nodes alone, so which plane or thread built it does not change a bit of any result.
std::shared_ptr<const CauchySolver::FixedBlock> sharedFixedBlock(const Domain& d) {
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const CauchySolver::FixedBlock>> kept;  // most recent first
  constexpr std::size_t kKept = 8;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (CauchySolver::fits(*kept[k], d)) {
        auto b = kept[k];
        kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(k));
        kept.insert(kept.begin(), b);
        return b;
      }
  }
  auto b = CauchySolver::fixedBlock(d);  // outside the lock: two threads may build the same block, with the same bits
  if (!b) return nullptr;
  const std::lock_guard<std::mutex> lock(mutex);
  kept.insert(kept.begin(), b);
  if (kept.size() > kKept) kept.pop_back();
  return b;
}

}  // namespace

SectionFlow::SectionFlow(const Contour* body, const FlowSpec& spec, std::shared_ptr<const ExternalField> field)
    : SectionFlow(body, spec, std::move(field), nullptr) {}

SectionFlow::SectionFlow(const Contour* body, const FlowSpec& spec, std::shared_ptr<const ExternalField> field,
                         std::shared_ptr<const FlowReference> reference)
    : spec_(spec), field_(std::move(field)) {
  if (spec.model != SurfaceModel::Linear)
    throw InputError("--surface", "the fully nonlinear surface model is not implemented yet; use linear");
  if (body) body_ = *body;
  {
    Domain dom = buildDomain(body, spec.domain);
    auto block = dom.fixed.empty() ? nullptr : sharedFixedBlock(dom);
    const bool by_reference = spec.reference_solve && body && block;
    if (by_reference && reference && reference->solver)
      solver_ = std::make_shared<CauchySolver>(dom, std::move(block), reference->solver, spec.reference_iterations);
    else
      solver_ = block ? std::make_shared<CauchySolver>(dom, std::move(block)) : std::make_shared<CauchySolver>(dom);
    if (by_reference && solver_->usesReference()) reference_ = std::move(reference);
    else if (by_reference && solver_->usesFixedBlock()) {
      solver_->prepareAsReference();
      reference_ = std::make_shared<const FlowReference>(FlowReference{*body, solver_});
    }
  }
  // At construction, so that a flow rebuilt at a restore forms it at the same point (same bits).
  if (spec.known_map) solver_->formKnownMap();
  const Domain& d = domain();
  if (body) {
    // The mode problems, and the added mass from the same solutions.
    mode_ = modeSolutions(*solver_, spec.ref);
    a_ = addedMassFromModes(d, mode_, spec.ref, spec.rho);
  }
  slot_.assign(d.size(), -1);
  for (const auto& c : d.fs) {
    std::vector<std::size_t> chain;
    for (int n : c) {
      if (slot_[n] < 0) {
        slot_[n] = static_cast<int>(surf_.size());
        surf_.push_back(n);
      }
      chain.push_back(static_cast<std::size_t>(slot_[n]));
    }
    chains_.push_back(chain);
  }
  for (int n : surf_) nu_.push_back(spec.beach.at(d.z[n].real(), d.half_length));
}

std::shared_ptr<const FlowReference> SectionFlow::restoreReference(const Contour& section, const FlowSpec& spec) {
  Domain dom = buildDomain(&section, spec.domain);
  auto block = dom.fixed.empty() ? nullptr : sharedFixedBlock(dom);
  if (!block) return nullptr;
  auto solver = std::make_shared<CauchySolver>(dom, std::move(block));
  if (!solver->usesFixedBlock()) return nullptr;
  solver->prepareAsReference();  // as the flow that made it the reference did
  return std::make_shared<const FlowReference>(FlowReference{section, std::move(solver)});
}

std::size_t SectionFlow::surfaceIndexNear(double y) const {
  std::size_t best = 0;
  double e = 1e300;
  for (std::size_t i = 0; i < surf_.size(); ++i)
    if (std::abs(surfaceY(i) - y) < e) e = std::abs(surfaceY(i) - y), best = i;
  return best;
}

namespace {

// d v / d y along a chain of points y (non-uniform), second order (3-point Lagrange).
void derivative(const std::vector<double>& y, const std::vector<double>& v, std::vector<double>& dv) {
  const std::size_t n = y.size();
  dv.resize(n);
  auto d3 = [&](std::size_t i0, double x) {  // derivative at x of the parabola through i0, i0+1, i0+2
    const double x0 = y[i0], x1 = y[i0 + 1], x2 = y[i0 + 2];
    return v[i0] * ((x - x1) + (x - x2)) / ((x0 - x1) * (x0 - x2)) +
           v[i0 + 1] * ((x - x0) + (x - x2)) / ((x1 - x0) * (x1 - x2)) +
           v[i0 + 2] * ((x - x0) + (x - x1)) / ((x2 - x0) * (x2 - x1));
  };
  for (std::size_t i = 0; i < n; ++i) dv[i] = d3(std::clamp<std::size_t>(i, 1, n - 2) - 1, y[i]);
}

}  // namespace

std::vector<cplx> SectionFlow::solveBoundary(const Eigen::VectorXd& phi, const Vec3d& vel) const {
  std::vector<double> pk, sk;
  boundaryData(phi, vel, pk, sk);
  return solver_->solve(pk, sk);
}

void SectionFlow::boundaryData(const Eigen::VectorXd& phi, const Vec3d& vel, std::vector<double>& pk, std::vector<double>& sk) const {
  const Domain& d = domain();
  const std::size_t n = d.size(), m = surf_.size();
  pk.assign(n, 0.0), sk.assign(n, 0.0);
  for (std::size_t i = 0; i < m; ++i) pk[surf_[i]] = phi(static_cast<Eigen::Index>(i));
  for (int b : d.body) sk[b] = rigidStreamFunction(d.z[b], spec_.ref, vel);
  if (body_psi_.size() == n)
    for (int b : d.body) sk[b] += body_psi_[b];
  if (field_ && field_->active()) {
    std::vector<cplx> f;
    field_->potential(d.z, f);
    for (std::size_t i = 0; i < n; ++i) {
      if (slot_[i] >= 0) pk[i] -= f[i].real();
      sk[i] -= f[i].imag();
    }
  }
}

SectionFlow::Evaluation SectionFlow::evaluate(double t, const Eigen::VectorXd& eta, const Eigen::VectorXd& phi,
                                              const Vec3d& vel) const {
  const bool memo = !field_;
  if (memo) {
    const std::lock_guard<std::mutex> lock(memo_.mutex);
    auto same = [](const double* a, const double* b, Eigen::Index n) {
      return std::memcmp(a, b, static_cast<std::size_t>(n) * sizeof(double)) == 0;  // bitwise: -0 is not +0
    };
    if (memo_.valid && same(&memo_.t, &t, 1) && same(memo_.vel.data(), vel.data(), 3) && memo_.eta.size() == eta.size() &&
        same(memo_.eta.data(), eta.data(), eta.size()) && memo_.phi.size() == phi.size() && same(memo_.phi.data(), phi.data(), phi.size()))
      return memo_.ev;
  }
  Evaluation ev = evaluateFresh(t, eta, phi, vel);
  if (memo) {
    const std::lock_guard<std::mutex> lock(memo_.mutex);
    memo_.valid = true, memo_.t = t, memo_.vel = vel, memo_.eta = eta, memo_.phi = phi, memo_.ev = ev;
  }
  return ev;
}

SectionFlow::Evaluation SectionFlow::evaluateFresh(double t, const Eigen::VectorXd& eta, const Eigen::VectorXd& phi,
                                                   const Vec3d& vel) const {
  const Domain& d = domain();
  const std::size_t n = d.size(), m = surf_.size();
  Evaluation ev;
  ev.deta.resize(static_cast<Eigen::Index>(m));
  ev.dphi.resize(static_cast<Eigen::Index>(m));
  // dphi from the dynamic condition (it does not need the flow's solution).
  for (std::size_t i = 0; i < m; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    const double pa = spec_.patch ? spec_.patch->at(surfaceY(i), t) : 0.0;
    ev.dphi(ii) = -spec_.g * eta(ii) - nu_[i] * phi(ii) - pa / spec_.rho;
  }
  // phi_t0's boundary data: phi_t on the surface from the dynamic condition, no rigid body
  // acceleration (its psi_t is the added-mass part); the deforming contour's psi_t when set.
  std::vector<double> pk, sk;
  std::vector<cplx> fx;
  auto rateData = [&] {
    pk.assign(n, 0.0), sk.assign(n, 0.0);
    for (std::size_t i = 0; i < m; ++i) pk[surf_[i]] = ev.dphi(static_cast<Eigen::Index>(i));
    if (body_psi_rate_.size() == n)
      for (int b : d.body) sk[b] = body_psi_rate_[b];
    if (field_ && field_->active()) {
      // The field's own rate: phi_t = phi_t,p + d phi_ext / dt, with the boundary data of phi_t,p
      // reduced by it as for the flow (external_field.hpp).
      field_->potentialRate(d.z, fx);
      for (std::size_t i = 0; i < n; ++i) {
        if (slot_[i] >= 0) pk[i] -= fx[i].real();
        sk[i] -= fx[i].imag();
      }
    }
  };
  std::vector<cplx> f, ft;
  if (body_ && solver_->usesReference()) {
    // The reference path iterates the two problems side by side (the dense and block paths keep
    // their order of calls and bits: one solve after the other, below).
    std::vector<double> pf, sf;
    boundaryData(phi, vel, pf, sf);
    rateData();
    using Data = std::vector<const std::vector<double>*>;
    auto both = solver_->solve(Data{&pf, &pk}, Data{&sf, &sk});
    f = std::move(both[0]), ft = std::move(both[1]);
  } else {
    f = solveBoundary(phi, vel);  // the field subtracted from the boundary data (external_field.hpp)
  }
  // The kinematic condition from the TOTAL stream function, psi_p + psi_ext, through the one chain
  // derivative: the surface's flux between two nodes is then the flow's, whatever the field does
  // between them. The field's velocity sampled at the nodes instead (as before 2026-12-15) is not
  // resolved by the surface spacing (blobs a few mm under a ~2 cm grid): at the node on the body it
  // left a spurious flux that drove the waterline potential away from the body's, a slip of metres
  // per second on the top panels that grew every cycle (the default hull's viscous decay diverged).
  std::vector<cplx> fe;
  if (field_ && field_->active()) field_->potential(d.z, fe);  // the boundary data's call (the station keeps it)
  std::vector<double> y, psi, dpsi;
  for (const auto& c : chains_) {
    y.clear(), psi.clear();
    for (std::size_t i : c) y.push_back(surfaceY(i)), psi.push_back(f[surf_[i]].imag() + (fe.empty() ? 0.0 : fe[surf_[i]].imag()));
    derivative(y, psi, dpsi);
    // The fluid's traversal runs toward -y on the surface and d psi / ds = u . n (n up): v = -d psi / dy.
    for (std::size_t k = 0; k < c.size(); ++k) ev.deta(static_cast<Eigen::Index>(c[k])) = -dpsi[k];
  }
  if (spec_.beach.damp_elevation)
    for (std::size_t i = 0; i < m; ++i) ev.deta(static_cast<Eigen::Index>(i)) -= nu_[i] * eta(static_cast<Eigen::Index>(i));
  if (body_) {
    if (ft.empty()) {
      rateData();
      ft = solver_->solve(pk, sk);
    }
    std::vector<double> val(n);
    for (std::size_t i = 0; i < n; ++i) val[i] = ft[i].real() + (fx.empty() ? 0.0 : fx[i].real());
    ev.rest = spec_.rho * bodyIntegral(d, val, spec_.ref);
    if (spec_.body_quadratic) {
      std::vector<cplx> w;
      if (field_ && field_->active()) field_->velocity(bodyPanelMidpoints(d), w);
      ev.quadratic = quadraticPressureLoads(d, f, spec_.ref, spec_.rho, w);
      ev.rest += ev.quadratic;
    }
  }
  return ev;
}

std::array<std::vector<cplx>, 3> SectionFlow::modeVelocity(const std::vector<cplx>& z, double tol) const {
  std::array<std::vector<cplx>, 3> w;
  if (mode_[0].empty()) {
    for (auto& v : w) v.assign(z.size(), 0.0);
    return w;
  }
  if (!(tol > 0)) {
    for (int k = 0; k < 3; ++k) w[k] = solver_->velocityAt(mode_[k], z, tol);
    return w;
  }
  // One shared traversal for the three modes (each result the single call's to the bit).
  auto all = solver_->velocityAt({&mode_[0], &mode_[1], &mode_[2]}, z, tol);
  for (int k = 0; k < 3; ++k) w[k] = std::move(all[static_cast<std::size_t>(k)]);
  return w;
}

Vec3d SectionFlow::surfaceRest(double t, const Eigen::VectorXd& eta, const Eigen::VectorXd& phi) const {
  if (!body_) return Vec3d::Zero();
  const Domain& d = domain();
  const std::size_t n = d.size(), m = surf_.size();
  std::vector<double> pk(n, 0.0), sk(n, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    const double pa = spec_.patch ? spec_.patch->at(surfaceY(i), t) : 0.0;
    pk[surf_[i]] = -spec_.g * eta(ii) - nu_[i] * phi(ii) - pa / spec_.rho;  // as evaluate()'s dphi
  }
  // A deforming contour's normal acceleration is a flux of chi through the body (-rho oint X_k dV_n/dt).
  if (body_psi_rate_.size() == n)
    for (int b : d.body) sk[b] = body_psi_rate_[b];
  const auto ft = solver_->solve(pk, sk);
  std::vector<double> val(n);
  for (std::size_t i = 0; i < n; ++i) val[i] = ft[i].real();
  return spec_.rho * bodyIntegral(d, val, spec_.ref);
}

Vec3d SectionFlow::hydrostatic(const Eigen::Vector3d& x) const {
  if (!body_) return Vec3d::Zero();
  const Vec2 c(spec_.ref.real(), spec_.ref.imag());
  const Contour moved_body = moved(*body_, c, x(2), x(0), x(1));
  return hydrostaticLoads(moved_body, spec_.ref + cplx(x(0), x(1)), spec_.rho, spec_.g);
}

void SectionFlow::smooth(Eigen::VectorXd& eta, Eigen::VectorXd& phi) const {
  for (const auto& c : chains_) {
    std::vector<double> e, p;
    for (std::size_t i : c) e.push_back(eta(static_cast<Eigen::Index>(i))), p.push_back(phi(static_cast<Eigen::Index>(i)));
    smooth5(e);
    smooth5(p);
    for (std::size_t k = 0; k < c.size(); ++k)
      eta(static_cast<Eigen::Index>(c[k])) = e[k], phi(static_cast<Eigen::Index>(c[k])) = p[k];
  }
}

namespace {

using Eigen::VectorXd;

struct Runner {
  const SectionFlow& flow;
  std::size_t m;
  Record rec;
  std::vector<std::size_t> probe_idx;

  Runner(const SectionFlow& f, const std::vector<double>& probes) : flow(f), m(f.surfaceSize()) {
    for (double y : probes) {
      probe_idx.push_back(f.surfaceIndexNear(y));
      rec.probe_y.push_back(f.surfaceY(probe_idx.back()));
    }
    rec.probe.resize(probes.size());
  }
  void record(double t, const VectorXd& s, const Kinematics& k, const Vec3d& hydro) {
    rec.t.push_back(t);
    rec.x.push_back(k.x);
    rec.v.push_back(k.v);
    rec.hydrodynamic.push_back(hydro);
    rec.hydrostatic.push_back(flow.hydrostatic(k.x));
    for (std::size_t p = 0; p < probe_idx.size(); ++p) rec.probe[p].push_back(s(static_cast<Eigen::Index>(probe_idx[p])));
  }
};

template <class Deriv>
void rk4(VectorXd& s, double t, double dt, Deriv&& f) {
  const VectorXd k1 = f(t, s);
  const VectorXd k2 = f(t + 0.5 * dt, s + 0.5 * dt * k1);
  const VectorXd k3 = f(t + 0.5 * dt, s + 0.5 * dt * k2);
  const VectorXd k4 = f(t + dt, s + dt * k3);
  s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

}  // namespace

void stepSurfaceRk4(const SectionFlow& flow, double t, double dt, VectorXd& eta, VectorXd& phi,
                    const std::function<Vec3d(double)>& body_velocity) {
  auto rate = [&](double s, const VectorXd& e, const VectorXd& p, VectorXd& de, VectorXd& dp) {
    const auto ev = flow.evaluate(t + s * dt, e, p, body_velocity(s));
    de = ev.deta, dp = ev.dphi;
  };
  VectorXd e1, p1, e2, p2, e3, p3, e4, p4;
  rate(0.0, eta, phi, e1, p1);
  rate(0.5, eta + 0.5 * dt * e1, phi + 0.5 * dt * p1, e2, p2);
  rate(0.5, eta + 0.5 * dt * e2, phi + 0.5 * dt * p2, e3, p3);
  rate(1.0, eta + dt * e3, phi + dt * p3, e4, p4);
  eta += dt / 6 * (e1 + 2 * e2 + 2 * e3 + e4);
  phi += dt / 6 * (p1 + 2 * p2 + 2 * p3 + p4);
}

Record runPrescribed(const SectionFlow& flow, const MotionHistory& motion, double t_end, double dt,
                     const std::vector<double>& probes) {
  Runner r(flow, probes);
  const auto m = static_cast<Eigen::Index>(r.m);
  VectorXd s = VectorXd::Zero(2 * m);
  auto deriv = [&](double t, const VectorXd& y) {
    const auto ev = flow.evaluate(t, y.head(m), y.tail(m), motion(t).v);
    VectorXd out(2 * m);
    out << ev.deta, ev.dphi;
    return out;
  };
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const Kinematics kin = motion(t);
    const auto ev = flow.evaluate(t, s.head(m), s.tail(m), kin.v);
    r.record(t, s, kin, ev.rest - flow.addedMass() * kin.a);
    if (k == steps) break;
    rk4(s, t, dt, deriv);
    if (flow.spec().smooth_every > 0 && (k + 1) % flow.spec().smooth_every == 0) {
      VectorXd e = s.head(m), p = s.tail(m);
      flow.smooth(e, p);
      s << e, p;
    }
  }
  return r.rec;
}

Record runFree(const SectionFlow& flow, const FreeBody& body, const Kinematics& initial, double t_end, double dt,
               const std::vector<double>& probes) {
  if (!flow.hasBody()) throw std::logic_error("runFree needs a body");
  Runner r(flow, probes);
  const auto m = static_cast<Eigen::Index>(r.m);
  Mat3d M = Mat3d::Zero();
  M.diagonal() << body.mass, body.mass, body.inertia;
  const Mat3d total = M + flow.addedMass();
  const Vec3d weight(0, -body.mass * flow.spec().g, 0);
  // Accelerations of the free DOFs from (M + A) acc = A_4 + weight + rig, held DOFs at zero acceleration.
  auto accelerations = [&](const Vec3d& rest, const Vec3d& x, const Vec3d& v) {
    const Vec3d rhs = rest + flow.hydrostatic(x) + weight - body.rig_stiffness * (x - initial.x) - body.rig_damping * v;
    return freeAccelerations(total, rhs, body);
  };
  VectorXd s = VectorXd::Zero(2 * m + 6);
  s.segment<3>(2 * m) = initial.x;
  s.segment<3>(2 * m + 3) = initial.v;
  for (int k = 0; k < 3; ++k)
    if (!body.free[k]) s(2 * m + 3 + k) = 0;
  auto deriv = [&](double t, const VectorXd& y) {
    const Vec3d x = y.segment<3>(2 * m), v = y.segment<3>(2 * m + 3);
    const auto ev = flow.evaluate(t, y.head(m), y.segment(m, m), v);
    VectorXd out(2 * m + 6);
    out << ev.deta, ev.dphi, v, accelerations(ev.rest, x, v);
    return out;
  };
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    Kinematics kin;
    kin.x = s.segment<3>(2 * m);
    kin.v = s.segment<3>(2 * m + 3);
    const auto ev = flow.evaluate(t, s.head(m), s.segment(m, m), kin.v);
    kin.a = accelerations(ev.rest, kin.x, kin.v);
    r.record(t, s, kin, ev.rest - flow.addedMass() * kin.a);
    if (k == steps) break;
    rk4(s, t, dt, deriv);
    if (flow.spec().smooth_every > 0 && (k + 1) % flow.spec().smooth_every == 0) {
      VectorXd e = s.head(m), p = s.segment(m, m);
      flow.smooth(e, p);
      s.head(m) = e;
      s.segment(m, m) = p;
    }
  }
  return r.rec;
}

}  // namespace ssfsrvm::section
