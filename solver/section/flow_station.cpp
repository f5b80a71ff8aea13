#include "solver/section/flow_station.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>

#include "solver/common/checkpoint.hpp"
#include "solver/common/error.hpp"
#include "solver/section/vortex/station_vortices.hpp"

namespace ssfsrvm::section {

namespace {

void setPopulationControl(vortex::StationVortices& v, const StationSpec& spec) {
  v.setMerging(spec.merge_from, spec.merge_cell, spec.merge_every);
  v.setMergeLevels(spec.merge_levels);
  v.setMergeNearCell(spec.merge_near_cell);
  v.setMergeMaxReynolds(spec.merge_max_re);
  // The wall layer (the population's other half: where the wall vorticity lives).
  if (vortex::parseWallLayer(spec.wall_layer, "station wall_layer") == vortex::WallLayer::Sheets) {
    if (!(spec.dt > 0 && spec.nu > 0))
      throw InputError("station wall_layer", fmt::format("sheets need the station's dt and nu (got {} s, {} m^2/s)", spec.dt, spec.nu));
    v.setWallLayer(vortex::WallLayer::Sheets,
                   vortex::StationVortices::kDefaultSheetThicknessWalks * std::sqrt(2 * spec.nu * spec.dt),
                   vortex::StationVortices::kDefaultSheetCornerDeg * std::numbers::pi / 180, vortex::StationVortices::kDefaultSheetSplit);
  }
}

using Eigen::VectorXd;

// Signed distance of p to a closed polygon: > 0 outside (in the fluid), < 0 inside.
double signedDistance(const Contour& loop, cplx p) {
  const auto& q = loop.points;
  const std::size_t n = q.size();
  double best = 1e300;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const cplx a(q[j].x(), q[j].y()), b(q[i].x(), q[i].y());
    const cplx ab = b - a;
    const double l2 = std::norm(ab);
    const double s = l2 > 0 ? std::clamp(((p - a) * std::conj(ab)).real() / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::abs(p - (a + s * ab)));
    // Crossing test (ray toward +y).
    if ((a.imag() > p.imag()) != (b.imag() > p.imag())) {
      const double yc = a.real() + (p.imag() - a.imag()) / (b.imag() - a.imag()) * ab.real();
      if (p.real() < yc) inside = !inside;
    }
  }
  return inside ? -best : best;
}

// Stability limit of the explicit free-surface step. Linear surface: eta_t = phi_z, phi_t = -g eta,
// so a surface wave of wave number k oscillates at omega = sqrt(g k), and classical RK4 is stable on
// the imaginary axis for omega dt <= 2 sqrt(2):  dt < 2 sqrt(2) / sqrt(g k_max) = c sqrt(dx / g),
// c = 2 sqrt(2) / sqrt(k_max dx), dx the smallest surface node spacing. The continuous bound
// k_max = pi / dx gives c = 1.6; the discrete operator (linear elements) carries less: in the box tank
// of tests/solver/section/test_flow_station.cpp the step blows up from about c = 3.0 (k_max dx ~ 0.9,
// between 2.9 and 3.4 measured).
// c = 2 keeps a margin of 1.5 for other geometries (a body's waterline panels, the spacing growth).
constexpr double kStableDtFactor = 2.0;
double stableDt(double dx, double g) { return kStableDtFactor * std::sqrt(dx / g); }

void checkStableDt(double dt, double dx, double g) {
  if (!(dt > 0) || !(dx > 0)) return;
  const double limit = stableDt(dx, g);
  if (dt > limit)
    throw InputError("numerics.dt",
                     fmt::format("dt = {:.4g} s is above the stability limit {:.4g} s of the explicit free-surface step "
                                 "(RK4 on the shortest surface wave: dt < {} sqrt(dx / g), smallest surface node spacing "
                                 "dx = {:.4g} m); reduce numerics.dt below {:.4g} s",
                                 dt, limit, kStableDtFactor, dx, limit, limit));
}

// Smallest spacing of neighbouring surface nodes on one chain. Across the body the two waterline
// nodes are not neighbours: a thin section (a bow entering a plane) would otherwise set the limit.
double minSpacing(const SectionFlow& flow) {
  double dx = INFINITY;
  const Domain& d = flow.domain();
  for (const auto& chain : d.fs)
    for (std::size_t i = 1; i < chain.size(); ++i) {
      const double h = std::abs(d.z[chain[i]].real() - d.z[chain[i - 1]].real());
      if (h > 1e-12) dx = std::min(dx, h);
    }
  return std::isfinite(dx) ? dx : 0.0;
}

void saveOptional(CheckpointWriter& w, const std::optional<Contour>& c) {
  w.boolean(c.has_value());
  if (c) saveContours(w, {*c});
}
std::optional<Contour> restoreOptional(CheckpointReader& r) {
  if (!r.boolean()) return std::nullopt;
  auto v = restoreContours(r);
  if (v.size() != 1) r.fail("a body contour list that is not one contour");
  return v.front();
}

bool sameLoops(const std::vector<Contour>& a, const std::vector<Contour>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].points.size() != b[k].points.size() || a[k].closed != b[k].closed) return false;
    for (std::size_t i = 0; i < a[k].points.size(); ++i)
      if (a[k].points[i] != b[k].points[i]) return false;
  }
  return true;
}

// The blobs' field with its values kept while the blobs are frozen: between two vortex steps the
// surface's four RK4 stages and the load evaluations ask for the potential, its rate and the
// velocity at the same points up to six times each. Kept values are the field's own, so a run
// gives the same bits with or without the cache; outside a frozen window (the vortex step, whose
// blobs change between its calls) every call goes to the field.
class FrozenFieldCache final : public ExternalField {
public:
  explicit FrozenFieldCache(std::shared_ptr<const vortex::StationVortices> v) : v_(std::move(v)) {}
  bool active() const override { return v_->active(); }
  void velocity(const std::vector<cplx>& z, std::vector<cplx>& w) const override {
    cached(0, z, w, [&] { v_->velocity(z, w); });
  }
  void potential(const std::vector<cplx>& z, std::vector<cplx>& f) const override {
    cached(1, z, f, [&] { v_->potential(z, f); });
  }
  void potentialRate(const std::vector<cplx>& z, std::vector<cplx>& f) const override {
    cached(2, z, f, [&] { v_->potentialRate(z, f); });
  }
  // On: the blobs will not change until freeze(false), which drops the kept values.
  void freeze(bool on) {
    frozen_ = on;
    if (!on)
      for (auto& e : kept_) e.valid = false;
  }

private:
  struct Kept {
    std::vector<cplx> z, out;
    bool valid = false;
  };
  template <class Eval>
  void cached(int k, const std::vector<cplx>& z, std::vector<cplx>& out, Eval&& eval) const {
    Kept& e = kept_[static_cast<std::size_t>(k)];
    if (frozen_ && e.valid && e.z == z) {
      out = e.out;
      return;
    }
    eval();
    if (frozen_) e.z = z, e.out = out, e.valid = true;
  }
  std::shared_ptr<const vortex::StationVortices> v_;
  mutable std::array<Kept, 3> kept_;
  bool frozen_ = false;
};

class FlowStation final : public StationModel {
public:
  explicit FlowStation(const StationSpec& spec) : spec_(spec) {
    if (spec.viscous && !(spec.nu > 0)) throw InputError("station nu", fmt::format("must be positive ({})", spec.nu));
    if (spec.viscous && spec.core < 0) throw InputError("station core", fmt::format("must be >= 0 ({})", spec.core));
    spec_.flow.body_quadratic = spec.quadratic_pressure && !spec.viscous;
    rebuild(nullptr);
    eta_ = VectorXd::Zero(static_cast<Eigen::Index>(flow_->surfaceSize()));
    phi_ = eta_;
    // Up front, from the spacing the surface will have at the body (forward speed: planes are born
    // empty); checked again on the actual nodes when the first body is set.
    const auto& d = spec_.flow.domain;
    checkStableDt(spec_.dt, d.fs_dx_near > 0 ? std::min(d.fs_dx_near, d.fs_dx) : d.fs_dx, spec_.flow.g);
  }

  void setSection(const std::vector<Contour>& loops, cplx ref) override {
    const bool same = sameLoops(loops, loops_) && ref == spec_.flow.ref;
    if (same) {
      // Unchanged since the last call: the contour is at rest over the step that ends now.
      if (time_ > section_time_) {
        rate_from_ = body_, rate_dt_ = time_ - section_time_, section_time_ = time_;
        flow_->setBodyStreamFunction({});
        flow_->setBodyStreamFunctionRate({});
        prev_z_.clear(), prev_vn_.clear();
      }
      return;
    }
    // Which loop is the body: one piercing loop; dry loops are drawn only.
    int body = -1;
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const auto& pts = loops[k].points;
      if (pts.size() < 3) throw InputError(fmt::format("station section loop {}", k), "fewer than 3 points");
      double zmin = 1e300, zmax = -1e300;
      for (const auto& p : pts) zmin = std::min(zmin, p.y()), zmax = std::max(zmax, p.y());
      if (zmin >= 0) continue;  // dry
      if (zmax <= 0)
        throw InputError(fmt::format("station section loop {}", k),
                         "a fully submerged loop (bulb, skeg or keel below the surface) is not supported by the "
                         "section flow: it handles one body piercing the surface");
      if (body >= 0)
        throw InputError(fmt::format("station section loop {}", k),
                         fmt::format("a second loop piercing the surface (loop {} pierces it too): twin hulls are "
                                     "not supported by the section flow", body));
      body = static_cast<int>(k);
    }
    // Old surface state, for the interpolation.
    std::vector<std::array<double, 3>> old;
    for (std::size_t i = 0; i < flow_->surfaceSize(); ++i)
      old.push_back({flow_->surfaceY(i), eta_(static_cast<Eigen::Index>(i)), phi_(static_cast<Eigen::Index>(i))});
    std::sort(old.begin(), old.end());
    // The previous body at the previous time, for the deformation rate.
    if (time_ > section_time_) {
      rate_from_ = body_;
      rate_dt_ = time_ - section_time_;
    }
    section_time_ = time_;
    loops_ = loops;
    spec_.flow.ref = ref;
    body_ = body >= 0 ? std::optional<Contour>(loops[static_cast<std::size_t>(body)]) : std::nullopt;
    if (spec_.viscous && body_ && !vortices_) {
      // Core: the given one, else the larger of the mean wetted panel length and sqrt(2 nu dt).
      double core = spec_.core;
      if (!(core > 0)) {
        const SectionFlow probe(&*body_, spec_.flow);
        const Domain& d = probe.domain();
        double len = 0;
        for (std::size_t k = 0; k + 1 < d.body.size(); ++k) len += std::abs(d.z[d.body[k + 1]] - d.z[d.body[k]]);
        core = std::max(len / static_cast<double>(d.body.size() - 1), std::sqrt(2 * spec_.nu * spec_.dt));
      }
      vortices_ = std::make_shared<vortex::StationVortices>(spec_.nu, core, spec_.flow.rho, spec_.seed);
      // Counter-vortex point: the wetted part's centroid (kept for the run: moving it would move the
      // field's branch cuts under the surface state).
      centre_ = vortex::wettedCentroid(*body_);
      vortices_->setCentre(centre_);
      setPopulationControl(*vortices_, spec_);
      vortices_->setFieldTolerance(spec_.field_tol);
      field_ = std::make_shared<FrozenFieldCache>(vortices_);
    }
    rebuild(body_ ? &*body_ : nullptr);
    if (body_ && !dt_checked_) {
      checkStableDt(spec_.dt, minSpacing(*flow_), spec_.flow.g);
      dt_checked_ = true;
    }
    const std::size_t m = flow_->surfaceSize();
    eta_.resize(static_cast<Eigen::Index>(m));
    phi_.resize(static_cast<Eigen::Index>(m));
    for (std::size_t i = 0; i < m; ++i) {
      const double y = flow_->surfaceY(i);
      double e = 0, p = 0;
      if (!old.empty()) {
        auto it = std::lower_bound(old.begin(), old.end(), std::array<double, 3>{y, -1e300, -1e300});
        if (it == old.begin()) e = old.front()[1], p = old.front()[2];
        else if (it == old.end()) e = old.back()[1], p = old.back()[2];
        else {
          const auto& b = *it;
          const auto& a = *(it - 1);
          const double s = b[0] > a[0] ? (y - a[0]) / (b[0] - a[0]) : 0.0;
          e = a[1] + s * (b[1] - a[1]), p = a[2] + s * (b[2] - a[2]);
        }
      }
      eta_(static_cast<Eigen::Index>(i)) = e;
      phi_(static_cast<Eigen::Index>(i)) = p;
    }
    // Normal velocity of the deforming contour as a stream function on the new body nodes.
    std::vector<double> psi;
    if (body_ && rate_from_ && rate_dt_ > 0) {
      const Domain& d = flow_->domain();
      psi.assign(d.size(), 0.0);
      double acc = 0, vprev = 0;
      for (std::size_t k = 0; k < d.body.size(); ++k) {
        const cplx p = d.z[d.body[k]];
        const double vn = signedDistance(*rate_from_, p) / rate_dt_;
        if (k > 0) acc += 0.5 * (vn + vprev) * std::abs(p - d.z[d.body[k - 1]]);
        psi[d.body[k]] = acc;
        vprev = vn;
      }
      const double mid = 0.5 * (psi[d.body.front()] + psi[d.body.back()]);
      for (int b : d.body) psi[b] -= mid;
    }
    // Its rate: d V_n / dt at each new node against the previous contour's V_n at the nearest point of
    // its node polyline (the same point in space to the order of the motion), a backward difference,
    // then integrated like psi_def with opposite end values. Only while the contour keeps deforming:
    // at an onset or a stop the rate is a jump, left out as the rate of V_n itself is.
    std::vector<double> rate;
    std::vector<cplx> node_z;
    std::vector<double> node_vn;
    if (!psi.empty()) {
      const Domain& d = flow_->domain();
      for (std::size_t k = 0; k < d.body.size(); ++k) {
        node_z.push_back(d.z[d.body[k]]);
        node_vn.push_back(signedDistance(*rate_from_, node_z.back()) / rate_dt_);
      }
      if (spec_.deformation_rate && prev_z_.size() >= 2) {
        rate.assign(d.size(), 0.0);
        double acc = 0, aprev = 0;
        for (std::size_t k = 0; k < node_z.size(); ++k) {
          double best = 1e300, vn_before = 0;
          for (std::size_t j = 0; j + 1 < prev_z_.size(); ++j) {
            const cplx ab = prev_z_[j + 1] - prev_z_[j];
            const double l2 = std::norm(ab);
            const double u = l2 > 0 ? std::clamp(((node_z[k] - prev_z_[j]) * std::conj(ab)).real() / l2, 0.0, 1.0) : 0.0;
            const double dist = std::abs(node_z[k] - (prev_z_[j] + u * ab));
            if (dist < best) best = dist, vn_before = prev_vn_[j] + u * (prev_vn_[j + 1] - prev_vn_[j]);
          }
          const double an = (node_vn[k] - vn_before) / rate_dt_;
          if (k > 0) acc += 0.5 * (an + aprev) * std::abs(node_z[k] - node_z[k - 1]);
          rate[d.body[k]] = acc;
          aprev = an;
        }
        const double mid = 0.5 * (rate[d.body.front()] + rate[d.body.back()]);
        for (int b : d.body) rate[b] -= mid;
      }
    }
    prev_z_ = std::move(node_z), prev_vn_ = std::move(node_vn);
    flow_->setBodyStreamFunction(std::move(psi));
    flow_->setBodyStreamFunctionRate(std::move(rate));
  }

  SectionLoads loads(double t, const Kinematics& k) override {
    SectionLoads l;
    if (!flow_->hasBody()) return l;
    if (field_) field_->freeze(true);  // the blobs stay as they are until advance()'s vortex step
    const auto ev = flow_->evaluate(t, eta_, phi_, k.v);
    l.added_mass = flow_->addedMass();
    l.rest = ev.rest + flow_->hydrostatic(k.x);
    if (vortices_ && vortices_->hasVortexLoad()) {
      // The vortex-force load (station_vortices.hpp vortexLoad; its derivation in
      // solver/section/README.md) replaces the potential formula, whose rest jumps at every creation
      // (the new blobs' phi_ext is not in its rate): rest = the surface's pressure term + the
      // blobs' vortex force + the viscous wall term, and -A a is exactly the added-mass part. The
      // blobs' part is from the state after the last vortex step (at time_, the step's end).
      l.rest = flow_->hydrostatic(k.x) + flow_->surfaceRest(t, eta_, phi_) + vortices_->vortexLoad();
      l.viscous = vortices_->vortexLoad();
    }
    return l;
  }

  void advance(double t, double dt, const StepMotion& m) override {
    if (!(dt > 0)) throw InputError("station advance", fmt::format("the step must be positive (dt = {})", dt));
    if (field_) field_->freeze(true);
    const Vec3d rest0 = vortices_ && flow_->hasBody() ? flow_->evaluate(t, eta_, phi_, m.start.v).rest : Vec3d::Zero();
    stepSurfaceRk4(*flow_, t, dt, eta_, phi_, [&](double s) { return Vec3d(m.at(s).v); });
    if (!eta_.allFinite() || !phi_.allFinite()) {
      Eigen::Index i = 0;
      for (; i < eta_.size(); ++i)
        if (!std::isfinite(eta_(i)) || !std::isfinite(phi_(i))) break;
      const double y = i < eta_.size() ? flow_->surfaceY(static_cast<std::size_t>(i)) : 0.0;
      throw NumericalFault(fmt::format("non-finite free surface (eta or phi) at y = {:.4g} m", y),
                           fmt::format("reduce numerics.dt (now {:.4g} s; the free-surface step is stable below {:.4g} s "
                                       "for the smallest surface spacing {:.4g} m) or check the section",
                                       dt, stableDt(minSpacing(*flow_), spec_.flow.g), minSpacing(*flow_)));
    }
    if (vortices_) {
      // The potential formula's load over the step (its rest at both ends, the added mass times the
      // mean acceleration) ...
      const Vec3d pot = flow_->hasBody() ? Vec3d(0.5 * (rest0 + flow_->evaluate(t + dt, eta_, phi_, m.end.v).rest) -
                                                 flow_->addedMass() * (m.end.v - m.start.v) / dt)
                                         : Vec3d::Zero();
      field_->freeze(false);
      vortices_->step(*flow_, phi_, m.end.v, body_ ? &*body_ : nullptr, dt);
      // ... and the wall-pressure load over the same interval (station_vortices.hpp): their
      // difference is the vortical remainder, reported with the next loads() (half a step late).
      viscous_ = vortices_->hasWallLoad() ? Vec3d(vortices_->wallLoad() - pot) : Vec3d::Zero();
      last_acc_ = (m.end.v - m.start.v) / dt;
    }
    ++steps_;
    if (spec_.flow.smooth_every > 0 && steps_ % spec_.flow.smooth_every == 0) flow_->smooth(eta_, phi_);
    time_ = t + dt;
    x_ = m.end.x;
  }

  StationView view() const override {
    StationView v;
    v.t = time_;
    const Vec2 c(spec_.flow.ref.real(), spec_.flow.ref.imag());
    for (const auto& loop : loops_) {
      const Contour mv = moved(loop, c, x_(2), x_(0), x_(1));
      std::vector<std::array<double, 2>> o;
      for (const auto& p : mv.points) o.push_back({p.x(), p.y()});
      v.body.push_back(std::move(o));
    }
    for (std::size_t i = 0; i < flow_->surfaceSize(); ++i)
      v.surface.push_back({flow_->surfaceY(i), eta_(static_cast<Eigen::Index>(i))});
    std::sort(v.surface.begin(), v.surface.end());
    if (vortices_) {
      v.core = vortices_->core();
      v.kernel = BlobKernel::Gaussian;
      for (std::size_t j = 0; j < vortices_->positions().size(); ++j) {
        const auto p = vortices_->earthPosition(vortices_->positions()[j], x_);
        v.blobs.push_back({p.real(), p.imag(), vortices_->circulations()[j]});
        v.circulation_total += vortices_->circulations()[j];
      }
      // The wall sheets as points of their circulation (drawn as blobs of the core: the layer is far
      // thinner than a core, so they show where the wall vorticity is, not its thickness).
      const auto sp = vortices_->sheetPositions();
      const auto& sh = vortices_->sheets();
      for (std::size_t j = 0; j < sp.size(); ++j) {
        const auto p = vortices_->earthPosition(sp[j], x_);
        const double g = sh.strengths()[j] * sh.lengths()[j];
        v.blobs.push_back({p.real(), p.imag(), g});
        v.circulation_total += g;
      }
    }
    return v;
  }

  std::size_t blobCount() const override { return vortices_ ? vortices_->positions().size() : 0; }
  vortex::StationVortices* vortices() { return vortices_.get(); }

  // The potential flow's forward-speed terms that the linear rest leaves out (flowStationSpeedTerms).
  Vec3d speedTerms(const Kinematics& k, Vec3d* quadratic) const {
    if (!flow_->hasBody()) return Vec3d::Zero();
    const Domain& d = flow_->domain();
    const auto& psi_def = flow_->bodyStreamFunction();
    if (psi_def.size() != d.size()) return Vec3d::Zero();
    const auto f = flow_->solveBoundary(phi_, k.v);
    const cplx ref = spec_.flow.ref;
    const std::size_t np = d.body.size() - 1;
    // With vortices: the outer slip the wall layer sees (the blobs' velocity added).
    std::vector<double> outer;
    if (vortices_) outer = vortices_->slip(*flow_, f, k.v);
    std::vector<double> slip(np), vdef(np);
    Vec3d q = Vec3d::Zero();
    for (std::size_t j = 0; j < np; ++j) {
      const cplx a = d.z[d.body[j]], b = d.z[d.body[j + 1]], dz = b - a, m = 0.5 * (a + b), r = m - ref;
      const double ds = std::abs(dz);
      const cplx t = dz / ds, vb = cplx(k.v(0), k.v(1)) + cplx(0, 1) * k.v(2) * r;
      slip[j] = outer.size() == np ? outer[j] : (f[d.body[j + 1]].real() - f[d.body[j]].real()) / ds - (vb * std::conj(t)).real();
      vdef[j] = (psi_def[d.body[j + 1]] - psi_def[d.body[j]]) / ds;
      // The body-frame quadratic pressure rho |u_r|^2 / 2, u_r = U t + V_def n relative to the body frame.
      const cplx nds = cplx(0, -1) * dz;
      const double p = 0.5 * spec_.flow.rho * (slip[j] * slip[j] + vdef[j] * vdef[j]);
      q += p * Vec3d(nds.real(), nds.imag(), r.real() * nds.imag() - r.imag() * nds.real());
    }
    if (quadratic) *quadratic = q;
    // d(u . n)/dt at a fixed point on the deforming wall is the rate following the wall (the body
    // condition of phi_t) minus V_def d u_n / dn = V_def (d u_t / ds + kappa u_n); its rigid part vanishes,
    // so the term is rho int X_k V_def dU / ds ds (U the slip relative to the body frame; the
    // curvature's V_def^2 part, a mean load, is left out), at the interior nodes.
    for (std::size_t i = 1; i < np; ++i) {
      const double v = 0.5 * (vdef[i - 1] + vdef[i]);
      for (int m = 0; m < 3; ++m) q(m) += spec_.flow.rho * flow_->modePotential(m)[d.body[i]].real() * v * (slip[i] - slip[i - 1]);
    }
    return q;
  }

  void save(CheckpointWriter& w) const override {
    w.tag("flow-station");
    w.u64(spec_.seed);
    w.boolean(vortices_ != nullptr);
    if (vortices_) {
      w.f64(vortices_->core()), w.f64(centre_.real()), w.f64(centre_.imag());
      vortices_->save(w);
    }
    saveContours(w, loops_);
    w.f64(spec_.flow.ref.real()), w.f64(spec_.flow.ref.imag());
    saveOptional(w, body_);
    saveOptional(w, rate_from_);
    w.f64(rate_dt_), w.f64(section_time_), w.f64(time_);
    w.matrix(eta_);
    w.matrix(phi_);
    w.matrix(x_);
    w.i64(steps_);
    w.matrix(viscous_);
    w.matrix(last_acc_);
    w.boolean(dt_checked_);
    w.doubles(flow_->bodyStreamFunction());
    w.doubles(flow_->bodyStreamFunctionRate());
    std::vector<double> zs;
    for (cplx z : prev_z_) zs.push_back(z.real()), zs.push_back(z.imag());
    w.doubles(zs);
    w.doubles(prev_vn_);
    // The section whose factorisation preconditions the flow's solves (FlowSpec::reference_solve; none
    // when the flow is its own reference): a restore rebuilds it, the same bits. Only with the option, so
    // that checkpoints without it keep their layout.
    if (spec_.flow.reference_solve) {
      const Contour* ref = flow_->referenceSection();
      saveOptional(w, ref ? std::optional<Contour>(*ref) : std::nullopt);
    }
  }

  void restore(CheckpointReader& r) override {
    r.expect("flow-station");
    if (r.u64() != spec_.seed) r.fail("a flow station of another seed");
    if (r.boolean()) {
      if (!spec_.viscous) r.fail("a viscous flow station restored into an inviscid one");
      const double core = r.f64(), cr = r.f64(), ci = r.f64();
      centre_ = cplx(cr, ci);
      vortices_ = std::make_shared<vortex::StationVortices>(spec_.nu, core, spec_.flow.rho, spec_.seed);
      vortices_->setCentre(centre_);
      setPopulationControl(*vortices_, spec_);
      vortices_->setFieldTolerance(spec_.field_tol);
      vortices_->restore(r);
      field_ = std::make_shared<FrozenFieldCache>(vortices_);
    } else if (spec_.viscous && vortices_) {
      r.fail("an inviscid flow station restored into a viscous one");
    }
    loops_ = restoreContours(r);
    const double re = r.f64();
    spec_.flow.ref = cplx(re, r.f64());
    body_ = restoreOptional(r);
    rate_from_ = restoreOptional(r);
    rate_dt_ = r.f64(), section_time_ = r.f64(), time_ = r.f64();
    r.matrix(eta_);
    r.matrix(phi_);
    r.matrix(x_);
    steps_ = r.i64();
    r.matrix(viscous_);
    r.matrix(last_acc_);
    dt_checked_ = r.boolean();
    std::vector<double> psi = r.doubles(), psi_rate = r.doubles();
    const std::vector<double> zs = r.doubles();
    prev_vn_ = r.doubles();
    if (zs.size() != 2 * prev_vn_.size()) r.fail("previous body nodes and normal velocities of different lengths");
    prev_z_.clear();
    for (std::size_t k = 0; k + 1 < zs.size(); k += 2) prev_z_.emplace_back(zs[k], zs[k + 1]);
    const std::optional<Contour> ref = spec_.flow.reference_solve ? restoreOptional(r) : std::nullopt;
    // The flow is a function of the body, the spec and its reference: rebuilt, it is the same to the last bit.
    flow_ = std::make_unique<SectionFlow>(body_ ? &*body_ : nullptr, spec_.flow, field_,
                                          ref ? SectionFlow::restoreReference(*ref, spec_.flow) : nullptr);
    if (static_cast<std::size_t>(eta_.size()) != flow_->surfaceSize() || phi_.size() != eta_.size())
      r.fail(fmt::format("a free surface of {} nodes where the rebuilt station has {}", eta_.size(), flow_->surfaceSize()));
    flow_->setBodyStreamFunction(std::move(psi));
    flow_->setBodyStreamFunctionRate(std::move(psi_rate));
  }

private:
  // The plane's previous flow passes its reference on (FlowSpec::reference_solve; nullptr when off).
  void rebuild(const Contour* body) {
    flow_ = std::make_unique<SectionFlow>(body, spec_.flow, field_, flow_ ? flow_->reference() : nullptr);
  }

  StationSpec spec_;
  std::shared_ptr<vortex::StationVortices> vortices_;  // viscous mode, from the first section with a body
  std::shared_ptr<FrozenFieldCache> field_;             // vortices_ as the flow's field
  cplx centre_ = 0;                                     // the vortices' counter-vortex point
  std::unique_ptr<SectionFlow> flow_;
  std::vector<Contour> loops_;
  std::optional<Contour> body_, rate_from_;
  double rate_dt_ = 0, section_time_ = 0, time_ = 0;
  std::vector<cplx> prev_z_;    // the last deforming body's nodes ...
  std::vector<double> prev_vn_;  // ... and their normal velocities, for d V_n / dt
  VectorXd eta_, phi_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  long steps_ = 0;
  bool dt_checked_ = false;
  Vec3d viscous_ = Vec3d::Zero(), last_acc_ = Vec3d::Zero();
};

}  // namespace

std::unique_ptr<StationModel> makeFlowStation(const StationSpec& spec) { return std::make_unique<FlowStation>(spec); }

Vec3d flowStationSpeedTerms(StationModel& m, const Kinematics& k, Vec3d* quadratic) {
  auto* f = dynamic_cast<FlowStation*>(&m);
  if (quadratic) *quadratic = Vec3d::Zero();
  return f ? f->speedTerms(k, quadratic) : Vec3d::Zero();
}

vortex::StationVortices* flowStationVortices(StationModel& m) {
  auto* f = dynamic_cast<FlowStation*>(&m);
  return f ? f->vortices() : nullptr;
}

}  // namespace ssfsrvm::section
